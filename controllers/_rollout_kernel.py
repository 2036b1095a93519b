"""Compiled (numba) base_local_planner steps of ``move-base-dwa``: distance maps, rollouts.

The twins, the readable references, are in :mod:`controllers._trajectory_rollout`
(``map_distances_twin``, ``score_samples_twin``, ``footprint_cells_twin``); the kernels do the
same integer and float64 operations in the same order (``math.cos``/``math.sin`` are the C
library's in both), so both give bitwise-equal maps, costs and end points
(``tests/controllers/test_move_base_twins.py``). ``cache=True`` keeps the compiled code on
disk.

Grids are flat (cell (x, y) is ``y * nx + x``): ``master`` the uint8 costmap, ``dist`` float64
MapGrid distances in cells (``ns`` = an obstacle, ``ns + 1`` = unreachable, ns the number of
cells, as ``obstacleCosts()`` / ``unreachableCellCosts()``).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)

LETHAL = 254
INSCRIBED = 253
NO_INFORMATION = 255


@numba.njit(cache=True, inline="always")
def _neighbour(j: int, cur: int, cx: int, nx: int, last: int) -> tuple[int, int]:
    """Neighbour ``j`` (left, right, down, up) of cell ``cur`` in column ``cx``: (cell, column).

    (-1, -1) when it is off the map (``last`` = the first cell of the top row).
    """
    if j == 0:
        if cx == 0:
            return -1, -1
        return cur - 1, cx - 1
    if j == 1:
        if cx == nx - 1:
            return -1, -1
        return cur + 1, cx + 1
    if j == 2:
        if cur < nx:
            return -1, -1
        return cur - nx, cx
    if cur >= last:
        return -1, -1
    return cur + nx, cx


@numba.njit(cache=True)
def map_distances(
    master: np.ndarray, nx: int, ny: int, seeds: np.ndarray, within: np.ndarray, dist: np.ndarray
) -> None:
    """MapGrid's ``computeTargetDistance``: 4-connected breadth-first distance from the seeds.

    ``dist`` is reset first; a lethal, inscribed or unknown cell outside the robot's footprint
    (``within``) stops the wave and gets the obstacle value ``ns`` (MapGrid::updatePathCell).
    The neighbours are visited left, right, down, up (x - 1, x + 1, y - 1, y + 1), as ROS.
    """
    ns = nx * ny
    obstacle = float(ns)
    mark = np.zeros(ns, dtype=np.bool_)
    for k in range(ns):
        dist[k] = ns + 1.0
    queue = np.empty(ns + seeds.shape[0], dtype=np.int64)
    qx = np.empty(ns + seeds.shape[0], dtype=np.int64)  # the column of each queued cell
    head = 0
    tail = 0
    for i in range(seeds.shape[0]):
        s = seeds[i]
        dist[s] = 0.0
        mark[s] = True
        queue[tail] = s
        qx[tail] = s % nx
        tail += 1
    last = ns - nx
    while head < tail:
        cur = queue[head]
        cx = qx[head]
        head += 1
        nd = dist[cur] + 1.0
        for j in range(4):
            k, kx = _neighbour(j, cur, cx, nx, last)
            if k < 0:
                continue
            if mark[k]:
                continue
            mark[k] = True
            c = master[k]
            if not within[k] and (c == LETHAL or c == INSCRIBED or c == NO_INFORMATION):
                dist[k] = obstacle
                continue
            if nd < dist[k]:
                dist[k] = nd
            queue[tail] = k
            qx[tail] = kx
            tail += 1


@numba.njit(cache=True, inline="always")
def _line_cost(master: np.ndarray, nx: int, x0: int, y0: int, x1: int, y1: int) -> float:
    """CostmapModel::lineCost along base_local_planner's LineIterator (Bresenham)."""
    dx = abs(x1 - x0)
    dy = abs(y1 - y0)
    xinc1 = 1 if x1 >= x0 else -1
    xinc2 = xinc1
    yinc1 = 1 if y1 >= y0 else -1
    yinc2 = yinc1
    if dx >= dy:
        xinc1 = 0
        yinc2 = 0
        den = dx
        num = dx // 2
        numadd = dy
        npix = dx
    else:
        xinc2 = 0
        yinc1 = 0
        den = dy
        num = dy // 2
        numadd = dx
        npix = dy
    x = x0
    y = y0
    worst = 0.0
    for _ in range(npix + 1):
        c = master[y * nx + x]
        if c == NO_INFORMATION:
            return -2.0
        if c == LETHAL:
            return -1.0
        if c > worst:
            worst = float(c)
        num += numadd
        if num >= den:
            num -= den
            x += xinc1
            y += yinc1
        x += xinc2
        y += yinc2
    return worst


