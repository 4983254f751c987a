"""The simulator's files: events, disturbance, typed action plans, and the outputs folder.

Every bad input fails with one line naming the file, the line and the key.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from coroute import UAV, Frame, Node
from coroute.actions import (
    ALLOW_TAKEOFF,
    EMERGENCY_LAND,
    MOVE,
    RECOVER,
    TAKEOFF,
    Action,
    ActionPlan,
    ActionPlans,
    plan_actions,
)
from coroute.io import MissionFileError
from coroute.io.actions import (
    parse_typed_action_plans,
    read_typed_action_plans,
    typed_action_plan_doc,
    write_typed_action_plans,
)
from coroute.io.emit import dump
from coroute.io.events import parse_events, read_events, write_events
from coroute.sim import Disturbance, TargetEvent, parse_disturbance, read_disturbance, simulate
from coroute.sim.output import read_result, write_outputs
from tests.io.iotiny import tiny_instance, tiny_plan
from tests.strategies import instances, plans


def expect_error(call, line: int | None, *fragments: str) -> None:
    with pytest.raises(MissionFileError) as info:
        call()
    message = str(info.value)
    assert "\n" not in message
    assert info.value.line == line, message
    for fragment in fragments:
        assert fragment in message, f"{fragment!r} not in {message!r}"


# ---------------------------------------------------------------------- events
GOOD_EVENTS = """coroute: 1
mission: tiny
events:
  - {time_s: 30.0, add: [{id: A2, x: 20.0, y: 60.0}]}
  - time_s: 5
    add:
      - {id: A3, x: 150.0, y: 40.0}
    remove: [A1]
