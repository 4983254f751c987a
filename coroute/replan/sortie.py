"""The sortie in flight, as a replanner reads it from the live state and the two action plans.

A replanner called mid-sortie needs: where the UAV is, its energy and elapsed sortie time,
the visits it still has to fly (the one in flight first), the rendezvous, where the UGV is
and the rest of its route there, and the sorties planned after this one. :func:`live_sortie`
reads all of it into a :class:`LiveSortie`; :func:`sorties_of` turns the actions of later
sorties back into :class:`~coroute.plan.Sortie` s, so that they can be repaired and written
out again.

:class:`NominalTiming` is how long legs and drives take at the instance's nominal speeds (the
paper's RARP plans with them); an estimating replanner substitutes its own timing.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from ..actions import ALLOW_LAND, ALLOW_TAKEOFF, LAND, MOVE, TAKEOFF, Action, ActionPlan
from ..live import Airborne, UGVState, road_length_m, ugv_drive_m
from ..model import Instance
from ..plan import Sortie
from ..tables import Tables, sortie_energy


class PlanStateError(ValueError):
    """The action plans do not fit the live state (no landing ahead, an unpaired rendezvous, ...)."""


# ----------------------------------------------------------------------------- timing
@dataclass(frozen=True)
class NominalTiming:
    """Leg and drive durations at the instance's nominal speeds."""

    uav_speed_mps: float
    ugv_speed_mps: float

    @classmethod
    def of(cls, instance: Instance) -> NominalTiming:
        """The nominal timing of ``instance``."""
        return cls(instance.uav.speed_mps, instance.ugv.speed_mps)

    def fly_s(self, ax: float, ay: float, bx: float, by: float) -> float:
        """Seconds to fly the straight leg from (ax, ay) to (bx, by)."""
        return math.hypot(bx - ax, by - ay) / self.uav_speed_mps

    def drive_s(self, metres: float) -> float:
        """Seconds for the UGV to drive ``metres`` of road."""
        return metres / self.ugv_speed_mps


def rest_energy_j(instance: Instance, fly_s: float, drive_s: float) -> float:
    """Energy the rest of a sortie draws: flying ``fly_s``, then waiting for a UGV ``drive_s`` away.

    The model's sortie rule (:func:`coroute.tables.sortie_energy`) applied from now on.
    """
    return float(sortie_energy(Tables.of(instance).rule, fly_s, drive_s))


# ----------------------------------------------------------------------------- the live sortie
@dataclass(frozen=True)
class LiveSortie:
    """The sortie in flight.

    Attributes
    ----------
    instance
        The mission.
    x, y, energy_j, elapsed_s
        The UAV's position, battery energy and seconds since take-off.
    visits
        The visits still to fly, in order; the first is the one in flight (empty when the
        UAV is on its way to land).
    rendezvous, land_id
        Where the sortie ends and the landing's ``ins_id``.
    ugv
        Where the UGV is.
    ugv_route
        The road nodes the UGV still drives through to the rendezvous along its current
        route (the node it heads for first; empty when it is there).
    ugv_route_m
        Metres along that route.
    following_uav, following_ugv
        The actions after the landing (the later sorties).
    clock_s
        Mission clock.
    """

    instance: Instance
    x: float
    y: float
    energy_j: float
    elapsed_s: float
    visits: tuple[str, ...]
    rendezvous: str
    land_id: int
    ugv: UGVState
    ugv_route: tuple[str, ...]
    ugv_route_m: float
    following_uav: tuple[Action, ...]
    following_ugv: tuple[Action, ...]
    clock_s: float

    def position_of(self, node: str) -> tuple[float, float]:
        """(x, y) of a node."""
        n = self.instance.node(node)
        return n.x, n.y

    def covers(self, visits: Sequence[str], ugv_path: Sequence[str]) -> frozenset[str]:
        """Targets a sortie rest covers: its visits and, with RNP targets, the RNPs the UGV passes."""
        covered = set(visits)
        if self.instance.rnp_targets:
            covered.update(n for n in ugv_path if self.instance.node(n).kind == "rnp")
        return frozenset(covered)

    def prefix_s(self, timing) -> list[float]:
        """Flight times from the UAV through the remaining visits: ``[0, to the 1st, to the 2nd, ...]``."""
        out, (px, py) = [0.0], (self.x, self.y)
        for v in self.visits:
            vx, vy = self.position_of(v)
            out.append(out[-1] + timing.fly_s(px, py, vx, vy))
            px, py = vx, vy
        return out

    def planned_fly_s(self, timing) -> float:
        """The flight of the rest of the sortie as planned: through the remaining visits to the rendezvous."""
        last = self.position_of(self.visits[-1]) if self.visits else (self.x, self.y)
        return self.prefix_s(timing)[-1] + timing.fly_s(*last, *self.position_of(self.rendezvous))

    @property
    def planned_cover(self) -> frozenset[str]:
        """What the rest of the sortie as planned would serve."""
        return self.covers(self.visits, self.ugv_route)


