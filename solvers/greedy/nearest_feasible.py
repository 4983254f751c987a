"""Nearest-feasible construction: extend the current sortie with the nearest target that still fits.

The rule, from the RNP where the vehicles are (``here``):

1. **Extend.** Grow a sortie from ``here``. Each step adds the *nearest* uncovered target
   for which the sortie can still be closed energy-feasibly at some RNP:

   - an AOI or an RNP target flown over: "nearest" is the UAV's flight time from the
     sortie's last point;
   - an RNP target passed by the UGV (a detour waypoint on its route, for RNPs the UAV
     cannot afford to fly to): "nearest" is the UGV's drive time from its last waypoint.

   Feasibility is the evaluator's rule (:mod:`coroute.tables`: the energy of flying and
   of waiting for the UGV within the usable energy), with the UGV on shortest road paths
   through its waypoints, so the waiting energy of a hovering UAV is counted. Targets the UGV's route passes are
   covered too. Ties go to the lower node index; the seed is unused.

   A sortie that already serves something stops growing when the nearest target would
   raise its cost (below) by more than serving that target *alone* would cost: the
   cheapest single sortie that covers it from some other RNP (out and back, or for an
   RNP target a hop onto it or a UGV detour to it). Without this guard the chain of
   nearest targets drifts far along the road and the UAV waits long for the UGV.
2. **Close** the sortie at the feasible end RNP ``e`` that minimises its cost plus a
   look-ahead: the sortie's duration plus its recharge (:func:`coroute.tables.sortie_time`)
   plus ``2 * fly(e, t)``, the out-and-back flight to the nearest target ``t``
   still uncovered (ties: lower index). Ending near what is left shortens the next sortie.
   Both rules were chosen on the paper family (seeds 0-11 of U15G5, U30G10, U60G20), where
   together they cut the mean mission time by 13-18 % against nearest targets closed at
   the cheapest end.
3. **Reposition.** When a fresh sortie at ``here`` can serve no target, fly empty hops
   along the cheapest (duration + recharge) path over energy-feasible hops to the nearest
   RNP from which a target is servable (or which is itself an uncovered RNP target).

The construction starts where the vehicles are (:attr:`~coroute.model.Instance.start`,
the depot of a fresh mission) and serves the pending targets
(:attr:`~coroute.model.Instance.target_indices`: the ones not served yet).

Why this always ends with a feasible plan on a valid :class:`~coroute.model.Instance`:
its validation proves every target servable by one sortie from the component ``C`` of
RNPs that the start reaches by empty hops, using exactly the test used here. From ``C``,
step 3 reaches such an RNP and step 1 then covers at least one target. A sortie may end
outside ``C`` (possible only when ``P_wait > P``, where a longer flight can cost less than
a wait); if the vehicles then get stuck, the sorties since they left ``C`` are flown back
in reverse (a reversed sortie uses the same energy), which returns them to ``C``. With a
partially charged start whose first budget serves nothing, the first sortie is a recharge
in place (no flight, no energy).
"""

from __future__ import annotations

import heapq
import math
import time

from coroute.model import Instance
from coroute.plan import Plan, Sortie
from coroute.solver import SolveResult, StoppingCriterion, check_parameters
from coroute.tables import SortieRule, Tables, sortie_energy, sortie_time
from coroute_solvers.common import hop_component

SOLVER_NAME = "greedy"


