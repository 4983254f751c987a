"""The toursplit search: late acceptance over split tours, restarted from crossovers of an elite pool.

One *iteration* makes one candidate tour from the incumbent and prices it with a split:

- most iterations ruin and recreate the incumbent's sorties and run a granular local
  search on them (:func:`.localsearch.improve`);
- a share ``block_share`` moves or reverses whole runs of sorties instead
  (:func:`.moves.block_move`), which changes where the UGV drives.

The split is exact (:mod:`.split`, with UGV detours on small instances) or, with many
RNPs, granular (:mod:`.granular`: the few RNPs near each cut). Late acceptance hill
climbing (Burke & Bykov 2017) decides whether the candidate becomes the incumbent; its
history grows with the iterations done (one entry per ``per_entry`` iterations, doubled
when due, between ``shortest`` and ``longest``), never with the budget: the schedule of
a seeded run does not depend on when it will be stopped, so stopping later never ends
worse.

When the best tour has not improved for ``restart_after`` iterations (and every as many
more), the phase ends: its best tour joins an elite pool (:mod:`.population`), and the
next phase starts from an ordered crossover of two pool members (:mod:`.crossover`), or,
every other time and while the pool is small, from the best tour kicked (a block move
and a large ruin).

Every new best tour that may beat the best plan so far is *finished*: split exactly
(with detours unless they are off; the table of the last finished tour is reused on their
common prefix) and polished (:mod:`.polish`), and the result kept if it is the best plan
yet. What the search returns is that plan, so that for one seed the
plan after ``N`` iterations is never worse than after fewer: the anytime property.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from coroute.model import Instance
from coroute.solver import SearchClock, TracePoint

from .crossover import ordered_crossover
from .data import INF, SplitData
from .localsearch import improve
from .moves import DEFAULT_ODDS, MoveOdds, block_move, odds_array
from .polish import polish
from .population import ElitePool
from .split import first_difference, rows_of, sorties_of, split_table_of

#: How many candidate splits are remembered (the cache only saves time, never changes a result).
_CACHE_SIZE = 50_000


@dataclass(frozen=True)
class Settings:
    """The search's parameters (``solve`` documents them)."""

    max_remove: int
    penalty: float = 1.0
    blink: float = 0.01
    neighbours: int = 12
    odds: MoveOdds = DEFAULT_ODDS
    block_share: float = 0.3
    shortest: int = 50
    longest: int = 1000
    per_entry: int = 20
    restart_after: int = 1500
    granular: int = 0
    detours: bool = False
    final_detours: bool = True
    pool: int = 8
    finish_margin: float = 0.005


@dataclass
class Outcome:
    """What a search found: the best plan, how, and when."""

    sorties: list | None
    objective_s: float
    split_cost_s: float
    iterations: int
    trace: list[TracePoint]
    finished: int


class Pricer:
    """Prices tours with the split the settings ask for, reusing the incumbent's table on a common prefix."""

    def __init__(self, data: SplitData, granular: int, detours: bool):
        self.data, self.granular, self.detours = data, granular, detours

    def table(self, tour: np.ndarray, start: int = 0, previous=None):
        return split_table_of(self.data, tour, self.granular, start, previous, self.detours)

    def rows(self, cost: float, table) -> np.ndarray:
        return rows_of(self.data, cost, table)


class History:
    """Late-acceptance history whose length follows the iterations done, not the budget."""

    def __init__(self, cost: float, shortest: int, longest: int, per_entry: int):
        self.costs = np.full(max(1, shortest), cost)
        self.longest, self.per_entry = max(1, longest), max(1, per_entry)

    def grow(self, iteration: int) -> None:
        """Double the history when the iterations done call for twice its length."""
        if len(self.costs) < self.longest and iteration >= 2 * len(self.costs) * self.per_entry:
            self.costs = np.concatenate((self.costs, self.costs))[:self.longest]

    def slot(self, iteration: int) -> int:
        return iteration % len(self.costs)

    def reset(self, cost: float) -> None:
        self.costs[:] = cost


class Finisher:
    """Finishes tours: the plan of each is its exact split (with UGV detours unless ``detours`` is false), polished.

    Consecutive new best tours often share a prefix, so each exact split reuses the
    previous one's table on it (equal to a fresh split, :func:`.split.split_table_of`).
    """

    def __init__(self, instance: Instance, data: SplitData, detours: bool):
        self.instance, self.data, self.detours = instance, data, detours
        self.tour: np.ndarray | None = None
        self.table = None

    def __call__(self, tour: np.ndarray) -> tuple[list, float]:
        """The polished plan of ``tour`` and its mission time (:func:`.polish.polish`'s result)."""
        start = 0 if self.tour is None else first_difference(tour, self.tour)
        cost, table = split_table_of(self.data, tour, 0, start, self.table, self.detours)
        self.tour, self.table = tour, table
        return polish(self.instance, sorties_of(self.data, tour, rows_of(self.data, cost, table)))


