"""A mission in progress: the clock, served and pending targets, where each vehicle is.

A :class:`LiveState` is the snapshot that the simulator, the replanners and the mission manager
pass around: the mission (its :class:`~coroute.model.Instance`, with every target known so far,
inserted ones included), the mission clock, the targets already served, the UAV (docked on the
UGV at an RNP, airborne, or grounded after an emergency landing) and the UGV (at a road node or
part-way along a road). It is immutable and validated on construction; errors name the field
as the state YAML spells it (``agents.uav.energy_j``, ``served[2]``).

From a docked state, :meth:`LiveState.planning_instance` is the instance every solver plans
from: the UAV starts where it is, with the charge it has, and the targets already served do not
count (``Instance.start``, ``Instance.served``). Airborne states are for the replanners.

This module is the root of the execution chain (live -> sim -> replan -> mission ->
executors) and imports nothing heavier than the model.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field, replace

from .model import Agents, Instance, InstanceError, Node

#: Energies may exceed the battery by this relative amount (rounding), not more.
ENERGY_SLACK = 1e-9


def _finite(value, name: str, *, minimum: float | None = None) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InstanceError(name, f"must be a finite number (got {value!r})")
    if minimum is not None and value < minimum:
        raise InstanceError(name, f"must be >= {minimum:g} (got {value!r})")
    return float(value)


# ----------------------------------------------------------------------------- vehicles
@dataclass(frozen=True)
class Docked:
    """The UAV sits on the UGV at RNP ``node`` with ``energy_j`` joules in its battery."""

    node: str
    energy_j: float

    state = "docked"


@dataclass(frozen=True)
class Airborne:
    """The UAV is flying.

    Parameters
    ----------
    x, y
        Position, local metres.
    energy_j
        Energy left in the battery.
    sortie_elapsed_s
        Seconds since this sortie's take-off (the paper's ``T_ela``).
    ins_id
        The action it is executing (``None`` when between actions).
    """

    x: float
    y: float
    energy_j: float
    sortie_elapsed_s: float
    ins_id: int | None = None

    state = "airborne"


@dataclass(frozen=True)
class Grounded:
    """The UAV landed away from the UGV (an emergency landing) and waits to be recovered."""

    x: float
    y: float
    energy_j: float
    ins_id: int | None = None

    state = "grounded"


UAVState = Docked | Airborne | Grounded
UAV_STATES: tuple[str, ...] = ("docked", "airborne", "grounded")


@dataclass(frozen=True)
class UGVState:
    """Where the UGV is: at road node ``node``, or ``offset_m`` metres from it along the road to ``toward``.

    ``ins_id`` is the action it is executing (``None`` when idle).
    """

    node: str
    toward: str | None = None
    offset_m: float = 0.0
    ins_id: int | None = None

    @property
    def at_node(self) -> bool:
        """True when the UGV stands at ``node`` (not part-way along a road)."""
        return self.toward is None or self.offset_m == 0.0


def road_length_m(instance: Instance, a: str, b: str) -> float:
    """Length of the road joining ``a`` and ``b`` (``KeyError`` when no road does)."""
    for r in instance.roads:
        if {r.a, r.b} == {a, b}:
            if r.length_m is not None:
                return float(r.length_m)
            return float(instance.fly_m[instance.index[a], instance.index[b]])
    raise KeyError(f"no road joins {a!r} and {b!r}")


def ugv_position(instance: Instance, ugv: UGVState) -> tuple[float, float]:
    """The UGV's (x, y), interpolated along the straight segment of its current road."""
    here = instance.node(ugv.node)
    if ugv.at_node:
        return here.x, here.y
    there = instance.node(ugv.toward)
    f = ugv.offset_m / road_length_m(instance, ugv.node, ugv.toward)
    return here.x + f * (there.x - here.x), here.y + f * (there.y - here.y)


