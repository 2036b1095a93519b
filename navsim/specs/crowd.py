"""Crowd agents: disc obstacles whose velocity a navground behaviour computes (SI, radians).

An :class:`AgentMotion` is an :class:`~navsim.specs.obstacles.ExternalMotion`: the world asks
:func:`navsim.crowds.make_driver` for one driver of all its agents, which runs navground's
behaviours (ORCA, HRVO, social force, HL) at the agents' ``period`` and holds each velocity in
between. The behaviour's own parameters are the fields of one dataclass per behaviour, named
and defaulted as navground 0.7 names them (``tests/crowds/test_specs.py`` checks both against
navground's property tables, so a new or renamed parameter fails a test, not a run).

References: van den Berg et al., "Reciprocal n-body collision avoidance" (ORCA, 2011); Snape
et al., "The hybrid reciprocal velocity obstacle" (HRVO, 2011); Helbing and Molnar, "Social
force model for pedestrian dynamics" (1995); Guzzi et al., "Human-friendly robot navigation
in dynamic environments" (HL, 2013); navground: https://idsia-robotics.github.io/navground/.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import ClassVar, Literal

from navsim.specparse import ANGLE, NONNEG, POS, register_tagged
from navsim.specs.bounds import BOUNDS as _B
from navsim.specs.obstacles import ConstantVelocity, ExternalMotion

_POSITION = _B["position"].meta()
_OMIT = {"omit_default": True}  # the route field not given stays out of the file


@dataclass(frozen=True)
class Orca:
    """navground's ``ORCA`` (optimal reciprocal collision avoidance, RVO2)."""

    TAG: ClassVar[str] = "orca"
    NAVGROUND: ClassVar[str] = "ORCA"
    time_horizon: float = field(default=10.0, metadata=POS)  # [s] against other agents
    static_time_horizon: float = field(default=10.0, metadata=POS)  # [s] against walls
    max_neighbors: int = field(default=1000, metadata=POS)  # [-]
    treat_obstacles_as_agents: bool = True  # static discs as agents at rest
    effective_center: bool = False  # a non-holonomic agent's effective centre


@dataclass(frozen=True)
class Hrvo:
    """navground's ``HRVO`` (hybrid reciprocal velocity obstacle)."""

    TAG: ClassVar[str] = "hrvo"
    NAVGROUND: ClassVar[str] = "HRVO"
    max_neighbors: int = field(default=1000, metadata=POS)  # [-]
    uncertainty_offset: int = field(default=0, metadata=NONNEG)  # [-] as navground types it


@dataclass(frozen=True)
class SocialForce:
    """navground's ``SocialForce`` (Helbing and Molnar's social force model, pure Python)."""

    TAG: ClassVar[str] = "social-force"
    NAVGROUND: ClassVar[str] = "SocialForce"
    c: float = field(default=0.5, metadata=NONNEG)  # [-] weight of forces out of sight
    phi: float = field(default=1.75, metadata={**ANGLE, **NONNEG})  # [rad] half field of sight
    step_duration: float = field(default=1.0, metadata=POS)  # [s]
    tau: float = field(default=0.5, metadata=POS)  # [s] relaxation time
    u_a: float = field(default=10.0, metadata=NONNEG)  # [m^2/s^2] obstacles' potential amplitude
    u_r: float = field(default=0.2, metadata=POS)  # [m] obstacles' potential length scale
    v_a: float = field(default=2.1, metadata=NONNEG)  # [m^2/s^2] neighbours' potential amplitude
    v_r: float = field(default=0.3, metadata=POS)  # [m] neighbours' potential length scale


