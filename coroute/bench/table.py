"""Markdown tables of bench results, shaped like the paper's Tables I and II.

For each suite (problem size) and solver: the mean mission time in minutes, the mean
``gap_best`` (to the best known mission time of the instance: the best-known file combined
with the best any run in the results found), the mean ``gap_bound`` (to the best proven lower
bound: the largest of the best-known file's and every row's bound, where one exists), and the
mean runtime. Gaps are in percent and averaged over runs; infeasible runs are left out of the
objective and gap means and counted instead.
"""

from __future__ import annotations

import re
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from statistics import mean

from .best_known import best_known_file, default_best_known_dir, read_best_known
from .layout import SUITES_FILE
from .results import ERROR_STATUS, as_float, read_folder_json, read_results


@dataclass(frozen=True)
class Cell:
    """One (suite, solver) of the table.

    Attributes
    ----------
    suite, solver
        What it summarises.
    runs
        Rows (instances x seeds), errors included.
    feasible
        Rows with a feasible plan.
    objective_min
        Mean mission time over the feasible rows, in minutes (None: no feasible row).
    gap_best
        Mean ``(obj - best) / best`` in percent over the feasible rows.
    gap_bound
        Mean ``(obj - bound) / bound`` in percent over the feasible rows with a positive bound.
    bounded
        How many feasible rows had a bound.
    runtime_s
        Mean runtime over the rows that did not error.
    errors
        Rows whose solver raised.
    """

    suite: str
    solver: str
    runs: int
    feasible: int
    objective_min: float | None
    gap_best: float | None
    gap_bound: float | None
    bounded: int
    runtime_s: float | None
    errors: int

    @property
    def infeasible(self) -> int:
        return self.runs - self.feasible - self.errors


def reference_values(rows: list[dict], best_known: dict[str, dict] | None = None
                     ) -> tuple[dict[str, float], dict[str, float]]:
    """Per instance name: the best known mission time and the best proven bound.

    The best known time is the smaller of the best-known entry's and the best feasible row's;
    the bound is the largest of the entry's and the rows' bounds.
    """
    best: dict[str, float] = {}
    bound: dict[str, float] = {}

    def offer(name: str, time: float | None, lb: float | None) -> None:
        if time is not None:
            best[name] = min(best.get(name, time), time)
        if lb is not None:
            bound[name] = max(bound.get(name, lb), lb)

    for name, entry in (best_known or {}).items():
        t, lb = entry.get("mission_time_s"), entry.get("lower_bound_s")
        offer(name, None if t is None else float(t), None if lb is None else float(lb))
    for r in rows:
        if r["status"] == ERROR_STATUS:
            continue
        offer(r["instance"], as_float(r["mission_time_s"]), as_float(r["lower_bound_s"]))
    return best, bound


def summarise(rows: list[dict], best_known: dict[str, dict] | None = None) -> list[Cell]:
    """One :class:`Cell` per (suite, solver) present in ``rows``, in suite-size then solver order."""
    best, bound = reference_values(rows, best_known)
    groups: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for r in rows:
        groups[(r["suite"], r["solver"])].append(r)
    cells = []
    for (suite, solver), group in sorted(groups.items(), key=lambda kv: (suite_order(kv[0][0]), kv[0][1])):
        times, gaps_best, gaps_bound, runtimes, errors = [], [], [], [], 0
        for r in group:
            if r["status"] == ERROR_STATUS:
                errors += 1
                continue
            runtimes.append(float(r["runtime_s"]))
            t = as_float(r["mission_time_s"])
            if t is None:
                continue
            name = r["instance"]
            times.append(t)
            gaps_best.append((t - best[name]) / best[name] * 100 if best[name] > 0 else 0.0)
            if bound.get(name, 0) > 0:
                gaps_bound.append((t - bound[name]) / bound[name] * 100)
        cells.append(Cell(
            suite, solver, len(group), len(times), mean(times) / 60 if times else None,
            mean(gaps_best) if gaps_best else None, mean(gaps_bound) if gaps_bound else None,
            len(gaps_bound), mean(runtimes) if runtimes else None, errors,
        ))
    return cells


def suite_order(name: str) -> tuple:
    """Sort key putting sizes in their natural order (U15G5 before U30G10 before U100G30)."""
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name))


