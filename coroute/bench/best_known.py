"""Best-known solutions: ``instances/best_known/<family>-<size>.yaml``, improved, never made worse.

One file per suite, in the layout ``benchmarks/bench_exact.py`` writes too: a few header
keys, then ``instances:``, mapping each instance name to its best plan and what found it::

    family: paper
    size: U15G5
    instances:
      U15G5-0000:
        mission_time_s: 14259.47           # the evaluator's, for the plan below
        mission_time_min: 237.66
        lower_bound_s: 14259.47            # best proven bound known (null: none)
        status: optimal                    # optimal when the bound meets the mission time
        solver: exact                      # provenance of the plan ...
        version: 0.1.0
        runtime_s: 10.1
        seed: 0
        stop: TimeLimit(seconds=60.0)
        machine: host-x86_64-2cpu-py3.11.7
        date: '2026-12-13T15:02:11Z'
        bound_solver: exact                # ... and of the bound, when another run proved it
        plan:
          - {start: R2, visits: [A0, A3], end: R4, ugv_route: [R2, N7, R4]}

A bare mapping (names at the top level) reads too. :func:`update_best_known` takes a bench
folder's finished runs, re-scores every candidate plan with :func:`coroute.evaluate` on the
suite's own state file, and replaces an entry only by a strictly better feasible plan (the new
entry keeps the old bound and who proved it, nothing else of the old run); bounds only ever
rise, and a bound above the feasible mission time is refused. Entries it does not change, and
the header, are kept as they are. The file is rewritten atomically. :func:`record_bound` does
the same for one bound (``coroute bound --update-best``); an instance with no plan recorded
gets an entry with the bound alone.
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

from ..io.atomic import atomic_write_text
from ..io.emit import flow, scalar
from ..io.errors import MissionFileError
from ..io.text import read_text
from ..io.yamlsource import load_yaml
from .layout import BEST_KNOWN_DIR, SESSIONS_FILE, plan_path, suite_files, suite_name
from .results import ERROR_STATUS, as_float, read_results

#: A candidate must beat the recorded mission time by more than this (relative) to replace it.
IMPROVEMENT_TOLERANCE = 1e-9
#: Entry keys in the order they are written; unknown keys follow, ``plan`` comes last.
_ENTRY_ORDER = ("mission_time_s", "mission_time_min", "lower_bound_s", "status", "solver", "version", "runtime_s",
                "seed", "stop", "machine", "date", "bound_solver", "bench")


@dataclass
class UpdateReport:
    """What :func:`update_best_known` changed (instance names per kind of change) and refused."""

    improved: list[str] = field(default_factory=list)
    added: list[str] = field(default_factory=list)
    bounds_raised: list[str] = field(default_factory=list)
    refused: list[str] = field(default_factory=list)
    files: list[Path] = field(default_factory=list)

    def summary(self) -> str:
        parts = [f"{len(self.added)} added", f"{len(self.improved)} improved",
                 f"{len(self.bounds_raised)} bounds raised"]
        text = "best known: " + ", ".join(parts)
        if self.files:
            text += " in " + ", ".join(str(f) for f in self.files)
        for line in self.refused:
            text += f"\n  refused: {line}"
        return text


def default_best_known_dir(suite: str | os.PathLike) -> Path | None:
    """``<instances>/best_known`` for a suite under a folder named ``instances``, else None."""
    path = Path(suite).resolve()
    for parent in [path, *path.parents]:
        if parent.name == "instances":
            return parent / BEST_KNOWN_DIR
    return None


def best_known_file(suite: str | os.PathLike, best_dir: str | os.PathLike) -> Path:
    """The best-known file of a suite folder: ``<family>-<size>.yaml`` (``instances/paper/U15G5``
    gives ``paper-U15G5.yaml``), or ``<name>.yaml`` for a suite straight under ``instances/``."""
    path = Path(suite).resolve()
    if path.is_file():
        path = path.parent
    best_dir = Path(best_dir).resolve()
    if path.parent in (best_dir.parent, Path(path.anchor)) or path.parent.name == "instances":
        return best_dir / f"{path.name}.yaml"
    return best_dir / f"{path.parent.name}-{path.name}.yaml"


def _entries_of(doc) -> dict:
    """The instance entries of a loaded file: under ``instances:`` (the layout
    ``benchmarks/bench_exact.py`` writes too), or at the top level (a bare mapping)."""
    if not isinstance(doc, dict):
        raise ValueError("a best-known file must be a YAML mapping")
    if isinstance(doc.get("instances"), dict):
        return doc["instances"]
    return {k: v for k, v in doc.items() if isinstance(v, dict)}


def _read_yaml(path: Path):
    """A best-known file's values, read by the mission loader (a broken file is named with its line)."""
    return load_yaml(read_text(path), path).value


