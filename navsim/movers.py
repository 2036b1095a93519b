"""Moving obstacles' bodies, and the external movers' driver (for :class:`navsim.world.World`).

A moving obstacle is a kinematic body following its motion law (:mod:`navsim.motion`), or a
dynamic (pushable) body dragged by a kinematic control body through floor-friction joints.
External movers (:class:`navsim.specs.obstacles.ExternalMotion`, discs only) follow a
:class:`navsim.motion.SegmentLaw` whose velocity one :class:`navsim.motion.ExternalDriver`
sets at t = 0 and every period after: :class:`ExternalMovers` checks the period, asks the
driver and starts each mover's new segment where the last one arrived.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pymunk

from navsim.errors import SpecError
from navsim.geometry import TWO_PI
from navsim.motion import PARAMS, ExternalDriver, Law, SegmentLaw, hold_all
from navsim.specs import BoxObstacle, DiscObstacle, Dynamics, PolygonObstacle, ScenarioSpec
from navsim.specs.obstacles import ExternalMotion

G = 9.81  # [m/s^2] for floor friction
Shaped = DiscObstacle | BoxObstacle | PolygonObstacle


@dataclass
class Mover:
    """A moving obstacle: its body, and the law its (control) body follows."""

    id: str
    body: pymunk.Body
    driven: pymunk.Body  # the body whose velocity the law sets (itself, or a control body)
    law: Law | None  # t -> (x, y), None for a pushable body without motion
    kinematic: bool
    external: bool = False  # driven by the world's ExternalDriver (its law a SegmentLaw)


def pushable_dynamics(ob: Shaped) -> Dynamics | None:
    """The obstacle's pushable dynamics: its own, or a dynamic external motion's.

    Raises:
        SpecError: an external motion on a shape other than a disc, or beside ``dynamic``.
    """
    motion = ob.motion
    if not isinstance(motion, ExternalMotion):
        return ob.dynamic
    where = f"obstacle {ob.id!r}"
    if not isinstance(ob, DiscObstacle):
        raise SpecError(f"{where}: an external motion needs a disc, not a {ob.TAG}")
    if ob.dynamic is not None:
        raise SpecError(f"{where}: an external motion's own 'dynamic' replaces 'dynamic'")
    if not motion.dynamic:
        return None
    return Dynamics(mass=motion.density * math.pi * ob.radius**2, friction=motion.friction)


def mover_body(ob: Shaped) -> pymunk.Body:
    """A kinematic body for a law-driven obstacle, a dynamic one (mass, moment) when pushable."""
    dyn = pushable_dynamics(ob)
    if dyn is None:
        return pymunk.Body(body_type=pymunk.Body.KINEMATIC)
    if isinstance(ob, DiscObstacle):
        return pymunk.Body(dyn.mass, pymunk.moment_for_circle(dyn.mass, 0.0, ob.radius))
    local = local_vertices(ob)
    return pymunk.Body(dyn.mass, pymunk.moment_for_poly(dyn.mass, [tuple(v) for v in local]))


def local_vertices(ob: BoxObstacle | PolygonObstacle) -> np.ndarray:
    """Vertices in the obstacle's body frame (centred at (x, y), angle 0), CCW."""
    world = ob.vertices()
    c, s = math.cos(ob.angle), math.sin(ob.angle)
    d = world - np.array([ob.x, ob.y])
    return np.column_stack((c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]))


def floor_friction(
    space: pymunk.Space, ob: Shaped, dyn: Dynamics, body: pymunk.Body
) -> pymunk.Body:
    """A kinematic control body dragging ``body`` through joints of bounded force (friction)."""
    driven = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
    driven.position = body.position
    force = dyn.friction * dyn.mass * G
    pivot = pymunk.PivotJoint(driven, body, (0.0, 0.0), (0.0, 0.0))
    pivot.max_bias, pivot.max_force = 0.0, force
    gear = pymunk.GearJoint(driven, body, 0.0, 1.0)
    gear.max_bias, gear.max_force = 0.0, force * 0.5 * ob.bounding_radius
    space.add(driven, pivot, gear)
    return driven


def period_steps(period: float, h: float, where: str) -> int:
    """``period`` [s] in physics steps of ``h`` [s].

    >>> period_steps(0.05, 0.01, "x")
    5

    Raises:
        SpecError: one line unless ``period`` is a positive integer multiple of ``h``.
    """
    k = round(period / h) if math.isfinite(period) and period > 0.0 else 0
    if k < 1 or abs(k * h - period) > 1e-9 * period:
        raise SpecError(
            f"{where}: the external motion's period {period:g} s is not a positive integer "
            f"multiple of the physics step {h:g} s"
        )
    return k


