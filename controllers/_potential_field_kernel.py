"""Compiled (numba) scan path of ``potential_field``: obstacle runs, nearest readings, FIRAS.

Its twin, the readable reference, is :func:`controllers._potential_field_scan.scan_repulsion`; the
helpers here carry the names of the twin's functions with a leading underscore. Both give
bitwise-equal forces (``tests/controllers/test_potential_field_twin.py``): the same
operations in the same order, no fastmath, ``math.hypot`` lowering to the C library's as
``np.hypot`` does. One test cannot be repeated exactly: the twin splits obstacles with
Python's ``math.hypot(dx, dy) <= gap`` (its own algorithm); the kernel compares squares and,
where they are within 1e-9 of each other, returns ``ok`` False so that the caller takes the
twin. ``cache=True`` keeps the compiled code on disk.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)


@numba.njit(cache=True, nogil=True)
def potential_field_scan(  # noqa: PLR0913
    r: np.ndarray,
    geom: np.ndarray,  # (2, n): cos, sin of the ray angles
    ox: float,
    oy: float,
    max_range: float,
    reach: float,
    r_r: float,
    rho0: float,
    floor: float,
    closed: bool,
    cth: float,
    sth: float,
    eta: float,
    scale: float,
) -> tuple[float, float, float, int, bool]:
    """FIRAS force of the scan's obstacles before Ge & Cui's goal term.

    Returns (fx, fy, pull, n_obstacles, ok); ``ok`` False: a gap test is too close to call
    here, use the twin.
    """
    n = r.shape[0]
    px = np.empty(n)
    py = np.empty(n)
    d = np.empty(n)
    idx = np.empty(n, np.int64)
    m = _obstacle_readings(r, geom[0], geom[1], ox, oy, max_range, reach, r_r, rho0, px, py, d, idx)
    if m == 0:
        return 0.0, 0.0, 0.0, 0, True
    rho = _surface_distances(d, m, r_r, floor)
    keep, ok = _nearest_points(px, py, rho, idx, m, r_r, n, closed)
    if not ok:
        return 0.0, 0.0, 0.0, 0, False
    ux, uy = _world_directions(px, py, d, keep, cth, sth)
    fx, fy, pull = _firas_sum(ux, uy, rho, keep, rho0, eta, scale)
    return fx, fy, pull, len(keep), True


@numba.njit(cache=True, nogil=True, inline="always")
def _obstacle_readings(r, c, s, ox, oy, max_range, reach, r_r, rho0, px, py, d, idx):  # type: ignore[no-untyped-def]
    m = 0
    if ox != 0.0 or oy != 0.0:
        for i in range(r.shape[0]):
            x = ox + r[i] * c[i]
            y = oy + r[i] * s[i]
            di = math.hypot(x, y)
            if di - r_r < rho0 and r[i] < max_range:
                px[m] = x
                py[m] = y
                d[m] = di
                idx[m] = i
                m += 1
    else:
        for i in range(r.shape[0]):
            di = r[i]
            if di < reach:
                px[m] = di * c[i]
                py[m] = di * s[i]
                d[m] = di
                idx[m] = i
                m += 1
    return m


@numba.njit(cache=True, nogil=True, inline="always")
def _surface_distances(d, m, r_r, floor):  # type: ignore[no-untyped-def]
    rho = np.empty(m)
    for j in range(m):
        v = d[j] - r_r
        rho[j] = floor if floor > v else v
    return rho


@numba.njit(cache=True, nogil=True, inline="always")
def _nearest_points(px, py, rho, idx, m, gap, n_rays, closed):  # type: ignore[no-untyped-def]
    """Positions of the nearest reading of every run; ok False when a gap test is too close."""
    g2 = gap * gap
    tol = 1e-9 * g2
    run_start = np.empty(m + 1, np.int64)
    nr = 1
    run_start[0] = 0
    for j in range(1, m):
        same = idx[j] == idx[j - 1] + 1
        if same:
            split, ok = _split(px[j] - px[j - 1], py[j] - py[j - 1], g2, tol)
            if not ok:
                return [0], False
            same = not split
        if not same:
            run_start[nr] = j
            nr += 1
    run_start[nr] = m
    wrap = False
    if closed and nr > 1 and idx[0] == 0 and idx[m - 1] == n_rays - 1:
        split, ok = _split(px[0] - px[m - 1], py[0] - py[m - 1], g2, tol)
        if not ok:
            return [0], False
        wrap = not split
    if wrap:  # the last run joins the first (in its place); ties to the smaller position
        b0 = _run_min(rho, run_start[0], run_start[1])
        bl = _run_min(rho, run_start[nr - 1], m)
        keep = [b0 if rho[b0] <= rho[bl] else bl]
        for q in range(1, nr - 1):
            keep.append(_run_min(rho, run_start[q], run_start[q + 1]))
    else:
        keep = [_run_min(rho, run_start[q], run_start[q + 1]) for q in range(nr)]
    return keep, True


@numba.njit(cache=True, nogil=True, inline="always")
def _split(dx, dy, g2, tol):  # type: ignore[no-untyped-def]
    """(neighbours more than the gap apart, decided): |d|^2 against gap^2, 1e-9 margin."""
    h2 = dx * dx + dy * dy
    if abs(h2 - g2) <= tol:
        return False, False
    return not h2 < g2, True


@numba.njit(cache=True, nogil=True, inline="always")
def _run_min(rho, a, b):  # type: ignore[no-untyped-def]
    """Position of the first smallest rho in [a, b)."""
    best = a
    for j in range(a + 1, b):
        if rho[j] < rho[best]:
            best = j
    return best


@numba.njit(cache=True, nogil=True, inline="always")
def _world_directions(px, py, d, keep, cth, sth):  # type: ignore[no-untyped-def]
    ux = np.empty(len(keep))
    uy = np.empty(len(keep))
    for q, j in enumerate(keep):
        den = 1e-12 if 1e-12 > d[j] else d[j]
        ux[q] = (cth * px[j] - sth * py[j]) / den
        uy[q] = (sth * px[j] + cth * py[j]) / den
    return ux, uy


@numba.njit(cache=True, nogil=True, inline="always")
def _firas_sum(ux, uy, rho, keep, rho0, eta, scale):  # type: ignore[no-untyped-def]
    fx = 0.0
    fy = 0.0
    pull = 0.0
    for q, j in enumerate(keep):
        k = 1.0 / rho[j] - 1.0 / rho0
        if k <= 0.0:
            continue  # beyond the influence distance
        mag = eta * k / (rho[j] * rho[j]) * scale
        fx -= mag * ux[q]
        fy -= mag * uy[q]
        pull += k * k
    return fx, fy, pull
