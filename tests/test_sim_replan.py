"""The simulator's replanning: the replanner hook (a test double), re-solving at rendezvous,
AOIs inserted and withdrawn mid-mission, and going on from a live state."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from coroute import UAV, Node
from coroute.actions import LAND, MOVE, Action, ActionPlan, plan_actions
from coroute.live import Airborne, Docked, LiveState, UGVState
from coroute.replanner import Replan, Trigger
from coroute.sim import Disturbance, Resolve, SimulationError, TargetEvent, simulate
from tests.io.iotiny import tiny_instance, tiny_plan

FAST = Resolve("greedy")  # the fastest re-solve


def roomy_tiny():
    return tiny_instance().replace(uav=UAV(10, 6000, 100, 0, 1.0))


class Recorder:
    """A replanner that changes nothing and remembers what it saw."""

    name = "recorder"

    def __init__(self):
        self.samples, self.calls = [], []

    def observe(self, sample):
        self.samples.append(sample)

    def replan(self, state, uav, ugv, trigger):
        self.calls.append((state, uav, ugv, trigger))
        return Replan(uav, ugv, changed=False)


def renumber(uav: ActionPlan, ugv: ActionPlan, from_id: int, first_new: int) -> tuple[ActionPlan, ActionPlan]:
    """Fresh ids for every action from ``from_id`` on (ids increase along a plan; pairs keep sharing)."""
    old = sorted({a.ins_id for a in uav.actions + ugv.actions if a.ins_id >= from_id})
    new = {i: first_new + k for k, i in enumerate(old)}
    return tuple(p.with_actions([replace(a, ins_id=new.get(a.ins_id, a.ins_id)) for a in p]) for p in (uav, ugv))


class GoHome(Recorder):
    """At the UAV's first late trigger, drop its visits before the landing and fly to the rendezvous."""

    name = "go-home"

    def __init__(self, only: int | None = None):
        super().__init__()
        self.only = only

    def replan(self, state, uav, ugv, trigger):
        self.calls.append((state, uav, ugv, trigger))
        first_late = not any(t.kind == "late" for *_, t in self.calls[:-1])
        if trigger.kind != "late" or trigger.vehicle != "uav" or not first_late:
            return Replan(uav, ugv)
        if self.only is not None and trigger.ins_id != self.only:
            return Replan(uav, ugv)
        k = next(i for i, a in enumerate(uav.actions) if a.kind == LAND)
        trimmed = tuple(a.node for a in uav.actions[:k] if a.kind == MOVE)
        new_uav, new_ugv = renumber(uav.with_actions(uav.actions[k:]), ugv, uav.actions[k].ins_id, state.next_ins_id)
        return Replan(new_uav, new_ugv, changed=True, phase=2, rendezvous=uav.actions[k].node, trimmed=trimmed)


def test_the_replanner_sees_every_sample_in_order_and_the_live_state_at_each_trigger():
    inst = roomy_tiny()
    rec = Recorder()
    r = simulate(inst, plan_actions(inst, tiny_plan()), seed=1, replanner=rec,
                 disturbance=Disturbance(speed_factor=0.85), telemetry_hz=2.0)
    times = [s.time_s for s in rec.samples]
    assert times == sorted(times) and len(rec.samples) == len(r.trace)
    assert [s.vehicle for s in rec.samples[:2]] == ["uav", "ugv"]
    assert np.array_equal([s.x for s in rec.samples], r.trace.columns["x_est"])
    kinds = [t.kind for *_, t in rec.calls]
    assert kinds == [e.kind for e in r.events] and "late" in kinds and "landed" in kinds
    state, uav, ugv, trigger = next(c for c in rec.calls if c[3].kind == "late")
    assert isinstance(state, LiveState) and isinstance(state.uav, Airborne)
    assert state.clock_s == trigger.time_s == pytest.approx(13 / 0.85)
    assert state.uav.sortie_elapsed_s == pytest.approx(13 / 0.85) and state.served >= {"A0"}
    assert [a.ins_id for a in uav] == [5, 6, 7, 8]  # the A0 move is complete: the rest, from the landing
    assert state.next_ins_id == 9
    landed = next(c for c in rec.calls if c[3].kind == "landed")
    assert isinstance(landed[0].uav, Docked) and landed[0].uav.node == "R1"
    late_sortie_2 = [c for c in rec.calls if c[3].kind == "late" and c[3].ins_id == 7]
    # The second sortie took off late; the plans handed over are due as re-based.
    assert late_sortie_2[0][1].actions[0].end_time_s == pytest.approx(48 + (26 / 0.85 - 26))


