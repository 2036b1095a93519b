"""Compiled (numba) control step of ``fuzzy_vfh_plus``: one act()'s whole decision in one call.

:func:`step_kernel` is the twin of ``_fuzzy_vfh_plus_step.control_step`` with
``compiled=False``, which chains the readable steps: ``_fuzzy_vfh_plus_steer.steer`` (C's
danger, the guard, steering at the goal, yielding to movers, the held direction, the vacant
intervals and the size test, the choice all round, the turn on the spot), the fuzzy
controller (``controllers.fuzzy.SingletonFIS``), the yaw limits and the arc check
(``_fuzzy_vfh_plus_guard.arc_speed``, compiled in ``_fuzzy_vfh_plus_kernel``). The helpers
carry the twin's names with a leading underscore and do the same operations in the same
order (no fastmath; ``math`` lowers to the C library's, as the twins' ``math``, ``np.hypot``).
Bitwise equality: ``tests/controllers/test_fuzzy_vfh_plus_step.py``. The guard's scores
come from :mod:`controllers._fuzzy_vfh_plus_kernel`, the interval rules from
:mod:`controllers._fuzzy_vfh_kernel` (fuzzy-vfh's, the same rules). ``cache=True``.

The fixed inputs come packed in a configuration array (slots below, filled by
``_fuzzy_vfh_plus_step.config_array``); the result is an array of the slots ``PHI`` ..
``N_VACANT``, then the merged danger and the vacant intervals.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from controllers._fuzzy_vfh_kernel import _candidate_intervals, _interval_key, _key_less
from controllers._fuzzy_vfh_plus_kernel import (
    TWO_PI,
    arc_speed_kernel,
    best_all_round_kernel,
    c_points,
    guard_danger,
    pads,
    path_below,
    path_score,
)
from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)

# Slots of the configuration array (SteerConfig's fields, then the limits, the arc, the FIS).
R_R, NEED, MARGIN, TIE, BY_TARGET, GUARD, GO_STRAIGHT, RAY_TO_GOAL, KEEP, AIM_MARGIN = range(10)
SAMPLES, STEP, N_STEPS, SPEED, TURN_FIRST, GOAL_SLACK, LEAVE_MARGIN = range(10, 17)
LIMIT_RATE, RATE, LIMIT_ACCEL, ACCEL, ARC_CHECK, ARC_MARGIN, CLIP, FIS_LO, FIS_HI = range(17, 26)
TURN_COST = 26
N_CONFIG = 27
# Slots of the result: the Decision's scalars, the fuzzy output, the command, the arc's factor,
# how many merged danger and vacant intervals follow (danger lo, hi, then vacant lo, hi).
PHI, LO, HI, MODE, N_DANGER, FIRST, FACTOR, W_FIS, W, V, SCALE, N_MERGED, N_VACANT = range(13)
N_OUT = 13
#: Points of the driven arc the arc check tests (``arc_speed``'s default).
ARC_STEPS = 4


@numba.njit(cache=True, nogil=True)
def step_kernel(  # noqa: PLR0913
    cobs, gobs, clo, chi, inside, points, tables, circles, slow, slow_circles, factors, fis,
    cfg, target, goal_dist, D, half, committed, straight, blocked, spot, hit, grid, wait,
    w_prev, period,
):  # type: ignore[no-untyped-def]  # fmt: skip
    """The result of one control step, packed (see the slots above and the module docstring).

    ``points``: ``cobs`` are scan points and C's danger is computed here; otherwise it is
    given (``clo``, ``chi`` merged, ``inside`` the obstacles meeting C). ``tables`` /
    ``circles``: the guard's paths (2, directions, steps, 2) and their circles;
    ``slow`` / ``slow_circles`` / ``factors``: ``yield_to_movers``' driving-on paths per
    speed factor. The rest are ``steer``'s arguments, ``obs.w`` [rad/s] and the period [s].
    """
    step = cfg[STEP]
    n = _steps_to(goal_dist, cfg[SPEED], 1.0, step, int(cfg[N_STEPS]))
    if points:
        clo, chi, inside = c_points(cobs, D, half)
    guard = cfg[GUARD] != 0.0
    budget, dlo, dhi = guard_danger(
        clo, chi, gobs, tables[0], circles[0], step, n, int(cfg[SAMPLES]), cfg[R_R],
        cfg[MARGIN], guard,
    )  # fmt: skip
    most = (
        tables.shape[2] if slow.shape[0] == 0 or tables.shape[2] > slow.shape[2] else slow.shape[2]
    )
    pad, seed = pads(gobs, budget, cfg[R_R], most * step)
    phi, lo, hi, mode, factor, vlo, vhi = _direction(
        cobs, gobs, inside, clo, chi, budget, dlo, dhi, tables, circles, slow, slow_circles,
        factors, cfg, target, goal_dist, n, committed, straight, blocked, spot, hit, grid,
        wait, pad, seed,
    )  # fmt: skip
    if mode == 3 and guard or mode == 4 and spot:
        first = True  # chosen all round for after a turn on the spot
    else:
        first = guard and _turn_first(phi, gobs, budget, tables, circles, cfg, pad, seed)
    nd = dlo.shape[0]
    nv = vlo.shape[0]
    out = np.empty(N_OUT + 2 * (nd + nv))
    out[PHI], out[LO], out[HI], out[MODE] = phi, lo, hi, mode
    out[N_DANGER], out[FIRST], out[FACTOR] = clo.shape[0], 1.0 if first else 0.0, factor
    out[N_MERGED], out[N_VACANT] = nd, nv
    out[N_OUT : N_OUT + nd] = dlo
    out[N_OUT + nd : N_OUT + 2 * nd] = dhi
    out[N_OUT + 2 * nd : N_OUT + 2 * nd + nv] = vlo
    out[N_OUT + 2 * nd + nv :] = vhi
    out[W_FIS] = _fis(phi, fis, cfg)
    out[W] = _limit(out[W_FIS], w_prev, period, cfg)
    if first and abs(phi) > cfg[TURN_FIRST]:
        out[V], out[SCALE] = 0.0, 0.0  # turning on the spot
    elif cfg[ARC_CHECK] == 0.0 or gobs.shape[1] == 0:
        out[V], out[SCALE] = cfg[SPEED] * factor, 1.0
    else:
        out[V], out[SCALE] = arc_speed_kernel(
            out[W], period, gobs, cfg[SPEED] * factor, cfg[R_R], cfg[ARC_MARGIN], ARC_STEPS
        )
    return out


@numba.njit(cache=True, nogil=True)
def _direction(  # noqa: PLR0913
    cobs, gobs, inside, clo, chi, budget, dlo, dhi, tables, circles, slow, slow_circles,
    factors, cfg, target, goal_dist, n, committed, straight, blocked, spot, hit, grid, wait,
    pad, seed,
):  # type: ignore[no-untyped-def]  # fmt: skip
    """``_fuzzy_vfh_plus_steer._direction``: (phi, lo, hi, mode, factor, vacant lo, hi)."""
    nan = math.nan
    none = np.empty(0)
    guard = cfg[GUARD] != 0.0
    keep = cfg[KEEP] != 0.0
    band = cfg[GOAL_SLACK] if keep else 0.0
    slack = -band if straight else band
    if guard and blocked:
        phi = best_all_round_kernel(
            tables[1], circles[1], cfg[STEP], n, gobs, budget, cfg[R_R], grid, target,
            cfg[GOAL_SLACK], cfg[TURN_COST],
        )  # fmt: skip
        return phi, nan, nan, 3, 1.0, none, none
    mode, factor = _goal_mode(
        gobs, budget, tables, circles, slow, slow_circles, factors, cfg, target, goal_dist,
        straight, hit, slack, wait, pad, seed,
    )  # fmt: skip
    if mode >= 0:
        return target, nan, nan, mode, factor, none, none
    if dlo.shape[0] == 0:  # eq. (3): nothing in the way
        return target, nan, nan, 0, 1.0, none, none
    if committed == committed and (keep or spot and guard):
        turning = spot and abs(committed) > cfg[TURN_FIRST]  # after the turn: driving counts
        hold = cfg[GOAL_SLACK] if spot else band
        if _still_valid(
            committed, clo, chi, gobs, budget, tables, circles, n, cfg, -hold, turning, pad, seed
        ):
            return committed, nan, nan, 4, 1.0, none, none
    return _interval_mode(
        cobs, gobs, inside, budget, dlo, dhi, tables, circles, cfg, target, goal_dist, n, grid
    )


@numba.njit(cache=True, nogil=True)
def _goal_mode(  # noqa: PLR0913
    gobs, budget, tables, circles, slow, slow_circles, factors, cfg, target, goal_dist,
    straight, hit, slack, wait, pad, seed,
):  # type: ignore[no-untyped-def]  # fmt: skip
    """(1, 1.0): steer at the goal; (5, factor): slowed; (6, 0.0): waiting; (-1, 1.0): neither."""
    leave = straight or not goal_dist >= hit - cfg[LEAVE_MARGIN]  # Bug2's leaving rule
    if cfg[GO_STRAIGHT] == 0.0 or not leave:
        return -1, 1.0
    if _goal_is_clear(target, goal_dist, gobs, budget, tables, circles, 0, cfg, slack, 1.0, pad, seed):  # fmt: skip
        return 1, 1.0
    if factors.shape[0] > 0 and _movers_block(
        target, goal_dist, gobs, budget, tables, circles, cfg, slack
    ):
        for i in range(factors.shape[0]):  # does a slower speed let the movers pass?
            if _goal_is_clear(
                target, goal_dist, gobs, budget, slow, slow_circles, i, cfg, slack, factors[i],
                pad, seed,
            ):  # fmt: skip
                return 5, factors[i]
    last = factors.shape[0] - 1
    if wait and last >= 0 and factors[last] == 0.0:  # _may_stand
        if cfg[GUARD] == 0.0 or not _bearing_below(
            slow, slow_circles, last, target, cfg[STEP], slow.shape[2], gobs, budget, cfg[R_R],
            pad, seed, slack,
        ):  # fmt: skip
            return 6, 0.0
    return -1, 1.0


@numba.njit(cache=True, nogil=True)
def _steps_to(goal_dist, speed, factor, step, most):  # type: ignore[no-untyped-def]
    if not speed * factor > 0.0:
        return most
    n = int(math.ceil(goal_dist / (speed * factor * step)))
    return n if n < most else most


@numba.njit(cache=True, nogil=True)
def _bearing_score(tables, circles, which, bearing, step, n, obstacles, budget, r_r, pad, seed):  # type: ignore[no-untyped-def]
    """``bearing_scores``' score of table ``which`` toward any ``bearing`` [rad]."""
    n_dirs = tables.shape[1]
    m = int(math.floor((bearing + math.pi) * n_dirs / TWO_PI + 0.5)) % n_dirs
    d = bearing - (-math.pi + m * (TWO_PI / n_dirs))
    return path_score(
        tables[which], circles[which], m, step, n, obstacles, budget, r_r, math.cos(d),
        math.sin(d), pad, seed,
    )  # fmt: skip


