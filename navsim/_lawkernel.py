"""Compiled (numba) evaluation of the motion laws: every moving obstacle's position in one call.

Its twins, the readable references, are the laws of :mod:`navsim.motion` (``law(t)``): the
same arithmetic in the same order, so both give bitwise-equal positions
(``tests/navsim/test_law_twin.py`` checks it with ``==`` on random laws and times). No
fastmath; ``math.sin`` and the float ``%`` (numba follows Python's floor modulo, as
``_fold`` and the patrol's arc length need) lower to the same C library calls Python makes.
A law is a kind (:data:`navsim.motion.CONSTANT`, ...), a row of parameters and, for a
patrol, rows of its polyline (x, y, segment length, arc length) in ``paths``.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from navsim._jit import fresh_caches

fresh_caches("navsim")  # its numba caches true to the sources (navsim._jit)

# The kinds of navsim.motion (repeated: this module imports nothing of the project).
_CONSTANT, _SINUSOID, _BOUNCE, _PATROL, _STILL, _SEGMENT = 1, 2, 3, 4, 5, 6


@numba.njit(cache=True, nogil=True, inline="always")
def _fold(u, lo, hi):  # type: ignore[no-untyped-def]
    span = hi - lo
    if span <= 0.0:
        return lo
    m = (u - lo) % (2.0 * span)
    return lo + (m if m <= span else 2.0 * span - m)


@numba.njit(cache=True, nogil=True, inline="always")
def _patrol(prm, paths, start, count, t):  # type: ignore[no-untyped-def]
    speed, total = prm[0], prm[1]
    s = (speed * t) % total
    # np.searchsorted(cum, s, side="right") - 1, at most the last segment
    right = 0
    for r in range(count):
        if paths[start + r, 3] <= s:
            right = r + 1
    i = min(right - 1, count - 2)
    while paths[start + i, 2] == 0.0 and i > 0:
        i -= 1
    seg = paths[start + i, 2]
    f = (s - paths[start + i, 3]) / seg if seg > 0 else 0.0
    x0, y0 = paths[start + i, 0], paths[start + i, 1]
    x1, y1 = paths[start + i + 1, 0], paths[start + i + 1, 1]
    return x0 + f * (x1 - x0), y0 + f * (y1 - y0)


@numba.njit(cache=True, nogil=True, inline="always")
def law_position(kind, prm, paths, start, count, t):  # type: ignore[no-untyped-def]
    """(x, y) [m] of one law at time ``t`` [s]; ``paths[start:start + count]`` its polyline."""
    if kind == _CONSTANT:
        return prm[0] + prm[2] * t, prm[1] + prm[3] * t
    if kind == _SINUSOID:
        s = prm[2] * (math.sin(prm[3] * t + prm[4]) - prm[5])
        return prm[0] + s * prm[6], prm[1] + s * prm[7]
    if kind == _BOUNCE:
        return _fold(prm[0] + prm[2] * t, prm[4], prm[5]), _fold(
            prm[1] + prm[3] * t, prm[6], prm[7]
        )
    if kind == _PATROL:
        return _patrol(prm, paths, start, count, t)
    if kind == _SEGMENT:
        return prm[0] + prm[2] * (t - prm[4]), prm[1] + prm[3] * (t - prm[4])
    return prm[0], prm[1]


@numba.njit(cache=True, nogil=True)
def positions(
    kinds: np.ndarray,  # (n,) int64
    params: np.ndarray,  # (n, 8)
    paths: np.ndarray,  # (m, 4): x, y, segment length, arc length
    path_index: np.ndarray,  # (n, 2) int64: first row and row count of each law's polyline
    t: float,
    out: np.ndarray,  # (n, 2)
) -> None:
    """Every law's position [m] at time ``t`` [s] into ``out``."""
    for j in range(kinds.shape[0]):
        x, y = law_position(kinds[j], params[j], paths, path_index[j, 0], path_index[j, 1], t)
        out[j, 0] = x
        out[j, 1] = y
