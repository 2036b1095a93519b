"""Mapping <-> :class:`~navsim.specs.ScenarioSpec`: strict parsing with profiles, ids and checks.

:func:`parse_scenario` turns a mapping (as read from YAML) into a validated spec: robot and
sensor profiles are merged under the file's own values, obstacle ids are assigned, every
motion law is built once to check it can hold, and nothing may overlap the robot at its
start. :func:`dump_scenario` writes the YAML text that parses back into an equal spec.
Reading files and names is :mod:`navsim.scenario`'s job.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from typing import Any

import yaml

from navsim import specparse
from navsim.crowds import crowd_problem, random_crowd_problem
from navsim.errors import SpecError
from navsim.footprint import inradius, obstacle_clearance, point_distance
from navsim.motion import make_law
from navsim.specs import (
    ROBOT_PROFILES,
    SENSOR_PROFILES,
    AgentMotion,
    Bounce,
    ConstantVelocity,
    DiscDetectorSpec,
    Motion,
    Obstacle,
    Patrol,
    PolygonObstacle,
    RobotSpec,
    ScenarioSpec,
    SensorSpec,
    Sinusoid,
    arena_walls,
    is_moving,
)
from navsim.specs.bounds import BEAM_BYTES, BOUNDS, MOVER_BYTES, ROW_BYTES

RESERVED_ID_PREFIX = "arena-"  # the arena's walls: arena-bottom, -right, -top, -left


def _profile(raw: dict[Any, Any], table: dict[str, Any], what: str, where: str) -> str:
    """The mapping's ``profile`` (default ``khepera``), after checking its keys are names."""
    for k in raw:
        if not isinstance(k, str):
            specparse.fail(specparse.join(where, str(k)[:60]), "unknown key (keys are names)")
    name = raw.get("profile", "khepera")
    if not isinstance(name, str) or name not in table:
        specparse.fail(
            specparse.join(where, "profile"),
            f"unknown {what} profile {name!r}{specparse.suggest(str(name)[:60], list(table))}"[
                :300
            ],
        )
    return name


def _robot_with_profile(raw: Any, where: str) -> RobotSpec:
    if raw is None:
        return RobotSpec()
    if not isinstance(raw, dict):
        specparse.fail(where, f"expected a mapping, got {type(raw).__name__}")
    name = _profile(raw, ROBOT_PROFILES, "robot", where)
    base = specparse.to_plain(RobotSpec(profile=name, **ROBOT_PROFILES[name]))
    merged = {**base, **raw}
    for k in list(raw):
        if k.endswith("_deg"):  # a *_deg override replaces the profile's radian value
            merged.pop(k[:-4], None)
    return specparse.build(RobotSpec, merged, where)


def _sensor_with_profile(raw: Any, where: str) -> SensorSpec | None:
    if raw is None or raw is False:
        return None
    if not isinstance(raw, dict):
        specparse.fail(where, f"expected a mapping or null, got {type(raw).__name__}")
    name = _profile(raw, SENSOR_PROFILES, "sensor", where)
    raw = {k: v for k, v in raw.items() if k != "profile"}
    base = specparse.to_plain(SensorSpec(**SENSOR_PROFILES[name]))
    for k in list(raw):
        if k.endswith("_deg"):
            base.pop(k[:-4], None)
    return specparse.build(SensorSpec, {**base, **raw}, where)


def parse_scenario(raw: Any, where: str = "<scenario>") -> ScenarioSpec:
    """Validate a mapping (as read from YAML) into a :class:`ScenarioSpec`.

    Raises:
        SpecError: one line naming ``where``, the path and the problem.
    """
    if not isinstance(raw, dict):
        specparse.fail(where, f"expected a mapping at the top level, got {type(raw).__name__}")
    raw = dict(raw)
    robot = _robot_with_profile(raw.pop("robot", None), f"{where}: robot")
    has_sensor = "sensor" in raw
    sensor = _sensor_with_profile(raw.pop("sensor", None), f"{where}: sensor")
    if not has_sensor:
        sensor = SensorSpec()
    detector = raw.pop("disc_detector", None)
    if detector is True:
        detector = {}
    spec = specparse.build(ScenarioSpec, raw, f"{where}: ")
    dd = None
    if detector not in (None, False):
        dd = specparse.build(DiscDetectorSpec, detector, f"{where}: disc_detector")
    spec = dataclasses.replace(spec, robot=robot, sensor=sensor, disc_detector=dd)
    try:
        spec = dataclasses.replace(spec, obstacles=_assign_ids(spec))
    except SpecError as exc:
        raise SpecError(f"{where}: {exc}") from None
    problem = validate_scenario(spec)
    if problem:
        raise SpecError(f"{where}: {problem}")
    return spec


