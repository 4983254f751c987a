"""The ``maini`` solver: Maini et al.'s hierarchical pipeline, stage by stage and end to end.

The hand-made line instance (planar, metres; UAV 1 m/s, P = 1 W, E = 100 J, so a round
trip reaches 50 m from its stop; UGV 1 m/s; recharge free)::

                 A0 (60, 45)       A1 (95, 30)
    D (0,0) ------ R1 (60,0) ------ R2 (120,0)

A0 is 45 m from R1 and 75 m from D and R2: only R1 reaches it. A1 is 46.1 m from R1
and 39.1 m from R2: both reach it. The minimum cover is {D, R1} (two stops); giving each
target its nearest stop would take {D, R1, R2}.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import sys
from itertools import pairwise

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import coroute
from coroute import UAV, UGV, Instance, InstanceError, Node, Plan, Recharge, Road, Sortie, evaluate
from coroute.evaluate import ViolationKind
from coroute.solver import SolverParameterError
from coroute_solvers.common import Fallback, hop_component, one_target_per_sortie
from coroute_solvers.maini import pipeline as maini_pipeline
from coroute_solvers.maini import solve
from coroute_solvers.maini.cover import CoverOption, greedy_cover, minimum_cover, refuel_stops
from coroute_solvers.maini.ugv_route import _held_karp, _nearest_neighbour_2opt
from tests.strategies import instances, random_instance

SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def line_instance(**changes) -> Instance:
    nodes = (Node("D", "rnp", 0, 0), Node("R1", "rnp", 60, 0), Node("R2", "rnp", 120, 0),
             Node("A0", "aoi", 60, 45), Node("A1", "aoi", 95, 30))
    roads = (Road("D", "R1"), Road("R1", "R2"))
    fields = dict(nodes=nodes, roads=roads, depot="D", uav=UAV(speed_mps=1, battery_j=100, power_w=1),
                  ugv=UGV(speed_mps=1), recharge=Recharge(fixed_s=0, rate_w=math.inf))
    fields.update(changes)
    return Instance(**fields)


@st.composite
def tight_instances(draw) -> Instance:
    """Random instances whose battery is cut so that several refuelling stops are needed."""
    base_kwargs = dict(seed=draw(st.integers(0, 2**31 - 1)), n_aoi=draw(st.integers(1, 8)),
                       n_rnp=draw(st.integers(2, 6)), n_road=draw(st.integers(0, 3)),
                       rnp_targets=draw(st.booleans()), hover=draw(st.booleans()),
                       rate_w=draw(st.sampled_from([math.inf, 50.0])), fixed_s=draw(st.sampled_from([0.0, 10.0])),
                       start_energy=draw(st.sampled_from([None, 0.6])))
    scale = draw(st.sampled_from([0.6, 0.45, 0.35]))
    try:
        base = random_instance(**base_kwargs)
        return base.replace(uav=dataclasses.replace(base.uav, battery_j=base.uav.battery_j * scale))
    except InstanceError:
        assume(False)


def assert_feasible_and_covering(instance: Instance, result) -> None:
    assert result.feasible, result.evaluation.violations if result.evaluation else result.info
    assert result.evaluation.uncovered == ()
    assert result.objective_s == pytest.approx(evaluate(instance, result.plan).mission_time_s)


# ------------------------------------------------------------------ stage 1: the set cover
def test_cover_of_the_line_instance_is_the_minimum():
    instance = line_instance()
    cover = refuel_stops(instance)
    assert instance.ids(cover.stops) == ("D", "R1")
    assert cover.optimal and cover.method == "cp-sat"


def test_minimum_cover_beats_greedy_on_the_classic_counterexample():
    # Targets 1..6; stop 1 reaches {1,2,3,4}, stop 2 {1,3,5}, stop 3 {2,4,6}; stop 0 is forced.
    reach = {1: (1, 2), 2: (1, 3), 3: (1, 2), 4: (1, 3), 5: (2,), 6: (3,)}
    options = {t: [CoverOption((r,), 10) for r in stops] for t, stops in reach.items()}
    best = minimum_cover([0, 1, 2, 3], options, 0)
    assert set(best.stops) == {0, 2, 3} and best.optimal
    assert set(greedy_cover([0, 1, 2, 3], options, 0).stops) == {0, 1, 2, 3}


def _reaches(instance: Instance, stop: int, target: int) -> bool:
    """The evaluator's verdict on the round trip stop -> target -> stop (energy only)."""
    a, t = instance.nodes[stop].id, instance.nodes[target].id
    if a == t:
        return True
    sortie = Sortie(a, (t,), a)
    return not any(v.kind is ViolationKind.ENERGY and v.sortie == 1
                   for v in evaluate(instance.replace(depot=a, agents=None), Plan((sortie,))).violations)


