"""The compiled control period and the compiled loop equal their Python twins, bitwise.

:mod:`navsim.episode._kernel` restates the saturation (:func:`navsim.robot.saturate`,
:func:`navsim.robot.limit_acceleration`), the recorder's row and the termination rule
(:func:`navsim.episode.termination.termination_code`); each piece is compared with its
Python twin on random inputs, then whole episodes with ``Episode.compiled_period`` on (the
compiled period, and ``run_episode``'s compiled loop) and off (every period in Python).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import navsim
from navsim.control import Command, ControllerInfo
from navsim.episode import _kernel as K
from navsim.episode import state as S
from navsim.episode.loop import Episode
from navsim.episode.termination import Progress, start_progress, termination_code
from navsim.robot import Applied, limit_acceleration, saturate
from navsim.specs import Goal, Limits, RobotSpec, Start
from navsim.trajectory import Outcome
from navsim.world import World
from tests.navsim.core_helpers import Constant, scenario

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))

speeds = st.floats(-3.0, 3.0, allow_nan=False)
limits_ = st.floats(0.01, 2.0, allow_nan=False)


GOAL, LIMITS = Goal(1.0, 0.0), Limits()


def _state(robot: RobotSpec, goal: Goal = GOAL, lim: Limits = LIMITS) -> np.ndarray:
    return S.episode_state(robot, goal, lim)


@settings(max_examples=300, deadline=None)
@given(speeds, speeds, limits_, limits_, limits_, st.floats(0.01, 0.5))
def test_saturation_equals_robot_saturate(v, w, max_speed, max_yaw, max_wheel, base):
    robot = RobotSpec(
        max_speed=max_speed, max_yaw_rate=max_yaw, max_wheel_speed=max_wheel, wheel_base=base,
        nominal_speed=min(0.05, max_speed),
    )  # fmt: skip
    a = saturate(robot, v, w)
    assert K.saturate(_state(robot), v, w) == (a.v, a.w, a.vr, a.vl)


@settings(max_examples=300, deadline=None)
@given(speeds, speeds, speeds, speeds, st.floats(0.1, 5.0), st.floats(0.1, 10.0))
def test_acceleration_limit_equals_robot_limit_acceleration(pv, pw, v, w, accel, yaw_accel):
    robot = RobotSpec(max_accel=accel, max_yaw_accel=yaw_accel, max_speed=3.0, max_wheel_speed=9.0)
    lim = Limits(control_dt=0.05)
    prev = saturate(robot, pv, pw)
    target = saturate(robot, v, w)
    want = limit_acceleration(robot, prev, target, lim.control_dt)
    e = _state(robot, lim=lim)
    e[S.APPLIED_V : S.APPLIED_VL + 1] = prev.v, prev.w, prev.vr, prev.vl
    got = K.limit_acceleration(e, target.v, target.w, target.vr, target.vl)
    assert got == (want.v, want.w, want.vr, want.vl)


@settings(max_examples=400, deadline=None)
@given(
    st.floats(-2.0, 2.0), st.floats(-2.0, 2.0), st.floats(0.0, 20.0),
    st.floats(0.0, 3.0), st.floats(0.0, 20.0),
    st.one_of(st.none(), st.floats(0.0, 10.0)), st.one_of(st.none(), st.floats(0.5, 5.0)),
)  # fmt: skip
def test_termination_equals_termination_code(x, y, t, best_d, best_t, timer, stuck):
    goal = Goal(0.5, -0.25, tolerance=0.1)
    lim = Limits(max_time=15.0, stuck_time=stuck, stuck_progress=0.01)
    progress = Progress(best_d, best_t, timer)
    want_progress, want = termination_code(progress, lim, goal, t, x, y)
    e = _state(RobotSpec(), goal, lim)
    e[S.BEST_DISTANCE], e[S.BEST_TIME] = best_d, best_t
    e[S.TIMER_START] = math.nan if timer is None else timer
    assert K.terminate(e, t, x, y) == want
    assert (e[S.BEST_DISTANCE], e[S.BEST_TIME]) == (
        want_progress.best_distance,
        want_progress.best_time,
    )


def test_termination_codes_by_hand():
    goal, lim = Goal(1.0, 0.0, tolerance=0.1), Limits(max_time=5.0, stuck_time=2.0)
    p = start_progress(Start(0.0, 0.0), goal, lim)  # best distance 1 m at t = 0
    assert termination_code(p, lim, goal, 1.0, 0.95, 0.0)[1] == 1  # within tolerance: goal
    assert termination_code(p, lim, goal, 5.0, 0.5, 0.0)[1] == 2  # the time limit
    assert termination_code(p, lim, goal, 2.0, 0.0, 0.0)[1] == 4  # 2 s without progress
    moved, code = termination_code(p, lim, goal, 1.0, 0.5, 0.0)
    assert code == 0 and (moved.best_distance, moved.best_time) == (0.5, 1.0)
    waiting = Progress(1.0, 0.0, None)  # BARN's rule: the clock has not started
    assert termination_code(waiting, lim, goal, 5.0, 0.0, 0.0)[1] == 3


# ---------------------------------------------------------------------- whole episodes
class Scripted:
    """Turns, then reports diagnostics; optionally raises or returns NaN from ``fail_at`` [s]."""

    info = ControllerInfo("scripted", "1", "test")

    def __init__(self, fail: str = "", fail_at: float = 0.6) -> None:
        self.fail, self.fail_at = fail, fail_at

    def reset(self, *, robot: Any, seed: int) -> None:
        """Count the periods from 0."""
        self.k = -1

    def act(self, observation: Any) -> Command:
        """0.05 m/s with a yaw rate that follows the shortest reading."""
        self.k += 1
        t = observation.time
        if t >= self.fail_at and self.fail == "raise":
            raise RuntimeError("scripted failure")
        if t >= self.fail_at and self.fail == "nan":
            return Command(math.nan, 0.0)
        scan = observation.scan
        r = float(scan.ranges.min()) if scan is not None else 1.0
        diags = {"r": r} if self.k % 3 == 0 else {}
        return Command(0.05 + 0.02 * math.sin(3.0 * t), 2.0 * math.cos(t) - r, diags)


MOVERS = [
    {"type": "disc", "id": "c", "x": 0.3, "y": 0.1, "radius": 0.02,
     "motion": {"type": "constant", "velocity": [-0.01, 0.0]}},
    {"type": "disc", "id": "s", "x": 0.2, "y": -0.1, "radius": 0.02,
     "motion": {"type": "sinusoid", "amplitude": 0.05, "period": 4.0, "direction_deg": 90}},
    {"type": "disc", "id": "p", "x": 0.1, "y": 0.15, "radius": 0.02,
     "motion": {"type": "patrol", "waypoints": [[0.25, 0.15]], "speed": 0.03,
                "mode": "pingpong"}},
    {"type": "disc", "id": "w", "x": 0.15, "y": 0.0, "radius": 0.03},
    {"type": "box", "id": "b", "x": 0.35, "y": -0.05, "length": 0.05, "width": 0.03},
]  # fmt: skip


def _scene(**overrides: Any) -> navsim.ScenarioSpec:
    raw: dict[str, Any] = {
        "obstacles": MOVERS,
        "sensor": {"beams": 36, "max_range": 0.2},
        "goal": {"x": 0.5, "y": 0.0, "tolerance": 0.02},
        "limits": {"max_time": 8.0, "stuck_time": 3.0},
    }
    raw.update(overrides)
    return scenario(**raw)


SCENES = {
    "movers": lambda: _scene(),
    "accel-limited": lambda: _scene(robot={"max_accel": 0.2, "max_yaw_accel": 3.0}),
    "noisy scan": lambda: _scene(sensor={"beams": 36, "max_range": 0.2, "noise_std": 0.002}),
    "discs, no scan": lambda: _scene(sensor=None, disc_detector={}),
    "moving box": lambda: _scene(
        obstacles=[
            *MOVERS,
            {
                "type": "box",
                "id": "mb",
                "x": 0.25,
                "y": 0.12,
                "length": 0.04,
                "width": 0.02,
                "angle_deg": 30,
                "motion": {"type": "constant", "velocity": [0.0, -0.01]},
            },
        ]
    ),
    "crowd": lambda: "crowd",
    "paper-dynamic": lambda: "paper-dynamic",
}


def _episode(spec: Any, controller: Any, compiled: bool, **kw: Any) -> navsim.EpisodeResult:
    old = Episode.compiled_period
    Episode.compiled_period = compiled
    try:
        return navsim.run_episode(spec, controller, seed=3, **kw)
    finally:
        Episode.compiled_period = old


def _assert_same(a: navsim.EpisodeResult, b: navsim.EpisodeResult) -> None:
    from compare_runs import frames_equal

    assert (a.outcome, a.reason, a.time, a.contacts) == (b.outcome, b.reason, b.time, b.contacts)
    assert frames_equal(a.trajectory, b.trajectory, "trajectory") == []
    assert frames_equal(a.obstacles, b.obstacles, "obstacles") == []


@pytest.mark.parametrize("scene", sorted(SCENES))
@pytest.mark.parametrize("controller", ["scripted", "dwa"])
def test_episodes_equal_with_the_compiled_period_off(scene, controller):
    spec = SCENES[scene]()
    make = (lambda: Scripted()) if controller == "scripted" else (lambda: controller)
    if scene == "discs, no scan" and controller == "dwa":
        pytest.skip("dwa reads a scan")
    compiled, python = _episode(spec, make(), True), _episode(spec, make(), False)
    _assert_same(compiled, python)
    assert len(compiled.trajectory) > 20


@pytest.mark.parametrize("fail", ["raise", "nan"])
def test_a_failing_controller_keeps_the_same_rows(fail):
    a, b = (_episode(_scene(), Scripted(fail), c) for c in (True, False))
    _assert_same(a, b)
    assert a.outcome is Outcome.ERROR
    assert len(a.trajectory) == round(0.6 / 0.05) + 1  # the rows before, then the end state


def test_diagnostics_are_recorded_at_their_rows():
    result = _episode(_scene(), Scripted(), True)
    diag = result.trajectory["diag.r"]
    rows = np.flatnonzero(diag.notna().to_numpy())
    assert rows.tolist() == list(range(0, len(result.trajectory) - 1, 3))
    assert (diag.iloc[rows] == result.trajectory["min_range"].iloc[rows]).all()


def test_a_long_episode_grows_the_recorder():
    spec = scenario(limits={"max_time": 260.0, "stuck_time": None})  # 5,200 periods > 4,096
    a, b = (_episode(spec, Constant(0.01, 0.3), c) for c in (True, False))
    _assert_same(a, b)
    assert len(a.trajectory) == 5201
    assert a.trajectory["t"].iloc[-1] == pytest.approx(260.0)


def test_the_rows_record_the_saturated_command_by_hand():
    spec = scenario(robot={"max_wheel_speed": 0.1, "wheel_base": 0.05})
    traj = _episode(spec, Constant(0.2, 1.0), True).trajectory
    # |V_R| = 0.2 + 0.025 = 0.225 exceeds 0.1: both scaled by 0.1 / 0.225
    s = 0.1 / 0.225
    row = traj.iloc[10]
    assert (row.v_cmd, row.w_cmd) == (0.2, 1.0)
    assert (row.vr_cmd, row.vl_cmd) == (0.2 + 0.025 * 1.0, 0.2 - 0.025 * 1.0)
    assert row.v == pytest.approx(0.2 * s, rel=1e-15) and row.w == pytest.approx(s, rel=1e-15)
    assert row.vr == pytest.approx(0.1, rel=1e-15)
    assert row.vl == pytest.approx(0.175 * s, rel=1e-14)


def test_stepping_without_observing_records_the_pose_now():
    for compiled in (True, False):
        old = Episode.compiled_period
        Episode.compiled_period = compiled
        try:
            ep = Episode(scenario(), seed=0)
            ep.observe()
            ep.step_vw(0.1, 0.0)  # observed: the row has the scan's shortest reading
            ep.step_vw(0.1, 0.0)  # not observed: the pose now, no reading
            result = ep.finish(Outcome.TIMEOUT, "test")
        finally:
            Episode.compiled_period = old
        traj = result.trajectory
        assert traj["min_range"].iloc[0] == 0.1  # free space: the sensor's range
        assert np.isnan(traj["min_range"].iloc[1])
        assert traj["x"].iloc[1] == pytest.approx(0.1 * 0.05 * 4 / 5, abs=1e-4)


def test_the_applied_command_and_the_progress_after_a_period():
    ep = Episode(scenario(goal={"x": 1.0, "y": 0.0}), seed=0)
    ep.observe()
    ep.check()
    ep.step_vw(0.1, 0.5)
    assert ep.applied == Applied(0.1, 0.5, 0.1 + 0.5 * 0.053 / 2, 0.1 - 0.5 * 0.053 / 2)
    assert ep.progress == Progress(1.0, 0.0, 0.0)
    assert ep.state_array().shape == (S.SLOTS,)


def test_run_episode_hands_the_episode_to_the_compiled_loop(monkeypatch):
    from navsim.episode import run

    calls = []
    real = run._compiled_loop
    monkeypatch.setattr(run, "_compiled_loop", lambda *a: calls.append(a[0].time) or real(*a))
    _episode(_scene(), Scripted(), True)
    assert calls == [0.05]  # after the first period, whose first step is pymunk's public one
    _episode(_scene(), Scripted(), False)
    assert calls == [0.05]


def _stepwise(spec: Any, compiled: bool, check: bool = True) -> tuple[navsim.EpisodeResult, int]:
    """An episode driven as the Gym env drives it (observe, check, step_vw); kernel periods."""
    old = Episode.compiled_period
    Episode.compiled_period = compiled
    calls = []
    try:
        ep, ctrl = Episode(spec, seed=1), Scripted()
        real = ep.world.advance_compiled
        ep.world.advance_compiled = lambda *a: calls.append(1) or real(*a)
        ctrl.reset(robot=None, seed=0)
        for _ in range(400):  # (8 s at most)
            obs = ep.observe()
            if check and ep.check() is not None:
                break
            cmd = ctrl.act(obs)
            if ep.step_vw(cmd.v, cmd.w, 0.0, cmd.diagnostics) is not None:
                break
        return ep.finish(Outcome.TIMEOUT, "test"), len(calls)
    finally:
        Episode.compiled_period = old


@pytest.mark.parametrize("check", [True, False])
def test_the_step_wise_episode_uses_the_compiled_period(check):
    # without check() the episode never ends by the rule, with either period
    (a, periods), (b, none) = _stepwise(_scene(), True, check), _stepwise(_scene(), False, check)
    _assert_same(a, b)
    assert periods > 100 and none == 0


def test_the_compiled_loop_checks_the_state_it_starts_from():
    # 8 mm in the first period (the actuation delay eats one step in five): within 12.5 mm of
    # the goal at t = 0.05 s, the state the compiled loop starts from
    spec = scenario(goal={"x": 0.02, "y": 0.0, "tolerance": 0.0125})
    for compiled in (True, False):
        result = _episode(spec, Constant(0.2, 0.0), compiled)
        assert (result.outcome, result.time) == (Outcome.GOAL, 0.05)


class Keeper(Scripted):
    """Scripted, keeping every scan it was given and a copy made when it was given."""

    def reset(self, *, robot: Any, seed: int) -> None:
        """Start with no scans."""
        super().reset(robot=robot, seed=seed)
        self.kept: list[tuple[np.ndarray, np.ndarray]] = []

    def act(self, observation: Any) -> Command:
        """Keep the scan, then act as Scripted."""
        r = observation.scan.ranges
        self.kept.append((r, r.copy()))
        return super().act(observation)


def test_kept_scans_are_read_only_and_never_overwritten():
    runs = []
    for compiled in (True, False):
        ctrl = Keeper()
        _episode(_scene(limits={"max_time": 260.0, "stuck_time": None}), ctrl, compiled)
        runs.append(ctrl.kept)
    compiled, python = runs
    assert len(compiled) == len(python) > 4096  # the recorder grew on the way
    for (kept, copy), (_, python_copy) in zip(compiled, python, strict=True):
        assert not kept.flags.writeable
        assert np.array_equal(kept, copy) and np.array_equal(copy, python_copy)
    with pytest.raises(ValueError):
        compiled[0][0][0] = 1.0


def test_the_compiled_loop_calls_the_kernel_s_overload_direct():
    from navsim.episode.run import _NO_FLOATS, _entry_point

    _episode(_scene(), Scripted(), True)  # compiles (or loads) the overload
    ep = Episode(_scene(), seed=0)
    d, rd = ep.world.compiled().descriptor, ep.recorder.descriptor
    args = (5, 5, 0.01, 0.05, 0.0, d, True, _NO_FLOATS, 0.0, 0.1, ep.state_array(), rd, 0, True)
    assert _entry_point(ep, args) is not ep.kernel()
    other = (*args[:-2], 0.5, True)  # a float row index: no such overload, the dispatcher
    assert K.entry_point(ep.kernel(), other) is ep.kernel()


CROWD = Path(__file__).resolve().parents[2] / "benchmarks/suites/scenarios/crowd-circle-5.yaml"


@pytest.mark.parametrize("controller", ["go-to-goal", "vfh"])
def test_crowd_episodes_equal_with_the_compiled_period_off(controller, monkeypatch):
    pytest.importorskip("navground.sim")
    from navsim.episode import run

    spec = navsim.load_scenario(str(CROWD))
    loops = []
    real = run._compiled_loop
    monkeypatch.setattr(run, "_compiled_loop", lambda *a: loops.append(1) or real(*a))
    compiled, python = _episode(spec, controller, True), _episode(spec, controller, False)
    _assert_same(compiled, python)
    assert loops == [1]  # the driver's updates at period starts: the compiled loop ran


class Mixed(Scripted):
    """Scripted, but every third command is not plain (numpy floats, an int yaw rate)."""

    def act(self, observation: Any) -> Command:
        """Scripted's command, every third one with other number types."""
        cmd = super().act(observation)
        if self.k % 3 == 1:
            return Command(np.float64(cmd.v), int(round(cmd.w)), cmd.diagnostics)
        return cmd


