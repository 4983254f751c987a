"""The exact split: the cheapest plan that visits a giant tour's targets in its order.

State ``(j, r)``: the first ``j`` targets of the tour are served and the two vehicles
are together at RNP ``r``. A transition flies the next block ``tour[i:j]`` as one
sortie from ``r`` to any RNP ``s`` (the UGV on its shortest road path, which covers the
RNP targets on it, so the UAV skips those; or, with ``detours``, the UGV drives out of
its way through one RNP target ``w`` of the block, ``r -> w -> s``, covering what those
two paths pass), or flies a chain of empty repositioning sorties from ``r`` to ``s``.
Costs are the evaluator's rules (:mod:`coroute.tables`, called compiled): each sortie's
duration plus its recharge, each within the usable energy, the first one within the start
battery and its recharge refilling the start's deficit. Mission time ends anywhere, so the
answer is the best state of the last layer.

The table has ``(n + 1) x m`` states, and each is extended over the blocks that fit in
one battery, so one split costs ``O(n * L * m^2)`` for blocks of at most ``L`` targets
(times the few detour variants a block's RNP targets open). With detours, a landing's
scan from a take-off stops after the last layer where a lower bound on its sorties' cost
(the flight through the block's AOIs and back from the last one, the shortest drive, no
wait) is below the arrival already there, and is skipped when there is none: the sorties
it leaves out could not have lowered an arrival, so the table is the same.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from coroute.jit import njit
from coroute.tables import (
    energy_limit_jit,
    flight_energy_jit,
    recharge_time_jit,
    rule_from_array_jit,
    sortie_duration_jit,
    sortie_energy_jit,
)

from .data import INF, VIRGIN, SplitData, blank_table
from .granular import granular_table


class SplitTable(NamedTuple):
    """A filled split table (see :func:`split_table`, which takes and returns it as a plain tuple).

    Attributes
    ----------
    arrived
        ``arrived[j, s]``: the cheapest cost to have served ``tour[:j]`` and landed at ``s``.
    departed
        ``departed[i, r]``: the same after optional repositioning, ready to take off from ``r``.
    from_i, from_r, from_w
        The block start, take-off RNP and UGV detour RNP (-1: none) of each arrival
        (``from_r = -1``: the first sortie, from the start on the start battery).
    moved_from
        ``moved_from[i, r]``: the arrival RNP that a repositioning chain to ``r`` left
        from (-1 at layer 0: reached by a first empty hop).
    reach
        ``reach[j]``: the first layer whose block scan got as far as layer ``j``.
    """

    arrived: np.ndarray
    departed: np.ndarray
    from_i: np.ndarray
    from_r: np.ndarray
    from_w: np.ndarray
    moved_from: np.ndarray
    reach: np.ndarray

    @classmethod
    def empty(cls, m: int) -> SplitTable:
        """A placeholder for a split that reuses nothing (``m`` RNPs)."""
        z, iz = np.zeros((1, m)), np.zeros((1, m), dtype=np.int64)
        return cls(z, z, iz, iz, iz, iz, np.zeros(1, dtype=np.int64))


@njit
def split_table(tour, target_fly, rnp_target_fly, rnp_fly, rnp_drive, on_path, is_rnp, target_rnp, hop_closure,
                first_reach, start_rnp, rule, detours, reuse, previous):
    """Fill the split table of ``tour`` (target positions); call it with keyword arguments.

    The arrays are :class:`.data.SplitData`'s of the same names (``start_rnp`` its
    ``start``, ``rule`` its ``rule_array``). ``detours`` lets the UGV drive through one
    RNP target of a block.

    ``reuse > 0`` reuses the table ``previous`` (the arrays of a :class:`SplitTable`, as
    a tuple) of a tour that agrees with ``tour`` on its first ``reuse`` targets: layers up
    to ``reuse`` are final, and only scans from layer ``previous.reach[reuse]`` on can get
    past it. Without detours a scan stops at the first block that does not fit, which needs
    energy to grow with the block (``P_wait <= P``); the caller passes ``reuse = 0`` otherwise.

    Returns
    -------
    (cost, table)
        The best mission time of the tour (``INF`` when no split is feasible) and the
        table's arrays in :class:`SplitTable`'s order.
    """
    rules = rule_from_array_jit(rule)  # the sortie rules, by name
    closure = hop_closure
    prev_arrived, prev_departed, prev_from_i, prev_from_r, prev_from_w, prev_moved_from, prev_reach = previous
    usable, first_usable = energy_limit_jit(rules, False), energy_limit_jit(rules, True)
    n = tour.shape[0]
    m = rnp_fly.shape[0]
    monotone = rules.wait_power_w <= rules.power_w
    arrived, departed, from_i, from_r, from_w, moved_from, reach = blank_table(n, m)
    if n == 0:
        return 0.0, (arrived, departed, from_i, from_r, from_w, moved_from, reach)
    # Detour variants of the block being scanned: waypoint, flight so far, last stop, alive.
    v_w = np.empty(n, dtype=np.int64)
    v_acc = np.empty(n)
    v_last = np.empty(n, dtype=np.int64)
    v_drive = np.empty(n)
    v_alive = np.zeros(n, dtype=np.bool_)
    seen = np.empty(n, dtype=np.int64)
    # rnp_ahead[p]: some RNP target sits at position p or later.
    rnp_ahead = np.zeros(n + 1, dtype=np.bool_)
    for p in range(n - 1, -1, -1):
        rnp_ahead[p] = rnp_ahead[p + 1] or is_rnp[tour[p]]
    # Per layer j of the scan from one take-off: the flight through the block's AOIs alone
    # and the last of those AOIs (-1: none yet), for the landings' screen (`screened` below).
    aoi_fly = np.empty(n + 1)
    aoi_last = np.empty(n + 1, dtype=np.int64)
    for r in range(m):
        departed[0, r] = first_reach[r]
    first_layer = 0
    if reuse > 0:
        arrived[:reuse + 1] = prev_arrived[:reuse + 1]
        departed[:reuse + 1] = prev_departed[:reuse + 1]
        from_i[:reuse + 1] = prev_from_i[:reuse + 1]
        from_r[:reuse + 1] = prev_from_r[:reuse + 1]
        from_w[:reuse + 1] = prev_from_w[:reuse + 1]
        moved_from[:reuse + 1] = prev_moved_from[:reuse + 1]
        reach[:reuse + 1] = prev_reach[:reuse + 1]
        first_layer = reach[reuse] if reach[reuse] < reuse else reuse
    for i in range(first_layer, n):
        if i > reuse or (i > 0 and reuse == 0):
            for r in range(m):
                best, arg = INF, -1
                for q in range(m):
                    c = arrived[i, q] + closure[q, r]
                    if c < best:
                        best, arg = c, q
                departed[i, r] = best
                moved_from[i, r] = arg
        # Take-off RNPs: all of them, plus (layer 0) the untouched start.
        # (Virgin first, so that on ties no needless empty first sortie is flown.)
        first = tour[i]
        n_sources = m + 1 if i == 0 else m
        for src in range(n_sources):
            virgin = i == 0 and src == 0
            if virgin:
                r, base, budget, tag = start_rnp, 0.0, first_usable, VIRGIN
            else:
                r = src - 1 if i == 0 else src
                base, budget, tag = departed[i, r], usable, r
            if base >= INF:
                continue
            if not is_rnp[first] and flight_energy_jit(rules, rnp_target_fly[r, first]) > budget:
                continue  # the block's first target is out of reach from r (even with no wait)
            # With detours every landing's scan runs to the same layer while an RNP target lies
            # ahead (a variant may open there): to the first block whose AOIs alone exceed the
            # budget. Every sortie of such a scan landing at s costs at least `base + max(f, drive)
            # + recharge(f)` with f = aoi_fly[j] + the flight from aoi_last[j] to s (its flight
            # covers the AOIs, its drive is at least the shortest, with no wait; shaved by 1e-9
            # against rounding), so a landing whose arrivals are all already at most that bound
            # is skipped: its scan would change nothing but `reach`, which is then set here as
            # it would have been.
            screened = False
            if detours:
                chain = 0.0
                chain_last = -1
                last_j = n  # the last layer evaluated
                for j in range(i + 1, n + 1):
                    t = tour[j - 1]
                    if not is_rnp[t]:
                        chain += rnp_target_fly[r, t] if chain_last < 0 else target_fly[chain_last, t]
                        chain_last = t
                        if flight_energy_jit(rules, chain) > budget:
                            last_j = j - 1
                            break
                    aoi_fly[j] = chain
                    aoi_last[j] = chain_last
                if last_j == i or rnp_ahead[last_j]:
                    screened = True
                    for j in range(i + 1, min(last_j + 1, n) + 1):
                        if i < reach[j]:
                            reach[j] = i
            for s in range(m):
                end = n  # the last layer this landing's scan may improve
                if screened:
                    drive = rnp_drive[r, s]
                    end = i
                    for j in range(last_j, max(i, reuse), -1):  # (layers up to reuse are final)
                        a = aoi_last[j]
                        f = aoi_fly[j] + rnp_target_fly[s, a] if a >= 0 else rnp_fly[r, s]
                        bound = (base + (f if f >= drive else drive)
                                 + recharge_time_jit(rules, flight_energy_jit(rules, f), virgin))
                        if bound * (1.0 - 1e-9) < arrived[j, s]:
                            end = j
                            break
                    if end == i:
                        continue
                drive = rnp_drive[r, s]
                acc = 0.0
                last = -1
                alive = True
                chain = 0.0  # flight through the block's AOIs alone: a bound for every variant
                chain_last = -1
                n_var = 0
                n_alive = 0
                n_seen = 0  # the block's RNP targets so far: seen[:n_seen]
                for j in range(i + 1, end + 1):
                    t = tour[j - 1]
                    if detours:
                        if not screened:  # (screened: reach is set, and the scan ends before the break)
                            if i < reach[j]:
                                reach[j] = i
                            if not is_rnp[t]:
                                chain += rnp_target_fly[r, t] if chain_last < 0 else target_fly[chain_last, t]
                                chain_last = t
                                if flight_energy_jit(rules, chain) > budget:
                                    break
                        if is_rnp[t] and not on_path[r, s, t]:
                            # A new variant: the UGV detours through t. Its flight so far
                            # skips what its two road paths cover; t itself is skipped below.
                            w = target_rnp[t]
                            # When the detour covers the same RNP targets of the block so far as
                            # the shortest path, its flight so far is the plain one (the same sums).
                            same = alive
                            for q in range(n_seen if alive else 0):
                                u = seen[q]
                                if (on_path[r, w, u] or on_path[w, s, u]) != on_path[r, s, u]:
                                    same = False
                                    break
                            if same:
                                w_acc, w_last = acc, last
                            else:
                                w_acc, w_last = 0.0, -1
                                for p in range(i, j - 1):
                                    u = tour[p]
                                    if is_rnp[u] and (on_path[r, w, u] or on_path[w, s, u]):
                                        continue
                                    w_acc += rnp_target_fly[r, u] if w_last < 0 else target_fly[w_last, u]
                                    w_last = u
                            if flight_energy_jit(rules, w_acc) <= budget:
                                v_w[n_var], v_acc[n_var], v_last[n_var] = w, w_acc, w_last
                                v_drive[n_var] = rnp_drive[r, w] + rnp_drive[w, s]
                                v_alive[n_var] = True
                                n_var += 1
                                n_alive += 1
                        if is_rnp[t]:
                            seen[n_seen] = t
                            n_seen += 1
                    if alive:
                        if not (is_rnp[t] and on_path[r, s, t]):
                            acc += rnp_target_fly[r, t] if last < 0 else target_fly[last, t]
                            last = t
                            if flight_energy_jit(rules, acc) > budget:
                                alive = False
                        if alive:
                            fly = acc + (rnp_fly[r, s] if last < 0 else rnp_target_fly[s, last])
                            energy = sortie_energy_jit(rules, fly, drive)
                            if energy > budget:
                                # Flight never shrinks as the block grows (triangle
                                # inequality), nor, with P_wait <= P, does the energy.
                                if monotone:
                                    alive = False
                            else:
                                if not detours and i < reach[j]:
                                    reach[j] = i
                                c = (base + sortie_duration_jit(fly, drive)
                                     + recharge_time_jit(rules, energy, virgin))
                                if c < arrived[j, s]:
                                    arrived[j, s] = c
                                    from_i[j, s] = i
                                    from_r[j, s] = tag
                                    from_w[j, s] = -1
                    for k in range(n_var):
                        if not v_alive[k]:
                            continue
                        w = v_w[k]
                        if not (is_rnp[t] and (on_path[r, w, t] or on_path[w, s, t])):
                            v_acc[k] += rnp_target_fly[r, t] if v_last[k] < 0 else target_fly[v_last[k], t]
                            v_last[k] = t
                            if flight_energy_jit(rules, v_acc[k]) > budget:
                                v_alive[k] = False
                                n_alive -= 1
                                continue
                        fly = v_acc[k] + (rnp_fly[r, s] if v_last[k] < 0 else rnp_target_fly[s, v_last[k]])
                        d = v_drive[k]
                        energy = sortie_energy_jit(rules, fly, d)
                        if energy > budget:
                            if monotone:
                                v_alive[k] = False
                                n_alive -= 1
                            continue
                        c = base + sortie_duration_jit(fly, d) + recharge_time_jit(rules, energy, virgin)
                        if c < arrived[j, s]:
                            arrived[j, s] = c
                            from_i[j, s] = i
                            from_r[j, s] = tag
                            from_w[j, s] = w
                    if not alive and n_alive == 0 and not (detours and rnp_ahead[j]):
                        break
    cost = INF
    for s in range(m):
        if arrived[n, s] < cost:
            cost = arrived[n, s]
    return cost, (arrived, departed, from_i, from_r, from_w, moved_from, reach)


@njit
def table_rows(cost, arrived, from_i, from_r, from_w, moved_from, start_rnp, hop_next, first_via):
    """The sortie rows ``(i, j, r, s, w)`` of a filled split table, in flying order.

    A row flies ``tour[i:j]`` from RNP ``r`` to RNP ``s``, the UGV detouring through RNP
    ``w`` (-1: no detour); ``i == j`` is an empty repositioning sortie. No rows when the
    tour is empty or no split is feasible.
    """
    origin = start_rnp
    n = arrived.shape[0] - 1
    m = arrived.shape[1]
    rows = np.full((n * (m + 1) + m + 2, 5), -1, dtype=np.int64)
    k = 0
    if n == 0 or cost >= INF:
        return rows[:0]
    s = 0
    for q in range(m):
        if arrived[n, q] < arrived[n, s]:
            s = q
    j = n
    while True:
        i, r = from_i[j, s], from_r[j, s]
        if r == VIRGIN:
            rows[k, 0], rows[k, 1], rows[k, 2], rows[k, 3], rows[k, 4] = i, j, origin, s, from_w[j, s]
            k += 1
            break
        rows[k, 0], rows[k, 1], rows[k, 2], rows[k, 3], rows[k, 4] = i, j, r, s, from_w[j, s]
        k += 1
        # How the vehicles came to take off from r at layer i.
        q = moved_from[i, r] if i > 0 else -1
        start = q
        if i == 0:
            start = first_via[r]
        # The repositioning chain start -> r, pushed in reverse.
        chain = np.zeros(m + 1, dtype=np.int64)
        length = 0
        a = start
        chain[length] = a
        length += 1
        while a != r:
            a = hop_next[a, r]
            chain[length] = a
            length += 1
        for h in range(length - 1, 0, -1):
            rows[k, 0], rows[k, 1], rows[k, 2], rows[k, 3] = i, i, chain[h - 1], chain[h]
            k += 1
        if i == 0:
            rows[k, 0], rows[k, 1], rows[k, 2], rows[k, 3] = 0, 0, origin, start
            k += 1
            break
        j, s = i, q
    return rows[:k][::-1].copy()


def split_table_of(data: SplitData, tour: np.ndarray, granular: int = 0, start: int = 0,
                   previous: SplitTable | None = None, detours: bool = True) -> tuple[float, SplitTable]:
    """The split table of ``tour`` and its cost, reusing ``previous`` for the first ``start`` targets.

    ``granular = 0``: the exact split (:func:`split_table`, with UGV detours unless
    ``detours`` is false); ``k > 0``: the granular split over the ``k`` RNPs nearest each
    cut's anchors (:func:`.granular.granular_table`, no detours). ``previous`` must be the
    table of a tour equal to ``tour`` on ``tour[:start]``, split the same way. Reuse needs
    energy to grow with the block (``P_wait <= P``); otherwise the table is filled from
    scratch.
    """
    d = data
    if previous is None or start <= 0 or d.rule.wait_power_w > d.rule.power_w:
        start, previous = 0, SplitTable.empty(len(d.rnps))
    common = dict(tour=np.ascontiguousarray(tour, dtype=np.int64), target_fly=d.target_fly,
                  rnp_target_fly=d.rnp_target_fly, rnp_fly=d.rnp_fly, rnp_drive=d.rnp_drive, on_path=d.on_path,
                  is_rnp=d.is_rnp, target_rnp=d.target_rnp, hop_closure=d.hop_closure, first_reach=d.first_reach,
                  start_rnp=d.start, rule=d.rule_array, reuse=start, previous=tuple(previous))
    if granular > 0:
        cost, table = granular_table(nearest_rnps=d.nearest_rnps, granular=int(granular), **common)
    else:
        cost, table = split_table(detours=bool(detours), **common)
    return cost, SplitTable(*table)


def rows_of(data: SplitData, cost: float, table: SplitTable) -> np.ndarray:
    """The sortie rows ``(i, j, r, s, w)`` of a filled table (see :func:`table_rows`)."""
    return table_rows(cost=cost, arrived=table.arrived, from_i=table.from_i, from_r=table.from_r, from_w=table.from_w,
                      moved_from=table.moved_from, start_rnp=data.start, hop_next=data.hop_next,
                      first_via=data.first_via)


def split(data: SplitData, tour: np.ndarray, granular: int = 0, detours: bool = True) -> tuple[float, np.ndarray]:
    """The optimal split of ``tour`` (target positions): its mission time and sortie rows.

    ``granular = k > 0`` keeps only the RNPs near each cut (:mod:`.granular`): an upper
    bound on the exact split without detours, far faster with many RNPs; ``0`` is exact.
    ``detours=False`` keeps the UGV on shortest paths (the granular split always does).
    """
    cost, table = split_table_of(data, tour, granular, detours=detours)
    return cost, rows_of(data, cost, table)


def tour_cost(data: SplitData, tour: np.ndarray, granular: int = 0, detours: bool = True) -> float:
    """The optimal mission time of ``tour`` (``INF`` when infeasible); options as in :func:`split`."""
    return split_table_of(data, tour, granular, detours=detours)[0]


def sorties_of(data: SplitData, tour: np.ndarray, rows: np.ndarray) -> list[tuple[int, tuple[int, ...], int, tuple]]:
    """The split's rows as ``(start, visits, end, waypoints)`` node indices.

    Visits skip the RNPs that the sortie's UGV route covers; ``waypoints`` is empty for
    a shortest path, else ``(start, detour RNP, end)``.
    """
    out = []
    on = data.on_path
    for i, j, r, s, w in rows.tolist():
        if w < 0:
            visits = tuple(int(data.targets[t]) for t in tour[i:j] if not on[r, s, t])
            out.append((int(data.rnps[r]), visits, int(data.rnps[s]), ()))
        else:
            visits = tuple(int(data.targets[t]) for t in tour[i:j] if not (on[r, w, t] or on[w, s, t]))
            route = (int(data.rnps[r]), int(data.rnps[w]), int(data.rnps[s]))
            out.append((route[0], visits, route[2], route))
    return out


@njit
def first_difference(a, b):
    """The first position where two tours of equal length differ (their length if nowhere)."""
    for p in range(a.shape[0]):
        if a[p] != b[p]:
            return p
    return a.shape[0]
