"""What a crowd's agents perceive, read from a concrete scenario: pure data, no navground.

:func:`crowd_agents` lists the agents (disc obstacles with an
:class:`~navsim.specs.crowd.AgentMotion`) in spec order, the order of the world's external
movers. :func:`static_geometry` turns every static obstacle and the arena's walls into the
discs and line segments navground's agents avoid. :func:`crowd_problem` is the scenario-wide
check the parser runs: one update period and one robot visibility for the whole crowd.

:func:`other_movers` lists the radii of the other moving obstacles (on exact motion laws,
or pushable): the agents see each as a disc of its bounding radius that walks without
avoiding anyone (a bare navground agent), its state given at every update.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from navsim.specs import (
    BoxObstacle,
    DiscObstacle,
    PolygonObstacle,
    ScenarioSpec,
    WallObstacle,
    arena_walls,
    is_moving,
)
from navsim.specs.crowd import AgentMotion
from navsim.specs.obstacles import ExternalMotion


@dataclass(frozen=True)
class CrowdAgent:
    """One agent of the crowd.

    Attributes:
        id: the obstacle's id.
        x: start position [m].
        y: start position [m].
        radius: the disc's radius [m].
        motion: its behaviour, route and speeds.
    """

    id: str
    x: float
    y: float
    radius: float
    motion: AgentMotion


def crowd_agents(spec: ScenarioSpec) -> tuple[CrowdAgent, ...]:
    """The external movers of ``spec`` in spec order, each an agent (else ValueError).

    Raises:
        ValueError: an external mover that is not a disc with an AgentMotion (one line).
    """
    out = []
    for i, ob in enumerate(spec.obstacles):
        motion = getattr(ob, "motion", None)
        if not isinstance(motion, ExternalMotion):
            continue
        if not isinstance(motion, AgentMotion) or not isinstance(ob, DiscObstacle):
            raise ValueError(
                f"obstacles[{i}]: navsim.crowds drives disc obstacles with motion type "
                f"'agent' only, got {type(ob).__name__} with {type(motion).__name__}"
            )
        out.append(CrowdAgent(ob.id or f"o{i}", ob.x, ob.y, ob.radius, motion))
    return tuple(out)


def crowd_problem(spec: ScenarioSpec) -> str | None:
    """A scenario-wide crowd rule ``spec`` breaks, or None.

    The crowd shares one driver, so every agent has the same ``period`` and the same
    ``robot_visible`` (navground's world shows every agent to every other).
    """
    try:
        agents = crowd_agents(spec)
    except ValueError as exc:
        return str(exc)
    if not agents:
        return None
    first = agents[0].motion
    for agent in agents[1:]:
        m = agent.motion
        if m.period != first.period:
            return (
                f"obstacle {agent.id!r}: motion.period {m.period:g} s differs from agent "
                f"{agents[0].id!r}'s {first.period:g} s; a crowd shares one update period"
            )
        if m.robot_visible != first.robot_visible:
            return (
                f"obstacle {agent.id!r}: motion.robot_visible differs from agent "
                f"{agents[0].id!r}'s; the robot is visible to the whole crowd or to none of it"
            )
    return None


def random_crowd_problem(spec: ScenarioSpec) -> str | None:
    """A rule the ``random.agents`` blocks of ``spec`` break, or None.

    Each block's layout lies inside the arena, and its agents join the file's in one crowd:
    the same ``period`` and ``robot_visible`` (:func:`crowd_problem`).
    """
    blocks = spec.random.agents if spec.random is not None else ()
    if not blocks:
        return None
    a = spec.arena
    crowd = [
        ob.motion for ob in spec.obstacles if isinstance(getattr(ob, "motion", None), AgentMotion)
    ]
    crowd += [b.motion for b in blocks]
    for k, b in enumerate(blocks):
        cx, cy, reach = b.centre[0], b.centre[1], b.reach
        if a is not None and not (
            a.x_min <= cx - reach and cx + reach <= a.x_max
            and a.y_min <= cy - reach and cy + reach <= a.y_max
        ):  # fmt: skip
            return (
                f"random.agents[{k}]: the {b.layout} layout reaches {reach:g} m from "
                f"({cx:g}, {cy:g}), beyond the arena; a smaller size or a larger arena"
            )
        m, first = b.motion, crowd[0]
        if m.period != first.period or m.robot_visible != first.robot_visible:
            return (
                f"random.agents[{k}].motion: period and robot_visible must match the crowd's "
                f"(period {first.period:g} s, robot_visible {first.robot_visible}); a crowd "
                "shares one driver"
            )
    return None


def static_geometry(spec: ScenarioSpec) -> tuple[np.ndarray, np.ndarray]:
    """The static obstacles as navground sees them.

    Returns:
        ``discs`` (m, 3) x, y, radius [m] of static disc obstacles, and ``segments`` (k, 4)
        x1, y1, x2, y2 [m]: the edges of static boxes and polygons, both sides of a thick
        wall (its rectangle's four edges), a thin wall, and the arena's walls.
    """
    discs: list[tuple[float, float, float]] = []
    segments: list[tuple[float, float, float, float]] = []
    walls = list(arena_walls(spec.arena)) if spec.arena is not None and spec.arena.walls else []
    for ob in (*spec.obstacles, *walls):
        if is_moving(ob):
            continue
        if isinstance(ob, DiscObstacle):
            discs.append((ob.x, ob.y, ob.radius))
        elif isinstance(ob, BoxObstacle | PolygonObstacle):
            segments += _ring(ob.vertices())
        elif isinstance(ob, WallObstacle):
            segments += _wall_segments(ob)
    return np.array(discs, dtype=float).reshape(-1, 3), np.array(segments, dtype=float).reshape(
        -1, 4
    )


def _ring(vertices: np.ndarray) -> list[tuple[float, float, float, float]]:
    """The closed polygon's edges."""
    pts = [(float(x), float(y)) for x, y in vertices]
    return [(*pts[i], *pts[(i + 1) % len(pts)]) for i in range(len(pts))]


def _wall_segments(wall: WallObstacle) -> list[tuple[float, float, float, float]]:
    """A thin wall's segment, or a thick wall's rectangle (half the thickness either side).

    >>> _wall_segments(WallObstacle(start=(0.0, 0.0), end=(2.0, 0.0)))
    [(0.0, 0.0, 2.0, 0.0)]
    >>> len(_wall_segments(WallObstacle(start=(0.0, 0.0), end=(2.0, 0.0), thickness=0.2)))
    4
    """
    (x1, y1), (x2, y2) = wall.start, wall.end
    if wall.thickness <= 0.0:
        return [(x1, y1, x2, y2)]
    length = math.hypot(x2 - x1, y2 - y1)
    nx, ny = -(y2 - y1) / length * 0.5 * wall.thickness, (x2 - x1) / length * 0.5 * wall.thickness
    corners = np.array(
        [(x1 - nx, y1 - ny), (x2 - nx, y2 - ny), (x2 + nx, y2 + ny), (x1 + nx, y1 + ny)]
    )
    return _ring(corners)


def other_movers(spec: ScenarioSpec) -> np.ndarray:
    """The bounding radii [m] (m,) of the moving obstacles that are not external movers.

    In spec order, the order of the world's movers (and of ``others`` in
    :meth:`navsim.motion.ExternalDriver.update`).
    """
    radii = [
        ob.bounding_radius
        for ob in spec.obstacles
        if not isinstance(ob, WallObstacle)
        and is_moving(ob)
        and not isinstance(getattr(ob, "motion", None), ExternalMotion)
    ]
    return np.array(radii, dtype=float)
