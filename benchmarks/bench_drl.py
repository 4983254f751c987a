"""Benchmark the DRL plugin on the paper's suites, beside the other solvers and the paper's own gaps.

Usage::

    nice -n 10 python benchmarks/bench_drl.py --suite U15G5 --first 20 --modes greedy,aug,1024,10240
    nice -n 10 python benchmarks/bench_drl.py --suite U15G5 --first 20 --modes sample@aug,sample@greedy
    nice -n 10 python benchmarks/bench_drl.py --suite U45G15 --first 20 --modes greedy,1024 --checkpoint paper-U15G5

Instance ``k`` of a suite is ``instances/paper/<suite>/<suite>-kkkk.yaml`` (the same as
``coroute.generate.paper(suite, seed=k)``, used when the file is absent). Modes:

- ``greedy`` (``drl-greedy``), ``aug`` (``drl-aug``: 8 symmetries x every first action), and a
  number N for ``drl-sample`` with N samples (seed 0);
- ``sample@<mode>``: ``drl-sample`` (up to 10240 samples) under a time limit equal to the
  runtime that ``<mode>`` (``aug``, ``greedy``, ``1024``, ...) took on the same instance with
  the same checkpoint (run it first): sampling at equal wall time.

``--checkpoint`` defaults to the solver's own choice (the shipped checkpoint of the size, else
the closest size). Every plan is scored by the evaluator (``SolveResult.of``).

Results: ``benchmarks/results/drl_<suite>.csv`` (one row per instance, mode and checkpoint,
with the machine's load average while it ran; reruns replace their rows) and
``drl_<suite>.md``, a table of the mean mission time and runtime of each mode and checkpoint
beside the other solvers' rows of ``baselines_<suite>.csv`` and ``toursplit_<suite>.csv`` on
the same instances, with

- ``gap_drl10240``: mean per-instance gap to DRL(10240) of the reference checkpoint (the
  solver's default for the suite), the paper's "Gap" column;
- ``gap_opt``: mean per-instance gap to the proven optimum of ``instances/best_known``
  (entries with status ``optimal``), over the instances that have one;
- the paper's gap and runtime for the same row (Tables I and II).
"""

from __future__ import annotations

import argparse
import os
import sys
from collections import defaultdict
from pathlib import Path
from statistics import mean

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, finite_float, load_instance, machine_tag, read_csv, write_atomic, write_csv  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results"
BEST_KNOWN = ROOT / "instances" / "best_known"
FIELDS = ("suite", "instance", "solver", "checkpoint", "samples", "seed", "time_limit_s", "mission_time_s",
          "mission_time_min", "status", "feasible", "runtime_s", "fallback", "load_1min", "machine")
#: Samples drawn by a ``sample@<label>`` mode at most (its time limit usually stops it first).
EQUAL_TIME_SAMPLES = 10240
#: The paper's Tables I-II: gap (%) to its DRL(10240) and runtime (s), per suite and row.
PAPER = {
    "U15G5": {"drl-greedy": (8.6, 0.23), "drl-1024": (0.8, 0.24), "drl-10240": (0.0, 2.44), "maini": (13.5, 0.01)},
    "U30G10": {"drl-greedy": (6.5, 0.28), "drl-1024": (2.3, 0.46), "drl-10240": (0.1, 4.60), "maini": (16.3, 0.01)},
    "U45G15": {"drl-greedy": (6.8, 0.33), "drl-1024": (1.7, 0.56), "drl-10240": (0.0, 6.38), "maini": (13.9, 0.08)},
    "U60G20": {"drl-greedy": (10.5, 0.378), "drl-1024": (1.9, 0.83), "drl-10240": (0.0, 8.12), "maini": (13.4, 0.18)},
    "U75G25": {"drl-greedy": (14.0, 0.41), "drl-1024": (2.1, 1.04), "drl-10240": (0.0, 10.10), "maini": (10.5, 0.30)},
}


def label_of(mode: str) -> str:
    """The row label of a mode: ``drl-greedy``, ``drl-aug``, ``drl-<N>`` or ``drl-sample@<mode>``."""
    if mode in ("greedy", "aug"):
        return f"drl-{mode}"
    if mode.startswith("sample@"):
        label_of(mode.split("@", 1)[1])  # a mode it can match
        return f"drl-{mode}"
    if not mode.isdigit():
        raise SystemExit(f"bench_drl: unknown mode {mode!r} (greedy, aug, a sample count, or sample@<one of those>)")
    return f"drl-{int(mode)}"


