"""Compiled (numba) navfn of ``move-base-dwa``: the potential propagation and the path descent.

The twins, the readable references, are :func:`controllers._global_planner.propagate_twin` and
:func:`controllers._global_planner.path_twin`; the helpers here carry the names of navfn's
functions (``_update_cell`` = ``NavFn::updateCell``, ``_grad_cell`` = ``NavFn::gradCell``).
Kernel and twin do the same float64 operations in the same order, so potentials and paths are
bitwise equal (``tests/controllers/test_move_base_twins.py``). ``cache=True`` keeps the
compiled code on disk.

Arrays are flat (cell (x, y) is ``y * nx + x``): ``cost`` uint8 (navfn's cost array, 254 an
obstacle), ``pot`` float64, ``pending`` bool, ``gx``/``gy`` float64 gradients. Each run lists the cells
it changed (``touched``, ``gcells``) so that the next run resets only those (navfn resets the
whole grid: the same state, without touching 640,000 cells).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from navsim._jit import fresh_caches

fresh_caches("controllers")  # its numba caches true to the sources (navsim._jit)

POT_HIGH = 1.0e10
COST_OBS = 254
COST_NEUTRAL = 50
PRIORITY_INC = 2 * COST_NEUTRAL
BUFSIZE = 10000  # navfn's PRIORITYBUFSIZE: a full buffer drops pushes
INVSQRT2 = 0.707106781
PATH_STEP = 0.5  # [cells]


@numba.njit(cache=True, inline="always")
def _update_cell(cost: np.ndarray, pot: np.ndarray, n: int, nx: int) -> float:
    """NavFn::updateCell's new potential of cell ``n`` from its four neighbours (not stored)."""
    left = pot[n - 1]
    right = pot[n + 1]
    up = pot[n - nx]
    down = pot[n + nx]
    tc = left if left < right else right
    ta = up if up < down else down
    hf = float(cost[n])
    dc = tc - ta
    if dc < 0:
        dc = -dc
        ta = tc
    if dc >= hf:
        return ta + hf
    dd = dc / hf
    return ta + hf * (-0.2301 * dd * dd + 0.5307 * dd + 0.7040)


@numba.njit(cache=True, inline="always")
def _push_neighbours(
    cost: np.ndarray,
    pot: np.ndarray,
    pending: np.ndarray,
    nx: int,
    n: int,
    p: float,
    buf: np.ndarray,
    nbuf: int,
) -> int:
    """Push the neighbours of ``n`` that ``p`` lowers into ``buf`` (navfn's push_next/over).

    Called right after ``pot[n] = p``; the neighbours' potentials are those updateCell read.
    Returns the buffer's new length.
    """
    for k in (n - 1, n + 1, n - nx, n + nx):
        if pot[k] > p + INVSQRT2 * float(cost[k]):
            nbuf = _push(cost, pending, k, buf, nbuf)
    return nbuf


@numba.njit(cache=True, inline="always")
def _push(cost: np.ndarray, pending: np.ndarray, k: int, buf: np.ndarray, nbuf: int) -> int:
    """Add cell ``k`` to ``buf`` if on the grid, not pending, free and the buffer not full."""
    if k >= 0 and k < cost.shape[0] and not pending[k] and cost[k] < COST_OBS and nbuf < BUFSIZE:
        buf[nbuf] = k
        nbuf += 1
        pending[k] = True
    return nbuf


@numba.njit(cache=True, inline="always")
def _unmark(pending: np.ndarray, buf: np.ndarray, nbuf: int) -> None:
    for i in range(nbuf):
        pending[buf[i]] = False


