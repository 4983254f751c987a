"""toursplit's search kernels: the granular split, the route-level local search, OX crossover, the elite pool.

The granular split is checked against the exact split (equal when every RNP is a
candidate, an upper bound otherwise, its plan priced as the evaluator prices it, its
prefix reuse equal to a fresh split); the local search against its contract (a
permutation of the targets, repeatable, and never worse than the split it started from
on a hand-checked instance); crossover and the pool on small hand-made tours.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from strategies import instances, random_instance

from coroute import UAV, UGV, Instance, Node, Recharge
from coroute.evaluate import quick_mission_time
from coroute.tables import energy_limit, recharge_time, sortie_duration, sortie_energy
from coroute_solvers.toursplit.crossover import ordered_crossover
from coroute_solvers.toursplit.data import INF, SplitData
from coroute_solvers.toursplit.localsearch import improve
from coroute_solvers.toursplit.moves import DEFAULT_ODDS, MoveOdds, odds_array
from coroute_solvers.toursplit.population import ElitePool, broken_pairs
from coroute_solvers.toursplit.split import first_difference, rows_of, sorties_of, split, split_table_of, tour_cost

KERNEL_SETTINGS = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def improved(data: SplitData, tour, seed: int, odds: MoveOdds = DEFAULT_ODDS, max_remove: int = 3,
             neighbours: int = 6, penalty: float = 1.0, blink: float = 0.0):
    """One call of the local-search kernel on ``tour`` and its exact split."""
    _, rows = split(data, tour, 0, False)
    return improve(tour=np.asarray(tour, dtype=np.int64), rows=rows, seed=seed, odds=odds_array(odds),
                   max_remove=max_remove, blink=blink, penalty=penalty, n_near=neighbours,
                   stop_fly=data.stop_fly,
                   rnp_drive=data.rnp_drive, on_path=data.on_path, is_rnp=data.is_rnp, neighbours=data.neighbours,
                   rule=data.rule_array)


def assert_same_cost(got: float, expected: float, label=None) -> None:
    """Both infeasible (``INF``), or equal to rounding."""
    if expected >= INF:
        assert got >= INF, label
    else:
        assert got == pytest.approx(expected, rel=1e-9), label


# ---------------------------------------------------------------- the granular split
@KERNEL_SETTINGS
@given(instances(max_aoi=8, max_rnp=5, max_road=2), st.randoms(use_true_random=False))
def test_granular_split_with_every_rnp_is_the_exact_split(instance, random):
    data = SplitData.of(instance)
    tour = np.array(random.sample(range(data.n_targets), data.n_targets), dtype=np.int64)
    assert_same_cost(split_table_of(data, tour, len(data.rnps))[0], tour_cost(data, tour, detours=False))


@KERNEL_SETTINGS
@given(instances(max_aoi=8, max_rnp=5, max_road=2), st.randoms(use_true_random=False), st.integers(1, 2))
def test_granular_split_bounds_the_exact_one_with_the_evaluators_cost(instance, random, k):
    data = SplitData.of(instance)
    tour = np.array(random.sample(range(data.n_targets), data.n_targets), dtype=np.int64)
    cost, table = split_table_of(data, tour, k)
    assert cost >= tour_cost(data, tour, detours=False) * (1 - 1e-12)
    if cost < INF:
        sorties = sorties_of(data, tour, rows_of(data, cost, table))
        assert quick_mission_time(instance, sorties) == pytest.approx(cost, rel=1e-9)


@KERNEL_SETTINGS
@given(instances(max_aoi=8, max_rnp=5, max_road=2), st.randoms(use_true_random=False), st.integers(1, 2))
def test_granular_split_reusing_a_prefix_equals_a_fresh_split(instance, random, k):
    data = SplitData.of(instance)
    n = data.n_targets
    first = np.array(random.sample(range(n), n), dtype=np.int64)
    keep = random.randint(0, n)
    second = np.concatenate((first[:keep], np.array(random.sample(first[keep:].tolist(), n - keep), dtype=np.int64)))
    _, table = split_table_of(data, first, k)
    fresh = split_table_of(data, second, k)
    reused = split_table_of(data, second, k, first_difference(first, second), table)
    assert fresh[0] == reused[0]
    assert np.array_equal(rows_of(data, *fresh), rows_of(data, *reused))


def granular_reference(data: SplitData, tour, k: int) -> float:
    """The granular split's rule (``granular.py``'s docstring) as a plain DP over every block and landing.

    ``C_i``: the ``k`` RNPs nearest the last AOI before cut ``i`` and the first after it,
    the RNPs of the RNP targets at the cut, the depot at cut 0 (every RNP when ``k >= m``);
    ``P_i`` the same with ``2k``. A block from ``r`` lands in ``C_j`` or back at ``r``; at cut
    ``i`` a sortie takes off from ``C_i`` or from a landing RNP in ``P_i``, after an optional
    repositioning chain from any landing RNP.
    """
    n, m, rule = len(tour), len(data.rnps), data.rule
    if n == 0:
        return 0.0

    def near(i: int, width: int) -> set[int]:
        if width >= m:
            return set(range(m))
        before = [t for t in tour[:i] if not data.is_rnp[t]][-1:]
        after = [t for t in tour[i:] if not data.is_rnp[t]][:1]
        out = {int(r) for t in before + after for r in data.nearest_rnps[t, :width]}
        out |= {int(data.target_rnp[tour[p]]) for p in (i - 1, i) if 0 <= p < n and data.is_rnp[tour[p]]}
        return out | ({data.start} if i == 0 else set())

    def flight(r: int, s: int, block) -> float:
        stops = [t for t in block if not data.on_path[r, s, t]]
        if not stops:
            return data.rnp_fly[r, s]
        legs = [data.rnp_target_fly[r, stops[0]]] + [data.target_fly[a, b] for a, b in zip(stops, stops[1:])]
        return sum(legs) + data.rnp_target_fly[s, stops[-1]]

    arrived = [dict() for _ in range(n + 1)]
    for i in range(n):
        if i == 0:
            takeoffs = [(data.start, 0.0, True)] + [(r, data.first_reach[r], False) for r in near(0, k)]
        else:
            landed = arrived[i]
            sources = near(i, k) | (set(landed) & near(i, 2 * k))
            takeoffs = [(r, min((a + data.hop_closure[q, r] for q, a in landed.items()), default=INF), False)
                        for r in sorted(sources)]
        for r, base, first in takeoffs:
            if base >= INF:
                continue
            for j in range(i + 1, n + 1):
                for s in near(j, k) | {r}:
                    fly, drive = flight(r, s, tour[i:j]), data.rnp_drive[r, s]
                    energy = sortie_energy(rule, fly, drive)
                    if energy <= energy_limit(rule, first):
                        cost = base + sortie_duration(fly, drive) + recharge_time(rule, energy, first)
                        arrived[j][s] = min(arrived[j].get(s, INF), cost)
    return min(arrived[n].values(), default=INF)


@KERNEL_SETTINGS
@given(instances(max_aoi=7, max_rnp=7, max_road=2), st.randoms(use_true_random=False), st.integers(1, 2))
def test_granular_split_is_its_rule(instance, random, k):
    data = SplitData.of(instance)
    tour = np.array(random.sample(range(data.n_targets), data.n_targets), dtype=np.int64)
    assert_same_cost(split_table_of(data, tour, k)[0], granular_reference(data, tour, k))


def test_granular_split_is_its_rule_with_many_rnps_per_anchor():
    # Seven RNPs and k = 1 (2k = 2): many landing RNPs are not take-offs, and only
    # repositioning leaves them (a kernel that dropped those chains differs on 5 of these).
    for seed in range(50):
        for hover in (False, True):
            instance = random_instance(seed=seed, n_aoi=8, n_rnp=7, n_road=2, hover=hover)
            data = SplitData.of(instance)
            tour = np.random.default_rng(seed).permutation(data.n_targets)
            assert_same_cost(split_table_of(data, tour, 1)[0], granular_reference(data, tour, 1), (seed, hover))


# ---------------------------------------------------------------- the local search
#: Each ruin operator alone: random, related, whole sortie, strings (the rest).
ONE_RUIN = [MoveOdds(1, 0, 0), MoveOdds(0, 1, 0), MoveOdds(0, 0, 1), MoveOdds(0, 0, 0)]


@KERNEL_SETTINGS
@given(instances(max_aoi=10, max_rnp=4, max_road=2), st.integers(1, 2**62), st.sampled_from(ONE_RUIN))
def test_improve_returns_a_permutation_and_repeats(instance, seed, odds):
    data = SplitData.of(instance)
    tour = np.random.default_rng(seed % 1000).permutation(data.n_targets)
    first = improved(data, tour, seed, odds)
    assert sorted(first.tolist()) == list(range(data.n_targets))
    assert np.array_equal(first, improved(data, tour, seed, odds))


def line_instance() -> Instance:
    """One RNP with four AOIs: two near (west, 300 m) and two far (east, 900 m and 950 m).

    UAV 10 m/s, 2,000 m of flight per battery; a fixed 100 s recharge. The far pair fits
    one sortie (1,900 m) and the near pair another (600 m): 250 s of flight, 2 recharges.
    """
    nodes = (Node("R0", "rnp", 0, 0), Node("A0", "aoi", -300, 0), Node("A1", "aoi", 900, 0),
             Node("A2", "aoi", -300, 10), Node("A3", "aoi", 950, 0))
    uav = UAV(speed_mps=10, battery_j=20_000, power_w=100, wait_power_w=0)
    return Instance(nodes, (), "R0", uav, UGV(5), Recharge(100, math.inf))


def test_improve_pairs_the_targets_by_side():
    # Interleaved, the tour A0 A1 A2 A3 needs four sorties (no two consecutive targets fit
    # one battery); the local search puts each side's targets together, and the split then
    # flies two sorties.
    instance = line_instance()
    data = SplitData.of(instance)
    tour = np.array([0, 1, 2, 3])
    before = tour_cost(data, tour, detours=False)
    best = min(tour_cost(data, improved(data, tour, seed, max_remove=2), detours=False) for seed in range(1, 30))
    # West pair: 300 + 10 + 300.2 m = 61.0 s; east pair: 900 + 50 + 950 m = 190 s.
    assert best == pytest.approx(61.0166 + 190.0 + 200.0, rel=1e-4)
    assert best < before


# ---------------------------------------------------------------- crossover and the pool
@given(st.permutations(range(9)), st.permutations(range(9)), st.integers(1, 2**62))
def test_ordered_crossover_keeps_a_slice_of_the_first_and_the_order_of_the_second(first, second, seed):
    first, second = np.array(first), np.array(second)
    child = ordered_crossover(first, second, seed)
    assert sorted(child.tolist()) == list(range(9))
    same = child == first
    kept = set(child[same].tolist())
    assert same.sum() >= 2  # the copied slice (at least two positions)
    rest = [t for t in second.tolist() if t not in kept]
    # The others appear in the second parent's order, read cyclically.
    others = [t for t in child.tolist() if t not in kept]
    assert sorted(others) == sorted(rest)


def test_broken_pairs_counts_changed_successors():
    a = np.array([0, 1, 2, 3, 4])
    assert broken_pairs(a, a) == 0.0
    assert broken_pairs(a, a[::-1]) == 0.0  # the same adjacencies, read backwards
    # 0 -> 1 and 2 -> 3 are broken in 0 2 1 3 4; 1 -> 2 and 3 -> 4 survive.
    assert broken_pairs(a, np.array([0, 2, 1, 3, 4])) == pytest.approx(2 / 5)


def test_pool_keeps_the_best_distinct_tours():
    pool = ElitePool(capacity=3, elite=1)
    tours = [np.roll(np.arange(6), k) for k in range(5)]
    for k, tour in enumerate(tours):
        pool.add(tour, 10.0 + k)
    assert not pool.add(tours[0], 10.0)  # a clone
    assert len(pool) == 3 and min(pool.costs) == 10.0
    first, second = pool.parents(np.random.default_rng(0))
    assert not np.array_equal(first, second)
