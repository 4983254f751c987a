"""Benchmark the ``toursplit`` solver on the paper's suites, beside the baselines, and its anytime curve.

Commands (run from the repository root; the machine's cores are shared, so ``nice``)::

    # U15G5, first 20: gap to the proven optimum (or best known) with the default stop
    nice -n 10 python benchmarks/bench_toursplit.py --suite U15G5 --first 20 --stop default

    # all five suites, first 20 each, at a fifth of the paper's DRL(10240) GPU runtime
    nice -n 10 python benchmarks/bench_toursplit.py --suite all --first 20 --stop fifth-drl

    # the same with the default (iteration-based, reproducible) stop
    nice -n 10 python benchmarks/bench_toursplit.py --suite all --first 20 --stop default

    # the anytime curve on U45G15 (mean gap vs time), written to docs/anytime_U45G15.png
    nice -n 10 python benchmarks/bench_toursplit.py --anytime U45G15 --first 10 --budget 20.48

``--stop`` is ``default`` (:func:`coroute_solvers.toursplit.default_stop` of each instance), ``iters:N``,
``time:S`` or ``fifth-drl`` (a time limit of one fifth of the paper's DRL(10240) runtime
for the suite, Tables I-II: 2.44, 4.60, 6.38, 8.12, 10.10 s on an RTX 4090). Instance ``k``
of a suite is ``instances/paper/<suite>/<suite>-kkkk.yaml`` (the generator's seed ``k``
when the file is absent), as in ``bench_baselines.py``, whose per-instance results
(``benchmarks/results/baselines_<suite>.csv``: greedy, maini, ortools, drl-sample, exact,
whichever were run) are read and compared on the same instances.

Results: ``benchmarks/results/toursplit_<suite>.csv`` (one row per instance, stop and
seed; reruns replace their rows) and ``benchmarks/results/toursplit_summary.md``. Gaps:
``gap_best`` to the best mission time any run in these files found for the instance;
``gap_opt`` to a proven optimum (a baseline row with status ``optimal``, or a row of
``instances/best_known/*.csv`` whose ``lower_bound_s`` meets its ``mission_time_s``);
``gap_bound`` to the best proven lower bound.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections import defaultdict
from pathlib import Path
from statistics import mean

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import finite_float, load_instance, machine_tag, read_csv, write_csv  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
BEST_KNOWN = ROOT / "instances" / "best_known"
DOCS = ROOT / "docs"
ALL = ("U15G5", "U30G10", "U45G15", "U60G20", "U75G25")
#: The paper's DRL(10240) runtime (s) per suite (Tables I-II, RTX 4090).
PAPER_DRL_S = {"U15G5": 2.44, "U30G10": 4.60, "U45G15": 6.38, "U60G20": 8.12, "U75G25": 10.10}
FIELDS = ("suite", "instance", "stop", "seed", "mission_time_s", "mission_time_min", "status", "feasible",
          "runtime_s", "iterations", "split_cost_s", "machine")
BASELINES = ("greedy", "maini", "ortools", "drl-sample", "drl-greedy", "drl-1024", "drl-10240", "exact")
TOLERANCE = 1e-6


def make_stop(spec: str, suite: str):
    """The stopping criterion named by ``spec`` (see the module docstring; ``None``: the solver's default)."""
    from coroute.solver import IterationLimit, TimeLimit

    if spec == "default":
        return None
    if spec == "fifth-drl":
        return TimeLimit(PAPER_DRL_S[suite] / 5)
    kind, _, value = spec.partition(":")
    if kind == "iters":
        return IterationLimit(int(value))
    if kind == "time":
        return TimeLimit(float(value))
    raise SystemExit(f"unknown --stop {spec!r}: default, fifth-drl, iters:N or time:S")


# ------------------------------------------------------------------ files


def baseline_rows(suite: str) -> list[dict]:
    """Rows of ``baselines_<suite>.csv`` and, where the DRL plugin wrote one, ``drl_<suite>.csv``."""
    return read_csv(RESULTS / f"baselines_{suite}.csv") + read_csv(RESULTS / f"drl_{suite}.csv")


def references(suite: str) -> tuple[dict[str, dict[str, float]], dict[str, float], dict[str, float]]:
    """Per instance: baseline solver -> mission time; proven optimum; best proven lower bound."""
    by_solver: dict[str, dict[str, float]] = defaultdict(dict)
    optimum: dict[str, float] = {}
    bound: dict[str, float] = {}
    for row in baseline_rows(suite):
        t, lb = finite_float(row.get("mission_time_s")), finite_float(row.get("lower_bound_s"))
        name, solver = row["instance"], row["solver"]
        if t is not None and row.get("feasible", "True") == "True":
            by_solver[solver][name] = min(t, by_solver[solver].get(name, math.inf))
            if row.get("status") == "optimal":
                optimum[name] = t
        if lb is not None:
            bound[name] = max(lb, bound.get(name, 0.0))
    from coroute.bench.best_known import read_best_known_dir

    for name, entry in read_best_known_dir(BEST_KNOWN).items():
        if not name.startswith(f"{suite}-"):
            continue
        t, lb = finite_float(entry.get("mission_time_s")), finite_float(entry.get("lower_bound_s"))
        if lb is not None:
            bound[name] = max(lb, bound.get(name, 0.0))
            if t is not None and t - lb <= TOLERANCE * t:
                optimum[name] = t
    return by_solver, optimum, bound


# ------------------------------------------------------------------ runs
def warm_up() -> None:
    """Compile (or load from numba's cache) the kernels once, so no timed run pays for it."""
    from coroute.generate import paper
    from coroute.solver import IterationLimit
    from coroute_solvers.toursplit import solve

    # Every kernel: the exact split with detours (U15G5), the granular one (U30G10), restarts and crossovers.
    for size in ("U15G5", "U30G10"):
        solve(paper(size, 0), seed=0, stop=IterationLimit(300), restart_after=40)


def run_suite(suite: str, first: int, stop_spec: str, seed: int) -> list[dict]:
    from coroute_solvers.toursplit import solve

    warm_up()
    path = RESULTS / f"toursplit_{suite}.csv"
    rows = {(r["instance"], r["stop"], int(r["seed"])): r for r in read_csv(path)}
    for k in range(first):
        instance = load_instance(suite, k)
        result = solve(instance, seed=seed, stop=make_stop(stop_spec, suite))
        row = {
            "suite": suite, "instance": instance.name, "stop": stop_spec, "seed": seed,
            "mission_time_s": f"{result.objective_s:.3f}", "mission_time_min": f"{result.objective_s / 60:.3f}",
            "status": result.status.value, "feasible": result.feasible, "runtime_s": f"{result.runtime_s:.4f}",
            "iterations": result.info.get("iterations"), "split_cost_s": f"{result.info.get('split_cost_s'):.3f}",
            "machine": machine_tag(),
        }
        rows[(instance.name, stop_spec, seed)] = row
        print(f"{suite} {instance.name} {stop_spec}: {result.objective_s / 60:.2f} min in {result.runtime_s:.2f} s "
              f"({result.info.get('iterations')} iterations)", flush=True)
    order = sorted(rows.values(), key=lambda r: (r["stop"], int(r["instance"].rsplit("-", 1)[-1]), int(r["seed"])))
    write_csv(path, order, FIELDS)
    return order


def summarise(suite: str) -> list[str]:
    """Markdown table lines for one suite: each toursplit stop beside the baselines on the same instances."""
    ours = read_csv(RESULTS / f"toursplit_{suite}.csv")
    if not ours:
        return []
    by_solver, optimum, bound = references(suite)
    best: dict[str, float] = defaultdict(lambda: math.inf)
    for times in by_solver.values():
        for name, t in times.items():
            best[name] = min(best[name], t)
    for row in ours:
        t = finite_float(row["mission_time_s"])
        if t is not None:
            best[row["instance"]] = min(best[row["instance"]], t)
    lines = []
    stops = sorted({r["stop"] for r in ours})
    names = sorted({r["instance"] for r in ours if finite_float(r["mission_time_s"]) is not None})
    entries = []
    for stop in stops:
        runs = {r["instance"]: r for r in ours if r["stop"] == stop and finite_float(r["mission_time_s"]) is not None}
        if set(runs) != set(names):
            continue  # compare like with like: only stops run on every instance
        entries.append((f"toursplit ({stop})", {n: float(runs[n]["mission_time_s"]) for n in names},
                        mean(float(runs[n]["runtime_s"]) for n in names)))
    rows_of_baselines = baseline_rows(suite)
    missing = []
    for solver in BASELINES:
        times = by_solver.get(solver, {})
        if not all(n in times for n in names):
            missing.append(solver)
            continue
        runtimes = [finite_float(r["runtime_s"]) for r in rows_of_baselines
                    if r["solver"] == solver and r["instance"] in names]
        runtimes = [x for x in runtimes if x is not None]
        entries.append((solver, {n: times[n] for n in names}, mean(runtimes) if runtimes else math.nan))
    for solver, times, runtime in entries:
        values = [times[n] for n in names]
        gap_best = mean(times[n] / best[n] - 1 for n in names) * 100
        opt = [n for n in names if n in optimum]
        gap_opt = f"{mean(times[n] / optimum[n] - 1 for n in opt) * 100:.2f} [{len(opt)}]" if opt else "— [0]"
        lb = [n for n in names if bound.get(n, 0) > 0]
        gap_lb = f"{mean(times[n] / bound[n] - 1 for n in lb) * 100:.2f} [{len(lb)}]" if lb else "— [0]"
        lines.append(f"| {suite} | {solver} | {len(names)} | {mean(values) / 60:.2f} | {runtime:.3f} | "
                     f"{gap_best:.2f} | {gap_opt} | {gap_lb} |")
    missing = [s for s in missing if s != "exact"]
    absent = [s for s in missing if not by_solver.get(s)]
    if absent:
        lines.append(f"| {suite} | (no results on these instances: {', '.join(absent)}) | | | | | | |")
    return lines


def paired(suite: str) -> list[str]:
    """Markdown rows for baselines run on only some of the instances: toursplit on the same ones."""
    ours = read_csv(RESULTS / f"toursplit_{suite}.csv")
    by_solver, _, _ = references(suite)
    rows_of_baselines = baseline_rows(suite)
    lines = []
    for solver in BASELINES:
        times = by_solver.get(solver, {})
        for stop in sorted({r["stop"] for r in ours}):
            mine = {r["instance"]: float(r["mission_time_s"]) for r in ours
                    if r["stop"] == stop and finite_float(r["mission_time_s"]) is not None}
            common = sorted(set(mine) & set(times))
            if not common or len(common) == len(mine):
                continue
            runtime = [finite_float(r["runtime_s"]) for r in rows_of_baselines if r["solver"] == solver
                       and r["instance"] in common]
            runtime = [x for x in runtime if x is not None]
            ratio = mean(mine[n] for n in common) / mean(times[n] for n in common) - 1
            lines.append(f"| {suite} | {solver} | toursplit ({stop}) | {len(common)} | "
                         f"{mean(times[n] for n in common) / 60:.2f} | {mean(runtime) if runtime else math.nan:.2f} | "
                         f"{mean(mine[n] for n in common) / 60:.2f} | {100 * ratio:+.1f} |")
    return lines


def write_summary(command: str) -> None:
    body = []
    for suite in ALL:
        body += summarise(suite)
    head = [
        "# toursplit on the paper's suites",
        "",
        f"Last written by `{command}`; the rows gather every run recorded in `toursplit_<suite>.csv` (the "
        f"commands are in `benchmarks/bench_toursplit.py`). Machine: {machine_tag()} "
        "(2 cores shared with other jobs: runtimes are indicative; "
        "time-limited runs are not bit-reproducible, `default` ones are). Mission times are the evaluator's, "
        "means in minutes; runtime is the mean per instance in seconds. Baselines are read from "
        "`baselines_<suite>.csv` on the same instances. `gap_best`: to the best any run found for the "
        "instance; `gap_opt`: to a proven optimum ([n] instances with one); `gap_bound`: to the best proven "
        "lower bound. `fifth-drl` is a time limit of one fifth of the paper's DRL(10240) GPU runtime "
        "(0.49, 0.92, 1.28, 1.62, 2.02 s).",
        "",
        "| suite | solver | runs | mission time (min) | runtime (s) | gap_best (%) | gap_opt (%) [n] "
        "| gap_bound (%) [n] |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    pairs = [line for suite in ALL for line in paired(suite)]
    if pairs:
        body += [
            "",
            "## Baselines run on only some instances (preliminary), toursplit on the same ones",
            "",
            "| suite | baseline | toursplit | instances | baseline (min) | baseline runtime (s) | toursplit (min) "
            "| toursplit vs baseline (%) |",
            "|---|---|---|---:|---:|---:|---:|---:|",
            *pairs,
        ]
    (RESULTS / "toursplit_summary.md").write_text("\n".join(head + body) + "\n")


# ------------------------------------------------------------------ anytime
def anytime(suite: str, first: int, budget: float, seed: int) -> None:
    """Mean gap (to the best known) against time on ``suite``: CSV and PNG.

    Two curves: separate runs with time limits ``budget / 2^k`` (each sizes its search
    for its own budget: what a user who grants that time gets), and the improvement trace
    of the longest run (what one run shows along the way).
    """
    from coroute.solver import TimeLimit
    from coroute_solvers.toursplit import solve

    warm_up()
    budgets = [budget / 2**k for k in range(7, -1, -1)]
    finals: dict[float, dict[str, float]] = defaultdict(dict)
    traces = {}
    for k in range(first):
        instance = load_instance(suite, k)
        for limit in budgets:
            result = solve(instance, seed=seed, stop=TimeLimit(limit))
            finals[limit][instance.name] = result.objective_s
            if limit == budget:
                traces[instance.name] = [(p.elapsed_s, p.objective_s) for p in result.trace]
        print(f"{instance.name}: " + ", ".join(f"{t:.2f}s {finals[t][instance.name] / 60:.1f}" for t in budgets),
              flush=True)
    by_solver, optimum, _ = references(suite)
    ref = {}
    for name in traces:
        candidates = [f[name] for f in finals.values()] + [t[name] for t in by_solver.values() if name in t]
        candidates += [float(r["mission_time_s"]) for r in read_csv(RESULTS / f"toursplit_{suite}.csv")
                       if r["instance"] == name and finite_float(r["mission_time_s"]) is not None]
        ref[name] = optimum.get(name, min(candidates))

    def at(trace, t):
        value = math.inf
        for when, objective in trace:
            if when <= t:
                value = objective
        return value

    grid = [budget * 10 ** (e / 20) for e in range(-60, 1)]
    along = []
    for t in grid:
        gaps = [at(tr, t) / ref[n] - 1 for n, tr in traces.items()]
        if all(math.isfinite(g) for g in gaps):
            along.append((t, 100 * mean(gaps)))
    fixed = [(t, 100 * mean(finals[t][n] / ref[n] - 1 for n in traces)) for t in budgets]
    rows = [{"curve": "time-limited runs", "time_s": f"{t:.4f}", "mean_gap_pct": f"{g:.3f}"} for t, g in fixed]
    rows += [{"curve": f"trace of the {budget:g} s run", "time_s": f"{t:.4f}", "mean_gap_pct": f"{g:.3f}"}
             for t, g in along]
    write_csv(RESULTS / f"toursplit_anytime_{suite}.csv", rows, fields=("curve", "time_s", "mean_gap_pct"))

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.0, 4.2), dpi=120)
    ax.plot([t for t, _ in fixed], [g for _, g in fixed], "o-", color="C0", lw=2,
            label="toursplit, one run per time limit")
    ax.plot([t for t, _ in along], [g for _, g in along], color="C0", lw=1, ls="--", alpha=0.7,
            label=f"toursplit, trace of the {budget:g} s run")
    for i, solver in enumerate(("greedy", "maini", "ortools", "drl-sample")):
        times = by_solver.get(solver, {})
        if all(n in times for n in traces):
            gap = 100 * mean(times[n] / ref[n] - 1 for n in traces)
            ax.axhline(gap, color=f"C{i + 1}", ls=":", lw=1.2, label=f"{solver} ({gap:.1f} %)")
    ax.axvline(PAPER_DRL_S[suite] / 5, color="grey", ls="-.", lw=1,
               label=f"1/5 of the paper's DRL(10240) GPU time ({PAPER_DRL_S[suite] / 5:.2f} s)")
    ax.set_xscale("log")
    ax.set_ylim(bottom=0)
    ax.set_xlabel("time per instance (s, one shared CPU core)")
    ax.set_ylabel("mean gap to best known (%)")
    ax.set_title(f"toursplit anytime, {suite} (first {first} instances, seed {seed})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    out = DOCS / f"anytime_{suite}.png"
    tmp = out.with_name(out.stem + ".tmp.png")
    fig.savefig(tmp)
    tmp.replace(out)
    print("\n".join(f"{t:8.2f} s  {g:6.2f} %" for t, g in fixed))
    print(f"wrote {out} and {RESULTS / f'toursplit_anytime_{suite}.csv'}")


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--suite", default="U15G5", help="a size, a comma-separated list, or 'all'")
    parser.add_argument("--first", type=int, default=20, help="instances 0..first-1 of each suite")
    parser.add_argument("--stop", default="default", help="default | fifth-drl | iters:N | time:S")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--anytime", metavar="SUITE", help="draw the anytime curve on SUITE instead")
    parser.add_argument("--budget", type=float, default=20.48, help="longest time limit per instance for --anytime")
    parser.add_argument("--summary-only", action="store_true", help="rewrite the summary from the CSV files")
    args = parser.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    RESULTS.mkdir(parents=True, exist_ok=True)
    command = "python benchmarks/bench_toursplit.py " + " ".join(argv if argv is not None else sys.argv[1:])
    if args.anytime:
        anytime(args.anytime, args.first, args.budget, args.seed)
        return
    suites = ALL if args.suite == "all" else tuple(args.suite.split(","))
    if not args.summary_only:
        started = time.perf_counter()
        for suite in suites:
            run_suite(suite, args.first, args.stop, args.seed)
        print(f"done in {time.perf_counter() - started:.0f} s")
    write_summary(command)
    print((RESULTS / "toursplit_summary.md").read_text())


if __name__ == "__main__":
    main()
