"""Compiled (numba) tracking of ``fuzzy_vfh_plus`` in scan perception: fits, tracks, obstacles.

:func:`track_scan_kernel` gives the scan's points with the velocities of the circles fitted
to them, the new tracks and the guard's obstacles in one call. Its twin is
:func:`controllers._fuzzy_vfh_plus_track.track_scan` followed by
:func:`~controllers._fuzzy_vfh_plus_track.circles_and_rest`; the helpers here carry the
twin's function names with a leading underscore. The same operations in the same order, no
fastmath, ``math.hypot``/``math.sqrt``/``math.cos``/``math.sin`` lowering to the C
library's (the twin calls ``np.hypot``, the C library's too); Python 3.11's ``sum`` of
floats adds left to right, as the loops here do. Bitwise equality:
``tests/controllers/test_fuzzy_vfh_plus_kernels.py``. ``cache=True`` keeps the compiled code
on disk.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)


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
    tracks, fitted, nt = _fit_clusters(
        px, py, m, labels, pts, x, y, ct, st, prev, dt, tol, r_max, gate, smoothing, deadband
    )
    table = tracks[:nt].copy()
    return pts, table, _circles_and_rest(pts, table, fitted, x, y, ct, st)


@numba.njit(cache=True, nogil=True, inline="always")
def _fit_clusters(
    px, py, m, labels, pts, x, y, ct, st, prev, dt, tol, r_max, gate, smoothing, deadband
):  # type: ignore[no-untyped-def]  # noqa: PLR0913
    """The twin's loop over clusters: circle fits, tracks, the points' velocities (in ``pts``)."""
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
    return tracks, fitted, nt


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
