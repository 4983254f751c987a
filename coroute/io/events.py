"""The events file: AOIs inserted (and optionally withdrawn) while a mission runs.

::

    coroute: 1
    mission: field-0000
    events:
      - time_s: 95.0                      # mission clock, seconds
        add:
          - {id: A6, x: 40.0, y: 12.5}    # a geodetic mission gives lat:, lon: instead
        remove: [A3]                      # optional: pending AOIs withdrawn

Each event needs ``time_s`` and at least one of ``add`` and ``remove``. Inserted ids must be
new; withdrawn ids must be AOIs of the mission (or inserted by an earlier event); every inserted
AOI must be servable. :func:`read_events` gives :class:`coroute.sim.TargetEvent` s in time order;
:func:`write_events` writes them back (atomically), and they read back equal.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from ..model import Instance, InstanceError, Node
from ..target_events import TargetEvent, check_events
from .atomic import atomic_write_text
from .coords import geodetic_of
from .emit import dump
from .fields import FORMAT_VERSION, Fields
from .text import read_text
from .yamlsource import load_yaml


def read_events(path: str | os.PathLike, instance: Instance) -> tuple[TargetEvent, ...]:
    """Read an events file for ``instance`` (see :func:`parse_events`)."""
    path = Path(path)
    return parse_events(read_text(path), instance, source=str(path))


def parse_events(text: str, instance: Instance, *, source: str = "<events>") -> tuple[TargetEvent, ...]:
    """Parse an events file (the module docstring shows the format).

    Returns
    -------
    tuple of TargetEvent
        In time order (events at the same time keep the file's order).

    Raises
    ------
    MissionFileError
        Naming the file, the key path (``events[2].add[0].x``) and the line: a wrong header, a
        missing or unknown key, a negative or non-finite time, an inserted id already in use, a
        withdrawn id that is not an AOI, an inserted AOI that no sortie can serve.
    """
    doc = load_yaml(text, source)
    f = Fields(doc)
    top = doc.value
    if not isinstance(top, dict):
        f.fail("", "an events file must be a YAML mapping (coroute, mission, events)")
    f.version(top)
    f.mapping(top, "", required=("coroute", "mission", "events"))
    mission = f.string(top["mission"], "mission")
    if mission != instance.name:
        f.fail("mission", f"this file is for mission {mission!r}, not {instance.name!r}")
    geodetic = instance.frame.kind == "geodetic"
    axes = ("lat", "lon") if geodetic else ("x", "y")
    events = []
    for k, raw in enumerate(f.sequence(top["events"], "events")):
        key = f"events[{k}]"
        raw = f.mapping(raw, key, required=("time_s",), optional=("add", "remove"))
        if "add" not in raw and "remove" not in raw:
            f.fail(key, "an event needs 'add' (AOIs inserted) or 'remove' (AOI ids withdrawn)")
        time_s = f.number(raw["time_s"], f"{key}.time_s", finite=True, minimum=0.0)
        added = []
        for j, node in enumerate(f.sequence(raw.get("add", []), f"{key}.add")):
            nkey = f"{key}.add[{j}]"
            node = f.mapping(node, nkey, required=("id", *axes))
            node_id = f.string(node["id"], f"{nkey}.id")
            a, b = (f.number(node[axis], f"{nkey}.{axis}", finite=True) for axis in axes)
            x, y = instance.frame.to_local(a, b) if geodetic else (a, b)
            try:
                added.append(Node(node_id, "aoi", x, y))
            except InstanceError as exc:  # a position the model refuses (out of scale)
                f.fail(nkey, exc.reason)
        removed = [f.string(r, f"{key}.remove[{j}]") for j, r in enumerate(f.sequence(raw.get("remove", []),
                                                                                      f"{key}.remove"))]
        events.append(TargetEvent(time_s, tuple(added), tuple(removed)))
    try:
        return check_events(instance, events)
    except InstanceError as exc:
        f.fail(exc.field, exc.reason)


def events_doc(instance: Instance, events: Sequence[TargetEvent]) -> dict:
    """The events file of ``events`` as a plain document."""
    geodetic = instance.frame.kind == "geodetic"

    def node_doc(node: Node) -> dict:
        if geodetic:
            lat, lon = geodetic_of(instance.frame, node.x, node.y)
            return {"id": node.id, "lat": lat, "lon": lon}
        return {"id": node.id, "x": node.x, "y": node.y}

    out = []
    for e in events:
        item: dict = {"time_s": e.time_s}
        if e.added:
            item["add"] = [node_doc(n) for n in e.added]
        if e.removed:
            item["remove"] = list(e.removed)
        out.append(item)
    return {"coroute": FORMAT_VERSION, "mission": instance.name, "events": out}


def write_events(path: str | os.PathLike, instance: Instance, events: Sequence[TargetEvent]) -> Path:
    """Write an events file atomically (it reads back as ``events`` in time order)."""
    return atomic_write_text(path, dump(events_doc(instance, sorted(events, key=lambda e: e.time_s))))