@numba.njit(cache=True, nogil=True)
def _bearing_below(
    tables, circles, which, bearing, step, n, obstacles, budget, r_r, pad, seed, threshold
):  # type: ignore[no-untyped-def]  # noqa: PLR0913
    """:func:`_bearing_score` < ``threshold`` [m], exactly (``path_below``)."""
    n_dirs = tables.shape[1]
    m = int(math.floor((bearing + math.pi) * n_dirs / TWO_PI + 0.5)) % n_dirs
    d = bearing - (-math.pi + m * (TWO_PI / n_dirs))
    return path_below(
        tables[which], circles[which], m, step, n, obstacles, budget, r_r, math.cos(d),
        math.sin(d), pad, seed, threshold,
    )  # fmt: skip


@numba.njit(cache=True, nogil=True)
def _goal_is_clear(
    target, goal_dist, gobs, budget, tables, circles, which, cfg, slack, factor, pad, seed
):  # type: ignore[no-untyped-def]  # noqa: PLR0913
    r_r = cfg[R_R]
    clear = _segment_clearance(target, gobs, goal_dist, budget, factor < 1.0)
    if clear < r_r + slack:
        return False
    if cfg[GUARD] == 0.0:
        return True
    n = _steps_to(goal_dist, cfg[SPEED], factor, cfg[STEP], tables.shape[2])
    return not _bearing_below(
        tables, circles, which, target, cfg[STEP], n, gobs, budget, r_r, pad, seed, slack
    )


