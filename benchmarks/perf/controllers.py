"""Cost of one controller ``act()``, all controllers in one run, same observations.

Records the observations of one fuzzy-vfh episode through a field of 20 static discs (72-ray
0.10 m scan plus the disc detector, the Khepera profile), then replays them, in order, to a
freshly reset instance of every controller (VFH's grid evolves as in the episode). Prints the
header and, per controller, the median, 10th and 90th percentiles and mean of one ``act()``
[us], plus fuzzy-vfh's ratio to vfh (the paper claims a low computational time); fuzzy-vfh+ in
both perception modes beside them (target <= 30 us in scan mode). Targets:
fuzzy-vfh <= 30 us, potential-field <= 30 us, vfh <= 200 us (median).

Run: ``python -m benchmarks.perf.controllers [--repeat N] [--smoke]``. Each controller
replays the recording N times (interleaved, so a disturbance on the shared machine hits all
alike); the median is over every call.
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np

from benchmarks.perf.header import print_header
from benchmarks.perf.measure import figure, section
from navsim.control import Command, ControllerInfo, Observation
from navsim.episode import run_episode
from navsim.parse import parse_scenario
from navsim.registry import make_controller

CONTROLLERS: tuple[tuple[str, str, dict[str, Any]], ...] = (
    ("fuzzy-vfh", "fuzzy-vfh", {}),
    ("fuzzy-vfh (discs)", "fuzzy-vfh", {"perception": "discs"}),
    ("fuzzy-vfh+", "fuzzy-vfh+", {}),
    ("fuzzy-vfh+ (discs)", "fuzzy-vfh+", {"perception": "discs"}),
    ("vfh", "vfh", {}),
    ("potential-field", "potential-field", {}),
    ("go-to-goal", "go-to-goal", {}),
)
SMOKE_TIME = 1.0  # [s] of the recorded episode with --smoke (20 observations)


def scene(max_time: float = 30.0) -> Any:
    """The paper-static field (8 discs) plus 12 more seeded discs: 20 obstacles."""
    rng = np.random.default_rng(3)
    discs = [
        (0.060, 0.070), (0.160, 0.090), (0.100, 0.200), (0.220, 0.230),
        (0.300, 0.150), (0.140, 0.300), (0.020, 0.170), (0.190, 0.010),
    ]  # fmt: skip
    while len(discs) < 20:
        x, y = rng.uniform(-0.05, 0.38, 2)
        if min(np.hypot(x - a, y - b) for a, b in discs) > 0.075 and np.hypot(x, y) > 0.06:
            if np.hypot(x - 0.30, y - 0.30) > 0.05:
                discs.append((float(x), float(y)))
    raw = {
        "name": "perf-20-discs",
        "start": {"x": 0.0, "y": 0.0, "heading_deg": 45},
        "goal": {"x": 0.30, "y": 0.30, "tolerance": 0.01},
        "disc_detector": {},
        "arena": {"x_min": -0.1, "y_min": -0.1, "x_max": 0.42, "y_max": 0.42},
        "obstacles": [
            {"type": "disc", "id": f"o{i}", "x": x, "y": y, "radius": 0.02}
            for i, (x, y) in enumerate(discs)
        ],
        "limits": {"max_time": max_time},
    }
    return parse_scenario(raw, "perf-20-discs")


class Recorder:
    """Wraps a controller and keeps every observation it is given."""

    info = ControllerInfo("recorder", "1")

    def __init__(self, inner: Any) -> None:
        self.inner = inner
        self.requires = getattr(inner, "requires", frozenset())
        self.observations: list[Observation] = []

    def reset(self, *, robot: Any, seed: int) -> None:
        """Reset the wrapped controller."""
        self.robot = robot
        self.inner.reset(robot=robot, seed=seed)

    def act(self, observation: Observation) -> Command:
        """Record, then delegate."""
        self.observations.append(observation)
        return self.inner.act(observation)


def replay(ctrl: Any, robot: Any, observations: list[Observation]) -> np.ndarray:
    """Wall time [s] of every act() over one in-order replay from a fresh reset."""
    ctrl.reset(robot=robot, seed=0)
    clock = time.perf_counter
    out = np.empty(len(observations))
    for i, obs in enumerate(observations):
        t0 = clock()
        ctrl.act(obs)
        out[i] = clock() - t0
    return out


def record(max_time: float) -> tuple[Any, Recorder, Any]:
    """(scenario, recorder holding the observations, the episode) of the fuzzy-vfh run."""
    spec = scene(max_time)
    rec = Recorder(make_controller("fuzzy-vfh"))
    result = run_episode(spec, rec, seed=0)
    return spec, rec, result


def replay_all(
    robot: Any, obs: list[Observation], repeat: int
) -> tuple[dict[str, np.ndarray], float]:
    """Per controller label, every act() time [s]; and the numpy reference per call [s]."""
    ctrls = [(label, make_controller(name, **params)) for label, name, params in CONTROLLERS]
    for _, c in ctrls:  # warm caches and lazy imports once
        replay(c, robot, obs[:5])
    times: dict[str, list[np.ndarray]] = {label: [] for label, _ in ctrls}
    ref: list[float] = []
    a, b = np.random.default_rng(0).random((2, 72))
    for _ in range(repeat):
        for label, c in ctrls:
            times[label].append(replay(c, robot, obs))
        t0 = time.perf_counter()
        for _ in range(1000):
            a + b
        ref.append((time.perf_counter() - t0) / 1000)
    return {k: np.concatenate(v) for k, v in times.items()}, float(np.median(ref))


def main(argv: list[str] | None = None) -> int:
    """Record, replay, print."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=20, help="replays per controller (default 20)")
    ap.add_argument(
        "--smoke", action="store_true", help=f"one replay of a {SMOKE_TIME:g} s recording"
    )
    args = ap.parse_args(argv)
    print_header("controller act() cost (benchmarks/perf/controllers.py)")
    spec, rec, result = record(SMOKE_TIME if args.smoke else 30.0)
    obs = rec.observations
    repeat = 1 if args.smoke else args.repeat
    scan = obs[0].scan
    near = [int(np.sum(o.scan.ranges < o.scan.max_range)) for o in obs]
    print(
        f"input: {len(obs)} observations recorded from fuzzy-vfh on {spec.name} "
        f"({len(spec.obstacles)} discs, outcome {result.outcome.value}); {scan.ranges.size} rays, "
        f"{scan.max_range:.2f} m range; rays with a hit per scan: median {np.median(near):.0f}, "
        f"max {max(near)}"
    )
    print(f"method: {repeat} in-order replays per controller from reset, interleaved")
    times, ref = replay_all(rec.robot, obs, repeat)
    med: dict[str, float] = {}
    for label, t in times.items():
        t = t * 1e6
        med[label] = float(np.median(t))
        section(label)
        figure("median", med[label], "us", ".1f")
        figure("p10", float(np.percentile(t, 10)), "us", ".1f")
        figure("p90", float(np.percentile(t, 90)), "us", ".1f")
        figure("mean", float(t.mean()), "us", ".1f")
    section("reference and targets")
    figure(
        "numpy a + b on 72 floats, median",
        ref * 1e6,
        "us",
        ".2f",
        "measured between the replays: scale the figures above by it on a loaded machine",
    )
    figure("fuzzy-vfh / vfh median ratio", med["fuzzy-vfh"] / med["vfh"], "x", ".3f")
    print(
        "targets (median): fuzzy-vfh and fuzzy-vfh+ (scan) <= 30 us, potential-field <= 30 us, "
        "vfh <= 200 us"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
