"""The crowd driver: one navground world whose agents' behaviours give the movers' velocities.

At each update the driver copies the agents' states (and the robot's, when visible) from
navsim into a ``navground.sim.World``, lets it sense and decide without moving anything
(``World.update_dry``: each agent's state estimation lists its neighbours and walls within its
horizon, its behaviour computes a command), and returns each command's velocity. navsim's
world applies them to the agents' pymunk bodies, so every contact stays a pymunk contact.

Why a navground world rather than one behaviour per agent called from Python: the world
senses in C++ (measured by ``benchmarks/perf/crowds.py``: about four times cheaper for 20
ORCA agents than building neighbour lists in Python). It is deterministic: agents are added
in spec order (then the robot, then the other moving obstacles as bare agents), navground
computes in float32 in that order, its random generator is seeded from the driver's ``rng``
and no behaviour used here draws from it.
"""

from __future__ import annotations

import dataclasses
import math
from collections import deque
from collections.abc import Sequence

import numpy as np
from navground import core, sim

from navsim.crowds._kernel import prepare_kernel, world_velocity_kernel
from navsim.crowds.route import Routes
from navsim.crowds.scene import CrowdAgent

_STILL = 1e-6  # [m/s] below this an agent faces its target rather than its velocity
NO_MOVERS, NO_OTHERS = np.zeros(0), np.zeros((0, 4))  # no other moving obstacles
# the pybind11 accessors the update calls for every agent, looked up once
_SET_POSITION, _SET_ORIENTATION = sim.Agent.position.fset, sim.Agent.orientation.fset
_SET_VELOCITY = sim.Agent.velocity.fset
_LAST_CMD, _VELOCITY = sim.Agent.last_cmd.fget, core.Twist2.velocity.fget


class CrowdDriver:
    """Velocities of a crowd of navground agents (an ``ExternalDriver``).

    Args:
        agents: the agents in the world's external-mover order.
        discs: static discs (m, 3) x, y, radius [m].
        segments: static line segments (k, 4) x1, y1, x2, y2 [m].
        robot_radius: the radius of the disc the agents see for the robot [m].
        seed: the seed of navground's random generator.
        movers: the radii [m] (m,) of the world's other moving obstacles (``others`` of
            :meth:`update`), seen as bare agents.
        compiled: the arithmetic around navground in :mod:`navsim.crowds._kernel` (False:
            its readable twins :func:`facing`, :func:`to_world` and :func:`clamp_speed`,
            bitwise the same).

    Attributes:
        period: the update period [s] (the agents' common ``period``).
        robot_visible: the agents see the robot as a neighbour.
    """

    def __init__(
        self,
        agents: Sequence[CrowdAgent],
        discs: np.ndarray,
        segments: np.ndarray,
        robot_radius: float,
        seed: int,
        movers: np.ndarray = NO_MOVERS,
        compiled: bool = True,
    ) -> None:
        self.compiled = compiled
        if not agents:
            raise ValueError("a crowd needs at least one agent")
        self.period = agents[0].motion.period
        self.robot_visible = agents[0].motion.robot_visible
        self.top_speeds = np.array([a.motion.top_speed for a in agents])
        self.routes = Routes(
            [a.motion.route for a in agents],
            [a.motion.loop for a in agents],
            [a.motion.tolerance for a in agents],
        )
        self.world = sim.World()
        self.world.seed = seed
        self.agents = [self._add_agent(a) for a in agents]
        self.robot = None
        if self.robot_visible:  # a bare agent (no behaviour): navsim sets its state
            self.robot = sim.Agent(radius=robot_radius, id=len(agents))
            self.world.add_agent(self.robot)
        self.movers = []  # after the robot: a crowd without them is as it was
        for r in np.asarray(movers, dtype=float).tolist():
            self.movers.append(sim.Agent(radius=r, id=len(self.world.agents)))
            self.world.add_agent(self.movers[-1])
        for x, y, r in discs:
            self.world.add_obstacle(sim.Obstacle((x, y), r))
        for x1, y1, x2, y2 in segments:
            self.world.add_wall(core.LineSegment((x1, y1), (x2, y2)))
        # navground's inputs: one float32 row x, y, vx, vy per navground agent (the crowd,
        # the robot if visible, the other movers) and a kept view of each half row (pybind11
        # copies a float32 view's two floats at each property set, the cheapest argument)
        seen = [self.robot] if self.robot is not None else []
        self._everyone = self.agents + seen + self.movers
        self._oriented = self._everyone[: len(agents) + len(seen)]
        self._state32 = np.zeros((len(self._everyone), 4), dtype=np.float32)
        self._pos32 = list(self._state32[:, :2])
        self._vel32 = list(self._state32[:, 2:])
        self._heading = np.zeros(len(agents))
        self._give = np.zeros(len(agents), dtype=bool)
        self._tolerances = self.routes.tolerances.tolist()

    def _add_agent(self, agent: CrowdAgent) -> sim.Agent:
        m = agent.motion
        behavior = core.Behavior.make_type(m.behavior.NAVGROUND)
        cls = type(behavior)
        for f in dataclasses.fields(m.behavior):  # the validated navground parameters
            value = getattr(m.behavior, f.name)
            if isinstance(getattr(cls, f.name, None), property):
                setattr(behavior, f.name, value)  # its pybind11 property: ~0.3 us
            elif value != f.default:  # a new behaviour holds it (tests/crowds/test_specs.py)
                behavior.set(f.name, value)  # navground's registry, by name: ~8 us
        behavior.optimal_speed = m.speed
        behavior.horizon = m.horizon
        behavior.safety_margin = m.safety_margin
        kinematics = core.kinematics.OmnidirectionalKinematics(m.top_speed, float("inf"))
        estimation = sim.state_estimations.BoundedStateEstimation(range=m.horizon)
        out = sim.Agent(
            radius=agent.radius,
            behavior=behavior,
            kinematics=kinematics,
            state_estimations=[estimation],
            id=len(self.world.agents),
        )
        out.position = (agent.x, agent.y)
        self.world.add_agent(out)
        return out

    def update(
        self, t: float, states: np.ndarray, robot: np.ndarray, others: np.ndarray = NO_OTHERS
    ) -> np.ndarray:
        """The agents' velocities [m/s] (n, 2) to hold for the next ``period``.

        Args:
            t: the time [s] (navground's clock is advanced by ``period`` per update instead).
            states: (n, 4) x, y, vx, vy of the agents [m, m/s].
            robot: (5,) x, y, theta, vx, vy of the robot [m, rad, m/s].
            others: (m, 4) x, y, vx, vy of the other moving obstacles [m, m/s], one row per
                radius of ``movers``.

        Raises:
            ValueError: ``others`` has not one row per mover.
        """
        if len(others) != len(self.movers):
            raise ValueError(f"{len(others)} other movers' states for {len(self.movers)} movers")
        n, buf = len(self.agents), self._state32
        if self.compiled:  # the routes, headings and float32 rows of the crowd in one call
            r = self.routes
            args = (r.padded, r.counts, r.loop_flags, r.tolerances, r.index, r.current)
            count = prepare_kernel(states, *args, r.changed, self._give, buf, self._heading, _STILL)
            heading, targets = self._heading, r.current
            give = self._give.nonzero()[0].tolist() if count else []
        else:
            pos, vel = states[:, :2], states[:, 2:4]
            fresh = self.routes.changed  # targets never given yet (all, at first); replaced
            targets = self.routes.targets(pos)
            heading = facing(vel, targets - pos)
            np.copyto(buf[:n], states[:, :4])  # navground's floats, rounded as astype
            give = (fresh | self.routes.changed).nonzero()[0].tolist()
        orientations = heading.tolist()
        if self.robot is not None:
            x, y, a, vx, vy = robot[:5].tolist()
            buf[n] = x, y, vx, vy
            orientations.append(a)
        if self.movers:
            buf[len(self._oriented) :] = others[:, :4]
        # three pybind11 calls per navground agent, each called straight from map (the
        # properties' setters: no Python loop, no attribute lookup)
        deque(map(_SET_POSITION, self._everyone, self._pos32), maxlen=0)
        deque(map(_SET_ORIENTATION, self._oriented, orientations), maxlen=0)
        deque(map(_SET_VELOCITY, self._everyone, self._vel32), maxlen=0)
        for i in give:  # a new waypoint: navground's target changes only then
            self.agents[i].behavior.target = core.Target.Point(targets[i], self._tolerances[i])
        self.world.update_dry(self.period)
        # navground.sim's agents command in their own frame (Frame.relative), always; float32
        rel = np.concatenate(list(map(_VELOCITY, map(_LAST_CMD, self.agents)))).reshape(-1, 2)
        if self.compiled:
            return world_velocity_kernel(rel, heading, self.top_speeds)
        return clamp_speed(to_world(rel.astype(float), heading), self.top_speeds)


