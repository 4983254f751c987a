"""A plan: the ordered sorties of the UAV, each with the UGV's road route to the rendezvous.

Plans name nodes by id, so that they read like the mission files; the evaluator
resolves the ids against an :class:`~coroute.model.Instance`.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from .model import Instance, InstanceError


def _ids(value, name: str) -> tuple[str, ...]:
    """A sequence of node ids (strings), each entry checked by position."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise InstanceError(name, f"must be a sequence of node ids (got {type(value).__name__} {value!r})")
    out = tuple(value)
    for k, node in enumerate(out):
        if not isinstance(node, str) or not node:
            raise InstanceError(f"{name}[{k}]", f"must be a node id, a non-empty string (got {node!r})")
    return out


@dataclass(frozen=True)
class Sortie:
    """One flight: take off at ``start``, fly over ``visits`` in order, land on the UGV at ``end``.

    Parameters
    ----------
    start, end
        RNP ids of take-off and rendezvous.
    visits
        Ordered ids of the AOIs (and, with ``rnp_targets``, RNPs) flown over.
    ugv_route
        Road waypoints the UGV drives through, from ``start`` to ``end`` inclusive,
        consecutive ones joined by shortest road paths. Empty means the shortest path
        from ``start`` to ``end``.
    """

    start: str
    visits: tuple[str, ...] = ()
    end: str = ""
    ugv_route: tuple[str, ...] = ()

    def __post_init__(self):
        if not isinstance(self.start, str) or not self.start:
            raise InstanceError("sortie.start", f"must be a node id, a non-empty string (got {self.start!r})")
        if not isinstance(self.end, str):
            raise InstanceError("sortie.end", f"must be a node id, a string (got {self.end!r})")
        object.__setattr__(self, "visits", _ids(self.visits, "sortie.visits"))
        object.__setattr__(self, "ugv_route", _ids(self.ugv_route, "sortie.ugv_route"))
        if not self.end:
            object.__setattr__(self, "end", self.start)

    @property
    def waypoints(self) -> tuple[str, ...]:
        """The UGV's waypoints, the default route spelled out."""
        return self.ugv_route or ((self.start,) if self.start == self.end else (self.start, self.end))


@dataclass(frozen=True)
class Plan:
    """An ordered list of sorties; sortie 1 starts at the depot, each next where the last ended."""

    sorties: tuple[Sortie, ...] = field(default_factory=tuple)

    def __post_init__(self):
        if isinstance(self.sorties, (str, bytes)) or not hasattr(self.sorties, "__iter__"):
            raise InstanceError("sorties", f"must be a sequence of Sortie (got {type(self.sorties).__name__})")
        object.__setattr__(self, "sorties", tuple(self.sorties))
        for k, sortie in enumerate(self.sorties):
            if not isinstance(sortie, Sortie):
                raise InstanceError(f"sorties[{k}]", f"must be a Sortie (got {type(sortie).__name__} {sortie!r})")

    def __len__(self) -> int:
        return len(self.sorties)

    def __iter__(self):
        return iter(self.sorties)

    @classmethod
    def from_indices(cls, instance: Instance, sorties: Iterable[tuple[int, Sequence[int], int]]) -> Plan:
        """Build a plan from ``(start, visits, end)`` node indices, UGV on shortest paths."""
        ids = instance.ids
        return cls(tuple(Sortie(ids([s])[0], ids(v), ids([e])[0]) for s, v, e in sorties))

    def expanded(self, instance: Instance) -> Plan:
        """The same plan with every UGV route written node by node along the road.

        Mission time and coverage are unchanged; this is the form the action-plan files
        carry, so a plan read back from them equals ``plan.expanded(instance)``.
        """
        index = instance.index
        out = []
        for s in self.sorties:
            route = instance.expand_route(index[w] for w in s.waypoints)
            out.append(Sortie(s.start, s.visits, s.end, instance.ids(route)))
        return Plan(tuple(out))
