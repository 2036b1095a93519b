"""Compiled (numba) act() of ``fuzzy_vfh_plus`` in scan perception: tracker and step, one call.

:func:`scan_step_kernel` is
:func:`controllers._fuzzy_vfh_plus_track_kernel.track_scan_kernel` followed by
:func:`controllers._fuzzy_vfh_plus_step_kernel.step_kernel` (with the velocities zeroed
when they are switched off), so that one scan-perception ``act()`` makes one compiled call
and no array crosses into Python but the result and the new tracks. Its twin is
``_fuzzy_vfh_plus_step.scan_control_step`` with ``compiled=False``: the tracker's twins
(``_fuzzy_vfh_plus_track.scan_obstacles``), then ``step_twin``. Bitwise equality:
``tests/controllers/test_fuzzy_vfh_plus_step.py``. ``cache=True`` keeps the compiled code on
disk.
"""

from __future__ import annotations

import numba
import numpy as np

from controllers._fuzzy_vfh_plus_step_kernel import step_kernel
from controllers._fuzzy_vfh_plus_track_kernel import track_scan_kernel
from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)


@numba.njit(cache=True, nogil=True)
def scan_step_kernel(  # noqa: PLR0913
    r, x, y, th, prev, dt, target, goal_dist, D, half, committed, straight, blocked, spot, hit,
    grid, wait, w_prev, period, c, s, ox, oy, max_range, closed, gap, tol, r_max, gate, smoothing,
    deadband, velocities, tables, circles, slow, slow_circles, factors, fis, cfg,
):  # type: ignore[no-untyped-def]  # fmt: skip
    """(the step's packed result, the new tracks) of one scan.

    What changes every step comes first: the ranges, the pose, the previous tracks and the
    time since them (``track_scan_kernel``'s), then ``step_kernel``'s per-step arguments
    (``target`` .. ``period``). Then what is fixed while the scan geometry is (built once,
    ``_fuzzy_vfh_plus_step.scan_setup``): the rays' cosines and sines, the sensor's mount,
    the range, 360 deg or not, the tracker's parameters, ``velocities`` (False: every
    obstacle taken as static) and ``step_kernel``'s fixed inputs from ``tables`` on (C's
    danger is the scan points').
    """
    pts, tracks, gobs = track_scan_kernel(
        r, c, s, ox, oy, max_range, x, y, th, closed, prev, dt, gap, tol, r_max, gate,
        smoothing, deadband,
    )  # fmt: skip
    if not velocities:
        for row in range(3, 5):
            for j in range(pts.shape[1]):
                pts[row, j] = 0.0
            for j in range(gobs.shape[1]):
                gobs[row, j] = 0.0
    none = np.empty(0)
    out = step_kernel(
        pts, gobs, none, none, np.empty(0, np.int64), True, tables, circles, slow,
        slow_circles, factors, fis, cfg, target, goal_dist, D, half, committed, straight,
        blocked, spot, hit, grid, wait, w_prev, period,
    )  # fmt: skip
    return out, tracks
