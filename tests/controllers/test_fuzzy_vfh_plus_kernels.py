"""fuzzy-vfh+'s scan-mode kernels (``controllers/_fuzzy_vfh_plus_*kernel.py``) equal their twins.

Bit for bit, on hypothesis-generated scans (runs of hits shaped like obstacles, across the
seam of the 360 deg scan), poses, previous tracks and obstacles: ``track_scan_kernel``
against ``track_scan`` + ``circles_and_rest``, ``danger_kernel`` against the steps of
``_direction`` it replaces, ``best_all_round_kernel`` against ``best_all_round`` through the
twin. Plus analytic checks: the scan of one disc is fitted to that disc, and a moving disc
gets its velocity.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from twin_helpers import scans

from controllers import _fuzzy_vfh_plus_guard as guard
from controllers import _fuzzy_vfh_plus_kernel as kernel
from controllers._fuzzy_vfh_common import ray_geometry
from controllers._fuzzy_vfh_intervals import merge_sorted
from controllers._fuzzy_vfh_plus_rules import best_direction
from controllers._fuzzy_vfh_plus_steer import best_all_round, circle_danger, runs_below
from controllers._fuzzy_vfh_plus_track import scan_obstacles
from controllers.fuzzy_vfh_plus import FuzzyVFHPlus, Params
from navsim.checks import profile_robot, profile_sensor

KHEPERA = profile_robot("khepera")
SENSOR = profile_sensor("khepera")
R_R = KHEPERA.circumradius
ANGLES = -math.pi + np.arange(SENSOR.beams) * (2 * math.pi / SENSOR.beams)


def _controller() -> FuzzyVFHPlus:
    ctrl = FuzzyVFHPlus(Params())
    ctrl.reset(robot=KHEPERA, seed=0)
    return ctrl


CTRL = _controller()
TABLES = CTRL._tables
CIRCLES = CTRL._plan.circles
GEOM = np.ascontiguousarray(np.stack([ANGLES, np.cos(ANGLES), np.sin(ANGLES), ANGLES, ANGLES]))
coord = st.floats(-0.2, 0.2, allow_nan=False)
speed = st.floats(-0.1, 0.1, allow_nan=False)
track = st.tuples(coord, coord, speed, speed, st.floats(0.01, 0.03))
obstacle = st.tuples(coord, coord, st.sampled_from([0.0, 0.02]), speed, speed)


def _both(r, pose, prev, dt, origin=(0.0, 0.0)):  # type: ignore[no-untyped-def]
    args = (r, GEOM, SENSOR.max_range, pose, True, prev, dt, (*origin, *CTRL._track_shape))
    return [scan_obstacles(*args, CTRL._track_filt, compiled) for compiled in (True, False)]


def _same(a, b) -> bool:  # type: ignore[no-untyped-def]
    return all(x.shape == y.shape and x.tobytes() == y.tobytes() for x, y in zip(a, b, strict=True))


@settings(max_examples=80, deadline=None)
@given(
    r=scans("khepera", 0.3, 3.0),
    pose=st.tuples(coord, coord, st.floats(-math.pi, math.pi)),
    prev=st.lists(track, max_size=6),
    dt=st.sampled_from([0.0, 0.05, 0.1]),
    origin=st.sampled_from([(0.0, 0.0), (0.01, -0.005)]),
)
def test_track_kernel_equals_the_twin_bit_for_bit(r, pose, prev, dt, origin):
    table = np.array(prev, dtype=float).reshape(-1, 5)
    got, want = _both(r, pose, table, dt, origin)
    assert _same(got, want)


def _disc_scan(cx: float, cy: float, radius: float) -> np.ndarray:
    """Ranges of rays from the origin to a disc (miss: the sensor's range)."""
    r = np.full(SENSOR.beams, SENSOR.max_range)
    for i, a in enumerate(ANGLES):
        ux, uy = math.cos(a), math.sin(a)
        t = cx * ux + cy * uy
        h2 = radius * radius - (cx - t * ux) ** 2 - (cy - t * uy) ** 2
        if t > 0 and h2 >= 0 and t - math.sqrt(h2) < SENSOR.max_range:
            r[i] = t - math.sqrt(h2)
    return r


def test_the_scan_of_a_moving_disc_gives_its_centre_and_velocity():
    # A 2 cm disc 6 cm ahead, seen again 0.05 s later 1 mm further left: 0.02 m/s along y.
    first, _ = _both(_disc_scan(0.06, 0.0, 0.02), (0.0, 0.0, 0.0), np.zeros((0, 5)), 0.0)
    (x, y, vx, vy, radius) = first[1][0]
    assert (x, y, radius) == (np.float64(x), np.float64(y), np.float64(radius))
    assert abs(x - 0.06) < 1e-9 and abs(y) < 1e-9 and abs(radius - 0.02) < 1e-9
    assert (vx, vy) == (0.0, 0.0)  # a new track
    second, want = _both(_disc_scan(0.06, 0.001, 0.02), (0.0, 0.0, 0.0), first[1], 0.05)
    _, _, vx, vy, _ = second[1][0]
    smoothing = CTRL.params.track_smoothing  # the first measurement, weighted
    assert abs(vx) < 1e-6 and abs(vy - smoothing * 0.02) < 1e-6
    assert _same(second, want)
    assert second[2].shape == (5, 1)  # every hit explained by the one circle


@settings(max_examples=80, deadline=None)
@given(
    r=scans("khepera", 0.3, 5.0),
    items=st.lists(obstacle, max_size=10),
    n=st.integers(0, TABLES.shape[2]),
    guard_on=st.booleans(),
    D=st.sampled_from([0.1, 0.1275, 0.16]),
)
def test_danger_kernel_equals_the_twin_steps_bit_for_bit(r, items, n, guard_on, D):
    geom, half, _ = ray_geometry(_Scan(r), D)
    cobs, _, gobs = scan_obstacles(
        r, geom, SENSOR.max_range, (0.0, 0.0, 0.0), True, np.zeros((0, 5)), 0.0,
        (0.0, 0.0, *CTRL._track_shape), CTRL._track_filt,
    )  # fmt: skip
    if items:
        gobs = np.hstack([gobs, np.array(items, dtype=float).T])
    margin = 0.1 * R_R
    got = kernel.danger_kernel(
        cobs, gobs, D, half, TABLES[0], CIRCLES[0], 0.05, n, 37, R_R, margin, guard_on
    )
    (clo, chi), inside = circle_danger(cobs, D, half)
    budget = guard.budgets(gobs, R_R, margin)
    pairs = list(zip(clo, chi, strict=True))
    if guard_on:
        scores = guard.guard_scores(TABLES[0], 0.05, n, 37, gobs, budget, R_R, False)
        pairs += list(zip(*runs_below(scores, 37), strict=True))
    dlo, dhi = merge_sorted(pairs)
    assert [a.tolist() for a in got[:3]] == [clo, chi, inside]
    assert got[3].tobytes() == budget.tobytes()
    assert np.array(got[4]).tobytes() == np.array(dlo).tobytes()
    assert np.array(got[5]).tobytes() == np.array(dhi).tobytes()


class _Scan:
    """The parts of a RangeScan that ray_geometry reads."""

    def __init__(self, r: np.ndarray) -> None:
        self.angles = ANGLES
        self.origin = (0.0, 0.0)
        self.max_range = SENSOR.max_range
        self.ranges = r


@settings(max_examples=60, deadline=None)
@given(
    items=st.lists(obstacle, max_size=10),
    grid=st.floats(0.0, 2 * math.pi / TABLES.shape[1], exclude_max=True),
    prefer=st.floats(-math.pi, math.pi),
    n=st.integers(0, TABLES.shape[2]),
    slack=st.sampled_from([0.0, 0.001]),
    turn_cost=st.sampled_from([0.0, 0.5]),
)
def test_best_all_round_kernel_equals_the_twin_bit_for_bit(
    items, grid, prefer, n, slack, turn_cost
):
    obs = np.array(items, dtype=float).T.reshape(5, len(items)).copy()
    budget = guard.budgets(obs, R_R, 0.1 * R_R)
    got = kernel.best_all_round_kernel(
        TABLES[1], CIRCLES[1], 0.05, n, obs, budget, R_R, grid, prefer, slack, turn_cost
    )
    cfg = _cfg(slack, turn_cost)
    want = best_all_round(TABLES, n, obs, budget, prefer, grid, cfg)
    assert np.float64(got).tobytes() == np.float64(want).tobytes()


def test_the_all_round_choice_pays_for_its_turn():
    # Two safe ways, 2.0 rad and 1.14 rad from a target 2 rad to the left: the target's
    # angle alone takes the way back (bearing -pi); with a turn cost of 0.5 per radian the
    # way straight on costs 2.0 against 1.14 + 0.5 pi, and wins.
    b = [-math.pi, -math.pi / 2, 0.0, math.pi / 2]
    scores = [1.0, -1.0, 1.0, -1.0]
    assert best_direction(scores, b, 2.0) == -math.pi
    assert best_direction(scores, b, 2.0, 0.0, 0.5) == 0.0
    assert best_direction(scores, b, 2.0, 0.0, 0.2) == -math.pi  # 1.14 + 0.2 pi < 2.0


def _cfg(slack: float, turn_cost: float = 0.0):  # type: ignore[no-untyped-def]
    from controllers._fuzzy_vfh_plus_steer import SteerConfig

    return SteerConfig(
        R_R, R_R, 0.1 * R_R, 0.0, 0, False, True, True, True, True, 0.2, 37, 0.05, 30, 0.05,
        0.1, slack, 0.01, compiled=False, turn_cost=turn_cost,
    )  # fmt: skip


def test_the_kernel_slack_is_the_guard_slack():
    assert kernel.SLACK == guard.SLACK
