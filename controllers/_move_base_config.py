"""The move_base configuration of ``move-base-dwa``: its values, their scaling, description.

The parameters are read as ROS would: the files of a move_base setup are loaded into one
parameter tree as BARN's ``move_base_DWA.launch`` loads them (``costmap_common_params.yaml``
into both the ``global_costmap`` and the ``local_costmap`` namespace;
``global_costmap_params.yaml``, ``local_costmap_params.yaml``, ``base_local_planner_params.yaml``
and ``move_base_params.yaml`` at the top; :mod:`controllers._move_base_params` reads the
files), then each component reads its keys from its namespace. Every value not given in a directory's files is BARN's stock value (the files of
``jackal_helper/configs/params/`` in the BARN challenge repository, written out in
:mod:`controllers._move_base_stock` with the file each comes from); keys BARN does not set
take the ROS package default, named as such. :func:`describe` lists every value with its source, and the keys read
but not modelled.

ROS facts the reading relies on (ROS navigation, noetic): a costmap with a ``plugins`` list
ignores the legacy ``static_map``, ``obstacle_range`` and ``raytrace_range`` keys at its top;
an observation source reads ``obstacle_range`` / ``raytrace_range`` from its own namespace
(defaults 2.5 / 3.0 m); TrajectoryPlannerROS finds ``controller_frequency`` by searching up
from its namespace (BARN sets it there: the DWA window period ``sim_period`` = 1/20 s);
``pdist_scale`` and ``gdist_scale`` are the deprecated names of ``path_distance_bias`` and
``goal_distance_bias`` and, with ``meter_scoring``, are multiplied by the costmap resolution
(``occdist_scale`` is not); ``clear_costmap_recovery`` clears only layers named in its
``layer_names`` (default ``["obstacles"]``).

The scoring weights are those the dynamic_reconfigure callback leaves (ros-planning/navigation,
base_local_planner/src/trajectory_planner_ros.cpp, ``TrajectoryPlannerROS::initialize`` starts
the server; dynamic_reconfigure's ``Server::setCallback`` calls ``reconfigureCB`` at once, which
calls ``TrajectoryPlanner::reconfigure`` in base_local_planner/src/trajectory_planner.cpp).
Since base_local_planner 1.16.0 (melodic; CHANGELOG "Make trajectory scoring scales
consistent", PR #698/#763 for issue #689) ``reconfigure`` multiplies only the two distance
biases by the resolution; 1.16.4 (PR #936) copies the deprecated ``pdist_scale``/``gdist_scale``
to the names the server reads, and 1.17.1 (PR #1000) dropped the last scaling of
``occdist_scale`` from ``initialize``. Kinetic's 1.15 ``reconfigure`` multiplied
``occdist_scale`` too (0.005 per cost unit for BARN); BARN's Singularity image builds on
``ros:melodic`` (no melodic or noetic release scales ``occdist_scale``).
Keys BARN leaves unset take BaseLocalPlanner.cfg's defaults there (``acc_lim_y``, ``y_vels``:
holonomic robots only), and BARN's values all lie within the .cfg's bounds (the server clamps).
TrajectoryPlannerROS's own ``max_rotational_vel`` (default 1.0 rad/s) serves only
``rotateToGoal``, which a navsim goal (no yaw) never reaches.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import yaml

from controllers._move_base_params import ConfigError, Reader, read_tree
from controllers._move_base_stock import STOCK, STOCK_IGNORED

__all__ = ["ConfigError", "StackConfig", "describe", "load_config", "read_tree", "scaled"]


@dataclass(frozen=True)
class CostmapConfig:
    """One costmap_2d costmap: grid, footprint, the obstacle and inflation layers (SI)."""

    name: str
    width: float  # [m]
    height: float  # [m]
    resolution: float  # [m] cell side
    origin_x: float  # [m] in the odom frame (the robot's start), ignored when rolling
    origin_y: float  # [m]
    rolling_window: bool
    update_frequency: float  # [Hz]
    footprint: tuple[tuple[float, float], ...]  # [m] the padded polygon, robot frame
    obstacle_layer: str  # its name (what a clearing recovery matches)
    obstacle_range: float  # [m] marking range of the laser source
    raytrace_range: float  # [m] clearing range
    marking: bool
    clearing: bool
    footprint_clearing: bool  # obstacles inside the padded footprint are cleared
    inflation_radius: float  # [m]
    cost_scaling_factor: float  # [1/m]


@dataclass(frozen=True)
class LocalPlannerConfig:
    """base_local_planner's TrajectoryPlannerROS (``dwa: true`` or trajectory rollout), SI."""

    acc_lim_x: float  # [m/s^2]
    acc_lim_theta: float  # [rad/s^2]
    max_vel_x: float  # [m/s]
    min_vel_x: float  # [m/s]
    max_vel_theta: float  # [rad/s]
    min_vel_theta: float  # [rad/s]
    min_in_place_vel_theta: float  # [rad/s]
    escape_vel: float  # [m/s] the backing-up speed (negative)
    xy_goal_tolerance: float  # [m]
    yaw_goal_tolerance: float  # [rad]
    sim_time: float  # [s]
    sim_granularity: float  # [m]
    angular_sim_granularity: float  # [rad]
    vx_samples: int
    vtheta_samples: int
    sim_period: float  # [s] 1 / controller_frequency: the DWA window period
    path_distance_bias: float  # per cell (pdist_scale x resolution with meter_scoring)
    goal_distance_bias: float  # per cell
    occdist_scale: float  # per cost unit (0-254)
    heading_lookahead: float  # [m]
    dwa: bool
    simple_attractor: bool
    oscillation_reset_dist: float  # [m]
    escape_reset_dist: float  # [m]
    escape_reset_theta: float  # [rad]
    prune_plan: bool