@numba.njit(cache=True, nogil=True)
def _movers_block(target, goal_dist, gobs, budget, tables, circles, cfg, slack):  # type: ignore[no-untyped-def]  # noqa: PLR0913
    """Steering at the goal at full speed would pass the static obstacles: movers block it."""
    m = gobs.shape[1]
    static = np.empty(m, np.int64)
    ns = 0
    for j in range(m):
        if gobs[3, j] == 0.0 and gobs[4, j] == 0.0:
            static[ns] = j
            ns += 1
    if ns == m:
        return False
    sub = np.empty((5, ns))
    bsub = np.empty(ns)
    for i in range(ns):
        for r in range(5):
            sub[r, i] = gobs[r, static[i]]
        bsub[i] = budget[static[i]]
    pad, seed = pads(sub, bsub, cfg[R_R], tables.shape[2] * cfg[STEP])
    return _goal_is_clear(
        target, goal_dist, sub, bsub, tables, circles, 0, cfg, slack, 1.0, pad, seed
    )


@numba.njit(cache=True, nogil=True, inline="always")
def _point_clearance(ux, uy, obs, j, length):  # type: ignore[no-untyped-def]
    """Obstacle ``j``'s distance to the segment of ``length`` along (ux, uy), less its radius.

    Infinite when it is not ahead (its projection on the ray is not positive).
    """
    qx = obs[0, j]
    qy = obs[1, j]
    t = qx * ux + qy * uy
    if not t > 0.0:
        return math.inf
    if t > length:
        t = length
    return math.hypot(qx - t * ux, qy - t * uy) - obs[2, j]


