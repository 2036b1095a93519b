"""The compiled helpers shared by fuzzy-vfh's and fuzzy-vfh+'s kernels (inlined into both).

The two kernel modules are independent siblings in the layer contract, so what they share
lives here, below both: :func:`merge_sorted` (the union of blocked intervals; twin
:func:`controllers._fuzzy_vfh_intervals.merge_sorted`) and :func:`obstacle_clearance` (one
obstacle's clearance along one guard path; twin
:func:`controllers._fuzzy_vfh_plus_guard.path_clearance`). The kernels' twin tests compare
them bit for bit.
"""

from __future__ import annotations

import math

import numba

from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)

HALF_PI = 0.5 * math.pi


@numba.njit(cache=True, nogil=True, inline="always")
def merge_sorted(lo, hi, n):  # type: ignore[no-untyped-def]
    """Sort the first ``n`` (lo, hi) pairs [rad] in place, clip them to [-pi/2, pi/2] and merge overlaps.

    Returns the number of merged intervals, left in the first places of ``lo`` and ``hi``.
    """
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


@numba.njit(cache=True, nogil=True, inline="always")
def obstacle_clearance(table, k, step, n_steps, obstacles, budget, r_r, c, s, j):  # type: ignore[no-untyped-def]
    """Clearance [m] of obstacle ``j`` (moving at its velocity) along path ``k`` of ``table``.

    The path's points, rotated by (c, s), are compared with the obstacle's position at the
    same times ``(i + 1) step``; the least distance less the obstacle's radius, ``r_r`` and
    its ``budget``.
    """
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
