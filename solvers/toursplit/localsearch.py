"""Route-level moves on a split tour: ruin and recreate the sorties, then a granular local search.

The split (:mod:`.split`, :mod:`.granular`) cuts a giant tour into sorties and picks
their rendezvous RNPs; it cannot change the order. This kernel does, on the sorties the
split chose, keeping each sortie's take-off and landing RNP (and UGV route) fixed:

1. **ruin**: remove targets (random ones; a seed and its nearest neighbours; SISR
   strings of consecutive visits, Christiaens & Vanden Berghe 2020; or a whole sortie,
   so that a plan can lose one);
2. **recreate**: put each removed target back at its cheapest place next to one of its
   ``K`` nearest targets (anywhere when none is placed), skipping a place now and then
   ("blinks"), or on a sortie whose UGV route passes it (an RNP target, for free);
3. **local search**: first-improvement moves between a target ``u`` and each of its
   ``K`` nearest targets ``v`` (granular neighbourhoods, Toth & Vigo 2003, as in
   Vidal's HGS): relocate ``u`` (or ``u`` and its successor, in either order) after
   ``v``, or ``u`` before ``v``; swap them; exchange the tails of their sorties (2-opt*);
   or reverse the visits between them, or between ``u`` and an end of its sortie (2-opt);
   and hand a flown
   RNP target to a sortie whose UGV route passes it. Only targets next to a change are
   examined (a work queue), so a call costs ``O(K)`` per target moved, not ``O(n)``.

Each sortie is priced by the evaluator's rule for its fixed ends, ``max(fly, drive) +
fixed + e / rate`` with ``e = P fly + P_wait max(0, drive - fly)``, plus ``penalty``
seconds per second of flight beyond its battery (so that a move may overfill a sortie:
the split then cuts it). A sortie emptied between two different RNPs keeps its hop's
cost (the UGV still has to get there); one that starts and ends at the same RNP costs
nothing, so emptying a sortie saves its recharge: the moves see the sortie count.

The result is flattened back into a giant tour (each sortie's covered RNP targets
first, then its visits) for the split to price exactly.

Implementation notes: flights come from one ``(n + m) x (n + m)`` matrix (targets, then
the RNPs), and the hot loops call no helper with array arguments (numba would count
references on every call, ten times the cost of the arithmetic). Randomness: a 64-bit
xorshift seeded per call, so one seed fixes the whole search.
"""

from __future__ import annotations

import numpy as np

from coroute.jit import njit
from coroute.tables import (
    energy_limit_jit,
    recharge_time_jit,
    rule_from_array_jit,
    sortie_duration_jit,
    sortie_energy_jit,
)

from .moves import below, odds_of, seeded, unit, xorshift

#: The ruin operators.
RANDOM, RELATED, STRINGS, SORTIE = 0, 1, 2, 3

#: Smallest gain a move must bring (seconds), so that rounding never cycles the search.
_EPS = 1e-9


@njit(inline=True)
def _price(fly, count, same_ends, drive, budget, rules, penalty):
    """A sortie's cost for its flight ``fly`` (see the module docstring): the evaluator's rule, plus the penalty."""
    if count == 0 and same_ends:
        return 0.0
    energy = sortie_energy_jit(rules, fly, drive)
    cost = sortie_duration_jit(fly, drive) + recharge_time_jit(rules, energy, False)
    if energy > budget:
        cost += penalty * (energy - budget) / rules.power_w
    return cost


@njit
def _refresh(a, first, nxt, route_of, pos, pre, fly, count, last, start_node, end_node, dist):
    """Recompute sortie ``a``'s positions, prefix flights, flight, count and last visit from its chain."""
    t = first[a]
    at = start_node[a]
    acc = 0.0
    c = 0
    tail = -1
    while t >= 0:
        acc += dist[at, t]
        pre[t] = acc
        pos[t] = c
        route_of[t] = a
        c += 1
        at = t
        tail = t
        t = nxt[t]
    last[a] = tail
    count[a] = c
    fly[a] = acc + dist[at, end_node[a]]


@njit
def _unlink(u, a, first, last, nxt, prv):
    p, q = prv[u], nxt[u]
    if p >= 0:
        nxt[p] = q
    else:
        first[a] = q
    if q >= 0:
        prv[q] = p
    else:
        last[a] = p
    nxt[u] = -1
    prv[u] = -1


