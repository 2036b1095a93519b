"""Pieces of the paper's method that fuzzy-vfh and fuzzy-vfh+ share: C's size, Table 1, the scan.

Reference: "Fuzzy logic controller for mobile robot navigation to avoid dynamic and static
obstacles": circle C of diameter D_c = r_r + s_r (eq. 2), the seven Gaussian sets and Table
1's rules with weighted-average output (eq. 9). Both controllers import these helpers (the
algorithm modules never import each other):

* :func:`circle_diameter`: D_c from the parameters, the robot and the scan, including the
  choice of how much of C is sensed (:func:`sensed_diameter`);
* :func:`build_fis`: Table 1 as a :class:`~controllers.fuzzy.SingletonFIS`;
* :func:`ray_geometry`: the per-ray constants of the "hit inside C" test;
* :class:`PaperParams`: the paper's parameters, the base of both controllers' ``Params``;
* :class:`PerceptionError`: the observation lacks what a perception mode needs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np

from controllers.fuzzy import SingletonFIS, sigma_for_crossing
from navsim.control import RangeScan
from navsim.errors import NavsimError

TWO_PI = 2.0 * math.pi
#: The paper's sensor range per robot radius (10 cm / 2.75 cm): caps the default s_r.
SENSOR_RANGE_PER_RADIUS = 0.10 / 0.0275


class PerceptionError(NavsimError, ValueError):
    """The observation lacks what the chosen perception mode needs."""


class FisParams(Protocol):
    """The membership and singleton parameters :func:`build_fis` reads (radians, rad/s)."""

    mf_small: float
    mf_medium: float
    mf_large: float
    mf_sigma: float | None
    w_big: float | None
    w_zero: float


class CircleParams(Protocol):
    """The parameters :func:`circle_diameter` reads (metres)."""

    circle_diameter: float | None
    sensor_range: float | None
    sense_all_of_c: bool


@dataclass(frozen=True)
class PaperParams:
    """The paper's parameters, shared by fuzzy-vfh and fuzzy-vfh+ (SI units, radians).

    Each controller's ``Params`` extends this; fuzzy-vfh re-declares ``tie_break`` and
    ``sense_all_of_c`` to record them only when set, and both check ``tie_break`` against
    ``_fuzzy_vfh_intervals.TIE_BREAKS`` (a sibling module this one cannot import).

    Attributes:
        perception: ``"scan"`` (danger intervals from range-scan hits inside C) or
            ``"discs"`` (exact circle-circle intersection with ``obs.discs``; needs the
            scenario's disc detector).
        selection: ``"orientation"`` (the paper: in a danger interval, take the vacant
            interval closest to the current heading) or ``"target"`` (VFH-style: the vacant
            interval closest to the target bearing, in every case).
        speed: constant linear speed v [m/s]; None: the robot's ``nominal_speed``.
        sensor_range: s_r in eq. (2) [m]; None: the scan's ``max_range``, capped at the
            paper's 10 cm / 2.75 cm = 3.64 robot radii (so a 30 m lidar does not make C
            30 m wide; for the Khepera the cap is exactly its 0.10 m range).
        circle_diameter: D_c [m]; None: r_r + s_r (eq. 2).
        robot_radius: r_r [m]; None: the robot's circumradius.
        width_margin: required clearance of the path along an interval's middle, in robot
            radii [-]. A choice: the paper compares "the interval width and the robot
            diameter"; 1 (default) adds a margin of one robot radius, 0 is the literal test.
        mf_small: centre of NS/PS [rad] (reconstruction: pi/6).
        mf_medium: centre of NM/PM [rad] (reconstruction: pi/3).
        mf_large: centre of NL/PL [rad] (reconstruction: pi/2); the input saturates here.
        mf_sigma: width of every set [rad]; None: neighbours cross at 0.5 for the spacing
            ``mf_small`` (12.7 deg by default).
        w_big: the PB singleton [rad/s] (NB = -PB); None: the robot's ``max_yaw_rate``.
        w_zero: the Z singleton [rad/s].
        tie_break: candidates equally distant from the heading (a choice; the paper is
            silent): ``"target"`` (default: the one nearer the target, then the left one),
            ``"left"`` or ``"right"``.
        sense_all_of_c: a choice. False (default): D_c = r_r + s_r even where C reaches
            beyond the sensor (the Khepera's scan and disc detector reach 10 cm from the
            robot centre, C 12.75 cm: its outer part is never sensed and counts as vacant).
            True: D_c is capped at the largest circle the scan sees whole (10 cm).
    """

    perception: Literal["scan", "discs"] = "scan"
    selection: Literal["orientation", "target"] = "orientation"
    speed: float | None = None
    sensor_range: float | None = None
    circle_diameter: float | None = None
    robot_radius: float | None = None
    width_margin: float = 1.0
    mf_small: float = math.pi / 6
    mf_medium: float = math.pi / 3
    mf_large: float = math.pi / 2
    mf_sigma: float | None = None
    w_big: float | None = None
    w_zero: float = 0.0
    tie_break: Literal["target", "left", "right"] = "target"
    sense_all_of_c: bool = False

    def __post_init__(self) -> None:
        """Reject inconsistent values of the paper's parameters."""
        if not 0.0 < self.mf_small < self.mf_medium < self.mf_large:
            raise ValueError("need 0 < mf_small < mf_medium < mf_large")
        for name in ("speed", "sensor_range", "circle_diameter", "robot_radius", "mf_sigma"):
            value = getattr(self, name)
            if value is not None and not value > 0:
                raise ValueError(f"{name} must be positive, got {value}")
        if self.width_margin < 0:
            raise ValueError(f"width_margin must be >= 0, got {self.width_margin}")