def ugv_drive_m(instance: Instance, ugv: UGVState, target: str) -> float:
    """Shortest road distance from where the UGV is to node ``target`` (it may turn around)."""
    i, t = instance.index[ugv.node], instance.index[target]
    if ugv.at_node:
        return float(instance.drive_m[i, t])
    j = instance.index[ugv.toward]
    length = road_length_m(instance, ugv.node, ugv.toward)
    return float(min(ugv.offset_m + instance.drive_m[i, t], length - ugv.offset_m + instance.drive_m[j, t]))


# ----------------------------------------------------------------------------- telemetry
@dataclass(frozen=True)
class Telemetry:
    """One report of one vehicle: what the manager and the proactive replanner observe.

    Parameters
    ----------
    vehicle
        ``"uav"`` or ``"ugv"``.
    time_s
        Mission clock of the sample.
    x, y
        Estimated position (local metres; GPS noise included).
    energy_j
        Battery energy left (the UAV; ``None`` for the UGV).
    ins_id
        The action being executed (``None`` when idle or waiting).
    completed
        The highest ``ins_id`` this vehicle has completed (its completion flags: a vehicle
        completes its actions in ``ins_id`` order), 0 before the first.
    airborne
        For the UAV: in the air (``None`` for the UGV).
    """

    vehicle: str
    time_s: float
    x: float
    y: float
    energy_j: float | None = None
    ins_id: int | None = None
    completed: int = 0
    airborne: bool | None = None


