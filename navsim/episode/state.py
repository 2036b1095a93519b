"""What an episode remembers from one control period to the next, in one float array.

The Python period of :class:`navsim.episode.loop.Episode` and its compiled twin
(:mod:`navsim.episode._kernel`) read and write the same array, so an episode can switch between
them at any period: the robot's limits, the goal and the termination rule's limits (read
only), the rule's progress (the best distance so far, when it was reached, when the time
limit's clock started) and the applied command.
An unbounded limit and a clock not started yet are NaN.
"""

from __future__ import annotations

import math

import numpy as np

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
