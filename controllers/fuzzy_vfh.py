"""The paper's controller: safe intervals in a virtual circle C, then a SISO fuzzy yaw rate.

Reference: "Fuzzy logic controller for mobile robot navigation to avoid dynamic and static
obstacles": circle C (eq. 2), target direction (eq. 3), front half-plane (eqs. 4-5), danger
intervals from the intersections of C with the obstacles (eqs. 6-7), middle of the chosen
vacant interval (eq. 8), seven Gaussian sets and Table 1's rules with weighted-average output
(eq. 9); the wheel speeds of eqs. (10)-(11) are applied by the robot model. The robot moves at
a constant linear speed.

Where the paper is loose (see ``docs/controllers.md`` for the exact rules):

* bearings are taken relative to the heading alpha, so the front half-plane is
  [-pi/2, pi/2] with no wrapping; overlapping danger intervals are merged and clipped;
* a disc's danger interval is the set of bearings whose ray from the robot centre meets the
  disc inside C (the bearings of P_i, Q_i, widened to the disc's tangent bearing where the
  tangent point lies inside C); in ``scan`` perception every ray whose hit lies inside C is
  danger over its own beam width;
* if no interval passes the robot-size test, the one with the largest clearance is taken.

Choices navsim makes where the paper is silent, each a parameter (``docs/controllers.md``
shows what each does to the contact rate on random fields):

* the robot-size test (``width_margin``): a vacant interval is usable when the straight line
  from the robot centre along its middle keeps at least ``width_margin * r_r`` from every
  obstacle inside C; the default 1 is a safety margin of one robot radius, the literal
  "interval width >= robot diameter" reading is 0;
* how much of C is sensed (``sense_all_of_c``): by default D_c = r_r + s_r with s_r the
  scan's 10 cm, while the scan and the disc detector reach 10 cm from the robot centre, so
  the outer 2.75 cm of C is never sensed; ``sense_all_of_c=true`` caps D_c at what is sensed;
* the membership functions (Figs. 5-6 are missing): centres 0, +-pi/6, +-pi/3, +-pi/2
  (they span the front half-plane, where alpha_d lies whenever an obstacle is near),
  neighbours crossing at 0.5 (sigma = 12.7 deg), the input clipped to +-pi/2; singletons
  NB = -w_max, Z = 0, PB = +w_max. The +-pi set of the reference notes is ``mf_small=pi/3
  mf_medium=2pi/3 mf_large=pi``;
* tie-breaking between vacant intervals equally close to the heading (``tie_break``): the
  one nearer the target, then the left one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from controllers._fuzzy_vfh_common import (
    SENSOR_RANGE_PER_RADIUS,
    PaperParams,
    PerceptionError,
    build_fis,
    circle_diameter,
    ray_geometry,
    relative_bearing,
)
from controllers._fuzzy_vfh_intervals import (
    HALF_PI,
    TIE_BREAKS,
    TWO_PI,
    candidate_intervals,
    candidate_order,
    choose_interval,
    disc_interval,
    fuzzy_vfh_scan_twin,
    merge_sorted,
    path_clearance,
    vacant_intervals,
)
from controllers._fuzzy_vfh_kernel import FV_HEAD, fuzzy_vfh_scan, unpack
from controllers.fuzzy import SingletonFIS
from navsim.control import Command, ControllerInfo, Observation, RangeScan
from navsim.specs import RobotSpec

__all__ = [
    "HALF_PI",
    "SENSOR_RANGE_PER_RADIUS",
    "TIE_BREAKS",
    "FuzzyVFH",
    "Params",
    "PerceptionError",
    "build_fis",
    "candidate_order",
    "choose_interval",
    "disc_interval",
    "merge_sorted",
    "path_clearance",
    "vacant_intervals",
]
#: A choice field whose default is today's behaviour: recorded with the results only when
#: set to another value (so rows recorded before the field existed stay comparable).
CHOICE = {"record": "unless-default"}


@dataclass(frozen=True)
class Params(PaperParams):
    """Parameters of :class:`FuzzyVFH`: the paper's (:class:`PaperParams`, SI units, radians).

    ``tie_break`` and ``sense_all_of_c`` are re-declared to be recorded with the results only
    when set (rows recorded before they existed keep their hashes).

    Attributes:
        compiled: ``perception="scan"`` through the numba kernel; False: through its twin
            :func:`~controllers._fuzzy_vfh_intervals.fuzzy_vfh_scan_twin` (bitwise-equal
            episodes; not recorded with the results).
    """

    tie_break: Literal["target", "left", "right"] = field(default="target", metadata=CHOICE)
    sense_all_of_c: bool = field(default=False, metadata=CHOICE)
    compiled: bool = field(default=True, metadata={"record": False})

    def __post_init__(self) -> None:
        """Reject inconsistent values."""
        super().__post_init__()
        if self.tie_break not in TIE_BREAKS:
            raise ValueError(f"tie_break must be one of {TIE_BREAKS}, got {self.tie_break!r}")


@dataclass
class _Step:
    """What the last ``act`` saw and chose (for ``overlay``); robot-frame bearings."""

    x: float
    y: float
    theta: float
    diameter: float
    danger: tuple[list[float], list[float]]
    vacant: tuple[list[float], list[float]]
    chosen: int  # index into vacant, -1 when C was empty
    phi: float


class FuzzyVFH:
    """Safe-interval selection in circle C plus a 7-rule Gaussian SISO fuzzy yaw-rate law.

    Reference: the paper (see the module docstring). Parameters: :class:`Params`.
    """

    info = ControllerInfo(
        name="fuzzy-vfh",
        version="1",
        reference="Fuzzy logic controller for mobile robot navigation to avoid dynamic and "
        "static obstacles (safe sectors after VFH, SISO fuzzy steering)",
    )
    Params = Params

    def __init__(self, params: Params | None = None) -> None:
        self.params = params or Params()
        self.requires = frozenset({"discs"}) if self.params.perception == "discs" else frozenset()
        self._robot: RobotSpec | None = None
        self._fis: SingletonFIS | None = None
        self._speed = 0.0
        self._r_r = 0.0
        self._need = 0.0
        self._angles: np.ndarray | None = None
        self._cache_d = math.nan
        self._offset_outside = False
        self._last: _Step | tuple | None = None

    # ------------------------------------------------------------------ lifecycle
    def reset(self, *, robot: RobotSpec, seed: int) -> None:
        """Learn the robot's size and limits; forget the last step."""
        p = self.params
        self._robot = robot
        self._fis = build_fis(p, robot.max_yaw_rate)
        self._speed = p.speed if p.speed is not None else robot.nominal_speed
        self._r_r = p.robot_radius if p.robot_radius is not None else robot.circumradius
        self._need = p.width_margin * self._r_r
        self._tie = TIE_BREAKS.index(p.tie_break)
        self._angles = None
        self._last = None

    def _ray_geometry(self, scan: RangeScan, D: float) -> tuple[np.ndarray, float]:
        """:func:`ray_geometry`'s per-ray constants and half the ray spacing [rad].

        Cached while the scan's angle array and D stay the same.
        """
        a = scan.angles
        if a is self._angles and D == self._cache_d:
            return self._packed, self._half
        self._packed, self._half, self._offset_outside = ray_geometry(scan, D)
        self._angles, self._cache_d = a, D
        return self._packed, self._half

    def _diameter(self, scan: RangeScan | None) -> float:
        """D_c [m] (:func:`circle_diameter`)."""
        return circle_diameter(self.params, self._r_r, scan, "fuzzy-vfh")

    # ------------------------------------------------------------------ perception
    def _from_discs(self, obs: Observation, D: float) -> tuple:
        """Danger intervals (lists) and bearings/distances/radii of the discs meeting C."""
        if obs.discs is None:
            raise PerceptionError(
                "fuzzy-vfh perception='discs' needs obs.discs, but the scenario declares no "
                "disc_detector (add one to the scenario, or use perception=scan)"
            )
        pose = obs.pose
        c, s = math.cos(pose.theta), math.sin(pose.theta)
        intervals, bear, dist, rad = [], [], [], []
        for disc in obs.discs:
            dx, dy = disc.x - pose.x, disc.y - pose.y
            x, y = c * dx + s * dy, -s * dx + c * dy
            iv = disc_interval(x, y, disc.radius, D)
            if iv is not None:
                intervals.append(iv)
                bear.append(math.atan2(y, x))
                dist.append(math.hypot(x, y))
                rad.append(disc.radius)
        if not intervals:
            return [], [], None, None, 0.0
        lo, hi = merge_sorted(intervals)
        return lo, hi, np.array(bear), np.array(dist), np.array(rad)

    def _select(self, vlo: list, vhi: list, bear: Any, dist: Any, rad: Any, target: float) -> int:
        """:func:`choose_interval` on the :func:`path_clearance` of every vacant interval."""
        mids = np.array(vlo)
        mids += vhi
        mids *= 0.5
        clear = path_clearance(mids, bear, dist, rad).tolist()
        p = self.params
        return choose_interval(vlo, vhi, clear, self._need, target, p.selection, p.tie_break)

    def act(self, observation: Observation) -> Command:
        """One control step: desired direction alpha_d, then w = FIS(phi), v constant."""
        if self._fis is None:
            raise RuntimeError("FuzzyVFH.act() called before reset()")
        obs = observation
        pose = obs.pose
        p = self.params
        D = self._diameter(obs.scan)
        target = relative_bearing(pose.x, pose.y, pose.theta, obs.goal.x, obs.goal.y)
        if p.perception == "discs":
            return self._act_discs(obs, D, target)
        return self._act_scan(obs, D, target)

    def _act_scan(self, obs: Observation, D: float, target: float) -> Command:
        """:meth:`act` with ``perception="scan"``: the kernel, or its twin (same floats)."""
        scan = obs.scan
        if scan is None:
            raise PerceptionError("fuzzy-vfh perception='scan' needs a range scan")
        pose = obs.pose
        geom, half = self._ray_geometry(scan, D)
        ox, oy = scan.origin
        args = (scan.ranges, geom, ox, oy, self._offset_outside, half, target, self._need)
        by_target = self.params.selection == "target"
        if self.params.compiled:
            result = fuzzy_vfh_scan(*args, by_target, self._tie)
            n_danger, _, k, diag_lo, diag_hi = result[:FV_HEAD].tolist()
        else:
            result = fuzzy_vfh_scan_twin(*args, by_target, self._tie)
            dlo, _, vlo, vhi, k = result
            n_danger = float(len(dlo))
            diag_lo, diag_hi = (vlo[k], vhi[k]) if dlo else (math.nan, math.nan)
        if not n_danger:  # eq. (3): nothing meets C, head for the target
            phi = target
        else:
            phi = 0.5 * (diag_lo + diag_hi)  # eq. (8), relative to the heading
        self._last = (pose.x, pose.y, pose.theta, D, result, phi)  # a _Step, unpacked lazily
        return self._command(pose, phi, diag_lo, diag_hi, n_danger)

    def _act_discs(self, obs: Observation, D: float, target: float) -> Command:
        """:meth:`act` with ``perception="discs"`` (the reference functions, in Python)."""
        pose = obs.pose
        dlo, dhi, bear, dist, rad = self._from_discs(obs, D)
        if not dlo:  # eq. (3): nothing meets C, head for the target
            phi = target
            vlo = vhi = []
            k = -1
            diag_lo = diag_hi = math.nan
        else:
            vlo, vhi = candidate_intervals(dlo, dhi)
            k = self._select(vlo, vhi, bear, dist, rad, target)
            diag_lo, diag_hi = vlo[k], vhi[k]
            phi = 0.5 * (diag_lo + diag_hi)  # eq. (8), relative to the heading
        self._last = _Step(pose.x, pose.y, pose.theta, D, (dlo, dhi), (vlo, vhi), k, phi)
        return self._command(pose, phi, diag_lo, diag_hi, float(len(dlo)))

    def _command(self, pose: Any, phi: float, lo: float, hi: float, n_danger: float) -> Command:
        """W = FIS(phi) at the constant speed, with the step's diagnostics."""
        return Command(
            self._speed,
            self._fis(phi),
            {
                "alpha_d": (pose.theta + phi + math.pi) % TWO_PI - math.pi,
                "phi": phi,
                "interval_lo": lo,
                "interval_hi": hi,
                "n_danger": n_danger,
            },
        )

    def _step(self) -> _Step | None:
        """The last step as a :class:`_Step` (the scan path stores the raw result)."""
        st = self._last
        if st is None or isinstance(st, _Step):
            return st
        x, y, theta, D, result, phi = st
        dlo, dhi, vlo, vhi, k = unpack(result) if isinstance(result, np.ndarray) else result
        return _Step(x, y, theta, D, (dlo, dhi), (vlo, vhi), k if dlo else -1, phi)

    def overlay(self) -> list:
        """Circle C, danger/vacant/chosen intervals as wedges and alpha_d as an arrow."""
        from navsim.overlay import Arrow, Circle, Wedge

        st = self._step()
        if st is None:
            return []
        R = 0.5 * st.diameter
        c, s = math.cos(st.theta), math.sin(st.theta)
        out: list = [Circle(st.x + R * c, st.y + R * s, R, role="circle")]
        for role, (a, b) in (("danger", st.danger), ("vacant", st.vacant)):
            for a0, a1 in zip(a, b, strict=True):
                out.append(Wedge(st.x, st.y, st.diameter, st.theta + a0, st.theta + a1, role))
        if st.chosen >= 0:
            a0, a1 = st.vacant[0][st.chosen], st.vacant[1][st.chosen]
            out.append(Wedge(st.x, st.y, st.diameter, st.theta + a0, st.theta + a1, "chosen"))
        ad = st.theta + st.phi
        out.append(Arrow(st.x, st.y, st.x + R * math.cos(ad), st.y + R * math.sin(ad), "desired"))
        return out