@njit
def _link_after(u, v, b, first, last, nxt, prv):
    """Put ``u`` after ``v`` in sortie ``b`` (``v < 0``: at its front)."""
    w = first[b] if v < 0 else nxt[v]
    prv[u] = v
    nxt[u] = w
    if v >= 0:
        nxt[v] = u
    else:
        first[b] = u
    if w >= 0:
        prv[w] = u
    else:
        last[b] = u


@njit
def _reverse(a, x, y, first, last, nxt, prv):
    """Reverse the run ``x .. y`` of sortie ``a``'s chain (``x`` before ``y``) in place."""
    p, q = prv[x], nxt[y]
    t = x
    while t != q:
        after = nxt[t]
        nxt[t], prv[t] = prv[t], after
        t = after
    if p >= 0:
        nxt[p] = y
    else:
        first[a] = y
    prv[y] = p
    nxt[x] = q
    if q >= 0:
        prv[q] = x
    else:
        last[a] = x


@njit
def _push(t, queue, queued, tail):
    """Queue target ``t`` unless it is queued already; returns the new tail."""
    if t >= 0 and not queued[t]:
        queued[t] = True
        queue[tail % queue.shape[0]] = t
        tail += 1
    return tail


@njit
def improve(tour, rows, seed, odds, max_remove, blink, penalty, n_near, stop_fly, rnp_drive, on_path, is_rnp,
            neighbours, rule):
    """A candidate tour from ``tour`` and its split ``rows``: ruin, recreate, local search, flatten.

    Parameters
    ----------
    tour, rows
        The incumbent and its sortie rows ``(i, j, r, s, w)`` (:func:`.split.table_rows`).
    seed
        Seeds the kernel's xorshift generator.
    odds
        :func:`.moves.odds_array` of the :class:`.moves.MoveOdds`: which ruin operator,
        in which order recreate puts the targets back.
    max_remove
        Most targets removed by a ruin (a sortie ruin removes one whole sortie).
    blink, penalty
        Probability of skipping an insertion place; seconds of cost per second of flight
        beyond a sortie's battery.
    n_near
        ``K``: the neighbours examined per target, in recreate and local search.
    stop_fly, rnp_drive, on_path, is_rnp, neighbours, rule
        :class:`.data.SplitData`'s arrays of these names (``stop_fly``: flight seconds
        between targets ``0..n-1`` and RNPs ``n..n+m-1``; ``rule``: its ``rule_array``).
    """
    dist = stop_fly
    rules = rule_from_array_jit(rule)
    chance = odds_of(odds)
    n = tour.shape[0]
    x = seeded(seed)
    n_rows = rows.shape[0]
    n_seg = 0
    for k in range(n_rows):
        if rows[k, 1] > rows[k, 0]:
            n_seg += 1
    if n_seg == 0 or n == 0:
        return tour.copy()
    near = min(n_near, neighbours.shape[1])

    # ---------------------------------------------------------------- the sorties
    rs = np.empty(n_seg, dtype=np.int64)
    re = np.empty(n_seg, dtype=np.int64)
    rw = np.empty(n_seg, dtype=np.int64)
    start_node = np.empty(n_seg, dtype=np.int64)  # rows of dist: n + RNP
    end_node = np.empty(n_seg, dtype=np.int64)
    same = np.empty(n_seg, dtype=np.bool_)
    drive = np.empty(n_seg)
    budget = np.empty(n_seg)
    first = np.full(n_seg, -1, dtype=np.int64)
    last = np.full(n_seg, -1, dtype=np.int64)
    fly = np.zeros(n_seg)
    count = np.zeros(n_seg, dtype=np.int64)
    nxt = np.full(n, -1, dtype=np.int64)
    prv = np.full(n, -1, dtype=np.int64)
    route_of = np.full(n, -1, dtype=np.int64)
    free = np.zeros(n, dtype=np.bool_)
    pos = np.zeros(n, dtype=np.int64)
    pre = np.zeros(n)
    # covers[a, t]: sortie a's UGV route passes RNP target t (filled for RNP targets only).
    covers = np.zeros((n_seg, n), dtype=np.bool_)
    n_rnp_targets = 0
    for t in range(n):
        if is_rnp[t]:
            n_rnp_targets += 1
    a = 0
    for k in range(n_rows):
        i, j = rows[k, 0], rows[k, 1]
        if j == i:
            continue
        r, s, w = rows[k, 2], rows[k, 3], rows[k, 4]
        rs[a], re[a], rw[a] = r, s, w
        start_node[a], end_node[a] = n + r, n + s
        same[a] = r == s
        drive[a] = rnp_drive[r, s] if w < 0 else rnp_drive[r, w] + rnp_drive[w, s]
        budget[a] = energy_limit_jit(rules, k == 0)
        if n_rnp_targets:
            for t in range(n):
                if is_rnp[t]:
                    covers[a, t] = on_path[r, s, t] if w < 0 else (on_path[r, w, t] or on_path[w, s, t])
        for p in range(i, j):
            t = tour[p]
            route_of[t] = a
            if is_rnp[t] and covers[a, t]:
                free[t] = True
            else:
                _link_after(t, last[a], a, first, last, nxt, prv)
        _refresh(a, first, nxt, route_of, pos, pre, fly, count, last, start_node, end_node, dist)
        a += 1

    # ---------------------------------------------------------------- ruin
    removed = np.zeros(n, dtype=np.bool_)
    out = np.empty(n, dtype=np.int64)  # the removed targets
    n_out = 0
    x = xorshift(x)
    pick = unit(x)
    if pick < chance.random_ruin:
        op = RANDOM
    elif pick < chance.random_ruin + chance.related_ruin:
        op = RELATED
    elif pick < chance.random_ruin + chance.related_ruin + chance.sortie_ruin:
        op = SORTIE
    else:
        op = STRINGS
    if op == SORTIE and n_seg < 2:
        op = RELATED
    x = xorshift(x)
    k_target = 1 + below(x, max_remove)
    if op == RANDOM:
        while n_out < k_target and n_out < n:
            x = xorshift(x)
            t = below(x, n)
            if not removed[t]:
                removed[t] = True
                out[n_out] = t
                n_out += 1
    elif op == RELATED:
        x = xorshift(x)
        t0 = below(x, n)
        removed[t0] = True
        out[0] = t0
        n_out = 1
        q = 0
        while n_out < k_target and q < neighbours.shape[1]:
            t = neighbours[t0, q]
            q += 1
            if not removed[t]:
                removed[t] = True
                out[n_out] = t
                n_out += 1
    elif op == STRINGS:
        x = xorshift(x)
        t0 = below(x, n)
        done = np.zeros(n_seg, dtype=np.bool_)
        max_string = 1 + max_remove // 2
        q = -1
        while n_out < k_target and q < neighbours.shape[1]:
            u = t0 if q < 0 else neighbours[t0, q]
            q += 1
            a = route_of[u]
            if free[u] or removed[u] or done[a]:
                continue
            done[a] = True
            x = xorshift(x)
            length = min(1 + below(x, max_string), count[a])
            # A run of `length` consecutive visits of sortie a through u, placed at random.
            x = xorshift(x)
            back = below(x, length)
            t = u
            while back > 0 and prv[t] >= 0:
                t = prv[t]
                back -= 1
            c = 0
            while t >= 0 and c < length and n_out < k_target:
                if not removed[t]:
                    removed[t] = True
                    out[n_out] = t
                    n_out += 1
                t = nxt[t]
                c += 1
    else:
        # One whole sortie, the lighter of two drawn at random.
        x = xorshift(x)
        a = below(x, n_seg)
        x = xorshift(x)
        b = below(x, n_seg)
        if count[b] < count[a]:
            a = b
        for t in range(n):
            if route_of[t] == a:
                removed[t] = True
                out[n_out] = t
                n_out += 1
    for c in range(n_out):
        t = out[c]
        if not free[t]:
            _unlink(t, route_of[t], first, last, nxt, prv)
        free[t] = False
        route_of[t] = -1
    for a in range(n_seg):
        _refresh(a, first, nxt, route_of, pos, pre, fly, count, last, start_node, end_node, dist)

    # ---------------------------------------------------------------- recreate
    # In random order, or by flight from the nearest sortie end (far first, or near first).
    for c in range(n_out - 1, 0, -1):
        x = xorshift(x)
        d = below(x, c + 1)
        out[c], out[d] = out[d], out[c]
    x = xorshift(x)
    how = unit(x)
    if how < chance.far_first + chance.near_first and n_out > 1:
        key = np.empty(n_out)
        for c in range(n_out):
            nearest = 1e300
            for a in range(n_seg):
                y = dist[start_node[a], out[c]]
                if y < nearest:
                    nearest = y
            key[c] = -nearest if how < chance.far_first else nearest
        out[:n_out] = out[:n_out][np.argsort(key, kind="mergesort")]
    queue = np.empty(n + 1, dtype=np.int64)
    queued = np.zeros(n, dtype=np.bool_)
    head, tail = 0, 0
    for c in range(n_out):
        v = out[c]
        placed = False
        if is_rnp[v]:
            for a in range(n_seg):
                if covers[a, v]:
                    free[v] = True
                    route_of[v] = a
                    placed = True
                    break
        if placed:
            continue
        best, best_a, best_after = 1e300, -1, -2
        found = False
        for scan in range(2):
            # First next to each placed neighbour (after or before it); if none is placed, anywhere.
            if scan == 1 and found:
                break
            stop = near if scan == 0 else n_seg
            for c2 in range(stop):
                if scan == 0:
                    w = neighbours[v, c2]
                    if route_of[w] < 0 or free[w]:
                        continue
                    found = True
                    a = route_of[w]
                    y0, y1 = (w, nxt[w])
                    y2 = prv[w]
                    n_gaps = 2
                else:
                    a = c2
                    y0, y1 = -1, first[a]
                    y2 = -1
                    n_gaps = count[a] + 1
                old = _price(fly[a], count[a], same[a], drive[a], budget[a], rules, penalty)
                for g in range(n_gaps):
                    if scan == 0 and g == 1:
                        y0, y1 = y2, w  # before w
                    if g > 0 and scan == 1:
                        y0, y1 = y1, nxt[y1]
                    x = xorshift(x)
                    if best_a >= 0 and unit(x) < blink:
                        continue
                    p0 = y0 if y0 >= 0 else start_node[a]
                    p1 = y1 if y1 >= 0 else end_node[a]
                    delta = dist[p0, v] + dist[v, p1] - dist[p0, p1]
                    cost = _price(fly[a] + delta, count[a] + 1, same[a], drive[a], budget[a], rules, penalty) - old
                    if cost < best:
                        best, best_a, best_after = cost, a, y0
        a = best_a
        _link_after(v, best_after, a, first, last, nxt, prv)
        _refresh(a, first, nxt, route_of, pos, pre, fly, count, last, start_node, end_node, dist)
        tail = _push(prv[v], queue, queued, tail)
        tail = _push(nxt[v], queue, queued, tail)
        tail = _push(v, queue, queued, tail)

    # ---------------------------------------------------------------- local search
    moves = 0
    while head < tail and moves < 50 * n:
        u = queue[head % queue.shape[0]]
        head += 1
        queued[u] = False
        if free[u] or route_of[u] < 0:
            continue
        a = route_of[u]
        p, q = prv[u], nxt[u]
        pu = p if p >= 0 else start_node[a]
        qu = q if q >= 0 else end_node[a]
        cost_a = _price(fly[a], count[a], same[a], drive[a], budget[a], rules, penalty)
        gain_u = dist[pu, u] + dist[u, qu] - dist[pu, qu]
        without_u = _price(fly[a] - gain_u, count[a] - 1, same[a], drive[a], budget[a], rules, penalty) - cost_a
        moved = -1  # the neighbour v of the move applied, if any
        if is_rnp[u] and without_u < -_EPS:
            # A flown RNP target that some sortie's UGV route passes: let that sortie cover it.
            for b in range(n_seg):
                if covers[b, u]:
                    _unlink(u, a, first, last, nxt, prv)
                    free[u] = True
                    route_of[u] = b
                    _refresh(a, first, nxt, route_of, pos, pre, fly, count, last, start_node, end_node, dist)
                    moved = u
                    break
        if moved < 0 and count[a] > 1:
            # 2-opt with the sortie's ends: reverse its visits up to u, or from u on.
            ends_kind, ends_delta = -1, -_EPS
            start_a, end_a, front, back = start_node[a], end_node[a], first[a], last[a]
            if u != front:
                da = dist[start_a, u] + dist[front, qu] - dist[start_a, front] - dist[u, qu]
                delta = _price(fly[a] + da, count[a], same[a], drive[a], budget[a], rules, penalty) - cost_a
                if delta < ends_delta:
                    ends_kind, ends_delta = 0, delta
            if u != back:
                da = dist[pu, back] + dist[u, end_a] - dist[pu, u] - dist[back, end_a]
                delta = _price(fly[a] + da, count[a], same[a], drive[a], budget[a], rules, penalty) - cost_a
                if delta < ends_delta:
                    ends_kind, ends_delta = 1, delta
            if ends_kind >= 0:
                if ends_kind == 0:
                    _reverse(a, front, u, first, last, nxt, prv)
                else:
                    _reverse(a, u, back, first, last, nxt, prv)
                _refresh(a, first, nxt, route_of, pos, pre, fly, count, last, start_node, end_node, dist)
                moved = u
                tail = _push(front, queue, queued, tail)
                tail = _push(back, queue, queued, tail)
        c = 0
        while moved < 0 and c < near:
            v = neighbours[u, c]
            c += 1
            if free[v] or route_of[v] < 0:
                continue
            b = route_of[v]
            xv, wv = prv[v], nxt[v]
            pv = xv if xv >= 0 else start_node[b]
            qv = wv if wv >= 0 else end_node[b]
            best, kind = -_EPS, -1
            if a != b:
                cost_b = _price(fly[b], count[b], same[b], drive[b], budget[b], rules, penalty)
                # Relocate u after v (kind 0) or before v (kind 1).
                for side in range(2):
                    y0 = v if side == 0 else pv
                    y1 = qv if side == 0 else v
                    ins = dist[y0, u] + dist[u, y1] - dist[y0, y1]
                    delta = without_u - cost_b + _price(fly[b] + ins, count[b] + 1, same[b], drive[b], budget[b], rules,
                                                        penalty)
                    if delta < best:
                        best, kind = delta, side
                # Swap u and v (kind 2).
                da = dist[pu, v] + dist[v, qu] - dist[pu, u] - dist[u, qu]
                db = dist[pv, u] + dist[u, qv] - dist[pv, v] - dist[v, qv]
                delta = (_price(fly[a] + da, count[a], same[a], drive[a], budget[a], rules, penalty) - cost_a
                         + _price(fly[b] + db, count[b], same[b], drive[b], budget[b], rules, penalty) - cost_b)
                if delta < best:
                    best, kind = delta, 2
                # 2-opt* (kind 3): u followed by v's successors, v by u's; each sortie keeps its ends.
                ea, eb = end_node[a], end_node[b]
                la, lb = last[a], last[b]
                fa = pre[u] + (dist[u, wv] + fly[b] - pre[wv] - dist[lb, eb] + dist[lb, ea] if wv >= 0
                               else dist[u, ea])
                fb = pre[v] + (dist[v, q] + fly[a] - pre[q] - dist[la, ea] + dist[la, eb] if q >= 0
                               else dist[v, eb])
                na = pos[u] + count[b] - pos[v]
                nb = pos[v] + count[a] - pos[u]
                delta = (_price(fa, na, same[a], drive[a], budget[a], rules, penalty)
                         - cost_a
                         + _price(fb, nb, same[b], drive[b], budget[b], rules, penalty)
                         - cost_b)
                if delta < best:
                    best, kind = delta, 3
                # Or-opt: u and its successor together after v, in order (kind 5) or reversed (kind 6).
                if q >= 0:
                    qq = nxt[q]
                    qq = qq if qq >= 0 else end_node[a]
                    fa = fly[a] - dist[pu, u] - dist[u, q] - dist[q, qq] + dist[pu, qq]
                    removal = _price(fa, count[a] - 2, same[a], drive[a], budget[a], rules, penalty) - cost_a
                    for turn in range(2):
                        head_, tail_ = (u, q) if turn == 0 else (q, u)
                        ins = dist[v, head_] + dist[u, q] + dist[tail_, qv] - dist[v, qv]
                        delta = removal - cost_b + _price(fly[b] + ins, count[b] + 2, same[b], drive[b], budget[b],
                                                          rules, penalty)
                        if delta < best:
                            best, kind = delta, 5 + turn
            else:
                # Within one sortie: relocate u after / before v, swap them, or reverse between them.
                for side in range(2):
                    if (side == 0 and v == p) or (side == 1 and v == q):
                        continue  # u is there already
                    y0 = v if side == 0 else pv
                    y1 = qv if side == 0 else v
                    ins = dist[y0, u] + dist[u, y1] - dist[y0, y1]
                    delta = _price(fly[a] - gain_u + ins, count[a], same[a], drive[a], budget[a], rules,
                                   penalty) - cost_a
                    if delta < best:
                        best, kind = delta, side
                if q != v and p != v:
                    da = (dist[pu, v] + dist[v, qu] + dist[pv, u] + dist[u, qv]
                          - dist[pu, u] - dist[u, qu] - dist[pv, v] - dist[v, qv])
                    delta = _price(fly[a] + da, count[a], same[a], drive[a], budget[a], rules, penalty) - cost_a
                    if delta < best:
                        best, kind = delta, 2
                # 2-opt (kind 4): reverse what lies strictly after the earlier of u, v up to the later one.
                lo, hi = (u, v) if pos[u] < pos[v] else (v, u)
                lo_next = nxt[lo]
                if lo_next != hi:
                    hi_next = nxt[hi]
                    h1 = hi_next if hi_next >= 0 else end_node[a]
                    da = dist[lo, hi] + dist[lo_next, h1] - dist[lo, lo_next] - dist[hi, h1]
                    delta = _price(fly[a] + da, count[a], same[a], drive[a], budget[a], rules, penalty) - cost_a
                    if delta < best:
                        best, kind = delta, 4
            if kind < 0:
                continue
            moved = v
            if kind == 0 or kind == 1:
                _unlink(u, a, first, last, nxt, prv)
                _link_after(u, v if kind == 0 else prv[v], b, first, last, nxt, prv)
            elif kind == 2:
                # Each goes where the other was (never adjacent here).
                anchor_u, anchor_v = prv[u], prv[v]
                _unlink(u, a, first, last, nxt, prv)
                _unlink(v, b, first, last, nxt, prv)
                _link_after(v, anchor_u, a, first, last, nxt, prv)
                _link_after(u, anchor_v, b, first, last, nxt, prv)
            elif kind == 5 or kind == 6:
                partner = nxt[u]
                _unlink(u, a, first, last, nxt, prv)
                _unlink(partner, a, first, last, nxt, prv)
                if kind == 5:
                    _link_after(u, v, b, first, last, nxt, prv)
                    _link_after(partner, u, b, first, last, nxt, prv)
                else:
                    _link_after(partner, v, b, first, last, nxt, prv)
                    _link_after(u, partner, b, first, last, nxt, prv)
            elif kind == 3:
                # Cut both chains after u and v and join the tails crosswise.
                tail_a, tail_b = nxt[u], nxt[v]
                nxt[u] = tail_b
                if tail_b >= 0:
                    prv[tail_b] = u
                nxt[v] = tail_a
                if tail_a >= 0:
                    prv[tail_a] = v
            else:
                lo, hi = (u, v) if pos[u] < pos[v] else (v, u)
                _reverse(a, nxt[lo], hi, first, last, nxt, prv)
            _refresh(a, first, nxt, route_of, pos, pre, fly, count, last, start_node, end_node, dist)
            if b != a:
                _refresh(b, first, nxt, route_of, pos, pre, fly, count, last, start_node, end_node, dist)
            # Look again at the targets around the change.
            tail = _push(xv, queue, queued, tail)
            tail = _push(wv, queue, queued, tail)
            tail = _push(v, queue, queued, tail)
        if moved >= 0:
            moves += 1
            tail = _push(p, queue, queued, tail)
            tail = _push(q, queue, queued, tail)
            if not free[u]:
                tail = _push(u, queue, queued, tail)
                tail = _push(prv[u], queue, queued, tail)
                tail = _push(nxt[u], queue, queued, tail)

    # ---------------------------------------------------------------- flatten
    result = np.empty(n, dtype=np.int64)
    k = 0
    for a in range(n_seg):
        for t in range(n):
            if free[t] and route_of[t] == a:
                result[k] = t
                k += 1
        t = first[a]
        while t >= 0:
            result[k] = t
            k += 1
            t = nxt[t]
    return result

