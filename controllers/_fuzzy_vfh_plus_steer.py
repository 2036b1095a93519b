"""fuzzy-vfh+'s desired direction: the paper's circle C and vacant intervals, plus the fixes.

Obstacles come as arrays (5, n) in the robot frame (x ahead, y left): centres x, y [m], radii
[m] (0 for a scan point) and ground velocities vx, vy [m/s] (0 when unknown or switched off).
Two sets: ``cobs``, what the paper tests against C (the discs, or the scan's points), and
``gobs``, what the guard predicts (the discs, or the circles fitted to the scan plus the
points no circle explains). Bearings are relative to the heading. The steps
(``docs/controllers.md``):

1. :func:`circle_danger`: the paper's danger intervals from the obstacles meeting C (discs
   exactly, :func:`~controllers._fuzzy_vfh_intervals.disc_interval`; scan points over their
   beam width); the caller sets C's diameter (the hysteresis on C);
2. the guard's danger intervals: runs of front directions whose predicted path breaks an
   obstacle's budget (:mod:`controllers._fuzzy_vfh_plus_guard`);
3. :func:`goal_is_clear`: steer at the goal when its straight segment keeps every obstacle's
   budget plus r_r and its predicted path passes the guard;
4. otherwise the vacant intervals; in each a direction to steer at (:func:`aim_direction`:
   the paper's middle, or the one nearest the target a margin inside); the size test
   (:func:`segment_clearance`, the ray stopping at the goal); :func:`choose` the interval
   (the paper's rule or the target's, keeping the last one while it passes: hysteresis);
   if none passes, the direction all round with the best guard score (:func:`best_direction`).

:func:`steer` chains them. The guard's clearances run compiled (``cfg.compiled``); the rest is
plain Python.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from controllers._fuzzy_vfh_intervals import (
    HALF_PI,
    TIE_BREAKS,
    candidate_intervals,
    candidate_order,
    disc_interval,
    merge_sorted,
)
from controllers._fuzzy_vfh_plus_guard import (
    bearing_scores,
    budgets,
    guard_scores,
)
from controllers._fuzzy_vfh_plus_kernel import best_all_round_kernel, danger_kernel

Intervals = tuple[list[float], list[float]]


@dataclass(frozen=True)
class SteerConfig:
    """The fixed inputs of :func:`steer` (SI units, radians).

    Attributes:
        r_r: robot radius [m].
        need: clearance the size test requires of an interval's aim ray [m].
        margin: the guard's margin [m] (the most an obstacle's budget can be).
        half: half a scan ray's width [rad] (a scan point's share of danger).
        tie: index into :data:`~controllers._fuzzy_vfh_intervals.TIE_BREAKS`.
        by_target: order the candidates by the target bearing (VFH's rule) instead of the
            heading (the paper's).
        guard: use the proximity guard.
        go_straight: steer at the goal when its straight path is clear.
        ray_to_goal: the size test's ray stops at the goal.
        keep: hold a chosen direction while it stays valid, and start steering at the goal
            only with ``goal_slack`` to spare (hysteresis).
        aim_margin: NaN: steer at the chosen interval's middle (eq. 8); otherwise at the
            direction nearest the target at least this far [rad] inside both borders (the
            middle when the interval is narrower than twice this).
        samples: front directions the guard tests, -pi/2 to pi/2 (odd).
        step: time between the guard's predicted points [s].
        n_steps: predicted points (the horizon is ``n_steps * step``).
        speed: the robot's speed [m/s] (to stop predicting at the goal).
        turn_first: heading error [rad] above which a direction safe only after turning on
            the spot is turned to on the spot.
        goal_slack: half the hysteresis band [m] (with ``keep``): steering at the goal needs
            this much clearance to spare to start and may lose this much to go on; a held
            direction too.
        leave_margin: how much closer to the goal [m] than where steering at it last stopped
            the robot must be to steer at it again (Bug2's leaving rule).
        compiled: the guard's clearances through the numba kernel (False: the twin).
        points: ``cobs`` are scan points (radius 0): with ``compiled`` the danger intervals
            come from :func:`~controllers._fuzzy_vfh_plus_kernel.danger_kernel`.
    """

    r_r: float
    need: float
    margin: float
    half: float
    tie: int
    by_target: bool
    guard: bool
    go_straight: bool
    ray_to_goal: bool
    keep: bool
    aim_margin: float
    samples: int
    step: float
    n_steps: int
    speed: float
    turn_first: float
    goal_slack: float
    leave_margin: float
    compiled: bool = True
    points: bool = False


@dataclass(frozen=True)
class Decision:
    """What :func:`steer` chose (bearings relative to the heading [rad])."""

    phi: float  # desired direction
    lo: float  # chosen vacant interval (NaN: steering at the goal or at a guard sample)
    hi: float
    mode: int  # 0: at the goal, nothing in the way; 1: at the goal, path clear; 2: an
    #            interval; 3: no interval passes, the best guard direction; 4: the
    #            direction held from before
    n_danger: int  # merged danger intervals in C
    engaged: bool  # something meets C (the hysteresis state)
    turn_first: bool  # phi is safe only after turning on the spot
    danger: Intervals  # all danger intervals (C and guard), merged
    vacant: Intervals  # the candidates


def circle_danger(cobs: np.ndarray, D: float, half: float) -> tuple[Intervals, list[int]]:
    """Merged danger intervals of the obstacles meeting C (diameter ``D``), and their indices.

    >>> ob = np.array([[0.05], [0.0], [0.0], [0.0], [0.0]])
    >>> circle_danger(ob, 0.1, 0.05)
    (([-0.05], [0.05]), [0])
    """
    x, y, rad = cobs[0], cobs[1], cobs[2]
    ivs: list[tuple[float, float]] = []
    inside: list[int] = []
    for j in range(x.shape[0]):
        xj, yj, rj = float(x[j]), float(y[j]), float(rad[j])
        if rj > 0.0:
            iv = disc_interval(xj, yj, rj, D)
            if iv is None:
                continue
            ivs.append(iv)
        elif xj * xj + yj * yj < D * xj:
            b = math.atan2(yj, xj)
            ivs.append((b - half, b + half))
        else:
            continue
        inside.append(j)
    return merge_sorted(ivs), inside


def runs_below(scores: list[float], samples: int) -> Intervals:
    """Danger intervals of the front directions with a negative score, each over its share.

    >>> [round(a, 6) for a in runs_below([1.0, -1.0, -1.0, 1.0, 1.0], 5)[0]]
    [-1.178097]
    """
    step = math.pi / (samples - 1)
    lo: list[float] = []
    hi: list[float] = []
    run = -1
    for k in range(samples + 1):
        bad = k < samples and scores[k] < 0.0
        if bad and run < 0:
            run = k
        elif not bad and run >= 0:
            a = -HALF_PI + (run - 0.5) * step
            b = -HALF_PI + (k - 0.5) * step
            lo.append(a if a > -HALF_PI else -HALF_PI)
            hi.append(b if b < HALF_PI else HALF_PI)
            run = -1
    return lo, hi


def aim_direction(lo: float, hi: float, target: float, margin: float) -> float:
    """Where to steer inside the vacant interval [lo, hi] [rad] (see :class:`SteerConfig`).

    >>> aim_direction(0.2, 1.0, 0.0, math.nan), aim_direction(0.2, 1.0, 0.0, 0.1)
    (0.6, 0.30000000000000004)
    """
    if margin != margin:  # NaN: the paper's middle
        return 0.5 * (lo + hi)
    a = lo + margin
    b = hi - margin
    if a > b:
        return 0.5 * (lo + hi)
    return a if target < a else (b if target > b else target)


def segment_clearance(
    theta: float, obstacles: np.ndarray, idx: list[int], length: float, budget: np.ndarray | None
) -> float:
    """Least distance [m] from the segment of ``length`` along ``theta`` to obstacles ``idx``.

    Minus each obstacle's ``budget`` when given. The part of an obstacle behind the robot
    centre (projection <= 0) does not count, as in the paper's ray; ``length`` inf is the
    paper's ray.

    >>> ob = np.array([[0.1, 0.3], [0.05, 0.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]])
    >>> segment_clearance(0.0, ob, [0, 1], 0.2, None)
    0.05
    """
    x, y, rad = obstacles[0], obstacles[1], obstacles[2]
    ux, uy = math.cos(theta), math.sin(theta)
    best = math.inf
    for j in idx:
        qx, qy = float(x[j]), float(y[j])
        t = qx * ux + qy * uy
        if not t > 0.0:
            continue
        if t > length:
            t = length
        d = float(np.hypot(qx - t * ux, qy - t * uy)) - float(rad[j])
        if budget is not None:
            d -= float(budget[j])
        if d < best:
            best = d
    return best


def choose(
    vlo: list[float], vhi: list[float], clear: list[float], target: float, cfg: SteerConfig
) -> int:
    """The vacant interval to steer into: the rule's first that passes the size test; -1: none.

    Candidates in the rule's order (:func:`~controllers._fuzzy_vfh_intervals.candidate_order`:
    by the heading, the paper's, or by the target with ``cfg.by_target``); the first with
    ``clear >= cfg.need`` wins.

    >>> cfg = SteerConfig(0.0275, 0.0275, 0.003, 0.0, 0, False, True, True, True, True,
    ...                   0.2, 37, 0.05, 30, 0.05, 0.35, 0.001, 0.01)
    >>> choose([-1.5, 0.5], [-0.5, 1.5], [0.1, 0.1], 0.2, cfg), choose([-1.5], [-0.5], [0.0], 0.2, cfg)
    (1, -1)
    """
    selection = "target" if cfg.by_target else "orientation"
    for i in candidate_order(vlo, vhi, target, selection, TIE_BREAKS[cfg.tie]):
        if clear[i] >= cfg.need:
            return i
    return -1


def best_direction(
    scores: list[float], bearings: list[float], prefer: float, slack: float = 0.0
) -> float:
    """The safe bearing nearest ``prefer`` [rad]; none safe: the best score's.

    Safe means a score >= ``slack`` [m]. Without a safe one, near-ties (0.5 mm) of the best
    score go to the bearing nearest ``prefer``.

    >>> b = [-math.pi, -math.pi / 2, 0.0, math.pi / 2]
    >>> best_direction([-1.0, 0.0, 0.01, 0.0102], b, 0.0)
    0.0
    >>> best_direction([-1.0, -0.5, -0.01, -0.0102], b, 1.5)  # a near-tie: nearest 1.5
    1.5707963267948966
    """
    top = max(scores)
    low = slack if top >= slack else top - 5e-4
    best, best_d = 0.0, math.inf
    for m in range(len(scores)):
        if scores[m] >= low:
            th = bearings[m]
            d = abs((th - prefer + math.pi) % (2.0 * math.pi) - math.pi)
            if d < best_d:
                best, best_d = th, d
    return best


def goal_is_clear(
    target: float,
    goal_dist: float,
    gobs: np.ndarray,
    budget: np.ndarray,
    tables: np.ndarray,
    cfg: SteerConfig,
    slack: float = 0.0,
) -> bool:
    """The straight path to the goal keeps r_r + each budget, and the predicted path the guard.

    The segment stops at the goal; the predicted path (driving on toward the target) stops
    when the goal would be reached.
    Both must clear by ``slack`` [m] more (the hysteresis on steering at the goal).
    """
    idx = list(range(gobs.shape[1]))
    if segment_clearance(target, gobs, idx, goal_dist, budget) < cfg.r_r + slack:
        return False
    if not cfg.guard:
        return True
    n = _steps_to(goal_dist, cfg)
    a, _ = bearing_scores(tables, target, cfg.step, n, gobs, budget, cfg.r_r, cfg.compiled)
    return a >= slack


def _steps_to(goal_dist: float, cfg: SteerConfig) -> int:
    """Predicted points worth checking: none past the instant the goal would be reached."""
    if not cfg.speed > 0.0:
        return cfg.n_steps
    n = int(math.ceil(goal_dist / (cfg.speed * cfg.step)))
    return n if n < cfg.n_steps else cfg.n_steps


def turn_first(
    phi: float, gobs: np.ndarray, budget: np.ndarray, tables: np.ndarray, cfg: SteerConfig
) -> bool:
    """Steering at ``phi`` breaks a budget when driving on but not after turning on the spot."""
    a, b = bearing_scores(tables, phi, cfg.step, cfg.n_steps, gobs, budget, cfg.r_r, cfg.compiled)
    return a < 0.0 and b > a


def steer(  # noqa: PLR0913
    cobs: np.ndarray,
    gobs: np.ndarray,
    tables: np.ndarray,
    target: float,
    goal_dist: float,
    D: float,
    committed: float,
    straight: bool,
    cfg: SteerConfig,
    blocked: bool = False,
    spot: bool = False,
    hit_dist: float = math.nan,
    grid: float = 0.0,
) -> Decision:
    """The desired direction (see the module docstring).

    Args:
        cobs: (5, n) obstacles for C and the size test (robot frame).
        gobs: (5, m) obstacles for the guard (robot frame, with velocities).
        tables: the guard's predicted paths, driving on and turning on the spot first
            (2, directions, steps, 2), see :func:`~controllers._fuzzy_vfh_plus_guard.path_table`.
        target: the goal's bearing [rad].
        goal_dist: the goal's distance [m].
        D: C's diameter this step [m].
        committed: the direction chosen before and still held (relative) [rad], NaN: none.
            With ``cfg.keep`` it is kept while it stays valid (:func:`still_valid`), so that
            the robot's own rotation, which turns C and the scan, cannot flip the choice.
        straight: the last step steered at the goal (it keeps doing so while the path is
            clear; starting needs ``cfg.goal_slack`` more, with ``cfg.keep``).
        cfg: the fixed inputs.
        blocked: the arc check stopped the robot last step: with the guard, the direction
            all round that the guard likes best is chosen (mode 3), so that a stop is always
            followed by a turn away.
        spot: the held direction was chosen to be turned to on the spot.
        hit_dist: the goal's distance when steering at it last stopped [m] (NaN: never).
            Steering at the goal starts again only closer than this by ``cfg.leave_margin``
            (the leaving condition of Lumelsky and Stepanov's Bug2), so that the robot does
            not swing between the goal and the same obstacles.
        grid: the heading modulo the table's direction step [rad]: the directions tried all
            round are fixed in the world.
    """
    phi, lo, hi, mode, danger, vacant = _direction(
        cobs, gobs, tables, target, goal_dist, D, committed, straight, cfg, blocked, spot, hit_dist,
        grid,
    )  # fmt: skip
    budget = danger[2]
    if mode == 3 and cfg.guard or mode == 4 and spot:
        first = True  # chosen all round for after a turn on the spot
    else:
        first = cfg.guard and turn_first(phi, gobs, budget, tables, cfg)
    nd = danger[3]
    return Decision(phi, lo, hi, mode, nd, nd > 0, first, danger[:2], vacant)


def still_valid(  # noqa: PLR0913
    phi: float,
    clo: list[float],
    chi: list[float],
    gobs: np.ndarray,
    budget: np.ndarray,
    tables: np.ndarray,
    n: int,
    cfg: SteerConfig,
    slack: float = 0.0,
    spot: bool = False,
) -> bool:
    """A held direction stays: outside C's danger and (with the guard) ``slack`` [m] safe.

    ``spot``: it is being turned to on the spot (its path after the turn counts, and C,
    which turns with the robot, does not).
    """
    if not spot:  # C turns with the robot: while it turns on the spot C does not count
        for lo, hi in zip(clo, chi, strict=True):
            if lo <= phi <= hi:
                return False
    if not cfg.guard:
        return True
    a, b = bearing_scores(tables, phi, cfg.step, n, gobs, budget, cfg.r_r, cfg.compiled)
    return (b if spot else a) >= slack


def _direction(  # noqa: PLR0913
    cobs: np.ndarray,
    gobs: np.ndarray,
    tables: np.ndarray,
    target: float,
    goal_dist: float,
    D: float,
    committed: float,
    straight: bool,
    cfg: SteerConfig,
    blocked: bool,
    spot: bool,
    hit_dist: float,
    grid: float,
) -> tuple:
    """(phi, lo, hi, mode, (dlo, dhi, budget, n in C), (vlo, vhi)) of :func:`steer`."""
    n = _steps_to(goal_dist, cfg)
    if cfg.compiled and cfg.points:  # the same steps in one kernel
        out = danger_kernel(
            cobs, gobs, D, cfg.half, tables[0], cfg.step, n, cfg.samples, cfg.r_r, cfg.margin,
            cfg.guard,
        )  # fmt: skip
        clo, chi, inside, dlo, dhi = (out[i].tolist() for i in (0, 1, 2, 4, 5))
        budget = out[3]
    else:
        (clo, chi), inside = circle_danger(cobs, D, cfg.half)
        budget = budgets(gobs, cfg.r_r, cfg.margin)
        pairs = list(zip(clo, chi, strict=True))
        if cfg.guard:
            scores = guard_scores(
                tables[0], cfg.step, n, cfg.samples, gobs, budget, cfg.r_r, cfg.compiled
            )
            glo, ghi = runs_below(scores, cfg.samples)
            pairs += list(zip(glo, ghi, strict=True))
        dlo, dhi = merge_sorted(pairs)
    danger = (dlo, dhi, budget, len(clo))
    nan = math.nan
    band = cfg.goal_slack if cfg.keep else 0.0
    slack = -band if straight else band
    if cfg.guard and blocked:
        phi = best_all_round(tables, n, gobs, budget, target, grid, cfg)
        return phi, nan, nan, 3, danger, ([], [])
    leave = straight or not goal_dist >= hit_dist - cfg.leave_margin  # Bug2's leaving rule
    if (
        cfg.go_straight
        and leave
        and goal_is_clear(target, goal_dist, gobs, budget, tables, cfg, slack)
    ):
        return target, nan, nan, 1, danger, ([], [])
    if not dlo:  # eq. (3): nothing in the way
        return target, nan, nan, 0, danger, ([], [])
    if committed == committed and (cfg.keep or spot and cfg.guard):
        turning = spot and abs(committed) > cfg.turn_first  # after the turn: driving counts
        hold = cfg.goal_slack if spot else band
        if still_valid(committed, clo, chi, gobs, budget, tables, n, cfg, -hold, turning):
            return committed, nan, nan, 4, danger, ([], [])
    vlo, vhi = candidate_intervals(dlo, dhi)
    length = goal_dist if cfg.ray_to_goal else math.inf
    aims = [aim_direction(lo, hi, target, cfg.aim_margin) for lo, hi in zip(vlo, vhi, strict=True)]
    mids = [0.5 * (lo + hi) for lo, hi in zip(vlo, vhi, strict=True)]
    clear = [segment_clearance(a, cobs, inside, length, None) for a in mids]
    k = choose(vlo, vhi, clear, target, cfg)
    if cfg.guard and vlo[0] == vhi[0]:  # the whole front is danger: no interval at all
        k = -1
    if k >= 0:
        return aims[k], vlo[k], vhi[k], 2, danger, (vlo, vhi)
    if cfg.guard:  # nothing passes: the direction the guard likes best, all round
        phi = best_all_round(tables, n, gobs, budget, target, grid, cfg)
        return phi, nan, nan, 3, danger, (vlo, vhi)
    k = max(range(len(vlo)), key=lambda i: (clear[i], -i))  # the paper: the largest clearance
    return aims[k], vlo[k], vhi[k], 3, danger, (vlo, vhi)


def best_all_round(  # noqa: PLR0913
    tables: np.ndarray,
    n: int,
    gobs: np.ndarray,
    budget: np.ndarray,
    target: float,
    grid: float,
    cfg: SteerConfig,
) -> float:
    """:func:`best_direction` over directions all round, each turned to on the spot first.

    The directions are fixed in the world (every 2 pi / directions, offset by ``grid`` [rad]
    relative to the heading), so that turning on the spot does not move them.
    """
    if cfg.compiled:
        return best_all_round_kernel(
            tables[1], cfg.step, n, gobs, budget, cfg.r_r, grid, target, cfg.goal_slack
        )
    m_all = tables.shape[1]
    step = 2.0 * math.pi / m_all
    bearings = [
        (-math.pi + m * step - grid + math.pi) % (2.0 * math.pi) - math.pi for m in range(m_all)
    ]
    every = [
        bearing_scores(tables, b, cfg.step, n, gobs, budget, cfg.r_r, cfg.compiled)[1]
        for b in bearings
    ]
    return best_direction(every, bearings, target, cfg.goal_slack)
