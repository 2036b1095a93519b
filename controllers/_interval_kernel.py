"""The compiled helper shared by fuzzy-vfh's and fuzzy-vfh+'s kernels: merging angular intervals.

Both controllers' numba kernels sort and merge the intervals of directions that obstacles
block; the two kernel modules are independent siblings in the layer contract, so the one
helper they share lives here, below both. Its readable twin is
:func:`controllers._fuzzy_vfh_intervals.merge_sorted`; the kernels' twin tests compare the
two bit for bit.
"""

from __future__ import annotations

import math

import numba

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
