"""The ``toursplit`` solver: the split DP is optimal for its tour, the search is feasible and repeatable.

Tiny instances share the UAV of ``tests/test_evaluate.py``: 10 m/s, P = 100 W,
E = 20 000 J (200 s, 2 000 m of flight); UGV 5 m/s.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from exact_bruteforce import brute_force
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from strategies import hard_corner_instance, instances, live_instances, random_instance

from coroute import UAV, UGV, Instance, InstanceError, Node, Plan, Recharge, Road, Sortie, Status, evaluate
from coroute.evaluate import quick_mission_time
from coroute.generate import paper
from coroute.solver import AnyOf, IterationLimit, NoImprovement, TimeLimit
from coroute_solvers.greedy import solve as greedy
from coroute_solvers.toursplit import default_stop, solve
from coroute_solvers.toursplit.data import INF, SplitData
from coroute_solvers.toursplit.polish import polish
from coroute_solvers.toursplit.split import first_difference, rows_of, sorties_of, split, split_table_of, tour_cost

SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
UAV_LANDED = UAV(speed_mps=10, battery_j=20_000, power_w=100, wait_power_w=0)


def assert_feasible(instance, result):
    assert result.feasible, result.evaluation.violations
    assert result.evaluation.uncovered == ()
    assert result.objective_s == evaluate(instance, result.plan).mission_time_s


# ---------------------------------------------------------------- the split against brute-force cutting
def plan_of(instance: Instance, sorties) -> Plan:
    """A plan from ``(start, visits, end, waypoints)`` node indices."""
    ids = instance.ids
    return Plan(tuple(Sortie(ids([a])[0], ids(v), ids([e])[0], ids(w)) for a, v, e, w in sorties))


def brute_force_cuts(instance: Instance, data: SplitData, tour, max_empty: int = 2, detours: bool = True) -> float:
    """Least mission time over every way to cut ``tour`` into consecutive blocks, one sortie each.

    Every block (possibly empty: a repositioning flight, at most ``max_empty`` of them) gets
    every pair of RNP ends and every UGV route the split may choose: the shortest path, or
    (``detours``) a detour through one of the block's RNP targets off that path. The UAV
    flies the block's targets in order except the RNPs that the UGV route covers. Scored
    by the evaluator's fast path.
    """
    rnps = list(range(len(data.rnps)))
    n, best = len(tour), math.inf

    def extend(pos, here, empty, sorties):
        nonlocal best
        if pos == n:
            best = min(best, quick_mission_time(instance, sorties)) if sorties or n == 0 else best
            if n == 0:
                best = 0.0
            return
        if len(sorties) > n + max_empty:
            return
        on = data.on_path
        for size in range(0 if empty < max_empty else 1, n - pos + 1):
            for s in rnps:
                block = tour[pos:pos + size]
                a, b = int(data.rnps[here]), int(data.rnps[s])
                visits = tuple(int(data.targets[t]) for t in block if not on[here, s, t])
                options = [(a, visits, b, ())]
                for w in (data.target_rnp[t] for t in block if detours and data.is_rnp[t] and not on[here, s, t]):
                    visits = tuple(int(data.targets[t]) for t in block if not (on[here, w, t] or on[w, s, t]))
                    options.append((a, visits, b, (a, int(data.rnps[w]), b)))
                for option in options:
                    extend(pos + size, s, empty + (size == 0), sorties + [option])

    extend(0, data.start, 0, [])
    return best


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(instances(max_aoi=3, max_rnp=3, max_road=2), live_instances(max_aoi=3, max_rnp=3, max_road=2)),
       st.randoms(use_true_random=False), st.booleans())
def test_split_is_optimal_for_its_tour(instance, random, detours):
    data = SplitData.of(instance)
    tour = np.array(random.sample(range(data.n_targets), data.n_targets), dtype=np.int64)
    cost, rows = split(data, tour, detours=detours)
    expected = brute_force_cuts(instance, data, tour, detours=detours)
    if cost >= INF:
        assert expected == math.inf
        return
    # The split's plan is what it claims, and no cutting of the same tour beats it.
    sorties = sorties_of(data, tour, rows)
    assert quick_mission_time(instance, sorties) == pytest.approx(cost, rel=1e-9)
    assert evaluate(instance, plan_of(instance, sorties)).feasible
    assert cost <= expected * (1 + 1e-9)
    if sum(1 for i, j, *_ in rows.tolist() if i == j) <= 2:
        assert cost == pytest.approx(expected, rel=1e-9)
    assert tour_cost(data, tour, detours=detours) == cost
    if detours:
        assert cost <= tour_cost(data, tour, detours=False) * (1 + 1e-12)


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances(max_aoi=8, max_rnp=6, max_road=2), st.randoms(use_true_random=False), st.integers(1, 3))
def test_granular_split_bounds_the_exact_one(instance, random, k):
    data = SplitData.of(instance)
    tour = np.array(random.sample(range(data.n_targets), data.n_targets), dtype=np.int64)
    exact, (granular, rows) = tour_cost(data, tour), split(data, tour, k)
    assert granular >= exact * (1 - 1e-12)
    if granular < INF:
        assert quick_mission_time(instance, sorties_of(data, tour, rows)) == pytest.approx(granular, rel=1e-9)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances(max_aoi=8, max_rnp=4, max_road=2), st.randoms(use_true_random=False), st.booleans())
def test_split_reusing_a_prefix_equals_a_fresh_split(instance, random, detours):
    data = SplitData.of(instance)
    n = data.n_targets
    first = np.array(random.sample(range(n), n), dtype=np.int64)
    keep = random.randint(0, n)
    second = np.concatenate((first[:keep], np.array(random.sample(first[keep:].tolist(), n - keep), dtype=np.int64)))
    _, table = split_table_of(data, first, detours=detours)
    start = first_difference(first, second)
    fresh = split_table_of(data, second, detours=detours)
    reused = split_table_of(data, second, 0, start, table, detours)
    assert fresh[0] == reused[0]
    assert np.array_equal(rows_of(data, *fresh), rows_of(data, *reused))


def test_split_on_a_hand_checked_line():
    # R0 --- R1 on the x axis (2000 m of road); A0 600 m above R0, A1 600 m above R1.
    # One battery flies 2000 m (200 s). Serving A1 from R0 is out of range (2088 + 600 m),
    # and so is landing at R1 after A0. So: A0 from R0 back to R0 (120 s), an empty hop
    # to R1 (200 s of flight, exactly one battery; the UGV's 400 s sets the pace), A1 from
    # R1 back to R1 (120 s): 640 s, recharge being instantaneous.
    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 2000, 0), Node("A0", "aoi", 0, 600),
             Node("A1", "aoi", 2000, 600))
    inst = Instance(nodes, (Road("R0", "R1"),), "R0", UAV_LANDED, UGV(5), Recharge(0, math.inf))
    data = SplitData.of(inst)
    cost, rows = split(data, np.array([0, 1]))
    assert cost == pytest.approx(640.0)
    assert sorties_of(data, np.array([0, 1]), rows) == [(0, (2,), 0, ()), (0, (), 1, ()), (1, (3,), 1, ())]
    # The other order is no better: A1 first needs the same hop.
    assert tour_cost(data, np.array([1, 0])) >= cost


# ---------------------------------------------------------------- the solver
@SETTINGS
@given(instances(max_aoi=6, max_rnp=4, max_road=3))
def test_feasible_and_covers_every_target(instance):
    result = solve(instance, seed=1, stop=IterationLimit(30))
    assert_feasible(instance, result)
    assert result.solver == "toursplit"
    assert result.info["iterations"] == (30 if len(SplitData.of(instance).targets) >= 2 else 0)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**31 - 1), n_aoi=st.integers(0, 6), n_rnp=st.integers(1, 5),
       start=st.sampled_from([0.0, 0.05, 0.3]), wait_factor=st.sampled_from([0.0, 1.0, 3.0]),
       rnp_targets=st.booleans())
def test_feasible_on_hard_corners(seed, n_aoi, n_rnp, start, wait_factor, rnp_targets):
    # Starts below the reserve, and a wait dearer than cruise (P_wait > P), where some
    # orders have no feasible split at all.
    try:
        instance = hard_corner_instance(seed, n_aoi, n_rnp, start, wait_factor, rnp_targets)
    except InstanceError:
        assume(False)
    assert_feasible(instance, solve(instance, seed=0, stop=IterationLimit(200)))


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances(max_aoi=8, max_rnp=4, max_road=3), st.integers(0, 2**31 - 1))
def test_same_seed_and_iteration_budget_give_the_same_plan(instance, seed):
    first = solve(instance, seed=seed, stop=IterationLimit(60))
    second = solve(instance, seed=seed, stop=IterationLimit(60))
    assert first.plan == second.plan
    assert first.objective_s == second.objective_s
    assert [(p.iteration, p.objective_s) for p in first.trace] == [(p.iteration, p.objective_s) for p in second.trace]


def test_trace_records_each_improvement_down_to_the_result():
    inst = paper("U15G5", 3)
    result = solve(inst, seed=0, stop=IterationLimit(300))
    objectives = [p.objective_s for p in result.trace]
    assert objectives == sorted(objectives, reverse=True) and len(set(objectives)) == len(objectives)
    assert objectives[-1] == pytest.approx(result.objective_s, rel=1e-9)
    assert [p.iteration for p in result.trace] == sorted(p.iteration for p in result.trace)


@pytest.mark.parametrize("seed", range(6))
def test_at_least_as_good_as_greedy(seed):
    inst = paper("U15G5", seed) if seed < 3 else random_instance(seed, n_aoi=10, n_rnp=4, n_road=3)
    ours, theirs = solve(inst, seed=0, stop=IterationLimit(300)), greedy(inst)
    assert_feasible(inst, ours)
    assert ours.objective_s <= theirs.objective_s * (1 + 1e-9)


@pytest.mark.parametrize("k", range(6))
def test_the_default_stop_reaches_the_brute_force_optimum_on_tiny_instances(k):
    inst = random_instance(40 + k, n_aoi=3, n_rnp=3, n_road=1, side=600.0)
    expected, _ = brute_force(inst)
    result = solve(inst, seed=0)
    assert_feasible(inst, result)
    assert result.objective_s >= expected * (1 - 1e-9)
    assert result.objective_s == pytest.approx(expected, rel=1e-6)


def test_a_later_stop_never_ends_worse():
    # The anytime property through solve() with its defaults (the granular split, restarts,
    # crossovers): checkpoints of one seeded run are the longer run's best plans so far.
    inst = paper("U30G10", 2)
    checkpoints = (300, 1500, 4500)
    results = [solve(inst, seed=4, stop=IterationLimit(n), restart_after=400) for n in checkpoints]
    objectives = [r.objective_s for r in results]
    assert objectives == sorted(objectives, reverse=True) and objectives[0] > objectives[-1]
    longest = [(p.iteration, p.objective_s) for p in results[-1].trace]
    for n, result in zip(checkpoints, results, strict=True):
        assert_feasible(inst, result)
        assert [(p.iteration, p.objective_s) for p in result.trace] == [p for p in longest if p[0] < n]


def test_stops_on_no_improvement_and_on_time():
    inst = paper("U15G5", 0)
    quiet = solve(inst, seed=0, stop=NoImprovement(50))
    total = quiet.info["iterations"]
    # The trace holds the plans finished along the way: the last one 50 or more iterations before the end.
    assert total >= 50 and quiet.trace and quiet.trace[-1].iteration <= total - 50
    timed = solve(inst, seed=0, stop=AnyOf(TimeLimit(0.05), IterationLimit(10**9)))
    assert timed.status == Status.TIMEOUT and timed.feasible


def test_default_stop_is_iteration_based_and_grows_with_the_mission():
    def stops(instance, iterations, since_improvement):
        progress = type("P", (), {"iterations": iterations, "elapsed_s": 1e9, "since_improvement": since_improvement})
        return default_stop(instance)(progress())

    small, large = paper("U15G5", 0), paper("U300G28", 0)
    assert not stops(small, 0, 0) and not stops(large, 0, 0)  # no clock in it
    assert stops(small, 20_000, 10_000) and not stops(large, 20_000, 10_000)
    assert stops(large, 100_000, 327 * 250) and stops(large, 327 * 2500, 0)


def test_initial_plan_seeds_the_search():
    inst = paper("U15G5", 1)
    start = greedy(inst).plan
    seeded = solve(inst, seed=0, stop=IterationLimit(0), initial_plan=start)
    assert_feasible(inst, seeded)
    order = [v for s in start.sorties for v in s.visits if inst.node(v).kind == "aoi"]
    assert [v for s in seeded.plan.sorties for v in s.visits if inst.node(v).kind == "aoi"] == order


def test_no_targets_gives_the_empty_plan():
    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 100, 0))
    inst = Instance(nodes, (Road("R0", "R1"),), "R0", UAV_LANDED, UGV(5))
    result = solve(inst)
    assert result.feasible and result.plan == Plan(()) and result.objective_s == 0.0


def test_partial_start_refills_on_the_first_recharge():
    inst = random_instance(3, n_aoi=5, n_rnp=3, n_road=2, start_energy=0.5, rate_w=50.0)
    result = solve(inst, seed=0, stop=IterationLimit(100))
    assert_feasible(inst, result)
    assert result.info["split_cost_s"] >= result.objective_s - 1e-6


# ---------------------------------------------------------------- the polish
def test_polish_drops_an_rnp_visit_that_another_sortie_covers():
    # R1 sits on the road R0 - R1 - R2; the second sortie's UGV passes it, so the first
    # sortie's detour over it is wasted.
    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 500, 0), Node("R2", "rnp", 1000, 0),
             Node("A0", "aoi", 0, 300), Node("A1", "aoi", 1000, 300))
    roads = (Road("R0", "R1"), Road("R1", "R2"))
    inst = Instance(nodes, roads, "R0", UAV_LANDED, UGV(5), Recharge(0, 50), rnp_targets=True)
    i = inst.index
    sorties = [(i["R0"], (i["A0"], i["R1"]), i["R0"], ()), (i["R0"], (i["A1"],), i["R2"], ())]
    before = quick_mission_time(inst, sorties)
    polished, cost = polish(inst, sorties)
    assert polished[0][1] == (i["A0"],)
    assert cost < before and cost == pytest.approx(quick_mission_time(inst, polished))


def test_polish_hands_an_rnp_to_a_ugv_detour():
    # R2 is off the straight road R0 - R1 but on a spur; the UAV waits for the UGV anyway.
    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 100, 0), Node("R2", "rnp", 50, -40),
             Node("A0", "aoi", 50, 900))
    roads = (Road("R0", "R1"), Road("R0", "R2"))
    inst = Instance(nodes, roads, "R0", UAV_LANDED, UGV(5), Recharge(0, 50), rnp_targets=True)
    i = inst.index
    sorties = [(i["R0"], (i["A0"], i["R2"]), i["R1"], ())]
    polished, cost = polish(inst, sorties)
    assert cost < quick_mission_time(inst, sorties)
    assert i["R2"] not in polished[0][1] and i["R2"] in polished[0][3]
    assert evaluate(inst, Plan((Sortie("R0", ("A0",), "R1", ("R0", "R2", "R1")),))).feasible


def test_registered_under_its_name():
    import coroute

    result = coroute.solve(paper("U15G5", 2), "toursplit", seed=0, stop=IterationLimit(20))
    assert result.solver == "toursplit" and result.feasible


def test_compiled_kernels_agree_with_plain_python():
    # numba is a speed dependency only: the kernels' Python source gives the same answers.
    from coroute_solvers.toursplit import crossover, granular, localsearch, moves
    from coroute_solvers.toursplit import split as split_module

    if not hasattr(split_module.split_table, "py_func"):
        pytest.skip("numba is not installed: the kernels already run as plain Python")
    inst = paper("U15G5", 4)
    d = SplitData.of(inst)
    tour = np.random.default_rng(0).permutation(d.n_targets)
    empty = tuple(split_module.SplitTable.empty(len(d.rnps)))
    common = dict(tour=tour, target_fly=d.target_fly, rnp_target_fly=d.rnp_target_fly, rnp_fly=d.rnp_fly,
                  rnp_drive=d.rnp_drive, on_path=d.on_path, is_rnp=d.is_rnp, target_rnp=d.target_rnp,
                  hop_closure=d.hop_closure, first_reach=d.first_reach, start_rnp=d.start, rule=d.rule_array,
                  reuse=0, previous=empty)
    kernels = [(split_module.split_table, dict(common, detours=detours)) for detours in (False, True)]
    kernels.append((granular.granular_table, dict(common, nearest_rnps=d.nearest_rnps, granular=2)))
    for kernel, args in kernels:
        compiled, plain = kernel(**args), kernel.py_func(**args)
        assert compiled[0] == plain[0]
        assert all(np.array_equal(a, b) for a, b in zip(compiled[1], plain[1], strict=True))
    rows = rows_of(d, *split_table_of(d, tour))
    odds = moves.odds_array(moves.DEFAULT_ODDS)
    for seed in (1, 2, 3, 99):
        args = dict(tour=tour, rows=rows, seed=seed, odds=odds, max_remove=6, blink=0.01, penalty=1.0, n_near=8,
                    stop_fly=d.stop_fly, rnp_drive=d.rnp_drive, on_path=d.on_path, is_rnp=d.is_rnp,
                    neighbours=d.neighbours, rule=d.rule_array)
        a, b = localsearch.improve(**args), localsearch.improve.py_func(**args)
        assert np.array_equal(a, b) and sorted(a.tolist()) == list(range(d.n_targets))
        c = moves.block_move(tour, rows, seed, odds)
        assert np.array_equal(c, moves.block_move.py_func(tour, rows, seed, odds))
        assert sorted(c.tolist()) == list(range(d.n_targets))
        child = crossover.ordered_crossover(tour, a, seed)
        assert np.array_equal(child, crossover.ordered_crossover.py_func(tour, a, seed))
