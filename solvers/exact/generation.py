"""Column generation by labelling: the master LP bound with its cuts, valid at every step.

The restricted master of :mod:`.restricted` starts from the incumbent's sorties. Each
iteration solves it, prices the in-out separation point of :mod:`.stabilise` with the
labelling of :mod:`.labelling` (a cheap heuristic pricing first: labels extended only to
each target's nearest targets, a label cap; the exhaustive ng-route pricing when that
finds nothing) and either adds the columns found or, when none exists, moves the in point,
which raises the bound. When the bound is within ``cut_gap`` of the restricted LP, the
cover-connectivity cuts violated at its optimum are separated exactly (:mod:`.cuts`)
and added. When the LP is solved and no such cut is violated, subset-row cuts on AOI
triples (:mod:`.subset_rows`) are separated, up to a number, and the loop goes on with
their duals priced as penalties. It ends when the bound meets the LP value and no cut is
violated, or at the deadline; the bound ``b . in`` is valid either way (:mod:`.stabilise`).

The LP solved is the master over the ng-route columns, a relaxation of the master over
the real sortie columns (extra columns can only lower an LP's optimum), whose optimum is
at most the mission optimum (``docs/exact.md``).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from coroute.evaluate import evaluate
from coroute.model import Instance
from coroute.plan import Plan

from .labelling import FlightLabelling
from .restricted import LabelMaster, plan_found
from .stabilise import InOut

#: Relative tolerance on a reduced cost counted as negative (times the incumbent's time).
PRICING_TOLERANCE = 1e-9


@dataclass
class Generated:
    """What column generation reached.

    ``bound`` is valid for every plan; ``duals`` is the dual-feasible point that gives it
    (with ``prize``/``const`` and ``subset_rows``, its prices: the subset-row cuts and
    their penalties, as :meth:`.labelling.FlightLabelling.price` takes them), ``lp`` the
    last restricted LP value (at least the LP optimum), ``master`` the restricted master
    with its columns and cuts.
    """

    bound: float
    duals: np.ndarray
    prize: np.ndarray | None
    const: np.ndarray | None
    lp: float
    converged: bool
    master: LabelMaster
    subset_rows: tuple | None = None
    iterations: int = 0
    exact_pricings: int = 0
    pricing_s: float = 0.0
    history: list = field(default_factory=list)


def column_generation(instance: Instance, labelling: FlightLabelling, incumbent: Plan, *,
                      deadline: float | None, started: float | None = None, cut_gap: float = 5e-3,
                      lp_tolerance: float = 1e-6, per_pair: int = 3, max_new: int = 600,
                      heuristic_sparse: int = 8, heuristic_labels: int = 1_000, early_cuts: bool = True,
                      on_bound=None, subset_rows: int = 0, subset_rows_per_round: int = 50) -> Generated:
    """The LP bound with its cuts, by stabilised column generation from ``incumbent``.

    Parameters
    ----------
    instance, labelling
        The mission and its pricer.
    incumbent
        A feasible plan: its sorties start the restricted master.
    deadline
        A ``time.perf_counter()`` value; the loop stops past it (the bound stays valid).
    started
        When the solve started (for the history's times).
    cut_gap
        Separate cuts once the bound is within this relative gap of the restricted LP.
    lp_tolerance
        The LP counts as solved when the bound is within this relative gap of it.
    per_pair, max_new
        Columns added per iteration: the best ``per_pair`` of each pair of ends, at most
        ``max_new`` in all.
    heuristic_sparse, heuristic_labels
        The heuristic pricing's successor lists and label cap (per start).
    on_bound
        Called as ``on_bound(elapsed_s, bound_s, lp_s)`` each time the bound rises.
    subset_rows, subset_rows_per_round
        Subset-row cuts added at most, in all and per round (0: none).
    """
    started = time.perf_counter() if started is None else started
    scale = max(1.0, evaluate(instance, incumbent).mission_time_s)
    threshold = -PRICING_TOLERANCE * scale
    root = getattr(instance, "start_index", instance.depot_index)
    rmp = LabelMaster(instance, labelling.rnps, labelling.n_bits, root)
    rmp.add_columns(plan_found(instance, incumbent))
    stab = InOut()
    out = Generated(bound=0.0, duals=np.zeros(0), prize=None, const=None, lp=math.inf, converged=False, master=rmp)

    def past() -> bool:
        return deadline is not None and time.perf_counter() >= deadline

    def penalties(point):
        return rmp.subset_row_prices(point) if rmp.subset_rows else None

    while not past():
        solved = rmp.solve(deadline)
        if solved is None:
            break  # the deadline stopped the LP: the bound so far (the in point's) stands
        value, x, duals = solved
        out.iterations += 1
        out.lp = value
        gap = stab.gap(value)
        if gap <= cut_gap:
            cuts = rmp.separate(x)
            if cuts:
                rmp.add_cuts(cuts)
                continue
            if gap <= lp_tolerance:
                room = subset_rows - len(rmp.subset_rows)
                new = rmp.separate_subset_rows(x, labelling.aoi_bits, most=min(room, subset_rows_per_round)) \
                    if room > 0 else []
                if new:
                    rmp.add_subset_rows(new)
                    continue
                out.converged = True
                break
        point, at_out = stab.separation_point(duals, value)
        prize, const = rmp.prices(point)
        t0 = time.perf_counter()
        found, _ = labelling.price(prize, const, threshold, per_pair=per_pair, sparse=heuristic_sparse,
                                   label_cap=heuristic_labels, enough=max_new, deadline=deadline,
                                   subset_rows=penalties(point))
        exhaustive = False
        if not len(found) and early_cuts:
            cuts = rmp.separate(x)
            if cuts:
                out.pricing_s += time.perf_counter() - t0
                rmp.add_cuts(cuts)
                continue
        if not len(found):
            found, exhaustive = labelling.price(prize, const, threshold, per_pair=per_pair, enough=max_new,
                                                deadline=deadline, subset_rows=penalties(point))
            out.exact_pricings += 1
        out.pricing_s += time.perf_counter() - t0
        if len(found):
            rmp.add_columns(found.take(np.argsort(found.reduced_cost, kind="stable")[:max_new]))
            continue
        if not exhaustive:
            break  # the label buffers could not hold an exhaustive search: stop with the bound so far
        if stab.feasible(point, rmp.dual_value(point)):
            out.history.append((time.perf_counter() - started, stab.value, value))
            if on_bound is not None:
                on_bound(time.perf_counter() - started, stab.value, value)
    stab.fit(len(rmp.rhs))
    out.bound, out.duals = stab.value, stab.inner.copy()
    if stab.moves:
        out.prize, out.const = rmp.prices(stab.inner)
        out.subset_rows = penalties(stab.inner)
    return out
