"""The task and the whole scenario: start, goal, arena, random parts, clocks, solver, :class:`ScenarioSpec`."""

from __future__ import annotations

import dataclasses
import hashlib
import json
from dataclasses import dataclass, field
from typing import Any, Literal

from navsim import specparse
from navsim.geometry import Point, Pose
from navsim.specparse import ANGLE
from navsim.specs.bounds import BOUNDS as _B
from navsim.specs.crowd import RandomAgents
from navsim.specs.obstacles import Obstacle, WallObstacle
from navsim.specs.robot import DiscDetectorSpec, RobotSpec, SensorSpec

_POSITION = _B["position"].meta()
_ANGLE = _B["angle"].meta(**ANGLE)


@dataclass(frozen=True)
class Start:
    """The robot's start pose."""

    x: float = field(metadata=_POSITION)  # [m]
    y: float = field(metadata=_POSITION)  # [m]
    heading: float = field(default=0.0, metadata=_ANGLE)  # [rad]

    @property
    def pose(self) -> Pose:
        """The start as a :class:`Pose`."""
        return Pose(self.x, self.y, self.heading)


@dataclass(frozen=True)
class Goal:
    """The goal position and the distance [m] from the robot centre that counts as reached."""

    x: float = field(metadata=_POSITION)  # [m]
    y: float = field(metadata=_POSITION)  # [m]
    tolerance: float = field(default=0.01, metadata=_B["goal.tolerance"].meta())  # [m]

    @property
    def point(self) -> Point:
        """The goal as a :class:`Point`."""
        return Point(self.x, self.y)


@dataclass(frozen=True)
class Arena:
    """The rectangle the task happens in; ``walls`` builds four static boundary walls."""

    x_min: float = field(metadata=_POSITION)  # [m]
    y_min: float = field(metadata=_POSITION)  # [m]
    x_max: float = field(metadata=_POSITION)  # [m]
    y_max: float = field(metadata=_POSITION)  # [m]
    walls: bool = True

    def check(self) -> str | None:
        """Non-empty rectangle."""
        if not (self.x_max > self.x_min and self.y_max > self.y_min):
            return "needs x_min < x_max and y_min < y_max"
        return None

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """True when (x, y) lies inside, at least ``margin`` from every side."""
        return (
            self.x_min + margin <= x <= self.x_max - margin
            and self.y_min + margin <= y <= self.y_max - margin
        )


def arena_walls(arena: Arena) -> tuple[WallObstacle, ...]:
    """The four boundary walls that ``arena.walls`` stands for.

    Zero-thickness segments along the sides, ids ``arena-bottom``, ``arena-right``,
    ``arena-top``, ``arena-left``.
    """
    a = arena
    corners = [(a.x_min, a.y_min), (a.x_max, a.y_min), (a.x_max, a.y_max), (a.x_min, a.y_max)]
    names = ("arena-bottom", "arena-right", "arena-top", "arena-left")
    return tuple(
        WallObstacle(start=corners[i], end=corners[(i + 1) % 4], thickness=0.0, id=names[i])
        for i in range(4)
    )


@dataclass(frozen=True)
class RandomObstacles:
    """``count`` obstacles placed uniformly in ``region`` by rejection sampling.

    ``shapes`` are drawn uniformly; ``size`` is the radius of a disc, half the side of a
    square box (with a random orientation). Every obstacle keeps ``min_gap`` from the others
    (surface to surface) and ``clearance`` from the robot's footprint at the start and from
    the goal. With ``speed`` each gets a random heading and a speed in that range, moving
    with ``law`` (``constant`` or ``bounce`` inside ``region``).
    """

    count: int = field(metadata=_B["random.count"].meta())
    region: tuple[float, float, float, float] = field(metadata=_POSITION)  # [m] x0, y0, x1, y1
    size: tuple[float, float] = field(metadata=_B["random.size"].meta())  # [m] min, max
    shapes: tuple[Literal["disc", "box"], ...] = ("disc",)
    min_gap: float = field(default=0.0, metadata=_B["random.gap"].meta())  # [m]
    clearance: float = field(default=0.0, metadata=_B["random.gap"].meta())  # [m]
    speed: tuple[float, float] | None = field(default=None, metadata=_B["random.speed"].meta())
    law: Literal["constant", "bounce"] = "constant"
    id_prefix: str = "r"
    max_tries: int = field(default=10000, metadata=_B["random.max_tries"].meta())

    def check(self) -> str | None:
        """Consistent ranges."""
        x0, y0, x1, y1 = self.region
        if not (x1 > x0 and y1 > y0):
            return "region: needs x0 < x1 and y0 < y1"
        if self.size[0] > self.size[1]:
            return "size: min exceeds max"
        if self.speed is not None and self.speed[0] > self.speed[1]:
            return "speed: min exceeds max"
        if not self.shapes:
            return "shapes: needs at least one shape"
        return None


