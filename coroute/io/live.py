"""The live state YAML: a state file (API layer 1) for a mission in progress.

A live state is a state file with the mission's progress in it::

    coroute: 1
    mission: {name: rarp-S0, family: rarp, seed: 0}
    clock_s: 412.5            # mission clock: seconds since the first take-off
    next_ins_id: 37           # the first ins_id a new plan may use
    ...                       # frame, uav, ugv, recharge, rnp_targets, depot: as any state file
    served: [A0, A3]          # every target served so far
    agents:
      uav: {state: airborne, x: 61.2, y: 80.4, energy_j: 14500.0, sortie_elapsed_s: 42.5, ins_id: 14}
      ugv: {node: N7, toward: R8, offset_m: 12.5, ins_id: 15}
    nodes: ...
    roads: ...

The UAV is ``docked`` (``node``, ``energy_j``: on the UGV at an RNP), ``airborne`` (position,
``energy_j`` left, ``sortie_elapsed_s`` since take-off, the ``ins_id`` it is flying) or
``grounded`` (after an emergency landing: position, ``energy_j``). Positions are ``x``/``y``
metres, or ``lat``/``lon`` in a geodetic file. The UGV is at ``node``, or ``offset_m`` metres from
it along the road to ``toward``. A docked live state is also an ordinary state file:
:func:`coroute.io.read_state` gives the instance to plan the rest of the mission from (the UAV
where it is, with its charge, the served targets done). Every problem is reported like any
mission file's: file, line, key.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from ..live import Airborne, Docked, Grounded, LiveState, UGVState
from ..model import InstanceError
from .atomic import atomic_write_text
from .coords import geodetic_of
from .emit import dump
from .errors import MissionFileError
from .fields import Fields
from .state import instance_of_document, state_to_dict
from .text import read_text
from .yamlsource import SourceDocument, load_yaml

_UAV_KEYS = {
    "docked": (("node",), ("energy_j", "ins_id")),
    "airborne": (("energy_j", "sortie_elapsed_s"), ("ins_id",)),
    "grounded": (("energy_j",), ("ins_id",)),
}
_UGV_OPTIONAL = ("toward", "offset_m", "ins_id")


def read_live_state(path: str | os.PathLike) -> LiveState:
    """Read a live state file into a validated :class:`~coroute.live.LiveState`.

    Raises
    ------
    MissionFileError
        Naming the file, the key path and the line of the first problem.
    """
    path = Path(path)
    return parse_live_state(read_text(path), source=str(path))


def parse_live_state(text: str, source: str = "<string>") -> LiveState:
    """Parse live state YAML text; see :func:`read_live_state`."""
    doc = load_yaml(text, source)
    f = Fields(doc)
    top = doc.value
    if not isinstance(top, dict):
        f.fail("", "a state file must be a YAML mapping of keys (coroute, uav, ugv, depot, nodes, roads ...)")
    agents = top.get("agents")
    # The mission itself is an ordinary state without the vehicles' whereabouts (they are parsed here).
    mission_doc = SourceDocument({k: v for k, v in top.items() if k != "agents"}, doc.source, doc.lines)
    instance = instance_of_document(mission_doc)
    geodetic = instance.frame.kind == "geodetic"
    clock = f.number(top.get("clock_s", 0.0), "clock_s", finite=True, minimum=0.0)
    next_ins_id = f.integer(top.get("next_ins_id", 1), "next_ins_id", minimum=1)
    if agents is None:
        start = LiveState.at_start(instance)
        uav, ugv = start.uav, start.ugv
    else:
        agents = f.mapping(agents, "agents", required=("uav", "ugv"))
        uav = _uav(f, agents["uav"], instance, geodetic)
        ugv = _ugv(f, agents["ugv"])
    try:
        return LiveState(instance, uav, ugv, clock_s=clock, served=frozenset(instance.served),
                         next_ins_id=next_ins_id)
    except InstanceError as exc:
        raise doc.error(exc.field, exc.reason) from None


def _position(f: Fields, raw: dict, key: str, instance, geodetic: bool) -> tuple[float, float]:
    if geodetic:
        lat = f.number(raw["lat"], f"{key}.lat", finite=True)
        lon = f.number(raw["lon"], f"{key}.lon", finite=True)
        if not -90 <= lat <= 90:
            f.fail(f"{key}.lat", f"must be a latitude in [-90, 90] degrees (got {lat!r})")
        if not -180 <= lon <= 180:
            f.fail(f"{key}.lon", f"must be a longitude in [-180, 180] degrees (got {lon!r})")
        return instance.frame.to_local(lat, lon)
    return f.number(raw["x"], f"{key}.x", finite=True), f.number(raw["y"], f"{key}.y", finite=True)


def _optional_id(f: Fields, raw: dict, key: str) -> int | None:
    value = raw.get("ins_id")
    return None if value is None else f.integer(value, f"{key}.ins_id", minimum=1)


def _uav(f: Fields, raw: Any, instance, geodetic: bool) -> Docked | Airborne | Grounded:
    key = "agents.uav"
    state = f.string(f.mapping(raw, key, optional=("state", "node", "energy_j", "sortie_elapsed_s", "ins_id", "x",
                                                   "y", "lat", "lon")).get("state", "docked"), f"{key}.state")
    if state not in _UAV_KEYS:
        f.fail(f"{key}.state", f"must be one of {', '.join(_UAV_KEYS)} (got {state!r})")
    required, optional = _UAV_KEYS[state]
    if state != "docked":
        required += ("lat", "lon") if geodetic else ("x", "y")
    f.mapping(raw, key, required=("state", *required) if state != "docked" else required,
              optional=("state", *optional) if state == "docked" else optional)
    energy = raw.get("energy_j")
    energy = instance.uav.battery_j if energy is None else f.number(energy, f"{key}.energy_j")
    if state == "docked":
        return Docked(f.string(raw["node"], f"{key}.node"), energy)
    x, y = _position(f, raw, key, instance, geodetic)
    if state == "airborne":
        elapsed = f.number(raw["sortie_elapsed_s"], f"{key}.sortie_elapsed_s", finite=True, minimum=0.0)
        return Airborne(x, y, energy, elapsed, _optional_id(f, raw, key))
    return Grounded(x, y, energy, _optional_id(f, raw, key))


def _ugv(f: Fields, raw: Any) -> UGVState:
    key = "agents.ugv"
    raw = f.mapping(raw, key, required=("node",), optional=_UGV_OPTIONAL)
    toward = raw.get("toward")
    offset = raw.get("offset_m", 0.0)
    return UGVState(
        node=f.string(raw["node"], f"{key}.node"),
        toward=None if toward is None else f.string(toward, f"{key}.toward"),
        offset_m=f.number(offset, f"{key}.offset_m", finite=True, minimum=0.0),
        ins_id=_optional_id(f, raw, key),
    )


def live_state_to_dict(state: LiveState) -> dict:
    """The live state file of ``state`` as plain Python values, in the file's key order."""
    instance = state.instance.replace(served=tuple(sorted(state.served)))
    base = state_to_dict(instance)
    doc: dict[str, Any] = {}
    for key, value in base.items():
        doc[key] = value
        if key == "mission":
            doc["clock_s"] = state.clock_s
            doc["next_ins_id"] = state.next_ins_id
    doc["agents"] = {"uav": _uav_dict(state), "ugv": _ugv_dict(state.ugv)}
    return doc


