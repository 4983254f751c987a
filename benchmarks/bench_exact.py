"""Benchmark the exact solver on the first N instances of a paper suite.

Solves each of ``paper(size, seed)`` for seeds ``0 .. N-1`` with a time limit, writes a CSV
and a markdown table to ``benchmarks/results/exact_<size>_first<N>_<limit>s.{csv,md}``,
prints the median and maximum runtime and the gaps, and records every result in
``instances/best_known/paper-<size>.yaml`` unless the entry there is already at least as good.

Usage::

    nice -n 10 python benchmarks/bench_exact.py --size U15G5 --first 20 --time-limit 600

Long runs: ``--lock FILE`` takes the lock per instance (other timed runs
interleave), ``--resume`` keeps the instances already in the CSV; the CSV, the markdown table,
the progress trace (``*_trace.csv``: bound and incumbent over time) and the best-known file are
written after every instance.
"""

from __future__ import annotations

import argparse
import datetime
import platform
import statistics
import sys
import time
from pathlib import Path

import yaml
from _common import locked, read_csv, write_atomic, write_csv

from coroute.evaluate import evaluate
from coroute.generate import paper
from coroute.solver import TimeLimit
from coroute.solver import solve as coroute_solve
from coroute_solvers.exact import SOLVER_VERSION, solve

ROOT = Path(__file__).resolve().parent.parent
#: What the price-and-enumerate path reports in ``info``, kept per run in the CSV.
PRICING_INFO = ("walks", "walks_s", "cg_iterations", "cg_exact_pricings", "cg_columns", "cg_cuts", "cg_s",
                "cg_converged")


def _plan_dict(plan) -> list[dict]:
    return [{"start": s.start, "visits": list(s.visits), "end": s.end, "ugv_route": list(s.ugv_route)}
            for s in plan.sorties]


def _backends() -> str:
    from importlib.metadata import version

    return f"ortools {version('ortools')} (SCIP), highspy {version('highspy')}"


def _plan_by(instance, result, initial, warm_start) -> str:
    """Who found the returned plan: the exact MILP, the warm start, or the exact solver's greedy incumbent."""
    if len(result.trace) > 1:
        return "exact"
    if initial is not None and abs(evaluate(instance, initial).mission_time_s - result.objective_s) <= 1e-9 * \
            result.objective_s:
        return warm_start
    return "exact" if result.status.value == "optimal" else "exact (greedy incumbent)"


def _better_entry(new: dict, old: dict | None) -> bool:
    """True when ``new`` is no worse than ``old``: a mission time no larger and a bound no smaller.

    An equal entry is replaced too, so that the provenance is the latest run's.
    """
    if old is None:
        return True
    no_longer = new["mission_time_s"] <= old["mission_time_s"] * (1 + 1e-9)
    no_weaker = (new.get("lower_bound_s") or 0) >= (old.get("lower_bound_s") or 0) * (1 - 1e-12)
    return no_longer and no_weaker


def record_best_known(size: str, rows: list[dict], plans: dict) -> Path:
    path = ROOT / "instances" / "best_known" / f"paper-{size}.yaml"
    data = yaml.safe_load(path.read_text()) if path.exists() else None
    data = data or {}
    entries = data.setdefault("instances", {})
    for row in rows:
        name = row["instance"]
        new = {
            "mission_time_s": row["mission_time_s"], "mission_time_min": row["mission_time_s"] / 60,
            "lower_bound_s": row["lower_bound_s"], "status": row["status"], "solver": row["plan_by"],
            "bound_by": "exact",
            "version": SOLVER_VERSION, "backends": _backends(), "runtime_s": row["runtime_s"],
            "time_limit_s": row["time_limit_s"],
            "machine": row["machine"], "date": row["date"], "plan": _plan_dict(plans[name]),
        }
        old = entries.get(name)
        if old is not None and new["mission_time_s"] <= old["mission_time_s"] * (1 + 1e-9):
            # Same plan value: keep the larger bound, whichever run found it.
            new["lower_bound_s"] = max(new["lower_bound_s"], old.get("lower_bound_s") or 0)
        if _better_entry(new, old):
            entries[name] = new
        elif (new["lower_bound_s"] or 0) > (old.get("lower_bound_s") or 0) * (1 + 1e-12):
            # A worse plan but a stronger bound: keep the recorded plan, raise its bound.
            entries[name] = {**old, "lower_bound_s": new["lower_bound_s"], "bound_by": "exact",
                             "bound_version": SOLVER_VERSION, "bound_time_limit_s": row["time_limit_s"],
                             "bound_date": row["date"],
                             "status": "optimal" if new["lower_bound_s"] >= old["mission_time_s"] * (1 - 1e-6)
                             else "timeout"}
    data = {
        "family": "paper", "size": size,
        "about": ("Best-known plans of coroute.generate.paper(size, seed); instance name -> mission time, proven "
                  "lower bound and how it was found (solver: who found the plan; bound_by: who proved the bound). "
                  "Written by benchmarks/bench_exact.py; an entry is never replaced by a worse one."),
        "instances": dict(sorted(entries.items())),
    }
    write_atomic(path, yaml.safe_dump(data, sort_keys=False, width=120))
    return path


