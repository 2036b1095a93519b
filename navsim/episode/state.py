"""What an episode remembers from one control period to the next, in one float array.

The compiled period (:mod:`navsim.episode._kernel`) reads and writes one array
(:class:`PeriodState` keeps it and the Python period's objects in step, so an episode can
switch between the two at any period): the robot's limits, the goal and the termination rule's limits (read
only), the rule's progress (the best distance so far, when it was reached, when the time
limit's clock started) and the applied command.
An unbounded limit and a clock not started yet are NaN.
"""

from __future__ import annotations

import math

import numpy as np

from navsim.episode.termination import Progress
from navsim.robot import Applied
from navsim.specs import Goal, Limits, RobotSpec

# robot limits [m/s, rad/s, m/s, m, m/s^2, rad/s^2]
MAX_SPEED, MAX_YAW_RATE, MAX_WHEEL_SPEED, WHEEL_BASE, MAX_ACCEL, MAX_YAW_ACCEL = range(6)
GOAL_X, GOAL_Y, TOLERANCE = 6, 7, 8  # [m]
CONTROL_DT, MAX_TIME, STUCK_PROGRESS, STUCK_TIME = 9, 10, 11, 12  # [s, s, m, s]
TIMER_START, BEST_DISTANCE, BEST_TIME = 13, 14, 15  # the rule's progress [s, m, s]
APPLIED_V, APPLIED_W, APPLIED_VR, APPLIED_VL = 16, 17, 18, 19  # the applied command
SLOTS = 20


def _or_nan(x: float | None) -> float:
    return math.nan if x is None else float(x)


def episode_state(robot: RobotSpec, goal: Goal, limits: Limits) -> np.ndarray:
    """The state array of an episode before its first period (progress and command zero)."""
    e = np.zeros(SLOTS)
    e[MAX_SPEED : MAX_YAW_ACCEL + 1] = (
        robot.max_speed,
        robot.max_yaw_rate,
        robot.max_wheel_speed,
        robot.wheel_base,
        _or_nan(robot.max_accel),
        _or_nan(robot.max_yaw_accel),
    )
    e[GOAL_X : TOLERANCE + 1] = goal.x, goal.y, goal.tolerance
    e[CONTROL_DT : STUCK_TIME + 1] = (
        limits.control_dt,
        limits.max_time,
        limits.stuck_progress,
        _or_nan(limits.stuck_time),
    )
    e[TIMER_START] = math.nan
    return e


_ZERO = Applied(0.0, 0.0, 0.0, 0.0)


class PeriodState:
    """The rule's progress and the applied command, for the Python and the compiled period.

    The Python period reads and writes them as objects (:attr:`progress`, :attr:`applied`);
    the compiled one in :attr:`array`, which :meth:`for_kernel` brings up to date before it
    runs. Each side is copied to the other only when the other needs it: a Python period
    after compiled ones reads the array back, a compiled period after Python ones writes it.

    Args:
        robot, goal, limits: the episode's (the array's read-only part).
        progress: the rule's progress at the start.
    """

    def __init__(self, robot: RobotSpec, goal: Goal, limits: Limits, progress: Progress) -> None:
        self.array = episode_state(robot, goal, limits)
        self._progress, self._applied = progress, _ZERO
        # each part: the kernel wrote it since the object was read (newer), or the object
        # changed since the array was written (stale)
        self._progress_newer = self._applied_newer = False
        self._progress_stale = self._applied_stale = True

    @property
    def progress(self) -> Progress:
        """What the termination rule remembers."""
        if self._progress_newer:
            start, best, best_t = self.array[TIMER_START : BEST_TIME + 1].tolist()
            self._progress = Progress(best, best_t, None if math.isnan(start) else start)
            self._progress_newer = False
        return self._progress

    @progress.setter
    def progress(self, p: Progress) -> None:
        if p is self._progress and not self._progress_newer:
            return  # the rule left it as it was: nothing to copy
        self._progress, self._progress_newer, self._progress_stale = p, False, True

    @property
    def applied(self) -> Applied:
        """The command applied in the last period (zero before the first)."""
        if self._applied_newer:
            self._applied = Applied(*self.array[APPLIED_V : APPLIED_VL + 1].tolist())
            self._applied_newer = False
        return self._applied

    @applied.setter
    def applied(self, a: Applied) -> None:
        self._applied, self._applied_newer, self._applied_stale = a, False, True

    def for_kernel(self, rule: bool = True) -> np.ndarray:
        """The array, up to date, for a compiled period (which writes the command; with ``rule``, the progress)."""
        e = self.array
        if self._progress_stale:
            p = self._progress
            e[TIMER_START] = math.nan if p.timer_start is None else p.timer_start
            e[BEST_DISTANCE], e[BEST_TIME] = p.best_distance, p.best_time
            self._progress_stale = False
        if self._applied_stale:
            a = self._applied
            e[APPLIED_V : APPLIED_VL + 1] = a.v, a.w, a.vr, a.vl
            self._applied_stale = False
        self._applied_newer = True
        if rule:
            self._progress_newer = True
        return e
