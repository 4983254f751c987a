"""The odds of the search's random choices, its random numbers, and the moves on the whole tour.

:class:`MoveOdds` gathers every probability the search draws against (which ruin
operator, in which order the removed targets go back, where a block move cuts); the
kernels take it as :func:`odds_array`. Randomness inside the kernels is a 64-bit
xorshift (Marsaglia 2003) seeded per call from the solver's ``numpy.random.default_rng``,
its state passed by value (:func:`xorshift`, :func:`below`, :func:`unit`: no array, so no
reference counting in the kernels' loops), so a seed fixes the whole search.

:func:`block_move` is the one move that works on the bare tour: the order in which
sorties are flown decides where the UGV must drive, and the sortie-level moves of
:mod:`.localsearch` keep that order; these moves change it.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from coroute.jit import njit


class MoveOdds(NamedTuple):
    """The odds of the search moves' random choices (each a probability in [0, 1]).

    Attributes
    ----------
    random_ruin, related_ruin, sortie_ruin
        Chance that a ruin removes random targets, a seed target and its nearest, or one
        whole sortie; the rest of the time (``1 -`` their sum) it removes strings.
    far_first, near_first
        Chance that recreate reinserts the removed targets farthest from any sortie's
        take-off first, or nearest first; the rest of the time in random order.
    on_boundary
        Chance that a block move's run end falls on a sortie boundary (else anywhere).
    reverse
        Chance that a block move reverses a run in place (else it moves the run).
    flip
        Chance that a moved run goes back in reversed.
    """

    random_ruin: float = 0.25
    related_ruin: float = 0.25
    sortie_ruin: float = 0.25
    far_first: float = 0.25
    near_first: float = 0.25
    on_boundary: float = 0.75
    reverse: float = 0.5
    flip: float = 0.5


#: The odds the solver uses unless told otherwise.
DEFAULT_ODDS = MoveOdds()


def odds_array(odds: MoveOdds) -> np.ndarray:
    """``odds`` in the form the kernels take (numba types an array far faster than a ``NamedTuple``)."""
    return np.array(odds, dtype=np.float64)


@njit(inline=True)
def odds_of(values):
    """The :class:`MoveOdds` of :func:`odds_array` (inside a kernel)."""
    return MoveOdds(values[0], values[1], values[2], values[3], values[4], values[5], values[6], values[7])


@njit(inline=True)
def xorshift(x):
    """The next state of the generator: 64 bits, kept in an ``int64`` (boxed, it stays an ordinary int)."""
    y = np.uint64(x)
    y ^= y << np.uint64(13)
    y ^= y >> np.uint64(7)
    y ^= y << np.uint64(17)
    return np.int64(y)


@njit(inline=True)
def seeded(seed):
    """The generator's state for one call, from its seed (``0 < seed < 2**63``), warmed up."""
    x = np.int64(seed | 1)
    for _ in range(4):
        x = xorshift(x)
    return x


@njit(inline=True)
def below(x, n):
    """A draw in ``0..n-1`` from state ``x`` (advance ``x`` first)."""
    return np.int64(np.uint64(x) % np.uint64(n))


@njit(inline=True)
def unit(x):
    """A draw in [0, 1) from state ``x`` (advance ``x`` first)."""
    return np.float64(np.uint64(x) >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@njit
def _cut(x, cuts, n_cuts, n, on_boundary):
    """A cut of the tour: a sortie boundary with odds ``on_boundary``, else anywhere; and the new state."""
    x = xorshift(x)
    if n_cuts >= 2 and unit(x) < on_boundary:
        x = xorshift(x)
        return cuts[below(x, n_cuts)], x
    x = xorshift(x)
    return below(x, n + 1), x


@njit
def block_move(tour, rows, seed, odds):
    """A candidate tour that moves or reverses whole runs of the tour, mostly whole sorties.

    Reverse a run (2-opt on the tour, with odds ``odds.reverse``), or cut a run out and
    put it back elsewhere, reversed (``odds.flip``) or not (or-opt). Run ends fall on
    sortie boundaries of ``rows`` (:func:`.split.table_rows`) with odds
    ``odds.on_boundary``; ``odds`` as :func:`odds_array` makes it.
    """
    n = tour.shape[0]
    chance = odds_of(odds)
    x = seeded(seed)
    cuts = np.empty(rows.shape[0] + 1, dtype=np.int64)
    n_cuts = 0
    for k in range(rows.shape[0]):
        if rows[k, 1] > rows[k, 0]:
            if n_cuts == 0:
                cuts[n_cuts] = rows[k, 0]
                n_cuts += 1
            cuts[n_cuts] = rows[k, 1]
            n_cuts += 1
    out = tour.copy()
    if n < 2:
        return out
    a, x = _cut(x, cuts, n_cuts, n, chance.on_boundary)
    b, x = _cut(x, cuts, n_cuts, n, chance.on_boundary)
    while a == b:
        x = xorshift(x)
        b = below(x, n + 1)
    if a > b:
        a, b = b, a
    x = xorshift(x)
    if unit(x) < chance.reverse:
        out[a:b] = tour[a:b][::-1]
        return out
    run = tour[a:b].copy()
    x = xorshift(x)
    if unit(x) < chance.flip:
        run = run[::-1].copy()
    rest = np.concatenate((tour[:a], tour[b:]))
    # Where the run goes back in, among the remaining n - (b - a) + 1 gaps.
    gaps = rest.shape[0] + 1
    u, x = _cut(x, cuts, n_cuts, n, chance.on_boundary)
    if u > a:
        u = u - (b - a) if u >= b else a
    if u == a or u < 0 or u >= gaps:
        x = xorshift(x)
        u = below(x, gaps)
    out[:u] = rest[:u]
    out[u:u + run.shape[0]] = run
    out[u + run.shape[0]:] = rest[u:]
    return out
