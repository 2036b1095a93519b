"""A scenario built in Python is checked as a file would be, before its world is built.

``Episode`` (and so ``run_episode`` and the Gym env) runs ``navsim.parse.validate_scenario``
on a ``ScenarioSpec`` object (once per spec value): a broken one is one ``SpecError`` line naming the scenario,
never a traceback from inside pymunk or an episode on a world that cannot be.
"""

from __future__ import annotations

import dataclasses
import pickle

import pytest
from core_helpers import Constant, scenario

from navsim.episode import Episode, run_episode
from navsim.errors import SpecError
from navsim.specs import DiscObstacle, Patrol


def _with(*obstacles: DiscObstacle):  # type: ignore[no-untyped-def]
    return dataclasses.replace(scenario(name="built"), obstacles=obstacles)


def _error(spec) -> str:  # type: ignore[no-untyped-def]
    with pytest.raises(SpecError) as info:
        run_episode(spec, Constant(0.05, 0.0), seed=0)
    message = str(info.value)
    assert "\n" not in message and message.startswith("scenario built: ")
    return message


def test_an_obstacle_on_the_robot_at_the_start_is_one_line():
    message = _error(_with(DiscObstacle(x=0.01, y=0.0, radius=0.05, id="rock")))
    assert "obstacle 'rock' overlaps the robot at the start" in message


def test_a_patrol_of_zero_length_is_one_line():
    still = Patrol(((0.5, 0.5),), 0.1)
    message = _error(_with(DiscObstacle(x=0.5, y=0.5, radius=0.02, id="p", motion=still)))
    assert "obstacles[0].motion: the patrol has zero length" in message


def test_the_gym_env_reports_it_at_reset():
    gym_env = pytest.importorskip("navsim.gym.env")
    env = gym_env.NavEnv(_with(DiscObstacle(x=0.0, y=0.0, radius=0.05, id="rock")))
    with pytest.raises(SpecError, match="overlaps the robot at the start"):
        env.reset(seed=0)


def test_a_valid_spec_runs_and_is_checked_once(monkeypatch):
    """Once per value: an equal copy (a harness worker unpickles one per episode) is known."""
    from navsim import scenario

    calls = []
    real = scenario.validate_scenario
    monkeypatch.setattr(scenario, "validate_scenario", lambda s: calls.append(s) or real(s))
    spec = _with(DiscObstacle(x=0.5125, y=0.0, radius=0.05, id="only-here"))
    for seed in (0, 1):
        Episode(spec, seed=seed)
    Episode(pickle.loads(pickle.dumps(spec)), seed=2)
    assert calls == [spec]
    scenario_file = Episode("empty", seed=0)  # names and files were checked when parsed
    assert scenario_file.scenario.name == "empty" and calls == [spec]
