"""toursplit's scaling table: U15G5 ... U300G28 at wall-clock budgets of 1, 4, 16 and 64 s.

For each size and budget: the mean mission time, the gap to the best known plan (the best
of every run in the CSV and ``instances/best_known/``), the gap to the best proven lower
bound (``instances/best_known/``), and the search's iterations per second; then, per
size, how far the 16 s result is from the 64 s one (the issue's goal: within 1 %).

Runs are labelled (``--label``, default ``toursplit@<commit>``), so that the same table can
hold another version's rows (e.g. ``main``'s solver, run from a checkout of it with this
script: ``<checkout>/.venv/bin/python benchmarks/bench_scaling.py --label today ...``) and
compare iterations per second in one file. Every row records the machine's one-minute
load average when it started.

Commands (from the repository root; ``--lock FILE`` takes an exclusive ``flock`` on FILE around each timed
run, so that timed jobs sharing the machine take turns run by run)::

    # the table: 10 instances per size at 1, 4 and 16 s, 5 at 64 s
    nice -n 5 python benchmarks/bench_scaling.py --first 10 --first-64 5 [--lock FILE]

    # one run per instance at the longest budget, the shorter budgets read off its trace
    nice -n 5 python benchmarks/bench_scaling.py --first 2 --first-64 2 --one-run [--lock FILE]

    # a setting other than the default (the label names it: toursplit@<commit>[history=50])
    python benchmarks/bench_scaling.py --sizes U150G28 --first 10 --first-64 10 --one-run --param history=50

    # the summary alone
    python benchmarks/bench_scaling.py --summary-only

``--one-run`` uses the anytime property of the search: its schedule does not depend on the
budget, so the best plan a run holds at ``T`` seconds of its clock (its trace) is the plan
that a run stopped by ``TimeLimit(T)`` on the same machine would return. Each instance is
then run once, at the longest budget, and its rows for the shorter budgets are read off
the trace (their ``iterations`` and it/s are the long run's rate times the budget); the
rows say so in ``mode``. Separate runs (the default) also measure the machine's noise.

Results: ``benchmarks/results/toursplit_scaling.csv`` (rows already there are skipped, so
an interrupted run resumes) and ``benchmarks/results/toursplit_scaling.md``.
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path
from statistics import mean

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, finite_float, load_instance, locked, machine_tag, read_csv, write_atomic, write_csv  # noqa: E402
from bench_toursplit import references, warm_up  # noqa: E402

from coroute.bench.best_known import read_best_known_dir  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results"
CSV = RESULTS / "toursplit_scaling.csv"
SIZES = ("U15G5", "U30G10", "U45G15", "U60G20", "U75G25", "U150G28", "U300G28")
BUDGETS = (1.0, 4.0, 16.0, 64.0)
FIELDS = ("label", "suite", "instance", "budget_s", "seed", "mission_time_s", "iterations", "runtime_s",
          "iterations_per_s", "load1", "commit", "machine", "mode")


def commit() -> str:
    """The short commit of the toursplit being measured (the checkout it is imported from; ``unknown`` outside git)."""
    import coroute_solvers.toursplit

    try:
        out = subprocess.run(["git", "rev-parse", "--short", "HEAD"],
                             cwd=Path(coroute_solvers.toursplit.__file__).resolve().parent,
                             capture_output=True, text=True, timeout=10)
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def run(label: str, sizes, budgets, first: int, first_long: int, seed: int, csv: Path, lock: Path | None,
        one_run: bool = False, params: dict | None = None) -> None:
    from coroute.solver import TimeLimit
    from coroute_solvers.toursplit import solve

    warm_up()  # compile the kernels before any timed run
    rows = {(r["label"], r["instance"], r["budget_s"], r["seed"]): r for r in read_csv(csv)}
    tag, machine = commit(), machine_tag()
    budgets = sorted(budgets)
    for size in sizes:
        # One run per (instance, budget), or with one_run one per instance at the longest budget.
        runs = [(k, [b]) for b in budgets for k in range(first_long if b >= 64 else first)]
        if one_run:
            runs = [(k, [b for b in budgets if k < (first_long if b >= 64 else first)])
                    for k in range(max(first, first_long) if budgets else 0)]
        for k, wanted in runs:
            instance = load_instance(size, k)
            wanted = [b for b in wanted if (label, instance.name, f"{b:g}", str(seed)) not in rows]
            if not wanted:
                continue
            longest = max(wanted)
            with locked(lock):
                load1 = os.getloadavg()[0]
                started = time.perf_counter()
                result = solve(instance, seed=seed, stop=TimeLimit(longest), **(params or {}))
                runtime = time.perf_counter() - started
            iterations = int(result.info.get("iterations", 0))
            rate = iterations / max(result.runtime_s, 1e-9)
            for budget in wanted:
                if budget == longest:
                    objective, done, mode = result.objective_s if result.feasible else math.inf, iterations, "run"
                else:
                    held = [p.objective_s for p in result.trace if p.elapsed_s <= budget]
                    objective, done, mode = min(held, default=math.inf), int(rate * budget), f"trace of {longest:g} s"
                rows[(label, instance.name, f"{budget:g}", str(seed))] = {
                    "label": label, "suite": size, "instance": instance.name, "budget_s": f"{budget:g}",
                    "seed": seed, "mission_time_s": f"{objective:.3f}" if objective < math.inf else "",
                    "iterations": done, "runtime_s": f"{min(runtime, budget) if mode != 'run' else runtime:.3f}",
                    "iterations_per_s": f"{rate:.1f}", "load1": f"{load1:.2f}",
                    "commit": tag, "machine": machine, "mode": mode,
                }
                print(f"{label} {instance.name} {budget:g}s ({mode}): {objective / 60:.2f} min, "
                      f"{done} iterations, load {load1:.1f}", flush=True)
            write_csv(csv, sorted(rows.values(), key=_order), FIELDS)


def _order(row: dict):
    return (row["label"], SIZES.index(row["suite"]) if row["suite"] in SIZES else 99, float(row["budget_s"]),
            row["instance"], int(row["seed"]))


def summary(command: str, csv: Path) -> str:
    """The markdown tables of the CSV (see the module docstring)."""
    rows = [r for r in read_csv(csv) if finite_float(r["mission_time_s"]) is not None]
    best: dict[str, float] = defaultdict(lambda: math.inf)
    bound: dict[str, float] = {}
    for suite in {r["suite"] for r in rows}:
        by_solver, optimum, lower = references(suite)
        bound.update(lower)
        for times in by_solver.values():
            for name, t in times.items():
                best[name] = min(best[name], t)
        for name, t in optimum.items():
            best[name] = min(best[name], t)
    for name, entry in read_best_known_dir(ROOT / "instances" / "best_known").items():
        if finite_float(entry.get("mission_time_s")) is not None:
            best[name] = min(best[name], float(entry["mission_time_s"]))
    for r in rows:
        best[r["instance"]] = min(best[r["instance"]], float(r["mission_time_s"]))
    lines = [
        "# toursplit: scaling with size and budget",
        "",
        f"Last written by `{command}` from `{csv.name}` (commands in `benchmarks/bench_scaling.py`). "
        f"Machine: {machine_tag()}, 2 cores shared with other jobs (`load` is the mean one-minute load "
        "average when the runs started). Mission times are the evaluator's, means in minutes; `gap_best` "
        "to the best plan known for the instance (any run here or in `instances/best_known/`), "
        "`gap_bound` to the best proven lower bound there ([n]: instances with one); it/s: the search's "
        "iterations per second of wall time.",
        "",
    ]
    for label in sorted({r["label"] for r in rows}):
        mine = [r for r in rows if r["label"] == label]
        lines += [f"## {label}", "",
                  "| size | budget (s) | runs | mission time (min) | gap_best (%) | gap_bound (%) [n] | it/s | load |",
                  "|---|---:|---:|---:|---:|---:|---:|---:|"]
        for size in SIZES:
            for budget in sorted({float(r["budget_s"]) for r in mine if r["suite"] == size}):
                group = [r for r in mine if r["suite"] == size and float(r["budget_s"]) == budget]
                times = [float(r["mission_time_s"]) for r in group]
                gaps = [float(r["mission_time_s"]) / best[r["instance"]] - 1 for r in group]
                bounded = [float(r["mission_time_s"]) / bound[r["instance"]] - 1 for r in group
                           if bound.get(r["instance"], 0) > 0]
                gap_bound = f"{100 * mean(bounded):.2f} [{len(bounded)}]" if bounded else "— [0]"
                lines.append(f"| {size} | {budget:g} | {len(group)} | {mean(times) / 60:.2f} | "
                             f"{100 * mean(gaps):.2f} | {gap_bound} | "
                             f"{mean(float(r['iterations_per_s']) for r in group):.0f} | "
                             f"{mean(float(r['load1']) for r in group):.1f} |")
        lines += ["", "16 s against 64 s on the instances run at both (mean of 16 s / 64 s - 1; goal: within 1 %):",
                  "", "| size | instances | 16 s vs 64 s (%) | worst (%) |", "|---|---:|---:|---:|"]
        for size in SIZES:
            at = {b: {r["instance"]: float(r["mission_time_s"]) for r in mine
                      if r["suite"] == size and float(r["budget_s"]) == b} for b in (16.0, 64.0)}
            common = sorted(set(at[16.0]) & set(at[64.0]))
            if common:
                ratios = [at[16.0][n] / at[64.0][n] - 1 for n in common]
                lines.append(f"| {size} | {len(common)} | {100 * mean(ratios):+.2f} | {100 * max(ratios):+.2f} |")
        lines.append("")
    labels = sorted({r["label"] for r in rows})
    if len(labels) > 1:
        lines += ["## Iterations per second, label against label (same instances and budgets)", "",
                  "| size | " + " | ".join(labels) + " |", "|---|" + "---:|" * len(labels)]
        for size in SIZES:
            cells = []
            for label in labels:
                speeds = [float(r["iterations_per_s"]) for r in rows if r["label"] == label and r["suite"] == size]
                cells.append(f"{mean(speeds):.0f}" if speeds else "—")
            lines.append(f"| {size} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--label", default=None, help="names these runs (default toursplit@<commit>)")
    parser.add_argument("--sizes", default=",".join(SIZES))
    parser.add_argument("--budgets", default=",".join(f"{b:g}" for b in BUDGETS), help="seconds, comma-separated")
    parser.add_argument("--first", type=int, default=10, help="instances per size below 64 s")
    parser.add_argument("--first-64", type=int, default=5, help="instances per size at 64 s and more")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=CSV, help="the CSV; the summary goes beside it, as .md")
    parser.add_argument("--lock", type=Path, help="a lock file shared with other timed jobs: one run at a time")
    parser.add_argument("--one-run", action="store_true",
                        help="run each instance once, at the longest budget, and read the shorter ones off its trace")
    parser.add_argument("--param", action="append", metavar="KEY=VALUE",
                        help="a toursplit parameter (repeatable; a YAML scalar value), named in the default label")
    parser.add_argument("--summary-only", action="store_true")
    args = parser.parse_args(argv)
    from coroute.cli import UserError, _params  # the CLI's own --param parsing, shared with solve and bench

    try:
        params = _params(args.param)
    except UserError as exc:
        parser.error(str(exc))
    command = "python benchmarks/bench_scaling.py " + " ".join(argv if argv is not None else sys.argv[1:])
    if not args.summary_only:
        label = args.label or f"toursplit@{commit()}" + "".join(f"[{k}={v}]" for k, v in params.items())
        run(label, args.sizes.split(","), [float(b) for b in args.budgets.split(",")], args.first, args.first_64,
            args.seed, args.out, args.lock, args.one_run, params)
    text = summary(command, args.out)
    write_atomic(args.out.with_suffix(".md"), text)
    print(text)


if __name__ == "__main__":
    main()
