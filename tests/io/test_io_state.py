"""The state YAML: hand-checked file, exact round trips, geodetic frames, defaults and errors."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from iotiny import DATA, tiny_instance
from strategies import instances

from coroute import UAV, UGV, Agents, Frame, Instance, Mission, Node, Recharge, Road
from coroute.io import MissionFileError, dump_state, parse_state, read_state, state_to_dict, write_state

MINIMAL = """\
coroute: 1
uav: {speed_mps: 10, battery_j: 2.5e3, power_w: 100}
ugv: {speed_mps: 5}
depot: R0
nodes:
  - {id: R0, type: rnp, x: 0, y: 0}
  - {id: R1, type: rnp, x: 100, y: 0}
  - {id: A7, type: aoi, x: 50, y: 50}
roads:
  - [R0, R1]
"""


def test_tiny_file_is_what_the_writer_writes():
    assert dump_state(tiny_instance()) == (DATA / "tiny.state.yaml").read_text()


def test_tiny_file_reads_as_the_hand_built_instance():
    inst = read_state(DATA / "tiny.state.yaml")
    assert inst == tiny_instance()
    assert inst.uav.endurance_s == 30.0
    assert inst.drive_m[inst.index["R0"], inst.index["R1"]] == 100.0
    assert inst.recharge.rate_w == math.inf


def test_key_order_follows_model_md():
    keys = list(state_to_dict(tiny_instance()))
    assert keys == ["coroute", "mission", "frame", "uav", "ugv", "recharge", "rnp_targets", "depot", "agents",
                    "nodes", "roads"]
    assert list(state_to_dict(tiny_instance())["uav"]) == ["speed_mps", "battery_j", "power_w", "wait_power_w",
                                                             "safety_factor"]


@settings(max_examples=40, deadline=None)
@given(instances())
def test_round_trip_is_exact(instance):
    text = dump_state(instance)
    back = parse_state(text)
    assert back == instance
    assert [(n.x, n.y) for n in back.nodes] == [(n.x, n.y) for n in instance.nodes]  # bit for bit
    assert dump_state(back) == text


def test_round_trip_of_awkward_floats_and_ids(tmp_path):
    nodes = (Node("7", "rnp", 0.1 + 0.2, 1e-5), Node("yes", "road", 1e3 / 3, -0.0), Node("R 2", "rnp", 1e2, 5e-324),
             Node("A:1", "aoi", 12.000000000000002, 7.0))
    inst = Instance(nodes, (Road("7", "yes", 333.33333333333337), Road("yes", "R 2")), "7",
                    UAV(1e1 / 3, 1e20, 1e-3 * 7, 0.1, 0.9), UGV(2.0 / 3), Recharge(0.1, 1e-300 * 1e299),
                    mission=Mission("name: with colon", None, None),
                    agents=Agents("7", "7", uav_energy_j=1e20 * 0.75))
    path = write_state(inst, tmp_path / "deep" / "awkward.state.yaml")
    assert read_state(path) == inst


def test_minimal_file_takes_the_model_defaults():
    inst = parse_state(MINIMAL)
    assert inst.mission == Mission()
    assert inst.frame == Frame()
    assert inst.recharge == Recharge()
    assert not inst.rnp_targets
    assert inst.agents == Agents("R0", "R0")
    assert inst.uav.battery_j == 2500.0 and inst.uav.wait_power_w == 0.0 and inst.uav.safety_factor == 1.0


def test_extension_keys_are_ignored_and_typos_are_not():
    assert parse_state(MINIMAL + "x-notes: {drawn by: hand}\n") == parse_state(MINIMAL)
    with pytest.raises(MissionFileError, match=r"<string>:11: rnp_target: unknown key 'rnp_target'"):
        parse_state(MINIMAL + "rnp_target: true\n")
    with pytest.raises(MissionFileError, match=r":6: nodes\[0\].kind: unknown key 'kind'"):
        parse_state(MINIMAL.replace("{id: R0, type: rnp,", "{id: R0, type: rnp, kind: rnp,"))


def test_model_errors_point_at_the_node_line():
    far = MINIMAL.replace("x: 50, y: 50}", "x: 50, y: 5000}")
    with pytest.raises(MissionFileError) as info:
        parse_state(far, source="far.yaml")
    assert info.value.line == 8 and info.value.key == "nodes[2]" and "'A7'" in str(info.value)
    with pytest.raises(MissionFileError, match=r"m.yaml:2: uav.safety_factor: must be in \(0, 1\]"):
        parse_state(MINIMAL.replace("power_w: 100}", "power_w: 100, safety_factor: 1.5}"), source="m.yaml")
    with pytest.raises(MissionFileError, match=r":10: roads\[0\].length_m: must be a positive"):
        parse_state(MINIMAL.replace("[R0, R1]", "{from: R0, to: R1, length_m: 0}"))


@pytest.mark.parametrize("edit, fragment", [
    (("coroute: 1\n", ""), "missing format version key 'coroute'"),
    (("coroute: 1", "coroute: '1'"), "unsupported format version '1'"),
    (("depot: R0", "depot: 7"), "depot: must be a string (got the number 7"),
    (("depot: R0\n", ""), "depot: missing required key 'depot'"),
    (("roads:\n  - [R0, R1]", "roads:\n  - [R0, R1, R2]"), "roads[0]: a road is [A, B]"),
    (("roads:\n  - [R0, R1]", "roads: {a: b}"), "roads: must be a list (got a mapping)"),
    (("uav: {speed_mps: 10,", "uav: {speed_mps: true,"), "uav.speed_mps: must be a number (got the boolean true)"),
    (("x: 0, y: 0}", "x: 0, y: .nan}"), "nodes[0].y: must be a finite number"),
    (("depot: R0", "depot: R0\nframe: polar"), "frame: must be 'planar' or 'geodetic'"),
    (("depot: R0", "depot: R0\nagents: {uav: {node: A7}, ugv: {node: A7}}"), "agents.uav.node"),
    (("depot: R0", "depot: R0\nmission: {name: m, seed: 1.5}"), "mission.seed: must be an integer"),
    (("{id: R0, type: rnp, x: 0, y: 0}", "{id: R0, type: rnp, lat: 0, lon: 0}"), "lat/lon positions need"),
])
def test_bad_input_names_the_key(edit, fragment):
    with pytest.raises(MissionFileError) as info:
        parse_state(MINIMAL.replace(*edit))
    assert fragment in str(info.value)
    assert info.value.line is not None


def test_not_a_mapping():
    with pytest.raises(MissionFileError, match="must be a YAML mapping"):
        parse_state("- 1\n- 2\n")
    with pytest.raises(MissionFileError, match="must be a YAML mapping"):
        parse_state("")


GEODETIC = """\
coroute: 1
mission: {name: purdue, family: field, seed: null}
frame: geodetic
uav: {speed_mps: 2.0, battery_j: 10000, power_w: 100}
ugv: {speed_mps: 1.0}
depot: R0
nodes:
  - {id: R0, type: rnp, lat: 40.4300, lon: -86.9200}
  - {id: R1, type: rnp, lat: 40.4302, lon: -86.9196}
  - {id: A0, type: aoi, lat: 40.4304, lon: -86.9198}
