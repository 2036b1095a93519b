"""The compiled control period: saturate, record, step, scan and check in one call.

:func:`control_period` does what one Python control period of
:class:`navsim.episode.loop.Episode` does after the controller has answered: the command's
saturation (:func:`navsim.robot.saturate`, then :func:`navsim.robot.limit_acceleration`), the
period's trajectory row and moving-obstacle states (:class:`navsim.episode.recorder.Recorder`),
the physics steps, the state read and the scan (:func:`navsim._physkernel.period`), and the
termination rule at the new state (:func:`navsim.episode.termination.termination_code`). The
episode's state lives in one float array (:mod:`navsim.episode.state`) that both paths share.

Its readable twin is that Python period: the same arithmetic in the same order (Python's
``max``/``min`` spelled out, the wrapped heading and the goal distance written as the Python
code writes them), so both give bitwise-equal episodes (``tests/navsim/test_episode_kernel.py``
compares the pieces and whole episodes). It runs only where no Python must look inside the
period (see :meth:`navsim.episode.loop.Episode.step_vw`).
"""

from __future__ import annotations

import math
from typing import Any

import numba
import numpy as np

from navsim._jit import fresh_caches
from navsim._physkernel import DESCRIPTOR, f64_1d, f64_2d, period
from navsim.episode.state import (
    APPLIED_V,
    APPLIED_VL,
    APPLIED_VR,
    APPLIED_W,
    BEST_DISTANCE,
    BEST_TIME,
    CONTROL_DT,
    GOAL_X,
    GOAL_Y,
    MAX_ACCEL,
    MAX_SPEED,
    MAX_TIME,
    MAX_WHEEL_SPEED,
    MAX_YAW_ACCEL,
    MAX_YAW_RATE,
    STUCK_PROGRESS,
    STUCK_TIME,
    TIMER_START,
    TOLERANCE,
    WHEEL_BASE,
)
from navsim.episode.termination import GOAL, IDLE_TIMEOUT, RUNNING, STUCK, TIMEOUT

fresh_caches("navsim")  # its numba caches true to the sources (navsim._jit)

_STATE = [name for name, _, _ in DESCRIPTOR].index("out")  # the world's state array
_TWO_PI = 2.0 * math.pi
# the recorder's descriptor (navsim.episode.recorder.Recorder.descriptor): rows, times,
# states, scans
ROWS, TIMES, STATES, SCANS = 0, 1, 2, 3


@numba.njit(cache=True, inline="always")
def _larger(x, y):  # type: ignore[no-untyped-def]
    """Python's ``max(x, y)`` (the first argument unless the second is larger)."""
    return y if y > x else x


@numba.njit(cache=True, inline="always")
def _smaller(x, y):  # type: ignore[no-untyped-def]
    """Python's ``min(x, y)``."""
    return y if y < x else x


@numba.njit(cache=True)
def saturate(e: np.ndarray, v: float, w: float) -> tuple[float, float, float, float]:
    """:func:`navsim.robot.saturate` with the limits in ``e``: (v, w, V_R, V_L)."""
    half = 0.5 * e[WHEEL_BASE]
    vr, vl = v + half * w, v - half * w
    s = 1.0
    if abs(v) * s > e[MAX_SPEED]:
        s = e[MAX_SPEED] / abs(v)
    if abs(w) * s > e[MAX_YAW_RATE]:
        s = e[MAX_YAW_RATE] / abs(w)
    wheel = e[MAX_WHEEL_SPEED]
    if abs(vr) * s > wheel:
        s = wheel / abs(vr)
    if abs(vl) * s > wheel:
        s = wheel / abs(vl)
    if s < 1.0:
        v, w = v * s, w * s
        vr, vl = v + half * w, v - half * w
    return v, w, vr, vl


@numba.njit(cache=True)
def limit_acceleration(
    e: np.ndarray, v: float, w: float, vr: float, vl: float
) -> tuple[float, float, float, float]:
    """:func:`navsim.robot.limit_acceleration` from the applied command in ``e`` to (v, w)."""
    tv, tw = v, w
    if not math.isnan(e[MAX_ACCEL]):
        dv = e[MAX_ACCEL] * e[CONTROL_DT]
        v = _smaller(_larger(v, e[APPLIED_V] - dv), e[APPLIED_V] + dv)
    if not math.isnan(e[MAX_YAW_ACCEL]):
        dw = e[MAX_YAW_ACCEL] * e[CONTROL_DT]
        w = _smaller(_larger(w, e[APPLIED_W] - dw), e[APPLIED_W] + dw)
    if v == tv and w == tw:
        return tv, tw, vr, vl
    half = 0.5 * e[WHEEL_BASE]
    return v, w, v + half * w, v - half * w


