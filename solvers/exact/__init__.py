"""The exact solver: proven optima on small missions, valid lower bounds on large ones.

The mission is a walk of sorties from the start (the depot of a fresh mission); a
sortie's cost depends only on its start RNP, its end RNP and the targets it covers
(:mod:`.columns`). On a small mission the solver enumerates every non-dominated sortie
column with a dynamic program and solves a MILP over them (:mod:`.master`): cover every
target, chain the sorties into one trail from the start, with the cover-connectivity cuts
of :mod:`.cuts`. When the columns are too many to list (paper U30G10 and up), it prices
them instead (:mod:`.pricing`): column generation by labelling gives the LP bound, valid
at every step, and only the columns whose reduced cost fits in the gap to the incumbent
are listed for the MILP. The formulation and the argument for its exactness are in
``docs/exact.md``.

Registered as the ``exact`` solver and the ``exact`` bound provider.
"""

from __future__ import annotations

import math
import sys
import time

from coroute import __version__ as coroute_version
from coroute.evaluate import evaluate
from coroute.model import Instance
from coroute.plan import Plan
from coroute.solver import (
    SolveResult,
    SolverParameterError,
    StoppingCriterion,
    TracePoint,
    check_parameters,
    time_limit_of,
)

from .columns import OutOfTime, TooLarge, enumerate_columns
from .incumbent import greedy_plan
from .relaxation import flight_bound, subset_bound

__all__ = ["solve", "lower_bound", "SOLVER_VERSION"]

#: Version tag recorded with best-known solutions.
SOLVER_VERSION = f"exact-4 (coroute {coroute_version})"
#: Columns are listed outright only while a start's flight labels and a pair's (flight, walk)
#: pairs stay within these (every paper U15G5 mission does, in about a second; U30G10 is
#: refused within a second); beyond, the solver prices (:mod:`.pricing`).
ENUMERATION_LABELS = 100_000
ENUMERATION_PAIRS = 10_000_000


def _check(instance: Instance) -> None:
    if instance.uav.wait_power_w > instance.uav.power_w:
        raise ValueError("exact: needs uav.wait_power_w <= uav.power_w (waiting must not cost more than flying)")


def _better(instance: Instance, a: Plan | None, b: Plan | None) -> Plan | None:
    """The plan with the smaller evaluated mission time (feasible ones only)."""
    best, best_t = None, math.inf
    for p in (a, b):
        if p is None:
            continue
        ev = evaluate(instance, p)
        if ev.feasible and ev.mission_time_s < best_t:
            best, best_t = p, ev.mission_time_s
    return best


def solve(instance: Instance, *, seed: int = 0, stop: StoppingCriterion | None = None,
          initial_plan: Plan | None = None, log: bool = False, progress: bool = False,
          **params) -> SolveResult:
    """Solve ``instance`` to proven optimality, or return the best plan and bound by the time limit.

    Parameters
    ----------
    instance
        The mission (any instance of ``docs/model.md`` with ``wait_power_w <= power_w``).
    seed
        SCIP's random seed shift (a proven optimum's value does not depend on it).
    stop
        Only its time limit is used (:func:`coroute.solver.time_limit_of`); ``None`` runs
        until proven.
    initial_plan
        A feasible plan from any solver, taken as the incumbent (MILP start and fallback).
    log
        Print the LP and MILP solvers' logs.
    progress
        Print the bound, the incumbent and the gap as they improve (to stderr).

    Returns
    -------
    SolveResult
        Status ``optimal`` when the bound meets the objective (1e-6 relative),
        ``timeout`` when the time limit stopped it (best plan, best bound), ``infeasible``
        when no plan exists. ``info["progress"]`` lists ``(elapsed_s, bound_s,
        incumbent_s)`` at each improvement of either.
    """
    check_parameters("exact", params, accepted=("initial_plan", "log", "progress"))
    if initial_plan is not None and not isinstance(initial_plan, Plan):
        raise SolverParameterError("exact", "initial_plan", f"must be a Plan (got {type(initial_plan).__name__})")
    if not isinstance(log, bool):
        raise SolverParameterError("exact", "log", f"must be true or false (got {log!r})")
    if not isinstance(progress, bool):
        raise SolverParameterError("exact", "progress", f"must be true or false (got {progress!r})")
    _check(instance)
    started = time.perf_counter()
    limit = time_limit_of(stop)
    deadline = None if limit is None else started + limit
    incumbent = _better(instance, initial_plan, greedy_plan(instance))
    info: dict = {"version": SOLVER_VERSION, "progress": []}
    trace = []
    if incumbent is not None:
        trace.append(TracePoint(time.perf_counter() - started, 0, evaluate(instance, incumbent).mission_time_s))

    def on_progress(elapsed, bound, incumbent_s):
        if incumbent_s < trace[-1].objective_s * (1 - 1e-12):
            trace.append(TracePoint(elapsed, len(trace), incumbent_s))
        info["progress"].append((elapsed, bound, incumbent_s))
        if progress:
            gap = (incumbent_s - bound) / bound if bound > 0 else math.inf
            print(f"exact: {elapsed:8.1f} s  bound {bound / 60:10.3f} min  incumbent {incumbent_s / 60:10.3f} min  "
                  f"gap {100 * gap:8.3f} %", file=sys.stderr, flush=True)

    def result(plan, bound, timed_out):
        runtime = time.perf_counter() - started
        if plan is not None:
            objective = evaluate(instance, plan).mission_time_s
            if bound is not None and objective < bound <= objective * (1 + 1e-6):
                bound = objective  # equal within rounding; a larger excess is a bug SolveResult reports
        return SolveResult.of(instance, plan, solver="exact", runtime_s=runtime, seed=seed,
                              lower_bound_s=bound, timed_out=timed_out, trace=trace, info=info)

    if not set(instance.target_indices) - {instance.start_index}:
        info["method"] = "trivial"
        return result(Plan(()), 0.0, False)
    try:
        columns = enumerate_columns(instance, deadline=deadline, max_labels=ENUMERATION_LABELS,
                                    max_pairs=ENUMERATION_PAIRS)
    except (OutOfTime, TooLarge) as why:
        plan, bound, stopped, more = _price_or_subset(instance, incumbent, deadline, why, seed=seed, log=log,
                                                      started=started, on_progress=on_progress)
        info.update(more)
    else:
        info["columns"] = len(columns)
        info["enumeration_s"] = time.perf_counter() - started
        from .master import Master

        master = Master(instance, columns, seed=seed, log=log)
        left = None if deadline is None else max(0.0, deadline - time.perf_counter())
        plan, bound, proven = master.solve(time_limit_s=left, incumbent=incumbent)
        stopped = not proven
        info["method"] = "milp"
        info["cuts"] = len(master.cuts)
        info["lp_bound_s"] = master.lp_bound
        info["columns_after_fixing"] = getattr(master, "kept", None)
        if plan is None and incumbent is None and proven:
            return result(None, None, False)  # the MILP proved that no plan exists
    best = _better(instance, plan, incumbent)
    if best is not None and best is plan and incumbent is not None:
        objective = evaluate(instance, plan).mission_time_s
        if objective < trace[-1].objective_s * (1 - 1e-12):
            trace.append(TracePoint(time.perf_counter() - started, len(trace), objective))
    return result(best, _with_flight_bound(instance, bound), stopped)


