"""navsim._pymunk and the compiled stepping: each equals pymunk's public API, bitwise.

The private binding's getters, setters, step and arbiter helpers against pymunk's public
properties; :meth:`World.advance` (:mod:`navsim._physkernel`) against its Python twin
:meth:`World.step_physics` and against pymunk's public ``Space.step``, on a scene with every
kind of moving obstacle and contacts.
"""

from __future__ import annotations

import math

import numpy as np
import pymunk
import pytest

from navsim import _pymunk as pm


def _space_with_a_moving_box() -> tuple[pymunk.Space, pymunk.Body]:
    space = pymunk.Space()
    body = pymunk.Body(2.0, pymunk.moment_for_box(2.0, (0.3, 0.2)))
    body.position = (0.1, -0.2)
    body.angle = 0.7
    body.velocity = (0.3, -0.1)
    body.angular_velocity = 1.3
    wall = pymunk.Segment(space.static_body, (-1.0, 0.5), (1.0, 0.5), 0.0)
    space.add(body, pymunk.Poly.create_box(body, (0.3, 0.2)), wall)
    return space, body


def test_the_fast_path_is_on_for_pymunk_7():
    assert pm.FAST == pymunk.version.startswith("7.")


@pytest.mark.parametrize("name", ["angle", "angular_velocity", "position", "velocity"])
def test_getters_equal_the_public_properties(name):
    _, body = _space_with_a_moving_box()
    got = pm.PRIVATE[name](pm.PRIVATE["handle"](body))
    want = pm.PUBLIC[name](pm.PUBLIC["handle"](body))
    if name in ("position", "velocity"):
        assert (got.x, got.y) == (want.x, want.y)
    else:
        assert got == want


def test_setters_and_step_equal_the_public_api():
    runs = []
    for api in (pm.PRIVATE, pm.PUBLIC):
        space, body = _space_with_a_moving_box()
        space.step(0.01)  # the first step through the public API, as the world does
        h = api["handle"](body)
        for k in range(200):
            api["set_velocity"](h, (0.5, 0.4 + 0.001 * k))
            api["set_angular_velocity"](h, -0.8)
            api["step"](space, 0.01)
        runs.append((body.position.x, body.position.y, body.angle, body.velocity.x))
    assert runs[0] == runs[1]  # bitwise: the same floats


# --------------------------------------------------------------------------- compiled stepping
MOVERS = [
    {"type": "disc", "id": "pusher", "x": -0.07, "y": 0.0, "radius": 0.02,
     "motion": {"type": "constant", "velocity": [0.05, 0.0]}},
    {"type": "disc", "id": "sinus", "x": 0.0, "y": 0.08, "radius": 0.015,
     "motion": {"type": "sinusoid", "amplitude": 0.03, "period": 1.7, "direction_deg": 20}},
    {"type": "box", "id": "bouncer", "x": 0.1, "y": -0.1, "length": 0.03, "width": 0.02,
     "angle_deg": 30, "motion": {"type": "bounce", "velocity": [0.08, 0.05],
                                 "region": [0.0, -0.2, 0.2, 0.0]}},
    {"type": "disc", "id": "patrol", "x": 0.15, "y": 0.1, "radius": 0.02,
     "motion": {"type": "patrol", "waypoints": [[0.2, 0.1], [0.2, 0.15]], "speed": 0.04,
                "mode": "pingpong"}},
    {"type": "disc", "id": "pushed", "x": 0.07, "y": 0.0, "radius": 0.02,
     "dynamic": {"mass": 0.02, "friction": 0.4}},
    {"type": "disc", "id": "dragged", "x": -0.1, "y": -0.1, "radius": 0.02,
     "dynamic": {"mass": 0.05}, "motion": {"type": "constant", "velocity": [0.02, 0.03]}},
]  # fmt: skip


def _world():  # type: ignore[no-untyped-def]
    from core_helpers import scenario

    from navsim.world import World

    spec = scenario(sensor=None, obstacles=MOVERS, limits={"max_time": 5.0, "stuck_time": None})
    return World.build(spec)


