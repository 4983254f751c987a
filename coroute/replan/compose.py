"""Write a replanner's decision for the sortie in flight as the two vehicles' action plans.

A :class:`Decision` (what :func:`~coroute.replan.rarp.rarp` returns) says what the rest of the sortie in flight becomes;
:func:`compose` writes it, with fresh ``ins_id`` s and end times from the live clock, followed
by the later sorties repaired by :func:`~coroute.replan.splice.splice` and timed by the
evaluator (:func:`coroute.actions.plan_actions`):

- phases 2 and 3: the UAV flies the kept visits and lands at the new rendezvous; the UGV
  drives there on the shortest road; the later sorties take off from there after the recharge;
- phase 4: the UAV's ``emergency_land`` where it is; the UGV drives to the recovery node and
  ``recover_UAV`` (same ``ins_id``), then carries the UAV along the shortest road to the
  nearest RNP from which the mission can go on (the recovery node itself when it is one),
  where the later sorties start; the UAV recharges from the recovery on, aboard.
"""

from __future__ import annotations

import weakref
from collections.abc import Iterable
from dataclasses import dataclass

from ..actions import ALLOW_LAND, EMERGENCY_LAND, LAND, MOVE, RECOVER, Action, ActionPlan, plan_actions
from ..model import Agents, Instance
from ..replanner import Replan
from ..tables import Tables, recharge_time
from .sortie import LiveSortie, NominalTiming, sorties_of, ugv_path
from .splice import continuable, splice


@dataclass(frozen=True)
class Decision:
    """What :func:`~coroute.replan.rarp.rarp` decided for the sortie in flight.

    Attributes
    ----------
    phase
        1 (keep), 2 (roll back), 3 (roll back with the relaxed margin), 4 (emergency landing).
    alpha
        The safety factor of the last check made (the one the answer is feasible under, for
        phases 1-3).
    rendezvous
        Where the sortie now ends (phases 1-3); ``None`` for an emergency landing.
    kept
        The visits still flown, in order (a prefix of the remaining ones).
    trimmed
        The visits taken out (the rest of the remaining ones).
    fly_s, drive_s
        The UAV's flight from now to the rendezvous and the UGV's drive there, as predicted.
    energy_j, budget_j
        What that rest of the sortie draws and the budget it had to fit in
        (``energy_left - (1 - alpha) E``).
    recovery
        Phase 4: the road node where the UGV picks the UAV up.
    """

    phase: int
    alpha: float
    rendezvous: str | None
    kept: tuple[str, ...]
    trimmed: tuple[str, ...]
    fly_s: float
    drive_s: float
    energy_j: float
    budget_j: float
    recovery: str | None = None

    @property
    def changed(self) -> bool:
        """False only for phase 1."""
        return self.phase != 1


