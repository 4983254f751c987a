"""The exact solver: same optimum as an independent brute force, valid bounds, time-outs, warm starts."""

from __future__ import annotations

import math

import pytest
from exact_bruteforce import brute_force
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import instances, random_instance

from coroute import UAV, UGV, Instance, InstanceError, Node, Plan, Recharge, Road, Sortie, evaluate, solve
from coroute.solver import SolverParameterError, Status, TimeLimit
from coroute_solvers.exact import lower_bound
from coroute_solvers.exact import solve as exact_solve
from coroute_solvers.exact.columns import enumerate_columns
from coroute_solvers.exact.master import dual_bound
from coroute_solvers.exact.relaxation import flight_bound, spread_aois, subset_bound, subset_instance

REL = 1e-6


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= REL * max(1.0, abs(a), abs(b))


# ---------------------------------------------------------------- a hand-checked instance
def line_instance(**changes) -> Instance:
    """Depot R0 at x=0, RNP R1 at x=100 (road straight between them), AOI A0 at (50, 50).

    UAV 10 m/s, 100 W, 2000 J (20 s endurance); UGV 5 m/s; landed waits; recharge 50 W.
    """
    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 100, 0), Node("A0", "aoi", 50, 50))
    params = dict(nodes=nodes, roads=(Road("R0", "R1"),), depot="R0",
                  uav=UAV(speed_mps=10, battery_j=2000, power_w=100, wait_power_w=0),
                  ugv=UGV(speed_mps=5), recharge=Recharge(fixed_s=0, rate_w=50), rnp_targets=False)
    params.update(changes)
    return Instance(**params)


def test_hand_checked_loop():
    # Out and back to A0: 2 * 70.71 m = 14.14 s, 1414.2 J -> recharge 28.28 s; total 42.43 s.
    result = exact_solve(line_instance())
    loop = 2 * math.hypot(50, 50) / 10
    assert result.status == Status.OPTIMAL
    assert result.objective_s == pytest.approx(loop + 100 * loop / 50)
    assert result.plan.sorties[0].visits == ("A0",)


def test_hand_checked_rnp_target_by_ugv_detour():
    # With R1 a target, the best plan flies R0 -> A0 -> R1 (14.14 s) while the UGV drives
    # R0 -> R1 (20 s): max 20 s + recharge 28.28 s = 48.28 s, against a loop plus a hop.
    result = exact_solve(line_instance(rnp_targets=True))
    fly = 2 * math.hypot(50, 50) / 10
    assert result.status == Status.OPTIMAL
    assert result.objective_s == pytest.approx(max(fly, 20.0) + 100 * fly / 50)
    assert (result.plan.sorties[0].start, result.plan.sorties[-1].end) == ("R0", "R1")


def test_nothing_to_cover_is_an_empty_plan():
    inst = line_instance(nodes=(Node("R0", "rnp", 0, 0), Node("R1", "rnp", 100, 0)))
    result = exact_solve(inst)
    assert result.status == Status.OPTIMAL and result.objective_s == 0.0 and len(result.plan) == 0


