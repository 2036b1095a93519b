"""fuzzy-vfh+'s control step: desired direction, fuzzy yaw rate, yaw limits, arc check.

:func:`control_step` is what one ``act()`` decides once the obstacles are known (arrays
(5, n) in the robot frame, see ``_fuzzy_vfh_plus_steer``). With ``compiled`` it is one
call of the numba kernel :func:`controllers._fuzzy_vfh_plus_step_kernel.step_kernel`;
otherwise its readable twin (:func:`step_twin`) chains the steps in Python:

1. :func:`~controllers._fuzzy_vfh_plus_steer.steer`: the desired direction (a
   :class:`~controllers._fuzzy_vfh_plus_rules.Decision`);
2. the paper's fuzzy controller (eq. 9, :class:`~controllers.fuzzy.SingletonFIS`);
3. :func:`limit_yaw`: the yaw-rate and yaw-acceleration limits;
4. the speed: zero while turning on the spot, else the arc check's
   (:func:`~controllers._fuzzy_vfh_plus_guard.arc_speed`).

:func:`scan_control_step` starts from the range scan itself: the tracker and the step in one
kernel call (:func:`controllers._fuzzy_vfh_plus_scan_kernel.scan_step_kernel`), or their
twins. Both ways give the same :class:`Step`, bit for bit (``tests/controllers/test_fuzzy_vfh_plus_step.py``).
What stays fixed over an episode is a :class:`StepPlan` (:func:`make_plan`), which also
packs it for the kernel (:func:`config_array`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from controllers import _fuzzy_vfh_plus_step_kernel as K
from controllers._fuzzy_vfh_plus_guard import arc_speed, path_circles
from controllers._fuzzy_vfh_plus_rules import SteerConfig, circle_danger
from controllers._fuzzy_vfh_plus_scan_kernel import scan_step_kernel
from controllers._fuzzy_vfh_plus_steer import Yields, steer
from controllers._fuzzy_vfh_plus_track import scan_obstacles
from controllers.fuzzy import SingletonFIS

__all__ = [
    "Limits",
    "ScanSetup",
    "Step",
    "StepPlan",
    "config_array",
    "control_step",
    "limit_yaw",
    "make_plan",
    "scan_control_step",
    "scan_setup",
    "unpack",
]

#: ``steer``'s per-step arguments, see :func:`control_step`.
State = tuple[float, float, float, float, float, bool, bool, bool, float, float, bool]
EMPTY = np.empty(0)
EMPTY_INDEX = np.empty(0, np.int64)


@dataclass(frozen=True)
class Limits:
    """The yaw limits and the arc check after the fuzzy controller (SI units).

    Attributes:
        limit_yaw_rate: cap |w| at ``yaw_rate_limit`` [rad/s].
        yaw_rate_limit: [rad/s].
        limit_yaw_accel: cap |w - w_prev| at ``yaw_accel_limit`` times the period.
        yaw_accel_limit: [rad/s^2].
        arc_check: check the clearance along the arc driven during the period.
        arc_margin: clearance the arc must keep [m].
    """

    limit_yaw_rate: bool
    yaw_rate_limit: float
    limit_yaw_accel: bool
    yaw_accel_limit: float
    arc_check: bool
    arc_margin: float


@dataclass(frozen=True)
class StepPlan:
    """The fixed inputs of :func:`control_step` over one episode.

    ``steer``, ``limits``, ``fis``, ``tables`` and ``yields`` are what the twin reads; the
    rest is the same packed for the kernel: each table's path circles
    (:func:`~controllers._fuzzy_vfh_plus_guard.path_circles`), the slower speeds' paths and
    factors, the FIS's rows and :func:`config_array`.
    """

    steer: SteerConfig
    limits: Limits
    fis: SingletonFIS
    tables: np.ndarray
    yields: Yields
    circles: np.ndarray
    slow: np.ndarray
    slow_circles: np.ndarray
    factors: np.ndarray
    fis_rows: np.ndarray
    config: np.ndarray


class Step(NamedTuple):
    """One control step's decision and command (bearings relative to the heading [rad])."""

    phi: float  # desired direction
    lo: float  # chosen vacant interval (NaN: none)
    hi: float
    mode: int  # Decision.mode
    n_danger: int  # merged danger intervals in C
    turn_first: bool  # phi is safe only after turning on the spot
    factor: float  # yield_to_movers' speed factor (1: not yielding)
    w_fis: float  # the fuzzy controller's output [rad/s]
    w: float  # the commanded yaw rate [rad/s]
    v: float  # the commanded speed [m/s]
    scale: float  # the arc check's factor of the speed
    danger: tuple[list[float], list[float]]  # all danger intervals, merged
    vacant: tuple[list[float], list[float]]  # the candidates