def test_commands_that_are_not_plain_mix_with_compiled_periods():
    spec = _scene(limits={"max_time": 20.0, "stuck_time": 1.0, "stuck_progress": 0.01})
    a, b = (_episode(spec, Mixed(), c) for c in (True, False))
    _assert_same(a, b)
    assert a.outcome is Outcome.STUCK  # the stuck rule's progress crossed both paths


def test_the_scan_blocks_are_replaced_not_refilled():
    from navsim.episode.recorder import SCAN_BLOCK, Recorder

    rec = Recorder(capacity=8, beams=3)
    first = rec.scans
    for _ in range(SCAN_BLOCK + 1):  # Python periods up to past the first block
        rec.control_row((0.0,) * 14, {})
    assert rec.rows >= rec.room  # due: the compiled period makes room first
    rec.make_room()
    assert rec.scan_base == SCAN_BLOCK + 1 and rec.scans is not first
    assert rec.capacity >= rec.rows + 1 and rec.room == min(
        rec.capacity, rec.scan_base + SCAN_BLOCK
    )
    assert rec.descriptor[-1] == rec.scan_base


class Recording(Scripted):
    """Scripted, keeping every observation it is given."""

    def reset(self, *, robot: Any, seed: int) -> None:
        """Count from 0; no observation yet."""
        super().reset(robot=robot, seed=seed)
        self.seen: list[Any] = []

    def act(self, observation: Any) -> Command:
        """Keep ``observation``, then Scripted's command."""
        self.seen.append(observation)
        return super().act(observation)


