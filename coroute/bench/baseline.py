"""The benchmark regression guard: ``coroute bench --check benchmarks/baseline.json``.

A baseline file names small, deterministic bench configurations (suites, how many of
their instances, solvers, seeds, an iteration budget, solver parameters), the mission time
each (instance, solver, seed) reached when the file was written, and a relative tolerance::

    {
      "coroute_baseline": 1,
      "tolerance_rel": 0.0001,
      "refresh": "coroute bench --refresh-baseline benchmarks/baseline.json",
      "configs": [
        {"suites": ["../instances/paper/U15G5"], "first": 5, "solvers": ["greedy"], "seeds": 1,
         "iterations": 200, "params": {},
         "recorded": [{"suite": "U15G5", "instance": "U15G5-0000", "solver": "greedy", "seed": 0,
                       "mission_time_s": 22999.57}]}
      ]
    }

Suite paths are relative to the baseline file's folder. :func:`check_baseline` re-runs every
configuration and fails when a run is worse than recorded by more than the tolerance, is
infeasible, errs, or is missing. Only iteration budgets belong here, never time limits: the
same seed and budget must give the same plan on any machine.
"""

from __future__ import annotations

import json
import os
import re
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from ..io.atomic import atomic_write_text
from ..io.text import read_text
from .results import ERROR_STATUS, as_float
from .run import run_bench

BASELINE_FORMAT = 1
DEFAULT_TOLERANCE_REL = 1e-4
REFRESH_COMMAND = "coroute bench --refresh-baseline {path}"


class BaselineError(ValueError):
    """A baseline file that cannot be used (unreadable, wrong format, a time limit)."""


@dataclass
class CheckReport:
    """The outcome of :func:`check_baseline`.

    Attributes
    ----------
    regressions
        One line per run worse than recorded beyond the tolerance, infeasible, erring or missing.
    improvements
        One line per run better than recorded beyond the tolerance (refresh the baseline).
    checked
        Runs compared.
    seconds
        Wall time of the re-run.
    """

    regressions: list[str] = field(default_factory=list)
    improvements: list[str] = field(default_factory=list)
    checked: int = 0
    seconds: float = 0.0
    path: str = ""

    @property
    def ok(self) -> bool:
        return not self.regressions

    def text(self) -> str:
        lines = [f"baseline {self.path}: {self.checked} runs checked in {self.seconds:.1f} s, "
                 f"{len(self.regressions)} regression(s), {len(self.improvements)} improvement(s)"]
        lines += [f"  REGRESSION {line}" for line in self.regressions]
        lines += [f"  improved   {line}" for line in self.improvements]
        if self.improvements and self.ok:
            lines.append(f"  (record the improvements: {REFRESH_COMMAND.format(path=self.path)})")
        lines.append("OK" if self.ok else "FAILED")
        return "\n".join(lines)


def _stop(iterations: int | None):
    from ..solver import IterationLimit

    return None if iterations is None else IterationLimit(int(iterations))


def read_baseline(path: str | os.PathLike) -> dict:
    """Read and check a baseline file."""
    path = Path(path)
    try:
        doc = json.loads(read_text(path))  # not UTF-8 or too large: a MissionFileError naming the file
    except json.JSONDecodeError as exc:
        raise BaselineError(f"{path}: not JSON ({exc})") from None
    if not isinstance(doc, dict) or doc.get("coroute_baseline") != BASELINE_FORMAT:
        raise BaselineError(f"{path}: not a coroute baseline (expected \"coroute_baseline\": {BASELINE_FORMAT})")
    if not isinstance(doc.get("configs"), list) or not doc["configs"]:
        raise BaselineError(f"{path}: 'configs' must be a non-empty list")
    for k, config in enumerate(doc["configs"]):
        for key in ("suites", "solvers"):
            if not isinstance(config.get(key), list) or not config[key]:
                raise BaselineError(f"{path}: configs[{k}].{key} must be a non-empty list")
        if "time_limit" in config or "time_limit_s" in config:
            raise BaselineError(f"{path}: configs[{k}] has a time limit; a baseline needs iteration budgets only")
    return doc


def _run_config(base: Path, config: dict, workdir: Path, workers: int, progress: bool | None) -> list[dict]:
    suites = [str((base / s).resolve()) for s in config["suites"]]
    run = run_bench(suites, config["solvers"], out=workdir, seeds=int(config.get("seeds", 1)),
                    first=config.get("first"), stop=_stop(config.get("iterations")), workers=workers,
                    params=config.get("params") or {}, progress=progress)
    return run.rows


def _recorded(rows: list[dict]) -> list[dict]:
    out = []
    for r in rows:
        out.append({"suite": r["suite"], "instance": r["instance"], "solver": r["solver"], "seed": int(r["seed"]),
                    "mission_time_s": as_float(r["mission_time_s"]), "status": r["status"]})
    return sorted(out, key=lambda r: (r["suite"], r["instance"], r["solver"], r["seed"]))


