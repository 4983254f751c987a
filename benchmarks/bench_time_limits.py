"""Does every solver return within its time limit? Wall time of ``coroute.solve`` against ``TimeLimit``.

Usage::

    nice -n 5 python benchmarks/bench_time_limits.py
    python benchmarks/bench_time_limits.py --solvers toursplit,greedy --limits 2 --instances 1

Every installed solver (``--solvers``, default all) runs with ``stop=TimeLimit(L)`` for each
limit ``L`` (``--limits``, default 2, 5 and 30 s) on the first ``--instances`` instances
(default 3) of each suite (``--suites``, default the paper's U45G15 and U75G25). Each run is
a fresh process, as ``coroute solve --time-limit L`` is: the wall time measured is that of the
whole ``solve`` call in it (numba compilation, checkpoint loading and the solver's own set-up
included, imports not), and the process's wall time is recorded too. A run passes when it
returns within ``max(1 s, 5 %)`` of its limit; a run still going at ``2 L + 60 s`` is killed (and
recorded so: its overshoot is at least ``L + 60 s``).

Results: ``benchmarks/results/time_limits.csv`` (one row per solver, limit and instance; a
rerun keeps other rows and replaces its own) and ``time_limits.md``: the overshoot of each
run and, per solver and limit, the worst overshoot and how many runs passed.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, load_instance, machine_tag, read_csv, write_atomic, write_csv  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results"
FIELDS = ("solver", "limit_s", "suite", "instance", "solve_wall_s", "overshoot_s", "allowed_s", "within",
          "status", "feasible", "mission_time_s", "runtime_s", "process_wall_s", "error", "machine", "code")


def allowed_overshoot(limit_s: float) -> float:
    """How far past its limit a solver may return: ``max(1 s, 5 %)``."""
    return max(1.0, 0.05 * limit_s)


def run_one(solver: str, suite: str, k: int, limit_s: float) -> dict:
    """In the child process: one timed solve call, as a JSON-able dict."""
    from coroute.solver import TimeLimit, solve

    instance = load_instance(suite, k)
    start = time.perf_counter()
    try:
        result = solve(instance, solver, seed=0, stop=TimeLimit(limit_s))
    except Exception as exc:  # recorded, not raised: one solver's failure is a row of the table
        return {"solve_wall_s": time.perf_counter() - start, "error": f"{type(exc).__name__}: {exc}"[:200]}
    wall = time.perf_counter() - start
    return {"solve_wall_s": wall, "status": result.status.value, "feasible": result.feasible,
            "mission_time_s": result.objective_s if result.feasible else "", "runtime_s": result.runtime_s,
            "error": ""}


def measure(solver: str, suite: str, k: int, limit_s: float, code: str) -> dict:
    """Run one case in a fresh process and return its row."""
    instance = f"{suite}-{k:04d}"
    row = {"solver": solver, "limit_s": limit_s, "suite": suite, "instance": instance, "machine": machine_tag(),
           "code": code, "allowed_s": allowed_overshoot(limit_s)}
    command = [sys.executable, __file__, "--one", solver, suite, str(k), repr(limit_s)]
    start = time.perf_counter()
    try:
        proc = subprocess.run(command, capture_output=True, text=True, timeout=2 * limit_s + 60)
    except subprocess.TimeoutExpired:
        wall = time.perf_counter() - start
        row.update(solve_wall_s=wall, process_wall_s=wall, error=f"killed after {wall:.0f} s")
    else:
        row["process_wall_s"] = time.perf_counter() - start
        lines = [line for line in proc.stdout.splitlines() if line.startswith("{")]
        if proc.returncode != 0 or not lines:
            row.update(solve_wall_s=row["process_wall_s"], error=(proc.stderr.strip().splitlines() or ["?"])[-1][:200])
        else:
            row.update(json.loads(lines[-1]))
    row["overshoot_s"] = row["solve_wall_s"] - limit_s
    row["within"] = not row.get("error") and row["overshoot_s"] <= row["allowed_s"]
    return row


def _key(row: dict) -> tuple:
    return (row["solver"], float(row["limit_s"]), row["suite"], row["instance"])


def markdown(rows: list[dict]) -> str:
    limits = sorted({float(r["limit_s"]) for r in rows})
    solvers = sorted({r["solver"] for r in rows})
    lines = ["# Time limits: wall time of `coroute.solve` with `TimeLimit(L)`", "",
             "Made by `benchmarks/bench_time_limits.py` (one fresh process per run; the wall time of the whole "
             f"`solve` call). Code: {', '.join(sorted({r['code'] for r in rows}))}. A run passes when it returns "
             "within max(1 s, 5 %) of its limit.", "",
             "## Worst overshoot per solver and limit (s), and the runs that passed", "",
             "| solver | " + " | ".join(f"L = {limit:g} s" for limit in limits) + " |",
             "|---|" + "---:|" * len(limits)]
    by = defaultdict(list)
    for r in rows:
        by[(r["solver"], float(r["limit_s"]))].append(r)
    for solver in solvers:
        cells = []
        for limit in limits:
            group = by.get((solver, limit), [])
            if not group:
                cells.append("-")
                continue
            worst = max(float(r["overshoot_s"]) for r in group)
            passed = sum(str(r["within"]) == "True" for r in group)
            mark = "" if passed == len(group) else " **over**"
            cells.append(f"{worst:+.2f} ({passed}/{len(group)}){mark}")
        lines.append(f"| {solver} | " + " | ".join(cells) + " |")
    lines += ["", "## Every run", "", "| solver | limit (s) | instance | solve wall (s) | overshoot (s) | status | "
              "process wall (s) | note |", "|---|---:|---|---:|---:|---|---:|---|"]
    for r in sorted(rows, key=lambda r: (r["solver"], float(r["limit_s"]), r["instance"])):
        note = r.get("error") or ""
        lines.append(f"| {r['solver']} | {float(r['limit_s']):g} | {r['instance']} | {float(r['solve_wall_s']):.2f} | "
                     f"{float(r['overshoot_s']):+.2f} | {r.get('status') or '-'} | {float(r['process_wall_s']):.2f} "
                     f"| {note} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--solvers", default="all", help="comma-separated names, or all installed (default)")
    parser.add_argument("--limits", default="2,5,30", help="time limits in seconds (default 2,5,30)")
    parser.add_argument("--suites", default="U45G15,U75G25")
    parser.add_argument("--instances", type=int, default=3, help="the first N instances of each suite")
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument("--rerun", action="store_true", help="run again what the CSV already holds")
    parser.add_argument("--one", nargs=4, metavar=("SOLVER", "SUITE", "K", "LIMIT"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.one:
        solver, suite, k, limit = args.one
        print(json.dumps(run_one(solver, suite, int(k), float(limit))))
        return 0

    from coroute.bench.run import code_version
    from coroute.solver import available_solvers

    solvers = sorted(available_solvers()) if args.solvers == "all" else args.solvers.split(",")
    limits = [float(x) for x in args.limits.split(",")]
    suites = args.suites.split(",")
    code = code_version()
    path = args.out / "time_limits.csv"
    rows = {_key(r): r for r in read_csv(path)}
    for suite in suites:
        for k in range(args.instances):
            for limit in limits:
                for solver in solvers:
                    key = (solver, limit, suite, f"{suite}-{k:04d}")
                    if key in rows and not args.rerun:
                        continue
                    row = measure(solver, suite, k, limit, code)
                    rows[key] = row
                    print(f"{solver:11s} L={limit:4g} {row['instance']}: {float(row['solve_wall_s']):7.2f} s "
                          f"({float(row['overshoot_s']):+.2f}) {row.get('status') or row.get('error')}", flush=True)
                    write_csv(path, list(rows.values()), FIELDS)
    write_atomic(args.out / "time_limits.md", markdown(list(rows.values())))
    print(f"wrote {path} and {args.out / 'time_limits.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