def test_a_changed_answer_is_executed_and_trimmed_targets_stay_pending():
    """0.7 cruise, late after A0: GoHome keeps the landing (renumbered 9..) and nothing else changes."""
    inst = roomy_tiny()
    plans = plan_actions(inst, tiny_plan())
    r = simulate(inst, plans, seed=0, replanner=GoHome(), disturbance=Disturbance(speed_factor=0.85))
    replan = next(e for e in r.events if e.info.get("changed"))
    assert replan.kind == "late" and replan.ins_id == 2 and replan.info["phase"] == 2
    assert replan.info["rendezvous"] == "R1" and replan.info["trimmed"] == [] and replan.info["version"] == 1
    assert [a.ins_id for a in r.executed.uav] == [1, 2, 9, 10, 11, 12]
    assert [a.ins_id for a in r.executed.ugv] == [1, 3, 4, 9, 10, 12]
    assert r.sorties[0].replans == 1 and r.sorties[0].landing_ins_id == 9
    assert r.outcome == "completed"


def test_a_trimmed_target_stays_pending_unless_resolving():
    """Late after A1 is impossible to trim (it is done); late on sortie 2 is the landing: trim the
    second sortie's visit by going home before it: A1 then ends pending, or is re-planned."""
    inst = roomy_tiny()
    plans = plan_actions(inst, tiny_plan())

    class SkipA1(Recorder):
        def replan(self, state, uav, ugv, trigger):
            if trigger.kind == "landed" and trigger.ins_id == 5:
                k = next(i for i, a in enumerate(uav.actions) if a.kind == MOVE)
                new_uav, new_ugv = renumber(uav.with_actions(uav.actions[:k] + uav.actions[k + 1:]), ugv, 6,
                                            state.next_ins_id)
                return Replan(new_uav, new_ugv, changed=True, trimmed=("A1",))
            return Replan(uav, ugv)

    stalled = simulate(inst, plans, seed=0, replanner=SkipA1())
    assert stalled.outcome == "pending" and stalled.pending == ("A1",)
    assert stalled.to_dict()["pending"] == ["A1"]
    resolved = simulate(inst, plans, seed=0, replanner=SkipA1(), resolve=FAST)
    assert resolved.outcome == "completed" and "A1" in resolved.served


def test_replanner_errors_are_caught():
    inst = roomy_tiny()
    plans = plan_actions(inst, tiny_plan())

    class Reuse(Recorder):
        def replan(self, state, uav, ugv, trigger):
            if trigger.kind == "late":
                return Replan(uav.with_actions([replace(uav.actions[0], ins_id=2, node="R0")]), ugv, changed=True)
            return Replan(uav, ugv)

    class TakeOffInTheAir(Recorder):
        def replan(self, state, uav, ugv, trigger):
            if trigger.kind == "late":
                takeoff = replace(plans.uav.actions[0], ins_id=state.next_ins_id)
                allow = replace(plans.ugv.actions[0], ins_id=state.next_ins_id)
                return Replan(uav.with_actions([takeoff]), ugv.with_actions([allow]), changed=True)
            return Replan(uav, ugv)

    with pytest.raises(SimulationError, match="already used"):
        simulate(inst, plans, seed=0, replanner=Reuse(), disturbance=Disturbance(speed_factor=0.85))
    with pytest.raises(SimulationError, match="in the air"):
        simulate(inst, plans, seed=0, replanner=TakeOffInTheAir(), disturbance=Disturbance(speed_factor=0.85))


def test_resolve_at_every_rendezvous_keeps_ids_unique_and_serves_everything():
    inst = roomy_tiny()
    r = simulate(inst, plan_actions(inst, tiny_plan()), seed=3, resolve=FAST, disturbance="paper")
    assert r.outcome == "completed" and r.pending == ()
    resolves = [e for e in r.events if e.kind == "resolve"]
    assert resolves and all(e.info["solver"] == "greedy" for e in resolves)
    for plan in (r.executed.uav, r.executed.ugv):
        ids = [a.ins_id for a in plan]
        assert ids == sorted(set(ids))
    shared = {a.ins_id for a in r.executed.uav} & {a.ins_id for a in r.executed.ugv}
    paired = {a.ins_id for a in r.executed.uav if a.kind in ("takeoff_from_UGV", "land_on_UGV")}
    assert shared == paired
    assert max(a.ins_id for a in r.executed.uav) > 8  # new plans, new ids