def _fields(obs: Any) -> tuple:
    """Every field of an observation, arrays as bytes (their equality is bitwise)."""
    scan = obs.scan
    scan_fields = None
    if scan is not None:
        scan_fields = (scan.angles.tobytes(), scan.ranges.tobytes(), scan.ranges.flags.writeable,
                       scan.max_range, scan.min_range, scan.origin)  # fmt: skip
    return (type(obs), obs.time, type(obs.pose), obs.pose, obs.v, obs.w, obs.goal,
            obs.goal_tolerance, scan_fields, obs.discs)  # fmt: skip


@pytest.mark.parametrize("scene", ["movers", "discs, no scan", "noisy scan", "paper-dynamic"])
def test_the_compiled_loop_observes_as_the_python_world_does(scene, monkeypatch):
    # the compiled loop builds its observations with World.observation; the reference is a
    # world that never steps compiled (World.fast_step off: pymunk's Space.step, observe()'s
    # own construction, the scan cast in Python): every field the controller sees must agree
    runs = []
    for compiled in (True, False):
        monkeypatch.setattr(World, "fast_step", compiled)
        ctrl = Recording()
        _episode(SCENES[scene](), ctrl, compiled)
        runs.append([_fields(o) for o in ctrl.seen])
    assert len(runs[0]) > 20
    assert runs[0] == runs[1]


def test_world_observation_equals_observe_s_own_construction():
    ep = Episode(_scene(), seed=0)
    world = ep.world
    world.advance(0.05, 0.3, 5)
    steps, ranges, shortest = world._scanned  # the scan the kernel measured at the end
    assert steps == world.steps == 5
    ranges.setflags(write=False)  # as the recorder's scans are
    direct = world.observation(ranges, shortest)
    world._scanned = (-1, ranges, shortest)  # no compiled scan: observe() builds its own
    own = world.observe()
    assert _fields(own) == _fields(direct)
    assert world.sensor.last_min == shortest == float(direct.scan.ranges.min())
