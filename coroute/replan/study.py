"""The replanner study (the paper's Table III): scenarios x disturbance draws x replanners, simulated.

:func:`run_study` plans each scenario once with the default solver, then executes that plan
``runs`` times per replanner in the disturbed world (:func:`coroute.sim.simulate`, the
``paper`` disturbance): run ``k`` uses the seed ``seed + k`` for every replanner, so that the
replanners face the same gusts and GPS errors. What each row runs is :data:`ROWS`.

The folder it writes (resumable, like ``coroute bench``: finished missions are never re-run):

- ``config.json``: what the study is (scenarios, seed, disturbance, rows, solver, risky level);
  a resume with other settings is refused (more runs are allowed);
- ``plans/<scenario>.plan.yaml``: the static plans every row starts from;
- ``sorties.csv``: one row per executed sortie (:data:`SORTIE_FIELDS`);
- ``missions.csv``: one row per mission (:data:`MISSION_FIELDS`), written after its sorties, so
  that a mission row implies all its sortie rows;
- ``sessions.jsonl``: the code version of each session.

The missions run here, in local worker processes or on a Dask cluster, through
:func:`coroute.bench.run.execute`. :mod:`coroute.replan.study_table` summarises the rows.
"""

from __future__ import annotations

import json
import os
import signal
import time
import traceback
from collections.abc import Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from ..bench.layout import suite_files
from ..bench.progress import ProgressBar
from ..bench.results import append_result, read_results, write_results
from ..bench.run import code_version, execute
from ..bench.task import machine_tag
from ..io import parse_state, read_plan, read_state, write_plan
from ..io.atomic import atomic_write_text

CONFIG_FILE = "config.json"
MISSIONS_FILE = "missions.csv"
SORTIES_FILE = "sorties.csv"
SESSIONS_FILE = "sessions.jsonl"
PLANS_DIR = "plans"
#: The paper's risky level: a sortie planned longer than this (of a 90 s budget) is risky.
RISKY_S = 80.0
#: A mission that takes longer than this (wall clock) is stopped and recorded as ``timeout``.
MISSION_DEADLINE_S = 600

SORTIE_FIELDS = ("scenario", "run", "replanner", "sortie", "start", "end", "planned_s", "executed_s", "energy_j",
                 "usable_j", "risky", "violated", "emergency", "lost", "replans", "phases")
MISSION_FIELDS = ("scenario", "run", "replanner", "seed", "outcome", "mission_time_s", "planned_mission_time_s",
                  "sorties", "risky", "violated", "emergencies", "targets", "served", "pending", "pending_ids",
                  "replans", "phase1", "phase2", "phase3", "phase4", "resolves", "wall_s", "note")


@dataclass(frozen=True)
class Row:
    """One row of the study: a replanner, its parameters, and whether the simulator re-solves at rendezvous.

    Attributes
    ----------
    replanner
        The registered replanner.
    params
        Its parameters.
    resolve
        The simulator also re-solves the pending targets at every rendezvous with the default
        solver (:class:`coroute.sim.Resolve`).
    runs
        In words, for the docs and the table.
    """

    replanner: str
    params: dict = field(default_factory=dict)
    resolve: bool = False
    runs: str = ""


#: The study's rows. ``rarp+resolve`` is not in the default set (``--replanners`` adds it).
ROWS: dict[str, Row] = {
    "none": Row("none", runs="the static plan executed as it is: no replanner, no re-solve"),
    "rarp": Row("rarp", runs="RARP (Algorithm 1) at every deviation trigger (late, missed waypoint); the later "
                             "sorties spliced (re-anchored, trimmed targets re-inserted); no re-solve"),
    "proactive": Row("proactive", runs="proactive: the learned disturbance, Algorithm 1 on predicted durations with "
                                       "a 2-sigma margin at every trigger, and its own re-solve of the rest at every "
                                       "rendezvous with the default solver at the learned speed"),
    "rarp+resolve": Row("rarp", resolve=True, runs="RARP at every trigger, and the simulator's re-solve of the "
                                                   "rest at every rendezvous with the default solver (planned speed)"),
}
DEFAULT_ROWS: tuple[str, ...] = ("none", "rarp", "proactive")


