"""The ``toursplit`` solver: giant tours, an exact split into sorties, a late-acceptance local search.

A solution is a giant tour: an order of the targets. Its cost is that of its optimal
split (:mod:`.split`): the best cut into sorties with the best take-off and landing RNPs
(with many RNPs the search prices candidates with the granular split, :mod:`.granular`).
The search (:mod:`.search`) improves the tour with sortie-level ruin, recreate and local
search (:mod:`.localsearch`) and block moves (:mod:`.moves`), restarts from crossovers of
an elite pool, and finishes every promising best tour with an exact split and a polish
(:mod:`.polish`). The plan it returns is scored by the evaluator.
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
    check_number,
    check_parameters,
    time_limit_of,
)

from .data import SplitData
from .moves import DEFAULT_ODDS, MoveOdds
from .search import Settings, search

NAME = "toursplit"
#: With ``detours=None``, the search splits with UGV detours while targets x RNPs^2 is at
#: most this (U15G5: 475, on; U30G10: 3900, off): beyond, the time is better spent on iterations.
_DETOUR_WORK = 2_000
#: With ``granular=None``, the search prices candidates with the granular split, with this
#: many RNPs per anchor, on missions with more RNPs than ``2 * _GRANULAR + 2`` (U30G10 on).
_GRANULAR = 3
#: The default stop: this many iterations without a new best per target, at most this
#: many iterations per target (and never fewer than the floors).
_STALL_PER_TARGET, _STALL_FLOOR = 250, 10_000
_ITERATIONS_PER_TARGET, _ITERATIONS_FLOOR = 2_500, 100_000
#: What :func:`solve` accepts besides ``instance``, ``seed`` and ``stop``.
_PARAMETERS = ("initial_plan", "max_remove", "penalty", "blink", "history", "block_share", "restart_after",
               "granular", "detours", "odds", "neighbours", "pool")


def default_stop(instance: Instance) -> StoppingCriterion:
    """The stop of ``solve(instance)``: iteration-based (a default run repeats on any machine), sized by the mission.

    ``AnyOf(NoImprovement(max(10000, 250 n)), IterationLimit(max(100000, 2500 n)))`` for
    ``n`` targets: the search stops once it has gone a long while, relative to the
    mission, without a better plan (U15G5: 10,000 iterations, about 0.5 s; U75G25:
    25,000; U300G28: 82,000).
    """
    n = sum(1 for t in instance.target_indices if t != instance.start_index)  # SplitData's targets
    return AnyOf(NoImprovement(max(_STALL_FLOOR, _STALL_PER_TARGET * n)),
                 IterationLimit(max(_ITERATIONS_FLOOR, _ITERATIONS_PER_TARGET * n)))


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
    granular: int | None = None,
    detours: bool | None = None,
    odds: MoveOdds = DEFAULT_ODDS,
    neighbours: int = 12,
    pool: int = 8,
    **params,
) -> SolveResult:
    """Plan ``instance`` with the tour-split local search.

    Parameters
    ----------
    instance
        The mission.
    seed
        Seed of ``numpy.random.default_rng``; with an iteration-based ``stop`` the same
        seed gives the same plan, and a later stop never a worse one.
    stop
        When to stop; ``None`` means :func:`default_stop` of the instance.
    initial_plan
        A plan whose visiting order seeds the search (its missing targets are added by
        cheapest insertion); default: a nearest-neighbour tour from the start.
    max_remove
        Most targets removed per ruin (default ``clip(n // 4, 4, 10)`` of ``n`` targets).
    penalty
        Seconds of cost per second of flight beyond a sortie's battery, in recreate and
        local search (so that a sortie may overfill and the split cut it).
    blink
        Probability of skipping an insertion place (diversity).
    history
        A fixed late-acceptance history length. Default: one that grows with the
        iterations done (one entry per 20 of them, doubled when due, from 50 to 1000),
        never with the budget.
    block_share
        Share of iterations that move or reverse whole runs of the tour
        (:func:`.moves.block_move`) instead of the sortie-level moves.
    restart_after
        After this many iterations without a new best (and every as many more), start a
        new phase from a crossover of the elite pool or from the best tour kicked; 0
        never restarts.
    granular
        ``k > 0``: the search prices candidates with the granular split over the ``k``
        RNPs nearest each cut's anchors (an upper bound on the exact split, far faster on
        many RNPs); 0: with the exact split. ``None`` (default): 3 when the mission has
        more than 8 RNPs, else 0. Finished plans are split exactly either way.
    detours
        Let the split send the UGV out of its way through one RNP target of a sortie
        (``start -> w -> end``) when that covers RNPs the UAV would otherwise fly to.
        ``True``: in every exact split; ``False``: never (shortest UGV paths only);
        ``None`` (default): in the finished plans always, and during the search on small
        missions priced exactly (targets x RNPs^2 <= 2000: U15G5, the field and RARP
        missions).
    odds
        The odds of the moves' random choices (:class:`.moves.MoveOdds`: which ruin
        operator, which reinsertion order, where a block move cuts); a mapping of some
        of its fields is accepted.
    neighbours
        ``K`` of the granular neighbourhoods: the nearest targets each target is tried
        next to, in recreate and local search.
    pool
        How many good, diverse tours the elite pool keeps for crossovers.

    Returns
    -------
    SolveResult
        Scored by :func:`coroute.evaluate`; ``info`` holds ``iterations``,
        ``split_cost_s`` (the search's price of its best tour, at least the plan's
        mission time) and ``finished`` (how many tours were split exactly and polished).

    Raises
    ------
    SolverParameterError
        Naming a parameter it does not take, or a bad value of one above.
    """
    check_parameters(NAME, params, accepted=_PARAMETERS)
    if initial_plan is not None and not isinstance(initial_plan, Plan):
        raise SolverParameterError(NAME, "initial_plan", f"must be a Plan (got {type(initial_plan).__name__})")
    if detours is not None and not isinstance(detours, bool):
        raise SolverParameterError(NAME, "detours", f"must be true, false or None (got {detours!r})")
    data = SplitData.of(instance)
    n, m = data.n_targets, len(data.rnps)
    if max_remove is None:
        max_remove = int(np.clip(n // 4, 4, 10))
    else:
        max_remove = check_number(NAME, "max_remove", max_remove, minimum=1, integer=True)
    if granular is None:
        granular = _GRANULAR if m > 2 * _GRANULAR + 2 else 0
    else:
        granular = check_number(NAME, "granular", granular, minimum=0, integer=True)
    longest = None if history is None else check_number(NAME, "history", history, minimum=1, integer=True)
    search_detours = (n * m ** 2 <= _DETOUR_WORK and not granular) if detours is None else detours
    settings = Settings(
        max_remove=max(1, min(n, max_remove)),
        penalty=check_number(NAME, "penalty", penalty, minimum=0.0),
        blink=check_number(NAME, "blink", blink, minimum=0.0, maximum=1.0),
        neighbours=check_number(NAME, "neighbours", neighbours, minimum=1, integer=True),
        odds=_checked_odds(odds),
        block_share=check_number(NAME, "block_share", block_share, minimum=0.0, maximum=1.0),
        restart_after=check_number(NAME, "restart_after", restart_after, minimum=0, integer=True),
        pool=check_number(NAME, "pool", pool, minimum=2, integer=True),
        granular=granular, detours=bool(search_detours), final_detours=detours is not False,
        **({} if longest is None else {"shortest": longest, "longest": longest}),
    )
    clock = SearchClock(default_stop(instance) if stop is None else stop)
    outcome = search(instance, data, _initial_tour(instance, data, initial_plan), settings,
                     np.random.default_rng(seed), clock)
    plan = None
    if outcome.sorties is not None:
        ids = instance.ids
        plan = Plan(tuple(Sortie(ids([s])[0], ids(v), ids([e])[0], ids(w)) for s, v, e, w in outcome.sorties))
    limit = time_limit_of(clock.stop)
    return SolveResult.of(
        instance, plan, solver=NAME, runtime_s=clock.elapsed_s, seed=seed,
        timed_out=limit is not None and clock.elapsed_s >= limit, trace=outcome.trace,
        info={"iterations": outcome.iterations, "split_cost_s": outcome.split_cost_s, "finished": outcome.finished},
    )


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
    for group in (("random_ruin", "related_ruin", "sortie_ruin"), ("far_first", "near_first")):
        # Shares of one draw: name the first odds at which their sum passes 1.
        shares = [getattr(odds, name) for name in group]
        for k, name in enumerate(group):
            if sum(shares[:k + 1]) > 1.0:
                raise SolverParameterError(NAME, f"odds.{name}", f"{' + '.join('odds.' + g for g in group)} "
                                                                 f"must be at most 1 (got {sum(shares):g})")
    return MoveOdds(*(float(v) for v in odds))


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