def make_plan(
    steer_cfg: SteerConfig, limits: Limits, fis: SingletonFIS, tables: np.ndarray, yields: Yields
) -> StepPlan:
    """The :class:`StepPlan` of one episode's configuration and guard tables."""
    circles = np.ascontiguousarray(np.stack([path_circles(t) for t in tables]))
    if yields:
        slow = np.ascontiguousarray(np.stack([t[0] for _, t in yields]))
        slow_circles = np.ascontiguousarray(np.stack([path_circles(t) for t in slow]))
    else:
        slow = np.zeros((0, tables.shape[1], 1, 2))
        slow_circles = np.zeros((0, tables.shape[1], 1, 3))
    factors = np.array([k for k, _ in yields], dtype=float)
    rows = np.array(
        [fis.centres, [-0.5 / (sg * sg) for sg in fis.sigmas], fis.outputs], dtype=float
    )  # the terms SingletonFIS precomputes, by the same formula
    return StepPlan(
        steer_cfg, limits, fis, np.ascontiguousarray(tables), yields, circles, slow,
        slow_circles, factors, rows, config_array(steer_cfg, limits, fis),
    )  # fmt: skip


def config_array(cfg: SteerConfig, limits: Limits, fis: SingletonFIS) -> np.ndarray:
    """The kernel's configuration: the fields in the slots of ``_fuzzy_vfh_plus_step_kernel``."""
    out = np.empty(K.N_CONFIG)
    slots = {
        K.R_R: cfg.r_r, K.NEED: cfg.need, K.MARGIN: cfg.margin, K.TIE: cfg.tie,
        K.BY_TARGET: cfg.by_target, K.GUARD: cfg.guard, K.GO_STRAIGHT: cfg.go_straight,
        K.RAY_TO_GOAL: cfg.ray_to_goal, K.KEEP: cfg.keep, K.AIM_MARGIN: cfg.aim_margin,
        K.SAMPLES: cfg.samples, K.STEP: cfg.step, K.N_STEPS: cfg.n_steps, K.SPEED: cfg.speed,
        K.TURN_FIRST: cfg.turn_first, K.GOAL_SLACK: cfg.goal_slack,
        K.LEAVE_MARGIN: cfg.leave_margin, K.LIMIT_RATE: limits.limit_yaw_rate,
        K.RATE: limits.yaw_rate_limit, K.LIMIT_ACCEL: limits.limit_yaw_accel,
        K.ACCEL: limits.yaw_accel_limit, K.ARC_CHECK: limits.arc_check,
        K.ARC_MARGIN: limits.arc_margin, K.CLIP: fis.clip, K.FIS_LO: min(fis.centres),
        K.FIS_HI: max(fis.centres), K.TURN_COST: cfg.turn_cost,
    }  # fmt: skip
    if sorted(slots) != list(range(K.N_CONFIG)):
        raise AssertionError("config_array: a slot of the kernel is not filled")
    for slot, value in slots.items():
        out[slot] = float(value)
    return out


