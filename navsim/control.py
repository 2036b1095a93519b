"""The controller contract: what a controller sees (:class:`Observation`) and returns (:class:`Command`).

The simulator owns this contract; implementations live in the top-level ``controllers``
package or in any third-party package. A controller is any object with an ``info``
attribute, ``reset(robot=..., seed=...)`` and ``act(observation)``: nothing to inherit.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, Protocol, TypeVar, runtime_checkable

import numpy as np

from navsim.geometry import Point, Pose

if TYPE_CHECKING:  # pragma: no cover
    from navsim.overlay import Primitive
    from navsim.specs import RobotSpec

_T = TypeVar("_T")


NO_DIAGNOSTICS: Mapping[str, float] = MappingProxyType({})  # read-only: shared by commands
_new = object.__new__


def frozen_instance(cls: type[_T], values: dict[str, Any]) -> _T:
    """An instance of the frozen dataclass ``cls`` whose attributes are ``values``, built fast.

    Equal to ``cls(**values)`` (and as immutable) for a dataclass without ``__post_init__``
    or ``__slots__``, given every field in field order, without the generated ``__init__``'s
    one ``object.__setattr__`` per field: for the objects the episode loop builds at every
    control step (observations, poses, scans), from values it has checked. Not for users.

    >>> frozen_instance(Pose, {"x": 1.0, "y": 2.0, "theta": 0.5}) == Pose(1.0, 2.0, 0.5)
    True
    """
    obj = _new(cls)
    obj.__dict__.update(values)  # (cheaper than object.__setattr__(obj, "__dict__", values))
    return obj


@dataclass(frozen=True)
class RangeScan:
    """One sweep of the range sensor.

    Angles are relative to the robot's heading, measured at the sensor's mount point
    ``origin`` (robot frame, x forward, y left). ``ranges`` is ``max_range`` where no shape
    was hit. Both arrays are read-only.
    """

    angles: np.ndarray  # [rad], shape (n,), increasing
    ranges: np.ndarray  # [m], shape (n,)
    max_range: float  # [m]
    min_range: float = 0.0  # [m]
    origin: tuple[float, float] = (0.0, 0.0)  # [m] mount point in the robot frame

    def points_local(self, hits_only: bool = True) -> np.ndarray:
        """End points of the rays in the robot frame, shape (k, 2) [m].

        With ``hits_only`` the rays that saw nothing (range == max_range) are dropped.
        """
        r = self.ranges
        a = self.angles
        if hits_only:
            keep = r < self.max_range
            r, a = r[keep], a[keep]
        return np.column_stack((self.origin[0] + r * np.cos(a), self.origin[1] + r * np.sin(a)))

    def points_world(self, pose: Pose, hits_only: bool = True) -> np.ndarray:
        """End points of the rays in the world frame, shape (k, 2) [m]."""
        p = self.points_local(hits_only)
        c, s = math.cos(pose.theta), math.sin(pose.theta)
        return np.column_stack(
            (pose.x + c * p[:, 0] - s * p[:, 1], pose.y + s * p[:, 0] + c * p[:, 1])
        )


@dataclass(frozen=True)
class DetectedDisc:
    """A circular obstacle reported by the optional disc detector (world frame, SI)."""

    id: str
    x: float  # [m]
    y: float  # [m]
    radius: float  # [m]
    vx: float = 0.0  # [m/s]
    vy: float = 0.0  # [m/s]


@dataclass(frozen=True)
class Observation:
    """Everything a controller may know at one control step; never the world itself."""

    time: float  # [s] since the episode started
    pose: Pose  # world frame
    v: float  # [m/s] forward speed applied during the previous control step
    w: float  # [rad/s] yaw rate applied during the previous control step
    goal: Point  # world frame
    goal_tolerance: float  # [m]
    scan: RangeScan | None = None
    discs: tuple[DetectedDisc, ...] | None = None  # only when the scenario declares a detector


@dataclass(frozen=True)
class Command:
    """Unicycle command (v [m/s], w [rad/s]); the robot saturates it to its limits.

    ``diagnostics`` holds floats that are recorded in the trajectory (as ``diag.<key>``
    columns) and never acted on. The command keeps a read-only copy of the mapping it is
    given, so a controller that reuses (and keeps updating) one dict still records each
    step's own values.

    >>> d = {"alpha": 1.0}
    >>> cmd = Command(0.1, 0.0, d)
    >>> d["alpha"] = 2.0
    >>> cmd.diagnostics["alpha"]
    1.0
    """

    v: float  # [m/s]
    w: float  # [rad/s]
    diagnostics: Mapping[str, float] = field(default_factory=dict)

    def __init__(self, v: float, w: float, diagnostics: Mapping[str, float] = NO_DIAGNOSTICS):
        """Keep ``v``, ``w`` and a read-only copy of ``diagnostics``.

        Anything but a mapping is kept as given, for the checks to report. Written by hand
        (the dataclass's own ``__init__`` with a ``__post_init__`` costs twice as much, and
        every controller builds one command per control step): no diagnostics share one
        empty read-only mapping, a dict is copied without the ABC check.
        """
        inputs = _COMMAND_INPUTS.get()
        if inputs is not None:
            inputs.append((self, diagnostics))
        if type(diagnostics) is dict:
            diagnostics = MappingProxyType(diagnostics.copy()) if diagnostics else NO_DIAGNOSTICS
        elif diagnostics is not NO_DIAGNOSTICS and isinstance(diagnostics, Mapping):
            diagnostics = MappingProxyType(dict(diagnostics))
        fields = self.__dict__  # stored into: cheaper than setting __dict__ or each attribute
        fields["v"], fields["w"], fields["diagnostics"] = v, w, diagnostics

    def __reduce__(self) -> tuple[Any, ...]:
        """Pickle and copy through the constructor (a mapping proxy cannot be pickled)."""
        diags = self.diagnostics
        return (type(self), (self.v, self.w, dict(diags) if isinstance(diags, Mapping) else diags))

    def is_finite(self) -> bool:
        """True when both ``v`` and ``w`` are finite real numbers."""
        try:
            return math.isfinite(float(self.v)) and math.isfinite(float(self.w))
        except (TypeError, ValueError):
            return False


_COMMAND_INPUTS: ContextVar[list[tuple[Command, object]] | None] = ContextVar(
    "navsim_command_inputs", default=None
)


@contextmanager
def recording_command_inputs() -> Iterator[list[tuple[Command, object]]]:
    """Within the block, list every :class:`Command` built with the diagnostics object it got.

    A command keeps only a copy, so this record is the one place that shows whether a
    controller hands over the same mutable mapping at every step (the "returned data not
    reused" check of :func:`navsim.checks.check_controller`). The list keeps the objects
    alive, so identities stay meaningful.
    """
    inputs: list[tuple[Command, object]] = []
    token = _COMMAND_INPUTS.set(inputs)
    try:
        yield inputs
    finally:
        _COMMAND_INPUTS.reset(token)


@dataclass(frozen=True)
class ControllerInfo:
    """Metadata of a controller implementation.

    Bump ``version`` whenever behaviour changes on purpose: results recorded under another
    version are then reported as not comparable.
    """

    name: str
    version: str
    reference: str = ""


@runtime_checkable
class Controller(Protocol):
    """What navsim requires of a controller.

    Optional extras, looked up with ``getattr``: ``params`` (a frozen dataclass, recorded and
    hashed with every result), ``requires`` (a set of sensor names such as ``{"discs"}``)
    and ``overlay() -> Sequence[Primitive]`` (drawing primitives for the last ``act``, used by
    the renderer).
    """

    info: ControllerInfo

    def reset(self, *, robot: RobotSpec, seed: int) -> None:
        """Forget episode state; learn the robot's geometry and limits."""
        ...

    def act(self, observation: Observation) -> Command:
        """Return the command for this control step. Must not mutate ``observation``."""
        ...


_log = logging.getLogger("navsim.control")


class OverlayHook:
    """A controller's ``overlay()`` for one episode: primitives, or ``()`` when it fails.

    An overlay must never break a run or a render, so a failing ``overlay()`` gives ``()``;
    the first failure of the episode is logged once (a warning on the ``navsim.control``
    logger naming the controller and the exception), later ones silently. Build one per
    episode.

    Args:
        controller: the controller (one without ``overlay()`` always gives ``()``).
    """

    def __init__(self, controller: object) -> None:
        self.controller = controller
        self._hook = getattr(controller, "overlay", None)
        self.failures = 0  # calls of this episode that raised

    def __call__(self) -> tuple[Primitive, ...]:
        """The primitives for the controller's last ``act``, or ``()``."""
        if self._hook is None:
            return ()
        try:
            return tuple(self._hook())
        except Exception as exc:  # an overlay must never break a run or a render
            self.failures += 1
            if self.failures == 1:
                _log.warning(
                    "overlay() of controller %s raised %s: %s (further failures in this "
                    "episode are not logged)",
                    _controller_name(self.controller),
                    type(exc).__name__,
                    exc,
                )
            return ()


def _controller_name(controller: object) -> str:
    info = getattr(controller, "info", None)
    name = getattr(info, "name", None)
    return repr(name) if name else type(controller).__name__


def controller_overlay(controller: object) -> tuple[Primitive, ...]:
    """The controller's overlay primitives for its last ``act``, or ``()``.

    A one-off call (a failure is logged every time); within an episode, use one
    :class:`OverlayHook`, which logs only the episode's first failure.
    """
    return OverlayHook(controller)()
