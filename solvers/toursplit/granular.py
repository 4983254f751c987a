"""The granular split: the split DP restricted to the few RNPs near each cut of the tour.

The exact split (:mod:`.split`) lets every block of the tour take off from and land at
any of the ``m`` RNPs: ``O(n L m^2)`` per tour. Between the blocks ``tour[:i]`` and
``tour[i:]``, the vehicles are at some RNP; the ones that matter are those near the
targets around the cut: the UAV lands near the last AOI it flew over, or near the next
one if the UGV goes there to meet it. So the granular split keeps, at cut ``i``, only
the candidates

    ``C_i``: the ``k`` RNPs nearest the last AOI of ``tour[:i]`` and the ``k`` nearest
    the first AOI of ``tour[i:]``, and the RNPs of the RNP targets right at the cut

(RNP targets are skipped as anchors: the UGV passes them on its way, so they say little
about where the UAV lands; ``C_0`` adds the depot). A block from ``r`` lands at a
candidate of its end cut or back at ``r`` (the UGV waits where it is), and a sortie takes
off from a candidate, or from where one landed if that RNP is among the ``2k`` nearest the
cut's anchors (the UGV waited there for a loop and the UAV takes off again beside it); an
RNP landed at farther away is left only by repositioning to a take-off RNP (precomputed
chains, as in the exact split). (Letting every landing RNP take off, as this split first
did, makes the search about 1.3x slower on U300G28; ``docs/toursplit.md`` has the
measurements.) A block then costs ``O(k^2)``
instead of ``O(m^2)``: ``O(n L k^2)`` per tour. It is an upper bound on the exact split
without UGV detours, and equal to it when ``k >= m``. A block's scan stops once the flight
through its AOIs alone exceeds the battery; a landing is dropped from the scan once it no longer
fits (with ``P_wait <= P`` the flight to it only grows with the block), and a landing is
not priced where its arrival is already at most a lower bound on the block's cost (the
flight through its AOIs and from the last one to its nearest RNP, with no wait): such a
sortie could not lower it, so the table is the one without the bound.

With ``rnp_targets``, the UAV skips the RNP targets of a block that its UGV route
``r -> s`` passes. The kernel keeps the block's cumulative flight over all its targets
and, per landing ``s``, removes the skipped RNPs in ``O(q)`` for the ``q`` RNP targets
of the block (usually 0-2), instead of re-flying the block per pair of ends.

The table layout is the exact split's (dense ``(n + 1) x m`` arrays, ``INF`` where no
state is kept), so :func:`.split.table_rows` reads its plan back, and a candidate tour
that agrees with the incumbent on ``tour[:start]`` reuses its table: layers whose
candidates depend on that prefix alone are final, and only scans from the first layer
whose block reached past them are redone.
"""

from __future__ import annotations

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

from .data import INF, VIRGIN, blank_table


@njit
def _candidates(tour, near, is_rnp, target_rnp, depot, m):
    """``C_i`` per cut ``i`` of ``tour``: ``cand[i, :size[i]]``, without repeats, and ``is_cand[i, r]``: ``r`` is in it.

    The RNPs nearest the last AOI before the cut and the first AOI after it (RNP
    targets are skipped: the UGV may pass them on its way, so they say little about
    where the UAV lands), plus the RNPs of the RNP targets right at the cut.
    """
    n = tour.shape[0]
    k = near.shape[1]
    cand = np.empty((n + 1, max(2 * k + 3, m)), dtype=np.int64)
    size = np.zeros(n + 1, dtype=np.int64)
    stamp = np.full(m, -1, dtype=np.int64)
    before = np.full(n + 1, -1, dtype=np.int64)  # the last AOI of tour[:i]
    after = np.full(n + 1, -1, dtype=np.int64)  # the first AOI of tour[i:]
    for i in range(1, n + 1):
        before[i] = before[i - 1] if is_rnp[tour[i - 1]] else tour[i - 1]
    for i in range(n - 1, -1, -1):
        after[i] = after[i + 1] if is_rnp[tour[i]] else tour[i]
    for i in range(n + 1):
        c = 0
        if k >= m:  # every RNP: the exact split's states
            for r in range(m):
                cand[i, r] = r
            size[i] = m
            continue
        if i == 0:
            cand[i, c] = depot
            stamp[depot] = i
            c += 1
        for side in range(4):
            if side < 2:
                t = before[i] if side == 0 else after[i]
                if t < 0:
                    continue
                for q in range(k):
                    r = near[t, q]
                    if stamp[r] != i:
                        stamp[r] = i
                        cand[i, c] = r
                        c += 1
            else:
                p = i - 1 if side == 2 else i
                if p < 0 or p >= n or not is_rnp[tour[p]]:
                    continue
                r = target_rnp[tour[p]]
                if stamp[r] != i:
                    stamp[r] = i
                    cand[i, c] = r
                    c += 1
        size[i] = c
    is_cand = np.zeros((n + 1, m), dtype=np.bool_)
    for i in range(n + 1):
        for c in range(size[i]):
            is_cand[i, cand[i, c]] = True
    return cand, size, is_cand


