"""Cover-connectivity cuts: a target covered from inside an RNP set needs the trail to enter it.

For a set ``S`` of RNPs without the root (the start, or the virtual root of a partly
charged start) and a target ``t``: in every plan, either some sortie taking off outside
``S`` covers ``t``, or the sorties covering ``t`` all take off inside ``S`` and then the
trail, which begins outside ``S``, has a sortie entering ``S``. So::

    sum of x_j over columns j taking off outside S that cover t or land in S  >=  1.

The plain connectivity rows of the master (``in(S) >= w_v``) tie the entry to an
activation variable that the LP can set to a sliver; these rows tie it to the cover, and
close most of the LP gap on the paper family (U15G5, first 12: from 2-12 % to 0-3.5 %).
A column's coefficient depends only on its ends and its cover, so the duals of these rows
price like the cover rows: per (start, end) a prize on ``t`` when neither end is in ``S``,
a constant when only the end is. (A column priced with a coefficient above 1 on ``t``, an
ng-route flight of :mod:`.labelling` that covers it twice, counts that many times when it
lands outside ``S``.)

Separation is exact, by one max-flow per target. Build a digraph on the RNPs plus a sink
``T``: a column that covers ``t`` is an arc from its start to ``T``, any other column an arc
from its start to its end, each with capacity ``x_j``. A cut separating the root from ``T``
has the RNPs outside ``S`` on the root's side and ``S`` with ``T`` on the other, and its
capacity is the left-hand side above; so the most violated cut of target ``t`` is a minimum
root-``T`` cut, one max-flow on ``G + 1`` nodes whatever the number of RNPs. (An arc of a
column covering ``t`` twice gets capacity ``x_j``, which can only understate its row there;
each cut found is checked against its exact left-hand side.)

Sets are bit masks over the positions of the RNPs.
"""

from __future__ import annotations

import numpy as np

from coroute.jit import njit


def coefficients(start_pos: np.ndarray, end_pos: np.ndarray, covered, cuts) -> np.ndarray:
    """``coef[k, j]``: column ``j``'s coefficient in cut ``k = (bit, set mask)``.

    ``covered(bit)`` gives each column's coefficient on target ``bit`` in the cover rows
    (0/1, or more for a column that covers it twice); a start position of ``-1`` marks a
    column leaving the virtual root (outside every set).
    """
    out = np.zeros((len(cuts), len(start_pos)))
    for k, (bit, s_mask) in enumerate(cuts):
        outside = (start_pos < 0) | ((s_mask >> np.maximum(start_pos, 0)) & 1 == 0)
        enters = (s_mask >> end_pos) & 1 == 1
        out[k] = outside * np.where(enters, 1.0, covered(bit))
    return out


@njit
def _max_flow(capacity, source, sink):
    """Edmonds-Karp on a dense capacity matrix: ``(flow, reached)``, ``reached`` marking the
    nodes the source reaches in the final residual graph (the source side of a minimum cut)."""
    n = capacity.shape[0]
    residual = capacity.copy()
    flow = 0.0
    parent = np.empty(n, dtype=np.int64)
    queue = np.empty(n, dtype=np.int64)
    while True:
        parent[:] = -1
        parent[source] = source
        head, tail = 0, 1
        queue[0] = source
        while head < tail and parent[sink] < 0:
            u = queue[head]
            head += 1
            for v in range(n):
                if parent[v] < 0 and residual[u, v] > 1e-12:
                    parent[v] = u
                    queue[tail] = v
                    tail += 1
        if parent[sink] < 0:
            break
        push = np.inf
        v = sink
        while v != source:
            u = parent[v]
            if residual[u, v] < push:
                push = residual[u, v]
            v = u
        v = sink
        while v != source:
            u = parent[v]
            residual[u, v] -= push
            residual[v, u] += push
            v = u
        flow += push
    return flow, parent >= 0


def separate(start_pos: np.ndarray, end_pos: np.ndarray, covers_of, x: np.ndarray, *, n_rnps: int,
             root_pos: int | None, lhs, known=(), most: int = 100, tolerance: float = 1e-4) -> list[tuple[int, int]]:
    """The most violated cover-connectivity cut of each target at the LP point ``x``.

    Parameters
    ----------
    start_pos, end_pos
        Each column's start and end RNP as positions ``0..n_rnps-1`` (a start of ``-1``:
        the virtual root).
    covers_of
        ``covers_of(idx)``: the columns ``idx``'s coefficients per target bit, a dense
        ``(len(idx), n_bits)`` array (only the support of ``x`` is asked for).
    x
        The LP values of the columns.
    root_pos
        The root's position, kept out of every set (``None``: the virtual root).
    lhs
        ``lhs(bit, set_mask)``: the cut's exact left-hand side at ``x``, to confirm it.
    known
        Cuts already in the model (skipped).
    most
        At most this many cuts, most violated first.

    Returns
    -------
    list of ``(bit, set_mask)``
        ``set_mask`` over the RNP positions.
    """
    support = np.flatnonzero(x > 1e-9)
    if not len(support):
        return []
    g = n_rnps
    source = g + 1 if root_pos is None else root_pos
    sp = np.where(start_pos[support] < 0, g + 1, start_pos[support])
    ep, xs = end_pos[support], x[support]
    cov = np.asarray(covers_of(support)) > 0
    moving = sp != ep
    known = set(known)
    candidates = []
    for bit in range(cov.shape[1]):
        capacity = np.zeros((g + 2, g + 2))
        hits = cov[:, bit]
        np.add.at(capacity, (sp[hits], np.full(int(hits.sum()), g)), xs[hits])
        other = ~hits & moving
        np.add.at(capacity, (sp[other], ep[other]), xs[other])
        flow, reached = _max_flow(capacity, source, g)
        if flow >= 1 - tolerance:
            continue
        s_mask = sum(1 << p for p in range(g) if not reached[p] and p != root_pos)
        if not s_mask or (bit, s_mask) in known:
            continue
        value = lhs(bit, s_mask)
        if value < 1 - tolerance:
            candidates.append((value, bit, s_mask))
    candidates.sort()
    return [(bit, s_mask) for _, bit, s_mask in candidates[:most]]
