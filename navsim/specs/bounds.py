"""Every size and rate bound of navsim's inputs, in one table: name -> (range, unit, reason).

A scenario file the project has never seen must give, within a few seconds and a few hundred
MB, either a correct run or one line with exit status 2. Each bound below keeps one way of
breaking that rule out: a period so short that an episode never ends, an array so large that
memory runs out, a body so small or light that the solver's arithmetic loses it, a body so
fast that it passes through another between two physics steps.

* :data:`BOUNDS` holds them, in sections (``files``, ``scenario``, ``derived``, ``suite``,
  ``command line``). The spec dataclasses carry theirs in their fields' metadata
  (``BOUNDS["robot.size"].meta()``), so :func:`navsim.specparse.build` checks every one on
  load, naming the path, the range and the reason; the ``derived`` rules combine fields and
  are checked by :mod:`navsim.parse`; files by :func:`navsim.scenario.read_yaml`; suites and
  command-line flags by ``benchmarks``.
* :func:`bounds_markdown` renders the table for ``docs/scenarios.md`` (a test checks that the
  page shows exactly this table).

Units are SI; angles are radians (files may write degrees under ``<name>_deg``).
"""

from __future__ import annotations

from dataclasses import dataclass

from navsim.specparse import Bound

MIB = 2**20  # [B]
ROW_BYTES = 6500  # [B] an episode's recording per control step (measured), besides:
BEAM_BYTES = 8  # [B] per beam of the scan and control step
MOVER_BYTES = 400  # [B] per moving obstacle and control step


@dataclass(frozen=True)
class Row:
    """One row of the table: the bound, where it applies and its section."""

    bound: Bound
    fields: str  # the file paths it applies to, as the docs list them
    section: str


_ROWS: dict[str, Row] = {}


def _row(name: str, section: str, fields: str, bound: Bound) -> Bound:
    _ROWS[name] = Row(bound, fields, section)
    return bound


# --------------------------------------------------------------------------- files
_row("file.bytes", "files", "any scenario or suite file, and every `extends`/`include` target",
     Bound(1, 4 * MIB, "B", "a concrete scenario with 10,000 obstacles takes about 1.5 MB"))  # fmt: skip
_row("file.nodes", "files", "values in one YAML document, aliases expanded",
     Bound(1, 1_000_000, "values", "an alias chain must not expand into billions of values"))  # fmt: skip
_row("file.depth", "files", "nesting of mappings and lists in one YAML document",
     Bound(1, 64, "levels", "a scenario nests 6 levels deep; deeper documents are not scenarios"))  # fmt: skip
_row("file.extends", "files", "`extends` chain of a scenario file",
     Bound(0, 8, "files", "a longer chain is almost surely a cycle"))  # fmt: skip
_row("file.include", "files", "`include` chain of a suite file",
     Bound(0, 16, "files", "a longer chain is almost surely a cycle"))  # fmt: skip

# --------------------------------------------------------------------------- scenario
_S = "scenario"
_row("position", _S, "`start.x/y`, `goal.x/y`, obstacle `x/y`, wall `start/end`, `waypoints`, `region`, `arena`",
     Bound(-1e4, 1e4, "m", "10 km keeps positions exact to 1e-12 m in float64"))  # fmt: skip
_row("angle", _S, "`start.heading`, obstacle `angle`, sinusoid `direction/phase`, `random.start_heading`",
     Bound(-1e3, 1e3, "rad", "a larger angle is a unit mistake; sin and cos stay exact to 1e-13"))  # fmt: skip
_row("robot.size", _S, "`robot.radius`, `robot.length`, `robot.width`, `robot.wheel_base`",
     Bound(1e-3, 10.0, "m", "a 1 mm micro-robot to a 10 m vehicle; smaller bodies drown in the solver's slop"))  # fmt: skip
_row("robot.mass", _S, "`robot.mass`",
     Bound(1e-3, 1e4, "kg", "1 g to 10 t; beyond them the drive's and contacts' impulses lose precision"))  # fmt: skip
