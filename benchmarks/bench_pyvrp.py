"""toursplit against PyVRP on the special case where the UGV stays parked at one RNP.

With a single RNP the UGV never moves, so every sortie leaves the RNP, flies a loop and
lands back on it: the mission is a distance-constrained multi-trip vehicle routing
problem with a fixed recharge cost per trip, a problem that PyVRP's hybrid genetic
search (Wouda, Lan & Kool 2024) solves at the state of the art. This script generates
such missions, solves each with ``toursplit`` and with PyVRP at the same wall-clock
budget, and scores both plans with :func:`coroute.evaluate`.

The missions (:func:`single_rnp`): ``n`` AOIs uniform in a disc of radius
:data:`RADIUS_M` around the one RNP (the depot); the paper family's UAV (33 ft/s,
E = 287,700 J, P = 198 W: 1,453 s or 14.6 km of flight, alpha = 1), so that the disc's
radius is :data:`RANGE_FRACTION` (a third) of the UAV's range; a fixed-time recharge of
:data:`RECHARGE_S` (the paper's full recharge, 925 s) after every sortie.

The PyVRP model (:func:`pyvrp_model`), faithful to ``docs/model.md``: one depot (the
RNP), one client per AOI, as many vehicles as AOIs (a vehicle is one sortie; the trips
are independent since the UGV never moves), edge distance = UAV flight time in
milliseconds rounded *up*, maximum route distance = the usable flight time in
milliseconds rounded *down* (so every route PyVRP accepts is energy-feasible for the
evaluator), fixed vehicle cost = the recharge time in milliseconds. Its objective is
then the mission time (flight plus one recharge per sortie) up to the rounding of 1 ms
per leg; the table reports the evaluator's mission time of both plans.

PyVRP is a benchmark-only dependency (``pip install -e ".[bench]"``; measured with
``pyvrp==0.14.1``).

Commands (from the repository root; ``--lock FILE`` takes an exclusive ``flock`` on FILE around each timed
run, so that timed jobs sharing the machine take turns run by run)::

    # the table: n in {40, 100, 200}, 10 seeds each, both budgets (about 30 min)
    nice -n 5 python benchmarks/bench_pyvrp.py --sizes 40,100,200 --seeds 10 --budgets 5,20 [--lock FILE]

    # the summary alone, from the CSV
    python benchmarks/bench_pyvrp.py --summary-only

Results: ``benchmarks/results/toursplit_pyvrp.csv`` (one row per mission, budget and
solver; a rerun replaces its rows, and rows already present are skipped unless
``--rerun``) and ``benchmarks/results/toursplit_pyvrp.md``.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path
from statistics import mean

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, finite_float, locked, machine_tag, read_csv, write_atomic, write_csv  # noqa: E402
from bench_scaling import commit  # noqa: E402

from coroute import UAV, UGV, Instance, Node, Plan, Recharge, Sortie, evaluate  # noqa: E402
from coroute.generate import FEET_M  # noqa: E402
from coroute.model import Mission  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results"
CSV = RESULTS / "toursplit_pyvrp.csv"
FIELDS = ("instance", "n", "seed", "budget_s", "solver", "mission_time_s", "sorties", "feasible", "runtime_s",
          "iterations", "load1", "commit", "machine")
#: The paper family's UAV: 33 ft/s, 287.7 kJ, 198 W, landed waits (never used here), alpha 1.
UAV_SINGLE = UAV(speed_mps=33 * FEET_M, battery_j=287_700.0, power_w=198.0, wait_power_w=0.0, safety_factor=1.0)
#: The disc's radius as a share of the UAV's range (its usable flight distance).
RANGE_FRACTION = 1 / 3
RADIUS_M = RANGE_FRACTION * UAV_SINGLE.usable_j / UAV_SINGLE.power_w * UAV_SINGLE.speed_mps
#: A fixed-time recharge after every sortie (the paper's full recharge, 287,700 J at 311 W).
RECHARGE_S = 925.0
#: PyVRP works in integers: milliseconds.
UNITS_PER_S = 1000


def single_rnp(n: int, seed: int) -> Instance:
    """A mission whose UGV stays parked: ``n`` AOIs uniform in a disc around the one RNP.

    Parameters
    ----------
    n
        Number of AOIs.
    seed
        Seed of ``numpy.random.default_rng``: ``r = RADIUS_M sqrt(u)``, ``theta = 2 pi v``
        with ``u, v = rng.random((2, n))``, positions rounded to 1 cm.
    """
    rng = np.random.default_rng(seed)
    u, v = rng.random((2, n))
    r, theta = RADIUS_M * np.sqrt(u), 2 * np.pi * v
    xy = np.round(np.column_stack((r * np.cos(theta), r * np.sin(theta))), 2)
    nodes = (Node("R0", "rnp", 0.0, 0.0),) + tuple(Node(f"A{k}", "aoi", float(x), float(y)) for k, (x, y) in
                                                  enumerate(xy.tolist()))
    return Instance(nodes, (), "R0", UAV_SINGLE, UGV(15 * FEET_M), Recharge(RECHARGE_S, math.inf), False,
                    mission=Mission(f"single-U{n}-{seed:04d}", "single-rnp", seed))


def pyvrp_model(instance: Instance):
    """The PyVRP model of a single-RNP mission (see the module docstring)."""
    from pyvrp import Model

    uav = instance.uav
    fly_ms = np.ceil(instance.fly_m / uav.speed_mps * UNITS_PER_S).astype(np.int64)
    usable_ms = math.floor(uav.usable_j / uav.power_w * UNITS_PER_S)
    model = Model()
    aois = list(instance.aoi_indices)
    nodes = [instance.depot_index] + aois
    locations = [model.add_location(x=float(instance.xy[i, 0]), y=float(instance.xy[i, 1]),
                                    name=instance.nodes[i].id) for i in nodes]
    depot = model.add_depot(locations[0], name=instance.nodes[nodes[0]].id)
    for location, i in zip(locations[1:], aois, strict=True):
        model.add_client(location, name=instance.nodes[i].id)
    model.add_vehicle_type(num_available=len(aois), start_depot=depot, end_depot=depot, max_distance=usable_ms,
                           fixed_cost=round(instance.recharge.fixed_s * UNITS_PER_S))
    for a, i in zip(locations, nodes, strict=True):
        for b, j in zip(locations, nodes, strict=True):
            if i != j:
                model.add_edge(a, b, distance=int(fly_ms[i, j]))
    return model


def pyvrp_plan(instance: Instance, seconds: float, seed: int) -> tuple[Plan | None, int]:
    """PyVRP's best plan within ``seconds`` (None when it found no feasible one) and its iterations."""
    from pyvrp.stop import MaxRuntime

    result = pyvrp_model(instance).solve(MaxRuntime(seconds), seed=seed, display=False)
    if not result.is_feasible():
        return None, result.num_iterations
    depot = instance.nodes[instance.depot_index].id
    aois = [instance.nodes[a].id for a in instance.aoi_indices]
    sorties = []
    for route in result.best.routes():
        visits = tuple(aois[activity.idx] for activity in route if activity.is_client())
        if visits:
            sorties.append(Sortie(depot, visits, depot))
    return Plan(tuple(sorties)), result.num_iterations


