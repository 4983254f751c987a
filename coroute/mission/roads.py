"""Where on the road network a reported position is: the UGV's place from its (x, y).

A UGV reports a position, not a place on the road; the replanners want a
:class:`~coroute.live.UGVState` (a node, or a road and an offset along it). :func:`ugv_place`
projects the position on the nearest road (roads are straight segments between their nodes,
their offsets scaled to the road's length).
"""

from __future__ import annotations

import math

from ..live import UGVState, road_length_m
from ..model import Instance

#: A position this close to a node (metres) is at the node.
AT_NODE_M = 0.05


def ugv_place(instance: Instance, x: float, y: float, ins_id: int | None = None) -> UGVState:
    """The place on the road nearest ``(x, y)``: a node when within :data:`AT_NODE_M` of one."""
    best = None
    for road in instance.roads:
        a, b = instance.node(road.a), instance.node(road.b)
        dx, dy = b.x - a.x, b.y - a.y
        span = dx * dx + dy * dy
        f = 0.0 if span == 0 else min(1.0, max(0.0, ((x - a.x) * dx + (y - a.y) * dy) / span))
        d = math.hypot(a.x + f * dx - x, a.y + f * dy - y)
        if best is None or d < best[0]:
            best = (d, road.a, road.b, f)
    _, a, b, f = best
    length = road_length_m(instance, a, b)
    offset = f * length
    straight = math.hypot(instance.node(b).x - instance.node(a).x, instance.node(b).y - instance.node(a).y)
    scale = length / straight if straight > 0 else 1.0
    if offset <= AT_NODE_M * scale:
        return UGVState(a, ins_id=ins_id)
    if length - offset <= AT_NODE_M * scale:
        return UGVState(b, ins_id=ins_id)
    return UGVState(a, b, offset, ins_id)