@njit
def granular_table(tour, target_fly, rnp_target_fly, rnp_fly, rnp_drive, on_path, is_rnp, target_rnp, hop_closure,
                   first_reach, nearest_rnps, start_rnp, rule, granular, reuse, previous):
    """Fill the granular split table of ``tour``; see the module docstring. Call it with keyword arguments.

    The arrays are :class:`.data.SplitData`'s of the same names (``start_rnp`` its
    ``start``, ``rule`` its ``rule_array``); ``granular = k``: the RNPs kept per anchor.
    ``reuse > 0`` reuses the table ``previous`` (the arrays of a :class:`.split.SplitTable`)
    of a tour equal to ``tour`` on ``tour[:reuse]``.

    Returns
    -------
    (cost, table)
        As :func:`.split.split_table` (``from_w`` is all -1: no UGV detours here).
    """
    rules = rule_from_array_jit(rule)
    usable, first_usable = energy_limit_jit(rules, False), energy_limit_jit(rules, True)
    prev_arrived, prev_departed, prev_from_i, prev_from_r, _, prev_moved_from, prev_reach = previous
    closure = hop_closure
    depot = start_rnp
    start = reuse
    near = nearest_rnps[:, :min(max(granular, 1), nearest_rnps.shape[1])]  # k >= m: every RNP
    n = tour.shape[0]
    m = rnp_fly.shape[0]
    monotone = rules.wait_power_w <= rules.power_w
    arrived, departed, from_i, from_r, from_w, moved_from, reach = blank_table(n, m)
    if n == 0:
        return 0.0, (arrived, departed, from_i, from_r, from_w, moved_from, reach)
    cand, size, is_cand = _candidates(tour, near, is_rnp, target_rnp, depot, m)
    # Where a sortie may also take off because the UGV already waits there: the 2k RNPs
    # nearest the cut's anchors (a wider C_i; see the module docstring).
    parkable = _candidates(tour, nearest_rnps[:, :min(2 * near.shape[1], nearest_rnps.shape[1])], is_rnp,
                           target_rnp, depot, m)[2]
    block = np.empty(n, dtype=np.int64)
    flown = np.empty(n)
    rnp_at = np.empty(n, dtype=np.int64)
    dead = np.full(m, -1, dtype=np.int64)  # dead[s] == scan: landing s no longer fits this scan
    scan = 0

    # Layer i is final when its candidates depend on tour[:start] alone, i.e. when an AOI
    # lies in tour[i:start] (the first AOI after the cut is one of C_i's anchors).
    while start > 0 and is_rnp[tour[start - 1]]:
        start -= 1
    first_layer = 0
    if start > 0:
        arrived[:start] = prev_arrived[:start]
        departed[:start] = prev_departed[:start]
        from_i[:start] = prev_from_i[:start]
        from_r[:start] = prev_from_r[:start]
        moved_from[:start] = prev_moved_from[:start]
        reach[:start] = prev_reach[:start]
        first_layer = prev_reach[start] if prev_reach[start] < start else start
    else:
        for c in range(size[0]):
            r = cand[0, c]
            departed[0, r] = first_reach[r]
    # The tour's legs, read once (target_fly is large and its rows far apart): leg[p] flies
    # tour[p - 1] -> tour[p], aoi_leg[p] the last AOI before p -> tour[p].
    leg = np.empty(n)
    aoi_leg = np.empty(n)
    previous_aoi = -1
    for p in range(n):
        if p > 0:
            leg[p] = target_fly[tour[p - 1], tour[p]]
        if previous_aoi >= 0:
            aoi_leg[p] = target_fly[previous_aoi, tour[p]]
        if not is_rnp[tour[p]]:
            previous_aoi = tour[p]
    home = np.empty(n)  # home[t]: the flight from target t to its nearest RNP
    for t in range(n):
        home[t] = rnp_target_fly[nearest_rnps[t, 0], t]
    # sources[:n_sources]: the take-off RNPs of a layer; sources[n_sources:n_landed]: the
    # other RNPs landed at, from which a sortie can only reposition to a take-off RNP.
    sources = np.empty(m + 1, dtype=np.int64)
    listed = np.full(m, -1, dtype=np.int64)  # listed[r] == i: r is in sources at layer i
    for i in range(first_layer, n):
        # Take-off RNPs: the candidates of cut i and the parkable RNPs where a sortie landed.
        n_sources = 0
        for c in range(size[i]):
            r = cand[i, c]
            listed[r] = i
            sources[n_sources] = r
            n_sources += 1
        n_landed = n_sources
        if i > 0:
            for r in range(m):
                if arrived[i, r] < INF and listed[r] != i and parkable[i, r]:
                    listed[r] = i
                    sources[n_sources] = r
                    n_sources += 1
            n_landed = n_sources
            for r in range(m):
                if arrived[i, r] < INF and listed[r] != i:
                    listed[r] = i
                    sources[n_landed] = r
                    n_landed += 1
        if i >= start and i > 0:
            # Optional repositioning from a landing RNP to a take-off RNP.
            for c in range(n_sources):
                r = sources[c]
                best, arg = INF, -1
                for d in range(n_landed):
                    q = sources[d]
                    v = arrived[i, q] + closure[q, r]
                    if v < best:
                        best, arg = v, q
                departed[i, r] = best
                moved_from[i, r] = arg
        for src in range(n_sources + 1 if i == 0 else n_sources):
            virgin = i == 0 and src == n_sources
            if virgin:
                r, base, budget, tag = depot, 0.0, first_usable, VIRGIN
            else:
                r = sources[src]
                base, budget, tag = departed[i, r], usable, r
            if base >= INF:
                continue
            scan += 1
            aois = 0.0  # flight through the block's AOIs alone: a lower bound for every landing
            last_aoi = -1
            n_rnp = 0
            for j in range(i + 1, n + 1):
                x = j - 1 - i
                t = tour[j - 1]
                if i < reach[j]:
                    reach[j] = i
                if not is_rnp[t]:
                    aois += rnp_target_fly[r, t] if last_aoi < 0 else aoi_leg[j - 1]
                    last_aoi = t
                    if flight_energy_jit(rules, aois) > budget:
                        break
                else:
                    rnp_at[n_rnp] = x
                    n_rnp += 1
                block[x] = t
                flown[x] = rnp_target_fly[r, t] if x == 0 else flown[x - 1] + leg[j - 1]
                # The flight over the whole block, which every landing whose UGV route passes
                # none of the block's RNP targets shares: the general case below, computed once
                # and written as that case sums it (from 0.0), so the floats are the same.
                whole = 0.0 + (rnp_target_fly[r, block[0]] + flown[x] - flown[0])
                # A lower bound on every landing's cost: the flight through the AOIs and from
                # the last one to its nearest RNP (triangle inequality), with no wait; shaved
                # by a margin far above rounding, so that a landing it skips could not have
                # lowered its arrival.
                least = aois + home[last_aoi] if last_aoi >= 0 else aois
                floor = base + least + recharge_time_jit(rules, flight_energy_jit(rules, least), virgin)
                floor *= 1.0 - 1e-9
                # (Layers before `start` are final, copied from the incumbent: nothing to price.)
                for c in range(size[j] + 1 if j >= start else 0):
                    # Landing RNPs: the candidates of cut j, and the take-off RNP itself.
                    if c < size[j]:
                        s = cand[j, c]
                    elif is_cand[j, r]:
                        continue
                    else:
                        s = r
                    if dead[s] == scan or floor >= arrived[j, s]:
                        continue
                    # The block's flight r -> s without the RNPs the UGV passes (inlined:
                    # a call with this many array arguments costs more than the work).
                    skips = False
                    for q in range(n_rnp):
                        if on_path[r, s, block[rnp_at[q]]]:
                            skips = True
                            break
                    if not skips:
                        fly = whole + rnp_target_fly[s, t]
                    else:
                        fly = 0.0
                        kept = -1  # block position of the last target flown over (-1: still at r)
                        run = 0  # first position of the current run of flown targets
                        for q in range(n_rnp):
                            y = rnp_at[q]
                            if not on_path[r, s, block[y]]:
                                continue
                            if y > run:
                                into = (rnp_target_fly[r, block[run]] if kept < 0
                                        else target_fly[block[kept], block[run]])
                                fly += into + flown[y - 1] - flown[run]
                                kept = y - 1
                            run = y + 1
                        if run <= x:
                            into = rnp_target_fly[r, block[run]] if kept < 0 else target_fly[block[kept], block[run]]
                            fly += into + flown[x] - flown[run]
                            kept = x
                        fly += rnp_fly[r, s] if kept < 0 else rnp_target_fly[s, block[kept]]
                    drive = rnp_drive[r, s]
                    energy = sortie_energy_jit(rules, fly, drive)
                    if energy > budget:
                        if monotone:
                            dead[s] = scan  # the flight to s only grows with the block
                        continue
                    cost = base + sortie_duration_jit(fly, drive) + recharge_time_jit(rules, energy, virgin)
                    if cost < arrived[j, s]:
                        arrived[j, s] = cost
                        from_i[j, s] = i
                        from_r[j, s] = tag
    cost = INF
    for s in range(m):
        if arrived[n, s] < cost:
            cost = arrived[n, s]
    return cost, (arrived, departed, from_i, from_r, from_w, moved_from, reach)