def _after_active(plan: ActionPlan, active: int | None) -> tuple[Action, ...]:
    """The actions from the one with ``active`` on (every action when ``None``); earlier ones are done."""
    if active is None:
        return plan.actions
    return tuple(a for a in plan.actions if a.ins_id >= active)


def live_sortie(instance: Instance, uav: Airborne, ugv: UGVState, uav_plan: ActionPlan, ugv_plan: ActionPlan,
                clock_s: float) -> LiveSortie:
    """Read the sortie in flight from the live state and the current action plans.

    The plans are what is left to do (actions before the ones the vehicles are executing,
    if present, are taken as done).

    Raises
    ------
    PlanStateError
        When the UAV plan has no ``land_on_UGV`` ahead, or the UGV plan no matching
        ``allow_land_on_UGV``.
    """
    actions = _after_active(uav_plan, uav.ins_id)
    visits, land = _moves_until(actions, lambda k, a: k == 0 and a.kind == TAKEOFF)
    if land is None:
        raise PlanStateError("the UAV is airborne but its plan has no land_on_UGV ahead")
    if actions[land].kind != LAND:
        raise PlanStateError(f"the UAV is airborne but its plan has a {actions[land].kind} (ins_id "
                             f"{actions[land].ins_id}) before its next land_on_UGV")
    landing = actions[land]

    ugv_actions = _after_active(ugv_plan, ugv.ins_id)
    route, allow = _moves_until(ugv_actions, lambda k, a: a.kind == ALLOW_TAKEOFF and a.ins_id < landing.ins_id)
    if allow is None or ugv_actions[allow].kind != ALLOW_LAND or ugv_actions[allow].ins_id != landing.ins_id:
        raise PlanStateError(f"the UGV plan has no allow_land_on_UGV with ins_id {landing.ins_id} next")
    if ugv_actions[allow].node != landing.node:
        raise PlanStateError(f"landing {landing.ins_id}: the UAV lands at {landing.node!r}, the UGV allows it at "
                             f"{ugv_actions[allow].node!r}")
    if not route or route[-1] != landing.node:
        route.append(landing.node)
    if ugv.at_node and route[0] == ugv.node:
        route = route[1:]
    return LiveSortie(
        instance=instance, x=float(uav.x), y=float(uav.y), energy_j=float(uav.energy_j),
        elapsed_s=float(uav.sortie_elapsed_s), visits=tuple(visits), rendezvous=landing.node,
        land_id=landing.ins_id, ugv=ugv, ugv_route=tuple(route), ugv_route_m=_route_m(instance, ugv, route),
        following_uav=actions[land + 1:], following_ugv=ugv_actions[allow + 1:], clock_s=float(clock_s),
    )


def _moves_until(actions: Sequence[Action], skip) -> tuple[list[str], int | None]:
    """The nodes of the moves that open ``actions``, and the index of the first action that is
    neither a move nor ``skip(k, action)`` (``None`` when there is none)."""
    nodes = []
    for k, a in enumerate(actions):
        if a.kind == MOVE:
            nodes.append(a.node)
        elif not skip(k, a):
            return nodes, k
    return nodes, None


