"""What the subset-row cuts do to the exact solver's LP bound: column generation with and without them.

For seeds ``start .. start+first-1`` of a paper suite, runs the exact solver's column
generation (labelling, cover-connectivity cuts; from the greedy incumbent) twice, without and
with subset-row cuts (``solvers/exact/subset_rows.py``), and tabulates both bounds against
the best plan recorded in ``instances/best_known/``, with the cuts added and the seconds.
Writes ``benchmarks/results/subset_rows_<size>_first<N>[_from<start>].md``.

Usage::

    nice -n 5 python benchmarks/bench_subset_rows.py --size U15G5 --first 12
    nice -n 5 python benchmarks/bench_subset_rows.py --size U45G15 --start 1 --first 1
"""

from __future__ import annotations

import argparse
import sys
import time

from _common import ROOT, write_atomic

from coroute.bench.best_known import read_best_known
from coroute.generate import paper
from coroute_solvers.exact import SOLVER_VERSION
from coroute_solvers.exact.generation import column_generation
from coroute_solvers.exact.incumbent import greedy_plan
from coroute_solvers.exact.labelling import FlightLabelling
from coroute_solvers.exact.pricing import SUBSET_ROWS
from coroute_solvers.exact.walks import ParetoWalks


def _bound(instance, subset_rows: int, time_limit: float):
    started = time.perf_counter()
    labelling = FlightLabelling(instance, ParetoWalks(instance))
    generated = column_generation(instance, labelling, greedy_plan(instance), deadline=started + time_limit,
                                  subset_rows=subset_rows)
    return generated.bound, len(generated.master.subset_rows), generated.converged, time.perf_counter() - started


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="U15G5")
    parser.add_argument("--first", type=int, default=12)
    parser.add_argument("--start", type=int, default=0)
    parser.add_argument("--time-limit", type=float, default=600.0, help="seconds per column generation")
    args = parser.parse_args(argv)
    best = read_best_known(ROOT / "instances" / "best_known" / f"paper-{args.size}.yaml")
    lines = [f"# Subset-row cuts on paper {args.size}", "",
             f"Column generation from the greedy incumbent, without and with up to {SUBSET_ROWS} subset-row "
             f"cuts; {SOLVER_VERSION}; command: `python benchmarks/bench_subset_rows.py --size {args.size} "
             f"--start {args.start} --first {args.first} --time-limit {args.time_limit:g}`. Gaps are to the best "
             "plan recorded in `instances/best_known/` (`*`: proven optimal).", "",
             "| instance | best plan (min) | LP bound (min) | gap | with cuts (min) | gap | cuts "
             "| seconds without / with |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for seed in range(args.start, args.start + args.first):
        instance = paper(args.size, seed)
        entry = best.get(instance.name)
        plain, _, done_plain, t_plain = _bound(instance, 0, args.time_limit)
        cut, n_cuts, done_cut, t_cut = _bound(instance, SUBSET_ROWS, args.time_limit)
        ref = entry["mission_time_s"] if entry else float("nan")
        star = "*" if entry and entry.get("status") == "optimal" else ""

        def gap(bound, ref=ref):
            value = 100 * (ref - bound) / ref
            return f"{0.0 if abs(value) < 0.005 else value:.2f} %"  # (no -0.00 from rounding)

        lines.append(f"| {instance.name} | {ref / 60:.3f}{star} | {plain / 60:.3f}{'' if done_plain else '?'} | "
                     f"{gap(plain)} | {cut / 60:.3f}{'' if done_cut else '?'} | {gap(cut)} | {n_cuts} | "
                     f"{t_plain:.1f} / {t_cut:.1f} |")
        print(lines[-1], flush=True)
    lines += ["", "`?`: column generation stopped at its time limit (the bound is valid, the LP not reached)."]
    stem = f"subset_rows_{args.size}_first{args.first}" + (f"_from{args.start}" if args.start else "")
    write_atomic(ROOT / "benchmarks" / "results" / f"{stem}.md", "\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