@numba.njit(cache=True)
def terminate(e: np.ndarray, t: float, x: float, y: float) -> int:
    """:func:`navsim.episode.termination.termination_code` on the progress in ``e`` (updated)."""
    dx, dy = x - e[GOAL_X], y - e[GOAL_Y]
    d = math.sqrt(dx * dx + dy * dy)
    if d <= e[TOLERANCE]:
        return GOAL
    eps = 1e-9 * e[CONTROL_DT]
    start = e[TIMER_START]
    if not math.isnan(start) and t - start >= e[MAX_TIME] - eps:
        return TIMEOUT
    if math.isnan(start) and t >= e[MAX_TIME] - eps:
        return IDLE_TIMEOUT
    if d < e[BEST_DISTANCE] - e[STUCK_PROGRESS]:
        e[BEST_DISTANCE], e[BEST_TIME] = d, t
        return RUNNING
    if not math.isnan(e[STUCK_TIME]) and t - e[BEST_TIME] >= e[STUCK_TIME] - eps:
        return STUCK
    return RUNNING


@numba.njit(cache=True)
def record(  # noqa: PLR0913
    e: np.ndarray,
    rd: np.ndarray,
    k: int,
    t: float,
    state: np.ndarray,
    v_cmd: float,
    w_cmd: float,
    act_time: float,
    last_min: float,
) -> None:
    """Row ``k`` of the recorder ``rd`` at time ``t`` [s]: the trajectory row and the movers.

    The pose is the state's row 0 with its heading wrapped as :meth:`navsim.world.World.observe`
    wraps it; the command columns are the recorder's (:data:`navsim.episode.recorder.ROW_COLUMNS`,
    then the shortest reading).
    """
    row = f64_2d(rd, ROWS)[k]
    half = 0.5 * e[WHEEL_BASE]
    row[0], row[1], row[2] = t, state[0, 0], state[0, 1]
    row[3] = (state[0, 2] + math.pi) % _TWO_PI - math.pi
    row[4], row[5], row[6], row[7] = v_cmd, w_cmd, e[APPLIED_V], e[APPLIED_W]
    row[8], row[9] = v_cmd + half * w_cmd, v_cmd - half * w_cmd
    row[10], row[11], row[12], row[13] = e[APPLIED_VR], e[APPLIED_VL], act_time, last_min
    if state.shape[0] > 1:  # the moving obstacles' whole rows
        f64_1d(rd, TIMES)[k] = t
        states = f64_2d(rd, STATES)[k]
        width = state.shape[1]
        for i in range(1, state.shape[0]):
            for c in range(width):
                states[(i - 1) * width + c] = state[i, c]


@numba.njit(cache=True)
def control_period(  # noqa: PLR0913
    n: int,
    steps: int,
    h: float,
    v_cmd: float,
    w_cmd: float,
    d: np.ndarray,
    scan: bool,
    ranges: np.ndarray,
    act_time: float,
    last_min: float,
    e: np.ndarray,
    rd: np.ndarray,
    k: int,
    rule: bool,
) -> tuple[float, int]:
    """One control period for the command (``v_cmd`` [m/s], ``w_cmd`` [rad/s]).

    The first eight arguments are :func:`navsim._physkernel.period`'s (the world's descriptor
    ``d``; ``n`` steps of ``h`` [s] after ``steps`` done), then the controller's ``act_time``
    [s], the observation's shortest reading ``last_min`` [m] (NaN: none), the episode state
    ``e`` and the recorder's descriptor ``rd`` with the row ``k`` to write, and whether to
    check the termination rule at the new state (``rule``; else the code is
    :data:`~navsim.episode.termination.RUNNING` and the progress untouched). An empty
    ``ranges`` with ``scan`` puts the scan in the recorder's row ``k`` of scans instead.
    Returns the scan's shortest reading [m] (NaN without a scan) and the termination code of
    the new state.
    """
    v, w, vr, vl = saturate(e, v_cmd, w_cmd)
    if not (math.isnan(e[MAX_ACCEL]) and math.isnan(e[MAX_YAW_ACCEL])):
        v, w, vr, vl = limit_acceleration(e, v, w, vr, vl)
    e[APPLIED_V], e[APPLIED_W], e[APPLIED_VR], e[APPLIED_VL] = v, w, vr, vl
    state = f64_2d(d, _STATE)
    record(e, rd, k, steps * h, state, v_cmd, w_cmd, act_time, last_min)
    if scan and ranges.shape[0] == 0:  # the block's row of k (its first row is rd's last)
        ranges = f64_2d(rd, SCANS)[k - rd[3 * SCANS + 3]]
    shortest = period(n, steps, h, v, w, d, scan, ranges)
    if not rule:
        return shortest, RUNNING
    return shortest, terminate(e, (steps + n) * h, state[0, 0], state[0, 1])


def entry_point(dispatcher: Any, args: tuple) -> Any:
    """``dispatcher``'s compiled function for arguments of the types of ``args``, called direct.

    A numba dispatcher types every argument at every call (about 0.3 us of 0.7 for
    :func:`control_period`'s 13); its compiled overload's entry point only converts them. For a
    loop that calls it again and again with arguments of the same types, after one call
    through the dispatcher (which compiles or loads that overload). The dispatcher itself when
    it has no such overload.
    """
    overload = dispatcher.overloads.get(tuple(numba.typeof(a) for a in args))
    return dispatcher if overload is None else overload.entry_point