def run(sizes, seeds, budgets, solvers, rerun: bool, csv: Path, lock: Path | None) -> None:
    from coroute.solver import IterationLimit, TimeLimit
    from coroute_solvers.toursplit import solve

    # Compile every kernel (restarts and crossovers included) before any timed run.
    solve(single_rnp(20, 0), seed=0, stop=IterationLimit(300), restart_after=40)
    rows = {(r["instance"], r["budget_s"], r["solver"]): r for r in read_csv(csv)}
    tag, machine = commit(), machine_tag()
    for n in sizes:
        for seed in range(seeds):
            instance = single_rnp(n, seed)
            for budget in budgets:
                for solver in solvers:
                    key = (instance.name, f"{budget:g}", solver)
                    if key in rows and not rerun:
                        continue
                    with locked(lock):
                        load1 = os.getloadavg()[0]
                        started = time.perf_counter()
                        if solver == "pyvrp":
                            plan, iterations = pyvrp_plan(instance, budget, seed)
                        else:
                            result = solve(instance, seed=seed, stop=TimeLimit(budget))
                            plan, iterations = result.plan, result.info.get("iterations")
                        runtime = time.perf_counter() - started
                    report = evaluate(instance, plan) if plan is not None else None
                    feasible = report is not None and report.feasible
                    rows[key] = {
                        "instance": instance.name, "n": n, "seed": seed, "budget_s": f"{budget:g}", "solver": solver,
                        "mission_time_s": f"{report.mission_time_s:.3f}" if feasible else "",
                        "sorties": len(plan.sorties) if plan is not None else "", "feasible": feasible,
                        "runtime_s": f"{runtime:.3f}", "iterations": iterations, "load1": f"{load1:.2f}", "commit": tag,
                        "machine": machine,
                    }
                    print(f"{instance.name} {budget:g}s {solver}: "
                          f"{report.mission_time_s if feasible else math.inf:.1f} s, "
                          f"{rows[key]['sorties']} sorties, {iterations} iterations", flush=True)
                    ordered = sorted(rows.values(), key=lambda r: (int(r["n"]), int(r["seed"]), float(r["budget_s"]),
                                                                   r["solver"]))
                    write_csv(csv, ordered, FIELDS)


