"""fuzzy-vfh+ in scan perception: obstacle points, and their velocities from successive scans.

The paper assumes circular obstacles. A range scan shows each one as a run of hits, so the
velocity of a moving disc can be estimated without ids, from the scans alone:

1. :func:`scan_points`: every ray with a hit gives a point in the robot frame (x ahead);
2. :func:`scan_clusters`: runs of adjacent rays whose points are at most ``gap`` apart
   (joined across the seam of a 360 deg scan) are one obstacle each;
3. :func:`fit_circle`: a cluster of at least three points gets the least-squares circle
   through them (Kasa's algebraic fit, solved by Cramer's rule); a cluster whose circle is
   too large, too small or fits badly (a wall, a box, two discs seen as one) keeps no
   velocity;
4. :func:`associate`: each fitted centre, in the world frame, is matched to the nearest
   centre of the previous scan predicted forward by its velocity, within ``gate``; the
   velocity is the centre's displacement over the time between the scans, smoothed
   exponentially (``smoothing`` = weight of the new measurement), and speeds below
   ``deadband`` count as 0 (a static disc's fitted centre moves by rounding only).

Every point of a cluster carries its cluster's velocity (robot frame); points without one are
static. :func:`track_scan` chains the steps and :func:`circles_and_rest` gives the guard's
obstacles; they are the readable twin of the numba kernel
:func:`controllers._fuzzy_vfh_plus_track_kernel.track_scan_kernel`, which
:func:`scan_obstacles` calls unless ``compiled=False``. :func:`disc_obstacles` gives the
same arrays from the disc detector. Reference: I. Kasa, "A circle fitting procedure and its
error analysis", IEEE Trans. Instrum. Meas. 25(1):8-14, 1976.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from controllers._fuzzy_vfh_plus_track_kernel import track_scan_kernel

#: Columns of a track table (world frame): centre x, y [m], velocity vx, vy [m/s], radius [m].
TRACK_COLUMNS = 5


def scan_points(
    r: np.ndarray, c: np.ndarray, s: np.ndarray, ox: float, oy: float, max_range: float
) -> tuple[list[int], list[float], list[float]]:
    """Ray indices and robot-frame points (x ahead) [m] of the rays that hit something.

    >>> scan_points(np.array([0.05, 0.1]), np.array([1.0, 0.0]), np.array([0.0, 1.0]), 0.0, 0.0, 0.1)
    ([0], [0.05], [0.0])
    """
    idx, px, py = [], [], []
    for i, ri in enumerate(r.tolist()):
        if ri < max_range:
            idx.append(i)
            px.append(ox + ri * float(c[i]))
            py.append(oy + ri * float(s[i]))
    return idx, px, py


def scan_clusters(
    idx: list[int], px: list[float], py: list[float], n_rays: int, gap: float, closed: bool
) -> list[int]:
    """Cluster label of every hit: runs of adjacent rays with points at most ``gap`` apart.

    ``closed``: the scan covers 360 deg, so the last ray neighbours the first (a run across
    the seam gets the label of the run that starts at ray 0).

    >>> scan_clusters([0, 1, 3, 71], [0.05, 0.05, 0.0, 0.05], [0.0, 0.004, 0.05, -0.004], 72, 0.01, True)
    [0, 0, 1, 0]
    """
    labels: list[int] = []
    k = -1
    for j in range(len(idx)):
        if j == 0 or not _near(idx, px, py, j - 1, j, gap):
            k += 1
        labels.append(k)
    m = len(idx)
    if closed and m > 1 and k > 0 and idx[0] == 0 and idx[m - 1] == n_rays - 1:
        if _near(idx, px, py, m - 1, 0, gap, seam=True):
            last = labels[m - 1]
            labels = [0 if lab == last else lab for lab in labels]
    return labels


def _near(
    idx: list[int], px: list[float], py: list[float], a: int, b: int, gap: float, seam: bool = False
) -> bool:
    """Hits a and b are on adjacent rays (``seam``: the last and the first) and close."""
    if not seam and idx[b] != idx[a] + 1:
        return False
    dx, dy = px[b] - px[a], py[b] - py[a]
    return dx * dx + dy * dy <= gap * gap


def fit_circle(xs: list[float], ys: list[float]) -> tuple[float, float, float, float]:
    """Least-squares circle (Kasa) through >= 3 points: centre x, y, radius, RMS residual [m].

    Minimises sum (x^2 + y^2 + D x + E y + F)^2 over D, E, F (normal equations about the
    points' mean, solved by Cramer's rule); NaNs for fewer than three points or collinear
    ones.

    >>> cx, cy, R, rms = fit_circle([1.0, 0.0, -1.0], [0.0, 1.0, 0.0])
    >>> round(cx, 12) + 0.0, round(cy, 12) + 0.0, round(R, 12), rms < 1e-12
    (0.0, 0.0, 1.0, True)
    """
    n = len(xs)
    if n < 3:
        return math.nan, math.nan, math.nan, math.nan
    mx = sum(xs) / n
    my = sum(ys) / n
    suu = suv = svv = suuu = svvv = suvv = svuu = 0.0
    for x, y in zip(xs, ys, strict=True):
        u, v = x - mx, y - my
        uu, vv = u * u, v * v
        suu += uu
        suv += u * v
        svv += vv
        suuu += uu * u
        svvv += vv * v
        suvv += u * vv
        svuu += v * uu
    det = suu * svv - suv * suv
    if not abs(det) > 1e-30:
        return math.nan, math.nan, math.nan, math.nan
    bu = 0.5 * (suuu + suvv)
    bv = 0.5 * (svvv + svuu)
    uc = (bu * svv - bv * suv) / det
    vc = (bv * suu - bu * suv) / det
    R = math.sqrt(uc * uc + vc * vc + (suu + svv) / n)
    cx, cy = uc + mx, vc + my
    sq = 0.0
    for x, y in zip(xs, ys, strict=True):
        e = float(np.hypot(x - cx, y - cy)) - R
        sq += e * e
    return cx, cy, R, math.sqrt(sq / n)


def associate(
    cx: float,
    cy: float,
    prev: np.ndarray,
    dt: float,
    gate: float,
    smoothing: float,
    deadband: float,
) -> tuple[float, float]:
    """Velocity [m/s] of a fitted centre (world frame) from the previous scan's tracks.

    The nearest previous centre predicted forward by its velocity, within ``gate`` [m];
    no match (or ``dt`` <= 0): (0, 0), a new track.

    >>> prev = np.array([[0.0, 0.0, 0.1, 0.0, 0.02]])
    >>> [round(float(v), 12) for v in associate(0.006, 0.0, prev, 0.05, 0.01, 1.0, 0.0)]
    [0.12, 0.0]
    """
    best, bj = gate * gate, -1
    if dt > 0.0:
        for j in range(prev.shape[0]):
            ex = cx - (prev[j, 0] + prev[j, 2] * dt)
            ey = cy - (prev[j, 1] + prev[j, 3] * dt)
            d2 = ex * ex + ey * ey
            if d2 <= best:
                best, bj = d2, j
    if bj < 0:
        return 0.0, 0.0
    mvx = (cx - prev[bj, 0]) / dt
    mvy = (cy - prev[bj, 1]) / dt
    vx = prev[bj, 2] + smoothing * (mvx - prev[bj, 2])
    vy = prev[bj, 3] + smoothing * (mvy - prev[bj, 3])
    if vx * vx + vy * vy < deadband * deadband:
        return 0.0, 0.0
    return vx, vy


def track_scan(  # noqa: PLR0913
    r: np.ndarray,
    geom: np.ndarray,
    max_range: float,
    pose: tuple[float, float, float],
    closed: bool,
    prev: np.ndarray,
    dt: float,
    shape: tuple[float, float, float, float],
    filt: tuple[float, float, float, float],
) -> tuple[np.ndarray, np.ndarray, list[bool]]:
    """Points with velocities from one scan, and the new tracks.

    Args:
        r: the ranges [m].
        geom: (5, n) per-ray constants (angles, cos, sin, ...) of
            :func:`controllers._fuzzy_vfh_common.ray_geometry`, of which cos and sin are used.
        max_range: the scan's range [m] (a ray at it saw nothing).
        pose: the robot's x, y [m] and heading [rad] (world frame).
        closed: the scan covers 360 deg.
        prev: the previous scan's tracks, (k, :data:`TRACK_COLUMNS`) (world frame).
        dt: time since the previous scan [s] (<= 0: no velocities).
        shape: (origin x, origin y, gap, tolerance) [m]: the sensor's mount, the largest
            distance between neighbouring points of one obstacle, and the largest RMS
            residual of an accepted circle.
        filt: (largest radius [m], gate [m], smoothing [-], deadband [m/s]): the largest
            circle taken for a disc, and the association's parameters (:func:`associate`).

    Returns:
        (points, tracks, fitted): points (5, m) robot frame: x, y [m], radius 0, vx, vy
        [m/s]; tracks (k', :data:`TRACK_COLUMNS`) world frame, one per accepted circle;
        fitted: per point, whether an accepted circle explains it.
    """
    ox, oy, gap, tol = shape
    r_max, gate, smoothing, deadband = filt
    idx, px, py = scan_points(r, geom[1], geom[2], ox, oy, max_range)
    labels = scan_clusters(idx, px, py, r.shape[0], gap, closed)
    m = len(idx)
    pts = np.zeros((5, m))
    pts[0, :] = px
    pts[1, :] = py
    x, y, th = pose
    c, s = math.cos(th), math.sin(th)
    tracks = []
    fitted = [False] * m
    n_clusters = max(labels) + 1 if m else 0
    for k in range(n_clusters):
        members = [j for j in range(m) if labels[j] == k]
        cx, cy, R, rms = fit_circle([px[j] for j in members], [py[j] for j in members])
        if not (R <= r_max and rms <= tol):
            continue
        wx, wy = x + c * cx - s * cy, y + s * cx + c * cy
        vx, vy = associate(wx, wy, prev, dt, gate, smoothing, deadband)
        tracks.append((wx, wy, vx, vy, R))
        lvx, lvy = c * vx + s * vy, -s * vx + c * vy
        for j in members:
            pts[3, j] = lvx
            pts[4, j] = lvy
            fitted[j] = True
    table = np.array(tracks, dtype=float).reshape(-1, TRACK_COLUMNS)
    return pts, table, fitted


def circles_and_rest(
    pts: np.ndarray, tracks: np.ndarray, fitted: list[bool], pose: tuple[float, float, float]
) -> np.ndarray:
    """The guard's obstacles (5, n): the tracked circles, then the points no circle explains.

    Robot frame; the unexplained points have radius 0 and no velocity.
    """
    x, y, th = pose
    c, s = math.cos(th), math.sin(th)
    rest = [j for j in range(pts.shape[1]) if not fitted[j]]
    out = np.zeros((5, tracks.shape[0] + len(rest)))
    for k in range(tracks.shape[0]):
        dx, dy = tracks[k, 0] - x, tracks[k, 1] - y
        vx, vy = tracks[k, 2], tracks[k, 3]
        out[:, k] = (
            c * dx + s * dy,
            -s * dx + c * dy,
            tracks[k, 4],
            c * vx + s * vy,
            -s * vx + c * vy,
        )
    for i, j in enumerate(rest):
        out[0, tracks.shape[0] + i] = pts[0, j]
        out[1, tracks.shape[0] + i] = pts[1, j]
    return out


def scan_obstacles(  # noqa: PLR0913
    r: np.ndarray,
    geom: np.ndarray,
    max_range: float,
    pose: tuple[float, float, float],
    closed: bool,
    prev: np.ndarray,
    dt: float,
    shape: tuple[float, float, float, float],
    filt: tuple[float, float, float, float],
    compiled: bool = True,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(points, tracks, the guard's obstacles): :func:`track_scan`, :func:`circles_and_rest`.

    The arguments are :func:`track_scan`'s; ``compiled``: through the numba kernel
    :func:`~controllers._fuzzy_vfh_plus_track_kernel.track_scan_kernel` (bitwise equal), else
    through the two twins.
    """
    if compiled:
        return track_scan_kernel(
            r, geom[1], geom[2], shape[0], shape[1], max_range, *pose, closed, prev, dt,
            shape[2], shape[3], *filt,
        )  # fmt: skip
    pts, tracks, fitted = track_scan(r, geom, max_range, pose, closed, prev, dt, shape, filt)
    return pts, tracks, circles_and_rest(pts, tracks, fitted, pose)


def disc_obstacles(discs: Any, pose: tuple[float, float, float], velocities: bool) -> np.ndarray:
    """The disc detector's discs as obstacles (5, n), robot frame (x ahead) [m, m/s].

    ``velocities`` False: every disc is taken as static.

    >>> from types import SimpleNamespace as D
    >>> disc_obstacles([D(x=1.0, y=2.0, radius=0.1, vx=0.5, vy=0.0)], (1.0, 1.0, math.pi / 2), True).round(12).tolist()
    [[1.0], [0.0], [0.1], [0.0], [-0.5]]
    """
    x, y, th = pose
    c, s = math.cos(th), math.sin(th)
    out = np.zeros((5, len(discs)))
    for j, d in enumerate(discs):
        dx, dy = d.x - x, d.y - y
        vx, vy = (d.vx, d.vy) if velocities else (0.0, 0.0)
        out[0, j] = c * dx + s * dy
        out[1, j] = -s * dx + c * dy
        out[2, j] = d.radius
        out[3, j] = c * vx + s * vy
        out[4, j] = -s * vx + c * vy
    return out
