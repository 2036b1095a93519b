"""fuzzy-vfh+'s steps toward a desired direction: C's danger, the guard's runs, aim, size test.

The inputs of :func:`~controllers._fuzzy_vfh_plus_steer.steer` (:class:`SteerConfig`), its
result (:class:`Decision`) and the pure steps it chains (obstacles as arrays (5, n) in the
robot frame, bearings relative to the heading; see ``_fuzzy_vfh_plus_steer``):

* :func:`circle_danger`: the paper's danger intervals of the obstacles meeting C;
* :func:`runs_below`: the guard's danger intervals from its scores of the front directions;
* :func:`aim_direction`: where to steer inside a vacant interval;
* :func:`segment_clearance`: the size test's ray (or segment) against the obstacles;
* :func:`choose`: the vacant interval the rule picks;
* :func:`best_direction`: the safe bearing nearest a preferred one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from controllers._fuzzy_vfh_intervals import (
    HALF_PI,
    TIE_BREAKS,
    candidate_order,
    disc_interval,
    merge_sorted,
)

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
        turn_cost: what a direction chosen all round pays per radian of turn from the
            heading, on top of its angle from the target [-] (0: the target's alone).
        points: ``cobs`` are scan points (radius 0): the compiled step computes C's danger
            itself (:func:`~controllers._fuzzy_vfh_plus_kernel.c_points`).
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
    turn_cost: float = 0.0


@dataclass(frozen=True)
class Decision:
    """What :func:`steer` chose (bearings relative to the heading [rad])."""

    phi: float  # desired direction
    lo: float  # chosen vacant interval (NaN: steering at the goal or at a guard sample)
    hi: float
    mode: int  # 0: at the goal, nothing in the way; 1: at the goal, path clear; 2: an
    #            interval; 3: no interval passes, the best guard direction; 4: the
    #            direction held from before; 5: at the goal, slowed to ``speed``;
    #            6: at the goal, waiting (speed 0) before a swerve
    n_danger: int  # merged danger intervals in C
    engaged: bool  # something meets C (the hysteresis state)
    turn_first: bool  # phi is safe only after turning on the spot
    danger: Intervals  # all danger intervals (C and guard), merged
    vacant: Intervals  # the candidates
    speed: float = 1.0  # factor of the speed (below 1: yielding to a moving obstacle, mode 5)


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
    scores: list[float],
    bearings: list[float],
    prefer: float,
    slack: float = 0.0,
    turn_cost: float = 0.0,
) -> float:
    """The safe bearing nearest ``prefer`` [rad]; none safe: the best score's.

    Safe means a score >= ``slack`` [m]. Without a safe one, near-ties (0.5 mm) of the best
    score go to the bearing nearest ``prefer``. Nearest: the least angle from ``prefer``
    plus ``turn_cost`` times the angle from bearing 0 (the heading), so that of two ways
    nearly as far from the target the one needing less turn wins.

    >>> b = [-math.pi, -math.pi / 2, 0.0, math.pi / 2]
    >>> best_direction([-1.0, 0.0, 0.01, 0.0102], b, 0.0)
    0.0
    >>> best_direction([-1.0, -0.5, -0.01, -0.0102], b, 1.5)  # a near-tie: nearest 1.5
    1.5707963267948966
    >>> best_direction([1.0, -1.0, 1.0, -1.0], b, 2.0), best_direction([1.0, -1.0, 1.0, -1.0], b, 2.0, 0.0, 0.5)
    (-3.141592653589793, 0.0)
    """
    top = max(scores)
    low = slack if top >= slack else top - 5e-4
    best, best_d = 0.0, math.inf
    for m in range(len(scores)):
        if scores[m] >= low:
            th = bearings[m]
            d = abs((th - prefer + math.pi) % (2.0 * math.pi) - math.pi) + turn_cost * abs(th)
            if d < best_d:
                best, best_d = th, d
    return best
