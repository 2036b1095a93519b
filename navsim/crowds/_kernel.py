"""Compiled (numba) arithmetic of a crowd update around navground: one call before, one after.

:func:`prepare_kernel` does everything before navground's calls: the routes' advance (twin:
:meth:`navsim.crowds.route.Routes.targets`), each agent's orientation (twin:
:func:`navsim.crowds.driver.facing`) and navground's float32 states (twin: ``np.copyto`` into
a float32 array: the same round-to-nearest cast). :func:`world_velocity_kernel` does
everything after: each command rotated into the world's frame and clamped to the top speed
(twins: :func:`navsim.crowds.driver.to_world`, then :func:`navsim.crowds.driver.clamp_speed`).
The kernels do the twins' floating-point operations in the same order, no fastmath;
``math.atan2``, ``cos``, ``sin`` and ``hypot`` lower to the C library, as the twins'
per-element ``math`` calls and ``np.hypot`` do, so the two give bitwise-equal floats
(``tests/crowds/test_kernel_twin.py``). Each call replaces some fifteen numpy calls on arrays
of 20 rows (about 2 us of numba's dispatch instead of 15-40 us). ``cache=True`` keeps the
compiled code on disk.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from navsim._jit import fresh_caches

fresh_caches("navsim")  # its numba caches true to the sources (navsim._jit)


@numba.njit(cache=True, nogil=True)
def world_velocity_kernel(relative: np.ndarray, heading: np.ndarray, top: np.ndarray) -> np.ndarray:
    """Commands (n, 2) in each agent's frame rotated by its heading [rad], clamped to ``top``.

    ``relative`` may be navground's float32 (widened exactly, as ``astype(float)``).
    """
    n = relative.shape[0]
    out = np.empty((n, 2))
    for i in range(n):
        c, s = math.cos(heading[i]), math.sin(heading[i])
        x, y = float(relative[i, 0]), float(relative[i, 1])  # float32 rows: exact
        wx, wy = c * x - s * y, s * x + c * y
        speed = math.hypot(wx, wy)
        if speed > top[i]:
            scale = top[i] / speed
            wx, wy = wx * scale, wy * scale
        out[i, 0], out[i, 1] = wx, wy
    return out


@numba.njit(cache=True, nogil=True)
def prepare_kernel(
    states: np.ndarray,
    points: np.ndarray,
    counts: np.ndarray,
    loops: np.ndarray,
    tolerances: np.ndarray,
    index: np.ndarray,
    current: np.ndarray,
    moved: np.ndarray,
    give: np.ndarray,
    state32: np.ndarray,
    heading: np.ndarray,
    still: float,
) -> int:
    """Routes advanced, headings and float32 states of every agent; how many targets to give.

    Args:
        states: (n, >= 4) x, y, vx, vy of the agents [m, m/s].
        points: (n, k, 2) each agent's route points [m], padded after ``counts[i]``.
        counts: (n,) the number of points of each route.
        loops: (n,) each route wraps around after its last point.
        tolerances: (n,) each agent's reach distance [m].
        index: (n,) each agent's route index, advanced in place.
        current: (n, 2) each agent's target [m], replaced in place.
        moved: (n,) in: the agents whose target moved in the previous call (all at first);
            out: those whose target moved in this one.
        give: (n,) out: the targets to give navground, moved in this call or the previous.
        state32: (>= n, 4) float32, rows 0..n-1 set to ``states[:, :4]`` rounded.
        heading: (n,) each agent's orientation [rad], set.
        still: below this speed [m/s] an agent faces its target.
    """
    n = states.shape[0]
    count = 0
    for i in range(n):
        x, y = states[i, 0], states[i, 1]
        tol = tolerances[i]
        now = False
        if math.hypot(x - current[i, 0], y - current[i, 1]) <= tol:
            k, last = index[i], counts[i] - 1
            for _ in range(counts[i]):  # at most one round of the route per call
                if math.hypot(x - points[i, k, 0], y - points[i, k, 1]) > tol:
                    break
                if k == last and not loops[i]:
                    break
                k = 0 if k == last else k + 1
            now = k != index[i]
            index[i] = k
            current[i, 0], current[i, 1] = points[i, k, 0], points[i, k, 1]
        give[i] = now or moved[i]
        moved[i] = now
        count += 1 if give[i] else 0
        vx, vy = states[i, 2], states[i, 3]
        if math.hypot(vx, vy) > still:
            heading[i] = math.atan2(vy, vx)
        else:
            heading[i] = math.atan2(current[i, 1] - y, current[i, 0] - x)
        for j in range(4):
            state32[i, j] = np.float32(states[i, j])
    return count
