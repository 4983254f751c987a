"""Splice: the sorties after a replanned one, repaired cheaply so that the plan stays whole.

When a replanner moves a rendezvous or trims targets, the sorties planned after it no longer
fit: they start where the old rendezvous was, and the trimmed targets are in none of them.
:func:`splice` repairs them without a solver, in well under a millisecond on the ``rarp``
missions:

1. **re-anchor**: the first later sortie now takes off from the new rendezvous (its UGV on
   the shortest road); if that breaks its energy limit, empty repositioning sorties (the
   cheapest chain of feasible hops) bring both vehicles to where it started;
2. **re-insert**: each target that must still be served and that no later sortie covers
   goes, in the instance's node order, to the cheapest feasible position of a later sortie
   (least added duration); where none is feasible, a new sortie serving it alone is
   appended, reached by the cheapest chain of hops.

Every sortie it returns is energy-feasible, and every target it is given is covered unless
no feasible sortie can reach it (then it is returned as unservable, never silently dropped).
The re-optimisation is left to a re-solve at the next rendezvous (``docs/replan.md``).
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Iterable, Sequence

from ..model import Instance
from ..plan import Plan, Sortie
from ..tables import Tables, energy_limit, sortie_energy, sortie_time

_Sortie = tuple[int, list[int], int, list[int]]  # start, visits, end, UGV waypoints (node indices)


class _Rules:
    """The model's sortie rules on node indices, for one instance (see :func:`rules_of`)."""

    def __init__(self, instance: Instance):
        tb = Tables.of(instance)
        self.fly_s, self.drive_s, self.path_mask, self.bit = tb.fly_s, tb.drive_s, tb.path_mask, tb.node_bit
        self.rule, self.rnp_targets = tb.rule, instance.rnp_targets
        self.usable = energy_limit(tb.rule)  # a full battery: every sortie after a recharge
        self.rnps = list(instance.rnp_indices)
        self._component: dict[int, frozenset[int]] = {}

    def fly(self, start: int, visits: Sequence[int], end: int) -> float:
        path = [start, *visits, end]
        return sum(self.fly_s[a][b] for a, b in zip(path, path[1:]))

    def drive(self, waypoints: Sequence[int]) -> float:
        return sum(self.drive_s[a][b] for a, b in zip(waypoints, waypoints[1:]))

    def energy(self, fly: float, drive: float) -> float:
        return float(sortie_energy(self.rule, fly, drive))

    def cost_s(self, fly: float, drive: float) -> float:
        """Duration plus the recharge that follows."""
        return float(sortie_time(self.rule, fly, drive))

    def covered(self, sorties: Iterable[_Sortie]) -> int:
        mask = 0
        for start, visits, _end, waypoints in sorties:
            for v in visits:
                mask |= self.bit[v]
            if self.rnp_targets:
                mask |= self.bit[start]
                for a, b in zip(waypoints, waypoints[1:]):
                    mask |= self.path_mask[a][b]
        return mask

    def hops_from(self, source: int) -> tuple[dict[int, float], dict[int, int]]:
        """Cheapest chains of empty repositioning sorties from ``source`` to every RNP (Dijkstra)."""
        dist, pred, todo = {source: 0.0}, {}, set(self.rnps) | {source}
        while todo:
            a = min(todo, key=lambda n: dist.get(n, math.inf))
            if a not in dist:
                break
            todo.discard(a)
            for b in self.rnps:
                if b in todo:
                    fly, drive = self.fly_s[a][b], self.drive_s[a][b]
                    if self.energy(fly, drive) <= self.usable and dist[a] + self.cost_s(fly, drive) < dist.get(
                            b, math.inf):
                        dist[b], pred[b] = dist[a] + self.cost_s(fly, drive), a
        return dist, pred

    def component(self, rnp: int) -> frozenset[int]:
        """The RNPs that chains of empty repositioning sorties join to ``rnp`` (itself included)."""
        found = self._component.get(rnp)
        if found is None:
            found = frozenset(self.hops_from(rnp)[0])
            for r in found:
                self._component[r] = found
        return found

    def chain(self, pred: dict[int, int], source: int, target: int) -> list[_Sortie]:
        hops, node = [], target
        while node != source:
            hops.append((pred[node], [], node, [pred[node], node]))
            node = pred[node]
        return hops[::-1]


_RULES: dict[int, _Rules] = {}


