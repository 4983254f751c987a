"""A simulated mission on disk: the JSON summary, the telemetry trace, the executed actions and plans.

:func:`write_outputs` writes, into one folder, for a mission named ``NAME``:

- ``NAME.sim.json``: :meth:`SimResult.to_dict` (``null`` for a missing or infinite number);
- ``NAME.trace.csv``: the telemetry samples (:data:`~coroute.sim.result.TRACE_COLUMNS`);
- ``NAME.actions.csv``: every action as executed (:class:`~coroute.sim.result.ActionRecord`);
- ``NAME.uav.yaml``, ``NAME.ugv.yaml``: the action plans as executed (typed action-plan files,
  :func:`coroute.io.actions.read_typed_action_plans`).

Every file is written atomically. :func:`read_result` reads a folder back into a
:class:`SimResult` (what ``coroute plot --execution`` draws from).
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from dataclasses import asdict, fields
from pathlib import Path

import numpy as np

from ..io.actions import read_typed_action_plans, write_typed_action_plans
from ..io.atomic import atomic_write_text
from ..io.errors import MissionFileError
from ..io.text import read_text
from ..json_ready import json_ready
from ..model import Instance, Node
from .disturbance import Disturbance
from .result import TRACE_COLUMNS, ActionRecord, MissionEvent, SimResult, SortieRecord, Trace

ACTION_COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(ActionRecord))


def output_paths(out_dir: str | os.PathLike, name: str) -> dict[str, Path]:
    """Where :func:`write_outputs` puts each file."""
    out = Path(out_dir)
    return {"json": out / f"{name}.sim.json", "trace": out / f"{name}.trace.csv",
            "actions": out / f"{name}.actions.csv", "uav": out / f"{name}.uav.yaml", "ugv": out / f"{name}.ugv.yaml"}


def write_outputs(result: SimResult, out_dir: str | os.PathLike, *, name: str | None = None) -> dict[str, Path]:
    """Write a simulated mission's files into ``out_dir`` (see the module docstring); returns their paths."""
    paths = output_paths(out_dir, name or result.mission)
    atomic_write_text(paths["json"], json.dumps(json_ready(result.to_dict()), indent=2) + "\n")
    atomic_write_text(paths["trace"], _csv(TRACE_COLUMNS, _trace_rows(result.trace)))
    atomic_write_text(paths["actions"], _csv(ACTION_COLUMNS, [asdict(r) for r in result.actions]))
    write_typed_action_plans(result.final_instance, result.executed, paths["uav"], paths["ugv"])
    return paths


def _trace_rows(trace: Trace):
    cols = trace.columns
    for k in range(len(trace)):
        yield {c: cols[c][k] for c in TRACE_COLUMNS}


def _csv(columns, rows) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: _cell(v) for k, v in row.items()})
    return buffer.getvalue()


def _cell(value) -> str:
    if isinstance(value, np.generic):
        value = value.item()
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    if isinstance(value, float):
        return repr(value)
    return str(value)


def read_result(json_path: str | os.PathLike, instance: Instance) -> SimResult:
    """Read the files of :func:`write_outputs` back, from the path of their ``.sim.json``.

    ``instance`` is the mission as it started (the state file); the result's
    ``final_instance`` is that mission as it ended: without the AOIs withdrawn while pending,
    with the AOIs inserted during the run (their positions are in the ``.sim.json``), so that
    the executed action plans, which visit them, read back.
    """
    json_path = Path(json_path)
    try:
        doc = json.loads(read_text(json_path))
    except json.JSONDecodeError as exc:
        raise MissionFileError(json_path, "", exc.lineno, f"not a simulation record: {exc.msg}") from None
    try:
        return _result_of(json_path, doc, instance)
    except MissionFileError:
        raise
    except (KeyError, TypeError, ValueError, AttributeError) as exc:  # a record that is not whole, or edited
        raise MissionFileError(json_path, "", None, f"not a complete simulation record ({type(exc).__name__}: "
                                                    f"{exc})") from None


def _result_of(json_path: Path, doc: dict, instance: Instance) -> SimResult:
    paths = output_paths(json_path.parent, json_path.name.removesuffix(".sim.json"))
    instance = _final_instance(instance, doc)
    sorties = tuple(SortieRecord(**{k: (math.nan if v is None and k in _FLOAT_SORTIE else
                                        tuple(v) if k == "replan_phases" else v) for k, v in s.items()})
                    for s in doc["sorties"])
    events = tuple(MissionEvent(e.pop("time_s"), e.pop("kind"), e.pop("vehicle"), e.pop("ins_id"), e)
                   for e in (dict(e) for e in doc["events"]))
    actions = tuple(ActionRecord(**_typed_action(row)) for row in _read_csv(paths["actions"]))
    trace_rows = _read_csv(paths["trace"])
    trace = Trace({c: _column(c, [r[c] for r in trace_rows]) for c in TRACE_COLUMNS})
    executed = read_typed_action_plans(instance, paths["uav"], paths["ugv"]) if paths["uav"].exists() else None
    return SimResult(
        mission=doc["mission"], outcome=doc["outcome"], mission_time_s=doc["mission_time_s"],
        planned_mission_time_s=doc["planned_mission_time_s"], served=tuple(doc["served"]),
        pending=tuple(doc["pending"]), inserted=tuple(doc["inserted"]), withdrawn=tuple(doc["withdrawn"]),
        sorties=sorties, actions=actions, events=events, trace=trace, executed=executed, final_instance=instance,
        seed=doc["seed"], disturbance=Disturbance(**doc["disturbance"]), replanner=doc["replanner"],
        resolver=doc["resolver"])


def _final_instance(instance: Instance, doc: dict) -> Instance:
    """The mission as it ended: the simulator appends inserted AOIs, in order, after the nodes kept."""
    withdrawn = set(doc["withdrawn"])
    added = tuple(Node(a["id"], "aoi", a["x"], a["y"]) for a in doc.get("inserted_aois", ())
                  if a["id"] not in instance.index)  # none when given the mission as it ended
    if not (withdrawn & set(instance.index)) and not added:
        return instance
    return instance.replace(nodes=tuple(n for n in instance.nodes if n.id not in withdrawn) + added)


_FLOAT_SORTIE = {f.name for f in fields(SortieRecord) if f.type in ("float", float)}


def _read_csv(path: Path) -> list[dict]:
    return list(csv.DictReader(io.StringIO(read_text(path))))


def _typed_action(row: dict) -> dict:
    out = dict(row)
    out["ins_id"] = int(row["ins_id"])
    out["version"] = int(row["version"])
    out["node"] = row["node"] or None
    for key in ("planned_end_s", "due_s", "start_s", "ready_s", "end_s"):
        out[key] = float(row[key]) if row[key] else math.nan
    return out


def _column(name: str, values: list[str]) -> np.ndarray:
    if name == "vehicle":
        return np.array(values)
    if name in ("ins_id", "completed", "airborne"):
        return np.array([int(v) for v in values], dtype=np.int64)
    return np.array([float(v) if v else math.nan for v in values])
