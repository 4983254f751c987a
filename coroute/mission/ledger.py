"""The manager's accounts, rebuilt from its journal: plans, completions, targets, sorties, events.

A :class:`Ledger` is the mission as the manager knows it, and nothing else: it changes only by
:meth:`Ledger.apply`, one journal record at a time, and does no input or output. The manager
appends a record to its journal, applies it, then acts on the result; a restarted manager
applies every record of the journal again and stands where the old one stood, with the same
plan version, the same ``ins_id`` s in use, the same targets served (each once) and the same
sorties.

Records (``{"rec": KIND, ...}``):

- ``start``: the mission (its live-state YAML), the clock (``epoch``, ``scale``), the options;
- ``plan``: a plan version (both vehicles' actions, its ``source``) and its ``cut``: the agents
  get the actions up to that ``ins_id`` (a landing's, so that the UAV waits docked for a
  re-solve; ``None``: all of them);
- ``completion``: an action an agent reported done, cancelled or failed (the first report of
  each ``(vehicle, ins_id)``; repeats are acknowledged and dropped before the journal);
- ``served``: a target served for the first time (an audit trail: the accounts come from the
  completions, and a target that has a ``served`` record gets no second one);
- ``targets``: AOIs inserted or withdrawn;
- ``event``: a trigger, a replanner's answer, a re-solve (a :class:`~coroute.sim.MissionEvent`);
- ``agent``: where an agent was heard from (its address and boot id);
- ``end``: the outcome.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..actions import EMERGENCY_LAND, LAND, MOVE, RECOVER, TAKEOFF, Action, ActionPlan
from ..io.live import parse_live_state
from ..live import Docked, LiveState, UGVState, is_target, mission_targets
from ..model import Node
from ..sim.planned import planned_sortie
from ..sim.result import ActionRecord, MissionEvent, SortieRecord
from ..tables import ENERGY_TOLERANCE, SortieRule, recharge_time, sortie_energy
from .protocol import action_from_wire, action_to_wire

#: Trigger kinds whose firing is remembered per action (each fires once per action).
ONCE_PER_ACTION = ("late", "missed_waypoint")


@dataclass
class _OpenSortie:
    index: int
    start: str | None
    takeoff_ins_id: int
    takeoff_s: float
    usable_j: float
    planned_takeoff_s: float
    planned_s: float
    planned_energy_j: float
    replans: int = 0
    phases: list = field(default_factory=list)


class Ledger:
    """The mission's accounts (see the module docstring); start from a ``start`` record."""

    def __init__(self):
        self.state: LiveState | None = None     # the mission as it started
        self.instance = None                    # the mission now (inserted targets included)
        self.epoch: float | None = None
        self.scale = 1.0
        self.options: dict = {}
        self.intended: dict[str, ActionPlan] = {}   # the plans as decided
        self.plans: dict[str, ActionPlan] = {}      # as dispatched: the intended ones up to the cut
        self.cut: int | None = None                 # the agents get the actions up to this id
        self.first_plans: dict[str, ActionPlan] = {}
        self.plan_source = ""
        self.version = -1
        self.max_id = 0
        self.completed = {"uav": 0, "ugv": 0}    # the highest ins_id done (an agent goes in id order)
        self.done: dict[str, set[int]] = {"uav": set(), "ugv": set()}  # every id done (reports can come out of order)
        self.reported: dict[str, set[int]] = {"uav": set(), "ugv": set()}
        self.actions: dict[tuple[str, int], tuple[Action, int]] = {}   # (vehicle, id) -> (action, version)
        self.records: list[ActionRecord] = []
        self.executed: dict[str, list[Action]] = {"uav": [], "ugv": []}
        self.served: dict[str, tuple[float, str]] = {}
        self.served_records: list[str] = []
        self.inserted: list[str] = []
        self.withdrawn: list[str] = []
        self.events: list[MissionEvent] = []
        self.sorties: list[SortieRecord] = []
        self.open_sortie: _OpenSortie | None = None
        self.shift = 0.0
        self.recharge_end = -math.inf
        self.grounded_id: int | None = None
        self.grounded_energy_j: float | None = None
        self.targets_changed = False
        self.fired: set[tuple[str, str | None, int | None]] = set()
        self.agents: dict[str, dict] = {}
        self.outcome: str | None = None
        self.mission_time_s: float | None = None

    # ================================================================== replay
    def apply(self, record: dict) -> list[str]:
        """Apply one journal record; returns the targets it served for the first time (completions)."""
        handler = getattr(self, "_apply_" + record["rec"], None)
        if handler is None:
            raise ValueError(f"unknown journal record {record['rec']!r}")
        return handler(record) or []

    def _apply_start(self, r: dict) -> None:
        self.state = parse_live_state(r["state"], source="<journal start>")
        self.instance = self.state.instance
        self.epoch, self.scale, self.options = r["epoch"], r["scale"], r.get("options", {})
        self.max_id = self.state.next_ins_id - 1
        for node in sorted(self.state.served):
            self.served[node] = (self.state.clock_s, "before")
        if self.state.ugv.at_node:
            self._serve(self.state.ugv.node, self.state.clock_s, "ugv")

    def _apply_plan(self, r: dict) -> None:
        version = r["version"]
        self.cut = r.get("cut")
        for vehicle in ("uav", "ugv"):
            actions = tuple(action_from_wire(a, f"plan.{vehicle}[{k}]") for k, a in enumerate(r[vehicle]))
            plan = ActionPlan(vehicle, actions, self.instance.name, version)
            self.intended[vehicle] = plan
            self.plans[vehicle] = plan if self.cut is None else plan.with_actions(
                a for a in actions if a.ins_id <= self.cut)
            for a in actions:
                self.actions[(vehicle, a.ins_id)] = (a, version)
            self.max_id = max(self.max_id, plan.last_ins_id)
            self.first_plans.setdefault(vehicle, plan)
        self.version, self.plan_source = version, r.get("source", "")
        self.shift = 0.0  # a plan adopted now is taken as on the true clock
        if self.plan_source.startswith("solver"):
            self.targets_changed = False

    def _apply_targets(self, r: dict) -> None:
        added = [Node(n["id"], "aoi", float(n["x"]), float(n["y"])) for n in r["added"]]
        state = self.live_base().with_targets(added, r["removed"])
        self.instance = state.instance
        self.inserted += [n.id for n in added]
        self.withdrawn += [n for n in r["removed"] if n not in self.served]
        self.targets_changed = True

    def _apply_event(self, r: dict) -> None:
        e = MissionEvent(r["time_s"], r["kind"], r.get("vehicle"), r.get("ins_id"), r.get("info", {}))
        self.events.append(e)
        if e.kind in ONCE_PER_ACTION:
            self.fired.add((e.kind, e.vehicle, e.ins_id))
        if self.open_sortie is not None and "changed" in e.info:
            self.open_sortie.phases.append(e.info.get("phase"))
            if e.info["changed"]:
                self.open_sortie.replans += 1

    def _apply_agent(self, r: dict) -> None:
        self.agents[r["vehicle"]] = {"addr": tuple(r["addr"]), "boot": r["boot"]}

    def _apply_served(self, r: dict) -> None:
        self.served_records.append(r["node"])

    def _apply_end(self, r: dict) -> None:
        self.outcome, self.mission_time_s = r["outcome"], r.get("mission_time_s")

    def _apply_completion(self, r: dict) -> list[str]:
        vehicle, ins_id = r["vehicle"], r["ins_id"]
        self.reported[vehicle].add(ins_id)
        # An action of a plan the manager sent (None for one it never sent: the report's own fields count).
        action, version = self.actions.get((vehicle, ins_id), (None, r["version"]))
        kind, node = r["type"], r["aoi_id"]
        planned = action.end_time_s if action is not None else math.nan
        due = planned + self.shift
        ready = math.nan if r["ready_s"] is None else r["ready_s"]
        self.records.append(ActionRecord(vehicle, ins_id, kind, node, version, planned, due, r["start_s"], ready,
                                         r["end_s"], r["status"]))
        if r["status"] != "done":
            return []
        self.completed[vehicle] = max(self.completed[vehicle], ins_id)
        self.done[vehicle].add(ins_id)
        if action is not None:
            self.executed[vehicle].append(action)
        end = r["end_s"]
        served = []
        if (vehicle == "uav" and kind == MOVE) or vehicle == "ugv":
            served = self._serve(node, end, vehicle)
        if vehicle == "uav":
            if kind == TAKEOFF:
                self._open(action, r)
            elif kind == LAND:
                self._close(r, end=node, emergency=False)
                self._recharge(end, r["energy_j"])
            elif kind == EMERGENCY_LAND:
                self._close(r, end=node, emergency=True)
                self.grounded_id, self.grounded_energy_j = ins_id, r["energy_j"]
        elif kind == RECOVER and self.grounded_id == ins_id:
            self.grounded_id = None  # aboard the UGV: it recharges from the energy it landed with
            self._recharge(end, self.grounded_energy_j)
        return served

    # ------------------------------------------------------------------ sorties
    def _open(self, action: Action | None, r: dict) -> None:
        inst = self.instance
        ready = r["ready_s"] if r["ready_s"] is not None else r["start_s"]
        energy_end = r["energy_j"] if r["energy_j"] is not None else inst.uav.battery_j
        energy_start = energy_end + inst.uav.power_w * max(0.0, r["end_s"] - ready)  # the climb, at P
        usable = max(0.0, energy_start - (1.0 - inst.uav.safety_factor) * inst.uav.battery_j)
        planned_takeoff = planned_s = planned_energy = math.nan
        if action is not None:
            rest = [action] + [a for a in self.plans["uav"].actions if a.ins_id > action.ins_id]
            p = planned_sortie(inst, rest, 0)
            planned_takeoff, planned_s, planned_energy = action.end_time_s, p.duration_s, p.energy_j
            self.shift = ready - action.end_time_s  # the rest of the plan is due as late as the take-off is
        self.open_sortie = _OpenSortie(len(self.sorties) + 1, r["aoi_id"], r["ins_id"], ready, usable,
                                       planned_takeoff, planned_s, planned_energy)

    def _close(self, r: dict, *, end: str | None, emergency: bool) -> None:
        s = self.open_sortie
        if s is None:
            return
        touchdown = r["end_s"]
        executed = touchdown - s.takeoff_s
        waiting = min(executed, max(0.0, r.get("waited_s") or 0.0))
        moving = executed - waiting
        energy = float(sortie_energy(SortieRule.of(self.instance), moving, executed))
        violated = energy > s.usable_j * (1 + ENERGY_TOLERANCE)
        self.sorties.append(SortieRecord(
            index=s.index, start=s.start, end=end, takeoff_ins_id=s.takeoff_ins_id, landing_ins_id=r["ins_id"],
            takeoff_s=s.takeoff_s, touchdown_s=touchdown, planned_takeoff_s=s.planned_takeoff_s,
            planned_s=s.planned_s, executed_s=executed, moving_s=moving, waiting_s=waiting,
            planned_energy_j=s.planned_energy_j, energy_j=energy, usable_j=s.usable_j, violated=bool(violated),
            emergency=emergency, lost=False, replans=s.replans, replan_phases=tuple(s.phases)))
        self.open_sortie = None

    def _recharge(self, t: float, energy_j: float | None) -> None:
        inst = self.instance
        deficit = max(0.0, inst.uav.battery_j - (inst.uav.battery_j if energy_j is None else energy_j))
        self.recharge_end = t + float(recharge_time(SortieRule.of(inst), deficit))

    # ------------------------------------------------------------------ targets
    def pending(self) -> list[str]:
        return [n for n in mission_targets(self.instance) if n not in self.served]

    def _serve(self, node: str | None, t: float, vehicle: str) -> list[str]:
        if node in self.served or not is_target(self.instance, node):
            return []
        self.served[node] = (t, vehicle)
        return [node]

    # ================================================================== queries
    def live_base(self) -> LiveState:
        """The mission's targets and accounts on a state docked at the depot (for target bookkeeping)."""
        inst = self.instance
        served = frozenset(n for n in self.served if n in inst.index)
        return LiveState(inst, Docked(inst.depot, inst.uav.battery_j), UGVState(inst.depot), served=served,
                         next_ins_id=self.max_id + 1)

    def remaining(self, vehicle: str, *, intended: bool = False) -> tuple[Action, ...]:
        """The actions of ``vehicle``'s plan (as dispatched, or as decided) not reported done, due times
        re-based on the take-off.

        An action counts as done when its completion came in, not when a later one did: a
        completion overtaken by the next one (or still being retransmitted) keeps its action here.
        """
        plan = (self.intended if intended else self.plans).get(vehicle)
        if plan is None:
            return ()
        done = self.done[vehicle]
        return tuple(a.shifted(self.shift) if self.shift else a for a in plan.actions if a.ins_id not in done)

    def current(self, vehicle: str) -> Action | None:
        """The first action of ``vehicle`` not completed (the one under way or next)."""
        rest = self.remaining(vehicle)
        return rest[0] if rest else None

    @property
    def plans_done(self) -> bool:
        """True when both vehicles completed every action of their plans."""
        return not self.remaining("uav") and not self.remaining("ugv")


def plan_record(uav: ActionPlan, ugv: ActionPlan, *, source: str, time_s: float) -> dict:
    """The body of a ``plan`` journal record."""
    return {"version": max(uav.version, ugv.version), "uav": [action_to_wire(a) for a in uav],
            "ugv": [action_to_wire(a) for a in ugv], "source": source, "time_s": time_s}
