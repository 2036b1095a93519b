"""External movers: discs whose velocity a driver outside the world sets at its period.

An injected driver with an analytic answer (a constant velocity that changes at every
update) pins down the contract of ``navsim.world.World``: the driver is asked at t = 0 and
every period after, with the movers' and the robot's state; each velocity is held until
the next update, so a mover's path is the piecewise-linear closed form; the compiled and
the Python stepping agree bitwise; bad shapes and periods are one-line ``SpecError``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from core_helpers import scenario

from navsim.errors import SpecError
from navsim.specs import BoxObstacle, DiscObstacle
from navsim.specs.obstacles import ExternalMotion
from navsim.world import World

H = 0.01  # [s] the scenarios' physics step
START = ((0.3, 0.0), (-0.2, 0.25))  # [m] the two movers' start


@dataclasses.dataclass(frozen=True, kw_only=True)
class Walk(ExternalMotion):
    """A test motion: the velocities come from the test's driver."""


class StepDriver:
    """After its k-th update (k = 0, 1, ...) mover i moves at (0.01 (k + 1) (i + 1), 0.02 (-1)^k)."""

    def __init__(self, period: float) -> None:
        self.period = period
        self.calls: list[tuple[float, list, list]] = []

    @staticmethod
    def velocity(k: int, i: int) -> tuple[float, float]:
        return 0.01 * (k + 1) * (i + 1), 0.02 * (-1) ** k

    def update(
        self, t: float, states: np.ndarray, robot: np.ndarray, others: np.ndarray
    ) -> np.ndarray:
        k = len(self.calls)
        self.calls.append((t, states.tolist(), robot.tolist()))
        return np.array([self.velocity(k, i) for i in range(len(states))])


def _spec(period: float, dynamic: bool = False, **robot_start: float):  # type: ignore[no-untyped-def]
    movers = [
        DiscObstacle(x=x, y=y, radius=0.02, id=f"m{i}", motion=Walk(period=period, dynamic=dynamic))
        for i, (x, y) in enumerate(START)
    ]
    spec = scenario(sensor={"beams": 9, "fov_deg": 180, "max_range": 0.5}, **robot_start)
    return dataclasses.replace(spec, obstacles=(*spec.obstacles, *movers))


def _world(
    period: float, *, fast: bool = True, dynamic: bool = False, kind: type = StepDriver
) -> tuple[World, StepDriver]:
    driver = kind(period)
    world = World.build(_spec(period, dynamic), driver=driver)
    world.fast_step = fast
    return world, driver


def _segments(period_steps: int, updates: int) -> list[list[tuple[float, float]]]:
    """Each mover's position at each update, by the closed form p_u + v (t - t_u)."""
    out = []
    for i, (x, y) in enumerate(START):
        path = [(x, y)]
        for k in range(updates - 1):
            vx, vy = StepDriver.velocity(k, i)
            dt = (k + 1) * period_steps * H - k * period_steps * H  # as the world's clock
            x, y = x + vx * dt, y + vy * dt
            path.append((x, y))
        out.append(path)
    return out


@pytest.mark.parametrize("period_steps", [1, 3, 5, 7])
def test_the_driver_is_asked_every_period_and_positions_follow_its_velocities(period_steps):
    """Control periods of 5 physics steps, driver periods of 1, 3, 5 and 7 steps."""
    world, driver = _world(period_steps * H)
    for _ in range(12):
        world.advance(0.05, 0.3, 5)
    updates = 60 // period_steps + (60 % period_steps > 0)
    times = [t for t, _, _ in driver.calls]
    assert times == [k * period_steps * H for k in range(updates)]
    expected = _segments(period_steps, updates)
    for k, (_, states, robot) in enumerate(driver.calls):
        assert len(states) == 2 and len(robot) == 5
        for i, (x, y, vx, vy) in enumerate(states):
            assert (x, y) == pytest.approx(expected[i][k], abs=1e-12)
            held = StepDriver.velocity(k - 1, i) if k else (0.0, 0.0)
            assert (vx, vy) == pytest.approx(held, abs=1e-12)
    # at the end: the last update's segment, 60 steps in
    t_last, k_last = times[-1], len(times) - 1
    for i, (oid, x, y, _theta, vx, vy) in enumerate(world.mover_states()):
        ux, uy = StepDriver.velocity(k_last, i)
        px, py = expected[i][k_last]
        assert oid == f"m{i}"
        assert (x, y) == pytest.approx(
            (px + ux * (0.6 - t_last), py + uy * (0.6 - t_last)), abs=1e-12
        )
        assert (vx, vy) == pytest.approx((ux, uy), abs=1e-12)


