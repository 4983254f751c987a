"""RARP, the paper's Rendezvous-Aware Replanner (its Algorithm 1), phase by phase.

:func:`rarp` decides, for the sortie in flight (:class:`~coroute.replan.sortie.LiveSortie`),
one of four answers:

1. **keep** the plans: the rest of the UAV's sortie and the UGV's drive to the rendezvous
   along its current route both fit in the remaining budget;
2. **roll back**: the RNPs both vehicles can reach within the budget (and from which the
   mission can go on) are the candidates; the
   visits are trimmed from the end, one at a time, down to none at all (the UAV then flies
   straight to a rendezvous), until the kept prefix can still reach a candidate; of those,
   the one the UGV reaches first is the new rendezvous;
3. the same roll-back with the relaxed margin ``alpha = 0.95``;
4. an **emergency landing** where the UAV is; the UGV drives to the road node nearest to it.

Budgets are in energy, so that the rule holds for any instance: the budget under a safety
factor ``alpha`` is ``energy_left - (1 - alpha) E``, and the rest of a sortie draws ``P fly +
P_wait max(0, drive - fly)``. Where ``P_wait = P`` (the ``rarp`` family) this is exactly the
paper's ``max(T_uav, T_ugv) <= T_rem = alpha T_full - T_ela`` in seconds. ``docs/replan.md``
gives every choice made where the paper is loose.

:func:`rarp` is a pure function of the live sortie; :class:`RARP` is the registered
replanner (``coroute.replanners``: ``rarp``) that writes its decision as action plans.
"""

from __future__ import annotations

from ..actions import ActionPlan
from ..live import Airborne, ugv_drive_m
from ..replanner import Replan
from ..tables import ENERGY_TOLERANCE
from .compose import Decision, compose, unchanged
from .sortie import LiveSortie, NominalTiming, live_sortie, rest_energy_j
from .splice import continuable

#: The paper's relaxed margin of phase 3.
RELAXED_ALPHA = 0.95


def budget_j(live: LiveSortie, alpha: float) -> float:
    """Energy the rest of the sortie may draw under ``alpha``: ``energy_left - (1 - alpha) E``."""
    return live.energy_j - (1.0 - alpha) * live.instance.uav.battery_j


def remaining_s(live: LiveSortie, alpha: float) -> float:
    """The paper's ``T_rem = alpha T_full - T_ela`` (seconds; the time view of :func:`budget_j`)."""
    return alpha * live.instance.uav.endurance_s - live.elapsed_s


def rarp(live: LiveSortie, *, alpha: float | None = None, relaxed_alpha: float = RELAXED_ALPHA,
         timing=None) -> Decision:
    """Algorithm 1 of the paper on the sortie in flight.

    Parameters
    ----------
    live
        The sortie in flight.
    alpha
        The safety factor of phases 1 and 2 (default: the instance's).
    relaxed_alpha
        Phase 3's; phase 3 is skipped when it is not above ``alpha``.
    timing
        Leg and drive durations (default :class:`NominalTiming`: the planned speeds, as the
        paper's RARP).

    Returns
    -------
    Decision
    """
    instance = live.instance
    alpha = instance.uav.safety_factor if alpha is None else float(alpha)
    timing = NominalTiming.of(instance) if timing is None else timing
    tolerance = ENERGY_TOLERANCE * instance.uav.battery_j
    points = [(live.x, live.y)] + [live.position_of(v) for v in live.visits]
    prefix_s = live.prefix_s(timing)

    # Phase 1: the rest as planned, the UGV along its current route.
    fly = live.planned_fly_s(timing)
    drive = timing.drive_s(live.ugv_route_m)
    energy = rest_energy_j(instance, fly, drive)
    budget = budget_j(live, alpha)
    if energy <= budget + tolerance:
        return Decision(1, alpha, live.rendezvous, live.visits, (), fly, drive, energy, budget)

    # Phases 2 and 3: the roll-back under alpha, then under the relaxed margin.
    onward = continuable(instance, live.rendezvous)
    rnps = [(node.id, node.x, node.y) for node in (instance.nodes[i] for i in instance.rnp_indices)
            if node.id in onward]
    ugv_s = {r: timing.drive_s(ugv_drive_m(instance, live.ugv, r)) for r, _, _ in rnps}
    tried = [(2, alpha)] + ([(3, relaxed_alpha)] if relaxed_alpha > alpha else [])
    for phase, a in tried:
        budget = budget_j(live, a) + tolerance
        feasible = [(r, x, y) for r, x, y in rnps
                    if rest_energy_j(instance, timing.fly_s(live.x, live.y, x, y), ugv_s[r]) <= budget]
        for i in range(len(live.visits), -1, -1) if feasible else ():
            ex, ey = points[i]
            best = None
            for r, x, y in feasible:
                f = prefix_s[i] + timing.fly_s(ex, ey, x, y)
                e = rest_energy_j(instance, f, ugv_s[r])
                if e <= budget and (best is None or (ugv_s[r], f) < best[:2]):
                    best = (ugv_s[r], f, r, e)
            if best is not None:
                drive, fly, rendezvous, energy = best
                return Decision(phase, a, rendezvous, live.visits[:i], live.visits[i:], fly, drive, energy,
                                budget - tolerance)
    # Phase 4: land where it is; the UGV comes to the nearest road node.
    last = tried[-1][1]
    recovery = nearest_road_node(live)
    return Decision(4, last, None, (), live.visits, 0.0, timing.drive_s(ugv_drive_m(instance, live.ugv, recovery)),
                    0.0, budget_j(live, last), recovery)


