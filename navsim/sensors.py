"""Sensors: the range sensor (a culled ray sweep) and the optional disc detector.

The world keeps every obstacle outline as plain arrays (:class:`SceneGeometry`): circles
(centre, radius) and line segments (polygon edges, one-sided like pymunk's polygon queries,
and walls). A scan culls shapes by distance, restricts each circle to the rays inside its
angular extent, and intersects those (ray, shape) pairs analytically. The production sweep
(:func:`cast_rays`) is compiled (:mod:`navsim._raykernel`); :func:`cast_rays_numpy` is its
readable twin, bitwise equal. The result equals pymunk's ``segment_query_first`` per ray
(tests check 1e-9 m on random scenes), ~10x cheaper than the per-ray Python calls. The
robot's own shape is never in the arrays, so the sensor never sees the robot.
"""

from __future__ import annotations

import math

import numpy as np

from navsim.control import DetectedDisc, RangeScan, frozen_instance
from navsim.geometry import Pose
from navsim.raysweep import _sweep_mode, cast_rays_numpy
from navsim.scangrid import build_grid
from navsim.specs import DiscDetectorSpec, SensorSpec

__all__ = ["DiscDetector", "RangeSensor", "SceneGeometry", "cast_rays", "cast_rays_numpy"]


class SceneGeometry:
    """Obstacle outlines as arrays, refreshed for moving bodies before each scan.

    Circles: ``cx, cy, cr`` and ``circle_ids``. Segments: ``ax, ay, bx, by``, an outward
    normal ``nx, ny`` and ``one_sided`` (True for polygon edges: a ray only hits an edge it
    enters, as in Chipmunk).
    """

    def __init__(self) -> None:
        self._circles: list[tuple[str, float, float, float, int | None]] = []
        self._polys: list[tuple[str, np.ndarray, int | None]] = []  # local verts, state row
        self._walls: list[tuple[str, float, float, float, float]] = []
        self.circles = np.zeros((3, 0))
        self.segments = np.zeros((7, 0))
        self.cx = self.cy = self.cr = np.zeros(0)
        self.circle_ids: list[str] = []
        self._moving_circles = np.zeros(0, dtype=np.intp)  # indices into the circles
        self._circle_rows = np.zeros(0, dtype=np.intp)  # their bodies' rows in the state
        self._moving_polys: list[tuple[slice, np.ndarray, int]] = []
        self.box = self.index = self.seen = np.zeros(0)  # the culling grid: built by freeze()

    def add_circle(self, oid: str, x: float, y: float, r: float, row: int | None) -> None:
        """A circle at (x, y) [m] of radius ``r``.

        ``row``: its body's row in the state given to :meth:`refresh` when it moves, None
        when it is static.
        """
        self._circles.append((oid, x, y, r, row))

    def add_polygon(self, oid: str, vertices: np.ndarray, row: int | None) -> None:
        """A convex polygon, CCW.

        Vertices in the world frame when static (``row`` None), else in the body frame, with
        ``row`` its body's row in the state given to :meth:`refresh`.
        """
        self._polys.append((oid, np.asarray(vertices, dtype=float), row))

    def add_wall(self, oid: str, ax: float, ay: float, bx: float, by: float) -> None:
        """A two-sided line segment."""
        self._walls.append((oid, ax, ay, bx, by))

    def freeze(self) -> None:
        """Build the arrays once all shapes are added."""
        c = self._circles
        self.circle_ids = [t[0] for t in c]
        # Packed (rows, n) arrays for the compiled sweep; the named attributes are row views.
        self.circles = np.array(
            [[t[1] for t in c], [t[2] for t in c], [t[3] for t in c]], dtype=float
        ).reshape(3, len(c))
        self.cx, self.cy, self.cr = self.circles[0], self.circles[1], self.circles[2]
        moving = [(i, t[4]) for i, t in enumerate(c) if t[4] is not None]
        self._moving_circles = np.array([i for i, _ in moving], dtype=np.intp)
        self._circle_rows = np.array([row for _, row in moving], dtype=np.intp)
        seg_a, seg_b, normals, one_sided = [], [], [], []
        self._moving_polys = []
        for _oid, verts, row in self._polys:
            start = len(seg_a)
            a, b, n = _edges(verts)  # a moving polygon's edges are set by refresh()
            seg_a += list(a)
            seg_b += list(b)
            normals += list(n)
            one_sided += [True] * len(a)
            if row is not None:
                self._moving_polys.append((slice(start, start + len(a)), verts, row))
        for _oid, ax, ay, bx, by in self._walls:
            seg_a.append((ax, ay))
            seg_b.append((bx, by))
            dx, dy = bx - ax, by - ay
            L = math.hypot(dx, dy)
            normals.append((dy / L, -dx / L))
            one_sided.append(False)
        m = len(seg_a)
        sa = np.array(seg_a, dtype=float).reshape(m, 2)
        sb = np.array(seg_b, dtype=float).reshape(m, 2)
        sn = np.array(normals, dtype=float).reshape(m, 2)
        self.one_sided = np.array(one_sided, dtype=bool)
        self.segments = np.ascontiguousarray(
            np.vstack((sa.T, sb.T, sn.T, self.one_sided[None, :].astype(float)))
        )
        self.ax, self.ay, self.bx, self.by = (
            self.segments[0],
            self.segments[1],
            self.segments[2],
            self.segments[3],
        )
        self.nx, self.ny = self.segments[4], self.segments[5]
        moving_c = np.zeros(len(c), dtype=bool)
        moving_c[self._moving_circles] = True
        moving_s = np.zeros(m, dtype=bool)
        for sl, _, _ in self._moving_polys:
            moving_s[sl] = True
        self.box, self.index = build_grid(self.circles, moving_c, self.segments, moving_s)
        self.seen = np.zeros(len(c) + m + 1, dtype=np.int64)  # the kernel's visit stamps

    def refresh(self, state: np.ndarray) -> None:
        """Put the moving shapes where their bodies are: ``state[row]`` = (x, y, angle, ...).

        (:func:`navsim._physkernel.read_bodies` does the circles' part while it reads them.)
        """
        if len(self._moving_circles):
            rows = state[self._circle_rows]
            self.cx[self._moving_circles] = rows[:, 0]
            self.cy[self._moving_circles] = rows[:, 1]
        self.refresh_polygons(state)

    @property
    def has_moving_polygons(self) -> bool:
        """True when a moving box or polygon is in the scene."""
        return bool(self._moving_polys)

    def refresh_polygons(self, state: np.ndarray) -> None:
        """The moving polygons' part of :meth:`refresh`."""
        for sl, verts, row in self._moving_polys:
            x, y, angle = state[row, :3].tolist()
            a, b, n = _edges(_to_world(verts, x, y, angle))
            self.ax[sl], self.ay[sl] = a[:, 0], a[:, 1]
            self.bx[sl], self.by[sl] = b[:, 0], b[:, 1]
            self.nx[sl], self.ny[sl] = n[:, 0], n[:, 1]


