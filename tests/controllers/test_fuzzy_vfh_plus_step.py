"""fuzzy-vfh+'s compiled control step equals its readable twin, bit for bit.

``_fuzzy_vfh_plus_step.control_step`` with ``compiled=True`` (one call of
``_fuzzy_vfh_plus_step_kernel.step_kernel``) against ``compiled=False`` (``step_twin``:
``steer``, the FIS, the yaw limits, ``arc_speed`` in Python), on hypothesis-generated scans
and discs (static and moving), every per-step state (held direction, steering at the goal
before, the arc check's stop, the turn on the spot, Bug2's hit distance, the grid offset,
waiting before a swerve, the previous yaw rate, the period), with every fix on and with each of the switches the step
reads off; and from the raw scan (tracker and step in one kernel call) against the tracker's
twins and the step's. Also the compiled arc check against ``arc_speed``, the packed configuration's
slots, and a static and a dynamic episode run both ways.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from twin_helpers import scans

from controllers import _fuzzy_vfh_plus_step_kernel as K
from controllers._fuzzy_vfh_common import ray_geometry
from controllers._fuzzy_vfh_plus_guard import arc_speed
from controllers._fuzzy_vfh_plus_kernel import arc_speed_kernel
from controllers._fuzzy_vfh_plus_step import (
    Step,
    config_array,
    control_step,
    scan_control_step,
    scan_setup,
)
from controllers._fuzzy_vfh_plus_track import disc_obstacles, scan_obstacles
from controllers.fuzzy_vfh_plus import FuzzyVFHPlus, Params
from navsim.checks import profile_robot, profile_sensor
from navsim.episode import run_episode

KHEPERA = profile_robot("khepera")
SENSOR = profile_sensor("khepera")
R_R = KHEPERA.circumradius
ANGLES = -math.pi + np.arange(SENSOR.beams) * (2 * math.pi / SENSOR.beams)
#: Switches the step reads, each set off alone (the first: every fix on).
VARIANTS = (
    {},
    {"guard": False},
    {"keep_interval": False},
    {"go_straight": False},
    {"ray_to_goal": False},
    {"aim_goal_side": False},
    {"arc_check": False},
    {"yield_to_movers": False},
    {"prefer_heading": False},
    {"limit_yaw_rate": False, "limit_yaw_accel": False},
    {"selection": "orientation", "tie_break": "left"},
)


def _controller(perception: str, **switches) -> FuzzyVFHPlus:  # type: ignore[no-untyped-def]
    ctrl = FuzzyVFHPlus(Params(perception=perception, **switches))
    ctrl.reset(robot=KHEPERA, seed=0)
    return ctrl


PLANS = {
    (per, k): _controller(per, **v) for per in ("scan", "discs") for k, v in enumerate(VARIANTS)
}
coord = st.floats(-0.15, 0.15, allow_nan=False)
speed = st.floats(-0.08, 0.08, allow_nan=False)
mover = st.tuples(coord, coord, st.sampled_from([0.0, 0.015, 0.02]), speed, speed)
disc = st.tuples(coord, coord, st.sampled_from([0.015, 0.02]), speed, speed)
state = st.tuples(
    st.floats(-math.pi, math.pi),  # target
    st.floats(0.001, 0.4),  # goal distance
    st.sampled_from([0.1275, 0.159375]),  # D, with C's hysteresis
    st.one_of(st.just(math.nan), st.floats(-math.pi, math.pi)),  # held direction
    st.booleans(),  # straight
    st.booleans(),  # blocked
    st.booleans(),  # spot
    st.one_of(st.just(math.nan), st.floats(0.0, 0.4)),  # hit distance
    st.floats(0.0, 2 * math.pi / 72, exclude_max=True),  # grid
    st.booleans(),  # wait
    st.floats(-1.5, 1.5),  # w_prev
    st.sampled_from([0.05, 0.1]),  # period
)


def _same(a: Step, b: Step) -> bool:
    """Every field equal, floats bit for bit (NaN included)."""
    for x, y in zip(a, b, strict=True):
        if isinstance(x, tuple):
            if any(
                np.array(p, float).tobytes() != np.array(q, float).tobytes()
                for p, q in zip(x, y, strict=True)
            ):
                return False
        elif np.float64(x).tobytes() != np.float64(y).tobytes():
            return False
    return True


def _both(ctrl, cobs, gobs, s, half):  # type: ignore[no-untyped-def]
    target, goal_dist, D, held, straight, blocked, spot, hit, grid, wait, w_prev, period = s
    args = (target, goal_dist, D, half, held, straight, blocked, spot, hit, grid, wait)
    return [
        control_step(ctrl._plan, cobs, gobs, args, w_prev, period, compiled)
        for compiled in (True, False)
    ]


@settings(max_examples=60, deadline=None)
@given(
    r=scans("khepera", 0.3, 3.5),
    movers=st.lists(mover, max_size=4),
    s=state,
    variant=st.integers(0, len(VARIANTS) - 1),
)
def test_scan_step_kernel_equals_the_twin_bit_for_bit(r, movers, s, variant):
    ctrl = PLANS["scan", variant]
    geom, half, _ = ray_geometry(_Scan(r), s[2])
    cobs, _, gobs = scan_obstacles(
        r, geom, SENSOR.max_range, (0.0, 0.0, 0.0), True, np.zeros((0, 5)), 0.0,
        (0.0, 0.0, *ctrl._track_shape), ctrl._track_filt,
    )  # fmt: skip
    if movers:
        gobs = np.ascontiguousarray(np.hstack([gobs, np.array(movers, dtype=float).T]))
    got, want = _both(ctrl, cobs, gobs, s, half)
    assert _same(got, want), (got, want)


@settings(max_examples=60, deadline=None)
@given(discs=st.lists(disc, max_size=8), s=state, variant=st.integers(0, len(VARIANTS) - 1))
def test_disc_step_kernel_equals_the_twin_bit_for_bit(discs, s, variant):
    ctrl = PLANS["discs", variant]
    obs = np.array(discs, dtype=float).T.reshape(5, len(discs)).copy()
    got, want = _both(ctrl, obs, obs, s, 0.0)
    assert _same(got, want), (got, want)


def test_a_disc_ahead_is_avoided_the_same_way_by_both():
    # A 2 cm disc 6 cm ahead, the goal beyond it: both turn away from it, at the same rate.
    ctrl = PLANS["discs", 0]
    d = type("D", (), {"x": 0.06, "y": 0.0, "radius": 0.02, "vx": 0.0, "vy": 0.0})
    obs = disc_obstacles([d], (0.0, 0.0, 0.0), True)
    got, want = _both(ctrl, obs, obs, (0.0, 0.3, 0.1275, math.nan, False, False, False, math.nan, 0.0, False, 0.0, 0.05), 0.0)  # fmt: skip
    assert _same(got, want)
    assert got.mode != 1 and abs(got.phi) > 0.3  # not straight at the goal through the disc


def _ahead(vx: float) -> np.ndarray:
    """A 2 cm disc 7 cm ahead on the goal's line, moving at vx [m/s] (robot frame)."""
    d = type("D", (), {"x": 0.07, "y": 0.0, "radius": 0.02, "vx": vx, "vy": 0.0})
    return disc_obstacles([d], (0.0, 0.0, 0.0), True)


