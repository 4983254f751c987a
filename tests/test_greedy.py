"""The ``greedy`` solver: always feasible, deterministic, and the plan it builds on tiny instances.

Tiny instances share the UAV of ``tests/test_evaluate.py``: 10 m/s, P = 100 W,
E = 20 000 J (200 s, 2 000 m of flight), recharge 50 W; UGV 5 m/s.
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from strategies import hard_corner_instance, instances, random_instance

import coroute
from coroute import UAV, UGV, Agents, Instance, InstanceError, Node, Plan, Recharge, Road, Sortie, Status, evaluate
from coroute.solver import SolverParameterError
from coroute_solvers.greedy import solve

SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def assert_feasible(instance, result):
    assert result.feasible, result.evaluation.violations
    assert result.status == Status.FEASIBLE and result.evaluation.uncovered == ()
    assert result.objective_s == evaluate(instance, result.plan).mission_time_s


@SETTINGS
@given(instances(max_aoi=8, max_rnp=5, max_road=3))
def test_greedy_is_feasible_and_covers_every_target(instance):
    assert_feasible(instance, solve(instance))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**31 - 1), n_aoi=st.integers(0, 6), n_rnp=st.integers(1, 5),
       start=st.sampled_from([0.0, 0.05, 0.3]), wait_factor=st.sampled_from([0.0, 1.0, 3.0]),
       rnp_targets=st.booleans())
def test_greedy_is_feasible_on_hard_corners(seed, n_aoi, n_rnp, start, wait_factor, rnp_targets):
    # Starts below the reserve, and a wait dearer than cruise (P_wait > P) where a sortie
    # may end at an RNP that empty hops cannot leave.
    try:
        instance = hard_corner_instance(seed, n_aoi, n_rnp, start, wait_factor, rnp_targets)
    except InstanceError:
        assume(False)
    assert_feasible(instance, solve(instance))


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances(max_aoi=8))
def test_greedy_is_deterministic(instance):
    first = solve(instance, seed=0)
    assert solve(instance, seed=0).plan == first.plan
    assert solve(instance, seed=12345).plan == first.plan  # the seed is unused


def test_registered_under_its_name():
    instance = random_instance(3, n_aoi=5)
    result = coroute.solve(instance, "greedy")
    assert result.solver == "greedy" and result.feasible
    assert result.plan == solve(instance).plan.expanded(instance)


def test_unknown_parameter_is_refused():
    with pytest.raises(SolverParameterError, match="colour"):
        solve(random_instance(3), colour="red")


# ------------------------------------------------------------------ hand-checked plans
UAV_LANDED = UAV(speed_mps=10, battery_j=20_000, power_w=100)


def anchor(**changes) -> Instance:
    """R0 (0,0) -- N1 (300,0) -- R2 (600,0), N1 -- R3 (300,-400); AOI A0 (300, 400); depot R0."""
    nodes = (Node("R0", "rnp", 0, 0), Node("N1", "road", 300, 0), Node("R2", "rnp", 600, 0),
             Node("R3", "rnp", 300, -400), Node("A0", "aoi", 300, 400))
    fields = dict(nodes=nodes, roads=(Road("R0", "N1"), Road("N1", "R2"), Road("N1", "R3")), depot="R0",
                  uav=UAV_LANDED, ugv=UGV(5), recharge=Recharge(0, 50))
    fields.update(changes)
    return Instance(**fields)


def test_one_aoi_out_and_back():
    # Only A0 (500 m away, 50 s). Ends: R0 costs max(100, 0) + 10 000 / 50 = 300 s,
    # R2 max(100, 120) + 200 = 320 s, R3 (A0-R3 800 m) max(130, 140) + 13 000 / 50 = 400 s.
    result = solve(anchor())
    assert result.plan == Plan((Sortie("R0", ("A0",), "R0"),))
    assert result.objective_s == pytest.approx(300.0)


def test_rnp_targets_nearest_first_ties_to_the_lower_index():
    # From R0: R3 and A0 both 500 m (50 s), R2 600 m: R3 first (index 3 < 4). From R3: R2 500 m
    # (50 s) before A0 (800 m). From R2: A0 (500 m); then back to R0 is 2 000 m in all: exactly the
    # 20 000 J battery. Closing at R0 costs 200 + 400 = 600 s, at R2 max(200, 120) + 400 = 600 s
    # too (the lower index wins), at R3 the flight is too long.
    result = solve(anchor(rnp_targets=True))
    assert result.plan == Plan((Sortie("R0", ("R3", "R2", "A0"), "R0"),))
    assert result.objective_s == pytest.approx(600.0)


def test_rnp_beyond_flight_range_is_covered_by_the_ugv():
    # R9 is 3 000 m down the road: too far to fly (30 000 J), but a landed UAV waits for free
    # while the UGV fetches it: R0 -> R9 -> R0 drives 6 000 m / 5 = 1 200 s on 0 J.
    nodes = (Node("R0", "rnp", 0, 0), Node("R9", "rnp", 3000, 0))
    inst = Instance(nodes, (Road("R0", "R9"),), "R0", UAV_LANDED, UGV(5), Recharge(0, 50), rnp_targets=True)
    result = solve(inst)
    assert result.plan == Plan((Sortie("R0", (), "R0", ("R0", "R9", "R0")),))
    assert result.objective_s == pytest.approx(1200.0)


def test_repositions_when_nothing_is_servable_from_here():
    # A0 is 2 400 m from R0 but 900 m from R1: hop R0 -> R1 (fly 150 s, drive 300 s,
    # 15 000 J landed, 300 + 300 s), then R1 -> A0 -> R1 (180 s, 18 000 J, 180 + 360 s).
    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 1500, 0), Node("A0", "aoi", 2400, 0))
    inst = Instance(nodes, (Road("R0", "R1"),), "R0", UAV_LANDED, UGV(5), Recharge(0, 50))
    result = solve(inst)
    assert result.plan == Plan((Sortie("R0", (), "R1"), Sortie("R1", ("A0",), "R1")))
    assert result.objective_s == pytest.approx(600.0 + 540.0)


def test_start_below_the_reserve_recharges_first():
    # 1 000 J docked, alpha = 0.9 (2 000 J reserve): nothing can be flown, so recharge in place
    # ((20 000 - 1 000) / 50 = 380 s), then R0 -> A0 -> R0 (100 + 200 s).
    inst = anchor(uav=UAV(10, 20_000, 100, safety_factor=0.9), agents=Agents("R0", "R0", uav_energy_j=1_000))
    result = solve(inst)
    assert result.plan == Plan((Sortie("R0"), Sortie("R0", ("A0",), "R0")))
    assert result.objective_s == pytest.approx(380.0 + 300.0)


def test_nothing_to_cover_gives_the_empty_plan():
    nodes = (Node("R0", "rnp", 0, 0), Node("N1", "road", 10, 0))
    inst = Instance(nodes, (Road("R0", "N1"),), "R0", UAV_LANDED, UGV(5), rnp_targets=True)
    result = solve(inst)
    assert result.plan == Plan(()) and result.feasible and result.objective_s == 0.0


def test_stuck_outside_the_hop_component_flies_the_last_sortie_back():
    # Waiting costs 8x cruise, so no empty hop leaves the depot R1 (its hop component is {R1}).
    # The first sortie ends at R2, where nothing more fits and no hop leaves either: the greedy
    # flies that sortie back to R1 (the same energy, reversed) and goes on from there.
    nodes = (Node("R0", "rnp", 593, 539), Node("R1", "rnp", 486, 313), Node("R2", "rnp", 821, 168),
             Node("R3", "rnp", 151, 639), Node("N4", "road", 20, 442), Node("R5", "rnp", 789, 907),
             Node("A0", "aoi", 531, 687), Node("A1", "aoi", 86, 704))
    roads = (Road("R0", "R1"), Road("R1", "R2"), Road("R2", "R3"), Road("R1", "N4"), Road("N4", "R5"))
    inst = Instance(nodes, roads, "R1", UAV(20, 6250, 100, wait_power_w=800, safety_factor=0.9), UGV(8),
                    Recharge(0, 50), rnp_targets=True)
    result = solve(inst)
    assert_feasible(inst, result)
    first, back = result.plan.sorties[:2]
    assert (first.start, first.end) == ("R1", "R2")
    assert back == Sortie("R2", tuple(reversed(first.visits)), "R1")


def test_guard_stops_a_sortie_before_a_target_better_served_alone():
    # R0 (0,0) depot, R1 (1000, 0) down the road (200 s drive); A0 (0, 300) and A1 (1000, 300).
    # Sortie 1 takes A0 (30 s); adding A1 (100 s further) leaves only R1 to close at:
    # cost max(160, 200) + 16 000 / 50 = 520 s, against 60 + 6 000 / 50 = 180 s now: +340 s,
    # more than A1 alone from R1 (out and back 60 s: 60 + 120 = 180 s). So close: at R0
    # (180 + 2 * |R0 A1| / 10 = 388.8 look-ahead score) rather than at R1 (468.8 + 2 * 30).
    # Sortie 2: R0 -> A1 -> R1, flying (|R0 A1| + 300) / 10 s, driving 200 s.
    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 1000, 0), Node("A0", "aoi", 0, 300),
             Node("A1", "aoi", 1000, 300))
    inst = Instance(nodes, (Road("R0", "R1"),), "R0", UAV_LANDED, UGV(5), Recharge(0, 50))
    result = solve(inst)
    assert result.plan == Plan((Sortie("R0", ("A0",), "R0"), Sortie("R0", ("A1",), "R1")))
    fly_2 = (1_090_000 ** 0.5 + 300) / 10  # |R0 A1| = sqrt(1000^2 + 300^2)
    assert result.objective_s == pytest.approx(180.0 + 200.0 + 100 * fly_2 / 50)


@pytest.mark.parametrize("family", ["paper-U15G5", "paper-U45G15", "field", "rarp", "uniform-tree", "uniform-grid"])
def test_greedy_is_feasible_on_the_generated_families(family):
    from coroute import generate

    for seed in range(2):
        if family.startswith("paper"):
            instance = generate.paper(family.split("-")[1], seed)
        elif family == "field":
            instance = generate.field(seed)
        elif family == "rarp":
            instance = generate.rarp(seed)
        else:
            instance = generate.uniform(seed=seed, road=family.split("-")[1])
        assert_feasible(instance, solve(instance))
