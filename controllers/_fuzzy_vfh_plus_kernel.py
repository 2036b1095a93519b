"""Compiled (numba) hot path of ``fuzzy_vfh_plus`` in scan perception: tracking, all-round guard.

Two kernels, each the twin of readable functions above it (same operations in the same
order, no fastmath, ``math.hypot``/``math.sqrt``/``math.cos``/``math.sin`` lowering to the C
library's, which the twins call too; Python 3.11's ``sum`` of floats adds left to right, as
the loops here do). Bitwise equality: ``tests/controllers/test_fuzzy_vfh_plus_kernels.py``.

* :func:`track_scan_kernel`: the scan's points with the velocities of the circles fitted to
  them, the new tracks and the guard's obstacles in one call; twin
  :func:`controllers._fuzzy_vfh_plus_track.track_scan` followed by
  :func:`~controllers._fuzzy_vfh_plus_track.circles_and_rest` (helpers named after the
  twin's functions, with a leading underscore);
* :func:`best_all_round_kernel`: the guard's score of every direction all round after a turn
  on the spot, and the one :func:`~controllers._fuzzy_vfh_plus_steer.best_direction` picks;
  twin :func:`controllers._fuzzy_vfh_plus_steer.best_all_round` with ``compiled=False``.

``cache=True`` keeps the compiled code on disk.
"""

from __future__ import annotations

import math

