"""What a reactive crowd costs: 20 ORCA agents against the same agents on exact motion laws.

Prints the header, then for ``crowd-circle-20`` (20 navground ORCA agents, kinematic; physics
50 Hz, control 10 Hz, 180-ray lidar) and its twin where every agent follows a patrol law over
the same route at the same speed (no navground): CPU and wall time of episodes of 20 s
simulated (stepped for exactly that long whatever happens, world and controller built
inside), for each controller (``go-to-goal``, the cheapest, so the crowd's share is largest;
``vfh``; ``dwa``) and each agents' update period (the file's 0.1 s; 0.2 s; CrowdNav's time step
0.25 s), interleaved in rounds in one process on one core, medians over the rounds. The ratio
is the median over the rounds of crowd CPU / laws CPU per episode; the target is at most 1.5
(the crowd adds at most 50 %). A period that is no multiple of the file's physics step (0.25 s
of 0.02 s) runs both twins with the fewest more physics substeps that make it one (6: 60 Hz),
said in its section. Then the table of ratios, and the driver's own cost per update (its
``update`` call timed alone on the same 20 agents, and navground's ``World.update_dry`` inside
it).

Usage: ``python -m benchmarks.perf.crowds [--rounds 5] [--periods 0.1,0.2,0.25]
[--controllers go-to-goal,vfh,dwa] [--max-neighbors N] [--smoke]`` (``--max-neighbors``:
every ORCA agent's ``max_neighbors`` instead of the file's, e.g. navground's default 1000).
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import statistics
import time
from pathlib import Path

if __name__ == "__main__":  # one thread for numba and BLAS, set before they are imported
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from benchmarks.perf.header import print_header  # noqa: E402
from benchmarks.perf.measure import figure, one_core, section  # noqa: E402
from navsim.crowds import make_driver  # noqa: E402
from navsim.episode import Episode  # noqa: E402
from navsim.registry import make_controller  # noqa: E402
from navsim.scenario import load_scenario  # noqa: E402
from navsim.specs import DiscObstacle, Patrol, ScenarioSpec  # noqa: E402
from navsim.specs.crowd import AgentMotion, Orca  # noqa: E402

SCENARIO = Path(__file__).parents[1] / "suites" / "scenarios" / "crowd-circle-20.yaml"
CONTROLLERS = ("go-to-goal", "vfh", "dwa")
PERIODS = (0.1, 0.2, 0.25)  # [s] the file's, half its rate, CrowdNav's time step
SECONDS = 20.0  # [s] simulated per episode


def on_laws(spec: ScenarioSpec) -> ScenarioSpec:
    """``spec`` with every agent on a looping patrol of its route at its preferred speed."""
    obstacles = tuple(
        dataclasses.replace(
            ob, motion=Patrol(waypoints=ob.motion.route, speed=ob.motion.speed, mode="loop")
        )
        if isinstance(ob, DiscObstacle) and isinstance(ob.motion, AgentMotion)
        else ob
        for ob in spec.obstacles
    )
    return dataclasses.replace(spec, obstacles=obstacles)


def with_period(spec: ScenarioSpec, period: float) -> ScenarioSpec:
    """``spec`` with every agent updated every ``period`` [s].

    When ``period`` is no integer multiple of the physics step, the physics substeps grow to
    the fewest that make it one (both twins of a comparison are built from the result).
    """
    obstacles = tuple(
        dataclasses.replace(ob, motion=dataclasses.replace(ob.motion, period=period))
        if isinstance(ob, DiscObstacle) and isinstance(ob.motion, AgentMotion)
        else ob
        for ob in spec.obstacles
    )
    lim = spec.limits
    substeps = next(
        k
        for k in range(lim.physics_substeps, 64 * lim.physics_substeps)
        if _multiple(period, lim.control_dt / k)
    )
    limits = dataclasses.replace(lim, physics_substeps=substeps)
    return dataclasses.replace(spec, obstacles=obstacles, limits=limits)


def with_max_neighbors(spec: ScenarioSpec, count: int) -> ScenarioSpec:
    """``spec`` with every ORCA agent's ``max_neighbors`` set to ``count``."""
    obstacles = tuple(
        dataclasses.replace(
            ob,
            motion=dataclasses.replace(
                ob.motion, behavior=dataclasses.replace(ob.motion.behavior, max_neighbors=count)
            ),
        )
        if isinstance(ob, DiscObstacle)
        and isinstance(ob.motion, AgentMotion)
        and isinstance(ob.motion.behavior, Orca)
        else ob
        for ob in spec.obstacles
    )
    return dataclasses.replace(spec, obstacles=obstacles)


