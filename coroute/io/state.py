"""The state YAML (API layer 1): one mission as the planner sees it.

The format is ``docs/model.md``'s "State YAML"::

    coroute: 1
    mission: {name: U15G5-0007, family: paper, seed: 7}
    frame: planar                 # or geodetic: nodes carry lat/lon instead of x/y
    uav: {speed_mps: 10.0584, battery_j: 287700.0, power_w: 198.0, wait_power_w: 0.0, safety_factor: 1.0}
    ugv: {speed_mps: 4.572}
    recharge: {fixed_s: 0.0, rate_w: 311.0}
    rnp_targets: true
    depot: R2
    agents:
      uav: {node: R2, state: docked}
      ugv: {node: R2}
    served: [A3, R4]              # optional: targets served earlier in the mission
    nodes:
      - {id: R2, type: rnp, x: 6002.3, y: 7998.1}
    roads:
      - [R2, N7]
      - {from: N7, to: R4, length_m: 805.0}

Required keys: ``coroute``, ``uav``, ``ugv``, ``depot``, ``nodes``, ``roads``. The others
default as the model does (``mission`` unnamed, ``frame: planar``, recharge instant,
``rnp_targets: false``, both vehicles at the depot with the UAV full, nothing served yet).
Mid-mission the vehicles may be at any RNP (``agents.uav.node``, the UAV docked on the UGV
with any ``energy_j``): the plan starts there, and ``served`` lists the targets already
served, which the plan need not cover (written only when non-empty). A geodetic frame
projects lat/lon about ``frame_origin: {lat, lon}``, by default the mean of the nodes'
lat/lon; the origin is kept in :class:`~coroute.model.Frame` and written back, so that
a file read and written again keeps its positions. Top-level keys starting with ``x-``
are extensions and ignored; any other unknown key is an error (typo protection).
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

from ..model import UAV, UGV, Agents, Frame, Instance, InstanceError, Mission, Node, Recharge, Road
from .atomic import atomic_write_text
from .coords import geodetic_of
from .emit import dump
from .errors import MissionFileError, shown
from .fields import FORMAT_VERSION, Fields, describe
from .text import read_text
from .yamlsource import SourceDocument, load_yaml

_REQUIRED = ("coroute", "uav", "ugv", "depot", "nodes", "roads")
_OPTIONAL = ("mission", "frame", "frame_origin", "recharge", "rnp_targets", "agents", "served")
#: Keys of a live (mid-mission) state that a planner does not need: read by coroute.io.live.
LIVE_KEYS = ("clock_s", "next_ins_id")
_UAV_KEYS = ("speed_mps", "battery_j", "power_w")
_UAV_OPTIONAL = ("wait_power_w", "safety_factor")
#: A geodetic file's nodes lie at most this far from the frame's origin ...
MAX_GEODETIC_RADIUS_M = 100_000.0
#: ... and where the local projection's east-west scale is off by at most this fraction.
MAX_GEODETIC_SCALE_ERROR = 0.01


def read_state(path: str | os.PathLike) -> Instance:
    """Read a state YAML file into a validated :class:`~coroute.model.Instance`.

    Raises
    ------
    MissionFileError
        Naming the file, the key path and the line of the first problem found (YAML
        syntax, unknown or missing keys, wrong types, and every rule of the model).
    """
    path = Path(path)
    return parse_state(read_text(path), source=str(path))


def parse_state(text: str, source: str = "<string>") -> Instance:
    """Parse state YAML text; see :func:`read_state`. ``source`` names the text in errors."""
    return instance_of_document(load_yaml(text, source))


def instance_of_document(doc: SourceDocument) -> Instance:
    """The instance a parsed state file describes; see :func:`read_state`.

    A live (mid-mission) state's own keys (``clock_s``, ``next_ins_id``) are accepted and left
    to :mod:`coroute.io.live`; a docked UAV gives the instance to plan the rest from.
    """
    f = Fields(doc)
    top = doc.value
    if not isinstance(top, dict):
        f.fail("", "a state file must be a YAML mapping of keys (coroute, uav, ugv, depot, nodes, roads ...)")
    f.version(top)
    f.mapping(top, "", required=_REQUIRED, optional=_OPTIONAL + LIVE_KEYS)

    mission = _mission(f, top.get("mission"))
    frame_kind = top.get("frame", "planar")
    if frame_kind not in ("planar", "geodetic"):
        f.fail("frame", f"must be 'planar' or 'geodetic' (got {shown(frame_kind)})")
    geodetic = frame_kind == "geodetic"

    raw = f.mapping(top["uav"], "uav", required=_UAV_KEYS, optional=_UAV_OPTIONAL)
    uav_args = {k: f.number(raw[k], f"uav.{k}") for k in _UAV_KEYS + _UAV_OPTIONAL if k in raw}
    raw = f.mapping(top["ugv"], "ugv", required=("speed_mps",))
    ugv_speed = f.number(raw["speed_mps"], "ugv.speed_mps")
    raw = f.mapping(top.get("recharge", {}), "recharge", optional=("fixed_s", "rate_w"))
    recharge_args = {k: f.number(raw[k], f"recharge.{k}") for k in ("fixed_s", "rate_w") if k in raw}
    rnp_targets = f.boolean(top.get("rnp_targets", False), "rnp_targets")
    depot = f.string(top["depot"], "depot")

    nodes_raw = f.sequence(top["nodes"], "nodes")
    node_pos: dict[str, int] = {}
    ids, kinds, coords = [], [], []
    for k, item in enumerate(nodes_raw):
        key = f"nodes[{k}]"
        if isinstance(item, dict) and not geodetic and ("lat" in item or "lon" in item):
            f.fail(f"{key}.{'lat' if 'lat' in item else 'lon'}", "lat/lon positions need 'frame: geodetic' "
                                                                 "(this file's frame is planar: use x/y metres)")
        if isinstance(item, dict) and geodetic and ("x" in item or "y" in item):
            f.fail(f"{key}.{'x' if 'x' in item else 'y'}", "x/y positions need 'frame: planar' "
                                                           "(this file's frame is geodetic: use lat/lon degrees)")
        axes = ("lat", "lon") if geodetic else ("x", "y")
        item = f.mapping(item, key, required=("id", "type", *axes))
        node_id = f.string(item["id"], f"{key}.id")
        if node_id in node_pos:
            first = doc.line(f"nodes[{node_pos[node_id]}]")
            f.fail(f"{key}.id", f"duplicate node id {node_id!r} (first at line {first})")
        node_pos[node_id] = k
        kind = item["type"]
        if kind not in ("rnp", "road", "aoi"):
            f.fail(f"{key}.type", f"must be one of rnp, road, aoi (got {shown(kind)})")
        a, b = (f.number(item[axis], f"{key}.{axis}", finite=True) for axis in axes)
        if geodetic:
            if not -90 <= a <= 90:
                f.fail(f"{key}.lat", f"must be a latitude in [-90, 90] degrees (got {a!r})")
            if not -180 <= b <= 180:
                f.fail(f"{key}.lon", f"must be a longitude in [-180, 180] degrees (got {b!r})")
        ids.append(node_id)
        kinds.append(kind)
        coords.append((a, b))

    frame = _frame(f, top, frame_kind, coords)
    if geodetic:
        _check_projection(f, frame, explicit_origin="frame_origin" in top, ids=ids, positions=coords)
        coords = [frame.to_local(lat, lon) for lat, lon in coords]

    roads = []
    for k, item in enumerate(f.sequence(top["roads"], "roads")):
        key = f"roads[{k}]"
        if isinstance(item, list):
            if len(item) != 2:
                f.fail(key, f"a road is [A, B] or {{from: A, to: B, length_m: L}} (got a list of {len(item)})")
            a, b = (f.string(end, f"{key}[{i}]") for i, end in enumerate(item))
            length = None
        elif isinstance(item, dict):
            f.mapping(item, key, required=("from", "to"), optional=("length_m",))
            a, b = f.string(item["from"], f"{key}.from"), f.string(item["to"], f"{key}.to")
            length = item.get("length_m")
            length = None if length is None else f.number(length, f"{key}.length_m")
        else:
            f.fail(key, f"a road is [A, B] or {{from: A, to: B, length_m: L}} (got {describe(item)})")
        for end in (a, b):
            if end not in node_pos:
                f.fail(key, f"unknown node {end!r}")
        try:
            roads.append(Road(a, b, length))
        except InstanceError as exc:  # Road names its own field ("road.length_m"); the file has roads[k]
            f.fail(f"{key}.{exc.field.partition('.')[2]}", exc.reason)

    agents = _agents(f, top.get("agents"))
    served = tuple(f.string(node, f"served[{k}]") for k, node in enumerate(f.sequence(top.get("served", []), "served")))
    try:
        nodes = tuple(Node(i, kind, x, y) for i, kind, (x, y) in zip(ids, kinds, coords, strict=True))
        return Instance(
            nodes=nodes, roads=tuple(roads), depot=depot, uav=UAV(**uav_args), ugv=UGV(ugv_speed),
            recharge=Recharge(**recharge_args), rnp_targets=rnp_targets, agents=agents, mission=mission,
            frame=frame, served=served,
        )
    except InstanceError as exc:
        key, prefix = _doc_key(exc.field, node_pos, geodetic)
        raise doc.error(key, prefix + exc.reason) from None


def _mission(f: Fields, raw: Any) -> Mission:
    if raw is None:
        return Mission()
    raw = f.mapping(raw, "mission", optional=("name", "family", "seed"))
    name = f.string(raw.get("name", "mission"), "mission.name")
    family = raw.get("family")
    family = None if family is None else f.string(family, "mission.family")
    seed = raw.get("seed")
    seed = None if seed is None else f.integer(seed, "mission.seed")
    return _built(f, Mission, name, family, seed)


def _frame(f: Fields, top: dict, kind: str, coords: list[tuple[float, float]]) -> Frame:
    raw = top.get("frame_origin")
    if raw is not None:
        raw = f.mapping(raw, "frame_origin", required=("lat", "lon"))
        lat0 = f.number(raw["lat"], "frame_origin.lat", finite=True)
        lon0 = f.number(raw["lon"], "frame_origin.lon", finite=True)
        if not -90 < lat0 < 90:
            f.fail("frame_origin.lat", f"must be a latitude in (-90, 90) degrees (got {lat0!r})")
        if not -180 <= lon0 <= 180:
            f.fail("frame_origin.lon", f"must be a longitude in [-180, 180] degrees (got {lon0!r})")
        return Frame(kind, lat0, lon0)
    if kind == "geodetic" and coords:
        return Frame(kind, sum(c[0] for c in coords) / len(coords), sum(c[1] for c in coords) / len(coords))
    return Frame(kind)


def _check_projection(f: Fields, frame: Frame, *, explicit_origin: bool, ids: list[str],
                      positions: list[tuple[float, float]]) -> None:
    """Every node lies where the local projection about the frame's origin is faithful.

    The projection keeps the scale of its origin's parallel: at a node ``d`` radians of
    latitude away, east-west distances are off by about ``tan(lat0) * d`` (1 % at 64 km
    north of 45 degrees, at 11 km north of 80), and far from the origin the plane departs
    from the sphere. A mission whose nodes lie more than :data:`MAX_GEODETIC_RADIUS_M` from
    the origin, or where the scale is off by more than :data:`MAX_GEODETIC_SCALE_ERROR`, is
    refused rather than planned on distances that are not the real ones.
    """
    east_per_degree = frame.to_local(frame.lat0, frame.lon0 + 1.0)[0]  # metres, on the origin's parallel
    for k, (lat, lon) in enumerate(positions):
        x, y = frame.to_local(lat, lon)
        here = Frame("geodetic", lat, frame.lon0).to_local(lat, frame.lon0 + 1.0)[0]
        scale_error = abs(here / east_per_degree - 1.0) if east_per_degree > 0 else math.inf
        distance = math.hypot(x, y)
        if distance <= MAX_GEODETIC_RADIUS_M and scale_error <= MAX_GEODETIC_SCALE_ERROR:
            continue
        origin = (f"frame_origin (lat {frame.lat0:.6g}, lon {frame.lon0:.6g})" if explicit_origin else
                  f"the frame's origin (lat {frame.lat0:.6g}, lon {frame.lon0:.6g}, the mean of the nodes)")
        problem = (f"lies {distance / 1000:.4g} km from {origin}, where the local projection distorts distances "
                   f"by {scale_error:.2%} (limits: {MAX_GEODETIC_RADIUS_M / 1000:g} km, "
                   f"{MAX_GEODETIC_SCALE_ERROR:.0%})")
        fix = ("; put frame_origin near the nodes, or leave it out" if explicit_origin else
               "; is a position wrong (lat and lon swapped?), or is the mission too wide for one local frame?")
        f.fail("frame_origin" if explicit_origin else f"nodes[{k}]", f"node {shown(ids[k])} {problem}{fix}")


def _agents(f: Fields, raw: Any) -> Agents | None:
    if raw is None:
        return None
    raw = f.mapping(raw, "agents", required=("uav", "ugv"))
    state = raw["uav"].get("state") if isinstance(raw["uav"], dict) else None
    if state in ("airborne", "grounded"):
        f.fail("agents.uav.state", f"the UAV is {state}: solvers plan from a UAV docked on the UGV; this is a "
                                   "live state for a replanner (coroute replan, coroute.io.read_live_state)")
    uav = f.mapping(raw["uav"], "agents.uav", required=("node",), optional=("state", "energy_j", "ins_id"))
    ugv = f.mapping(raw["ugv"], "agents.ugv", required=("node",), optional=("ins_id",))
    energy = uav.get("energy_j")
    return _built(
        f, Agents,
        uav_node=f.string(uav["node"], "agents.uav.node"),
        ugv_node=f.string(ugv["node"], "agents.ugv.node"),
        uav_state=f.string(uav.get("state", "docked"), "agents.uav.state"),
        uav_energy_j=None if energy is None else f.number(energy, "agents.uav.energy_j"),
    )


def _built(f: Fields, kind, *args, **kwargs):
    """``kind(*args, **kwargs)``, its :class:`InstanceError` reported at the file's key (the same path)."""
    try:
        return kind(*args, **kwargs)
    except InstanceError as exc:
        f.fail(exc.field, exc.reason)


