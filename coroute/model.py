"""The problem instance: road network, RNPs, AOIs, the two vehicles and the recharge rule.

Everything here follows ``docs/model.md``: SI units (metres, seconds, joules, watts), an
undirected connected road graph whose RNP nodes are the only places a rendezvous may
happen, and AOIs off the road that the UAV must fly over.

An :class:`Instance` is immutable and validated on construction. It precomputes, once,
the UAV's straight-line distances between all nodes and the UGV's shortest road
distances (with the paths themselves), so that evaluation and search never recompute
them.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components, shortest_path

from .tables import RoadPaths, SortieRule, sortie_energies, within_budget

NodeKind = Literal["rnp", "road", "aoi"]
NODE_KINDS: tuple[str, ...] = ("rnp", "road", "aoi")

#: WGS84 semi-major axis (m) and first eccentricity squared.
_WGS84_A = 6_378_137.0
_WGS84_E2 = 6.694_379_990_14e-3


class InstanceError(ValueError):
    """An instance (or one of its parts) breaks a rule of the model.

    Parameters
    ----------
    field
        The offending field, as a dotted path (``"uav.speed_mps"``, ``"roads[3]"``,
        ``"nodes.A7"``).
    message
        What is wrong, in words a user can act on.
    """

    def __init__(self, field: str, message: str):
        self.field = field
        self.reason = message
        super().__init__(f"{field}: {message}")


#: The largest magnitude a quantity of the model may reach (SI units): beyond it is a unit
#: mistake, and the solvers' arithmetic (sums over many sorties; 1e300 stands for "impossible"
#: in their kernels) needs the headroom. Checked on the fields and on what they imply.
MAX_MAGNITUDE = 1e100


def _real(value: Any, name: str) -> float:
    """``value`` as a float: a real number (int, float, numpy scalar), never a bool, a string or None."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InstanceError(name, f"must be a number (got {type(value).__name__} {value!r})")
    value = float(value)
    if math.isnan(value):
        raise InstanceError(name, "must be a number (got nan)")
    return value


def _bounded(value: float, name: str) -> float:
    if abs(value) > MAX_MAGNITUDE:
        raise InstanceError(name, f"{value!r} is beyond {MAX_MAGNITUDE:g} (SI units: metres, seconds, joules, watts)")
    return value


def _positive(value: Any, name: str, *, allow_inf: bool = False) -> float:
    value = _real(value, name)
    if value <= 0 or (math.isinf(value) and not allow_inf):
        raise InstanceError(name, f"must be a positive {'' if allow_inf else 'finite '}number (got {value!r})")
    return value if math.isinf(value) else _bounded(value, name)


def _non_negative(value: Any, name: str) -> float:
    value = _real(value, name)
    if not math.isfinite(value) or value < 0:
        raise InstanceError(name, f"must be a finite number >= 0 (got {value!r})")
    return _bounded(value, name)


def _text(value: Any, name: str, *, optional: bool = False) -> str | None:
    if value is None and optional:
        return None
    if not isinstance(value, str) or not value:
        raise InstanceError(name, f"must be a non-empty string (got {type(value).__name__} {value!r})")
    return value


def _of_type(value: Any, kind: type, name: str, *, optional: bool = False):
    if value is None and optional:
        return None
    if not isinstance(value, kind):
        raise InstanceError(name, f"must be a {kind.__name__} (got {type(value).__name__} {value!r})")
    return value


@dataclass(frozen=True)
class Node:
    """A point of the mission: an RNP, a plain road node, or an AOI.

    Parameters
    ----------
    id
        Unique name (``"R2"``, ``"N7"``, ``"A0"``).
    kind
        ``"rnp"`` (road node where a rendezvous may happen), ``"road"`` or ``"aoi"``.
    x, y
        Position in the instance's local metric frame (metres).
    """

    id: str
    kind: NodeKind
    x: float
    y: float

    def __post_init__(self):
        if not isinstance(self.id, str) or not self.id:
            raise InstanceError("nodes", f"node id must be a non-empty string (got {self.id!r})")
        if not isinstance(self.kind, str) or self.kind not in NODE_KINDS:
            raise InstanceError(f"nodes.{self.id}.type", f"must be one of {', '.join(NODE_KINDS)} (got {self.kind!r})")
        for axis in ("x", "y"):
            where = f"nodes.{self.id}.{axis}"
            value = _real(getattr(self, axis), where)
            if not math.isfinite(value):
                raise InstanceError(where, f"must be a finite number (got {value!r})")
            object.__setattr__(self, axis, _bounded(value, where))

    @property
    def on_road(self) -> bool:
        """True for RNPs and plain road nodes."""
        return self.kind != "aoi"