class StudyConfigError(ValueError):
    """A study folder holds results made with other settings."""


@dataclass(frozen=True)
class Mission:
    """One simulated mission of the study."""

    scenario: str
    run: int
    row: str
    seed: int

    @property
    def key(self) -> tuple[str, int, str]:
        return (self.scenario, self.run, self.row)

    @property
    def label(self) -> str:
        return f"{self.scenario} run {self.run} {self.row}"


@dataclass(frozen=True)
class Study:
    """What :func:`run_study` did: the folder, its mission and sortie rows, how many ran now."""

    out: Path
    missions: list[dict]
    sorties: list[dict]
    ran: int


def run_study(scenarios: str | os.PathLike | Sequence[str | os.PathLike], *, out: str | os.PathLike,
              runs: int = 200, seed: int = 0, rows: Sequence[str] = DEFAULT_ROWS, disturbance: str = "paper",
              solver: str | None = None, risky_s: float = RISKY_S,
              workers: int = 1, dask=None, progress: bool | None = None) -> Study:
    """Run (or resume) the replanner study.

    Parameters
    ----------
    scenarios
        A folder of state files (``instances/rarp``) or state files.
    out
        The study folder.
    runs
        Disturbance draws per scenario and row (seeds ``seed .. seed + runs - 1``).
    seed
        The first draw's seed.
    rows
        Names of :data:`ROWS`.
    disturbance
        The simulator's disturbance (a preset or a disturbance file).
    solver
        The solver of the static plans (default: the default solver, with its default budget).
    risky_s
        The planned duration above which a sortie is risky.
    workers, dask
        Local worker processes, or a Dask scheduler address.
    progress
        Draw a progress bar (default: on a terminal).

    Raises
    ------
    StudyConfigError
        When ``out`` holds a study made with other settings.
    ValueError
        An unknown row, no scenario, a bad number of runs.
    """
    from ..solver import default_solver, solve

    if isinstance(runs, bool) or not isinstance(runs, int) or runs < 1:
        raise ValueError(f"runs must be a positive integer (got {runs!r})")
    unknown = [r for r in rows if r not in ROWS]
    if unknown or not rows:
        raise ValueError(f"unknown study row(s) {', '.join(unknown) or '(none)'}: expected some of {', '.join(ROWS)}")
    files = _scenario_files(scenarios)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    solver = solver or default_solver()
    config = {"scenarios": [f.stem for f in files],
              "scenario_files": [os.path.relpath(f.resolve(), out.resolve()) for f in files],
              "seed": seed, "disturbance": str(disturbance),
              "rows": {r: {"replanner": ROWS[r].replanner, "params": ROWS[r].params, "resolve": ROWS[r].resolve}
                       for r in rows}, "solver": solver, "risky_s": risky_s}
    _check_config(out, config)

    # The static plans: made once, kept, read back on a resume.
    plans, states = {}, {}
    for f in files:
        where = out / PLANS_DIR / f"{f.stem}.plan.yaml"
        instance = read_state(f)
        states[f.stem] = f.read_text(encoding="utf-8")
        if where.exists():
            plans[f.stem] = read_plan(where, instance).plan
        else:
            result = solve(instance, solver, seed=0)
            if not result.feasible:
                raise ValueError(f"{solver} found no feasible plan for {f.stem} ({result.status.value})")
            write_plan(result.plan, where, mission=instance.name, solver=solver, seed=0,
                       mission_time_s=result.objective_s)
            plans[f.stem] = result.plan

    missions_csv, sorties_csv = out / MISSIONS_FILE, out / SORTIES_FILE
    done_rows = [m for m in read_results(missions_csv, MISSION_FIELDS) if m["outcome"] != "error"]
    done = {(m["scenario"], int(m["run"]), m["replanner"]) for m in done_rows}
    sortie_rows = [s for s in read_results(sorties_csv, SORTIE_FIELDS)
                   if (s["scenario"], int(s["run"]), s["replanner"]) in done]
    write_results(missions_csv, done_rows, MISSION_FIELDS)  # drops torn lines and error rows: they run again
    write_results(sorties_csv, sortie_rows, SORTIE_FIELDS)

    every = [Mission(f.stem, k, r, seed + k) for k in range(runs) for f in files for r in rows]
    todo = [m for m in every if m.key not in done]
    if todo:
        with open(out / SESSIONS_FILE, "a", encoding="utf-8") as handle:
            handle.write(json.dumps({"started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                                     "code": code_version(), "missions": len(todo), "machine": machine_tag()}) + "\n")

    def submit_args(m: Mission):
        return (states[m.scenario], [(s.start, s.visits, s.end, s.ugv_route) for s in plans[m.scenario]],
                ROWS[m.row], str(disturbance), float(risky_s))

    bar = ProgressBar(len(every), len(every) - len(todo), enabled=progress)
    ran = 0
    try:
        for _mission, outcome in execute(todo, submit_args, run=run_mission, workers=workers, dask=dask):
            for row in outcome["sorties"]:
                append_result(sorties_csv, row, SORTIE_FIELDS)
            append_result(missions_csv, outcome["mission"], MISSION_FIELDS)
            ran += 1
            bar.advance(_mission.label)
    finally:
        bar.close()
    keys = {m.key for m in every}
    return Study(out, [m for m in read_results(missions_csv, MISSION_FIELDS)
                       if (m["scenario"], int(m["run"]), m["replanner"]) in keys],
                 [s for s in read_results(sorties_csv, SORTIE_FIELDS)
                  if (s["scenario"], int(s["run"]), s["replanner"]) in keys], ran)


def _scenario_files(scenarios) -> list[Path]:
    if isinstance(scenarios, (str, os.PathLike)):
        scenarios = [scenarios]
    files: list[Path] = []
    for s in scenarios:
        files += suite_files(s)
    if not files:
        raise ValueError("no scenario given")
    return files


def _check_config(out: Path, config: dict) -> None:
    path = out / CONFIG_FILE
    if path.exists():
        recorded = json.loads(path.read_text(encoding="utf-8"))
        if recorded != json.loads(json.dumps(config)):
            changed = sorted(k for k in set(recorded) | set(config) if recorded.get(k) != config.get(k))
            raise StudyConfigError(f"{out} holds a study made with other settings ({', '.join(changed)}); "
                                   "give another --out")
    else:
        atomic_write_text(path, json.dumps(config, indent=2, sort_keys=True) + "\n")


# ----------------------------------------------------------------------------- one mission
def simulate_mission(state_text: str, sorties, row: Row, disturbance: str, seed: int):
    """Simulate one mission of the study: the static plan, the row's replanner, the draw ``seed``.

    Returns the instance and the :class:`~coroute.sim.SimResult`.
    """
    from ..actions import plan_actions
    from ..plan import Plan, Sortie
    from ..replanner import get_replanner
    from ..sim import Resolve, simulate

    instance = _parsed(state_text)
    plan = Plan(tuple(Sortie(s, tuple(v), e, tuple(r)) for s, v, e, r in sorties))
    replanner = get_replanner(row.replanner, **row.params)
    resolve = Resolve(every_rendezvous=True) if row.resolve else None
    return instance, simulate(instance, plan_actions(instance, plan), seed=seed, disturbance=disturbance,
                              replanner=replanner, resolve=resolve)


_INSTANCES: dict[str, object] = {}


def _parsed(state_text: str):
    """The scenario's instance, parsed once per process: one mission object, as a mission manager keeps it
    (the replanners' per-instance caches then last across the missions of a worker)."""
    found = _INSTANCES.get(state_text)
    if found is None:
        found = _INSTANCES[state_text] = parse_state(state_text)
    return found


def run_mission(mission: Mission, state_text: str, sorties, row: Row, disturbance: str, risky_s: float) -> dict:
    """Simulate one mission; return its mission row and its sortie rows (``{"mission": ..., "sorties": [...]}``).

    Runs wherever the executor puts it. A simulation that raises gives an ``error`` row (run
    again on a resume); one past :data:`MISSION_DEADLINE_S` a ``timeout`` row.
    """
    base = {"scenario": mission.scenario, "run": mission.run, "replanner": mission.row}
    started = time.perf_counter()
    try:
        with _deadline(MISSION_DEADLINE_S):
            instance, result = simulate_mission(state_text, sorties, row, disturbance, mission.seed)
    except _Timeout:
        return {"mission": {**base, "seed": mission.seed, "outcome": "timeout", "wall_s": MISSION_DEADLINE_S,
                            "note": f"stopped after {MISSION_DEADLINE_S} s of wall clock"}, "sorties": []}
    except Exception as exc:  # one broken mission must not end the study
        last = traceback.extract_tb(exc.__traceback__)[-1:]
        where = f" at {Path(last[0].filename).name}:{last[0].lineno}" if last else ""
        return {"mission": {**base, "seed": mission.seed, "outcome": "error",
                            "note": f"{type(exc).__name__}: {exc}{where}".replace("\n", " ")[:300]}, "sorties": []}
    wall = time.perf_counter() - started
    sortie_rows, phases = [], []
    for s in result.sorties:
        phases += list(s.replan_phases)
        sortie_rows.append({**base, "sortie": s.index, "start": s.start, "end": s.end or "",
                            "planned_s": s.planned_s, "executed_s": s.executed_s, "energy_j": s.energy_j,
                            "usable_j": s.usable_j, "risky": s.planned_s > risky_s, "violated": s.violated,
                            "emergency": s.emergency, "lost": s.lost, "replans": s.replans,
                            "phases": ";".join(str(p) for p in s.replan_phases if p is not None)})
    targets = len(instance.target_indices)  # the scenario's: served + pending must add up to it
    return {"mission": {
        **base, "seed": mission.seed, "outcome": result.outcome,
        "mission_time_s": "" if result.mission_time_s is None else result.mission_time_s,
        "planned_mission_time_s": result.planned_mission_time_s or "", "sorties": len(result.sorties),
        "risky": sum(r["risky"] for r in sortie_rows), "violated": sum(s.violated for s in result.sorties),
        "emergencies": sum(s.emergency for s in result.sorties), "targets": targets,
        "served": len(result.served), "pending": len(result.pending), "pending_ids": ";".join(result.pending),
        "replans": sum(s.replans for s in result.sorties),
        **{f"phase{p}": phases.count(p) for p in (1, 2, 3, 4)},
        "resolves": _resolves(result),
        "wall_s": wall, "note": ""}, "sorties": sortie_rows}


def _resolves(result) -> int:
    """Re-solves of the rest during a mission: the simulator's, and a replanner's own (``objective_s`` in its info)."""
    own = sum(bool(e.info.get("changed")) and "objective_s" in e.info.get("replan_info", {}) for e in result.events)
    return own + sum(e.kind == "resolve" for e in result.events)


class _Timeout(Exception):
    pass


@contextmanager
def _deadline(seconds: int):
    """Raise :class:`_Timeout` after ``seconds`` of wall clock (where signals can be used: a main thread)."""
    def expire(signum, frame):
        raise _Timeout()

    try:
        previous = signal.signal(signal.SIGALRM, expire)
    except (ValueError, AttributeError):  # not the main thread (a Dask worker), or no SIGALRM
        yield
        return
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
