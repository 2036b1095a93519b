"""A scenario's obstacles as pymunk shapes and bodies, and in the scene geometry the sensors read.

Walls and obstacles that never move are shapes on the space's static body; a moving obstacle
is a kinematic body following its law, or a pushable dynamic body dragged by one
(:mod:`navsim.movers`). Every shape gets the obstacles' collision type and category, so the
robot's contact callbacks see it, and its id (``shape_ids``, read by the contact log).
"""

from __future__ import annotations

import math

import numpy as np
import pymunk

from navsim.motion import make_law
from navsim.movers import Mover, floor_friction, local_vertices, mover_body, pushable_dynamics
from navsim.sensors import SceneGeometry
from navsim.specs import (
    BoxObstacle,
    DiscObstacle,
    Obstacle,
    PolygonObstacle,
    WallObstacle,
    is_moving,
)
from navsim.specs.obstacles import ExternalMotion

CT_OBSTACLE = 2
CAT_OBSTACLE = 0b10


class Scene:
    """Adds obstacles to a space, its scene geometry, the shapes' ids and the movers' list.

    Args:
        space: the world's space.
        geometry: the scene geometry (the sensors' copy of the obstacles).
        shape_ids: shape -> obstacle id (filled).
        movers: the moving obstacles, in order (filled).
    """

    def __init__(
        self,
        space: pymunk.Space,
        geometry: SceneGeometry,
        shape_ids: dict[pymunk.Shape, str],
        movers: list[Mover],
    ) -> None:
        self.space, self.geometry, self.shape_ids, self.movers = space, geometry, shape_ids, movers

    def _add_static(self, shape: pymunk.Shape, oid: str) -> None:
        """A shape on the static body."""
        shape.collision_type = CT_OBSTACLE
        shape.filter = pymunk.ShapeFilter(categories=CAT_OBSTACLE)
        shape.friction = 0.5
        self.space.add(shape)
        self.shape_ids[shape] = oid

    def add(self, ob: Obstacle) -> None:
        """Add obstacle ``ob``: a wall, a fixed shape on the static body, or a mover."""
        if isinstance(ob, WallObstacle):
            self._add_wall(ob)
        elif not is_moving(ob):
            self._add_fixed(ob)
        else:
            self._add_mover(ob)

    def _add_wall(self, ob: WallObstacle) -> None:
        """A segment (thickness 0) or a thick wall as a rectangle, on the static body."""
        space, geom = self.space, self.geometry
        if ob.thickness == 0.0:
            self._add_static(pymunk.Segment(space.static_body, ob.start, ob.end, 0.0), ob.id)
            geom.add_wall(ob.id, *ob.start, *ob.end)
            return
        (ax, ay), (bx, by) = ob.start, ob.end
        L = math.hypot(bx - ax, by - ay)
        nx, ny = -(by - ay) / L * 0.5 * ob.thickness, (bx - ax) / L * 0.5 * ob.thickness
        verts = np.array(
            [(ax - nx, ay - ny), (bx - nx, by - ny), (bx + nx, by + ny), (ax + nx, ay + ny)]
        )
        self._add_static(
            pymunk.Poly(space.static_body, [tuple(v) for v in verts], radius=0.0), ob.id
        )
        geom.add_polygon(ob.id, verts, None)

    def _add_fixed(self, ob: DiscObstacle | BoxObstacle | PolygonObstacle) -> None:
        """An obstacle that never moves: a shape on the static body."""
        space, geom = self.space, self.geometry
        if isinstance(ob, DiscObstacle):
            self._add_static(pymunk.Circle(space.static_body, ob.radius, (ob.x, ob.y)), ob.id)
            geom.add_circle(ob.id, ob.x, ob.y, ob.radius, None)
            return
        verts = ob.vertices()
        self._add_static(
            pymunk.Poly(space.static_body, [tuple(v) for v in verts], radius=0.0), ob.id
        )
        geom.add_polygon(ob.id, verts, None)

    def _add_mover(self, ob: DiscObstacle | BoxObstacle | PolygonObstacle) -> None:
        """A moving obstacle: a kinematic body following its law, or a pushable dynamic body."""
        space = self.space
        body = mover_body(ob)
        body.position = (ob.x, ob.y)
        body.angle = 0.0 if isinstance(ob, DiscObstacle) else ob.angle
        if isinstance(ob, DiscObstacle):
            shape: pymunk.Shape = pymunk.Circle(body, ob.radius)
        else:
            shape = pymunk.Poly(body, [tuple(v) for v in local_vertices(ob)], radius=0.0)
        shape.collision_type = CT_OBSTACLE
        shape.filter = pymunk.ShapeFilter(categories=CAT_OBSTACLE)
        shape.friction = 0.5
        space.add(body, shape)
        self.shape_ids[shape] = ob.id
        dyn = pushable_dynamics(ob)
        driven = body if dyn is None else floor_friction(space, ob, dyn, body)
        law = None
        if ob.motion is not None:
            law = make_law(ob.motion, ob.x, ob.y, ob.bounding_radius, f"obstacle {ob.id!r}")
        external = isinstance(ob.motion, ExternalMotion)
        self.movers.append(Mover(ob.id, body, driven, law, dyn is None, external))
        row = len(self.movers)  # its row in read_state()
        if isinstance(ob, DiscObstacle):
            self.geometry.add_circle(ob.id, ob.x, ob.y, ob.radius, row)
        else:
            self.geometry.add_polygon(ob.id, local_vertices(ob), row)
