"""CrowdNav's random starts and goals: seeded, never overlapping, the layouts' geometry."""

import math

import numpy as np
import pytest

from navsim.crowds.placement import circle_crossing, square_crossing
from navsim.errors import SpecError

ROBOT = np.array([[0.0, -4.0, 0.3], [0.0, 4.0, 0.3]])  # its start and goal discs


def _surface_gaps(p, r):  # type: ignore[no-untyped-def]
    d = np.hypot(*(p[:, None] - p[None, :]).transpose(2, 0, 1)) + np.eye(len(p)) * 1e9
    return d.min() - 2 * r


@pytest.mark.parametrize("layout", ["circle", "square"])
def test_the_same_seed_gives_the_same_crowd_and_another_seed_another(layout):
    def draw(seed):  # type: ignore[no-untyped-def]
        rng = np.random.default_rng(seed)
        if layout == "circle":
            return circle_crossing(10, 0.3, 4.0, rng, jitter=1.0, gap=0.2, keep_clear=ROBOT)
        return square_crossing(10, 0.3, 10.0, rng, gap=0.2, keep_clear=ROBOT)

    (s0, g0), (s1, g1), (s2, _) = draw(0), draw(0), draw(1)
    assert s0.tobytes() == s1.tobytes() and g0.tobytes() == g1.tobytes()
    assert not np.array_equal(s0, s2)


@pytest.mark.parametrize("seed", range(5))
def test_starts_and_goals_never_overlap_each_other_or_the_robot(seed):
    rng = np.random.default_rng(seed)
    for starts, goals in (
        circle_crossing(20, 0.3, 4.0, rng, jitter=1.0, gap=0.2, keep_clear=ROBOT),
        square_crossing(20, 0.3, 10.0, rng, gap=0.2, keep_clear=ROBOT),
    ):
        assert starts.shape == goals.shape == (20, 2)
        assert _surface_gaps(starts, 0.3) >= 0.2 and _surface_gaps(goals, 0.3) >= 0.2
        for p in (starts, goals):
            to_robot = np.hypot(*(p[:, None] - ROBOT[None, :, :2]).transpose(2, 0, 1))
            assert (to_robot - 0.3 - ROBOT[:, 2] >= 0.2).all()


def test_circle_goals_are_the_antipodes_and_starts_lie_on_the_circle_within_the_jitter():
    starts, goals = circle_crossing(12, 0.3, 4.0, np.random.default_rng(3), jitter=0.6)
    assert (goals == -starts).all()
    r = np.hypot(*starts.T)
    assert (np.abs(r - 4.0) <= 0.3 * math.sqrt(2) + 1e-12).all()
    exact, _ = circle_crossing(12, 0.3, 4.0, np.random.default_rng(3), jitter=0.0)
    np.testing.assert_allclose(np.hypot(*exact.T), 4.0, rtol=0, atol=1e-12)


def test_square_agents_cross_to_the_other_half_inside_the_square():
    starts, goals = square_crossing(15, 0.3, 8.0, np.random.default_rng(4))
    assert (np.sign(starts[:, 0]) == -np.sign(goals[:, 0])).all()
    assert (np.abs(starts) <= 4.0).all() and (np.abs(goals) <= 4.0).all()


def test_a_crowd_that_cannot_fit_is_one_line():
    with pytest.raises(SpecError, match=r"agent \d+ of 30 found no free start") as err:
        circle_crossing(30, 0.3, 1.0, np.random.default_rng(0), gap=0.2, max_tries=50)
    assert "\n" not in str(err.value)
