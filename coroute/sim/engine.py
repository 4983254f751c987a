"""The whole-mission simulator: both action plans executed together, from event to event.

:func:`simulate` runs the UAV's and the UGV's action plans forward in simulated time through a
disturbed world (:class:`~coroute.sim.disturbance.Disturbance`), on the vehicle models of
:mod:`coroute.sim.vehicles`. There is no fixed step: the clock jumps to the next moment something
happens (an arrival, the end of a take-off, landing or recharge, a deviation deadline, an
inserted target), and every motion between is integrated exactly on the disturbance grid.

Synchronisation is the paper's agents': ``takeoff_from_UGV`` starts when the UAV is docked and
recharged and the UGV's ``allow_takeoff_from_UGV`` with the same ``ins_id`` is active (the UGV
stands at its node); both complete when the UAV is clear. ``land_on_UGV`` flies to the
rendezvous, waits there (at ``P_wait``) until the UGV's ``allow_land_on_UGV`` with the same
``ins_id`` is active, then descends; both complete at touchdown. The recharge follows
(``fixed_s + (E - energy) / rate_w``, full after it). The replanners' emergency pair:
``emergency_land`` lands the UAV where it is; ``recover_UAV`` (same ``ins_id``) completes
``recovery_s`` after both the UAV is down and the UGV is at its node, with the UAV aboard (it
then recharges, carried by the UGV).

Replanning: the replanner (:mod:`coroute.replanner`) is called at every trigger
(:mod:`coroute.sim.triggers`), at each landing (``landed``) and when targets change
(``inserted``), and its answer replaces the plans. At each landing the simulator can also
re-solve the pending targets from the live state with a registered solver (receding horizon);
it does so at every rendezvous when asked (``resolve=``), and at the next rendezvous (at once
when the UAV is docked) after targets were inserted or withdrawn.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field

from ..actions import (
    EMERGENCY_LAND,
    LAND,
    MOVE,
    PARTNER,
    RECOVER,
    TAKEOFF,
    Action,
    ActionPlan,
    ActionPlans,
    plan_actions,
)
from ..live import Airborne, Docked, Grounded, LiveState, is_target, mission_targets
from ..model import Instance, InstanceError
from ..replanner import NoReplanner, Replan, Replanner, Trigger, answer_info, get_replanner, trigger_info
from ..tables import ENERGY_TOLERANCE, SortieRule, recharge_time, sortie_energy
from ..target_events import TargetEvent, check_events
from .disturbance import Disturbance, resolve_disturbance
from .planned import planned_mission_time, planned_sortie
from .result import ActionRecord, MissionEvent, SimResult, SortieRecord
from .telemetry import TelemetryStream
from .triggers import TriggerRules
from .vehicles import UAVModel, UGVModel
from .world import World


class SimulationError(ValueError):
    """The plans cannot be executed: the vehicles wait on each other forever, or a replanner's
    answer breaks a rule (a reused ``ins_id``, a take-off in the air). The message says which."""


@dataclass(frozen=True)
class Resolve:
    """Re-solving the pending targets at a rendezvous (receding-horizon replanning).

    Parameters
    ----------
    solver
        A registered solver (``None``: the default one).
    every_rendezvous
        Re-solve at every landing; otherwise only after targets were inserted or withdrawn.
    stop
        The solver's stopping criterion (``None``: its default). An iteration budget keeps
        the simulation deterministic; a time budget does not.
    params
        Solver-specific parameters.
    energy_share
        The share of the usable energy ``alpha E`` that a re-planned sortie may use, in (0, 1]:
        1 plans to the limit, as the model does; 0.85 plans every later sortie as if the battery
        held 15 % less (a fixed margin, e.g. for a cruise slower than planned). Execution is
        still judged against the real ``alpha E``.
    """

    solver: str | None = None
    every_rendezvous: bool = True
    stop: object | None = None
    params: dict = field(default_factory=dict)
    energy_share: float = 1.0

    def __post_init__(self):
        share = self.energy_share
        if isinstance(share, bool) or not isinstance(share, (int, float)) or not 0 < share <= 1:
            raise ValueError(f"energy_share must be in (0, 1] (got {share!r})")


@dataclass
class _Task:
    """One action in a vehicle's queue or under way."""

    action: Action
    version: int
    shift: float = 0.0
    start_s: float = math.nan
    ready_s: float = math.nan
    phase: str = "queued"
    missed: bool = False

    @property
    def ins_id(self) -> int:
        return self.action.ins_id

    @property
    def kind(self) -> str:
        return self.action.kind

    @property
    def due_s(self) -> float:
        return self.action.end_time_s + self.shift


