"""The master problem: choose sortie columns that cover every target and chain into one walk.

Variables (a MILP; HiGHS solves its LP relaxation, SCIP the MILP itself, being several times
faster than HiGHS on these set-covering models):

* ``x_j`` (integer) how often column ``j`` is flown. Only the cheapest column of each
  ``(start, end)`` pair may be flown more than once: a second copy of any other column
  covers nothing new and the cheapest one of its pair does the same for no more time.
* ``y_v`` (binary) the mission ends at RNP ``v``.
* ``w_v`` (binary) some sortie takes off from ``v`` (``x_j <= ub_j w_v`` for each column).

Rows: every target covered at least once; flow balance ``out(v) - in(v) = [v = root] - y_v``
(the sorties form a trail from the start that ends anywhere); ``sum y = 1``; ``w_v``
switched on by take-offs at ``v``; and connectivity cuts ``in(S) >= w_v`` for RNP sets
``S`` without the root, which together with the balance make the chosen multiset of
sorties one trail (Euler). Cuts for single RNPs are in the model from the start; the
others are added up front when there are few RNPs, otherwise lazily, for each component
of a solution the root does not reach, and the model solved again. Every model solved is
a relaxation of the complete one, so its dual bound is a valid lower bound at any time.
The LP is strengthened by the cover-connectivity cuts of :mod:`.cuts`, separated in rounds
at its optimum; they stay in the MILP.

When the first sortie has a smaller budget than the others (a partly charged start), a
virtual root ``sigma`` replaces the start: exactly one *first* column (enumerated with
that budget, from the start) leaves ``sigma``, and every RNP takes part in the cuts.
"""

from __future__ import annotations

import contextlib
import itertools
import math
import os
import sys
import time
from collections import defaultdict

import numpy as np

from coroute.evaluate import evaluate
from coroute.model import Instance
from coroute.plan import Plan, Sortie

from .columns import Columns, bits_matrix, has_bit, shortest_order

#: With at most this many non-root RNPs every connectivity cut is in the model from the start.
ALL_CUTS_UP_TO = 6


@contextlib.contextmanager
def _stdout_silenced():
    """Send the C-level stdout to /dev/null (HiGHS prints a banner when created, even silent)."""
    sys.stdout.flush()
    try:
        saved = os.dup(1)
    except OSError:  # no real stdout (embedded, captured): nothing to protect
        yield
        return
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(null)
        os.close(saved)


def dual_bound(value) -> float:
    """A MILP solver's reported dual bound as a float, ``-inf`` when it has none (a missing
    value, e.g. ``pandas.NA`` when SCIP stopped before its first LP, or NaN)."""
    try:
        value = float(value)
    except (TypeError, ValueError):
        return -math.inf
    return value if not math.isnan(value) else -math.inf