_row("robot.speed", _S, "`robot.max_speed`, `robot.max_wheel_speed`, `robot.nominal_speed`",
     Bound(0.0, 100.0, "m/s", "faster robots must also pass the per-step motion rule", lo_open=True))  # fmt: skip
_row("robot.yaw_rate", _S, "`robot.max_yaw_rate`",
     Bound(0.0, 1e3, "rad/s", "160 turns per second is beyond any drive", lo_open=True))  # fmt: skip
_row("robot.accel", _S, "`robot.max_accel`",
     Bound(0.0, 1e4, "m/s^2", "1000 g; null means unbounded", lo_open=True))  # fmt: skip
_row("robot.yaw_accel", _S, "`robot.max_yaw_accel`",
     Bound(0.0, 1e5, "rad/s^2", "null means unbounded", lo_open=True))  # fmt: skip
_row("robot.traction", _S, "`robot.traction_force` [N], `robot.traction_torque` [N m]",
     Bound(0.0, 1e7, "N or N m", "a stiffer drive overwhelms the contact solver", lo_open=True))  # fmt: skip
_row("sensor.beams", _S, "`sensor.beams`",
     Bound(1, 4096, "rays", "BARN's laser has 720; every ray is cast and stored at every control step"))  # fmt: skip
_row("sensor.range", _S, "`sensor.max_range`, `disc_detector.range`",
     Bound(0.0, 1e4, "m", "up to the largest arena", lo_open=True))  # fmt: skip
_row("sensor.min_range", _S, "`sensor.min_range` (below `max_range`)",
     Bound(0.0, 1e4, "m", "up to the largest arena"))  # fmt: skip
_row("sensor.noise", _S, "`sensor.noise_std`",
     Bound(0.0, 10.0, "m", "noise beyond 10 m is no sensor"))  # fmt: skip
_row("sensor.offset", _S, "`sensor.offset`",
     Bound(-10.0, 10.0, "m", "the sensor is mounted on the robot (at most 10 m)"))  # fmt: skip
_row("goal.tolerance", _S, "`goal.tolerance`",
     Bound(1e-3, 1e3, "m", "from 1 mm to 1 km"))  # fmt: skip
_row("obstacles", _S, "`obstacles` plus every `random.obstacles[].count`",
     Bound(0, 10_000, "obstacles", "physics, sensing and the oracle cost O(n) per step"))  # fmt: skip
_row("obstacle.extent", _S, "disc `radius`, box `length/width`; twice a polygon's inscribed radius",
     Bound(1e-3, 1e3, "m", "1 mm to 1 km; smaller bodies drown in the solver's slop"))  # fmt: skip
_row("obstacle.vertex", _S, "polygon `points` coordinates (relative to the polygon's x, y)",
     Bound(-1e3, 1e3, "m", "as obstacle extents"))  # fmt: skip
_row("obstacle.points", _S, "polygon `points` (vertices)",
     Bound(3, 64, "vertices", "a convex polygon needs 3; more than 64 is a mesh, not an obstacle"))  # fmt: skip
_row("wall.thickness", _S, "wall `thickness`",
     Bound(0.0, 1e3, "m", "0 is a line; at most 1 km"))  # fmt: skip
_row("motion.velocity", _S, "`velocity` components (constant, bounce)",
     Bound(-100.0, 100.0, "m/s", "faster obstacles must also pass the per-step motion rule"))  # fmt: skip
_row("motion.speed", _S, "patrol `speed`",
     Bound(0.0, 100.0, "m/s", "faster obstacles must also pass the per-step motion rule", lo_open=True))  # fmt: skip
_row("motion.waypoints", _S, "patrol `waypoints`",
     Bound(1, 1000, "waypoints", "a patrol is a short route"))  # fmt: skip
_row("motion.amplitude", _S, "sinusoid `amplitude`",
     Bound(0.0, 1e3, "m", "within the largest arena", lo_open=True))  # fmt: skip
