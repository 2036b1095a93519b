"""Resolving a scenario's random parts from a seed, and the geometry that placement needs.

:func:`resolve` returns a *concrete* :class:`~navsim.scenario.ScenarioSpec` (``random`` set to
None, every obstacle placed), so each episode's world has a hash and can be saved and
rebuilt exactly; a draw of random obstacles that leaves no feasible path is drawn again.
:func:`episode_streams` splits one integer seed into the independent random streams an
episode uses.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from navsim.crowds.placement import circle_crossing, square_crossing
from navsim.errors import SpecError
from navsim.footprint import obstacle_clearance, obstacle_gap, point_distance
from navsim.parse import check_unique_ids, shape_words
from navsim.specs import (
    Bounce,
    BoxObstacle,
    ConstantVelocity,
    DiscObstacle,
    Obstacle,
    RandomAgents,
    RandomObstacles,
    ScenarioSpec,
    Start,
    WallObstacle,
)

MAX_DRAWS = 100  # draws of a random layout before resolve gives up on feasibility


def episode_streams(seed: int) -> tuple[np.random.Generator, np.random.Generator, int]:
    """One seed -> (scenario rng, sensor-noise rng, controller seed), independent streams."""
    scen, sensor, ctrl = np.random.SeedSequence(int(seed)).spawn(3)
    return (
        np.random.default_rng(scen),
        np.random.default_rng(sensor),
        int(ctrl.generate_state(1)[0]),
    )


# --------------------------------------------------------------------------- resolve
def _draw_one(block: RandomObstacles, rng: np.random.Generator, oid: str) -> Obstacle:
    x0, y0, x1, y1 = block.region
    shape = block.shapes[int(rng.integers(len(block.shapes)))]
    size = float(rng.uniform(*block.size))
    x = float(rng.uniform(x0 + size, x1 - size)) if x1 - x0 > 2 * size else 0.5 * (x0 + x1)
    y = float(rng.uniform(y0 + size, y1 - size)) if y1 - y0 > 2 * size else 0.5 * (y0 + y1)
    motion = None
    if block.speed is not None:
        speed = float(rng.uniform(*block.speed))
        heading = float(rng.uniform(-math.pi, math.pi))
        vel = (speed * math.cos(heading), speed * math.sin(heading))
        motion = ConstantVelocity(vel) if block.law == "constant" else Bounce(vel, block.region)
    if shape == "disc":
        return DiscObstacle(x=x, y=y, radius=size, id=oid, motion=motion)
    angle = float(rng.uniform(0.0, math.pi / 2))
    return BoxObstacle(
        x=x, y=y, length=2 * size, width=2 * size, angle=angle, id=oid, motion=motion
    )


def resolve(spec: ScenarioSpec, rng: np.random.Generator) -> ScenarioSpec:
    """Fix every random choice of ``spec`` with ``rng``; returns a concrete spec.

    A draw that places random obstacles must be feasible (:func:`navsim.feasibility.feasibility`:
    the robot's circumscribed disc fits from start to goal, start and goal clear); an
    infeasible draw is rejected and the whole random part drawn again from the same stream,
    up to :data:`MAX_DRAWS` draws. The first draw is what it always was, so a scenario whose
    first draw is feasible resolves as before.

    Raises:
        SpecError: when a random block cannot be placed within its ``max_tries``, or no
            feasible layout comes within :data:`MAX_DRAWS` draws.
    """
    if spec.random is None:
        return spec
    # scipy's import (the feasibility grid, ~1 s cold) is paid only by random layouts
    from navsim.feasibility import feasibility

    margin = math.nan
    for _ in range(MAX_DRAWS):
        concrete = _draw(spec, rng)
        if not spec.random.obstacles:
            return concrete
        feas = feasibility(concrete)
        if feas.feasible:
            return concrete
        margin = feas.margin_m
    raise SpecError(
        f"scenario {spec.name!r}: no feasible layout in {MAX_DRAWS} draws (the robot does not "
        f"fit from start to goal; last margin {margin * 1e3:+.1f} mm); lower the obstacle count "
        f"or size, or enlarge the region"
    )


def _draw(spec: ScenarioSpec, rng: np.random.Generator) -> ScenarioSpec:
    """One draw of every random choice (no feasibility check)."""
    rand = spec.random
    start = spec.start
    if rand.start_heading is not None:  # type: ignore[union-attr] - resolve checked it
        lo, hi = rand.start_heading  # type: ignore[union-attr]
        start = dataclasses.replace(start, heading=float(rng.uniform(lo, hi)))
    placed: list[Obstacle] = list(spec.obstacles)
    for k, block in enumerate(rand.obstacles):  # type: ignore[union-attr]
        placed += _place_block(spec, k, block, start, placed, rng)
    for k, agents in enumerate(rand.agents):  # type: ignore[union-attr] - after the obstacles
        placed += _place_agents(spec, k, agents, start, placed, rng)
    concrete = dataclasses.replace(spec, start=start, obstacles=tuple(placed), random=None)
    check_unique_ids(concrete, f"scenario {spec.name!r}")
    return concrete


def _place_agents(
    spec: ScenarioSpec,
    k: int,
    block: RandomAgents,
    start: Start,
    placed: list[Obstacle],
    rng: np.random.Generator,
) -> list[Obstacle]:
    """Agent block ``k``'s agents in its CrowdNav layout (:mod:`navsim.crowds.placement`).

    The robot's start and goal (its circumscribed disc) and every disc obstacle placed so far
    are kept clear by the block's ``gap``; the draws come from ``rng`` alone, in agent order.
    """
    r = spec.robot.circumradius
    cx, cy = block.centre
    clear = [(start.x - cx, start.y - cy, r), (spec.goal.x - cx, spec.goal.y - cy, r)]
    clear += [(ob.x - cx, ob.y - cy, ob.radius) for ob in placed if isinstance(ob, DiscObstacle)]
    place = circle_crossing if block.layout == "circle" else square_crossing
    extra = {"jitter": block.jitter} if block.layout == "circle" else {}
    try:
        starts, goals = place(block.count, block.radius, block.size, rng, gap=block.gap,
                              keep_clear=np.array(clear), max_tries=block.max_tries, **extra)  # fmt: skip
    except SpecError as exc:
        raise SpecError(f"scenario {spec.name!r}: random.agents[{k}]: {exc}") from None
    return [
        DiscObstacle(
            x=float(x) + cx,
            y=float(y) + cy,
            radius=block.radius,
            id=spec.random.agent_id(k, i),  # type: ignore[union-attr]
            motion=block.motion.with_route(
                (float(x) + cx, float(y) + cy), (float(gx) + cx, float(gy) + cy), block.round_trip
            ),
        )
        for i, ((x, y), (gx, gy)) in enumerate(zip(starts.tolist(), goals.tolist(), strict=True))
    ]


def _place_block(
    spec: ScenarioSpec,
    k: int,
    block: RandomObstacles,
    start: Start,
    placed: list[Obstacle],
    rng: np.random.Generator,
) -> list[Obstacle]:
    """Block ``k``'s obstacles by rejection sampling (``placed``: every obstacle so far).

    Each try draws one obstacle and keeps it when it clears the robot's start footprint and
    the goal by ``clearance`` and every placed obstacle but walls by ``min_gap``; the grid
    only narrows that last test to the obstacles near the candidate (the same answer).
    """
    pose = start.pose
    reach = block.size[1] * (math.sqrt(2.0) if "box" in block.shapes else 1.0) + block.min_gap
    grid = DiscGrid(max(reach + block.size[1], 1e-6), placed)
    new: list[Obstacle] = []
    tries = 0
    for i in range(block.count):
        oid = spec.random.obstacle_id(k, i)  # type: ignore[union-attr] - resolve checked it
        while True:
            tries += 1
            if tries > block.max_tries:
                raise SpecError(
                    f"scenario {spec.name!r}: random.obstacles[{k}]: could place {i} of {block.count:,} "
                    f"{shape_words(block.shapes)} with min_gap {block.min_gap:g} in "
                    f"{block.max_tries:,} tries; lower count or min_gap, or enlarge the region"
                )
            ob = _draw_one(block, rng, oid)
            if obstacle_clearance(ob, spec.robot, pose) < block.clearance:
                continue
            if point_distance(ob, spec.goal.x, spec.goal.y) < block.clearance + spec.goal.tolerance:
                continue
            if any(obstacle_gap(ob, o) < block.min_gap for o in grid.near(ob, block.min_gap)):
                continue
            new.append(ob)
            grid.add(ob)
            break
    return new


def _bounding(ob: Obstacle) -> float:
    """The radius [m] :func:`~navsim.footprint.obstacle_gap` uses for an obstacle."""
    return ob.radius if isinstance(ob, DiscObstacle) else ob.bounding_radius


class DiscGrid:
    """Obstacles' bounding discs in a grid of square cells: who may be near a candidate.

    Every obstacle is listed in each cell its bounding square touches (one that would touch
    more than :attr:`MAX_CELLS` cells, such as a long box, is kept apart and always
    returned), so :meth:`near` returns every obstacle whose bounding disc comes within
    ``gap`` of the candidate's, and a few more. Walls are left out (random placement ignores
    them). Squares are widened by a rounding margin, so no obstacle a full scan would find is
    missed. With cells about the size of the obstacles, placing n obstacles costs O(n).

    Args:
        cell: the side of a cell [m].
        obstacles: the obstacles placed so far.
    """

    MAX_CELLS = 64

    def __init__(self, cell: float, obstacles: list[Obstacle] = ()) -> None:
        self.cell = cell
        self.cells: dict[tuple[int, int], list[Obstacle]] = {}
        self.apart: list[Obstacle] = []
        for ob in obstacles:
            self.add(ob)

    def _span(self, x: float, y: float, r: float) -> tuple[int, int, int, int]:
        r += 1e-9 * (1.0 + abs(x) + abs(y) + r)  # rounding margin (positions are <= 1e4 m)
        h = self.cell
        return (
            math.floor((x - r) / h),
            math.floor((x + r) / h),
            math.floor((y - r) / h),
            math.floor((y + r) / h),
        )

    def add(self, ob: Obstacle) -> None:
        """List ``ob`` in the cells its bounding square touches (walls are ignored)."""
        if isinstance(ob, WallObstacle):
            return
        i0, i1, j0, j1 = self._span(ob.x, ob.y, _bounding(ob))
        if (i1 - i0 + 1) * (j1 - j0 + 1) > self.MAX_CELLS:
            self.apart.append(ob)
            return
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                self.cells.setdefault((i, j), []).append(ob)

    def near(self, ob: Obstacle, gap: float) -> list[Obstacle]:
        """The listed obstacles that may lie within ``gap`` [m] of ``ob`` (bounding discs)."""
        i0, i1, j0, j1 = self._span(ob.x, ob.y, _bounding(ob) + gap)
        out = list(self.apart)
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                out += self.cells.get((i, j), ())
        return out