@dataclass(frozen=True)
class Road:
    """An undirected road segment; ``length_m=None`` means the straight-line length."""

    a: str
    b: str
    length_m: float | None = None

    def __post_init__(self):
        _text(self.a, "road.a")
        _text(self.b, "road.b")
        if self.length_m is not None:
            object.__setattr__(self, "length_m", _positive(self.length_m, "road.length_m"))


@dataclass(frozen=True)
class UAV:
    """The fuel-limited aerial vehicle.

    Parameters
    ----------
    speed_mps
        Cruise speed along straight lines.
    battery_j
        Battery capacity ``E``.
    power_w
        Cruise power ``P``.
    wait_power_w
        Power while waiting for the UGV: ``P`` when hovering, ``0`` when landed.
    safety_factor
        ``alpha`` in (0, 1]: the usable energy per sortie is ``alpha * E``.
    """

    speed_mps: float
    battery_j: float
    power_w: float
    wait_power_w: float = 0.0
    safety_factor: float = 1.0

    def __post_init__(self):
        object.__setattr__(self, "speed_mps", _positive(self.speed_mps, "uav.speed_mps"))
        object.__setattr__(self, "battery_j", _positive(self.battery_j, "uav.battery_j"))
        object.__setattr__(self, "power_w", _positive(self.power_w, "uav.power_w"))
        object.__setattr__(self, "wait_power_w", _non_negative(self.wait_power_w, "uav.wait_power_w"))
        alpha = _real(self.safety_factor, "uav.safety_factor")
        if not 0 < alpha <= 1:
            raise InstanceError("uav.safety_factor", f"must be in (0, 1] (got {alpha!r})")
        object.__setattr__(self, "safety_factor", alpha)

    @property
    def endurance_s(self) -> float:
        """Cruise endurance ``F = E / P`` of a full battery."""
        return self.battery_j / self.power_w

    @property
    def usable_j(self) -> float:
        """Usable energy per sortie, ``alpha * E``."""
        return self.safety_factor * self.battery_j


@dataclass(frozen=True)
class UGV:
    """The road-bound ground vehicle that carries and recharges the UAV."""

    speed_mps: float

    def __post_init__(self):
        object.__setattr__(self, "speed_mps", _positive(self.speed_mps, "ugv.speed_mps"))


@dataclass(frozen=True)
class Recharge:
    """Recharge time ``fixed_s + energy_used / rate_w``; ``rate_w=inf`` is a fixed-time recharge.

    The rule itself is :func:`coroute.tables.recharge_time`.
    """

    fixed_s: float = 0.0
    rate_w: float = math.inf

    def __post_init__(self):
        object.__setattr__(self, "fixed_s", _non_negative(self.fixed_s, "recharge.fixed_s"))
        object.__setattr__(self, "rate_w", _positive(self.rate_w, "recharge.rate_w", allow_inf=True))


@dataclass(frozen=True)
class Agents:
    """Where the vehicles are when planning starts: the depot, or anywhere mid-mission.

    The UAV is docked on the UGV at an RNP (``uav_node == ugv_node``), with
    ``uav_energy_j`` joules (``None``: a full battery). A plan's first sortie takes off
    there (:attr:`Instance.start`). Airborne states are the replanners' business, not the
    planners'.
    """

    uav_node: str
    ugv_node: str
    uav_state: Literal["docked"] = "docked"
    uav_energy_j: float | None = None

    def __post_init__(self):
        _text(self.uav_node, "agents.uav.node")
        _text(self.ugv_node, "agents.ugv.node")
        _text(self.uav_state, "agents.uav.state")
        if self.uav_energy_j is not None:
            object.__setattr__(self, "uav_energy_j", _non_negative(self.uav_energy_j, "agents.uav.energy_j"))


