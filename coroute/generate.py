"""Instance families: seeded, deterministic generators of :class:`coroute.Instance`.

Four families, as ``docs/model.md`` ("Instance families") defines them and ``docs/families.md``
documents them in full (parameters, constants, the exact order of the random draws):

- :func:`paper` -- the distribution behind the paper's Tables I and II (``U15G5`` ...
  ``U75G25``) on the fixed Y-shaped road of ``coroute/data``;
- :func:`field` -- the outdoor trial: a 50 m x 50 m field, 6 AOIs, 5 RNPs;
- :func:`rarp` -- the replanner study: three fixed scenarios of 10 AOIs and 8 RNPs, each
  with two remote AOIs whose shortest serving sortie is long, yet within the 90 s budget
  when the UAV flies 15 % slower than planned (the paper's disturbance);
- :func:`uniform` -- a square map with a random road tree or a road grid, for tests and
  scaling studies.

Every generator draws from one ``numpy.random.default_rng`` stream in a documented order,
so the same arguments give an equal instance on every machine. :data:`FAMILIES` names
them, and :func:`generate` builds a suite of ``count`` instances whose k-th uses seed
``seed + k``.
"""

from __future__ import annotations

import csv
import itertools
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from importlib import resources

import numpy as np

from .model import UAV, UGV, Instance, InstanceError, Mission, Node, Recharge, Road

__all__ = [
    "FAMILIES", "Family", "FEET_M", "MILE_M", "KM_TO_MI", "PAPER_SIZES", "field", "generate",
    "paper", "paper_road_data", "parse_size", "rarp", "uniform",
]

#: One statute mile and one foot, in metres.
MILE_M = 1609.344
FEET_M = 0.3048
#: The km -> mile factor of the authors' code (kept as they wrote it, not 1000 / MILE_M).
KM_TO_MI = 0.62137

#: The five sizes of the paper's Tables I and II.
PAPER_SIZES = ("U15G5", "U30G10", "U45G15", "U60G20", "U75G25")

# ---------------------------------------------------------------------------- constants
#: Paper family: UAV 33 ft/s, UGV 15 ft/s, E = 287,700 J, P = 198 W, landed waits.
PAPER_UAV = UAV(speed_mps=33 * FEET_M, battery_j=287_700.0, power_w=198.0, wait_power_w=0.0, safety_factor=1.0)
PAPER_UGV = UGV(speed_mps=15 * FEET_M)
PAPER_RECHARGE = Recharge(fixed_s=0.0, rate_w=311.0)
#: Radius (km) of the disc around each chosen RNP in which AOI candidates are drawn.
PAPER_AOI_RADIUS_KM = 7.0

#: Field trial (X500 quadrotor, Clearpath Husky): endurance E / P = 100 s, alpha = 0.9,
#: hovering waits, a fixed 30 s (simulated) recharge. The paper gives no speeds; these
#: are a cautious PX4 offboard cruise and a Nav2 field speed of the Husky, at which a
#: random 6-AOI field needs two sorties, as the trial did (see docs/families.md).
FIELD_UAV = UAV(speed_mps=1.0, battery_j=30_000.0, power_w=300.0, wait_power_w=300.0, safety_factor=0.9)
FIELD_UGV = UGV(speed_mps=0.5)
FIELD_RECHARGE = Recharge(fixed_s=30.0, rate_w=math.inf)
FIELD_SIDE_M = 50.0
#: The field's road (metres): a track along the south edge with a spur to the north.
#: ``(x, y, is_rnp)`` by road index; the spur leaves the track at index 2.
FIELD_ROAD = ((2.0, 2.0, True), (14.0, 2.0, False), (26.0, 2.0, True), (38.0, 2.0, False),
              (48.0, 2.0, True), (26.0, 16.0, True), (26.0, 30.0, True))
FIELD_EDGES = ((0, 1), (1, 2), (2, 3), (3, 4), (2, 5), (5, 6))
FIELD_DEPOT = 0
FIELD_N_AOI = 6
#: AOIs keep this clearance (m) from the road and from each other.
FIELD_CLEARANCE_M = 3.0

