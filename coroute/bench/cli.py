"""The ``coroute bench`` and ``coroute table`` commands (registered by :mod:`coroute.cli`).

::

    coroute bench SUITE... --solvers a,b --out DIR [--seeds N] [--workers N | --dask ADDRESS]
                           [--time-limit SEC | --iterations N] [--update-best] [--plot FILE.png]
    coroute bench --check benchmarks/baseline.json            # exit 1 on a regression
    coroute bench --refresh-baseline benchmarks/baseline.json # record what the configs reach now
    coroute bench SUITE... --solvers a,b --iterations N --write-baseline FILE.json
    coroute table DIR [--long] [--plot FILE.png]
"""

from __future__ import annotations

import sys
from pathlib import Path

from .. import argtypes
from ..solver import available_solvers

#: Exit status of a failed ``--check`` and of a bench in which some solver raised.
EXIT_REGRESSION = 1


def register(sub, *, add_stop_arguments, stop_from, params_from, user_error) -> None:
    """Add the bench and table sub-commands to the ``coroute`` parser."""

    def solver_names(args) -> list[str]:
        solvers = [s.strip() for s in args.solvers.split(",") if s.strip()]
        if not solvers:
            raise user_error("--solvers needs at least one name")
        known = available_solvers()
        for s in solvers:
            if s not in known:
                raise user_error(f"unknown solver {s!r} (installed: {', '.join(known)})")
        return solvers

    def cmd_bench(args) -> int:
        from .baseline import BaselineError, check_baseline, refresh_baseline, write_baseline
        from .run import BenchConfigError, run_bench
        from .table import results_table

        modes = [m for m in ("check", "refresh_baseline") if getattr(args, m)]
        if len(modes) > 1:
            raise user_error("give one of --check and --refresh-baseline")
        try:
            if args.check:
                report = check_baseline(args.check, workers=args.workers, out=args.out)
                print(report.text())
                return 0 if report.ok else EXIT_REGRESSION
            if args.refresh_baseline:
                doc = refresh_baseline(args.refresh_baseline, workers=args.workers)
                runs = sum(len(c["recorded"]) for c in doc["configs"])
                print(f"wrote {args.refresh_baseline}: {runs} runs recorded")
                return 0
            if not args.suites:
                raise user_error("name at least one SUITE (or use --check / --refresh-baseline)")
            solvers = solver_names(args)
            if args.write_baseline:
                if args.time_limit is not None or args.no_improvement is not None:
                    raise user_error("a baseline needs a deterministic budget: use --iterations, not --time-limit")
                config = {"suites": [str(Path(s).resolve()) for s in args.suites], "first": args.first,
                          "solvers": solvers, "seeds": args.seeds, "iterations": args.iterations,
                          "params": params_from(args.param)}
                doc = write_baseline(args.write_baseline, [config], workers=args.workers,
                                     tolerance_rel=args.tolerance)
                print(f"wrote {args.write_baseline}: {len(doc['configs'][0]['recorded'])} runs recorded")
                return 0
            if args.out is None:
                raise user_error("--out DIR is required")
            if args.dask and args.workers > 1:
                raise user_error("give --workers or --dask, not both")
            run = run_bench(args.suites, solvers, out=Path(args.out), seeds=args.seeds, first=args.first,
                            stop=stop_from(args), workers=args.workers, params=params_from(args.param),
                            dask=args.dask)
        except (BenchConfigError, BaselineError, ValueError, ConnectionError, ImportError) as exc:
            raise user_error(str(exc)) from None
        best = None
        if args.best_known:
            from .best_known import read_best_known_dir

            best = read_best_known_dir(args.best_known)
        print(results_table(run.out, best_known=best))
        print(f"\n{len(run.rows)} runs in {run.out / 'results.csv'} ({run.ran} run now)")
        for row in run.errors:
            print(f"coroute bench: error: {row['instance']} {row['solver']} s{row['seed']}: {row['note']}",
                  file=sys.stderr)
        if args.update_best:
            from .best_known import update_best_known

            report = update_best_known(args.suites, run.out, best_dir=args.best_known, first=args.first)
            print(report.summary())
        if args.plot:
            from .gap_plot import plot_gap_vs_runtime
            from .results import read_results
            from .table import bench_best_known, summarise

            cells = summarise(read_results(run.out), best if best is not None else bench_best_known(run.out))
            plot_gap_vs_runtime(cells, args.plot)
            print(f"wrote {args.plot}")
        # Errors were recorded and will be retried on the next run; say so in the exit status too.
        return EXIT_REGRESSION if run.errors else 0

    def cmd_table(args) -> int:
        from .gap_plot import plot_gap_vs_runtime
        from .results import read_results
        from .table import bench_best_known, format_table, summarise

        out = Path(args.dir)
        if not (out / "results.csv").exists():
            raise user_error(f"{out} holds no results.csv")
        if args.best_known:
            from .best_known import read_best_known_dir

            best = read_best_known_dir(args.best_known)
        else:
            best = bench_best_known(out)
        if args.reference:
            from .table import references_from

            best = references_from(args.reference, best)
        cells = summarise(read_results(out), best)
        suites = [s for s in args.suites.split(",") if s] if args.suites else None
        print(format_table(cells, suites=suites, layout="long" if args.long else "paper"))
        if args.plot:
            plot_gap_vs_runtime(cells, args.plot)
            print(f"wrote {args.plot}")
        return 0

    p = sub.add_parser("bench", help="run solvers over instance suites, score and tabulate; regression check")
    p.add_argument("suites", nargs="*", metavar="SUITE", help="a folder of state YAMLs, or one state YAML")
    p.add_argument("--solvers", default="greedy", help="comma-separated solver names")
    p.add_argument("--first", type=argtypes.integer(1), metavar="N", help="only the first N instances of each suite")
    p.add_argument("--seeds", type=argtypes.integer(1), default=1, metavar="N", help="seeds 0..N-1 per instance")
    p.add_argument("--workers", type=argtypes.integer(1), default=1, metavar="N", help="parallel local processes")
    p.add_argument("--dask", metavar="ADDRESS", help="run on a Dask cluster (scheduler address, e.g. tcp://host:8786)")
    add_stop_arguments(p)
    p.add_argument("--out", metavar="DIR", help="results.csv and plans/ go here (resumed if present)")
    p.add_argument("--update-best", action="store_true",
                   help="improve the suites' best-known files with these runs (never made worse)")
    p.add_argument("--best-known", metavar="DIR", help="best-known folder (default: instances/best_known of the suite)")
    p.add_argument("--plot", metavar="FILE.png", help="also draw gap vs runtime")
    p.add_argument("--check", metavar="BASELINE.json", help="re-run a baseline; exit 1 on any regression")
    p.add_argument("--refresh-baseline", metavar="BASELINE.json", help="re-run a baseline's configs and record them")
    p.add_argument("--write-baseline", metavar="BASELINE.json", help="write a baseline from this bench's arguments")
    p.add_argument("--tolerance", type=argtypes.non_negative, default=1e-4, metavar="REL",
                   help="relative tolerance written with --write-baseline (default 1e-4)")
    p.set_defaults(func=cmd_bench)

    p = sub.add_parser("table", help="tabulate a bench results folder (paper-shaped markdown)")
    p.add_argument("dir", metavar="DIR")
    p.add_argument("--suites", help="comma-separated suites, in column order (default: all, smallest first)")
    p.add_argument("--long", action="store_true", help="one row per suite and solver, with run counts")
    p.add_argument("--best-known", metavar="DIR",
                   help="best-known folder for gap_best (default: instances/best_known of each suite run)")
    p.add_argument("--reference", action="append", metavar="DIR",
                   help="another bench folder whose best times and bounds also count as known (repeatable)")
    p.add_argument("--plot", metavar="FILE.png", help="also draw gap vs runtime")
    p.set_defaults(func=cmd_table)