def read_best_known(path: str | os.PathLike) -> dict[str, dict]:
    """The entries of one best-known file (instance name -> entry); a missing file has none."""
    path = Path(path)
    if not path.exists():
        return {}
    try:
        entries = _entries_of(_read_yaml(path) or {})
    except MissionFileError:
        raise
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
    return {str(k): v for k, v in entries.items()}


def read_best_known_dir(best_dir: str | os.PathLike) -> dict[str, dict]:
    """Every entry of every ``*.yaml`` in a best-known folder, by instance name."""
    entries: dict[str, dict] = {}
    folder = Path(best_dir)
    if folder.is_dir():
        for path in sorted(folder.glob("*.yaml")):
            entries.update(read_best_known(path))
    return entries


def dump_best_known(doc: dict) -> str:
    """Render a best-known file: its header keys, then ``instances:``, one block per instance
    and one sortie per line (a bare name -> entry mapping is written in that layout too)."""
    entries = _entries_of(doc)
    header = {k: v for k, v in doc.items() if k != "instances" and not isinstance(v, dict)}
    lines = [f"{scalar(k)}: {flow(v)}" for k, v in header.items()]
    lines.append("instances:" if entries else "instances: {}")
    for name in sorted(entries):
        entry = entries[name]
        lines.append(f"  {scalar(name)}:")
        keys = [k for k in _ENTRY_ORDER if k in entry]
        keys += sorted(k for k in entry if k not in _ENTRY_ORDER and k != "plan")
        for key in keys:
            lines.append(f"    {scalar(key)}: {flow(entry[key])}")
        if "plan" in entry:
            sorties = entry["plan"] or []
            if sorties:
                lines.append("    plan:")
                lines.extend(f"      - {flow(s)}" for s in sorties)
            else:
                lines.append("    plan: []")
    return "\n".join(lines) + "\n"


def _number(value) -> float | None:
    """A number from a YAML value or a CSV cell; None for null or empty."""
    return None if value in (None, "") else float(value)


def _utc_now() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())


