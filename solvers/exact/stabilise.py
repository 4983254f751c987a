"""In-out dual stabilisation of column generation, and the bound it keeps valid at every step.

Column generation solves a restricted master LP and prices its optimal duals (the *out*
point). Those duals jump from one iteration to the next, and pricing at them finds columns
that the next iteration no longer wants (the tailing-off of column generation). In-out
stabilisation (Ben-Ameur and Neto 2007, a form of Wentges smoothing) also keeps an *in*
point: duals feasible for the full master, every column of nonnegative reduced cost. It
prices at ``sep = alpha in + (1 - alpha) out``:

* if pricing finds a column of negative reduced cost at ``sep``, that column is negative
  at ``out`` too (reduced costs are linear in the duals and nonnegative at ``in``), so it
  cuts off the restricted optimum: it is added;
* if an exhaustive pricing finds none, ``sep`` is feasible and becomes the in point.

The dual objective ``b . in`` of a feasible point is a lower bound on the master LP
(weak duality), hence on every plan: valid whatever the restricted master holds, and
rising each time the in point moves. The starting in point is zero (every column costs at
least zero; the end variables ``y`` cost nothing and price at zero). A cut added later
enters with dual zero, which keeps the point feasible and its value unchanged.

The gap ``b . out - b . in`` shrinks by ``alpha`` at least at each move; near the end
``alpha`` drops to zero and pricing at ``out`` itself certifies the LP optimum.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class InOut:
    """The in point of in-out stabilisation and its bound.

    Parameters
    ----------
    alpha
        Weight of the in point in the separation point while the gap is wide.
    exact_below
        Relative gap below which pricing is done at the out point (``alpha = 0``).
    """

    alpha: float = 0.5
    exact_below: float = 2e-4
    inner: np.ndarray = field(default_factory=lambda: np.zeros(0))
    value: float = 0.0
    moves: int = 0

    def fit(self, n: int) -> None:
        """Extend the in point to ``n`` rows: rows added since (cuts) enter with dual zero, which
        keeps it feasible with the same value."""
        if len(self.inner) < n:
            self.inner = np.concatenate([self.inner, np.zeros(n - len(self.inner))])

    def gap(self, lp_value: float) -> float:
        """Relative gap between the restricted LP's value and the bound."""
        return (lp_value - self.value) / max(abs(lp_value), 1.0)

    def separation_point(self, out: np.ndarray, lp_value: float) -> tuple[np.ndarray, bool]:
        """The duals to price at, and whether they are the out point itself."""
        self.fit(len(out))
        if self.gap(lp_value) <= self.exact_below:
            return out, True
        return self.alpha * self.inner + (1 - self.alpha) * out, False

    def feasible(self, duals: np.ndarray, value: float) -> bool:
        """An exhaustive pricing found no negative column at ``duals`` (dual objective ``value``).

        They become the in point when their bound is higher; returns whether it rose.
        """
        if value <= self.value:
            return False
        self.inner, self.value = duals.copy(), float(value)
        self.moves += 1
        return True
