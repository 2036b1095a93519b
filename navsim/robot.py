"""The differential-drive robot: pymunk bodies in the tank pattern and its command saturation.

The robot is a dynamic body (disc or box footprint) joined to a kinematic *control body* by a
``PivotJoint`` and a ``GearJoint`` of bounded force and torque (``pymunk/examples/tank.py``),
with ``max_bias = 0`` so the joints match velocities only. Each physics step the control body
gets the commanded velocity, and the joints drag the robot along unless contacts resist:
contacts win, and an obstacle really pushes the robot. The robot body's velocity is never
written directly.

Chipmunk integrates positions before it solves the joints, so a velocity written before a step
moves the robot during the *next* step: a documented one-physics-step actuation delay. The
drive predicts the heading the robot will have then, and uses the chord of the exact arc, so
in free space the trajectory equals the closed-form unicycle solution of the paper's eq. (1)
delayed by one physics step (to ~1e-14 m; ``tests/navsim/test_robot.py``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pymunk

from navsim import _pymunk as pm
from navsim.control import frozen_instance
from navsim.geometry import Pose, wrap_angle
from navsim.specs import RobotSpec

CT_ROBOT = 1
CAT_ROBOT = 0b1


@dataclass(frozen=True)
class Applied:
    """A saturated command and its wheel speeds (eqs. 10-11)."""

    v: float  # [m/s]
    w: float  # [rad/s]
    vr: float  # [m/s]
    vl: float  # [m/s]


def wheel_speeds(v: float, w: float, wheel_base: float) -> tuple[float, float]:
    """(V_R, V_L) = (v + L w / 2, v - L w / 2), the paper's eqs. (10)-(11).

    >>> [round(s, 12) for s in wheel_speeds(0.05, 2.0, 0.053)]
    [0.103, -0.003]
    """
    return v + 0.5 * wheel_base * w, v - 0.5 * wheel_base * w


def saturate(spec: RobotSpec, v: float, w: float) -> Applied:
    """Scale (v, w) by one factor so every limit holds; the curvature w / v is kept.

    Limits: ``|v| <= max_speed``, ``|w| <= max_yaw_rate`` and ``|V_R|, |V_L| <=
    max_wheel_speed``. The applied command is what the saturated wheels give.

    >>> a = saturate(RobotSpec(max_wheel_speed=0.1), 0.2, 0.0)
    >>> (a.v, a.w)
    (0.1, 0.0)
    """
    vr, vl = wheel_speeds(v, w, spec.wheel_base)
    s = 1.0  # the limits in turn: |v|, |w|, |V_R|, |V_L|
    if abs(v) * s > spec.max_speed:
        s = spec.max_speed / abs(v)
    if abs(w) * s > spec.max_yaw_rate:
        s = spec.max_yaw_rate / abs(w)
    wheel = spec.max_wheel_speed
    if abs(vr) * s > wheel:
        s = wheel / abs(vr)
    if abs(vl) * s > wheel:
        s = wheel / abs(vl)
    if s < 1.0:
        v, w = v * s, w * s
        vr, vl = wheel_speeds(v, w, spec.wheel_base)
    # Applied(v, w, vr, vl) built in one step: this runs at every control period
    return frozen_instance(Applied, {"v": v, "w": w, "vr": vr, "vl": vl})


def limit_acceleration(spec: RobotSpec, prev: Applied, target: Applied, dt: float) -> Applied:
    """Rate-limit (v, w) toward ``target`` by ``max_accel`` / ``max_yaw_accel`` over ``dt``.

    Each component is limited on its own (the robot's motor controllers), so during
    acceleration the curvature may differ from the command's. Unbounded limits pass through.
    """
    v, w = target.v, target.w
    if spec.max_accel is not None:
        dv = spec.max_accel * dt
        v = min(max(v, prev.v - dv), prev.v + dv)
    if spec.max_yaw_accel is not None:
        dw = spec.max_yaw_accel * dt
        w = min(max(w, prev.w - dw), prev.w + dw)
    if v == target.v and w == target.w:
        return target
    vr, vl = wheel_speeds(v, w, spec.wheel_base)
    return Applied(v, w, vr, vl)


class DiffDriveRobot:
    """The robot's pymunk bodies, shape and drive joints."""

    def __init__(self, spec: RobotSpec, start: Pose, space: pymunk.Space) -> None:
        self.spec = spec
        if spec.shape == "disc":
            moment = pymunk.moment_for_circle(spec.mass, 0.0, spec.radius)
        else:
            moment = pymunk.moment_for_box(spec.mass, (spec.length, spec.width))
        body = pymunk.Body(spec.mass, moment)
        body.position = (start.x, start.y)
        body.angle = start.theta
        if spec.shape == "disc":
            shape: pymunk.Shape = pymunk.Circle(body, spec.radius)
        else:
            hl, hw = 0.5 * spec.length, 0.5 * spec.width
            shape = pymunk.Poly(body, [(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)], radius=0.0)
        shape.collision_type = CT_ROBOT
        shape.filter = pymunk.ShapeFilter(categories=CAT_ROBOT)
        shape.friction = 0.5
        shape.elasticity = 0.0
        control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        control.position = body.position
        control.angle = body.angle
        pivot = pymunk.PivotJoint(control, body, (0.0, 0.0), (0.0, 0.0))
        pivot.max_bias = 0.0
        pivot.max_force = spec.traction_force
        gear = pymunk.GearJoint(control, body, 0.0, 1.0)
        gear.max_bias = 0.0
        gear.max_force = spec.traction_torque
        space.add(body, shape, control, pivot, gear)
        self.body, self.shape, self.control = body, shape, control
        self._b, self._c = pm.handle(body), pm.handle(control)  # see navsim._pymunk

    def drive(self, v: float, w: float, h: float) -> None:
        """Write (v, w) into the control body for the next physics step of length ``h``.

        Uses the predicted heading at the middle of the step in which the velocity takes
        effect, and the exact chord speed ``v sin(w h / 2) / (w h / 2)``.
        """
        b = self._b
        a = pm.angle(b) + pm.angular_velocity(b) * h + 0.5 * w * h
        half = 0.5 * w * h
        chord = v if abs(half) < 1e-12 else v * math.sin(half) / half
        pm.set_velocity(self._c, (chord * math.cos(a), chord * math.sin(a)))
        pm.set_angular_velocity(self._c, w)

    def pose(self) -> Pose:
        """Current pose, heading wrapped to [-pi, pi)."""
        p = pm.position(self._b)
        return Pose(p.x, p.y, float(wrap_angle(pm.angle(self._b))))

    def velocity(self) -> tuple[float, float]:
        """Measured (forward speed [m/s], yaw rate [rad/s])."""
        b = self._b
        a = pm.angle(b)
        vel = pm.velocity(b)
        return vel.x * math.cos(a) + vel.y * math.sin(a), pm.angular_velocity(b)
