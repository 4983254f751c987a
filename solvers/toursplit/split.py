"""The exact split: the cheapest plan that visits a giant tour's targets in its order.

State ``(j, r)``: the first ``j`` targets of the tour are served and the two vehicles
are together at RNP ``r``. A transition flies the next block ``tour[i:j]`` as one
sortie from ``r`` to any RNP ``s`` (the UGV on its shortest road path, which covers the
RNP targets on it, so the UAV skips those; or, with ``detours``, the UGV drives out of
its way through one RNP target ``w`` of the block, ``r -> w -> s``, covering what those
two paths pass), or flies a chain of empty repositioning sorties from ``r`` to ``s``.
Costs are the evaluator's: ``max(fly, drive) + fixed + e / rate`` with
``e = P fly + P_wait max(0, drive - fly)``, each sortie within the usable energy, the
first one within the start battery. Mission time ends anywhere, so the
answer is the best state of the last layer.

The table has ``(n + 1) x m`` states, and each is extended over the blocks that fit in
one battery, so one split costs ``O(n * L * m^2)`` for blocks of at most ``L`` targets
(times the few detour variants a block's RNP targets open).
"""

from __future__ import annotations

import numpy as np

from coroute.jit import njit

from .data import INF, SplitData

#: Marks the "nothing flown yet" state (vehicles at the depot, the start battery).
_VIRGIN = -1