def limit_yaw(w: float, w_prev: float, period: float, limits: Limits) -> float:
    """The yaw-rate and yaw-acceleration limits of ``w`` [rad/s] (previous ``w_prev``).

    >>> limit_yaw(3.0, 0.0, 0.05, Limits(True, 1.0, True, 8.0, True, 0.0))
    0.4
    """
    if limits.limit_yaw_rate:
        w = max(-limits.yaw_rate_limit, min(limits.yaw_rate_limit, w))
    if limits.limit_yaw_accel:
        dw = limits.yaw_accel_limit * period
        w = max(w_prev - dw, min(w_prev + dw, w))
    return w


def control_step(  # noqa: PLR0913
    plan: StepPlan,
    cobs: np.ndarray,
    gobs: np.ndarray,
    state: State,
    w_prev: float,
    period: float,
    compiled: bool = True,
) -> Step:
    """One control step (see the module docstring).

    Args:
        plan: the episode's fixed inputs.
        cobs: (5, n) obstacles for C and the size test (robot frame).
        gobs: (5, m) obstacles for the guard (robot frame, with velocities).
        state: ``steer``'s per-step arguments: (target [rad], goal distance [m], C's
            diameter D [m], half a beam [rad], held direction [rad] (NaN: none), steered at
            the goal last step, the arc check stopped the robot last step, the held
            direction is turned to on the spot, the goal's distance where steering at it
            last stopped [m] (NaN: never), the heading modulo the guard's direction step
            [rad], steering at the goal has just stopped and may wait (``wait_to_swerve``)).
        w_prev: the robot's yaw rate now [rad/s] (for the yaw-acceleration limit).
        period: the control period [s].
        compiled: through the numba kernel; False: through :func:`step_twin`.
    """
    if not compiled:
        return step_twin(plan, cobs, gobs, state, w_prev, period)
    target, goal_dist, D, half, held, straight, blocked, spot, hit, grid, wait = state
    if plan.steer.points:
        clo, chi, inside = EMPTY, EMPTY, EMPTY_INDEX  # computed in the kernel
    else:
        (lo, hi), idx = circle_danger(cobs, D, half)
        clo, chi = np.array(lo, dtype=float), np.array(hi, dtype=float)
        inside = np.array(idx, dtype=np.int64)
    out = K.step_kernel(
        cobs, gobs, clo, chi, inside, plan.steer.points, plan.tables, plan.circles, plan.slow,
        plan.slow_circles, plan.factors, plan.fis_rows, plan.config, target, goal_dist, D,
        half, held, straight, blocked, spot, hit, grid, wait, w_prev, period,
    )  # fmt: skip
    return unpack(out)


@dataclass(frozen=True)
class ScanSetup:
    """The tracker's inputs besides the scan and the pose, fixed while the scan geometry is.

    Attributes:
        geom: the ray geometry of ``ray_geometry`` (5, n).
        max_range: the scan's range [m].
        closed: the scan covers 360 deg.
        shape: (sensor x, y, gap, tolerance) [m], as ``scan_obstacles`` takes it.
        filt: (largest radius [m], gate [m], smoothing [-], deadband [m/s]).
        velocities: predict obstacles at their velocities (False: all static).
        args: the same, and the plan's arrays, as the kernel's trailing arguments.
    """

    geom: np.ndarray
    max_range: float
    closed: bool
    shape: tuple[float, float, float, float]
    filt: tuple[float, float, float, float]
    velocities: bool
    args: tuple


def scan_setup(  # noqa: PLR0913
    plan: StepPlan,
    geom: np.ndarray,
    max_range: float,
    closed: bool,
    shape: tuple[float, float, float, float],
    filt: tuple[float, float, float, float],
    velocities: bool,
) -> ScanSetup:
    """The :class:`ScanSetup` of a scan geometry (see its attributes)."""
    args = (
        geom[1], geom[2], shape[0], shape[1], max_range, closed, shape[2], shape[3], *filt,
        velocities, plan.tables, plan.circles, plan.slow, plan.slow_circles, plan.factors,
        plan.fis_rows, plan.config,
    )  # fmt: skip
    return ScanSetup(geom, max_range, closed, shape, filt, velocities, args)