def rules_of(instance: Instance) -> _Rules:
    """The sortie rules of ``instance``, built once and dropped with the instance."""
    key = id(instance)
    rules = _RULES.get(key)
    if rules is None:
        rules = _RULES[key] = _Rules(instance)
        weakref.finalize(instance, _RULES.pop, key, None)
    return rules


def continuable(instance: Instance, rnp: str) -> frozenset[str]:
    """The RNPs from which a mission that was to go on from ``rnp`` still can: those that chains
    of feasible empty sorties join to it."""
    return frozenset(instance.nodes[r].id for r in rules_of(instance).component(instance.index[rnp]))


def splice(instance: Instance, anchor: str, following: Sequence[Sortie],
           needed: Iterable[str]) -> tuple[Plan, tuple[str, ...]]:
    """The later sorties, made to start at ``anchor`` and to cover every target of ``needed``.

    Parameters
    ----------
    instance
        The mission.
    anchor
        The RNP where the UAV, docked and recharged, takes off next.
    following
        The sorties planned after the current one (the first may start elsewhere).
    needed
        Targets the continuation must serve (those it already covers stay where they are).

    Returns
    -------
    plan, unservable
        The repaired sorties (a plan starting at ``anchor``) and the targets no feasible
        sortie reachable from ``anchor`` can serve.
    """
    rules = rules_of(instance)
    index = instance.index
    here = index[anchor]
    sorties: list[_Sortie] = [(index[s.start], [index[v] for v in s.visits], index[s.end],
                               [index[w] for w in s.waypoints]) for s in following]
    if sorties and sorties[0][0] != here:
        start, visits, end, _ = sorties[0]
        moved = (here, visits, end, [here, end])
        if rules.energy(rules.fly(here, visits, end), rules.drive(moved[3])) <= rules.usable:
            sorties[0] = moved
        else:
            dist, pred = rules.hops_from(here)
            if start not in dist:
                raise ValueError(f"no chain of feasible sorties joins {anchor!r} to {instance.nodes[start].id!r}")
            sorties[:0] = rules.chain(pred, here, start)

    covered = rules.covered(sorties)
    unservable = []
    for t in sorted(index[n] for n in set(needed)):
        if covered & rules.bit[t]:
            continue
        if not _insert(rules, sorties, t) and not _append(rules, sorties, here, t):
            unservable.append(instance.nodes[t].id)
            continue
        covered = rules.covered(sorties)
    ids = instance.ids
    plan = Plan(tuple(Sortie(ids([s])[0], ids(v), ids([e])[0], ids(w)) for s, v, e, w in sorties))
    return plan, tuple(unservable)


def _insert(rules: _Rules, sorties: list[_Sortie], t: int) -> bool:
    """Put ``t`` where it adds the least duration to a later sortie without breaking its limit."""
    fly_s, best = rules.fly_s, None
    for k, (start, visits, end, waypoints) in enumerate(sorties):
        fly, drive = rules.fly(start, visits, end), rules.drive(waypoints)
        path = [start, *visits, end]
        for j in range(len(path) - 1):
            f = fly - fly_s[path[j]][path[j + 1]] + fly_s[path[j]][t] + fly_s[t][path[j + 1]]
            added = max(f, drive) - max(fly, drive)
            if rules.energy(f, drive) <= rules.usable and (best is None or added < best[0]):
                best = (added, k, j)
    if best is None:
        return False
    _, k, j = best
    start, visits, end, waypoints = sorties[k]
    sorties[k] = (start, visits[:j] + [t] + visits[j:], end, waypoints)
    return True


def _append(rules: _Rules, sorties: list[_Sortie], anchor: int, t: int) -> bool:
    """Append a sortie serving ``t`` alone, reached from the plan's last RNP by the cheapest hops."""
    last = sorties[-1][2] if sorties else anchor
    dist, pred = rules.hops_from(last)
    best = None
    for a in dist:
        for b in rules.rnps:
            fly, drive = rules.fly_s[a][t] + rules.fly_s[t][b], rules.drive_s[a][b]
            if rules.energy(fly, drive) <= rules.usable:
                cost = dist[a] + rules.cost_s(fly, drive)
                if best is None or cost < best[0]:
                    best = (cost, a, b)
    if best is None:
        return False
    _, a, b = best
    sorties += rules.chain(pred, last, a) + [(a, [t], b, [a, b])]
    return True
