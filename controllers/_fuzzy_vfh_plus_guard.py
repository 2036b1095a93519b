"""fuzzy-vfh+'s 360 deg proximity guard and arc check: predicted clearances of candidate motions.

The robot does not move along a direction the moment it chooses it: it turns there through
the fuzzy controller and its yaw limits. :func:`path_table` predicts, once per episode, the
path of the robot's centre (robot frame, x ahead, starting at rest in yaw) when it steers at
each of ``2 (samples - 1)`` directions over the full circle, by integrating the controller's
own yaw law at the constant speed. :func:`path_clearance` then measures, at every predicted
instant, the distance to every sensed obstacle, wherever it is (ahead, beside, behind) and
moved at its velocity, and compares it with the obstacle's *budget*: the guard margin, or
the obstacle's clearance now if that is smaller, so that moving away from an obstacle that is
already close is allowed and approaching it is not. :func:`guard_scores` does this for the
front directions (a direction is danger when its score is negative) and :func:`arc_clearance`
for the arc a command drives during one control period.

Obstacles are arrays (5, n) in the robot frame: centre x, y [m], radius [m] (0 for a scan
point), ground velocity vx, vy [m/s]. :func:`path_clearance` is the readable twin of the
numba kernel :func:`controllers._fuzzy_vfh_kernel.guard_path_clearances` (same operations in
the same order, bitwise equal: ``tests/controllers/test_fuzzy_vfh_plus_twin.py``), which
:func:`guard_scores` and :func:`bearing_scores` call unless ``compiled=False``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from controllers._fuzzy_vfh_kernel import guard_path_clearances
from controllers._fuzzy_vfh_plus_kernel import CHUNK

#: Speed factors the arc check tries, in order.
ARC_SPEEDS = (1.0, 0.5, 0.0)
#: Slack [m] below an obstacle's current clearance that still counts as "not approaching".
SLACK = 1e-4


def path_table(  # noqa: PLR0913
    step: float,
    n_dirs: int,
    n_steps: int,
    speed: float,
    yaw_law: Callable[[float, float], float],
    turn_first: float = math.inf,
) -> np.ndarray:
    """Predicted centre positions (n_dirs, n_steps, 2) [m] when steering at each direction.

    Direction m is the bearing -pi + m * 2 pi / n_dirs relative to the heading; the robot
    starts at the origin heading along x with zero yaw rate, moves at ``speed`` and turns at
    ``yaw_law(error, w_prev)`` [rad/s] (the fuzzy controller and the yaw limits). With a
    finite ``turn_first`` [rad] it first turns on the spot until the heading error is at
    most ``turn_first`` (taken as instantaneous: the spot turn moves nothing, and the
    horizon counts the driving only). Positions at t = step, 2 step, ..., n_steps step [s]
    after the start of the driving (midpoint rule).

    >>> t = path_table(0.05, 4, 2, 0.1, lambda e, w: 0.0)
    >>> t[2].round(6).tolist()  # straight ahead
    [[0.005, 0.0], [0.01, 0.0]]
    """
    table = np.empty((n_dirs, n_steps, 2))
    for m in range(n_dirs):
        goal = -math.pi + m * (2.0 * math.pi / n_dirs)
        psi = w = x = y = 0.0
        if abs(goal) > turn_first:  # the spot turn, to turn_first short of the goal
            psi = goal - turn_first if goal > 0.0 else goal + turn_first
        for i in range(n_steps):
            err = (goal - psi + math.pi) % (2.0 * math.pi) - math.pi
            w = yaw_law(err, w)
            mid = psi + 0.5 * step * w
            x += speed * step * math.cos(mid)
            y += speed * step * math.sin(mid)
            psi += step * w
            table[m, i, 0] = x
            table[m, i, 1] = y
    return table


def path_circles(table: np.ndarray, chunk: int = CHUNK) -> np.ndarray:
    """Per path of ``table`` (directions, steps, 2) circles holding its points [m].

    Returns (directions, 1 + ceil(steps / chunk), 3): rows (centre x, centre y, radius),
    first the circle of all the path's points, then one per ``chunk`` successive points;
    each centred on its points' bounding box, its radius their largest distance from the
    centre, widened by a rounding allowance. The compiled guard skips what lies too far
    from an obstacle (:func:`controllers._fuzzy_vfh_plus_kernel.path_score`).

    >>> path_circles(np.array([[[0.0, 0.0], [0.02, 0.0], [0.04, 0.0]]]), 2).round(9).tolist()
    [[[0.02, 0.0, 0.02], [0.01, 0.0, 0.01], [0.04, 0.0, 0.0]]]
    """
    parts = [table] + [table[:, a : a + chunk] for a in range(0, table.shape[1], chunk)]
    out = np.empty((table.shape[0], len(parts), 3))
    for q, pts in enumerate(parts):
        centre = 0.5 * (pts.min(axis=1) + pts.max(axis=1))
        off = pts - centre[:, None, :]
        out[:, q, :2] = centre
        out[:, q, 2] = np.hypot(off[..., 0], off[..., 1]).max(axis=1) * (1.0 + 1e-9) + 1e-12
    return out


def yield_factors(speed: float) -> tuple[float, ...]:
    """The speed factors ``yield_to_movers`` tries, in order: ``speed``, then waiting.

    >>> yield_factors(0.5), yield_factors(0.0)
    ((0.5, 0.0), (0.0,))
    """
    return (speed, 0.0) if speed > 0.0 else (0.0,)


def guard_tables(  # noqa: PLR0913
    step: float,
    n_dirs: int,
    n_steps: int,
    speed: float,
    yaw_law: Callable[[float, float], float],
    turn_first: float,
    factors: tuple[float, ...] = (),
    slow_steps: int = 0,
) -> tuple[np.ndarray, tuple[tuple[float, np.ndarray], ...]]:
    """The guard's :func:`path_table` pair, and one per slower speed ``factor``.

    Returns (tables (2, n_dirs, n_steps, 2): driving on, and turning on the spot first
    by ``turn_first`` [rad]; ((factor, tables at ``factor * speed`` over ``slow_steps``
    steps, default ``n_steps``), ...), each pair the driving-on table twice, as only that
    one is read when steering at the goal).
    """
    tables = np.stack(
        [
            path_table(step, n_dirs, n_steps, speed, yaw_law),
            path_table(step, n_dirs, n_steps, speed, yaw_law, turn_first),
        ]
    )
    slow = []
    for k in factors:
        path = path_table(step, n_dirs, slow_steps or n_steps, k * speed, yaw_law)
        slow.append((k, np.stack([path, path])))
    return tables, tuple(slow)


def budgets(obstacles: np.ndarray, r_r: float, margin: float) -> np.ndarray:
    """Per obstacle, the least clearance [m] a motion may reach: min(margin, now - SLACK).

    >>> ob = np.array([[0.05, 0.2], [0.0, 0.0], [0.02, 0.02], [0.0, 0.0], [0.0, 0.0]])
    >>> budgets(ob, 0.0275, 0.003).round(6).tolist()
    [0.0024, 0.003]
    """
    x, y, rad = obstacles[0], obstacles[1], obstacles[2]
    out = np.empty(x.shape[0])
    for j in range(x.shape[0]):
        now = float(np.hypot(float(x[j]), float(y[j]))) - float(rad[j]) - r_r - SLACK
        out[j] = margin if margin < now else now
    return out


def path_clearance(
    path: np.ndarray,
    step: float,
    n_steps: int,
    obstacles: np.ndarray,
    budget: np.ndarray,
    r_r: float,
    rot: tuple[float, float] = (1.0, 0.0),
) -> float:
    """Least (clearance - budget) [m] over the first ``n_steps`` points of ``path`` (n, 2).

    The path is first rotated by the angle whose (cos, sin) is ``rot`` (a direction between
    two of the table's). At t_i = (i + 1) step the obstacle's centre is at its centre now
    plus velocity * t_i; inf without obstacles (or steps).

    >>> path = np.array([[0.01, 0.0], [0.02, 0.0]])
    >>> ob = np.array([[0.06], [0.0], [0.02], [0.0], [0.0]])
    >>> round(path_clearance(path, 0.1, 2, ob, np.array([0.0]), 0.0275), 6)
    -0.0075
    """
    x, y, rad, vx, vy = obstacles
    c, s = rot
    best = math.inf
    for j in range(x.shape[0]):
        xj, yj, vxj, vyj = float(x[j]), float(y[j]), float(vx[j]), float(vy[j])
        low = math.inf
        for i in range(n_steps):
            t = (i + 1) * step
            px, py = float(path[i, 0]), float(path[i, 1])
            dx = (px * c - py * s) - (xj + vxj * t)
            dy = (px * s + py * c) - (yj + vyj * t)
            d2 = dx * dx + dy * dy
            if d2 < low:
                low = d2
        clear = math.sqrt(low) - float(rad[j]) - r_r - float(budget[j])
        if clear < best:
            best = clear
    return best


def guard_scores(
    table: np.ndarray,
    step: float,
    n_steps: int,
    samples: int,
    obstacles: np.ndarray,
    budget: np.ndarray,
    r_r: float,
    compiled: bool = True,
) -> list[float]:
    """:func:`path_clearance` of each of the ``samples`` front directions, -pi/2 to pi/2 [m].

    Every direction of ``table`` (one path table, 2 (samples - 1) directions over the full
    circle, so index (samples - 1) // 2 is -pi/2) from -pi/2 to pi/2; negative: danger.

    A yaw law that turns to the direction within one step: straight ahead passes 5 cm
    from the disc's centre (clearance 0.05 - 0.02 - 0.0275), a side path's nearest point
    is its first, (0.0035, +-0.0035) m:

    >>> t = path_table(0.05, 4, 2, 0.1, lambda e, w: e / 0.05)
    >>> ob = np.array([[0.06], [0.0], [0.02], [0.0], [0.0]])
    >>> [round(c, 4) for c in guard_scores(t, 0.05, 2, 3, ob, np.array([0.0]), 0.0275)]
    [0.0091, 0.0025, 0.0091]
    """
    first = (samples - 1) // 2
    if compiled:
        paths = table[first : first + samples]
        return guard_path_clearances(
            paths, step, n_steps, obstacles, budget, r_r, 1.0, 0.0
        ).tolist()
    return [
        path_clearance(table[first + k], step, n_steps, obstacles, budget, r_r)
        for k in range(samples)
    ]


def bearing_scores(  # noqa: PLR0913
    tables: np.ndarray,
    bearing: float,
    step: float,
    n_steps: int,
    obstacles: np.ndarray,
    budget: np.ndarray,
    r_r: float,
    compiled: bool = True,
) -> tuple[float, float]:
    """:func:`path_clearance` driving on and after turning on the spot toward any ``bearing``.

    The table direction nearest ``bearing``, its paths rotated by the difference (so the
    score changes continuously with the bearing).
    """
    m = direction_index(bearing, tables.shape[1])
    d = bearing - (-math.pi + m * (2.0 * math.pi / tables.shape[1]))
    rot = (math.cos(d), math.sin(d))
    if compiled:
        a, b = guard_path_clearances(tables[:, m], step, n_steps, obstacles, budget, r_r, *rot)
        return float(a), float(b)
    a = path_clearance(tables[0, m], step, n_steps, obstacles, budget, r_r, rot)
    b = path_clearance(tables[1, m], step, n_steps, obstacles, budget, r_r, rot)
    return a, b


def direction_index(bearing: float, n_dirs: int) -> int:
    """Index of the table direction nearest ``bearing`` [rad].

    >>> direction_index(0.0, 72), direction_index(math.pi, 72), direction_index(-math.pi, 72)
    (36, 0, 0)
    """
    k = int(math.floor((bearing + math.pi) * n_dirs / (2.0 * math.pi) + 0.5))
    return k % n_dirs


def arc_clearance(
    v: float,
    w: float,
    period: float,
    steps: int,
    obstacles: np.ndarray,
    budget: np.ndarray,
    r_r: float,
) -> float:
    """Least (clearance - budget) [m] along the arc driven with (v, w) for ``period`` [s].

    The robot's centre at t = period * i / steps (i = 1..steps) on the arc of curvature
    w / v against each obstacle at its predicted centre.

    >>> ob = np.array([[0.06], [0.0], [0.02], [0.0], [0.0]])
    >>> round(arc_clearance(0.05, 0.0, 0.2, 4, ob, np.array([0.001]), 0.0275), 6)
    0.0015
    """
    x, y, rad, vx, vy = obstacles
    best = math.inf
    for j in range(x.shape[0]):
        xj, yj, vxj, vyj = float(x[j]), float(y[j]), float(vx[j]), float(vy[j])
        low = math.inf
        for i in range(1, steps + 1):
            t = period * i / steps
            if abs(w) > 1e-9:
                px = v * math.sin(w * t) / w
                py = v * (1.0 - math.cos(w * t)) / w
            else:
                px = v * t
                py = 0.0
            dx = px - (xj + vxj * t)
            dy = py - (yj + vyj * t)
            d2 = dx * dx + dy * dy
            if d2 < low:
                low = d2
        c = math.sqrt(low) - float(rad[j]) - r_r - float(budget[j])
        if c < best:
            best = c
    return best


def arc_speed(  # noqa: PLR0913
    speed: float,
    w: float,
    period: float,
    obstacles: np.ndarray,
    r_r: float,
    margin: float,
    steps: int = 4,
) -> tuple[float, float]:
    """The first speed of :data:`ARC_SPEEDS` whose arc keeps ``margin``, and its factor.

    Each obstacle's budget is :func:`budgets` with ``margin`` [m]; the arc is driven with
    (``speed`` * factor, ``w``) for ``period`` [s], checked at ``steps`` points
    (:func:`arc_clearance`). None clear: the factor with the best clearance.

    A disc 1.25 cm from the robot's edge: 1 cm of travel at full speed leaves 0.25 cm, less
    than the 0.3 cm margin; half speed leaves 0.75 cm:

    >>> ob = np.array([[0.06], [0.0], [0.02], [0.0], [0.0]])
    >>> arc_speed(0.05, 0.0, 0.2, ob, 0.0275, 0.003)
    (0.025, 0.5)
    """
    budget = budgets(obstacles, r_r, margin)
    best, best_k = -math.inf, 1.0
    for k in ARC_SPEEDS:
        v = speed * k
        c = arc_clearance(v, w, period, steps, obstacles, budget, r_r)
        if c >= 0.0:
            return v, k
        if c > best:
            best, best_k = c, k
    return speed * best_k, best_k