def scan_control_step(  # noqa: PLR0913
    plan: StepPlan,
    setup: ScanSetup,
    r: np.ndarray,
    pose: tuple[float, float, float],
    prev: np.ndarray,
    dt: float,
    state: State,
    w_prev: float,
    period: float,
    compiled: bool = True,
) -> tuple[Step, np.ndarray]:
    """One scan-perception step from the scan itself: (the :class:`Step`, the new tracks).

    Args:
        plan: the episode's fixed inputs.
        setup: the scan geometry's (:func:`scan_setup`).
        r: the ranges [m].
        pose: the robot's x, y [m] and heading [rad].
        prev: the previous tracks (k, 5), world frame.
        dt: the time since the last scan [s].
        state: as :func:`control_step`.
        w_prev: the robot's yaw rate now [rad/s].
        period: the control period [s].
        compiled: one call of
            :func:`controllers._fuzzy_vfh_plus_scan_kernel.scan_step_kernel`; False: the
            tracker's twins (``_fuzzy_vfh_plus_track.scan_obstacles``), then
            :func:`step_twin`.
    """
    if not compiled:
        pts, tracks, gobs = scan_obstacles(
            r, setup.geom, setup.max_range, pose, setup.closed, prev, dt, setup.shape,
            setup.filt, False,
        )  # fmt: skip
        if not setup.velocities:
            pts[3:] = 0.0
            gobs[3:] = 0.0
        return step_twin(plan, pts, gobs, state, w_prev, period), tracks
    out, tracks = scan_step_kernel(r, *pose, prev, dt, *state, w_prev, period, *setup.args)
    return unpack(out), tracks


def unpack(out: np.ndarray) -> Step:
    """The :class:`Step` of the kernel's packed result."""
    r = out.tolist()
    a = K.N_OUT
    b = a + int(r[K.N_MERGED])
    c = b + b - a
    d = c + int(r[K.N_VACANT])
    return Step(
        r[K.PHI], r[K.LO], r[K.HI], int(r[K.MODE]), int(r[K.N_DANGER]), r[K.FIRST] != 0.0,
        r[K.FACTOR], r[K.W_FIS], r[K.W], r[K.V], r[K.SCALE], (r[a:b], r[b:c]), (r[c:d], r[d:]),
    )  # fmt: skip


def step_twin(
    plan: StepPlan,
    cobs: np.ndarray,
    gobs: np.ndarray,
    state: State,
    w_prev: float,
    period: float,
) -> Step:
    """The readable twin of the kernel: :func:`control_step`'s steps, in Python."""
    target, goal_dist, D, half, held, straight, blocked, spot, hit, grid, wait = state
    cfg = replace(plan.steer, half=half, compiled=False)
    dec = steer(
        cobs, gobs, plan.tables, target, goal_dist, D, held, straight, cfg, blocked, spot, hit,
        grid, plan.yields, wait,
    )  # fmt: skip
    w_fis = plan.fis(dec.phi)
    w = limit_yaw(w_fis, w_prev, period, plan.limits)
    speed = cfg.speed * dec.speed
    if dec.turn_first and abs(dec.phi) > cfg.turn_first:
        v, scale = 0.0, 0.0  # turning on the spot
    elif not plan.limits.arc_check or gobs.shape[1] == 0:
        v, scale = speed, 1.0
    else:
        v, scale = arc_speed(speed, w, period, gobs, cfg.r_r, plan.limits.arc_margin)
    return Step(
        dec.phi, dec.lo, dec.hi, dec.mode, dec.n_danger, dec.turn_first, dec.speed, w_fis, w,
        v, scale, dec.danger, dec.vacant,
    )  # fmt: skip