# ----------------------------------------------------------------------------- the state
@dataclass(frozen=True)
class LiveState:
    """A mission in progress.

    Parameters
    ----------
    instance
        The mission: every target known so far (inserted AOIs included). Where the vehicles
        are and what is served is this state's business: targets the instance lists as
        ``served`` move to :attr:`served`, and the stored instance has its vehicles at the
        depot with nothing served (:meth:`planning_instance` puts them where they are).
    uav, ugv
        Where the vehicles are.
    clock_s
        Mission clock: seconds since the mission's first take-off.
    served
        Every target served so far (flown over, or passed by the UGV where RNP targets count),
        including ``instance.served``.
    next_ins_id
        The first ``ins_id`` that a new plan may use (ids are unique over the mission).

    Raises
    ------
    InstanceError
        Naming the field: a served id that is not a target, an energy outside
        ``[0, E]``, a docked UAV away from the UGV or off an RNP, a UGV off the road.
    """

    instance: Instance
    uav: Docked | Airborne | Grounded
    ugv: UGVState
    clock_s: float = 0.0
    served: frozenset[str] = field(default_factory=frozenset)
    next_ins_id: int = 1

    def __post_init__(self):
        inst = self.instance
        if not isinstance(inst, Instance):
            raise InstanceError("instance", f"must be an Instance (got {type(inst).__name__})")
        _finite(self.clock_s, "clock_s", minimum=0.0)
        object.__setattr__(self, "clock_s", float(self.clock_s))
        if isinstance(self.next_ins_id, bool) or not isinstance(self.next_ins_id, int) or self.next_ins_id < 1:
            raise InstanceError("next_ins_id", f"must be an integer >= 1 (got {self.next_ins_id!r})")
        served = frozenset(self.served) | frozenset(inst.served)
        if inst.served or inst.agents != Agents(inst.depot, inst.depot):
            # One place for the accounts and the whereabouts: this state's. The stored mission
            # starts at its depot with nothing served, whatever instance it was made from.
            inst = inst.replace(served=(), agents=None)
            object.__setattr__(self, "instance", inst)
        targets = set(mission_targets(inst))
        for k, node in enumerate(sorted(served)):
            if node not in targets:
                raise InstanceError(f"served[{k}]", f"{node!r} is not a target of mission {inst.name!r}")
        object.__setattr__(self, "served", served)
        self._check_uav()
        self._check_ugv()

    def _check_uav(self) -> None:
        uav, inst = self.uav, self.instance
        if not isinstance(uav, (Docked, Airborne, Grounded)):
            raise InstanceError("agents.uav", f"must be Docked, Airborne or Grounded (got {type(uav).__name__})")
        energy = _finite(uav.energy_j, "agents.uav.energy_j", minimum=0.0)
        if energy > inst.uav.battery_j * (1 + ENERGY_SLACK):
            raise InstanceError("agents.uav.energy_j", f"exceeds the battery ({energy} > {inst.uav.battery_j} J)")
        if isinstance(uav, Docked):
            if uav.node not in inst.index:
                raise InstanceError("agents.uav.node", f"unknown node {uav.node!r}")
            if inst.node(uav.node).kind != "rnp":
                raise InstanceError("agents.uav.node", f"{uav.node!r} is a {inst.node(uav.node).kind} node; "
                                                       "a docked UAV sits on the UGV at an RNP")
            return
        _finite(uav.x, "agents.uav.x")
        _finite(uav.y, "agents.uav.y")
        if isinstance(uav, Airborne):
            _finite(uav.sortie_elapsed_s, "agents.uav.sortie_elapsed_s", minimum=0.0)

    def _check_ugv(self) -> None:
        ugv, inst = self.ugv, self.instance
        if not isinstance(ugv, UGVState):
            raise InstanceError("agents.ugv", f"must be a UGVState (got {type(ugv).__name__})")
        for name, node in (("agents.ugv.node", ugv.node), ("agents.ugv.toward", ugv.toward)):
            if node is None:
                continue
            if node not in inst.index:
                raise InstanceError(name, f"unknown node {node!r}")
            if not inst.node(node).on_road:
                raise InstanceError(name, f"{node!r} is an AOI; the UGV stays on the road")
        offset = _finite(ugv.offset_m, "agents.ugv.offset_m", minimum=0.0)
        if ugv.toward is not None:
            try:
                length = road_length_m(inst, ugv.node, ugv.toward)
            except KeyError:
                raise InstanceError("agents.ugv.toward", f"no road joins {ugv.node!r} and {ugv.toward!r}") from None
            if offset > length * (1 + 1e-12):
                raise InstanceError("agents.ugv.offset_m", f"{offset:g} m is beyond the road {ugv.node!r}-"
                                                           f"{ugv.toward!r} ({length:g} m)")
        elif offset != 0.0:
            raise InstanceError("agents.ugv.offset_m", "an offset needs 'toward', the road's other end")
        if isinstance(self.uav, Docked) and not (ugv.at_node and ugv.node == self.uav.node):
            raise InstanceError("agents.uav.node", f"a docked UAV is on the UGV, which is not at {self.uav.node!r}")

    # ------------------------------------------------------------------ constructors
    @classmethod
    def at_start(cls, instance: Instance) -> LiveState:
        """The state before the first take-off: both vehicles where ``instance.agents`` puts them."""
        a = instance.agents
        energy = instance.uav.battery_j if a.uav_energy_j is None else a.uav_energy_j
        return cls(instance, Docked(a.uav_node, energy), UGVState(a.ugv_node))

    # ------------------------------------------------------------------ queries
    @property
    def pending(self) -> tuple[str, ...]:
        """Targets not served yet, in the instance's node order."""
        return tuple(n for n in mission_targets(self.instance) if n not in self.served)

    @property
    def done(self) -> bool:
        """True when every target is served and the UAV is docked (the mission can end)."""
        return not self.pending and isinstance(self.uav, Docked)

    def uav_position(self) -> tuple[float, float]:
        """The UAV's (x, y): its own when flying or grounded, the UGV's node when docked."""
        if isinstance(self.uav, Docked):
            n = self.instance.node(self.uav.node)
            return n.x, n.y
        return self.uav.x, self.uav.y

    def ugv_position(self) -> tuple[float, float]:
        """The UGV's (x, y)."""
        return ugv_position(self.instance, self.ugv)

    def planning_instance(self) -> Instance:
        """The instance a solver plans the rest of the mission from.

        The UAV starts docked where it is with the charge it has; the targets already served
        are ``served``. Only a docked state has one.

        Raises
        ------
        InstanceError
            On ``agents.uav.state`` when the UAV is airborne or grounded (a replanner's job:
            ``coroute replan``), and whatever the instance's own checks find (a pending
            target that no sortie from here can serve).
        """
        if not isinstance(self.uav, Docked):
            raise InstanceError("agents.uav.state",
                                f"the UAV is {self.uav.state}; solvers plan from a UAV docked on the UGV "
                                "(use a replanner: coroute replan)")
        agents = Agents(self.uav.node, self.uav.node, "docked", min(self.uav.energy_j, self.instance.uav.battery_j))
        return self.instance.replace(agents=agents, served=tuple(sorted(self.served)))

    def resolve_instance(self, energy_share: float = 1.0) -> Instance:
        """The instance a re-solve mid-mission plans on: :meth:`planning_instance`, adjusted.

        What the simulator and the mission manager both solve when they re-plan the pending
        targets from a docked UAV (receding horizon, inserted targets).

        Parameters
        ----------
        energy_share
            The re-planned sorties may use this share of the usable energy ``alpha * E``
            (the instance's safety factor is scaled by it; 1 leaves it as it is).

        Raises
        ------
        InstanceError
            As :meth:`planning_instance`.
        """
        instance = self.planning_instance()
        if energy_share != 1.0:
            uav = replace(instance.uav, safety_factor=instance.uav.safety_factor * energy_share)
            instance = instance.replace(uav=uav)
        return instance

    # ------------------------------------------------------------------ updates
    def replace(self, **changes) -> LiveState:
        """A validated copy with some fields changed."""
        return replace(self, **changes)

    def serve(self, nodes: Iterable[str]) -> LiveState:
        """The same state with ``nodes`` served too (ids that are not pending targets are ignored)."""
        pending = set(self.pending)
        new = {n for n in nodes if n in pending}
        return self if not new else replace(self, served=self.served | new)

    def with_targets(self, added: Iterable[Node] = (), removed: Iterable[str] = ()) -> LiveState:
        """The mission with AOIs inserted (new :class:`Node` s of kind ``"aoi"``) or withdrawn (ids).

        A withdrawn AOI that was already served stays in the accounts (it was served); one
        that was pending simply leaves the mission.

        Raises
        ------
        InstanceError
            Naming the node: an inserted id already in use, an inserted node that is not an
            AOI, a withdrawn id that is not a pending AOI, or an inserted AOI that no sortie
            can serve.
        """
        added, removed = tuple(added), set(removed)
        inst = self.instance
        for node in added:
            if not isinstance(node, Node) or node.kind != "aoi":
                raise InstanceError(f"nodes.{getattr(node, 'id', node)}", "only AOIs can be inserted mid-mission")
            if node.id in inst.index:
                raise InstanceError(f"nodes.{node.id}", "an inserted AOI needs an id of its own (this one is taken)")
        pending = set(self.pending)
        for node_id in removed:
            if node_id not in inst.index or inst.node(node_id).kind != "aoi":
                raise InstanceError(f"nodes.{node_id}", "only AOIs of the mission can be withdrawn")
        keep = tuple(n for n in inst.nodes if not (n.id in removed and n.id in pending))
        return replace(self, instance=inst.replace(nodes=keep + added))


# ----------------------------------------------------------------------------- targets
def mission_targets(instance: Instance) -> tuple[str, ...]:
    """Every target of the mission, served or not: the AOIs, then the RNPs where they are targets.

    (``Instance.target_indices`` leaves the served ones out.) The simulator's and the mission
    manager's accounts serve each of these once and list the rest as pending.
    """
    rnps = instance.rnp_indices if instance.rnp_targets else ()
    return tuple(instance.nodes[i].id for i in (*instance.aoi_indices, *rnps))


def is_target(instance: Instance, node: str | None) -> bool:
    """True when ``node`` is a target of the mission (an AOI, or an RNP where RNPs are targets)."""
    if node is None or node not in instance.index:
        return False
    kind = instance.node(node).kind
    return kind == "aoi" or (kind == "rnp" and instance.rnp_targets)