_row("motion.period", _S, "sinusoid `period`",
     Bound(1e-3, 1e6, "s", "the peak speed 2 pi A / period must pass the per-step motion rule"))  # fmt: skip
_row("dynamic.mass", _S, "`dynamic.mass`",
     Bound(1e-3, 1e6, "kg", "outside 1 g to 1000 t contact impulses lose meaning"))  # fmt: skip
_row("dynamic.friction", _S, "`dynamic.friction`",
     Bound(0.0, 10.0, "", "a friction coefficient beyond 10 is glue"))  # fmt: skip
_row("random.blocks", _S, "`random.obstacles`, `random.agents` (blocks)",
     Bound(0, 100, "blocks", "each block is placed on its own; 100 are plenty"))  # fmt: skip
_row("random.count", _S, "`random.obstacles[].count`",
     Bound(0, 10_000, "obstacles", "see `obstacles`"))  # fmt: skip
_row("random.size", _S, "`random.obstacles[].size`, `random.agents[].size`, `random.agents[].radius`",
     Bound(1e-3, 1e3, "m", "as obstacle extents: 1 mm to 1 km"))  # fmt: skip
_row("random.gap", _S, "`random.obstacles[].min_gap`, `random.obstacles[].clearance`, `random.agents[].gap`, `random.agents[].jitter`",
     Bound(0.0, 1e4, "m", "up to the largest arena"))  # fmt: skip
_row("random.speed", _S, "`random.obstacles[].speed`",
     Bound(0.0, 100.0, "m/s", "faster obstacles must also pass the per-step motion rule"))  # fmt: skip
_row("random.max_tries", _S, "`random.obstacles[].max_tries`",
     Bound(1, 100_000, "tries", "about a second of placement; then the block fails with a count"))  # fmt: skip
_row("random.agents", _S, "`random.agents[].count`",
     Bound(0, 1_000, "agents", "each is a navground agent at every update, and placement checks every pair"))  # fmt: skip
_row("random.agent_tries", _S, "`random.agents[].max_tries` (per agent)",
     Bound(1, 10_000, "tries", "with 1,000 agents, seconds of placement before a crowd that does not fit fails"))  # fmt: skip
_row("limits.control_dt", _S, "`limits.control_dt`",
     Bound(1e-3, 1.0, "s", "control from 1 kHz to 1 Hz"))  # fmt: skip
_row("limits.physics_substeps", _S, "`limits.physics_substeps`",
     Bound(1, 100, "steps", "physics steps per control step; see also the physics step below"))  # fmt: skip
_row("limits.time", _S, "`limits.max_time`, `limits.stuck_time`",
     Bound(0.0, 3600.0, "s", "an hour of simulated time", lo_open=True))  # fmt: skip
_row("limits.distance", _S, "`limits.stuck_progress`, `limits.timer_start_distance`",
     Bound(0.0, 1e4, "m", "up to the largest arena"))  # fmt: skip
_row("physics.iterations", _S, "`physics.iterations`",
     Bound(1, 1000, "iterations", "pymunk's default is 10; each costs time at every step"))  # fmt: skip
_row("physics.collision_slop", _S, "`physics.collision_slop`",
     Bound(0.0, 1e-2, "m", "the overlap pymunk allows; also at most a tenth of the smallest body"))  # fmt: skip

_row("barn.heading_jitter", _S, "`barn:N?heading_jitter_deg=` (`noise_std=` is `sensor.noise`)",
     Bound(0.0, 180.0, "deg", "a half-width beyond a half turn repeats headings"))  # fmt: skip

# --------------------------------------------------------------------------- derived rules
_D = "derived"
_row("physics_dt", _D, "`limits.control_dt / limits.physics_substeps`",
     Bound(1e-4, 0.1, "s", "shorter steps make an episode too long to simulate; longer ones too coarse"))  # fmt: skip
_row("recorded_bytes", _D, f"control steps x ({ROW_BYTES:,} B + {BEAM_BYTES} B x `sensor.beams` + {MOVER_BYTES} B x moving obstacles); steps = `max_time / control_dt`, twice that with `timer_start_distance`",
     Bound(0, 400 * MIB, "B", "what an episode records stays within a few hundred MB", lo_open=True))  # fmt: skip
