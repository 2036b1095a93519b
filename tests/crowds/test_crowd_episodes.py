"""Crowd scenarios in the simulator: determinism, ORCA without overlaps, Gym, every controller."""

import dataclasses
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("navground.sim")

from navsim.crowds import make_driver  # noqa: E402
from navsim.crowds.baseline import crowd_alone  # noqa: E402
from navsim.episode import run_episode  # noqa: E402
from navsim.errors import SpecError  # noqa: E402
from navsim.metrics.social import agent_tracks, social_metrics  # noqa: E402
from navsim.registry import registry  # noqa: E402
from navsim.sampling import episode_streams, resolve  # noqa: E402
from navsim.scenario import load_scenario  # noqa: E402

SCENARIOS = Path(__file__).parents[2] / "benchmarks" / "suites" / "scenarios"


def crowd(name, max_time=6.0):
    spec = load_scenario(SCENARIOS / f"crowd-{name}.yaml")
    return dataclasses.replace(spec, limits=dataclasses.replace(spec.limits, max_time=max_time))


def test_every_crowd_file_loads_with_its_agents():
    files = sorted(SCENARIOS.glob("crowd-*.yaml"))
    fixed = [f for f in files if not f.stem.startswith("crowd-random-")]
    assert len(fixed) == 24 and len(files) > 24  # the suite's 24 and the random crossings
    for f in files:
        spec = load_scenario(f)
        if not spec.is_concrete:  # random.agents: the crowd is drawn from the seed
            spec = resolve(spec, episode_streams(0)[0])
        agents = [ob for ob in spec.obstacles if getattr(ob, "motion", None) is not None]
        n = int(f.stem.split("-")[-2 if "invisible" in f.stem else -1])
        assert len(agents) == n
        assert all(ob.motion.robot_visible == ("invisible" not in f.stem) for ob in agents)


def test_two_runs_are_bitwise_identical():
    spec = crowd("room-5", max_time=4.0)
    a, b = (run_episode(spec, "dwa", seed=3) for _ in range(2))
    timed = ["act_time"]  # wall-clock, the one column that may differ
    assert a.trajectory.drop(columns=timed).to_numpy().tobytes() == (
        b.trajectory.drop(columns=timed).to_numpy().tobytes()
    )
    assert a.obstacles[["x", "y", "vx", "vy"]].to_numpy().tobytes() == (
        b.obstacles[["x", "y", "vx", "vy"]].to_numpy().tobytes()
    )


def test_seeds_move_the_goals_so_crowds_differ():
    spec = crowd("circle-5", max_time=2.0)
    a, b = (run_episode(spec, "go-to-goal", seed=s) for s in (0, 1))
    assert not np.array_equal(a.obstacles["x"].to_numpy(), b.obstacles["x"].to_numpy())


def test_orca_agents_seeing_the_robot_never_overlap_beyond_the_slop():
    spec = crowd("circle-10", max_time=10.0)
    result = run_episode(spec, "go-to-goal", seed=0, record_physics=True)
    ids = [ob.id for ob in spec.obstacles]
    obs = result.physics_obstacles
    q = np.stack(
        [obs[obs["id"] == i][["x", "y"]].to_numpy(float) for i in ids], axis=1
    )  # (steps, n, 2) at every physics step
    d = np.hypot(*(q[:, :, None] - q[:, None, :]).transpose(3, 0, 1, 2))
    d += np.eye(len(ids)) * 99
    overlap = 0.6 - d.min()
    assert overlap <= spec.physics.collision_slop


def test_an_invisible_robot_leaves_kinematic_agents_as_the_crowd_alone():
    spec = crowd("square-10-invisible", max_time=6.0)
    result = run_episode(spec, "go-to-goal", seed=2)
    t = result.trajectory["t"].to_numpy(float)
    q = agent_tracks(result, [ob.id for ob in spec.obstacles])
    from navsim.sampling import episode_streams

    t0, q0 = crowd_alone(spec, episode_streams(2)[0].spawn(1)[0], float(t[-1]))
    np.testing.assert_allclose(q, q0[: len(t)], atol=1e-6)
    m = social_metrics(result)
    assert abs(m["agent_extra_path_m"]) < 1e-6 and abs(m["agent_extra_time_s"]) < 1e-3


def test_a_visible_robot_in_the_way_costs_the_agents_time():
    m = social_metrics(run_episode(crowd("corridor-10", max_time=10.0), "go-to-goal", seed=0))
    assert m["agent_extra_time_s"] > 0.0


@pytest.mark.parametrize("name", sorted(registry()))
def test_every_builtin_controller_runs_a_crowd_episode(name):
    result = run_episode(crowd("corridor-5", max_time=3.0), name, seed=0)
    assert result.outcome.value != "error", result.error
    assert len(result.trajectory) > 10


def test_the_gym_env_runs_a_crowd_scenario():
    gym_env = pytest.importorskip("navsim.gym.env")
    env = gym_env.NavEnv(crowd("circle-5", max_time=2.0), metrics="none")
    obs, _ = env.reset(seed=0)
    total, done = 0.0, False
    while not done:
        obs, reward, terminated, truncated, _ = env.step(np.array([0.5, 0.0], dtype=np.float32))
        total += reward
        done = terminated or truncated
    assert np.isfinite(total)
    env.close()


def test_without_navground_the_error_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "navground", None)
    monkeypatch.delitem(sys.modules, "navsim.crowds.driver", raising=False)
    with pytest.raises(SpecError, match=r"navsim\[crowds\]"):
        make_driver(crowd("circle-5"), np.random.default_rng(0))


def test_a_crowd_beside_a_wall_obstacle_runs():
    """A wall segment (no ``motion`` field) among the agents builds and blocks them as a wall."""
    from navsim.specs import WallObstacle

    spec = crowd("circle-5", max_time=1.0)
    wall = WallObstacle(start=(-1.0, 3.0), end=(1.0, 3.0), thickness=0.05, id="w")
    spec = dataclasses.replace(spec, obstacles=(*spec.obstacles, wall))
    result = run_episode(spec, "go-to-goal", seed=0)
    assert result.outcome.value in ("goal", "timeout", "collision", "stuck")
    assert len(result.trajectory) > 1