def search(instance: Instance, data: SplitData, tour: np.ndarray, settings: Settings, rng: np.random.Generator,
           clock: SearchClock, on_plan: Callable[[float], None] | None = None) -> Outcome:
    """Improve ``tour`` until ``clock`` says stop; see the module docstring."""
    s = settings
    n = data.n_targets
    pricer = Pricer(data, s.granular, s.detours)
    cost, table = pricer.table(tour)
    rows = pricer.rows(cost, table)
    best_tour, best_cost, best_rows = tour, cost, rows
    plan, objective, finished = None, math.inf, 0
    finish = Finisher(instance, data, s.final_detours)
    trace: list[TracePoint] = []

    def consider(candidate: np.ndarray, search_cost: float, always: bool = False) -> None:
        """Finish a new best tour if it may beat the best plan, and keep the plan if it does."""
        nonlocal plan, objective, finished
        if not always and search_cost >= objective * (1 + s.finish_margin):
            return
        sorties, value = finish(candidate)
        finished += 1
        if value < objective * (1 - 1e-12):
            plan, objective = sorties, value
            trace.append(TracePoint(clock.elapsed_s, clock.iterations, value))
            if on_plan is not None:
                on_plan(value)

    consider(tour, cost, always=True)  # the exact split may serve a tour that the search's split cannot
    if n < 2:
        return Outcome(plan, objective, best_cost, 0, trace, finished)
    odds = odds_array(s.odds)

    def neighbour(candidate: np.ndarray, candidate_rows: np.ndarray, move_seed: int, most: int) -> np.ndarray:
        return improve(tour=candidate, rows=candidate_rows, seed=move_seed, odds=odds, max_remove=most,
                       blink=s.blink, penalty=s.penalty, n_near=s.neighbours, stop_fly=data.stop_fly,
                       rnp_drive=data.rnp_drive, on_path=data.on_path, is_rnp=data.is_rnp,
                       neighbours=data.neighbours, rule=data.rule_array)

    history = History(cost, s.shortest, s.longest, s.per_entry)
    pool = ElitePool(s.pool)
    cache = {tour.tobytes(): cost}
    kick_remove = max(s.max_remove, n // 3)
    phase_tour, phase_cost = tour, cost
    restarts = 0

    while not clock.done():
        iteration = clock.iterations
        history.grow(iteration)
        move_seed = int(rng.integers(1, 2**63 - 1))
        stale = clock.since_improvement
        if s.restart_after and stale and stale % s.restart_after == 0:
            # The phase has stalled: keep its best, start the next one elsewhere.
            pool.add(phase_tour, phase_cost)
            restarts += 1
            if len(pool) >= 2 and (restarts % 2 == 0 or len(pool) >= s.pool):
                first, second = pool.parents(rng)
                candidate = ordered_crossover(first, second, move_seed)
            else:
                kicked = block_move(best_tour, best_rows, move_seed, odds)
                candidate = neighbour(kicked, pricer.rows(*pricer.table(kicked)), move_seed + 1, kick_remove)
            cost, table = pricer.table(candidate)
            tour, rows = candidate, pricer.rows(cost, table)
            phase_tour, phase_cost = tour, cost
            history.reset(cost)
        elif cost >= INF or rng.random() < s.block_share:
            # (A tour with no feasible split has no sorties to work on: reorder it.)
            candidate = block_move(tour, rows, move_seed, odds)
        else:
            candidate = neighbour(tour, rows, move_seed, s.max_remove)
        key = candidate.tobytes()
        c, c_table = cache.get(key), None
        if c is None:
            c, c_table = pricer.table(candidate, first_difference(candidate, tour), table)
            if len(cache) >= _CACHE_SIZE:
                cache.clear()
            cache[key] = c
        slot = history.slot(iteration)
        if c < cost or c <= history.costs[slot]:
            if c_table is None:  # seen before: rebuild its table (the incumbent's own, when it is the incumbent)
                same = first_difference(candidate, tour)
                c, c_table = (cost, table) if same == n else pricer.table(candidate, same, table)
            tour, cost, table = candidate, c, c_table
            rows = pricer.rows(cost, table)
        if cost < history.costs[slot]:
            history.costs[slot] = cost
        if cost < phase_cost:
            phase_tour, phase_cost = tour, cost
        improved = cost < best_cost * (1 - 1e-12)
        if improved:
            best_tour, best_cost, best_rows = tour, cost, rows
            consider(tour, cost)
        clock.tick(improved)
    return Outcome(plan, objective, best_cost, clock.iterations, trace, finished)