"""


def test_events_read_in_time_order_and_round_trip(tmp_path):
    inst = tiny_instance()
    events = parse_events(GOOD_EVENTS, inst)
    assert [e.time_s for e in events] == [5.0, 30.0]
    assert events[0].added == (Node("A3", "aoi", 150.0, 40.0),) and events[0].removed == ("A1",)
    path = write_events(tmp_path / "e" / "events.yaml", inst, events)
    assert read_events(path, inst) == events


def test_geodetic_events_round_trip(tmp_path):
    inst = tiny_instance().replace(frame=Frame("geodetic", 41.87, -87.65))
    events = (TargetEvent(12.5, (Node("A2", "aoi", 20.0, 60.0),)),)
    path = write_events(tmp_path / "events.yaml", inst, events)
    assert "lat:" in path.read_text()
    back = read_events(path, inst)
    assert back[0].added[0].x == pytest.approx(20.0, abs=1e-6) and back[0].added[0].y == pytest.approx(60.0, abs=1e-6)


@pytest.mark.parametrize("text, line, fragments", [
    ("coroute: 2\nmission: tiny\nevents: []\n", 1, ["coroute", "version 2"]),
    ("coroute: 1\nmission: other\nevents: []\n", 2, ["mission", "'other'"]),
    ("coroute: 1\nmission: tiny\nevents: {}\n", 3, ["events", "must be a list"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - {add: [{id: A2, x: 1, y: 2}]}\n", 4, ["events[0].time_s", "missing"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - {time_s: -1, remove: [A0]}\n", 4, ["events[0].time_s", ">= 0"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - {time_s: .nan, remove: [A0]}\n", 4, ["time_s", "finite"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - {time_s: 3}\n", 4, ["events[0]", "'add'"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - {time_s: 3, ad: []}\n", 4, ["events[0].ad", "unknown key"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - time_s: 3\n    add:\n      - {id: A0, x: 1, y: 2}\n", 6,
     ["events[0].add[0]", "already a node"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - time_s: 3\n    add:\n      - {id: A5, x: 1}\n", 6,
     ["events[0].add[0].y", "missing"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - time_s: 3\n    add:\n      - {id: 7, x: 1, y: 2}\n", 6,
     ["events[0].add[0].id", "quote it"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - time_s: 3\n    remove: [R1]\n", 5, ["events[0].remove[0]", "not an AOI"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - time_s: 3\n    add:\n      - {id: A9, x: 9000, y: 9000}\n", 6,
     ["events[0].add[0]", "cannot be served"]),
    ("coroute: 1\nmission: tiny\nevents:\n  - {time_s: 3, add: [{id: A5, x: 1, y: 2}]}\n"
     "  - {time_s: 4, add: [{id: A5, x: 3, y: 2}]}\n", 5, ["events[1].add[0]", "already a node"]),
    ("- just a list\n", 1, ["YAML mapping"]),
])
def test_bad_events_files(text, line, fragments):
    expect_error(lambda: parse_events(text, tiny_instance(), source="ev.yaml"), line, "ev.yaml", *fragments)


# ---------------------------------------------------------------------- disturbance
def test_disturbance_file_starts_from_its_preset():
    inst = tiny_instance()
    d = parse_disturbance("coroute: 1\ndisturbance: {preset: paper, wind_speed_mps: 1.5, takeoff_s: 4}\n", inst)
    assert d == Disturbance.paper(inst.uav.speed_mps).replace(wind_speed_mps=1.5, takeoff_s=4.0)
    assert parse_disturbance("coroute: 1\ndisturbance: {speed_factor: 0.9}\n", inst) == Disturbance(speed_factor=0.9)
    assert Disturbance.paper(10.0).gust_sigma_mps == 1.0 and Disturbance().undisturbed
    assert not Disturbance.paper(10.0).undisturbed


def test_disturbance_file_from_disk(tmp_path):
    path = tmp_path / "d.yaml"
    path.write_text("coroute: 1\ndisturbance: {preset: none, gps_sigma_m: 0.3, arrival_radius_m: 0.5}\n")
    assert read_disturbance(path, tiny_instance()).gps_sigma_m == 0.3


@pytest.mark.parametrize("body, line, fragments", [
    ("disturbance: {preset: windy}", 2, ["disturbance.preset", "unknown preset"]),
    ("disturbance: {speed_factr: 0.9}", 2, ["disturbance.speed_factr", "unknown key"]),
    ("disturbance: {speed_factor: -0.9}", 2, ["disturbance.speed_factor", "> 0"]),
    ("disturbance: {gust_sigma_mps: fast}", 2, ["disturbance.gust_sigma_mps", "must be a number"]),
    ("disturbance: {dwell_s: .inf}", 2, ["disturbance.dwell_s", "finite"]),
    ("disturbance: {landing_s: -2}", 2, ["disturbance.landing_s", ">= 0"]),
    ("disturbance: 3", 2, ["disturbance", "mapping"]),
    ("nothing: 1", 2, ["nothing", "unknown key"]),
])
def test_bad_disturbance_files(body, line, fragments):
    text = f"coroute: 1\n{body}\n"
    expect_error(lambda: parse_disturbance(text, tiny_instance(), source="d.yaml"), line, "d.yaml", *fragments)


# ---------------------------------------------------------------------- typed action plans
def emergency_plans() -> ActionPlans:
    uav = ActionPlan("uav", (Action(TAKEOFF, 11, "R0", 0, 0, 100.0), Action(MOVE, 12, "A0", 50, 120, 113.0),
                             Action(EMERGENCY_LAND, 15, None, 48.5, 101.25, 115.0)), "tiny", version=3)
    ugv = ActionPlan("ugv", (Action(ALLOW_TAKEOFF, 11, "R0", 0, 0, 100.0), Action(MOVE, 13, "N0", 50, 0, 110.0),
                             Action(RECOVER, 15, "N0", 50, 0, 120.0)), "tiny", version=3)
    return ActionPlans(uav, ugv)


@pytest.mark.parametrize("frame", [Frame(), Frame("geodetic", 41.87, -87.65)])
def test_typed_plans_round_trip(tmp_path, frame):
    inst = tiny_instance().replace(frame=frame)
    for ap in (emergency_plans(), plan_actions(inst, tiny_plan(), start_time_s=7.25, first_ins_id=40, version=1)):
        paths = write_typed_action_plans(inst, ap, tmp_path / "u.yaml", tmp_path / "g.yaml")
        back = read_typed_action_plans(inst, *paths)
        for a, b in zip(back.uav.actions + back.ugv.actions, ap.uav.actions + ap.ugv.actions, strict=True):
            assert (a.kind, a.ins_id, a.node, a.end_time_s) == (b.kind, b.ins_id, b.node, b.end_time_s)
            assert a.x == pytest.approx(b.x, abs=1e-6) and a.y == pytest.approx(b.y, abs=1e-6)
        assert back.uav.version == ap.uav.version
        if frame.kind == "planar":
            assert back == ActionPlans(ap.uav, ap.ugv)


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_typed_plans_of_any_plan_round_trip_exactly(data):
    inst = data.draw(instances())
    ap = plan_actions(inst, data.draw(plans(inst)), start_time_s=data.draw(st.floats(0, 1e4)),
                      first_ins_id=data.draw(st.integers(1, 1000)))
    uav_text, ugv_text = (dump(typed_action_plan_doc(inst, p)) for p in (ap.uav, ap.ugv))
    assert parse_typed_action_plans(inst, uav_text, ugv_text) == ActionPlans(ap.uav, ap.ugv)


def _typed_texts():
    inst = tiny_instance()
    p = emergency_plans()
    return inst, dump(typed_action_plan_doc(inst, p.uav)), dump(typed_action_plan_doc(inst, p.ugv))


@pytest.mark.parametrize("which, old, new, line, fragments", [
    ("uav", "ins_id: 12", "ins_id: 10", 7, ["actions[1].ins_id", "does not increase"]),
    ("uav", "type: move_to_location", "type: recover_UAV", 7, ["actions[1].type", "unknown UAV action"]),
    ("uav", "{x: 50.0, y: 120.0}", "{x: 51.0, y: 120.0}", 7, ["actions[1].location", "from node 'A0'"]),
    ("uav", "ins_id: 15", "ins_id: 16", 8, ["actions[2].ins_id", "no recover_UAV with that ins_id"]),
    ("ugv", "aoi_id: N0, end_time: 110.0", "aoi_id: A0, end_time: 110.0", 7,
     ["g.yaml", "actions[1].aoi_id", "stays on the road"]),
    ("ugv", "ins_id: 13", "ins_id: 12", 7, ["u.yaml", "actions[1].ins_id", "also used by the UGV"]),
    ("uav", "agent: uav", "agent: ugv", 3, ["agent", "swapped"]),
    ("uav", "version: 3", "version: -3", 4, ["version", ">= 0"]),
])
def test_bad_typed_plans(which, old, new, line, fragments):
    inst, uav, ugv = _typed_texts()
    if which == "uav":
        assert old in uav
        uav = uav.replace(old, new, 1)
    else:
        assert old in ugv
        ugv = ugv.replace(old, new, 1)
    expect_error(lambda: parse_typed_action_plans(inst, uav, ugv, uav_source="u.yaml", ugv_source="g.yaml"), line,
                 *fragments)


# ---------------------------------------------------------------------- the outputs
def test_outputs_read_back(tmp_path):
    inst = tiny_instance().replace(uav=UAV(10, 6000, 100, 0, 1.0))
    r = simulate(inst, plan_actions(inst, tiny_plan()), seed=5, disturbance="paper",
                 events=[TargetEvent(3.0, (Node("A2", "aoi", 150.0, 40.0),))], resolve="greedy")
    paths = write_outputs(r, tmp_path / "out", name="tiny")
    assert sorted(p.name for p in paths.values()) == ["tiny.actions.csv", "tiny.sim.json", "tiny.trace.csv",
                                                       "tiny.uav.yaml", "tiny.ugv.yaml"]
    back = read_result(paths["json"], r.final_instance)
    assert back.sorties == r.sorties and back.actions == _nan_free(r.actions, back.actions)
    assert back.events == tuple(e for e in _json_events(r.events))
    assert (back.served, back.pending, back.inserted, back.outcome) == (r.served, r.pending, r.inserted, r.outcome)
    for key, col in r.trace.columns.items():
        if key == "vehicle":
            assert list(col) == list(back.trace.columns[key])
        else:
            assert np.array_equal(col, back.trace.columns[key], equal_nan=True)
    assert back.executed == r.executed


def _nan_free(expected, got):
    # NaN != NaN: compare the records field by field, NaN matching NaN.
    for a, b in zip(expected, got, strict=True):
        for f in a.__dataclass_fields__:
            x, y = getattr(a, f), getattr(b, f)
            assert x == y or (isinstance(x, float) and math.isnan(x) and math.isnan(y)), (f, x, y)
    return got


def _json_events(events):
    import json

    from coroute.json_ready import json_ready

    for e in events:
        d = json.loads(json.dumps(json_ready(e.to_dict())))
        yield type(e)(d.pop("time_s"), d.pop("kind"), d.pop("vehicle"), d.pop("ins_id"), d)
