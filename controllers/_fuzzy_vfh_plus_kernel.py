"""Compiled (numba) guard of ``fuzzy_vfh_plus``: C's danger, budgets and the guard's scores.

The building blocks of the whole control step
(:func:`controllers._fuzzy_vfh_plus_step_kernel.step_kernel`), each the twin of readable
functions (the same operations in the same order, no fastmath, ``math.hypot``/
``math.sqrt``/``math.cos``/``math.sin``/``math.atan2`` lowering to the C library's, which
the twins call too). Bitwise equality: ``tests/controllers/test_fuzzy_vfh_plus_kernels.py``.
The scan's tracking has its own kernel module, :mod:`controllers._fuzzy_vfh_plus_track_kernel`.

* :func:`c_points`: C's merged danger intervals of the scan points and the points inside C;
  twin ``_fuzzy_vfh_plus_rules.circle_danger`` (points only);
* :func:`guard_danger`: the obstacles' budgets, the guard's scores of the front directions
  and all danger intervals, merged; twins ``budgets``, ``guard_scores``, ``runs_below``,
  ``merge_sorted``;
* :func:`danger_kernel`: the two above in one call (what ``_direction`` does first);
* :func:`path_score`: one path's guard score (twin ``_fuzzy_vfh_plus_guard.path_clearance``);
* :func:`arc_speed_kernel`: the arc check (twin ``_fuzzy_vfh_plus_guard.arc_speed``);
* :func:`best_all_round_kernel`: the guard's score of every direction all round after a turn
  on the spot, and the one ``best_direction`` picks; twin
  :func:`controllers._fuzzy_vfh_plus_steer.best_all_round` with ``compiled=False``.

The scores skip what cannot be the nearest: every path of a table, and each run of
:data:`CHUNK` of its points, lies in a circle (``circles``,
:func:`controllers._fuzzy_vfh_plus_guard.path_circles`, per episode), so an obstacle (or a
run) farther from it than the best clearance so far plus the circle's radius, the
obstacle's radius, its reach over the horizon and its budget cannot give a smaller
clearance. The squared distances leave out what cannot change them (a rotation by exactly
0, the motion of a static obstacle: a zero's sign at most). The minimum is the same float,
bit for bit (the bounds carry :data:`BOUND_MARGIN` for rounding). ``cache=True`` keeps the
compiled code on disk.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from controllers._fuzzy_shared_kernel import merge_sorted
from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)

HALF_PI = 0.5 * math.pi
TWO_PI = 2.0 * math.pi
#: Slack [m] below an obstacle's current clearance that still counts as "not approaching"
#: (``_fuzzy_vfh_plus_guard.SLACK``; the kernel layer cannot import it).
SLACK = 1e-4
#: Rounding allowance [m] of the lower bounds that let the guard skip far obstacles.
BOUND_MARGIN = 1e-9
#: Points of a path per enclosing circle after the first (``path_circles``' chunk).
CHUNK = 6
#: Near-tie of the best guard score when no direction is safe [m] (as ``best_direction``).
NEAR_TIE = 5e-4


@numba.njit(cache=True, nogil=True)
def best_all_round_kernel(  # noqa: PLR0913
    table: np.ndarray,  # (directions, steps, 2): the paths after a turn on the spot
    circles: np.ndarray,  # (directions, 3): each path's enclosing circle
    step: float,
    n_steps: int,
    obstacles: np.ndarray,  # (5, n): x, y, radius, vx, vy
    budget: np.ndarray,
    r_r: float,
    grid: float,
    prefer: float,
    slack: float,
    turn_cost: float,
) -> float:
    """The bearing [rad] ``best_all_round`` returns (the twin's arguments, unpacked)."""
    m_all = table.shape[0]
    spacing = TWO_PI / m_all
    scores = np.empty(m_all)
    bearings = np.empty(m_all)
    pad, seed = pads(obstacles, budget, r_r, n_steps * step)
    for m in range(m_all):
        b = (-math.pi + m * spacing - grid + math.pi) % TWO_PI - math.pi
        bearings[m] = b
        k = int(math.floor((b + math.pi) * m_all / TWO_PI + 0.5)) % m_all  # direction_index
        d = b - (-math.pi + k * (TWO_PI / m_all))
        scores[m] = path_score(
            table, circles, k, step, n_steps, obstacles, budget, r_r, math.cos(d), math.sin(d),
            pad, seed,
        )  # fmt: skip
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
            dd = abs((th - prefer + math.pi) % TWO_PI - math.pi) + turn_cost * abs(th)
            if dd < best_d:
                best = th
                best_d = dd
    return best


@numba.njit(cache=True, nogil=True)
def pads(obstacles, budget, r_r, horizon):  # type: ignore[no-untyped-def]
    """Per obstacle what its clearance can lose beyond its distance to a path; the seed.

    Over t <= ``horizon`` [s] an obstacle's centre stays within |v| t of where it is, so its
    (clearance - budget) along a path is at least its distance to the path's points less
    ``pad`` = |v| horizon + radius + r_r + budget + :data:`BOUND_MARGIN`. The seed is the
    obstacle whose distance from the robot less its pad is least (measured first).
    """
    n = obstacles.shape[1]
    pad = np.empty(n)
    seed = -1
    least = math.inf
    for j in range(n):
        speed = math.hypot(obstacles[3, j], obstacles[4, j])
        pad[j] = speed * horizon + obstacles[2, j] + r_r + budget[j] + BOUND_MARGIN
        low = math.hypot(obstacles[0, j], obstacles[1, j]) - pad[j]
        if seed < 0 or low < least:
            seed = j
            least = low
    return pad, seed


@numba.njit(cache=True, nogil=True)
def path_score(table, circles, k, step, n_steps, obstacles, budget, r_r, c, s, pad, seed):  # type: ignore[no-untyped-def]
    """The twin's ``path_clearance`` of path ``k`` rotated by (c, s), skipping far obstacles.

    The seed is measured first; any other obstacle farther from the path's enclosing circle
    (rotated likewise) than the best clearance so far plus the circle's radius and its pad
    cannot be nearer than that clearance, so it is skipped: the minimum is the same float.
    """
    if seed < 0:
        return math.inf
    mx = circles[k, 0, 0] * c - circles[k, 0, 1] * s
    my = circles[k, 0, 0] * s + circles[k, 0, 1] * c
    rho = circles[k, 0, 2]
    front = c == 1.0 and s == 0.0  # not rotated
    best = _clearance(
        table, circles, k, step, n_steps, obstacles, budget, r_r, c, s, seed, front, pad, math.inf
    )
    for j in range(obstacles.shape[1]):
        if j == seed:
            continue
        reach = best + rho + pad[j]  # farther than this from the circle's centre: skip
        dx = obstacles[0, j] - mx
        dy = obstacles[1, j] - my
        if reach < 0.0 or dx * dx + dy * dy > reach * reach:
            continue
        clear = _clearance(
            table, circles, k, step, n_steps, obstacles, budget, r_r, c, s, j, front, pad, best
        )
        if clear < best:
            best = clear
    return best


@numba.njit(cache=True, nogil=True)
def path_below(
    table, circles, k, step, n_steps, obstacles, budget, r_r, c, s, pad, seed, threshold
):  # type: ignore[no-untyped-def]  # noqa: PLR0913
    """Whether :func:`path_score` is below ``threshold`` [m], exactly, without computing it.

    Only the obstacles (and runs of points) whose bound is below the threshold are measured,
    and the first clearance below it answers. Exact: a skipped one's clearance exceeds the
    threshold, and a measured one's is the same float as the twin's whenever it is below.
    """
    if seed < 0:
        return False
    mx = circles[k, 0, 0] * c - circles[k, 0, 1] * s
    my = circles[k, 0, 0] * s + circles[k, 0, 1] * c
    rho = circles[k, 0, 2]
    front = c == 1.0 and s == 0.0  # not rotated
    j = seed
    for i in range(obstacles.shape[1] + 1):
        if i > 0:  # the seed first, then the others in order
            j = i - 1
            if j == seed:
                continue
            reach = threshold + rho + pad[j]
            dx = obstacles[0, j] - mx
            dy = obstacles[1, j] - my
            if reach < 0.0 or dx * dx + dy * dy > reach * reach:
                continue
        clear = _clearance(
            table, circles, k, step, n_steps, obstacles, budget, r_r, c, s, j, front, pad,
            threshold,
        )  # fmt: skip
        if clear < threshold:
            return True
    return False


@numba.njit(cache=True, nogil=True, inline="always")
def _clearance(table, circles, k, step, n_steps, obstacles, budget, r_r, c, s, j, front, pad, best):  # type: ignore[no-untyped-def]
    """``obstacle_clearance`` of obstacle ``j``, or a value above ``best`` if it is above it.

    The points are taken ``CHUNK`` at a time; a chunk whose circle (``circles[k, 1 + q]``,
    rotated by (c, s)) is farther from the obstacle than ``best`` plus the circle's radius
    and the obstacle's pad holds no point nearer than ``best``, so it is skipped: the least
    squared distance is the whole path's whenever that is below ``best``.
    """
    xj = obstacles[0, j]
    yj = obstacles[1, j]
    static = obstacles[3, j] == 0.0 and obstacles[4, j] == 0.0
    extra = best + pad[j]
    low = math.inf
    for q in range(circles.shape[1] - 1):
        i0 = q * CHUNK
        if i0 >= n_steps:
            break
        i1 = i0 + CHUNK if i0 + CHUNK < n_steps else n_steps
        reach = extra + circles[k, q + 1, 2]
        mx = circles[k, q + 1, 0]
        my = circles[k, q + 1, 1]
        if not front:
            mx, my = mx * c - my * s, mx * s + my * c
        ex = xj - mx
        ey = yj - my
        if reach < 0.0 or ex * ex + ey * ey > reach * reach:
            continue  # no point of this chunk is nearer than best
        low = _chunk_low(table, k, i0, i1, step, obstacles, j, c, s, front, static, low)
    return math.sqrt(low) - obstacles[2, j] - r_r - budget[j]


@numba.njit(cache=True, nogil=True, inline="always")
def _chunk_low(table, k, i0, i1, step, obstacles, j, c, s, front, static, low):  # type: ignore[no-untyped-def]
    """The least squared distance of points ``i0 .. i1 - 1`` to obstacle ``j``, and ``low``.

    ``obstacle_clearance``'s squared distances, with what cannot change them left out: not
    rotated (``front``: c = 1, s = 0), ``px * c - py * s`` is ``px`` but for a zero's sign;
    ``static``, ``x + vx * t`` is ``x`` likewise; a zero's sign cannot change dx^2 + dy^2.
    """
    xj = obstacles[0, j]
    yj = obstacles[1, j]
    vxj = obstacles[3, j]
    vyj = obstacles[4, j]
    for i in range(i0, i1):
        px = table[k, i, 0]
        py = table[k, i, 1]
        if not front:
            px, py = px * c - py * s, px * s + py * c
        if static:
            dx = px - xj
            dy = py - yj
        else:
            t = (i + 1) * step
            dx = px - (xj + vxj * t)
            dy = py - (yj + vyj * t)
        d2 = dx * dx + dy * dy
        if d2 < low:
            low = d2
    return low


@numba.njit(cache=True, nogil=True)
def c_points(cobs, D, half):  # type: ignore[no-untyped-def]
    """(lo, hi, inside) of ``circle_danger`` for scan points: merged, and their indices."""
    n = cobs.shape[1]
    lo = np.empty(n)
    hi = np.empty(n)
    inside = np.empty(n, np.int64)
    ni = 0
    for j in range(n):  # a point inside C is danger over its beam
        xj = cobs[0, j]
        yj = cobs[1, j]
        if xj * xj + yj * yj < D * xj:
            b = math.atan2(yj, xj)
            lo[ni] = b - half
            hi[ni] = b + half
            inside[ni] = j
            ni += 1
    nc = merge_sorted(lo, hi, ni)
    return lo[:nc].copy(), hi[:nc].copy(), inside[:ni].copy()


@numba.njit(cache=True, nogil=True)
def guard_danger(clo, chi, gobs, table, circles, step, n_steps, samples, r_r, margin, guard):  # type: ignore[no-untyped-def]
    """(budgets, all danger lo, hi): C's intervals ``clo``/``chi`` merged with the guard's.

    The twins, in ``_direction``'s order: ``budgets``, ``guard_scores`` (with ``guard``),
    ``runs_below``, ``merge_sorted``.
    """
    nc = clo.shape[0]
    m = gobs.shape[1]
    budget = np.empty(m)
    for j in range(m):  # budgets
        now = math.hypot(gobs[0, j], gobs[1, j]) - gobs[2, j] - r_r - SLACK
        budget[j] = margin if margin < now else now
    dlo = np.empty(nc + samples + 1)
    dhi = np.empty(nc + samples + 1)
    for i in range(nc):
        dlo[i] = clo[i]
        dhi[i] = chi[i]
    nd = nc
    if guard:
        first = (samples - 1) // 2
        scores = np.empty(samples)  # only their signs matter (runs_below)
        pad, seed = pads(gobs, budget, r_r, n_steps * step)
        for k in range(samples):  # guard_scores
            below = path_below(
                table, circles, first + k, step, n_steps, gobs, budget, r_r, 1.0, 0.0, pad, seed,
                0.0,
            )  # fmt: skip
            scores[k] = -1.0 if below else 1.0
        nd = _runs_below(scores, samples, dlo, dhi, nd)
    nd = merge_sorted(dlo, dhi, nd)
    return budget, dlo[:nd].copy(), dhi[:nd].copy()


@numba.njit(cache=True, nogil=True)
def danger_kernel(cobs, gobs, D, half, table, circles, step, n_steps, samples, r_r, margin, guard):  # type: ignore[no-untyped-def]  # noqa: PLR0913
    """(C's danger lo, hi, the points inside C, the budgets, all danger lo, hi) of scan points.

    :func:`c_points` then :func:`guard_danger`; ``table`` (directions, steps, 2): the paths
    driving on, ``circles`` their circles (``path_circles``).
    """
    lo, hi, inside = c_points(cobs, D, half)
    budget, dlo, dhi = guard_danger(
        lo, hi, gobs, table, circles, step, n_steps, samples, r_r, margin, guard
    )
    return lo, hi, inside, budget, dlo, dhi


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


@numba.njit(cache=True, nogil=True)
def arc_speed_kernel(w, period, obstacles, speed, r_r, margin, steps):  # type: ignore[no-untyped-def]
    """``arc_speed`` (twin, ``_fuzzy_vfh_plus_guard``): (speed [m/s], its factor).

    The first of full, half and no speed whose arc over ``period`` [s], checked at
    ``steps`` points, keeps ``margin`` [m]; none: the factor with the best clearance.
    """
    m = obstacles.shape[1]
    budget = np.empty(m)
    for j in range(m):  # budgets with the arc's margin
        now = math.hypot(obstacles[0, j], obstacles[1, j]) - obstacles[2, j] - r_r - SLACK
        budget[j] = margin if margin < now else now
    best = -math.inf
    best_k = 1.0
    for k in (1.0, 0.5, 0.0):
        v = speed * k
        c = _arc_clearance(v, w, period, steps, obstacles, budget, r_r)
        if c >= 0.0:
            return v, k
        if c > best:
            best = c
            best_k = k
    return speed * best_k, best_k


@numba.njit(cache=True, nogil=True)
def _arc_clearance(v, w, period, steps, obstacles, budget, r_r):  # type: ignore[no-untyped-def]
    best = math.inf
    for j in range(obstacles.shape[1]):
        xj = obstacles[0, j]
        yj = obstacles[1, j]
        vxj = obstacles[3, j]
        vyj = obstacles[4, j]
        low = math.inf
        for i in range(1, steps + 1):
            t = period * i / steps
            if abs(w) > 1e-9:
                px = v * math.sin(w * t) / w
                py = v * (1.0 - math.cos(w * t)) / w
            else:
                px = v * t
                py = 0.0
            dx = px - (xj + vxj * t)
            dy = py - (yj + vyj * t)
            d2 = dx * dx + dy * dy
            if d2 < low:
                low = d2
        c = math.sqrt(low) - obstacles[2, j] - r_r - budget[j]
        if c < best:
            best = c
    return best