def _multiple(period: float, h: float) -> bool:
    k = round(period / h)
    return k >= 1 and abs(k * h - period) <= 1e-9 * period


def episode(spec: ScenarioSpec, controller: str, seconds: float) -> tuple[float, float]:
    """(CPU [s], wall [s]) of ``seconds`` of one episode, world and controller built inside.

    The episode is stepped for exactly ``seconds`` (reaching the goal or getting stuck ends
    nothing), so the crowd and its twin on laws cover the same simulated time.
    """
    c0, w0 = time.process_time(), time.perf_counter()
    ctrl = make_controller(controller)
    ep = Episode(spec, seed=0, controller_name=controller)
    ctrl.reset(robot=ep.scenario.robot, seed=ep.controller_seed)
    for _ in range(round(seconds / spec.limits.control_dt)):
        ep.step(ctrl.act(ep.observe()), 0.0)
    ep.finish()
    return time.process_time() - c0, time.perf_counter() - w0


def driver_update_cost(spec: ScenarioSpec, calls: int) -> tuple[float, float, float]:
    """CPU [s] per driver ``update`` and per navground ``update_dry``, wall [s] per ``update``.

    The agents walk from their starts, a period per call; ``update_dry`` is then timed alone
    on the same world.
    """
    driver = make_driver(spec, np.random.default_rng(0))
    states = np.array([[ob.x, ob.y, 0.0, 0.0] for ob in spec.obstacles if ob.motion])
    robot = np.array([spec.start.x, spec.start.y, spec.start.heading, 0.0, 0.0])
    period = driver.period
    driver.update(0.0, states, robot)
    c0, w0 = time.process_time(), time.perf_counter()
    for k in range(calls):
        states[:, 2:] = driver.update(period * k, states, robot)
        states[:, :2] += period * states[:, 2:]
    cpu, wall = (time.process_time() - c0) / calls, (time.perf_counter() - w0) / calls
    c0 = time.process_time()
    for _ in range(calls):  # the same world, its agents where the walk left them
        driver.world.update_dry(period)
    return cpu, (time.process_time() - c0) / calls, wall


