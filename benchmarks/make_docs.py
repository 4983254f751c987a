"""Write ``docs/benchmarks.md`` from the bench folders under ``benchmarks/results/``.

    python benchmarks/make_docs.py            # tables and plots from the recorded results
    python benchmarks/make_docs.py --run      # first run (or resume) the benches listed in RUNS
    python benchmarks/make_docs.py --check    # exit 1 when docs/benchmarks.md is not up to date

Each bench folder gives one section: what ran (the command, the stopping criterion, the
machine), the paper-shaped tables (Table I's sizes, then Table II's), the per-size long
table, and a gap-vs-runtime plot written beside its results. The regression baseline gets
a section of its own.
"""

from __future__ import annotations

import argparse
import json
import shlex
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
DOC = ROOT / "docs" / "benchmarks.md"
BASELINE = ROOT / "benchmarks" / "baseline.json"

#: The benches behind the docs: folder name -> (what it shows, the command that makes it).
RUNS: dict[str, tuple[str, str]] = {
    "paper-30s": (
        "Every registered solver on the first 10 instances of U15G5 and U45G15 with a 30 s wall-clock "
        "limit per run (greedy and maini finish long before it; exact reports its bound when the limit "
        "stops it). The DRL rows were rerun (their rows removed, the folder resumed with `--workers 1`) "
        "when the shipped checkpoints changed: their defaults, `paper-U15G5` on U15G5 and `paper-U30G10` on U45G15.",
        "coroute bench instances/paper/U15G5 instances/paper/U45G15 --first 10 "
        "--solvers greedy,maini,toursplit,ortools,exact,drl-greedy,drl-sample --time-limit 30 --workers 2 "
        "--out benchmarks/results/paper-30s",
    ),
    "exact-60s": (
        "The exact solver alone on the first 10 instances of U15G5 with a 60 s limit, next to the "
        "600 s optima that `benchmarks/bench_exact.py` recorded in `instances/best_known/paper-U15G5.yaml`.",
        "coroute bench instances/paper/U15G5 --first 10 --solvers exact --time-limit 60 --workers 2 "
        "--out benchmarks/results/exact-60s",
    ),
    "paper-1000it": (
        "The deterministic solvers on the first 10 instances of every paper size, toursplit on a "
        "1000-iteration budget (reproducible on any machine; toursplit's rows rerun the same way when its "
        "granular split changed).",
        "coroute bench instances/paper/U15G5 instances/paper/U30G10 instances/paper/U45G15 "
        "instances/paper/U60G20 instances/paper/U75G25 --first 10 --solvers greedy,maini,toursplit "
        "--iterations 1000 --workers 2 --out benchmarks/results/paper-1000it",
    ),
}
#: The paper's two tables: the training sizes, then the larger ones.
TABLE_GROUPS = (("Table I sizes", ("U15G5", "U30G10", "U45G15")), ("Table II sizes", ("U60G20", "U75G25")))


def _section(name: str, folder: Path, write_plots: bool) -> list[str]:
    from coroute.bench import plot_gap_vs_runtime, read_results, summarise
    from coroute.bench.table import bench_best_known, format_table, references_from, suite_order

    rows = read_results(folder)
    if not rows:
        return []
    # Gaps against everything known: the suites' best-known files and every folder's runs.
    files = bench_best_known(folder)
    best = references_from(_folders(), files)
    cells = summarise(rows, best)
    config = json.loads((folder / "config.json").read_text()) if (folder / "config.json").exists() else {}
    description, command = RUNS.get(name, ("", ""))
    machines = sorted({r["machine"] for r in rows})
    suites = sorted({c.suite for c in cells}, key=suite_order)
    instances = {s: len({r["instance"] for r in rows if r["suite"] == s}) for s in suites}
    seeds = len({r["seed"] for r in rows})
    lines = [f"## `{name}`", ""]
    if description:
        lines += [description, ""]
    if command:
        lines += ["```bash", command, "```", ""]
    lines += [
        f"- stopping criterion: `{config.get('stop')}`; solver parameters: `{config.get('params') or {}}`",
        f"- instances per size: {', '.join(f'{s} {n}' for s, n in instances.items())}; seeds per instance: {seeds}",
        f"- best-known file entries for these instances: {_known(files, rows)}",
        f"- machine: {', '.join(f'`{m}`' for m in machines)}",
        f"- code: {_sessions(folder)}",
        "",
    ]
    for title, group in TABLE_GROUPS:
        present = [s for s in group if s in suites]
        if present:
            lines += [f"**{title}** (means over instances and seeds)", "", format_table(cells, suites=present), ""]
    others = [s for s in suites if not any(s in g for _, g in TABLE_GROUPS)]
    if others:
        lines += ["**Other suites**", "", format_table(cells, suites=others), ""]
    lines += ["<details><summary>Per size and solver, with run counts</summary>", "",
              format_table(cells, layout="long"), "", "</details>", ""]
    plot = folder / "gap_vs_runtime.png"
    if write_plots:
        plot_gap_vs_runtime(cells, plot, title=f"{name}: gap_best vs runtime")
    lines += [f"![gap vs runtime, {name}](../{plot.relative_to(ROOT).as_posix()})", ""]
    return lines


