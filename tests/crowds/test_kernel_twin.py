"""The crowd driver's compiled arithmetic against its readable twins, bit for bit."""

import numpy as np
import pytest

from navsim.crowds import Routes
from navsim.crowds._kernel import prepare_kernel, world_velocity_kernel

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


def _routes(rng: np.random.Generator, n: int) -> Routes:
    """Routes of 1-4 points, some looping, some points within the tolerance of each other."""
    routes = []
    for _ in range(n):
        pts = rng.normal(size=(int(rng.integers(1, 5)), 2)) * 2.0
        if len(pts) > 1 and rng.random() < 0.3:
            pts[1] = pts[0] + 0.05  # two points reached at once
        routes.append([tuple(p) for p in pts.tolist()])
    loops = (rng.random(n) < 0.5).tolist()
    return Routes(routes, loops, rng.uniform(0.05, 0.5, size=n).tolist())


@pytest.mark.parametrize("seed", range(20))
def test_prepare_kernel_is_routes_facing_and_the_float32_cast_bitwise(seed):
    rng = np.random.default_rng(seed)
    vel, _, _, _ = _cases(seed, 24)
    twin, kern = _routes(np.random.default_rng(seed), 24), _routes(np.random.default_rng(seed), 24)
    give, heading = np.zeros(24, dtype=bool), np.zeros(24)
    state32, twin32 = np.zeros((26, 4), np.float32), np.zeros((26, 4), np.float32)
    for _ in range(12):  # agents jump onto their route points, so targets move and loop
        pos = twin.current + rng.normal(size=(24, 2)) * rng.choice([0.01, 0.3, 3.0], (24, 1))
        states = np.hstack((pos, vel, vel))[:, :4]  # a view with a row stride, as the world's
        fresh = twin.changed
        targets = twin.targets(pos)
        expect_give = fresh | twin.changed
        count = prepare_kernel(
            states, kern.padded, kern.counts, kern.loop_flags, kern.tolerances,
            kern.index, kern.current, kern.changed, give, state32, heading, STILL,
        )  # fmt: skip
        np.copyto(twin32[:24], states)
        assert kern.current.tobytes() == targets.tobytes()
        assert kern.index.tolist() == twin.index.tolist()
        assert kern.changed.tolist() == twin.changed.tolist()
        assert give.tolist() == expect_give.tolist() and count == expect_give.sum()
        assert heading.tobytes() == driver.facing(vel, targets - pos).tobytes()
        assert state32.tobytes() == twin32.tobytes()
        vel = rng.normal(size=(24, 2)) * rng.choice([0.0, 1e-7, 1.0], size=(24, 1))
    assert twin.index.any()  # some agents moved along their routes


@pytest.mark.parametrize("seed", range(20))
def test_world_velocity_kernel_is_rotation_then_clamp_bitwise(seed):
    vel, to_target, rel, top = _cases(seed)
    heading = driver.facing(vel, to_target)
    twin = driver.clamp_speed(driver.to_world(rel, heading), top)
    assert world_velocity_kernel(rel, heading, top).tobytes() == twin.tobytes()
    rel32 = rel.astype(np.float32)  # navground's commands, widened exactly in the kernel
    twin32 = driver.clamp_speed(driver.to_world(rel32.astype(float), heading), top)
    assert world_velocity_kernel(rel32, heading, top).tobytes() == twin32.tobytes()
    assert (np.hypot(*twin.T) <= top * (1 + 1e-15)).all()  # some rows were clamped
    assert (np.hypot(*twin.T) > top * (1 - 1e-12)).any()


def test_the_driver_gives_the_same_floats_compiled_and_on_its_twins():
    """Looping routes (targets move), a visible robot and a mover walking through the crowd."""
    pytest.importorskip("navground.sim")
    from navsim.crowds.scene import CrowdAgent
    from navsim.specs.crowd import AgentMotion

    starts = [(-2.0, 0.1), (2.0, -0.1), (0.1, -2.0), (-0.1, 2.0)]
    agents = [
        CrowdAgent(f"a{i}", x, y, 0.3, AgentMotion(waypoints=((-x, -y), (x, y)), loop=True))
        for i, (x, y) in enumerate(starts)
    ]
    out = []
    for compiled in (True, False):
        d = driver.CrowdDriver(
            agents, np.zeros((0, 3)), np.zeros((0, 4)), 0.3, 0, np.array([0.4]), compiled
        )
        s = np.array([[x, y, 0.0, 0.0] for x, y in starts])
        robot, mover, vs = (
            np.array([0.0, -3.0, 1.5, 0.0, 0.3]),
            np.array([[3.0, 1.0, -0.4, 0.0]]),
            [],
        )
        for k in range(120):
            s[:, 2:] = d.update(0.1 * k, s, robot, mover)
            s[:, :2] += 0.1 * s[:, 2:]
            robot[:2] += 0.1 * robot[3:]
            mover[:, :2] += 0.1 * mover[:, 2:]
            vs.append(s.copy())
        out.append(np.array(vs))
        assert d.routes.index.any()  # the targets moved on
    assert out[0].tobytes() == out[1].tobytes()
