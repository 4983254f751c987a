"""The mission's message protocol: every kind round-trips, bad datagrams are named precisely."""

import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

from coroute.actions import ALLOW_LAND, LAND, MOVE, TAKEOFF, Action, ActionPlan
from coroute.mission.protocol import (
    KINDS,
    MAX_DATAGRAM,
    PROTOCOL_VERSION,
    ProtocolError,
    action_from_wire,
    action_to_wire,
    decode,
    encode,
    plan_from_wire,
    plan_to_wire,
    reliable,
)


def envelope(kind, seq=None, **body):
    return {"v": PROTOCOL_VERSION, "kind": kind, "from": "uav", "mission": "m", "boot": "b00t",
            "seq": (1 if reliable(kind) else 0) if seq is None else seq, **body}


EXAMPLES = {
    "hello": dict(vehicle="uav", version=-1, completed=0),
    "mission": dict(state="coroute: 1\n", epoch=1.5e9, scale=50.0, peer=["127.0.0.1", 4000], resume_after=3,
                    telemetry_period_s=0.5, world=None, recharge_until=None),
    "plan": dict(version=2, vehicle="uav", issued_s=12.0,
                 actions=[{"type": TAKEOFF, "ins_id": 4, "aoi_id": "R0", "x": 1.0, "y": 2.0, "end_time": 3.0}]),
    "telemetry": dict(vehicle="ugv", tseq=7, t=10.0, x=1.0, y=2.0, energy_j=None, ins_id=None, completed=3,
                      ready=4, airborne=None, version=2, phase="ready"),
    "completion": dict(vehicle="uav", ins_id=5, type=MOVE, aoi_id="A1", version=2, start_s=1.0, ready_s=None,
                       end_s=9.5, status="done", energy_j=123.0, waited_s=None),
    "replan_request": dict(vehicle="uav", reason="manual", ins_id=None, detail="in the air with no action left"),
    "insert": dict(add=[{"id": "A9", "x": 1.0, "y": 2.0}], remove=[]),
    "end": dict(outcome="completed"),
    "ack": dict(of=12, of_boot="b00t"),
}


def test_every_kind_has_an_example():
    assert set(EXAMPLES) == set(KINDS)


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_each_kind_round_trips(kind):
    message = envelope(kind, **EXAMPLES[kind])
    assert decode(encode(message)) == message


def test_another_protocol_version_is_refused_saying_both():
    message = envelope("end", **EXAMPLES["end"]) | {"v": 2}
    with pytest.raises(ProtocolError, match="v: protocol version 2; this side speaks version 1"):
        decode(json.dumps(message).encode())


@pytest.mark.parametrize("data, match", [
    (b"\xff\xfe", "not a JSON message"),
    (b"[1, 2]", "a message is a JSON object"),
    (b'{"v": 1}', "message.kind: missing"),
])
def test_garbage_is_refused(data, match):
    with pytest.raises(ProtocolError, match=match):
        decode(data)


def test_unknown_kind_and_sender_are_named():
    with pytest.raises(ProtocolError, match="kind: unknown message kind 'shout'"):
        decode(json.dumps(envelope("end", **EXAMPLES["end"]) | {"kind": "shout"}).encode())
    with pytest.raises(ProtocolError, match="from: unknown sender 'ufo'"):
        decode(json.dumps(envelope("end", **EXAMPLES["end"]) | {"from": "ufo"}).encode())


def test_missing_and_mistyped_fields_are_named():
    body = dict(EXAMPLES["telemetry"])
    del body["completed"]
    with pytest.raises(ProtocolError, match="telemetry.completed: missing"):
        decode(json.dumps(envelope("telemetry", **body)).encode())
    with pytest.raises(ProtocolError, match="telemetry.tseq: expected int"):
        decode(json.dumps(envelope("telemetry", **(EXAMPLES["telemetry"] | {"tseq": "7"}))).encode())
    # a boolean is not a number in this protocol, though Python says it is an int
    with pytest.raises(ProtocolError, match="telemetry.tseq: expected int \\(got True\\)"):
        decode(json.dumps(envelope("telemetry", **(EXAMPLES["telemetry"] | {"tseq": True}))).encode())


def test_reliability_must_match_the_kind():
    with pytest.raises(ProtocolError, match="seq: a plan message is sent reliably"):
        encode(envelope("plan", seq=0, **EXAMPLES["plan"]))
    with pytest.raises(ProtocolError, match="seq: a telemetry message is not sent reliably"):
        encode(envelope("telemetry", seq=3, **EXAMPLES["telemetry"]))


def test_non_finite_numbers_and_oversized_messages_are_refused():
    with pytest.raises(ProtocolError, match="telemetry.x: must be finite"):
        encode(envelope("telemetry", **(EXAMPLES["telemetry"] | {"x": float("nan")})))
    huge = envelope("replan_request", **(EXAMPLES["replan_request"] | {"detail": "x" * MAX_DATAGRAM}))
    with pytest.raises(ProtocolError, match="exceeds the datagram limit"):
        encode(huge)


def test_a_bad_action_in_a_plan_names_its_index():
    message = envelope("plan", **EXAMPLES["plan"])
    message["actions"] = [dict(message["actions"][0], ins_id=0)]
    with pytest.raises(ProtocolError, match=r"plan.actions\[0\]: actions.ins_id: must be an integer >= 1"):
        plan_from_wire(message)
    message["actions"] = [{"type": TAKEOFF}]
    with pytest.raises(ProtocolError, match=r"plan.actions\[0\].ins_id: missing"):
        plan_from_wire(message)


def test_a_plan_whose_ids_do_not_increase_is_refused():
    a = action_to_wire(Action(TAKEOFF, 4, "R0", 0.0, 0.0, 0.0))
    b = action_to_wire(Action(LAND, 3, "R1", 1.0, 0.0, 5.0))
    with pytest.raises(ProtocolError, match="does not increase"):
        plan_from_wire(envelope("plan", version=1, vehicle="uav", issued_s=0.0, actions=[a, b]))


def test_a_plan_round_trips_with_its_version():
    plan = ActionPlan("ugv", (Action("allow_takeoff_from_UGV", 1, "R0", 0.0, 0.0, 0.0),
                              Action(MOVE, 5, "N1", 12.0, 0.0, 24.0), Action(ALLOW_LAND, 8, "N1", 12.0, 0.0, 30.0)),
                      "m", version=3)
    message = envelope("plan", issued_s=1.0, **plan_to_wire(plan))
    assert plan_from_wire(decode(encode(message))) == plan


@given(st.sampled_from([TAKEOFF, MOVE, LAND, "emergency_land"]), st.integers(1, 10**9),
       st.floats(-1e7, 1e7), st.floats(-1e7, 1e7), st.floats(0, 1e7), st.booleans())
def test_actions_round_trip(kind, ins_id, x, y, t, no_node):
    node = None if (no_node and kind == "emergency_land") else "A1"
    a = Action(kind, ins_id, node, x, y, t)
    assert action_from_wire(json.loads(json.dumps(action_to_wire(a)))) == a