@dataclass(frozen=True)
class Hl:
    """navground's ``HL`` (human-like: the free distance along each heading, Guzzi et al.)."""

    TAG: ClassVar[str] = "hl"
    NAVGROUND: ClassVar[str] = "HL"
    aperture: float = field(default=math.pi, metadata={**ANGLE, **POS})  # [rad]
    barrier_angle: float = field(default=0.5 * math.pi, metadata={**ANGLE, **NONNEG})  # [rad]
    epsilon: float = field(default=0.0, metadata=NONNEG)  # [m]
    eta: float = field(default=0.5, metadata=POS)  # [s]
    resolution: int = field(default=101, metadata=POS)  # [-] headings sampled in the aperture
    tau: float = field(default=0.125, metadata=POS)  # [s]


Behavior = Orca | Hrvo | SocialForce | Hl
BEHAVIORS: tuple[type, ...] = (Orca, Hrvo, SocialForce, Hl)


@dataclass(frozen=True, kw_only=True)
class AgentMotion(ExternalMotion):
    """A pedestrian-like agent driven by a navground behaviour towards its goal or waypoints.

    Give either ``goal`` (walk there and stop) or ``waypoints`` (visited in order; with
    ``loop`` back to the first after the last, forever). A waypoint is reached when the
    agent's centre is within ``tolerance`` of it.

    Attributes:
        behavior: the behaviour and its navground parameters (``{type: orca, ...}``).
        goal: the point to walk to [m].
        waypoints: the points to visit in order [m].
        loop: after the last waypoint, start again from the first.
        speed: the preferred speed [m/s] (navground's ``optimal_speed``).
        max_speed: the largest speed [m/s] (None: ``speed``).
        tolerance: the distance [m] at which a waypoint counts as reached.
        horizon: navground's horizon [m]: how far the agent looks for neighbours and walls.
        safety_margin: navground's safety margin [m] added to every clearance.
        robot_visible: the agent sees the robot (False: CrowdNav's "invisible robot").
        goal_noise: each route point moves by a random offset, uniform in a disc of this
            radius [m], drawn once per episode from the driver's generator (the episode's
            scenario stream): the same file gives a different crowd for every seed.
        period: the behaviour's update period [s] (a multiple of the physics step).
    """

    TAG: ClassVar[str] = "agent"
    period: float = field(default=0.1, metadata=_B["motion.period"].meta())  # [s]
    behavior: Behavior = field(default_factory=Orca)
    goal: tuple[float, float] | None = field(default=None, metadata={**_POSITION, **_OMIT})  # [m]
    waypoints: tuple[tuple[float, float], ...] = field(
        default=(), metadata=_B["position"].meta(items=_B["motion.waypoints"], **_OMIT)
    )  # [m]
    loop: bool = False
    speed: float = field(default=1.0, metadata=_B["motion.speed"].meta())  # [m/s]
    max_speed: float | None = field(default=None, metadata=_B["motion.speed"].meta())  # [m/s]
    tolerance: float = field(default=0.1, metadata=POS)  # [m]
    horizon: float = field(default=5.0, metadata=POS)  # [m]
    safety_margin: float = field(default=0.0, metadata=NONNEG)  # [m]
    robot_visible: bool = True
    goal_noise: float = field(default=0.0, metadata=_B["random.gap"].meta())  # [m]

    def check(self) -> str | None:
        """Exactly one of goal and waypoints; loop only with waypoints; speed <= max_speed."""
        if (self.goal is None) == (not self.waypoints):
            return "an agent needs exactly one of goal (walk there) and waypoints (visit them)"
        if self.loop and not self.waypoints:
            return "loop: needs waypoints (a goal is walked to once)"
        if self.max_speed is not None and self.speed > self.max_speed:
            return f"speed: {self.speed:g} m/s exceeds max_speed {self.max_speed:g} m/s"
        return None

    @property
    def route(self) -> tuple[tuple[float, float], ...]:
        """The points the agent walks to, in order [m]."""
        return (self.goal,) if self.goal is not None else self.waypoints

    @property
    def top_speed(self) -> float:
        """The largest speed [m/s] the agent may be driven at."""
        return self.max_speed if self.max_speed is not None else self.speed