def run_mode(instance, suite: str, mode: str, checkpoint: str | None, seed: int, rows: dict) -> dict | None:
    """One solve of ``instance`` in ``mode``; None when a ``sample@`` mode lacks the row it matches."""
    from coroute.solver import TimeLimit
    from coroute_solvers.drl import solve_aug, solve_greedy, solve_sample
    from coroute_solvers.drl.solve import default_checkpoint

    name = checkpoint or default_checkpoint(instance)
    label, limit, samples = label_of(mode), None, ""
    if mode == "greedy":
        result = solve_greedy(instance, checkpoint=name)
    elif mode == "aug":
        result = solve_aug(instance, checkpoint=name)
    elif mode.startswith("sample@"):
        matched = rows.get((instance.name, label_of(mode.split("@", 1)[1]), name))
        if matched is None or finite_float(matched["runtime_s"]) is None:
            return None
        limit, samples = float(matched["runtime_s"]), EQUAL_TIME_SAMPLES
        result = solve_sample(instance, samples=samples, seed=seed, checkpoint=name, stop=TimeLimit(limit))
        samples = result.info.get("samples", "")
    else:
        samples = int(mode)
        result = solve_sample(instance, samples=samples, seed=seed, checkpoint=name)
    return {
        "suite": suite, "instance": instance.name, "solver": label, "checkpoint": result.info.get("checkpoint", name),
        "samples": samples, "seed": seed, "time_limit_s": "" if limit is None else f"{limit:.4f}",
        "mission_time_s": f"{result.objective_s:.3f}", "mission_time_min": f"{result.objective_s / 60:.3f}",
        "status": str(result.status), "feasible": result.feasible, "runtime_s": f"{result.runtime_s:.4f}",
        "fallback": fallback.used if (fallback := result.info.get("fallback")) else "",
        "load_1min": f"{os.getloadavg()[0]:.2f}", "machine": machine_tag(),
    }


def optima(suite: str) -> dict[str, float]:
    """Proven optimal mission times (s) of ``suite`` from ``instances/best_known``, by instance name."""
    from coroute.bench.best_known import read_best_known

    out = {}
    for name, entry in read_best_known(BEST_KNOWN / f"paper-{suite}.yaml").items():
        t = finite_float(entry.get("mission_time_s"))
        if entry.get("status") == "optimal" and t is not None:
            out[name] = t
    return out


def reference_checkpoint(suite: str) -> str:
    """The checkpoint the DRL solvers use by default on ``suite`` (its DRL(10240) is the Gap's reference)."""
    from coroute_solvers.drl.solve import default_checkpoint

    return default_checkpoint(load_instance(suite, 0))


