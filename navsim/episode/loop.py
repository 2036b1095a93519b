"""The step-wise :class:`Episode`: a scenario's world advanced one control period at a time.

One control step at time t: observe (scan and discs measured now), check termination
(:mod:`navsim.episode.termination`), ask the controller, saturate its command (paper eqs.
10-11), record the row (:mod:`navsim.episode.recorder`), then run ``physics_substeps`` pymunk
steps. A controller that raises, or returns a non-finite or malformed command, ends the episode
as :attr:`Outcome.ERROR` with its message kept; everything recorded until then is kept too.

Where nothing must look inside a period (no observer, no physics record, no stop on contact,
the time limit's clock running), everything after the controller's answer is one compiled
call, :func:`navsim.episode._kernel.control_period`, whose readable twin is the Python period
here (:attr:`Episode.compiled_period` switches it off); both share the episode's state array
(:mod:`navsim.episode.state`).
"""

from __future__ import annotations

import math
import time as _time
from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from navsim.control import NO_DIAGNOSTICS, Command, Observation, OverlayHook
from navsim.episode import state as S
from navsim.episode.observe import snapshot
from navsim.episode.recorder import Recorder
from navsim.episode.termination import (
    Progress,
    check_termination,
    start_progress,
    timer_started,
)
from navsim.robot import Applied, limit_acceleration, saturate
from navsim.sampling import episode_streams, resolve
from navsim.scenario import check_scenario, load_scenario
from navsim.specs import ScenarioSpec
from navsim.trajectory import ContactEvent, EpisodeResult, Outcome
from navsim.world import World

_NAN = math.nan