@SETTINGS
@given(tight_instances())
def test_cover_size_matches_brute_force(instance):
    candidates = hop_component(instance)
    cover = refuel_stops(instance)
    targets = [t for t in instance.target_indices if t != instance.depot_index]
    reach = {t: {r for r in candidates if _reaches(instance, r, t)} for t in targets}
    assume(all(reach.values()))
    others = [r for r in candidates if r != instance.depot_index]
    minimum = next(
        size for size in range(len(others) + 1)
        for extra in itertools.combinations(others, size)
        if all(reach[t] & {instance.depot_index, *extra} for t in targets)
    )
    assert len(cover.stops) == 1 + minimum
    assert cover.stops[0] == instance.depot_index
    assert all(reach[t] & set(cover.stops) for t in targets)


# ------------------------------------------------------------------ stage 2: the UGV's order
@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10_000), st.integers(1, 7))
def test_held_karp_finds_the_shortest_open_path(seed, n):
    instance = random_instance(seed % 50, n_aoi=0, n_rnp=8, n_road=2, rnp_targets=False)
    stops = list(instance.rnp_indices)[:n]
    drive = instance.drive_m.tolist()

    def length(order):
        return sum(drive[a][b] for a, b in pairwise(order))

    exact = _held_karp(stops, drive)
    brute = min(length([stops[0], *p]) for p in itertools.permutations(stops[1:]))
    assert exact[0] == stops[0] and sorted(exact) == sorted(stops)
    assert length(exact) == pytest.approx(brute)
    heuristic = _nearest_neighbour_2opt(stops, drive)
    assert heuristic[0] == stops[0] and sorted(heuristic) == sorted(stops)
    assert length(heuristic) >= length(exact) - 1e-6


# ------------------------------------------------------------------ end to end
def test_line_instance_plan_by_hand():
    # Stops D, R1. From D the UAV flies to R1 while the UGV drives there (60 s), then one
    # round trip R1 -> A0 -> A1 -> R1 (45 + 38.08 + 46.10 = 129.2 m) is over 100 J, and so
    # is A1 on the way (D -> A1 -> R1 = 99.62 + 46.10 m): two round trips, 90 m and 92.2 m.
    instance = line_instance()
    result = solve(instance)
    assert_feasible_and_covering(instance, result)
    assert result.info["stops"] == ["D", "R1"] and result.info["fallback"] is None
    assert [(s.start, s.end) for s in result.plan] == [("D", "R1"), ("R1", "R1"), ("R1", "R1")]
    assert result.objective_s == pytest.approx(60 + 90 + 2 * math.hypot(35, 30))


@SETTINGS
@given(instances())
def test_feasible_and_covering_on_random_instances(instance):
    assert_feasible_and_covering(instance, solve(instance, seed=1))


@SETTINGS
@given(tight_instances())
def test_feasible_on_tight_instances_and_sorties_follow_the_stops(instance):
    result = solve(instance)
    assert_feasible_and_covering(instance, result)
    if result.info["fallback"] is None:
        stops = result.info["ugv_stops"]
        assert result.plan.sorties[0].start == instance.depot
        # Each sortie stays at a stop or joins it to the next one in the UGV's sequence.
        position = 0
        for sortie in result.plan:
            assert sortie.start == stops[position]
            if sortie.end != sortie.start:
                position += 1
                assert sortie.end == stops[position]