def _snapshot(world) -> tuple:  # type: ignore[no-untyped-def]
    """Every body's state (public properties), the laws' next positions, the contacts."""
    bodies = [(b.position.x, b.position.y, b.angle, b.velocity.x, b.velocity.y,
               b.angular_velocity) for b in world.space.bodies]  # fmt: skip
    return bodies, world._next_pos.tolist(), repr(world.all_contacts()), world.steps


@pytest.mark.parametrize("periods", [1, 40])
def test_advance_equals_python_steps(periods):
    """The compiled control period equals its Python twin and pymunk's public Space.step."""
    compiled, twin, public = _world(), _world(), _world()
    public.fast_step = False
    rng = np.random.default_rng(1)
    for _ in range(periods):
        v, w = float(rng.uniform(0.0, 0.08)), float(rng.uniform(-2.0, 2.0))
        compiled.advance(v, w, 5)
        for _ in range(5):
            twin.step_physics(v, w)
        public.advance(v, w, 5)
    assert _snapshot(compiled) == _snapshot(twin) == _snapshot(public)
    if periods > 1:
        assert compiled.all_contacts(), "the scene is meant to have contacts"


def test_a_static_world_advances_compiled_from_its_first_period():
    # a world without moving obstacles builds its compiled arrays on first use, which may be
    # advance() itself (it once failed there, with no compiled period pair yet)
    from core_helpers import scenario

    from navsim.world import World

    statics = [{"type": "disc", "id": "d", "x": 0.1, "y": 0.0, "radius": 0.02}]
    spec = scenario(obstacles=statics, limits={"max_time": 5.0, "stuck_time": None})
    compiled, public = World.build(spec), World.build(spec)
    public.fast_step = False
    compiled.advance(0.05, 0.5, 5)
    public.advance(0.05, 0.5, 5)
    assert _snapshot(compiled) == _snapshot(public)
    assert compiled._compiled_world is not None  # the steps after the first were compiled


def test_read_state_equals_the_public_properties():
    world = _world()
    world.advance(0.05, 1.0, 23)
    state = world.read_state()
    bodies = [world.robot.body] + [m.body for m in world.movers]
    for row, body in zip(state.tolist(), bodies, strict=True):
        p, v = body.position, body.velocity
        assert row == [p.x, p.y, body.angle, v.x, v.y, body.angular_velocity]


def test_the_arbiter_helpers_equal_the_public_arbiter():
    space, body = _space_with_a_moving_box()
    body.velocity = (0.0, 2.0)
    seen = []

    def post_solve(arb: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        seen.append(
            (
                pm.PRIVATE["impulse_and_distances"](arb),
                pm.PUBLIC["impulse_and_distances"](arb),
                pm.PRIVATE["arbiter_key"](arb) == pm.PRIVATE["arbiter_key"](arb),
            )
        )

    space.on_collision(post_solve=post_solve)
    for _ in range(60):
        space.step(0.01)
    assert seen, "the box is meant to hit the wall"
    assert all(private == public and same for private, public, same in seen)


@pytest.mark.parametrize("sensor", [{}, {"profile": "jackal", "max_range": 0.3}])
def test_the_compiled_scan_equals_the_python_scan(sensor):
    """The scan measured at the end of a compiled period equals RangeSensor.scan afterwards
    (the Khepera's 72 rays, and a Jackal-like fan with a mount offset and a minimum range)."""
    from core_helpers import scenario

    from navsim.world import World

    discs = [ob for ob in MOVERS if ob["type"] == "disc"]  # a moving box: the scan in Python
    walls = [{"type": "wall", "start": [-0.2, 0.15], "end": [0.3, 0.15]},
             {"type": "box", "x": 0.0, "y": -0.12, "length": 0.05, "width": 0.03}]  # fmt: skip
    limits = {"max_time": 5.0, "stuck_time": None}
    spec = scenario(sensor=sensor, obstacles=discs + walls, limits=limits)
    compiled, twin = World.build(spec), World.build(spec)
    for k in range(30):
        v, w = 0.04, 1.5 * math.sin(k)
        compiled.advance(v, w, 5)
        for _ in range(5):
            twin.step_physics(v, w)
        a, b = compiled.observe(), twin.observe()
        assert compiled.compiled().beams and a.pose == b.pose
        assert np.array_equal(a.scan.ranges, b.scan.ranges)
        assert compiled.sensor.last_min == twin.sensor.last_min == a.scan.ranges.min()