def summary(command: str, csv: Path) -> str:
    """The markdown table: per n and budget, toursplit's mission time over PyVRP's."""
    rows = read_csv(csv)
    cell = {(r["instance"], r["budget_s"], r["solver"]): r for r in rows}
    lines = [
        "# toursplit against PyVRP, single-RNP missions",
        "",
        f"Last written by `{command}` from `{csv.name}` (the commands are in "
        "`benchmarks/bench_pyvrp.py`). Machine: "
        f"{machine_tag()} (2 cores shared with other jobs). Both plans scored by `coroute.evaluate`; "
        "ratio = toursplit's mission time / PyVRP's on the same mission at the same wall-clock budget "
        "(below 1: toursplit better). Sorties: mean per plan.",
        "",
        "| n | budget (s) | missions | mean ratio | worst ratio | best ratio | toursplit better / equal / worse "
        "| sorties toursplit | sorties PyVRP | iterations toursplit | iterations PyVRP |",
        "|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|",
    ]
    groups = sorted({(int(r["n"]), float(r["budget_s"])) for r in rows})
    for n, budget in groups:
        ratios, ours_s, theirs_s, ours_it, theirs_it = [], [], [], [], []
        for r in rows:
            if int(r["n"]) != n or float(r["budget_s"]) != budget or r["solver"] != "toursplit":
                continue
            other = cell.get((r["instance"], r["budget_s"], "pyvrp"))
            a = finite_float(r["mission_time_s"])
            b = finite_float(other["mission_time_s"]) if other else None
            if a is None or b is None:
                continue
            ratios.append(a / b)
            ours_s.append(int(r["sorties"]))
            theirs_s.append(int(other["sorties"]))
            ours_it.append(int(r["iterations"]))
            theirs_it.append(int(other["iterations"]))
        if not ratios:
            continue
        better = sum(x < 1 - 1e-9 for x in ratios)
        worse = sum(x > 1 + 1e-9 for x in ratios)
        lines.append(f"| {n} | {budget:g} | {len(ratios)} | {mean(ratios):.4f} | {max(ratios):.4f} | "
                     f"{min(ratios):.4f} | {better} / {len(ratios) - better - worse} / {worse} | "
                     f"{mean(ours_s):.1f} | {mean(theirs_s):.1f} | {mean(ours_it):.0f} | {mean(theirs_it):.0f} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sizes", default="40,100,200", help="comma-separated AOI counts")
    parser.add_argument("--seeds", type=int, default=10, help="missions 0..seeds-1 per size (also the solver seed)")
    parser.add_argument("--budgets", default="5,20", help="comma-separated wall-clock budgets (s)")
    parser.add_argument("--solvers", default="toursplit,pyvrp", help="toursplit, pyvrp or both")
    parser.add_argument("--rerun", action="store_true", help="replace rows already in the CSV")
    parser.add_argument("--summary-only", action="store_true", help="rewrite the summary from the CSV")
    parser.add_argument("--lock", type=Path, help="a lock file shared with other timed jobs: one run at a time")
    parser.add_argument("--out", type=Path, default=CSV, help=f"the CSV (default {CSV.relative_to(ROOT)}); the "
                        "summary goes beside it, as .md")
    args = parser.parse_args(argv)
    command = "python benchmarks/bench_pyvrp.py " + " ".join(argv if argv is not None else sys.argv[1:])
    if not args.summary_only:
        try:
            import pyvrp  # noqa: F401
        except ImportError:
            raise SystemExit("bench_pyvrp needs PyVRP: pip install -e \".[bench]\"") from None
        run([int(x) for x in args.sizes.split(",")], args.seeds, [float(x) for x in args.budgets.split(",")],
            args.solvers.split(","), args.rerun, args.out, args.lock)
    text = summary(command, args.out)
    write_atomic(args.out.with_suffix(".md"), text)
    print(text)


if __name__ == "__main__":
    main()