@numba.njit(cache=True)
def propagate(
    cost: np.ndarray,
    pot: np.ndarray,
    pending: np.ndarray,
    nx: int,
    source: int,
    target: int,
    cycles: int,
    touched: np.ndarray,
) -> tuple[bool, int]:
    """Navfn's Dijkstra (``propNavFnDijkstra`` with ``atStart``) from ``source`` until ``target``.

    ``pot`` must be POT_HIGH and ``pending`` False everywhere on entry; on return ``pending``
    is False again and ``touched[:m]`` lists the m cells given a potential. Returns whether
    the propagation ended within ``cycles`` (it stops once ``target`` has a potential) and m.
    A push (navfn's push_cur / push_next / push_over) adds a cell that is on the grid, not
    pending, not an obstacle, to a buffer that is not full (``BUFSIZE``).
    """
    cur = np.empty(BUFSIZE, dtype=np.int64)
    nxt = np.empty(BUFSIZE, dtype=np.int64)
    ovr = np.empty(BUFSIZE, dtype=np.int64)
    n_cur = 0
    n_nxt = 0
    n_ovr = 0
    cur_t = float(COST_OBS)
    pot[source] = 0.0
    touched[0] = source
    m = 1
    for k in (source + 1, source - 1, source - nx, source + nx):
        n_cur = _push(cost, pending, k, cur, n_cur)
    cycle = 0
    while cycle < cycles:
        if n_cur == 0 and n_nxt == 0:
            break
        _unmark(pending, cur, n_cur)
        for i in range(n_cur):  # NavFn::updateCell of every cell of the current buffer
            n = cur[i]
            if cost[n] >= COST_OBS:
                continue
            p = _update_cell(cost, pot, n, nx)
            if p < pot[n]:
                if pot[n] >= POT_HIGH:
                    touched[m] = n
                    m += 1
                pot[n] = p
                if p < cur_t:  # the low-cost buffer (next) or the overflow
                    n_nxt = _push_neighbours(cost, pot, pending, nx, n, p, nxt, n_nxt)
                else:
                    n_ovr = _push_neighbours(cost, pot, pending, nx, n, p, ovr, n_ovr)
        n_cur = n_nxt  # the current buffer is spent: the next one becomes current
        n_nxt = 0
        cur, nxt = nxt, cur
        if n_cur == 0:  # done with this priority level: raise it, take the overflow
            cur_t += PRIORITY_INC
            n_cur = n_ovr
            n_ovr = 0
            cur, ovr = ovr, cur
        if pot[target] < POT_HIGH:
            break
        cycle += 1
    _unmark(pending, cur, n_cur)
    _unmark(pending, nxt, n_nxt)
    _unmark(pending, ovr, n_ovr)
    return cycle < cycles, m


@numba.njit(cache=True, inline="always")
def _grad_cell(
    n: int, nx: int, pot: np.ndarray, gx: np.ndarray, gy: np.ndarray, gcells: np.ndarray, ng: int
) -> int:
    if gx[n] + gy[n] > 0.0:
        return ng
    if n < nx or n > pot.shape[0] - nx:
        return ng
    cv = pot[n]
    dx = 0.0
    dy = 0.0
    if cv >= POT_HIGH:
        if pot[n - 1] < POT_HIGH:
            dx = -float(COST_OBS)
        elif pot[n + 1] < POT_HIGH:
            dx = float(COST_OBS)
        if pot[n - nx] < POT_HIGH:
            dy = -float(COST_OBS)
        elif pot[n + nx] < POT_HIGH:
            dy = float(COST_OBS)
    else:
        if pot[n - 1] < POT_HIGH:
            dx += pot[n - 1] - cv
        if pot[n + 1] < POT_HIGH:
            dx += cv - pot[n + 1]
        if pot[n - nx] < POT_HIGH:
            dy += pot[n - nx] - cv
        if pot[n + nx] < POT_HIGH:
            dy += cv - pot[n + nx]
    norm = math.sqrt(dx * dx + dy * dy)
    if norm > 0:
        norm = 1.0 / norm
        gx[n] = norm * dx
        gy[n] = norm * dy
        gcells[ng] = n
        ng += 1
    return ng


@numba.njit(cache=True, inline="always")
def _c_round(x: float) -> float:
    return math.copysign(math.floor(abs(x) + 0.5), x)  # C's round: halves away from zero


@numba.njit(cache=True, inline="always")
def _as_c_int(p: float) -> float:
    # navfn keeps the lowest potential in an int; x86 turns a float beyond int's range into INT_MIN
    return float(int(p)) if p < 2147483648.0 else -2147483648.0


@numba.njit(cache=True, inline="always")
def _lowest_neighbour(pot: np.ndarray, stc: int, nx: int) -> int:
    """The cell of the lowest potential among ``stc`` and its 8 neighbours (navfn's int test)."""
    up = stc + nx
    dn = stc - nx
    minc = stc
    minp = _as_c_int(pot[stc])
    for st in (dn - 1, dn, dn + 1, stc - 1, stc + 1, up - 1, up, up + 1):
        if pot[st] < minp:
            minp = _as_c_int(pot[st])
            minc = st
    return minc


@numba.njit(cache=True, inline="always")
def _near_unknown(pot: np.ndarray, stc: int, nx: int) -> bool:
    """Whether ``stc`` or one of its 8 neighbours has no potential yet."""
    up = stc + nx
    dn = stc - nx
    return (pot[stc] >= POT_HIGH or pot[stc + 1] >= POT_HIGH or pot[stc - 1] >= POT_HIGH
            or pot[up] >= POT_HIGH or pot[up + 1] >= POT_HIGH or pot[up - 1] >= POT_HIGH
            or pot[dn] >= POT_HIGH or pot[dn + 1] >= POT_HIGH or pot[dn - 1] >= POT_HIGH)  # fmt: skip