@dataclass
class _Lane:
    """One vehicle's plan as it runs: the action under way, the queue, what is done."""

    vehicle: str
    queue: deque = field(default_factory=deque)
    current: _Task | None = None
    completed: int = 0
    active_log: list = field(default_factory=list)     # (time, ins_id or 0)
    done_log: list = field(default_factory=list)       # (time, highest completed ins_id)
    executed: list = field(default_factory=list)       # completed Actions, in order

    def remaining(self) -> list[_Task]:
        return ([self.current] if self.current is not None else []) + list(self.queue)

    @property
    def idle(self) -> bool:
        return self.current is None and not self.queue


@dataclass
class _OpenSortie:
    index: int
    start: str | None
    takeoff_ins_id: int | None
    takeoff_s: float
    usable_j: float
    planned_takeoff_s: float
    planned_s: float
    planned_energy_j: float
    moving_s: float = 0.0
    waiting_s: float = 0.0
    replans: int = 0
    phases: list = field(default_factory=list)


def simulate(mission: Instance | LiveState, plans: ActionPlans | tuple[ActionPlan, ActionPlan], *, seed: int,
             disturbance: Disturbance | str | None = None, replanner: Replanner | str | None = None,
             resolve: Resolve | str | None = None, events: Sequence[TargetEvent] = (),
             triggers: TriggerRules | None = None, telemetry_hz: float = 1.0) -> SimResult:
    """Execute both action plans in a disturbed world and return what happened.

    Parameters
    ----------
    mission
        The mission as planned (its agents docked at the start), or a live state to go on from
        (the UAV docked, airborne or grounded; the UGV anywhere on the road).
    plans
        The UAV's and the UGV's action plans (from :func:`coroute.actions.plan_actions` or the
        action-plan files), the actions still to do.
    seed
        Seeds the disturbance processes: the same seed, plans and options give the same result,
        bit for bit.
    disturbance
        A :class:`Disturbance`, a preset (``"none"``, ``"paper"``) or a disturbance file;
        ``None`` is the undisturbed world.
    replanner
        A replanner or a registered replanner's name (``None``: ``"none"``), called at every
        trigger, landing and target change.
    resolve
        Re-solving at rendezvous: a :class:`Resolve` or a solver name (re-solve at every
        landing with it). ``None``: re-solve only after targets changed, with the default
        solver.
    events
        Targets inserted or withdrawn mid-mission.
    triggers
        The deviation triggers' tolerances (``None``: the defaults of :class:`TriggerRules`).
    telemetry_hz
        Telemetry rate: the replanner observes, and the trace records, a sample of each vehicle
        every ``1 / telemetry_hz`` seconds of mission clock.

    Returns
    -------
    SimResult

    Raises
    ------
    SimulationError
        When the plans cannot be executed (the vehicles would wait on each other forever), or a
        replanner's answer breaks a rule.
    InstanceError
        When an event inserts an AOI that is not new or cannot be served, or withdraws one
        that is not an AOI of the mission.
    """
    return _Mission(mission, plans, seed=seed, disturbance=disturbance, replanner=replanner, resolve=resolve,
                    events=events, triggers=triggers, telemetry_hz=telemetry_hz).run()