def compose(live: LiveSortie, decision: Decision, *, first_ins_id: int, version: int, mission: str,
            pending: Iterable[str], timing=None,
            info: dict | None = None) -> Replan:
    """The :class:`Replan` that carries out ``decision``.

    Parameters
    ----------
    live
        The sortie in flight.
    decision
        What to do with it (phase 2, 3 or 4; phase 1 keeps the plans and needs no writing).
    first_ins_id
        The first fresh ``ins_id``.
    version
        The new plans' version.
    mission
        The mission's name.
    pending
        Every target not served yet: the new plans serve each (the later sorties take the
        ones the sortie in flight no longer does).
    timing
        Leg and drive durations for the end times (default: nominal).
    info
        Extra entries for :attr:`Replan.info`.
    """
    instance = live.instance
    timing = NominalTiming.of(instance) if timing is None else timing
    ids = iter(range(first_ins_id, 1 << 62))
    uav: list[Action] = []
    ugv: list[Action] = []
    clock = live.clock_s

    def at(kind: str, node: str, t: float, ins_id: int | None = None) -> Action:
        x, y = live.position_of(node)
        return Action(kind, next(ids) if ins_id is None else ins_id, node, x, y, t)

    def drive(path, metres_to_first: float, t0: float) -> float:
        """Append the UGV's moves along ``path``; return its arrival time."""
        metres, prev = metres_to_first, None
        t = t0
        for node in path:
            if prev is not None:
                metres += float(instance.drive_m[instance.index[prev], instance.index[node]])
            t = t0 + timing.drive_s(metres)
            ugv.append(at(MOVE, node, t))
            prev = node
        return t

    if decision.phase in (2, 3):
        t, (px, py) = clock, (live.x, live.y)
        for v in decision.kept:
            vx, vy = live.position_of(v)
            t += timing.fly_s(px, py, vx, vy)
            uav.append(at(MOVE, v, t))
            px, py = vx, vy
        path, metres = ugv_path(instance, live.ugv, decision.rendezvous)
        drive(path, _to_first(instance, live, path, metres), clock)
        landing = clock + max(decision.fly_s, decision.drive_s)
        land_id = next(ids)
        uav.append(at(LAND, decision.rendezvous, landing, land_id))
        ugv.append(at(ALLOW_LAND, decision.rendezvous, landing, land_id))
        anchor, touchdown, ready = decision.rendezvous, landing, landing
        covered = live.covers(decision.kept, path) | {anchor}
    else:
        path, metres = ugv_path(instance, live.ugv, decision.recovery)
        arrival = drive(path, _to_first(instance, live, path, metres), clock)
        land_id = next(ids)
        touchdown = max(clock, arrival)  # the UAV is aboard again
        uav.append(Action(EMERGENCY_LAND, land_id, None, live.x, live.y, clock))
        ugv.append(at(RECOVER, decision.recovery, touchdown, land_id))
        anchor = nearest_rnp(instance, decision.recovery, continuable(instance, live.rendezvous))
        carry = instance.ids(instance.road_path(instance.index[decision.recovery], instance.index[anchor]))[1:]
        ready = touchdown
        if carry:
            ready = drive(carry, float(instance.drive_m[instance.index[decision.recovery], instance.index[carry[0]]]),
                          touchdown)
        covered = live.covers((), (*path, decision.recovery, *carry)) | {anchor}
    # The recharge starts at touchdown on the UGV (at the recovery: it goes on while the UGV
    # carries the UAV) and fills the battery before the next take-off.
    left_j = live.energy_j - decision.energy_j
    charged = touchdown + float(recharge_time(Tables.of(instance).rule, instance.uav.battery_j - left_j))
    takeoff = max(ready, charged)
    pending = set(pending)
    needed = pending - covered
    later, unservable = splice(instance, anchor, sorties_of(live.following_uav, live.following_ugv), needed)
    rest = plan_actions(anchored(instance, anchor), later, start_time_s=takeoff, first_ins_id=next(ids),
                        version=version)
    trimmed = tuple(sorted((live.planned_cover - covered) & pending, key=instance.index.__getitem__))
    details = {"alpha": decision.alpha, "energy_j": decision.energy_j, "budget_j": decision.budget_j,
               "fly_s": decision.fly_s, "drive_s": decision.drive_s, "kept": list(decision.kept),
               "takeoff_s": takeoff, "unservable": list(unservable), "later_sorties": len(later)}
    if decision.phase == 4:
        details.update(recovery=decision.recovery, recharge_at=anchor)
    details.update(info or {})
    return Replan(ActionPlan("uav", tuple(uav) + rest.uav.actions, mission, version),
                  ActionPlan("ugv", tuple(ugv) + rest.ugv.actions, mission, version),
                  changed=True, phase=decision.phase, rendezvous=decision.rendezvous, trimmed=trimmed,
                  emergency=decision.phase == 4, info=details)


def _to_first(instance: Instance, live: LiveSortie, path, metres: float) -> float:
    """Metres from the UGV to the first node of ``path`` (``metres`` is to the path's end)."""
    if not path:
        return 0.0
    index, drive = instance.index, instance.drive_m
    return metres - sum(float(drive[index[a], index[b]]) for a, b in zip(path, path[1:]))


def nearest_rnp(instance: Instance, node: str, among: Iterable[str]) -> str:
    """The RNP of ``among`` nearest to road node ``node`` along the road (itself when it is one)."""
    i, index = instance.index[node], instance.index
    return min(among, key=lambda r: (instance.drive_m[i, index[r]], index[r]))


_ANCHORED: dict[int, dict[str, Instance]] = {}


def anchored(instance: Instance, rnp: str) -> Instance:
    """The mission with the vehicles docked at ``rnp`` and the UAV full: what later sorties are timed on.

    Building an instance costs a few milliseconds, so each is built once per mission instance
    and RNP, and kept while the mission instance lives (outside it: it stays immutable).
    """
    key = id(instance)
    per_rnp = _ANCHORED.get(key)
    if per_rnp is None:
        per_rnp = _ANCHORED[key] = {}
        weakref.finalize(instance, _ANCHORED.pop, key, None)
    found = per_rnp.get(rnp)
    if found is None:
        full_here = rnp == instance.start and instance.agents.uav_energy_j is None
        found = per_rnp[rnp] = instance if full_here else instance.replace(agents=Agents(rnp, rnp))
    return found


def unchanged(uav: ActionPlan, ugv: ActionPlan, decision: Decision, info: dict | None = None) -> Replan:
    """Phase 1: the plans as they came."""
    return Replan(uav, ugv, changed=False, phase=1, info={
        "alpha": decision.alpha, "energy_j": decision.energy_j, "budget_j": decision.budget_j,
        "fly_s": decision.fly_s, "drive_s": decision.drive_s, **(info or {})})
