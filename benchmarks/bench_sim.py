"""The simulator's two benchmark figures: undisturbed = the evaluator, and missions per second.

``python benchmarks/bench_sim.py equivalence``
    Every committed suite instance (``instances/paper/*``, ``instances/rarp``, ``instances/field``)
    is solved by the default solver (toursplit, ``IterationLimit(200)``, seed 0: deterministic),
    turned into action plans and simulated with every disturbance off; the script records, per
    instance, the largest difference between an executed action's end and its planned
    ``end_time`` (the evaluator's schedule) and between the two mission times. Writes
    ``benchmarks/results/sim_equivalence.csv`` and ``sim_equivalence.md``.

``python benchmarks/bench_sim.py throughput [--first N] [--seeds K]``
    The first N U15G5 instances' toursplit plans (solved first, not timed), each simulated under
    the ``paper`` disturbances for seeds 0..K-1; times every ``simulate`` call (wall clock,
    ``time.perf_counter``) and reports missions per second and the per-mission median and 95th
    percentile (wall clock) and the CPU time per mission, for the field and rarp scenarios too. Writes
    ``sim_throughput.csv`` and ``.md``.

Timings: run it as ``nice -n 5 python benchmarks/bench_sim.py throughput``
on a shared machine, and compare only numbers from one run.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

from _common import ROOT, machine_tag, read_csv, write_atomic, write_csv

from coroute.actions import plan_actions
from coroute.io import read_state
from coroute.sim import Disturbance, simulate
from coroute.solver import IterationLimit, solve

RESULTS = ROOT / "benchmarks" / "results"
SUITES = sorted((ROOT / "instances" / "paper").iterdir()) + [ROOT / "instances" / "rarp", ROOT / "instances" / "field"]
#: The throughput plans' budget (that of benchmarks/results/paper-1000it), and the equivalence check's:
#: any plan of the solver will do there, and 500 instances up to U75G25 must solve in minutes.
BUDGET = IterationLimit(1000)
EQUIVALENCE_BUDGET = IterationLimit(200)


def _states(folder: Path) -> list[Path]:
    """The state files of a suite folder (not its events files)."""
    return sorted(p for p in folder.glob("*.yaml") if not p.name.endswith(".events.yaml"))


def _plans(path: Path, budget=BUDGET):
    instance = read_state(path)
    result = solve(instance, "toursplit", seed=0, stop=budget)
    return instance, result, plan_actions(instance, result.plan)


def equivalence() -> None:
    fields = ["suite", "instance", "actions", "outcome", "worst_action_deviation_s", "mission_time_deviation_s",
              "mission_time_s"]
    out = RESULTS / "sim_equivalence.csv"
    rows = read_csv(out)  # resumable: instances already checked are kept
    done = {(r["suite"], r["instance"]) for r in rows}
    for r in rows:
        for key in ("actions",):
            r[key] = int(r[key])
        for key in ("worst_action_deviation_s", "mission_time_deviation_s", "mission_time_s"):
            r[key] = float(r[key])
    for suite in SUITES:
        for path in _states(suite):
            if (suite.name, path.stem) in done:
                continue
            instance, result, plans = _plans(path, EQUIVALENCE_BUDGET)
            sim = simulate(instance, plans, seed=0)
            planned = {(v, a.ins_id): a.end_time_s for v, p in (("uav", plans.uav), ("ugv", plans.ugv)) for a in p}
            worst = max(abs(r.end_s - planned[(r.vehicle, r.ins_id)]) for r in sim.actions)
            rows.append({"suite": suite.name, "instance": instance.name, "actions": len(sim.actions),
                         "outcome": sim.outcome, "worst_action_deviation_s": worst,
                         "mission_time_deviation_s": abs(sim.mission_time_s - result.objective_s),
                         "mission_time_s": result.objective_s})
            print(f"{instance.name}: {len(sim.actions)} actions, worst {worst:.2e} s", file=sys.stderr)
            write_csv(out, rows, fields)
    lines = ["# Undisturbed simulation vs the evaluator", "",
             "Default solver (toursplit, IterationLimit(200), seed 0) on every committed instance; each plan "
             "simulated with `Disturbance()` (`python benchmarks/bench_sim.py equivalence`).", "",
             "| suite | instances | actions | all completed | worst action end deviation (s) | "
             "worst mission time deviation (s) |", "|---|---|---|---|---|---|"]
    for suite in dict.fromkeys(r["suite"] for r in rows):
        mine = [r for r in rows if r["suite"] == suite]
        lines.append(f"| {suite} | {len(mine)} | {sum(r['actions'] for r in mine)} | "
                     f"{all(r['outcome'] == 'completed' for r in mine)} | "
                     f"{max(r['worst_action_deviation_s'] for r in mine):.2e} | "
                     f"{max(r['mission_time_deviation_s'] for r in mine):.2e} |")
    lines += ["", f"All: {len(rows)} instances, worst action deviation "
                  f"{max(r['worst_action_deviation_s'] for r in rows):.2e} s. Machine: {machine_tag()}.", ""]
    write_atomic(RESULTS / "sim_equivalence.md", "\n".join(lines))
    print("\n".join(lines))


def throughput(first: int, seeds: int) -> None:
    u15 = _states(ROOT / "instances" / "paper" / "U15G5")[:first]
    # With alpha = 1 (the paper family) a 15 % slower cruise empties the battery in most missions, which
    # then end early; the second U15G5 row keeps the planned cruise speed so that missions run to the end.
    cases = [("U15G5", "paper", u15), ("U15G5", "paper at planned speed", u15),
             ("rarp", "paper", _states(ROOT / "instances" / "rarp")),
             ("field", "paper", _states(ROOT / "instances" / "field"))]
    rows = []
    for label, preset, paths in cases:
        prepared = [_plans(p) for p in paths]

        simulate(prepared[0][0], prepared[0][2], seed=0, disturbance=_disturbance(prepared[0][0], preset))  # warm-up
        times, cpu, failed, violated, sorties = [], [], 0, 0, 0
        for instance, _, plans in prepared:
            d = _disturbance(instance, preset)
            for seed in range(seeds):
                t0, c0 = time.perf_counter(), time.process_time()
                sim = simulate(instance, plans, seed=seed, disturbance=d)
                times.append(time.perf_counter() - t0)
                cpu.append(time.process_time() - c0)
                failed += sim.failed
                violated += sum(s.violated for s in sim.sorties)
                sorties += len(sim.sorties)
        times.sort()
        rows.append({"suite": label, "disturbance": preset, "missions": len(times), "total_s": sum(times),
                     "missions_per_s": len(times) / sum(times), "cpu_missions_per_s": len(cpu) / sum(cpu),
                     "cpu_median_ms": 1000 * statistics.median(cpu), "median_ms": 1000 * statistics.median(times),
                     "p95_ms": 1000 * times[int(0.95 * (len(times) - 1))], "max_ms": 1000 * times[-1],
                     "uav_lost": failed, "sorties": sorties, "violated_sorties": violated})
        print(rows[-1], file=sys.stderr)
    fields = ["suite", "disturbance", "missions", "total_s", "missions_per_s", "cpu_missions_per_s", "cpu_median_ms",
              "median_ms", "p95_ms", "max_ms", "uav_lost", "sorties", "violated_sorties"]
    write_csv(RESULTS / "sim_throughput.csv", rows, fields)
    lines = ["# Simulation throughput under the `paper` disturbances", "",
             f"`python benchmarks/bench_sim.py throughput --first {first} --seeds {seeds}`: toursplit plans "
             "(IterationLimit(1000), not timed), one `simulate` call per (instance, seed): wall clock, and the "
             "process's CPU time (what the call costs when the machine is shared).", "",
             "| suite | disturbance | missions | missions/s (wall) | missions/s (CPU) | median CPU (ms) "
             "| median wall (ms) | p95 wall (ms) | max wall (ms) | UAV lost | violated sorties |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['suite']} | {r['disturbance']} | {r['missions']} | {r['missions_per_s']:.1f} | "
                     f"{r['cpu_missions_per_s']:.1f} | {r['cpu_median_ms']:.1f} | "
                     f"{r['median_ms']:.1f} | {r['p95_ms']:.1f} | {r['max_ms']:.1f} | {r['uav_lost']} | "
                     f"{r['violated_sorties']} of {r['sorties']} |")
    lines += ["", f"Machine: {machine_tag()}; load average when it ended: {os.getloadavg()[0]:.1f}.", ""]
    write_atomic(RESULTS / "sim_throughput.md", "\n".join(lines))
    print("\n".join(lines))


def _disturbance(instance, preset: str) -> Disturbance:
    d = Disturbance.paper(instance.uav.speed_mps)
    return d if preset == "paper" else d.replace(speed_factor=1.0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="what", required=True)
    sub.add_parser("equivalence")
    p = sub.add_parser("throughput")
    p.add_argument("--first", type=int, default=20)
    p.add_argument("--seeds", type=int, default=5)
    args = parser.parse_args()
    if args.what == "equivalence":
        equivalence()
    else:
        throughput(args.first, args.seeds)


if __name__ == "__main__":
    main()
