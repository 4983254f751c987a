"""Subset-row cuts on triples of AOIs (Jepsen, Petersen, Spoorendonk and Pisinger 2008).

For three AOIs ``S``, a column's coefficient is ``floor(visits to S / 2)``, and the cut is

    ``sum_j floor(|S & flight_j| / 2) x_j <= 1``.

It is not valid for every plan: a plan may fly over an AOI twice. It holds for the plans
that visit each AOI once, and one of those is optimal: dropping a repeated AOI visit from a
flight gives a sortie that still covers everything the plan needs, whose flight is no
longer (the flight times are a metric) and whose time and energy are no larger (both are
nondecreasing in the flight when ``P_wait <= P``, :mod:`.labelling`). In such a plan the
flights visit the three AOIs three times in all, so at most one sortie visits two or
more of them: the left-hand side is at most 1. The master LP with these cuts is therefore
still a relaxation of the problem restricted to once-visited AOIs, whose optimum is the
mission's optimum: its bound stays valid. RNP targets are left out (a UGV passing one
covers it whether or not the UAV also does, so its visits cannot be dropped).

An ng-route column (:mod:`.labelling`) may visit an AOI twice; its coefficient follows the
same formula, which is what the labelling charges it, so its reduced cost is the LP's.

The LP points they cut off are the odd cycles of fractional columns that a set-cover LP
likes: three sorties at one half, each covering two of three AOIs.
"""

from __future__ import annotations

import numpy as np

#: Violation below which a cut is not reported.
MIN_VIOLATION = 1e-4


def coefficients(cover: np.ndarray, cuts) -> np.ndarray:
    """``coef[k, j]``: column ``j``'s coefficient in cut ``k`` (``cover[j, t]``: its visits to target bit ``t``)."""
    if not len(cuts):
        return np.zeros((0, cover.shape[0]), dtype=np.int64)
    idx = np.asarray(cuts, dtype=np.int64)
    visits = cover[:, idx].astype(np.int64).sum(axis=2)  # (columns, cuts)
    return (visits // 2).T


def separate(cover: np.ndarray, x: np.ndarray, aois, *, known=frozenset(),
             most: int = 50) -> list[tuple[int, int, int]]:
    """The ``most`` most violated cuts on triples of ``aois`` at the LP point ``x`` (sorted triples of bits).

    The triples are drawn from the AOIs that a fractional column visits: the cuts the LP
    violates are there (integral columns that visit an AOI twice would be a wasted visit).
    """
    positive = np.flatnonzero(x > 1e-9)
    fractional = positive[x[positive] < 1 - 1e-9]
    aois = np.asarray([a for a in aois if cover[fractional, a].any()], dtype=np.int64)
    m = len(aois)
    if m < 3:
        return []
    v = cover[np.ix_(positive, aois)].astype(np.int64)
    weight = x[positive]
    found = []
    for i in range(m - 2):
        for j in range(i + 1, m - 1):
            pair = v[:, i] + v[:, j]
            lhs = weight @ ((pair[:, None] + v[:, j + 1:]) // 2)
            for k in np.flatnonzero(lhs > 1 + MIN_VIOLATION):
                found.append((float(lhs[k]), (int(aois[i]), int(aois[j]), int(aois[j + 1 + k]))))
    found.sort(key=lambda item: (-item[0], item[1]))
    return [tuple(sorted(c)) for _, c in found if tuple(sorted(c)) not in known][:most]