def _to_world(verts: np.ndarray, x: float, y: float, a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.column_stack(
        (x + c * verts[:, 0] - s * verts[:, 1], y + s * verts[:, 0] + c * verts[:, 1])
    )


def _edges(world: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    a = world
    b = np.roll(world, -1, axis=0)
    d = b - a
    L = np.hypot(d[:, 0], d[:, 1])
    n = np.column_stack((d[:, 1] / L, -d[:, 0] / L))  # outward for CCW polygons
    return a, b, n


_KERNEL: list = []


def _kernel():  # type: ignore[no-untyped-def]
    """The compiled sweep, imported (and compiled or loaded from cache) on first use."""
    if not _KERNEL:
        from navsim._raykernel import cast_kernel

        _KERNEL.append(cast_kernel)
    return _KERNEL[0]


def cast_rays(
    geom: SceneGeometry,
    ox: float,
    oy: float,
    heading: float,
    rel_angles: np.ndarray,
    max_range: float,
    uniform: tuple[float, float, bool] | None = None,
) -> np.ndarray:
    """Distances [m] along rays from (ox, oy) at ``heading + rel_angles``; ``max_range`` if none.

    The compiled production path (:func:`navsim._raykernel.cast_kernel`);
    :func:`navsim.raysweep.cast_rays_numpy` is its twin, with the same arguments and
    bitwise-equal results.
    """
    out = np.empty(len(rel_angles))
    a0, step, mode = _sweep_mode(uniform)
    g = geom
    _kernel()(ox, oy, heading, rel_angles, max_range, a0, step, mode, g.circles, g.segments,
              g.box, g.index, g.seen, out)  # fmt: skip
    return out


class RangeSensor:
    """The lidar of a scenario: rays from its mount point, noise from its own stream."""

    def __init__(self, spec: SensorSpec, rng: np.random.Generator) -> None:
        self.spec = spec
        self.rng = rng
        self.angles = spec.angles()
        self._fields = (spec.max_range, spec.min_range, spec.offset)  # the scans' constants
        self.angles.flags.writeable = False
        full = abs(spec.fov - 2 * math.pi) < 1e-9
        step = (
            (2 * math.pi / spec.beams)
            if full
            else (spec.fov / (spec.beams - 1) if spec.beams > 1 else 1.0)
        )
        self.uniform = (float(self.angles[0]), step, full) if spec.beams > 1 else None
        self._kernel_args = _sweep_mode(self.uniform)
        self.last_min = math.nan  # [m] the shortest reading of the last scan
        a0, step, mode = self._kernel_args
        ox, oy = spec.offset
        # navsim._physkernel.advance_read_scan's sensor row (a scan without noise, compiled)
        self.kernel_row = np.array([spec.max_range, spec.min_range, ox, oy, a0, step, mode])
        self.compiled_scan = spec.noise_std == 0.0

    def origin(self, pose: Pose) -> tuple[float, float]:
        """World position of the mount point."""
        ox, oy = self.spec.offset
        if ox == 0.0 and oy == 0.0:
            return pose.x, pose.y
        return pose.to_world(ox, oy)

    def scan(self, geom: SceneGeometry, pose: Pose) -> RangeScan:
        """Measure one scan at ``pose`` (geometry must be refreshed)."""
        s = self.spec
        ox, oy = s.offset
        if ox != 0.0 or oy != 0.0:
            ox, oy = pose.to_world(ox, oy)
        else:
            ox, oy = pose.x, pose.y
        r = np.empty(len(self.angles))
        a0, step, mode = self._kernel_args
        g = geom
        shortest = _kernel()(ox, oy, pose.theta, self.angles, s.max_range, a0, step, mode,
                             g.circles, g.segments, g.box, g.index, g.seen, r)  # fmt: skip
        if s.noise_std > 0.0:
            noise = self.rng.normal(0.0, s.noise_std, len(r))  # drawn every scan: stable stream
            hit = r < s.max_range
            r = np.where(hit, np.clip(r + noise, 0.0, s.max_range), r)
            shortest = float(r.min())
        if s.min_range > 0.0:
            r = np.maximum(r, s.min_range)
            shortest = max(shortest, s.min_range)  # the clip is monotone: min commutes
        return self.reading(r, shortest)

    def reading(self, ranges: np.ndarray, shortest: float) -> RangeScan:
        """The scan of ``ranges`` [m] (made read-only), whose shortest reading is ``shortest``."""
        self.last_min = shortest
        if ranges.flags.writeable:  # (a read-only view of the recorder's scans already is)
            ranges.setflags(write=False)
        max_range, min_range, origin = self._fields
        return frozen_instance(RangeScan, {  # RangeScan(...), built in one step
            "angles": self.angles, "ranges": ranges, "max_range": max_range,
            "min_range": min_range, "origin": origin,
        })  # fmt: skip


class DiscDetector:
    """Reports every circular obstacle whose boundary lies within ``range`` of the robot centre."""

    def __init__(self, spec: DiscDetectorSpec, default_range: float) -> None:
        self.range = spec.range if spec.range is not None else default_range

    def detect(
        self, geom: SceneGeometry, pose: Pose, velocities: dict[str, tuple[float, float]]
    ) -> tuple[DetectedDisc, ...]:
        """The detected discs, in scene order."""
        if not len(geom.cx):
            return ()
        d = np.hypot(geom.cx - pose.x, geom.cy - pose.y) - geom.cr
        out = []
        for i in np.flatnonzero(d <= self.range):
            oid = geom.circle_ids[i]
            vx, vy = velocities.get(oid, (0.0, 0.0))
            out.append(
                DetectedDisc(oid, float(geom.cx[i]), float(geom.cy[i]), float(geom.cr[i]), vx, vy)
            )
        return tuple(out)
