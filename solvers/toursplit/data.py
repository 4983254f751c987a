"""The per-instance arrays that the split and the search kernels read.

Targets and RNPs get compact positions of their own (``0..n_targets-1`` and
``0..n_rnps-1``) so that every kernel works on small dense numpy arrays. Times are in
seconds; energies in joules. The sortie rules come from :mod:`coroute.tables` (``rule``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from coroute.jit import njit
from coroute.model import Instance
from coroute.tables import SortieRule, Tables, feasible_times
from coroute_solvers.common import cheapest_chains, hop_times

#: Stands for "impossible" in the kernels (finite, so sums never turn into NaN).
INF = 1e300
#: A split state's take-off before anything is flown (the vehicles at the start, on the start battery).
VIRGIN = -1


@njit
def blank_table(n, m):
    """A split table for ``n`` targets and ``m`` RNPs with nothing reached (``split.SplitTable``'s arrays)."""
    arrived = np.full((n + 1, m), INF)
    departed = np.full((n + 1, m), INF)
    from_i = np.full((n + 1, m), -1, dtype=np.int64)
    from_r = np.full((n + 1, m), -1, dtype=np.int64)
    from_w = np.full((n + 1, m), -1, dtype=np.int64)
    moved_from = np.full((n + 1, m), -1, dtype=np.int64)
    reach = np.full(n + 1, n + 1, dtype=np.int64)
    return arrived, departed, from_i, from_r, from_w, moved_from, reach


@dataclass(frozen=True)
class SplitData:
    """Dense arrays of one instance, built once per solve; the kernels take them by name.

    Attributes
    ----------
    targets
        Node indices of the targets a tour orders: every pending AOI and, with
        ``rnp_targets``, every pending RNP except the start (covered from the outset).
    rnps
        Node indices of the RNPs; ``start`` is the start's position among them.
    target_fly, rnp_target_fly, rnp_fly, rnp_drive
        UAV flight seconds target-target, RNP-target, RNP-RNP; UGV seconds RNP-RNP.
    stop_fly
        The three flight tables as one matrix over the *stops* of a sortie: targets
        ``0..n-1``, then RNPs ``n..n+m-1`` (the local search indexes it without branches).
    on_path
        ``on_path[r, s, t]``: target ``t`` lies on the UGV's shortest road path from RNP
        ``r`` to RNP ``s`` (ends included), so a sortie ``r -> s`` covers it for free.
    is_rnp, target_rnp
        Whether target ``t`` is an RNP, and its position among the RNPs (-1 for an AOI).
    rule, rule_array
        The instance's sortie rules (:class:`coroute.tables.SortieRule`), and the same as
        the array that kernels take (:meth:`~coroute.tables.SortieRule.as_array`).
    hop_closure, hop_next
        Cheapest chain of empty repositioning sorties between two RNPs (full battery)
        and the next RNP on it; ``INF`` / -1 where no chain exists.
    first_reach, first_via
        Cheapest way to be at RNP ``r`` after the first sortie(s) when the first is an
        empty hop from the start on the start battery, and that first hop's end.
    neighbours
        ``neighbours[t]``: the other targets by increasing flight time from ``t``.
    nearest_rnps
        ``nearest_rnps[t]``: the RNPs by increasing flight time from target ``t`` (the
        candidate block ends of a granular split).
    """

    targets: np.ndarray
    rnps: np.ndarray
    start: int
    target_fly: np.ndarray
    rnp_target_fly: np.ndarray
    rnp_fly: np.ndarray
    rnp_drive: np.ndarray
    stop_fly: np.ndarray
    on_path: np.ndarray
    is_rnp: np.ndarray
    target_rnp: np.ndarray
    rule: SortieRule
    rule_array: np.ndarray
    hop_closure: np.ndarray
    hop_next: np.ndarray
    first_reach: np.ndarray
    first_via: np.ndarray
    neighbours: np.ndarray
    nearest_rnps: np.ndarray

    @classmethod
    def of(cls, instance: Instance) -> SplitData:
        """Build the arrays of ``instance``."""
        tb = Tables.of(instance)
        fly_s = np.asarray(tb.fly_s, dtype=np.float64)
        drive_s = np.asarray(tb.drive_s, dtype=np.float64)
        start_node = instance.start_index
        targets = np.array([t for t in instance.target_indices if t != start_node], dtype=np.int64)
        rnps = np.array(instance.rnp_indices, dtype=np.int64)
        start = int(np.flatnonzero(rnps == start_node)[0])
        m, n = len(rnps), len(targets)
        on_path = np.zeros((m, m, n), dtype=np.bool_)
        for a in range(m):
            row = tb.path_mask[rnps[a]]
            for b in range(m):
                mask = row[rnps[b]]
                for k in range(n):
                    on_path[a, b, k] = (mask >> int(targets[k])) & 1
        rule = tb.rule
        rnp_fly = fly_s[np.ix_(rnps, rnps)]
        rnp_drive = drive_s[np.ix_(rnps, rnps)]
        closure, nxt = cheapest_chains(hop_times(instance))
        closure = np.minimum(closure, INF)
        # The first hop flies on the start battery, and its recharge refills the start's deficit.
        first_hop = np.minimum(feasible_times(rule, rnp_fly, rnp_drive, first=True), INF)[start]
        via_cost = first_hop[:, None] + closure  # first hop to r1, then a chain r1 -> r
        first_via = np.argmin(via_cost, axis=0).astype(np.int64)
        first_reach = np.minimum(via_cost[first_via, np.arange(m)], INF)
        target_fly = np.ascontiguousarray(fly_s[np.ix_(targets, targets)])
        neighbours = np.argsort(target_fly, axis=1, kind="stable")[:, 1:].astype(np.int64) if n > 1 else (
            np.zeros((n, 0), dtype=np.int64))
        rnp_target_fly = np.ascontiguousarray(fly_s[np.ix_(rnps, targets)]).reshape(m, n)
        return cls(
            targets=targets, rnps=rnps, start=start, target_fly=target_fly, rnp_target_fly=rnp_target_fly,
            rnp_fly=np.ascontiguousarray(rnp_fly), rnp_drive=np.ascontiguousarray(rnp_drive),
            stop_fly=np.ascontiguousarray(np.block([[target_fly, rnp_target_fly.T], [rnp_target_fly, rnp_fly]])),
            on_path=on_path, is_rnp=np.array([instance.nodes[t].kind == "rnp" for t in targets], dtype=np.bool_),
            target_rnp=np.array([int(np.flatnonzero(rnps == t)[0]) if instance.nodes[t].kind == "rnp" else -1
                                 for t in targets], dtype=np.int64),
            rule=rule, rule_array=rule.as_array(), hop_closure=closure, hop_next=nxt,
            first_reach=first_reach, first_via=first_via, neighbours=np.ascontiguousarray(neighbours),
            nearest_rnps=np.argsort(rnp_target_fly_t(fly_s, rnps, targets), axis=1, kind="stable").astype(np.int64),
        )

    @property
    def n_targets(self) -> int:
        return len(self.targets)


def rnp_target_fly_t(fly_s: np.ndarray, rnps: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """Flight seconds target -> RNP, ``(n_targets, n_rnps)``."""
    return fly_s[np.ix_(targets, rnps)].reshape(len(targets), len(rnps))