@numba.njit(cache=True, nogil=True)
def _segment_clearance(theta, obs, length, budget, static_only):  # type: ignore[no-untyped-def]
    """``_fuzzy_vfh_plus_rules.segment_clearance`` over every obstacle, less its budget."""
    ux = math.cos(theta)
    uy = math.sin(theta)
    best = math.inf
    for j in range(obs.shape[1]):
        if static_only and not (obs[3, j] == 0.0 and obs[4, j] == 0.0):
            continue
        d = _point_clearance(ux, uy, obs, j, length) - budget[j]
        if d < best:
            best = d
    return best


@numba.njit(cache=True, nogil=True)
def _size_clearance(theta, obs, idx, length):  # type: ignore[no-untyped-def]
    """``segment_clearance`` without budgets over the obstacles ``idx`` (the size test)."""
    ux = math.cos(theta)
    uy = math.sin(theta)
    best = math.inf
    for i in range(idx.shape[0]):
        d = _point_clearance(ux, uy, obs, idx[i], length)
        if d < best:
            best = d
    return best


@numba.njit(cache=True, nogil=True)
def _still_valid(phi, clo, chi, gobs, budget, tables, circles, n, cfg, slack, spot, pad, seed):  # type: ignore[no-untyped-def]  # noqa: PLR0913
    if not spot:  # C turns with the robot: while it turns on the spot C does not count
        for i in range(clo.shape[0]):
            if clo[i] <= phi <= chi[i]:
                return False
    if cfg[GUARD] == 0.0:
        return True
    which = 1 if spot else 0
    return not _bearing_below(
        tables, circles, which, phi, cfg[STEP], n, gobs, budget, cfg[R_R], pad, seed, slack
    )


@numba.njit(cache=True, nogil=True)
def _turn_first(phi, gobs, budget, tables, circles, cfg, pad, seed):  # type: ignore[no-untyped-def]
    n = int(cfg[N_STEPS])
    a = _bearing_score(tables, circles, 0, phi, cfg[STEP], n, gobs, budget, cfg[R_R], pad, seed)
    b = _bearing_score(tables, circles, 1, phi, cfg[STEP], n, gobs, budget, cfg[R_R], pad, seed)
    return a < 0.0 and b > a


