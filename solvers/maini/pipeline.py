"""Maini et al.'s hierarchical heuristic, "UGV first, UAV second", as a coroute solver.

K. Maini, K. Sundar, M. Singh, S. Rathinam, P. B. Sujit, "Cooperative Aerial-Ground
Vehicle Route Planning With Fuel Constraints for Coverage Applications", IEEE
Transactions on Aerospace and Electronic Systems, 2019. The three stages:

1. :mod:`.cover` — a minimum set of refuelling stops putting every target in reach;
2. :mod:`.ugv_route` — the UGV's road route over those stops;
3. :mod:`.uav_route` — the UAV's fuel-constrained route refuelling only at those stops,
   refined by :mod:`.improve` (local search on the UAV's order, the stops held fixed).

``docs/baselines.md`` records the choices made where the paper leaves them open. When a
stage fails the solver does not crash: it returns the shared fallback plan
(:mod:`coroute_solvers.common.fallback`) and says so in ``SolveResult.info["fallback"]``.
"""

from __future__ import annotations

import time

from coroute.evaluate import evaluate
from coroute.model import Instance
from coroute.plan import Plan, Sortie
from coroute.solver import (
    IterationLimit,
    SearchClock,
    SolveResult,
    SolverParameterError,
    StoppingCriterion,
    TracePoint,
    check_number,
    check_parameters,
    time_limit_of,
)
from coroute.tables import Tables
from coroute_solvers.common import fallback_result

from .cover import refuel_stops
from .improve import improve_order
from .uav_route import uav_route
from .ugv_route import ugv_route

SOLVER_NAME = "maini"
#: Splits the stage-3 local search may evaluate when no stopping criterion is given.
IMPROVE_ITERATIONS = 1000


def _plan_of(instance: Instance, sorties) -> Plan:
    ids = instance.ids
    return Plan(tuple(Sortie(ids([s])[0], ids(v), ids([e])[0], ids(w)) for s, v, e, w in sorties))


def solve(instance: Instance, *, seed: int = 0, stop: StoppingCriterion | None = None,
          improve: bool = True, improve_iterations: int = IMPROVE_ITERATIONS, max_skip: int = 0,
          **params) -> SolveResult:
    """Plan with Maini et al.'s three-stage heuristic.

    Parameters
    ----------
    instance
        The mission.
    seed
        CP-SAT's random seed (stage 1) and the order in which stage 3's local search
        tries the targets.
    stop
        Stops stage 3's local search (one iteration = one split evaluated; it also ends
        at a local optimum); its time limit, if any, also caps CP-SAT's wall time.
        ``None``: at most ``improve_iterations`` iterations, so the plan depends on the
        seed alone.
    improve
        Run stage 3's local search (:mod:`.improve`); ``False`` gives the purely
        constructive pipeline.
    improve_iterations
        The local search's iteration budget when ``stop`` is None.
    max_skip
        Let a transit sortie run past up to this many stops (the UGV drives through them
        without stopping). 0, the default, keeps the paper's rule: each sortie joins two
        consecutive stops or stays at one.
    **params
        Unknown parameters are rejected (:class:`~coroute.solver.SolverParameterError`, as
        are bad values of the ones above).

    Returns
    -------
    SolveResult
        Scored by the evaluator. ``info`` holds ``stops`` (stage 1's cover, ids),
        ``cover_method``, ``cover_optimal``, ``ugv_stops`` (the final stop sequence),
        ``inserted_stops`` (stops stage 2 added so that every hop is flyable), ``cover_s``
        (stage 1's seconds), ``constructed_s`` (stage 3's mission time before the local
        search), ``improve_iterations`` and ``improvements`` (the search's splits evaluated
        and moves taken) and ``fallback`` (None, or a :class:`~coroute_solvers.common.Fallback`:
        the failing stage, the reason and the fallback used). The trace has the constructed
        plan at iteration 0, then each improvement.
    """
    check_parameters(SOLVER_NAME, params, accepted=("improve", "improve_iterations", "max_skip"))
    if not isinstance(improve, bool):
        raise SolverParameterError(SOLVER_NAME, "improve", f"must be true or false (got {improve!r})")
    improve_iterations = check_number(SOLVER_NAME, "improve_iterations", improve_iterations, minimum=0, integer=True)
    max_skip = check_number(SOLVER_NAME, "max_skip", max_skip, minimum=0, integer=True)
    # One clock for the whole solve: a time limit counts from here, not from the local search's start
    # (stage 1's CP-SAT may use up to the limit itself).
    clock = SearchClock(stop if stop is not None else IterationLimit(improve_iterations))
    started = clock.started
    limit = time_limit_of(stop)
    timed_out = False
    info: dict = {"fallback": None}
    stage = "cover"
    plan = None
    trace: list[TracePoint] = []
    try:
        cover = refuel_stops(instance, seed=seed, max_time_s=limit)
        info.update(stops=list(instance.ids(cover.stops)), cover_method=cover.method, cover_optimal=cover.optimal,
                    cover_s=time.perf_counter() - started)
        if cover.method != "cp-sat":
            info["cover_note"] = "CP-SAT found no cover; greedy set cover used"
        stage = "ugv_route"
        order = ugv_route(instance, cover.stops)
        stage = "uav_route"
        route = uav_route(instance, order, max_skip=max_skip)
        info.update(ugv_stops=list(instance.ids(route.stops)), inserted_stops=len(route.stops) - len(cover.stops),
                    constructed_s=route.mission_time_s)
        sorties = route.sorties
        trace = [TracePoint(time.perf_counter() - started, 0, route.mission_time_s)]
        if improve:
            stage = "improve"
            total, better, _, found = improve_order(instance, list(route.stops), list(route.sequence),
                                                    Tables.of(instance).rule, clock=clock, seed=seed,
                                                    max_skip=max_skip)
            trace += found
            if total < route.mission_time_s:
                sorties = better
            info.update(improve_iterations=clock.iterations, improvements=len(found))
        timed_out = limit is not None and clock.elapsed_s >= limit
        stage = "plan"
        plan = _plan_of(instance, sorties)
        evaluation = evaluate(instance, plan)
        if not evaluation.feasible:
            kinds = sorted({v.kind.value for v in evaluation.violations})
            raise RuntimeError(f"the pipeline's plan is infeasible ({', '.join(kinds)})")
    except Exception as error:  # noqa: BLE001 - a failing stage must yield a fallback plan, never a crash
        return fallback_result(instance, solver=SOLVER_NAME, stage=stage, reason=f"{type(error).__name__}: {error}",
                               started=started, seed=seed, info=info)
    runtime = time.perf_counter() - started
    return SolveResult.of(instance, plan, solver=SOLVER_NAME, runtime_s=runtime, seed=seed, timed_out=timed_out,
                          trace=trace, info=info)
