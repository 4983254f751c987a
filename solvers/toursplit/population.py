"""The elite pool: good, mutually different giant tours, the parents of crossovers.

Every search phase (one late-acceptance run from a start tour until it stalls) offers
its best tour. The pool keeps at most ``capacity`` of them and, when full, drops the one
with the worst *biased fitness* of Vidal et al.'s hybrid genetic search (2012): its rank
by cost plus ``1 - elite / size`` times its rank by diversity (the mean broken-pairs
distance to its ``close`` nearest members), so that a tour that is worse but unlike the
others may stay. Clones (same cost, distance 0) are never kept twice. Parents are drawn
by binary tournaments on the same fitness.
"""

from __future__ import annotations

import numpy as np


def broken_pairs(a: np.ndarray, b: np.ndarray) -> float:
    """Share of the targets whose successor in tour ``a`` is not next to them in tour ``b``."""
    n = len(a)
    if n < 2:
        return 0.0
    after_a, after_b, before_b = (np.full(n, -1, dtype=np.int64) for _ in range(3))
    after_a[a[:-1]] = a[1:]
    after_b[b[:-1]] = b[1:]
    before_b[b[1:]] = b[:-1]
    return float(np.mean((after_a != after_b) & (after_a != before_b)))


class ElitePool:
    """Up to ``capacity`` distinct good tours, kept diverse (see the module docstring).

    Parameters
    ----------
    capacity
        Most tours kept.
    elite
        How many of the best keep their place whatever their diversity.
    close
        Members over which a tour's diversity is averaged.
    """

    def __init__(self, capacity: int = 8, elite: int = 3, close: int = 3):
        self.capacity, self.elite, self.close = capacity, elite, close
        self.tours: list[np.ndarray] = []
        self.costs: list[float] = []

    def __len__(self) -> int:
        return len(self.tours)

    def add(self, tour: np.ndarray, cost: float) -> bool:
        """Offer ``tour``; returns whether it was kept."""
        for other, c in zip(self.tours, self.costs, strict=True):
            if abs(c - cost) <= 1e-9 * max(1.0, abs(cost)) and broken_pairs(tour, other) == 0.0:
                return False
        self.tours.append(tour.copy())
        self.costs.append(cost)
        if len(self.tours) > self.capacity:
            worst = int(np.argmax(self._fitness()))
            del self.tours[worst], self.costs[worst]
            return worst != len(self.tours)
        return True

    def parents(self, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """Two different members, each the fitter of two drawn at random."""
        fitness = self._fitness()

        def tournament(exclude: int) -> int:
            choices = [k for k in range(len(self.tours)) if k != exclude]
            a, b = rng.choice(choices, 2, replace=len(choices) < 2)
            return int(a if fitness[a] <= fitness[b] else b)

        first = tournament(-1)
        second = tournament(first)
        return self.tours[first], self.tours[second]

    def _fitness(self) -> np.ndarray:
        """Biased fitness per member (lower is better)."""
        size = len(self.tours)
        if size == 1:
            return np.zeros(1)
        distance = np.array([[broken_pairs(a, b) for b in self.tours] for a in self.tours])
        np.fill_diagonal(distance, np.inf)
        close = min(self.close, size - 1)
        diversity = np.sort(distance, axis=1)[:, :close].mean(axis=1)
        cost_rank = np.argsort(np.argsort(self.costs, kind="stable"), kind="stable")
        diversity_rank = np.argsort(np.argsort(-diversity, kind="stable"), kind="stable")
        weight = 1.0 - min(self.elite, size) / size
        return (cost_rank + weight * diversity_rank) / size