# --------------------------------------------------------------------------- obstacle ids
def _assign_ids(spec: ScenarioSpec) -> tuple[Obstacle, ...]:
    """Explicit obstacles with their ids (``o<i>`` when unnamed), after every id check."""
    seen = _id_owners(spec)
    out = []
    for i, ob in enumerate(spec.obstacles):
        out.append(dataclasses.replace(ob, id=f"o{i}") if not ob.id else ob)
    if spec.random is not None:
        for k, block in enumerate(spec.random.obstacles):
            if block.id_prefix.startswith(RESERVED_ID_PREFIX):
                raise SpecError(
                    f"random.obstacles[{k}].id_prefix: {block.id_prefix!r} starts with "
                    f"{RESERVED_ID_PREFIX!r}, reserved for the arena's walls"
                )
            for i in range(block.count):
                oid = spec.random.obstacle_id(k, i)
                if oid in seen:
                    raise SpecError(
                        f"random.obstacles[{k}]: its obstacle {i} would be named {oid!r} "
                        f"(id_prefix {block.id_prefix!r}), like {seen[oid]}; choose another "
                        "id_prefix"
                    )
                seen[oid] = f"random.obstacles[{k}] obstacle {i}"
    return tuple(out)


def _id_owners(spec: ScenarioSpec) -> dict[str, str]:
    """Every explicit obstacle's and wall's id -> where it comes from (unique, or SpecError)."""
    seen: dict[str, str] = {}
    if spec.arena is not None and spec.arena.walls:
        seen.update({w.id: "an arena wall" for w in arena_walls(spec.arena)})
    for i, ob in enumerate(spec.obstacles):
        if ob.id.startswith(RESERVED_ID_PREFIX):
            raise SpecError(
                f"obstacles[{i}].id: {ob.id!r} starts with {RESERVED_ID_PREFIX!r}, reserved "
                "for the arena's walls"
            )
        oid = ob.id or f"o{i}"
        if oid in seen:
            raise SpecError(f"obstacles[{i}].id: duplicate obstacle id {oid!r} (also {seen[oid]})")
        seen[oid] = f"obstacles[{i}]"
    return seen


def check_unique_ids(spec: ScenarioSpec, where: str) -> None:
    """Every obstacle id of a concrete spec, arena walls included, is unique (else SpecError)."""
    seen = {w.id for w in arena_walls(spec.arena)} if spec.arena and spec.arena.walls else set()
    for i, ob in enumerate(spec.obstacles):
        if ob.id in seen:
            raise SpecError(f"{where}: obstacles[{i}]: obstacle id {ob.id!r} is not unique")
        if ob.id:  # a spec built in Python may leave ids empty; parsed ones never do
            seen.add(ob.id)


# --------------------------------------------------------------------------- geometry checks
def validate_scenario(spec: ScenarioSpec) -> str | None:
    """Checks across fields of a (possibly random) spec; returns a problem or None.

    The start footprint inside the arena and clear of every obstacle, a reachable goal, motion
    laws that can hold and move, and the derived bounds of :mod:`navsim.specs.bounds`.
    """
    return (
        _arena_problem(spec)
        or _obstacle_problem(spec)
        or crowd_problem(spec)  # one period and one robot visibility per crowd
        or random_crowd_problem(spec)  # random.agents: in the arena, one crowd
        or derived_problem(spec)
    )


def _arena_problem(spec: ScenarioSpec) -> str | None:
    start, a, r = spec.start.pose, spec.arena, spec.robot
    if a is None:
        return None
    if not a.contains(spec.goal.x, spec.goal.y):
        return f"goal: ({spec.goal.x}, {spec.goal.y}) lies outside the arena"
    if r.shape == "disc" and not a.contains(start.x, start.y, r.radius):
        return f"start: the robot at ({start.x}, {start.y}) does not fit inside the arena"
    if r.shape != "disc":
        for cx, cy in r.footprint(start):
            if not a.contains(float(cx), float(cy)):
                return (
                    f"start: the robot's box at ({start.x}, {start.y}) heading "
                    f"{start.theta:.4g} rad crosses the arena's edge (corner "
                    f"({cx:.4g}, {cy:.4g}) lies outside)"
                )
    return None