@dataclass(frozen=True)
class Mission:
    """Descriptive metadata: a name, the family that generated it and its seed."""

    name: str = "mission"
    family: str | None = None
    seed: int | None = None

    def __post_init__(self):
        _text(self.name, "mission.name")
        _text(self.family, "mission.family", optional=True)
        if self.seed is not None and (isinstance(self.seed, bool) or not isinstance(self.seed, numbers.Integral)):
            raise InstanceError("mission.seed", f"must be an integer (got {type(self.seed).__name__} {self.seed!r})")
        if self.seed is not None:
            object.__setattr__(self, "seed", int(self.seed))


@dataclass(frozen=True)
class Frame:
    """The coordinate frame of the mission files.

    ``planar``: node positions are x/y metres. ``geodetic``: positions are WGS84
    lat/lon degrees, projected to local east/north metres about ``(lat0, lon0)`` with
    the ellipsoid's meridional and prime-vertical radii of curvature at the origin (a
    local equirectangular projection: exact at the origin, error well under 0.1 % within
    a few tens of kilometres, and exactly invertible).
    """

    kind: Literal["planar", "geodetic"] = "planar"
    lat0: float = 0.0
    lon0: float = 0.0

    def __post_init__(self):
        if not isinstance(self.kind, str) or self.kind not in ("planar", "geodetic"):
            raise InstanceError("frame", f"must be 'planar' or 'geodetic' (got {self.kind!r})")
        for name, value, limit in (("lat0", self.lat0, 90.0), ("lon0", self.lon0, 180.0)):
            value = _real(value, f"frame.{name}")
            if not (math.isfinite(value) and abs(value) <= limit):
                raise InstanceError(f"frame.{name}",
                                    f"must be a finite angle within +-{limit:g} degrees (got {value!r})")
            object.__setattr__(self, name, value)

    def _radii(self) -> tuple[float, float]:
        phi = math.radians(self.lat0)
        w = 1.0 - _WGS84_E2 * math.sin(phi) ** 2
        meridional = _WGS84_A * (1.0 - _WGS84_E2) / w**1.5
        prime_vertical = _WGS84_A / math.sqrt(w)
        return meridional, prime_vertical * math.cos(phi)

    def to_local(self, lat: float, lon: float) -> tuple[float, float]:
        """Project WGS84 degrees to local (east, north) metres."""
        north_r, east_r = self._radii()
        return math.radians(lon - self.lon0) * east_r, math.radians(lat - self.lat0) * north_r

    def to_geodetic(self, x: float, y: float) -> tuple[float, float]:
        """Inverse of :meth:`to_local`: (lat, lon) degrees of a local point."""
        north_r, east_r = self._radii()
        return self.lat0 + math.degrees(y / north_r), self.lon0 + math.degrees(x / east_r)


def _read_only(array: np.ndarray) -> np.ndarray:
    array.setflags(write=False)
    return array


