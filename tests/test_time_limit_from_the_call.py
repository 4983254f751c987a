"""A time limit counts from the ``solve`` call: loading the solver comes out of its budget."""

from __future__ import annotations

import time

import pytest

import coroute.solver as solver_module
from coroute.generate import paper
from coroute.solver import AnyOf, IterationLimit, NoImprovement, TimeLimit, less_time, solve


def test_less_time_takes_the_spent_time_off_every_time_limit():
    assert less_time(TimeLimit(5.0), 2.0) == TimeLimit(3.0)
    assert less_time(TimeLimit(1.0), 2.0) == TimeLimit(0.0)  # never below zero
    nested = AnyOf(TimeLimit(5.0), AnyOf(IterationLimit(10), TimeLimit(4.0)), NoImprovement(3))
    assert less_time(nested, 1.5) == AnyOf(TimeLimit(3.5), AnyOf(IterationLimit(10), TimeLimit(2.5)), NoImprovement(3))
    assert less_time(IterationLimit(7), 9.0) == IterationLimit(7)
    assert less_time(None, 1.0) is None
    assert less_time(TimeLimit(5.0), 0.0) == TimeLimit(5.0)


def test_a_slow_loading_solver_gets_what_is_left_of_the_limit(monkeypatch):
    seen = {}
    greedy = solver_module.get_solver("greedy")

    def slow_get_solver(name):
        time.sleep(0.3)  # as importing torch and a checkpoint's module would

        def run(instance, *, seed, stop, **params):
            seen["stop"] = stop
            return greedy(instance, seed=seed, stop=stop, **params)
        return run

    monkeypatch.setattr(solver_module, "get_solver", slow_get_solver)
    result = solve(paper("U15G5", 0), "greedy", stop=AnyOf(TimeLimit(5.0), IterationLimit(3)))
    limit, iterations = seen["stop"].criteria
    assert limit.seconds <= 4.7 and iterations == IterationLimit(3)
    assert result.feasible


@pytest.mark.parametrize("name", ["greedy", "toursplit", "maini", "ortools", "exact"])
def test_a_limit_used_up_before_the_solver_starts_still_gives_a_plan(name):
    result = solve(paper("U15G5", 1), name, stop=TimeLimit(0.0))
    assert result.plan is not None and result.feasible
