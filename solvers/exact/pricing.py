"""The exact solver's path for missions whose columns are too many to list (paper U30G10 and up).

1. The Pareto UGV walks of every pair of RNPs (:mod:`.walks`) and the labelling pricer
   (:mod:`.labelling`).
2. Column generation from the incumbent's sorties, stabilised, with the cover-connectivity
   cuts (:mod:`.generation`): the LP bound, valid at every step.
3. Price and enumerate (:mod:`.enumeration`): a MILP over the columns generated for a better
   incumbent, then every column whose reduced cost fits in the gap, and the MILP over them:
   the optimum when the gap allows, else a bound above the LP's.

Only missions that start with a full battery take this path (a partly charged start has a
first sortie of its own budget, which the labelling does not price).
"""

from __future__ import annotations

import time

from coroute.evaluate import evaluate
from coroute.model import Instance
from coroute.plan import Plan

from .enumeration import price_and_enumerate
from .generation import column_generation
from .labelling import FlightLabelling
from .walks import ParetoWalks

#: Subset-row cuts column generation adds at most (each makes the labelling's dominance weaker).
SUBSET_ROWS = 300


def solve_by_pricing(instance: Instance, incumbent: Plan, *, deadline: float | None, seed: int = 0,
                     log: bool = False, started: float | None = None, on_progress=None,
                     subset_rows: int = SUBSET_ROWS):
    """Column generation, then price and enumerate: ``(plan or None, bound, proven, info)``.

    Parameters
    ----------
    instance
        A mission with a full battery at the start.
    incumbent
        A feasible plan: it seeds column generation and is the plan to beat.
    deadline
        A ``time.perf_counter()`` value; the bound returned is valid whenever it stops.
    seed, log
        SCIP's seed shift, and whether to print the LP and MILP solvers' logs.
    started
        When the solve started (for the times given to ``on_progress``).
    on_progress
        Called as ``on_progress(elapsed_s, bound_s, incumbent_s)`` each time the bound
        rises or a better plan is found.
    subset_rows
        Subset-row cuts column generation may add (:mod:`.subset_rows`; 0: none).

    Returns
    -------
    (plan, bound, proven, info)
        The best plan found that beats ``incumbent`` (None when none does), a bound valid
        for every plan (seconds), whether it meets the best plan's mission time, and what
        was done (``info``).

    Raises
    ------
    TooLarge
        A partly charged start, or more RNP targets than the labelling holds.
    OutOfTime
        The walks could not be built before the deadline.
    """
    started = time.perf_counter() if started is None else started
    info: dict = {}
    state = {"bound": 0.0, "incumbent": evaluate(instance, incumbent).mission_time_s}

    def report(bound=None, plan_s=None):
        if bound is not None:
            state["bound"] = max(state["bound"], bound)
        if plan_s is not None:
            state["incumbent"] = min(state["incumbent"], plan_s)
        if on_progress is not None:
            on_progress(time.perf_counter() - started, state["bound"], state["incumbent"])

    walks = ParetoWalks(instance, deadline=deadline)
    labelling = FlightLabelling(instance, walks)
    info["walks"] = sum(len(w) for row in walks.of for w in row)
    info["walks_s"] = time.perf_counter() - started
    generated = column_generation(instance, labelling, incumbent, deadline=deadline, started=started,
                                  on_bound=lambda t, bound, lp: report(bound=bound), subset_rows=subset_rows)
    info.update(lp_bound_s=generated.bound, cg_converged=generated.converged, cg_iterations=generated.iterations,
                cg_exact_pricings=generated.exact_pricings, cg_columns=len(generated.master),
                cg_cuts=len(generated.master.cuts), cg_subset_rows=len(generated.master.subset_rows),
                cg_pricing_s=generated.pricing_s,
                cg_s=time.perf_counter() - started - info["walks_s"])
    plan, bound, proven, more = price_and_enumerate(
        instance, labelling, generated, incumbent, deadline=deadline, seed=seed, log=log,
        on_plan=lambda p, t: report(plan_s=t))
    info.update(more)
    report(bound=bound)
    return plan, bound, proven, info