def update_best_known(suites, out: str | os.PathLike, *, best_dir: str | os.PathLike | None = None,
                      first: int | None = None) -> UpdateReport:
    """Improve the best-known files of ``suites`` with the finished runs of bench folder ``out``.

    Parameters
    ----------
    suites
        The suite folders the bench ran (their state files re-score the plans).
    out
        The bench folder (``results.csv`` and ``plans/``).
    best_dir
        The best-known folder; default: ``best_known`` beside each suite's ``instances`` folder.
    first
        Only the first ``first`` instances of each suite, as in the bench.

    Returns
    -------
    UpdateReport
        What was added, improved, raised and refused.
    """
    from .. import __version__
    from ..io import read_state

    out = Path(out)
    rows = [r for r in read_results(out) if r["status"] != ERROR_STATUS]
    config_path = out / "config.json"
    stop = json.loads(config_path.read_text(encoding="utf-8")).get("stop") if config_path.exists() else None
    versions = _session_versions(out)
    report = UpdateReport()
    for suite in suites:
        folder = best_dir if best_dir is not None else default_best_known_dir(suite)
        if folder is None:
            raise ValueError(f"suite {str(suite)!r} is not under an 'instances' folder: give --best-known DIR")
        target = best_known_file(suite, folder)
        doc = (_read_yaml(target) or {}) if target.exists() else {}
        if not isinstance(doc.get("instances"), dict):
            doc = {"instances": _entries_of(doc)}  # a bare mapping is rewritten in the usual layout
        entries = doc["instances"]
        name = suite_name(suite)
        states = {p.name.removesuffix(".yaml"): p for p in suite_files(suite, first)}
        changed = False
        for instance_name, state_path in states.items():
            candidates = [r for r in rows if r["suite"] == name and r["instance"] == instance_name]
            if not candidates:
                continue
            entry = entries.get(instance_name) if isinstance(entries.get(instance_name), dict) else None
            best = _best_candidate(read_state(state_path), candidates, out, name, report)
            entry_changed = False
            best_time = _number(entry.get("mission_time_s")) if entry else None
            if best is not None and (best_time is None
                                     or best[1].mission_time_s < best_time * (1 - IMPROVEMENT_TOLERANCE)):
                row, evaluation, plan = best
                old = dict(entry or {})
                # The entry describes the run that found the plan; only the bound (and who proved it) carries over.
                entry = {
                    "mission_time_s": float(evaluation.mission_time_s),
                    "mission_time_min": float(evaluation.mission_time_s) / 60,
                    "lower_bound_s": old.get("lower_bound_s"),
                    "solver": row["solver"], "version": versions.get(row["solver"], __version__),
                    "runtime_s": float(row["runtime_s"]),
                    "seed": int(row["seed"]), "stop": stop, "machine": row["machine"], "date": _utc_now(),
                    "bench": out.as_posix(),
                }
                if old.get("lower_bound_s") is not None:
                    entry["bound_solver"] = old.get("bound_solver", old.get("solver"))
                entry["plan"] = [{"start": s.start, "visits": list(s.visits), "end": s.end,
                                  "ugv_route": list(s.ugv_route)} for s in plan.sorties]
                (report.improved if old else report.added).append(instance_name)
                entry_changed = True
            if entry is None or _number(entry.get("mission_time_s")) is None:
                continue
            entry_changed |= _raise_bound(entry, instance_name, candidates, report)
            if entry_changed:
                entry["status"] = _status(entry)
                entries[instance_name] = entry
                changed = True
        if changed:
            doc["instances"] = dict(sorted(entries.items()))
            atomic_write_text(target, dump_best_known(doc))
            report.files.append(target)
    return report


def record_bound(state: str | os.PathLike, name: str, bound_s: float, provider: str, *,
                 best_dir: str | os.PathLike | None = None, time_limit_s: float | None = None) -> tuple[Path, bool]:
    """Raise the best-known bound of instance ``name`` to ``bound_s``, in the best-known file of ``state``'s suite.

    Parameters
    ----------
    state
        The instance's state file (its folder is the suite).
    name
        The instance's name (its mission name).
    bound_s, provider
        The proven bound (seconds) and who proved it.
    best_dir
        The best-known folder; default: ``best_known`` beside the suite's ``instances`` folder.
    time_limit_s
        The provider's time budget, recorded with the bound.

    Returns
    -------
    (path, raised)
        The best-known file, and whether the bound rose (a bound no higher than the one
        recorded leaves the file as it is).

    Raises
    ------
    ValueError
        The bound exceeds the recorded feasible mission time (one of the two is wrong), or
        no best-known folder is known for ``state``.
    """
    from ..solver import OPTIMALITY_TOLERANCE

    folder = best_dir if best_dir is not None else default_best_known_dir(state)
    if folder is None:
        raise ValueError(f"{str(state)!r} is not under an 'instances' folder: give the best-known folder")
    target = best_known_file(state, folder)
    doc = (_read_yaml(target) or {}) if target.exists() else {}
    if not isinstance(doc.get("instances"), dict):
        doc = {"instances": _entries_of(doc)}
    entries = doc["instances"]
    entry = dict(entries.get(name) or {})
    old = _number(entry.get("lower_bound_s"))
    time_s = _number(entry.get("mission_time_s"))
    if time_s is not None and bound_s > time_s * (1 + OPTIMALITY_TOLERANCE):
        raise ValueError(f"{name}: bound {bound_s} s by {provider} exceeds the best known mission time {time_s} s "
                         f"in {target}")
    if old is not None and bound_s <= old * (1 + IMPROVEMENT_TOLERANCE):
        return target, False
    entry.update(lower_bound_s=float(bound_s), bound_solver=provider, bound_date=_utc_now())
    if time_limit_s is not None:
        entry["bound_time_limit_s"] = float(time_limit_s)
    if time_s is not None:
        entry["status"] = _status(entry)
    entries[name] = entry
    doc["instances"] = dict(sorted(entries.items()))
    atomic_write_text(target, dump_best_known(doc))
    return target, True


