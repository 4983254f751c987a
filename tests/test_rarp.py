"""RARP (the paper's Algorithm 1), phase by phase, on hand-built states of a hand-checkable mission.

The mission (every number below can be checked by hand): a straight road at y = 0 with RNPs
R0 (0, 0), R1 (20, 0), R2 (40, 0), R3 (60, 0); AOIs A0 (0, 20), A1 (20, 20), A2 (40, 20),
A3 (60, 40). UAV 1 m/s, E = 100 J, P = P_wait = 1 W (endurance 100 s), alpha = 0.9; UGV 1 m/s;
recharge fixed 10 s. Sortie 1: R0 -> A0 -> A1 -> A2 -> R2 (80 s of flight; the UGV drives
R0 -> R1 -> R2, 40 s); sortie 2: R2 -> A3 -> R3 (about 76 s).
"""

from __future__ import annotations

import math

import pytest

from coroute import UAV, UGV, Agents, Instance, Mission, Node, Plan, Recharge, Road, Sortie, evaluate
from coroute.actions import ALLOW_LAND, EMERGENCY_LAND, LAND, MOVE, RECOVER, TAKEOFF, plan_actions
from coroute.live import Airborne, Grounded, LiveState, UGVState
from coroute.replan.compose import compose
from coroute.replan.rarp import budget_j, rarp, remaining_s
from coroute.replan.sortie import PlanStateError, live_sortie
from coroute.replanner import Trigger, get_replanner


def tiny(alpha: float = 0.9, wait_power_w: float = 1.0) -> Instance:
    road = [Node("R0", "rnp", 0, 0), Node("R1", "rnp", 20, 0), Node("R2", "rnp", 40, 0), Node("R3", "rnp", 60, 0)]
    aois = [Node("A0", "aoi", 0, 20), Node("A1", "aoi", 20, 20), Node("A2", "aoi", 40, 20), Node("A3", "aoi", 60, 40)]
    return Instance(tuple(road + aois), (Road("R0", "R1"), Road("R1", "R2"), Road("R2", "R3")), "R0",
                    UAV(1.0, 100.0, 1.0, wait_power_w, alpha), UGV(1.0), Recharge(10.0), mission=Mission("tiny"))


PLAN = Plan([Sortie("R0", ("A0", "A1", "A2"), "R2"), Sortie("R2", ("A3",), "R3")])


def plans(instance: Instance | None = None):
    """ins_ids: 1 take-off, 2-4 A0-A2, 5-6 UGV R1, R2, 7 landing; 8 take-off, 9 A3, 10 UGV R3, 11 landing."""
    return plan_actions(instance or tiny(), PLAN)


ON_ITS_WAY = UGVState("R1", "R2", 0.0, 6)  # at R1, driving on to R2 (its move ins_id 6)


def at_a0(elapsed: float, ugv: UGVState = ON_ITS_WAY, instance: Instance | None = None):
    """The UAV over A0, flying to A1 (ins_id 3), after ``elapsed`` seconds with P = 1 W (energy 100 - elapsed)."""
    instance = instance or tiny()
    ap = plans(instance)
    return live_sortie(instance, Airborne(0.0, 20.0, 100.0 - elapsed, elapsed, 3), ugv, ap.uav, ap.ugv, elapsed)


# ----------------------------------------------------------------------------- reading the sortie
def test_live_sortie_reads_the_rest_of_the_sortie():
    live = at_a0(25.0)
    assert live.visits == ("A1", "A2")
    assert (live.rendezvous, live.land_id) == ("R2", 7)
    assert live.ugv_route == ("R2",) and live.ugv_route_m == pytest.approx(20.0)
    assert [a.ins_id for a in live.following_uav] == [8, 9, 11]
    assert [a.ins_id for a in live.following_ugv] == [8, 10, 11]


def test_ugv_part_way_counts_along_its_current_route():
    """5 m past R0 toward R1 (executing its move to R1): 15 m to R1, then 20 m to R2."""
    live = at_a0(25.0, UGVState("R0", "R1", 5.0, 5))
    assert live.ugv_route == ("R1", "R2")
    assert live.ugv_route_m == pytest.approx(35.0)


def test_a_plan_without_a_landing_ahead_is_refused():
    instance = tiny()
    ap = plans(instance)
    with pytest.raises(PlanStateError, match="no land_on_UGV ahead"):
        live_sortie(instance, Airborne(0, 20, 75, 25, 3), UGVState("R1"), ap.uav.with_actions(ap.uav.actions[:3]),
                    ap.ugv, 25.0)