class _Mission:
    """One simulation run (see :func:`simulate`)."""

    def __init__(self, mission, plans, *, seed, disturbance, replanner, resolve, events, triggers, telemetry_hz):
        if isinstance(plans, ActionPlans):
            uav_plan, ugv_plan = plans.uav, plans.ugv
        else:
            uav_plan, ugv_plan = plans
        if isinstance(mission, Instance):
            mission = LiveState.at_start(mission)
        if not isinstance(mission, LiveState):
            raise TypeError(f"mission must be an Instance or a LiveState (got {type(mission).__name__})")
        # The live state's instance: the mission as LiveState stores it (vehicles at the depot,
        # nothing served), so that every LiveState built from it later is built without a copy.
        instance = mission.instance
        if not (isinstance(telemetry_hz, (int, float)) and math.isfinite(telemetry_hz) and telemetry_hz > 0):
            raise ValueError(f"telemetry_hz must be a positive number (got {telemetry_hz!r})")
        self.instance = instance
        self.disturbance = resolve_disturbance(disturbance, instance)
        self.world = World(self.disturbance, seed)
        self.seed = int(seed)
        if replanner is None:
            replanner = NoReplanner()
        elif isinstance(replanner, str):
            replanner = get_replanner(replanner)
        self.replanner = replanner
        self.passive = type(self.replanner) is NoReplanner
        self.resolver = Resolve(resolve) if isinstance(resolve, str) else resolve
        self.triggers = triggers if triggers is not None else TriggerRules()
        self.telemetry_hz = float(telemetry_hz)
        self.target_events = deque(check_events(instance, events))
        self.inserted: list[str] = []
        self.withdrawn: list[str] = []
        self.targets_changed = False
        self.version = max(uav_plan.version, ugv_plan.version)
        self.max_id = max(uav_plan.last_ins_id, ugv_plan.last_ins_id)
        self.events: list[MissionEvent] = []
        self.records: list[ActionRecord] = []
        self.sorties: list[SortieRecord] = []
        self.open_sortie: _OpenSortie | None = None
        self.grounded_id: int | None = None
        self.failed = False
        self.carrying_to: str | None = None  # the RNP a recovered UAV is being driven to
        self._start(mission, uav_plan, ugv_plan)

    # ================================================================== set-up
    def _start(self, mission: LiveState, uav_plan: ActionPlan, ugv_plan: ActionPlan) -> None:
        inst = self.instance
        self.t = mission.clock_s
        uav_state, ugv_state = mission.uav, mission.ugv
        self.max_id = max(self.max_id, mission.next_ins_id - 1)
        served = sorted(mission.served)
        self.telemetry = TelemetryStream(self.telemetry_hz, self.t, self.world)
        self.served: dict[str, tuple[float, str]] = {n: (self.t, "before") for n in served}
        self.ugv = UGVModel(inst, self.world, at=ugv_state, time_s=self.t)
        if isinstance(uav_state, Docked):
            x, y = self.ugv.x, self.ugv.y
            mode = "docked"
        else:
            x, y = uav_state.x, uav_state.y
            mode = uav_state.state
        self.uav = UAVModel(inst.uav, self.world, x=x, y=y, energy_j=uav_state.energy_j, time_s=self.t, mode=mode)
        self.recharge_end = self.t
        self.lanes = {"uav": _Lane("uav"), "ugv": _Lane("ugv")}
        for lane, plan in ((self.lanes["uav"], uav_plan), (self.lanes["ugv"], ugv_plan)):
            lane.queue.extend(_Task(a, plan.version) for a in plan.actions)
            lane.active_log.append((self.t, 0))
            lane.done_log.append((self.t, 0))
        self._power_since, self._power_kind = self.t, None
        if isinstance(uav_state, Airborne):
            # Going on mid-sortie: its clock started sortie_elapsed_s ago, all of it counted as
            # flight; the take-off energy is not known, so its budget is alpha E (a full start).
            self.open_sortie = _OpenSortie(1, None, None, self.t - uav_state.sortie_elapsed_s, inst.uav.usable_j,
                                           math.nan, math.nan, math.nan, moving_s=uav_state.sortie_elapsed_s)
            self._power_kind = "moving"
        if isinstance(uav_state, Grounded):
            self.grounded_id = uav_state.ins_id
        if self.ugv.place.at_node:
            self._serve(self.ugv.place.node, self.t, "ugv")
        self.planned_mission_time_s = planned_mission_time(inst, uav_plan, uav_state.energy_j)

    # ================================================================== main loop
    def run(self) -> SimResult:
        if self.lanes["uav"].idle and self._pending() and self._resolve_due() and self._resolve_at_once():
            self._resolve()  # nothing planned yet: plan from here
        while True:
            self._apply_target_events()
            self._settle()
            if self.failed or self._finished():
                break
            t_next = self._next_time()
            if not math.isfinite(t_next) or (self._waiting_on_nothing() and not self.target_events):
                raise SimulationError(self._stuck_message())
            self._advance(t_next)
        return self._result()

    def _finished(self) -> bool:
        uav, ugv = self.lanes["uav"], self.lanes["ugv"]
        if not (uav.idle and ugv.idle) or self.uav.airborne:
            return False
        return self.t >= self.recharge_end

    def _waiting_on_nothing(self) -> bool:
        """True when the UAV waits for a partner action that the UGV, itself waiting, will never start.

        (A UAV hovering at a rendezvous would otherwise wait until its battery runs out.)
        """
        uav_task, ugv_task = self.lanes["uav"].current, self.lanes["ugv"].current
        if uav_task is None or uav_task.phase not in ("sync", "wait"):
            return False
        if ugv_task is None:
            return self.lanes["ugv"].idle
        return ugv_task.phase == "ready" and not self._partner_ready(uav_task, ugv_task)

    def _next_time(self) -> float:
        t = self.t
        candidates = [m.finish_s for m in (self.uav, self.ugv) if m.finish_s > t]
        if self.recharge_end > t:
            candidates.append(self.recharge_end)
        if self.target_events:
            candidates.append(max(t, self.target_events[0].time_s))
        missed = self.triggers.missed_s
        if missed is not None:
            for lane in self.lanes.values():
                task = lane.current
                if task is not None and not task.missed and self._watched(lane, task):
                    deadline = task.due_s + missed
                    if deadline > t:
                        candidates.append(deadline)
        return min(candidates, default=math.inf)

    def _advance(self, t: float) -> None:
        t_prev = self.t
        ugv_lane = self.lanes["ugv"]
        self.ugv.advance(t)
        if ugv_lane.current is not None and ugv_lane.current.phase == "drive":
            for node, when in self.ugv.passed(t_prev, t):
                self._serve(node, when, "ugv")
        self.uav.advance(t)
        if self.uav.docked:
            self.uav.x, self.uav.y = self.ugv.x, self.ugv.y  # aboard: it goes where the UGV goes
        self.t = t
        if self.uav.lost:
            self._lose_uav()

    # ================================================================== actions
    def _settle(self) -> None:
        """Apply every transition possible at the current instant, until none is."""
        while not self.failed and (self._step(self.lanes["uav"]) or self._step(self.lanes["ugv"])):
            pass

    def _step(self, lane: _Lane) -> bool:
        task = lane.current
        if task is None:
            if not lane.queue:
                return False
            task = lane.current = lane.queue.popleft()
            task.start_s = self.t
            lane.active_log.append((self.t, task.ins_id))
            (self._begin_uav if lane.vehicle == "uav" else self._begin_ugv)(task)
            return True
        return (self._continue_uav if lane.vehicle == "uav" else self._continue_ugv)(task)

    # ------------------------------------------------------------------ UAV
    def _begin_uav(self, task: _Task) -> None:
        a = task.action
        if task.kind == TAKEOFF:
            task.phase = "sync"
            return
        if not self.uav.airborne:
            raise SimulationError(f"the UAV is {'docked' if self.uav.docked else 'on the ground'} at "
                                  f"{self.t:.3f} s but its next action, {a.kind} (ins_id {a.ins_id}), needs it in "
                                  f"the air: a sortie starts with {TAKEOFF}")
        task.phase = "fly"
        self.uav.fly_to(a.x, a.y)
        self._power("moving")

    def _continue_uav(self, task: _Task) -> bool:
        uav, ugv_task = self.uav, self.lanes["ugv"].current
        if task.phase == "sync":
            if not (uav.docked and self.t >= self.recharge_end and self._partner_ready(task, ugv_task)):
                return False
            task.phase, task.ready_s = "climb", self.t
            self._open_sortie(task)
            uav.take_off()
            self._power("moving")
            return True
        if task.phase == "wait":
            if not self._partner_ready(task, ugv_task):
                return False
            task.phase = "descend"
            uav.descend()
            self._power("moving")
            return True
        if uav.finish_s > self.t:
            return self._check_missed("uav", task)
        if task.phase == "climb":
            self._complete("uav", task)
            self._complete("ugv", ugv_task, partner_of=task)
            return True
        if task.phase == "fly":
            if task.kind == MOVE:
                self._serve(task.action.node, self.t, "uav")
                self._complete("uav", task)
                self._check_late("uav", task)
            elif task.kind == LAND:
                task.phase, task.ready_s = "wait", self.t
                uav.wait()
                self._power("waiting")
            else:  # EMERGENCY_LAND
                task.phase, task.ready_s = "descend", self.t
                uav.descend()
            return True
        if task.phase == "descend":
            self._touchdown(task, ugv_task)
            return True
        raise AssertionError(f"UAV task in phase {task.phase}")  # pragma: no cover

    @staticmethod
    def _partner_ready(task: _Task, other: _Task | None) -> bool:
        """True when ``other`` is ``task``'s partner (same ``ins_id``) and stands ready (the UGV at the node)."""
        return (other is not None and other.phase == "ready" and other.kind == PARTNER[task.kind]
                and other.ins_id == task.ins_id)

    def _touchdown(self, task: _Task, ugv_task: _Task | None) -> None:
        uav = self.uav
        if task.kind == EMERGENCY_LAND:
            uav.touch_down(uav.x, uav.y, on_ugv=False)
            self.grounded_id = task.ins_id
            self._close_sortie(end=task.action.node, landing=task, emergency=True)
            self._complete("uav", task)
            return
        uav.touch_down(self.ugv.x, self.ugv.y, on_ugv=True)
        self._close_sortie(end=self.ugv.place.node, landing=task)
        self._complete("uav", task)
        self._complete("ugv", ugv_task, partner_of=task)
        self._start_recharge()
        self._at_rendezvous(task)

    def _start_recharge(self) -> None:
        deficit = self.instance.uav.battery_j - self.uav.energy_j
        self.recharge_end = self.uav.recharge(float(recharge_time(SortieRule.of(self.instance), max(0.0, deficit))))

    # ------------------------------------------------------------------ UGV
    def _begin_ugv(self, task: _Task) -> None:
        a = task.action
        ugv = self.ugv
        if task.kind == MOVE or not (ugv.place.at_node and ugv.place.node == a.node):
            task.phase = "drive"
            ugv.drive_to(a.node)
            return
        self._ugv_ready(task)

    def _ugv_ready(self, task: _Task) -> None:
        task.phase, task.ready_s = "ready", self.t
        self.ugv.stop()

    def _continue_ugv(self, task: _Task) -> bool:
        ugv = self.ugv
        if task.phase == "ready":
            if task.kind == RECOVER and self.uav.grounded and self.grounded_id == task.ins_id:
                task.phase = "recovery"
                ugv.stop(until=self.t + self.disturbance.recovery_s)
                return True
            return False
        if ugv.finish_s > self.t:
            return self._check_missed("ugv", task)
        if task.phase == "drive":
            if task.kind == MOVE:
                self._complete("ugv", task)
                self._check_late("ugv", task)
            else:
                self._ugv_ready(task)
            return True
        if task.phase == "recovery":
            self.uav.board(ugv.x, ugv.y)
            self.grounded_id = None
            self._complete("ugv", task)
            self._start_recharge()
            if self.lanes["uav"].idle and self._pending() and self._resolve_due():
                self._carry_to_rnp()
            return True
        raise AssertionError(f"UGV task in phase {task.phase}")  # pragma: no cover

    def _carry_to_rnp(self) -> None:
        """After a recovery with nothing planned: drive the UAV aboard to the nearest RNP, to re-plan there."""
        inst = self.instance
        here = self.ugv.place.node
        if inst.node(here).kind == "rnp":
            self._at_rendezvous(None)
            return
        i = inst.index[here]
        nearest = min(inst.rnp_indices, key=lambda r: (inst.drive_m[i, r], r))
        self.max_id += 1
        node = inst.nodes[nearest]
        due = self.t + inst.drive_m[i, nearest] / inst.ugv.speed_mps
        move = Action(MOVE, self.max_id, node.id, node.x, node.y, due)
        self.lanes["ugv"].queue.append(_Task(move, self.version))
        self._log("carry", "ugv", move.ins_id, to=node.id)
        self.carrying_to = node.id

    # ------------------------------------------------------------------ completion
    def _complete(self, vehicle: str, task: _Task | None, status: str = "done", *,
                  partner_of: _Task | None = None) -> None:
        lane = self.lanes[vehicle]
        if task is None or lane.current is not task or (partner_of is not None and task.ins_id != partner_of.ins_id):
            raise SimulationError(f"the {vehicle.upper()} lost the partner of ins_id "
                                  f"{partner_of.ins_id if partner_of else '?'} at {self.t:.3f} s")
        a = task.action
        self.records.append(ActionRecord(vehicle, a.ins_id, a.kind, a.node, task.version, a.end_time_s, task.due_s,
                                         task.start_s, task.ready_s, self.t, status))
        lane.current = None
        lane.active_log.append((self.t, 0))
        if status == "done":
            lane.completed = max(lane.completed, a.ins_id)
            lane.done_log.append((self.t, lane.completed))
            lane.executed.append(a)
            if vehicle == "ugv" and self.carrying_to == a.node and lane.idle and self.uav.docked:
                self.carrying_to = None
                self._at_rendezvous(None)

    def _check_late(self, vehicle: str, task: _Task) -> None:
        lateness = self.t - task.due_s
        if self.triggers.is_late(vehicle, lateness):
            self._fire(Trigger("late", self.t, vehicle, task.ins_id, lateness))

    def _watched(self, lane: _Lane, task: _Task) -> bool:
        """Whether ``missed_waypoint`` watches ``task`` now (while it moves)."""
        moving = "drive" if lane.vehicle == "ugv" else "fly"
        return task.phase == moving and self.triggers.watches(lane.vehicle, task.kind)

    def _check_missed(self, vehicle: str, task: _Task) -> bool:
        lane = self.lanes[vehicle]
        if task.missed or not self._watched(lane, task) or not self.triggers.is_missed(task.due_s, self.t):
            return False
        task.missed = True
        self._fire(Trigger("missed_waypoint", self.t, vehicle, task.ins_id, self.t - task.due_s))
        return True

    # ------------------------------------------------------------------ sorties and energy
    def _power(self, kind: str | None) -> None:
        """The UAV's energy use changes kind now: close the time spent in the previous one."""
        s = self.open_sortie
        if s is not None and self._power_kind is not None:
            spent = self.t - self._power_since
            if self._power_kind == "moving":
                s.moving_s += spent
            else:
                s.waiting_s += spent
        self._power_since, self._power_kind = self.t, kind

    def _open_sortie(self, task: _Task) -> None:
        inst = self.instance
        queue = [task.action] + [q.action for q in self.lanes["uav"].queue]
        planned = planned_sortie(inst, queue, 0)
        usable = max(0.0, self.uav.energy_j - (1.0 - inst.uav.safety_factor) * inst.uav.battery_j)
        self.open_sortie = _OpenSortie(len(self.sorties) + 1, self.ugv.place.node, task.ins_id, self.t, usable,
                                       task.action.end_time_s, planned.duration_s, planned.energy_j)
        # Re-base the plan on the executed take-off: the rest is due as late as the take-off is.
        delay = self.t - task.due_s
        for lane in self.lanes.values():
            for queued in lane.queue:
                queued.shift += delay

    def _close_sortie(self, *, end: str | None, landing: _Task | None, emergency: bool = False,
                      lost: bool = False) -> None:
        self._power(None)
        s = self.open_sortie
        if s is None:
            return
        # Moving at P, waiting at P_wait: the rule's energy with the wait as drive - fly.
        energy = float(sortie_energy(SortieRule.of(self.instance), s.moving_s, s.moving_s + s.waiting_s))
        violated = lost or energy > s.usable_j * (1 + ENERGY_TOLERANCE)
        self.sorties.append(SortieRecord(
            index=len(self.sorties) + 1, start=s.start, end=end, takeoff_ins_id=s.takeoff_ins_id,
            landing_ins_id=landing.ins_id if landing is not None else None, takeoff_s=s.takeoff_s,
            touchdown_s=self.t, planned_takeoff_s=s.planned_takeoff_s, planned_s=s.planned_s,
            executed_s=self.t - s.takeoff_s, moving_s=s.moving_s,
            waiting_s=s.waiting_s, planned_energy_j=s.planned_energy_j, energy_j=energy, usable_j=s.usable_j,
            violated=bool(violated), emergency=emergency, lost=lost, replans=s.replans,
            replan_phases=tuple(s.phases)))
        self.open_sortie = None

    def _lose_uav(self) -> None:
        self.failed = True
        self._log("uav_lost", "uav", self.lanes["uav"].current.ins_id if self.lanes["uav"].current else None,
                  x=self.uav.x, y=self.uav.y)
        self._close_sortie(end=None, landing=None, lost=True)

    # ------------------------------------------------------------------ targets
    def _pending(self) -> list[str]:
        return [n for n in mission_targets(self.instance) if n not in self.served]

    def _serve(self, node: str | None, when: float, vehicle: str) -> None:
        if node not in self.served and is_target(self.instance, node):
            self.served[node] = (when, vehicle)

    def _apply_target_events(self) -> None:
        while self.target_events and self.target_events[0].time_s <= self.t:
            event = self.target_events.popleft()
            state = self._state(bookkeeping=True).with_targets(event.added, event.removed)
            removed = [n for n in event.removed if n not in self.served]
            self.instance = state.instance
            self.ugv.instance = state.instance
            self.inserted += [n.id for n in event.added]
            self.withdrawn += removed
            self.targets_changed = True
            self._log("targets", None, None, added=[n.id for n in event.added], removed=removed)
            answer = self._fire(Trigger("inserted", self.t))
            if not (answer is not None and answer.changed) and self._resolve_at_once():
                self._resolve()

    # ================================================================== replanning
    def _state(self, *, bookkeeping: bool = False) -> LiveState | None:
        """The live state now, as the mission manager would see it (``None`` if it cannot be written).

        A UAV aboard the UGV away from an RNP (carried after a recovery) has no live-state
        form; ``bookkeeping`` then writes it as grounded where it is (for target accounting only).
        """
        uav, ugv = self.uav, self.ugv
        uav_lane, ugv_lane = self.lanes["uav"], self.lanes["ugv"]
        current = uav_lane.current.ins_id if uav_lane.current is not None else None
        if uav.docked:
            place = ugv.place
            if place.at_node and self.instance.node(place.node).kind == "rnp":
                uav_state = Docked(place.node, uav.energy_j)
            elif bookkeeping:
                uav_state = Grounded(uav.x, uav.y, uav.energy_j, current)
            else:
                return None
        elif uav.airborne:
            x, y = uav.estimate()
            elapsed = self.t - self.open_sortie.takeoff_s if self.open_sortie is not None else 0.0
            uav_state = Airborne(x, y, uav.energy_j, elapsed, current)
        else:
            uav_state = Grounded(uav.x, uav.y, uav.energy_j, self.grounded_id)
        ugv_state = ugv.state(ugv_lane.current.ins_id if ugv_lane.current is not None else None)
        served = frozenset(n for n in self.served if n in self.instance.index)
        return LiveState(self.instance, uav_state, ugv_state, clock_s=self.t, served=served,
                         next_ins_id=self.max_id + 1)

    def _remaining_plans(self) -> tuple[ActionPlan, ActionPlan]:
        name = self.instance.name
        return tuple(ActionPlan(v, tuple(t.action.shifted(t.shift) if t.shift else t.action
                                         for t in self.lanes[v].remaining()), name, self.version)
                     for v in ("uav", "ugv"))

    def _fire(self, trigger: Trigger) -> Replan | None:
        """Log a trigger and let the replanner answer it; adopt a changed answer."""
        info = trigger_info(self.replanner, trigger)
        if self.passive:
            self._log(trigger.kind, trigger.vehicle, trigger.ins_id, changed=False, **info)
            return None
        state = self._state()
        if state is None:
            self._log(trigger.kind, trigger.vehicle, trigger.ins_id, changed=False, skipped=True, **info)
            return None
        self._observe_until(self.t)
        uav_plan, ugv_plan = self._remaining_plans()
        answer = self.replanner.replan(state, uav_plan, ugv_plan, trigger)
        if not isinstance(answer, Replan):
            raise SimulationError(f"replanner {self.replanner.name!r} returned {type(answer).__name__}, not a Replan")
        info.update(answer_info(answer))
        if self.open_sortie is not None:
            self.open_sortie.phases.append(answer.phase)
        if answer.changed:
            self._adopt(answer.uav, answer.ugv, source=f"replanner {self.replanner.name!r}")
            info["version"] = self.version
            if self.open_sortie is not None:
                self.open_sortie.replans += 1
        self._log(trigger.kind, trigger.vehicle, trigger.ins_id, **info)
        return answer

    def _adopt(self, uav_plan: ActionPlan, ugv_plan: ActionPlan, *, source: str) -> None:
        """Execute ``uav_plan`` and ``ugv_plan`` from now on (after checking them)."""
        for plan, vehicle in ((uav_plan, "uav"), (ugv_plan, "ugv")):
            if not isinstance(plan, ActionPlan) or plan.agent != vehicle:
                raise SimulationError(f"{source} returned a {vehicle.upper()} plan that is not one")
        seen = self.max_id
        for plan in (uav_plan, ugv_plan):
            lane = self.lanes[plan.agent]
            old = {t.ins_id: t for t in lane.remaining()}
            for a in plan.actions:
                kept = old.get(a.ins_id)
                if kept is not None:
                    if (kept.kind, kept.action.node) != (a.kind, a.node):
                        raise SimulationError(f"{source} reuses ins_id {a.ins_id} (a {kept.kind} at "
                                              f"{kept.action.node}) for a {a.kind} at {a.node}")
                elif a.ins_id <= seen:
                    raise SimulationError(f"{source} gives a new action ins_id {a.ins_id}, which is already "
                                          f"used; ids are unique over the mission (the next free one is {seen + 1})")
        first = uav_plan.actions[0] if uav_plan.actions else None
        current = self.lanes["uav"].current
        continuing = current is not None and first is not None and first.ins_id == current.ins_id
        if self.uav.airborne and first is not None and first.kind == TAKEOFF and not continuing:
            raise SimulationError(f"{source} starts the UAV's plan with {TAKEOFF} while the UAV is in the air")
        if not self.uav.airborne and first is not None and first.kind != TAKEOFF and not continuing:
            raise SimulationError(f"{source} starts the UAV's plan with {first.kind} while the UAV is not in the "
                                  f"air (a sortie starts with {TAKEOFF})")
        version = max(uav_plan.version, ugv_plan.version, self.version + 1)
        for plan in (uav_plan, ugv_plan):
            self._replace_queue(self.lanes[plan.agent], plan.actions, version, source)
        self.version = version
        self.max_id = max(self.max_id, uav_plan.last_ins_id, ugv_plan.last_ins_id)

    def _replace_queue(self, lane: _Lane, actions: Sequence[Action], version: int, source: str) -> None:
        current = lane.current
        tasks = [_Task(a, version) for a in actions]
        if current is not None:
            if tasks and tasks[0].ins_id == current.ins_id:
                current.action, current.shift = tasks[0].action, 0.0
                tasks = tasks[1:]
            elif self._locked(lane, current):
                raise SimulationError(f"{source} drops the {lane.vehicle.upper()}'s {current.kind} (ins_id "
                                      f"{current.ins_id}) while it is under way; it cannot be undone")
            else:
                self._cancel(lane, current)
        lane.queue = deque(tasks)

    def _locked(self, lane: _Lane, task: _Task) -> bool:
        """A take-off, landing or recovery under way (on either vehicle) cannot be undone."""
        if task.phase in ("climb", "descend", "recovery"):
            return True
        uav_task = self.lanes["uav"].current
        return (lane.vehicle == "ugv" and uav_task is not None and uav_task.phase in ("climb", "descend")
                and uav_task.ins_id == task.ins_id)

    def _cancel(self, lane: _Lane, task: _Task) -> None:
        """Drop ``task``: the vehicle stops where it is (a docked UAV's recharge goes on)."""
        if lane.vehicle == "ugv":
            self.ugv.stop(self.t)
        elif self.uav.airborne:
            self.uav.hover(self.t)
            self._power("moving")
        self._complete(lane.vehicle, task, status="cancelled")

    # ------------------------------------------------------------------ at a rendezvous
    def _at_rendezvous(self, landing: _Task | None) -> None:
        answer = self._fire(Trigger("landed", self.t, "uav", landing.ins_id if landing else None))
        if not (answer is not None and answer.changed) and self._pending() and self._resolve_due():
            self._resolve()

    def _resolve_due(self) -> bool:
        return self.targets_changed or (self.resolver is not None and self.resolver.every_rendezvous)

    def _resolve_at_once(self) -> bool:
        """True when the UAV is docked at an RNP with no sortie under way (a re-solve can start now)."""
        if not self.uav.docked or not self.ugv.place.at_node:
            return False
        if self.instance.node(self.ugv.place.node).kind != "rnp":
            return False
        current = self.lanes["uav"].current
        return current is None or (current.kind == TAKEOFF and current.phase == "sync")

    def _resolve(self) -> None:
        """Re-solve the pending targets from here with the solver; adopt the plans if feasible."""
        from ..solver import solve

        resolver = self.resolver or Resolve(every_rendezvous=False)
        start = max(self.t, self.recharge_end)
        # A recharge under way ends full before the new plan's first take-off.
        energy = self.instance.uav.battery_j if self.recharge_end > self.t else self.uav.energy_j
        state = self._state(bookkeeping=True)
        node = self.ugv.place.node
        pending = self._pending()
        try:
            instance = state.replace(uav=Docked(node, energy), clock_s=start).resolve_instance(resolver.energy_share)
            result = solve(instance, resolver.solver, seed=self.seed, stop=resolver.stop, **resolver.params)
        except InstanceError as exc:
            self._log("resolve_failed", "uav", None, solver=resolver.solver, reason=str(exc), pending=pending)
            return
        if not result.feasible:
            self._log("resolve_failed", "uav", None, solver=result.solver, reason=result.status.value, pending=pending)
            return
        plans = plan_actions(instance, result.plan, start_time_s=start, first_ins_id=self.max_id + 1,
                             version=self.version + 1)
        self._adopt(plans.uav, plans.ugv, source=f"solver {result.solver!r}")
        self.targets_changed = False
        self._log("resolve", "uav", None, solver=result.solver, objective_s=result.objective_s,
                  sorties=len(result.plan), version=self.version, start_s=start, pending=pending)

    # ================================================================== telemetry and result
    def _log(self, kind: str, vehicle: str | None, ins_id: int | None, **info) -> None:
        self.events.append(MissionEvent(self.t, kind, vehicle, ins_id, info))

    def _tracks_and_logs(self):
        tracks = {"uav": self.uav.track, "ugv": self.ugv.track}
        logs = {v: (lane.active_log, lane.done_log) for v, lane in self.lanes.items()}
        return tracks, logs

    def _observe_until(self, t: float) -> None:
        """Hand the replanner every telemetry sample up to ``t`` it has not seen."""
        self.telemetry.observe_until(t, self.replanner.observe, *self._tracks_and_logs())

    def _result(self) -> SimResult:
        if not self.passive:
            self._observe_until(self.t)
        for event in self.target_events:  # due after the end: the mission was over
            self.events.append(MissionEvent(event.time_s, "targets_ignored", None, None, {
                "added": [n.id for n in event.added], "removed": list(event.removed),
                "reason": f"the mission ended at {self.t:.3f} s"}))
        trace = self.telemetry.trace(self.t, *self._tracks_and_logs())
        for vehicle in ("uav", "ugv"):
            lane = self.lanes[vehicle]
            for task in lane.remaining():
                if not math.isnan(task.start_s):
                    a = task.action
                    self.records.append(ActionRecord(vehicle, a.ins_id, a.kind, a.node, task.version, a.end_time_s,
                                                     task.due_s, task.start_s, task.ready_s, math.nan, "unfinished"))
        pending = tuple(self._pending())
        outcome = "failed" if self.failed else ("pending" if pending else "completed")
        served = tuple(n for n, _ in sorted(self.served.items(), key=lambda kv: kv[1][0]) if n in self.instance.index)
        name = self.instance.name
        executed = ActionPlans(ActionPlan("uav", tuple(self.lanes["uav"].executed), name, self.version),
                               ActionPlan("ugv", tuple(self.lanes["ugv"].executed), name, self.version))
        resolver = self.resolver.solver if self.resolver is not None else None
        return SimResult(
            mission=name, outcome=outcome, mission_time_s=None if self.failed else self.t,
            planned_mission_time_s=self.planned_mission_time_s, served=served, pending=pending,
            inserted=tuple(self.inserted), withdrawn=tuple(self.withdrawn), sorties=tuple(self.sorties),
            actions=tuple(sorted(self.records, key=lambda r: (r.start_s, r.vehicle != "uav", r.ins_id))),
            events=tuple(self.events), trace=trace, executed=executed, final_instance=self.instance,
            seed=self.seed, disturbance=self.disturbance, replanner=self.replanner.name, resolver=resolver)

    def _stuck_message(self) -> str:
        def doing(vehicle: str) -> str:
            lane = self.lanes[vehicle]
            task = lane.current
            if task is None:
                return "nothing left to do"
            return f"{task.kind} (ins_id {task.ins_id}, {task.phase})"

        mode = "docked" if self.uav.docked else "in the air" if self.uav.airborne else "on the ground"
        return (f"the plans cannot go on at {self.t:.3f} s: the UAV ({mode}) is at {doing('uav')}, the UGV at "
                f"{doing('ugv')}; a synchronised action waits for a partner (same ins_id) that the other plan "
                "does not give it, or the UAV's plan ends in the air")

