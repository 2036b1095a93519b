"""Exact motion laws of moving obstacles: position and velocity as closed-form functions of time.

Each law is evaluated at absolute times, never integrated, so the motion has no drift and is
bit-for-bit reproducible. The world sets a kinematic body to ``position(t)`` and gives it the
chord velocity ``(position(t + h) - position(t)) / h`` for the coming step, so contacts see
the true velocity and the body arrives exactly where the law says.

A law is a callable ``t -> (x, y)``: the readable closed form, and the twin of the compiled
evaluation (:mod:`navsim._lawkernel`), which evaluates every law of a world in one call per
physics step from the law's :attr:`Law.kind` and :attr:`Law.params` (and, for a patrol, its
polyline :attr:`Law.path`). ``tests/navsim/test_law_twin.py`` checks the two bitwise.

External movers (:class:`navsim.specs.obstacles.ExternalMotion`) follow a
:class:`SegmentLaw` whose velocity an :class:`ExternalDriver` sets at each of its updates.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable, Sequence
from typing import Protocol

import numpy as np

from navsim.errors import SpecError
from navsim.specs import Bounce, ConstantVelocity, Motion, Patrol, Sinusoid
from navsim.specs.obstacles import ExternalMotion

# The kernel's law kinds (navsim._lawkernel switches on them) and its parameter row width.
CONSTANT, SINUSOID, BOUNCE, PATROL, STILL, SEGMENT = 1, 2, 3, 4, 5, 6
PARAMS = 8
_NO_PATH = np.zeros((0, 4))


def _fold(u: float, lo: float, hi: float) -> float:
    """Triangle wave: ``u`` reflected into [lo, hi] (specular bounces)."""
    span = hi - lo
    if span <= 0.0:
        return lo
    m = (u - lo) % (2.0 * span)
    return lo + (m if m <= span else 2.0 * span - m)


class Law:
    """A motion law: ``law(t)`` is the position (x, y) [m] at time ``t`` [s].

    Attributes:
        kind: the kernel's law kind (:data:`CONSTANT`, ...).
        params: the kernel's parameters, :data:`PARAMS` floats (see each law).
        path: a patrol's polyline, one row per point: (x, y, length of the segment from this
            point [m], arc length at this point [m]); empty for the other laws.
    """

    kind = 0
    path: np.ndarray = _NO_PATH

    def __init__(self, *params: float) -> None:
        self.params = tuple(float(p) for p in params) + (0.0,) * (PARAMS - len(params))

    def __call__(self, t: float) -> tuple[float, float]:
        """The position at time ``t`` [s]."""
        raise NotImplementedError


class ConstantLaw(Law):
    """p(t) = p0 + v t; params (x0, y0, vx, vy)."""

    kind = CONSTANT

    def __call__(self, t: float) -> tuple[float, float]:
        """The position at time ``t`` [s]."""
        x0, y0, vx, vy = self.params[:4]
        return x0 + vx * t, y0 + vy * t


class SinusoidLaw(Law):
    """p(t) = p0 + a (sin(k t + phase) - sin(phase)) u; params (x0, y0, a, k, phase, sin(phase), ux, uy)."""

    kind = SINUSOID

    def __call__(self, t: float) -> tuple[float, float]:
        """The position at time ``t`` [s]."""
        x0, y0, a, k, ph, s0, ux, uy = self.params
        s = a * (math.sin(k * t + ph) - s0)
        return x0 + s * ux, y0 + s * uy


class BounceLaw(Law):
    """Each axis a triangle wave; params (x0, y0, vx, vy, lo_x, hi_x, lo_y, hi_y)."""

    kind = BOUNCE

    def __call__(self, t: float) -> tuple[float, float]:
        """The position at time ``t`` [s]."""
        x0, y0, vx, vy, lo_x, hi_x, lo_y, hi_y = self.params
        return _fold(x0 + vx * t, lo_x, hi_x), _fold(y0 + vy * t, lo_y, hi_y)


class PatrolLaw(Law):
    """Arc length s = speed t modulo the loop's length, mapped onto the polyline.

    Params (speed, total length); the polyline is :attr:`path`.
    """

    kind = PATROL

    def __init__(self, speed: float, points: np.ndarray) -> None:
        # the path's columns filled in place (np.diff, hypot, a cumulative sum from 0.0):
        # four numpy calls instead of eight, one of the costs of building a world
        path = np.empty((len(points), 4))
        path[:, :2] = points
        d = points[1:] - points[:-1]
        seg, cum = path[:, 2], path[:, 3]
        np.hypot(d[:, 0], d[:, 1], out=seg[:-1])
        seg[-1] = cum[0] = 0.0
        np.cumsum(seg[:-1], out=cum[1:])
        super().__init__(speed, float(cum[-1]))
        self.points, self.seg, self.cum, self.path = points, seg[:-1], cum, path
        self._rows = path.tolist()  # (x, y, segment length, arc length) as floats, for calls
        self._arcs = cum.tolist()

    def __call__(self, t: float) -> tuple[float, float]:
        """The position at time ``t`` [s]."""
        speed, total = self.params[:2]
        rows = self._rows
        s = (speed * t) % total
        # the segment that holds s: np.searchsorted(cum, s, side="right") - 1, on floats
        i = min(bisect.bisect_right(self._arcs, s) - 1, len(rows) - 2)
        while rows[i][2] == 0.0 and i > 0:
            i -= 1
        (x0, y0, seg, arc), (x1, y1, _, _) = rows[i], rows[i + 1]
        f = (s - arc) / seg if seg > 0 else 0.0
        return float(x0 + f * (x1 - x0)), float(y0 + f * (y1 - y0))


class StillLaw(Law):
    """A patrol of zero length: the obstacle stays at p0; params (x0, y0)."""

    kind = STILL

    def __call__(self, t: float) -> tuple[float, float]:
        """The position at time ``t`` [s]."""
        return self.params[0], self.params[1]


class SegmentLaw(Law):
    """A velocity held since t_u: p(t) = p_u + v (t - t_u); params (x_u, y_u, vx, vy, t_u).

    The law of an external mover: :meth:`hold` starts a new segment at each of its driver's
    updates, from the position the previous segment reached, so the path is continuous and
    every position is a closed form of the last update (no drift).
    """

    kind = SEGMENT

    def __call__(self, t: float) -> tuple[float, float]:
        """The position at time ``t`` [s]."""
        x, y, vx, vy, tu = self.params[:5]
        return x + vx * (t - tu), y + vy * (t - tu)

    def hold(self, x: float, y: float, vx: float, vy: float, t: float) -> None:
        """From time ``t`` [s], move from (x, y) [m] at (vx, vy) [m/s]."""
        self.params = (float(x), float(y), float(vx), float(vy), float(t)) + (0.0,) * 3


def hold_all(laws: Sequence[SegmentLaw], rows: np.ndarray) -> None:
    """:meth:`SegmentLaw.hold` of every law at once: law ``i`` takes the parameters ``rows[i]``.

    Args:
        laws: the segments.
        rows: (n, :data:`PARAMS`) float64 rows x_u, y_u, vx, vy, t_u [m, m/s, s], then zeros
            (the kernel's parameter rows, :meth:`hold` gives the same floats).
    """
    for law, row in zip(laws, rows.tolist(), strict=True):
        law.params = tuple(row)


class ExternalDriver(Protocol):
    """Computes the velocities of a world's external movers (e.g. a crowd simulator).

    Attributes:
        period: the update period [s]; the world calls :meth:`update` at t = 0 and every
            ``period`` after, and holds the velocities returned in between.
    """

    period: float

    def update(
        self, t: float, states: np.ndarray, robot: np.ndarray, others: np.ndarray
    ) -> np.ndarray:
        """The velocities [m/s] to hold until the next update, shape (n, 2).

        Args:
            t: the time of the update [s].
            states: (n, 4) x, y, vx, vy of the external movers in spec order [m, m/s]
                (a fresh array, the driver may keep it).
            robot: (5,) x, y, theta, vx, vy of the robot [m, rad, m/s] (theta wrapped to
                [-pi, pi)).
            others: (m, 4) x, y, vx, vy of the world's other moving obstacles (on motion
                laws, or pushable), in spec order [m, m/s] (a fresh array; (0, 4) if none).
        """
        ...


def make_law(
    motion: Motion | ExternalMotion, x0: float, y0: float, radius: float, where: str
) -> Law:
    """The law t -> (x, y) [m] of an obstacle starting at (x0, y0).

    Args:
        motion: the law from the scenario.
        x0: the obstacle's x at t = 0 [m].
        y0: the obstacle's y at t = 0 [m].
        radius: its bounding radius [m] (bounce regions are inset by it).
        where: obstacle path for error messages.

    Raises:
        SpecError: when the law cannot hold (e.g. start outside its bounce region).
    """
    if isinstance(motion, ExternalMotion):  # at rest until its driver's first update
        return SegmentLaw(x0, y0, 0.0, 0.0, 0.0)
    build = _BUILDERS.get(type(motion))
    if build is None:  # pragma: no cover - the scenario parser admits only these laws
        raise TypeError(f"unknown motion law {motion!r}")
    return build(motion, x0, y0, radius, where)


def _constant(motion: ConstantVelocity, x0: float, y0: float, radius: float, where: str) -> Law:
    vx, vy = motion.velocity
    return ConstantLaw(x0, y0, vx, vy)


def _sinusoid(motion: Sinusoid, x0: float, y0: float, radius: float, where: str) -> Law:
    ux, uy = math.cos(motion.direction), math.sin(motion.direction)
    a, k, ph = motion.amplitude, 2.0 * math.pi / motion.period, motion.phase
    return SinusoidLaw(x0, y0, a, k, ph, math.sin(ph), ux, uy)


def _bounce(motion: Bounce, x0: float, y0: float, radius: float, where: str) -> Law:
    bx0, by0, bx1, by1 = motion.region
    lo_x, hi_x, lo_y, hi_y = bx0 + radius, bx1 - radius, by0 + radius, by1 - radius
    if hi_x < lo_x or hi_y < lo_y:
        raise SpecError(f"{where}: bounce region is smaller than the obstacle")
    if not (lo_x - 1e-12 <= x0 <= hi_x + 1e-12 and lo_y - 1e-12 <= y0 <= hi_y + 1e-12):
        raise SpecError(f"{where}: the obstacle starts outside its bounce region")
    vx, vy = motion.velocity
    return BounceLaw(x0, y0, vx, vy, lo_x, hi_x, lo_y, hi_y)


def _patrol(motion: Patrol, x0: float, y0: float, radius: float, where: str) -> Law:
    pts = [(x0, y0), *motion.waypoints]
    if motion.mode == "loop":
        pts.append((x0, y0))
    else:
        pts += pts[-2::-1]
    law = PatrolLaw(motion.speed, np.asarray(pts, dtype=float))
    return law if law.params[1] > 0.0 else StillLaw(x0, y0)


_BUILDERS: dict[type, Callable[..., Law]] = {
    ConstantVelocity: _constant,
    Sinusoid: _sinusoid,
    Bounce: _bounce,
    Patrol: _patrol,
}