def summarise(suite: str, ours: list[dict]) -> str:
    """The markdown table of ``suite``: our modes per checkpoint and the other solvers on the same instances."""
    instances = sorted({r["instance"] for r in ours})
    per = defaultdict(dict)  # (label, checkpoint) -> instance -> (mission_time_s, runtime_s)
    loads = [x for r in ours if (x := finite_float(r.get("load_1min"))) is not None]
    for r in ours:
        if finite_float(r["mission_time_s"]) is not None:
            per[(r["solver"], r["checkpoint"])][r["instance"]] = (finite_float(r["mission_time_s"]),
                                                                  finite_float(r["runtime_s"]))
    for r in read_csv(RESULTS / f"baselines_{suite}.csv"):
        t = finite_float(r["mission_time_s"])
        if r["instance"] in instances and r.get("seed", "0") in ("0", "") and t is not None and r["feasible"] == "True":
            per[(r["solver"], "")][r["instance"]] = (t, finite_float(r["runtime_s"]))
    for r in read_csv(RESULTS / f"toursplit_{suite}.csv"):
        t = finite_float(r["mission_time_s"])
        if r["instance"] in instances and t is not None and r["feasible"] == "True" and r.get("seed", "0") == "0":
            per[(f"toursplit[{r['stop']}]", "")][r["instance"]] = (t, finite_float(r["runtime_s"]))
    reference_name = reference_checkpoint(suite)
    reference = per.get(("drl-10240", reference_name), {})
    optimum = {k: v for k, v in optima(suite).items() if k in instances}
    load_note = f"load average {min(loads):.1f}-{max(loads):.1f} while the DRL rows ran" if loads else "load unknown"
    lines = [
        f"# DRL on {suite}",
        "",
        f"Written by `python benchmarks/bench_drl.py` on {machine_tag()}: 2 cores shared with other jobs "
        f"({load_note}), one torch thread; runtimes measured under that load are indicative. Mission times are the "
        "evaluator's, in minutes, means over the instances each row ran on; `gap_drl10240` is the mean per-instance "
        f"gap to DRL(10240) of `{reference_name}` (the paper's \"Gap\"), `gap_opt` to the proven optimum of "
        f"`instances/best_known` [instances with one; {len(optimum)} of these {len(instances)}]. `drl-sample@X`: "
        "sampling with mode X's runtime as its time limit, per instance. Absolute minutes are not comparable with the "
        "paper's (see docs/model.md); its gaps are.",
        "",
        "| method | checkpoint | instances | mission time (min) | runtime (s) | gap_drl10240 (%) | gap_opt (%) [n] "
        "| paper gap (%) | paper runtime (s) |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    order = ["drl-greedy", "drl-aug", "drl-1024", "drl-10240"]
    keys = sorted(per, key=lambda k: (k[1] == "", k[1] != reference_name, k[1],
                                      order.index(k[0]) if k[0] in order else len(order), k[0]))
    for key in keys:
        label, checkpoint = key
        rows = per[key]
        times = [t for t, _ in rows.values()]
        runtimes = [rt for _, rt in rows.values() if rt is not None]
        common = [i for i in rows if i in reference]
        gap_ref = mean((rows[i][0] - reference[i][0]) / reference[i][0] for i in common) * 100 if common else None
        with_opt = [i for i in rows if i in optimum]
        gap_opt = mean((rows[i][0] - optimum[i]) / optimum[i] for i in with_opt) * 100 if with_opt else None
        mine = checkpoint in ("", reference_name)
        paper_gap, paper_rt = PAPER.get(suite, {}).get(label, ("", "")) if mine else ("", "")
        fmt = lambda v, p=1: "—" if v is None else f"{v:.{p}f}"  # noqa: E731
        runtime = fmt(mean(runtimes) if runtimes else None, 3)
        lines.append(f"| {label} | {checkpoint or '—'} | {len(rows)} | {mean(times) / 60:.1f} | {runtime} "
                     f"| {fmt(gap_ref)} | {fmt(gap_opt)} [{len(with_opt)}] | {paper_gap} | {paper_rt} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default="U15G5", help="paper suite(s), comma-separated")
    parser.add_argument("--first", type=int, default=20, help="instances 0 .. first-1")
    parser.add_argument("--start", type=int, default=0, help="first instance index")
    parser.add_argument("--modes", default="greedy,aug,1024,10240",
                        help="greedy, aug, sample counts and sample@<label>, comma-separated")
    parser.add_argument("--checkpoint", default=None, help="checkpoint path or shipped name (default: solver's choice)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    parser.add_argument("--summary-only", action="store_true", help="rewrite the tables from the CSVs only")
    parser.add_argument("--skip-done", action="store_true", help="skip rows (instance, mode, checkpoint) already done")
    parser.add_argument("--results", default=str(RESULTS), help="folder of the drl_<suite> files")
    args = parser.parse_args(argv)

    import torch

    torch.set_num_threads(args.threads)
    out = Path(args.results)
    out.mkdir(parents=True, exist_ok=True)
    for suite in args.suite.split(","):
        path = out / f"drl_{suite}.csv"
        rows = {(r["instance"], r["solver"], r["checkpoint"]): r for r in read_csv(path)}
        if not args.summary_only:
            for k in range(args.start, args.start + args.first):
                instance = load_instance(suite, k)
                checkpoint = args.checkpoint or reference_checkpoint(suite)
                for mode in args.modes.split(","):
                    if args.skip_done and (instance.name, label_of(mode), checkpoint) in rows:
                        continue
                    row = run_mode(instance, suite, mode, checkpoint, args.seed, rows)
                    if row is None:
                        print(f"{suite} {instance.name} {mode}: skipped (no row to match)", file=sys.stderr)
                        continue
                    rows[(row["instance"], row["solver"], row["checkpoint"])] = row
                    print(f"{suite} {row['instance']} {row['solver']} [{row['checkpoint']}]: "
                          f"{row['mission_time_min']} min in {row['runtime_s']} s", file=sys.stderr, flush=True)
                    write_csv(path, sorted(rows.values(), key=lambda r: (r["instance"], r["checkpoint"], r["solver"])),
                              FIELDS)
        table = summarise(suite, list(rows.values()))
        write_atomic(out / f"drl_{suite}.md", table)
        print(table)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
