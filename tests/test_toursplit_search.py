"""toursplit's search loop: the anytime property, repeatability, feasible plans from every pricing."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from strategies import instances

from coroute import Plan, Sortie, evaluate
from coroute.generate import paper
from coroute.solver import IterationLimit, SearchClock
from coroute_solvers.toursplit.data import SplitData
from coroute_solvers.toursplit.search import History, Settings, search


def run(instance, iterations: int, seed: int = 0, **overrides):
    """A search of ``iterations`` iterations from the tour that visits the targets in index order."""
    data = SplitData.of(instance)
    n = data.n_targets
    settings_ = Settings(max_remove=max(1, min(n, 6)), **overrides)
    return search(instance, data, np.arange(n, dtype=np.int64), settings_, np.random.default_rng(seed),
                  SearchClock(IterationLimit(iterations)))


def points(outcome) -> list[tuple[int, float]]:
    """The trace without its clock times."""
    return [(p.iteration, p.objective_s) for p in outcome.trace]


def plan_of(instance, sorties) -> Plan:
    ids = instance.ids
    return Plan(tuple(Sortie(ids([a])[0], ids(v), ids([e])[0], ids(w)) for a, v, e, w in sorties))


@pytest.mark.parametrize("instance, overrides", [
    (paper("U15G5", 3), {"detours": True}),
    (paper("U45G15", 1), {"granular": 3}),
])
def test_later_iteration_checkpoints_are_never_worse(instance, overrides):
    # One schedule, whatever the stop: a run stopped after N iterations is the longer
    # run's prefix, so its plan is what the longer run had at N, and no checkpoint is worse.
    checkpoints = (40, 160, 640)
    outcomes = [run(instance, n, restart_after=100, **overrides) for n in checkpoints]
    objectives = [o.objective_s for o in outcomes]
    assert objectives == sorted(objectives, reverse=True)
    longest = outcomes[-1]
    for n, outcome in zip(checkpoints, outcomes, strict=True):
        prefix = [p for p in points(longest) if p[0] < n]
        assert prefix == points(outcome)
        assert outcome.objective_s == prefix[-1][1]


def test_history_grows_with_the_iterations_not_the_budget():
    history = History(100.0, shortest=4, longest=16, per_entry=10)
    lengths = []
    for iteration in range(400):
        history.grow(iteration)
        lengths.append(len(history.costs))
    assert lengths[0] == 4 and lengths[79] == 4 and lengths[80] == 8 and lengths[160] == 16 and lengths[-1] == 16
    assert (history.costs == 100.0).all()


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances(max_aoi=8, max_rnp=5, max_road=2))
def test_every_pricing_gives_a_feasible_plan_that_repeats(instance):
    for overrides in ({}, {"granular": 1}, {"detours": True, "final_detours": True}):
        first = run(instance, 60, seed=3, restart_after=20, **overrides)
        if not first.sorties and not SplitData.of(instance).n_targets:
            continue
        report = evaluate(instance, plan_of(instance, first.sorties))
        assert report.feasible and report.uncovered == ()
        assert report.mission_time_s == pytest.approx(first.objective_s, rel=1e-9)
        assert first.objective_s <= first.split_cost_s * (1 + 1e-9)
        again = run(instance, 60, seed=3, restart_after=20, **overrides)
        assert again.sorties == first.sorties
        assert points(again) == points(first)
