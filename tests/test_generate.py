"""Tests of the instance families (``coroute.generate``) against docs/model.md "Instance families"."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse.csgraph import minimum_spanning_tree

import coroute.generate as generate_module
from coroute import Instance, quick_mission_time
from coroute.generate import (
    FAMILIES,
    MILE_M,
    PAPER_SIZES,
    field,
    generate,
    paper,
    parse_size,
    rarp,
    uniform,
)
from coroute.tables import SortieRule, recharge_time

BRANCH_ENDS = ("R6", "R17", "R27")
SEEDS = range(30)


def _rnp_ids(instance: Instance) -> set[str]:
    return {instance.nodes[i].id for i in instance.rnp_indices}


def _min_separation_m(instance: Instance) -> float:
    fly = instance.fly_m.copy()
    np.fill_diagonal(fly, np.inf)
    return float(fly.min())


# ---------------------------------------------------------------------------- paper
@pytest.mark.parametrize("size", PAPER_SIZES)
def test_paper_instances_follow_the_distribution(size):
    n_aoi, n_rnp = parse_size(size)
    for seed in SEEDS:
        ins = paper(size, seed)
        road = [n for n in ins.nodes if n.on_road]
        assert len(road) == 28
        assert sorted(int(n.id[1:]) for n in road) == list(range(28))
        rnps = _rnp_ids(ins)
        assert len(rnps) == n_rnp and len(ins.aoi_indices) == n_aoi
        assert set(BRANCH_ENDS) <= rnps
        assert ins.depot in rnps
        assert ins.rnp_targets and ins.target_indices == ins.aoi_indices + ins.rnp_indices
        assert len(ins.roads) == 27
        # Every AOI within 7 km of a chosen RNP, up to the 0.01 mi rounding of both ends.
        near = ins.fly_m[np.ix_(ins.aoi_indices, ins.rnp_indices)].min(axis=1)
        assert near.max() <= 7000.0 + 30.0
        assert _min_separation_m(ins) > 0.0
        # Positions are whole hundredths of a mile.
        hundredths = ins.xy / MILE_M * 100
        assert np.allclose(hundredths, np.rint(hundredths), atol=1e-6)
        assert ins.mission.name == f"{size}-{seed:04d}"
        assert (ins.mission.family, ins.mission.seed) == ("paper", seed)


def test_paper_constants_are_those_of_model_md():
    ins = paper("U15G5", 3)
    assert ins.uav.speed_mps == pytest.approx(33 * 0.3048)
    assert ins.ugv.speed_mps == pytest.approx(15 * 0.3048)
    assert (ins.uav.battery_j, ins.uav.power_w, ins.uav.wait_power_w, ins.uav.safety_factor) == (287_700, 198, 0, 1)
    assert ins.uav.endurance_s == pytest.approx(1453, abs=1)
    assert (ins.recharge.fixed_s, ins.recharge.rate_w) == (0, 311)
    assert recharge_time(SortieRule.of(ins), ins.uav.battery_j) == pytest.approx(925, abs=1)


def test_paper_road_is_the_csv_road_in_metres():
    ins = paper("U15G5", 0)
    assert (ins.node("N0").x, ins.node("N0").y) == pytest.approx((3.73 * MILE_M, 4.97 * MILE_M))
    assert (ins.node("R6").x, ins.node("R6").y) == pytest.approx((1.86 * MILE_M, 4.97 * MILE_M))
    assert (ins.node("R27").x, ins.node("R27").y) == pytest.approx((6.21 * MILE_M, 3.11 * MILE_M))
    edges = {frozenset((int(r.a[1:]), int(r.b[1:]))) for r in ins.roads}
    assert frozenset((0, 7)) in edges and frozenset((0, 18)) in edges and frozenset((16, 17)) in edges


def test_paper_is_deterministic_and_seeds_differ():
    assert paper("U30G10", 11) == paper("U30G10", 11)
    assert paper("U30G10", 11).xy.tolist() == paper("U30G10", 11).xy.tolist()
    draws = {tuple(map(tuple, paper("U15G5", s).xy.tolist())) for s in range(20)}
    assert len(draws) == 20


def test_paper_draws_cover_every_candidate_and_depot():
    seen_rnps, depots = set(), set()
    for seed in range(30):
        ins = paper("U45G15", seed)
        seen_rnps |= _rnp_ids(ins)
        depots.add(ins.depot)
    assert len(seen_rnps) == 28
    assert len(depots) > 5


def test_paper_flight_lower_bound_is_in_the_expected_range():
    """docs/model.md: the MST bound averages about 60 min of flight for U15G5 (docs/families.md)."""
    bounds = []
    for seed in range(20):
        ins = paper("U15G5", seed)
        aois, rnps = list(ins.aoi_indices), list(ins.rnp_indices)
        n = len(aois)
        graph = np.zeros((n + 1, n + 1))
        graph[:n, :n] = ins.fly_m[np.ix_(aois, aois)]
        graph[:n, n] = graph[n, :n] = ins.fly_m[np.ix_(aois, rnps)].min(axis=1)
        bounds.append(minimum_spanning_tree(graph).sum() / ins.uav.speed_mps / 60)
    assert 45 < np.mean(bounds) < 75


@pytest.mark.parametrize("size", ["U15", "G5U15", "u15g5", "U15G", "UxG5", "", "U15G5 extra", "U-1G5"])
def test_malformed_sizes_error_clearly(size):
    with pytest.raises(ValueError, match="malformed size"):
        parse_size(size)
    with pytest.raises(ValueError, match="paper: malformed size"):
        paper(size, 0)
    with pytest.raises(ValueError, match="paper"):
        generate("paper", size=size)


@pytest.mark.parametrize("size", ["U15G2", "U15G29", "U0G5"])
def test_paper_sizes_out_of_range_error(size):
    with pytest.raises(ValueError, match=size):
        paper(size, 0)


def test_parse_size():
    assert parse_size("U15G5") == (15, 5)
    assert parse_size("U75G25") == (75, 25)


# ---------------------------------------------------------------------------- field
def test_field_has_the_trial_properties():
    for seed in range(8):
        ins = field(seed)
        assert len(ins.aoi_indices) == 6 and len(ins.rnp_indices) == 5
        assert sum(n.kind == "road" for n in ins.nodes) == 2
        assert ins.uav.endurance_s == pytest.approx(100.0)
        assert ins.uav.safety_factor == 0.9
        assert ins.uav.usable_j / ins.uav.power_w == pytest.approx(90.0)
        assert ins.uav.wait_power_w == ins.uav.power_w
        assert (ins.recharge.fixed_s, ins.recharge.rate_w) == (30.0, math.inf)
        assert not ins.rnp_targets
        assert ins.depot == "R0"
        assert ((ins.xy >= 0) & (ins.xy <= 50)).all()
        assert ins.mission.name == f"field-{seed:04d}" and ins.mission.family == "field"
        assert _min_separation_m(ins) >= 3.0


def test_field_missions_need_more_than_one_sortie():
    for seed in range(3):
        ins = field(seed)
        depot = ins.depot_index
        for order in itertools.permutations(ins.aoi_indices):
            for end in ins.rnp_indices:
                assert quick_mission_time(ins, [(depot, order, end)]) == math.inf


def test_field_is_deterministic():
    assert field(4) == field(4)
    assert field(4) != field(5)


# ---------------------------------------------------------------------------- rarp
@pytest.mark.parametrize("scenario", [0, 1, 2])
def test_rarp_scenarios_have_risky_sorties(scenario):
    ins = rarp(scenario)
    assert len(ins.aoi_indices) == 10 and len(ins.rnp_indices) == 8
    assert ins.uav.endurance_s == pytest.approx(100.0) and ins.uav.safety_factor == 0.9
    assert ins.uav.wait_power_w == ins.uav.power_w
    assert ins.recharge.rate_w == math.inf and ins.recharge.fixed_s > 0
    assert ins.mission.name == f"rarp-S{scenario}"
    rnps = list(ins.rnp_indices)
    fly_s = ins.fly_m / ins.uav.speed_mps
    # Shortest flight of any sortie a -> AOI -> b, over RNPs a and b.
    serve = [min(fly_s[a, t] + fly_s[t, b] for a in rnps for b in rnps) for t in ins.aoi_indices]
    remote = [s for s in serve if s > 64.0]
    assert len(remote) == 2 and all(s <= 72.0 for s in remote)
    # Every AOI stays servable within the 90 s budget when the UAV flies 15 % slower than planned.
    assert max(serve) / 0.85 <= 90.0 - 5.0


def test_rarp_is_fixed_and_scenarios_differ():
    assert rarp(1) == rarp(1)
    assert len({tuple(map(tuple, rarp(s).xy.tolist())) for s in range(3)}) == 3


@pytest.mark.parametrize("scenario", [-1, 3, "0", 1.0, True])
def test_rarp_unknown_scenario_errors(scenario):
    with pytest.raises(ValueError, match="rarp scenario"):
        rarp(scenario)


# ---------------------------------------------------------------------------- uniform
@pytest.mark.parametrize("road", ["tree", "grid"])
def test_uniform_counts_and_defaults(road):
    ins = uniform(n_aoi=7, n_rnp=3, n_road=5, road=road, seed=2)
    assert len(ins.aoi_indices) == 7 and len(ins.rnp_indices) == 3
    assert sum(n.kind == "road" for n in ins.nodes) == 5
    assert ((ins.xy >= 0) & (ins.xy <= 10_000)).all()
    assert ins.uav.speed_mps == pytest.approx(33 * 0.3048) and ins.recharge.rate_w == 311
    assert ins.rnp_targets
    if road == "tree":
        assert len(ins.roads) == 7
    else:  # 8 nodes on a 3-column lattice: rows of 3, 3, 2
        assert len(ins.roads) == 10
        assert len({round(n.x, 6) for n in ins.nodes if n.on_road}) == 3


def test_uniform_overrides_apply_and_unknown_ones_error():
    ins = uniform(seed=1, uav_speed_mps=20.0, safety_factor=0.9, wait_power_w=198.0, rate_w=math.inf,
                  fixed_s=60.0, ugv_speed_mps=5.0, rnp_targets=False)
    assert (ins.uav.speed_mps, ins.uav.safety_factor, ins.uav.wait_power_w) == (20.0, 0.9, 198.0)
    assert (ins.recharge.fixed_s, ins.recharge.rate_w, ins.ugv.speed_mps) == (60.0, math.inf, 5.0)
    assert not ins.rnp_targets
    with pytest.raises(ValueError, match="unknown override 'speed'"):
        uniform(speed=3.0)


def test_uniform_redraws_until_servable_and_gives_up_clearly(monkeypatch):
    # A short battery: the first draw leaves some AOI unservable, a later one does not.
    kwargs = dict(n_aoi=10, n_rnp=2, n_road=0, side_m=10_000, seed=0, battery_j=150_000.0)
    assert isinstance(uniform(**kwargs), Instance)
    monkeypatch.setattr(generate_module, "MAX_ATTEMPTS", 1)
    with pytest.raises(ValueError, match="no valid instance in 1 draws"):
        uniform(**kwargs)
    monkeypatch.undo()
    with pytest.raises(ValueError, match="cannot be served"):
        uniform(n_aoi=5, n_rnp=2, n_road=0, side_m=10_000, seed=0, battery_j=100.0)


@pytest.mark.parametrize("kwargs", [dict(n_rnp=0), dict(n_aoi=-1), dict(road="ring"), dict(side_m=0),
                                    dict(seed=-1), dict(n_road=1.5)])
def test_uniform_bad_arguments_error(kwargs):
    with pytest.raises(ValueError, match="uniform|seed"):
        uniform(**kwargs)


@settings(max_examples=25, deadline=None)
@given(n_aoi=st.integers(0, 8), n_rnp=st.integers(1, 5), n_road=st.integers(0, 5),
       road=st.sampled_from(["tree", "grid"]), seed=st.integers(0, 10_000))
def test_uniform_is_deterministic_with_the_stated_counts(n_aoi, n_rnp, n_road, road, seed):
    kwargs = dict(n_aoi=n_aoi, n_rnp=n_rnp, n_road=n_road, road=road, side_m=5_000, seed=seed)
    ins = uniform(**kwargs)
    assert ins == uniform(**kwargs)
    assert (len(ins.aoi_indices), len(ins.rnp_indices), len(ins.nodes)) == (n_aoi, n_rnp, n_aoi + n_rnp + n_road)
    assert len(ins.roads) >= n_rnp + n_road - 1
    assert ins.depot in _rnp_ids(ins)


# ---------------------------------------------------------------------------- generate
def test_generate_suite_uses_consecutive_seeds():
    suite = generate("paper", size="U30G10", count=3, seed=5)
    assert [i.name for i in suite] == ["U30G10-0005", "U30G10-0006", "U30G10-0007"]
    assert suite[1] == paper("U30G10", 6)
    assert generate("paper")[0] == paper("U15G5", 0)
    assert generate("field", count=2, seed=3) == [field(3), field(4)]
    assert generate("uniform", size="U5G3", seed=2, road="grid") == [uniform(5, 3, road="grid", seed=2)]
    assert generate("paper", count=0) == []


def test_generate_rarp_picks_scenarios():
    assert [i.name for i in generate("rarp", count=3)] == ["rarp-S0", "rarp-S1", "rarp-S2"]
    assert generate("rarp", size="S2") == [rarp(2)]
    assert generate("rarp", size="1") == [rarp(1)]
    with pytest.raises(ValueError, match="rarp"):
        generate("rarp", count=4)
    with pytest.raises(ValueError, match="rarp: unknown scenario size 'S7'"):
        generate("rarp", size="S7")


def test_generate_rejects_unknown_family_and_arguments():
    with pytest.raises(ValueError, match="unknown instance family 'papers'"):
        generate("papers")
    with pytest.raises(ValueError, match="field"):
        generate("field", size="U6G5")
    with pytest.raises(ValueError, match="count"):
        generate("paper", count=-1)
    with pytest.raises(ValueError, match="uniform: malformed size"):
        generate("uniform", size="10x4")


def test_families_registry():
    assert set(FAMILIES) == {"paper", "field", "rarp", "uniform"}
    for name, family in FAMILIES.items():
        assert family.name == name and family.description
        assert isinstance(generate(name)[0], Instance)