# ---------------------------------------------------------------- against the brute force
def _feature_grid():
    """36 tiny configurations cycling through every model feature."""
    configs = []
    for k in range(36):
        configs.append(dict(
            n_aoi=1 + k % 4, n_rnp=1 + (k // 2) % 3, n_road=k % 3, rnp_targets=k % 2 == 0,
            hover=(k // 3) % 2 == 1, rate_w=[50.0, math.inf, 20.0][k % 3], fixed_s=[0.0, 15.0][(k // 4) % 2],
            alpha=[1.0, 0.9][(k // 6) % 2], explicit_lengths=(k // 5) % 2 == 0,
            start_energy=[None, 0.5, None, 1.0, 0.2][k % 5],
        ))
    return configs


def _instance_of(k: int, config: dict) -> Instance:
    for seed in range(100 * k, 100 * k + 100):
        try:
            return random_instance(seed, **config)
        except InstanceError:
            continue
    raise AssertionError("no valid draw")


@pytest.mark.parametrize("k,config", list(enumerate(_feature_grid())))
def test_same_optimum_as_brute_force(k, config):
    inst = _instance_of(k, config)
    expected, plan = brute_force(inst)
    assert plan is not None and evaluate(inst, plan).feasible
    assert _close(evaluate(inst, plan).mission_time_s, expected)  # the brute force scores as the evaluator does
    result = exact_solve(inst)
    assert result.status == Status.OPTIMAL
    assert result.evaluation.feasible
    assert _close(result.objective_s, expected), (result.objective_s, expected)
    assert result.lower_bound_s <= result.objective_s * (1 + 1e-12)
    assert flight_bound(inst) <= expected * (1 + 1e-9)


def test_grid_covers_every_feature():
    insts = [_instance_of(k, c) for k, c in enumerate(_feature_grid())]
    assert {i.rnp_targets for i in insts} == {True, False}
    assert {i.uav.wait_power_w > 0 for i in insts} == {True, False}
    assert {math.isinf(i.recharge.rate_w) for i in insts} == {True, False}
    assert {i.recharge.fixed_s > 0 for i in insts} == {True, False}
    assert {i.uav.safety_factor < 1 for i in insts} == {True, False}
    assert {i.initial_deficit_j > 0 for i in insts} == {True, False}
    assert any(n.kind == "road" for i in insts for n in i.nodes)
    assert any(r.length_m is not None for i in insts for r in i.roads)
    assert len(insts) >= 30


def test_detour_columns_are_used_where_they_pay():
    # Some optimum of the grid drives the UGV through an RNP waypoint (a detour) or covers an RNP by road.
    found = False
    for k, config in enumerate(_feature_grid()):
        if not config["rnp_targets"]:
            continue
        cols = enumerate_columns(_instance_of(k, config))
        found |= bool((cols.driven > 0).any())
    assert found


# ---------------------------------------------------------------- bounds and time-outs
@settings(max_examples=25, deadline=None)
@given(instances(max_aoi=4, max_rnp=3, max_road=2))
def test_bound_never_exceeds_the_optimum(inst):
    result = exact_solve(inst)
    assert result.status == Status.OPTIMAL
    assert lower_bound(inst) <= result.objective_s * (1 + 1e-9)
    assert flight_bound(inst) <= result.objective_s * (1 + 1e-9)


def _paper_like(seed: int = 3) -> Instance:
    return random_instance(seed, n_aoi=8, n_rnp=4, n_road=3, rnp_targets=True, side=3000.0)


def test_forced_timeout_returns_a_feasible_plan_and_a_bound():
    inst = _paper_like()
    result = exact_solve(inst, stop=TimeLimit(1e-4))
    assert result.status == Status.TIMEOUT
    assert result.evaluation.feasible
    assert result.lower_bound_s is not None and 0 < result.lower_bound_s <= result.objective_s


def test_warm_start_is_kept_when_time_runs_out():
    inst = line_instance(rnp_targets=True)
    best = exact_solve(inst).plan
    result = exact_solve(inst, stop=TimeLimit(1e-6), initial_plan=best)
    assert _close(result.objective_s, evaluate(inst, best).mission_time_s)


def test_warm_start_never_makes_it_worse():
    inst = _instance_of(4, _feature_grid()[4])
    cold = exact_solve(inst)
    warm = exact_solve(inst, initial_plan=cold.plan)
    assert warm.status == Status.OPTIMAL and _close(warm.objective_s, cold.objective_s)


def test_registered_and_rescored_through_coroute_solve():
    result = solve(line_instance(), "exact", seed=1)
    assert result.solver == "exact" and result.status == Status.OPTIMAL


def test_lower_bound_with_time_limit_is_valid():
    inst = _paper_like()
    opt = exact_solve(inst).objective_s
    assert 0 < lower_bound(inst, time_limit_s=1e-4) <= opt * (1 + 1e-9)


@pytest.mark.parametrize("k", [3, 7, 10, 15, 22])
def test_subset_bound_never_exceeds_the_optimum(k):
    inst = _instance_of(k, _feature_grid()[k])
    optimum, _ = brute_force(inst)
    n_aoi = len(inst.aoi_indices)
    sub = subset_instance(inst, spread_aois(inst, n_aoi - 1))
    assert len(sub.aoi_indices) == n_aoi - 1
    assert exact_solve(sub).objective_s <= optimum * (1 + 1e-9)
    bound, steps = subset_bound(inst, deadline=None, first=1, step=1)
    assert bound <= optimum * (1 + 1e-9)
    assert [s["aois"] for s in steps] == list(range(1, n_aoi))


def test_too_large_falls_back_to_subset_bound(monkeypatch):
    import coroute_solvers.exact as exact
    from coroute_solvers.exact.columns import TooLarge

    inst = _paper_like()
    optimum = exact_solve(inst).objective_s
    real = exact.enumerate_columns

    def refuse_full(instance, **kw):
        if len(instance.aoi_indices) == len(inst.aoi_indices):
            raise TooLarge("forced")
        return real(instance, **kw)

    def refuse_space(instance, *args, **kw):
        raise TooLarge("forced")

    monkeypatch.setattr(exact, "enumerate_columns", refuse_full)
    monkeypatch.setattr("coroute_solvers.exact.pricing.FlightLabelling", refuse_space)
    result = exact.solve(inst, stop=TimeLimit(60))
    assert result.status == Status.TIMEOUT and result.evaluation.feasible
    assert "subset bound" in result.info["method"]
    assert flight_bound(inst) <= result.lower_bound_s <= optimum * (1 + 1e-9)


# ---------------------------------------------------------------- bad input
def test_rejects_waiting_dearer_than_flying():
    inst = line_instance(uav=UAV(speed_mps=10, battery_j=2000, power_w=100, wait_power_w=150))
    with pytest.raises(ValueError, match="wait_power_w"):
        exact_solve(inst)
    with pytest.raises(ValueError, match="wait_power_w"):
        lower_bound(inst)


def test_rejects_unknown_parameters():
    with pytest.raises(SolverParameterError, match="bogus"):
        exact_solve(line_instance(), bogus=1)


@given(st.integers(0, 3))
@settings(max_examples=4, deadline=None)
def test_infeasible_start_plan_is_ignored(shift):
    # An initial plan that does not cover everything is not taken as the incumbent.
    inst = line_instance(rnp_targets=True)
    bad = Plan((Sortie("R0", (), "R0"),) * (shift + 1))
    result = exact_solve(inst, initial_plan=bad)
    assert result.status == Status.OPTIMAL and result.evaluation.feasible


def test_a_missing_dual_bound_reads_as_none_reached():
    """SCIP stopped before its first LP reports no bound (pandas.NA): that is -inf, not a crash."""
    import pandas as pd

    assert dual_bound(pd.NA) == -math.inf and dual_bound(float("nan")) == -math.inf and dual_bound(None) == -math.inf
    assert dual_bound(12.5) == 12.5 and dual_bound(math.inf) == math.inf