def test_same_seed_same_plan():
    instance = random_instance(3, n_aoi=10, n_rnp=5, n_road=3)
    instance = instance.replace(uav=dataclasses.replace(instance.uav, battery_j=instance.uav.battery_j * 0.4))
    assert solve(instance, seed=7).plan == solve(instance, seed=7).plan
    stop = coroute.IterationLimit(40)
    first, again = solve(instance, seed=3, stop=stop), solve(instance, seed=3, stop=stop)
    assert first.plan == again.plan and first.info["improve_iterations"] == 40 == again.info["improve_iterations"]


@SETTINGS
@given(tight_instances())
def test_local_search_never_worsens_the_constructed_plan(instance):
    constructive = solve(instance, improve=False)
    improved = solve(instance)
    assume(improved.info["fallback"] is None)
    assert_feasible_and_covering(instance, improved)
    assert improved.objective_s <= constructive.objective_s * (1 + 1e-9)
    assert constructive.objective_s == pytest.approx(improved.info["constructed_s"])
    objectives = [p.objective_s for p in improved.trace]
    assert objectives == sorted(objectives, reverse=True)
    assert objectives[-1] == pytest.approx(improved.objective_s)


def test_registered_under_its_name():
    instance = line_instance()
    result = coroute.solve(instance, "maini")
    assert result.solver == "maini" and result.feasible


def test_unknown_parameter_is_rejected():
    with pytest.raises(SolverParameterError, match="'colour' is not a parameter"):
        solve(line_instance(), colour="red")


# ------------------------------------------------------------------ fallback
def _broken_stage(*args, **kwargs):
    raise RuntimeError("stage broken on purpose")


def test_failing_stage_falls_back_to_a_feasible_plan(monkeypatch):
    instance = random_instance(5, n_aoi=8, n_rnp=4, n_road=2)
    monkeypatch.setattr(maini_pipeline, "uav_route", _broken_stage)
    result = solve(instance)
    assert_feasible_and_covering(instance, result)
    assert result.info["fallback"].stage == "uav_route"
    assert "stage broken on purpose" in result.info["fallback"].reason
    assert result.info["fallback"].used in ("greedy", "one_target_per_sortie")


def test_without_greedy_the_one_per_sortie_plan_is_used(monkeypatch):
    instance = line_instance()
    monkeypatch.setattr(maini_pipeline, "refuel_stops", _broken_stage)
    monkeypatch.setitem(sys.modules, "coroute_solvers.greedy", None)  # import fails: the plugin is absent
    result = solve(instance)
    assert_feasible_and_covering(instance, result)
    assert result.info["fallback"] == Fallback("cover", "RuntimeError: stage broken on purpose",
                                               "one_target_per_sortie")


def test_rnp_that_only_the_ugv_can_reach_falls_back_and_is_covered():
    # R3 lies 280 m down the road from R2: no sortie reaches it (range 100 m), but the UGV
    # can drive there and back while the UAV waits landed. The pipeline plans no UGV
    # detours, so stage 3 fails and the fallback serves R3.
    base = line_instance()
    instance = line_instance(nodes=(*base.nodes, Node("R3", "rnp", 400, 0)),
                             roads=(*base.roads, Road("R2", "R3")), rnp_targets=True)
    assert refuel_stops(instance).unreachable == (instance.index["R3"],)
    result = solve(instance)
    assert_feasible_and_covering(instance, result)
    assert result.info["fallback"].stage == "uav_route"
    assert "R3" in result.info["fallback"].reason


@SETTINGS
@given(st.one_of(instances(), tight_instances()))
def test_one_target_per_sortie_is_feasible(instance):
    plan = one_target_per_sortie(instance)
    evaluation = evaluate(instance, plan)
    assert evaluation.feasible, evaluation.violations
    assert all(len(s.visits) <= 1 for s in plan)
