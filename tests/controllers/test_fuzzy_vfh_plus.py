"""fuzzy-vfh+ on hand-built observations: each fix does what it says, and switches off alone."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from controller_helpers import KHEPERA, KHEPERA_SENSOR, act_once, disc_observation, ray_cast_discs

from controllers._fuzzy_vfh_plus_guard import budgets
from controllers._fuzzy_vfh_plus_steer import goal_is_clear
from controllers.fuzzy_vfh_plus import FIRST_PERIOD, FuzzyVFHPlus, Params
from navsim.checks import make_observation
from navsim.control import DetectedDisc
from navsim.geometry import Point, Pose
from navsim.registry import controller_params, make_controller

PLUS = "controllers.fuzzy_vfh_plus:FuzzyVFHPlus"
FIXES = (
    "guard velocities c_hysteresis keep_interval limit_yaw_rate limit_yaw_accel go_straight "
    "ray_to_goal aim_goal_side arc_check yield_to_movers wait_to_swerve prefer_heading"
).split()


@pytest.mark.parametrize("perception", ["discs", "scan"])
def test_free_space_with_the_goal_ahead_drives_straight_at_full_speed(perception):
    cmd = act_once(FuzzyVFHPlus(Params(perception=perception)), disc_observation([]))
    assert cmd.v == KHEPERA.nominal_speed and cmd.w == pytest.approx(0.0, abs=1e-12)
    assert cmd.diagnostics["mode"] == 1.0  # steering at the goal, its path clear


@pytest.mark.parametrize("accel", [True, False])
def test_the_yaw_limits_cap_the_fuzzy_output(accel):
    # Goal 90 deg to the left: the fuzzy controller asks for w_max = 2 rad/s; the rate
    # limit caps it at 1 rad/s and, from rest, the acceleration limit at 8 * 0.05 = 0.4.
    obs = disc_observation([], goal=Point(0.0, 0.3))
    cmd = act_once(FuzzyVFHPlus(Params(limit_yaw_accel=accel, limit_yaw_rate=True)), obs)
    assert cmd.diagnostics["w_fis"] == pytest.approx(KHEPERA.max_yaw_rate, rel=1e-9)
    expected = 8.0 * FIRST_PERIOD if accel else 1.0
    assert cmd.w == pytest.approx(expected, rel=1e-12)
    cmd = act_once(FuzzyVFHPlus(Params(limit_yaw_accel=accel, limit_yaw_rate=False)), obs)
    assert cmd.w == pytest.approx(0.4 if accel else KHEPERA.max_yaw_rate, rel=1e-9)


def _crossing_disc() -> object:
    # A disc outside C, 12 cm to the right, moving left at 8 cm/s: it reaches the robot's
    # straight path (y = 0) after 1.5 s, when the robot is 7.5 cm ahead, 2.5 cm from its
    # centre: a collision within the guard's horizon; standing still it is 7 cm clear.
    obs = disc_observation([(0.10, -0.12, 0.02)])
    return dataclasses.replace(obs, discs=(DetectedDisc("o0", 0.10, -0.12, 0.02, 0.0, 0.08),))


def test_the_guard_uses_the_detected_velocity_of_a_disc_outside_c():
    swerve = Params(perception="discs", yield_to_movers=False)
    cmd = act_once(FuzzyVFHPlus(swerve), _crossing_disc())
    assert cmd.diagnostics["mode"] != 1.0 and cmd.diagnostics["phi"] > 0.3  # turns away (left)
    static = act_once(FuzzyVFHPlus(Params(perception="discs", velocities=False)), _crossing_disc())
    assert static.diagnostics["mode"] == 1.0 and static.diagnostics["phi"] == 0.0


def test_yielding_slows_down_for_a_crossing_disc_instead_of_swerving():
    # The same crossing disc: at half speed the robot is 3.75 cm ahead when the disc crosses
    # y = 0, 6.25 cm from its centre (1.5 cm clear, more than the guard's 0.275 cm margin):
    # it keeps steering at the goal (phi 0) at half speed.
    cmd = act_once(FuzzyVFHPlus(Params(perception="discs")), _crossing_disc())
    assert cmd.diagnostics["mode"] == 5.0 and cmd.diagnostics["phi"] == 0.0
    assert cmd.diagnostics["yield_factor"] == 0.5
    assert cmd.v == pytest.approx(0.5 * KHEPERA.nominal_speed, rel=1e-12)
    # Waiting only (factor 0): it stops, still facing the goal.
    wait = act_once(FuzzyVFHPlus(Params(perception="discs", yield_speed=0.0)), _crossing_disc())
    assert wait.diagnostics["mode"] == 5.0 and wait.v == 0.0
    assert wait.w == pytest.approx(0.0, abs=1e-12)


def test_only_moving_obstacles_make_it_yield():
    # The crossing disc standing still (velocity 0): the straight path at full speed passes
    # it, so there is nothing to yield to; moving, it blocks the full speed's path.
    from controllers._fuzzy_vfh_plus_steer import _movers_block

    ctrl = FuzzyVFHPlus(Params(perception="discs"))
    ctrl.reset(robot=KHEPERA, seed=0)
    cfg = _config(ctrl)
    moving = np.array([[0.10], [-0.12], [0.02], [0.0], [0.08]])
    static = moving * np.array([[1.0], [1.0], [1.0], [0.0], [0.0]])
    for obs, movers in ((moving, True), (static, False)):
        budget = budgets(obs, ctrl._r_r, ctrl._margin)
        assert _movers_block(0.0, 0.3, obs, budget, ctrl._tables, cfg, 0.0) is movers
        assert goal_is_clear(0.0, 0.3, obs, budget, ctrl._tables, cfg) is (not movers)


def _config(ctrl: FuzzyVFHPlus):  # type: ignore[no-untyped-def]
    from controllers._fuzzy_vfh_plus_steer import SteerConfig

    r = ctrl._r_r
    return SteerConfig(
        r, r, ctrl._margin, 0.0, 0, False, True, True, True, True, 0.2, 37, ctrl._step,
        ctrl._n_steps, ctrl._speed, 0.1, 0.001, 0.01,
    )  # fmt: skip


def test_yield_speeds_are_checked():
    with pytest.raises(ValueError, match="yield_speed"):
        Params(yield_speed=1.0)


def test_without_the_guard_a_disc_outside_c_is_ignored():
    cmd = act_once(FuzzyVFHPlus(Params(perception="discs", guard=False)), _crossing_disc())
    assert cmd.diagnostics["phi"] == 0.0 and cmd.v == KHEPERA.nominal_speed


def test_scan_velocities_are_estimated_from_successive_scans():
    # A disc moving at 5 cm/s across exact scans: the tracked velocity is the exponentially
    # smoothed displacement (weight 0.5): 0.05 (1 - 2^-k) after k scans.
    ctrl = FuzzyVFHPlus(Params(perception="scan"))
    ctrl.reset(robot=KHEPERA, seed=0)
    for k in range(6):
        t = 0.05 * k
        r = ray_cast_discs(KHEPERA_SENSOR, Pose(0.0, 0.0, 0.0), [(0.06, -0.09 + 0.05 * t, 0.02)])
        ctrl.act(make_observation(KHEPERA_SENSOR, r, goal=Point(0.3, 0.0), time=t))
        ((x, y, vx, vy, radius),) = ctrl._tracks.tolist()
        assert (x, radius) == (pytest.approx(0.06, abs=1e-9), pytest.approx(0.02, abs=1e-9))
        assert y == pytest.approx(-0.09 + 0.05 * t, abs=1e-9)
        assert vy == pytest.approx(0.05 * (1.0 - 0.5**k), abs=1e-6) and abs(vx) < 1e-6


@pytest.mark.parametrize("x,scale", [(0.0490, 0.0), (0.0495, 0.5), (0.0600, 1.0)])
def test_the_arc_check_slows_down_when_the_driven_arc_breaks_the_margin(x, scale):
    # A disc dead ahead, clearance x - 0.0475 m; the arc of one period at full speed moves
    # 2.5 mm, at half speed 1.25 mm; the margin is 0.02 r_r = 0.55 mm (guard off).
    obs = disc_observation([(x, 0.0, 0.02)])
    cmd = act_once(FuzzyVFHPlus(Params(perception="discs", guard=False)), obs)
    assert cmd.diagnostics["speed_scale"] == scale and cmd.v == scale * KHEPERA.nominal_speed
    off = act_once(FuzzyVFHPlus(Params(perception="discs", guard=False, arc_check=False)), obs)
    assert off.v == KHEPERA.nominal_speed


def test_c_hysteresis_grows_c_while_engaged():
    ctrl = FuzzyVFHPlus(Params(perception="discs", c_hysteresis=True))
    act_once(ctrl, disc_observation([(0.06, 0.0, 0.02)]))  # a disc in C: engaged
    d0 = ctrl._last[3]
    ctrl.act(disc_observation([(0.06, 0.0, 0.02)]))
    assert ctrl._last[3] == pytest.approx(1.25 * d0, rel=1e-12)


@pytest.mark.parametrize("fix", FIXES)
def test_each_fix_switches_alone_and_is_recorded(fix):
    default = getattr(Params(), fix)
    ctrl = make_controller(PLUS, **{fix: str(not default).lower()})
    assert getattr(ctrl.params, fix) is (not default)
    assert controller_params(ctrl)[fix] is (not default)
    others = [f for f in FIXES if f != fix]
    assert all(getattr(ctrl.params, f) == getattr(Params(), f) for f in others)
    act_once(ctrl, disc_observation([(0.06, 0.02, 0.02)]))  # runs with the fix switched


def test_disc_perception_without_a_detector_is_a_clear_error():
    from controllers.fuzzy_vfh_plus import PerceptionError

    with pytest.raises(PerceptionError, match="disc_detector"):
        act_once(FuzzyVFHPlus(Params(perception="discs")), disc_observation([], with_discs=False))


def test_an_episode_reaches_the_goal_of_the_paper_dynamic_test_without_contact():
    from navsim.episode import run_episode

    result = run_episode("paper-dynamic", make_controller(PLUS, perception="discs"), seed=0)
    assert result.reached_goal and len(result.contacts) == 0
    assert not math.isnan(result.path_length) and result.path_length > 0.4


def test_conformance_on_both_profiles_until_it_is_in_the_table():
    # tests/controllers/test_conformance.py covers it once it is registered
    from navsim.checks import check_controller

    check_controller(PLUS, observations=6)