@njit
def split_table(tour, target_fly, rnp_target_fly, rnp_fly, rnp_drive, on_path, is_rnp, target_rnp, power,
                wait_power, fixed_s, inv_rate, usable, first_usable, first_refill, depot, closure, first_reach,
                near, detours, start, prev_arrived, prev_departed, prev_from_i, prev_from_r, prev_from_w,
                prev_moved_from, prev_reach):
    """Fill the split table of ``tour``.

    Returns ``(cost, arrived, departed, from_i, from_r, from_w, moved_from, reach)``:
    ``arrived[j, s]``, the cheapest cost to have served ``tour[:j]`` and landed at ``s``;
    ``departed[i, r]``, the same after optional repositioning, ready to take off from
    ``r``; ``from_i/from_r/from_w``, the block, take-off and UGV detour RNP (-1: none)
    of each arrival (``from_r = -1``: the first sortie, from the depot on the start
    battery); ``moved_from[i, r]``, the arrival RNP that a repositioning chain to ``r``
    left from (-1 at layer 0: reached by a first empty hop); ``reach[j]``, the first
    layer whose block scan got as far as layer ``j``.

    ``start > 0`` reuses the table ``prev_*`` of a tour that agrees with ``tour`` on its
    first ``start`` targets: layers up to ``start`` are final, and only scans from layer
    ``prev_reach[start]`` on can get past it. Without detours a scan stops at the first
    block that does not fit, which needs energy to grow with the block (``P_wait <=
    P``); the caller passes ``start = 0`` otherwise.
    """
    n = tour.shape[0]
    m = rnp_fly.shape[0]
    monotone = wait_power <= power
    every = np.arange(m)
    granular = 1 if near.shape[1] < m else 0
    arrived = np.full((n + 1, m), INF)
    departed = np.full((n + 1, m), INF)
    from_i = np.full((n + 1, m), -1, dtype=np.int64)
    from_r = np.full((n + 1, m), -1, dtype=np.int64)
    from_w = np.full((n + 1, m), -1, dtype=np.int64)
    moved_from = np.full((n + 1, m), -1, dtype=np.int64)
    reach = np.full(n + 1, n + 1, dtype=np.int64)
    if n == 0:
        return 0.0, arrived, departed, from_i, from_r, from_w, moved_from, reach
    # Detour variants of the block being scanned: waypoint, flight so far, last stop, alive.
    v_w = np.empty(n, dtype=np.int64)
    v_acc = np.empty(n)
    v_last = np.empty(n, dtype=np.int64)
    v_drive = np.empty(n)
    v_alive = np.zeros(n, dtype=np.bool_)
    # rnp_ahead[p]: some RNP target sits at position p or later.
    rnp_ahead = np.zeros(n + 1, dtype=np.bool_)
    for p in range(n - 1, -1, -1):
        rnp_ahead[p] = rnp_ahead[p + 1] or is_rnp[tour[p]]
    for r in range(m):
        departed[0, r] = first_reach[r]
    first_layer = 0
    if start > 0:
        arrived[:start + 1] = prev_arrived[:start + 1]
        departed[:start + 1] = prev_departed[:start + 1]
        from_i[:start + 1] = prev_from_i[:start + 1]
        from_r[:start + 1] = prev_from_r[:start + 1]
        from_w[:start + 1] = prev_from_w[:start + 1]
        moved_from[:start + 1] = prev_moved_from[:start + 1]
        reach[:start + 1] = prev_reach[:start + 1]
        first_layer = reach[start] if reach[start] < start else start
    for i in range(first_layer, n):
        if i > start or (i > 0 and start == 0):
            for r in range(m):
                best, arg = INF, -1
                for q in range(m):
                    c = arrived[i, q] + closure[q, r]
                    if c < best:
                        best, arg = c, q
                departed[i, r] = best
                moved_from[i, r] = arg
        # Take-off and landing RNPs: all of them (exact), or the few nearest the block's
        # first target (granular). Sources: those, plus (layer 0) the untouched start.
        # (Virgin first, so that on ties no needless empty first sortie is flown.)
        first = tour[i]
        ends = every if granular == 0 else near[first]
        n_ends = ends.shape[0]
        n_sources = n_ends + 1 if i == 0 else n_ends
        for src in range(n_sources):
            if i == 0 and src == 0:
                r, base, budget, tag = depot, first_refill, first_usable, _VIRGIN
            else:
                r = ends[src - 1] if i == 0 else ends[src]
                base, budget, tag = departed[i, r], usable, r
            if base >= INF:
                continue
            if not is_rnp[first] and power * rnp_target_fly[r, first] > budget:
                continue  # the block's first target is out of reach from r
            for s in range(m):
                drive = rnp_drive[r, s]
                acc = 0.0
                last = -1
                alive = True
                chain = 0.0  # flight through the block's AOIs alone: a bound for every variant
                chain_last = -1
                n_var = 0
                n_alive = 0
                for j in range(i + 1, n + 1):
                    t = tour[j - 1]
                    if detours:
                        if i < reach[j]:
                            reach[j] = i
                        if not is_rnp[t]:
                            chain += rnp_target_fly[r, t] if chain_last < 0 else target_fly[chain_last, t]
                            chain_last = t
                            if power * chain > budget:
                                break
                        elif not on_path[r, s, t]:
                            # A new variant: the UGV detours through t. Its flight so far
                            # skips what its two road paths cover; t itself is skipped below.
                            w = target_rnp[t]
                            w_acc, w_last = 0.0, -1
                            for p in range(i, j - 1):
                                u = tour[p]
                                if is_rnp[u] and (on_path[r, w, u] or on_path[w, s, u]):
                                    continue
                                w_acc += rnp_target_fly[r, u] if w_last < 0 else target_fly[w_last, u]
                                w_last = u
                            if power * w_acc <= budget:
                                v_w[n_var], v_acc[n_var], v_last[n_var] = w, w_acc, w_last
                                v_drive[n_var] = rnp_drive[r, w] + rnp_drive[w, s]
                                v_alive[n_var] = True
                                n_var += 1
                                n_alive += 1
                    if alive:
                        if not (is_rnp[t] and on_path[r, s, t]):
                            acc += rnp_target_fly[r, t] if last < 0 else target_fly[last, t]
                            last = t
                            if power * acc > budget:
                                alive = False
                        if alive:
                            fly = acc + (rnp_fly[r, s] if last < 0 else rnp_target_fly[s, last])
                            wait = drive - fly if drive > fly else 0.0
                            energy = power * fly + wait_power * wait
                            if energy > budget:
                                # Flight never shrinks as the block grows (triangle
                                # inequality), nor, with P_wait <= P, does the energy.
                                if monotone:
                                    alive = False
                            else:
                                if not detours and i < reach[j]:
                                    reach[j] = i
                                c = base + (fly if fly > drive else drive) + fixed_s + energy * inv_rate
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
                            if power * v_acc[k] > budget:
                                v_alive[k] = False
                                n_alive -= 1
                                continue
                        fly = v_acc[k] + (rnp_fly[r, s] if v_last[k] < 0 else rnp_target_fly[s, v_last[k]])
                        d = v_drive[k]
                        wait = d - fly if d > fly else 0.0
                        energy = power * fly + wait_power * wait
                        if energy > budget:
                            if monotone:
                                v_alive[k] = False
                                n_alive -= 1
                            continue
                        c = base + (fly if fly > d else d) + fixed_s + energy * inv_rate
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
    return cost, arrived, departed, from_i, from_r, from_w, moved_from, reach


