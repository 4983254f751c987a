"""Sortie columns: every non-dominated way to fly one sortie, with its exact cost.

A sortie's cost and feasibility depend only on its start RNP ``s``, its end RNP ``e``,
the UAV's flight time ``F`` and the UGV's drive time ``D`` (``docs/model.md``)::

    cost(F, D) = max(F, D) + fixed_s + (P F + P_wait max(0, D - F)) / rate_w
    feasible   = P F + P_wait max(0, D - F) <= budget

Both are nondecreasing in ``F`` and in ``D`` when ``P_wait <= P`` (the solver refuses
other instances). So among the sorties from ``s`` to ``e`` that cover a given set of
targets, the cheapest flies the shortest UAV path over the targets it flies over and
drives the shortest UGV walk through the RNPs it drives past: two independent
travelling-salesman paths, the UAV's in straight lines and the UGV's in the road metric.
A *column* is ``(s, e, covered set)`` with the least cost over every split of the
covered RNPs between the two vehicles.

The UAV paths come from a label-setting dynamic program (Held-Karp over subsets with the
energy limit pruning every label that cannot reach any RNP within the usable energy);
the UGV walks from the same program over the RNP targets in the road metric. A column
is dropped when another column with the same ends covers a superset at no greater cost:
an optimal plan can always use the other one instead.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from coroute.model import Instance
from coroute.tables import Tables, energy_limit, flight_limit_s, sortie_times

#: Largest number of targets (bits of a ``uint64`` cover mask) the enumeration supports.
MAX_TARGETS = 63
#: Above this many targets the complete superset-dominance sweep (a ``2**T`` array per
#: pair of ends) is replaced by a one-target-more check.
FULL_DOMINANCE_TARGETS = 16


class OutOfTime(RuntimeError):
    """The enumeration passed its deadline."""


class TooLarge(RuntimeError):
    """The instance has more targets or labels than the enumeration supports."""


@dataclass(frozen=True)
class TargetBits:
    """The bit of each target in a cover mask.

    The start (where the vehicles are: the depot of a fresh mission) is covered from the
    outset, so it has no bit; neither have the targets already served. ``node_of[b]`` is the node
    index of bit ``b``; ``bit_of[node]`` is ``-1`` for nodes that are not targets.
    """

    node_of: tuple[int, ...]
    bit_of: tuple[int, ...]

    @classmethod
    def of(cls, instance: Instance) -> TargetBits:
        targets = tuple(t for t in instance.target_indices if t != instance.start_index)
        bit_of = [-1] * len(instance.nodes)
        for b, t in enumerate(targets):
            bit_of[t] = b
        return cls(targets, tuple(bit_of))

    @property
    def full(self) -> int:
        return (1 << len(self.node_of)) - 1

    def mask(self, nodes) -> int:
        out = 0
        for n in nodes:
            b = self.bit_of[n]
            if b >= 0:
                out |= 1 << b
        return out

    def nodes(self, mask: int) -> list[int]:
        return [self.node_of[b] for b in range(len(self.node_of)) if mask >> b & 1]


@dataclass(frozen=True)
class Columns:
    """The sortie columns of an instance (parallel arrays, one entry per column).

    ``start``/``end`` are node indices of RNPs, ``cover`` the mask of targets covered
    (start and end included), ``flown``/``driven`` the masks the UAV flies over and the
    UGV drives through as waypoints, ``cost`` the sortie's time contribution (seconds).
    ``first`` marks the columns enumerated for the first sortie of a partly charged start
    (from the start, within ``instance.initial_usable_j``, their cost including the
    refill of ``instance.initial_deficit_j`` by the first recharge); they exist only for
    such starts.
    """

    bits: TargetBits
    start: np.ndarray
    end: np.ndarray
    cover: np.ndarray
    flown: np.ndarray
    driven: np.ndarray
    cost: np.ndarray
    first: np.ndarray

    def __len__(self) -> int:
        return len(self.cost)


def sortie_cost(instance: Instance, fly_s, drive_s, first: bool = False):
    """Cost and energy of sorties with flight ``fly_s`` and drive ``drive_s`` (arrays; the rules of
    :mod:`coroute.tables`); ``first``: the plan's first sortie, whose recharge refills the start's deficit."""
    return sortie_times(Tables.of(instance).rule, fly_s, drive_s, first)


def has_bit(masks: np.ndarray, bit: int) -> np.ndarray:
    """Whether each cover mask holds target ``bit``.

    Masks are ``uint64`` (at most 64 targets) or rows of ``uint64`` words, bit ``b`` in word
    ``b // 64`` (:func:`mask_words`).
    """
    if masks.ndim == 1:
        return (masks >> np.uint64(bit)) & np.uint64(1) == 1
    return (masks[:, bit >> 6] >> np.uint64(bit & 63)) & np.uint64(1) == 1


def bits_matrix(masks: np.ndarray, n_bits: int) -> np.ndarray:
    """The cover masks as a dense boolean ``(len(masks), n_bits)`` matrix (see :func:`has_bit`)."""
    return np.stack([has_bit(masks, b) for b in range(n_bits)], axis=1).reshape(len(masks), n_bits)


def mask_words(masks, n_bits: int) -> np.ndarray:
    """Python-int cover masks as a ``uint64`` array: one word each up to 64 targets, else rows of words."""
    if n_bits <= 64:
        return np.array([int(m) for m in masks], dtype=np.uint64)
    words = -(-n_bits // 64)
    return np.array([[(int(m) >> (64 * w)) & 0xFFFFFFFFFFFFFFFF for w in range(words)] for m in masks],
                    dtype=np.uint64).reshape(-1, words)


def _check_deadline(deadline: float | None) -> None:
    if deadline is not None and time.perf_counter() > deadline:
        raise OutOfTime("column enumeration ran past the time limit")


def _paths(start: int, nodes: list[int], bits: list[int], metric, limit: float, slack, deadline, max_labels):
    """All labels ``(mask, last) -> least length`` of paths from ``start`` over ``nodes``.

    A label is kept only if its length plus ``slack[last]`` is within ``limit``.
    """
    level = {(0, start): 0.0}
    labels = dict(level)
    while level:
        _check_deadline(deadline)
        nxt: dict[tuple[int, int], float] = {}
        for count, ((mask, last), length) in enumerate(level.items()):
            if count % 4096 == 4095:  # a level can take many seconds on a large mission
                _check_deadline(deadline)
                if len(labels) + len(nxt) > max_labels:
                    raise TooLarge(f"more than {max_labels} path labels")
            row = metric[last]
            for node, bit in zip(nodes, bits, strict=True):
                if mask & bit:
                    continue
                new = length + row[node]
                if new + slack[node] > limit:
                    continue
                key = (mask | bit, node)
                if new < nxt.get(key, math.inf):
                    nxt[key] = new
        labels.update(nxt)
        level = nxt
        if len(labels) > max_labels:
            raise TooLarge(f"more than {max_labels} path labels")
    return labels


def _close(labels, ends: list[int], metric):
    """For each mask, the least length of a labelled path closed at each end: (masks, lengths[mask, end])."""
    keys = list(labels)
    masks = np.fromiter((k[0] for k in keys), dtype=np.uint64, count=len(keys))
    lasts = np.fromiter((k[1] for k in keys), dtype=np.int64, count=len(keys))
    length = np.fromiter(labels.values(), dtype=float, count=len(keys))
    closed = length[:, None] + metric[np.ix_(lasts, ends)] if len(ends) else np.zeros((len(keys), 0))
    unique, inverse = np.unique(masks, return_inverse=True)
    best = np.full((len(unique), len(ends)), np.inf)
    np.minimum.at(best, inverse, closed)
    return unique, best


def _superset_min_filter(cover: np.ndarray, cost: np.ndarray, n_bits: int) -> np.ndarray:
    """Indices of the columns no superset column beats (cost <= ; ties keep the larger cover)."""
    if n_bits <= FULL_DOMINANCE_TARGETS:
        table = np.full(1 << n_bits, np.inf)
        np.minimum.at(table, cover.astype(np.int64), cost)
        strict = np.full_like(table, np.inf)  # least cost over proper supersets, built below
        best_sup = table.copy()  # least cost over supersets (itself included)
        for b in range(n_bits):
            step = 1 << b
            view = best_sup.reshape(-1, 2 * step)
            np.minimum(view[:, :step], view[:, step:], out=view[:, :step])
        # Least cost over proper supersets: min over m | bit for bits not in m.
        idx = np.arange(1 << n_bits)
        for b in range(n_bits):
            without = (idx >> b & 1) == 0
            cand = best_sup[idx[without] | (1 << b)]
            strict[without] = np.minimum(strict[without], cand)
        c = cover.astype(np.int64)
        keep = cost < strict[c]
        # Among equal covers keep only the cheapest one.
        keep &= cost <= table[c]
        chosen = np.flatnonzero(keep)
        _, first = np.unique(c[chosen], return_index=True)
        return chosen[first]
    # Large target sets: dedupe covers, then drop a column if a cover with one more target is no dearer.
    order = np.lexsort((cost, cover))
    cover_s, cost_s = cover[order], cost[order]
    first = np.ones(len(order), dtype=bool)
    first[1:] = cover_s[1:] != cover_s[:-1]
    order, cover_s, cost_s = order[first], cover_s[first], cost_s[first]  # cover_s sorted, unique
    dominated = np.zeros(len(order), dtype=bool)
    for b in range(n_bits):
        bit = np.uint64(1 << b)
        lacking = (cover_s & bit) == 0
        wider = cover_s[lacking] | bit
        at = np.minimum(np.searchsorted(cover_s, wider), len(cover_s) - 1)
        found = cover_s[at] == wider
        dominated[np.flatnonzero(lacking)[found]] |= cost_s[at[found]] <= cost_s[lacking][found]
    return order[~dominated]


def _pareto(masks: np.ndarray, lengths: np.ndarray):
    """The UGV walks no other walk beats: drop one when another covers a superset in no more time."""
    if len(masks) <= 1:
        return masks, lengths
    subset = (masks[:, None] & masks[None, :]) == masks[:, None]
    no_longer = lengths[None, :] <= lengths[:, None]
    other = ~np.eye(len(masks), dtype=bool)
    keep = ~(subset & no_longer & other).any(axis=1)
    return masks[keep], lengths[keep]


def enumerate_columns(instance: Instance, *, deadline: float | None = None,
                      max_labels: int = 3_000_000, max_pairs: int = 40_000_000) -> Columns:
    """Every non-dominated sortie column of ``instance``.

    Parameters
    ----------
    instance
        The mission (``wait_power_w <= power_w``).
    deadline
        A ``time.perf_counter()`` value after which :class:`OutOfTime` is raised.
    max_labels, max_pairs
        Size guards: :class:`TooLarge` is raised beyond them.

    Returns
    -------
    Columns
    """
    uav = instance.uav
    if uav.wait_power_w > uav.power_w:
        raise ValueError("exact: needs uav.wait_power_w <= uav.power_w (waiting must not cost more than flying)")
    bits = TargetBits.of(instance)
    n_bits = len(bits.node_of)
    if n_bits > MAX_TARGETS:
        raise TooLarge(f"{n_bits} targets, more than {MAX_TARGETS}")
    rule = Tables.of(instance).rule
    fly = instance.fly_m / uav.speed_mps
    drive = instance.drive_m / instance.ugv.speed_mps
    rnps = list(instance.rnp_indices)
    usable, first_usable = energy_limit(rule), energy_limit(rule, first=True)
    # A partly charged start: a smaller first budget, and the first recharge also refills the deficit.
    separate_first = rule.first_usable_j < rule.usable_j or rule.first_deficit_j > 0
    max_fly = flight_limit_s(rule)

    flyable = [t for t in bits.node_of]  # pending AOIs and (with rnp_targets) RNPs but the start
    fly_bits = [1 << bits.bit_of[t] for t in flyable]
    rnp_targets = [r for r in rnps if bits.bit_of[r] >= 0]
    drive_bits = [1 << bits.bit_of[r] for r in rnp_targets]
    to_rnp = fly[:, rnps].min(axis=1)
    no_slack = np.zeros(len(instance.nodes))
    # With hovering the UGV's drive is limited by the energy too; landed, it is free.
    max_drive = usable / uav.wait_power_w if uav.wait_power_w > 0 else math.inf

    out = {k: [] for k in ("start", "end", "cover", "flown", "driven", "cost", "first")}
    pairs = 0
    for s in rnps:
        _check_deadline(deadline)
        flights = _paths(s, flyable, fly_bits, fly.tolist(), max_fly, to_rnp.tolist(), deadline, max_labels)
        f_masks, f_len = _close(flights, rnps, fly)
        waypoints = [(r, b) for r, b in zip(rnp_targets, drive_bits, strict=True) if r != s]
        drives = _paths(s, [r for r, _ in waypoints], [b for _, b in waypoints],
                        drive.tolist(), max_drive, no_slack.tolist(), deadline, max_labels)
        d_masks, d_len = _close(drives, rnps, drive)
        budgets = [(usable, False)] + ([(first_usable, True)] if separate_first and s == instance.start_index else [])
        for k, e in enumerate(rnps):
            _check_deadline(deadline)
            F = f_len[:, k]
            fa = np.isfinite(F)
            D = d_len[:, k]
            da = np.isfinite(D)
            Fm, Fv = f_masks[fa], F[fa]
            Dm, Dv = _pareto(d_masks[da], D[da])
            pairs += len(Fv) * len(Dv)
            if pairs > max_pairs:
                raise TooLarge(f"more than {max_pairs} flight/drive pairs")
            cost, energy = sortie_cost(instance, Fv[:, None], Dv[None, :])
            first_cost = None
            if separate_first and s == instance.start_index:
                first_cost = sortie_cost(instance, Fv[:, None], Dv[None, :], first=True)[0]
            ends = np.uint64(bits.mask([s, e]))
            cover = (Fm[:, None] | Dm[None, :]) | ends
            for budget, is_first in budgets:
                ok = energy <= budget
                if not is_first and s == e:
                    # A loop covering nothing but its own RNP is useless with a full battery.
                    ok &= cover != ends
                ia, ib = np.nonzero(ok)
                if not len(ia):
                    continue
                c_cover, c_cost = cover[ia, ib], (first_cost if is_first else cost)[ia, ib]
                keep = _superset_min_filter(c_cover, c_cost, n_bits)
                ia, ib = ia[keep], ib[keep]
                n = len(keep)
                out["start"].append(np.full(n, s))
                out["end"].append(np.full(n, e))
                out["cover"].append(c_cover[keep])
                out["flown"].append(Fm[ia])
                out["driven"].append(Dm[ib])
                out["cost"].append(c_cost[keep])
                out["first"].append(np.full(n, is_first))
    cat = lambda k, dt: np.concatenate(out[k]).astype(dt) if out[k] else np.zeros(0, dtype=dt)  # noqa: E731
    return Columns(bits, cat("start", np.int64), cat("end", np.int64), cat("cover", np.uint64),
                   cat("flown", np.uint64), cat("driven", np.uint64), cat("cost", float), cat("first", bool))


def shortest_order(metric, start: int, nodes: list[int], end: int) -> tuple[list[int], float]:
    """The order of ``nodes`` giving the shortest path ``start -> nodes... -> end`` (Held-Karp).

    Used to spell out a column's flight and drive; the sets are a sortie's worth (small).
    """
    n = len(nodes)
    if n == 0:
        return [], float(metric[start][end])
    best = {(1 << i, i): (float(metric[start][nodes[i]]), -1) for i in range(n)}
    for size in range(2, n + 1):
        for mask in range(1 << n):
            if bin(mask).count("1") != size:
                continue
            for i in range(n):
                if not mask >> i & 1:
                    continue
                rest = mask ^ (1 << i)
                cands = [(best[(rest, j)][0] + metric[nodes[j]][nodes[i]], j)
                         for j in range(n) if rest >> j & 1]
                best[(mask, i)] = min(cands)
    full = (1 << n) - 1
    length, last = min((best[(full, i)][0] + metric[nodes[i]][end], i) for i in range(n))
    order, mask = [], full
    while last >= 0:
        order.append(nodes[last])
        mask, last = mask ^ (1 << last), best[(mask, last)][1]
    return order[::-1], float(length)