def _obstacle_problem(spec: ScenarioSpec) -> str | None:
    start, r, goal = spec.start.pose, spec.robot, spec.goal
    for i, ob in enumerate(spec.obstacles):
        motion = getattr(ob, "motion", None)
        if motion is not None:
            try:
                make_law(motion, ob.x, ob.y, ob.bounding_radius, f"obstacles[{i}].motion")
            except SpecError as exc:
                return str(exc)
            if isinstance(motion, Patrol) and _patrol_length(ob.x, ob.y, motion) == 0.0:
                return (
                    f"obstacles[{i}].motion: the patrol has zero length (every waypoint is the "
                    f"obstacle's own position ({ob.x}, {ob.y})); give a waypoint elsewhere or "
                    "drop the motion"
                )
        gap = obstacle_clearance(ob, r, start)
        if gap < 0:
            name = ob.id or f"o{i}"
            return (
                f"obstacles[{i}]: obstacle {name!r} overlaps the robot at the start by {-gap:.4g} m"
            )
        if not is_moving(ob) and point_distance(ob, goal.x, goal.y) <= -goal.tolerance:
            return (
                f"goal: the goal disc (centre ({goal.x}, {goal.y}), tolerance {goal.tolerance} m) "
                f"lies entirely inside obstacles[{i}] {ob.id!r}: it can never be reached"
            )
    return None


def _patrol_length(x0: float, y0: float, motion: Patrol) -> float:
    """Length [m] of a patrol's path from (x0, y0) through its waypoints."""
    pts = [(x0, y0), *motion.waypoints]
    return sum(math.hypot(bx - ax, by - ay) for (ax, ay), (bx, by) in itertools.pairwise(pts))


# --------------------------------------------------------------------------- derived bounds
def derived_problem(spec: ScenarioSpec) -> str | None:
    """The first derived bound of :mod:`navsim.specs.bounds` that ``spec`` breaks, or None."""
    return (
        _clock_problem(spec)
        or _size_problem(spec)
        or _motion_problem(spec)
        or _random_problem(spec)
    )


def _clock_problem(spec: ScenarioSpec) -> str | None:
    lim = spec.limits
    problem = BOUNDS["physics_dt"].problem(
        lim.physics_dt,
        f"the physics step control_dt / physics_substeps = {lim.control_dt:g} / {lim.physics_substeps}",
    )
    if problem:
        return f"limits: {problem}"
    steps = lim.max_time / lim.control_dt * (2 if lim.timer_start_distance > 0 else 1)
    beams = spec.sensor.beams if spec.sensor is not None else 0
    moving = sum(1 for ob in spec.obstacles if is_moving(ob))
    if spec.random is not None:
        moving += sum(b.count for b in spec.random.obstacles if b.speed is not None)
    size = steps * (ROW_BYTES + BEAM_BYTES * beams + MOVER_BYTES * moving)
    problem = BOUNDS["recorded_bytes"].problem(
        size,
        f"what an episode records, {steps:,.0f} control steps x ({ROW_BYTES:,} B + {beams} beams "
        f"x {BEAM_BYTES} B + {moving} moving obstacles x {MOVER_BYTES} B),",
    )
    if problem:
        return f"limits: {problem}; shorten max_time, lengthen control_dt, or use fewer beams"
    return None


def _size_problem(spec: ScenarioSpec) -> str | None:
    total = len(spec.obstacles)
    if spec.random is not None:
        total += sum(b.count for b in spec.random.obstacles)
    problem = BOUNDS["obstacles"].problem(total, "the number of obstacles (explicit and random)")
    if problem:
        return f"obstacles: {problem}"
    for i, ob in enumerate(spec.obstacles):
        if isinstance(ob, PolygonObstacle):
            problem = BOUNDS["obstacle.extent"].problem(
                2 * inradius(ob), "twice the inscribed radius"
            )
            if problem:
                return f"obstacles[{i}].points: {problem}"
    sizes = [(spec.robot.inradius, "the robot")]
    sizes += [
        (inradius(ob), f"obstacles[{i}]") for i, ob in enumerate(spec.obstacles) if inradius(ob) > 0
    ]
    if spec.random is not None:
        sizes += [
            (b.size[0], f"random.obstacles[{k}]") for k, b in enumerate(spec.random.obstacles)
        ]
    smallest, who = min(sizes)
    slop = spec.physics.collision_slop
    problem = BOUNDS["slop_ratio"].problem(
        slop / smallest,
        f"collision_slop / the inscribed radius of {who} = {slop:g} m / {smallest:g} m",
    )
    return f"physics: {problem}" if problem else None