_row("step_motion", _D, "a body's top speed x physics step / its inscribed radius (a box robot's: with its corners' turning speed)",
     Bound(0.0, 1.0, "", "nothing moves more than half its own size per step, so nothing passes "
           "through a wall or another body between two steps"))  # fmt: skip
_row("drive_step", _D, "a disc robot's `traction_force / mass` x physics step^2 / its radius",
     Bound(0.0, 2.0, "", "the drive pulls the robot at most its own size in one step (4 times "
           "more lets pymunk push a fast robot through walls)"))  # fmt: skip
_row("drive_step_box", _D, "a box robot's `traction_force / mass` x physics step^2 / its inscribed radius",
     Bound(0.0, 1.0, "", "as `drive_step`; a turning box needs twice the margin"))  # fmt: skip
_row("slop_ratio", _D, "`physics.collision_slop` / the smallest inscribed radius",
     Bound(0.0, 0.1, "", "the allowed overlap stays small against every body"))  # fmt: skip

# --------------------------------------------------------------------------- suites, flags
_row("seed", "suite", "`seeds` of a suite, `--seed`",
     Bound(0, 2**63 - 1, "", "seeds are stored as 64-bit integers"))  # fmt: skip
_row("seed_count", "suite", "`seeds: N`, `--seeds N`",
     Bound(1, 100_000, "seeds", "a suite of more seeds is a typo"))  # fmt: skip
_row("wall_time", "suite", "`options.max_wall_time`, `--max-wall-time`",
     Bound(0.0, 86_400.0, "s", "a day per episode", lo_open=True))  # fmt: skip
_row("workers", "command line", "`--workers`",
     Bound(1, 1024, "processes", "one per core"))  # fmt: skip
_row("pixels", "command line", "`--video-size`, `--size`, `--tile`",
     Bound(16, 4096, "px", "pygame draws frames of 16 to 4096 px"))  # fmt: skip
_row("fps", "command line", "`--fps`",
     Bound(0.0, 240.0, "1/s", "video players show at most 240 frames a second", lo_open=True))  # fmt: skip
_row("playback", "command line", "`--speed`",
     Bound(0.0, 1e4, "", "playback speed relative to simulated time", lo_open=True))  # fmt: skip
_row("hold", "command line", "`--hold`",
     Bound(0.0, 60.0, "s", "seconds the last frame is held"))  # fmt: skip
_row("video_time", "command line", "`--at`, `--t0`, `--t1`",
     Bound(0.0, 7200.0, "s", "within an episode's simulated time"))  # fmt: skip
_row("perturb_radius", "command line", "`navsim paper --perturb-radius`",
     Bound(0.0, 0.1, "m", "moving a disc by more than 10 cm makes another layout"))  # fmt: skip
_row("speed_factor", "command line", "`navsim paper --speed-factor`",
     Bound(0.0, 0.9, "", "a factor of 1 - F must keep every disc moving forward"))  # fmt: skip

BOUNDS: dict[str, Bound] = {name: row.bound for name, row in _ROWS.items()}
SECTIONS = ("files", "scenario", "derived", "suite", "command line")


def bounds_markdown() -> str:
    """The table of every bound, as ``docs/scenarios.md`` shows it (one table per section)."""
    out: list[str] = []
    for section in SECTIONS:
        out += [f"**{section}**", "", "| bound | applies to | range | why |", "|---|---|---|---|"]
        for name, row in _ROWS.items():
            if row.section == section:
                out.append(f"| `{name}` | {row.fields} | {row.bound.text()} | {row.bound.reason} |")
        out.append("")
    return "\n".join(out).rstrip() + "\n"


__all__ = [
    "BEAM_BYTES",
    "BOUNDS",
    "MIB",
    "MOVER_BYTES",
    "ROW_BYTES",
    "SECTIONS",
    "Row",
    "bounds_markdown",
]
