"""The UGV's side of a sortie: every walk between two RNPs that no other walk beats.

A sortie from RNP ``s`` to RNP ``e`` lets the UGV drive any road walk from ``s`` to ``e``;
what it covers (with RNP targets on) is every RNP target on that walk, and what it costs
depends only on its drive time (``docs/model.md``: cost and energy are nondecreasing in the
drive when ``P_wait <= P``). So the UGV's useful walks are the *Pareto* ones: no other walk
from ``s`` to ``e`` covers a superset in no more time.

Each is a sequence of RNP-target waypoints joined by shortest road paths, visited in the
order of first visit, each waypoint not yet covered when it is reached (a walk through an
already covered waypoint is no shorter than the one that skips it and covers no less, see
``docs/exact.md``). A label-setting program over ``(covered set, last waypoint)`` keeps a
label only when no other label at the same waypoint covers a superset in no more time,
counting every RNP target the shortest paths pass through: on a tree-shaped road, like the
paper's, this leaves a few dozen walks per pair of ends where the program over waypoint
subsets alone holds ``2^(G-1)`` labels.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from coroute.model import Instance

from .columns import TargetBits, TooLarge, _check_deadline


@dataclass(frozen=True)
class WalkSet:
    """The Pareto walks of one ``(start, end)``.

    ``cover[k]`` is the mask of the RNP targets walk ``k`` passes, over the compact RNP
    positions of :class:`ParetoWalks` (its two ends left out: a sortie covers them
    anyway), ``drive_s[k]`` its drive time and ``waypoints[k]`` the RNPs it drives
    through (node indices, ends excluded) in order.
    """

    cover: np.ndarray
    drive_s: np.ndarray
    waypoints: tuple[tuple[int, ...], ...]

    def __len__(self) -> int:
        return len(self.drive_s)


class ParetoWalks:
    """The Pareto UGV walks of every pair of RNPs of ``instance``.

    Parameters
    ----------
    instance
        The mission; walks cover its RNP targets but the start (none when ``rnp_targets``
        is off: then each pair has only its shortest road path).
    max_labels
        Labels allowed per start RNP; :class:`~.columns.TooLarge` beyond (a road graph
        with many cycles).
    deadline
        A ``time.perf_counter()`` value; :class:`~.columns.OutOfTime` past it.

    Attributes
    ----------
    rnps
        The RNP node indices, in the order of :attr:`of`'s rows and columns.
    targets
        The RNP targets' node indices; bit ``k`` of a cover mask is ``targets[k]``.
    of
        ``of[a][b]``: the :class:`WalkSet` from ``rnps[a]`` to ``rnps[b]``.
    """

    def __init__(self, instance: Instance, *, max_labels: int = 2_000_000, deadline: float | None = None):
        self.rnps = rnps = list(instance.rnp_indices)
        targets = set(TargetBits.of(instance).node_of)  # the start is covered already
        self.targets = [r for r in rnps if r in targets]
        bit = {r: 1 << k for k, r in enumerate(self.targets)}
        drive = instance.drive_m / instance.ugv.speed_mps
        uav = instance.uav
        # With hovering the wait costs energy: energy >= P_wait * drive (P >= P_wait).
        max_drive = uav.usable_j / uav.wait_power_w if uav.wait_power_w > 0 else math.inf
        # passed[u][v]: the RNP targets on the shortest road path from u to v (both ends included).
        passed = {(u, v): sum(bit.get(n, 0) for n in instance.road_path(u, v)) for u in rnps for v in rnps}
        self.of = [[self._pair(s, e, [], passed, bit, drive, max_drive) for e in rnps] for s in rnps] \
            if not self.targets else [self._from(s, passed, bit, drive, max_drive, max_labels, deadline) for s in rnps]

    @staticmethod
    def _pair(s, e, _, passed, bit, drive, max_drive) -> WalkSet:
        d = float(drive[s, e])
        if d > max_drive * (1 + 1e-9):
            return WalkSet(np.zeros(0, dtype=np.int64), np.zeros(0), ())
        ends = bit.get(s, 0) | bit.get(e, 0)
        return WalkSet(np.array([passed[s, e] & ~ends], dtype=np.int64), np.array([d]), ((),))

    def _from(self, s, passed, bit, drive, max_drive, max_labels, deadline) -> list[WalkSet]:
        """Every Pareto walk from ``s``: labels ``(mask, last) -> (length, waypoints)``, then closed at each end."""
        start_mask = bit.get(s, 0)
        # labels[last]: list of (mask, length, waypoints), none dominating another.
        labels: dict[int, list[tuple[int, float, tuple[int, ...]]]] = {s: [(start_mask, 0.0, ())]}
        frontier = [(s, start_mask, 0.0, ())]
        count = 1
        while frontier:
            nxt = []
            for k, (last, mask, length, via) in enumerate(frontier):
                if k % 1024 == 0:
                    _check_deadline(deadline)
                for r in self.targets:
                    if mask & bit[r]:
                        continue
                    new_len = length + float(drive[last, r])
                    if new_len > max_drive * (1 + 1e-9):
                        continue
                    new_mask = mask | passed[last, r]
                    if _insert(labels.setdefault(r, []), new_mask, new_len, (*via, r)):
                        nxt.append((r, new_mask, new_len, (*via, r)))
                        count += 1
            if count > max_labels:
                raise TooLarge(f"more than {max_labels} UGV walk labels from one RNP")
            frontier = [f for f in nxt if any(lab[0] == f[1] and lab[1] == f[2] for lab in labels[f[0]])]
        out = []
        for e in self.rnps:
            ends = bit.get(s, 0) | bit.get(e, 0)
            closed: list[tuple[int, float, tuple[int, ...]]] = []
            for last, group in labels.items():
                for mask, length, via in group:
                    if last == e and via:  # ends at e already: the waypoint is the end
                        via = via[:-1]
                    total = length + float(drive[last, e])
                    if total > max_drive * (1 + 1e-9):
                        continue
                    _insert(closed, (mask | passed[last, e]) & ~ends, total, via)
            closed.sort(key=lambda w: (w[1], w[0]))
            out.append(WalkSet(np.array([w[0] for w in closed], dtype=np.int64),
                               np.array([w[1] for w in closed], dtype=float), tuple(w[2] for w in closed)))
        return out


def _insert(group: list, mask: int, length: float, via) -> bool:
    """Add ``(mask, length, via)`` to a group of labels none of which dominates another.

    A label dominates another when it covers a superset in no more time. Returns False
    (and leaves the group) when the new label is dominated; otherwise removes the labels
    it dominates.
    """
    for m, d, _ in group:
        if m | mask == m and d <= length:
            return False
    group[:] = [g for g in group if not (g[0] | mask == mask and length <= g[1])]
    group.append((mask, length, via))
    return True