def build_fis(p: FisParams, w_max: float) -> SingletonFIS:
    """Table 1 as a :class:`SingletonFIS`: NL, NM, NS -> NB; Z -> Z; PS, PM, PL -> PB.

    Args:
        p: the membership centres ``mf_small`` < ``mf_medium`` < ``mf_large`` [rad], the
            width ``mf_sigma`` [rad] (None: neighbours cross at 0.5), the singleton
            ``w_big`` [rad/s] (None: ``w_max``) and ``w_zero`` [rad/s].
        w_max: the robot's yaw-rate limit [rad/s].

    >>> from types import SimpleNamespace as NS
    >>> p = NS(mf_small=math.pi / 6, mf_medium=math.pi / 3, mf_large=math.pi / 2,
    ...        mf_sigma=None, w_big=None, w_zero=0.0)
    >>> fis = build_fis(p, 2.0)
    >>> abs(fis(0.0)) < 1e-15, round(fis(math.pi / 4), 3), round(fis(-math.pi), 9)
    (True, 1.996, -2.0)
    """
    s, m, l = p.mf_small, p.mf_medium, p.mf_large
    sigma = p.mf_sigma if p.mf_sigma is not None else sigma_for_crossing(s)
    big = p.w_big if p.w_big is not None else w_max
    return SingletonFIS(
        centres=(-l, -m, -s, 0.0, s, m, l),
        sigmas=(sigma,) * 7,
        outputs=(-big, -big, -big, p.w_zero, big, big, big),
    )


def sensed_diameter(max_range: float, ox: float = 0.0, oy: float = 0.0) -> float:
    """The largest D_c for which all of C lies within ``max_range`` of the sensor [m].

    C (diameter D, through the robot centre, centred D/2 ahead) lies inside the disc of
    radius m about the sensor at (ox, oy) iff |(D/2 - ox, -oy)| + D/2 <= m, i.e.
    D <= (m^2 - ox^2 - oy^2) / (m - ox). For a sensor at the robot centre D <= m.

    >>> round(sensed_diameter(0.10), 12)
    0.1
    >>> round(sensed_diameter(0.10, 0.02, 0.0), 6)  # a sensor ahead sees further ahead
    0.12
    """
    if max_range <= ox:
        return 0.0
    return max(0.0, (max_range * max_range - ox * ox - oy * oy) / (max_range - ox))


def circle_diameter(p: CircleParams, r_r: float, scan: RangeScan | None, name: str) -> float:
    """D_c [m]: ``circle_diameter``, or r_r + s_r (eq. 2), capped when all of C must be sensed.

    s_r is ``sensor_range`` or, when None, the scan's ``max_range`` capped at the paper's
    10 cm / 2.75 cm = 3.64 robot radii. With ``sense_all_of_c`` the result is at most
    :func:`sensed_diameter` of the scan, so no part of C lies beyond the sensor's reach.

    Raises:
        PerceptionError: when D_c depends on a scan and there is none.
    """
    if p.circle_diameter is not None and not p.sense_all_of_c:
        return p.circle_diameter
    if scan is None:
        raise PerceptionError(
            f"{name}: no range scan to take s_r from; set sensor_range or circle_diameter "
            "(and sense_all_of_c=false), or give the scenario a sensor"
        )
    if p.circle_diameter is not None:
        D = p.circle_diameter
    else:
        s_r = p.sensor_range
        if s_r is None:
            s_r = min(scan.max_range, SENSOR_RANGE_PER_RADIUS * r_r)
        D = r_r + s_r
    if p.sense_all_of_c:
        D = min(D, sensed_diameter(scan.max_range, *scan.origin))
    return D


def ray_geometry(scan: RangeScan, D: float) -> tuple[np.ndarray, float, bool]:
    """Per-ray constants of the inside-C test, half the ray spacing [rad], sensor outside C.

    A hit at range r on the ray from origin o along u lies inside C iff
    r^2 + r (2 o.u - D u_x) + |o|^2 - D o_x < 0, i.e. between the roots r_lo < r < r_hi
    (r_hi capped at ``max_range``: a ray at ``max_range`` saw nothing). Returns the (5, n)
    array (angles, cos, sin, r_lo, r_hi), half the median ray spacing, and whether the sensor
    sits on or outside C (then r_lo matters).
    """
    a = scan.angles
    c, s = np.cos(a), np.sin(a)
    ox, oy = scan.origin
    b = 2.0 * (ox * c + oy * s) - D * c
    k = ox * ox + oy * oy - D * ox
    disc = b * b - 4.0 * k
    root = np.sqrt(np.maximum(disc, 0.0))
    r_lo = np.where(disc > 0.0, 0.5 * (-b - root), np.inf)
    r_hi = np.where(disc > 0.0, 0.5 * (-b + root), -np.inf)
    r_hi = np.minimum(r_hi, scan.max_range)
    half = 0.5 * float(np.median(np.diff(a))) if a.size > 1 else 0.0
    packed = np.ascontiguousarray(np.stack((a, c, s, r_lo, r_hi)), dtype=float)
    return packed, half, bool(k >= 0.0)


def relative_bearing(x: float, y: float, theta: float, gx: float, gy: float) -> float:
    """Bearing of (gx, gy) seen from (x, y) relative to the heading theta, in [-pi, pi) [rad].

    >>> round(relative_bearing(0.0, 0.0, math.pi / 2, 1.0, 0.0), 12)
    -1.570796326795
    """
    return (math.atan2(gy - y, gx - x) - theta + math.pi) % TWO_PI - math.pi