import numba
import numpy as np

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
def track_scan_kernel(  # noqa: PLR0913
    r: np.ndarray,
    c: np.ndarray,
    s: np.ndarray,
    ox: float,
    oy: float,
    max_range: float,
    x: float,
    y: float,
    th: float,
    closed: bool,
    prev: np.ndarray,  # (k, 5): x, y, vx, vy, radius (world frame)
    dt: float,
    gap: float,
    tol: float,
    r_max: float,
    gate: float,
    smoothing: float,
    deadband: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(points (5, m), tracks (k', 5), the guard's obstacles (5, k' + rest)); see the twins."""
    n = r.shape[0]
    idx = np.empty(n, np.int64)
    px = np.empty(n)
    py = np.empty(n)
    m = 0
    for i in range(n):  # scan_points
        ri = r[i]
        if ri < max_range:
            idx[m] = i
            px[m] = ox + ri * c[i]
            py[m] = oy + ri * s[i]
            m += 1
    labels = _scan_clusters(idx, px, py, m, n, gap, closed)
    pts = np.zeros((5, m))
    for j in range(m):
        pts[0, j] = px[j]
        pts[1, j] = py[j]
    ct = math.cos(th)
    st = math.sin(th)
    tracks = np.empty((m, 5))
    fitted = np.zeros(m, np.bool_)
    n_clusters = 0
    for j in range(m):
        if labels[j] + 1 > n_clusters:
            n_clusters = labels[j] + 1
    members = np.empty(m, np.int64)
    xs = np.empty(m)
    ys = np.empty(m)
    nt = 0
    for k in range(n_clusters):
        nm = 0
        for j in range(m):
            if labels[j] == k:
                members[nm] = j
                xs[nm] = px[j]
                ys[nm] = py[j]
                nm += 1
        cx, cy, R, rms = _fit_circle(xs, ys, nm)
        if not (R <= r_max and rms <= tol):
            continue
        wx = x + ct * cx - st * cy
        wy = y + st * cx + ct * cy
        vx, vy = _associate(wx, wy, prev, dt, gate, smoothing, deadband)
        tracks[nt, 0] = wx
        tracks[nt, 1] = wy
        tracks[nt, 2] = vx
        tracks[nt, 3] = vy
        tracks[nt, 4] = R
        nt += 1
        lvx = ct * vx + st * vy
        lvy = -st * vx + ct * vy
        for q in range(nm):
            pts[3, members[q]] = lvx
            pts[4, members[q]] = lvy
            fitted[members[q]] = True
    table = tracks[:nt].copy()
    return pts, table, _circles_and_rest(pts, table, fitted, x, y, ct, st)


@numba.njit(cache=True, nogil=True, inline="always")
def _near(idx, px, py, a, b, gap, seam):  # type: ignore[no-untyped-def]
    if not seam and idx[b] != idx[a] + 1:
        return False
    dx = px[b] - px[a]
    dy = py[b] - py[a]
    return dx * dx + dy * dy <= gap * gap


@numba.njit(cache=True, nogil=True)
def _scan_clusters(idx, px, py, m, n_rays, gap, closed):  # type: ignore[no-untyped-def]
    labels = np.empty(m, np.int64)
    k = -1
    for j in range(m):
        if j == 0 or not _near(idx, px, py, j - 1, j, gap, False):
            k += 1
        labels[j] = k
    if closed and m > 1 and k > 0 and idx[0] == 0 and idx[m - 1] == n_rays - 1:
        if _near(idx, px, py, m - 1, 0, gap, True):
            last = labels[m - 1]
            for j in range(m):
                if labels[j] == last:
                    labels[j] = 0
    return labels


@numba.njit(cache=True, nogil=True)
def _fit_circle(xs, ys, n):  # type: ignore[no-untyped-def]
    nan = math.nan
    if n < 3:
        return nan, nan, nan, nan
    sx = 0.0
    sy = 0.0
    for i in range(n):
        sx += xs[i]
    for i in range(n):
        sy += ys[i]
    mx = sx / n
    my = sy / n
    suu = suv = svv = suuu = svvv = suvv = svuu = 0.0
    for i in range(n):
        u = xs[i] - mx
        v = ys[i] - my
        uu = u * u
        vv = v * v
        suu += uu
        suv += u * v
        svv += vv
        suuu += uu * u
        svvv += vv * v
        suvv += u * vv
        svuu += v * uu
    det = suu * svv - suv * suv
    if not abs(det) > 1e-30:
        return nan, nan, nan, nan
    bu = 0.5 * (suuu + suvv)
    bv = 0.5 * (svvv + svuu)
    uc = (bu * svv - bv * suv) / det
    vc = (bv * suu - bu * suv) / det
    R = math.sqrt(uc * uc + vc * vc + (suu + svv) / n)
    cx = uc + mx
    cy = vc + my
    sq = 0.0
    for i in range(n):
        e = math.hypot(xs[i] - cx, ys[i] - cy) - R
        sq += e * e
    return cx, cy, R, math.sqrt(sq / n)


@numba.njit(cache=True, nogil=True)
def _associate(cx, cy, prev, dt, gate, smoothing, deadband):  # type: ignore[no-untyped-def]
    best = gate * gate
    bj = -1
    if dt > 0.0:
        for j in range(prev.shape[0]):
            ex = cx - (prev[j, 0] + prev[j, 2] * dt)
            ey = cy - (prev[j, 1] + prev[j, 3] * dt)
            d2 = ex * ex + ey * ey
            if d2 <= best:
                best = d2
                bj = j
    if bj < 0:
        return 0.0, 0.0
    mvx = (cx - prev[bj, 0]) / dt
    mvy = (cy - prev[bj, 1]) / dt
    vx = prev[bj, 2] + smoothing * (mvx - prev[bj, 2])
    vy = prev[bj, 3] + smoothing * (mvy - prev[bj, 3])
    if vx * vx + vy * vy < deadband * deadband:
        return 0.0, 0.0
    return vx, vy


@numba.njit(cache=True, nogil=True)
def _circles_and_rest(pts, tracks, fitted, x, y, c, s):  # type: ignore[no-untyped-def]
    nt = tracks.shape[0]
    m = pts.shape[1]
    n_rest = 0
    for j in range(m):
        if not fitted[j]:
            n_rest += 1
    out = np.zeros((5, nt + n_rest))
    for k in range(nt):
        dx = tracks[k, 0] - x
        dy = tracks[k, 1] - y
        vx = tracks[k, 2]
        vy = tracks[k, 3]
        out[0, k] = c * dx + s * dy
        out[1, k] = -s * dx + c * dy
        out[2, k] = tracks[k, 4]
        out[3, k] = c * vx + s * vy
        out[4, k] = -s * vx + c * vy
    i = nt
    for j in range(m):
        if not fitted[j]:
            out[0, i] = pts[0, j]
            out[1, i] = pts[1, j]
            i += 1
    return out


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
    cut = _obstacle_clearance(table, k, step, n_steps, obstacles, budget, r_r, c, s, seed)
    best = math.inf
    for j in range(obstacles.shape[1]):
        if j == seed:
            clear = cut
        elif base[j] - reach > cut:
            continue
        else:
            clear = _obstacle_clearance(table, k, step, n_steps, obstacles, budget, r_r, c, s, j)
        if clear < best:
            best = clear
    return best


@numba.njit(cache=True, nogil=True, inline="always")
def _obstacle_clearance(table, k, step, n_steps, obstacles, budget, r_r, c, s, j):  # type: ignore[no-untyped-def]
    xj = obstacles[0, j]
    yj = obstacles[1, j]
    vxj = obstacles[3, j]
    vyj = obstacles[4, j]
    low = math.inf
    for i in range(n_steps):
        t = (i + 1) * step
        px = table[k, i, 0]
        py = table[k, i, 1]
        dx = (px * c - py * s) - (xj + vxj * t)
        dy = (px * s + py * c) - (yj + vyj * t)
        d2 = dx * dx + dy * dy
        if d2 < low:
            low = d2
    return math.sqrt(low) - obstacles[2, j] - r_r - budget[j]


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
    nc = _merge_sorted(lo, hi, ni)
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
    nd = _merge_sorted(dlo, dhi, nd)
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


@numba.njit(cache=True, nogil=True)
def _merge_sorted(lo, hi, n):  # type: ignore[no-untyped-def]
    for i in range(1, n):  # insertion sort of the (lo, hi) pairs: sorted() on tuples
        a = lo[i]
        b = hi[i]
        j = i - 1
        while j >= 0 and (lo[j] > a or (lo[j] == a and hi[j] > b)):
            lo[j + 1] = lo[j]
            hi[j + 1] = hi[j]
            j -= 1
        lo[j + 1] = a
        hi[j + 1] = b
    k = 0
    for i in range(n):
        a = lo[i]
        b = hi[i]
        if -HALF_PI > a:
            a = -HALF_PI
        if HALF_PI < b:
            b = HALF_PI
        if k > 0 and a <= hi[k - 1]:
            if b > hi[k - 1]:
                hi[k - 1] = b
        else:
            lo[k] = a
            hi[k] = b
            k += 1
    return k
