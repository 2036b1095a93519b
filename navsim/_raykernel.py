"""Compiled (numba) ray sweep: the production path of :func:`navsim.sensors.cast_rays`.

Its twin, the readable reference, is :func:`navsim.sensors.cast_rays_numpy`: the same steps
as small functions of the same names (here with a leading underscore), so the two read side
by side. Static shapes are culled through the grid of :mod:`navsim.scangrid` (built once),
so a scan's cost does not grow with the world. A sparse scan computes a ray's direction only
when a circle first tests it (the twin computes them all first: the same values). Both give bitwise-equal distances (``tests/navsim/test_ray_twin.py`` checks it with
``np.array_equal`` on random scenes): no fastmath, and every transcendental call here
(``math.cos``, ``sin``, ``asin``, ``atan2``, ``hypot``) lowers to the C library's, which the
twin calls too (``math`` per element, ``np.hypot`` for the hypotenuse, as Python's own
``math.hypot`` is a different algorithm). ``cache=True`` keeps the compiled code on disk, so
only the first process pays the ~1 s compile.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from navsim._jit import fresh_caches

fresh_caches("navsim")  # its numba caches true to the sources (navsim._jit)

_EPS_ANGLE = 1e-9  # [rad] widening of each circle's angular window (never drops a hit)
_BLOCK = 8  # rays whose directions a lazy scan computes together, when a circle tests one
# A lazy scan costs a flag check per circle window, an eager one a cos and a sin per ray: a
# scan is lazy when no segment may be in reach (a segment tests every ray) and it has fewer
# than one candidate circle per _LAZY rays (a choice; measured when it was made, in one
# process: lazy took 0.77 of the eager time on 72 beams among 20 discs, 1.3 times it on
# BARN's 720 beams among 237 cylinders and on clutter's walls, where the rule picks eager)
_LAZY = 4
_TWO_PI = 2.0 * math.pi


# the packed grid's header slots (navsim.scangrid)
(
    _NX,
    _NY,
    _C_START,
    _C_ITEMS,
    _S_START,
    _S_ITEMS,
    _M_CIRCLES,
    _N_MCIRCLES,
    _M_SEGMENTS,
    _N_MSEGMENTS,
) = range(10)


@numba.njit(cache=True, nogil=True)
def cast_kernel(  # noqa: PLR0913
    ox: float,
    oy: float,
    heading: float,
    rel: np.ndarray,
    max_range: float,
    a0: float,
    step: float,
    mode: int,  # 0: any angles (test every ray), 1: uniform full circle, 2: uniform partial
    circles: np.ndarray,  # (3, n): cx, cy, r
    segments: np.ndarray,  # (7, m): ax, ay, bx, by, nx, ny, one_sided (1.0 / 0.0)
    box: np.ndarray,  # the static shapes' grid (navsim.scangrid): x0, y0, cell [m]
    index: np.ndarray,  # its packed lists (int64)
    seen: np.ndarray,  # (n + m + 1,) int64 scratch: visit stamps, the last one in the last slot
    out: np.ndarray,
) -> float:
    """Distances [m] along the rays into ``out`` (``max_range`` where nothing is hit).

    Returns the shortest of them (``max_range`` without rays).
    """
    n = rel.shape[0]
    for k in range(n):
        out[k] = max_range
    i0, i1, j0, j1 = _cell_range(box, index, ox, oy, max_range)
    every = (i1 - i0 + 1) * (j1 - j0 + 1) >= index[_NX] * index[_NY]
    cells = (i0, i1, j0, j1, every)
    # the rays' directions, as the twin's ray_directions computes them: all of them first, or
    # (a sparse scan) each block of them when a circle first tests one of its rays; each
    # case compiled on its own (one body with a run-time switch is slower in both)
    near_circles, near_segments = _candidates(index, cells, circles.shape[1], segments.shape[1])
    if near_segments == 0 and _LAZY * near_circles < n:
        return _lazy_sweep(ox, oy, heading, rel, max_range, a0, step, mode, circles, segments,
                           index, seen, out, cells)  # fmt: skip
    return _eager_sweep(ox, oy, heading, rel, max_range, a0, step, mode, circles, segments,
                        index, seen, out, cells)  # fmt: skip


@numba.njit(cache=True, nogil=True)
def _eager_sweep(ox, oy, heading, rel, max_range, a0, step, mode, circles, segments, index, seen, out, cells):  # type: ignore[no-untyped-def]  # noqa: PLR0913  # fmt: skip
    """:func:`_sweep` computing every direction first (compiled on its own)."""
    return _sweep(ox, oy, heading, rel, max_range, a0, step, mode, circles, segments, index,
                  seen, out, cells, False)  # fmt: skip


@numba.njit(cache=True, nogil=True)
def _lazy_sweep(ox, oy, heading, rel, max_range, a0, step, mode, circles, segments, index, seen, out, cells):  # type: ignore[no-untyped-def]  # noqa: PLR0913  # fmt: skip
    """:func:`_sweep` computing the directions by blocks as circles test them."""
    return _sweep(ox, oy, heading, rel, max_range, a0, step, mode, circles, segments, index,
                  seen, out, cells, True)  # fmt: skip


@numba.njit(cache=True, nogil=True, inline="always")
def _sweep(ox, oy, heading, rel, max_range, a0, step, mode, circles, segments, index, seen, out, cells, lazy):  # type: ignore[no-untyped-def]  # noqa: PLR0913  # fmt: skip
    """The sweep over the shapes the grid's ``cells`` (i0, i1, j0, j1, every) may hold."""
    n = rel.shape[0]
    i0, i1, j0, j1, every = cells
    nc = circles.shape[1]
    # (NaN until computed in a lazy scan: a direction it missed could never hit anything)
    dx, dy = (np.full(n, np.nan), np.full(n, np.nan)) if lazy else (np.empty(n), np.empty(n))
    known = np.zeros(n // _BLOCK + 1 if lazy else 0, np.bool_)  # a flag per block
    if not lazy:
        for k in range(n):
            a = heading + rel[k]
            dx[k] = math.cos(a)
            dy[k] = math.sin(a)
    rays = (heading, rel, dx, dy, known, lazy)
    stamp = seen[seen.shape[0] - 1] + 1
    seen[seen.shape[0] - 1] = stamp
    if every:
        for j in range(nc):
            _circle(j, ox, oy, max_range, a0, step, mode, circles, rays, out)
        for s in range(segments.shape[1]):
            _segment(s, ox, oy, max_range, segments, rays, out)
    else:
        first, count = index[_M_CIRCLES], index[_N_MCIRCLES]
        for p in range(first, first + count):
            _circle(index[p], ox, oy, max_range, a0, step, mode, circles, rays, out)
        first, count = index[_M_SEGMENTS], index[_N_MSEGMENTS]
        for p in range(first, first + count):
            _segment(index[p], ox, oy, max_range, segments, rays, out)
        nx = index[_NX]
        for cj in range(j0, j1 + 1):
            for ci in range(i0, i1 + 1):
                c = cj * nx + ci
                for p in range(index[index[_C_START] + c], index[index[_C_START] + c + 1]):
                    j = index[index[_C_ITEMS] + p]
                    if seen[j] != stamp:
                        seen[j] = stamp
                        _circle(j, ox, oy, max_range, a0, step, mode, circles, rays, out)
                for p in range(index[index[_S_START] + c], index[index[_S_START] + c + 1]):
                    s = index[index[_S_ITEMS] + p]
                    if seen[nc + s] != stamp:
                        seen[nc + s] = stamp
                        _segment(s, ox, oy, max_range, segments, rays, out)
    shortest = max_range
    for k in range(n):
        if out[k] < shortest:
            shortest = out[k]
    return shortest


@numba.njit(cache=True, nogil=True, inline="always")
def _cell_range(box, index, ox, oy, reach):  # type: ignore[no-untyped-def]
    x0, y0, cell = box[0], box[1], box[2]
    nx, ny = index[_NX], index[_NY]
    fi0 = math.floor((ox - reach - x0) / cell)
    fi1 = math.floor((ox + reach - x0) / cell)
    fj0 = math.floor((oy - reach - y0) / cell)
    fj1 = math.floor((oy + reach - y0) / cell)
    if fi1 < 0 or fj1 < 0 or fi0 > nx - 1 or fj0 > ny - 1:
        return 0, -1, 0, -1
    return int(max(fi0, 0)), int(min(fi1, nx - 1)), int(max(fj0, 0)), int(min(fj1, ny - 1))


@numba.njit(cache=True, nogil=True, inline="always")
def _candidates(index, cells, nc, ns):  # type: ignore[no-untyped-def]
    """How many circles and segments the scan will look at (in several cells: counted in each)."""
    i0, i1, j0, j1, every = cells
    if every:
        return nc, ns
    circles, segments = index[_N_MCIRCLES], index[_N_MSEGMENTS]
    for cj in range(j0, j1 + 1):
        for ci in range(i0, i1 + 1):
            c = cj * index[_NX] + ci
            circles += index[index[_C_START] + c + 1] - index[index[_C_START] + c]
            segments += index[index[_S_START] + c + 1] - index[index[_S_START] + c]
    return circles, segments


@numba.njit(cache=True, nogil=True, inline="always")
def _circle(j, ox, oy, max_range, a0, step, mode, circles, rays, out):  # type: ignore[no-untyped-def]
    """Every ray (or the rays in the circle's angular window) against circle ``j``.

    ``rays``: the scan's heading [rad], the rays' angles to it [rad], their directions' x and
    y, a flag per block of directions known, and whether they are computed lazily.
    """
    n = out.shape[0]
    fx = ox - circles[0, j]
    fy = oy - circles[1, j]
    r = circles[2, j]
    dist = math.hypot(fx, fy)
    if not _circle_in_reach(dist, r, max_range):
        return
    if mode == 0:
        _circle_hits(0, n - 1, False, fx, fy, r, rays, max_range, out)
        return
    half, bearing = _circle_extent(fx, fy, r, dist, rays[0], a0)
    for shift in range(2 if mode == 2 else 1):
        lo, hi = _window(bearing - shift * _TWO_PI, half, step, mode, n)
        _circle_hits(lo, hi, mode == 1, fx, fy, r, rays, max_range, out)


@numba.njit(cache=True, nogil=True, inline="always")
def _segment(s, ox, oy, max_range, segments, rays, out):  # type: ignore[no-untyped-def]
    """Every ray against segment ``s`` (an eager scan's: a lazy one has no segment in reach)."""
    ax = segments[0, s]
    ay = segments[1, s]
    ex = segments[2, s] - ax
    ey = segments[3, s] - ay
    if _segment_in_reach(ax, ay, ex, ey, ox, oy, max_range):
        nx, ny, one_sided = segments[4, s], segments[5, s], segments[6, s] != 0.0
        _segment_hits(ax - ox, ay - oy, ex, ey, nx, ny, one_sided, rays[2], rays[3], out)


@numba.njit(cache=True, nogil=True, inline="always")
def _block(b, rays):  # type: ignore[no-untyped-def]
    """The twin's ray_directions for the rays of block ``b`` (once)."""
    heading, rel, dx, dy, known, _ = rays
    if not known[b]:
        for k in range(b * _BLOCK, min(b * _BLOCK + _BLOCK, rel.shape[0])):
            a = heading + rel[k]
            dx[k] = math.cos(a)
            dy[k] = math.sin(a)
        known[b] = True


@numba.njit(cache=True, nogil=True, inline="always")
def _directions(lo, hi, wrap, rays):  # type: ignore[no-untyped-def]
    """The directions of rays lo..hi (modulo n if ``wrap``), by blocks not yet known."""
    n = rays[1].shape[0]
    kk = lo
    while kk <= hi:
        k = kk % n if wrap else kk
        b = k // _BLOCK
        _block(b, rays)
        kk += min(b * _BLOCK + _BLOCK, n) - k  # the next block's first ray (ray 0 after n - 1)


@numba.njit(cache=True, nogil=True, inline="always")
def _circle_in_reach(dist, r, max_range):  # type: ignore[no-untyped-def]
    return not (dist - r > max_range or dist <= r)


@numba.njit(cache=True, nogil=True, inline="always")
def _circle_extent(fx, fy, r, dist, heading, a0):  # type: ignore[no-untyped-def]
    half = math.asin(min(1.0, r / dist)) + _EPS_ANGLE
    bearing = math.atan2(-fy, -fx) - heading - a0
    return half, bearing % _TWO_PI


@numba.njit(cache=True, nogil=True, inline="always")
def _window(bearing, half, step, mode, n):  # type: ignore[no-untyped-def]
    lo = int(math.ceil((bearing - half) / step))
    hi = int(math.floor((bearing + half) / step))
    if mode == 1:
        if hi - lo + 1 > n:
            hi = lo + n - 1
    else:
        if lo < 0:
            lo = 0
        if hi > n - 1:
            hi = n - 1
    return lo, hi


@numba.njit(cache=True, nogil=True, inline="always")
def _circle_hits(lo, hi, wrap, fx, fy, r, rays, max_range, out):  # type: ignore[no-untyped-def]
    """Rays lo..hi (modulo n if ``wrap``) against the circle at -(fx, fy) of radius ``r``.

    A lazy scan computes the rays' directions here, by blocks of :data:`_BLOCK`, the first
    time a circle tests one of them.
    """
    if rays[5]:
        _directions(lo, hi, wrap, rays)
    dx, dy = rays[2], rays[3]
    n = out.shape[0]
    c = fx * fx + fy * fy - r * r
    for kk in range(lo, hi + 1):
        k = kk % n if wrap else kk
        b = fx * dx[k] + fy * dy[k]
        disc = b * b - c
        if disc >= 0.0:
            t = -b - math.sqrt(disc)
            if t >= 0.0 and t < max_range and t < out[k]:
                out[k] = t


@numba.njit(cache=True, nogil=True, inline="always")
def _segment_in_reach(ax, ay, ex, ey, ox, oy, max_range):  # type: ignore[no-untyped-def]
    u0 = ((ox - ax) * ex + (oy - ay) * ey) / (ex * ex + ey * ey)
    u0 = min(1.0, max(0.0, u0))
    return not math.hypot(ax + u0 * ex - ox, ay + u0 * ey - oy) > max_range


@numba.njit(cache=True, nogil=True, inline="always")
def _segment_hits(wx, wy, ex, ey, nx, ny, one_sided, dx, dy, out):  # type: ignore[no-untyped-def]
    for k in range(out.shape[0]):
        denom = dx[k] * ey - dy[k] * ex
        if denom == 0.0:
            continue
        if one_sided and dx[k] * nx + dy[k] * ny >= 0.0:
            continue
        t = (wx * ey - wy * ex) / denom
        u = (wx * dy[k] - wy * dx[k]) / denom
        if t >= 0.0 and u >= 0.0 and u <= 1.0 and t < out[k]:
            out[k] = t