def test_the_robot_is_given_as_x_y_wrapped_theta_vx_vy():
    world, driver = _world(5 * H)
    for _ in range(40):  # 2 s at 2 rad/s: the heading wraps
        world.advance(0.1, 2.0, 5)
    thetas = [robot[2] for _, _, robot in driver.calls]
    assert all(-math.pi <= a < math.pi for a in thetas) and min(thetas) < -1.0
    _, _, (x, y, theta, vx, vy) = driver.calls[-1]
    assert math.hypot(vx, vy) == pytest.approx(0.1, rel=0.05)  # the commanded speed
    assert (math.cos(theta), math.sin(theta)) == pytest.approx((vx / 0.1, vy / 0.1), abs=0.1)


class Toward(StepDriver):
    """The movers come toward the robot (at the origin) at 0.05 (i + 1) m/s, swaying in y."""

    @staticmethod
    def velocity(k: int, i: int) -> tuple[float, float]:
        return -0.05 * (i + 1) * (1 if START[i][0] > 0 else -1), 0.01 * (-1) ** k


@pytest.mark.parametrize("dynamic", [False, True])
def test_compiled_and_python_stepping_are_bitwise_equal(dynamic):
    """The robot drives into the first mover: contacts with a kinematic or pushable disc."""
    runs = []
    for fast in (True, False):
        world, driver = _world(3 * H, fast=fast, dynamic=dynamic, kind=Toward)
        for _ in range(40):  # they meet after about 1.7 s
            world.advance(0.1, 0.0, 5)
        bodies = [(b.position.x, b.position.y, b.velocity.x, b.velocity.y, b.angle)
                  for b in world.space.bodies]  # fmt: skip
        runs.append((driver.calls, bodies, repr(world.all_contacts()), world.observe().scan))
    assert runs[0][:3] == runs[1][:3]
    assert np.array_equal(runs[0][3].ranges, runs[1][3].ranges)
    assert runs[0][2] != "()"  # the robot met the mover


def test_a_dynamic_mover_weighs_density_times_area_and_is_pushed():
    world, _ = _world(5 * H, dynamic=True)
    body = world.movers[0].body
    assert body.body_type == body.DYNAMIC
    assert body.mass == pytest.approx(35.0 * math.pi * 0.02**2)
    kinematic, _ = _world(5 * H)
    assert kinematic.movers[0].body.body_type == body.KINEMATIC


def _one_line_error(spec, driver) -> str:  # type: ignore[no-untyped-def]
    with pytest.raises(SpecError) as info:
        World.build(spec, driver=driver)
    message = str(info.value)
    assert "\n" not in message
    return message


@pytest.mark.parametrize("period", [0.015, 0.0, -0.05, math.inf])
def test_a_period_that_is_no_positive_multiple_of_the_step_is_one_line(period):
    message = _one_line_error(_spec(period), StepDriver(period))
    assert "not a positive integer multiple of the physics step 0.01 s" in message


def test_a_driver_of_another_period_is_one_line():
    assert "differs" in _one_line_error(_spec(0.05), StepDriver(0.1))


def test_different_periods_are_one_line():
    spec = _spec(0.05)
    other = dataclasses.replace(spec.obstacles[-1], motion=Walk(period=0.1))
    spec = dataclasses.replace(spec, obstacles=(*spec.obstacles[:-1], other))
    assert "the same period" in _one_line_error(spec, StepDriver(0.05))


def test_a_box_with_an_external_motion_is_one_line():
    box = BoxObstacle(x=0.5, y=0.5, length=0.1, width=0.05, id="b", motion=Walk(period=0.05))
    spec = dataclasses.replace(_spec(0.05), obstacles=(box,))
    assert "obstacle 'b': an external motion needs a disc, not a box" in _one_line_error(
        spec, StepDriver(0.05)
    )


def test_a_driver_returning_the_wrong_shape_is_one_line():
    class Wrong(StepDriver):
        def update(self, t, states, robot, others):  # type: ignore[no-untyped-def]
            return np.zeros((len(states), 3))

    with pytest.raises(ValueError, match=r"expected \(2, 2\) finite values"):
        World.build(_spec(0.05), driver=Wrong(0.05))


def test_hold_all_gives_the_floats_of_one_hold_per_law():
    from navsim.motion import PARAMS, SegmentLaw, hold_all

    rng = np.random.default_rng(3)
    starts, vel, t = rng.normal(size=(5, 2)), rng.normal(size=(5, 2)), 0.37
    one = [SegmentLaw(0.0, 0.0, 0.0, 0.0, 0.0) for _ in range(5)]
    batch = [SegmentLaw(0.0, 0.0, 0.0, 0.0, 0.0) for _ in range(5)]
    for law, (x, y), (vx, vy) in zip(one, starts.tolist(), vel.tolist(), strict=True):
        law.hold(x, y, vx, vy, t)
    rows = np.zeros((5, PARAMS))
    rows[:, :2], rows[:, 2:4], rows[:, 4] = starts, vel, t
    hold_all(batch, rows)
    assert [b.params for b in batch] == [a.params for a in one]
    assert all(type(p) is float for b in batch for p in b.params)
    assert batch[2](1.0) == (
        starts[2, 0] + vel[2, 0] * (1.0 - t),
        starts[2, 1] + vel[2, 1] * (1.0 - t),
    )