@numba.njit(cache=True, inline="always")
def _gradient(
    pot: np.ndarray,
    gx: np.ndarray,
    gy: np.ndarray,
    gcells: np.ndarray,
    ng: int,
    stc: int,
    nx: int,
    dx: float,
    dy: float,
) -> tuple[float, float, int]:
    """The gradient bilinearly interpolated at (stc + dx, stc + dy) and the new ``ng``."""
    up = stc + nx
    ng = _grad_cell(stc, nx, pot, gx, gy, gcells, ng)
    ng = _grad_cell(stc + 1, nx, pot, gx, gy, gcells, ng)
    ng = _grad_cell(up, nx, pot, gx, gy, gcells, ng)
    ng = _grad_cell(up + 1, nx, pot, gx, gy, gcells, ng)
    x1 = (1.0 - dx) * gx[stc] + dx * gx[stc + 1]
    x2 = (1.0 - dx) * gx[up] + dx * gx[up + 1]
    x = (1.0 - dy) * x1 + dy * x2
    y1 = (1.0 - dx) * gy[stc] + dx * gy[stc + 1]
    y2 = (1.0 - dx) * gy[up] + dx * gy[up + 1]
    y = (1.0 - dy) * y1 + dy * y2
    return x, y, ng


@numba.njit(cache=True, inline="always")
def _carry(stc: int, nx: int, dx: float, dy: float) -> tuple[int, float, float]:
    """Move ``stc`` by a cell where the offset (dx, dy) left (-1, 1) [cells]."""
    if dx > 1.0:
        stc += 1
        dx -= 1.0
    if dx < -1.0:
        stc -= 1
        dx += 1.0
    if dy > 1.0:
        stc += nx
        dy -= 1.0
    if dy < -1.0:
        stc -= nx
        dy += 1.0
    return stc, dx, dy


@numba.njit(cache=True)
def path(
    pot: np.ndarray,
    gx: np.ndarray,
    gy: np.ndarray,
    nx: int,
    start: int,
    goal: int,
    n: int,
    px: np.ndarray,
    py: np.ndarray,
    gcells: np.ndarray,
) -> tuple[int, int]:
    """Navfn's ``calcPath``: descend the potential from ``start`` towards ``goal`` (pot 0).

    ``gx``/``gy`` must be 0 everywhere on entry. Writes the path's cell coordinates into
    ``px``/``py`` (at least ``n`` long) and the cells given a gradient into ``gcells`` (at
    least ``4 n`` long). Returns the path's length (0: no path) and the number of those cells.
    """
    ns = pot.shape[0]
    stc = start
    dx = 0.0
    dy = 0.0
    npath = 0
    ng = 0
    for _ in range(n):
        near = max(0, min(ns - 1, stc + int(_c_round(dx)) + int(nx * _c_round(dy))))
        if pot[near] < COST_NEUTRAL:
            px[npath] = float(goal % nx)
            py[npath] = float(goal // nx)
            return npath + 1, ng
        if stc < nx + 1 or stc > ns - nx - 2:  # navfn: stc < nx || stc > ns - nx (reads past)
            return 0, ng
        px[npath] = stc % nx + dx
        py[npath] = stc // nx + dy
        npath += 1
        osc = npath > 2 and px[npath - 1] == px[npath - 3] and py[npath - 1] == py[npath - 3]
        if _near_unknown(pot, stc, nx) or osc:
            stc = _lowest_neighbour(pot, stc, nx)
            dx = 0.0
            dy = 0.0
            if pot[stc] >= POT_HIGH:
                return 0, ng
        else:
            x, y, ng = _gradient(pot, gx, gy, gcells, ng, stc, nx, dx, dy)
            if x == 0.0 and y == 0.0:
                return 0, ng
            ss = PATH_STEP / math.sqrt(x * x + y * y)
            stc, dx, dy = _carry(stc, nx, dx + x * ss, dy + y * ss)
    return 0, ng


@numba.njit(cache=True)
def cost_array(
    master: np.ndarray, cost: np.ndarray, nx: int, ny: int, box: np.ndarray, lut: np.ndarray
) -> bool:
    """Navfn's ``setCostmap`` (ROS costs through ``lut``) in ``box``, the border an obstacle.

    Returns whether any cell of the cost array changed.
    """
    x0 = max(box[0], 0)
    y0 = max(box[1], 0)
    x1 = min(box[2], nx - 1)
    y1 = min(box[3], ny - 1)
    changed = False
    for y in range(y0, y1 + 1):
        for x in range(x0, x1 + 1):
            k = y * nx + x
            c = COST_OBS if (x == 0 or y == 0 or x == nx - 1 or y == ny - 1) else lut[master[k]]
            if cost[k] != c:
                cost[k] = c
                changed = True
    return changed


@numba.njit(cache=True)
def reset(
    pot: np.ndarray,
    touched: np.ndarray,
    m: int,
    gx: np.ndarray,
    gy: np.ndarray,
    gcells: np.ndarray,
    ng: int,
) -> None:
    """POT_HIGH again at the ``m`` touched cells, no gradient at the ``ng`` gradient cells."""
    for i in range(m):
        pot[touched[i]] = POT_HIGH
    for i in range(ng):
        gx[gcells[i]] = 0.0
        gy[gcells[i]] = 0.0
