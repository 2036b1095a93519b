"""Issue 14's targets for fuzzy-vfh+ (and fuzzy-vfh beside it), with an ablation of every fix.

Four families, both perception modes, the same seeds for every controller:

* ``paper-static``: perturbations 0..N-1 of the paper's static field
  (:func:`navsim.paper.perturbation`: disc starts within 5 mm, arena walls dropped as
  in ``navsim paper --perturb``), perturbation k of ``paper-static-{0,45,90}[k % 3]`` (the
  three initial headings of Fig. 7);
* ``paper-dynamic``: perturbations 0..N-1 of ``paper-dynamic`` (starts within 5 mm,
  velocities x [0.9, 1.1]);
* ``fuzzy-field``: random static fields, seeds 0..N-1
  (``benchmarks/suites/scenarios/fuzzy-field.yaml``);
* ``fuzzy-crossing``: random crossings of moving discs, seeds 0..N-1
  (``benchmarks/suites/scenarios/fuzzy-crossing.yaml``).

Per controller, family and mode it prints success and contact rate (Wilson 95 %) and the
median heading change (bootstrap 95 %), then the pooled figures against the targets
(contact <= 2 %, success >= 95 %, median heading change <= 3 rad/m), and the ``act()`` cost
per perception mode (the replay of :mod:`benchmarks.perf.controllers`; target: fuzzy-vfh+
<= 30 us in scan mode). ``--ablation`` adds fuzzy-vfh+ with each fix switched alone (off, or
on for a fix that is off by default), on the first ``--ablation-seeds`` of every family.

Run: ``nice -n 10 python -m benchmarks.perf.fuzzy_targets --out DIR [--seeds N]
[--ablation] [--smoke]``; one process (the episodes run serially). The harness table of
every episode is written to ``DIR/episodes.csv``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from benchmarks.perf.controllers import record, replay
from benchmarks.perf.header import print_header
from benchmarks.perf.measure import figure, section
from benchmarks.runner import run_suite
from benchmarks.stats import bootstrap_median_ci, wilson_interval
from benchmarks.suite_parse import parse_suite
from navsim.paper import PAPER_DYNAMIC, PAPER_STATIC, Perturbation, perturbation, without_walls
from navsim.registry import make_controller, parse_param_args
from navsim.scenario import load_scenario

PLUS = "controllers.fuzzy_vfh_plus:FuzzyVFHPlus"  # the module:Class form (works registered or not)
SCENARIO_DIR = Path(__file__).resolve().parents[1] / "suites" / "scenarios"
FAMILIES = ("paper-static", "paper-dynamic", "fuzzy-field", "fuzzy-crossing")
PERCEPTIONS = ("discs", "scan")
#: Each fix of fuzzy-vfh+ (a switch of its Params); an ablation row flips one alone.
FIXES = (
    "guard velocities c_hysteresis keep_interval limit_yaw_rate limit_yaw_accel go_straight "
    "ray_to_goal aim_goal_side arc_check yield_to_movers wait_to_swerve prefer_heading "
    "sense_all_of_c"
).split()
TARGETS = {"contact": 0.02, "success": 0.95, "heading_change": 3.0, "act_scan_us": 30.0}


def entries(n: int, p: Perturbation, perception: str, first: int = 0) -> list[dict[str, Any]]:
    """Scenario entries of the four families (runs ``first`` .. ``first + n - 1`` of each)."""
    runs = range(first, first + n)
    out: list[dict[str, Any]] = []
    for j, name in enumerate(PAPER_STATIC):
        raw = load_scenario(name).to_dict()
        walls = without_walls(raw) if perception == "discs" else {}  # as navsim paper
        grid = [{**perturbation(raw, k, p), **walls} for k in runs if k % 3 == j]
        if grid:
            out.append({"scenario": name, "id": name, "family": "paper-static", "grid": grid})
    raw = load_scenario(PAPER_DYNAMIC).to_dict()
    grid = [perturbation(raw, k, p) for k in runs]
    out.append({"scenario": PAPER_DYNAMIC, "id": PAPER_DYNAMIC, "family": "paper-dynamic", "grid": grid})  # fmt: skip
    for fam in ("fuzzy-field", "fuzzy-crossing"):
        path = str(SCENARIO_DIR / f"{fam}.yaml")
        out.append({"scenario": path, "id": fam, "family": fam, "seeds": list(runs)})
    return out


def controllers(
    perception: str, main: bool, ablation: bool, base: dict[str, Any] | None = None
) -> list[dict[str, Any]]:
    """fuzzy-vfh and fuzzy-vfh+ (``main``; labels ``<name>/<mode>``) and the ablation rows.

    ``base``: parameters of every fuzzy-vfh+ row; an ablation row switches one fix to the
    opposite of its value there (or of its default).
    """
    per = perception
    base = dict(base or {})
    effective = make_controller(PLUS, **base).params  # base's strings typed as --param does
    out = []
    if main:
        out.append({"name": "fuzzy-vfh", "label": f"fuzzy-vfh/{per}", "params": {"perception": per}})  # fmt: skip
        out.append({"name": PLUS, "label": f"fuzzy-vfh+/{per}", "params": {**base, "perception": per}})  # fmt: skip
    if ablation:
        for fix in FIXES:
            value = not getattr(effective, fix)
            label = f"fuzzy-vfh+ {fix}={str(value).lower()}/{per}"
            out.append(
                {"name": PLUS, "label": label, "params": {**base, "perception": per, fix: value}}
            )
    return out


def run(
    n: int, main: bool, ablation: bool, first: int = 0, base: dict[str, Any] | None = None
) -> pd.DataFrame:
    """Run the suite of each mode serially (one process); one harness table."""
    tables = []
    for per in PERCEPTIONS:
        raw = {
            "name": f"fuzzy-targets-{per}",
            "description": "issue 14's targets",
            "seeds": [0],
            "controllers": controllers(per, main, ablation, base),
            "scenarios": entries(n, Perturbation(0.005, 0.1), per, first),
            "options": {"max_wall_time": 600},
        }
        suite = parse_suite(raw, raw["name"])
        tables.append(run_suite(suite, executor="serial", progress=False).table)
    return pd.concat(tables, ignore_index=True)


def summary(g: pd.DataFrame) -> dict[str, Any]:
    """n, success and contact counts and rates with Wilson intervals, median heading change."""
    n = len(g)
    ok = int(g["success"].sum())
    hit = int((g["collisions"] > 0).sum())
    med, lo, hi = bootstrap_median_ci(g["heading_change_rad_per_m"].to_numpy(float))
    return {"n": n, "ok": ok, "hit": hit, "med": med, "med_lo": lo, "med_hi": hi}


def _rate(k: int, n: int) -> str:
    lo, hi = wilson_interval(k, n)
    return f"{k}/{n} = {100 * k / n:.1f} % [{100 * lo:.1f}, {100 * hi:.1f}]"


def print_rows(table: pd.DataFrame) -> list[dict[str, Any]]:
    """Print one line per (controller, family) and one pooled line per controller."""
    rows = []
    print(
        "| controller / mode | family | n | success [Wilson 95 %] | contact [Wilson 95 %] | "
        "median heading change [rad/m] [bootstrap 95 %] |"
    )
    print("|---|---|---|---|---|---|")
    for label, g in table.groupby("controller", sort=False):
        for fam in (*FAMILIES, "all"):
            part = g if fam == "all" else g[g["family"] == fam]
            if part.empty:
                continue
            s = summary(part)
            rows.append({"controller": label, "family": fam, **s})
            print(
                f"| {label} | {fam} | {s['n']} | {_rate(s['ok'], s['n'])} | "
                f"{_rate(s['hit'], s['n'])} | {s['med']:.2f} [{s['med_lo']:.2f}, {s['med_hi']:.2f}] |"
            )
    return rows


def act_costs(repeat: int, max_time: float) -> dict[str, float]:
    """Median ``act()`` [us] of fuzzy-vfh, fuzzy-vfh+ (both modes) and vfh on one replay."""
    spec, rec, _ = record(max_time)
    ctrls = [
        ("fuzzy-vfh/scan", make_controller("fuzzy-vfh")),
        ("fuzzy-vfh/discs", make_controller("fuzzy-vfh", perception="discs")),
        ("fuzzy-vfh+/scan", make_controller(PLUS)),
        ("fuzzy-vfh+/discs", make_controller(PLUS, perception="discs")),
        ("vfh", make_controller("vfh")),
    ]
    obs = rec.observations
    for _, c in ctrls:  # warm caches and lazy imports once
        replay(c, rec.robot, obs[:5])
    times: dict[str, list[np.ndarray]] = {label: [] for label, _ in ctrls}
    for _ in range(repeat):
        for label, c in ctrls:
            times[label].append(replay(c, rec.robot, obs))
    print(f"act() replay: {len(obs)} observations of {spec.name}, {repeat} interleaved replays")
    return {k: float(np.median(np.concatenate(v))) * 1e6 for k, v in times.items()}


def verdict(rows: list[dict[str, Any]], costs: dict[str, float]) -> None:
    """The pooled figures of fuzzy-vfh+ against the targets, met or missed."""
    section("targets (pooled over the four families, per mode)")
    for r in rows:
        if r["family"] != "all" or " " in r["controller"]:
            continue
        name = r["controller"]
        contact, success = r["hit"] / r["n"], r["ok"] / r["n"]
        figure(f"{name} contact", 100 * contact, "%", ".1f", _met(contact <= TARGETS["contact"]))
        figure(f"{name} success", 100 * success, "%", ".1f", _met(success >= TARGETS["success"]))
        figure(
            f"{name} median heading change",
            r["med"],
            "rad/m",
            ".2f",
            _met(r["med"] <= TARGETS["heading_change"]),
        )
    for label, us in costs.items():
        note = _met(us <= TARGETS["act_scan_us"]) if label == "fuzzy-vfh+/scan" else ""
        figure(f"act() median {label}", us, "us", ".1f", note)
    for mode in PERCEPTIONS:
        figure(f"fuzzy-vfh/{mode} / vfh", costs[f"fuzzy-vfh/{mode}"] / costs["vfh"], "x", ".3f")
        figure(f"fuzzy-vfh+/{mode} / vfh", costs[f"fuzzy-vfh+/{mode}"] / costs["vfh"], "x", ".3f")
    print("targets: contact <= 2 %, success >= 95 %, median heading change <= 3 rad/m, ")
    print("         fuzzy-vfh+ act() <= 30 us in scan mode (median)")


def _met(ok: bool) -> str:
    return "target met" if ok else "target MISSED"


def main(argv: list[str] | None = None) -> int:
    """Run the families, print the tables, the targets and the act() costs."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True, help="folder for episodes.csv")
    ap.add_argument("--seeds", type=int, default=50, help="runs per family (default 50)")
    ap.add_argument("--ablation", action="store_true", help="also switch each fix alone")
    ap.add_argument("--ablation-seeds", type=int, default=10, help="runs per family (default 10)")
    ap.add_argument("--repeat", type=int, default=5, help="act() replays (default 5)")
    ap.add_argument("--first-seed", type=int, default=0, help="first run of each family")
    ap.add_argument("--base", action="append", metavar="K=V", help="a fuzzy-vfh+ parameter")
    ap.add_argument("--smoke", action="store_true", help="2 runs per family, one short replay")
    args = ap.parse_args(argv)
    n, abl_n = (2, 1) if args.smoke else (args.seeds, args.ablation_seeds)
    base = parse_param_args(args.base)
    print_header("fuzzy-vfh+ targets (benchmarks/perf/fuzzy_targets.py)")
    print(
        f"runs {args.first_seed}..{args.first_seed + n - 1} of each family; fuzzy-vfh+ {base or 'defaults'}"
    )
    args.out.mkdir(parents=True, exist_ok=True)
    t0, c0 = time.perf_counter(), time.process_time()
    table = run(n, True, False, args.first_seed, base)
    table.to_csv(args.out / "episodes.csv", index=False)
    section("episodes")
    figure("wall time", time.perf_counter() - t0, "s", ".0f")
    figure("CPU time", time.process_time() - c0, "s", ".0f")
    rows = print_rows(table)
    if args.ablation:
        abl = run(abl_n, False, True, args.first_seed, base)
        abl.to_csv(args.out / "ablation.csv", index=False)
        plus_rows = table[table["controller"].str.startswith("fuzzy-vfh+/")]
        print(f"\nablation ({abl_n} runs per family, the same runs for every row):")
        print_rows(pd.concat([_same_runs(plus_rows, abl), abl]))
    costs = act_costs(1 if args.smoke else args.repeat, 1.0 if args.smoke else 30.0)
    verdict(rows, costs)
    return 0


def _same_runs(base: pd.DataFrame, abl: pd.DataFrame) -> pd.DataFrame:
    """The rows of ``base`` on the (scenario entry, variant, seed) runs of ``abl``."""
    keys = ["family", "scenario", "variant", "seed"]
    runs = abl[keys].drop_duplicates()
    return base.merge(runs, on=keys)


if __name__ == "__main__":
    raise SystemExit(main())