def facing(velocity: np.ndarray, to_target: np.ndarray) -> np.ndarray:
    """Each agent's orientation [rad]: along its velocity, or towards its target at rest.

    >>> facing(np.array([[0.0, 1.0], [0.0, 0.0]]), np.array([[1.0, 0.0], [-1.0, 0.0]])).round(4)
    array([1.5708, 3.1416])
    """
    moving = np.hypot(velocity[:, 0], velocity[:, 1]) > _STILL
    d = np.where(moving[:, None], velocity, to_target)
    # math.atan2 per element: the C library's, as the kernel's (numpy's may be SIMD)
    return np.array([math.atan2(y, x) for x, y in d.tolist()], dtype=float)


def to_world(relative: np.ndarray, heading: np.ndarray) -> np.ndarray:
    """Velocities (n, 2) in each agent's frame rotated by its heading [rad] into the world's.

    >>> to_world(np.array([[1.0, 0.0]]), np.array([np.pi / 2])).round(12).tolist()
    [[0.0, 1.0]]
    """
    a = heading.tolist()  # math per element: the C library's, as the kernel's
    c, s = np.array([math.cos(u) for u in a]), np.array([math.sin(u) for u in a])
    x, y = relative[:, 0], relative[:, 1]
    out = np.empty_like(relative)
    np.subtract(c * x, s * y, out=out[:, 0])
    np.add(s * x, c * y, out=out[:, 1])
    return out


def clamp_speed(velocity: np.ndarray, top: np.ndarray) -> np.ndarray:
    """Velocities (n, 2) scaled down where their norm exceeds ``top`` (n,) [m/s].

    navground computes in float32, so a command at the top speed may exceed it by a few
    ulps; the scenario's per-step motion rule was checked against ``top``.

    >>> clamp_speed(np.array([[3.0, 4.0], [0.3, 0.4]]), np.array([1.0, 1.0])).tolist()
    [[0.6000000000000001, 0.8], [0.3, 0.4]]
    """
    speed = np.hypot(velocity[:, 0], velocity[:, 1])
    fast = speed > top
    if not fast.any():  # the common case: the scale would be 1.0 everywhere
        return velocity
    scale = np.where(fast, top / np.where(speed > 0, speed, 1.0), 1.0)
    return velocity * scale[:, None]