def main(argv: list[str] | None = None) -> int:
    """Print the header and the figures; 0."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--periods", default=None, help="agents' periods [s], comma-separated")
    parser.add_argument("--controllers", default=None, help="comma-separated controllers")
    parser.add_argument(
        "--max-neighbors", type=int, default=None, help="ORCA's max_neighbors (default: the file's)"
    )
    parser.add_argument("--smoke", action="store_true", help="one short round (tests)")
    args = parser.parse_args(argv)
    print_header("navsim crowds: 20 ORCA agents vs the same agents on motion laws", ["navground"])
    periods = PERIODS[:1] if args.smoke else PERIODS
    if args.periods:
        periods = tuple(float(p) for p in args.periods.split(","))
    controllers = CONTROLLERS[:1] if args.smoke else CONTROLLERS
    if args.controllers:
        controllers = tuple(args.controllers.split(","))
    rounds = 1 if args.smoke else args.rounds
    seconds = 2.0 if args.smoke else SECONDS
    table: dict[tuple[str, float], tuple[float, float, float]] = {}
    file_spec = load_scenario(SCENARIO)
    if args.max_neighbors is not None:
        file_spec = with_max_neighbors(file_spec, args.max_neighbors)
    orca = file_spec.obstacles[0].motion.behavior
    with one_core() as pinned:
        print(f"{SCENARIO.name}, {rounds} rounds, episodes of {seconds:g} s simulated, {pinned}")
        print(f"agents' behaviour: {orca}")
        for spec in (file_spec, on_laws(file_spec)):  # warm-up: imports, numba, navground
            episode(spec, controllers[0], 1.0)
        for period in periods:
            crowd = with_period(file_spec, period)
            laws = on_laws(crowd)
            lim = crowd.limits
            hz = lim.physics_substeps / lim.control_dt
            for controller in controllers:
                section(f"{controller}, agents' period {period:g} s, physics {hz:.3g} Hz")
                updates = round(seconds / period)
                table[controller, period] = _compare(
                    crowd, laws, controller, rounds, seconds, updates
                )
        cpu, dry, wall = driver_update_cost(file_spec, 20 if args.smoke else 200)
    _print_table(table, controllers, periods)
    section("driver alone (20 ORCA agents, one update, agents' period 0.1 s)")
    figure("CPU per update", cpu * 1e3, "ms", note=f"wall {wall * 1e3:.3g} ms")
    figure("navground World.update_dry: CPU per update", dry * 1e3, "ms")
    figure("Python around it: CPU per update", (cpu - dry) * 1e3, "ms")
    return 0


def _compare(
    crowd: ScenarioSpec,
    laws: ScenarioSpec,
    controller: str,
    rounds: int,
    seconds: float,
    updates: int,
) -> tuple[float, float, float]:
    """Print one cell's figures; (median ratio, lowest, highest)."""
    ratios, extra, cells = [], [], {"crowd": [], "laws": []}
    for r in range(rounds):
        order = [("crowd", crowd), ("laws", laws)][:: 1 if r % 2 == 0 else -1]
        cpu = {}
        for name, spec in order:
            cpu[name], wall = episode(spec, controller, seconds)
            cells[name].append((cpu[name], wall))
        ratios.append(cpu["crowd"] / cpu["laws"])
        extra.append((cpu["crowd"] - cpu["laws"]) / updates)
    for name, rows in cells.items():
        cpu_s, wall_s = (statistics.median(x) for x in zip(*rows, strict=True))
        figure(f"{name}: CPU per episode", cpu_s * 1e3, "ms", note=f"wall {wall_s * 1e3:.3g} ms")
        figure(f"{name}: CPU per simulated second", cpu_s / seconds * 1e3, "ms/s")
    figure("crowd's extra CPU per update", statistics.median(extra) * 1e3, "ms")
    ratio = statistics.median(ratios)
    note = f"range {min(ratios):.3g}-{max(ratios):.3g}; target <= 1.5"
    figure("crowd / laws, CPU per episode", ratio, "x", note=note)
    return ratio, min(ratios), max(ratios)


def _print_table(
    table: dict[tuple[str, float], tuple[float, float, float]],
    controllers: tuple[str, ...],
    periods: tuple[float, ...],
) -> None:
    """The ratios, a row per controller and a column per period (range in brackets)."""
    section("crowd / laws, CPU per episode [x] (median, range over the rounds; target <= 1.5)")
    cols = [f"{p:g} s ({1 / p:.3g} Hz)" for p in periods]
    print("| controller | " + " | ".join(cols) + " |")
    print("|---|" + "---|" * len(cols))
    for c in controllers:
        cells = [table[c, p] for p in periods]
        text = [f"{m:.2f} ({lo:.2f}-{hi:.2f})" for m, lo, hi in cells]
        print(f"| {c} | " + " | ".join(text) + " |")


if __name__ == "__main__":
    raise SystemExit(main())