@dataclass(frozen=True)
class MoveBaseConfig:
    """move_base's loop, patience, recovery behaviours, and navfn's and the recoveries' keys."""

    controller_frequency: float  # [Hz]
    controller_patience: float  # [s]
    planner_frequency: float  # [Hz]
    planner_patience: float  # [s]
    oscillation_timeout: float  # [s] 0: off
    oscillation_distance: float  # [m]
    recovery_behavior_enabled: bool
    clearing_rotation_allowed: bool
    conservative_reset_dist: float  # [m]
    clear_layer_names: tuple[str, ...]
    rotate_sim_granularity: float  # [rad]
    rotate_frequency: float  # [Hz]
    navfn_tolerance: float  # [m]


@dataclass(frozen=True)
class StackConfig:
    """The whole stack's configuration, with where every value came from."""

    move_base: MoveBaseConfig
    local_planner: LocalPlannerConfig
    global_costmap: CostmapConfig
    local_costmap: CostmapConfig
    sources: tuple[tuple[str, str, str], ...]  # (parameter, value, source) read
    ignored: tuple[str, ...]  # keys present in the files but not modelled
    directory: str  # the directory read ("" for BARN's stock configuration)


def _footprint(r: Reader, ns: str) -> tuple[tuple[float, float], ...]:
    """The padded footprint polygon (costmap_2d: padding added away from the centre)."""
    pad = (
        r.get(f"{ns}/footprint_padding", float, "footprint_padding")
        if (f"{ns}/footprint_padding" in r.tree)
        else 0.01
    )
    if f"{ns}/footprint" in r.tree:
        raw, src = r.tree[f"{ns}/footprint"]
        r.used[f"{ns}/footprint"] = (raw, src)
        pts = yaml.safe_load(raw) if isinstance(raw, str) else raw
        try:
            poly = [(float(x), float(y)) for x, y in pts]
        except (TypeError, ValueError):
            raise ConfigError(f"{src}: {ns}/footprint must be a list of [x, y] points") from None
        if len(poly) < 3:
            raise ConfigError(f"{src}: {ns}/footprint needs at least 3 points")
    elif f"{ns}/robot_radius" in r.tree:
        rad = r.get(f"{ns}/robot_radius", float)
        poly = [
            (rad * math.cos(2 * math.pi * i / 16), rad * math.sin(2 * math.pi * i / 16))
            for i in range(16)
        ]
    else:
        raise ConfigError(f"{ns}: neither footprint nor robot_radius is set")
    sign = lambda v: 1.0 if v > 0 else (-1.0 if v < 0 else 0.0)  # noqa: E731 (ROS's sign0)
    return tuple((x + sign(x) * pad, y + sign(y) * pad) for x, y in poly)


