"""Property: whatever the live state, what RARP returns is energy-feasible under its own alpha, or is
the emergency landing; the later sorties stay feasible and every pending target stays planned."""

from __future__ import annotations

import math

from hypothesis import assume, given, settings
from hypothesis import strategies as st

from coroute import Agents, Plan, evaluate
from coroute.actions import ALLOW_LAND, EMERGENCY_LAND, LAND, MOVE, RECOVER, TAKEOFF, plan_actions
from coroute.evaluate import ENERGY_TOLERANCE, ViolationKind
from coroute.live import Airborne, UGVState, road_length_m
from coroute.replan.compose import compose
from coroute.replan.rarp import budget_j, rarp
from coroute.replan.sortie import live_sortie, sorties_of
from coroute.solver import solve
from coroute.tables import SortieRule, sortie_energy
from tests.strategies import instances


@st.composite
def live_points(draw):
    """A random instance, its greedy plan, and a random moment of a random sortie with random energy."""
    instance = draw(instances(max_aoi=5, max_rnp=4, max_road=3))
    plan = solve(instance, "greedy", seed=0).plan
    assume(plan is not None and len(plan) > 0)
    ap = plan_actions(instance, plan)
    k = draw(st.integers(0, len(plan) - 1))
    sortie = ap.evaluation.sorties[k]
    takeoffs = [i for i, a in enumerate(ap.uav.actions) if a.kind == TAKEOFF]
    uav_rest = ap.uav.actions[takeoffs[k] + 1:]
    path = [instance.node(n) for n in (sortie.start, *sortie.visits, sortie.end)]
    j = draw(st.integers(0, len(path) - 2))
    f = draw(st.floats(0.0, 1.0, exclude_max=True))
    x, y = path[j].x + f * (path[j + 1].x - path[j].x), path[j].y + f * (path[j + 1].y - path[j].y)
    energy = draw(st.one_of(st.floats(0.0, 1.0), st.floats(0.1, 0.4))) * instance.uav.battery_j
    elapsed = draw(st.floats(0.0, 2 * instance.uav.endurance_s))
    uav = Airborne(x, y, energy, elapsed, uav_rest[j].ins_id)

    allows = [i for i, a in enumerate(ap.ugv.actions) if a.kind == "allow_takeoff_from_UGV"]
    ugv_rest = ap.ugv.actions[allows[k] + 1:]
    route = sortie.route
    m = draw(st.integers(0, len(route) - 1))
    if m < len(route) - 1 and draw(st.booleans()):
        length = road_length_m(instance, route[m], route[m + 1])
        ugv = UGVState(route[m], route[m + 1], draw(st.floats(0.0, length, exclude_max=True)), ugv_rest[m].ins_id)
    else:
        ugv = UGVState(route[m], None, 0.0, ugv_rest[m].ins_id)
    earlier = {v for s in plan.sorties[:k] for v in s.visits} | set(sortie.visits[:j])
    pending = {instance.nodes[i].id for i in instance.target_indices} - earlier
    return instance, ap, uav, ugv, pending


def _drive_m(instance, ugv: UGVState, nodes) -> float:
    """Road metres from the UGV through ``nodes`` (each next one adjacent or joined by a shortest path)."""
    if not nodes:
        return 0.0
    index, drive = instance.index, instance.drive_m
    if ugv.at_node:
        metres = float(drive[index[ugv.node], index[nodes[0]]])
    else:
        assert nodes[0] in (ugv.node, ugv.toward)
        length = road_length_m(instance, ugv.node, ugv.toward)
        metres = ugv.offset_m if nodes[0] == ugv.node else length - ugv.offset_m
    return metres + sum(float(drive[index[a], index[b]]) for a, b in zip(nodes, nodes[1:]))


@settings(max_examples=150, deadline=None)
@given(live_points())
def test_rarp_answers_are_feasible_under_their_alpha_or_an_emergency_landing(point):
    instance, ap, uav, ugv, pending = point
    live = live_sortie(instance, uav, ugv, ap.uav, ap.ugv, 100.0)
    d = rarp(live)
    tolerance = ENERGY_TOLERANCE * instance.uav.battery_j
    if d.phase == 1:
        assert d.energy_j <= budget_j(live, d.alpha) + tolerance
        return
    r = compose(live, d, first_ins_id=ap.next_ins_id, version=1, mission=instance.name, pending=pending)
    uav_actions, ugv_actions = list(r.uav.actions), list(r.ugv.actions)
    if d.phase == 4:
        assert r.emergency and uav_actions[0].kind == EMERGENCY_LAND
        recover = next(k for k, a in enumerate(ugv_actions) if a.kind == RECOVER)
        assert ugv_actions[recover].ins_id == uav_actions[0].ins_id and ugv_actions[recover].node == d.recovery
        first_later_uav = 1
        first_later_ugv = next((k for k, a in enumerate(ugv_actions) if k > recover and a.kind != MOVE),
                               len(ugv_actions))
    else:
        assert d.alpha == (instance.uav.safety_factor if d.phase == 2 else 0.95)
        land = next(k for k, a in enumerate(uav_actions) if a.kind == LAND)
        allow = next(k for k, a in enumerate(ugv_actions) if a.kind == ALLOW_LAND)
        assert uav_actions[land].ins_id == ugv_actions[allow].ins_id
        rendezvous = uav_actions[land].node
        assert rendezvous == ugv_actions[allow].node == d.rendezvous
        assert instance.node(rendezvous).kind == "rnp"
        points = [(uav.x, uav.y)] + [(a.x, a.y) for a in uav_actions[:land + 1]]
        fly = sum(math.dist(p, q) for p, q in zip(points, points[1:])) / instance.uav.speed_mps
        moves = [a.node for a in ugv_actions[:allow]]
        assert all(a.kind == MOVE for a in ugv_actions[:allow])
        assert (moves[-1] if moves else ugv.node) == rendezvous
        drive = _drive_m(instance, ugv, moves) / instance.ugv.speed_mps
        energy = sortie_energy(SortieRule.of(instance), fly, drive)
        assert energy <= budget_j(live, d.alpha) + 1e-6 * instance.uav.battery_j
        first_later_uav, first_later_ugv = land + 1, allow + 1
    # The later sorties: feasible, and with the sortie in flight they plan every pending target.
    later = sorties_of(uav_actions[first_later_uav:], ugv_actions[first_later_ugv:])
    if later:
        anchored = instance.replace(agents=Agents(later[0].start, later[0].start))
        ev = evaluate(anchored, Plan(later))
        assert not [v for v in ev.violations if v.kind != ViolationKind.UNCOVERED]
        served_later = {anchored.nodes[i].id for i in anchored.target_indices} - set(ev.uncovered)
    else:
        served_later = set()
    now = {a.node for a in uav_actions[:first_later_uav] if a.kind == MOVE}
    if instance.rnp_targets:
        now |= {a.node for a in ugv_actions[:first_later_ugv] if a.node and instance.node(a.node).kind == "rnp"}
    left = pending - now - served_later - set(r.info["unservable"])
    assert not left
    assert set(r.trimmed) <= pending