def _solve_one(args, seed: int, machine: str, date: str):
    """Warm start (if any) and the exact solver on ``paper(size, seed)``: ``(row, plan, trace)``."""
    instance = paper(args.size, seed)
    t0 = time.perf_counter()
    initial, limit = None, args.time_limit
    if args.warm_start:
        initial = coroute_solve(instance, args.warm_start, seed=0, stop=TimeLimit(args.warm_time)).plan
        limit = max(1.0, args.time_limit - (time.perf_counter() - t0))
    result = solve(instance, stop=TimeLimit(limit), initial_plan=initial, log=args.log, progress=args.progress)
    wall = time.perf_counter() - t0
    offset = wall - result.runtime_s  # the warm start's share
    row = {
        "instance": instance.name, "status": result.status.value,
        "mission_time_s": result.objective_s, "lower_bound_s": result.lower_bound_s,
        "gap_bound": result.gap_bound, "runtime_s": round(wall, 3),
        "columns": result.info.get("columns", result.info.get("gap_columns")),
        "lp_bound_s": result.info.get("lp_bound_s"), "method": result.info.get("method"),
        **{k: result.info.get(k) for k in PRICING_INFO},
        "time_limit_s": args.time_limit, "machine": machine, "date": date,
        "warm_start": args.warm_start or "", "plan_by": _plan_by(instance, result, initial, args.warm_start),
        "subsets": " ".join(f"{s['aois']}:{s['bound_s'] / 60:.2f}{'' if s['proven'] else '?'}"
                            for s in result.info.get("subsets", [])),
    }
    trace = [{"instance": instance.name, "elapsed_s": round(offset + t, 3), "bound_s": b, "incumbent_s": u}
             for t, b, u in result.info.get("progress", [])]
    return row, result.plan, trace


def _stem(args) -> str:
    return (f"exact_{args.size}_first{args.first}" + (f"_from{args.start}" if args.start else "")
            + f"_{args.time_limit:g}s" + (f"_warm-{args.warm_start}" if args.warm_start else ""))


def _command(args) -> str:
    return ("nice -n 5 python benchmarks/bench_exact.py" + (" --lock LOCKFILE" if args.lock else "")
            + f" --size {args.size}"
            + (f" --start {args.start}" if args.start else "")
            + f" --first {args.first} --time-limit {args.time_limit:g}"
            + (f" --warm-start {args.warm_start} --warm-time {args.warm_time:g}" if args.warm_start else ""))


