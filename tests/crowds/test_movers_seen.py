"""Agents see the moving obstacles on exact motion laws (bare navground agents)."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("navground.sim")

from navsim.crowds import other_movers  # noqa: E402
from navsim.crowds.baseline import crowd_alone, law_states, other_laws  # noqa: E402
from navsim.crowds.driver import CrowdDriver  # noqa: E402
from navsim.crowds.scene import CrowdAgent  # noqa: E402
from navsim.episode import run_episode  # noqa: E402
from navsim.metrics.social import agent_tracks  # noqa: E402
from navsim.sampling import episode_streams  # noqa: E402
from navsim.scenario import load_scenario  # noqa: E402
from navsim.specs import BoxObstacle, ConstantVelocity, DiscObstacle  # noqa: E402
from navsim.specs.crowd import AgentMotion  # noqa: E402
from navsim.world import World  # noqa: E402

SCENARIOS = Path(__file__).parents[2] / "benchmarks" / "suites" / "scenarios"
ROBOT_AWAY = np.array([50.0, 50.0, 0.0, 0.0, 0.0])


def test_a_mover_ahead_is_avoided_and_one_far_away_is_not():
    a = [CrowdAgent("a", 0.0, 0.0, 0.3, AgentMotion(goal=(4.0, 0.0)))]
    d = CrowdDriver(a, np.zeros((0, 3)), np.zeros((0, 4)), 0.3, seed=0, movers=np.array([0.3]))
    me = np.array([[0.0, 0.0, 1.0, 0.0]])
    ahead = d.update(0.0, me, ROBOT_AWAY, np.array([[1.5, 0.0, -0.5, 0.0]]))[0]
    away = d.update(0.1, me, ROBOT_AWAY, np.array([[30.0, 30.0, 0.0, 0.0]]))[0]
    np.testing.assert_allclose(away, [1.0, 0.0], atol=1e-6)  # straight to the goal
    assert abs(ahead[1]) > 0.05 or ahead[0] < 0.9  # turns aside or slows down
    with pytest.raises(ValueError, match="1 movers"):
        d.update(0.2, me, ROBOT_AWAY, np.zeros((0, 4)))


def _head_on(max_time: float):  # type: ignore[no-untyped-def]
    """circle-5 cut to one agent walking +x on y = 4 and a disc on a law walking -x at it."""
    spec = load_scenario(SCENARIOS / "crowd-circle-5-invisible.yaml")
    first = next(ob for ob in spec.obstacles if isinstance(ob.motion, AgentMotion))
    motion = dataclasses.replace(first.motion, goal=(4.0, 4.0), waypoints=None, goal_noise=0.0)
    agent = dataclasses.replace(first, x=-4.0, y=4.0, id="a", motion=motion)
    law = DiscObstacle(x=4.0, y=4.0, radius=0.3, id="m", motion=ConstantVelocity((-0.5, 0.0)))
    box = BoxObstacle(x=0.0, y=-3.0, length=0.4, width=0.2, id="b", dynamic=None)
    limits = dataclasses.replace(spec.limits, max_time=max_time)
    return dataclasses.replace(spec, obstacles=(agent, law, box), limits=limits)


def test_an_agent_walks_around_a_disc_on_a_law_in_its_way():
    spec = _head_on(8.0)
    result = run_episode(spec, "go-to-goal", seed=0, record_physics=True)
    obs = result.physics_obstacles
    a, m = (obs[obs["id"] == i][["x", "y"]].to_numpy(float) for i in ("a", "m"))
    gap = np.hypot(*(a - m).T).min() - 0.6
    assert gap >= -spec.physics.collision_slop  # never through it
    assert np.abs(a[:, 1] - 4.0).max() > 0.2  # it stepped aside
    assert a[-1, 0] > 1.0  # and walked on past it


def test_the_crowd_alone_sees_the_law_where_the_world_puts_it():
    spec = _head_on(4.0)
    assert other_movers(spec).tolist() == [0.3]
    world = World.build(spec, driver=None, scenario_rng=np.random.default_rng(0))
    laws, h = other_laws(spec), spec.limits.physics_dt
    for step in range(40):
        if step % 5 == 0:
            seen = world.read_state()[2:3][:, [0, 1, 3, 4]]  # row 0 robot, 1 agent, 2 law
            assert law_states(laws, step, h).tolist() == seen.tolist(), step
        world.step_physics(0.0, 0.0)
    result = run_episode(spec, "go-to-goal", seed=2)
    t = result.trajectory["t"].to_numpy(float)
    _, q0 = crowd_alone(spec, episode_streams(2)[0].spawn(1)[0], float(t[-1]))
    np.testing.assert_allclose(agent_tracks(result, ["a"]), q0[: len(t)], atol=1e-9)
