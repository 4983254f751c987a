"""Pricing sorties by labelling: the most negative reduced costs without listing the column space.

A sortie column (:mod:`.columns`) is a UAV flight from RNP ``s`` over targets to RNP ``e``
paired with a Pareto UGV walk from ``s`` to ``e`` (:mod:`.walks`). Under the duals of the
master LP its reduced cost is ``cost(F, D) - prize - const[s, e]``, the prize summed over
the targets it covers (``prize[s, e, t]``, the duals of the cover rows and of the
cover-connectivity cuts, all nonnegative, see :mod:`.restricted`).

A label is a partial flight from ``s``: its last target, its flight time ``F``, the prize it
has collected for each possible end ``p[e]``, the RNP targets it flew over (``R``, so that
a walk past them earns nothing twice) and a *memory* of targets it may not visit again.
Labels grow by one target at a time, least ``F`` first, and are closed at every end with
every walk. Label ``a`` dominates label ``b`` at the same target when ``F_a <= F_b``,
``memory_a`` is a subset of ``memory_b`` and ``p_a[e] - prize(R_a - R_b) >= p_b[e]`` for
every end: every completion of ``b`` is a completion of ``a`` of no greater reduced cost
(cost is nondecreasing in ``F``; the correction is the most ``a`` can lose on walks past
the RNPs only it flew over).

The memory decides which columns are priced:

* *elementary*: every target visited (exact pricing over the sortie columns);
* *ng-route* (Baldacci, Mingozzi and Roberti 2011): the memory keeps only targets of the
  current target's neighbourhood, ``M' = (M & N_j) | {j}``. A flight may then revisit a
  target outside the neighbourhoods it passed, and such a column counts that target's
  prize once per visit: a column with a coefficient 2 in a cover row. These are extra
  columns of a relaxed master, whose LP optimum is therefore no larger: a valid bound.

*Subset-row cuts* (:mod:`.subset_rows`) price as penalties: a column pays ``penalty[c]``
per two visits to cut ``c``'s AOIs. A label keeps one parity bit per cut and pays when a
visit makes it even; ``p`` is net of what it paid. On a common completion that visits
cut ``c`` ``k`` more times, ``a`` pays ``floor((par_a + k) / 2)`` and ``b``
``floor((par_b + k) / 2)``: at most one penalty more, and only where ``a`` is odd and
``b`` even. So in pricing ``a`` dominates ``b`` when ``p_a``, less those penalties, still
beats ``p_b`` (Jepsen et al. 2008). In listing, ``a`` may dominate ``b`` by cover only
where the targets it visited and ``b`` did not are in no cut: both then visited each
cut alike and pay alike on every completion.

Labels are pruned by a completion bound: every completion from target ``j`` with ``r``
seconds of flight left earns at most what a relaxed program over (target, flight time on a
grid) gives (:func:`_completion_bound`), so a label whose bound exceeds the threshold has no
column below it.

*Listing* (:meth:`FlightLabelling.price` with ``listing=True``) lists every real
column (elementary flight) of reduced cost at most a threshold instead: dominance is then
by cover, ``F_a <= F_b`` and ``visited_a`` a superset of ``visited_b`` (the column of ``a``
covers more for no more time, so it can replace ``b``'s in any plan, and its reduced cost
is no larger since the duals are nonnegative).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from coroute.jit import njit
from coroute.model import Instance
from coroute.tables import (
    SortieRule,
    energy_limit_jit,
    recharge_time_jit,
    sortie_duration_jit,
    sortie_energy_jit,
    sortie_time,
)

from .columns import TargetBits, TooLarge
from .walks import ParetoWalks

#: A completion-bound grid finer than this many steps per flight is not built (no bound then).
MAX_GRID_STEPS = 20_000
#: Default grid step of the completion bound (seconds of flight); smaller when targets are closer.
GRID_S = 4.0
#: Slack on comparisons of flight times and prizes (seconds).
EPS = 1e-9
#: Work (labels taken from the heap, extensions tried, dominance comparisons) one compiled
#: call does before :meth:`FlightLabelling.price` checks its deadline: some tens of
#: milliseconds, where one pair can label for minutes and, with long dominance lists, a
#: few thousand labels can take a minute.
WORK_PER_CHUNK = 5_000_000


@njit
def _heap_push(heap, size, key, item):
    heap[size] = item
    i = size
    while i > 0:
        parent = (i - 1) >> 1
        if key[heap[parent]] <= key[heap[i]]:
            break
        heap[parent], heap[i] = heap[i], heap[parent]
        i = parent
    return size + 1


@njit
def _heap_pop(heap, size, key):
    top = heap[0]
    size -= 1
    heap[0] = heap[size]
    i = 0
    while True:
        left = 2 * i + 1
        if left >= size:
            break
        child = left
        if left + 1 < size and key[heap[left + 1]] < key[heap[left]]:
            child = left + 1
        if key[heap[i]] <= key[heap[child]]:
            break
        heap[i], heap[child] = heap[child], heap[i]
        i = child
    return top, size


@njit
def _completion_bound(dist, to_end, pmax, remembers, k1, grid, steps):
    """``bound[j, k]``: least ``k1 * length - prize`` of any completion from target ``j`` to the end.

    (Called with two slopes ``k1``, see :class:`FlightLabelling`.)

    Over every path from ``j`` through targets to the end that never returns to the target
    it just left when the labels could not either (no ``j -> m -> j`` where
    ``remembers[m, j]``: ``j`` is in ``m``'s ng-neighbourhood; longer cycles are allowed) and whose legs' lengths,
    rounded down to the grid, sum to at most ``k`` steps: ``k1`` times its length less the
    largest prize (over the starts) of each target it passes. A real completion with ``r``
    seconds of flight left has at most ``floor(r / grid)`` steps and no such 2-cycle, so
    ``bound[j, floor(r / grid)]`` is at most its contribution to the reduced cost (the
    walk's part is added by the caller). Every leg between two targets is at least one
    step (the grid is no coarser than the closest pair), so the program recurses on ``k``.

    Without the 2-cycle rule the program could bounce between two close targets of large
    prize and collect them again and again, which makes the bound useless; it keeps, per
    ``(j, k)``, the best completion and the best one whose first step differs from it
    (Christofides, Mingozzi and Toth 1981).
    """
    n_t = dist.shape[0]
    best = np.full((n_t, steps + 1), np.inf)
    first = np.full((n_t, steps + 1), -1, dtype=np.int64)  # best's first target (-1: straight to the end)
    second = np.full((n_t, steps + 1), np.inf)  # best whose first target differs from best's
    leg = np.empty((n_t, n_t), dtype=np.int64)
    for j in range(n_t):
        for m in range(n_t):
            leg[j, m] = int(dist[j, m] / grid)
    for k in range(steps + 1):
        for j in range(n_t):
            b1, f1, b2 = np.inf, -2, np.inf
            if int(to_end[j] / grid) <= k:
                b1, f1 = k1 * to_end[j], -1
            for m in range(n_t):
                if m == j or leg[j, m] > k:
                    continue
                r = k - leg[j, m]
                rest = second[m, r] if first[m, r] == j and remembers[m, j] else best[m, r]
                v = k1 * dist[j, m] - pmax[m] + rest
                if v < b1:
                    if f1 != m:
                        b2 = b1
                    b1, f1 = v, m
                elif v < b2 and m != f1:
                    b2 = v
            best[j, k] = b1
            first[j, k] = f1
            second[j, k] = b2
    return best


@njit
def _prize_of_compact(mask, prize, compact_bit):
    total = 0.0
    k = 0
    while mask:
        if mask & 1:
            total += prize[compact_bit[k]]
        mask >>= 1
        k += 1
    return total


@njit
def _subset(a, b):
    """Whether the multi-word mask ``a`` is a subset of ``b``."""
    for w in range(a.shape[0]):
        if a[w] & ~b[w]:
            return False
    return True


@njit
def _extra_outside(a, b, mask):
    """Whether the bits of ``a`` that ``b`` lacks all lie outside ``mask`` (multi-word masks)."""
    for w in range(a.shape[0]):
        if a[w] & ~b[w] & mask[w]:
            return False
    return True


@njit
def _sr_loss(a, b, penalty):
    """What label ``a`` may still pay that ``b`` will not: the penalties of the cuts odd in ``a`` and even in ``b``."""
    total = 0.0
    for w in range(a.shape[0]):
        odd = a[w] & ~b[w]
        k = 0
        while odd:
            if odd & np.uint64(1):
                total += penalty[64 * w + k]
            odd >>= np.uint64(1)
            k += 1
    return total


@njit
def _label_pair(dist, succ, to_end, fmax, prize, base, start_bit, idle, end_compact, end_prize,
                rnp_compact, compact_bit, neighbours, memorable, enumerate_mode,
                walk_drive, walk_cover, walk_prize, env_pref, env_suf,
                rule, k1, c2, fixed, bound, bound_wait, shift, grid, steps, threshold, sr_of, sr_penalty, sr_mask,
                lab_node, lab_f, lab_mem, lab_r, lab_parent, lab_p, lab_alive, lab_next, heap,
                out_label, out_walk, out_rc, lab_sr, head, state, max_work):
    """Label every flight of one (start, end); record each (label, walk) of reduced cost <= threshold.

    ``dist[j, m]`` is the flight time between targets, row ``n_t`` the start's;
    ``to_end[j]`` to the end (row ``n_t`` too); ``succ[j]`` the targets a label at ``j``
    may extend to (-1 pads). A column's reduced cost is ``cost - flight prize - walk prize
    - base``. Returns ``(labels, found, complete)``: labels created, columns found (one
    past the output buffers' size when they overflow: the search stops there, the buffers
    holding the first ones) and whether the search ran to the end (not when a buffer, of
    labels or of columns, was full: then it is not exhaustive).

    The search runs in chunks of about ``max_work`` units (one per label taken from the
    heap, per extension tried and per dominance comparison; a chunk ends between two
    labels), so that the caller can check its deadline between them (a compiled loop
    cannot read the clock): ``state`` (int64 ``[heap size, labels, found, complete, finished]``; zeros:
    a fresh pair) and ``head`` (each target's newest label) carry the search from one call
    to the next, and ``state[4]`` is 1 once the pair is done. The chunks change nothing
    in what is found.

    ``sr_of[j]`` lists the subset-row cuts that hold target ``j`` (-1 pads) and
    ``sr_penalty[c]`` (``>= 0``) what a flight pays for each second visit to cut ``c``'s
    targets; a label keeps each cut's parity in ``lab_sr``; ``sr_mask`` holds the targets
    of those cuts.

    ``rule`` is the instance's :class:`~coroute.tables.SortieRule`; ``k1``, ``c2`` and
    ``fixed`` its slopes (see :class:`FlightLabelling`), used only for bounds: ``bound`` and
    ``bound_wait`` are :func:`_completion_bound` with slopes ``k1`` and ``k1 - c2``, ``shift``
    the least walk term at the longest flight.
    """
    n_t = dist.shape[1]
    words = lab_mem.shape[1]
    cap = lab_f.shape[0]
    out_cap = out_rc.shape[0]
    n_w = walk_drive.shape[0]
    budget = energy_limit_jit(rule, False)
    if state[1] == 0:  # a fresh pair: only the root, at the start with nothing flown
        head[:] = -1
        lab_node[0] = n_t
        lab_f[0] = 0.0
        lab_mem[0, :] = 0
        lab_sr[0, :] = 0
        lab_r[0] = 0
        lab_parent[0] = -1
        lab_p[0] = 0.0
        lab_alive[0] = True
        n_lab = 1
        size = _heap_push(heap, 0, lab_f, 0)
        found = 0
        complete = True
    else:
        size, n_lab, found, complete = state[0], state[1], state[2], state[3] == 1
    new_mem = np.empty(words, dtype=np.uint64)
    has_sr = sr_of.shape[1] > 0 and sr_of[:, 0].max() >= 0
    new_sr = np.zeros(lab_sr.shape[1], dtype=np.uint64)
    work = 0
    while size > 0:
        if work >= max_work:  # back to the caller, which may go on
            state[0], state[1], state[2], state[3], state[4] = size, n_lab, found, int(complete), 0
            return n_lab, found, complete
        work += 1
        i, size = _heap_pop(heap, size, lab_f)
        if not lab_alive[i]:
            continue
        node = lab_node[i]
        f = lab_f[i]
        r_mask = lab_r[i]
        p = lab_p[i]
        # ---- close at the end, with every walk
        fe = f + to_end[node]
        if n_w > 0 and sortie_energy_jit(rule, fe, 0.0) <= budget:
            # Lower envelope over the walks (full prizes): the ones driven within fe, then the longer.
            lo, hi = 0, n_w
            while lo < hi:
                mid = (lo + hi) >> 1
                if walk_drive[mid] <= fe:
                    lo = mid + 1
                else:
                    hi = mid
            best = np.inf
            if lo > 0:
                best = -env_pref[lo - 1]
            if lo < n_w:
                v = env_suf[lo] - c2 * fe
                if v < best:
                    best = v
            if k1 * fe + fixed + best - p - base <= threshold:
                corr = 0.0
                if end_compact >= 0 and (r_mask >> end_compact) & 1:
                    corr = end_prize  # the flight already earned the end's prize
                for w in range(n_w):
                    if idle and node == n_t and walk_cover[w] == 0:
                        continue  # the idle loop: nothing flown, nothing driven
                    energy = sortie_energy_jit(rule, fe, walk_drive[w])
                    if energy > budget:
                        continue
                    cost = sortie_duration_jit(fe, walk_drive[w]) + recharge_time_jit(rule, energy, False)
                    extra = walk_cover[w] & ~r_mask
                    gain = walk_prize[w] if extra == walk_cover[w] else _prize_of_compact(extra, prize, compact_bit)
                    rc = cost - p - gain - base + corr
                    if rc <= threshold:
                        if found < out_cap:
                            out_label[found] = i
                            out_walk[found] = w
                            out_rc[found] = rc
                        found += 1
                        if found > out_cap:  # the buffer is full: the caller cannot be exhaustive
                            state[0], state[1], state[2], state[3], state[4] = size, n_lab, found, 0, 1
                            return n_lab, found, False
        # ---- extend by one target
        for jj in range(succ.shape[1]):
            j = succ[node, jj]
            if j < 0 or j == start_bit:
                continue
            work += 1
            word, bit = j >> 6, np.uint64(1) << np.uint64(j & 63)
            if lab_mem[i, word] & bit:
                continue
            fj = f + dist[node, j]
            if fj + to_end[j] > fmax:
                continue
            pj = p + prize[j]
            if has_sr:  # each second visit to a cut's targets pays its penalty
                new_sr[:] = lab_sr[i]
                for cc in range(sr_of.shape[1]):
                    c = sr_of[j, cc]
                    if c < 0:
                        break
                    sw, sb = c >> 6, np.uint64(1) << np.uint64(c & 63)
                    if new_sr[sw] & sb:
                        pj -= sr_penalty[c]
                        new_sr[sw] &= ~sb
                    else:
                        new_sr[sw] |= sb
            if steps >= 0:
                k = int((fmax - fj) / grid)
                if k > steps:
                    k = steps
                # Every column through this label costs at least fixed + k1 F_tot and, with walk w,
                # at least fixed + (k1 - c2) F_tot + c2 D_w (model.md's rule, linear in F and the wait).
                x = k1 * fj - pj + bound[j, k]
                if x + shift > threshold:
                    continue
                y = (k1 - c2) * fj - pj + bound_wait[j, k]
                if n_w > 0 and c2 > 0.0:
                    # min over walks of max(x + alpha_w, y + beta_w), beta_w - alpha_w = c2 D_w:
                    # walks with c2 D_w >= x - y give y + beta_w, the others x + alpha_w.
                    cut = (x - y) / c2
                    lo, hi = 0, n_w
                    while lo < hi:
                        mid = (lo + hi) >> 1
                        if walk_drive[mid] < cut:
                            lo = mid + 1
                        else:
                            hi = mid
                    best = np.inf
                    if lo < n_w:
                        best = y + env_suf[lo]
                    if lo > 0:
                        v = x - env_pref[lo - 1]
                        if v < best:
                            best = v
                    if best + fixed - base > threshold:
                        continue
            for w_ in range(words):
                new_mem[w_] = lab_mem[i, w_] & neighbours[j, w_]
            new_mem[word] |= bit & memorable[word]
            new_r = r_mask
            if rnp_compact[j] >= 0:
                new_r |= np.int64(1) << rnp_compact[j]
            # ---- dominance at j
            dominated = False
            q = head[j]
            while q >= 0:
                work += 1
                if lab_alive[q]:
                    fq = lab_f[q]
                    if fq <= fj + EPS:  # does q dominate the new label?
                        if enumerate_mode:
                            ok = _subset(new_mem, lab_mem[q])
                            if ok and has_sr:
                                ok = _extra_outside(lab_mem[q], new_mem, sr_mask)
                        else:
                            ok = _subset(lab_mem[q], new_mem)
                            if ok:
                                only_q = lab_r[q] & ~new_r
                                loss = _prize_of_compact(only_q, prize, compact_bit) if only_q else 0.0
                                if has_sr:
                                    loss += _sr_loss(lab_sr[q], new_sr, sr_penalty)
                                ok = lab_p[q] - loss >= pj - EPS
                        if ok:
                            dominated = True
                            break
                    if fj <= fq + EPS:  # does the new label dominate q?
                        if enumerate_mode:
                            ok = _subset(lab_mem[q], new_mem)
                            if ok and has_sr:
                                ok = _extra_outside(new_mem, lab_mem[q], sr_mask)
                        else:
                            ok = _subset(new_mem, lab_mem[q])
                            if ok:
                                only_new = new_r & ~lab_r[q]
                                loss = _prize_of_compact(only_new, prize, compact_bit) if only_new else 0.0
                                if has_sr:
                                    loss += _sr_loss(new_sr, lab_sr[q], sr_penalty)
                                ok = pj - loss >= lab_p[q] - EPS
                        if ok:
                            lab_alive[q] = False
                q = lab_next[q]
            if dominated:
                continue
            if n_lab >= cap:
                complete = False
                continue
            lab_node[n_lab] = j
            lab_f[n_lab] = fj
            lab_mem[n_lab, :] = new_mem
            if has_sr:
                lab_sr[n_lab, :] = new_sr
            lab_r[n_lab] = new_r
            lab_parent[n_lab] = i
            lab_p[n_lab] = pj
            lab_alive[n_lab] = True
            lab_next[n_lab] = head[j]
            head[j] = n_lab
            size = _heap_push(heap, size, lab_f, n_lab)
            n_lab += 1
    state[0], state[1], state[2], state[3], state[4] = size, n_lab, found, int(complete), 1
    return n_lab, found, complete


@dataclass(frozen=True)
class Found:
    """Sortie columns found by labelling (one entry each; node indices of the instance).

    ``flight[k]`` is the flight's targets as bits of the instance's :class:`~.columns.TargetBits`,
    in order (an ng-route flight may repeat one); ``walk[k]`` the UGV's waypoints (RNP node
    indices, ends excluded); ``walk_cover[k]`` the RNP targets the walk passes, as target
    bits; ``cost`` and ``reduced_cost`` in seconds.
    """

    start: np.ndarray
    end: np.ndarray
    flight: tuple[tuple[int, ...], ...]
    walk: tuple[tuple[int, ...], ...]
    walk_cover: tuple[tuple[int, ...], ...]
    cost: np.ndarray
    reduced_cost: np.ndarray

    def __len__(self) -> int:
        return len(self.cost)

    def coverage(self, k: int) -> dict[int, int]:
        """Target bit -> how often column ``k`` covers it (ends included; 1 for real columns)."""
        out: dict[int, int] = {}
        for b in self.flight[k]:
            out[b] = out.get(b, 0) + 1
        for b in self.walk_cover[k]:
            if b not in out:
                out[b] = 1
        return out

    def elementary(self, k: int) -> bool:
        """True when column ``k``'s flight visits no target twice (a real sortie column)."""
        return len(set(self.flight[k])) == len(self.flight[k])

    def take(self, idx) -> Found:
        idx = np.asarray(idx, dtype=np.int64)
        return Found(self.start[idx], self.end[idx], tuple(self.flight[i] for i in idx),
                     tuple(self.walk[i] for i in idx), tuple(self.walk_cover[i] for i in idx),
                     self.cost[idx], self.reduced_cost[idx])

    @classmethod
    def concat(cls, parts) -> Found:
        parts = [p for p in parts if len(p)]
        if not parts:
            return cls(np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), (), (), (), np.zeros(0), np.zeros(0))
        return cls(np.concatenate([p.start for p in parts]), np.concatenate([p.end for p in parts]),
                   sum((p.flight for p in parts), ()), sum((p.walk for p in parts), ()),
                   sum((p.walk_cover for p in parts), ()), np.concatenate([p.cost for p in parts]),
                   np.concatenate([p.reduced_cost for p in parts]))


@dataclass
class PricingStats:
    """What one pricing call did: pairs labelled, labels created, columns found, whether it was exhaustive."""

    pairs: int = 0
    labels: int = 0
    found: int = 0
    complete: bool = True


class FlightLabelling:
    """The labelling pricer of one mission with a full battery at the start.

    Parameters
    ----------
    instance
        The mission (``wait_power_w <= power_w``).
    walks
        Its Pareto UGV walks (built when None).
    ng_size
        Targets in each ng-route neighbourhood (the target itself and its nearest
        others by flight time); ``None``: elementary flights.
    label_cap
        Labels allowed per (start, end) and call (beyond, the call is not exhaustive).
    """

    def __init__(self, instance: Instance, walks: ParetoWalks | None = None, *, ng_size: int | None = 8,
                 label_cap: int = 2_000_000):
        uav = instance.uav
        rule = SortieRule.of(instance)
        if rule.first_usable_j < rule.usable_j or rule.first_deficit_j > 0:
            raise TooLarge("a partly charged start (the labelling prices full-battery sorties only)")
        self.instance = instance
        self.bits = bits = TargetBits.of(instance)
        self.walks = walks = walks or ParetoWalks(instance)
        self.rnps = rnps = walks.rnps
        self.g = g = len(rnps)
        self.n_bits = n_t = len(bits.node_of)
        self.words = max(1, -(-n_t // 64))
        self.label_cap = int(label_cap)
        fly = instance.fly_m / uav.speed_mps
        nodes = list(bits.node_of)
        self.rule = rule
        self.fmax = rule.limit_j / rule.power_w  # the longest flight: no wait
        # A sortie's time is linear in its flight F and its wait max(0, D - F) (model.md):
        # fixed + k1 F + c2 max(0, D - F). The slopes, from the rule itself:
        self.fixed = sortie_time(rule, 0.0, 0.0)
        self.k1 = sortie_time(rule, 1.0, 0.0) - self.fixed
        self.c2 = sortie_time(rule, 0.0, 1.0) - self.fixed
        # Flight times between targets; per start, the same with the start's row appended.
        self._tt = np.ascontiguousarray(fly[np.ix_(nodes, nodes)])
        self._dist = [np.ascontiguousarray(np.vstack([self._tt, fly[s, nodes][None, :]])) for s in rnps]
        # _to_end[b][a]: flight time from each target (and, last, from start a) to end b.
        self._to_end = [[np.ascontiguousarray(np.append(fly[nodes, e], fly[s, e])) for s in rnps] for e in rnps]
        # RNP targets: their compact position in walk masks (walks.targets) and back.
        if len(walks.targets) > 62:
            raise TooLarge(f"{len(walks.targets)} RNP targets, more than the 62 a walk mask holds")
        compact_of = {r: k for k, r in enumerate(walks.targets)}
        self.rnp_compact = np.array([compact_of.get(t, -1) for t in nodes], dtype=np.int64)
        rnp_set = set(instance.rnp_indices)
        self.aoi_bits = [b for b, t in enumerate(nodes) if t not in rnp_set]  # the targets off the road
        self.compact_bit = np.array([bits.bit_of[r] for r in walks.targets], dtype=np.int64)
        self.end_compact = np.array([compact_of.get(e, -1) for e in rnps], dtype=np.int64)
        self.start_bit = np.array([bits.bit_of[s] for s in rnps], dtype=np.int64)
        self.set_ng(ng_size)
        # Walks per pair of ends, sorted by drive; their covers as 0/1 rows over walks.targets.
        self._walk_order = [[np.argsort(walks.of[a][b].drive_s, kind="stable") for b in range(g)] for a in range(g)]
        self._walk_drive = [[walks.of[a][b].drive_s[o] for b, o in enumerate(row)] for a, row in
                            enumerate(self._walk_order)]
        self._walk_cover = [[walks.of[a][b].cover[o].astype(np.int64) for b, o in enumerate(row)] for a, row in
                            enumerate(self._walk_order)]
        n_c = len(walks.targets)
        self._walk_bits = [[((c[:, None] >> np.arange(n_c)[None, :]) & 1).astype(float) for c in row]
                           for row in self._walk_cover]
        pairs = self._tt[~np.eye(n_t, dtype=bool)] if n_t > 1 else np.array([GRID_S])
        self.closest = float(pairs.min()) if len(pairs) else GRID_S
        self.set_grid(GRID_S)
        self._succ: dict = {}
        self._buffers = None
        self._sr = None

    # ------------------------------------------------------------------ settings
    def set_grid(self, grid_s: float) -> None:
        """Use a completion-bound grid of ``grid_s`` seconds (no coarser than the closest two targets)."""
        self.grid = min(float(grid_s), self.closest)
        fits = self.grid > 0 and self.fmax / self.grid <= MAX_GRID_STEPS
        self.steps = int(self.fmax / self.grid) if fits and self.n_bits else -1

    def set_ng(self, ng_size: int | None) -> None:
        """Use ng-route neighbourhoods of ``ng_size`` targets (``None``: elementary flights)."""
        n_t, words = self.n_bits, self.words
        self.ng_size = ng_size
        self.neighbours = np.zeros((n_t, words), dtype=np.uint64)
        for j in range(n_t):
            near = range(n_t) if ng_size is None else np.argsort(self._tt[j], kind="stable")[:ng_size]
            for m in list(near) + [j]:
                self.neighbours[j, m >> 6] |= np.uint64(1) << np.uint64(m & 63)
        self.memorable = np.full(words, np.uint64(0xFFFFFFFFFFFFFFFF), dtype=np.uint64)
        bits = (self.neighbours[:, np.arange(n_t) >> 6] >> (np.arange(n_t) & 63).astype(np.uint64)) & np.uint64(1)
        self._remembers = np.ascontiguousarray(bits.astype(np.bool_))

    def successors(self, sparse: int | None) -> np.ndarray:
        """``succ[j]``: the targets a label at target ``j`` extends to: all, or its ``sparse`` nearest.

        Row ``n_bits`` is the start's: every target. ``-1`` pads.
        """
        if sparse not in self._succ:
            n_t = self.n_bits
            width = n_t if sparse is None else min(n_t, int(sparse))
            succ = np.full((n_t + 1, max(1, n_t)), -1, dtype=np.int64)
            for j in range(n_t):
                order = np.argsort(self._tt[j], kind="stable")
                order = order[order != j][:width]
                succ[j, :len(order)] = order
            succ[n_t, :n_t] = np.arange(n_t)
            self._succ[sparse] = succ
        return self._succ[sparse]

    def _allocate(self, cap: int, out_cap: int):
        """Label and output buffers (kept between calls), as views of exactly ``cap`` and ``out_cap`` entries."""
        have = self._buffers
        if have is None or len(have[1]) < cap or len(have[-1]) < out_cap:
            cap_all = max(cap, 0 if have is None else len(have[1]))
            out_all = max(out_cap, 0 if have is None else len(have[-1]))
            self._buffers = have = (
                np.empty(cap_all, dtype=np.int64), np.empty(cap_all), np.empty((cap_all, self.words), dtype=np.uint64),
                np.empty(cap_all, dtype=np.int64), np.empty(cap_all, dtype=np.int64), np.empty(cap_all),
                np.empty(cap_all, dtype=np.bool_), np.empty(cap_all, dtype=np.int64), np.empty(cap_all, dtype=np.int64),
                np.empty(out_all, dtype=np.int64), np.empty(out_all, dtype=np.int64), np.empty(out_all))
        return tuple(b[:cap] for b in have[:9]) + tuple(b[:out_cap] for b in have[9:])

    # ------------------------------------------------------------------ pricing
    def pairs(self):
        """The (start, end) positions that have at least one walk."""
        return [(a, b) for a in range(self.g) for b in range(self.g) if len(self._walk_drive[a][b])]

    def price(self, prize: np.ndarray, const: np.ndarray, threshold: float, *, listing: bool = False,
              per_pair: int | None = None, cap: int = 200_000, pairs=None, sparse: int | None = None,
              label_cap: int | None = None, enough: int | None = None, deadline: float | None = None,
              stats: PricingStats | None = None, subset_rows=None) -> tuple[Found, bool]:
        """Every column of reduced cost ``<= threshold`` (the best ``per_pair`` per pair of ends).

        Parameters
        ----------
        prize
            ``prize[a, b, t]`` (nonnegative): what covering target bit ``t`` earns a
            sortie from ``rnps[a]`` to ``rnps[b]``.
        const
            ``const[a, b]``: what such a sortie earns whatever it covers.
        threshold
            The largest reduced cost kept (seconds).
        listing
            List real columns (elementary flights, dominance by cover) instead of pricing.
        per_pair
            Keep only this many of least reduced cost per (start, end); ``None`` keeps all.
        cap
            Columns kept per pair at most, and in all; beyond, the call is not exhaustive.
        pairs
            The (start, end) positions to label (default :meth:`pairs`).
        sparse
            A heuristic: extend labels only to each target's ``sparse`` nearest targets
            (the call is then not exhaustive).
        label_cap
            Labels per pair (default the instance's); hitting it makes the call not
            exhaustive.
        enough
            Stop after the pair that brings the columns found to this many (the call is
            then not exhaustive unless it had labelled every pair).
        deadline
            A ``time.perf_counter()`` value: the labelling stops soon after it, within a
            pair if need be, keeping what it found (not exhaustive).
        stats
            Filled with what the call did.
        subset_rows
            ``(cuts, penalty)``: subset-row cuts as target-bit triples (an int array of shape
            ``(k, 3)``) and, per cut, what a column pays per second visit to its targets
            (``>= 0``: minus the dual of its ``<= 1`` row): a column's reduced cost gains
            ``penalty[c] * (visits to cut c's targets // 2)``.

        Returns
        -------
        (Found, exhaustive)
            ``exhaustive`` is True when every pair was labelled to the end and every column
            found was kept: then no column below the threshold is missing.
        """
        if prize.min(initial=0.0) < -1e-9:
            raise ValueError("labelling needs nonnegative prizes (duals of >= rows)")
        prize = np.maximum(prize, 0.0)
        sr_of, sr_penalty = self._subset_rows(subset_rows)
        sr_mask = np.zeros(self.words, dtype=np.uint64)
        for t in np.flatnonzero(sr_of[:, 0] >= 0):  # the targets of a cut of positive penalty
            sr_mask[t >> 6] |= np.uint64(1) << np.uint64(t & 63)
        labels = self.label_cap if label_cap is None else min(label_cap, self.label_cap)
        lab_sr = self._sr_buffer(labels, max(1, -(-len(sr_penalty) // 64)))
        stats = stats if stats is not None else PricingStats()
        bufs = self._allocate(labels, cap)
        succ = self.successors(sparse)
        neighbours = self.neighbours if not listing else np.full_like(self.neighbours, 0xFFFFFFFFFFFFFFFF)
        # remembers[m, j]: a label at m still holds j in its memory when it came from j.
        remembers = self._remembers if not listing else np.ones_like(self._remembers)
        exhaustive = sparse is None or sparse >= self.n_bits - 1
        pairs = self.pairs() if pairs is None else pairs
        # Per end: the completion bound over the largest prize any start gives each target.
        bounds = {}
        if self.steps >= 0:
            for b in sorted({b for _, b in pairs}):
                pmax = np.ascontiguousarray(prize[:, b, :].max(axis=0))
                to_end = self._to_end[b][0][:-1]
                bounds[b] = tuple(_completion_bound(self._tt, to_end, pmax, remembers, slope, self.grid, self.steps)
                                  for slope in (self.k1, self.k1 - self.c2))
        no_bound = np.zeros((max(1, self.n_bits), 1))
        head = np.empty(max(1, self.n_bits), dtype=np.int64)
        state = np.zeros(5, dtype=np.int64)
        parts, total, out_of_time = [], 0, False
        for done, (a, b) in enumerate(pairs):
            if (out_of_time or (deadline is not None and time.perf_counter() > deadline)
                    or (enough is not None and total >= enough)):
                exhaustive = exhaustive and done == len(pairs)
                break
            pr = np.ascontiguousarray(prize[a, b])
            drive, cover = self._walk_drive[a][b], self._walk_cover[a][b]
            walk_prize = self._walk_bits[a][b] @ pr[self.compact_bit] if len(self.compact_bit) else np.zeros(len(drive))
            env_pref = np.maximum.accumulate(walk_prize)
            env_suf = np.minimum.accumulate((self.c2 * drive - walk_prize)[::-1])[::-1].copy()
            sb, eb = int(self.start_bit[a]), int(self.start_bit[b])
            ends = (pr[sb] if sb >= 0 else 0.0) + (pr[eb] if eb >= 0 and b != a else 0.0)
            base = ends + float(const[a, b])
            shift = float((self.fixed + self.c2 * np.maximum(0.0, drive - self.fmax) - walk_prize).min()) - base
            ec = int(self.end_compact[b])
            state[:] = 0
            while True:
                n_lab, found, complete = _label_pair(
                    self._dist[a], succ, self._to_end[b][a], self.fmax, pr, base, sb, a == b, ec,
                    float(pr[eb]) if eb >= 0 else 0.0, self.rnp_compact, self.compact_bit, neighbours, self.memorable,
                    bool(listing), drive, cover, walk_prize, env_pref, env_suf,
                    self.rule, self.k1, self.c2, self.fixed, *bounds.get(b, (no_bound, no_bound)), shift, self.grid,
                    self.steps if b in bounds else -1, float(threshold), sr_of, sr_penalty, sr_mask, *bufs, lab_sr,
                    head, state, WORK_PER_CHUNK)
                if state[4]:
                    break
                if deadline is not None and time.perf_counter() > deadline:
                    complete, out_of_time = False, True  # cut short: what the pair found so far is kept
                    break
            stats.labels += int(n_lab)
            stats.found += int(found)
            stats.pairs += 1
            if not complete or found > cap:
                exhaustive = False
            n = min(found, cap)
            if not n:
                continue
            out_label, out_walk, out_rc = (x[:n].copy() for x in bufs[-3:])
            if per_pair is not None and n > per_pair:
                keep = np.sort(np.argsort(out_rc, kind="stable")[:per_pair])
                out_label, out_walk, out_rc = out_label[keep], out_walk[keep], out_rc[keep]
            parts.append(self._found(a, b, out_label, out_walk, out_rc, bufs))
            total += len(out_rc)
            if total > cap:
                exhaustive = False
                break
        stats.complete = stats.complete and exhaustive
        return Found.concat(parts), exhaustive

    def _subset_rows(self, subset_rows):
        """``sr_of[j]``: the cuts of positive penalty that hold target ``j`` (-1 pads); their penalties."""
        n_t = max(1, self.n_bits)
        if subset_rows is None:
            return np.full((n_t, 1), -1, dtype=np.int64), np.zeros(0)
        cuts, penalty = (np.asarray(x) for x in subset_rows)
        keep = np.flatnonzero(penalty > 0.0)
        holding: list[list[int]] = [[] for _ in range(n_t)]
        for c, k in enumerate(keep):
            for t in cuts[k]:
                holding[int(t)].append(c)
        sr_of = np.full((n_t, max(1, max(len(h) for h in holding))), -1, dtype=np.int64)
        for t, h in enumerate(holding):
            sr_of[t, :len(h)] = h
        return sr_of, np.ascontiguousarray(penalty[keep], dtype=float)

    def _sr_buffer(self, cap: int, words: int) -> np.ndarray:
        """Each label's parity per subset-row cut (kept between calls)."""
        have = self._sr
        if have is None or have.shape[0] < cap or have.shape[1] != words:
            have = self._sr = np.empty((max(cap, 0 if have is None else have.shape[0]), words), dtype=np.uint64)
        return have[:cap]

    def _found(self, a, b, labels, walks, rc, bufs) -> Found:
        lab_node, lab_f, _, _, lab_parent = bufs[:5]
        s, e = self.rnps[a], self.rnps[b]
        ws = self.walks.of[a][b]
        order = self._walk_order[a][b]
        to_end = self._to_end[b][a]
        flights, walk_list, walk_cover, costs = [], [], [], []
        for i, w in zip(labels.tolist(), walks.tolist(), strict=True):
            path = []
            k = i
            while lab_node[k] != self.n_bits:
                path.append(int(lab_node[k]))
                k = lab_parent[k]
            path.reverse()
            flights.append(tuple(path))
            orig = int(order[w])
            walk_list.append(ws.waypoints[orig])
            cov = int(ws.cover[orig])
            walk_cover.append(tuple(int(self.compact_bit[k]) for k in range(len(self.compact_bit)) if cov >> k & 1))
            f = lab_f[i] + to_end[lab_node[i]]
            costs.append(sortie_time(self.rule, float(f), float(ws.drive_s[orig])))
        n = len(flights)
        return Found(np.full(n, s, dtype=np.int64), np.full(n, e, dtype=np.int64), tuple(flights),
                     tuple(walk_list), tuple(walk_cover), np.array(costs, dtype=float), np.asarray(rc, dtype=float))
