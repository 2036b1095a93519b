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

:func:`steer` chains them; the pure steps, :class:`SteerConfig` and :class:`Decision` live in
:mod:`controllers._fuzzy_vfh_plus_rules`. This is the readable twin of the direction part of
the compiled step (:func:`controllers._fuzzy_vfh_plus_step_kernel.step_kernel`, called by
``_fuzzy_vfh_plus_step.control_step``); with ``cfg.compiled`` only the guard's clearances
go through numba (:func:`controllers._fuzzy_vfh_kernel.guard_path_clearances`).
"""

from __future__ import annotations

import math

import numpy as np

from controllers._fuzzy_vfh_intervals import candidate_intervals, merge_sorted
from controllers._fuzzy_vfh_plus_guard import (
    bearing_scores,
    budgets,
    guard_scores,
)
from controllers._fuzzy_vfh_plus_rules import (
    Decision,
    SteerConfig,
    aim_direction,
    best_direction,
    choose,
    circle_danger,
    runs_below,
    segment_clearance,
)

__all__ = ["Decision", "SteerConfig", "Yields", "steer"]
#: (speed factor, its path tables (2, directions, steps, 2)) pairs of ``yield_to_movers``.
Yields = tuple[tuple[float, np.ndarray], ...]


def goal_is_clear(
    target: float,
    goal_dist: float,
    gobs: np.ndarray,
    budget: np.ndarray,
    tables: np.ndarray,
    cfg: SteerConfig,
    slack: float = 0.0,
    factor: float = 1.0,
) -> bool:
    """The straight path to the goal keeps r_r + each budget, and the predicted path the guard.

    The segment stops at the goal; the predicted path (driving on toward the target at
    ``factor`` times the speed, the paths of ``tables``) stops when the goal would be
    reached. Both must clear by ``slack`` [m] more (the hysteresis on steering at the goal).
    Slowed (``factor`` < 1) the segment counts the static obstacles only: a moving one
    on it now is left to the guard's prediction (it may have crossed before the robot
    gets there).
    """
    if factor < 1.0:
        idx = [j for j in range(gobs.shape[1]) if gobs[3, j] == 0.0 and gobs[4, j] == 0.0]
    else:
        idx = list(range(gobs.shape[1]))
    if segment_clearance(target, gobs, idx, goal_dist, budget) < cfg.r_r + slack:
        return False
    if not cfg.guard:
        return True
    n = _steps_to(goal_dist, cfg, factor, tables.shape[2])
    a, _ = bearing_scores(tables, target, cfg.step, n, gobs, budget, cfg.r_r, cfg.compiled)
    return a >= slack


def _movers_block(  # noqa: PLR0913
    target: float,
    goal_dist: float,
    gobs: np.ndarray,
    budget: np.ndarray,
    tables: np.ndarray,
    cfg: SteerConfig,
    slack: float,
) -> bool:
    """Steering at the goal at full speed would pass the static obstacles: movers block it."""
    static = (gobs[3] == 0.0) & (gobs[4] == 0.0)
    if static.all():
        return False
    return goal_is_clear(target, goal_dist, gobs[:, static], budget[static], tables, cfg, slack)


def _steps_to(goal_dist: float, cfg: SteerConfig, factor: float = 1.0, most: int = 0) -> int:
    """Predicted points worth checking: none past the instant the goal would be reached.

    At ``factor`` times the speed, at most ``most`` points (0: ``cfg.n_steps``).
    """
    most = most or cfg.n_steps
    if not cfg.speed * factor > 0.0:
        return most
    n = int(math.ceil(goal_dist / (cfg.speed * factor * cfg.step)))
    return n if n < most else most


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
    yields: Yields = (),
    wait: bool = False,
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
        yields: (speed factor, its tables) pairs, tried in order when steering at the goal
            fails the guard at full speed (``yield_to_movers``): the first factor whose
            predicted path toward the goal passes is taken (mode 5, ``Decision.speed``), so
            the robot lets a crossing obstacle pass instead of swerving round it.
        wait: steering at the goal has just had to stop and may wait (``wait_to_swerve``):
            when neither full speed nor a slower one passes, the robot stands, turning to the
            goal (mode 6, speed factor 0), while standing keeps the guard's margin (the
            standing path of ``yields``, whose last factor is 0), so that a newly seen
            obstacle's velocity is known before it decides to swerve round it.
    """
    phi, lo, hi, mode, danger, vacant, speed = _direction(
        cobs, gobs, tables, target, goal_dist, D, committed, straight, cfg, blocked, spot, hit_dist,
        grid, yields, wait,
    )  # fmt: skip
    budget = danger[2]
    if mode == 3 and cfg.guard or mode == 4 and spot:
        first = True  # chosen all round for after a turn on the spot
    else:
        first = cfg.guard and turn_first(phi, gobs, budget, tables, cfg)
    nd = danger[3]
    return Decision(phi, lo, hi, mode, nd, nd > 0, first, danger[:2], vacant, speed)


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
    yields: Yields,
    wait: bool,
) -> tuple:
    """(phi, lo, hi, mode, (dlo, dhi, budget, n in C), (vlo, vhi), speed factor): :func:`steer`."""
    n = _steps_to(goal_dist, cfg)
    (clo, chi), inside = circle_danger(cobs, D, cfg.half)
    budget = budgets(gobs, cfg.r_r, cfg.margin)
    dlo, dhi = _all_danger(clo, chi, gobs, budget, tables, n, cfg)
    danger = (dlo, dhi, budget, len(clo))
    nan = math.nan
    band = cfg.goal_slack if cfg.keep else 0.0
    slack = -band if straight else band
    if cfg.guard and blocked:
        phi = best_all_round(tables, n, gobs, budget, target, grid, cfg)
        return phi, nan, nan, 3, danger, ([], []), 1.0
    leave = straight or not goal_dist >= hit_dist - cfg.leave_margin  # Bug2's leaving rule
    if cfg.go_straight and leave:
        mode, factor = _goal_mode(target, goal_dist, gobs, budget, tables, cfg, slack, yields, wait)
        if mode >= 0:
            return target, nan, nan, mode, danger, ([], []), factor
    if not dlo:  # eq. (3): nothing in the way
        return target, nan, nan, 0, danger, ([], []), 1.0
    if committed == committed and (cfg.keep or spot and cfg.guard):
        turning = spot and abs(committed) > cfg.turn_first  # after the turn: driving counts
        hold = cfg.goal_slack if spot else band
        if still_valid(committed, clo, chi, gobs, budget, tables, n, cfg, -hold, turning):
            return committed, nan, nan, 4, danger, ([], []), 1.0
    vlo, vhi = candidate_intervals(dlo, dhi)
    length = goal_dist if cfg.ray_to_goal else math.inf
    aims = [aim_direction(lo, hi, target, cfg.aim_margin) for lo, hi in zip(vlo, vhi, strict=True)]
    mids = [0.5 * (lo + hi) for lo, hi in zip(vlo, vhi, strict=True)]
    clear = [segment_clearance(a, cobs, inside, length, None) for a in mids]
    k = choose(vlo, vhi, clear, target, cfg)
    if cfg.guard and vlo[0] == vhi[0]:  # the whole front is danger: no interval at all
        k = -1
    if k >= 0:
        return aims[k], vlo[k], vhi[k], 2, danger, (vlo, vhi), 1.0
    if cfg.guard:  # nothing passes: the direction the guard likes best, all round
        phi = best_all_round(tables, n, gobs, budget, target, grid, cfg)
        return phi, nan, nan, 3, danger, (vlo, vhi), 1.0
    k = max(range(len(vlo)), key=lambda i: (clear[i], -i))  # the paper: the largest clearance
    return aims[k], vlo[k], vhi[k], 3, danger, (vlo, vhi), 1.0