def top_speed(motion: Motion | AgentMotion) -> float:
    """The largest speed [m/s] a motion law reaches (an agent's: its ``max_speed``)."""
    if isinstance(motion, AgentMotion):
        return motion.top_speed
    if isinstance(motion, ConstantVelocity | Bounce):
        return math.hypot(*motion.velocity)
    if isinstance(motion, Sinusoid):
        return 2.0 * math.pi * motion.amplitude / motion.period
    return motion.speed  # Patrol


def _motion_problem(spec: ScenarioSpec) -> str | None:
    """The per-step motion rule of the robot (always: walls stay impassable) and the obstacles.

    ``physics.tunnelling_test`` lifts the obstacles' rule only.
    """
    dt, r = spec.limits.physics_dt, spec.robot
    turn = r.max_yaw_rate * r.circumradius if r.shape != "disc" else 0.0  # a corner's speed
    speed = min(r.max_speed, r.max_wheel_speed) + turn  # [m/s]
    problem = BOUNDS["step_motion"].problem(
        speed * dt / r.inradius,
        f"the robot's distance per physics step / its inscribed radius = {speed:g} m/s x "
        f"{dt:g} s / {r.inradius:g} m",
    ) or BOUNDS["drive_step" if r.shape == "disc" else "drive_step_box"].problem(
        r.traction_force / r.mass * dt * dt / r.inradius,
        f"the drive's pull per physics step / the robot's inscribed radius = "
        f"{r.traction_force:g} N / {r.mass:g} kg x ({dt:g} s)^2 / {r.inradius:g} m",
    )
    if problem:
        return f"robot: {problem}"
    if spec.physics.tunnelling_test:
        return None
    for i, ob in enumerate(spec.obstacles):
        motion = getattr(ob, "motion", None)
        if motion is not None:
            problem = _step_problem(top_speed(motion), dt, inradius(ob))
            if problem:
                return f"obstacles[{i}].motion: {problem}"
    for k, b in enumerate(spec.random.obstacles if spec.random is not None else ()):
        if b.speed is not None:
            problem = _step_problem(b.speed[1], dt, b.size[0])
            if problem:
                return f"random.obstacles[{k}].speed: {problem}"
    return None


def _step_problem(speed: float, dt: float, radius: float) -> str | None:
    """The per-step motion rule for an obstacle of inscribed ``radius`` [m] at ``speed`` [m/s]."""
    problem = BOUNDS["step_motion"].problem(
        speed * dt / radius,
        f"the distance per physics step / the inscribed radius = {speed:g} m/s x {dt:g} s / "
        f"{radius:g} m",
    )
    return (
        f"{problem}; for a deliberate tunnelling test set physics.tunnelling_test: true"
        if problem
        else None
    )


def _random_problem(spec: ScenarioSpec) -> str | None:
    """A random block that cannot fit by area alone (a necessary condition of placement)."""
    for k, b in enumerate(spec.random.obstacles if spec.random is not None else ()):
        x0, y0, x1, y1 = b.region
        smin, smax = b.size
        if b.count == 0 or x1 - x0 <= 2 * smax or y1 - y0 <= 2 * smax:
            continue
        reach = smax * (math.sqrt(2.0) if "box" in b.shapes else 1.0) + 0.5 * b.min_gap
        have = (x1 - x0 + 2 * reach) * (y1 - y0 + 2 * reach)
        need = b.count * math.pi * (smin + 0.5 * b.min_gap) ** 2
        if need > have:
            return (
                f"random.obstacles[{k}]: {b.count:,} {shape_words(b.shapes)} with min_gap "
                f"{b.min_gap:g} cannot fit in the region: they need at least {need:.3g} m^2, "
                f"the region offers {have:.3g} m^2; lower count or min_gap, or enlarge the region"
            )
    return None


def shape_words(shapes: tuple[str, ...]) -> str:
    """``discs``, ``boxes`` or ``obstacles``."""
    return {("disc",): "discs", ("box",): "boxes"}.get(tuple(sorted(set(shapes))), "obstacles")


def dump_scenario(spec: ScenarioSpec) -> str:
    """YAML text that :func:`parse_scenario` turns back into an equal spec."""
    dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml when present: ~3x faster
    return yaml.dump(spec.to_dict(), Dumper=dumper, sort_keys=False)