def write_baseline(path: str | os.PathLike, configs: list[dict], *, tolerance_rel: float = DEFAULT_TOLERANCE_REL,
                   workers: int = 1, progress: bool | None = None, description: str | None = None) -> dict:
    """Run ``configs`` and write the baseline file recording what each run reached.

    Parameters
    ----------
    path
        The baseline JSON to (over)write.
    configs
        Dicts with ``suites`` (paths, relative to ``path``'s folder or absolute), ``solvers``,
        and optionally ``first``, ``seeds``, ``iterations``, ``params``.
    tolerance_rel
        How much worse (relative) a re-run may be before :func:`check_baseline` fails.
    workers
        Local processes for the runs.

    Raises
    ------
    BaselineError
        When a run errs or is infeasible: a baseline records only feasible runs.
    """
    path = Path(path)
    base = path.resolve().parent
    written = []
    for k, config in enumerate(configs):
        config = dict(config)
        config["suites"] = [Path(os.path.relpath(Path(s).resolve(), base)).as_posix() if os.path.isabs(s)
                            else s for s in config["suites"]]
        config.setdefault("first", None)
        config.setdefault("seeds", 1)
        config.setdefault("iterations", None)
        config.setdefault("params", {})
        config.pop("recorded", None)
        with tempfile.TemporaryDirectory(prefix="coroute-baseline-") as tmp:
            rows = _run_config(base, config, Path(tmp), workers, progress)
        bad = [r for r in rows if r["status"] == ERROR_STATUS or as_float(r["mission_time_s"]) is None]
        if bad:
            first = bad[0]
            raise BaselineError(f"configs[{k}]: {first['instance']} {first['solver']} s{first['seed']} gave "
                                f"{first['status']} {first['note']}".rstrip())
        config["recorded"] = _recorded(rows)
        written.append(config)
    doc = {
        "coroute_baseline": BASELINE_FORMAT,
        "description": description or "Deterministic (iteration-budgeted) bench runs whose objectives must "
                                      "not get worse; checked by .ci/run.",
        "tolerance_rel": tolerance_rel,
        "refresh": REFRESH_COMMAND.format(path=path.as_posix()),
        "configs": written,
    }
    atomic_write_text(path, _compact_json(doc))
    return doc


def _compact_json(doc: dict) -> str:
    """Indented JSON with every innermost object or list on one line (one recorded run per line)."""
    text = json.dumps(doc, indent=1)
    inner = re.compile(r"([\[{])\n\s*([^\[\]{}]*?)\n\s*([\]}])")
    return inner.sub(lambda m: m.group(1) + " ".join(p.strip() for p in m.group(2).splitlines()) + m.group(3),
                     text) + "\n"


def refresh_baseline(path: str | os.PathLike, *, workers: int = 1, progress: bool | None = None) -> dict:
    """Re-run the configurations a baseline names and record what they reach now."""
    doc = read_baseline(path)
    return write_baseline(path, doc["configs"], tolerance_rel=float(doc.get("tolerance_rel", DEFAULT_TOLERANCE_REL)),
                          workers=workers, progress=progress, description=doc.get("description"))


def check_baseline(path: str | os.PathLike, *, workers: int = 1, out: str | os.PathLike | None = None,
                   progress: bool | None = None) -> CheckReport:
    """Re-run a baseline's configurations and compare every objective with the recorded one.

    Parameters
    ----------
    path
        The baseline JSON.
    workers
        Local processes for the runs.
    out
        Keep the re-run's bench folders here (``out/config-<k>``); default: a temporary folder.

    Returns
    -------
    CheckReport
        ``ok`` is False when any run is worse than recorded by more than ``tolerance_rel``,
        infeasible, erring, or missing.
    """
    path = Path(path)
    doc = read_baseline(path)
    tolerance = float(doc.get("tolerance_rel", DEFAULT_TOLERANCE_REL))
    base = path.resolve().parent
    report = CheckReport(path=path.as_posix())
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="coroute-check-") as tmp:
        root = Path(out) if out is not None else Path(tmp)
        for k, config in enumerate(doc["configs"]):
            workdir = root / f"config-{k}"
            if out is not None and workdir.exists():
                # A kept folder from an earlier check would be resumed, not re-run: start afresh.
                for name in ("results.csv", "config.json"):
                    (workdir / name).unlink(missing_ok=True)
            rows = _run_config(base, config, workdir, workers, progress)
            now = {(r["suite"], r["instance"], r["solver"], int(r["seed"])): r for r in rows}
            for rec in config.get("recorded", []):
                key = (rec["suite"], rec["instance"], rec["solver"], int(rec["seed"]))
                label = f"{rec['instance']} {rec['solver']} s{rec['seed']}"
                was = rec.get("mission_time_s")
                row = now.get(key)
                report.checked += 1
                if row is None:
                    report.regressions.append(f"{label}: not re-run (instance missing from {config['suites']}?)")
                    continue
                if row["status"] == ERROR_STATUS:
                    report.regressions.append(f"{label}: solver error: {row['note']}")
                    continue
                got = as_float(row["mission_time_s"])
                if got is None:
                    report.regressions.append(f"{label}: infeasible now (recorded {was:.3f} s)")
                    continue
                change = (got - was) / was if was else 0.0
                line = (f"{label}: {got:.3f} s vs recorded {was:.3f} s ({change * 100:+.3f} %, "
                        f"tolerance {tolerance * 100:.3g} %)")
                if change > tolerance:
                    report.regressions.append(line)
                elif change < -tolerance:
                    report.improvements.append(line)
    report.seconds = time.perf_counter() - started
    return report