def straight_to_safety(live: LiveSortie, *, alpha: float, timing=None, phase: int = 3) -> Decision | None:
    """Fly straight to the RNP (among those the mission can go on from) where the UAV lands with the
    most energy left, if that is within the budget under ``alpha``; ``None`` otherwise.

    Not the paper's: its phase 3 keeps the longest prefix; a replanner that knows the world is
    slower than planned uses this where the budget is already broken (``docs/replan.md``).
    """
    instance = live.instance
    timing = NominalTiming.of(instance) if timing is None else timing
    budget = budget_j(live, alpha)
    best = None
    for r in sorted(continuable(instance, live.rendezvous), key=instance.index.__getitem__):
        fly = timing.fly_s(live.x, live.y, *live.position_of(r))
        drive = timing.drive_s(ugv_drive_m(instance, live.ugv, r))
        energy = rest_energy_j(instance, fly, drive)
        if best is None or energy < best[0]:
            best = (energy, r, fly, drive)
    if best is None or best[0] > budget + ENERGY_TOLERANCE * instance.uav.battery_j:
        return None
    energy, r, fly, drive = best
    return Decision(phase, alpha, r, (), live.visits, fly, drive, energy, budget)


def nearest_road_node(live: LiveSortie) -> str:
    """The road node (RNP or plain) nearest to the UAV in a straight line; ties go to the UGV's nearer one."""
    instance = live.instance
    best = None
    for node in instance.nodes:
        if node.on_road:
            key = ((node.x - live.x) ** 2 + (node.y - live.y) ** 2, ugv_drive_m(instance, live.ugv, node.id))
            if best is None or key < best[0]:
                best = (key, node.id)
    return best[1]


# ----------------------------------------------------------------------------- the replanner
class RARP:
    """The ``rarp`` replanner: Algorithm 1 at every trigger while the UAV flies.

    Phase 1 returns the plans as they came; phases 2-4 return new plans (the sortie in flight
    rewritten, the later sorties spliced: :mod:`coroute.replan.splice`). A docked or grounded
    UAV keeps its plans (the paper's RARP acts in flight only).

    Parameters
    ----------
    alpha
        Safety factor of phases 1 and 2 (default: the instance's).
    relaxed_alpha
        Phase 3's (default 0.95).
    """

    name = "rarp"

    def __init__(self, alpha: float | None = None, relaxed_alpha: float = RELAXED_ALPHA):
        if alpha is not None and not 0 < float(alpha) <= 1:
            raise ValueError(f"alpha must be in (0, 1] (got {alpha!r})")
        if not 0 < float(relaxed_alpha) <= 1:
            raise ValueError(f"relaxed_alpha must be in (0, 1] (got {relaxed_alpha!r})")
        self.alpha = alpha
        self.relaxed_alpha = float(relaxed_alpha)

    def observe(self, sample) -> None:
        """RARP is reactive: telemetry is not used."""

    def replan(self, state, uav: ActionPlan, ugv: ActionPlan, trigger) -> Replan:
        """Algorithm 1 on the sortie in flight (see :func:`rarp`)."""
        if not isinstance(state.uav, Airborne):
            return Replan(uav, ugv, changed=False)
        live = live_sortie(state.instance, state.uav, state.ugv, uav, ugv, state.clock_s)
        decision = rarp(live, alpha=self.alpha, relaxed_alpha=self.relaxed_alpha)
        return answer(live, decision, state, uav, ugv)


def answer(live: LiveSortie, decision: Decision, state, uav: ActionPlan, ugv: ActionPlan, timing=None,
           info: dict | None = None) -> Replan:
    """The :class:`Replan` of ``decision``: the plans as they came for phase 1, new ones otherwise."""
    if not decision.changed:
        return unchanged(uav, ugv, decision, info)
    first = max(state.next_ins_id, uav.last_ins_id + 1, ugv.last_ins_id + 1)
    return compose(live, decision, first_ins_id=first, version=max(uav.version, ugv.version) + 1,
                   mission=uav.mission, pending=state.pending, timing=timing, info=info)
