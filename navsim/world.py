"""The simulated world: a pymunk space with the robot, obstacles, sensors and the contact log.

Top-down, no gravity, SI units. Reproducibility: the baseline solver on one thread, shapes
inserted in a canonical order (robot, then obstacles in scenario order, then the arena), and
every moving obstacle driven by an exact motion law (:mod:`navsim.motion`). Robot contacts are
recorded by :class:`navsim.contacts.ContactLog`: begin/end time, obstacle id, point, normal,
maximum penetration and total impulse. Obstacle-obstacle contacts are not recorded.

Stepping: :meth:`World.advance` runs a control period's physics steps in one compiled call
(:mod:`navsim._physkernel`: every law evaluated, written to pymunk and the robot driven at
each step, then ``cpSpaceStep``); :meth:`World.step_physics` is the same step in Python, its
readable twin, used for the first step (pymunk's public ``Space.step``), whenever something
watches every step, and without pymunk 7's private binding. :meth:`World.read_state` reads
the robot and the moving obstacles in one compiled call.

External movers (:class:`navsim.specs.obstacles.ExternalMotion`): discs whose velocity an
:class:`navsim.motion.ExternalDriver` computes at t = 0 and every driver period after; both
stepping paths ask it at the same steps (a compiled call stops at each update) and hold
each velocity as a :class:`navsim.motion.SegmentLaw`, so the two paths stay bitwise equal.
"""

from __future__ import annotations

import math
import sys
from typing import Any

import numpy as np
import pymunk

from navsim import _pymunk as pm
from navsim.contacts import ContactLog, OpenContact
from navsim.control import Observation, RangeScan, frozen_instance
from navsim.geometry import TWO_PI, Pose, wrap_angle
from navsim.motion import ExternalDriver
from navsim.movers import ExternalMovers, Mover
from navsim.obstacles import CT_OBSTACLE, Scene
from navsim.robot import CT_ROBOT, DiffDriveRobot
from navsim.sensors import DiscDetector, RangeSensor, SceneGeometry
from navsim.specs import ScenarioSpec, arena_walls
from navsim.stepping import NO_FLOATS, CompiledWorld, kernel
from navsim.trajectory import ContactEvent

_STALE: tuple[int, np.ndarray, float] = (-1, NO_FLOATS, math.nan)  # no compiled scan to read
_new = object.__new__  # as navsim.control.frozen_instance