def construct(instance: Instance) -> list[tuple[int, tuple[int, ...], int, tuple[int, ...]]]:
    """The greedy plan as ``(start, visits, end, waypoints)`` node-index tuples.

    ``waypoints`` is empty when the UGV takes the shortest road path ``start -> end``,
    else the UGV's route ``(start, detours..., end)``.

    Raises
    ------
    RuntimeError
        If the construction gets stuck, which a valid instance rules out (a bug).
    """
    tb = Tables.of(instance)
    fly_s, drive_s, path_mask, bit = tb.fly_s, tb.drive_s, tb.path_mask, tb.node_bit
    rule: SortieRule = tb.rule
    usable = rule.limit_j  # a full battery's budget, with the evaluator's tolerance

    def energy(fly: float, drive: float) -> float:
        return sortie_energy(rule, fly, drive)

    def cost(fly: float, drive: float) -> float:
        """Duration plus recharge of a sortie (what step 2 minimises)."""
        return sortie_time(rule, fly, drive)

    rnps = list(instance.rnp_indices)
    is_rnp = [False] * len(instance.nodes)
    for r in rnps:
        is_rnp[r] = True
    targets = list(instance.target_indices)
    target_mask = tb.target_mask
    home = set(hop_component(instance))  # the validator's component of the start

    here = tb.start
    covered = bit[here]
    budget = rule.first_limit_j
    sorties: list[tuple[int, tuple[int, ...], int, tuple[int, ...]]] = []
    trail: list[tuple[int, tuple[int, ...], int, tuple[int, ...]]] = []  # sorties since leaving C

    def emit(sortie):
        nonlocal here, covered, budget
        start, visits, end, waypoints = sortie
        for v in visits:
            covered |= bit[v]
        route = waypoints or (start, end)
        for a, b in zip(route, route[1:]):
            covered |= path_mask[a][b]
        sorties.append(sortie)
        here, budget = end, usable
        if end in home:
            trail.clear()
        else:
            trail.append(sortie)

    def alone_cost(t: int) -> float:
        """Cost of the cheapest single sortie covering ``t`` from another RNP (the guard of step 1)."""
        best = math.inf
        for r in rnps:
            if r == t:
                continue
            options = [(2 * fly_s[r][t], 0.0)]
            if is_rnp[t]:
                options += [(fly_s[r][t], drive_s[r][t]), (0.0, 2 * drive_s[r][t])]
            for f, d in options:
                if energy(f, d) <= usable:
                    best = min(best, cost(f, d))
        return best

    alone = {t: alone_cost(t) for t in targets}

    def close_cost(fly: float, last: int, drive: float, stop: int, limit: float) -> float:
        """The cheapest feasible close of a sortie in progress (``inf`` when none)."""
        best = math.inf
        for e in rnps:
            f, d = fly + fly_s[last][e], drive + drive_s[stop][e]
            if energy(f, d) <= limit:
                best = min(best, cost(f, d))
        return best

    def build(start: int, limit: float):
        """Step 1 and 2 from ``start`` under ``limit``; None when no target fits."""
        visits: list[int] = []
        detours: list[int] = []
        fly, last = 0.0, start  # the UAV's flight so far and where it is
        drive, stop = 0.0, start  # the UGV's drive so far and its last waypoint
        cov = covered
        while True:
            best = None  # (key, index, kind)
            for t in targets:
                if cov & bit[t]:
                    continue
                leg = fly_s[last][t]
                if best is None or (leg, t) < best[:2]:
                    f = fly + leg
                    if any(energy(f + fly_s[t][e], drive + drive_s[stop][e]) <= limit for e in rnps):
                        best = (leg, t, "fly")
                if is_rnp[t]:
                    leg = drive_s[stop][t]
                    if best is None or (leg, t) < best[:2]:
                        d = drive + leg
                        if any(energy(fly + fly_s[last][e], d + drive_s[t][e]) <= limit for e in rnps):
                            best = (leg, t, "drive")
            if best is not None and (visits or detours):  # the guard: is t worth adding here?
                _, t, kind = best
                now = close_cost(fly, last, drive, stop, limit)
                if kind == "fly":
                    after = close_cost(fly + fly_s[last][t], t, drive, stop, limit)
                else:
                    after = close_cost(fly, last, drive + drive_s[stop][t], t, limit)
                if after - now > alone[t]:
                    best = None
            if best is None:
                break
            _, t, kind = best
            if kind == "fly":
                visits.append(t)
                fly, last = fly + fly_s[last][t], t
                cov |= bit[t]
            else:
                detours.append(t)
                cov |= path_mask[stop][t]
                drive, stop = drive + drive_s[stop][t], t
        if not visits and not detours:
            return None
        end, best_score = -1, math.inf
        for e in rnps:
            f, d = fly + fly_s[last][e], drive + drive_s[stop][e]
            if energy(f, d) > limit:
                continue
            left = cov | path_mask[stop][e]
            ahead = min((fly_s[e][t] for t in targets if not left & bit[t]), default=0.0)
            score = cost(f, d) + 2 * ahead
            if score < best_score:
                end, best_score = e, score
        waypoints = (start, *detours, end) if detours else ()
        return start, tuple(visits), end, waypoints

    def servable_from(s: int) -> bool:
        """Can a fresh, fully charged sortie at ``s`` cover some uncovered target?"""
        for t in targets:
            if covered & bit[t]:
                continue
            for e in rnps:
                if energy(fly_s[s][t] + fly_s[t][e], drive_s[s][e]) <= usable:
                    return True
                if is_rnp[t] and energy(fly_s[s][e], drive_s[s][t] + drive_s[t][e]) <= usable:
                    return True
        return False

    def reposition_path(source: int) -> list[int] | None:
        """Cheapest path of empty hops to an RNP that is servable or an uncovered target."""
        dist, prev, heap = {source: 0.0}, {}, [(0.0, source)]
        while heap:
            d, a = heapq.heappop(heap)
            if d > dist[a]:
                continue
            if a != source and (bit[a] & target_mask & ~covered or servable_from(a)):
                path = [a]
                while path[-1] != source:
                    path.append(prev[path[-1]])
                return path[::-1]
            for b in rnps:
                f, dr = fly_s[a][b], drive_s[a][b]
                if b != a and energy(f, dr) <= usable:
                    nd = d + cost(f, dr)
                    if nd < dist.get(b, math.inf):
                        dist[b], prev[b] = nd, a
                        heapq.heappush(heap, (nd, b))
        return None

    # Each loop covers a target, moves towards one, or walks the trail back; bound it anyway.
    for _ in range(8 * (len(targets) + len(rnps)) ** 2 + 8):
        if covered & target_mask == target_mask:
            return sorties
        sortie = build(here, budget)
        if sortie is not None:
            emit(sortie)
            continue
        if budget < usable:  # a partially charged start that serves nothing: recharge first
            emit((here, (), here, ()))
            continue
        path = reposition_path(here)
        if path is not None:
            for a, b in zip(path, path[1:]):
                emit((a, (), b, ()))
            continue
        if trail:  # outside C and stuck: fly the last sortie back
            start, visits, end, waypoints = trail.pop()
            if start != end:  # flying back a loop would land where we are
                sorties.append((end, tuple(reversed(visits)), start, tuple(reversed(waypoints))))
            here = start
            if here in home:
                trail.clear()
            continue
        break
    raise RuntimeError(f"greedy: stuck at {instance.nodes[here].id!r} with targets uncovered (a bug)")


def _to_plan(instance: Instance, sorties) -> Plan:
    ids = instance.ids
    return Plan(tuple(
        Sortie(instance.nodes[s].id, ids(v), instance.nodes[e].id, ids(w)) for s, v, e, w in sorties
    ))


def solve(instance: Instance, *, seed: int = 0, stop: StoppingCriterion | None = None, **params) -> SolveResult:
    """Build the nearest-feasible greedy plan of ``instance``.

    Parameters
    ----------
    instance
        The mission.
    seed
        Unused: the construction is deterministic (ties go to the lower node index).
    stop
        Unused: the construction is a single pass.
    **params
        None are accepted (:class:`~coroute.solver.SolverParameterError` names the first).

    Returns
    -------
    SolveResult
        Scored by :func:`coroute.evaluate`; feasible on every valid instance.
    """
    check_parameters(SOLVER_NAME, params, accepted=())
    started = time.perf_counter()
    sorties = construct(instance)
    plan = _to_plan(instance, sorties)
    runtime = time.perf_counter() - started
    return SolveResult.of(instance, plan, solver=SOLVER_NAME, runtime_s=runtime, seed=seed,
                          info={"sorties": len(sorties)})