def _session_versions(out: Path) -> dict[str, str]:
    """Per solver, the code version of the last bench session that ran it (``sessions.jsonl``)."""
    path = out / SESSIONS_FILE
    versions: dict[str, str] = {}
    if path.exists():
        for line in path.read_text(encoding="utf-8").splitlines():
            if line.strip():
                session = json.loads(line)
                versions.update(dict.fromkeys(session.get("solvers", []), session.get("code", "")))
    return versions


def _best_candidate(instance, candidates: list[dict], out: Path, suite: str, report: UpdateReport):
    """The best feasible plan among a bench's runs of one instance, each re-scored here:
    ``(row, evaluation, plan)``, or None."""
    from ..evaluate import evaluate
    from ..io import read_plan

    best = None
    for row in candidates:
        if as_float(row["mission_time_s"]) is None:
            continue
        label = f"{row['instance']} {row['solver']} s{row['seed']}"
        path = plan_path(out, suite, row["instance"], row["solver"], int(row["seed"]))
        if not path.exists():
            report.refused.append(f"{label}: no plan file {path}")
            continue
        plan = read_plan(path).plan
        evaluation = evaluate(instance, plan)
        if not evaluation.feasible:
            report.refused.append(f"{label}: plan is infeasible")
            continue
        if best is None or evaluation.mission_time_s < best[1].mission_time_s:
            best = (row, evaluation, plan)
    return best


def _raise_bound(entry: dict, name: str, candidates: list[dict], report: UpdateReport) -> bool:
    """Raise the entry's bound to the best run's, never above its feasible mission time."""
    from ..solver import OPTIMALITY_TOLERANCE

    bound = _number(entry.get("lower_bound_s"))
    raised = False
    for row in candidates:
        lb = as_float(row["lower_bound_s"])
        # A bound equal up to rounding (the same optimum proved twice) is no raise.
        if lb is None or (bound is not None and lb <= bound * (1 + IMPROVEMENT_TOLERANCE)):
            continue
        if lb > entry["mission_time_s"] * (1 + OPTIMALITY_TOLERANCE):
            report.refused.append(f"{name} {row['solver']}: bound {lb} exceeds the best known "
                                  f"mission time {entry['mission_time_s']}")
            continue
        bound = lb
        entry["lower_bound_s"], entry["bound_solver"] = float(lb), row["solver"]
        raised = True
    if raised:
        report.bounds_raised.append(name)
    return raised


def _status(entry: dict) -> str:
    """``optimal`` when the entry's bound meets its mission time, else ``feasible``."""
    from ..solver import OPTIMALITY_TOLERANCE

    bound, time_s = _number(entry.get("lower_bound_s")), entry["mission_time_s"]
    if bound is not None and bound > 0 and not math.isinf(bound):
        if time_s - bound <= OPTIMALITY_TOLERANCE * time_s:
            return "optimal"
    return "feasible"