@dataclass(frozen=True)
class Instance:
    """One cooperative routing mission, validated and with its distances precomputed.

    Parameters
    ----------
    nodes
        Every RNP, road node and AOI. Ids are unique.
    roads
        Undirected road segments between RNP/road nodes; the graph must be connected.
    depot
        The mission's home RNP (where the vehicles start a fresh mission).
    uav, ugv, recharge
        Vehicle and recharge parameters.
    rnp_targets
        When true, every RNP must also be covered, flown over by the UAV or passed by the
        UGV's route.
    agents
        Where the vehicles are when the plan begins (:attr:`start`, any RNP, the UAV docked
        with any charge); ``None`` means both at the depot, UAV full.
    mission, frame
        Metadata and the coordinate frame used by the mission files.
    served
        Targets already served earlier in the mission (ids of AOIs, or of RNPs when
        ``rnp_targets``): a plan need not cover them. Stored sorted.

    Raises
    ------
    InstanceError
        Naming the offending field when any rule of the model is broken, including when
        some target cannot be served by any energy-feasible sortie.

    Notes
    -----
    Derived arrays (read-only) are indexed by position in :attr:`nodes`:
    ``fly_m[i, j]`` the straight-line distance, ``drive_m[i, j]`` the shortest road
    distance (``inf`` when either end is an AOI); :attr:`road_paths` holds the shortest
    road paths. :attr:`target_indices` are the *pending* targets (not in :attr:`served`).
    The solvers' lookup tables are :meth:`coroute.tables.Tables.of`.
    """

    nodes: tuple[Node, ...]
    roads: tuple[Road, ...]
    depot: str
    uav: UAV
    ugv: UGV
    recharge: Recharge = Recharge()
    rnp_targets: bool = False
    agents: Agents | None = None
    mission: Mission = Mission()
    frame: Frame = Frame()
    served: tuple[str, ...] = ()

    index: Mapping[str, int] = field(init=False, repr=False, compare=False)
    xy: np.ndarray = field(init=False, repr=False, compare=False)
    fly_m: np.ndarray = field(init=False, repr=False, compare=False)
    drive_m: np.ndarray = field(init=False, repr=False, compare=False)
    rnp_indices: tuple[int, ...] = field(init=False, repr=False, compare=False)
    aoi_indices: tuple[int, ...] = field(init=False, repr=False, compare=False)
    target_indices: tuple[int, ...] = field(init=False, repr=False, compare=False)
    road_paths: RoadPaths = field(init=False, repr=False, compare=False)

    # ------------------------------------------------------------------ construction
    def __post_init__(self):
        set_ = lambda name, value: object.__setattr__(self, name, value)  # noqa: E731
        self._check_types()
        set_("nodes", tuple(self.nodes))
        set_("roads", tuple(self.roads))
        if self.agents is None:
            set_("agents", Agents(uav_node=self.depot, ugv_node=self.depot))
        index: dict[str, int] = {}
        for i, node in enumerate(self.nodes):
            if node.id in index:
                raise InstanceError(f"nodes.{node.id}", "duplicate node id")
            index[node.id] = i
        set_("index", index)
        kinds = [n.kind for n in self.nodes]
        rnps = tuple(i for i, k in enumerate(kinds) if k == "rnp")
        aois = tuple(i for i, k in enumerate(kinds) if k == "aoi")
        set_("rnp_indices", rnps)
        set_("aoi_indices", aois)
        every_target = aois + rnps if self.rnp_targets else aois
        set_("served", self._check_served(every_target))
        served = {index[s] for s in self.served}
        set_("target_indices", tuple(t for t in every_target if t not in served))
        if not rnps:
            raise InstanceError("nodes", "the instance has no RNP")
        if self.depot not in index:
            raise InstanceError("depot", f"unknown node {self.depot!r}")
        if self.nodes[index[self.depot]].kind != "rnp":
            raise InstanceError("depot", f"{self.depot!r} is a {self.nodes[index[self.depot]].kind} node, not an RNP")

        xy = np.array([(n.x, n.y) for n in self.nodes], dtype=float).reshape(-1, 2)
        set_("xy", _read_only(xy))
        fly = np.hypot(xy[:, None, 0] - xy[None, :, 0], xy[:, None, 1] - xy[None, :, 1])
        set_("fly_m", _read_only(fly))
        self._build_roads()
        self._check_magnitudes()
        self._check_agents()
        self._check_serviceable()

    def _check_types(self) -> None:
        """Each defining field of the right type (the parts validate their own values)."""
        for name, kind in (("uav", UAV), ("ugv", UGV), ("recharge", Recharge), ("mission", Mission), ("frame", Frame)):
            _of_type(getattr(self, name), kind, name)
        _of_type(self.agents, Agents, "agents", optional=True)
        _text(self.depot, "depot")
        if not isinstance(self.rnp_targets, (bool, np.bool_)):
            raise InstanceError("rnp_targets", f"must be true or false (got {type(self.rnp_targets).__name__} "
                                               f"{self.rnp_targets!r})")
        object.__setattr__(self, "rnp_targets", bool(self.rnp_targets))
        for name, kind in (("nodes", Node), ("roads", Road)):
            items = getattr(self, name)
            if isinstance(items, (str, bytes)) or not hasattr(items, "__iter__"):
                raise InstanceError(name, f"must be a sequence of {kind.__name__} (got {type(items).__name__})")
            for k, item in enumerate(items):
                _of_type(item, kind, f"{name}[{k}]")

    def _check_magnitudes(self) -> None:
        """What the fields imply stays within :data:`MAX_MAGNITUDE`, each excess named at its field.

        A speed of 1e-308 m/s keeps every field valid and makes the flight times infinite;
        a battery of 1e99 J on a 1e-5 W/s recharge makes the recharge time astronomical. The
        solvers' arithmetic needs every time and energy finite, far from overflow.
        """
        uav, ugv, rc = self.uav, self.ugv, self.recharge
        longest_m = float(self.fly_m.max()) if self.fly_m.size else 0.0
        road = self.drive_m[np.isfinite(self.drive_m)]
        longest_road_m = float(road.max()) if road.size else 0.0
        fly_s = longest_m / uav.speed_mps
        drive_s = longest_road_m / ugv.speed_mps
        flight_j = uav.power_w * fly_s
        waiting_j = uav.wait_power_w * drive_s
        checks = (
            ("uav.speed_mps", fly_s, "the longest straight leg takes"),
            ("ugv.speed_mps", drive_s, "the longest road path takes"),
            ("uav.power_w", flight_j, "flying the longest leg uses"),
            ("uav.wait_power_w", waiting_j, "waiting the longest drive uses"),
            ("uav.battery_j", uav.battery_j / uav.power_w, "a full battery lasts"),
            ("recharge.rate_w", uav.battery_j / rc.rate_w, "a full recharge takes"),
        )
        for name, value, what in checks:
            if not value <= MAX_MAGNITUDE:
                raise InstanceError(name, f"{what} {value:g} (beyond {MAX_MAGNITUDE:g} in SI units): check the units")

    def _build_roads(self) -> None:
        road_order = np.array([i for i, n in enumerate(self.nodes) if n.on_road], dtype=np.int64)
        road_pos = np.full(len(self.nodes), -1, dtype=np.int64)
        road_pos[road_order] = np.arange(len(road_order))
        rows, cols, lengths, seen = [], [], [], set()
        for k, road in enumerate(self.roads):
            where = f"roads[{k}]"
            for end in (road.a, road.b):
                if end not in self.index:
                    raise InstanceError(where, f"unknown node {end!r}")
                if not self.nodes[self.index[end]].on_road:
                    raise InstanceError(where, f"{end!r} is an AOI; roads join RNP and road nodes only")
            if road.a == road.b:
                raise InstanceError(where, f"road from {road.a!r} to itself")
            key = frozenset((road.a, road.b))
            if key in seen:
                raise InstanceError(where, f"duplicate road {road.a!r}-{road.b!r}")
            seen.add(key)
            i, j = self.index[road.a], self.index[road.b]
            length = float(self.fly_m[i, j]) if road.length_m is None else float(road.length_m)
            if not math.isfinite(length) or length <= 0:
                raise InstanceError(f"{where}.length_m", f"must be a positive finite number (got {length!r})")
            rows += [road_pos[i], road_pos[j]]
            cols += [road_pos[j], road_pos[i]]
            lengths += [length, length]
        n_road = len(road_order)
        graph = csr_matrix((lengths, (rows, cols)), shape=(n_road, n_road))
        n_parts, labels = connected_components(graph, directed=False)
        if n_parts > 1:
            depot_label = labels[road_pos[self.index[self.depot]]]
            cut_off = [self.nodes[road_order[p]].id for p in np.flatnonzero(labels != depot_label)]
            shown = ", ".join(cut_off[:5]) + (" ..." if len(cut_off) > 5 else "")
            raise InstanceError("roads",
                                f"the road network is disconnected: {shown} cannot reach the depot {self.depot!r}")
        dist, pred = shortest_path(graph, method="D", directed=False, return_predecessors=True)
        drive = np.full((len(self.nodes), len(self.nodes)), np.inf)
        drive[np.ix_(road_order, road_order)] = dist
        object.__setattr__(self, "drive_m", _read_only(drive))
        object.__setattr__(self, "road_paths", RoadPaths(_read_only(road_order), _read_only(road_pos),
                                                         _read_only(pred)))

    def _check_served(self, targets: tuple[int, ...]) -> tuple[str, ...]:
        """``served`` checked (each a target of the instance, no repeats) and sorted."""
        if isinstance(self.served, str):
            raise InstanceError("served", f"must be a list of target ids (got the string {self.served!r})")
        served = tuple(self.served)
        target_ids = {self.nodes[t].id for t in targets}
        seen: set[str] = set()
        for k, node in enumerate(served):
            if node not in target_ids:
                what = ("not a node of the instance" if node not in self.index
                        else f"a {self.nodes[self.index[node]].kind} node, not a target"
                        + ("" if self.rnp_targets or self.nodes[self.index[node]].kind != "rnp"
                           else " (RNPs are targets only with rnp_targets)"))
                raise InstanceError(f"served[{k}]", f"{node!r} is {what}")
            if node in seen:
                raise InstanceError(f"served[{k}]", f"{node!r} is listed twice")
            seen.add(node)
        return tuple(sorted(served))

    def _check_agents(self) -> None:
        agents = self.agents
        for name, node in (("agents.uav.node", agents.uav_node), ("agents.ugv.node", agents.ugv_node)):
            if node not in self.index:
                raise InstanceError(name, f"unknown node {node!r}")
        if agents.uav_state != "docked":
            raise InstanceError("agents.uav.state",
                                f"the planners start from a UAV docked on the UGV (got {agents.uav_state!r}); "
                                "an airborne or grounded UAV is a replanner's job")
        if agents.uav_node != agents.ugv_node:
            raise InstanceError("agents.uav.node", f"a docked UAV is on the UGV, which is at {agents.ugv_node!r}, "
                                                   f"not {agents.uav_node!r}")
        kind = self.nodes[self.index[agents.uav_node]].kind
        if kind != "rnp":
            raise InstanceError("agents.uav.node", f"{agents.uav_node!r} is a {kind} node; a docked UAV sits on "
                                                   "the UGV at an RNP (only there can it take off)")
        if agents.uav_energy_j is not None:
            energy = agents.uav_energy_j
            if energy > self.uav.battery_j:
                raise InstanceError("agents.uav.energy_j", f"exceeds the battery ({energy} > {self.uav.battery_j} J)")

    def _check_serviceable(self) -> None:
        """Every pending target must be coverable by some energy-feasible sortie reachable from the start.

        This test is exact: an empty sortie between two RNPs is feasible in both
        directions or in neither, so the RNPs reachable from the start by repositioning
        flights form one component, and each target served from it leaves the vehicles
        where they can go on. A start with less than a sortie's usable energy can always
        recharge in place first (a sortie with no flight), so the full battery is what
        counts. The instance has a feasible plan iff this passes.
        """
        rnps = np.asarray(self.rnp_indices)
        fly_s = self.fly_m / self.uav.speed_mps
        drive_s = self.drive_m / self.ugv.speed_mps
        rule = SortieRule.of(self)

        def feasible(fly, drive):
            return within_budget(rule, sortie_energies(rule, fly, drive))

        hop_ok = feasible(fly_s[np.ix_(rnps, rnps)], drive_s[np.ix_(rnps, rnps)])
        _, labels = connected_components(csr_matrix(hop_ok), directed=False)
        start_pos = self.rnp_indices.index(self.start_index)
        starts = rnps[labels == labels[start_pos]]
        reachable = set(starts.tolist())
        ab_fly = fly_s[np.ix_(starts, rnps)]
        ab_drive = drive_s[np.ix_(starts, rnps)]
        for t in self.target_indices:
            if t in reachable:
                continue
            flown = feasible(fly_s[starts, t][:, None] + fly_s[t, rnps][None, :], ab_drive)
            driven = self.nodes[t].kind == "rnp" and feasible(
                ab_fly, drive_s[starts, t][:, None] + drive_s[t, rnps][None, :]
            ).any()
            if not (flown.any() or driven):
                node = self.nodes[t]
                where = "the depot" if self.start == self.depot else f"the start {self.start!r}"
                raise InstanceError(
                    f"nodes.{node.id}",
                    f"{node.kind.upper()} cannot be served: no sortie from an RNP reachable from {where} "
                    f"covers it within the usable energy {self.uav.usable_j:g} J",
                )

    # ------------------------------------------------------------------ queries
    @property
    def name(self) -> str:
        """The mission name."""
        return self.mission.name

    @property
    def depot_index(self) -> int:
        """Index of the depot in :attr:`nodes`."""
        return self.index[self.depot]

    @property
    def start(self) -> str:
        """The RNP where the vehicles are when the plan begins: sortie 1 takes off here.

        The depot for a fresh mission; anywhere (``agents.uav.node``) mid-mission.
        """
        return self.agents.uav_node

    @property
    def start_index(self) -> int:
        """Index of :attr:`start` in :attr:`nodes`."""
        return self.index[self.agents.uav_node]

    @property
    def initial_usable_j(self) -> float:
        """Usable energy of the first sortie: the start energy less the reserve ``(1 - alpha) E``.

        Never below 0: a UAV docked with less than the reserve may still take a sortie that
        uses no energy (no flight: a recharge in place), so every valid instance has a
        feasible plan.
        """
        if self.agents.uav_energy_j is None:
            return self.uav.usable_j
        return max(0.0, self.agents.uav_energy_j - (1.0 - self.uav.safety_factor) * self.uav.battery_j)

    @property
    def initial_deficit_j(self) -> float:
        """Energy missing from a full battery at the start (``E - energy_j``; 0 when full).

        The first recharge refills it on top of what the first sortie used.
        """
        if self.agents.uav_energy_j is None:
            return 0.0
        return self.uav.battery_j - self.agents.uav_energy_j

    def node(self, node_id: str) -> Node:
        """The node called ``node_id`` (``KeyError`` naming it when absent)."""
        try:
            return self.nodes[self.index[node_id]]
        except KeyError:
            raise KeyError(f"unknown node {node_id!r}") from None

    def ids(self, indices) -> tuple[str, ...]:
        """Node ids of a sequence of indices."""
        return tuple(self.nodes[i].id for i in indices)

    def road_path(self, a: int, b: int) -> list[int]:
        """Node indices of the shortest road path from ``a`` to ``b``, both ends included."""
        for end in (a, b):
            if not self.road_paths.on_road(end):
                raise ValueError(f"{self.nodes[end].id!r} is not on the road")
        return self.road_paths.path(a, b)

    def expand_route(self, waypoints) -> list[int]:
        """Every road node passed when driving through ``waypoints`` (indices) by shortest paths."""
        waypoints = list(waypoints)
        for end in waypoints:
            if not self.road_paths.on_road(end):
                raise ValueError(f"{self.nodes[end].id!r} is not on the road")
        return self.road_paths.expand(waypoints)

    def replace(self, **changes) -> Instance:
        """A validated copy with some fields changed (``dataclasses.replace``).

        Moving the depot of an instance whose vehicles simply start there (the default
        agents) moves the vehicles with it.
        """
        if "depot" in changes and "agents" not in changes and self.agents == Agents(self.depot, self.depot):
            changes["agents"] = None
        return replace(self, **changes)

    def __getstate__(self):
        # Pickle only the defining fields: derived arrays are rebuilt (and revalidated).
        return {f: getattr(self, f) for f in _DEFINING_FIELDS}

    def __setstate__(self, state):
        for name, value in state.items():
            object.__setattr__(self, name, value)
        self.__post_init__()


_DEFINING_FIELDS = ("nodes", "roads", "depot", "uav", "ugv", "recharge", "rnp_targets", "agents", "mission", "frame",
                   "served")