def _all_danger(
    clo: list[float],
    chi: list[float],
    gobs: np.ndarray,
    budget: np.ndarray,
    tables: np.ndarray,
    n: int,
    cfg: SteerConfig,
) -> tuple[list[float], list[float]]:
    """C's danger intervals merged with the guard's (its runs of unsafe front directions)."""
    pairs = list(zip(clo, chi, strict=True))
    if cfg.guard:
        scores = guard_scores(
            tables[0], cfg.step, n, cfg.samples, gobs, budget, cfg.r_r, cfg.compiled
        )
        glo, ghi = runs_below(scores, cfg.samples)
        pairs += list(zip(glo, ghi, strict=True))
    return merge_sorted(pairs)


def _goal_mode(  # noqa: PLR0913
    target: float,
    goal_dist: float,
    gobs: np.ndarray,
    budget: np.ndarray,
    tables: np.ndarray,
    cfg: SteerConfig,
    slack: float,
    yields: Yields,
    wait: bool = False,
) -> tuple[int, float]:
    """(1, 1.0): steer at the goal; (5, factor): slowed; (6, 0.0): waiting; (-1, 1.0): neither."""
    if goal_is_clear(target, goal_dist, gobs, budget, tables, cfg, slack):
        return 1, 1.0
    if yields and _movers_block(target, goal_dist, gobs, budget, tables, cfg, slack):
        for factor, slow in yields:  # does a slower speed let the movers pass?
            if goal_is_clear(target, goal_dist, gobs, budget, slow, cfg, slack, factor):
                return 5, factor
    if (
        wait
        and yields
        and yields[-1][0] == 0.0
        and _may_stand(target, gobs, budget, yields, cfg, slack)
    ):
        return 6, 0.0
    return -1, 1.0


def _may_stand(
    target: float,
    gobs: np.ndarray,
    budget: np.ndarray,
    yields: Yields,
    cfg: SteerConfig,
    slack: float,
) -> bool:
    """Standing (turning to the goal on the spot) keeps the guard's margin by ``slack`` [m].

    The standing path is the last of ``yields`` (speed factor 0), over its whole horizon;
    without the guard standing always passes.
    """
    if not cfg.guard:
        return True
    stand = yields[-1][1]
    n = stand.shape[2]
    a, _ = bearing_scores(stand, target, cfg.step, n, gobs, budget, cfg.r_r, cfg.compiled)
    return a >= slack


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
    m_all = tables.shape[1]
    step = 2.0 * math.pi / m_all
    bearings = [
        (-math.pi + m * step - grid + math.pi) % (2.0 * math.pi) - math.pi for m in range(m_all)
    ]
    every = [
        bearing_scores(tables, b, cfg.step, n, gobs, budget, cfg.r_r, cfg.compiled)[1]
        for b in bearings
    ]
    return best_direction(every, bearings, target, cfg.goal_slack, cfg.turn_cost)
