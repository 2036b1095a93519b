"""The compiled ray sweep and its readable twin give bitwise-equal distances.

``cast_rays`` (numba, :mod:`navsim._raykernel`) against ``cast_rays_numpy`` (the twin in
:mod:`navsim.sensors`), compared with ``np.array_equal``, never approximately, on random
scenes seen by both sensor profiles (the Khepera's 72 rays over 360 deg at the robot centre,
the Jackal's 720 beams over 270 deg from 0.055 m ahead) and on the edge cases: no obstacles,
rays grazing circles, rays parallel to segments, one-sided polygon edges seen from inside,
obstacles behind the origin, and circles at the seam of a partial field of view.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from navsim.geometry import Pose
from navsim.sensors import RangeSensor, SceneGeometry, cast_rays, cast_rays_numpy
from navsim.specs import SENSOR_PROFILES, SensorSpec

SENSORS = {
    name: RangeSensor(SensorSpec(**SENSOR_PROFILES[name]), np.random.default_rng(0))
    for name in ("khepera", "jackal")
}
SCALE = {"khepera": 0.1, "jackal": 8.0}  # [m] size of the scenes: about one sensor range
# beam counts that are no multiple of the kernel's block of 8 rays, over the full circle (the
# window wraps past the last ray) and over part of it (the crowd scenarios' 180 rays, ...)
ODD = {
    f"{beams} over {fov}": RangeSensor(
        SensorSpec(beams=beams, fov=fov, max_range=6.0), np.random.default_rng(0)
    )
    for beams, fov in ((180, 2 * math.pi), (100, 2 * math.pi), (37, 2 * math.pi), (45, 3.0))
}
EXAMPLES = 150


def sweeps(geom: SceneGeometry, sensor: RangeSensor, pose: Pose) -> list[tuple[np.ndarray, ...]]:
    """(kernel, twin) distances for the sensor's own rays, without the angular windows, and
    for an uneven fan of rays (which always tests every ray)."""
    ox, oy = sensor.origin(pose)
    rng = np.random.default_rng(abs(hash((ox, oy))) % 2**32)
    uneven = np.sort(rng.uniform(-math.pi, math.pi, 17))
    r = sensor.spec.max_range
    out = []
    for angles, uniform in (
        (sensor.angles, sensor.uniform),
        (sensor.angles, None),
        (uneven, None),
    ):
        args = (geom, ox, oy, pose.theta, angles, r, uniform)
        out.append((cast_rays(*args), cast_rays_numpy(*args)))
    return out


def assert_twins_equal(geom: SceneGeometry, sensor: RangeSensor, pose: Pose) -> None:
    for kernel, twin in sweeps(geom, sensor, pose):
        assert np.array_equal(kernel, twin), np.flatnonzero(kernel != twin)


def box(x: float, y: float, length: float, width: float, angle: float) -> np.ndarray:
    """Counter-clockwise corners of a rectangle [m]."""
    c, s = math.cos(angle), math.sin(angle)
    hl, hw = 0.5 * length, 0.5 * width
    local = [(-hl, -hw), (hl, -hw), (hl, hw), (-hl, hw)]
    return np.array([(x + c * u - s * v, y + s * u + c * v) for u, v in local])


unit = st.floats(-1.0, 1.0, allow_nan=False)
size = st.floats(0.01, 0.5, allow_nan=False)
heading = st.one_of(
    st.sampled_from([0.0, math.pi / 2, -math.pi / 2, math.pi, -math.pi]),
    st.floats(-math.pi, math.pi, allow_nan=False),
)
circle = st.tuples(unit, unit, size)
rect = st.tuples(unit, unit, size, size, st.floats(0.0, math.pi, allow_nan=False))
wall = st.tuples(unit, unit, unit, unit).filter(
    lambda w: math.hypot(w[2] - w[0], w[3] - w[1]) > 1e-3
)
axis_wall = st.tuples(unit, unit, size, st.booleans())  # horizontal or vertical: exact parallels


@st.composite
def scenes(draw: st.DrawFn, scale: float) -> list[tuple]:
    """Circles, boxes and walls within +-scale of the origin (sizes up to scale / 2)."""
    shapes: list[tuple] = []
    for x, y, r in draw(st.lists(circle, max_size=12)):
        shapes.append(("circle", scale * x, scale * y, scale * r))
    for x, y, length, width, a in draw(st.lists(rect, max_size=4)):
        shapes.append(("polygon", box(scale * x, scale * y, scale * length, scale * width, a)))
    for ax, ay, bx, by in draw(st.lists(wall, max_size=4)):
        shapes.append(("wall", scale * ax, scale * ay, scale * bx, scale * by))
    for x, y, length, vertical in draw(st.lists(axis_wall, max_size=2)):
        x, y, length = scale * x, scale * y, scale * length
        shapes.append(("wall", x, y, *((x, y + length) if vertical else (x + length, y))))
    return shapes


def geometry(shapes: list[tuple]) -> SceneGeometry:
    """The scene arrays of static shapes."""
    g = SceneGeometry()
    for i, (kind, *args) in enumerate(shapes):
        getattr(g, f"add_{kind}")(f"{kind}{i}", *args, *([None] if kind != "wall" else []))
    g.freeze()
    return g


def pose_near(data: st.DataObject, scale: float) -> Pose:
    return Pose(data.draw(unit) * scale, data.draw(unit) * scale, data.draw(heading))


@settings(max_examples=EXAMPLES, deadline=None)
@given(profile=st.sampled_from(sorted(SENSORS)), data=st.data())
def test_random_scenes(profile: str, data: st.DataObject) -> None:
    scale = SCALE[profile]
    geom = geometry(data.draw(scenes(scale)))
    assert_twins_equal(geom, SENSORS[profile], pose_near(data, scale))


@settings(max_examples=80, deadline=None)
@given(
    profile=st.sampled_from(sorted(SENSORS) + sorted(ODD)),
    count=st.sampled_from([3, 30, 250]),
    walls=st.booleans(),
    data=st.data(),
)
def test_sparse_and_dense_scenes(
    profile: str, count: int, walls: bool, data: st.DataObject
) -> None:
    # the kernel computes the rays' directions lazily when it looks at fewer than one circle
    # per 4 rays, else all first (navsim._raykernel._LAZY): 3, 30 and 250 circles in reach
    # put the 72 and the 720 rays on both sides of the rule; a wall in reach makes the scan
    # eager; odd beam counts end on a partial block
    sensor = SENSORS.get(profile) or ODD[profile]
    scale = SCALE.get(profile, 6.0)
    rng = np.random.default_rng(data.draw(st.integers(0, 2**32 - 1)))
    xy = rng.uniform(-scale, scale, (count, 2))
    radii = rng.uniform(0.005, 0.05, count) * scale
    shapes: list[tuple] = [("circle", x, y, r) for (x, y), r in zip(xy, radii, strict=True)]
    if walls:
        shapes += [("wall", -scale, -0.5 * scale, scale, -0.4 * scale)]
    assert_twins_equal(geometry(shapes), sensor, pose_near(data, 0.5 * scale))


@pytest.mark.parametrize("profile", sorted(ODD))
@pytest.mark.parametrize("heading", [0.0, 1.0, -2.5])
def test_a_circle_on_the_seam_of_an_odd_number_of_rays(profile: str, heading: float) -> None:
    # the window of a circle behind the robot wraps from the last ray to the first; with a
    # beam count no multiple of 8 the last block of directions is partial, and the first
    # rays after the seam must still be computed (a lazy scan once skipped them)
    sensor = ODD[profile]
    first, last = sensor.angles[0], sensor.angles[-1]
    seam = heading + 0.5 * (first + last + (2 * math.pi if sensor.spec.fov > 6.28 else 0.0))
    geom = geometry([("circle", math.cos(seam), math.sin(seam), 0.2)])
    pose = Pose(0.0, 0.0, heading)
    assert_twins_equal(geom, sensor, pose)
    ranges = cast_rays(geom, 0.0, 0.0, heading, sensor.angles, 6.0, sensor.uniform)
    if sensor.spec.fov > 6.28:  # the rays either side of the seam see the circle
        assert ranges[0] < 1.0 and ranges[-1] < 1.0


@settings(max_examples=20, deadline=None)
@given(profile=st.sampled_from(sorted(SENSORS)), data=st.data())
def test_no_obstacles_reads_max_range_everywhere(profile: str, data: st.DataObject) -> None:
    geom = SceneGeometry()
    geom.freeze()
    sensor = SENSORS[profile]
    for kernel, twin in sweeps(geom, sensor, pose_near(data, SCALE[profile])):
        assert np.array_equal(kernel, twin)
        assert np.all(kernel == sensor.spec.max_range)


@settings(max_examples=EXAMPLES, deadline=None)
@given(profile=st.sampled_from(sorted(SENSORS)), data=st.data())
def test_rays_grazing_circles(profile: str, data: st.DataObject) -> None:
    """Circles tangent to chosen rays (up to rounding), at a fraction of the range."""
    sensor, scale = SENSORS[profile], SCALE[profile]
    pose = pose_near(data, scale)
    ox, oy = sensor.origin(pose)
    geom = SceneGeometry()
    for i in range(data.draw(st.integers(1, 6))):
        k = data.draw(st.integers(0, len(sensor.angles) - 1))
        a = pose.theta + sensor.angles[k]
        t = data.draw(st.floats(0.05, 0.95)) * sensor.spec.max_range
        r = data.draw(st.floats(0.01, 0.3)) * scale
        side = data.draw(st.sampled_from([-1.0, 1.0]))
        nudge = data.draw(st.sampled_from([0.0, 1e-12, -1e-12, 1e-9, -1e-9]))
        d = side * r * (1.0 + nudge)
        cx = ox + t * math.cos(a) - d * math.sin(a)
        cy = oy + t * math.sin(a) + d * math.cos(a)
        geom.add_circle(f"g{i}", cx, cy, r, None)
    geom.freeze()
    assert_twins_equal(geom, sensor, pose)


@settings(max_examples=EXAMPLES, deadline=None)
@given(profile=st.sampled_from(sorted(SENSORS)), data=st.data())
def test_rays_parallel_to_segments(profile: str, data: st.DataObject) -> None:
    """Walls along chosen rays: collinear ones, offset ones, and the axis-aligned exact case."""
    sensor, scale = SENSORS[profile], SCALE[profile]
    pose = Pose(0.0, 0.0, data.draw(st.sampled_from([0.0, math.pi / 2, math.pi, -math.pi / 2])))
    ox, oy = sensor.origin(pose)
    geom = SceneGeometry()
    for i in range(data.draw(st.integers(1, 5))):
        k = data.draw(st.integers(0, len(sensor.angles) - 1))
        a = pose.theta + sensor.angles[k]
        c, s = math.cos(a), math.sin(a)
        t0 = data.draw(st.floats(-0.5, 0.9)) * sensor.spec.max_range
        length = data.draw(st.floats(0.01, 0.5)) * sensor.spec.max_range
        off = data.draw(st.sampled_from([0.0, 1e-12, 0.01])) * scale
        ax, ay = ox + t0 * c - off * s, oy + t0 * s + off * c
        geom.add_wall(f"w{i}", ax, ay, ax + length * c, ay + length * s)
    # The rays along the axes are exactly (1, 0), (0, 1), ...: an axis-aligned wall through
    # the origin has a zero determinant with them.
    geom.add_wall("x", ox + 0.1 * scale, oy, ox + 0.5 * scale, oy)
    geom.add_wall("y", ox, oy - 0.5 * scale, ox, oy - 0.1 * scale)
    geom.freeze()
    assert_twins_equal(geom, sensor, pose)


@settings(max_examples=EXAMPLES, deadline=None)
@given(profile=st.sampled_from(sorted(SENSORS)), data=st.data())
def test_one_sided_polygon_edges_seen_from_inside(profile: str, data: st.DataObject) -> None:
    """A box around the origin is invisible from inside (its edges are one-sided); the walls
    and the boxes outside are not."""
    sensor, scale = SENSORS[profile], SCALE[profile]
    pose = pose_near(data, 0.1 * scale)
    ox, oy = sensor.origin(pose)
    length, width = data.draw(size) * scale + 0.02 * scale, data.draw(size) * scale + 0.02 * scale
    around = ("polygon", box(ox, oy, length, width, data.draw(heading)))
    alone = geometry([around])
    assert_twins_equal(alone, sensor, pose)
    for kernel, _ in sweeps(alone, sensor, pose):
        assert np.all(kernel == sensor.spec.max_range)
    assert_twins_equal(geometry([*data.draw(scenes(scale)), around]), sensor, pose)


@settings(max_examples=EXAMPLES, deadline=None)
@given(profile=st.sampled_from(sorted(SENSORS)), data=st.data())
def test_obstacles_behind_and_at_the_seam_of_the_field_of_view(
    profile: str, data: st.DataObject
) -> None:
    """Circles behind the origin, and around the first and last rays (for the Jackal the
    window of a circle there wraps past 2 pi relative to the first ray)."""
    sensor, scale = SENSORS[profile], SCALE[profile]
    pose = pose_near(data, scale)
    ox, oy = sensor.origin(pose)
    a0, a1 = sensor.angles[0], sensor.angles[-1]
    geom = SceneGeometry()
    for i in range(data.draw(st.integers(1, 8))):
        rel = data.draw(
            st.one_of(
                st.floats(a0 - 0.2, a0 + 0.2),
                st.floats(a1 - 0.2, a1 + 0.2),
                st.floats(math.pi - 0.3, math.pi + 0.3),  # behind
            )
        )
        t = data.draw(st.floats(0.05, 1.2)) * sensor.spec.max_range
        r = data.draw(st.floats(0.01, 0.4)) * min(t, scale)
        a = pose.theta + rel
        geom.add_circle(f"s{i}", ox + t * math.cos(a), oy + t * math.sin(a), r, None)
    geom.add_wall("behind", ox - 0.2 * scale, oy - scale, ox - 0.2 * scale, oy + scale)
    geom.freeze()
    assert_twins_equal(geom, sensor, pose)


def test_the_twin_reads_the_analytic_distances() -> None:
    """A disc ahead and a wall to the left, seen by the Khepera's rays along the axes."""
    geom = SceneGeometry()
    geom.add_circle("d", 0.06, 0.01, 0.02, None)
    geom.add_wall("w", -1.0, 0.05, 1.0, 0.05)
    geom.freeze()
    sensor = SENSORS["khepera"]
    ranges = cast_rays_numpy(geom, 0.0, 0.0, 0.0, sensor.angles, 0.1, sensor.uniform)
    ahead = int(np.argmin(np.abs(sensor.angles)))
    left = int(np.argmin(np.abs(sensor.angles - math.pi / 2)))
    assert abs(ranges[ahead] - (0.06 - math.sqrt(0.02**2 - 0.01**2))) < 1e-15
    assert abs(ranges[left] - 0.05) < 1e-15
    down = int(np.argmin(np.abs(sensor.angles + math.pi / 2)))
    assert ranges[down] == 0.1  # nothing below the robot