@dataclass(frozen=True)
class Random:
    """The random parts of a scenario, resolved from the episode seed before building."""

    obstacles: tuple[RandomObstacles, ...] = field(default=(), metadata=_B["random.blocks"].items())
    start_heading: tuple[float, float] | None = field(default=None, metadata=_ANGLE)  # [rad]
    # crowd agents in CrowdNav's layouts, drawn after the obstacles (left out of files and
    # hashes while empty, so scenarios without them keep their hashes)
    agents: tuple[RandomAgents, ...] = field(
        default=(), metadata=_B["random.blocks"].items(omit_default=True)
    )

    def obstacle_id(self, block: int, i: int) -> str:
        """The id of obstacle ``i`` of block ``block``: ``<id_prefix><i>``, or ``<id_prefix><block>-<i>`` when there are several blocks.

        >>> Random((RandomObstacles(2, (0, 0, 1, 1), (0.1, 0.1)),)).obstacle_id(0, 1)
        'r1'
        """
        prefix = self.obstacles[block].id_prefix
        return f"{prefix}{block}-{i}" if len(self.obstacles) > 1 else f"{prefix}{i}"

    def agent_id(self, block: int, i: int) -> str:
        """The id of agent ``i`` of agent block ``block``, named as :meth:`obstacle_id` names obstacles.

        >>> Random(agents=(RandomAgents(2, "circle", 4.0),)).agent_id(0, 1)
        'a1'
        """
        prefix = self.agents[block].id_prefix
        return f"{prefix}{block}-{i}" if len(self.agents) > 1 else f"{prefix}{i}"


@dataclass(frozen=True)
class Limits:
    """Clocks and termination rules.

    The controller runs every ``control_dt``; pymunk steps ``physics_substeps`` times per
    control step. The episode ends on the goal, on ``max_time`` (counted from the moment
    the robot is first ``timer_start_distance`` from its start, BARN's rule; 0 starts the
    clock at once), on the first contact when ``stop_on_contact``, or as stuck when the best
    distance to the goal has not improved by ``stuck_progress`` for ``stuck_time`` (None
    disables it).
    """

    control_dt: float = field(default=0.05, metadata=_B["limits.control_dt"].meta())  # [s]
    physics_substeps: int = field(default=5, metadata=_B["limits.physics_substeps"].meta())
    max_time: float = field(default=60.0, metadata=_B["limits.time"].meta())  # [s]
    stop_on_contact: bool = False
    stuck_time: float | None = field(default=10.0, metadata=_B["limits.time"].meta())  # [s]
    stuck_progress: float = field(default=0.005, metadata=_B["limits.distance"].meta())  # [m]
    timer_start_distance: float = field(default=0.0, metadata=_B["limits.distance"].meta())  # [m]

    @property
    def physics_dt(self) -> float:
        """The physics step [s]."""
        return self.control_dt / self.physics_substeps


@dataclass(frozen=True)
class Physics:
    """Solver settings; ``collision_slop`` is in metres (pymunk's default 0.1 is 10 cm).

    ``tunnelling_test`` declares a deliberate tunnelling test: it lifts the rule that no body
    moves more than its inscribed radius (half its size) per physics step (``step_motion`` in
    :mod:`navsim.specs.bounds`), so a fast obstacle may pass through the robot between two
    steps. It is left out of the file form (and the hash) while false.
    """

    iterations: int = field(default=10, metadata=_B["physics.iterations"].meta())
    collision_slop: float = field(default=1e-4, metadata=_B["physics.collision_slop"].meta())
    tunnelling_test: bool = field(default=False, metadata={"omit_default": True})


@dataclass(frozen=True)
class ScenarioSpec:
    """A complete navigation task; see the module docstring and ``docs/scenarios.md``."""

    name: str
    start: Start
    goal: Goal
    version: int = 1
    description: str = ""
    robot: RobotSpec = field(default_factory=RobotSpec)
    sensor: SensorSpec | None = field(default_factory=SensorSpec)
    disc_detector: DiscDetectorSpec | None = None
    arena: Arena | None = None
    obstacles: tuple[Obstacle, ...] = field(default=(), metadata=_B["obstacles"].items())
    random: Random | None = None
    limits: Limits = field(default_factory=Limits)
    physics: Physics = field(default_factory=Physics)
    source: str = ""  # provenance of imported data, e.g. "world_42.world sha256:..."

    @property
    def is_concrete(self) -> bool:
        """True when nothing random is left to resolve."""
        return self.random is None or (
            not self.random.obstacles
            and not self.random.agents
            and self.random.start_heading is None
        )

    def to_dict(self) -> dict[str, Any]:
        """Plain mapping in file form (SI, angles in radians under their bare names)."""
        return specparse.to_plain(self)

    def spec_hash(self) -> str:
        """SHA-256 (16 hex digits) of the canonical JSON of everything but the description."""
        d = self.to_dict()
        d.pop("description", None)
        text = json.dumps(d, sort_keys=True, separators=(",", ":"), allow_nan=False)
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def replace(self, **changes: Any) -> ScenarioSpec:
        """A copy with some fields changed (``dataclasses.replace``)."""
        return dataclasses.replace(self, **changes)