@numba.njit(cache=True, inline="always")
def _footprint_cost(
    master: np.ndarray,
    nx: int,
    ny: int,
    ox: float,
    oy: float,
    res: float,
    fpx: np.ndarray,
    fpy: np.ndarray,
    x: float,
    y: float,
    c: float,
    s: float,
    vx: np.ndarray,
    vy: np.ndarray,
) -> float:
    """CostmapModel::footprintCost of the footprint at (x, y) heading (c, s) = (cos, sin)."""
    n = fpx.shape[0]
    for i in range(n):
        wx = x + (fpx[i] * c - fpy[i] * s)
        wy = y + (fpx[i] * s + fpy[i] * c)
        if wx < ox or wy < oy:
            return -3.0
        mx = int((wx - ox) / res)
        my = int((wy - oy) / res)
        if mx >= nx or my >= ny:
            return -3.0
        vx[i] = mx
        vy[i] = my
    worst = 0.0
    for i in range(n):
        j = i + 1 if i + 1 < n else 0
        lc = _line_cost(master, nx, vx[i], vy[i], vx[j], vy[j])
        if lc < 0:
            return lc
        if lc > worst:
            worst = lc
    return worst


@numba.njit(cache=True, inline="always")
def _new_velocity(vg: float, vi: float, a_max: float, dt: float) -> float:
    if vg - vi >= 0:
        return min(vg, vi + a_max * dt)
    return max(vg, vi - a_max * dt)


@numba.njit(cache=True)
def score_samples(
    pose: np.ndarray,
    vel: np.ndarray,
    svx: np.ndarray,
    svth: np.ndarray,
    sim: np.ndarray,
    master: np.ndarray,
    grid: np.ndarray,
    fpx: np.ndarray,
    fpy: np.ndarray,
    pmap: np.ndarray,
    gmap: np.ndarray,
    weights: np.ndarray,
    attractor: np.ndarray,
    costs: np.ndarray,
    ends: np.ndarray,
) -> None:
    """TrajectoryPlanner::generateTrajectory of every sample (svx[i], svth[i]).

    ``pose`` = (x, y, theta), ``vel`` = (vx, vtheta) now; ``sim`` = (sim_time,
    sim_granularity, angular_sim_granularity, acc_lim_x, acc_lim_theta); ``grid`` = (nx, ny,
    ox, oy, res); ``weights`` = (path_distance_bias, goal_distance_bias, occdist_scale,
    impossible cost); ``attractor`` = (on, x, y) for ``simple_attractor``. Writes each
    sample's cost (-1: the footprint hits, -2: no path to the goal) and the last point
    (x, y, theta) of its trajectory (the start pose when it has none).
    """
    vxs = np.empty(fpx.shape[0], dtype=np.int64)
    vys = np.empty(fpx.shape[0], dtype=np.int64)
    for k in range(svx.shape[0]):
        costs[k] = _rollout(
            k, svx[k], svth[k], pose, vel, sim, master, grid, fpx, fpy, pmap, gmap, weights,
            attractor, ends, vxs, vys,
        )  # fmt: skip