#: Replanner study (PX4 SITL UAV, Husky in Gazebo): endurance 100 s, alpha = 0.9, hovering
#: waits, fixed 30 s recharge; a 150 m x 150 m world.
RARP_UAV = UAV(speed_mps=2.0, battery_j=30_000.0, power_w=300.0, wait_power_w=300.0, safety_factor=0.9)
RARP_UGV = UGV(speed_mps=1.0)
RARP_RECHARGE = Recharge(fixed_s=30.0, rate_w=math.inf)
RARP_SIDE_M = 150.0
#: A cross of roads: an east-west track at y = 75 and a north-south one at x = 70.
RARP_ROAD = ((10.0, 75.0, True), (40.0, 75.0, True), (70.0, 75.0, True), (100.0, 75.0, True),
             (130.0, 75.0, True), (70.0, 105.0, True), (70.0, 135.0, True), (70.0, 45.0, False),
             (70.0, 15.0, True))
RARP_EDGES = ((0, 1), (1, 2), (2, 3), (3, 4), (2, 5), (5, 6), (2, 7), (7, 8))
RARP_SCENARIOS = (0, 1, 2)
RARP_N_AOI = 10
#: Of the 10 AOIs, this many are "remote": the shortest sortie that serves one flies between
#: RARP_REMOTE_MIN_S and RARP_REMOTE_MAX_S; the others' shortest serving sortie is shorter.
#: At the paper's disturbed cruise (0.85 x planned) 72 s of planned flight take 84.7 s, which
#: leaves room in the 90 s budget for the arrival dwells and the gusts: every target stays
#: servable in the disturbed world, while plans that pack AOIs near the budget have sorties
#: above RARP_RISKY_S (the paper's risky level).
RARP_N_REMOTE = 2
RARP_RISKY_S = 80.0
RARP_REMOTE_MIN_S = 64.0
RARP_REMOTE_MAX_S = 72.0
RARP_CLEARANCE_M = 5.0

#: Uniform family defaults: the paper's vehicles on a ``side_m`` square.
UNIFORM_ROADS = ("tree", "grid")

#: How many times a generator redraws before it gives up.
MAX_ATTEMPTS = 1000

_SIZE = re.compile(r"U(\d+)G(\d+)")


# ---------------------------------------------------------------------------- helpers
def parse_size(size: str) -> tuple[int, int]:
    """The ``(U, G)`` of a size string ``"U<n>G<m>"`` (``"U15G5"`` -> ``(15, 5)``).

    Raises
    ------
    ValueError
        When ``size`` is not of that form.
    """
    match = _SIZE.fullmatch(size.strip()) if isinstance(size, str) else None
    if match is None:
        raise ValueError(f"malformed size {size!r}: expected 'U<number of AOIs>G<number of RNPs>', e.g. 'U15G5'")
    return int(match.group(1)), int(match.group(2))


def _read_csv(name: str) -> list[dict[str, str]]:
    text = resources.files("coroute").joinpath("data", name).read_text(encoding="utf-8")
    return list(csv.DictReader(text.splitlines()))


def paper_road_data() -> tuple[list[tuple[int, int]], list[tuple[int, int]], list[tuple[float, float]], list[int]]:
    """The paper family's fixed road, as :func:`paper` reads it from ``coroute/data``.

    Returns
    -------
    (nodes, edges, candidates, mandatory)
        Road node positions (integer hundredths of a mile, by road index), road edges (pairs
        of road indices), the RNP candidates' positions (km, by road index) and the road
        indices of the candidates every instance includes.
    """
    nodes = [(round(float(r["x_mi"]) * 100), round(float(r["y_mi"]) * 100))
             for r in sorted(_read_csv("paper_road_nodes.csv"), key=lambda r: int(r["node"]))]
    edges = [(int(r["u"]), int(r["v"])) for r in _read_csv("paper_road_edges.csv")]
    rows = _read_csv("paper_rnp_candidates_km.csv")
    candidates = [(float(r["x_km"]), float(r["y_km"])) for r in rows]
    mandatory = [i for i, r in enumerate(rows) if r["mandatory"].strip() == "1"]
    return nodes, edges, candidates, mandatory


def _km_to_hundredth_mile(xy_km: np.ndarray) -> np.ndarray:
    """Integer hundredths of a mile of km coordinates: ``round(km * 0.62137, 2)`` exactly."""
    return np.rint(np.asarray(xy_km) * KM_TO_MI * 100).astype(np.int64)


