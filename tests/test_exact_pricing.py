"""The exact solver's path for large missions: walks, labelling, cuts, stabilised column generation,
price and enumerate, each checked against the full column enumeration or the brute force."""

from __future__ import annotations

import itertools
import math
import time
from pathlib import Path

import numpy as np
import pytest
from exact_bruteforce import brute_force
from strategies import random_instance

from coroute import InstanceError, evaluate
from coroute.generate import paper
from coroute.solver import Status, TimeLimit
from coroute_solvers.exact import cuts
from coroute_solvers.exact import solve as exact_solve
from coroute_solvers.exact.columns import TargetBits, TooLarge, bits_matrix, enumerate_columns, has_bit
from coroute_solvers.exact.enumeration import price_and_enumerate
from coroute_solvers.exact.generation import column_generation
from coroute_solvers.exact.incumbent import greedy_plan
from coroute_solvers.exact.labelling import FlightLabelling, Found
from coroute_solvers.exact.restricted import LabelMaster, plan_found
from coroute_solvers.exact.walks import ParetoWalks


def _instances(count: int, base: int):
    """Tiny random full-start instances cycling the model's features."""
    out, seed = [], 0
    while len(out) < count:
        k = len(out)
        try:
            out.append(random_instance(
                base + seed, n_aoi=2 + k % 4, n_rnp=2 + k % 3, n_road=k % 3, rnp_targets=k % 2 == 0,
                hover=(k // 2) % 2 == 1, rate_w=[50.0, math.inf, 20.0][k % 3], fixed_s=[0.0, 15.0][(k // 3) % 2],
                alpha=[1.0, 0.9][(k // 4) % 2], explicit_lengths=k % 5 == 0))
        except InstanceError:
            pass
        seed += 1
    return out


INSTANCES = _instances(12, 9000)


# ---------------------------------------------------------------- walks
@pytest.mark.parametrize("k", range(0, len(INSTANCES), 2))
def test_every_walk_of_the_road_is_matched_by_a_pareto_walk(k):
    """Against every ordered choice of RNP waypoints: a listed walk covers a superset in no more time.

    (Walks longer than the energy allows while hovering, ``usable / P_wait``, are in no sortie.)
    """
    inst = INSTANCES[k]
    walks = ParetoWalks(inst)
    uav = inst.uav
    longest = uav.usable_j / uav.wait_power_w if uav.wait_power_w > 0 else math.inf
    bit = {r: 1 << i for i, r in enumerate(walks.targets)}
    drive = inst.drive_m / inst.ugv.speed_mps
    for a, s in enumerate(walks.rnps):
        for b, e in enumerate(walks.rnps):
            listed = walks.of[a][b]
            for ws in range(len(listed)):  # each listed walk is what it says
                route = inst.expand_route([s, *listed.waypoints[ws], e])
                length = sum(drive[u, v] for u, v in itertools.pairwise(route))
                assert math.isclose(length, listed.drive_s[ws], rel_tol=1e-9, abs_tol=1e-9)
                assert listed.cover[ws] == sum(bit.get(n, 0) for n in set(route) - {s, e})
            others = [r for r in walks.rnps if r not in (s, e)]
            for n in range(len(others) + 1):
                for via in itertools.permutations(others, n):
                    route = inst.expand_route([s, *via, e])
                    length = sum(drive[u, v] for u, v in itertools.pairwise(route))
                    cover = sum(bit.get(x, 0) for x in set(route) - {s, e})
                    if length > longest:
                        continue
                    assert any(c | cover == c and d <= length * (1 + 1e-9) + 1e-9
                               for c, d in zip(listed.cover, listed.drive_s, strict=True))


# ---------------------------------------------------------------- pricing
def _enumerated_rc(inst, prize, const):
    """Every column of the full enumeration with its reduced cost under (prize, const)."""
    columns = enumerate_columns(inst)
    rnps = list(inst.rnp_indices)
    nb = len(columns.bits.node_of)
    out = []
    for s, e, c, cost in zip(columns.start, columns.end, columns.cover, columns.cost, strict=True):
        a, b = rnps.index(int(s)), rnps.index(int(e))
        bits = [t for t in range(nb) if int(c) >> t & 1]
        out.append((int(s), int(e), int(c), float(cost - prize[a, b, bits].sum() - const[a, b])))
    return out


def _cover_of(lab, found, k):
    return sum(1 << b for b in found.coverage(k)) | lab.bits.mask([int(found.start[k]), int(found.end[k])])


@pytest.mark.parametrize("k", range(len(INSTANCES)))
def test_pricing_and_listing_match_the_full_enumeration(k):
    inst = INSTANCES[k]
    rng = np.random.default_rng(k)
    lab = FlightLabelling(inst, ng_size=None)
    g, nb = lab.g, lab.n_bits
    for _ in range(3):
        prize = rng.uniform(0, 1, (g, g, nb)) * rng.uniform(0, 300)
        const = rng.normal(0, 40, (g, g))
        threshold = float(rng.uniform(-40, 80))
        every = _enumerated_rc(inst, prize, const)
        below = [col for col in every if col[3] <= threshold]
        # Elementary pricing finds the least reduced cost; each column's reduced cost is right.
        found, exhaustive = lab.price(prize, const, threshold, cap=10**6)
        assert exhaustive
        for j in range(len(found)):
            a, b = lab.rnps.index(int(found.start[j])), lab.rnps.index(int(found.end[j]))
            bits = [t for t in range(nb) if _cover_of(lab, found, j) >> t & 1]
            assert found.reduced_cost[j] == pytest.approx(found.cost[j] - prize[a, b, bits].sum() - const[a, b],
                                                          abs=1e-6)
        least = min((col[3] for col in below), default=math.inf)
        assert min(found.reduced_cost, default=math.inf) == pytest.approx(least, abs=1e-6)
        # Listing: every enumerated column below the threshold is matched by a listed one.
        listed, exhaustive = lab.price(prize, const, threshold, listing=True, cap=10**6)
        assert exhaustive
        mine = [(int(listed.start[j]), int(listed.end[j]), _cover_of(lab, listed, j), listed.cost[j])
                for j in range(len(listed))]
        cost_of = {(s, e, c): cost for s, e, c, cost in zip(*(x.tolist() for x in (
            enumerate_columns(inst).start, enumerate_columns(inst).end, enumerate_columns(inst).cover,
            enumerate_columns(inst).cost)), strict=True)}
        for s, e, c, _ in below:
            assert any(s2 == s and e2 == e and c2 | c == c2 and cost2 <= cost_of[s, e, c] * (1 + 1e-9) + 1e-9
                       for s2, e2, c2, cost2 in mine)
        # ng-route pricing prices a superset: its least reduced cost is no larger.
        lab.set_ng(2)
        ng, _ = lab.price(prize, const, threshold, cap=10**6)
        lab.set_ng(None)
        assert min(ng.reduced_cost, default=math.inf) <= least + 1e-6


@pytest.mark.parametrize("k", [k for k, inst in enumerate(INSTANCES) if len(inst.aoi_indices) >= 3])
def test_pricing_and_listing_with_subset_row_penalties_match_every_sortie(k):
    """A column pays ``penalty[c]`` per pair of visits to cut c's AOIs: elementary pricing with
    those penalties finds the least reduced cost over every sortie of the brute force (not
    only the non-dominated covers: with penalties, covering less can price better) and
    reports each column's reduced cost with them; listing matches every sortie below the
    threshold with a listed column that covers as much for no more time."""
    from exact_bruteforce import _sorties_from

    inst = INSTANCES[k]
    rng = np.random.default_rng(100 + k)
    lab = FlightLabelling(inst, ng_size=None)
    g, nb = lab.g, lab.n_bits
    aois = lab.aoi_bits  # (three at least: a cut needs them)
    cuts_ = np.array([rng.choice(aois, 3, replace=False) for _ in range(4)])
    sorties = [(s, *rest) for s in lab.rnps for rest in _sorties_from(inst, s, inst.uav.usable_j)]
    for _ in range(3):
        prize = rng.uniform(0, 1, (g, g, nb)) * rng.uniform(0, 300)
        const = rng.normal(0, 40, (g, g))
        penalty = rng.uniform(0, 150, len(cuts_)) * (rng.uniform(size=len(cuts_)) < 0.8)
        threshold = float(rng.uniform(-40, 80))

        def paid(bits, penalty=penalty):
            return sum(p * (len(set(cut.tolist()) & set(bits)) // 2) for cut, p in zip(cuts_, penalty, strict=True))

        least, below = math.inf, []
        for s, e, _, _, cover, cost, _ in sorties:
            bits = sorted({lab.bits.bit_of[n] for n in cover} - {-1})
            if s == e and set(bits) <= {lab.bits.bit_of[s]}:
                continue  # the idle loop, which the labelling leaves out
            a, b = lab.rnps.index(s), lab.rnps.index(e)
            rc = cost - prize[a, b, bits].sum() - const[a, b] + paid(bits)
            least = min(least, rc)
            if rc <= threshold:
                below.append((s, e, sum(1 << t for t in bits), cost))
        found, exhaustive = lab.price(prize, const, threshold, cap=10**6, subset_rows=(cuts_, penalty))
        assert exhaustive
        assert min(found.reduced_cost, default=math.inf) == pytest.approx(least if least <= threshold else math.inf,
                                                                          abs=1e-6)
        for j in range(len(found)):
            a, b = lab.rnps.index(int(found.start[j])), lab.rnps.index(int(found.end[j]))
            cover = _cover_of(lab, found, j)
            bits = [t for t in range(nb) if cover >> t & 1]
            assert found.reduced_cost[j] == pytest.approx(
                found.cost[j] - prize[a, b, bits].sum() - const[a, b] + paid(bits), abs=1e-6)
        listed, exhaustive = lab.price(prize, const, threshold, listing=True, cap=10**6,
                                       subset_rows=(cuts_, penalty))
        assert exhaustive and (listed.reduced_cost <= threshold + 1e-9).all()
        mine = [(int(listed.start[j]), int(listed.end[j]), _cover_of(lab, listed, j), listed.cost[j])
                for j in range(len(listed))]
        for s, e, c, cost in below:
            assert any(s2 == s and e2 == e and c2 | c == c2 and cost2 <= cost * (1 + 1e-9) + 1e-9
                       for s2, e2, c2, cost2 in mine)


def test_listing_does_not_let_a_cover_superset_in_a_cut_dominate():
    """AOIs on a line: R0 -> A -> C -> B flies as far as R0 -> C -> B and covers more, but
    visits A of the cut {A, C, X} too, so back at R0 it pays the cut's penalty where the
    other does not. With that penalty above A's prize only R0 -> C -> B -> R0 is under the
    threshold, and the listing must keep it."""
    from coroute import UAV, UGV, Instance, Node, Recharge, Road

    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 100, -100), Node("A", "aoi", 10, 0),
             Node("B", "aoi", 20, 0), Node("C", "aoi", 30, 0), Node("X", "aoi", 20, 50))
    inst = Instance(nodes=nodes, roads=(Road("R0", "R1"),), depot="R0",
                    uav=UAV(speed_mps=10, battery_j=2000, power_w=100, wait_power_w=0), ugv=UGV(speed_mps=5),
                    recharge=Recharge(fixed_s=0, rate_w=50), rnp_targets=False)
    lab = FlightLabelling(inst, ng_size=None)
    bit = {inst.nodes[n].id: b for b, n in enumerate(lab.bits.node_of)}
    prize = np.full((lab.g, lab.g, lab.n_bits), 100.0)
    const = np.zeros((lab.g, lab.g))
    cost = 6.0 + 100 * 6.0 / 50  # 60 m at 10 m/s, recharged at 50 W
    cut = np.array([[bit["A"], bit["C"], bit["X"]]])
    listed, exhaustive = lab.price(prize, const, cost - 150.0, listing=True, subset_rows=(cut, np.array([200.0])))
    assert exhaustive
    loops = {tuple(sorted(inst.nodes[lab.bits.node_of[b]].id for b in listed.flight[j]))
             for j in range(len(listed)) if listed.start[j] == listed.end[j] == inst.index["R0"]}
    assert ("B", "C") in loops


def test_heuristic_pricing_is_never_called_exhaustive():
    inst = paper("U15G5", 1)
    lab = FlightLabelling(inst)
    prize = np.full((lab.g, lab.g, lab.n_bits), 200.0)
    const = np.zeros((lab.g, lab.g))
    _, exhaustive = lab.price(prize, const, 0.0, sparse=3)
    assert not exhaustive
    _, exhaustive = lab.price(prize, const, 0.0, label_cap=5)
    assert not exhaustive
    _, exhaustive = lab.price(prize, const, 0.0, enough=1)
    assert not exhaustive


def _priced(lab, prize, const, threshold, **kw):
    found, exhaustive = lab.price(prize, const, threshold, cap=10**6, **kw)
    return exhaustive, sorted(zip(found.start.tolist(), found.end.tolist(), found.flight, found.walk,
                                  np.round(found.reduced_cost, 9).tolist(), strict=True))


@pytest.mark.parametrize("listing", [False, True])
def test_labelling_in_chunks_finds_what_one_call_finds(monkeypatch, listing):
    """The compiled search hands back after WORK_PER_CHUNK units of work (for the deadline)
    and resumes where it stopped: cutting it into one-label chunks changes nothing."""
    from coroute_solvers.exact import labelling

    inst = paper("U15G5", 2)
    lab = FlightLabelling(inst)
    prize = np.full((lab.g, lab.g, lab.n_bits), 300.0)
    const = np.zeros((lab.g, lab.g))
    whole = _priced(lab, prize, const, 0.0, listing=listing)
    monkeypatch.setattr(labelling, "WORK_PER_CHUNK", 1)
    assert _priced(lab, prize, const, 0.0, listing=listing) == whole
    assert whole[0] and len(whole[1]) > 0


def test_a_deadline_stops_the_labelling_inside_a_pair(monkeypatch):
    """One pair can label for minutes on U75G25: the deadline is read between chunks, and a
    pair cut short keeps its columns (real ones) but makes the call not exhaustive."""
    from types import SimpleNamespace

    from coroute_solvers.exact import labelling

    inst = paper("U15G5", 2)
    lab = FlightLabelling(inst)
    prize = np.full((lab.g, lab.g, lab.n_bits), 300.0)
    const = np.zeros((lab.g, lab.g))
    full = labelling.PricingStats()
    every, _ = lab.price(prize, const, 0.0, stats=full)
    clock = iter([0.0])  # the first reading (the first pair's start) is before the deadline, every later one after
    monkeypatch.setattr(labelling, "time", SimpleNamespace(perf_counter=lambda: next(clock, 10.0)))
    monkeypatch.setattr(labelling, "WORK_PER_CHUNK", 5)
    cut = labelling.PricingStats()
    found, exhaustive = lab.price(prize, const, 0.0, deadline=1.0, stats=cut)
    assert not exhaustive and not cut.complete
    assert cut.pairs == 1 and 0 < cut.labels < full.labels
    columns = set(zip(every.start.tolist(), every.end.tolist(), every.flight, every.walk, strict=True))
    assert set(zip(found.start.tolist(), found.end.tolist(), found.flight, found.walk, strict=True)) <= columns


# ---------------------------------------------------------------- cuts
def _lhs_of(sp, ep, cover, x):
    """The exact left-hand side ``lhs(bit, set_mask)`` of a cut at ``x`` (cover masks ``cover``)."""
    def lhs(bit, s_mask):
        return float(cuts.coefficients(sp, ep, lambda b: has_bit(cover, b), [(bit, s_mask)])[0] @ x)

    return lhs


@pytest.mark.parametrize("seed", range(6))
def test_flow_separation_finds_the_most_violated_cut_of_each_target(seed):
    """Against the enumeration of every RNP set: the same least left-hand side per target."""
    rng = np.random.default_rng(seed)
    g, nb, n = 5, 6, 30
    sp, ep = rng.integers(0, g, n), rng.integers(0, g, n)
    cover = rng.integers(0, 1 << nb, n).astype(np.uint64)
    x = rng.uniform(0, 0.6, n) * (rng.uniform(0, 1, n) < 0.6)
    lhs = _lhs_of(sp, ep, cover, x)
    found = cuts.separate(sp, ep, lambda idx: bits_matrix(cover[idx], nb), x, n_rnps=g, root_pos=0, lhs=lhs, most=nb)
    every = [(bit, m) for bit in range(nb) for m in range(1, 1 << g) if not m & 1]
    least = {bit: min(lhs(bit, m) for b, m in every if b == bit) for bit in range(nb)}
    for bit, s_mask in found:
        assert not s_mask & 1 and lhs(bit, s_mask) == pytest.approx(least[bit], abs=1e-9)
    assert {bit for bit, _ in found} == {bit for bit in range(nb) if least[bit] < 1 - 1e-4}


# ---------------------------------------------------------------- column generation and price and enumerate
@pytest.mark.parametrize("subset_rows", [0, 300])
@pytest.mark.parametrize("k", range(len(INSTANCES)))
def test_price_and_enumerate_proves_the_brute_force_optimum(k, subset_rows):
    inst = INSTANCES[k]
    expected, _ = brute_force(inst)
    lab = FlightLabelling(inst)
    incumbent = greedy_plan(inst)
    history = []
    generated = column_generation(inst, lab, incumbent, deadline=None, subset_rows=subset_rows,
                                  on_bound=lambda t, bound, lp: history.append(bound))
    assert generated.converged
    assert all(b <= expected * (1 + 1e-9) for b in history) and history == sorted(history)
    assert generated.bound <= expected * (1 + 1e-9)
    plan, bound, proven, _ = price_and_enumerate(inst, lab, generated, incumbent, deadline=None)
    best = plan if plan is not None else incumbent
    assert proven and evaluate(inst, best).feasible
    assert math.isclose(evaluate(inst, best).mission_time_s, expected, rel_tol=1e-6)
    assert math.isclose(bound, expected, rel_tol=1e-6) and bound <= expected * (1 + 1e-9)




# ---------------------------------------------------------------- the master LP and its cuts
def _all_columns(inst) -> Found:
    """Every column of the full enumeration as labelled columns (flight order does not matter to an LP)."""
    columns = enumerate_columns(inst)
    bits = TargetBits.of(inst)
    nb = len(bits.node_of)
    flights = tuple(tuple(b for b in range(nb) if int(f) >> b & 1) for f in columns.flown)
    drives = tuple(tuple(b for b in range(nb) if int(d) >> b & 1) for d in columns.driven)
    return Found(columns.start.copy(), columns.end.copy(), flights, tuple(() for _ in flights), drives,
                 columns.cost.copy(), np.zeros(len(columns)))


@pytest.mark.parametrize("seed", [2, 11])
def test_column_generation_reaches_the_lp_over_every_column(seed):
    """Elementary labelling reaches the value of the master LP over every enumerated column, cuts separated."""
    inst = paper("U15G5", seed)
    incumbent = greedy_plan(inst)
    generated = column_generation(inst, FlightLabelling(inst, ng_size=None), incumbent, deadline=None)
    full = LabelMaster(inst, list(inst.rnp_indices), len(TargetBits.of(inst).node_of), inst.start_index)
    full.add_columns(_all_columns(inst))
    while True:
        value, x, _ = full.solve()
        new = full.separate(x)
        if not new:
            break
        full.add_cuts(new)
    assert generated.converged
    assert generated.bound == pytest.approx(value, rel=1e-6)
    assert generated.bound == pytest.approx(generated.lp, rel=1e-6)


@pytest.mark.parametrize("seed", [0, 1, 2, 3, 4, 5])
def test_subset_row_cuts_raise_the_bound_and_keep_it_below_the_optimum(seed):
    """U15G5's proven optima (instances/best_known): the bound with subset-row cuts is at
    least the one without, never above the optimum, and higher exactly when cuts were added."""
    from coroute.bench.best_known import read_best_known

    inst = paper("U15G5", seed)
    optimum = read_best_known(Path(__file__).resolve().parent.parent / "instances" / "best_known"
                              / "paper-U15G5.yaml")[inst.name]["mission_time_s"]
    incumbent = greedy_plan(inst)
    plain = column_generation(inst, FlightLabelling(inst), incumbent, deadline=None)
    cut = column_generation(inst, FlightLabelling(inst), incumbent, deadline=None, subset_rows=300)
    assert cut.converged and plain.converged
    assert plain.bound * (1 - 1e-9) <= cut.bound <= optimum * (1 + 1e-9)
    assert (len(cut.master.subset_rows) > 0) == (cut.bound > plain.bound * (1 + 1e-6))


def test_subset_rows_close_the_lp_gap_of_u15g5_2():
    """Measured: U15G5-2's LP bound is 3.45 % under its optimum, and one subset-row cut closes it."""
    from coroute.bench.best_known import read_best_known

    inst = paper("U15G5", 2)
    optimum = read_best_known(Path(__file__).resolve().parent.parent / "instances" / "best_known"
                              / "paper-U15G5.yaml")[inst.name]["mission_time_s"]
    incumbent = greedy_plan(inst)
    plain = column_generation(inst, FlightLabelling(inst), incumbent, deadline=None).bound
    cut = column_generation(inst, FlightLabelling(inst), incumbent, deadline=None, subset_rows=300).bound
    assert plain < 0.97 * optimum
    assert cut == pytest.approx(optimum, rel=1e-6)


@pytest.mark.parametrize("seed, subset_rows", [(11, False), (3, True)])
def test_pricing_rule_matches_the_lp_reduced_costs(seed, subset_rows):
    """The prize/constant decomposition of the duals, cuts included, is HiGHS's reduced cost;
    with subset-row cuts (U15G5-3's LP violates some), their penalties too."""
    inst = paper("U15G5", seed)
    lab = FlightLabelling(inst)
    rmp = LabelMaster(inst, lab.rnps, lab.n_bits, inst.start_index)
    rmp.add_columns(plan_found(inst, greedy_plan(inst)))
    for _ in range(400):
        _, x, duals = rmp.solve()
        prize, const = rmp.prices(duals)
        found, _ = lab.price(prize, const, -1e-6, per_pair=3,
                             subset_rows=rmp.subset_row_prices(duals) if rmp.subset_rows else None)
        if len(found):
            rmp.add_columns(found)
        elif not rmp.add_cuts(rmp.separate(x)) and not (
                subset_rows and rmp.add_subset_rows(rmp.separate_subset_rows(x, lab.aoi_bits))):
            break
    assert rmp.cuts and bool(rmp.subset_rows) == subset_rows
    _, _, duals = rmp.solve()
    if subset_rows:
        assert (duals[rmp.sr_rows] <= 0).all() and (duals[rmp.sr_rows] < 0).any()
    highs = np.asarray(rmp.h.getSolution().col_dual)[rmp.first_col:]
    np.testing.assert_allclose(rmp.reduced_costs(duals), highs, atol=1e-6 * float(rmp.cols.cost.max()))


def _plan_rows(inst, plan):
    """A plan's sorties as (start positions, end positions, cover masks), and the root's position."""
    found = plan_found(inst, plan)
    bits = TargetBits.of(inst)
    cover = np.array([sum(1 << b for b in (*found.flight[k], *found.walk_cover[k]))
                      | bits.mask([int(found.start[k]), int(found.end[k])]) for k in range(len(found))],
                     dtype=np.uint64)
    rnps = list(inst.rnp_indices)
    sp = np.array([rnps.index(int(v)) for v in found.start], dtype=np.int64)
    ep = np.array([rnps.index(int(v)) for v in found.end], dtype=np.int64)
    return sp, ep, cover, rnps.index(inst.start_index)


@pytest.mark.parametrize("k", range(len(INSTANCES)))
def test_cuts_hold_for_every_optimal_plan(k):
    """The cover-connectivity rows are satisfied by the brute force's optimal plan, and none is separated."""
    inst = INSTANCES[k]
    _, plan = brute_force(inst)
    sp, ep, cover, root = _plan_rows(inst, plan)
    n_bits, g = len(TargetBits.of(inst).node_of), len(inst.rnp_indices)
    every = [(bit, mask) for bit in range(n_bits) for mask in range(1, 1 << g) if not mask >> root & 1]
    if not every or not len(sp):
        return
    assert (cuts.coefficients(sp, ep, lambda b: has_bit(cover, b), every).sum(axis=1) >= 1).all()
    x = np.ones(len(sp))
    assert not cuts.separate(sp, ep, lambda idx: bits_matrix(cover[idx], n_bits), x, n_rnps=g, root_pos=root,
                             lhs=_lhs_of(sp, ep, cover, x))


# ---------------------------------------------------------------- price and enumerate, and the solver
def test_a_capped_listing_still_gives_a_valid_bound():
    """With too many gap columns, delta shrinks and the bound is z + delta at most."""
    inst = paper("U15G5", 2)
    optimum = exact_solve(inst).objective_s
    lab = FlightLabelling(inst)
    incumbent = greedy_plan(inst)
    generated = column_generation(inst, lab, incumbent, deadline=None)
    plan, bound, proven, info = price_and_enumerate(inst, lab, generated, incumbent, deadline=None,
                                                    heuristic_share=0.0, max_columns=1000)
    assert info["gap_rounds"] and all(r["columns"] <= 1000 for r in info["gap_rounds"])
    assert info["gap_delta_s"] < evaluate(inst, incumbent).mission_time_s - generated.bound
    assert generated.bound <= bound <= optimum * (1 + 1e-9)
    if proven:
        assert plan is not None and math.isclose(evaluate(inst, plan).mission_time_s, optimum, rel_tol=1e-6)


def test_a_milp_out_of_its_time_share_sends_delta_down():
    """A MILP its share of the time cannot finish (here: no time at all) is treated like an
    overflowing listing: delta is halved, and the bound stays valid."""
    inst = paper("U15G5", 2)
    optimum = exact_solve(inst).objective_s
    lab = FlightLabelling(inst)
    incumbent = greedy_plan(inst)
    generated = column_generation(inst, lab, incumbent, deadline=None)
    plan, bound, proven, info = price_and_enumerate(inst, lab, generated, incumbent,
                                                    deadline=time.perf_counter() + 600, heuristic_share=0.0,
                                                    milp_share=0.0)
    deltas = [r["delta_s"] for r in info["gap_rounds"]]
    assert len(deltas) >= 3 and not any(r["proven"] for r in info["gap_rounds"])
    assert all(math.isclose(b, a / 2) for a, b in zip(deltas, deltas[1:]))
    assert not proven and generated.bound <= bound <= optimum * (1 + 1e-9)


@pytest.fixture
def refuse_enumeration(monkeypatch):
    """A call that makes ``coroute_solvers.exact`` refuse its full column enumeration, as on a large mission."""
    import coroute_solvers.exact as exact

    def refuse(instance, **kw):
        raise TooLarge("forced")

    def apply():
        monkeypatch.setattr(exact, "enumerate_columns", refuse)
        return exact

    return apply


def test_solve_takes_the_pricing_path_when_enumeration_is_too_large(refuse_enumeration):
    inst = paper("U15G5", 3)
    optimum = exact_solve(inst).objective_s  # by enumeration, before it is refused
    result = refuse_enumeration().solve(inst, stop=TimeLimit(120))
    assert result.status == Status.OPTIMAL and "price and enumerate" in result.info["method"]
    assert math.isclose(result.objective_s, optimum, rel_tol=1e-6)
    assert len(result.plan) <= len(inst.target_indices) + len(inst.rnp_indices)  # no idle sorties
    progress = result.info["progress"]
    assert progress and all(b <= optimum * (1 + 1e-9) <= u * (1 + 1e-9) for _, b, u in progress)
    assert [t for t, _, _ in progress] == sorted(t for t, _, _ in progress)


def test_partly_charged_starts_are_left_to_the_other_paths():
    inst = random_instance(7, n_aoi=3, n_rnp=2, start_energy=0.5)
    with pytest.raises(TooLarge, match="partly charged"):
        FlightLabelling(inst)


def test_lower_bound_prices_when_enumeration_is_too_large(refuse_enumeration):
    inst = paper("U15G5", 11)
    optimum = exact_solve(inst).objective_s  # by enumeration, before it is refused
    bound = refuse_enumeration().lower_bound(inst, time_limit_s=120)
    assert math.isclose(bound, optimum, rel_tol=1e-6)  # price and enumerate closes the gap here


@pytest.mark.parametrize("size, limit", [("U30G10", 3.0), ("U45G15", 8.0)])
def test_a_short_time_limit_is_kept_with_a_valid_bound(size, limit):
    """The deadline is checked inside every long loop: the solve returns near its limit, timed out,
    with a bound below the best known plan. (The assertion is generous: the rule is max(1 s, 5 %),
    and a shared machine can stall a process for seconds.)"""
    from coroute.bench.best_known import read_best_known

    inst = paper(size, 0)
    exact_solve(inst, stop=TimeLimit(limit))  # compile and cache the kernels first: that is not what is timed
    result = exact_solve(inst, stop=TimeLimit(limit))
    assert result.runtime_s <= limit + 10
    assert result.feasible and result.status in (Status.TIMEOUT, Status.OPTIMAL)
    best = read_best_known(Path(__file__).resolve().parent.parent / "instances" / "best_known"
                           / f"paper-{size}.yaml").get(inst.name)
    upper = best["mission_time_s"] if best else result.objective_s
    assert 0 < result.lower_bound_s <= upper * (1 + 1e-9)
