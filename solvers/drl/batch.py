"""Batches of instances as tensors: what the environment and the policy read.

A :class:`Batch` holds ``B`` instances of one size (``R`` RNPs, ``U`` AOIs) with their
nodes in the policy's order -- the RNPs first (ascending :attr:`Instance.rnp_indices`), then
the AOIs -- so node ``j < R`` is an RNP and node ``j >= R`` an AOI. Plain road nodes are never
actions and are dropped; they live on only in the road distances and the path covers.

Two ways to build one:

- :func:`from_instances`, from :class:`coroute.Instance` objects of any family (what the
  solvers and the agreement test use);
- :func:`paper_batch`, straight in torch for the ``paper`` family, whose road is fixed: the
  same distribution as :func:`coroute.generate.paper` (RNP choice, AOI discs, rounding to
  0.01 mi, uniform depot), vectorised for training. It skips the generator's rejection of
  coincident points (an event of probability ~1e-6 per instance) and does not reproduce its
  seeds; :func:`to_instances` turns such a batch back into exact coroute instances.

Times are float64 seconds so that the environment's mission time matches the evaluator's
to rounding.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from functools import lru_cache

import numpy as np
import torch

from coroute import Instance, Mission, Node
from coroute.generate import (
    KM_TO_MI,
    MILE_M,
    PAPER_AOI_RADIUS_KM,
    PAPER_RECHARGE,
    PAPER_UAV,
    PAPER_UGV,
    paper_road_data,
    parse_size,
)
from coroute.generate import paper as paper_instance
from coroute.tables import (
    ENERGY_TOLERANCE,
    SortieRule,
    Tables,
    flight_energy,
    recharge_time,
    sortie_energies,
    within_budget,
)

DTYPE = torch.float64


@dataclass(frozen=True)
class Batch:
    """``B`` same-size instances as tensors (RNPs first, then AOIs; ``M = R + U`` nodes).

    Attributes
    ----------
    features
        ``[B, M, 3]`` float32 model input: x, y (metres from the batch element's lower-left
        corner, divided by the UAV's full-battery range ``v_a * alpha E / P``) and is_rnp.
    fly
        ``[B, M, M]`` UAV flight seconds.
    drive
        ``[B, R, R]`` UGV shortest-road seconds between RNPs.
    cover
        ``[B, R, R, R]`` bool: RNP ``k`` lies on the shortest road path from ``s`` to ``r``
        (both ends included).
    target
        ``[B, M]`` bool: nodes that must be covered (AOIs; RNPs too with ``rnp_targets``).
    start
        ``[B]`` index (``< R``) of the start RNP, where sortie 1 takes off
        (:attr:`coroute.Instance.start_index`; the depot unless the mission is under way).
    rule
        The :class:`coroute.tables.SortieRule` of each instance, every field a ``[B]`` float64
        tensor: the environment applies the core's rules (:func:`coroute.tables.sortie_energies`,
        :func:`~coroute.tables.flight_energy`, :func:`~coroute.tables.recharge_time`, the limits
        with the evaluator's tolerance) to it.
    hop_ok
        ``[B, R, R]`` bool: an empty sortie ``s -> r`` fits a full battery.
    hop_dist
        ``[B, R, R]`` seconds (duration + recharge) of the cheapest chain of such hops.
    serve_node
        ``[B, R, M]`` bool: one full-battery sortie from RNP ``r`` can fly over node ``j``.
    serve_rnp
        ``[B, R, R]`` bool: one full-battery empty hop from ``r`` covers RNP ``k`` by road.
    nearest_rnp
        ``[B, M]`` flight seconds from each node to its nearest RNP.
    node_map
        ``[B, M]`` int64: the coroute node index of each node (``-1`` when unknown).
    paper_rnp, paper_aoi_m
        Only in a :func:`paper_batch`: ``[B, G]`` the road indices of the RNPs and ``[B, U, 2]``
        the AOI positions (metres), from which :func:`to_instances` rebuilds the instances.
    """

    features: torch.Tensor
    fly: torch.Tensor
    drive: torch.Tensor
    cover: torch.Tensor
    target: torch.Tensor
    start: torch.Tensor
    rule: SortieRule
    hop_ok: torch.Tensor
    hop_dist: torch.Tensor
    serve_node: torch.Tensor
    serve_rnp: torch.Tensor
    nearest_rnp: torch.Tensor
    node_map: torch.Tensor
    paper_rnp: torch.Tensor | None = None
    paper_aoi_m: torch.Tensor | None = None

    @property
    def size(self) -> int:
        return self.fly.shape[0]

    @property
    def n_rnp(self) -> int:
        return self.drive.shape[1]

    @property
    def n_nodes(self) -> int:
        return self.fly.shape[1]

    @property
    def waits_free(self) -> bool:
        """No instance of the batch spends energy waiting for the UGV (``P_wait = 0``, as on the paper family)."""
        return bool((self.rule.wait_power_w == 0).all())

    def rule_for(self, dims: int) -> SortieRule:
        """:attr:`rule` with each field shaped ``[B, 1, ...]`` to broadcast against ``dims``-dimensional tensors."""
        shape = (-1,) + (1,) * (dims - 1)
        return SortieRule(*(t.view(shape) for t in self.rule))

    def energy(self, fly: torch.Tensor, drive: torch.Tensor) -> torch.Tensor:
        """The sortie energy (:func:`coroute.tables.sortie_energies`); ``fly``/``drive`` lead with the batch."""
        return _sortie_energies(self.rule_for(max(fly.dim(), drive.dim())), fly, drive)

    def flight_energy(self, fly: torch.Tensor) -> torch.Tensor:
        """The energy of the flight alone, no wait (:func:`coroute.tables.flight_energy`)."""
        return flight_energy(self.rule_for(fly.dim()), fly)

    def recharge(self, refill: torch.Tensor) -> torch.Tensor:
        """The recharge time that refills ``refill`` joules (:func:`coroute.tables.recharge_time`)."""
        return recharge_time(self.rule_for(refill.dim()), refill)

    def to_fields(self) -> dict:
        """The batch's fields by name (its rule as a dict by field name), for :meth:`from_fields`."""
        return {f.name: v._asdict() if isinstance(v := getattr(self, f.name), SortieRule) else v for f in fields(self)}

    def _map(self, function) -> Batch:
        """The batch with ``function`` applied to every tensor."""
        def apply(value):
            return SortieRule(*map(function, value)) if isinstance(value, SortieRule) else function(value)

        return replace(self, **{f.name: apply(v) for f in fields(self) if (v := getattr(self, f.name)) is not None})

    @classmethod
    def from_fields(cls, state: dict) -> Batch:
        """A batch from its fields (as :meth:`to_fields` gives them and training checkpoints store them).

        Also reads the fields of batches saved before the core's rule record existed (``depot``
        and seven scalar tensors instead of ``start`` and ``rule``, no ``nearest_rnp``), so that
        training runs checkpointed then go on.
        """
        state = dict(state)
        if isinstance(state.get("rule"), dict):
            state["rule"] = SortieRule(**state["rule"])
        elif "rule" not in state:
            tolerance = 1 + ENERGY_TOLERANCE
            limit, first_limit = state.pop("usable"), state.pop("first_usable")
            state["rule"] = SortieRule(
                power_w=state.pop("power"), wait_power_w=state.pop("wait_power"), fixed_s=state.pop("fixed"),
                s_per_j=1.0 / state.pop("rate"), usable_j=limit / tolerance, first_usable_j=first_limit / tolerance,
                first_deficit_j=state.pop("deficit"), limit_j=limit, first_limit_j=first_limit)
            state["start"] = state.pop("depot")
        if "nearest_rnp" not in state:
            state["nearest_rnp"] = state["fly"][:, :, : state["drive"].shape[1]].min(dim=2).values
        return cls(**state)

    def to(self, device) -> Batch:
        """The batch on ``device``."""
        return self._map(lambda t: t.to(device))

    def repeat(self, times: int) -> Batch:
        """Each instance repeated ``times`` times in a row (for sampling many rollouts).

        A batch of one instance is expanded without copying (every row is a view of it).
        """
        if self.size == 1:
            return self._map(lambda t: t.expand(times, *t.shape[1:]))
        return self._map(lambda t: t.repeat_interleave(times, dim=0))

    def select(self, index) -> Batch:
        """The sub-batch of rows ``index``."""
        return self._map(lambda t: t[index])


def _sortie_energies(rule: SortieRule, fly: torch.Tensor, drive: torch.Tensor) -> torch.Tensor:
    """:func:`coroute.tables.sortie_energies` on tensors, through numpy views of them (no copy on the CPU)."""
    as_array = lambda t: t.detach().cpu().numpy()  # noqa: E731
    energy = sortie_energies(SortieRule(*map(as_array, rule)), as_array(fly), as_array(drive))
    return torch.from_numpy(np.asarray(energy, dtype=np.float64)).to(fly.device)


def _derive(fly: torch.Tensor, drive: torch.Tensor, cover: torch.Tensor, rule: SortieRule):
    """Full-battery hop feasibility, hop distances and which targets each RNP can serve."""
    n_rnp = drive.shape[1]
    rule3 = SortieRule(*(t.view(-1, 1, 1) for t in rule))
    fly_rr = fly[:, :n_rnp, :n_rnp]
    hop_energy = _sortie_energies(rule3, fly_rr, drive)
    hop_ok = within_budget(rule3, hop_energy)
    hop_cost = torch.maximum(fly_rr, drive) + recharge_time(rule3, hop_energy)
    dist = torch.where(hop_ok, hop_cost, torch.full_like(hop_cost, math.inf))
    eye = torch.eye(n_rnp, dtype=torch.bool, device=fly.device).expand_as(dist)
    dist = torch.where(eye, torch.zeros_like(dist), dist)
    for k in range(n_rnp):  # Floyd-Warshall, batched
        dist = torch.minimum(dist, dist[:, :, k : k + 1] + dist[:, k : k + 1, :])
    # Node j flown over from r: fly r -> j -> r', UGV r -> r'.
    via = fly[:, :n_rnp, :].unsqueeze(-1) + fly[:, :, :n_rnp].unsqueeze(1)  # [B, R, M, R']
    rule4 = SortieRule(*(t.view(-1, 1, 1, 1) for t in rule))
    serve_node = within_budget(rule4, _sortie_energies(rule4, via, drive.unsqueeze(2))).any(-1)
    serve_rnp = (hop_ok.unsqueeze(-1) & cover).any(2)
    return hop_ok, dist, serve_node, serve_rnp


def _features(xy: torch.Tensor, n_rnp: int, range_m: torch.Tensor) -> torch.Tensor:
    corner = xy.min(dim=1, keepdim=True).values
    scaled = (xy - corner) / range_m.view(-1, 1, 1)
    is_rnp = torch.zeros(xy.shape[:2] + (1,), dtype=xy.dtype, device=xy.device)
    is_rnp[:, :n_rnp] = 1.0
    return torch.cat([scaled, is_rnp], dim=-1).float()


def _assemble(xy, fly, drive, cover, target, start, rule: SortieRule, speed, node_map, paper_rnp=None,
              paper_aoi_m=None) -> Batch:
    n_rnp = drive.shape[1]
    hop_ok, dist, serve_node, serve_rnp = _derive(fly, drive, cover, rule)
    range_m = speed * rule.usable_j / rule.power_w  # a full battery's flight, in metres
    return Batch(
        features=_features(xy, n_rnp, range_m), fly=fly, drive=drive, cover=cover, target=target, start=start,
        rule=rule, hop_ok=hop_ok, hop_dist=dist, serve_node=serve_node, serve_rnp=serve_rnp,
        nearest_rnp=fly[:, :, :n_rnp].min(dim=2).values, node_map=node_map, paper_rnp=paper_rnp,
        paper_aoi_m=paper_aoi_m,
    )


def _order(instance: Instance) -> list[int]:
    return list(instance.rnp_indices) + list(instance.aoi_indices)


def from_instances(instances, device="cpu") -> Batch:
    """A batch of coroute instances that share their numbers of RNPs and AOIs.

    Raises
    ------
    ValueError
        When the instances differ in size.
    """
    instances = list(instances)
    sizes = {(len(i.rnp_indices), len(i.aoi_indices)) for i in instances}
    if len(sizes) != 1:
        raise ValueError(f"a batch needs instances of one size (got (RNPs, AOIs) in {sorted(sizes)})")
    n_rnp, _ = sizes.pop()
    xy, fly, drive, cover, target, node_map, start, speed, rules = [], [], [], [], [], [], [], [], []
    for inst in instances:
        order = _order(inst)
        rnps = list(inst.rnp_indices)
        xy.append(inst.xy[order])
        fly.append(inst.fly_m[np.ix_(order, order)] / inst.uav.speed_mps)
        drive.append(inst.drive_m[np.ix_(rnps, rnps)] / inst.ugv.speed_mps)
        masks = Tables.of(inst).path_mask
        cover.append([[[bool(masks[s][r] >> k & 1) for k in rnps] for r in rnps] for s in rnps])
        targets = set(inst.target_indices)  # the pending ones: served targets are not
        target.append([j in targets for j in order])
        node_map.append(order)
        start.append(rnps.index(inst.start_index))
        speed.append(inst.uav.speed_mps)
        rules.append(SortieRule.of(inst))
    f64 = lambda v: torch.as_tensor(np.asarray(v, dtype=float), dtype=DTYPE, device=device)  # noqa: E731
    return _assemble(
        xy=f64(xy), fly=f64(fly), drive=f64(drive),
        cover=torch.as_tensor(np.asarray(cover, dtype=bool).reshape(len(instances), n_rnp, n_rnp, n_rnp),
                              device=device),
        target=torch.as_tensor(np.asarray(target, dtype=bool).reshape(len(instances), -1), device=device),
        start=torch.as_tensor(start, dtype=torch.int64, device=device),
        rule=SortieRule(*(f64(column) for column in zip(*rules, strict=True))), speed=f64(speed),
        node_map=torch.as_tensor(np.asarray(node_map, dtype=np.int64).reshape(len(instances), -1), device=device),
    )


# ---------------------------------------------------------------------------- paper family, in torch
@dataclass(frozen=True)
class _PaperRoad:
    template: Instance  # every road node an RNP: supplies positions, roads and road distances
    road_m: np.ndarray  # [28, 2] metres
    centres_km: np.ndarray  # [28, 2] RNP candidate positions (km), by road index
    mandatory: tuple[int, ...]
    drive_s: np.ndarray  # [28, 28]
    cover: np.ndarray  # [28, 28, 28] bool


@lru_cache(maxsize=1)
def _paper_road() -> _PaperRoad:
    nodes_h, _, candidates, mandatory = paper_road_data()
    template = paper_instance(f"U1G{len(candidates)}", 0)
    road = [i for i in range(len(template.nodes)) if template.nodes[i].on_road]
    masks = Tables.of(template).path_mask
    cover = np.array([[[bool(masks[s][r] >> k & 1) for k in road] for r in road] for s in road])
    return _PaperRoad(
        template=template,
        road_m=np.asarray(nodes_h, dtype=float) / 100 * MILE_M,
        centres_km=np.asarray(candidates, dtype=float),
        mandatory=tuple(mandatory),
        drive_s=template.drive_m[np.ix_(road, road)] / PAPER_UGV.speed_mps,
        cover=cover,
    )


def paper_batch(size: str, count: int, generator: torch.Generator, device="cpu") -> Batch:
    """``count`` instances of the paper family (``size`` = ``"U<n>G<m>"``), drawn in torch.

    Parameters
    ----------
    size
        The paper size string.
    count
        Batch size.
    generator
        The torch random generator (CPU) that every draw uses: same state, same batch.
    device
        Where the returned tensors live.
    """
    n_aoi, n_rnp = parse_size(size)
    road = _paper_road()
    n_road = len(road.road_m)
    optional = torch.tensor([i for i in range(n_road) if i not in road.mandatory])
    pick = torch.rand(count, len(optional), generator=generator).argsort(dim=1)[:, : n_rnp - len(road.mandatory)]
    chosen = torch.cat([torch.tensor(road.mandatory).expand(count, -1), optional[pick]], dim=1)
    rnp = chosen.sort(dim=1).values  # [B, G] road indices, ascending
    # AOIs: U of the G*U disc points, uniformly without replacement: slot // U is the centre.
    slot = torch.rand(count, n_rnp * n_aoi, generator=generator).argsort(dim=1)[:, :n_aoi] // n_aoi
    centre = torch.as_tensor(road.centres_km)[rnp.gather(1, slot)]  # [B, U, 2] km
    radius = PAPER_AOI_RADIUS_KM * torch.rand(count, n_aoi, generator=generator, dtype=DTYPE).sqrt()
    theta = 2 * math.pi * torch.rand(count, n_aoi, generator=generator, dtype=DTYPE)
    aoi_km = centre + torch.stack([radius * theta.cos(), radius * theta.sin()], dim=-1)
    aoi_m = torch.round(aoi_km * KM_TO_MI * 100) / 100 * MILE_M
    depot = torch.randint(n_rnp, (count,), generator=generator)

    road_m = torch.as_tensor(road.road_m, dtype=DTYPE)
    xy = torch.cat([road_m[rnp], aoi_m], dim=1)
    fly = torch.cdist(xy, xy) / PAPER_UAV.speed_mps
    drive_all = torch.as_tensor(road.drive_s, dtype=DTYPE)
    drive = drive_all[rnp.unsqueeze(2), rnp.unsqueeze(1)]
    cover_all = torch.as_tensor(road.cover)
    cover = cover_all[rnp[:, :, None, None], rnp[:, None, :, None], rnp[:, None, None, :]]
    target = torch.ones(count, n_rnp + n_aoi, dtype=torch.bool)
    full = lambda v: torch.full((count,), float(v), dtype=DTYPE)  # noqa: E731
    batch = _assemble(
        xy=xy, fly=fly, drive=drive, cover=cover, target=target, start=depot, paper_rnp=rnp, paper_aoi_m=aoi_m,
        rule=SortieRule(*map(full, SortieRule.of(road.template))), speed=full(PAPER_UAV.speed_mps),
        node_map=torch.full((count, n_rnp + n_aoi), -1, dtype=torch.int64),
    )
    return batch.to(device) if str(device) != "cpu" else batch


def to_instances(batch: Batch, name: str = "drl-paper") -> list[Instance]:
    """The coroute instances of a :func:`paper_batch` (node ids as :func:`coroute.generate.paper` names them).

    Raises
    ------
    ValueError
        When ``batch`` was not drawn by :func:`paper_batch` (it lacks the road indices).
    """
    if batch.paper_rnp is None or batch.paper_aoi_m is None:
        raise ValueError("to_instances needs a batch drawn by paper_batch (this one has no paper_rnp/paper_aoi_m)")
    road = _paper_road()
    rnp_rows, aoi_rows = batch.paper_rnp.tolist(), batch.paper_aoi_m.tolist()
    template = road.template
    out = []
    for b, (rnps, aois) in enumerate(zip(rnp_rows, aoi_rows, strict=True)):
        chosen = set(rnps)
        nodes = [Node(f"{'R' if k in chosen else 'N'}{k}", "rnp" if k in chosen else "road", n.x, n.y)
                 for k, n in enumerate(template.nodes[: len(road.road_m)])]
        ids = {template.nodes[k].id: nodes[k].id for k in range(len(nodes))}
        nodes += [Node(f"A{k}", "aoi", x, y) for k, (x, y) in enumerate(aois)]
        roads = tuple(type(r)(ids[r.a], ids[r.b], r.length_m) for r in template.roads)
        depot = nodes[rnps[int(batch.start[b])]].id
        out.append(Instance(tuple(nodes), roads, depot, PAPER_UAV, PAPER_UGV, PAPER_RECHARGE, rnp_targets=True,
                            mission=Mission(f"{name}-{b:04d}", "paper", None)))
    return out