def _layers(r: Reader, ns: str) -> tuple[str, str]:
    """The names of the costmap's one obstacle layer and one inflation layer."""
    plugins = r.get(f"{ns}/plugins", list)
    obstacle, inflation = [], []
    for p in plugins:
        if not isinstance(p, dict) or "name" not in p or "type" not in p:
            raise ConfigError(f"{ns}/plugins: every entry needs a name and a type, got {p!r}")
        t = str(p["type"])
        if t.endswith("::ObstacleLayer"):
            obstacle.append(str(p["name"]))
        elif t.endswith("::InflationLayer"):
            inflation.append(str(p["name"]))
        else:
            raise ConfigError(
                f"{ns}: layer {p['name']!r} of type {t} is not modelled (navsim models one "
                "costmap_2d::ObstacleLayer and one costmap_2d::InflationLayer)"
            )
    if len(obstacle) != 1 or len(inflation) != 1:
        raise ConfigError(f"{ns}: expected one ObstacleLayer and one InflationLayer in plugins")
    return obstacle[0], inflation[0]


def _costmap(r: Reader, ns: str) -> CostmapConfig:
    obs, inf = _layers(r, ns)
    sources = r.get(f"{ns}/{obs}/observation_sources", str).split()
    scans = [s for s in sources if r.get(f"{ns}/{obs}/{s}/data_type", str) == "LaserScan"]
    if len(sources) != 1 or len(scans) != 1:
        raise ConfigError(f"{ns}/{obs}: expected one observation source of data_type LaserScan")
    s = f"{ns}/{obs}/{scans[0]}"
    if r.get(f"{ns}/{obs}/track_unknown_space", bool, "track_unknown_space"):
        raise ConfigError(f"{ns}/{obs}: track_unknown_space: true is not modelled")
    if r.get(f"{s}/inf_is_valid", bool, "inf_is_valid"):
        raise ConfigError(f"{s}: inf_is_valid: true is not modelled")
    rolling = r.get(f"{ns}/rolling_window", bool)
    return CostmapConfig(
        name=ns,
        width=r.get(f"{ns}/width", float),
        height=r.get(f"{ns}/height", float),
        resolution=r.get(f"{ns}/resolution", float),
        origin_x=0.0 if rolling else r.get(f"{ns}/origin_x", float),
        origin_y=0.0 if rolling else r.get(f"{ns}/origin_y", float),
        rolling_window=rolling,
        update_frequency=r.get(f"{ns}/update_frequency", float),
        footprint=_footprint(r, ns),
        obstacle_layer=obs,
        obstacle_range=r.get(f"{s}/obstacle_range", float),
        raytrace_range=r.get(f"{s}/raytrace_range", float),
        marking=r.get(f"{s}/marking", bool),
        clearing=r.get(f"{s}/clearing", bool),
        footprint_clearing=r.get(
            f"{ns}/{obs}/footprint_clearing_enabled", bool, "footprint_clearing_enabled"
        ),
        inflation_radius=r.get(f"{ns}/{inf}/inflation_radius", float),
        cost_scaling_factor=r.get(f"{ns}/{inf}/cost_scaling_factor", float, "cost_scaling_factor"),
    )


