"""Compiled (numba) scan path of ``fuzzy_vfh``: danger, vacant and chosen interval in one call.

Its twin, the readable reference, is
:func:`controllers._fuzzy_vfh_intervals.fuzzy_vfh_scan_twin`; the helpers here carry the
names of the twin's functions with a leading underscore, in the same order. Both give
bitwise-equal intervals (``tests/controllers/test_fuzzy_vfh_twin.py``): the same operations
in the same order, no fastmath, ``math.atan2``, ``math.sin`` and ``math.hypot`` lowering to
the C library's, which the twin calls too. ``cache=True`` keeps the compiled code on disk.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from controllers._fuzzy_shared_kernel import merge_sorted, obstacle_clearance
from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)

HALF_PI = 0.5 * math.pi
TWO_PI = 2.0 * math.pi
#: Header of :func:`fuzzy_vfh_scan`'s output: n_danger, n_vacant, chosen, lo, hi (chosen).
FV_HEAD = 5


@numba.njit(cache=True, nogil=True)
def fuzzy_vfh_scan(  # noqa: PLR0913
    r: np.ndarray,
    geom: np.ndarray,  # (5, n): angles, cos, sin, r_lo, r_hi
    ox: float,
    oy: float,
    offset_outside: bool,
    half: float,
    target: float,
    need: float,
    by_target: bool,
    tie: int = 0,  # index into TIE_BREAKS: 0 target, 1 left, 2 right
) -> np.ndarray:
    """Hits inside C, danger runs (merged), vacant intervals and the chosen one, packed.

    Returns ``out``: ``out[:5]`` = n_danger, n_vacant, chosen index (-1: nothing in C),
    chosen interval lo, hi; then the danger lo, hi and vacant lo, hi lists, each in a slot of
    ``n + 2`` values starting at ``5``, ``5 + m``, ``5 + 2m``, ``5 + 3m`` (m = n + 2); see
    :func:`unpack`.
    """
    n = r.shape[0]
    m = n + 2
    out = np.empty(FV_HEAD + 4 * m)
    dlo = out[FV_HEAD : FV_HEAD + m]
    dhi = out[FV_HEAD + m : FV_HEAD + 2 * m]
    vlo = out[FV_HEAD + 2 * m : FV_HEAD + 3 * m]
    vhi = out[FV_HEAD + 3 * m : FV_HEAD + 4 * m]
    idx = np.empty(n, np.int64)
    bear = np.empty(n)
    dist = np.empty(n)
    off_centre = ox != 0.0 or oy != 0.0
    nh = _hits_inside_circle(r, geom, ox, oy, offset_outside, off_centre, idx, bear, dist)
    out[3] = np.nan
    out[4] = np.nan
    if nh == 0:
        out[0] = 0.0
        out[1] = 0.0
        out[2] = -1.0
        return out
    nd = _danger_runs(idx, bear, nh, half, dlo, dhi)
    if off_centre:  # off-centre bearings need not be monotone: merge properly
        nd = merge_sorted(dlo, dhi, nd)
    nv = _candidate_intervals(dlo, dhi, nd, vlo, vhi)
    best = _choose_interval(vlo, vhi, nv, bear, dist, nh, need, target, by_target, tie)
    out[0] = nd
    out[1] = nv
    out[2] = best
    out[3] = vlo[best]
    out[4] = vhi[best]
    return out


def unpack(out: np.ndarray) -> tuple[list[float], list[float], list[float], list[float], int]:
    """:func:`fuzzy_vfh_scan`'s output as the twin's (dlo, dhi, vlo, vhi, chosen)."""
    nd, nv = int(out[0]), int(out[1])
    m = (out.size - FV_HEAD) // 4
    o = FV_HEAD
    return (
        out[o : o + nd].tolist(),
        out[o + m : o + m + nd].tolist(),
        out[o + 2 * m : o + 2 * m + nv].tolist(),
        out[o + 3 * m : o + 3 * m + nv].tolist(),
        int(out[2]),
    )


@numba.njit(cache=True, nogil=True, inline="always")
def _hits_inside_circle(r, geom, ox, oy, offset_outside, off_centre, idx, bear, dist):  # type: ignore[no-untyped-def]
    ang, c, s, r_lo, r_hi = geom[0], geom[1], geom[2], geom[3], geom[4]
    nh = 0
    for i in range(r.shape[0]):
        ri = r[i]
        if offset_outside:
            inside = ri < r_hi[i] and ri > r_lo[i]
        else:
            inside = ri < r_hi[i]
        if not inside:
            continue
        idx[nh] = i
        if off_centre:
            px = ox + ri * c[i]
            py = oy + ri * s[i]
            bear[nh] = math.atan2(py, px)
            dist[nh] = math.hypot(px, py)
        else:
            bear[nh] = ang[i]
            dist[nh] = ri
        nh += 1
    return nh


@numba.njit(cache=True, nogil=True, inline="always")
def _danger_runs(idx, bear, nh, half, dlo, dhi):  # type: ignore[no-untyped-def]
    nd = 0
    start = 0
    for j in range(1, nh + 1):
        if j == nh or idx[j] != idx[j - 1] + 1:
            a = bear[start] - half
            b = bear[j - 1] + half
            if -HALF_PI > a:
                a = -HALF_PI
            if HALF_PI < b:
                b = HALF_PI
            dlo[nd] = a
            dhi[nd] = b
            nd += 1
            start = j
    return nd


@numba.njit(cache=True, nogil=True, inline="always")
def _candidate_intervals(dlo, dhi, nd, vlo, vhi):  # type: ignore[no-untyped-def]
    nv = 0
    for i in range(nd + 1):
        a = -HALF_PI if i == 0 else dhi[i - 1]
        b = dlo[i] if i < nd else HALF_PI
        if b - a > 1e-12:
            vlo[nv] = a
            vhi[nv] = b
            nv += 1
    if nv == 0:  # the whole front is danger: the two edges
        vlo[0] = -HALF_PI
        vlo[1] = HALF_PI
        vhi[0] = -HALF_PI
        vhi[1] = HALF_PI
        nv = 2
    return nv


@numba.njit(cache=True, nogil=True, inline="always")
def _ray_clearance(mid, bear, dist, nh):  # type: ignore[no-untyped-def]
    clear = np.inf
    for j in range(nh):
        o = abs(mid - bear[j])
        if o > HALF_PI:
            o = HALF_PI
        o = math.sin(o) * dist[j]
        if o < clear:
            clear = o
    return clear


@numba.njit(cache=True, nogil=True, inline="always")
def _interval_key(lo, hi, target, by_target, tie):  # type: ignore[no-untyped-def]
    to_heading = 0.0 if lo <= 0.0 <= hi else min(abs(lo), abs(hi))
    if lo <= target <= hi:
        to_target = 0.0
    else:
        a = (lo - target + math.pi) % TWO_PI - math.pi
        b = (hi - target + math.pi) % TWO_PI - math.pi
        to_target = min(abs(a), abs(b))
    primary = to_target if by_target else to_heading
    if tie == 0:
        return primary, to_target, -(lo + hi)
    return primary, 0.0, -(lo + hi) if tie == 1 else lo + hi


@numba.njit(cache=True, nogil=True, inline="always")
def _choose_interval(vlo, vhi, nv, bear, dist, nh, need, target, by_target, tie):  # type: ignore[no-untyped-def]
    best = -1
    bp = bt = bs = 0.0
    fall = 0
    fall_c = 0.0
    for i in range(nv):
        lo = vlo[i]
        hi = vhi[i]
        mid = lo + hi
        mid *= 0.5
        clear = _ray_clearance(mid, bear, dist, nh)
        if i == 0 or clear > fall_c:  # the largest clearance, should none pass
            fall = i
            fall_c = clear
        if not clear >= need:
            continue
        p, t, s = _interval_key(lo, hi, target, by_target, tie)
        if best < 0 or _key_less(p, t, s, i, bp, bt, bs, best):
            best = i
            bp = p
            bt = t
            bs = s
    return fall if best < 0 else best


@numba.njit(cache=True, nogil=True, inline="always")
def _key_less(p1, t1, s1, i1, p2, t2, s2, i2):  # type: ignore[no-untyped-def]
    """Lexicographic (p, t, s, i) < (p, t, s, i), as Python's tuple comparison (no NaNs)."""
    if p1 != p2:
        return p1 < p2
    if t1 != t2:
        return t1 < t2
    if s1 != s2:
        return s1 < s2
    return i1 < i2


# --------------------------------------------------------------------------- fuzzy-vfh+'s guard
# The guard's clearances along its paths, for fuzzy-vfh+'s Python steer path (its compiled step
# has its own, in _fuzzy_vfh_plus_step_kernel), kept in this module of the kernel layer. Twin:
# controllers._fuzzy_vfh_plus_guard.path_clearance, path by path.
@numba.njit(cache=True, nogil=True)
def guard_path_clearances(  # noqa: PLR0913
    paths: np.ndarray,  # (k, steps, 2)
    step: float,
    n_steps: int,
    obstacles: np.ndarray,  # (5, n): x, y, radius, vx, vy
    budget: np.ndarray,
    r_r: float,
    c: float,
    s: float,
) -> np.ndarray:
    """``path_clearance`` of each of the ``k`` paths, rotated by (c, s) [m]; inf: nothing."""
    k = paths.shape[0]
    out = np.empty(k)
    n_obs = obstacles.shape[1]
    for p in range(k):
        best = math.inf
        for j in range(n_obs):
            clear = obstacle_clearance(paths, p, step, n_steps, obstacles, budget, r_r, c, s, j)
            if clear < best:
                best = clear
        out[p] = best
    return out
