"""Compiled (numba) arithmetic of a crowd update around navground: headings in, velocities out.

Its twins, the readable references, are :func:`navsim.crowds.driver.facing` (each agent's
orientation) and :func:`navsim.crowds.driver.to_world` followed by
:func:`navsim.crowds.driver.clamp_speed` (each command rotated into the world's frame and
clamped to the top speed). Both do the same floating-point operations in the same order, no
fastmath; ``math.atan2``, ``cos``, ``sin`` and ``hypot`` lower to the C library, as the twins'
per-element ``math`` calls and ``np.hypot`` do, so the two give bitwise-equal floats
(``tests/crowds/test_kernel_twin.py``). One call each replaces about fifteen numpy calls on
arrays of 20 rows. ``cache=True`` keeps the compiled code on disk.
"""

from __future__ import annotations

import math

import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def facing_kernel(velocity: np.ndarray, to_target: np.ndarray, still: float) -> np.ndarray:
    """Each agent's orientation [rad] (n,): along its velocity, or towards its target."""
    n = velocity.shape[0]
    out = np.empty(n)
    for i in range(n):
        vx, vy = velocity[i, 0], velocity[i, 1]
        if math.hypot(vx, vy) > still:
            out[i] = math.atan2(vy, vx)
        else:
            out[i] = math.atan2(to_target[i, 1], to_target[i, 0])
    return out


@numba.njit(cache=True, nogil=True)
def world_velocity_kernel(relative: np.ndarray, heading: np.ndarray, top: np.ndarray) -> np.ndarray:
    """Commands (n, 2) in each agent's frame rotated by its heading [rad], clamped to ``top``."""
    n = relative.shape[0]
    out = np.empty((n, 2))
    for i in range(n):
        c, s = math.cos(heading[i]), math.sin(heading[i])
        x, y = relative[i, 0], relative[i, 1]
        wx, wy = c * x - s * y, s * x + c * y
        speed = math.hypot(wx, wy)
        if speed > top[i]:
            scale = top[i] / speed
            wx, wy = wx * scale, wy * scale
        out[i, 0], out[i, 1] = wx, wy
    return out