def _local_planner(r: Reader, resolution: float) -> LocalPlannerConfig:
    ns = "TrajectoryPlannerROS"
    g = lambda k, kind=float, d=None: r.get(f"{ns}/{k}", kind, d)  # noqa: E731
    for key, bad in (("holonomic_robot", True), ("heading_scoring", True)):
        if g(key, bool) is bad:
            raise ConfigError(f"{ns}/{key}: true is not modelled")
    meter = g("meter_scoring", bool)
    freq = (
        g("controller_frequency")
        if f"{ns}/controller_frequency" in r.tree
        else r.get("controller_frequency", float)
    )
    return LocalPlannerConfig(
        acc_lim_x=g("acc_lim_x"),
        acc_lim_theta=g("acc_lim_theta"),
        max_vel_x=g("max_vel_x"),
        min_vel_x=g("min_vel_x"),
        max_vel_theta=g("max_vel_theta"),
        min_vel_theta=g("min_vel_theta"),
        min_in_place_vel_theta=g("min_in_place_vel_theta"),
        escape_vel=g("escape_vel"),
        xy_goal_tolerance=g("xy_goal_tolerance"),
        yaw_goal_tolerance=g("yaw_goal_tolerance"),
        sim_time=g("sim_time"),
        sim_granularity=g("sim_granularity"),
        angular_sim_granularity=g("angular_sim_granularity"),
        vx_samples=max(1, g("vx_samples", int)),
        vtheta_samples=max(1, g("vtheta_samples", int)),
        sim_period=1.0 / freq if freq > 0 else 0.05,
        path_distance_bias=g("pdist_scale") * (resolution if meter else 1.0),
        goal_distance_bias=g("gdist_scale") * (resolution if meter else 1.0),
        occdist_scale=g("occdist_scale"),
        heading_lookahead=g("heading_lookahead"),
        dwa=g("dwa", bool),
        simple_attractor=g("simple_attractor", bool),
        oscillation_reset_dist=g("oscillation_reset_dist"),
        escape_reset_dist=g("escape_reset_dist"),
        escape_reset_theta=g("escape_reset_theta"),
        prune_plan=g("prune_plan", bool, "prune_plan"),
    )


def _move_base(r: Reader) -> MoveBaseConfig:
    for key, want in (("base_global_planner", "navfn/NavfnROS"),
                      ("base_local_planner", "base_local_planner/TrajectoryPlannerROS")):  # fmt: skip
        if r.get(key, str) != want:
            raise ConfigError(f"{key}: only {want} is modelled, got {r.tree[key][0]!r}")
    return MoveBaseConfig(
        controller_frequency=r.get("controller_frequency", float),
        controller_patience=r.get("controller_patience", float),
        planner_frequency=r.get("planner_frequency", float),
        planner_patience=r.get("planner_patience", float),
        oscillation_timeout=r.get("oscillation_timeout", float),
        oscillation_distance=r.get("oscillation_distance", float),
        recovery_behavior_enabled=r.get("recovery_behavior_enabled", bool),
        clearing_rotation_allowed=r.get("clearing_rotation_allowed", bool),
        conservative_reset_dist=r.get("conservative_reset_dist", float),
        clear_layer_names=tuple(
            map(str, r.get("conservative_reset/layer_names", list, "layer_names"))
        ),
        rotate_sim_granularity=r.get("rotate_recovery/sim_granularity", float, "sim_granularity"),
        rotate_frequency=r.get("rotate_recovery/frequency", float, "frequency"),
        navfn_tolerance=r.get("NavfnROS/default_tolerance", float, "default_tolerance"),
    )