class Episode:
    """A scenario being run step by step (used by :func:`run_episode` and the Gym env).

    Args:
        scenario: a spec, or a name/path for :func:`navsim.load_scenario`.
        seed: the episode seed (scenario randomness, sensor noise, controller seed).
        record_physics: also record robot and moving-obstacle poses at every physics step.
        observer: optional watcher (``wants``/``on_snapshot``, optional ``on_start`` and
            ``on_finish``).
        controller_name, controller_version, params: recorded in the result.
        controller: the controller object, if any (used only for overlays).
    """

    #: False runs every period in Python (the compiled period's readable twin; tests).
    compiled_period: ClassVar[bool] = True

    def __init__(
        self,
        scenario: ScenarioSpec | str,
        *,
        seed: int = 0,
        record_physics: bool = False,
        observer: Any = None,
        controller_name: str = "",
        controller_version: str = "",
        params: Mapping[str, Any] | None = None,
        controller: Any = None,
    ) -> None:
        spec = load_scenario(scenario)
        if isinstance(scenario, ScenarioSpec):  # files and names were checked when parsed
            check_scenario(spec)
        self.scenario_ref = (
            scenario if isinstance(scenario, str) else str(getattr(scenario, "name", ""))
        )
        scen_rng, sensor_rng, self.controller_seed = episode_streams(seed)
        self.seed = int(seed)
        self.scenario = resolve(spec, scen_rng)
        self.world = World.build(self.scenario, sensor_rng, scenario_rng=scen_rng)
        self.controller_name = controller_name
        self.controller_version = controller_version
        self.params = dict(params or {})
        self.controller = controller
        self._overlay = OverlayHook(controller)  # logs a failing overlay() once per episode
        self.observer = observer
        self.record_physics = record_physics
        lim = self.scenario.limits
        self._limits = lim
        self._goal = self.scenario.goal
        self._robot = self.scenario.robot
        # the compiled period may run (when the time limit's clock runs; see step_vw)
        self._compilable = self.compiled_period and not (
            record_physics or observer is not None or lim.stop_on_contact
        )
        self._kernel: Any = None
        self._call: Any = None  # the kernel's overload for step_vw's arguments, once known
        progress = start_progress(self.scenario.start, self._goal, lim)
        self._periods = S.PeriodState(self._robot, self._goal, lim, progress)
        self.progress = progress  # sets _timing and _compiled
        self._accel_limited = (
            self._robot.max_accel is not None or self._robot.max_yaw_accel is not None
        )
        self._half_wheel_base = 0.5 * self._robot.wheel_base  # [m]
        periods = lim.max_time / lim.control_dt + 2 if lim.max_time < 1e5 else 64
        self.recorder = Recorder(
            [m.id for m in self.world.movers],
            self.world.mover_state.shape[1],
            capacity=min(int(periods), 4096),
            beams=0 if self.world.sensor is None else len(self.world.sensor.angles),
        )
        self._last_obs: Observation | None = None
        self._observed = -1  # the step count of the last observation
        self._last_min = _NAN  # its shortest reading [m]
        self._pending: tuple[Outcome, str] | None = None
        self.outcome: Outcome | None = None
        self._reason = ""
        self._result: EpisodeResult | None = None
        self._t_wall = _time.perf_counter()
        if record_physics:
            self._record_physics()
        if observer is not None and hasattr(observer, "on_start"):
            observer.on_start(self)
        self._offer_snapshot()

    # ------------------------------------------------------------------ properties
    @property
    def progress(self) -> Progress:
        """What the termination rule remembers."""
        return self._periods.progress

    @progress.setter
    def progress(self, p: Progress) -> None:
        self._periods.progress = p
        self._timing = p.timer_start is not None  # read at every physics step: a plain bool
        self._compiled = self._compilable and self._timing

    @property
    def applied(self) -> Applied:
        """The command applied in the last period (zero before the first)."""
        return self._periods.applied

    def state_array(self) -> np.ndarray:
        """The state array for a compiled period, up to date (see :class:`~.state.PeriodState`)."""
        return self._periods.for_kernel()

    @property
    def time(self) -> float:
        """Simulated time [s]."""
        return self.world.time

    @property
    def timer_start(self) -> float | None:
        """When the time limit's clock started [s] (None: the robot has not moved enough yet)."""
        return self.progress.timer_start

    @property
    def done(self) -> bool:
        """True once an outcome is known."""
        return self.outcome is not None

    @property
    def contacts(self) -> tuple[ContactEvent, ...]:
        """Robot contacts so far (open ones with t_end NaN)."""
        return self.world.all_contacts()

    # ------------------------------------------------------------------ loop pieces
    def observe(self) -> Observation:
        """Measure the observation at the current state."""
        world = self.world
        obs = world.observe()
        self._last_obs = obs
        self._observed = world.steps
        self._last_min = _NAN if obs.scan is None else world.sensor.last_min  # type: ignore[union-attr]
        return obs

    def check(self) -> Outcome | None:
        """Termination before acting: collision (stop_on_contact), goal, timeout, stuck."""
        if self.outcome is not None:
            return self.outcome
        if self._pending is not None:
            return self.end(*self._pending)
        world, periods = self.world, self._periods
        t = world.steps * world.h  # self.time
        last = self._last_obs
        pose = last.pose if last is not None and last.time == t else world.robot_pose()
        # the rule never starts the clock, so the progress goes straight to its keeper
        periods.progress, ended = check_termination(
            periods.progress, self._limits, self._goal, t, pose
        )
        return None if ended is None else self.end(*ended)

    def step(self, command: Command, act_time: float = 0.0) -> Outcome | None:
        """Apply ``command`` for one control period; returns an outcome if the episode ended.

        The command must be finite (checked by :func:`run_episode`; here it is trusted).
        """
        return self.step_vw(float(command.v), float(command.w), act_time, command.diagnostics)

    def step_vw(
        self,
        v: float,
        w: float,
        act_time: float = 0.0,
        diagnostics: Mapping[str, float] = NO_DIAGNOSTICS,
    ) -> Outcome | None:
        """:meth:`step` for the command (``v`` [m/s], ``w`` [rad/s]), without a Command object."""
        if self.outcome is not None:
            raise RuntimeError("the episode is over")
        world = self.world
        lim = self._limits
        if self._compiled and self._observed == world.steps and self._compiled_step(v, w, act_time):
            self.recorder.written(diagnostics)  # the row the kernel wrote
            return None
        robot = self._robot
        applied = saturate(robot, v, w)  # eqs. 10-11, then the rate limits
        if self._accel_limited:
            applied = limit_acceleration(robot, self.applied, applied, lim.control_dt)
        self._periods.applied = applied
        self._record_control(v, w, diagnostics, applied, act_time)
        if not (  # nothing must look at every physics step: the compiled loop runs
            not self._timing
            or self.record_physics
            or self.observer is not None
            or lim.stop_on_contact
        ):
            world.advance(applied.v, applied.w, lim.physics_substeps)
            return None
        for _ in range(lim.physics_substeps):
            world.step_physics(applied.v, applied.w)
            if self._after_physics_step():
                return self.check()
        return None

    def _compiled_step(self, v: float, w: float, act_time: float) -> bool:
        """The period through the kernel, if the world can run it in one call (True if it did).

        The termination rule is left to :meth:`check`, as after a Python period (``rule``
        False), so a caller that steps without checking gets the same episode either way.
        """
        world, rec = self.world, self.recorder
        if rec.rows >= rec.room:
            rec.make_room()
        extra = (act_time, self._last_min, self._periods.for_kernel(False), rec.descriptor,
                 rec.rows, False)  # fmt: skip
        call = self._call or self.kernel()
        n = self._limits.physics_substeps
        if world.advance_compiled(call, v, w, n, extra) is None:
            return False
        if self._call is None:  # from the next period on, without the dispatcher's checks
            from navsim.episode._kernel import entry_point  # lazy: numba only when needed

            like = (n, 0, world.h, float(v), float(w), world.compiled().descriptor, True)
            self._call = entry_point(call, (*like, np.empty(0), *extra))
        return True

    def kernel(self) -> Any:
        """:func:`navsim.episode._kernel.control_period` (imported, so compiled, on first use)."""
        if self._kernel is None:
            from navsim.episode._kernel import control_period  # lazy: numba only when needed

            self._kernel = control_period
        return self._kernel

    def compiled_loop_ready(self) -> bool:
        """True when the rest of the episode can run as compiled periods with no Python between.

        The compiled period may run (see :meth:`step_vw`) and the world can run every period
        as one call (:meth:`navsim.world.World.periods_compilable`); once true, true to the end.
        """
        return (
            self._compiled
            and self.outcome is None
            and self._pending is None
            and self.world.periods_compilable(self._limits.physics_substeps)
        )

    def observed(self, obs: Observation, last_min: float) -> None:
        """Take ``obs`` (shortest reading ``last_min`` [m], NaN: none) as observed now."""
        self._last_obs = obs
        self._observed = self.world.steps
        self._last_min = last_min

    def _after_physics_step(self) -> bool:
        """Timer start, physics record, snapshot, contact stop; True when a contact ends it."""
        world = self.world
        if not self._timing:
            p = world.robot.body.position
            if timer_started(self._limits, self.scenario.start, p.x, p.y):
                self.progress = Progress(
                    self.progress.best_distance, self.progress.best_time, world.time
                )
        if self.record_physics:
            self._record_physics()
        if self.observer is not None:
            self._offer_snapshot()
        if self._limits.stop_on_contact and (world.open_contacts or world.contacts):
            c = world.all_contacts()[0]
            self._pending = (
                Outcome.COLLISION,
                f"contact with {c.obstacle_id!r} at t={c.t_begin:.3f} s",
            )
            return True
        return False

    # ------------------------------------------------------------------ recording
    def _record_control(
        self,
        v_cmd: float,
        w_cmd: float,
        diagnostics: Mapping[str, float],
        applied: Applied,
        act_time: float,
    ) -> None:
        world = self.world
        if self._observed == world.steps:
            pose, shortest = self._last_obs.pose, self._last_min  # type: ignore[union-attr]
        else:  # stepped without observing: the pose now, no reading
            pose, shortest = world.robot_pose(), _NAN
        t = world.steps * world.h  # self.time
        half_l = self._half_wheel_base
        self.recorder.control_row(
            (t, pose.x, pose.y, pose.theta, v_cmd, w_cmd, applied.v, applied.w,
             v_cmd + half_l * w_cmd, v_cmd - half_l * w_cmd, applied.vr, applied.vl, act_time,
             shortest),
            diagnostics,
        )  # fmt: skip
        if world.movers:
            world.read_state()  # (read already at the end of the last period)
            self.recorder.obstacles(t, world.mover_state)

    def _record_physics(self) -> None:
        w = self.world
        state = w.read_state()
        self.recorder.physics(w.time, state[0, :3].tolist(), state[1:])

    def _offer_snapshot(self, final: bool = False) -> None:
        obs = self.observer
        if obs is not None and (final or obs.wants(self.time)):
            obs.on_snapshot(snapshot(self.world, self.scenario, self._last_obs, self.applied,
                                     tuple(self._overlay()), self.outcome))  # fmt: skip

    def end(self, outcome: Outcome, reason: str) -> Outcome:
        """End the episode with ``outcome`` for ``reason`` (as :meth:`check` does)."""
        self.outcome = outcome
        self._reason = reason
        return outcome

    def finish(
        self, outcome: Outcome | None = None, reason: str = "", error: str | None = None
    ) -> EpisodeResult:
        """Close the episode and build its :class:`EpisodeResult` (idempotent)."""
        if self._result is not None:
            return self._result
        if outcome is not None and self.outcome is None:
            self.end(outcome, reason)
        if self.outcome is None:
            self.end(Outcome.ERROR, reason or "episode finished before an outcome")
        self._record_final_state()
        rec = self.recorder
        physics = phys_obst = None
        if self.record_physics:
            physics, phys_obst = rec.physics_tables()
        timer_start = self.progress.timer_start
        self._result = EpisodeResult(
            scenario=self.scenario,
            controller=self.controller_name,
            controller_version=self.controller_version,
            params=self.params,
            seed=self.seed,
            outcome=self.outcome,  # type: ignore[arg-type]
            reason=self._reason,
            time=self.time,
            trajectory=rec.trajectory(),
            obstacles=rec.obstacle_table(),
            contacts=self.world.all_contacts(),
            wall_time=_time.perf_counter() - self._t_wall,
            timer_start=timer_start if timer_start is not None else _NAN,
            physics=physics,
            physics_obstacles=phys_obst,
            error=error,
            scenario_ref=self.scenario_ref,
        )
        if self.observer is not None:
            self._offer_snapshot(final=True)
            if hasattr(self.observer, "on_finish"):
                self.observer.on_finish(self._result)
        return self._result

    def _record_final_state(self) -> None:
        """The last row: the end state with NaN commands (and the moving obstacles then)."""
        t = self.time
        pose = self.world.robot_pose()
        a = self.applied
        seen = self._observed == self.world.steps
        self.recorder.control_row(
            (t, pose.x, pose.y, pose.theta, _NAN, _NAN, a.v, a.w, _NAN, _NAN, a.vr, a.vl, _NAN,
             self._last_min if seen else _NAN),
            NO_DIAGNOSTICS,
        )  # fmt: skip
        self.recorder.obstacles(t, self.world.read_state()[1:])