register_tagged(ConstantVelocity, AgentMotion)  # ``motion: {type: agent, ...}`` on a disc


@dataclass(frozen=True, kw_only=True)
class AgentTemplate(AgentMotion):
    """What every agent of a :class:`RandomAgents` block shares: an :class:`AgentMotion` without a route.

    The block's layout draws each agent's goal, so ``goal``, ``waypoints`` and ``loop`` stay
    out. Not a member of the motion union (no ``type`` key in a file).
    """

    TAG: ClassVar[str | None] = None  # type: ignore[misc]

    def check(self) -> str | None:
        """No route; speed <= max_speed."""
        if self.goal is not None or self.waypoints or self.loop:
            return "leave out goal, waypoints and loop: the layout draws each agent's goal"
        if self.max_speed is not None and self.speed > self.max_speed:
            return f"speed: {self.speed:g} m/s exceeds max_speed {self.max_speed:g} m/s"
        return None

    def with_route(
        self, start: tuple[float, float], goal: tuple[float, float], round_trip: bool = False
    ) -> AgentMotion:
        """The motion of an agent at ``start`` walking to ``goal`` [m] (and back, forever)."""
        values = {f.name: getattr(self, f.name) for f in dataclasses.fields(AgentMotion) if f.init}
        if round_trip:
            return AgentMotion(**{**values, "waypoints": (goal, start), "loop": True})
        return AgentMotion(**{**values, "goal": goal})


@dataclass(frozen=True)
class RandomAgents:
    """``count`` crowd agents in one of CrowdNav's random layouts, drawn from the episode seed.

    ``circle``: each agent starts on the circle of radius ``size`` about ``centre`` at a
    uniform angle, moved by a uniform offset of up to ``jitter`` / 2 per coordinate, and
    walks to the antipode of its start (CrowdNav's circle crossing; CrowdNav uses a radius of
    4 m and the agent's preferred speed in m/s as the jitter in metres). ``square``: each
    starts at a uniform point of the left or the right half (a fair coin) of the square of
    side ``size`` about ``centre`` and walks to a uniform point of the other half (CrowdNav's
    square crossing, 10 m). Starts keep ``gap`` (surface to surface; CrowdNav's
    ``discomfort_dist``, 0.2 m) from each other, from the robot's start and goal and from the
    disc obstacles placed before; goals likewise from each other. Every agent gets
    ``motion`` with its drawn goal; with ``round_trip`` it walks to its goal and back to its
    start, forever, so the crowd keeps moving (as the suite's crowd files do). See
    :mod:`navsim.crowds.placement`.
    """

    count: int = field(metadata=_B["random.agents"].meta())
    layout: Literal["circle", "square"]
    size: float = field(metadata=_B["random.size"].meta())  # [m] circle radius or square side
    centre: tuple[float, float] = field(default=(0.0, 0.0), metadata=_POSITION)  # [m]
    radius: float = field(default=0.3, metadata=_B["random.size"].meta())  # [m] each agent's
    jitter: float = field(default=0.0, metadata=_B["random.gap"].meta())  # [m] circle only
    gap: float = field(default=0.0, metadata=_B["random.gap"].meta())  # [m]
    motion: AgentTemplate = field(default_factory=AgentTemplate)
    round_trip: bool = False
    id_prefix: str = "a"
    max_tries: int = field(default=1000, metadata=_B["random.agent_tries"].meta())

    def check(self) -> str | None:
        """The jitter belongs to the circle layout."""
        if self.layout != "circle" and self.jitter:
            return "jitter: only the circle layout moves its starts"
        return None

    @property
    def reach(self) -> float:
        """How far from ``centre`` an agent's disc may come, per coordinate [m]."""
        if self.layout == "circle":
            return self.size + 0.5 * self.jitter + self.radius
        return 0.5 * self.size + self.radius