# ----------------------------------------------------------------------------- the phases
def test_phase_1_keeps_a_plan_that_fits():
    """60 s of flight left (A0 -> A1 -> A2 -> R2) and T_rem = 90 - 25 = 65 s: keep."""
    d = rarp(at_a0(25.0))
    assert (d.phase, d.rendezvous, d.kept, d.trimmed) == (1, "R2", ("A1", "A2"), ())
    assert d.fly_s == pytest.approx(60.0) and d.drive_s == pytest.approx(20.0)
    assert not d.changed


def test_phase_2_trims_the_longest_feasible_prefix_and_takes_the_rendezvous_the_ugv_reaches_first():
    """T_rem = 55 s. Keeping A1 and A2 needs 60 s (to R2); keeping A1 alone reaches R0, R1 (40 s) and R2
    (48.3 s): the UGV stands at R1, so R1 it is, and A2 is trimmed."""
    d = rarp(at_a0(35.0, UGVState("R1")))
    assert (d.phase, d.alpha, d.rendezvous, d.kept, d.trimmed) == (2, 0.9, "R1", ("A1",), ("A2",))
    assert d.fly_s == pytest.approx(40.0) and d.drive_s == 0.0
    assert d.energy_j <= d.budget_j == pytest.approx(55.0)


def test_phase_2_prefers_a_longer_prefix_to_a_nearer_ugv():
    """Sortie R0 -> A0 -> A1 -> A2 -> R3: from A0, 68.3 s to go, T_rem = 65 s. All the visits still fit if the
    UAV lands at R2 instead (60 s); A1 alone would reach R1, where the UGV already is; RARP keeps the longer
    prefix and moves the rendezvous."""
    instance = tiny()
    ap = plan_actions(instance, Plan([Sortie("R0", ("A0", "A1", "A2"), "R3"), Sortie("R3", ("A3",), "R3")]))
    live = live_sortie(instance, Airborne(0.0, 20.0, 75.0, 25.0, 3), UGVState("R1", "R2", 0.0, 6), ap.uav, ap.ugv,
                       25.0)
    assert live.rendezvous == "R3" and live.ugv_route == ("R2", "R3")
    d = rarp(live)
    assert (d.phase, d.rendezvous, d.kept, d.trimmed) == (2, "R2", ("A1", "A2"), ())
    assert d.fly_s == pytest.approx(60.0) and d.drive_s == pytest.approx(20.0)


def test_phase_2_among_several_rendezvous_takes_the_ugvs_nearest():
    """T_rem = 59 s: A1 alone then R0, R1 (40 s) or R2 (48.3 s) all fit; the UGV stands at R0: R0."""
    d = rarp(at_a0(31.0, UGVState("R0")))
    assert (d.phase, d.kept, d.trimmed, d.rendezvous) == (2, ("A1",), ("A2",), "R0")


def test_phase_3_only_when_no_rnp_is_reachable_under_alpha():
    """T_rem(0.9) = 18 s, T_rem(0.95) = 23 s; the nearest RNP is R0, 20 s away (the UGV 20 s away too)."""
    d = rarp(at_a0(72.0, UGVState("R1")))
    assert (d.phase, d.alpha, d.rendezvous, d.kept, d.trimmed) == (3, 0.95, "R0", (), ("A1", "A2"))
    assert d.fly_s == pytest.approx(20.0) and d.drive_s == pytest.approx(20.0)


def test_phase_4_only_when_both_margins_fail():
    """T_rem(0.95) = 15 s < 20 s: land where it is; R0 is the road node nearest to A0."""
    d = rarp(at_a0(80.0, UGVState("R1")))
    assert (d.phase, d.rendezvous, d.recovery, d.trimmed) == (4, None, "R0", ("A1", "A2"))
    assert d.drive_s == pytest.approx(20.0)


def test_phase_3_is_skipped_when_the_margin_is_already_relaxed():
    d = rarp(at_a0(72.0, UGVState("R1")), alpha=0.95)
    assert d.phase == 2 and d.alpha == 0.95
    assert rarp(at_a0(80.0, UGVState("R1")), alpha=0.95).phase == 4


def test_landed_waiting_costs_nothing():
    """With P_wait = 0 the UAV may land at an RNP the UGV reaches late: only the flight counts."""
    instance = tiny(wait_power_w=0.0)
    d = rarp(at_a0(35.0, UGVState("R3"), instance=instance))  # the UGV is 40-60 m from R0-R2
    assert d.phase == 2 and d.kept == ("A1",)
    assert d.energy_j == pytest.approx(d.fly_s)


