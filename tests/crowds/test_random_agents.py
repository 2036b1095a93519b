"""``random.agents``: CrowdNav's random crossings drawn from the episode seed, in scenario files."""

import math

import numpy as np
import pytest

from navsim.errors import SpecError
from navsim.parse import parse_scenario
from navsim.sampling import episode_streams, resolve
from navsim.specs import AgentMotion, Random, RandomObstacles

ROBOT = {"shape": "disc", "radius": 0.3, "max_speed": 1.0, "max_yaw_rate": 2.0,
         "max_wheel_speed": 2.0, "wheel_base": 0.5}  # fmt: skip


def scenario(agents, obstacles=(), arena=None, start=(-4.5, 0.0), goal=(4.5, 0.0)):  # type: ignore[no-untyped-def]
    raw = {
        "name": "random-agents",
        "start": {"x": start[0], "y": start[1]},
        "goal": {"x": goal[0], "y": goal[1], "tolerance": 0.3},
        "robot": ROBOT,
        "arena": arena or {"x_min": -8, "y_min": -8, "x_max": 8, "y_max": 8},
        "obstacles": list(obstacles),
        "random": {"agents": agents},
        "limits": {"max_time": 5},
    }
    return parse_scenario(raw, "test")


def agents_of(spec, seed):  # type: ignore[no-untyped-def]
    concrete = resolve(spec, episode_streams(seed)[0])
    assert concrete.is_concrete
    return [ob for ob in concrete.obstacles if isinstance(ob.motion, AgentMotion)]


CIRCLE = {"count": 8, "layout": "circle", "size": 4.0, "centre": [1.0, -0.5], "jitter": 0.6,
          "gap": 0.2, "motion": {"behavior": {"type": "orca"}, "speed": 1.2}}  # fmt: skip


def test_the_same_seed_draws_the_same_crowd_and_other_seeds_other_crowds() -> None:
    spec = scenario([CIRCLE])
    assert not spec.is_concrete
    a, b, c = agents_of(spec, 0), agents_of(spec, 0), agents_of(spec, 1)
    assert a == b
    assert [(o.x, o.y) for o in a] != [(o.x, o.y) for o in c]
    assert [o.id for o in a] == [f"a{i}" for i in range(8)]


def test_circle_agents_start_on_the_circle_and_walk_to_the_antipode_about_the_centre() -> None:
    cx, cy = CIRCLE["centre"]
    for seed in range(5):
        agents = agents_of(scenario([CIRCLE]), seed)
        for o in agents:
            gx, gy = o.motion.goal
            assert (o.x - cx, o.y - cy) == pytest.approx((cx - gx, cy - gy), abs=1e-12)
            # on the circle up to the jitter: each coordinate moves by at most jitter / 2
            assert abs(math.hypot(o.x - cx, o.y - cy) - 4.0) <= 0.3 * math.sqrt(2) + 1e-12
            assert o.radius == 0.3 and o.motion.speed == 1.2 and o.motion.behavior.TAG == "orca"
        starts = np.array([(o.x, o.y) for o in agents])
        gaps = np.hypot(*(starts[:, None] - starts[None, :]).transpose(2, 0, 1)) - 0.6
        assert (gaps + np.eye(len(starts)) * 1e9).min() >= 0.2  # surface to surface
        for px, py in ((-4.5, 0.0), (4.5, 0.0)):  # the robot's start and goal discs
            assert np.hypot(starts[:, 0] - px, starts[:, 1] - py).min() >= 0.3 + 0.3 + 0.2


def test_square_agents_cross_to_the_other_half_and_keep_clear_of_placed_discs() -> None:
    disc = {"type": "disc", "id": "pillar", "x": 0.0, "y": 2.0, "radius": 0.5}
    block = {"count": 10, "layout": "square", "size": 10.0, "gap": 0.2}
    for seed in range(5):
        agents = agents_of(scenario([block], obstacles=[disc]), seed)
        assert len(agents) == 10
        for o in agents:
            assert abs(o.x) <= 5.0 and abs(o.y) <= 5.0
            assert np.sign(o.x) == -np.sign(o.motion.goal[0])
            assert math.hypot(o.x, o.y - 2.0) >= 0.5 + 0.3 + 0.2