def bench_best_known(out: str | Path) -> dict[str, dict]:
    """The best-known entries of the suites a bench folder ran (found through ``suites.json``)."""

    path = Path(out) / SUITES_FILE
    if not path.exists():
        return {}
    entries: dict[str, dict] = {}
    for relative in read_folder_json(path).values():
        suite_path = (Path(out) / relative).resolve()
        folder = default_best_known_dir(suite_path)
        if folder is not None:
            entries.update(read_best_known(best_known_file(suite_path, folder)))
    return entries


def references_from(folders, best_known: dict[str, dict] | None = None) -> dict[str, dict]:
    """Best-known-style entries (``mission_time_s``, ``lower_bound_s``) pooled from other bench folders.

    Lets one table measure its gaps against everything known: the best mission time any run
    in ``folders`` reached and the best bound any proved, combined with ``best_known``.
    """
    pooled: list[dict] = []
    for folder in folders:
        pooled += read_results(Path(folder))
    best, bound = reference_values(pooled, best_known)
    return {name: {"mission_time_s": best.get(name), "lower_bound_s": bound.get(name)}
            for name in set(best) | set(bound)}


def _num(value: float | None, spec: str) -> str:
    return "-" if value is None else format(value, spec)


def _runtime(value: float | None) -> str:
    if value is None:
        return "-"
    return f"{value:.2f}" if value >= 0.1 else f"{value:.3g}"


def _objective(cell: Cell) -> str:
    text = _num(cell.objective_min, ".1f")
    notes = [f"{n} {what}" for n, what in ((cell.infeasible, "inf."), (cell.errors, "err.")) if n]
    return text + (f" ({', '.join(notes)})" if notes else "")


def _gap_bound(cell: Cell) -> str:
    text = _num(cell.gap_bound, ".2f")
    return text + (f" ({cell.bounded}/{cell.feasible})" if 0 < cell.bounded < cell.feasible else "")


def format_table(cells: list[Cell], *, suites: list[str] | None = None, layout: str = "paper") -> str:
    """Render cells as markdown.

    ``layout="paper"``: one row per solver and, per suite, the paper's column group (mean
    objective, gap_best, gap_bound, runtime). ``layout="long"``: one row per (suite, solver)
    with run counts too.
    """
    if not cells:
        return "(no results yet)"
    if suites is not None:
        cells = [c for c in cells if c.suite in suites]
    if layout == "long":
        lines = ["| suite | solver | runs | obj (min) | gap_best (%) | gap_bound (%) | runtime (s) | infeasible "
                 "| errors |", "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
        for c in cells:
            lines.append(f"| {c.suite} | {c.solver} | {c.runs} | {_num(c.objective_min, '.2f')} | "
                         f"{_num(c.gap_best, '.2f')} | {_gap_bound(c)} | {_runtime(c.runtime_s)} | {c.infeasible} "
                         f"| {c.errors} |")
        return "\n".join(lines)
    if layout != "paper":
        raise ValueError(f"unknown table layout {layout!r} (paper or long)")
    order = suites or sorted({c.suite for c in cells}, key=suite_order)
    solvers = sorted({c.solver for c in cells})
    by_key = {(c.suite, c.solver): c for c in cells}
    header = ["solver"]
    for suite in order:
        header += [f"{suite} obj (min)", "gap_best (%)", "gap_bound (%)", "runtime (s)"]
    lines = ["| " + " | ".join(header) + " |", "|---" + "|---:" * (len(header) - 1) + "|"]
    for solver in solvers:
        cols = [solver]
        for suite in order:
            c = by_key.get((suite, solver))
            cols += ["-"] * 4 if c is None else [_objective(c), _num(c.gap_best, ".2f"), _gap_bound(c),
                                                _runtime(c.runtime_s)]
        lines.append("| " + " | ".join(cols) + " |")
    return "\n".join(lines)


def results_table(out: str | Path, *, best_known: dict[str, dict] | None = None, suites: list[str] | None = None,
                  layout: str = "paper") -> str:
    """The markdown table of bench folder ``out``.

    Parameters
    ----------
    out
        The bench folder (its ``results.csv``).
    best_known
        Best-known entries by instance name; default: the files of the suites the bench ran
        (:func:`bench_best_known`).
    suites
        Only these suites, in this order (default: all, smallest first).
    layout
        ``paper`` (a column group per suite) or ``long`` (a row per suite and solver).
    """
    rows = read_results(Path(out))
    if best_known is None:
        best_known = bench_best_known(out)
    return format_table(summarise(rows, best_known), suites=suites, layout=layout)