roads:
  - [R0, R1]
"""


def test_geodetic_origin_defaults_to_the_mean_and_round_trips_exactly():
    inst = parse_state(GEODETIC)
    assert inst.frame.kind == "geodetic"
    assert inst.frame.lat0 == pytest.approx(40.4302, abs=1e-12)
    assert inst.frame.lon0 == pytest.approx(-86.9198, abs=1e-12)
    r0, r1, a0 = inst.nodes
    # 0.0002 degrees of latitude is about 22.2 m, 0.0004 degrees of longitude at 40.43 N about 33.9 m.
    assert r1.y - r0.y == pytest.approx(22.21, abs=0.05)
    assert r1.x - r0.x == pytest.approx(33.92, abs=0.05)
    assert a0.x == pytest.approx(0.0, abs=1e-6)
    text = dump_state(inst)
    assert "frame_origin: {lat: " in text and "lat: 40.43, lon: -86.92}" in text
    back = parse_state(text)
    assert back == inst
    assert dump_state(back) == text


def test_geodetic_explicit_origin_is_kept():
    inst = parse_state(GEODETIC.replace("frame: geodetic", "frame: geodetic\nframe_origin: {lat: 40.43, lon: -86.92}"))
    assert (inst.frame.lat0, inst.frame.lon0) == (40.43, -86.92)
    r0 = inst.nodes[0]
    assert (r0.x, r0.y) == (0.0, 0.0)
    assert parse_state(dump_state(inst)) == inst


@settings(max_examples=20, deadline=None)
@given(instances())
def test_planar_instance_written_geodetic_keeps_positions(instance):
    geo = instance.replace(frame=Frame("geodetic", 47.5, 8.25))
    back = parse_state(dump_state(geo))
    assert back.frame == geo.frame
    for a, b in zip(back.nodes, geo.nodes, strict=True):
        assert math.hypot(a.x - b.x, a.y - b.y) < 1e-6
    assert parse_state(dump_state(back)) == back  # and from then on it is exact


def test_planar_frame_with_a_geographic_anchor_round_trips():
    inst = tiny_instance().replace(frame=Frame("planar", 51.5, -0.12))
    text = dump_state(inst)
    assert "frame: planar\nframe_origin: {lat: 51.5, lon: -0.12}\n" in text
    assert parse_state(text) == inst


@pytest.mark.parametrize("change, key, fragments", [
    (("frame: geodetic", "frame: geodetic\nframe_origin: {lat: 0.0, lon: 0.0}"), "frame_origin",
     ["node 'R0' lies 1.066e+04 km from frame_origin (lat 0, lon 0)", "put frame_origin near the nodes"]),
    (("lat: 40.4304, lon: -86.9198", "lat: -86.9198, lon: 40.4304"), "nodes[0]",
     ["lies 6659 km from the frame's origin", "lat and lon swapped?"]),
    (("lat: 40.4304, lon: -86.9198", "lat: 41.4304, lon: -86.9198"), "nodes[2]",
     ["node 'A0' lies 74.06 km", "distorts distances by 1.01%"]),  # within 100 km, but the scale is off
    (("frame: geodetic", "frame: geodetic\nframe_origin: {lat: 40.43, lon: 200}"), "frame_origin.lon",
     ["must be a longitude in [-180, 180]"]),
])
def test_a_geodetic_origin_far_from_the_nodes_is_refused(change, key, fragments):
    with pytest.raises(MissionFileError) as info:
        parse_state(GEODETIC.replace(*change))
    assert info.value.key == key, str(info.value)
    for fragment in fragments:
        assert fragment in str(info.value), str(info.value)


def test_a_geodetic_mission_tens_of_kilometres_wide_reads():
    wide = GEODETIC.replace("lat: 40.4302, lon: -86.9196", "lat: 40.8302, lon: -86.9196")  # 44 km north
    r0, r1, _ = parse_state(wide).nodes
    assert r1.y - r0.y == pytest.approx(44_400, rel=0.01)