# ----------------------------------------------------------------------------- energy and time views
@pytest.mark.parametrize("elapsed", [0.0, 12.5, 25.0, 35.0, 60.0, 72.0, 80.0, 95.0])
@pytest.mark.parametrize("alpha", [0.9, 0.95])
def test_energy_budget_is_the_papers_remaining_time_where_p_wait_is_p(elapsed, alpha):
    live = at_a0(elapsed)
    assert budget_j(live, alpha) / live.instance.uav.power_w == pytest.approx(remaining_s(live, alpha), abs=1e-9)


# ----------------------------------------------------------------------------- writing the answer
def compose_at(live, decision, pending=("A1", "A2", "A3")):
    return compose(live, decision, first_ins_id=20, version=1, mission="tiny", pending=pending)


def test_phase_2_writes_synchronised_plans_with_fresh_ids_and_serves_the_trimmed_target_later():
    live = at_a0(35.0, UGVState("R1"))
    r = compose_at(live, rarp(live))
    uav, ugv = r.uav.actions, r.ugv.actions
    assert [(a.kind, a.node) for a in uav[:2]] == [(MOVE, "A1"), (LAND, "R1")]
    assert [(a.kind, a.node) for a in ugv[:1]] == [(ALLOW_LAND, "R1")]  # the UGV is already there
    assert uav[1].ins_id == ugv[0].ins_id and uav[0].ins_id >= 20
    assert uav[1].end_time_s == pytest.approx(35.0 + 40.0)
    assert (r.phase, r.rendezvous, r.trimmed, r.changed, r.emergency) == (2, "R1", ("A2",), True, False)
    later = [a.node for a in uav[2:] if a.kind == MOVE]
    assert sorted(later) == ["A2", "A3"]  # A2 goes into a later sortie: never dropped
    assert uav[2].kind == TAKEOFF and uav[2].node == "R1"
    assert uav[2].end_time_s == pytest.approx(75.0 + 10.0)  # the fixed 10 s recharge
    ids = [a.ins_id for a in uav] + [a.ins_id for a in ugv]
    assert min(ids) >= 20 and r.uav.version == r.ugv.version == 1


def test_phase_4_lands_where_it_is_and_the_ugv_recovers_it():
    live = at_a0(80.0, UGVState("R1"))
    r = compose_at(live, rarp(live))
    uav, ugv = r.uav.actions, r.ugv.actions
    assert uav[0].kind == EMERGENCY_LAND and (uav[0].x, uav[0].y) == (0.0, 20.0) and uav[0].node is None
    assert [(a.kind, a.node) for a in ugv[:2]] == [(MOVE, "R0"), (RECOVER, "R0")]
    assert ugv[1].ins_id == uav[0].ins_id
    assert ugv[1].end_time_s == pytest.approx(100.0)  # 20 m at 1 m/s from R1
    assert r.emergency and r.phase == 4 and r.rendezvous is None and r.trimmed == ("A1", "A2")
    assert r.info["recovery"] == r.info["recharge_at"] == "R0"
    assert uav[1].kind == TAKEOFF and uav[1].node == "R0" and uav[1].end_time_s == pytest.approx(110.0)
    assert sorted(a.node for a in uav if a.kind == MOVE) == ["A1", "A2", "A3"]


def test_phase_4_at_a_plain_road_node_carries_the_uav_to_the_nearest_rnp():
    """A plain road node N4 (-10, 25), joined to R0, is nearest to A0 (11.2 m): the UGV recovers the UAV there
    and carries it back to R0 (26.9 m), where the next sortie takes off; the 10 s recharge runs on the way."""
    base = tiny()
    instance = base.replace(nodes=base.nodes + (Node("N4", "road", -10, 25),), roads=base.roads + (Road("R0", "N4"),))
    ap = plans(instance)
    live = live_sortie(instance, Airborne(0.0, 20.0, 20.0, 80.0, 3), UGVState("R1"), ap.uav, ap.ugv, 80.0)
    d = rarp(live)
    assert (d.phase, d.recovery) == (4, "N4")
    r = compose_at(live, d)
    leg = math.hypot(10, 25)
    assert [(a.kind, a.node) for a in r.ugv.actions[:4]] == [(MOVE, "R0"), (MOVE, "N4"), (RECOVER, "N4"),
                                                              (MOVE, "R0")]
    assert r.ugv.actions[2].end_time_s == pytest.approx(80.0 + 20.0 + leg)
    assert r.ugv.actions[3].end_time_s == pytest.approx(80.0 + 20.0 + 2 * leg)
    takeoff = next(a for a in r.uav.actions if a.kind == TAKEOFF)
    assert takeoff.node == "R0" and takeoff.end_time_s == pytest.approx(80.0 + 20.0 + 2 * leg)
    assert r.info["recharge_at"] == "R0"