def load_config(directory: str | None = None) -> StackConfig:
    """The stack's configuration: BARN's stock values, overridden by ``directory``'s files.

    Raises:
        ConfigError: for unreadable files, wrong types, or settings navsim does not model.
    """
    r = Reader(read_tree(directory))
    local = _costmap(r, "local_costmap")
    cfg = StackConfig(
        move_base=_move_base(r),
        local_planner=_local_planner(r, local.resolution),
        global_costmap=_costmap(r, "global_costmap"),
        local_costmap=local,
        sources=tuple((k, repr(v), src) for k, (v, src) in sorted(r.used.items())),
        ignored=tuple(
            sorted(
                k
                for k, (_, src) in r.tree.items()
                if k not in r.used and src not in {s for _, s in STOCK.values()}
            )
        ),  # fmt: skip
        directory="" if directory is None else str(directory),
    )
    return cfg


def scaled(cfg: StackConfig, s: float) -> StackConfig:
    """The configuration with every length and speed times ``s`` (times and angles kept).

    Costs per cell and per cost unit are unchanged, so a robot ``s`` times the Jackal's size
    and speed sees the same grids and scores; ``cost_scaling_factor`` [1/m] is divided by s.
    """
    if s == 1.0:
        return cfg
    lengths_cm = {"width", "height", "resolution", "origin_x", "origin_y", "obstacle_range",
                  "raytrace_range", "inflation_radius"}  # fmt: skip
    lengths_lp = {"acc_lim_x", "max_vel_x", "min_vel_x", "escape_vel", "xy_goal_tolerance",
                  "sim_granularity", "heading_lookahead", "oscillation_reset_dist",
                  "escape_reset_dist"}  # fmt: skip

    def cm(c: CostmapConfig) -> CostmapConfig:
        kw = {f.name: getattr(c, f.name) for f in fields(c)}
        kw.update({k: kw[k] * s for k in lengths_cm})
        kw["footprint"] = tuple((x * s, y * s) for x, y in c.footprint)
        kw["cost_scaling_factor"] = c.cost_scaling_factor / s
        return CostmapConfig(**kw)

    lp = {f.name: getattr(cfg.local_planner, f.name) for f in fields(cfg.local_planner)}
    lp.update({k: lp[k] * s for k in lengths_lp})
    mb = {f.name: getattr(cfg.move_base, f.name) for f in fields(cfg.move_base)}
    mb["oscillation_distance"] *= s
    mb["conservative_reset_dist"] *= s
    mb["navfn_tolerance"] *= s
    return StackConfig(
        move_base=MoveBaseConfig(**mb),
        local_planner=LocalPlannerConfig(**lp),
        global_costmap=cm(cfg.global_costmap),
        local_costmap=cm(cfg.local_costmap),
        sources=cfg.sources,
        ignored=cfg.ignored,
        directory=cfg.directory,
    )


def describe(cfg: StackConfig) -> str:
    """Every value read, ``parameter = value  [source]``, then the keys not modelled."""
    where = cfg.directory or "BARN's stock configuration (jackal_helper, the-barn-challenge)"
    lines = [f"move-base-dwa configuration: {where}", ""]
    width = max(len(k) for k, _, _ in cfg.sources)
    for k, v, src in cfg.sources:
        lines.append(f"  {k:<{width}} = {v:<14} [{src}]")
    lines += ["", "derived:"]
    for c in (cfg.global_costmap, cfg.local_costmap):
        lines.append(
            f"  {c.name}: padded footprint {[tuple(round(v, 4) for v in p) for p in c.footprint]} m"
        )
    lp = cfg.local_planner
    lines.append(
        f"  TrajectoryPlannerROS: sim_period {lp.sim_period:g} s, path_distance_bias "
        f"{lp.path_distance_bias:g} and goal_distance_bias {lp.goal_distance_bias:g} per cell "
        f"(meter_scoring: x resolution), occdist_scale {lp.occdist_scale:g} per cost unit"
    )
    if cfg.directory:
        lines += ["", "keys in the files that are not modelled:"]
        lines += [f"  {k}" for k in cfg.ignored] or ["  (none)"]
    else:
        lines += ["", "keys of BARN's files that are not modelled:"]
        lines += [f"  {k}: {why}" for k, why in STOCK_IGNORED.items()]
    return "\n".join(lines)