def test_two_blocks_are_named_by_block_and_drawn_after_the_obstacles() -> None:
    spec = scenario([CIRCLE, {**CIRCLE, "count": 2, "size": 2.0, "jitter": 0.0}])
    assert [o.id for o in agents_of(spec, 0)][-3:] == ["a0-7", "a1-0", "a1-1"]
    # random obstacles are drawn first, so adding agents leaves their layout as it was
    block = {"count": 5, "region": [-3, -3, 3, 3], "size": [0.1, 0.2], "min_gap": 0.1}
    with_agents = scenario([CIRCLE])
    raw = with_agents.to_dict()
    raw["random"]["obstacles"] = [block]
    without = dict(raw, random={"obstacles": [block]})
    a = resolve(parse_scenario(raw, "t"), episode_streams(4)[0])
    b = resolve(parse_scenario(without, "t"), episode_streams(4)[0])
    assert a.obstacles[:5] == b.obstacles


def test_scenarios_without_agent_blocks_keep_their_file_form_and_hash() -> None:
    plain = Random(obstacles=(RandomObstacles(2, (0, 0, 1, 1), (0.1, 0.1)),))
    from navsim import specparse

    assert "agents" not in specparse.to_plain(plain)


@pytest.mark.parametrize(
    ("block", "extra", "message"),
    [
        ({**CIRCLE, "motion": {"goal": [1.0, 1.0]}}, {}, "leave out goal, waypoints and loop"),
        ({"count": 3, "layout": "square", "size": 4.0, "jitter": 0.5}, {}, "only the circle"),
        ({**CIRCLE, "size": 7.5}, {}, "beyond the arena"),
        ({**CIRCLE, "motion": {"period": 0.2}}, {"file_agent": True}, "must match the crowd's"),
        (
            {**CIRCLE, "count": 0, "layout": "hexagon"},
            {},
            r"layout: expected one of 'circle', 'square'",
        ),
    ],
)
def test_bad_blocks_fail_in_one_line(block, extra, message) -> None:  # type: ignore[no-untyped-def]
    obstacles = []
    if extra.get("file_agent"):
        obstacles = [{"type": "disc", "id": "p", "x": 0.0, "y": -6.0, "radius": 0.3,
                      "motion": {"type": "agent", "goal": [0.0, 6.0]}}]  # fmt: skip
    with pytest.raises(SpecError, match=message) as info:
        scenario([block], obstacles=obstacles)
    assert "\n" not in str(info.value)


def test_a_crowd_that_does_not_fit_fails_in_one_line_naming_the_block() -> None:
    spec = scenario([{**CIRCLE, "count": 200}])
    with pytest.raises(SpecError, match=r"random.agents\[0\]: circle crossing: agent \d+ of 200"):
        agents_of(spec, 0)


def test_episodes_on_random_crowds_are_bitwise_repeatable() -> None:
    pytest.importorskip("navground.sim")
    import navsim

    spec = scenario([{**CIRCLE, "count": 5}])
    a, b = (navsim.run_episode(spec, "go-to-goal", seed=2) for _ in range(2))
    assert a.trajectory.drop(columns="act_time").equals(b.trajectory.drop(columns="act_time"))
    assert a.obstacles.equals(b.obstacles)
    assert sorted(a.obstacles["id"].unique()) == [f"a{i}" for i in range(5)]


def test_round_trip_agents_walk_to_their_goal_and_back_forever() -> None:
    for o in agents_of(scenario([{**CIRCLE, "round_trip": True}]), 3):
        assert o.motion.goal is None and o.motion.loop
        assert len(o.motion.waypoints) == 2 and o.motion.waypoints[1] == (o.x, o.y)  # back home
        gx, gy = o.motion.waypoints[0]
        assert (gx + o.x, gy + o.y) == pytest.approx((2.0, -1.0), abs=1e-12)  # antipodes
