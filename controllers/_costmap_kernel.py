"""Compiled (numba) costmap_2d steps of ``move-base-dwa``: the laser's obstacle layer, inflation.

The twins, the readable references, are in :mod:`controllers._costmap`
(``update_obstacles_twin``, ``fill_polygon_twin``, ``inflate_twin``); the kernels do the same
integer and floating-point operations in the same order on the flat (row-major) grid, so both
give bitwise-equal grids (``tests/controllers/test_move_base_twins.py``). ``cache=True`` keeps
the compiled code on disk.

Grids are ``uint8`` of shape (ny, nx) passed flat: cell (mx, my) is ``my * nx + mx``, as in
ROS. A box is ``[x_min, y_min, x_max, y_max]`` in cells, inclusive; ``x_min > x_max`` when
empty.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)

FREE = 0
LETHAL = 254


@numba.njit(cache=True, inline="always")
def _world_to_map(
    wx: float, wy: float, ox: float, oy: float, res: float, nx: int, ny: int
) -> tuple[bool, int, int]:
    if wx < ox or wy < oy:
        return False, 0, 0
    mx = int((wx - ox) / res)
    my = int((wy - oy) / res)
    return mx < nx and my < ny, mx, my


@numba.njit(cache=True, inline="always")
def _touch(box: np.ndarray, x: int, y: int) -> None:
    box[0] = min(box[0], x)
    box[1] = min(box[1], y)
    box[2] = max(box[2], x)
    box[3] = max(box[3], y)


@numba.njit(cache=True, inline="always")
def _sign(x: int) -> int:
    return 1 if x > 0 else -1  # costmap_2d's sign(): -1 for 0


@numba.njit(cache=True, inline="always")
def _raytrace(
    flat: np.ndarray,
    nx: int,
    x0: int,
    y0: int,
    x1: int,
    y1: int,
    max_length: int,
    value: int,
    box: np.ndarray,
) -> None:
    dx = x1 - x0
    dy = y1 - y0
    adx = abs(dx)
    ady = abs(dy)
    off_dx = _sign(dx)
    off_dy = _sign(dy) * nx
    offset = y0 * nx + x0
    dist = math.sqrt(float(dx * dx + dy * dy))
    scale = 1.0 if dist == 0.0 else min(1.0, max_length / dist)
    if adx >= ady:
        da, db, err, oa, ob, end = adx, ady, adx // 2, off_dx, off_dy, int(scale * adx)
    else:
        da, db, err, oa, ob, end = ady, adx, ady // 2, off_dy, off_dx, int(scale * ady)
    end = min(end, da)
    for _ in range(end):
        flat[offset] = value
        _touch(box, offset % nx, offset // nx)
        offset += oa
        err += db
        if err >= da:
            offset += ob
            err -= da
    flat[offset] = value
    _touch(box, offset % nx, offset // nx)


@numba.njit(cache=True)
def update_obstacles(
    flat: np.ndarray,
    nx: int,
    ny: int,
    ox: float,
    oy: float,
    res: float,
    sx: float,
    sy: float,
    px: np.ndarray,
    py: np.ndarray,
    obstacle_range: float,
    raytrace_cells: int,
    clearing: bool,
    marking: bool,
) -> np.ndarray:
    """Clear along every ray from the sensor (sx, sy), then mark every hit within range.

    Returns the box of the cells written.
    """
    box = np.array([nx, ny, -1, -1], dtype=np.int64)
    ok0, x0, y0 = _world_to_map(sx, sy, ox, oy, res, nx, ny)
    end_x = ox + nx * res
    end_y = oy + ny * res
    if clearing and ok0:
        for k in range(px.shape[0]):
            wx = px[k]
            wy = py[k]
            a = wx - sx
            b = wy - sy
            if wx < ox:
                t = (ox - sx) / a
                wx = ox
                wy = sy + b * t
            if wy < oy:
                t = (oy - sy) / b
                wx = sx + a * t
                wy = oy
            if wx > end_x:
                t = (end_x - sx) / a
                wx = end_x - 0.001
                wy = sy + b * t
            if wy > end_y:
                t = (end_y - sy) / b
                wx = sx + a * t
                wy = end_y - 0.001
            ok1, x1, y1 = _world_to_map(wx, wy, ox, oy, res, nx, ny)
            if ok1:
                _raytrace(flat, nx, x0, y0, x1, y1, raytrace_cells, FREE, box)
    if marking:
        r2 = obstacle_range * obstacle_range
        for k in range(px.shape[0]):
            ex = px[k] - sx
            ey = py[k] - sy
            if ex * ex + ey * ey >= r2:
                continue
            ok, mx, my = _world_to_map(px[k], py[k], ox, oy, res, nx, ny)
            if ok:
                flat[my * nx + mx] = LETHAL
                _touch(box, mx, my)
    return box


@numba.njit(cache=True)
def fill_polygon(
    flat: np.ndarray, nx: int, ny: int, cx: np.ndarray, cy: np.ndarray, value: int
) -> np.ndarray:
    """Set ``value`` in the cells of the convex polygon with vertex cells (cx, cy).

    The outline is traced edge by edge (the closing edge last), then every column is filled
    between its lowest and highest outline cell. Returns the box of the cells written.
    """
    box = np.array([nx, ny, -1, -1], dtype=np.int64)
    n = cx.shape[0]
    if n < 3:
        return box
    lo = np.full(nx, ny, dtype=np.int64)
    hi = np.full(nx, -1, dtype=np.int64)
    for i in range(n):
        j = (i + 1) % n
        _outline(cx[i], cy[i], cx[j], cy[j], lo, hi)
    for x in range(nx):
        if hi[x] < 0:
            continue
        for y in range(lo[x], hi[x] + 1):
            flat[y * nx + x] = value
            _touch(box, x, y)
    return box


@numba.njit(cache=True, inline="always")
def _outline(x0: int, y0: int, x1: int, y1: int, lo: np.ndarray, hi: np.ndarray) -> None:
    dx = x1 - x0
    dy = y1 - y0
    adx = abs(dx)
    ady = abs(dy)
    sx = _sign(dx)
    sy = _sign(dy)
    x = x0
    y = y0
    if adx >= ady:
        da, db, err = adx, ady, adx // 2
    else:
        da, db, err = ady, adx, ady // 2
    for _ in range(da):
        lo[x] = min(lo[x], y)
        hi[x] = max(hi[x], y)
        if adx >= ady:
            x += sx
        else:
            y += sy
        err += db
        if err >= da:
            if adx >= ady:
                y += sy
            else:
                x += sx
            err -= da
    lo[x] = min(lo[x], y)
    hi[x] = max(hi[x], y)


@numba.njit(cache=True)
def inflate(
    master: np.ndarray,
    layer: np.ndarray,
    nx: int,
    ny: int,
    box: np.ndarray,
    r_cells: int,
    table: np.ndarray,
) -> None:
    """Master = the layer in ``box``, raised to the inflation cost of the nearest lethal cell.

    ``table[|dx| * (r_cells + 1) + |dy|]`` is the cost at that cell offset (0 beyond the
    inflation radius); lethal cells up to ``r_cells`` outside the box count.
    """
    x0 = max(box[0], 0)
    y0 = max(box[1], 0)
    x1 = min(box[2], nx - 1)
    y1 = min(box[3], ny - 1)
    if x0 > x1 or y0 > y1:
        return
    for y in range(y0, y1 + 1):
        for x in range(x0, x1 + 1):
            master[y * nx + x] = layer[y * nx + x]
    w = r_cells + 1
    for sy in range(max(y0 - r_cells, 0), min(y1 + r_cells, ny - 1) + 1):
        for sx in range(max(x0 - r_cells, 0), min(x1 + r_cells, nx - 1) + 1):
            if layer[sy * nx + sx] != LETHAL:
                continue
            for y in range(max(sy - r_cells, y0), min(sy + r_cells, y1) + 1):
                dy = abs(y - sy)
                for x in range(max(sx - r_cells, x0), min(sx + r_cells, x1) + 1):
                    c = table[abs(x - sx) * w + dy]
                    k = y * nx + x
                    if c > master[k]:
                        master[k] = c