@pytest.mark.parametrize("wait", [True, False])
def test_a_newly_blocked_goal_is_waited_on_before_swerving(wait):
    # Steering at the goal last step, a static disc now on its line: with the wait the robot
    # stands (mode 6, speed 0) turning to the goal; without it, it swerves as before.
    ctrl = PLANS["discs", 0]
    obs = _ahead(0.0)
    s = (0.0, 0.3, 0.1275, math.nan, True, False, False, math.nan, 0.0, wait, 0.0, 0.05)
    got, want = _both(ctrl, obs, obs, s, 0.0)
    assert _same(got, want)
    if wait:
        assert (got.mode, got.factor, got.v, got.phi) == (6, 0.0, 0.0, 0.0)
    else:
        assert got.mode not in (1, 5, 6) and abs(got.phi) > 0.3


def test_no_wait_when_standing_would_be_hit():
    # The disc comes at the robot at 5 cm/s: standing breaks the guard's margin within its
    # horizon, so the robot does not wait (it gets out of the way).
    ctrl = PLANS["discs", 0]
    obs = _ahead(-0.05)
    s = (0.0, 0.3, 0.1275, math.nan, True, False, False, math.nan, 0.0, True, 0.0, 0.05)
    got, want = _both(ctrl, obs, obs, s, 0.0)
    assert _same(got, want) and got.mode != 6


