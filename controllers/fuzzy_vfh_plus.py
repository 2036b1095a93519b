"""fuzzy-vfh+: the paper's controller with its failures fixed, each fix a switch.

Reference: "Fuzzy logic controller for mobile robot navigation to avoid dynamic and static
obstacles" (the structure kept: circle C of eq. 2, danger and vacant intervals of eqs. 4-8,
the seven-rule SISO fuzzy controller of Table 1 and eq. 9, the wheel speeds of eqs. 10-11
applied by the robot model). The shared pieces come from ``controllers/_fuzzy_vfh_*``. The
fixes, each a switch of :class:`Params` (which says what each does; ``docs/controllers.md``
has the ablation of each): ``guard`` (a 360 deg proximity guard over predicted paths),
``velocities`` (obstacles predicted at their velocities, estimated from successive scans in
scan perception), ``c_hysteresis``, ``keep_interval`` (hysteresis on C and on the choice),
``limit_yaw_rate`` / ``limit_yaw_accel``, ``go_straight`` (steer at the goal when its path
is clear; Bug2's leaving rule), ``aim_goal_side``, ``ray_to_goal``, ``yield_to_movers``
(slow down or wait for a crossing obstacle), ``wait_to_swerve`` (stand before swerving from
the goal, so a newly seen obstacle's velocity is known first), ``prefer_heading`` (the
choice all round pays for its turn), ``arc_check`` (the arc driven during the period keeps
a margin) and ``sense_all_of_c``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from controllers._fuzzy_vfh_common import (
    PaperParams,
    PerceptionError,
    build_fis,
    circle_diameter,
    ray_geometry,
    relative_bearing,
)
from controllers._fuzzy_vfh_intervals import TIE_BREAKS
from controllers._fuzzy_vfh_plus_guard import guard_tables, yield_factors
from controllers._fuzzy_vfh_plus_rules import SteerConfig
from controllers._fuzzy_vfh_plus_step import (
    Limits,
    Step,
    control_step,
    limit_yaw,
    make_plan,
    scan_control_step,
    scan_setup,
)
from controllers._fuzzy_vfh_plus_track import TRACK_COLUMNS, disc_obstacles
from controllers.fuzzy import SingletonFIS
from navsim.control import Command, ControllerInfo, Observation, RangeScan
from navsim.geometry import Pose
from navsim.specs import RobotSpec

__all__ = ["FuzzyVFHPlus", "Params"]

#: The control period assumed before two observations have been seen [s] (navsim's default).
FIRST_PERIOD = 0.05


@dataclass(frozen=True)
class Params(PaperParams):
    """Parameters of :class:`FuzzyVFHPlus` (SI units, radians).

    The paper's parameters are fuzzy-vfh's, with the same defaults (:class:`PaperParams`:
    ``perception``, ``selection``, ``speed``, ``sensor_range``, ``circle_diameter``,
    ``robot_radius``, ``width_margin``, ``mf_*``, ``w_big``, ``w_zero``, ``tie_break``,
    ``sense_all_of_c``). The fixes are switches (True: on), each with its own values.

    Attributes:
        guard: the 360 deg proximity guard.
        guard_margin: clearance the guard requires [m]; None: 0.1 r_r.
        guard_horizon: how far ahead the guard predicts [s].
        guard_samples: directions the guard tests over the front half-plane (odd, >= 3).
        guard_step: time between the guard's predicted points [s].
        turn_first: when driving on toward a direction breaks the guard but turning on the
            spot first does not, the robot stops while its heading error exceeds this [rad].
        velocities: predict obstacles at their velocities (estimated in scan perception).
        c_hysteresis: hysteresis on what counts as inside C.
        c_hysteresis_ratio: how much C grows while engaged [-].
        keep_interval: hysteresis on the chosen interval (and on steering at the goal).
        hold_distance: a held direction is chosen again after this much travel [m].
        leave_margin: after steering at the goal had to stop, it starts again only this much
            closer to the goal [m] (Bug2's leaving rule; part of ``go_straight``).
        goal_slack: how much more clearance steering at the goal needs to start than to go
            on [m].
        limit_yaw_rate: cap |w| at ``yaw_rate_limit``.
        yaw_rate_limit: [rad/s].
        limit_yaw_accel: cap |w - w_prev| at ``yaw_accel_limit`` times the control period.
        yaw_accel_limit: [rad/s^2].
        go_straight: steer at the goal when its straight path is clear.
        aim_goal_side: steer at the direction of the chosen interval nearest the target,
            ``aim_margin`` inside its borders, instead of its middle (eq. 8).
        aim_margin: [rad].
        ray_to_goal: the size test's ray stops at the goal.
        yield_to_movers: steer at the goal at a lower speed when only the full speed's
            predicted path breaks the guard (a moving obstacle crossing ahead).
        yield_speed: the slower speed tried first, a factor of the speed in [0, 1) [-];
            then waiting (factor 0).
        yield_horizon: how far ahead a slower speed's path is predicted [s] (longer than
            ``guard_horizon``: a robot that waits cannot dodge what comes at it later).
        wait_to_swerve: when steering at the goal has to stop, first stand (turning to it)
            up to ``swerve_wait`` while that keeps the guard's margin (``yield_to_movers``'
            standing path): a newly seen obstacle has no velocity for its first scans.
        swerve_wait: the longest such wait [s].
        prefer_heading: the direction chosen all round (after a stop, or with no interval)
            is the safe one of least angle from the target plus ``turn_cost`` times its
            turn from the heading (off: the target's angle alone, which can turn back).
        turn_cost: [-] (per radian of turn, against radians from the target).
        arc_check: check the clearance along the arc driven during the control period.
        arc_margin: clearance the arc must keep [m]; None: 0.02 r_r.
        control_period: [s]; None: the time between successive observations.
        track_gap: largest distance between neighbouring hits of one obstacle [m]; None: r_r.
        track_max_radius: largest circle taken for a disc [m]; None: 2 r_r.
        track_tolerance: largest RMS residual of an accepted circle [m]; None: 0.02 r_r.
        track_gate: largest distance between a predicted and a fitted centre [m]; None: r_r/4.
        track_smoothing: weight of a new velocity measurement [-].
        track_deadband: speeds below this count as 0 [m/s]; None: 2 % of the speed.
        compiled: each step's decision through the numba kernel
            :func:`controllers._fuzzy_vfh_plus_step_kernel.step_kernel` (and, in scan
            perception, the tracker's :func:`controllers._fuzzy_vfh_plus_track_kernel.track_scan_kernel`);
            False: through their readable twins (bitwise-equal episodes; not recorded).
    """

    guard: bool = True
    guard_margin: float | None = None
    guard_horizon: float = 1.5
    guard_samples: int = 37
    guard_step: float = 0.05
    turn_first: float = 0.1
    velocities: bool = True
    c_hysteresis: bool = True
    c_hysteresis_ratio: float = 0.25
    keep_interval: bool = True
    hold_distance: float = 0.05
    goal_slack: float = 0.001
    leave_margin: float = 0.01
    limit_yaw_rate: bool = True
    yaw_rate_limit: float = 1.0
    limit_yaw_accel: bool = True
    yaw_accel_limit: float = 8.0
    go_straight: bool = True
    aim_goal_side: bool = True
    aim_margin: float = 0.1
    ray_to_goal: bool = True
    yield_to_movers: bool = True
    yield_speed: float = 0.5
    yield_horizon: float = 3.0
    wait_to_swerve: bool = True
    swerve_wait: float = 0.25
    prefer_heading: bool = True
    turn_cost: float = 0.5
    arc_check: bool = True
    arc_margin: float | None = None
    control_period: float | None = None
    track_gap: float | None = None
    track_max_radius: float | None = None
    track_tolerance: float | None = None
    track_gate: float | None = None
    track_smoothing: float = 0.5
    track_deadband: float | None = None
    compiled: bool = field(default=True, metadata={"record": False})

    def __post_init__(self) -> None:
        """Reject inconsistent values."""
        super().__post_init__()
        positive = (
            "guard_horizon guard_step yield_horizon yaw_rate_limit yaw_accel_limit "
            "control_period track_gap track_max_radius track_tolerance track_gate"
        ).split()
        for name in positive:
            value = getattr(self, name)
            if value is not None and not value > 0:
                raise ValueError(f"{name} must be positive, got {value}")
        for name in (
            "guard_margin",
            "arc_margin",
            "c_hysteresis_ratio",
            "swerve_wait",
            "turn_cost",
        ):
            value = getattr(self, name)
            if value is not None and value < 0:
                raise ValueError(f"{name} must be >= 0, got {value}")
        if not 0.0 <= self.yield_speed < 1.0:
            raise ValueError(f"yield_speed must be in [0, 1), got {self.yield_speed}")
        if self.guard_samples < 3 or self.guard_samples % 2 == 0:
            raise ValueError(f"guard_samples must be odd and >= 3, got {self.guard_samples}")
        if not 0.0 < self.track_smoothing <= 1.0:
            raise ValueError(f"track_smoothing must be in (0, 1], got {self.track_smoothing}")
        if self.tie_break not in TIE_BREAKS:
            raise ValueError(f"tie_break must be one of {TIE_BREAKS}, got {self.tie_break!r}")


class FuzzyVFHPlus:
    """The paper's safe intervals in C and SISO fuzzy steering, with switchable fixes.

    Reference: the paper (see the module docstring). Parameters: :class:`Params`.
    """

    info = ControllerInfo(
        name="fuzzy-vfh+",
        version="3",
        reference="Fuzzy logic controller for mobile robot navigation to avoid dynamic and "
        "static obstacles, with a proximity guard, velocity prediction, hysteresis, yaw "
        "limits, goal-directed steering and an arc check (navsim)",
    )
    Params = Params

    def __init__(self, params: Params | None = None) -> None:
        self.params = params or Params()
        self.requires = frozenset({"discs"}) if self.params.perception == "discs" else frozenset()
        self._fis: SingletonFIS | None = None
        self._last: tuple | None = None

    # ------------------------------------------------------------------ lifecycle
    def reset(self, *, robot: RobotSpec, seed: int) -> None:
        """Learn the robot's size and limits; forget the tracks, the hysteresis and the last step."""
        p = self.params
        self._robot = robot
        self._fis = build_fis(p, robot.max_yaw_rate)
        self._speed = p.speed if p.speed is not None else robot.nominal_speed
        r = p.robot_radius if p.robot_radius is not None else robot.circumradius
        self._r_r = r
        self._w_max = robot.max_yaw_rate
        self._margin = p.guard_margin if p.guard_margin is not None else 0.1 * r
        self._arc_margin = p.arc_margin if p.arc_margin is not None else 0.02 * r
        self._track_shape = (
            p.track_gap if p.track_gap is not None else r,
            p.track_tolerance if p.track_tolerance is not None else 0.02 * r,
        )
        self._track_filt = (
            p.track_max_radius if p.track_max_radius is not None else 2.0 * r,
            p.track_gate if p.track_gate is not None else 0.25 * r,
            p.track_smoothing,
            p.track_deadband if p.track_deadband is not None else 0.02 * self._speed,
        )
        self._step = p.guard_step
        self._n_steps = max(1, int(round(p.guard_horizon / p.guard_step)))
        n_dirs = 2 * (p.guard_samples - 1)
        self._grid_step = 2 * math.pi / n_dirs
        factors = yield_factors(p.yield_speed) if p.yield_to_movers else ()
        slow_steps = max(1, int(round(p.yield_horizon / p.guard_step)))
        self._limits = Limits(
            p.limit_yaw_rate, p.yaw_rate_limit, p.limit_yaw_accel, p.yaw_accel_limit, p.arc_check,
            self._arc_margin,
        )  # fmt: skip
        tables, yields = guard_tables(
            self._step, n_dirs, self._n_steps, self._speed, self._yaw_law, p.turn_first, factors,
            slow_steps,
        )  # fmt: skip
        cfg = SteerConfig(
            r, p.width_margin * r, self._margin, 0.0, TIE_BREAKS.index(p.tie_break),
            p.selection == "target", p.guard, p.go_straight, p.ray_to_goal, p.keep_interval,
            p.aim_margin if p.aim_goal_side else math.nan, p.guard_samples, self._step,
            self._n_steps, self._speed, p.turn_first, p.goal_slack, p.leave_margin, p.compiled,
            p.perception == "scan", p.turn_cost if p.prefer_heading else 0.0,
        )  # fmt: skip
        self._plan = make_plan(cfg, self._limits, self._fis, tables, yields)
        self._tables = tables
        self._angles: np.ndarray | None = None
        self._tracks = np.zeros((0, TRACK_COLUMNS))
        self._t_prev = math.nan
        self._engaged = False
        self._held = math.nan  # the direction held, world frame (NaN: none)
        self._held_at = (0.0, 0.0)  # where it was chosen [m]
        self._held_spot = False  # it is turned to on the spot
        self._straight = False  # the last step steered at the goal
        self._blocked = False  # the arc check stopped the robot last step
        self._hit = math.nan  # the goal's distance where steering at it last stopped [m]
        self._waited = 0.0  # time stood since steering at the goal last went on [s]
        self._last = None

    # ------------------------------------------------------------------ perception
    def _geometry(self, scan: RangeScan, D: float) -> tuple[np.ndarray, float]:
        a = scan.angles
        if a is not self._angles:
            self._geom, self._half, _ = ray_geometry(scan, D)
            self._angles = a
            self._closed = bool(a.size > 1 and (a[-1] - a[0]) + 2 * self._half > 2 * math.pi - 1e-9)
            self._setup = scan_setup(
                self._plan, self._geom, scan.max_range, self._closed,
                (*scan.origin, *self._track_shape), self._track_filt, self.params.velocities,
            )  # fmt: skip
        return self._geom, self._half

    def _beam_half(self, obs: Observation, D: float) -> float:
        """Half a beam [rad] (0 with discs); in scan perception the ray geometry is updated."""
        if self.params.perception == "discs":
            return 0.0
        if obs.scan is None:
            raise PerceptionError("fuzzy-vfh+ perception='scan' needs a range scan")
        return self._geometry(obs.scan, D)[1]

    def _discs(self, obs: Observation) -> np.ndarray:
        """The detected discs as obstacles (5, n), robot frame (C's and the guard's)."""
        if obs.discs is None:
            raise PerceptionError(
                "fuzzy-vfh+ perception='discs' needs obs.discs, but the scenario declares "
                "no disc_detector (add one to the scenario, or use perception=scan)"
            )
        pose = obs.pose
        return disc_obstacles(obs.discs, (pose.x, pose.y, pose.theta), self.params.velocities)

    def _control(self, obs: Observation, dt: float, state: tuple, period: float) -> Step:
        """The control step: from the scan (tracker and step), or from the detected discs."""
        p = self.params
        if p.perception == "discs":
            ob = self._discs(obs)
            return control_step(self._plan, ob, ob, state, obs.w, period, p.compiled)
        pose = obs.pose
        xyt = (pose.x, pose.y, pose.theta)
        st, self._tracks = scan_control_step(
            self._plan, self._setup, obs.scan.ranges, xyt, self._tracks, dt, state, obs.w,
            period, p.compiled,
        )  # fmt: skip
        return st

    def _yaw_law(self, err: float, w_prev: float) -> float:
        """The fuzzy controller and the yaw limits, for the guard's predicted paths."""
        return limit_yaw(self._fis(err), w_prev, self.params.guard_step, self._limits)

    # ------------------------------------------------------------------ control
    def act(self, observation: Observation) -> Command:
        """One control step: obstacles, desired direction, fuzzy yaw rate, limits, arc check."""
        if self._fis is None:
            raise RuntimeError("FuzzyVFHPlus.act() called before reset()")
        obs = observation
        p = self.params
        pose = obs.pose
        dt = obs.time - self._t_prev if self._t_prev == self._t_prev else 0.0
        period = p.control_period or (dt if dt > 0.0 else FIRST_PERIOD)
        self._t_prev = obs.time
        D = circle_diameter(p, self._r_r, obs.scan, "fuzzy-vfh+")
        half = self._beam_half(obs, D)
        if p.c_hysteresis and self._engaged:
            D *= 1.0 + p.c_hysteresis_ratio
        target = relative_bearing(pose.x, pose.y, pose.theta, obs.goal.x, obs.goal.y)
        goal_dist = math.hypot(obs.goal.x - pose.x, obs.goal.y - pose.y)
        if math.hypot(pose.x - self._held_at[0], pose.y - self._held_at[1]) > p.hold_distance:
            self._held = math.nan  # held long enough: choose again
        held = (self._held - pose.theta + math.pi) % (2 * math.pi) - math.pi
        wait = p.wait_to_swerve and self._straight and self._waited < p.swerve_wait
        state = (
            target, goal_dist, D, half, held, self._straight, self._blocked, self._held_spot,
            self._hit, pose.theta % self._grid_step, wait,
        )  # fmt: skip
        st = self._control(obs, dt, state, period)
        self._remember(st, pose, goal_dist)
        self._waited = self._waited + period if st.mode == 6 else 0.0
        self._last = (pose.x, pose.y, pose.theta, D, st)
        return Command(
            st.v,
            st.w,
            {
                "alpha_d": (pose.theta + st.phi + math.pi) % (2 * math.pi) - math.pi,
                "phi": st.phi,
                "interval_lo": st.lo,
                "interval_hi": st.hi,
                "n_danger": float(st.n_danger),
                "mode": float(st.mode),
                "w_fis": st.w_fis,
                "speed_scale": st.scale,
                "yield_factor": st.factor,
            },
        )

    def _remember(self, st: Step, pose: Pose, goal_dist: float) -> None:
        """The hysteresis state for the next step: goal steering, C engaged, the held direction."""
        straight = st.mode in (1, 5, 6)
        if self._straight and not straight:
            self._hit = goal_dist  # steering at the goal stopped here
        elif straight:
            self._hit = math.nan
        self._straight = straight
        self._engaged = st.n_danger > 0
        if st.mode in (2, 3):
            self._held, self._held_at = pose.theta + st.phi, (pose.x, pose.y)
            self._held_spot = st.turn_first
        elif st.mode < 2 or st.mode >= 5:
            self._held = math.nan
        spot = st.turn_first and abs(st.phi) > self.params.turn_first
        self._blocked = st.scale == 0.0 and not spot
        if self._blocked:
            self._held = math.nan

    def overlay(self) -> list:
        """Circle C, danger/vacant/chosen intervals as wedges and alpha_d as an arrow."""
        from navsim.overlay import Arrow, Circle, Wedge

        if self._last is None:
            return []
        x, y, th, D, dec = self._last
        R = 0.5 * D
        out: list = [Circle(x + R * math.cos(th), y + R * math.sin(th), R, role="circle")]
        for role, (a, b) in (("danger", dec.danger), ("vacant", dec.vacant)):
            for a0, a1 in zip(a, b, strict=True):
                out.append(Wedge(x, y, D, th + a0, th + a1, role))
        if dec.lo == dec.lo:
            out.append(Wedge(x, y, D, th + dec.lo, th + dec.hi, "chosen"))
        ad = th + dec.phi
        out.append(Arrow(x, y, x + R * math.cos(ad), y + R * math.sin(ad), "desired"))
        return out
