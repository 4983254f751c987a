"""The restricted master LP of column generation by labelling, warm-started in HiGHS.

Rows: cover ``>= 1`` per target bit; flow ``out(v) - in(v) + y_v = [v = root]`` per RNP;
``sum y = 1``; then, in the order they are added, the cover-connectivity cuts ``(t, S)``
of :mod:`.cuts` and the subset-row cuts of :mod:`.subset_rows`. Columns:
``y_v`` per RNP, then the sorties, each with its coefficient per target (how often it
covers it: 1 for a real column, possibly more for an ng-route one, :mod:`.labelling`). In
a cut a column counts when it takes off outside ``S`` and lands in ``S`` (1) or lands
outside and covers ``t`` (its coefficient). No upper bounds and no activation variables:
a relaxation of the master MILP of :mod:`.master`.

The duals price as in :mod:`.labelling`: per (start, end) a prize on each target (its
cover dual plus the duals of the cuts with neither end in ``S``) and a constant (the flow
duals, plus the duals of the cuts with only the end in ``S``); the subset-row cuts' duals
(``<= 0``) are penalties on second visits (:meth:`subset_row_prices`).
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.sparse import csc_matrix

from coroute.model import Instance

from . import cuts as cover_cuts
from . import subset_rows as sr
from .labelling import Found
from .master import _stdout_silenced


class LabelMaster:
    """The restricted master over labelled columns.

    Parameters
    ----------
    instance
        The mission.
    rnps
        The RNP node indices (positions of the flow rows).
    n_bits
        Target bits (cover rows).
    root
        The root RNP's node index.
    """

    def __init__(self, instance: Instance, rnps: list[int], n_bits: int, root: int, log: bool = False):
        import highspy

        self.instance = instance
        self.rnps, self.n_bits, self.g = list(rnps), int(n_bits), len(rnps)
        self.pos = {r: k for k, r in enumerate(self.rnps)}
        self.root = self.pos[root]
        with _stdout_silenced():
            self.h = highspy.Highs()
            self.h.setOptionValue("output_flag", log)
        inf = highspy.kHighsInf
        g, nb = self.g, self.n_bits
        lower = np.concatenate([np.ones(nb), np.zeros(g), [1.0]])
        lower[nb + self.root] = 1.0
        upper = np.concatenate([np.full(nb, inf), lower[nb: nb + g], [1.0]])
        self.rhs = lower.copy()
        self.h.addRows(nb + g + 1, lower, upper, 0, np.zeros(0, dtype=np.int32), np.zeros(0, dtype=np.int32),
                       np.zeros(0))
        idx = np.array([[nb + v, nb + g] for v in range(g)], dtype=np.int32).ravel()
        self.h.addCols(g, np.zeros(g), np.zeros(g), np.full(g, inf), 2 * g, np.arange(0, 2 * g, 2, dtype=np.int32),
                       idx, np.ones(2 * g))
        self.first_col = g  # the sorties' columns follow the y's
        self.cuts: list[tuple[int, int]] = []
        self.cut_rows: list[int] = []  # each cover-connectivity cut's row
        self.subset_rows: list[tuple[int, int, int]] = []
        self.sr_rows: list[int] = []  # each subset-row cut's row
        self.n_rows = nb + g + 1
        self.cols = Found.concat([])
        self.sp = np.zeros(0, dtype=np.int64)
        self.ep = np.zeros(0, dtype=np.int64)
        self.cover = np.zeros((0, nb), dtype=np.int8)  # coefficient per target (dense: a few thousand columns)
        self.keys: set = set()

    def __len__(self) -> int:
        return len(self.cols)

    @staticmethod
    def key(found: Found, k: int):
        """What identifies a column: its ends, its flight and its walk."""
        return int(found.start[k]), int(found.end[k]), found.flight[k], found.walk[k]

    def add_columns(self, new: Found) -> int:
        """Add the columns not present yet; returns how many were added."""
        fresh = []
        for k in range(len(new)):
            key = self.key(new, k)
            if key not in self.keys:
                self.keys.add(key)
                fresh.append(k)
        if not fresh:
            return 0
        new = new.take(fresh)
        n, nb = len(new), self.n_bits
        sp = np.array([self.pos[int(s)] for s in new.start], dtype=np.int64)
        ep = np.array([self.pos[int(e)] for e in new.end], dtype=np.int64)
        cov = np.zeros((n, nb), dtype=np.int8)
        for k in range(n):
            for b, m in new.coverage(k).items():
                cov[k, b] = m
            for node in (int(new.start[k]), int(new.end[k])):
                b = self._bit_of(node)
                if b >= 0:
                    cov[k, b] = max(cov[k, b], 1)
        rows, cols, vals = [], [], []
        r, c = np.nonzero(cov.T)
        rows.append(r)
        cols.append(c)
        vals.append(cov.T[r, c].astype(float))
        moving = np.flatnonzero(sp != ep)
        rows += [nb + sp[moving], nb + ep[moving]]
        cols += [moving, moving]
        vals += [np.ones(len(moving)), -np.ones(len(moving))]
        if self.cuts:
            coef = self._cut_coefficients(sp, ep, cov, self.cuts)
            r, c = np.nonzero(coef)
            rows.append(np.asarray(self.cut_rows)[r])
            cols.append(c)
            vals.append(coef[r, c])
        if self.subset_rows:
            coef = sr.coefficients(cov, self.subset_rows)
            r, c = np.nonzero(coef)
            rows.append(np.asarray(self.sr_rows)[r])
            cols.append(c)
            vals.append(coef[r, c].astype(float))
        a = csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(self.n_rows, n))
        a.sort_indices()
        self.h.addCols(n, new.cost, np.zeros(n), np.full(n, np.inf), a.nnz,
                       a.indptr[:-1].astype(np.int32), a.indices.astype(np.int32), a.data)
        self.cols = Found.concat([self.cols, new])
        self.sp, self.ep = np.concatenate([self.sp, sp]), np.concatenate([self.ep, ep])
        self.cover = np.vstack([self.cover, cov])
        return n

    def _bit_of(self, node: int) -> int:
        if not hasattr(self, "_bits"):
            from .columns import TargetBits

            self._bits = TargetBits.of(self.instance)
        return self._bits.bit_of[node]

    def _cut_coefficients(self, sp, ep, cov, cuts) -> np.ndarray:
        """``coef[k, j]`` of column ``j`` in cut ``k = (bit, set mask)`` (its coverage ``cov[j]``)."""
        return cover_cuts.coefficients(sp, ep, lambda bit: cov[:, bit], cuts)

    def add_cuts(self, new) -> int:
        """Add cover-connectivity cuts ``(bit, set mask)`` over every column present."""
        present = set(self.cuts)
        new = [c for c in new if c not in present]
        if not new:
            return 0
        coef = self._cut_coefficients(self.sp, self.ep, self.cover, new)
        starts, idx, vals = [], [], []
        total = 0
        for k in range(len(new)):
            starts.append(total)
            nz = np.flatnonzero(coef[k])
            idx.append(self.first_col + nz)
            vals.append(coef[k, nz])
            total += len(nz)
        self.h.addRows(len(new), np.ones(len(new)), np.full(len(new), np.inf), total,
                       np.array(starts, dtype=np.int32), np.concatenate(idx).astype(np.int32), np.concatenate(vals))
        self.cuts.extend(new)
        self.cut_rows.extend(self._appended(len(new)))
        return len(new)

    def add_subset_rows(self, new) -> int:
        """Add subset-row cuts (target-bit triples, :mod:`.subset_rows`) over every column present."""
        present = set(self.subset_rows)
        new = [c for c in dict.fromkeys(tuple(sorted(c)) for c in new) if c not in present]
        if not new:
            return 0
        coef = sr.coefficients(self.cover, new)  # (cuts, columns)
        r, c = np.nonzero(coef)  # row by row: r is sorted
        starts = np.searchsorted(r, np.arange(len(new))).astype(np.int32)
        self.h.addRows(len(new), np.full(len(new), -np.inf), np.ones(len(new)), len(c), starts,
                       (self.first_col + c).astype(np.int32), coef[r, c].astype(float))
        self.subset_rows.extend(new)
        self.sr_rows.extend(self._appended(len(new)))
        return len(new)

    def _appended(self, count: int) -> range:
        """The indices of ``count`` rows just added to HiGHS, each with right-hand side 1 in ``rhs``."""
        rows = range(self.n_rows, self.n_rows + count)
        self.n_rows += count
        self.rhs = np.concatenate([self.rhs, np.ones(count)])
        return rows

    def solve(self, deadline: float | None = None) -> tuple[float, np.ndarray, np.ndarray] | None:
        """Solve the LP: ``(value, sortie values, row duals)``, or None when ``deadline`` (a
        ``time.perf_counter()`` value) stopped it first."""
        import highspy

        left = math.inf if deadline is None else max(0.0, deadline - time.perf_counter())
        self.h.setOptionValue("time_limit", left)
        self.h.run()
        if self.h.getModelStatus() == highspy.HighsModelStatus.kTimeLimit:
            return None
        if self.h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
            status = self.h.modelStatusToString(self.h.getModelStatus())
            raise RuntimeError(f"exact: the restricted master LP ended {status}")
        sol = self.h.getSolution()
        duals = np.asarray(sol.row_dual).copy()
        nb = self.n_bits
        # >= rows have nonnegative duals, <= rows nonpositive ones; HiGHS may return -1e-13.
        duals[:nb] = np.maximum(duals[:nb], 0.0)
        duals[self.cut_rows] = np.maximum(duals[self.cut_rows], 0.0)
        duals[self.sr_rows] = np.minimum(duals[self.sr_rows], 0.0)
        return self.h.getInfo().objective_function_value, np.asarray(sol.col_value)[self.first_col:], duals

    def dual_value(self, duals: np.ndarray) -> float:
        """``b . u``: the dual objective of ``duals`` (a valid bound when they are dual feasible)."""
        return float(self.rhs @ duals)

    def prices(self, duals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The duals as ``prize[a, b, bit]`` and ``const[a, b]`` (see :meth:`.labelling.FlightLabelling.price`)."""
        nb, g = self.n_bits, self.g
        pi, phi = duals[:nb], duals[nb: nb + g]
        prize = np.broadcast_to(pi, (g, g, nb)).copy()
        const = phi[:, None] - phi[None, :]
        positions = np.arange(g)
        for (bit, s_mask), beta in zip(self.cuts, duals[self.cut_rows], strict=True):
            if beta == 0.0:
                continue
            inside = (s_mask >> positions) & 1 == 1
            outside_start = ~inside[:, None]
            prize[:, :, bit] += beta * (outside_start & ~inside[None, :])
            const += beta * (outside_start & inside[None, :])
        return prize, const

    def subset_row_prices(self, duals: np.ndarray):
        """The subset-row cuts and their penalties (minus their duals), as the labelling takes them."""
        return np.array(self.subset_rows, dtype=np.int64).reshape(-1, 3), -np.minimum(duals[self.sr_rows], 0.0)

    def y_feasible(self, duals: np.ndarray) -> bool:
        """Whether the ``y_v`` columns price nonnegative (``-phi_v - mu >= 0``)."""
        nb, g = self.n_bits, self.g
        return bool((-(duals[nb: nb + g] + duals[nb + g]) >= -1e-9).all())

    def reduced_costs(self, duals: np.ndarray) -> np.ndarray:
        """Each present column's reduced cost under ``duals``."""
        prize, const = self.prices(duals)
        rc = self.cols.cost - (self.cover * prize[self.sp, self.ep]).sum(axis=1) - const[self.sp, self.ep]
        if self.subset_rows:
            rc = rc + self.subset_row_prices(duals)[1] @ sr.coefficients(self.cover, self.subset_rows)
        return rc

    def separate(self, x: np.ndarray, most: int = 100) -> list[tuple[int, int]]:
        """Violated cover-connectivity cuts at the LP point ``x`` (exact, by max-flow)."""
        def lhs(bit, s_mask):
            coef = self._cut_coefficients(self.sp, self.ep, self.cover, [(bit, s_mask)])[0]
            return float(coef @ x)

        return cover_cuts.separate(self.sp, self.ep, lambda idx: self.cover[idx], x, n_rnps=self.g,
                                   root_pos=self.root, lhs=lhs, known=self.cuts, most=most)

    def separate_subset_rows(self, x: np.ndarray, aois, most: int = 50) -> list[tuple[int, int, int]]:
        """The most violated subset-row cuts over the AOI bits ``aois`` at the LP point ``x``."""
        return sr.separate(self.cover, x, aois, known=set(self.subset_rows), most=most)


