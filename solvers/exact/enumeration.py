"""Price and enumerate on top of a dual-feasible point: proofs where the gap allows.

Let ``u`` be dual feasible for the master LP (every column of nonnegative reduced cost
``d_j``) with dual objective ``z = b . u``. For every plan ``x``::

    cost(x) = b . u + sum_j d_j x_j + (slack of its cover and cut rows) . u  >=  z + sum_j d_j x_j,

so a plan that uses a column of reduced cost above ``delta`` costs more than ``z + delta``.
Listing every column of reduced cost at most ``delta = UB - z`` (the incumbent's time
``UB``) and solving the master MILP of :mod:`.master` over them therefore proves the
optimum; with a smaller ``delta`` (when the full gap lists too many columns) the bound is
``min(z + delta, MILP optimum)``. Dominated columns may be left out: a listed column with
the same ends that covers a superset for no more time replaces one in any plan, and its
reduced cost is no larger (the duals of cover and cut rows are nonnegative). If the MILP's
plan beats the incumbent, the gap narrows and the listing is repeated with it.

The steps are those of :func:`.pricing.solve_by_pricing`, with the columns listed by the
labelling of :mod:`.labelling` (``listing=True``). A MILP that the time share given to it
does not finish counts like a listing that overflows: ``delta`` is bisected down, and the
smaller MILPs that finish raise the bound to ``min(z + delta, their optimum)``; an unfinished
one still gives ``min(z + delta, its dual bound)``.
"""

from __future__ import annotations

import math
import time

import numpy as np

from coroute.evaluate import evaluate
from coroute.model import Instance
from coroute.plan import Plan, Sortie

from .columns import Columns, TargetBits, mask_words
from .generation import Generated
from .labelling import FlightLabelling, Found
from .master import Master


def columns_of(instance: Instance, found: Found) -> tuple[Columns, Found]:
    """Real labelled columns as a :class:`~.columns.Columns` set, one (cheapest) per (start, end, cover).

    Returns the columns and the labelled entries they came from (same order).
    """
    bits = TargetBits.of(instance)
    keep = [k for k in range(len(found)) if found.elementary(k)]
    found = found.take(keep)
    n = len(found)
    flown = np.array([sum(1 << b for b in f) for f in found.flight], dtype=object)
    driven = np.array([sum(1 << b for b in w) for w in found.walk_cover], dtype=object)
    ends = np.array([bits.mask([int(s), int(e)]) for s, e in zip(found.start, found.end, strict=True)], dtype=object)
    cover = flown | driven | ends if n else np.zeros(0, dtype=object)
    best: dict = {}
    for k in range(n):
        key = (int(found.start[k]), int(found.end[k]), int(cover[k]))
        if key not in best or found.cost[k] < found.cost[best[key]]:
            best[key] = k
    idx = np.array(sorted(best.values()), dtype=np.int64)
    found = found.take(idx)
    n_bits = len(bits.node_of)
    columns = Columns(bits, found.start.copy(), found.end.copy(), mask_words(cover[idx], n_bits),
                      mask_words(flown[idx], n_bits), mask_words(driven[idx], n_bits), found.cost.copy(),
                      np.zeros(len(idx), dtype=bool))
    return columns, found


class LabelledMaster(Master):
    """The master MILP over labelled columns: each sortie is spelled out from its label."""

    def __init__(self, instance: Instance, found: Found, **kwargs):
        columns, self.found = columns_of(instance, found)
        super().__init__(instance, columns, **kwargs)

    def sortie_of(self, j: int) -> Sortie:
        inst, f = self.instance, self.found
        s, e = int(f.start[j]), int(f.end[j])
        visits = inst.ids(self.columns.bits.node_of[b] for b in f.flight[j])
        route = inst.ids([s, *f.walk[j], e]) if f.walk[j] else ()
        return Sortie(inst.ids([s])[0], visits, inst.ids([e])[0], route)