class Master:
    """The MILP over a column set; :meth:`solve` proves an optimum or returns the best plan and bound."""

    def __init__(self, instance: Instance, columns: Columns, *, seed: int = 0, log: bool = False,
                 cover_cuts=(), separate_rounds: int = 50):
        self.instance, self.columns = instance, columns
        self.seed, self.log = int(seed), bool(log)
        self.rnps = list(instance.rnp_indices)
        self.rnp_pos = {r: k for k, r in enumerate(self.rnps)}
        self.sigma = bool(columns.first.any())
        self.start = instance.start_index
        self.non_root = [r for r in self.rnps if self.sigma or r != self.start]
        n_cols, g = len(columns), len(self.rnps)
        n_bits = len(columns.bits.node_of)
        self.n_cols = n_cols
        self.y0 = n_cols
        self.w0 = n_cols + g
        self.n_vars = n_cols + 2 * g
        self.big_k = (n_bits + 1) * g  # more sorties than an optimal plan needs from any RNP
        self.cuts: set[frozenset[int]] = set()
        self.lp_bound = -math.inf
        self.kept = n_cols

        self.cost = np.concatenate([columns.cost, np.zeros(2 * g)])
        upper = np.ones(self.n_vars)
        regular = ~columns.first
        # The cheapest regular column of each (start, end) pair may repeat.
        self.cheapest: dict[tuple[int, int], int] = {}
        for j in np.flatnonzero(regular):
            key = (int(columns.start[j]), int(columns.end[j]))
            if key not in self.cheapest or columns.cost[j] < columns.cost[self.cheapest[key]]:
                if key in self.cheapest:
                    upper[self.cheapest[key]] = 1
                self.cheapest[key] = int(j)
                upper[j] = self.big_k
        self.upper = upper

        rows: list[tuple[list[int], list[float], float, float]] = []
        cover = columns.cover
        for b in range(n_bits):
            idx = np.flatnonzero(has_bit(cover, b))
            rows.append((idx.tolist(), [1.0] * len(idx), 1.0, math.inf))
        for k, v in enumerate(self.rnps):
            coef: dict[int, float] = defaultdict(float)
            for j in np.flatnonzero(regular & (columns.start == v)):
                coef[int(j)] += 1.0
            for j in np.flatnonzero(columns.end == v):  # first columns enter from sigma
                coef[int(j)] -= 1.0
            coef[self.y0 + k] += 1.0
            rhs = 1.0 if (v == self.start and not self.sigma) else 0.0
            items = [(j, c) for j, c in coef.items() if c != 0.0]
            rows.append(([j for j, _ in items], [c for _, c in items], rhs, rhs))
        if self.sigma:
            idx = np.flatnonzero(columns.first)
            rows.append((idx.tolist(), [1.0] * len(idx), 1.0, 1.0))
        rows.append(([self.y0 + k for k in range(g)], [1.0] * g, 1.0, 1.0))
        # x_j <= ub_j w_v for every column leaving v (one row each): an aggregated
        # sum(x) <= K w_v would let the LP fly far from the root while paying a tiny w_v.
        for v in self.non_root:
            k = self.rnp_pos[v]
            for j in np.flatnonzero(regular & (columns.start == v)).tolist():
                rows.append(([j, self.w0 + k], [1.0, -float(upper[j])], -math.inf, 0.0))
        self.rows = rows
        # Cuts for single RNPs always; for every set of them when there are few RNPs.
        sizes = range(1, len(self.non_root) + 1) if len(self.non_root) <= ALL_CUTS_UP_TO else range(1, 2)
        self._add_cuts(frozenset(nodes) for size in sizes for nodes in itertools.combinations(self.non_root, size))
        # Cover-connectivity cuts (:mod:`.cuts`): given ones now, violated ones separated at the LP.
        self.separate_rounds = int(separate_rounds)
        self.start_pos = np.where(columns.first, -1, [self.rnp_pos[int(v)] for v in columns.start]).astype(np.int64)
        self.end_pos = np.array([self.rnp_pos[int(v)] for v in columns.end], dtype=np.int64)
        self.cover_cuts: list[tuple[int, int]] = []
        self.add_cover_cuts(cover_cuts)

    def _covers(self, bit: int) -> np.ndarray:
        """Each column's coefficient (0/1) on target ``bit`` in the cover rows."""
        return has_bit(self.columns.cover, bit)

    def add_cover_cuts(self, new) -> None:
        """Add cover-connectivity cuts ``(bit, mask over RNP positions)`` as rows."""
        from . import cuts

        new = [c for c in new if c not in set(self.cover_cuts)]
        if not new:
            return
        coef = cuts.coefficients(self.start_pos, self.end_pos, self._covers, new)
        for k in range(len(new)):
            idx = np.flatnonzero(coef[k]).tolist()
            self.rows.append((idx, [1.0] * len(idx), 1.0, math.inf))
        self.cover_cuts.extend(new)

    # ------------------------------------------------------------------ model building
    def _cut_rows(self, nodes: frozenset[int]):
        c = self.columns
        inside = np.isin(c.end, list(nodes))
        outside_start = ~np.isin(c.start, list(nodes)) | c.first
        idx = np.flatnonzero(inside & outside_start).tolist()
        return [(idx + [self.w0 + self.rnp_pos[v]], [1.0] * len(idx) + [-1.0], 0.0, math.inf) for v in nodes]

    def _add_cuts(self, sets) -> None:
        for nodes in sets:
            if nodes not in self.cuts:
                self.rows.extend(self._cut_rows(nodes))
                self.cuts.add(nodes)

    def _matrix(self, active: np.ndarray):
        """The rows over the active variables: (csr matrix, lower, upper)."""
        from scipy.sparse import csr_matrix

        where = np.full(self.n_vars, -1, dtype=np.int64)
        where[active] = np.arange(len(active))
        lengths = np.fromiter((len(r[0]) for r in self.rows), dtype=np.int64, count=len(self.rows))
        cols = np.fromiter(itertools.chain.from_iterable(r[0] for r in self.rows), dtype=np.int64,
                           count=int(lengths.sum()))
        data = np.fromiter(itertools.chain.from_iterable(r[1] for r in self.rows), dtype=float,
                           count=int(lengths.sum()))
        row_of = np.repeat(np.arange(len(self.rows)), lengths)
        mapped = where[cols]
        ok = mapped >= 0
        matrix = csr_matrix((data[ok], (row_of[ok], mapped[ok])), shape=(len(self.rows), len(active)))
        lower = np.fromiter((r[2] for r in self.rows), dtype=float, count=len(self.rows))
        upper = np.fromiter((r[3] for r in self.rows), dtype=float, count=len(self.rows))
        return matrix, lower, upper

    # ------------------------------------------------------------------ plans
    def plan_of(self, x: np.ndarray) -> Plan | None:
        """The plan of a MILP point (None when its sorties do not form one trail from the root)."""
        c = self.columns
        counts = np.rint(x[: self.n_cols]).astype(int)
        used = [(int(j), int(n)) for j, n in enumerate(counts) if n > 0]
        out: dict[int, list[int]] = defaultdict(list)
        first_cols = []
        for j, n in used:
            if c.first[j]:
                first_cols.append(j)
            else:
                out[int(c.start[j])].extend([j] * n)
        if self.sigma:
            if len(first_cols) != 1:
                return None
            start_node = int(c.end[first_cols[0]])
        else:
            start_node = self.start
        # Hierholzer: an Euler trail from start_node over the regular columns.
        stack, trail = [(start_node, None)], []
        while stack:
            node, via = stack[-1]
            if out[node]:
                j = out[node].pop()
                stack.append((int(c.end[j]), j))
            else:
                stack.pop()
                if via is not None:
                    trail.append(via)
        trail.reverse()
        if any(out.values()):
            return None
        order = first_cols + trail
        sorties = [self.sortie_of(j) for j in order]
        # Check the chain: consecutive sorties must join up.
        for a, b in zip(sorties, sorties[1:], strict=False):
            if a.end != b.start:
                return None
        return Plan(tuple(sorties))

    def sortie_of(self, j: int) -> Sortie:
        inst, c = self.instance, self.columns
        s, e = int(c.start[j]), int(c.end[j])
        fly = inst.fly_m
        flown, _ = shortest_order(fly, s, c.bits.nodes(int(c.flown[j])), e)
        driven_nodes = [r for r in c.bits.nodes(int(c.driven[j])) if r not in (s, e)]
        route = ()
        if driven_nodes:
            via, _ = shortest_order(inst.drive_m, s, driven_nodes, e)
            route = inst.ids([s, *via, e])
        ids = inst.ids
        return Sortie(ids([s])[0], ids(flown), ids([e])[0], route)

    def _check_consistent(self, plan: Plan, x: np.ndarray, reported: float) -> None:
        """The MILP's objective must be its columns' cost and the evaluator's time of the plan."""
        own = float(self.columns.cost @ np.rint(x[: self.n_cols]))
        scored = evaluate(self.instance, plan).mission_time_s
        for name, value in (("HiGHS objective", reported), ("evaluator", scored)):
            if abs(value - own) > 1e-6 * max(1.0, own):
                raise RuntimeError(f"exact: {name} {value} disagrees with the column costs {own}")

    def _components_off_root(self, x: np.ndarray) -> list[frozenset[int]]:
        c = self.columns
        parent = {v: v for v in self.rnps}

        def find(v):
            while parent[v] != v:
                parent[v] = parent[parent[v]]
                v = parent[v]
            return v

        touched = set()
        root_nodes = set()
        for j in np.flatnonzero(np.rint(x[: self.n_cols]) > 0):
            s, e = int(c.start[j]), int(c.end[j])
            if c.first[j]:
                root_nodes.add(e)
                touched.add(e)
                continue
            touched.update((s, e))
            parent[find(s)] = find(e)
        if not self.sigma:
            root_nodes.add(self.start)
        roots = {find(v) for v in root_nodes}
        groups: dict[int, set[int]] = defaultdict(set)
        for v in touched:
            groups[find(v)].add(v)
        return [frozenset(g) for r, g in groups.items() if r not in roots]

    # ------------------------------------------------------------------ solving
    def relaxation(self, time_limit_s: float | None = None) -> tuple[float, np.ndarray | None]:
        """The LP relaxation (HiGHS) with separated cover-connectivity cuts.

        Returns its value and the columns' reduced costs (``-inf, None`` if unsolved).
        Each round adds the cuts violated at the LP point (:mod:`.cuts`), up to
        ``separate_rounds`` rounds or the time limit.
        """
        from . import cuts

        started = time.perf_counter()
        root = None if self.sigma else self.rnp_pos[self.start]
        n_bits = len(self.columns.bits.node_of)

        def covers_of(idx):
            return bits_matrix(self.columns.cover[idx], n_bits)

        value, reduced = -math.inf, None
        for _ in range(self.separate_rounds + 1):
            left = None if time_limit_s is None else time_limit_s - (time.perf_counter() - started)
            if left is not None and left <= 0:
                break
            solved = self._solve_lp(left)
            if solved is None:
                break
            value, reduced, x = solved
            xs = x[: self.n_cols]

            def lhs(bit, s_mask, xs=xs):
                return float(cuts.coefficients(self.start_pos, self.end_pos, self._covers, [(bit, s_mask)])[0] @ xs)

            new = cuts.separate(self.start_pos, self.end_pos, covers_of, xs, n_rnps=len(self.rnps), root_pos=root,
                                lhs=lhs, known=self.cover_cuts)
            if not new:
                break
            self.add_cover_cuts(new)
        return value, reduced

    def _solve_lp(self, time_limit_s: float | None):
        """One LP solve: ``(value, reduced costs, x)``, or None when HiGHS did not finish."""
        import highspy

        matrix, lower, upper = self._matrix(np.arange(self.n_vars))
        csc = matrix.tocsc()
        with _stdout_silenced():
            h = highspy.Highs()
            h.setOptionValue("output_flag", self.log)
        inf = highspy.kHighsInf
        lp = highspy.HighsLp()
        lp.num_col_, lp.num_row_ = self.n_vars, len(lower)
        lp.col_cost_ = self.cost
        lp.col_lower_ = np.zeros(self.n_vars)
        lp.col_upper_ = self.upper
        lp.row_lower_ = np.where(np.isfinite(lower), lower, -inf)
        lp.row_upper_ = np.where(np.isfinite(upper), upper, inf)
        lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
        lp.a_matrix_.start_ = csc.indptr
        lp.a_matrix_.index_ = csc.indices
        lp.a_matrix_.value_ = csc.data
        h.passModel(lp)
        if time_limit_s is not None:
            h.setOptionValue("time_limit", max(1e-3, float(time_limit_s)))
        h.run()
        if h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
            return None
        sol = h.getSolution()
        value = h.getInfo().objective_function_value
        return value, np.asarray(sol.col_dual)[: self.n_cols], np.asarray(sol.col_value)

    def _mip(self, keep: np.ndarray, deadline: float | None, hint: np.ndarray | None = None):
        """SCIP over the kept columns, with lazy connectivity cuts.

        Returns ``(plan, bound, proven, x)``: the best trail found (None if none), the dual
        bound of the model solved, whether that model was solved to optimality, and the
        solution vector. ``hint`` is a solution to start from. (A row ``cost <= incumbent``
        would cap the search but slows SCIP's LPs several times over.)
        """
        from ortools.linear_solver.python import model_builder as mb

        active = np.concatenate([np.flatnonzero(keep), np.arange(self.n_cols, self.n_vars)])
        bound = -math.inf
        while True:
            left = None if deadline is None else deadline - time.perf_counter()
            if left is not None and left <= 0:
                return None, bound, False, None
            matrix, lower, upper = self._matrix(active)
            model = mb.ModelBuilder()
            model.helper.fill_model_from_sparse_data(np.zeros(len(active)), self.upper[active], self.cost[active],
                                                     lower, upper, matrix)
            for i in range(len(active)):
                model.helper.set_var_integrality(i, True)
            if hint is not None:  # a complete solution for SCIP to start from
                variables = model.get_variables()
                for i, v in enumerate(active):
                    model.add_hint(variables[i], float(hint[v]))
            solver = mb.ModelSolver("scip")
            solver.enable_output(self.log)
            solver.set_solver_specific_parameters(
                f"limits/gap = 1e-9\nlimits/absgap = 1e-7\nrandomization/randomseedshift = {self.seed}")
            if left is not None:
                solver.set_time_limit_in_seconds(max(1e-3, left))
            status = solver.solve(model)
            if status == mb.SolveStatus.INFEASIBLE:
                return None, math.inf, True, None
            bound = max(bound, dual_bound(solver.best_objective_bound))  # one even when stopped before a plan
            if status not in (mb.SolveStatus.OPTIMAL, mb.SolveStatus.FEASIBLE):
                return None, bound, False, None
            x = np.zeros(self.n_vars)
            x[active] = np.rint(solver.values(model.get_variables()).to_numpy())
            components = self._components_off_root(x)
            if not components:
                plan = self.plan_of(x)
                if plan is None:
                    return None, bound, False, None
                self._check_consistent(plan, x, solver.objective_value)
                return plan, bound, status == mb.SolveStatus.OPTIMAL, x
            fresh = [c for c in components if c not in self.cuts]
            if not fresh:
                return None, bound, False, None
            self._add_cuts(fresh)
            hint = None

    def solve(self, *, time_limit_s: float | None, incumbent: Plan | None = None,
              restricted_share: float = 0.03, restricted_min: int = 400):
        """Solve the master; returns ``(plan or None, bound, proven)``.

        1. LP relaxation: a bound ``z_LP`` and reduced costs ``d_j``.
        2. A MILP over the columns of least reduced cost (plus the cheapest of each pair of
           ends) for a good incumbent quickly.
        3. Reduced-cost fixing: a column with ``z_LP + d_j >`` the incumbent's time is in no
           better plan, so it is removed; the MILP over the rest, started from step 2's plan.

        The plan returned is the best found by the MILPs (None when none beats
        ``incumbent``); ``bound`` is valid for the complete problem.
        """
        started = time.perf_counter()
        deadline = None if time_limit_s is None else started + time_limit_s
        best_plan, best_obj = None, math.inf
        if incumbent is not None:
            ev = evaluate(self.instance, incumbent)
            if ev.feasible:
                best_obj = ev.mission_time_s

        def left():
            return None if deadline is None else max(0.0, deadline - time.perf_counter())

        def take(plan):
            nonlocal best_plan, best_obj
            if plan is not None:
                obj = evaluate(self.instance, plan).mission_time_s
                if obj < best_obj:
                    best_plan, best_obj = plan, obj

        z_lp, reduced = self.relaxation(left())
        self.lp_bound = z_lp
        if reduced is None:
            return None, max(z_lp, 0.0), False

        n_pool = max(restricted_min, int(restricted_share * self.n_cols))
        if n_pool < self.n_cols:
            pool = np.zeros(self.n_cols, dtype=bool)
            pool[np.argsort(reduced, kind="stable")[:n_pool]] = True
            pool[list(self.cheapest.values())] = True
            if self.sigma:
                first_rc = np.sort(reduced[self.columns.first])
                pool |= self.columns.first & (reduced <= first_rc[min(len(first_rc), 50) - 1])
            budget = left()
            sub_deadline = None if budget is None else time.perf_counter() + 0.25 * budget
            plan, _, _, hint = self._mip(pool, sub_deadline)
            take(plan)
        else:
            hint = None

        keep = np.ones(self.n_cols, dtype=bool)
        if math.isfinite(best_obj):
            keep = z_lp + reduced <= best_obj * (1 + 1e-9) + 1e-7
        self.kept = int(keep.sum())
        fixed_at = best_obj
        if hint is not None and not keep[hint[: self.n_cols] > 0].all():
            hint = None  # the restricted optimum is no better than the incumbent
        plan, mip_bound, proven, _ = self._mip(keep, deadline, hint)
        take(plan)
        if proven:
            # The kept model's optimum, or an incumbent no kept plan beats (a removed column
            # is in no plan better than the incumbent used for the fixing).
            return best_plan, min(best_obj, mip_bound), True
        # Plans using a removed column take longer than the incumbent used for the fixing.
        return best_plan, max(z_lp, min(mip_bound, fixed_at)), False
