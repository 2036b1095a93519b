"""Compiled (numba) turning-arc contact solve of DWA: the fast path of ``time_to_contact``.

Its twin, the readable reference, is :func:`controllers._dwa_contact.arc_pseudo_twin` (numpy
over every (arc, point, disc) triple); the helpers here, per triple, carry the names of the
twin's functions with a leading underscore. Both give bitwise-equal results
(``tests/controllers/test_dwa_twin.py``): the same operations in the same order, no fastmath,
square roots only (exact in IEEE arithmetic), minima taken with numpy's NaN rule.
``error_model="numpy"`` makes 1/0 an infinity, as in numpy. ``cache=True`` keeps the compiled
code on disk.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def dwa_arc_pseudo(  # noqa: PLR0913
    vt: np.ndarray,
    wt: np.ndarray,
    px: np.ndarray,
    py: np.ndarray,
    ox: np.ndarray,
    oy: np.ndarray,
    r: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Per arc (vt, wt), the smallest contact pseudo-angle over its (point, disc) pairs.

    Returns ``(pmin, has)``: ``has`` marks the arcs with at least one point in the band the
    footprint sweeps (``pmin`` is inf for the others; NaN when a pseudo-angle is NaN).
    """
    na, npt, nj = vt.shape[0], px.shape[0], ox.shape[0]
    pmin = np.full(na, np.inf)
    has = np.zeros(na, np.bool_)
    ey = np.empty(nj)
    rho2 = np.empty(nj)
    rr = np.empty(nj)
    px2 = np.empty(npt)
    for j in range(nj):
        rr[j] = r[j] * r[j]
    for q in range(npt):
        px2[q] = px[q] * px[q]
    for a in range(na):
        cy = vt[a] / wt[a]  # the arc's centre (0, cy) in the robot frame
        sgn = 1.0 if wt[a] > 0.0 else -1.0
        lo, hi = _swept_band(cy, ox, oy, r, ey, rho2)
        lo2 = lo * lo
        hi2 = hi * hi
        best = np.inf
        nan = False
        for q in range(npt):
            uy = py[q] - cy
            d2 = px2[q] + uy * uy
            if not (d2 >= lo2 and d2 <= hi2):
                continue
            has[a] = True
            for j in range(nj):
                ps = _contact_pseudo(px[q], uy, d2, ox[j], ey[j], rho2[j], rr[j], sgn)
                if ps != ps:
                    nan = True
                elif ps < best:
                    best = ps
        if has[a]:
            pmin[a] = np.nan if nan else best
    return pmin, has


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _swept_band(cy, ox, oy, r, ey, rho2):  # type: ignore[no-untyped-def]
    """Fills ey, rho2 (disc centres about the arc centre); returns the band's radii lo, hi."""
    lo = np.inf
    hi = -np.inf
    for j in range(ox.shape[0]):
        e = oy[j] - cy
        ey[j] = e
        r2 = ox[j] * ox[j] + e * e
        rho2[j] = r2
        rho = math.sqrt(r2)
        t = rho - r[j]
        if t < 0.0:
            t = 0.0
        if t < lo:
            lo = t
        t = rho + r[j]
        if t > hi:
            hi = t
    return lo, hi


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _contact_pseudo(ux, uy, d2, ex, ey, r2, rr, sgn):  # type: ignore[no-untyped-def]
    drho = math.sqrt(d2 * r2)
    inv = 1.0 / drho
    kappa = (d2 + r2 - rr) * (0.5 * inv)
    cos_d = (ux * ex + uy * ey) * inv
    sin_d = sgn * (ex * uy - ey * ux) * inv
    g = 1.0 - kappa * kappa
    if g < 0.0:
        g = 0.0
    sin_g = math.sqrt(g)
    c = cos_d * kappa + sin_d * sin_g
    s = sin_d * kappa - cos_d * sin_g
    ps = 1.0 - c if s >= 0.0 else 3.0 + c
    if kappa > 1.0:
        ps = np.inf
    return ps