def test_inserted_aois_are_served():
    """A2 appears while the UAV flies (planned at the next landing), A3 while it recharges (at once)."""
    inst = roomy_tiny()
    events = [TargetEvent(5.0, (Node("A2", "aoi", 150.0, 40.0),)), TargetEvent(30.0, (Node("A3", "aoi", 20.0, 60.0),))]
    r = simulate(inst, plan_actions(inst, tiny_plan()), seed=0, events=events, resolve=Resolve("greedy",
                                                                                             every_rendezvous=False))
    assert r.outcome == "completed" and {"A2", "A3"} <= set(r.served) and r.inserted == ("A2", "A3")
    kinds = [e.kind for e in r.events]
    assert kinds.count("targets") == 2 and kinds.count("resolve") == 2
    first = next(e for e in r.events if e.kind == "resolve")
    assert first.time_s == pytest.approx(26.0)  # the next landing after A2 appeared
    second = [e for e in r.events if e.kind == "resolve"][1]
    assert second.time_s == pytest.approx(30.0) and second.info["start_s"] == pytest.approx(36.0)


def test_withdrawn_aois_leave_the_accounts():
    inst = roomy_tiny()
    events = [TargetEvent(20.0, removed=("A1", "A0"))]  # A0 is served by then: it stays served
    r = simulate(inst, plan_actions(inst, tiny_plan()), seed=0, events=events)
    assert r.withdrawn == ("A1",) and "A0" in r.served and "A1" not in r.served + r.pending
    assert r.outcome == "completed"


def test_events_are_checked_first():
    inst = roomy_tiny()
    plans = plan_actions(inst, tiny_plan())
    with pytest.raises(ValueError, match=r"events\[0\].add\[0\].*already a node"):
        simulate(inst, plans, seed=0, events=[TargetEvent(1.0, (Node("A0", "aoi", 1, 1),))])
    with pytest.raises(ValueError, match=r"events\[0\].remove\[0\]"):
        simulate(inst, plans, seed=0, events=[TargetEvent(1.0, removed=("R1",))])
    with pytest.raises(ValueError, match=r"events\[0\].add\[0\].*cannot be served"):
        simulate(inst, plans, seed=0, events=[TargetEvent(1.0, (Node("A9", "aoi", 5000, 5000),))])


def test_going_on_from_an_airborne_live_state():
    """Stop the nominal tiny mission at 5 s, write it as a live state, and go on: the same end."""
    inst = tiny_instance()
    plans = plan_actions(inst, tiny_plan())
    full = simulate(inst, plans, seed=0)
    u = np.array([50.0, 120.0]) / 130.0 * 50.0  # 5 s at 10 m/s toward A0
    state = LiveState(inst, Airborne(float(u[0]), float(u[1]), 3000.0 - 500.0, 5.0, 2),
                      UGVState("R0", "N0", 25.0, 3), clock_s=5.0, served=frozenset({"R0"}), next_ins_id=9)
    rest = simulate(state, (plans.uav.after(1), plans.ugv.after(1)), seed=0)
    assert rest.mission_time_s == pytest.approx(full.mission_time_s)
    assert rest.served == full.served
    ends = {(a.vehicle, a.ins_id): a.end_s for a in full.actions}
    for a in rest.actions:
        assert a.end_s == pytest.approx(ends[(a.vehicle, a.ins_id)], abs=1e-9)
    assert rest.sorties[0].executed_s == pytest.approx(26.0)


def test_nothing_planned_yet_is_planned_at_once_when_resolving():
    inst = tiny_instance()
    empty = (ActionPlan("uav", (), "tiny"), ActionPlan("ugv", (), "tiny"))
    r = simulate(inst, empty, seed=0, resolve=FAST)
    assert r.outcome == "completed" and r.events[0].kind == "resolve" and r.events[0].time_s == 0.0
    idle = simulate(inst, empty, seed=0)
    assert idle.outcome == "pending" and idle.mission_time_s == 0.0


def test_a_trigger_of_the_protocol_kinds_only():
    with pytest.raises(ValueError):
        Trigger("bogus", 0.0)
    assert Action  # the primitives are importable from the protocol's module
