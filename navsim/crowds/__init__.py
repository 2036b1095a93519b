"""Crowds that react: disc obstacles driven by navground's behaviours (optional extra).

:func:`make_driver` is the factory the world calls when a scenario has agents
(:class:`~navsim.specs.crowd.AgentMotion`); it needs ``pip install -e ".[crowds]"``
(navground), and says so in one line when navground is missing. Everything else here
(which obstacles are agents, what they perceive, their routes) is pure data and needs no
navground. See ``docs/crowds.md``.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from navsim.crowds.placement import circle_crossing, square_crossing
from navsim.crowds.route import Routes, noisy_route
from navsim.crowds.scene import (
    CrowdAgent,
    crowd_agents,
    crowd_problem,
    other_movers,
    random_crowd_problem,
    static_geometry,
)
from navsim.errors import SpecError
from navsim.specs import ScenarioSpec

if TYPE_CHECKING:  # navground is optional: imported only when a crowd is built
    from navsim.crowds.driver import CrowdDriver

MISSING = (
    "crowd agents (motion type 'agent') need navground: "
    "pip install 'navsim[crowds]' (in a clone: pip install -e \".[crowds]\")"
)


def navground_available() -> bool:
    """True when navground (the ``crowds`` extra) can be imported."""
    try:
        import navground.sim  # noqa: F401  (the check itself)
    except ImportError:
        return False
    return True


def make_driver(spec: ScenarioSpec, rng: np.random.Generator) -> CrowdDriver:
    """The driver of the crowd of a concrete scenario (its external movers, in spec order).

    Args:
        spec: the concrete scenario.
        rng: a generator from the episode's scenario stream: it draws the agents' route
            noise (``goal_noise``, in agent order), then seeds navground's world.

    Raises:
        SpecError: navground is missing (one line naming the extra), or the crowd is not
            one (an external mover that is not an agent, mixed periods or visibility).
    """
    problem = crowd_problem(spec)
    if problem:
        raise SpecError(problem)
    try:
        # navground (C++ core, ~0.5 s to import) only for scenarios with a crowd
        from navsim.crowds.driver import CrowdDriver
    except ImportError as exc:
        if "navground" not in str(exc):
            raise
        raise SpecError(MISSING) from None
    discs, segments = static_geometry(spec)
    return CrowdDriver(
        with_route_noise(crowd_agents(spec), rng),
        discs,
        segments,
        robot_radius=spec.robot.circumradius,
        seed=int(rng.integers(0, 2**31 - 1)),
        movers=other_movers(spec),
    )


def with_route_noise(
    agents: tuple[CrowdAgent, ...], rng: np.random.Generator
) -> tuple[CrowdAgent, ...]:
    """The agents with their route points moved by their ``goal_noise`` (drawn in order)."""
    out = []
    for a in agents:
        route = noisy_route(a.motion.route, a.motion.goal_noise, rng)
        if a.motion.goal is not None:
            motion = dataclasses.replace(a.motion, goal=route[0])
        else:
            motion = dataclasses.replace(a.motion, waypoints=route)
        out.append(dataclasses.replace(a, motion=motion))
    return tuple(out)


__all__ = [
    "MISSING",
    "CrowdAgent",
    "Routes",
    "circle_crossing",
    "crowd_agents",
    "crowd_problem",
    "make_driver",
    "navground_available",
    "other_movers",
    "random_crowd_problem",
    "square_crossing",
    "static_geometry",
    "with_route_noise",
]
