"""Solver parameters: an unknown key or a bad value is a SolverParameterError naming it, never a crash deep inside."""

from __future__ import annotations

import pytest
from strategies import random_instance

from coroute import IterationLimit, SolverParameterError, solve
from coroute.cli import main
from coroute.io import write_state
from coroute.solver import check_number, check_parameters

INSTANCE = random_instance(3, n_aoi=3, n_rnp=2)


def refused(solver: str, **params) -> SolverParameterError:
    with pytest.raises(SolverParameterError) as err:
        solve(INSTANCE, solver, seed=0, stop=IterationLimit(5), **params)
    assert isinstance(err.value, ValueError)
    return err.value


@pytest.mark.parametrize("solver", ["greedy", "toursplit", "maini", "ortools", "exact"])
def test_an_unknown_parameter_is_named_with_the_accepted_ones(solver):
    if solver in ("maini", "ortools", "exact"):
        pytest.importorskip("ortools")
    error = refused(solver, colour="red")
    assert error.solver == solver and error.parameter == "colour"
    assert "'colour' is not a parameter of this solver" in str(error)
    if solver != "greedy":
        assert error.accepted and str(error).endswith(f"(accepted: {', '.join(error.accepted)})")


@pytest.mark.parametrize(("solver", "params", "parameter"), [
    ("toursplit", {"granular": "3"}, "granular"),  # was a numba typing error
    ("toursplit", {"granular": -1}, "granular"),
    ("toursplit", {"blink": 2.0}, "blink"),
    ("toursplit", {"max_remove": 0}, "max_remove"),
    ("toursplit", {"history": 2.5}, "history"),
    ("toursplit", {"restart_after": True}, "restart_after"),
    ("toursplit", {"detours": "yes"}, "detours"),
    ("toursplit", {"initial_plan": "greedy"}, "initial_plan"),
    ("toursplit", {"odds": {"random_ruin": 0.8, "related_ruin": 0.5}}, "odds.related_ruin"),
    ("toursplit", {"odds": {"sideways": 0.1}}, "odds.sideways"),
    ("toursplit", {"odds": (0.2, 0.3)}, "odds"),
    ("maini", {"improve_iterations": -1}, "improve_iterations"),
    ("maini", {"max_skip": 1.5}, "max_skip"),
    ("maini", {"improve": "no"}, "improve"),
    ("ortools", {"metaheuristic": "NOPE"}, "metaheuristic"),  # was reported as a success, by the fallback
    ("ortools", {"first_solution_strategy": "NOPE"}, "first_solution_strategy"),
    ("ortools", {"copies": 0}, "copies"),
    ("ortools", {"round_time_s": 0}, "round_time_s"),
    ("exact", {"log": "yes"}, "log"),
    ("exact", {"initial_plan": 3}, "initial_plan"),
])
def test_bad_values_are_named(solver, params, parameter):
    if solver in ("maini", "ortools", "exact"):
        pytest.importorskip("ortools")
    assert refused(solver, **params).parameter == parameter


def test_an_unknown_ortools_name_lists_the_known_ones():
    pytest.importorskip("ortools")
    error = refused("ortools", metaheuristic="NOPE")
    assert "GUIDED_LOCAL_SEARCH" in error.accepted and "GREEDY_DESCENT" in error.accepted


def test_good_values_still_solve():
    result = solve(INSTANCE, "toursplit", seed=0, stop=IterationLimit(5), granular=1, odds={"random_ruin": 0.5})
    assert result.feasible


def test_the_checks():
    check_parameters("s", {"a": 1}, accepted=("a", "b"))
    assert check_number("s", "n", 3.0, integer=True) == 3 and isinstance(check_number("s", "n", 3, integer=True), int)
    for bad in (float("inf"), float("nan"), None, "1", True):
        with pytest.raises(SolverParameterError, match="'n' must be a number"):
            check_number("s", "n", bad)
    with pytest.raises(SolverParameterError, match="must be > 0"):
        check_number("s", "n", 0, minimum=0.0, strict=True)


def test_the_cli_prints_one_line_and_exits_2(tmp_path, capsys):
    path = tmp_path / "m.yaml"
    write_state(INSTANCE, path)
    code = main(["solve", str(path), "--solver", "toursplit", "--iterations", "5", "--param", "granular=-2",
                 "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2
    assert err == "coroute: error: toursplit: parameter 'granular' must be >= 0 (got -2)\n"
