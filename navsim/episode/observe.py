"""What observers (the renderer) may see of a running episode, without changing it."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

from navsim.control import Observation
from navsim.geometry import Pose
from navsim.overlay import Primitive
from navsim.robot import Applied
from navsim.specs import ScenarioSpec
from navsim.trajectory import ContactEvent, Outcome


@dataclass(frozen=True)
class Snapshot:
    """The state an observer (renderer) may look at, after a physics step."""

    t: float
    pose: Pose
    obstacles: dict[str, tuple[float, float, float, float, float]]  # id -> x, y, theta, vx, vy
    observation: Observation | None
    command: Applied | None
    contacts: tuple[ContactEvent, ...]
    active_contacts: tuple[str, ...]
    overlay: tuple[Primitive, ...]
    outcome: Outcome | None


class Observer(Protocol):
    """Watches an episode without changing it (see docs/architecture.md)."""

    def wants(self, t: float) -> bool:
        """True when a snapshot at time ``t`` is wanted."""
        ...

    def on_snapshot(self, snapshot: Snapshot) -> None:
        """Receive a snapshot."""
        ...


def snapshot(
    world: Any,
    scenario: ScenarioSpec,
    observation: Observation | None,
    command: Applied | None,
    overlay: tuple[Primitive, ...],
    outcome: Outcome | None,
) -> Snapshot:
    """The :class:`Snapshot` of ``world`` (a :class:`navsim.world.World`) now.

    Every obstacle with a position is in it: the moving ones where the world has them, the
    others where ``scenario`` puts them.
    """
    states = {oid: (x, y, th, vx, vy) for oid, x, y, th, vx, vy in world.mover_states()}
    for ob in scenario.obstacles:
        if ob.id not in states and hasattr(ob, "x"):
            states[ob.id] = (ob.x, ob.y, getattr(ob, "angle", 0.0), 0.0, 0.0)
    return Snapshot(
        world.time,
        world.robot_pose(),
        states,
        observation,
        command,
        world.all_contacts(),
        tuple(world.open_contacts),
        overlay,
        outcome,
    )
