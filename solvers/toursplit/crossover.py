"""Crossover of giant tours: the ordered crossover (OX) of Oliver, Smith & Holland (1987).

A giant tour is a permutation of the targets, so two good tours combine the way a
hybrid genetic search combines them (Prins 2004; Vidal et al. 2012): the child copies a
random slice of the first parent in place and fills the other positions, from the end
of the slice on (cyclically), with the missing targets in the order the second parent
visits them from there. The split then finds the child's best sorties, as for any tour.
"""

from __future__ import annotations

import numpy as np

from coroute.jit import njit

from .moves import below, seeded, xorshift


@njit
def ordered_crossover(first, second, seed):
    """The OX child of ``first`` and ``second`` (two permutations of ``0..n-1``)."""
    n = first.shape[0]
    child = np.empty(n, dtype=np.int64)
    if n < 2:
        child[:] = first
        return child
    x = xorshift(seeded(seed))
    a = below(x, n)
    x = xorshift(x)
    b = below(x, n)
    while b == a:
        x = xorshift(x)
        b = below(x, n)
    taken = np.zeros(n, dtype=np.bool_)
    # The slice a..b of the first parent (cyclically, b included), in place.
    p = a
    while True:
        child[p] = first[p]
        taken[first[p]] = True
        if p == b:
            break
        p = (p + 1) % n
    # The rest after b, in the second parent's order from b + 1 on.
    out = (b + 1) % n
    for q in range(n):
        t = second[(b + 1 + q) % n]
        if not taken[t]:
            child[out] = t
            out = (out + 1) % n
    return child
