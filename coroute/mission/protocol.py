"""The mission's message protocol: versioned JSON datagrams between the manager and the agents.

Every message is one UDP datagram holding one JSON object (UTF-8, at most
:data:`MAX_DATAGRAM` bytes) with an envelope and the fields of its kind::

    {"v": 1, "kind": "telemetry", "from": "uav", "mission": "field-0000", "boot": "3f9c...", "seq": 0, ...}

- ``v``: the protocol version (:data:`PROTOCOL_VERSION`); a peer speaking another version is
  refused with a message saying both;
- ``from``: ``manager``, ``uav``, ``ugv`` or ``operator``;
- ``boot``: a random id of the sending process, new at each start (so that a restarted
  process's sequence numbers are not taken for old ones);
- ``seq``: 0 for a message sent once (telemetry, acknowledgements); 1, 2, ... for a *reliable*
  one, which the receiver acknowledges (``ack``) and the sender retransmits until it is
  (:mod:`coroute.mission.transport`).

The kinds (``docs/mission.md`` has the table with every field):

========================  ==================  ========  ==========================================
kind                      from -> to          reliable  what
========================  ==================  ========  ==========================================
``hello``                 agent -> manager    yes       an agent (re)started: its vehicle, the plan
                                                        version it holds, its last completed id
``mission``               manager -> agent    yes       the mission clock (epoch, scale), the peer
                                                        agent's address, the last acknowledged id
``plan``                  manager -> agent    yes       the agent's action plan and its version
``telemetry``             agent -> manager,   no        position, energy, active ``ins_id``,
                          agent -> peer                 completion and ready flags, mission time
``completion``            agent -> manager    yes       an action done, cancelled or failed
``replan_request``        agent -> manager    yes       the agent asks for a new plan (an action
                                                        failed, a plan it cannot execute)
``insert``                operator -> manager yes       AOIs inserted (or withdrawn) mid-mission
``end``                   manager -> agents   yes       the mission is over
``ack``                   any                 no        ``of``: the seq acknowledged
========================  ==================  ========  ==========================================

Telemetry needs no acknowledgement: it is sent several times a second and each sample carries
the cumulative flags (``completed``: the highest ``ins_id`` done; ``ready``: the synchronised
action the vehicle stands ready for), so a lost sample costs nothing but its freshness; the
receiver keeps the sample with the highest ``tseq`` (reordering cannot take it back in time).

Actions travel as ``{"type", "ins_id", "aoi_id", "x", "y", "end_time"}`` (the action-plan file's
fields, ``x``/``y`` in the instance's local metres, ``end_time`` in mission seconds).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping

from ..actions import Action, ActionPlan

PROTOCOL_VERSION = 1

#: The largest datagram sent (bytes): below the IPv4 UDP payload limit, with room to spare.
MAX_DATAGRAM = 60_000

SENDERS: tuple[str, ...] = ("manager", "uav", "ugv", "operator")

_NUM = (int, float)
_OPT_NUM = (int, float, type(None))
_OPT_INT = (int, type(None))
_OPT_STR = (str, type(None))

#: Each kind's fields and their types (beyond the envelope), and whether it is sent reliably.
KINDS: dict[str, tuple[bool, dict[str, tuple]]] = {
    "hello": (True, {"vehicle": (str,), "version": (int,), "completed": (int,)}),
    "mission": (True, {"state": (str,), "epoch": _NUM, "scale": _NUM, "peer": (list, type(None)),
                       "resume_after": (int,), "telemetry_period_s": _NUM, "world": (dict, type(None)),
                       "recharge_until": _OPT_NUM}),
    "plan": (True, {"version": (int,), "vehicle": (str,), "actions": (list,), "issued_s": _NUM}),
    "telemetry": (False, {"vehicle": (str,), "tseq": (int,), "t": _NUM, "x": _NUM, "y": _NUM,
                          "energy_j": _OPT_NUM, "ins_id": _OPT_INT, "completed": (int,), "ready": _OPT_INT,
                          "airborne": (bool, type(None)), "version": (int,), "phase": (str,)}),
    "completion": (True, {"vehicle": (str,), "ins_id": (int,), "type": (str,), "aoi_id": _OPT_STR,
                          "version": (int,), "start_s": _NUM, "ready_s": _OPT_NUM, "end_s": _NUM,
                          "status": (str,), "energy_j": _OPT_NUM, "waited_s": _OPT_NUM}),
    "replan_request": (True, {"vehicle": (str,), "reason": (str,), "ins_id": _OPT_INT, "detail": (str,)}),
    "insert": (True, {"add": (list,), "remove": (list,)}),
    "end": (True, {"outcome": (str,)}),
    "ack": (False, {"of": (int,), "of_boot": (str,)}),
}

ENVELOPE: dict[str, tuple] = {"v": (int,), "kind": (str,), "from": (str,), "mission": (str,), "boot": (str,),
                              "seq": (int,)}

#: How an action ended, in a ``completion``.
COMPLETION_STATUSES: tuple[str, ...] = ("done", "cancelled", "failed")


class ProtocolError(ValueError):
    """A datagram that is not a message of this protocol (the message says which field is wrong)."""


def reliable(kind: str) -> bool:
    """Whether messages of ``kind`` are acknowledged and retransmitted."""
    return KINDS[kind][0]


def encode(message: Mapping) -> bytes:
    """The datagram of ``message`` (checked first; non-finite numbers are refused)."""
    check(message)
    data = json.dumps(message, separators=(",", ":"), allow_nan=False).encode("utf-8")
    if len(data) > MAX_DATAGRAM:
        raise ProtocolError(f"a {message['kind']} message of {len(data)} bytes exceeds the datagram limit "
                            f"({MAX_DATAGRAM} bytes)")
    return data


def decode(data: bytes) -> dict:
    """The message in a datagram.

    Raises
    ------
    ProtocolError
        Naming what is wrong: not JSON, another protocol version, an unknown kind or sender, a
        missing field or one of the wrong type.
    """
    try:
        message = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ProtocolError(f"not a JSON message: {exc}") from None
    check(message)
    return message


def check(message) -> None:
    """Raise :class:`ProtocolError` unless ``message`` is a well-formed message of this protocol."""
    if not isinstance(message, Mapping):
        raise ProtocolError(f"a message is a JSON object (got {type(message).__name__})")
    version = message.get("v")
    if version != PROTOCOL_VERSION:
        raise ProtocolError(f"v: protocol version {version!r}; this side speaks version {PROTOCOL_VERSION}")
    _fields(message, ENVELOPE, "message")
    kind = message["kind"]
    if kind not in KINDS:
        raise ProtocolError(f"kind: unknown message kind {kind!r} (expected one of {', '.join(KINDS)})")
    if message["from"] not in SENDERS:
        raise ProtocolError(f"from: unknown sender {message['from']!r} (expected one of {', '.join(SENDERS)})")
    _fields(message, KINDS[kind][1], kind)
    if reliable(kind) != (message["seq"] > 0):
        raise ProtocolError(f"seq: a {kind} message is {'' if reliable(kind) else 'not '}sent reliably "
                            f"(got seq {message['seq']})")


def _fields(message: Mapping, spec: dict[str, tuple], where: str) -> None:
    for name, types in spec.items():
        if name not in message:
            raise ProtocolError(f"{where}.{name}: missing")
        value = message[name]
        if isinstance(value, bool) and bool not in types:
            raise ProtocolError(f"{where}.{name}: expected {_names(types)} (got {value!r})")
        if not isinstance(value, types):
            raise ProtocolError(f"{where}.{name}: expected {_names(types)} (got {type(value).__name__})")
        if isinstance(value, float) and not math.isfinite(value):
            raise ProtocolError(f"{where}.{name}: must be finite (got {value!r})")


def _names(types: tuple) -> str:
    return " or ".join("null" if t is type(None) else t.__name__ for t in types)


# ----------------------------------------------------------------------------- actions
def action_to_wire(action: Action) -> dict:
    """An action as it travels (the action-plan file's fields, local metres)."""
    return {"type": action.kind, "ins_id": action.ins_id, "aoi_id": action.node, "x": action.x, "y": action.y,
            "end_time": action.end_time_s}


def action_from_wire(item, where: str = "action") -> Action:
    """The :class:`Action` of a wire dict (``ProtocolError`` naming the bad field)."""
    if not isinstance(item, Mapping):
        raise ProtocolError(f"{where}: an action is a JSON object (got {type(item).__name__})")
    for name in ("type", "ins_id", "aoi_id", "x", "y", "end_time"):
        if name not in item:
            raise ProtocolError(f"{where}.{name}: missing")
    try:
        return Action(item["type"], item["ins_id"], item["aoi_id"], item["x"], item["y"], item["end_time"])
    except ValueError as exc:
        raise ProtocolError(f"{where}: {exc}") from None


def plan_to_wire(plan: ActionPlan) -> dict:
    """The body of a ``plan`` message (without ``issued_s``)."""
    return {"version": plan.version, "vehicle": plan.agent, "actions": [action_to_wire(a) for a in plan.actions]}


def plan_from_wire(message: Mapping) -> ActionPlan:
    """The :class:`ActionPlan` in a ``plan`` message."""
    vehicle = message["vehicle"]
    actions = tuple(action_from_wire(a, f"plan.actions[{k}]") for k, a in enumerate(message["actions"]))
    try:
        return ActionPlan(vehicle, actions, message["mission"], message["version"])
    except ValueError as exc:
        raise ProtocolError(f"plan.actions: {exc}") from None
