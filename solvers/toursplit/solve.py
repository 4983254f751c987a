"""The ``toursplit`` solver: a late-acceptance ruin-and-recreate search over giant tours.

A solution is a giant tour: an order of the targets. Its cost is that of its optimal
split (:mod:`.split`): the best cut into sorties with the best take-off/landing RNPs.
Each iteration ruins and recreates the incumbent tour (:mod:`.recreate`) and prices the
candidate by a split; late acceptance hill climbing (Burke & Bykov 2017) decides
whether it becomes the incumbent. The best tour found is split once more, polished
(:mod:`.polish`) and scored by the evaluator.
"""

from __future__ import annotations

import math

import numpy as np

from coroute.model import Instance
from coroute.plan import Plan, Sortie
from coroute.solver import (
    AnyOf,
    IterationLimit,
    NoImprovement,
    SearchClock,
    SolveResult,
    SolverParameterError,
    StoppingCriterion,
    TracePoint,
    check_number,
    check_parameters,
    iteration_limit_of,
    time_limit_of,
)

from .data import INF, SplitData
from .polish import polish
from .recreate import DEFAULT_ODDS, MoveOdds, block_move, odds_array, ruin_recreate
from .split import first_difference, rows_of, sorties_of, split, split_table_of

NAME = "toursplit"
#: Late-acceptance history: one entry per this many iterations of the budget, within bounds.
_ITERATIONS_PER_ENTRY, _SHORTEST_HISTORY, _LONGEST_HISTORY = 20, 50, 1000
#: Iterations timed before a time-limited run sizes its history.
_PROBE_ITERATIONS = 20
#: With ``detours=None``, the search splits with UGV detours while targets x RNPs^2 is at
#: most this (U15G5: 475, on; U30G10: 3900, off): beyond, the time is better spent on iterations.
_DETOUR_WORK = 2_000
#: How many candidate splits are remembered (the cache only saves time, never changes a result).
_CACHE_SIZE = 50_000
#: The default stop: iteration-based, so a default run repeats exactly on any machine.
DEFAULT_STOP = AnyOf(NoImprovement(4_000), IterationLimit(50_000))


