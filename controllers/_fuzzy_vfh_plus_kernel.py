"""Compiled (numba) guard of ``fuzzy_vfh_plus``: C's danger and the guard's scores per call.

Two kernels, each the twin of readable functions above it (the same operations in the same
order, no fastmath, ``math.hypot``/``math.sqrt``/``math.cos``/``math.sin``/``math.atan2``
lowering to the C library's, which the twins call too). Bitwise equality:
``tests/controllers/test_fuzzy_vfh_plus_kernels.py``. The scan's tracking has its own
kernel module, :mod:`controllers._fuzzy_vfh_plus_track_kernel`.

* :func:`danger_kernel`: C's danger intervals of the scan points, the obstacles' budgets,
  the guard's scores of the front directions and all danger intervals, merged; twins
  ``circle_danger``, ``budgets``, ``guard_scores``, ``runs_below`` and ``merge_sorted``;
* :func:`best_all_round_kernel`: the guard's score of every direction all round after a turn
  on the spot, and the one :func:`~controllers._fuzzy_vfh_plus_steer.best_direction` picks;
  twin :func:`controllers._fuzzy_vfh_plus_steer.best_all_round` with ``compiled=False``.

``cache=True`` keeps the compiled code on disk.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from controllers._fuzzy_shared_kernel import merge_sorted, obstacle_clearance

HALF_PI = 0.5 * math.pi
TWO_PI = 2.0 * math.pi
#: Slack [m] below an obstacle's current clearance that still counts as "not approaching"
#: (``_fuzzy_vfh_plus_guard.SLACK``; the kernel layer cannot import it).
SLACK = 1e-4
#: Rounding allowance [m] of the lower bounds that let the guard skip far obstacles.
BOUND_MARGIN = 1e-9
#: Near-tie of the best guard score when no direction is safe [m] (as ``best_direction``).
NEAR_TIE = 5e-4


@numba.njit(cache=True, nogil=True)
def best_all_round_kernel(  # noqa: PLR0913
    table: np.ndarray,  # (directions, steps, 2): the paths after a turn on the spot
    step: float,
    n_steps: int,
    obstacles: np.ndarray,  # (5, n): x, y, radius, vx, vy
    budget: np.ndarray,
    r_r: float,
    grid: float,
    prefer: float,
    slack: float,
) -> float:
    """The bearing [rad] ``best_all_round`` returns (the twin's arguments, unpacked)."""
    m_all = table.shape[0]
    spacing = TWO_PI / m_all
    scores = np.empty(m_all)
    bearings = np.empty(m_all)
    base, seed = _bounds(obstacles, budget, r_r, n_steps * step)
    for m in range(m_all):
        b = (-math.pi + m * spacing - grid + math.pi) % TWO_PI - math.pi
        bearings[m] = b
        k = int(math.floor((b + math.pi) * m_all / TWO_PI + 0.5)) % m_all  # direction_index
        d = b - (-math.pi + k * (TWO_PI / m_all))
        c = math.cos(d)
        s = math.sin(d)
        scores[m] = _path_clearance(
            table, k, step, n_steps, obstacles, budget, r_r, c, s, base, seed
        )
    top = scores[0]
    for m in range(1, m_all):
        if scores[m] > top:
            top = scores[m]
    low = slack if top >= slack else top - NEAR_TIE
    best = 0.0
    best_d = math.inf
    for m in range(m_all):
        if scores[m] >= low:
            th = bearings[m]
            dd = abs((th - prefer + math.pi) % TWO_PI - math.pi)
            if dd < best_d:
                best = th
                best_d = dd
    return best


@numba.njit(cache=True, nogil=True)
def _bounds(obstacles, budget, r_r, horizon):  # type: ignore[no-untyped-def]
    """Per obstacle a lower bound of its clearance plus a path's reach; the least one's index.

    Over t <= ``horizon`` an obstacle's centre stays within |v| t of where it is, and a path
    point within its distance (the reach) from the robot: (clearance - budget) >= |o| -
    |v| horizon - reach - radius - r_r - budget, less :data:`BOUND_MARGIN` for rounding.
    """
    n = obstacles.shape[1]
    base = np.empty(n)
    seed = -1
    for j in range(n):
        speed = math.hypot(obstacles[3, j], obstacles[4, j])
        base[j] = (
            math.hypot(obstacles[0, j], obstacles[1, j])
            - speed * horizon
            - obstacles[2, j]
            - r_r
            - budget[j]
            - BOUND_MARGIN
        )
        if seed < 0 or base[j] < base[seed]:
            seed = j
    return base, seed


@numba.njit(cache=True, nogil=True, inline="always")
def _path_clearance(table, k, step, n_steps, obstacles, budget, r_r, c, s, base, seed):  # type: ignore[no-untyped-def]
    """The twin's ``path_clearance`` of path ``k``, skipping obstacles that cannot be nearest.

    The obstacle with the least bound (``seed``) is measured first; any other whose bound
    exceeds that clearance is strictly farther than the least clearance, so skipping it
    changes neither the minimum nor which obstacle gives it (the same float, bit for bit).
    """
    if seed < 0:
        return math.inf
    reach = 0.0
    for i in range(n_steps):
        h = math.hypot(table[k, i, 0], table[k, i, 1])
        if h > reach:
            reach = h
    cut = obstacle_clearance(table, k, step, n_steps, obstacles, budget, r_r, c, s, seed)
    best = math.inf
    for j in range(obstacles.shape[1]):
        if j == seed:
            clear = cut
        elif base[j] - reach > cut:
            continue
        else:
            clear = obstacle_clearance(table, k, step, n_steps, obstacles, budget, r_r, c, s, j)
        if clear < best:
            best = clear
    return best


@numba.njit(cache=True, nogil=True)
def danger_kernel(  # noqa: PLR0913
    cobs: np.ndarray,  # (5, n) scan points (radius 0)
    gobs: np.ndarray,  # (5, m) the guard's obstacles
    D: float,
    half: float,
    table: np.ndarray,  # (directions, steps, 2): the paths driving on
    step: float,
    n_steps: int,
    samples: int,
    r_r: float,
    margin: float,
    guard: bool,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(C's danger lo, hi, the points inside C, the budgets, all danger lo, hi) of scan points.

    The twins, in ``_fuzzy_vfh_plus_steer._direction``'s order: ``circle_danger`` (points
    only), ``budgets``, ``guard_scores`` (with ``guard``), ``runs_below``, ``merge_sorted``.
    """
    n = cobs.shape[1]
    lo = np.empty(n)
    hi = np.empty(n)
    inside = np.empty(n, np.int64)
    ni = 0
    for j in range(n):  # circle_danger: a point inside C is danger over its beam
        xj = cobs[0, j]
        yj = cobs[1, j]
        if xj * xj + yj * yj < D * xj:
            b = math.atan2(yj, xj)
            lo[ni] = b - half
            hi[ni] = b + half
            inside[ni] = j
            ni += 1
    nc = merge_sorted(lo, hi, ni)
    m = gobs.shape[1]
    budget = np.empty(m)
    for j in range(m):  # budgets
        now = math.hypot(gobs[0, j], gobs[1, j]) - gobs[2, j] - r_r - SLACK
        budget[j] = margin if margin < now else now
    dlo = np.empty(nc + samples + 1)
    dhi = np.empty(nc + samples + 1)
    for i in range(nc):
        dlo[i] = lo[i]
        dhi[i] = hi[i]
    nd = nc
    if guard:
        first = (samples - 1) // 2
        scores = np.empty(samples)
        base, seed = _bounds(gobs, budget, r_r, n_steps * step)
        for k in range(samples):  # guard_scores
            scores[k] = _path_clearance(
                table, first + k, step, n_steps, gobs, budget, r_r, 1.0, 0.0, base, seed
            )
        nd = _runs_below(scores, samples, dlo, dhi, nd)
    nd = merge_sorted(dlo, dhi, nd)
    return (
        lo[:nc].copy(),
        hi[:nc].copy(),
        inside[:ni].copy(),
        budget,
        dlo[:nd].copy(),
        dhi[:nd].copy(),
    )


@numba.njit(cache=True, nogil=True)
def _runs_below(scores, samples, lo, hi, k):  # type: ignore[no-untyped-def]
    step = math.pi / (samples - 1)
    run = -1
    for i in range(samples + 1):
        bad = i < samples and scores[i] < 0.0
        if bad and run < 0:
            run = i
        elif not bad and run >= 0:
            a = -HALF_PI + (run - 0.5) * step
            b = -HALF_PI + (i - 0.5) * step
            lo[k] = a if a > -HALF_PI else -HALF_PI
            hi[k] = b if b < HALF_PI else HALF_PI
            k += 1
            run = -1
    return k