def _uav_dict(state: LiveState) -> dict:
    uav = state.uav
    if isinstance(uav, Docked):
        return {"node": uav.node, "state": "docked", "energy_j": float(uav.energy_j)}
    frame = state.instance.frame
    if frame.kind == "geodetic":
        lat, lon = geodetic_of(frame, uav.x, uav.y)
        where = {"lat": lat, "lon": lon}
    else:
        where = {"x": float(uav.x), "y": float(uav.y)}
    out: dict[str, Any] = {"state": uav.state, **where, "energy_j": float(uav.energy_j)}
    if isinstance(uav, Airborne):
        out["sortie_elapsed_s"] = float(uav.sortie_elapsed_s)
    if uav.ins_id is not None:
        out["ins_id"] = uav.ins_id
    return out


def _ugv_dict(ugv: UGVState) -> dict:
    out: dict[str, Any] = {"node": ugv.node}
    if ugv.toward is not None:
        out["toward"] = ugv.toward
        out["offset_m"] = float(ugv.offset_m)
    if ugv.ins_id is not None:
        out["ins_id"] = ugv.ins_id
    return out


def dump_live_state(state: LiveState) -> str:
    """The live state YAML text of ``state`` (what :func:`write_live_state` writes)."""
    return dump(live_state_to_dict(state))


def write_live_state(state: LiveState, path: str | os.PathLike) -> Path:
    """Write ``state`` as a live state file, atomically; :func:`read_live_state` gives it back equal."""
    return atomic_write_text(path, dump_live_state(state))


__all__ = ["MissionFileError", "dump_live_state", "live_state_to_dict", "parse_live_state", "read_live_state",
           "write_live_state"]