def _known(files: dict[str, dict], rows: list[dict]) -> str:
    names = {r["instance"] for r in rows}
    known = [files[n] for n in names if n in files]
    optimal = sum(e.get("status") == "optimal" for e in known)
    return f"{len(known)} of {len(names)} ({optimal} proven optimal)"


def _sessions(folder: Path) -> str:
    """The code versions the folder's runs were made with (from ``sessions.jsonl``)."""
    path = folder / "sessions.jsonl"
    if not path.exists():
        return "not recorded"
    counts: dict[str, int] = {}
    for line in path.read_text().splitlines():
        if line.strip():
            entry = json.loads(line)
            counts[entry["code"]] = counts.get(entry["code"], 0) + entry["runs"]
    return ", ".join(f"`{code}` ({runs} runs started)" for code, runs in counts.items())


def _folders() -> list[Path]:
    """The bench folders with results: those of RUNS in its order, then any others by name."""
    if not RESULTS.is_dir():
        return []
    found = {p.name: p for p in RESULTS.iterdir() if (p / "results.csv").exists()}
    return [found[n] for n in RUNS if n in found] + [found[n] for n in sorted(found) if n not in RUNS]


def _baseline_section() -> list[str]:
    if not BASELINE.exists():
        return []
    from statistics import mean

    doc = json.loads(BASELINE.read_text())
    lines = ["## Regression baseline", "",
             f"`benchmarks/baseline.json` (tolerance {doc['tolerance_rel'] * 100:.3g} % relative), checked by "
             "`.ci/run` with `coroute bench --check benchmarks/baseline.json`; refreshed with "
             f"`{doc.get('refresh', 'coroute bench --refresh-baseline benchmarks/baseline.json')}`.", "",
             "| suite | first | solvers | iterations | mean recorded mission time (min) per solver |",
             "|---|---:|---|---:|---|"]
    for config in doc["configs"]:
        by_solver: dict[str, list[float]] = {}
        for rec in config["recorded"]:
            by_solver.setdefault(rec["solver"], []).append(rec["mission_time_s"] / 60)
        means = ", ".join(f"{s} {mean(v):.1f}" for s, v in by_solver.items())
        suites = ", ".join(Path(s).name for s in config["suites"])
        lines.append(f"| {suites} | {config.get('first') or 'all'} | {', '.join(config['solvers'])} | "
                     f"{config.get('iterations') or '-'} | {means} |")
    return lines + [""]


def render(write_plots: bool = True) -> str:
    """The text of ``docs/benchmarks.md`` (and, with ``write_plots``, each folder's plot)."""
    lines = [
        "# Benchmarks",
        "",
        "Generated by `python benchmarks/make_docs.py` from the bench folders under `benchmarks/results/`;",
        "do not edit by hand. How to run benches, read these columns and refresh the baseline:",
        "`benchmarks/README.md`.",
        "",
        "Columns, per size and solver: mean mission time in minutes (infeasible runs left out and counted),",
        "`gap_best` = (obj - best known) / best known, the best known being the best of the suite's",
        "`instances/best_known/` entry and every run in every folder below; `gap_bound` = (obj - bound) / bound",
        "with the largest proven lower bound any of them recorded (shown as `(k/n)` when only k of n runs had",
        "one), so every table on this page measures against the same references; mean runtime",
        "in seconds. Gaps in percent. Mission times follow `docs/model.md`'s constants, several times the paper's",
        "printed minutes (see its scale warning): compare gaps, rankings and runtime ratios, not minutes.",
        "Runtimes were measured on a 2-core machine shared with other jobs: read them as orders of magnitude.",
        "",
    ]
    for folder in _folders():
        lines += _section(folder.name, folder, write_plots)
    lines += _baseline_section()
    return "\n".join(lines).rstrip("\n") + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", action="store_true", help="run (or resume) the benches in RUNS first")
    parser.add_argument("--check", action="store_true", help="exit 1 if docs/benchmarks.md is out of date")
    args = parser.parse_args(argv)
    if args.run:
        for name, (_, command) in RUNS.items():
            print(f"== {name}: {command}", flush=True)
            argv_ = shlex.split(command)
            subprocess.run([sys.executable, "-m", "coroute.cli", *argv_[1:]], cwd=ROOT, check=True)
    text = render(write_plots=not args.check)
    if args.check:
        current = DOC.read_text() if DOC.exists() else ""
        if current != text:
            print(f"{DOC.relative_to(ROOT)} is out of date: run python benchmarks/make_docs.py", file=sys.stderr)
            return 1
        print(f"{DOC.relative_to(ROOT)} is up to date")
        return 0
    from coroute.io.atomic import atomic_write_text

    atomic_write_text(DOC, text)
    print(f"wrote {DOC.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
