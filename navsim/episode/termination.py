"""When an episode ends: the termination rule as a pure function of the progress so far.

At every control step, before the controller acts, :func:`check_termination` looks at the
robot's pose and the time and returns the updated :class:`Progress` and, if the episode is
over, its outcome and reason, in this order: goal reached, time limit, no progress (stuck).
The time limit counts from :attr:`Progress.timer_start`, the moment the robot was first
``limits.timer_start_distance`` from its start (BARN's rule; 0 starts the clock at once), which
:func:`timer_started` detects after each physics step. A collision ends the episode only with
``limits.stop_on_contact``, from the contact log (see :mod:`navsim.episode.loop`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from navsim.geometry import Pose
from navsim.specs import Goal, Limits, Start
from navsim.trajectory import Outcome


@dataclass(frozen=True)
class Progress:
    """What the rule remembers between control steps."""

    best_distance: float  # [m] the smallest distance to the goal so far (by stuck_progress steps)
    best_time: float  # [s] when it was reached
    timer_start: float | None  # [s] when the time limit's clock started; None: not yet


def start_progress(start: Start, goal: Goal, limits: Limits) -> Progress:
    """The progress at t = 0: distance from the start, clock started unless BARN's rule applies."""
    d = math.hypot(start.x - goal.x, start.y - goal.y)
    return Progress(d, 0.0, 0.0 if limits.timer_start_distance <= 0 else None)


def timer_started(limits: Limits, start: Start, x: float, y: float) -> bool:
    """True once the robot at (x, y) [m] is ``limits.timer_start_distance`` from its start."""
    return math.hypot(x - start.x, y - start.y) >= limits.timer_start_distance


# what the rule decided, as a code (the compiled period, navsim.episode._kernel, gives these)
RUNNING, GOAL, TIMEOUT, IDLE_TIMEOUT, STUCK = 0, 1, 2, 3, 4


def termination_reason(code: int, limits: Limits, goal: Goal) -> tuple[Outcome, str]:
    """The outcome and the one-line reason of a termination ``code`` (not :data:`RUNNING`)."""
    if code == GOAL:
        return Outcome.GOAL, f"within {goal.tolerance} m of the goal"
    if code == TIMEOUT:
        return Outcome.TIMEOUT, f"time limit of {limits.max_time:g} s reached"
    if code == IDLE_TIMEOUT:
        return (
            Outcome.TIMEOUT,
            f"did not move {limits.timer_start_distance:g} m from the start within "
            f"{limits.max_time:g} s",
        )
    if code == STUCK:
        return (
            Outcome.STUCK,
            f"no progress of {limits.stuck_progress:g} m toward the goal for "
            f"{limits.stuck_time:g} s",
        )
    raise ValueError(f"not a termination code: {code!r}")


def check_termination(
    progress: Progress, limits: Limits, goal: Goal, t: float, pose: Pose
) -> tuple[Progress, tuple[Outcome, str] | None]:
    """The rule at time ``t`` [s] with the robot at ``pose``: (new progress, (outcome, reason) or None).

    >>> lim, goal = Limits(max_time=5.0, stuck_time=None), Goal(1.0, 0.0, tolerance=0.1)
    >>> p = start_progress(Start(0.0, 0.0), goal, lim)
    >>> check_termination(p, lim, goal, 1.0, Pose(0.95, 0.0, 0.0))[1]
    (<Outcome.GOAL: 'goal'>, 'within 0.1 m of the goal')
    >>> check_termination(p, lim, goal, 5.0, Pose(0.5, 0.0, 0.0))[1][0]
    <Outcome.TIMEOUT: 'timeout'>
    """
    progress, code = termination_code(progress, limits, goal, t, pose.x, pose.y)
    return progress, None if code == RUNNING else termination_reason(code, limits, goal)


def termination_code(
    progress: Progress, limits: Limits, goal: Goal, t: float, x: float, y: float
) -> tuple[Progress, int]:
    """:func:`check_termination` with the robot at (x, y) [m], as a code (the compiled twin's).

    The distance to the goal is ``sqrt(dx * dx + dy * dy)``, not ``math.hypot`` (which differs
    from a compiled ``hypot`` in the last bit for about one pair in 200), so that the compiled
    period (:func:`navsim.episode._kernel.terminate`) decides bit for bit as this does.
    """
    dx, dy = x - goal.x, y - goal.y
    d = math.sqrt(dx * dx + dy * dy)
    if d <= goal.tolerance:
        return progress, GOAL
    eps = 1e-9 * limits.control_dt
    start = progress.timer_start
    if start is not None and t - start >= limits.max_time - eps:
        return progress, TIMEOUT
    if start is None and t >= limits.max_time - eps:
        return progress, IDLE_TIMEOUT
    if d < progress.best_distance - limits.stuck_progress:
        return Progress(d, t, start), RUNNING
    if limits.stuck_time is not None and t - progress.best_time >= limits.stuck_time - eps:
        return progress, STUCK
    return progress, RUNNING