def test_end_times_follow_the_clock_and_the_nominal_speeds():
    """The UGV, 5 m past R0 on its way to R1, turns back: R0 (5 s) is the rendezvous it reaches first."""
    live = at_a0(35.0, UGVState("R0", "R1", 5.0, 5))
    d = rarp(live)
    assert (d.rendezvous, d.kept) == ("R0", ("A1",)) and d.drive_s == pytest.approx(5.0)
    r = compose_at(live, d)
    moves = [a for a in r.ugv.actions if a.kind == MOVE]
    assert moves[0].node == "R0" and moves[0].end_time_s == pytest.approx(35.0 + 5.0)
    a1, land = r.uav.actions[:2]
    assert a1.end_time_s == pytest.approx(35.0 + 20.0)
    assert land.kind == LAND and land.end_time_s == pytest.approx(35.0 + 20.0 + math.hypot(20, 20))


# ----------------------------------------------------------------------------- the registered replanner
def live_state(elapsed: float, ugv: UGVState, *, served=("A0",)) -> LiveState:
    return LiveState(tiny(), Airborne(0.0, 20.0, 100.0 - elapsed, elapsed, 3), ugv, clock_s=elapsed,
                     served=frozenset(served), next_ins_id=12)


def test_rarp_is_registered_and_answers_through_the_protocol():
    replanner = get_replanner("rarp")
    assert replanner.name == "rarp"
    ap = plans()
    kept = replanner.replan(live_state(25.0, ON_ITS_WAY), ap.uav, ap.ugv, Trigger("late", 25.0, "uav", 2, 3.0))
    assert (kept.changed, kept.phase) == (False, 1) and kept.uav is ap.uav and kept.ugv is ap.ugv
    r = replanner.replan(live_state(35.0, UGVState("R1")), ap.uav, ap.ugv, Trigger("late", 35.0, "uav", 2, 8.0))
    assert (r.changed, r.phase, r.rendezvous, r.trimmed) == (True, 2, "R1", ("A2",))
    assert min(a.ins_id for a in r.uav.actions + r.ugv.actions) == 12  # the state's next_ins_id
    assert r.uav.version == r.ugv.version == 1
    served_later = {a.node for a in r.uav.actions if a.kind == MOVE}
    assert served_later == {"A1", "A2", "A3"}  # every pending target, A0 was served


def test_rarp_leaves_a_docked_or_grounded_uav_alone():
    ap = plans()
    replanner = get_replanner("rarp")
    docked = LiveState.at_start(tiny())
    assert not replanner.replan(docked, ap.uav, ap.ugv, Trigger("landed", 0.0)).changed
    grounded = LiveState(tiny(), Grounded(0.0, 20.0, 10.0, 20), UGVState("R1"), clock_s=90.0, next_ins_id=21)
    assert not replanner.replan(grounded, ap.uav, ap.ugv, Trigger("late", 90.0)).changed


@pytest.mark.parametrize("params", [{"alpha": 0.0}, {"alpha": 1.5}, {"relaxed_alpha": -1}])
def test_rarp_rejects_bad_margins(params):
    with pytest.raises(ValueError, match="alpha"):
        get_replanner("rarp", **params)


# ----------------------------------------------------------------------------- the splice
def test_splice_re_anchors_and_re_inserts_by_hand():
    """After landing at R1 with A2 trimmed: R1 -> A3 -> R3 flies 96.6 s (over 90), so a hop R1 -> R2 brings
    both vehicles to where sortie 2 started; A2 is cheapest in R2 -> A2 -> A3 -> R3 (88.3 s, +3.6 s)."""
    from coroute.replan.splice import continuable, splice

    instance = tiny()
    later, unservable = splice(instance, "R1", (Sortie("R2", ("A3",), "R3", ("R2", "R3")),), {"A2", "A3"})
    assert unservable == ()
    assert [(s.start, s.visits, s.end) for s in later] == [("R1", (), "R2"), ("R2", ("A2", "A3"), "R3")]
    assert evaluate(instance.replace(agents=Agents("R1", "R1"), served=("A0", "A1")), later).feasible
    assert continuable(instance, "R2") == {"R0", "R1", "R2", "R3"}


def test_splice_appends_a_sortie_for_a_target_no_later_sortie_takes():
    from coroute.replan.splice import splice

    later, unservable = splice(tiny(), "R0", (), {"A1"})
    assert unservable == () and [(s.start, s.visits) for s in later] == [("R0", ("A1",))]