def _markdown(args, rows: list[dict]) -> str:
    times = [float(r["runtime_s"]) for r in rows]
    gaps = [100 * float(r["gap_bound"] or 0) for r in rows]
    n_opt = sum(r["status"] == "optimal" for r in rows)
    summary = (f"{args.size}, seeds {args.start}..{args.start + args.first - 1}, time limit {args.time_limit:g} s"
               + ("" if len(rows) == args.first else f" ({len(rows)} of {args.first} run)")
               + f": {n_opt}/{len(rows)} proven optimal; runtime median {statistics.median(times):.1f} s, "
               f"max {max(times):.1f} s; bound gap median {statistics.median(gaps):.3f} %, max {max(gaps):.3f} %")
    lines = [f"# exact on paper {args.size}", "", summary, "",
             f"Machine: {rows[0]['machine']}; {rows[0]['date']}; {SOLVER_VERSION}; command: `{_command(args)}`", "",
             "| instance | status | mission time (min) | lower bound (min) | gap (%) | LP bound (min) | "
             "runtime (s) | columns | method |",
             "|---|---|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        lp = "" if r["lp_bound_s"] in (None, "") else f"{float(r['lp_bound_s']) / 60:.3f}"
        method = (r["method"] or "").split(" (")[0]
        columns = "—" if r["columns"] in (None, "") else r["columns"]
        lines.append(f"| {r['instance']} | {r['status']} | {float(r['mission_time_s']) / 60:.3f} | "
                     f"{float(r['lower_bound_s'] or 0) / 60:.3f} | {100 * float(r['gap_bound'] or 0):.3f} | {lp} | "
                     f"{float(r['runtime_s']):.1f} | {columns} | {method} |")
    if any(r["subsets"] for r in rows):
        lines += ["", "Bounds of AOI subsets solved exactly (AOIs kept: bound in min; `?` = stopped by the time "
                  "limit, its dual bound):", ""]
        lines += [f"- {r['instance']}: {r['subsets']}" for r in rows if r["subsets"]]
    return "\n".join(lines) + "\n", summary


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="U15G5")
    parser.add_argument("--first", type=int, default=20, help="solve seeds start .. start+first-1")
    parser.add_argument("--start", type=int, default=0, help="first seed")
    parser.add_argument("--time-limit", type=float, default=600.0, help="seconds per instance")
    parser.add_argument("--warm-start", default=None, help="a registered solver whose plan starts the exact solver")
    parser.add_argument("--warm-time", type=float, default=30.0, help="seconds for the warm-start solver (out of "
                        "the time limit)")
    parser.add_argument("--no-record", action="store_true", help="do not update instances/best_known")
    parser.add_argument("--resume", action="store_true", help="keep the instances already in the results CSV "
                        "(same command) and run the others")
    parser.add_argument("--lock", default=None, help="flock this file around each instance (e.g. the shared "
                        "benchmark lock), so that other timed runs interleave")
    parser.add_argument("--log", action="store_true", help="print the LP and MILP solvers' logs")
    parser.add_argument("--progress", action="store_true", help="print the bound, the incumbent and the gap as "
                        "they improve")
    args = parser.parse_args(argv)

    python = f"{platform.python_implementation()} {platform.python_version()}"
    machine = f"{platform.node()} ({platform.machine()}, {python})"
    out = ROOT / "benchmarks" / "results"
    out.mkdir(parents=True, exist_ok=True)
    stem = _stem(args)
    seeds = range(args.start, args.start + args.first)
    names = {paper_name(args.size, seed) for seed in seeds}
    rows = [r for r in read_csv(out / f"{stem}.csv") if r["instance"] in names] if args.resume else []
    traces = [r for r in read_csv(out / f"{stem}_trace.csv") if r["instance"] in names] if args.resume else []
    done = {r["instance"] for r in rows}
    for seed in seeds:
        if paper_name(args.size, seed) in done:
            continue
        date = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
        with locked(args.lock):
            row, plan, trace = _solve_one(args, seed, machine, date)
        rows.append(row)
        traces += trace
        gap = row["gap_bound"]
        print(f"{row['instance']}: {row['status']}, {row['mission_time_s'] / 60:.3f} min, bound "
              f"{(row['lower_bound_s'] or 0) / 60:.3f} min, gap {100 * (gap or 0):.3f} %, {row['runtime_s']:.1f} s, "
              f"{row['columns']} columns", flush=True)
        rows.sort(key=lambda r: r["instance"])
        write_csv(out / f"{stem}.csv", rows, list(row))
        write_csv(out / f"{stem}_trace.csv", traces, ["instance", "elapsed_s", "bound_s", "incumbent_s"])
        text, summary = _markdown(args, rows)
        write_atomic(out / f"{stem}.md", text)
        if not args.no_record:
            record_best_known(args.size, [row], {row["instance"]: plan})
    if not rows:
        return 0
    print(_markdown(args, rows)[1])
    if not args.no_record:
        print("best known:", ROOT / "instances" / "best_known" / f"paper-{args.size}.yaml")
    return 0


def paper_name(size: str, seed: int) -> str:
    """The name ``coroute.generate.paper(size, seed)`` gives its instance."""
    return f"{size}-{seed:04d}"


if __name__ == "__main__":
    sys.exit(main())
