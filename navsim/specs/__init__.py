"""Scenario specifications: frozen dataclasses in SI units and radians, data only.

Three modules, lowest first: :mod:`navsim.specs.robot` (robot, range sensor, disc detector and
their named profiles), :mod:`navsim.specs.obstacles` (shapes, motion laws, pushable dynamics)
and :mod:`navsim.specs.scenario` (start, goal, arena, random parts, clocks, solver and the whole
:class:`ScenarioSpec`); beside them :mod:`navsim.specs.crowd` (agents driven by navground's
behaviours). Reading them from files is :mod:`navsim.scenario`'s job; checking them against
each other is :mod:`navsim.parse`'s.
"""

from navsim.specs.crowd import AgentMotion, AgentTemplate, RandomAgents
from navsim.specs.obstacles import (
    Bounce,
    BoxObstacle,
    ConstantVelocity,
    DiscObstacle,
    Dynamics,
    Motion,
    Obstacle,
    Patrol,
    PolygonObstacle,
    Sinusoid,
    WallObstacle,
    is_moving,
)
from navsim.specs.robot import (
    ROBOT_PROFILES,
    SENSOR_OF_ROBOT,
    SENSOR_PROFILES,
    DiscDetectorSpec,
    RobotSpec,
    SensorSpec,
)
from navsim.specs.scenario import (
    Arena,
    Goal,
    Limits,
    Physics,
    Random,
    RandomObstacles,
    ScenarioSpec,
    Start,
    arena_walls,
)

__all__ = [
    "ROBOT_PROFILES",
    "AgentMotion",
    "AgentTemplate",
    "SENSOR_OF_ROBOT",
    "SENSOR_PROFILES",
    "Arena",
    "Bounce",
    "BoxObstacle",
    "ConstantVelocity",
    "DiscDetectorSpec",
    "DiscObstacle",
    "Dynamics",
    "Goal",
    "Limits",
    "Motion",
    "Obstacle",
    "Patrol",
    "Physics",
    "PolygonObstacle",
    "Random",
    "RandomAgents",
    "RandomObstacles",
    "RobotSpec",
    "ScenarioSpec",
    "SensorSpec",
    "Sinusoid",
    "Start",
    "WallObstacle",
    "arena_walls",
    "is_moving",
]