def _with_flight_bound(instance: Instance, bound: float) -> float:
    """The better of ``bound`` (``-inf`` or ``nan`` when none was reached) and the flight bound."""
    return max(bound, flight_bound(instance)) if math.isfinite(bound) else flight_bound(instance)


def _price_or_subset(instance: Instance, incumbent: Plan | None, deadline: float | None, why: Exception, *,
                     seed: int = 0, log: bool = False, started: float | None = None, on_progress=None):
    """Too many columns to list (``why``): price and enumerate (:mod:`.pricing`), else the subset bound.

    Returns
    -------
    (plan, bound, stopped, info)
        The plan found that beats ``incumbent`` (None when none does, always None for the
        subset bound), a valid bound (seconds), whether the search stopped short of a
        proof, and ``info`` entries (``method`` first).
    """
    from .pricing import solve_by_pricing

    try:
        if incumbent is None:
            raise TooLarge("no incumbent to seed column generation")
        plan, bound, proven, more = solve_by_pricing(instance, incumbent, deadline=deadline, seed=seed, log=log,
                                                     started=started, on_progress=on_progress)
    except (OutOfTime, TooLarge) as why_not:
        # The labelling does not apply (a partly charged start): the bound of AOI subsets solved exactly.
        bound, steps = subset_bound(instance, deadline=deadline, seed=seed)
        return None, bound, deadline is not None, {"method": f"subset bound ({why}; {why_not})", "subsets": steps}
    return plan, bound, not proven, {"method": f"price and enumerate ({why})", **more}


def lower_bound(instance: Instance, *, time_limit_s: float | None = None) -> float:
    """A valid lower bound on the mission time of ``instance`` (seconds).

    The best of: the flight bound of :mod:`.relaxation` (always), and the dual bound of
    the master MILP over all sortie columns when they can be enumerated, or else price
    and enumerate from the greedy plan (:mod:`.pricing`: at least the column-generation
    bound reached in the time), or else the bounds of growing AOI subsets solved exactly
    (:func:`.relaxation.subset_bound`).

    Parameters
    ----------
    instance
        The mission.
    time_limit_s
        Wall-clock budget; ``None`` runs the MILP to the end.
    """
    _check(instance)
    started = time.perf_counter()
    if not set(instance.target_indices) - {instance.start_index}:
        return 0.0
    deadline = None if time_limit_s is None else started + time_limit_s
    try:
        columns = enumerate_columns(instance, deadline=deadline, max_labels=ENUMERATION_LABELS,
                                    max_pairs=ENUMERATION_PAIRS)
    except (OutOfTime, TooLarge) as why:
        return _with_flight_bound(instance, _price_or_subset(instance, greedy_plan(instance), deadline, why)[1])
    from .master import Master

    master = Master(instance, columns)
    left = None if deadline is None else max(0.0, deadline - time.perf_counter())
    _, milp_bound, _ = master.solve(time_limit_s=left, incumbent=greedy_plan(instance))
    return _with_flight_bound(instance, milp_bound)