@njit
def table_rows(cost, arrived, from_i, from_r, from_w, moved_from, depot, hop_next, first_via):
    """The sortie rows ``(i, j, r, s, w)`` of a filled split table, in flying order.

    A row flies ``tour[i:j]`` from RNP ``r`` to RNP ``s``, the UGV detouring through RNP
    ``w`` (-1: no detour); ``i == j`` is an empty repositioning sortie. No rows when the
    tour is empty or no split is feasible.
    """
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
        if r == _VIRGIN:
            rows[k, 0], rows[k, 1], rows[k, 2], rows[k, 3], rows[k, 4] = i, j, depot, s, from_w[j, s]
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
            rows[k, 0], rows[k, 1], rows[k, 2], rows[k, 3] = 0, 0, depot, start
            k += 1
            break
        j, s = i, q
    return rows[:k][::-1].copy()


#: A filled split table: ``(arrived, departed, from_i, from_r, from_w, moved_from, reach)``.
Table = tuple


def split_table_of(data: SplitData, tour: np.ndarray, granular: int = 0, start: int = 0,
                   previous: Table | None = None, detours: bool = True) -> tuple[float, Table]:
    """The split table of ``tour`` and its cost, reusing ``previous`` for the first ``start`` targets.

    ``previous`` must be the table of a tour equal to ``tour`` on ``tour[:start]``, split
    with the same ``granular`` and ``detours``. Reuse needs energy to grow with the
    block (``P_wait <= P``); otherwise the table is filled from scratch.
    """
    d = data
    m = len(d.rnps)
    if previous is None or start <= 0 or d.wait_power > d.power:
        start = 0
        z, iz = np.zeros((1, m)), np.zeros((1, m), dtype=np.int64)
        previous = (z, z, iz, iz, iz, iz, np.zeros(1, dtype=np.int64))
    out = split_table(np.ascontiguousarray(tour, dtype=np.int64), d.target_fly, d.rnp_target_fly, d.rnp_fly,
                      d.rnp_drive, d.on_path, d.is_rnp, d.target_rnp, d.power, d.wait_power, d.fixed_s, d.inv_rate,
                      d.usable_j, d.first_usable_j, d.first_refill_s, d.depot, d.hop_closure, d.first_reach,
                      d.ends(granular), bool(detours), start, *previous)
    return out[0], out[1:]


def rows_of(data: SplitData, cost: float, table: Table) -> np.ndarray:
    """The sortie rows ``(i, j, r, s, w)`` of a filled table (see :func:`table_rows`)."""
    arrived, _, from_i, from_r, from_w, moved_from, _ = table
    return table_rows(cost, arrived, from_i, from_r, from_w, moved_from, data.depot, data.hop_next, data.first_via)


def split(data: SplitData, tour: np.ndarray, granular: int = 0, detours: bool = True) -> tuple[float, np.ndarray]:
    """The optimal split of ``tour`` (target positions): its mission time and sortie rows.

    ``granular = k > 0`` restricts each block's take-off RNPs to the ``k`` nearest its
    first target (repositioning stays unrestricted): an upper bound on the exact split,
    about ``m / k`` times faster; ``0`` is exact. ``detours=False`` keeps the UGV on
    shortest paths.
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


def first_difference(a: np.ndarray, b: np.ndarray) -> int:
    """The first position where two tours of equal length differ (their length if nowhere)."""
    diff = np.flatnonzero(a != b)
    return int(diff[0]) if diff.size else len(a)