def plan_found(instance: Instance, plan) -> Found:
    """The sorties of a feasible plan as labelled columns (their own flights, walks and costs)."""
    from coroute.evaluate import evaluate

    from .columns import TargetBits

    bits = TargetBits.of(instance)
    index = instance.index
    ev = evaluate(instance, plan)
    start, end, flight, walk, walk_cover, cost = [], [], [], [], [], []
    for s in ev.sorties:
        sidx, eidx = index[s.start], index[s.end]
        start.append(sidx)
        end.append(eidx)
        flown = [bits.bit_of[index[v]] for v in s.visits if bits.bit_of[index[v]] >= 0]
        flight.append(tuple(dict.fromkeys(flown)))  # a repeated visit covers nothing more
        route = [index[v] for v in s.route]  # the road path, node by node
        passed = sorted({bits.bit_of[n] for n in route} - {-1, bits.bit_of[sidx], bits.bit_of[eidx]})
        walk.append(tuple(route[1:-1]))
        walk_cover.append(tuple(passed))
        cost.append(s.departure_s - s.takeoff_s)
    return Found(np.array(start, dtype=np.int64), np.array(end, dtype=np.int64), tuple(flight), tuple(walk),
                 tuple(walk_cover), np.array(cost, dtype=float), np.zeros(len(cost)))


def bound_of(value: float) -> float:
    """A dual value as a bound (``-inf`` for none)."""
    return value if math.isfinite(value) else -math.inf