def price_and_enumerate(instance: Instance, labelling: FlightLabelling, generated: Generated, incumbent: Plan, *,
                        deadline: float | None, seed: int = 0, log: bool = False, max_columns: int = 1_000_000,
                        quick_columns: int = 200_000, heuristic_share: float = 0.15, milp_share: float = 0.5,
                        on_plan=None):
    """Improve ``incumbent`` and prove what the gap allows: ``(plan or None, bound, proven, info)``.

    Parameters
    ----------
    generated
        Column generation's result (a dual-feasible point and its bound, the restricted
        master's columns and cuts).
    incumbent
        The best plan known.
    deadline
        A ``time.perf_counter()`` value.
    max_columns, quick_columns
        Columns listed at most, in the first quick listing and then in all.
    heuristic_share
        Share of the time left given to the MILP over the restricted master's columns,
        for a better incumbent before listing.
    milp_share
        Share of the time left given to each MILP over listed columns; one it does not
        finish sends ``delta`` down (a smaller MILP that can finish).
    on_plan
        Called with each better plan found.

    Returns
    -------
    (plan, bound, proven, info)
        The best plan found that beats ``incumbent`` (None when none does), a bound valid
        for every plan, whether it meets the best plan's time, and what was done.
    """
    info: dict = {}
    z = generated.bound
    best_plan, upper = None, evaluate(instance, incumbent).mission_time_s
    cuts = list(generated.master.cuts)

    def left():
        return None if deadline is None else max(0.0, deadline - time.perf_counter())

    def take(plan):
        nonlocal best_plan, upper
        if plan is not None:
            t = evaluate(instance, plan).mission_time_s
            if t < upper:
                best_plan, upper = plan, t
                if on_plan is not None:
                    on_plan(plan, t)

    if generated.prize is None:
        return None, z, False, info
    pool = generated.master.cols
    if z < upper * (1 - 1e-9) and left() != 0.0 and len(pool):
        budget = left()
        heuristic = LabelledMaster(instance, pool, seed=seed, log=log, cover_cuts=cuts)
        plan, _, _ = heuristic.solve(time_limit_s=None if budget is None else heuristic_share * budget,
                                     incumbent=best_plan or incumbent)
        take(plan)
    if z >= upper * (1 - 1e-9):
        return best_plan, min(z, upper), True, info
    # `solved` is the largest delta whose listed columns' MILP was solved to optimality
    # (every plan then costs at least min(upper, z + solved)), `too_many` the least delta
    # whose listing overflowed, `too_slow` the least whose MILP did not finish in its share.
    solved, partial, too_slow = 0.0, -math.inf, math.inf
    info["gap_rounds"] = []
    for cap, rounds in ((min(quick_columns, max_columns), 1), (max_columns, math.inf)):
        too_many, done = math.inf, 0
        while left() != 0.0 and done < rounds:
            target = upper - z
            if solved >= target * (1 - 1e-12):
                return best_plan, upper, True, info
            ceiling = min(too_many, too_slow)
            delta = target if target < ceiling else (solved + ceiling) / 2
            if delta - solved <= 0.02 * target:
                break  # the bisection between what fitted and what did not has converged
            listed, exhaustive = labelling.price(generated.prize, generated.const, delta, listing=True, cap=cap,
                                                 deadline=deadline, subset_rows=generated.subset_rows)
            if not exhaustive:
                too_many = delta  # (or the deadline stopped it: the loop ends)
                continue
            master = LabelledMaster(instance, listed, seed=seed, log=log, cover_cuts=cuts)
            budget = left()
            plan, mip_bound, proven = master.solve(time_limit_s=None if budget is None else milp_share * budget,
                                                   incumbent=best_plan or incumbent)
            take(plan)
            done += 1
            info["gap_rounds"].append({"delta_s": delta, "columns": len(master.columns), "proven": bool(proven)})
            info.update(gap_delta_s=delta, gap_columns=len(master.columns))
            if not proven:  # out of its share: its dual bound holds for plans within delta; try a smaller delta
                if math.isfinite(mip_bound):
                    partial = max(partial, min(mip_bound, z + delta))
                too_slow = delta
                continue
            solved = delta
    if solved >= (upper - z) * (1 - 1e-12):
        return best_plan, upper, True, info
    return best_plan, max(z, partial, min(upper, z + solved)), False, info