def _segment_distance(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from each point to the segment ``a``-``b``."""
    ab = b - a
    t = np.clip(((points - a) @ ab) / float(ab @ ab), 0.0, 1.0)
    return np.hypot(*(points - (a + t[:, None] * ab)).T)


def _road_distance(points: np.ndarray, road_xy: np.ndarray, edges) -> np.ndarray:
    """Distance from each point to the nearest road segment."""
    return np.min([_segment_distance(points, road_xy[i], road_xy[j]) for i, j in edges], axis=0)


def _min_pairwise(points: np.ndarray) -> float:
    if len(points) < 2:
        return math.inf
    d = np.hypot(points[:, None, 0] - points[None, :, 0], points[:, None, 1] - points[None, :, 1])
    return float(d[np.triu_indices(len(points), 1)].min())


def _road_instance(road, edges, aoi_xy, depot: int, uav: UAV, ugv: UGV, recharge: Recharge,
                   rnp_targets: bool, mission: Mission) -> Instance:
    """An instance from road nodes ``(x, y, is_rnp)`` (ids ``R<k>``/``N<k>``) and AOIs ``A<k>``."""
    ids = [f"{'R' if is_rnp else 'N'}{k}" for k, (_, _, is_rnp) in enumerate(road)]
    nodes = [Node(ids[k], "rnp" if is_rnp else "road", x, y) for k, (x, y, is_rnp) in enumerate(road)]
    nodes += [Node(f"A{k}", "aoi", float(x), float(y)) for k, (x, y) in enumerate(aoi_xy)]
    roads = tuple(Road(ids[i], ids[j]) for i, j in edges)
    return Instance(tuple(nodes), roads, ids[depot], uav, ugv, recharge, rnp_targets=rnp_targets, mission=mission)


def _check_seed(seed) -> int:
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer (got {seed!r})")
    return int(seed)


# ---------------------------------------------------------------------------- paper
def paper(size: str = "U15G5", seed: int = 0) -> Instance:
    """One instance of the paper's benchmark distribution.

    Parameters
    ----------
    size
        ``"U<n>G<m>"``: n AOIs and m RNPs, ``1 <= n`` and ``3 <= m <= 28`` (the paper's
        sizes are :data:`PAPER_SIZES`).
    seed
        Seed of ``numpy.random.default_rng``.

    Returns
    -------
    Instance
        Named ``"<size>-<seed:04d>"`` (``"U15G5-0007"``), family ``"paper"``.

    Notes
    -----
    The road is the Y-shaped 28-node tree of ``coroute/data`` (miles, converted at
    1 mi = 1609.344 m). The draws, in this order, from ``rng = default_rng(seed)``:

    1. ``others = rng.choice(25, G - 3, replace=False)``: indices into the 25
       non-mandatory RNP candidates (ascending road index). The RNPs are those plus the
       three branch ends (road nodes 6, 17, 27), taken in ascending road index.
    2. AOIs, repeated until accepted: for each RNP in ascending road index,
       ``u = rng.random(U)`` then ``theta = rng.random(U)``; candidate k is the RNP's km
       position plus ``7 sqrt(u_k) (cos 2 pi theta_k, sin 2 pi theta_k)``. The pool is
       these G*U points in that order, less any equal to an RNP;
       ``pick = rng.choice(len(pool), U, replace=False)`` gives AOIs ``A0 ... A{U-1}`` in
       pick order, converted to miles (``round(km * 0.62137, 2)``). The draw is rejected
       (and step 2 repeated) if two AOIs, or an AOI and any road node, coincide.
    3. ``depot = rng.integers(G)``: index into the RNPs in ascending road index.

    Node ids: ``R<road index>`` for RNPs, ``N<road index>`` for the other road nodes,
    ``A<k>`` for AOIs; nodes are listed road index order, then AOIs.
    """
    try:
        n_aoi, n_rnp = parse_size(size)
    except ValueError as error:
        raise ValueError(f"paper: {error}") from None
    seed = _check_seed(seed)
    road_h, edges, candidates, mandatory = paper_road_data()
    if n_aoi < 1:
        raise ValueError(f"size {size!r}: the paper family needs at least 1 AOI")
    if not len(mandatory) <= n_rnp <= len(candidates):
        raise ValueError(f"size {size!r}: the paper family needs {len(mandatory)} to {len(candidates)} RNPs")
    rng = np.random.default_rng(seed)

    optional = [i for i in range(len(candidates)) if i not in mandatory]
    drawn = rng.choice(len(optional), n_rnp - len(mandatory), replace=False)
    rnps = sorted(mandatory + [optional[int(k)] for k in drawn])
    centres = np.array([candidates[i] for i in rnps])

    road_set = set(road_h)
    rnp_km = {tuple(c) for c in centres.tolist()}
    for _ in range(MAX_ATTEMPTS):
        pool = []
        for centre in centres:
            u = rng.random(n_aoi)
            theta = rng.random(n_aoi)
            r = PAPER_AOI_RADIUS_KM * np.sqrt(u)
            pool.append(centre + np.column_stack((r * np.cos(2 * np.pi * theta), r * np.sin(2 * np.pi * theta))))
        pool = np.concatenate(pool)
        pool = pool[[tuple(p) not in rnp_km for p in pool.tolist()]]
        pick = rng.choice(len(pool), n_aoi, replace=False)
        aoi_h = [tuple(p) for p in _km_to_hundredth_mile(pool[pick]).tolist()]
        if len(set(aoi_h)) == n_aoi and road_set.isdisjoint(aoi_h):
            break
    else:  # pragma: no cover - needs a vanishingly unlikely run of coincidences
        raise RuntimeError(f"paper {size} seed {seed}: no AOI draw without coincident points in {MAX_ATTEMPTS} tries")
    depot = rnps[int(rng.integers(n_rnp))]

    to_m = lambda h: h / 100 * MILE_M  # noqa: E731
    chosen = set(rnps)
    road = [(to_m(x), to_m(y), k in chosen) for k, (x, y) in enumerate(road_h)]
    aoi_xy = [(to_m(x), to_m(y)) for x, y in aoi_h]
    mission = Mission(f"{size.strip()}-{seed:04d}", "paper", seed)
    return _road_instance(road, edges, aoi_xy, depot, PAPER_UAV, PAPER_UGV, PAPER_RECHARGE, True, mission)


# ---------------------------------------------------------------------------- field
def _best_single_sortie_s(road_xy: np.ndarray, rnp_rows: list[int], drive_m: np.ndarray, depot_row: int,
                          aoi_xy: np.ndarray, uav: UAV, ugv: UGV) -> float:
    """Shortest duration ``max(fly, drive)`` of one sortie from the depot over every AOI.

    Brute force over the AOI orders, so only for a handful of AOIs.
    """
    depot_xy = road_xy[depot_row]
    orders = np.array(list(itertools.permutations(range(len(aoi_xy)))))
    pts = aoi_xy[orders]  # (orders, n, 2)
    inner = np.hypot(*np.diff(pts, axis=1).transpose(2, 0, 1)).sum(axis=1) if len(aoi_xy) > 1 else np.zeros(len(orders))
    first = np.hypot(*(pts[:, 0] - depot_xy).T)
    best = math.inf
    for row in rnp_rows:
        last = np.hypot(*(pts[:, -1] - road_xy[row]).T)
        fly = (first + inner + last).min() / uav.speed_mps
        best = min(best, max(fly, drive_m[depot_row, row] / ugv.speed_mps))
    return best


def field(seed: int = 0) -> Instance:
    """One instance of the paper's outdoor field trial.

    A 50 m x 50 m field with a fixed road: a track along the south edge, (2, 2) to
    (48, 2) m, with a spur from (26, 2) north to (26, 30) m. Its five RNPs are the two
    track ends ``R0``, ``R4``, the junction ``R2`` and the spur's middle and end ``R5``,
    ``R6``; ``N1`` and ``N3`` are plain road nodes; the depot is ``R0``. Six AOIs.
    UAV 1.0 m/s, UGV 0.5 m/s, endurance 100 s (E = 30 kJ, P = 300 W), alpha = 0.9,
    hovering waits (``P_wait = P``), fixed 30 s recharge, ``rnp_targets`` off.

    Parameters
    ----------
    seed
        Seed of ``numpy.random.default_rng``.

    Returns
    -------
    Instance
        Named ``"field-<seed:04d>"``, family ``"field"``.

    Notes
    -----
    Draws, repeated until accepted: ``xy = rng.uniform(0, 50, size=(6, 2))``, rounded to
    0.1 m, AOIs ``A0 ... A5`` in row order. A draw is rejected when an AOI lies within
    3 m of the road or of another AOI, or when one sortie could serve all six AOIs
    within the 90 s budget (the trial needed two sorties; so does every instance here).
    """
    seed = _check_seed(seed)
    rng = np.random.default_rng(seed)
    road_xy = np.array([(x, y) for x, y, _ in FIELD_ROAD])
    rnp_rows = [k for k, (_, _, is_rnp) in enumerate(FIELD_ROAD) if is_rnp]
    mission = Mission(f"field-{seed:04d}", "field", seed)
    drive_m = None
    for _ in range(MAX_ATTEMPTS):
        aoi_xy = np.round(rng.uniform(0.0, FIELD_SIDE_M, size=(FIELD_N_AOI, 2)), 1)
        if _road_distance(aoi_xy, road_xy, FIELD_EDGES).min() < FIELD_CLEARANCE_M:
            continue
        if _min_pairwise(aoi_xy) < FIELD_CLEARANCE_M:
            continue
        instance = _road_instance(FIELD_ROAD, FIELD_EDGES, aoi_xy.tolist(), FIELD_DEPOT, FIELD_UAV, FIELD_UGV,
                                  FIELD_RECHARGE, False, mission)
        if drive_m is None:
            drive_m = instance.drive_m[: len(FIELD_ROAD), : len(FIELD_ROAD)]
        usable_s = FIELD_UAV.usable_j / FIELD_UAV.power_w
        if _best_single_sortie_s(road_xy, rnp_rows, drive_m, FIELD_DEPOT, aoi_xy, FIELD_UAV, FIELD_UGV) > usable_s:
            return instance
    raise RuntimeError(f"field seed {seed}: no acceptable AOI draw in {MAX_ATTEMPTS} tries")  # pragma: no cover


# ---------------------------------------------------------------------------- rarp
def _min_serving_fly_s(points: np.ndarray, rnp_xy: np.ndarray, speed: float) -> np.ndarray:
    """For each point, the shortest flight ``a -> point -> b`` over RNPs a, b: ``2 min_a |a p|``."""
    d = np.hypot(points[:, None, 0] - rnp_xy[None, :, 0], points[:, None, 1] - rnp_xy[None, :, 1])
    return 2 * d.min(axis=1) / speed


def rarp(scenario: int = 0) -> Instance:
    """One of the three fixed scenarios of the replanner study (RARP).

    A 150 m x 150 m world with a fixed cross of roads: an east-west track at y = 75 m
    (RNPs ``R0`` ... ``R4`` at x = 10, 40, 70, 100, 130) and a north-south one at x = 70
    (RNPs ``R5`` (70, 105), ``R6`` (70, 135), ``R8`` (70, 15); plain node ``N7``
    (70, 45)): 8 RNPs. Ten AOIs. UAV 2 m/s, UGV 1 m/s (a Husky), endurance 100 s
    (E = 30 kJ, P = 300 W), alpha = 0.9, hovering waits, fixed 30 s recharge,
    ``rnp_targets`` off.

    Two of the AOIs are *remote*: the shortest sortie that serves one flies between 64
    and 72 s, still within the 90 s budget at the paper's 15 % slower cruise (up to
    84.7 s), so that every target stays servable in the disturbed world; plans that pack
    AOIs near the budget have sorties above the paper's 80 s risky level, which is what
    the replanner study needs.

    Parameters
    ----------
    scenario
        0, 1 or 2.

    Returns
    -------
    Instance
        Named ``"rarp-S<scenario>"``, family ``"rarp"``, seed ``scenario``.

    Notes
    -----
    ``rng = default_rng([2025, scenario])``. Draws, in order:

    1. The depot: ``rng.integers(8)``, an index into the RNPs in road index order.
    2. Ordinary AOIs ``A0 ... A7``, repeated until accepted: ``rng.uniform(0, 150,
       size=(8, 2))`` rounded to 0.1 m; rejected when one lies within 5 m of the road
       or of another AOI, or is itself remote or worse (shortest serving flight over
       64 s).
    3. Remote AOIs ``A8``, ``A9``, each repeated until accepted: an RNP
       ``rng.integers(8)``, a target flight ``T = rng.uniform(64, 72)`` s and a bearing
       ``rng.uniform(0, 2 pi)``; the AOI is at distance ``T v_a / 2`` from that RNP on
       that bearing, rounded to 0.1 m. Rejected unless its shortest serving flight (to
       any RNP and back) is in [64, 72] s and it keeps 5 m from the other AOIs.
    """
    if isinstance(scenario, bool) or not isinstance(scenario, (int, np.integer)) or scenario not in RARP_SCENARIOS:
        raise ValueError(f"unknown rarp scenario {scenario!r}: expected one of {', '.join(map(str, RARP_SCENARIOS))}")
    scenario = int(scenario)
    rng = np.random.default_rng([2025, scenario])
    road_xy = np.array([(x, y) for x, y, _ in RARP_ROAD])
    rnp_rows = [k for k, (_, _, is_rnp) in enumerate(RARP_ROAD) if is_rnp]
    rnp_xy = road_xy[rnp_rows]
    speed = RARP_UAV.speed_mps
    depot = rnp_rows[int(rng.integers(len(rnp_rows)))]

    n_ordinary = RARP_N_AOI - RARP_N_REMOTE
    for _ in range(MAX_ATTEMPTS):
        ordinary = np.round(rng.uniform(0.0, RARP_SIDE_M, size=(n_ordinary, 2)), 1)
        if (_road_distance(ordinary, road_xy, RARP_EDGES).min() >= RARP_CLEARANCE_M
                and _min_pairwise(ordinary) >= RARP_CLEARANCE_M
                and _min_serving_fly_s(ordinary, rnp_xy, speed).max() <= RARP_REMOTE_MIN_S):
            break
    else:  # pragma: no cover
        raise RuntimeError(f"rarp scenario {scenario}: no ordinary AOI draw in {MAX_ATTEMPTS} tries")

    aois = [tuple(p) for p in ordinary.tolist()]
    for _ in range(RARP_N_REMOTE):
        for _ in range(MAX_ATTEMPTS):
            anchor = rnp_xy[int(rng.integers(len(rnp_rows)))]
            target_s = rng.uniform(RARP_REMOTE_MIN_S, RARP_REMOTE_MAX_S)
            bearing = rng.uniform(0.0, 2 * np.pi)
            reach = target_s * speed / 2
            point = np.round(anchor + reach * np.array([np.cos(bearing), np.sin(bearing)]), 1)
            serve_s = _min_serving_fly_s(point[None], rnp_xy, speed)[0]
            if (RARP_REMOTE_MIN_S <= serve_s <= RARP_REMOTE_MAX_S
                    and np.hypot(*(np.array(aois) - point).T).min() >= RARP_CLEARANCE_M):
                aois.append(tuple(point.tolist()))
                break
        else:  # pragma: no cover
            raise RuntimeError(f"rarp scenario {scenario}: no remote AOI draw in {MAX_ATTEMPTS} tries")

    mission = Mission(f"rarp-S{scenario}", "rarp", scenario)
    return _road_instance(RARP_ROAD, RARP_EDGES, aois, depot, RARP_UAV, RARP_UGV, RARP_RECHARGE, False, mission)


# ---------------------------------------------------------------------------- uniform
_UNIFORM_OVERRIDES = {
    "uav_speed_mps": ("uav", "speed_mps"), "battery_j": ("uav", "battery_j"), "power_w": ("uav", "power_w"),
    "wait_power_w": ("uav", "wait_power_w"), "safety_factor": ("uav", "safety_factor"),
    "ugv_speed_mps": ("ugv", "speed_mps"), "fixed_s": ("recharge", "fixed_s"), "rate_w": ("recharge", "rate_w"),
}


def _euclidean_tree(xy: np.ndarray) -> list[tuple[int, int]]:
    """Edges of the Euclidean minimum spanning tree (Prim), a plausible road tree."""
    n = len(xy)
    d = np.hypot(xy[:, None, 0] - xy[None, :, 0], xy[:, None, 1] - xy[None, :, 1])
    in_tree = np.zeros(n, dtype=bool)
    in_tree[0] = True
    best, parent = d[0].copy(), np.zeros(n, dtype=int)
    edges = []
    for _ in range(n - 1):
        j = int(np.argmin(np.where(in_tree, np.inf, best)))
        edges.append((int(parent[j]), j))
        in_tree[j] = True
        closer = d[j] < best
        best, parent = np.where(closer, d[j], best), np.where(closer, j, parent)
    return edges


def _grid(n: int, side: float) -> tuple[np.ndarray, list[tuple[int, int]]]:
    """``n`` lattice points in row-major order over the square, and their 4-neighbour edges."""
    cols = math.ceil(math.sqrt(n))
    rows = math.ceil(n / cols)
    xy = np.array([((c + 0.5) * side / cols, (r + 0.5) * side / rows) for r in range(rows) for c in range(cols)][:n])
    edges = [(k, k + 1) for k in range(n - 1) if (k + 1) % cols]
    edges += [(k, k + cols) for k in range(n - cols)]
    return xy, edges


def uniform(n_aoi: int = 10, n_rnp: int = 4, n_road: int = 6, side_m: float = 10_000.0, road: str = "tree",
            seed: int = 0, **overrides) -> Instance:
    """A random instance on a square map with a random road tree or a road grid.

    Parameters
    ----------
    n_aoi, n_rnp, n_road
        Numbers of AOIs, RNPs (>= 1) and plain road nodes.
    side_m
        Side of the square map (metres).
    road
        ``"tree"``: road nodes uniform on the map joined by their Euclidean minimum
        spanning tree. ``"grid"``: road nodes on a regular lattice (``ceil(sqrt(m))``
        columns, row-major, m = n_rnp + n_road) joined to their 4 neighbours.
    seed
        Seed of ``numpy.random.default_rng``.
    **overrides
        Vehicle constants replacing the paper-like defaults (UAV 33 ft/s, E = 287,700 J,
        P = 198 W, landed waits, alpha = 1; UGV 15 ft/s; recharge 311 W):
        ``uav_speed_mps``, ``battery_j``, ``power_w``, ``wait_power_w``,
        ``safety_factor``, ``ugv_speed_mps``, ``fixed_s``, ``rate_w``, and
        ``rnp_targets`` (default on, as in the paper).

    Returns
    -------
    Instance
        Named ``"uniform-<road>-U<n_aoi>G<n_rnp>-<seed:04d>"``, family ``"uniform"``.

    Raises
    ------
    ValueError
        For bad counts, an unknown road kind or override, or when no draw in
        :data:`MAX_ATTEMPTS` gives a valid instance (every target servable).

    Notes
    -----
    Draws from ``rng = default_rng(seed)``, the whole set repeated until the instance
    validates: (tree only) road node positions ``rng.uniform(0, side_m, size=(m, 2))``;
    ``rnp = rng.choice(m, n_rnp, replace=False)`` (road indices that are RNPs); AOIs
    ``rng.uniform(0, side_m, size=(n_aoi, 2))``; ``depot = rng.integers(n_rnp)``, an
    index into the RNPs in road index order.
    """
    seed = _check_seed(seed)
    for name, value in (("n_aoi", n_aoi), ("n_rnp", n_rnp), ("n_road", n_road)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < (1 if name == "n_rnp" else 0):
            raise ValueError(f"uniform: {name} must be an integer >= {1 if name == 'n_rnp' else 0} (got {value!r})")
    if road not in UNIFORM_ROADS:
        raise ValueError(f"uniform: unknown road {road!r}: expected one of {', '.join(UNIFORM_ROADS)}")
    side_m = float(side_m)
    if not math.isfinite(side_m) or side_m <= 0:
        raise ValueError(f"uniform: side_m must be a positive number (got {side_m!r})")
    rnp_targets = bool(overrides.pop("rnp_targets", True))
    parts = {"uav": vars(PAPER_UAV).copy(), "ugv": vars(PAPER_UGV).copy(), "recharge": vars(PAPER_RECHARGE).copy()}
    for key, value in overrides.items():
        if key not in _UNIFORM_OVERRIDES:
            known = ", ".join([*_UNIFORM_OVERRIDES, "rnp_targets"])
            raise ValueError(f"uniform: unknown override {key!r}: expected one of {known}")
        part, attr = _UNIFORM_OVERRIDES[key]
        parts[part][attr] = value
    uav, ugv, recharge = UAV(**parts["uav"]), UGV(**parts["ugv"]), Recharge(**parts["recharge"])

    rng = np.random.default_rng(seed)
    m = n_rnp + n_road
    mission = Mission(f"uniform-{road}-U{n_aoi}G{n_rnp}-{seed:04d}", "uniform", seed)
    last_error = None
    for _ in range(MAX_ATTEMPTS):
        if road == "tree":
            road_xy = rng.uniform(0.0, side_m, size=(m, 2))
            edges = _euclidean_tree(road_xy)
        else:
            road_xy, edges = _grid(m, side_m)
        is_rnp = np.zeros(m, dtype=bool)
        is_rnp[rng.choice(m, n_rnp, replace=False)] = True
        aoi_xy = rng.uniform(0.0, side_m, size=(n_aoi, 2))
        depot = int(np.flatnonzero(is_rnp)[rng.integers(n_rnp)])
        nodes = [(float(x), float(y), bool(r)) for (x, y), r in zip(road_xy, is_rnp, strict=True)]
        try:
            return _road_instance(nodes, edges, aoi_xy.tolist(), depot, uav, ugv, recharge, rnp_targets, mission)
        except InstanceError as error:
            last_error = error
    raise ValueError(f"uniform: no valid instance in {MAX_ATTEMPTS} draws for n_aoi={n_aoi}, n_rnp={n_rnp}, "
                     f"n_road={n_road}, side_m={side_m:g}, road={road!r}, seed={seed} (last: {last_error})")


# ---------------------------------------------------------------------------- registry
@dataclass(frozen=True)
class Family:
    """A named instance family: ``build(size, seed)`` makes its instance for one seed.

    Parameters
    ----------
    name
        The family's name in :data:`FAMILIES` and in suite files.
    build
        ``build(size, seed, **params) -> Instance``; ``size`` may be ``None`` (the default).
    default_size
        The size used when none is given (``None`` where the family has no size).
    description
        One line for listings.
    """

    name: str
    build: Callable[..., Instance]
    default_size: str | None
    description: str


def _build_paper(size, seed, **params):
    if params:
        raise ValueError(f"paper: unexpected parameters {', '.join(sorted(params))}")
    return paper(size, seed)


def _build_field(size, seed, **params):
    if size is not None or params:
        raise ValueError(f"field: has no size or parameters (got size={size!r}, {', '.join(sorted(params)) or '-'})")
    return field(seed)


def _build_rarp(size, seed, **params):
    if params:
        raise ValueError(f"rarp: unexpected parameters {', '.join(sorted(params))}")
    return rarp(seed)


def _build_uniform(size, seed, **params):
    if size is not None:
        params["n_aoi"], params["n_rnp"] = parse_size(size)
    return uniform(seed=seed, **params)


FAMILIES: dict[str, Family] = {
    "paper": Family("paper", _build_paper, "U15G5", "the paper's Tables I-II distribution on the Y road (U<n>G<m>)"),
    "field": Family("field", _build_field, None, "the outdoor trial: 50 m field, 6 AOIs, 5 RNPs, 90 s sorties"),
    "rarp": Family("rarp", _build_rarp, None, "the replanner study: 3 fixed scenarios, 10 AOIs, 8 RNPs"),
    "uniform": Family("uniform", _build_uniform, None, "square map, random road tree or grid (U<n>G<m> optional)"),
}


def generate(family: str, *, size: str | None = None, count: int = 1, seed: int = 0, **params) -> list[Instance]:
    """A suite of ``count`` instances of a family; instance k uses seed ``seed + k``.

    Parameters
    ----------
    family
        A name in :data:`FAMILIES`.
    size
        ``"U<n>G<m>"`` for ``paper`` (default ``"U15G5"``) and, optionally, ``uniform``
        (n AOIs, m RNPs). For ``rarp``, a scenario number (``"1"`` or ``"S1"``) that
        picks the first scenario instead of ``seed``. ``field`` has none.
    count
        Number of instances (>= 0).
    seed
        Seed of the first instance. For ``rarp`` the seed is the scenario number:
        ``generate("rarp", count=3)`` gives scenarios 0, 1 and 2.
    **params
        Further keyword arguments of the family's generator (``uniform`` only).

    Raises
    ------
    ValueError
        Naming the family or size when either is unknown or malformed.
    """
    if family not in FAMILIES:
        raise ValueError(f"unknown instance family {family!r}: expected one of {', '.join(FAMILIES)}")
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < 0:
        raise ValueError(f"count must be a non-negative integer (got {count!r})")
    seed = _check_seed(seed)
    spec = FAMILIES[family]
    if family == "rarp" and size is not None:
        match = re.fullmatch(r"S?(\d+)", str(size).strip())
        if match is None or int(match.group(1)) not in RARP_SCENARIOS:
            raise ValueError(f"rarp: unknown scenario size {size!r}: expected one of 0, 1, 2 (or S0, S1, S2)")
        seed, size = int(match.group(1)), None
    if family == "rarp" and count and seed + count - 1 > RARP_SCENARIOS[-1]:
        raise ValueError(f"rarp: scenarios {seed}..{seed + count - 1} requested, but only 0, 1, 2 exist")
    if size is None:
        size = spec.default_size
    elif family in ("paper", "uniform"):
        try:
            parse_size(size)  # a clear error before any work
        except ValueError as error:
            raise ValueError(f"{family}: {error}") from None
    return [spec.build(size, seed + k, **dict(params)) for k in range(count)]