@numba.njit(cache=True, nogil=True)
def _interval_mode(
    cobs, gobs, inside, budget, dlo, dhi, tables, circles, cfg, target, goal_dist, n, grid
):  # type: ignore[no-untyped-def]  # noqa: PLR0913
    """The vacant intervals, the size test, the rule's choice; none: the guard's all round."""
    nd = dlo.shape[0]
    vlo = np.empty(nd + 2)
    vhi = np.empty(nd + 2)
    nv = _candidate_intervals(dlo, dhi, nd, vlo, vhi)
    vlo, vhi = vlo[:nv].copy(), vhi[:nv].copy()
    length = goal_dist if cfg[RAY_TO_GOAL] != 0.0 else math.inf
    by_target, tie = cfg[BY_TARGET] != 0.0, int(cfg[TIE])
    clear = np.empty(nv)
    k = -1
    bp = bt = bs = 0.0
    for i in range(nv):
        clear[i] = _size_clearance(0.5 * (vlo[i] + vhi[i]), cobs, inside, length)
        if clear[i] >= cfg[NEED]:  # choose: the rule's first that passes
            p, t, s = _interval_key(vlo[i], vhi[i], target, by_target, tie)
            if k < 0 or _key_less(p, t, s, i, bp, bt, bs, k):
                k, bp, bt, bs = i, p, t, s
    guard = cfg[GUARD] != 0.0
    if guard and vlo[0] == vhi[0]:  # the whole front is danger: no interval at all
        k = -1
    if k >= 0:
        return _aim(vlo[k], vhi[k], target, cfg[AIM_MARGIN]), vlo[k], vhi[k], 2, 1.0, vlo, vhi
    if guard:  # nothing passes: the direction the guard likes best, all round
        phi = best_all_round_kernel(
            tables[1], circles[1], cfg[STEP], n, gobs, budget, cfg[R_R], grid, target,
            cfg[GOAL_SLACK], cfg[TURN_COST],
        )  # fmt: skip
        return phi, math.nan, math.nan, 3, 1.0, vlo, vhi
    k = 0
    for i in range(1, nv):  # the paper: the largest clearance (the first of equals)
        if clear[i] > clear[k]:
            k = i
    return _aim(vlo[k], vhi[k], target, cfg[AIM_MARGIN]), vlo[k], vhi[k], 3, 1.0, vlo, vhi


@numba.njit(cache=True, nogil=True)
def _aim(lo, hi, target, margin):  # type: ignore[no-untyped-def]
    if margin != margin:  # NaN: the paper's middle
        return 0.5 * (lo + hi)
    a = lo + margin
    b = hi - margin
    if a > b:
        return 0.5 * (lo + hi)
    return a if target < a else (b if target > b else target)


@numba.njit(cache=True, nogil=True)
def _fis(x, fis, cfg):  # type: ignore[no-untyped-def]
    """``SingletonFIS.__call__``; ``fis`` rows: centres, -1 / (2 sigma^2), outputs."""
    if cfg[CLIP] != 0.0:
        lo = cfg[FIS_LO]
        hi = cfg[FIS_HI]
        x = lo if x < lo else (hi if x > hi else x)
    num = 0.0
    den = 0.0
    for i in range(fis.shape[1]):
        d = x - fis[0, i]
        g = math.exp(fis[1, i] * d * d)
        num += g * fis[2, i]
        den += g
    return num / den if den > 0.0 else 0.0


@numba.njit(cache=True, nogil=True)
def _limit(w, w_prev, period, cfg):  # type: ignore[no-untyped-def]
    """The yaw-rate and yaw-acceleration limits, as Python's ``max(lo, min(hi, w))``."""
    if cfg[LIMIT_RATE] != 0.0:
        top = cfg[RATE]
        w = w if w < top else top
        w = w if w > -top else -top
    if cfg[LIMIT_ACCEL] != 0.0:
        dw = cfg[ACCEL] * period
        top = w_prev + dw
        w = w if w < top else top
        bottom = w_prev - dw
        w = w if w > bottom else bottom
    return w
