"""Targets that change while the mission runs: AOIs inserted (and optionally withdrawn) at a time.

A list of :class:`TargetEvent` is what an events file holds (:mod:`coroute.io.events`) and what
:func:`coroute.sim.simulate` feeds into a running mission: at ``time_s`` the AOIs ``added`` join
the mission and the pending AOIs ``removed`` leave it; the new targets are planned at the next
rendezvous (at once when the UAV is docked). A withdrawn AOI that was already served stays in
the accounts as served.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

from .model import Instance, InstanceError, Node


@dataclass(frozen=True)
class TargetEvent:
    """At ``time_s`` (mission clock), AOIs ``added`` join the mission and ``removed`` (ids) leave it."""

    time_s: float
    added: tuple[Node, ...] = ()
    removed: tuple[str, ...] = ()

    def __post_init__(self):
        t = self.time_s
        if isinstance(t, bool) or not isinstance(t, (int, float)) or not math.isfinite(t) or t < 0:
            raise InstanceError("events.time_s", f"must be a finite number >= 0 (got {t!r})")
        object.__setattr__(self, "time_s", float(t))
        object.__setattr__(self, "added", tuple(self.added))
        object.__setattr__(self, "removed", tuple(self.removed))
        for node in self.added:
            if not isinstance(node, Node) or node.kind != "aoi":
                raise InstanceError("events.add", f"only AOIs can be inserted (got {node!r})")


def check_events(instance: Instance, events: Iterable[TargetEvent]) -> tuple[TargetEvent, ...]:
    """The events in time order (stable), checked against the mission they will change.

    Every inserted id must be new (not a node of the mission nor inserted earlier), every
    withdrawn id an AOI of the mission or one inserted earlier, and each inserted AOI must be
    servable by some sortie of the mission as it starts.

    Raises
    ------
    InstanceError
        Naming the event (``events[k].add[j]``, ``events[k].remove[j]``).
    """
    ordered = sorted(enumerate(events), key=lambda ke: ke[1].time_s)
    known = {n.id: n.kind for n in instance.nodes}
    for k, event in ordered:
        for j, node in enumerate(event.added):
            if node.id in known:
                raise InstanceError(f"events[{k}].add[{j}]", f"id {node.id!r} is already a node of the mission")
            known[node.id] = "aoi"
        for j, node_id in enumerate(event.removed):
            if known.get(node_id) != "aoi":
                raise InstanceError(f"events[{k}].remove[{j}]", f"{node_id!r} is not an AOI of the mission")
    added = [node for _, e in ordered for node in e.added]
    if added:
        try:
            instance.replace(nodes=instance.nodes + tuple(added))
        except InstanceError as exc:
            where = next((f"events[{k}].add[{j}]" for k, e in ordered for j, n in enumerate(e.added)
                          if exc.field == f"nodes.{n.id}"), "events")
            raise InstanceError(where, exc.reason) from None
    return tuple(e for _, e in ordered)