class World:
    """Owns the pymunk space and everything in it. Build with :meth:`World.build`."""

    # Step through the private binding and the compiled kernels (tests compare with False:
    # pymunk's public Space.step and the Python twin at every step).
    fast_step = True

    def __init__(
        self,
        spec: ScenarioSpec,
        sensor_rng: np.random.Generator,
        driver: ExternalDriver | None = None,
        scenario_rng: np.random.Generator | None = None,
    ) -> None:
        if not spec.is_concrete:
            raise ValueError("World needs a concrete scenario: call navsim.sampling.resolve first")
        self.spec = spec
        self.h = spec.limits.physics_dt
        self.steps = 0
        space = pymunk.Space()
        space.gravity = (0.0, 0.0)
        space.iterations = spec.physics.iterations
        space.collision_slop = spec.physics.collision_slop
        space.solver_mode = pymunk.SolverMode.BASELINE
        space.threads = 1
        self.space = space
        self.robot = DiffDriveRobot(spec.robot, spec.start.pose, space)
        self.geometry = SceneGeometry()
        self.shape_ids: dict[pymunk.Shape, str] = {}
        self.movers: list[Mover] = []
        scene = Scene(space, self.geometry, self.shape_ids, self.movers)
        for ob in spec.obstacles:
            scene.add(ob)
        if spec.arena is not None and spec.arena.walls:
            for wall in arena_walls(spec.arena):
                scene.add(wall)
        self.geometry.freeze()
        self.sensor = RangeSensor(spec.sensor, sensor_rng) if spec.sensor is not None else None
        self.detector = None
        if spec.disc_detector is not None:
            default = spec.sensor.max_range if spec.sensor is not None else 0.0
            self.detector = DiscDetector(spec.disc_detector, default)
        self._t_next = 0.0
        self.log = ContactLog(self.shape_ids, self._now)
        self.log.attach(space, CT_ROBOT, CT_OBSTACLE)
        self.contacts: list[ContactEvent] = self.log.contacts
        self.open_contacts: dict[str, OpenContact] = self.log.open_contacts
        self._prime_movers()
        self._state_bodies = [self.robot.body] + [m.body for m in self.movers]
        self._state = np.zeros((len(self._state_bodies), 6))
        self._state_steps = -1  # the step count when _state was read
        self._robot_state, self.mover_state = self._state[0], self._state[1:]  # views
        self._compiled_world: CompiledWorld | None = None
        self._scanned: tuple[int, np.ndarray, float] = _STALE  # the last compiled scan
        self._moving_polygons = self.geometry.has_moving_polygons
        if self.movers:
            self.read_state()  # puts the moving shapes of the geometry at their start
        self._goal, self._tolerance = spec.goal.point, spec.goal.tolerance
        self._update_step = sys.maxsize  # the step count of the driver's next update
        self._external: ExternalMovers | None = None
        if any(m.external for m in self.movers):
            self._start_driver(driver, scenario_rng)

    @classmethod
    def build(
        cls,
        spec: ScenarioSpec,
        sensor_rng: np.random.Generator | None = None,
        *,
        driver: ExternalDriver | None = None,
        scenario_rng: np.random.Generator | None = None,
    ) -> World:
        """Build the world of a concrete scenario.

        Args:
            spec: the concrete scenario.
            sensor_rng: drives sensor noise (default: seed 0).
            driver: the external movers' driver; by default ``navsim.crowds.make_driver``
                makes it when the scenario has external movers (tests inject their own).
            scenario_rng: the episode's scenario stream; the default driver's generator is
                its first spawned child (``scenario_rng.spawn(1)[0]``: independent of the
                draws that resolved the scenario), or a generator of seed 0 without it.
        """
        rng = sensor_rng if sensor_rng is not None else np.random.default_rng(0)
        return cls(spec, rng, driver, scenario_rng)

    # ------------------------------------------------------------------ construction
    def _prime_movers(self) -> None:
        """Start every law at t = 0 with the velocity of its first step (for observers)."""
        self._driven = [m for m in self.movers if m.law is not None]
        self._next_pos = np.zeros((len(self._driven), 2))  # each law at the coming step
        for j, m in enumerate(self._driven):
            x, y = m.law(0.0)  # type: ignore[misc]
            nx, ny = m.law(self.h)  # type: ignore[misc]
            self._next_pos[j] = x, y
            m.driven.velocity = ((nx - x) / self.h, (ny - y) / self.h)

    # ------------------------------------------------------------------ external movers
    def _start_driver(
        self, driver: ExternalDriver | None, scenario_rng: np.random.Generator | None
    ) -> None:
        """Check the external movers' period, get their driver and ask it at t = 0."""
        ext = ExternalMovers.build(
            self.spec, self.h, self._driven, self.movers, driver, scenario_rng
        )
        self._external = ext
        self._update_step = 0
        self._update_external()
        h = self.h
        for j in ext.index:  # the first step's velocities, as _prime_movers gives
            m = self._driven[j]
            (x, y), (nx, ny) = m.law(0.0), m.law(h)  # type: ignore[misc]
            m.driven.velocity = ((nx - x) / h, (ny - y) / h)
        self._state_steps = -1

    def _update_external(self) -> None:
        """The driver's velocities at the current step, held from here (a new segment each)."""
        ext, c = self._external, self._compiled_world
        assert ext is not None
        params = None if c is None else c.params
        ext.update(self.steps * self.h, self.read_state(), self._next_pos, params)
        self._update_step = self.steps + ext.steps

    # ------------------------------------------------------------------ contacts
    def _now(self) -> float:
        """The time at the end of the physics step being solved [s] (for contact callbacks)."""
        if pm.FAST:  # Chipmunk counts the steps begun, compiled ones too
            return pm.timestamp(self.space) * self.h
        return self._t_next

    def all_contacts(self) -> tuple[ContactEvent, ...]:
        """Closed contacts, then the open ones (t_end NaN), in order of their begin time."""
        return self.log.all_contacts()

    # ------------------------------------------------------------------ stepping
    @property
    def time(self) -> float:
        """Simulated time [s]."""
        return self.steps * self.h

    def step_physics(self, v: float, w: float) -> None:
        """One physics step with the robot driven at (v, w): the readable twin of the kernel."""
        if self.steps == self._update_step:
            self._update_external()
        self.log.python_post_solve(True)
        h = self.h
        t_next = (self.steps + 1) * h
        nxt = self._next_pos
        for j, m in enumerate(self._driven):
            x, y = nxt[j].tolist()
            nx, ny = m.law(t_next)  # type: ignore[misc]
            if m.kinematic:
                m.body.position = (x, y)
            m.driven.velocity = ((nx - x) / h, (ny - y) / h)
            nxt[j] = nx, ny
        self.robot.drive(v, w, h)
        self._t_next = t_next
        if self.steps == 0 or not self.fast_step:
            self.space.step(h)  # the public step once: pymunk's own body checks
        else:
            # Space.step minus its bookkeeping for add/remove during a step and post-step
            # callbacks, which navsim never uses (tests compare both paths bitwise).
            pm.step(self.space, h)
        self.steps += 1

    def advance(self, v: float, w: float, n: int) -> None:
        """``n`` physics steps with the robot driven at (v, w) [m/s, rad/s], compiled.

        Equal, bitwise, to ``n`` calls of :meth:`step_physics` (which runs instead for the
        very first step, and for all of them without the private binding or ``fast_step``).
        A compiled call stops at each update of the external movers' driver.
        """
        compiled = self.fast_step and pm.FAST
        if compiled and self.steps and 0 < n <= self._update_step - self.steps:
            self._run_compiled(float(v), float(w), n, True)  # the common case
            return
        while n > 0 and (self.steps == 0 or not compiled):
            self.step_physics(v, w)
            n -= 1
        while n > 0:
            if self.steps == self._update_step:
                self._update_external()
            k = min(n, self._update_step - self.steps)
            self._run_compiled(float(v), float(w), k, k == n)
            n -= k

    def periods_compilable(self, n: int) -> bool:
        """True when every coming period of ``n`` steps can be one compiled call.

        That is: the private binding and ``fast_step``, the very first step done, no moving
        polygons to refresh between calls, and the external movers' driver (if any) asked only
        at period starts, by :meth:`update_movers` (its period a multiple of ``n`` steps). The
        loop of :func:`navsim.episode.run.run_episode` then calls the kernel itself.
        """
        ext = self._external
        return bool(
            self.fast_step
            and pm.FAST
            and self.steps
            and not self._moving_polygons
            and (ext is None or ext.steps % n == 0)
        )

    def update_movers(self) -> None:
        """Ask the external movers' driver now if its update is due (as :meth:`advance` does)."""
        if self.steps == self._update_step:
            self._update_external()

    def advance_compiled(self, period: Any, v: float, w: float, n: int, extra: tuple) -> Any:
        """:meth:`advance` through ``period``, if one compiled call can run the ``n`` steps now.

        ``period`` is a numba function that takes :func:`navsim._physkernel.period`'s
        arguments, then ``extra``, calls ``period`` with them (the robot driven at what it
        makes of (v, w)) and returns (its shortest reading, a result): the episode's compiled
        control period (:mod:`navsim.episode._kernel`); ``v`` and ``w`` are floats. Asks the
        external movers' driver first when its update is due. Returns that result, or None,
        having done nothing else, when the steps cannot run in one compiled call (no private
        binding or ``fast_step``, the very first step, another update on the way).
        """
        steps = self.steps
        if not (self.fast_step and pm.FAST and steps and n > 0):
            return None
        if steps == self._update_step:  # the driver first, as advance() asks it
            self._update_external()
        if n > self._update_step - steps:
            return None
        return self._call_compiled(period, v, w, n, True, extra)

    def _run_compiled(self, v: float, w: float, n: int, scan: bool) -> None:
        """``n`` compiled steps, then the state at their end (and its scan if ``scan``)."""
        if self._compiled_world is None:  # (a world without movers builds it only here)
            self.compiled()
        self._call_compiled(self._period_pair, v, w, n, scan, ())

    def _call_compiled(
        self, period: Any, v: float, w: float, n: int, scan: bool, extra: tuple
    ) -> Any:
        """One compiled call of ``period`` (returning (shortest reading, result)); the result."""
        log, c = self.log, self._compiled_world or self.compiled()
        descriptor = c.descriptor if log.arbiters is c.arbiters else c.period_descriptor(log)
        if log.python_post_solve_on and c.stepper.compiled_contacts:
            log.python_post_solve(False)  # the kernel adds the contact sums
        beams = c.beams if scan else 0
        steps = self.steps
        ranges = np.empty(beams) if beams else NO_FLOATS
        shortest, result = period(n, steps, self.h, v, w, descriptor, beams > 0, ranges, *extra)
        steps += n
        if beams:
            self._scanned = (steps, ranges, shortest)
        self.steps = self._state_steps = steps
        self._t_next = steps * self.h
        if self._moving_polygons:
            self.geometry.refresh_polygons(self._state)
        return result

    def compiled(self) -> CompiledWorld:
        """The compiled path's arrays (built on first use; pymunk 7's private binding only)."""
        if self._compiled_world is None:
            self._compiled_world = CompiledWorld(self.space, self.robot, self._driven,
                                                 self._next_pos, self._state_bodies, self._state,
                                                 self.geometry, self.sensor)  # fmt: skip
            self._period_pair = kernel().period_pair
        return self._compiled_world

    # ------------------------------------------------------------------ state
    def read_state(self) -> np.ndarray:
        """(x, y, angle, vx, vy, angular velocity) of the robot (row 0) and every moving obstacle.

        Rows 1.. follow :attr:`movers`; read once per step count, in one compiled call, which
        also puts the scene geometry's moving shapes there.
        """
        if self._state_steps != self.steps:
            state, g = self._state, self.geometry
            if pm.FAST:
                self.compiled().read()
                if g.has_moving_polygons:
                    g.refresh_polygons(state)
            else:
                for j, b in enumerate(self._state_bodies):
                    p, vel = b.position, b.velocity
                    state[j] = p.x, p.y, b.angle, vel.x, vel.y, b.angular_velocity
                g.refresh(state)
            self._state_steps = self.steps
        return self._state

    def observe(self) -> Observation:
        """The observation at the current state (scan measured now)."""
        steps = self.steps
        if self._state_steps != steps:
            self.read_state()
        sensor, scan, discs = self.sensor, None, None
        if sensor is not None and self._scanned[0] == steps:  # measured at the end of advance()
            _, ranges, shortest = self._scanned
            self._scanned = _STALE
            if self.detector is None:
                if ranges.flags.writeable:
                    ranges.setflags(write=False)
                return self.observation(ranges, shortest)
            scan = sensor.reading(ranges, shortest)
        x, y, a, vx, vy, w = self._robot_state.tolist()
        pose = frozen_instance(Pose, {"x": x, "y": y, "theta": (a + math.pi) % TWO_PI - math.pi})
        if sensor is not None and scan is None:
            scan = sensor.scan(self.geometry, pose)
        if self.detector is not None:
            discs = self.detector.detect(self.geometry, pose, self.mover_velocities())
        return frozen_instance(Observation, {
            "time": steps * self.h, "pose": pose, "v": vx * math.cos(a) + vy * math.sin(a),
            "w": w, "goal": self._goal, "goal_tolerance": self._tolerance, "scan": scan,
            "discs": discs,
        })  # fmt: skip

    def observation(self, ranges: np.ndarray | None, shortest: float) -> Observation:
        """The observation at the state read last, with a scan already measured there.

        For a world without a disc detector: ``ranges`` [m] is the read-only scan at that
        state, whose shortest reading is ``shortest`` [m] (None: a world without a range
        sensor). :meth:`observe` returns it after a compiled scan, and the compiled episode
        loop (:mod:`navsim.episode.run`) calls it direct, in place of observe's checks; the
        objects are built as :func:`navsim.control.frozen_instance` builds them, in one step
        each (Pose(x, y, wrap_angle(theta)), RangeSensor.reading's scan, Observation(...)).
        """
        x, y, a, vx, vy, w = self._robot_state.tolist()
        pose = _new(Pose)
        pose.__dict__.update({"x": x, "y": y, "theta": (a + math.pi) % TWO_PI - math.pi})
        scan = None
        if ranges is not None:
            sensor = self.sensor
            sensor.last_min = shortest  # type: ignore[union-attr]
            max_range, min_range, origin = sensor._fields  # type: ignore[union-attr]
            scan = _new(RangeScan)
            scan.__dict__.update({
                "angles": sensor.angles, "ranges": ranges, "max_range": max_range,  # type: ignore[union-attr]
                "min_range": min_range, "origin": origin,
            })  # fmt: skip
        obs = _new(Observation)
        obs.__dict__.update({
            "time": self.steps * self.h, "pose": pose, "v": vx * math.cos(a) + vy * math.sin(a),
            "w": w, "goal": self._goal, "goal_tolerance": self._tolerance, "scan": scan,
            "discs": None,
        })  # fmt: skip
        return obs

    def mover_velocities(self) -> dict[str, tuple[float, float]]:
        """Velocities [m/s] of the moving obstacles."""
        rows = self.read_state()[1:, 3:5].tolist()
        return {m.id: (vx, vy) for m, (vx, vy) in zip(self.movers, rows, strict=True)}

    def mover_states(self) -> list[tuple[str, float, float, float, float, float]]:
        """(id, x, y, theta, vx, vy) of every moving obstacle."""
        rows = self.read_state()[1:, :5].tolist()
        return [(m.id, *row) for m, row in zip(self.movers, rows, strict=True)]

    def robot_pose(self) -> Pose:
        """The robot's current pose."""
        x, y, a = self.read_state()[0, :3].tolist()
        return Pose(x, y, float(wrap_angle(a)))
