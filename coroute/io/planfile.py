"""The plan file (``<name>.plan.yaml``): a plan by node ids, with what produced it.

::

    coroute: 1
    mission: U15G5-0007
    solver: greedy          # optional
    seed: 0                 # optional
    mission_time_s: 5852.1  # optional; the evaluator's, checked when an instance is given
    sorties:
      - {start: R2, visits: [A0, A3], end: R4, ugv_route: [R2, N7, R4]}

``ugv_route`` may be empty (the UGV's shortest road path) and ``visits`` empty (a
repositioning flight).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..evaluate import ViolationKind, evaluate
from ..model import Instance
from ..plan import Plan, Sortie
from .atomic import atomic_write_text
from .emit import dump
from .fields import FORMAT_VERSION, Fields
from .text import read_text
from .yamlsource import load_yaml

#: A recorded mission time agrees with the evaluator within this relative tolerance.
MISSION_TIME_TOLERANCE_REL = 1e-9


@dataclass(frozen=True)
class PlanFile:
    """What a plan file holds: the plan, its mission name and the optional provenance."""

    mission: str
    plan: Plan
    solver: str | None = None
    seed: int | None = None
    mission_time_s: float | None = None


def plan_to_dict(plan: Plan, *, mission: str, solver: str | None = None, seed: int | None = None,
                 mission_time_s: float | None = None) -> dict:
    """The plan file as plain Python values, in the file's key order (absent options left out)."""
    doc: dict[str, Any] = {"coroute": FORMAT_VERSION, "mission": mission}
    if solver is not None:
        doc["solver"] = solver
    if seed is not None:
        doc["seed"] = int(seed)
    if mission_time_s is not None:
        doc["mission_time_s"] = float(mission_time_s)
    doc["sorties"] = [{"start": s.start, "visits": list(s.visits), "end": s.end, "ugv_route": list(s.ugv_route)}
                      for s in plan.sorties]
    return doc


def write_plan(plan: Plan, path: str | os.PathLike, *, mission: str, solver: str | None = None,
               seed: int | None = None, mission_time_s: float | None = None) -> Path:
    """Write a plan file atomically; :func:`read_plan` gives the same :class:`PlanFile` back.

    Parameters
    ----------
    plan
        The plan.
    path
        Where to write it (conventionally ``<mission>.plan.yaml``).
    mission
        The mission's name (``instance.name``).
    solver, seed, mission_time_s
        Optional provenance; ``mission_time_s`` should be the evaluator's.
    """
    return atomic_write_text(path, dump_plan(plan, mission=mission, solver=solver, seed=seed,
                                             mission_time_s=mission_time_s))


def dump_plan(plan: Plan, *, mission: str, solver: str | None = None, seed: int | None = None,
              mission_time_s: float | None = None) -> str:
    """The plan file's text (what :func:`write_plan` writes); see :func:`plan_to_dict`."""
    return dump(plan_to_dict(plan, mission=mission, solver=solver, seed=seed, mission_time_s=mission_time_s))


def read_plan(path: str | os.PathLike, instance: Instance | None = None) -> PlanFile:
    """Read a plan file; with ``instance``, also check it against the mission.

    Raises
    ------
    MissionFileError
        With the file, key path and line: YAML syntax, version, missing or unknown keys,
        wrong types; with ``instance`` also a different mission name, unknown nodes,
        sorties that are not continuous RNP to RNP or whose UGV route leaves the road,
        and a ``mission_time_s`` the evaluator does not confirm.
    """
    path = Path(path)
    return parse_plan(read_text(path), source=str(path), instance=instance)


def parse_plan(text: str, source: str = "<string>", instance: Instance | None = None) -> PlanFile:
    """Parse plan-file text; see :func:`read_plan`."""
    doc = load_yaml(text, source)
    f = Fields(doc)
    top = doc.value
    if not isinstance(top, dict):
        f.fail("", "a plan file must be a YAML mapping (coroute, mission, sorties ...)")
    f.version(top)
    f.mapping(top, "", required=("coroute", "mission", "sorties"), optional=("solver", "seed", "mission_time_s"))
    mission = f.string(top["mission"], "mission")
    solver = None if top.get("solver") is None else f.string(top["solver"], "solver")
    seed = None if top.get("seed") is None else f.integer(top["seed"], "seed")
    recorded = None if top.get("mission_time_s") is None else f.number(top["mission_time_s"], "mission_time_s",
                                                                        minimum=0.0)
    sorties = []
    for k, raw in enumerate(f.sequence(top["sorties"], "sorties")):
        key = f"sorties[{k}]"
        raw = f.mapping(raw, key, required=("start", "end"), optional=("visits", "ugv_route"))
        start = f.string(raw["start"], f"{key}.start")
        end = f.string(raw["end"], f"{key}.end")
        visits = [f.string(v, f"{key}.visits[{i}]") for i, v in enumerate(f.sequence(raw.get("visits", []),
                                                                                      f"{key}.visits"))]
        route = [f.string(v, f"{key}.ugv_route[{i}]") for i, v in enumerate(f.sequence(raw.get("ugv_route", []),
                                                                                        f"{key}.ugv_route"))]
        sorties.append(Sortie(start, tuple(visits), end, tuple(route)))
    plan = Plan(tuple(sorties))
    if instance is not None:
        _check(f, instance, plan, mission, recorded)
    return PlanFile(mission, plan, solver, seed, recorded)


def _check(f: Fields, instance: Instance, plan: Plan, mission: str, recorded: float | None) -> None:
    if mission != instance.name:
        f.fail("mission", f"this plan is for mission {mission!r}, not {instance.name!r}")
    for k, s in enumerate(plan.sorties):
        fields = [("start", s.start), *((f"visits[{i}]", v) for i, v in enumerate(s.visits)), ("end", s.end),
                  *((f"ugv_route[{i}]", v) for i, v in enumerate(s.ugv_route))]
        for name, node in fields:
            if node not in instance.index:
                f.fail(f"sorties[{k}].{name}", f"unknown node {node!r}")
    evaluation = evaluate(instance, plan)
    for v in evaluation.violations:
        if v.sortie is None or v.kind in (ViolationKind.ENERGY, ViolationKind.UNCOVERED):
            continue  # a plan file may hold an infeasible plan; the evaluator reports it
        s = plan.sorties[v.sortie - 1]
        field = {ViolationKind.DISCONTINUOUS: "start", ViolationKind.BAD_ROUTE: "ugv_route"}.get(v.kind, "")
        if v.kind in (ViolationKind.NOT_RNP, ViolationKind.BAD_VISIT):
            field = "start" if v.node == s.start else "end" if v.node == s.end else (
                f"visits[{s.visits.index(v.node)}]" if v.node in s.visits else "")
        f.fail(f"sorties[{v.sortie - 1}].{field}".rstrip("."), v.message)
    if recorded is not None:
        actual = evaluation.mission_time_s
        if abs(recorded - actual) > MISSION_TIME_TOLERANCE_REL * max(1.0, abs(actual)):
            f.fail("mission_time_s", f"records {recorded!r} s but the evaluator gives {actual!r} s for this plan")