def _route_m(instance: Instance, ugv: UGVState, route: Sequence[str]) -> float:
    """Metres from where the UGV is through ``route`` (its remaining nodes, in order)."""
    if not route:
        return 0.0
    first = route[0]
    if ugv.at_node:
        metres = float(instance.drive_m[instance.index[ugv.node], instance.index[first]])
    elif first == ugv.toward:
        metres = road_length_m(instance, ugv.node, ugv.toward) - ugv.offset_m
    elif first == ugv.node:
        metres = ugv.offset_m
    else:
        metres = ugv_drive_m(instance, ugv, first)
    index, drive = instance.index, instance.drive_m
    return metres + sum(float(drive[index[a], index[b]]) for a, b in zip(route, route[1:]))


def ugv_path(instance: Instance, ugv: UGVState, target: str) -> tuple[tuple[str, ...], float]:
    """The UGV's shortest road path from where it is to ``target``: the nodes it drives through
    (not the one it stands at) and the metres.

    Part-way along a road it first drives to whichever end of that road gives the shorter way.
    """
    index, ids = instance.index, instance.ids
    t = index[target]
    if ugv.at_node:
        path = ids(instance.road_path(index[ugv.node], t))[1:]
        return path, float(instance.drive_m[index[ugv.node], t])
    length = road_length_m(instance, ugv.node, ugv.toward)
    back = ugv.offset_m + float(instance.drive_m[index[ugv.node], t])
    ahead = length - ugv.offset_m + float(instance.drive_m[index[ugv.toward], t])
    end = ugv.node if back <= ahead else ugv.toward
    return ids(instance.road_path(index[end], t)), min(back, ahead)


def sorties_of(uav: Sequence[Action], ugv: Sequence[Action]) -> tuple[Sortie, ...]:
    """The sorties that whole-sortie actions describe (take-off to landing on both vehicles).

    Raises
    ------
    PlanStateError
        When the two lists do not pair up sortie by sortie.
    """
    uav_sorties: list[tuple[str, list[str], str]] = []
    for a in uav:
        if a.kind == TAKEOFF:
            uav_sorties.append((a.node, [], ""))
        elif not uav_sorties or uav_sorties[-1][2]:
            raise PlanStateError(f"UAV action {a.ins_id} ({a.kind}) is outside a sortie")
        elif a.kind == MOVE:
            uav_sorties[-1][1].append(a.node)
        elif a.kind == LAND:
            uav_sorties[-1] = (uav_sorties[-1][0], uav_sorties[-1][1], a.node)
        else:
            raise PlanStateError(f"UAV action {a.ins_id} ({a.kind}) cannot be part of a later sortie")
    routes: list[list[str]] = []
    closed: list[bool] = []
    for a in ugv:
        if a.kind == ALLOW_TAKEOFF:
            routes.append([a.node])
            closed.append(False)
        elif not routes or closed[-1]:
            if a.kind == MOVE:  # driving between sorties (never planned) would be lost
                raise PlanStateError(f"UGV action {a.ins_id} moves outside a sortie")
            raise PlanStateError(f"UGV action {a.ins_id} ({a.kind}) is outside a sortie")
        elif a.kind == MOVE:
            routes[-1].append(a.node)
        elif a.kind == ALLOW_LAND:
            closed[-1] = True
        else:
            raise PlanStateError(f"UGV action {a.ins_id} ({a.kind}) cannot be part of a later sortie")
    if len(routes) != len(uav_sorties) or not all(closed) or any(not end for _, _, end in uav_sorties):
        raise PlanStateError(f"the later sorties do not pair up: {len(uav_sorties)} UAV, {len(routes)} UGV")
    out = []
    for (start, visits, end), route in zip(uav_sorties, routes):
        if route[0] != start or route[-1] != end:
            raise PlanStateError(f"a later sortie flies {start!r} -> {end!r} but the UGV drives {route[0]!r} -> "
                                 f"{route[-1]!r}")
        out.append(Sortie(start, tuple(visits), end, tuple(route)))
    return tuple(out)
