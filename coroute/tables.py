"""The model's sortie rules and an instance's precomputed tables: the one place both are written.

Every sortie of ``docs/model.md`` is judged by four rules, on its flight time ``fly`` (the
UAV's path over its visits, at cruise speed) and its drive time ``drive`` (the UGV's road
route)::

    energy    e = P * fly + P_wait * max(0, drive - fly)     (the UAV waits for the UGV)
    duration  max(fly, drive)                                (take-off to touchdown)
    feasible  e <= alpha * E   (the first sortie: the start energy less the reserve)
    recharge  fixed_s + refill / rate_w, refill = e          (the first: e + E - start energy)

(the recharge is computed as ``fixed_s + refill * (1 / rate_w)``: one multiplication in the
kernels' innermost loops, where a division costs some 4 % of the split's time).

:func:`sortie_energy`, :func:`sortie_duration`, :func:`within_budget` and
:func:`recharge_time` are those rules (on floats; :func:`sortie_energies` and
:func:`sortie_times` on numpy arrays), on the constants of one instance gathered in a
:class:`SortieRule`. The evaluator (:mod:`coroute.evaluate`), the instance's own
serviceability check and every solver call them; numba kernels call the same functions
compiled, ``sortie_energy_jit`` and so on (built on first use, through :mod:`coroute.jit`, so
that ``import coroute`` does not import numba, and inlined into the kernel). A kernel takes
the rule as ``rule.as_array()`` (numba types an array argument in a fraction of a microsecond,
a ``NamedTuple`` in several) and rebuilds it with ``rule_from_array_jit``. Nothing else in the
project spells a rule out again (a test greps for copies).

Numba caches each kernel's machine code on disk, keyed on the kernel's own source file only:
after editing a rule here, delete the ``*.nbi``/``*.nbc`` files under ``solvers/`` (or touch
the kernels' files) so that the kernels compile it again; the tests that run a kernel
against its plain-Python source catch a stale cache.

:class:`Tables` holds what the evaluator's fast path and the solvers' search loops read per
instance: flight and drive times as nested lists (fast to index from Python), the bit set of
the nodes on every shortest road path, the start and the pending targets as bits, and the
rule. :class:`RoadPaths` holds the shortest road paths themselves; the instance builds it
when it computes its road distances.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

# The model imports this module (its validation applies the rules), so this one names
# coroute.model.Instance in its docstrings only and imports nothing of the project.

#: Relative slack on the energy limit, so that a sortie using exactly ``alpha * E`` is not
#: rejected by floating-point rounding.
ENERGY_TOLERANCE = 1e-9


class SortieRule(NamedTuple):
    """The constants of one instance's sortie rules, as one record.

    A ``NamedTuple`` of floats read by name, in Python and in numba kernels alike (these
    take :meth:`as_array` and rebuild the record with ``rule_from_array_jit``). Build it
    with :meth:`of`.

    Attributes
    ----------
    power_w, wait_power_w
        The UAV's cruise power ``P`` and its power while waiting for the UGV ``P_wait``.
    fixed_s, s_per_j
        The recharge rule ``fixed_s + refill / rate_w``, with ``s_per_j = 1 / rate_w`` (0 for
        a fixed-time recharge, ``rate_w = inf``).
    usable_j, first_usable_j
        The usable energy ``alpha * E`` of every sortie but the first, and of the first
        (:attr:`~coroute.model.Instance.initial_usable_j`: the start energy less the reserve).
    first_deficit_j
        What the start lacks of a full battery; the first recharge refills it too.
    limit_j, first_limit_j
        ``usable_j`` and ``first_usable_j`` with the tolerance :data:`ENERGY_TOLERANCE`:
        the energy a sortie may use.
    """

    power_w: float
    wait_power_w: float
    fixed_s: float
    s_per_j: float
    usable_j: float
    first_usable_j: float
    first_deficit_j: float
    limit_j: float
    first_limit_j: float

    @classmethod
    def of(cls, instance) -> SortieRule:
        """The rule of ``instance`` (a :class:`~coroute.model.Instance`: its UAV, its recharge and
        the UAV's start energy)."""
        uav, recharge = instance.uav, instance.recharge
        usable, first = float(uav.usable_j), float(instance.initial_usable_j)
        return cls(float(uav.power_w), float(uav.wait_power_w), float(recharge.fixed_s), 1.0 / float(recharge.rate_w),
                   usable, first, float(instance.initial_deficit_j),
                   usable * (1 + ENERGY_TOLERANCE), first * (1 + ENERGY_TOLERANCE))

    def as_array(self) -> np.ndarray:
        """The fields in order as a float array: what a kernel takes (see :func:`rule_from_array`)."""
        return np.array(self, dtype=np.float64)


def rule_from_array(values) -> SortieRule:
    """The :class:`SortieRule` of :meth:`SortieRule.as_array` (inside kernels: ``rule_from_array_jit``)."""
    return SortieRule(values[0], values[1], values[2], values[3], values[4], values[5], values[6], values[7],
                      values[8])


# ----------------------------------------------------------------------------- the rules
def sortie_energy(rule: SortieRule, fly_s: float, drive_s: float) -> float:
    """Energy of a sortie: ``P * fly + P_wait * max(0, drive - fly)`` (joules).

    Parameters
    ----------
    rule
        The instance's constants.
    fly_s, drive_s
        The UAV's flight and the UGV's drive (seconds): floats, in Python or inside a numba
        kernel (``sortie_energy_jit``). Arrays: :func:`sortie_energies`.
    """
    wait_s = drive_s - fly_s
    return rule.power_w * fly_s + rule.wait_power_w * wait_s if wait_s > 0.0 else rule.power_w * fly_s


def sortie_energies(rule: SortieRule, fly_s, drive_s) -> np.ndarray:
    """:func:`sortie_energy` elementwise on numpy arrays (broadcast), equal to it bit for bit.

    The one other spelling of the rule, for the vectorised callers: a branch per sortie is
    what keeps the scalar form fast in Python and in kernels, and arrays cannot branch.
    """
    wait_s = drive_s - fly_s
    return np.where(wait_s > 0.0, rule.power_w * fly_s + rule.wait_power_w * wait_s, rule.power_w * fly_s)


def flight_energy(rule: SortieRule, fly_s):
    """Energy of the flight alone, ``P * fly``: a sortie's energy before any wait, so a lower bound on it.

    Search loops prune with it (a flight whose energy alone exceeds the budget cannot be
    part of a feasible sortie, whatever the drive). Floats, arrays and numba kernels.
    """
    return rule.power_w * fly_s


def flight_limit_s(rule: SortieRule, first: bool = False) -> float:
    """The longest flight a sortie's budget allows with no wait: ``energy_limit / P`` (seconds)."""
    return (rule.first_limit_j if first else rule.limit_j) / rule.power_w


def sortie_duration(fly_s: float, drive_s: float) -> float:
    """Take-off to touchdown: ``max(fly, drive)`` (the UAV lands once both have arrived).

    Floats and numba kernels; arrays: ``np.maximum`` (in :func:`sortie_times`).
    """
    return fly_s if fly_s >= drive_s else drive_s


def energy_limit(rule: SortieRule, first: bool = False) -> float:
    """The energy a sortie may use: ``alpha * E`` (the first: the start's budget), with the tolerance."""
    return rule.first_limit_j if first else rule.limit_j


def within_budget(rule: SortieRule, energy_j, first: bool = False):
    """Whether a sortie using ``energy_j`` is energy-feasible (floats or arrays)."""
    return energy_j <= energy_limit(rule, first)


def recharge_time(rule: SortieRule, energy_j, first: bool = False):
    """Recharge after a sortie that used ``energy_j``: ``fixed_s + refill / rate_w`` (seconds).

    The battery is full after every recharge, so the first one also refills what a partly
    charged start lacked (``refill = energy_j + first_deficit_j``). ``rate_w = inf`` gives
    the fixed time. Floats, arrays and numba kernels.
    """
    refill = energy_j + rule.first_deficit_j if first else energy_j
    return rule.fixed_s + refill * rule.s_per_j


def sortie_time(rule: SortieRule, fly_s: float, drive_s: float, first: bool = False) -> float:
    """A sortie's share of the mission time: its duration plus the recharge after it (floats)."""
    return sortie_duration(fly_s, drive_s) + recharge_time(rule, sortie_energy(rule, fly_s, drive_s), first)


def sortie_times(rule: SortieRule, fly_s, drive_s, first: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """:func:`sortie_time` and :func:`sortie_energy` elementwise on arrays (broadcast).

    Returns
    -------
    (time_s, energy_j)
        Each sortie's duration plus recharge, and its energy; feasibility is
        ``within_budget(rule, energy_j, first)``.
    """
    energy = sortie_energies(rule, fly_s, drive_s)
    return np.maximum(fly_s, drive_s) + recharge_time(rule, energy, first), energy


def feasible_times(rule: SortieRule, fly_s, drive_s, first: bool = False) -> np.ndarray:
    """:func:`sortie_times`' times where the sortie is energy-feasible, ``inf`` elsewhere."""
    time, energy = sortie_times(rule, fly_s, drive_s, first)
    return np.where(within_budget(rule, energy, first), time, np.inf)


#: The rules compiled for numba kernels, by the name a kernel imports them under.
_COMPILED = {"sortie_energy_jit": sortie_energy, "flight_energy_jit": flight_energy,
             "sortie_duration_jit": sortie_duration,
             "energy_limit_jit": energy_limit, "flight_limit_jit": flight_limit_s,
             "recharge_time_jit": recharge_time,
             "rule_from_array_jit": rule_from_array}


def __getattr__(name: str):
    """``sortie_energy_jit`` etc.: the rule functions compiled by :func:`coroute.jit.njit` on first use.

    Lazy, so that ``import coroute`` does not import numba; a kernel module imports them
    at its top (``from coroute.tables import sortie_energy_jit``) and calls them inside its
    ``@njit`` functions on the :class:`SortieRule` that ``rule_from_array_jit`` rebuilds from
    the array it was given. They are inlined into the kernel (no call per sortie).
    """
    if name in _COMPILED:
        from .jit import njit

        compiled = globals()[name] = njit(_COMPILED[name], inline=True)
        return compiled
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


# ----------------------------------------------------------------------------- road paths
@dataclass(frozen=True)
class RoadPaths:
    """The shortest road paths between road nodes (RNPs and plain road nodes), as a predecessor table.

    Built by :class:`~coroute.model.Instance` with its road distances (read-only arrays).

    Attributes
    ----------
    order
        Node indices of the road nodes; a road node's *position* is its place in it.
    position
        Per node index, its position in ``order`` (``-1`` for an AOI).
    predecessors
        ``predecessors[p, q]``: the position of the node before ``order[q]`` on the
        shortest path from ``order[p]`` (negative when ``p == q``).
    """

    order: np.ndarray
    position: np.ndarray
    predecessors: np.ndarray

    def on_road(self, node: int) -> bool:
        """Whether node index ``node`` is a road node."""
        return bool(self.position[node] >= 0)

    def path(self, a: int, b: int) -> list[int]:
        """Node indices of the shortest road path from ``a`` to ``b``, both ends included.

        Raises
        ------
        ValueError
            When either end is not a road node.
        """
        pa, pb = self.position[a], self.position[b]
        if pa < 0 or pb < 0:
            raise ValueError(f"node {a if pa < 0 else b} is not on the road")
        path = [pb]
        while path[-1] != pa:
            path.append(self.predecessors[pa, path[-1]])
        return [int(self.order[p]) for p in reversed(path)]

    def expand(self, waypoints) -> list[int]:
        """Every road node passed driving through ``waypoints`` (indices) by shortest paths."""
        waypoints = list(waypoints)
        route = waypoints[:1]
        for a, b in zip(waypoints, waypoints[1:]):
            route += self.path(a, b)[1:]
        return route

    def masks(self, drive_m: np.ndarray) -> list[list[int]]:
        """``mask[a][b]``: the bit set of the nodes on the shortest road path from ``a`` to ``b``.

        Built per source along its shortest-path tree, nearest nodes first, so that each
        path's set is its predecessor's plus one bit. Rows and columns of AOIs are 0.
        """
        n = len(self.position)
        order, pos, pred = self.order, self.position, self.predecessors
        mask = [[0] * n for _ in range(n)]
        for a in order:
            row, dist = mask[a], drive_m[a]
            for b in sorted(order.tolist(), key=lambda b: dist[b]):
                p = pred[pos[a], pos[b]]
                row[b] = (1 << b) | (row[order[p]] if p >= 0 else 0)
        return mask


# ----------------------------------------------------------------------------- the tables
class Tables:
    """One instance's lookup tables for the evaluator's fast path and the solvers' loops.

    Get them with :meth:`of`, which builds them on first use and keeps them for as long as
    the instance lives (outside it: the instance stays immutable).

    Attributes
    ----------
    fly_m, fly_s
        ``[i][j]``: the UAV's straight-line metres and seconds between nodes (nested lists).
    drive_s
        ``[i][j]``: the UGV's shortest road seconds (``inf`` when either end is an AOI).
    path_mask
        ``[a][b]``: bit set of the nodes on the shortest road path ``a -> b``.
    node_bit
        ``[i]``: ``1 << i``.
    target_mask
        Bit set of the pending targets (:attr:`~coroute.model.Instance.target_indices`).
    start
        Node index where the vehicles are when the plan begins
        (:attr:`~coroute.model.Instance.start_index`).
    ids
        Node ids by index.
    rule
        The instance's :class:`SortieRule`.
    """

    __slots__ = ("fly_m", "fly_s", "drive_s", "path_mask", "node_bit", "target_mask", "start", "ids", "rule",
                 "_paths", "_expanded", "__weakref__")

    #: Tables by ``id`` of their instance; an entry leaves with its instance (a finalizer).
    _cache: dict[int, Tables] = {}

    def __init__(self, instance):
        n = len(instance.nodes)
        self.fly_m = instance.fly_m.tolist()
        self.fly_s = (instance.fly_m / instance.uav.speed_mps).tolist()
        self.drive_s = (instance.drive_m / instance.ugv.speed_mps).tolist()
        self._paths = instance.road_paths
        self.path_mask = self._paths.masks(instance.drive_m)
        self.node_bit = [1 << i for i in range(n)]
        self.target_mask = sum(1 << i for i in instance.target_indices)
        self.start = instance.start_index
        self.ids = [node.id for node in instance.nodes]
        self.rule = SortieRule.of(instance)
        self._expanded: dict[tuple[int, int], list[int]] = {}

    @classmethod
    def of(cls, instance) -> Tables:
        """The tables of ``instance`` (a :class:`~coroute.model.Instance`), built on first use and kept
        while it lives."""
        key = id(instance)
        found = cls._cache.get(key)
        if found is None:
            found = cls._cache[key] = cls(instance)
            # The tables hold no reference to the instance, so it can die and take them along.
            weakref.finalize(instance, cls._cache.pop, key, None)
        return found

    def expand_route(self, waypoints) -> list[int]:
        """:meth:`RoadPaths.expand` with each road path looked up once per instance."""
        paths = self._expanded
        route = list(waypoints[:1])
        for a, b in zip(waypoints, waypoints[1:]):
            path = paths.get((a, b))
            if path is None:
                path = paths[(a, b)] = self._paths.path(a, b)[1:]
            route += path
        return route