@numba.njit(cache=True, inline="always")
def _rollout(
    k: int,
    vx_s: float,
    vth_s: float,
    pose: np.ndarray,
    vel: np.ndarray,
    sim: np.ndarray,
    master: np.ndarray,
    grid: np.ndarray,
    fpx: np.ndarray,
    fpy: np.ndarray,
    pmap: np.ndarray,
    gmap: np.ndarray,
    weights: np.ndarray,
    attractor: np.ndarray,
    ends: np.ndarray,
    vxs: np.ndarray,
    vys: np.ndarray,
) -> float:
    """One sample's trajectory (generateTrajectory): its cost; its last point into ``ends[k]``."""
    nx = int(grid[0])
    ny = int(grid[1])
    ox = grid[2]
    oy = grid[3]
    res = grid[4]
    sim_time, gran, agran, acc_x, acc_th = sim[0], sim[1], sim[2], sim[3], sim[4]
    steps = int(max((abs(vx_s) * sim_time) / gran, abs(vth_s) / agran) + 0.5)
    if steps == 0:
        steps = 1
    dt = sim_time / steps
    x, y, th = pose[0], pose[1], pose[2]
    vx_i, vth_i = vel[0], vel[1]
    path_d = goal_d = occ = 0.0
    ends[k, 0], ends[k, 1], ends[k, 2] = x, y, th
    for _ in range(steps):
        if x < ox or y < oy:
            return -1.0
        cx = int((x - ox) / res)
        cy = int((y - oy) / res)
        if cx >= nx or cy >= ny:
            return -1.0
        c = math.cos(th)
        s = math.sin(th)
        fc = _footprint_cost(master, nx, ny, ox, oy, res, fpx, fpy, x, y, c, s, vxs, vys)
        if fc < 0:
            return -1.0
        cell = cy * nx + cx
        occ = max(max(occ, fc), float(master[cell]))
        if attractor[0] != 0.0:
            goal_d = (x - attractor[1]) * (x - attractor[1]) + (y - attractor[2]) * (
                y - attractor[2]
            )
        else:
            path_d = pmap[cell]
            goal_d = gmap[cell]
            if weights[3] <= goal_d or weights[3] <= path_d:  # the impossible cost
                return -2.0
        ends[k, 0], ends[k, 1], ends[k, 2] = x, y, th
        vx_i = _new_velocity(vx_s, vx_i, acc_x, dt)
        vth_i = _new_velocity(vth_s, vth_i, acc_th, dt)
        x = x + (vx_i * c) * dt
        y = y + (vx_i * s) * dt
        th = th + vth_i * dt
    return weights[0] * path_d + goal_d * weights[1] + weights[2] * occ


@numba.njit(cache=True)
def footprint_costs(
    master: np.ndarray,
    grid: np.ndarray,
    fpx: np.ndarray,
    fpy: np.ndarray,
    x: float,
    y: float,
    thetas: np.ndarray,
    costs: np.ndarray,
) -> None:
    """CostmapModel::footprintCost at (x, y) for every heading in ``thetas`` (into ``costs``)."""
    nx = int(grid[0])
    ny = int(grid[1])
    vxs = np.empty(fpx.shape[0], dtype=np.int64)
    vys = np.empty(fpx.shape[0], dtype=np.int64)
    for i in range(thetas.shape[0]):
        th = thetas[i]
        costs[i] = _footprint_cost(
            master,
            nx,
            ny,
            grid[2],
            grid[3],
            grid[4],
            fpx,
            fpy,
            x,
            y,
            math.cos(th),
            math.sin(th),
            vxs,
            vys,
        )


@numba.njit(cache=True)
def footprint_cells(within: np.ndarray, nx: int, cx: np.ndarray, cy: np.ndarray) -> None:
    """FootprintHelper::getFootprintCells(fill): outline and column fill marked in ``within``."""
    n = cx.shape[0]
    ny = within.shape[0] // nx
    lo = np.full(nx, ny, dtype=np.int64)
    hi = np.full(nx, -1, dtype=np.int64)
    for i in range(n):
        j = i + 1 if i + 1 < n else 0
        x0, y0, x1, y1 = cx[i], cy[i], cx[j], cy[j]
        dx = abs(x1 - x0)
        dy = abs(y1 - y0)
        sx = 1 if x1 >= x0 else -1
        sy = 1 if y1 >= y0 else -1
        x = x0
        y = y0
        if dx >= dy:
            den, num, numadd, npix = dx, dx // 2, dy, dx
        else:
            den, num, numadd, npix = dy, dy // 2, dx, dy
        for _ in range(npix + 1):
            lo[x] = min(lo[x], y)
            hi[x] = max(hi[x], y)
            num += numadd
            if num >= den:
                num -= den
                if dx >= dy:
                    y += sy
                else:
                    x += sx
            if dx >= dy:
                x += sx
            else:
                y += sy
    for x in range(nx):
        for y in range(lo[x], hi[x] + 1):
            within[y * nx + x] = True