def _doc_key(field: str, node_pos: dict[str, int], geodetic: bool) -> tuple[str, str]:
    """The file's key path for a model field, and a prefix naming the node when there is one.

    ``nodes.A7`` -> ``nodes[k]`` (the entry whose id is A7), ``nodes.A7.x`` ->
    ``nodes[k].x`` (``.lon`` in a geodetic file); other fields (``uav.speed_mps``,
    ``roads[3]``, ``agents.uav.node``) are already key paths of the file.
    """
    if field.startswith("nodes."):
        rest = field[len("nodes."):]
        if rest in node_pos:
            return f"nodes[{node_pos[rest]}]", f"node {rest!r}: "
        head, _, attr = rest.rpartition(".")
        if head in node_pos:
            if geodetic:
                attr = {"x": "lon", "y": "lat"}.get(attr, attr)
            return f"nodes[{node_pos[head]}].{attr}", f"node {head!r}: "
    return field, ""


def state_to_dict(instance: Instance) -> dict:
    """The state file of ``instance`` as plain Python values, in the file's key order.

    Floats are kept as floats (``inf`` for a fixed-time recharge); the writer renders
    them so that they read back exactly.
    """
    geodetic = instance.frame.kind == "geodetic"
    frame = instance.frame
    doc: dict[str, Any] = {
        "coroute": FORMAT_VERSION,
        "mission": {"name": instance.mission.name, "family": instance.mission.family, "seed": instance.mission.seed},
        "frame": frame.kind,
    }
    if geodetic or (frame.lat0, frame.lon0) != (0.0, 0.0):
        doc["frame_origin"] = {"lat": float(frame.lat0), "lon": float(frame.lon0)}
    u = instance.uav
    doc["uav"] = {"speed_mps": u.speed_mps, "battery_j": u.battery_j, "power_w": u.power_w,
                  "wait_power_w": u.wait_power_w, "safety_factor": u.safety_factor}
    doc["ugv"] = {"speed_mps": instance.ugv.speed_mps}
    doc["recharge"] = {"fixed_s": instance.recharge.fixed_s, "rate_w": instance.recharge.rate_w}
    doc["rnp_targets"] = instance.rnp_targets
    doc["depot"] = instance.depot
    a = instance.agents
    uav_agent: dict[str, Any] = {"node": a.uav_node, "state": a.uav_state}
    if a.uav_energy_j is not None:
        uav_agent["energy_j"] = float(a.uav_energy_j)
    doc["agents"] = {"uav": uav_agent, "ugv": {"node": a.ugv_node}}
    if instance.served:
        doc["served"] = list(instance.served)
    nodes = []
    for n in instance.nodes:
        if geodetic:
            lat, lon = geodetic_of(frame, n.x, n.y)
            nodes.append({"id": n.id, "type": n.kind, "lat": lat, "lon": lon})
        else:
            nodes.append({"id": n.id, "type": n.kind, "x": n.x, "y": n.y})
    doc["nodes"] = nodes
    doc["roads"] = [[r.a, r.b] if r.length_m is None else {"from": r.a, "to": r.b, "length_m": float(r.length_m)}
                    for r in instance.roads]
    return doc


def dump_state(instance: Instance) -> str:
    """The state YAML text of ``instance`` (what :func:`write_state` writes)."""
    return dump(state_to_dict(instance))


def write_state(instance: Instance, path: str | os.PathLike) -> Path:
    """Write ``instance`` as a state YAML file, atomically; :func:`read_state` gives it back equal."""
    return atomic_write_text(path, dump_state(instance))


__all__ = ["LIVE_KEYS", "MissionFileError", "dump_state", "instance_of_document", "parse_state", "read_state",
           "state_to_dict", "write_state"]
