"""maini's time limit counts from the start of the solve and a run it cuts says so (status timeout)."""

from __future__ import annotations

from coroute.generate import paper
from coroute.solver import IterationLimit, Status, TimeLimit, solve


def test_a_cut_run_is_a_timeout_and_its_trace_starts_with_the_solve():
    instance = paper("U15G5", seed=3)
    cut = solve(instance, "maini", seed=0, stop=TimeLimit(1e-9))  # over before the local search starts
    assert cut.feasible and cut.status is Status.TIMEOUT
    assert cut.info["improve_iterations"] == 0
    free = solve(instance, "maini", seed=0, stop=IterationLimit(10**6))  # the search ends at a local optimum
    assert free.status is Status.FEASIBLE
    assert [p.iteration for p in free.trace] == sorted(p.iteration for p in free.trace)
    assert all(0 < p.elapsed_s <= free.runtime_s for p in free.trace)
