"""The action-plan YAML (API layer 2): what each vehicle executes, one file per vehicle.

Per sortie the UAV file holds ``takeoff_from_UGV`` at the start RNP, one
``move_to_location`` per visit and ``land_on_UGV`` at the rendezvous; the UGV file holds
``allow_takeoff_from_UGV``, one ``move_to_location`` per road node of its route after the
start (node by node, so an executor never leaves the road) and ``allow_land_on_UGV``.
A take-off and its allow share one ``ins_id``, and so do a landing and its allow; every
other action has an ``ins_id`` of its own, numbered in plan order across both files
(take-off, the UAV's moves, the UGV's moves, landing). ``end_time`` is the planned finish
from the evaluator's schedule (for a landing, the touchdown).

Reading back checks both files against each other and against the instance, and gives
the plan in its expanded form (``plan.expanded(instance)``), with the same mission time.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..actions import (
    EMERGENCY_LAND,
    MALFORMED,
    MOVE,
    PARTNER,
    RECOVER,
    Action,
    ActionPlan,
    ActionPlans,
    plan_actions,
)
from ..actions import PRIMITIVES as TYPED_PRIMITIVES
from ..evaluate import ViolationKind, evaluate
from ..model import Instance
from ..plan import Plan, Sortie
from .atomic import atomic_write_files
from .coords import geodetic_of
from .emit import dump
from .errors import MissionFileError, shown
from .fields import FORMAT_VERSION, Fields
from .text import read_text
from .yamlsource import SourceDocument, load_yaml

#: The primitives each agent may carry in a mission's plan from its start, in sortie order (the paper's
#: three; a replanner's emergency primitives are for :func:`read_typed_action_plans`).
PRIMITIVES = {agent: kinds[:3] for agent, kinds in TYPED_PRIMITIVES.items()}

#: A location agrees with its node within this many metres, plus a relative part.
LOCATION_TOLERANCE_M = 1e-3
LOCATION_TOLERANCE_REL = 1e-6
#: An end_time agrees with the evaluator's schedule within this many seconds, plus a relative part.
TIME_TOLERANCE_S = 1e-3
TIME_TOLERANCE_REL = 1e-6



# ---------------------------------------------------------------------- writing
def action_plans(instance: Instance, plan: Plan) -> tuple[dict, dict]:
    """The UAV and UGV action plans of ``plan`` as plain Python documents.

    Parameters
    ----------
    instance
        The mission.
    plan
        A well-formed plan (sorties continuous from the depot, between RNPs, UGV on the
        road). It may break the energy limit or leave targets uncovered: the files then
        carry exactly that plan, and the evaluator says what is wrong with it.

    Returns
    -------
    (uav_doc, ugv_doc)
        ``{coroute: 1, mission, agent, actions: [...]}`` each.

    Raises
    ------
    ValueError
        When the plan is malformed (the evaluator's structural violations).
    """
    plans = plan_actions(instance, plan)
    return typed_action_plan_doc(instance, plans.uav), typed_action_plan_doc(instance, plans.ugv)


def dump_action_plans(instance: Instance, plan: Plan) -> tuple[str, str]:
    """The UAV and UGV action-plan YAML texts of ``plan`` (what :func:`write_action_plans` writes)."""
    uav_doc, ugv_doc = action_plans(instance, plan)
    return dump(uav_doc), dump(ugv_doc)


def write_action_plans(instance: Instance, plan: Plan, uav_path: str | os.PathLike,
                       ugv_path: str | os.PathLike) -> tuple[Path, Path]:
    """Write the two action-plan files of ``plan`` atomically, both or neither; see :func:`action_plans`."""
    uav_text, ugv_text = dump_action_plans(instance, plan)
    uav, ugv = atomic_write_files({uav_path: uav_text, ugv_path: ugv_text})
    return uav, ugv


# ---------------------------------------------------------------------- reading
@dataclass(frozen=True)
class _Action:
    kind: str
    node: str
    ins_id: int
    end_time: float
    key: str  # "actions[k]"
    doc: SourceDocument

    def error(self, message: str, field: str = "") -> MissionFileError:
        return self.doc.error(f"{self.key}.{field}" if field else self.key, message)

    @property
    def where(self) -> str:
        """``file:line`` of this action, to point from one file at the other."""
        return f"{self.doc.source}:{self.doc.line(self.key)}"

    @property
    def line(self) -> str:
        """``line N``, to point at another action of the same file."""
        return f"line {self.doc.line(self.key)}"


@dataclass
class _Sortie:
    begin: _Action
    moves: list[_Action]
    finish: _Action | None = None


def read_action_plans(instance: Instance, uav_path: str | os.PathLike, ugv_path: str | os.PathLike) -> Plan:
    """Read the UAV and UGV action-plan files of ``instance`` back into a plan.

    Returns
    -------
    Plan
        Equal to ``plan.expanded(instance)`` for the plan the files were written from.

    Raises
    ------
    MissionFileError
        Naming the file, the action's key path (``actions[4].ins_id``) and line of the
        first problem: a wrong header, an unknown action type or node, a location off
        its node, a broken take-off ... landing structure, ``ins_id`` values the files do
        not share as they should, a UGV leaving the road, or an ``end_time`` that
        disagrees with the evaluator's schedule.
    """
    uav_path, ugv_path = Path(uav_path), Path(ugv_path)
    return parse_action_plans(instance, read_text(uav_path), read_text(ugv_path),
                              uav_source=str(uav_path), ugv_source=str(ugv_path))


def parse_action_plans(instance: Instance, uav_text: str, ugv_text: str, *, uav_source: str = "<uav>",
                       ugv_source: str = "<ugv>") -> Plan:
    """Parse the two action-plan texts; see :func:`read_action_plans`."""
    uav = _read_actions(instance, load_yaml(uav_text, uav_source), "uav")
    ugv = _read_actions(instance, load_yaml(ugv_text, ugv_source), "ugv")
    uav_sorties = _sorties(uav, "uav")
    ugv_sorties = _sorties(ugv, "ugv")
    _pair(uav_sorties, ugv_sorties, uav, ugv)
    roads = _road_lengths(instance)
    routes = [_ugv_route(instance, roads, s) for s in ugv_sorties]
    plan = Plan(tuple(
        Sortie(u.begin.node, tuple(m.node for m in u.moves), u.finish.node, tuple(route))
        for u, route in zip(uav_sorties, routes, strict=True)
    ))
    _check_schedule(instance, plan, uav_sorties, ugv_sorties)
    return plan


def _read_actions(instance: Instance, doc: SourceDocument, agent: str) -> list[_Action]:
    f, top = _header(instance, doc, agent)
    return [_Action(a.kind, a.node, a.ins_id, a.end_time_s, key, doc)
            for key, a in _actions(instance, f, top, agent, PRIMITIVES[agent])]


def _header(instance: Instance, doc: SourceDocument, agent: str, *, optional: tuple[str, ...] = ()) -> tuple:
    """The file's checked header: ``(fields, top mapping)``; the mission must be ``instance``'s."""
    f = Fields(doc)
    top = doc.value
    if not isinstance(top, dict):
        f.fail("", "an action-plan file must be a YAML mapping (coroute, mission, agent, actions)")
    f.version(top)
    f.mapping(top, "", required=("coroute", "mission", "agent", "actions"), optional=optional)
    mission = f.string(top["mission"], "mission")
    if mission != instance.name:
        f.fail("mission", f"this file is for mission {mission!r}, not {instance.name!r}")
    if top["agent"] != agent:
        f.fail("agent", f"expected agent: {agent} in the {agent.upper()} file (got {shown(top['agent'])}); "
                        "are the UAV and UGV files swapped?")
    return f, top


def _actions(instance: Instance, f: Fields, top: dict, agent: str, allowed: tuple[str, ...]):
    """Each action of the file as ``(key, Action)``: its type one of ``allowed``, ``ins_id`` increasing,
    ``end_time`` finite and >= 0, its node known (the UGV's on the road) and its location on it; only an
    ``emergency_land`` may have no node (then its location is where it lands)."""
    other = "ugv" if agent == "uav" else "uav"
    geodetic = instance.frame.kind == "geodetic"
    previous = None
    for k, raw in enumerate(f.sequence(top["actions"], "actions")):
        key = f"actions[{k}]"
        raw = f.mapping(raw, key, required=("type", "location", "ins_id", "aoi_id", "end_time"))
        kind = raw["type"]
        if kind not in allowed:
            hint = f" ({kind} is a {other.upper()} primitive)" if kind in TYPED_PRIMITIVES[other] else ""
            f.fail(f"{key}.type",
                   f"unknown {agent.upper()} action {shown(kind)}{hint}; expected one of {', '.join(allowed)}")
        ins_id = f.integer(raw["ins_id"], f"{key}.ins_id", minimum=1)
        if previous is not None and ins_id <= previous:
            f.fail(f"{key}.ins_id", f"ins_id {ins_id} does not increase (the action before has {previous}); "
                                    "ins_ids number the actions in plan order")
        previous = ins_id
        end_time = f.number(raw["end_time"], f"{key}.end_time", finite=True, minimum=0.0)
        if raw["aoi_id"] is None and kind == EMERGENCY_LAND:
            axes = ("lat", "lon") if geodetic else ("x", "y")
            loc = f.mapping(raw["location"], f"{key}.location", required=axes)
            a, b = (f.number(loc[axis], f"{key}.location.{axis}", finite=True) for axis in axes)
            x, y = instance.frame.to_local(a, b) if geodetic else (a, b)
            yield key, Action(kind, ins_id, None, x, y, end_time)
            continue
        node = f.string(raw["aoi_id"], f"{key}.aoi_id")
        if node not in instance.index:
            f.fail(f"{key}.aoi_id", f"unknown node {node!r}")
        if agent == "ugv" and not instance.node(node).on_road:
            f.fail(f"{key}.aoi_id", f"{node!r} is an AOI; the UGV stays on the road")
        _check_location(f, instance, raw["location"], f"{key}.location", node, geodetic)
        yield key, Action(kind, ins_id, node, instance.node(node).x, instance.node(node).y, end_time)


def _check_location(f: Fields, instance: Instance, raw: Any, key: str, node_id: str, geodetic: bool) -> None:
    node = instance.node(node_id)
    axes = ("lat", "lon") if geodetic else ("x", "y")
    raw = f.mapping(raw, key, required=axes)
    a, b = (f.number(raw[axis], f"{key}.{axis}", finite=True) for axis in axes)
    x, y = instance.frame.to_local(a, b) if geodetic else (a, b)
    off = math.hypot(x - node.x, y - node.y)
    if off > LOCATION_TOLERANCE_M + LOCATION_TOLERANCE_REL * math.hypot(node.x, node.y):
        if geodetic:
            lat, lon = geodetic_of(instance.frame, node.x, node.y)
            given, at = f"lat {a!r}, lon {b!r}", f"lat {lat!r}, lon {lon!r}"
        else:
            given, at = f"x {a!r}, y {b!r}", f"x {node.x!r}, y {node.y!r}"
        f.fail(key, f"({given}) is {off:.3f} m from node {node_id!r}, which is at {at}")


def _sorties(actions: list[_Action], agent: str) -> list[_Sortie]:
    begin_kind, _, finish_kind = PRIMITIVES[agent]
    sorties: list[_Sortie] = []
    current: _Sortie | None = None
    for a in actions:
        if a.kind == begin_kind:
            if current is not None:
                raise a.error(f"{begin_kind} while the previous sortie (from {current.begin.line}) has no "
                              f"{finish_kind}", "type")
            current = _Sortie(a, [])
            sorties.append(current)
        elif a.kind == MOVE:
            if current is None:
                why = ("the UAV moves only between takeoff_from_UGV and land_on_UGV" if agent == "uav" else
                       "the UGV never drives with the UAV docked on it: it moves only between "
                       "allow_takeoff_from_UGV and allow_land_on_UGV")
                raise a.error(f"move_to_location outside a sortie: {why}", "type")
            current.moves.append(a)
        else:
            if current is None:
                raise a.error(f"{finish_kind} without a {begin_kind} before it", "type")
            current.finish = a
            current = None
    if current is not None:
        last = current.moves[-1] if current.moves else current.begin
        raise last.error(f"the file ends while the sortie from {current.begin.line} has no {finish_kind}")
    return sorties


def _pair(uav_sorties: list[_Sortie], ugv_sorties: list[_Sortie], uav: list[_Action], ugv: list[_Action]) -> None:
    """A take-off and its allow, and a landing and its allow, share an ins_id and a node; nothing else does."""
    if len(uav_sorties) != len(ugv_sorties):
        longer = ugv_sorties if len(uav_sorties) < len(ugv_sorties) else uav_sorties
        extra = longer[min(len(uav_sorties), len(ugv_sorties))].begin
        raise extra.error(f"the UAV file has {len(uav_sorties)} sorties and the UGV file {len(ugv_sorties)}; "
                          "each takeoff_from_UGV needs its allow_takeoff_from_UGV", "type")
    shared: set[int] = set()
    for u, g in zip(uav_sorties, ugv_sorties, strict=True):
        for mine, theirs in ((u.begin, g.begin), (u.finish, g.finish)):
            if mine.ins_id != theirs.ins_id:
                raise mine.error(f"{mine.kind} has ins_id {mine.ins_id} but its {theirs.kind} ({theirs.where}) has "
                                 f"ins_id {theirs.ins_id}; the pair must share one", "ins_id")
            if mine.node != theirs.node:
                raise mine.error(f"{mine.kind} at {mine.node!r} but its {theirs.kind} ({theirs.where}) is at "
                                 f"{theirs.node!r}", "aoi_id")
            shared.add(mine.ins_id)
    uav_ids = {a.ins_id: a for a in uav}
    for a in ugv:
        if a.ins_id in uav_ids and a.ins_id not in shared:
            other = uav_ids[a.ins_id]
            raise a.error(f"ins_id {a.ins_id} is also used by the UAV's {other.kind} ({other.where}); only a "
                          "take-off and its allow, or a landing and its allow, share an ins_id", "ins_id")


def _ugv_route(instance: Instance, roads: dict[frozenset, float], sortie: _Sortie) -> list[str]:
    """The UGV's route node by node; each step must be one road of the instance, on a shortest path."""
    index = instance.index
    route = [sortie.begin.node]
    for move in sortie.moves:
        here = route[-1]  # (each move is on the road: _actions checks it)
        length = roads.get(frozenset((here, move.node)))
        if length is None:
            raise move.error(f"no road joins {here!r} and {move.node!r}; the UGV's moves follow the road "
                             "node by node", "aoi_id")
        shortest = float(instance.drive_m[index[here], index[move.node]])
        if length > shortest * (1 + 1e-9):
            # The evaluator times a step by the shortest road path; a longer direct road would make
            # the executed drive differ from the planned one.
            raise move.error(f"the road {here!r}-{move.node!r} ({length:g} m) is longer than the shortest road "
                             f"path between them ({shortest:g} m); move along that path instead", "aoi_id")
        route.append(move.node)
    if route[-1] != sortie.finish.node:
        raise sortie.finish.error(f"the UGV is at {route[-1]!r} after its moves, not at {sortie.finish.node!r} "
                                  "where it allows the landing", "aoi_id")
    return route


def _road_lengths(instance: Instance) -> dict[frozenset, float]:
    """Length of each road, keyed by its two ends."""
    index, fly = instance.index, instance.fly_m
    return {frozenset((r.a, r.b)): float(fly[index[r.a], index[r.b]]) if r.length_m is None else float(r.length_m)
            for r in instance.roads}


def _check_schedule(instance: Instance, plan: Plan, uav_sorties: list[_Sortie], ugv_sorties: list[_Sortie]) -> None:
    evaluation = evaluate(instance, plan)
    for v in evaluation.violations:
        if v.kind not in MALFORMED or v.sortie is None:
            continue  # energy and coverage: the files carry the plan as it is
        u = uav_sorties[v.sortie - 1]
        culprit = u.begin
        if v.node is not None and v.kind in (ViolationKind.NOT_RNP, ViolationKind.BAD_VISIT):
            culprit = next((a for a in (u.begin, *u.moves, u.finish) if a.node == v.node), u.begin)
        raise culprit.error(v.message, "aoi_id")
    for k, (u, g, s) in enumerate(zip(uav_sorties, ugv_sorties, evaluation.sorties, strict=True)):
        planned = [(u.begin, s.takeoff_s), *zip(u.moves, s.visit_times_s, strict=True), (u.finish, s.landing_s),
                   (g.begin, s.takeoff_s), *zip(g.moves, s.route_times_s[1:], strict=True), (g.finish, s.landing_s)]
        for action, t in planned:
            if abs(action.end_time - t) > TIME_TOLERANCE_S + TIME_TOLERANCE_REL * abs(t):
                raise action.error(f"end_time {action.end_time!r} disagrees with the evaluator's schedule "
                                   f"({t!r} s) for sortie {k + 1}", "end_time")


# ---------------------------------------------------------------------- typed plans (any clock)
def typed_action_plan_doc(instance: Instance, plan: ActionPlan) -> dict:
    """The action-plan document of a typed plan (:class:`coroute.actions.ActionPlan`), as it stands.

    Unlike :func:`action_plans` this writes any plan: one made mid-mission (``end_time`` on the
    mission clock, ``ins_id`` from a replan's first id), a replanner's (emergency actions
    included), or the record of an executed mission. A nonzero ``version`` is written as a
    top-level ``version`` key. The files read back with :func:`read_typed_action_plans`.
    """
    geodetic = instance.frame.kind == "geodetic"

    def location(a: Action) -> dict:
        if geodetic:
            lat, lon = geodetic_of(instance.frame, a.x, a.y)
            return {"lat": lat, "lon": lon}
        return {"x": a.x, "y": a.y}

    doc = {"coroute": FORMAT_VERSION, "mission": plan.mission, "agent": plan.agent}
    if plan.version:
        doc["version"] = plan.version
    doc["actions"] = [{"type": a.kind, "location": location(a), "ins_id": a.ins_id, "aoi_id": a.node,
                       "end_time": a.end_time_s} for a in plan.actions]
    return doc


def write_typed_action_plans(instance: Instance, plans: ActionPlans, uav_path: str | os.PathLike,
                             ugv_path: str | os.PathLike) -> tuple[Path, Path]:
    """Write both typed plans (:func:`typed_action_plan_doc`) atomically, both or neither."""
    uav, ugv = atomic_write_files({uav_path: dump(typed_action_plan_doc(instance, plans.uav)),
                                   ugv_path: dump(typed_action_plan_doc(instance, plans.ugv))})
    return uav, ugv


def read_typed_action_plans(instance: Instance, uav_path: str | os.PathLike,
                            ugv_path: str | os.PathLike) -> ActionPlans:
    """Read two action-plan files as typed plans, without timing them against the evaluator.

    :func:`read_action_plans` reads a mission's plan from its start and checks every
    ``end_time`` against the evaluator's schedule; this reader takes plans as they stand
    (made mid-mission, by a replanner, or recorded by the simulator): it checks each file's
    header, each action's type for its agent, ``ins_id`` increasing, each location on its
    node, the UGV on the road, and that each synchronised action has its partner with the
    same ``ins_id`` (and node) in the other file while no other id is shared.

    Raises
    ------
    MissionFileError
        Naming the file, the key path and the line of the first problem.
    """
    uav_path, ugv_path = Path(uav_path), Path(ugv_path)
    return parse_typed_action_plans(instance, read_text(uav_path), read_text(ugv_path), uav_source=str(uav_path),
                                    ugv_source=str(ugv_path))


def parse_typed_action_plans(instance: Instance, uav_text: str, ugv_text: str, *, uav_source: str = "<uav>",
                             ugv_source: str = "<ugv>") -> ActionPlans:
    """Parse two typed action-plan texts; see :func:`read_typed_action_plans`."""
    read = {agent: _read_typed(instance, load_yaml(text, source), agent)
            for agent, text, source in (("uav", uav_text, uav_source), ("ugv", ugv_text, ugv_source))}
    by_id = {agent: {a.ins_id: (a, key, f) for a, key, f in rows} for agent, (_, rows) in read.items()}
    for agent, other in (("uav", "ugv"), ("ugv", "uav")):
        for a, key, f in read[agent][1]:
            partner = by_id[other].get(a.ins_id)
            if a.kind in PARTNER:
                if partner is None or partner[0].kind != PARTNER[a.kind]:
                    f.fail(f"{key}.ins_id", f"{a.kind} with ins_id {a.ins_id} has no {PARTNER[a.kind]} with that "
                                            f"ins_id in the {other.upper()} file")
                if a.kind != EMERGENCY_LAND and a.node != partner[0].node and a.kind != RECOVER:
                    f.fail(f"{key}.aoi_id", f"{a.kind} at {a.node!r} but its {partner[0].kind} is at "
                                            f"{partner[0].node!r}")
            elif partner is not None:
                f.fail(f"{key}.ins_id", f"ins_id {a.ins_id} is also used by the {other.upper()}'s "
                                        f"{partner[0].kind}; only synchronised pairs share an ins_id")
    (uav, _), (ugv, _) = read["uav"], read["ugv"]
    return ActionPlans(uav, ugv)


def _read_typed(instance: Instance, doc: SourceDocument, agent: str):
    f, top = _header(instance, doc, agent, optional=("version",))
    version = f.integer(top["version"], "version", minimum=0) if "version" in top else 0
    rows = [(action, key, f) for key, action in _actions(instance, f, top, agent, TYPED_PRIMITIVES[agent])]
    return ActionPlan(agent, tuple(a for a, _, _ in rows), top["mission"], version), rows