class ExternalMovers:
    """A world's external movers and their driver.

    Args:
        driver: asked for the movers' velocities at each update.
        steps: the update period in physics steps.
        driven: the world's law-driven movers (rows of its ``next_pos`` and law parameters).
        movers: every moving obstacle of the world (rows 1.. of its state).
    """

    def __init__(
        self, driver: ExternalDriver, steps: int, driven: list[Mover], movers: list[Mover]
    ) -> None:
        self.driver, self.steps = driver, steps
        self.index = [j for j, m in enumerate(driven) if m.external]
        self.rows = np.array([1 + j for j, m in enumerate(movers) if m.external])
        self.laws: list[SegmentLaw] = [driven[j].law for j in self.index]  # type: ignore[misc]
        self._at = np.array(self.index, dtype=np.intp)  # rows of next_pos and params
        self._cells = np.ix_(self.rows, [0, 1, 3, 4])  # x, y, vx, vy of the state's rows
        others = [1 + j for j, m in enumerate(movers) if not m.external]
        self._other_cells = np.ix_(np.array(others, dtype=np.intp), [0, 1, 3, 4])
        self._segments = np.zeros((len(self.index), PARAMS))  # the new segments' parameters

    @classmethod
    def build(
        cls,
        spec: ScenarioSpec,
        h: float,
        driven: list[Mover],
        movers: list[Mover],
        driver: ExternalDriver | None,
        scenario_rng: np.random.Generator | None,
    ) -> ExternalMovers:
        """Check the period (one for all, a multiple of the step ``h`` [s]) and get the driver.

        Without ``driver``, ``navsim.crowds.make_driver(spec, rng)`` makes it, ``rng`` the
        first child spawned from ``scenario_rng`` (or a generator of seed 0 without it).

        Raises:
            SpecError: one line for a bad or mixed period, or a driver of another period.
        """
        ext = [
            ob for ob in spec.obstacles if isinstance(getattr(ob, "motion", None), ExternalMotion)
        ]
        period = ext[0].motion.period
        for ob in ext:
            if ob.motion.period != period:
                raise SpecError(
                    f"obstacle {ob.id!r}: every external motion needs the same period "
                    f"({ob.motion.period:g} s here, {period:g} s for {ext[0].id!r})"
                )
        steps = period_steps(period, h, f"obstacle {ext[0].id!r}")
        if driver is None:
            # lazy: navsim.crowds imports navground (about a second), only worlds with
            # external movers need it
            from navsim.crowds import make_driver

            rng = np.random.default_rng(0) if scenario_rng is None else scenario_rng.spawn(1)[0]
            driver = make_driver(spec, rng)
        if period_steps(driver.period, h, "the external driver") != steps:
            raise SpecError(
                f"the external driver's period {driver.period:g} s differs from the external "
                f"motions' {period:g} s"
            )
        return cls(driver, steps, driven, movers)

    def update(
        self, t: float, state: np.ndarray, next_pos: np.ndarray, params: np.ndarray | None
    ) -> None:
        """Ask the driver at time ``t`` [s] and start every mover's new segment.

        The driver is given the external movers' states, the robot's and those of every
        other moving obstacle (``ExternalDriver.update``).

        Args:
            t: the time of the update [s].
            state: the world's state (robot row 0, movers after).
            next_pos: each law's position at this step (where the new segments start).
            params: the compiled path's law parameters (rows of ``next_pos``), or None.

        Raises:
            ValueError: when the driver returns other than (n, 2) finite velocities.
        """
        states = state[self._cells]  # a fresh array
        x, y, a, vx, vy = state[0, :5].tolist()
        robot = np.array([x, y, (a + math.pi) % TWO_PI - math.pi, vx, vy])
        n = len(self.index)
        others = state[self._other_cells]  # the other moving obstacles, (0, 4) if none
        vel = np.asarray(self.driver.update(t, states, robot, others), dtype=float)
        if vel.shape != (n, 2) or not np.isfinite(vel).all():
            raise ValueError(
                f"the external driver returned {vel.shape} velocities at t = {t:g} s, "
                f"expected ({n}, 2) finite values [m/s]"
            )
        seg = self._segments  # every segment at once: x_u, y_u, vx, vy, t_u (zeros after)
        seg[:, :2] = next_pos[self._at]  # where the last segments arrived (exact)
        seg[:, 2:4] = vel
        seg[:, 4] = t
        hold_all(self.laws, seg)  # the readable path's laws
        if params is not None:
            params[self._at] = seg  # the compiled path's rows: the same floats