def solve(
    instance: Instance,
    *,
    seed: int = 0,
    stop: StoppingCriterion | None = None,
    initial_plan: Plan | None = None,
    max_remove: int | None = None,
    penalty: float = 1.0,
    blink: float = 0.01,
    history: int | None = None,
    block_share: float = 0.3,
    restart_after: int = 1500,
    granular: int = 0,
    detours: bool | None = None,
    odds: MoveOdds = DEFAULT_ODDS,
    **params,
) -> SolveResult:
    """Plan ``instance`` with the tour-split ruin-and-recreate search.

    Parameters
    ----------
    instance
        The mission.
    seed
        Seed of ``numpy.random.default_rng``; with an iteration-based ``stop`` the same
        seed gives the same plan.
    stop
        When to stop; ``None`` means :data:`DEFAULT_STOP` (4,000 iterations without
        a new best, at most 50,000): about 0.3 s of CPU on U15G5, 4 s on U45G15 and
        20 s on U75G25.
    initial_plan
        A plan whose visiting order seeds the search (its missing targets are added by
        cheapest insertion); default: a nearest-neighbour tour from the start.
    max_remove
        Most targets removed per ruin (default ``clip(n // 4, 4, 25)``).
    penalty
        Weight on flight beyond one battery when reinserting (per second over).
    blink
        Probability of skipping an insertion position (diversity).
    history
        Late-acceptance history length. Default: one entry per 20 iterations of the
        budget, between 50 and 1000: the ``IterationLimit`` in ``stop`` if any, else
        1000; under a time limit, the iterations it affords, estimated after the first
        20 (so short runs descend fast and long ones explore).
    block_share
        Share of iterations that move or reverse whole runs of the tour
        (:func:`.recreate.block_move`) instead of ruin and recreate.
    granular
        0 (default): the search prices candidates with the exact split. ``k > 0``: with
        a granular split whose take-offs are restricted to the ``k`` RNPs nearest each
        block's first target (an upper bound, ``m / k`` times faster: more iterations
        on large ``m``); the best tour is split exactly at the end either way.
    detours
        Let the split send the UGV out of its way through one RNP target of a sortie
        (``start -> w -> end``) when that covers RNPs the UAV would otherwise fly to.
        ``True``: in every split; ``False``: never (shortest UGV paths only); ``None``
        (default): in the final split of the best tour always, and during the search
        on small instances (targets x RNPs^2 <= 2000, e.g. U15G5 but not U30G10: on
        larger ones the split's doubled cost buys fewer iterations than detours gain).
    restart_after
        After this many iterations without a new best (and every as many more), go
        back to the best tour, kick it (a block move and a ruin of a third of the
        targets) and restart the late-acceptance history there; 0 never restarts.
    odds
        The odds of the moves' random choices (:class:`.recreate.MoveOdds`: which ruin
        operator, which reinsertion order, where a block move cuts).

    Returns
    -------
    SolveResult
        Scored by :func:`coroute.evaluate`; ``info`` holds ``iterations``,
        ``split_cost_s`` (the best tour's split) and ``polish_gain_s``.

    Raises
    ------
    SolverParameterError
        Naming a parameter it does not take, or a bad value of one above.
    """
    check_parameters(NAME, params, accepted=_PARAMETERS)
    max_remove = None if max_remove is None else check_number(NAME, "max_remove", max_remove, minimum=1, integer=True)
    history = None if history is None else check_number(NAME, "history", history, minimum=1, integer=True)
    penalty = check_number(NAME, "penalty", penalty, minimum=0.0)
    blink = check_number(NAME, "blink", blink, minimum=0.0, maximum=1.0)
    block_share = check_number(NAME, "block_share", block_share, minimum=0.0, maximum=1.0)
    restart_after = check_number(NAME, "restart_after", restart_after, minimum=0, integer=True)
    granular = check_number(NAME, "granular", granular, minimum=0, integer=True)
    if detours is not None and not isinstance(detours, bool):
        raise SolverParameterError(NAME, "detours", f"must be true, false or None (got {detours!r})")
    if initial_plan is not None and not isinstance(initial_plan, Plan):
        raise SolverParameterError(NAME, "initial_plan", f"must be a Plan (got {type(initial_plan).__name__})")
    odds = _checked_odds(odds)
    clock = SearchClock(DEFAULT_STOP if stop is None else stop)
    rng = np.random.default_rng(seed)
    data = SplitData.of(instance)
    n = data.n_targets
    final_detours = detours is not False
    detours = (n * len(data.rnps) ** 2 <= _DETOUR_WORK) if detours is None else detours
    tour = _initial_tour(instance, data, initial_plan)
    cost, table = split_table_of(data, tour, granular, detours=detours)
    rows = rows_of(data, cost, table)
    best_tour, best_cost, best_rows = tour, cost, rows
    trace = [TracePoint(clock.elapsed_s, 0, cost)] if cost < INF else []
    if n >= 2:
        k_max = max_remove if max_remove is not None else int(np.clip(n // 4, 4, 25))
        k_max = max(1, min(n, k_max))
        length = history if history is not None else _history_for(iteration_limit_of(clock.stop))
        late = np.full(max(1, length), cost)
        sized = history is not None or time_limit_of(clock.stop) is None
        moves = odds_array(odds)

        def ruin(candidate, candidate_rows, move_seed, most):
            return ruin_recreate(tour=candidate, rows=candidate_rows, seed=move_seed, max_remove=most, penalty=penalty,
                                 blink=blink, odds=moves, target_fly=data.target_fly,
                                 rnp_target_fly=data.rnp_target_fly, rnp_fly=data.rnp_fly, on_path=data.on_path,
                                 neighbours=data.neighbours, rule=data.rule_array)

        # Small tours come back often: remember the split costs of recent candidates.
        cache = {tour.tobytes(): cost}
        kick_remove = max(k_max, n // 3)

        def price(candidate):
            # The incumbent's split table is reused up to the first target where they differ.
            return split_table_of(data, candidate, granular, first_difference(candidate, tour), table, detours)

        while not clock.done():
            move_seed = int(rng.integers(1, 2**63 - 1))
            stale = clock.since_improvement
            if restart_after and stale and stale % restart_after == 0:
                # Stuck: restart from the best tour, kicked hard, with a fresh history.
                candidate = block_move(best_tour, best_rows, move_seed, moves)
                kicked_rows = split(data, candidate, granular, detours)[1]
                candidate = ruin(candidate, kicked_rows, move_seed + 1, kick_remove)
                cost, table = split_table_of(data, candidate, granular, detours=detours)
                tour, rows = candidate, rows_of(data, cost, table)
                late[:] = cost
            elif rng.random() < block_share or cost >= INF:
                # (An order with no feasible split has no sorties to ruin: reorder it.)
                candidate = block_move(tour, rows, move_seed, moves)
            else:
                candidate = ruin(tour, rows, move_seed, k_max)
            key = candidate.tobytes()
            c, c_table = cache.get(key), None
            if c is None:
                c, c_table = price(candidate)
                if len(cache) >= _CACHE_SIZE:
                    cache.clear()
                cache[key] = c
            if not sized and clock.iterations == _PROBE_ITERATIONS:
                # A time limit: size the history for the iterations that it affords.
                per_iteration = clock.elapsed_s / _PROBE_ITERATIONS
                affordable = (time_limit_of(clock.stop) - clock.elapsed_s) / max(per_iteration, 1e-9)
                budget = iteration_limit_of(clock.stop)
                late = np.full(_history_for(min(affordable, budget) if budget else affordable), cost)
                sized = True
            slot = clock.iterations % len(late)
            if c < cost or c <= late[slot]:
                if c_table is None:  # seen before: rebuild its table
                    c, c_table = price(candidate)
                tour, cost, table = candidate, c, c_table
                rows = rows_of(data, cost, table)
            if cost < late[slot]:
                late[slot] = cost
            improved = cost < best_cost * (1 - 1e-12)
            if improved:
                best_tour, best_cost, best_rows = tour, cost, rows
                trace.append(TracePoint(clock.elapsed_s, clock.iterations + 1, cost))
            clock.tick(improved)

    plan, objective = None, math.inf
    split_cost = best_cost
    if best_cost < INF:
        _, rows = split(data, best_tour, 0, final_detours)
        sorties = sorties_of(data, best_tour, rows)
        sorties, objective = polish(instance, sorties)
        ids = instance.ids
        plan = Plan(tuple(Sortie(ids([s])[0], ids(v), ids([e])[0], ids(w)) for s, v, e, w in sorties))
        if objective < best_cost * (1 - 1e-12):
            trace.append(TracePoint(clock.elapsed_s, clock.iterations, objective))
    return SolveResult.of(
        instance, plan, solver=NAME, runtime_s=clock.elapsed_s, seed=seed,
        timed_out=_hit_time_limit(clock), trace=trace,
        info={"iterations": clock.iterations, "split_cost_s": split_cost,
              "polish_gain_s": split_cost - objective if plan is not None else 0.0},
    )


#: What :func:`solve` accepts besides ``instance``, ``seed`` and ``stop``.
_PARAMETERS = ("initial_plan", "max_remove", "penalty", "blink", "history", "block_share", "restart_after",
               "granular", "detours", "odds")


def _checked_odds(odds) -> MoveOdds:
    """``odds`` as :class:`MoveOdds` (a mapping of some of its fields is accepted), each a probability."""
    if isinstance(odds, dict):
        unknown = sorted(set(odds) - set(MoveOdds._fields))
        if unknown:
            raise SolverParameterError(NAME, f"odds.{unknown[0]}", "is not one of the move odds", MoveOdds._fields)
        odds = MoveOdds(**odds)
    if not isinstance(odds, MoveOdds):
        raise SolverParameterError(NAME, "odds", f"must be a MoveOdds (got {type(odds).__name__})")
    for name in MoveOdds._fields:
        check_number(NAME, f"odds.{name}", getattr(odds, name), minimum=0.0, maximum=1.0)
    for a, b in (("random_ruin", "related_ruin"), ("far_first", "near_first")):
        if getattr(odds, a) + getattr(odds, b) > 1.0:
            raise SolverParameterError(NAME, f"odds.{b}", f"odds.{a} + odds.{b} must be at most 1 "
                                                          f"(got {getattr(odds, a) + getattr(odds, b):g})")
    return MoveOdds(*(float(v) for v in odds))


def _history_for(budget: float | None) -> int:
    if budget is None:
        return _LONGEST_HISTORY
    return int(np.clip(budget // _ITERATIONS_PER_ENTRY, _SHORTEST_HISTORY, _LONGEST_HISTORY))


def _hit_time_limit(clock: SearchClock) -> bool:
    limit = time_limit_of(clock.stop)
    return limit is not None and clock.elapsed_s >= limit


def _initial_tour(instance: Instance, data: SplitData, plan: Plan | None) -> np.ndarray:
    """The starting tour: ``plan``'s visiting order completed by cheapest insertion, or nearest neighbour."""
    n = data.n_targets
    position = {int(t): k for k, t in enumerate(data.targets)}
    order: list[int] = []
    if plan is not None:
        for sortie in plan.sorties:
            for v in sortie.visits:
                k = position.get(instance.index.get(v, -1))
                if k is not None and k not in order:
                    order.append(k)
    if not order and n:
        start = data.rnp_target_fly[data.start]
        here, left = int(np.argmin(start)), set(range(n))
        order.append(here)
        left.discard(here)
        while left:
            here = min(left, key=lambda t: (data.target_fly[here, t], t))
            order.append(here)
            left.discard(here)
    start_leg = data.rnp_target_fly[data.start]
    for t in range(n):
        if t in order:
            continue
        if order:
            legs = [data.target_fly[a, b] for a, b in zip(order, order[1:], strict=False)]
            ends = [start_leg[order[0]], *legs, start_leg[order[-1]]]
        else:
            ends = [0.0]
        best_q, best_delta = 0, math.inf
        for q in range(len(order) + 1):
            a = start_leg[t] if q == 0 else data.target_fly[order[q - 1], t]
            b = start_leg[t] if q == len(order) else data.target_fly[t, order[q]]
            delta = a + b - ends[q]
            if delta < best_delta:
                best_q, best_delta = q, delta
        order.insert(best_q, t)
    return np.array(order, dtype=np.int64)