@settings(max_examples=80, deadline=None)
@given(
    items=st.lists(mover, max_size=8),
    w=st.floats(-1.0, 1.0),
    v=st.floats(0.0, 0.05),
    period=st.sampled_from([0.05, 0.1]),
)
def test_arc_kernel_equals_arc_speed(items, w, v, period):
    obs = np.array(items, dtype=float).T.reshape(5, len(items)).copy()
    got = arc_speed_kernel(w, period, obs, v, R_R, 0.02 * R_R, 4)
    want = arc_speed(v, w, period, obs, R_R, 0.02 * R_R)
    assert np.array(got).tobytes() == np.array(want, dtype=float).tobytes()


def test_the_configuration_fills_every_slot_with_its_field():
    plan = PLANS["scan", 0]._plan
    cfg = config_array(plan.steer, plan.limits, plan.fis)
    assert cfg.shape == (K.N_CONFIG,) and np.isfinite(cfg).all()
    assert cfg[K.R_R] == R_R and cfg[K.N_STEPS] == plan.steer.n_steps
    assert cfg[K.RATE] == plan.limits.yaw_rate_limit and cfg[K.FIS_HI] == max(plan.fis.centres)


@pytest.mark.parametrize(
    ("scenario", "perception"), [("paper-static-45", "scan"), ("paper-dynamic", "scan")]
)
def test_episodes_are_identical_through_the_kernel_or_the_twin(scenario, perception):
    runs = [
        run_episode(scenario, FuzzyVFHPlus(Params(perception=perception, compiled=c)), seed=0)
        for c in (True, False)
    ]
    a, b = (r.trajectory.drop(columns="act_time") for r in runs)
    assert a.equals(b) and runs[0].outcome == runs[1].outcome


track = st.tuples(coord, coord, speed, speed, st.floats(0.01, 0.03))


@settings(max_examples=60, deadline=None)
@given(
    r=scans("khepera", 0.3, 3.5),
    prev=st.lists(track, max_size=4),
    pose=st.tuples(coord, coord, st.floats(-math.pi, math.pi)),
    dt=st.sampled_from([0.0, 0.05]),
    s=state,
    velocities=st.booleans(),
)
def test_the_scan_kernel_equals_the_tracker_and_step_twins(r, prev, pose, dt, s, velocities):
    ctrl = PLANS["scan", 0]
    geom, half, _ = ray_geometry(_Scan(r), s[2])
    target, goal_dist, D, held, straight, blocked, spot, hit, grid, wait, w_prev, period = s
    args = (target, goal_dist, D, half, held, straight, blocked, spot, hit, grid, wait)
    setup = scan_setup(
        ctrl._plan, geom, SENSOR.max_range, True, (0.0, 0.0, *ctrl._track_shape),
        ctrl._track_filt, velocities,
    )  # fmt: skip
    tracks = np.array(prev, dtype=float).reshape(-1, 5)
    got, want = (
        scan_control_step(ctrl._plan, setup, r, pose, tracks, dt, args, w_prev, period, c)
        for c in (True, False)
    )
    assert _same(got[0], want[0]), (got[0], want[0])
    assert got[1].shape == want[1].shape and got[1].tobytes() == want[1].tobytes()


class _Scan:
    """The parts of a RangeScan that ray_geometry reads."""

    def __init__(self, r: np.ndarray) -> None:
        self.angles = ANGLES
        self.origin = (0.0, 0.0)
        self.max_range = SENSOR.max_range
        self.ranges = r
