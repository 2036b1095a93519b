"""The crowd driver's compiled arithmetic against its readable twins, bit for bit."""

import numpy as np
import pytest

from navsim.crowds._kernel import facing_kernel, world_velocity_kernel

driver = pytest.importorskip("navsim.crowds.driver")  # the twins live beside navground's calls

STILL = driver._STILL


def _cases(seed: int, n: int = 64) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(seed)
    vel = rng.normal(size=(n, 2)) * rng.choice([0.0, 1e-7, 1e-6, 1.0, 3.0], size=(n, 1))
    vel[:4] = [[0.0, 0.0], [-0.0, 0.0], [STILL, 0.0], [0.0, -STILL * 1.5]]  # at rest, edges
    to_target = rng.normal(size=(n, 2)) * 4.0
    to_target[5] = 0.0  # at its target and at rest
    rel = rng.normal(size=(n, 2)) * rng.choice([0.1, 1.0, 2.0], size=(n, 1))
    rel[6] = [-0.0, 0.0]
    top = rng.uniform(0.5, 1.5, size=n)
    return vel, to_target, rel, top


@pytest.mark.parametrize("seed", range(20))
def test_facing_kernel_is_the_twin_bitwise(seed):
    vel, to_target, _, _ = _cases(seed)
    twin = driver.facing(vel, to_target)
    assert facing_kernel(vel, to_target, STILL).tobytes() == twin.tobytes()
    strided = np.hstack((vel, vel))[:, :2]  # a view with a row stride, as states[:, 2:4]
    assert facing_kernel(strided, to_target, STILL).tobytes() == twin.tobytes()


@pytest.mark.parametrize("seed", range(20))
def test_world_velocity_kernel_is_rotation_then_clamp_bitwise(seed):
    vel, to_target, rel, top = _cases(seed)
    heading = driver.facing(vel, to_target)
    twin = driver.clamp_speed(driver.to_world(rel, heading), top)
    assert world_velocity_kernel(rel, heading, top).tobytes() == twin.tobytes()
    assert (np.hypot(*twin.T) <= top * (1 + 1e-15)).all()  # some rows were clamped
    assert (np.hypot(*twin.T) > top * (1 - 1e-12)).any()


def test_the_driver_gives_the_same_floats_compiled_and_on_its_twins():
    pytest.importorskip("navground.sim")
    from navsim.crowds.scene import CrowdAgent
    from navsim.specs.crowd import AgentMotion

    starts = [(-2.0, 0.1), (2.0, -0.1), (0.1, -2.0), (-0.1, 2.0)]
    agents = [
        CrowdAgent(f"a{i}", x, y, 0.3, AgentMotion(goal=(-x, -y)))
        for i, (x, y) in enumerate(starts)
    ]
    out = []
    for compiled in (True, False):
        d = driver.CrowdDriver(
            agents, np.zeros((0, 3)), np.zeros((0, 4)), 0.3, 0, compiled=compiled
        )
        s = np.array([[x, y, 0.0, 0.0] for x, y in starts])
        robot, vs = np.array([0.0, -5.0, 1.5, 0.0, 0.0]), []
        for k in range(40):
            s[:, 2:] = d.update(0.1 * k, s, robot)
            s[:, :2] += 0.1 * s[:, 2:]
            vs.append(s.copy())
        out.append(np.array(vs))
    assert out[0].tobytes() == out[1].tobytes()
