"""The action-plan YAML: the hand-checked pair, the ins_id rules, and exact read-back."""

from __future__ import annotations

import re

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from iotiny import DATA, tiny_instance, tiny_plan
from strategies import instances, plans

from coroute import Frame, Plan, Sortie, ViolationKind, evaluate
from coroute.io import (
    MissionFileError,
    action_plans,
    dump_action_plans,
    parse_action_plans,
    read_action_plans,
    write_action_plans,
)


def test_tiny_files_are_what_the_writer_writes():
    uav_text, ugv_text = dump_action_plans(tiny_instance(), tiny_plan())
    assert uav_text == (DATA / "tiny.uav.yaml").read_text()
    assert ugv_text == (DATA / "tiny.ugv.yaml").read_text()


def test_tiny_actions_by_hand():
    uav, ugv = action_plans(tiny_instance(), tiny_plan())
    assert (uav["coroute"], uav["mission"], uav["agent"], ugv["agent"]) == (1, "tiny", "uav", "ugv")
    assert [(a["type"], a["aoi_id"], a["ins_id"], a["end_time"]) for a in uav["actions"]] == [
        ("takeoff_from_UGV", "R0", 1, 0.0), ("move_to_location", "A0", 2, 13.0), ("land_on_UGV", "R1", 5, 26.0),
        ("takeoff_from_UGV", "R1", 6, 36.0), ("move_to_location", "A1", 7, 42.0), ("land_on_UGV", "R1", 8, 48.0)]
    assert [(a["type"], a["aoi_id"], a["ins_id"], a["end_time"]) for a in ugv["actions"]] == [
        ("allow_takeoff_from_UGV", "R0", 1, 0.0), ("move_to_location", "N0", 3, 10.0),
        ("move_to_location", "R1", 4, 20.0), ("allow_land_on_UGV", "R1", 5, 26.0),
        ("allow_takeoff_from_UGV", "R1", 6, 36.0), ("allow_land_on_UGV", "R1", 8, 48.0)]
    assert uav["actions"][1]["location"] == {"x": 50.0, "y": 120.0}


def test_tiny_files_read_back_as_the_expanded_plan(tmp_path):
    inst, plan = tiny_instance(), tiny_plan()
    back = read_action_plans(inst, DATA / "tiny.uav.yaml", DATA / "tiny.ugv.yaml")
    assert back == plan.expanded(inst)
    assert back.sorties[0].ugv_route == ("R0", "N0", "R1")
    assert evaluate(inst, back).mission_time_s == 58.0
    paths = write_action_plans(inst, plan, tmp_path / "a" / "uav.yaml", tmp_path / "a" / "ugv.yaml")
    assert read_action_plans(inst, *paths) == back


def check_ins_id_rules(uav_doc: dict, ugv_doc: dict, n_sorties: int) -> None:
    uav, ugv = uav_doc["actions"], ugv_doc["actions"]
    for actions in (uav, ugv):
        ids = [a["ins_id"] for a in actions]
        assert ids == sorted(set(ids)), "ins_ids increase within a file"
    pairs = {"takeoff_from_UGV": "allow_takeoff_from_UGV", "land_on_UGV": "allow_land_on_UGV"}
    paired_uav = [a for a in uav if a["type"] in pairs]
    paired_ugv = [a for a in ugv if a["type"] in pairs.values()]
    assert len(paired_uav) == len(paired_ugv) == 2 * n_sorties
    for a, b in zip(paired_uav, paired_ugv, strict=True):
        assert pairs[a["type"]] == b["type"] and a["ins_id"] == b["ins_id"] and a["aoi_id"] == b["aoi_id"]
        assert a["end_time"] == b["end_time"]
    all_ids = [a["ins_id"] for a in uav + ugv]
    assert len(set(all_ids)) == len(all_ids) - 2 * n_sorties, "only the pairs share an ins_id"
    assert sorted(set(all_ids)) == list(range(1, len(set(all_ids)) + 1))


def check_ugv_on_road(instance, ugv_doc: dict) -> None:
    roads = {frozenset((r.a, r.b)) for r in instance.roads}
    here = None
    for a in ugv_doc["actions"]:
        if a["type"] == "move_to_location":
            assert frozenset((here, a["aoi_id"])) in roads
        here = a["aoi_id"]


def check_round_trip(instance, plan: Plan) -> None:
    uav_doc, ugv_doc = action_plans(instance, plan)
    check_ins_id_rules(uav_doc, ugv_doc, len(plan))
    check_ugv_on_road(instance, ugv_doc)
    uav_text, ugv_text = dump_action_plans(instance, plan)
    back = parse_action_plans(instance, uav_text, ugv_text)
    assert back == plan.expanded(instance)
    before, after = evaluate(instance, plan), evaluate(instance, back)
    assert after.mission_time_s == before.mission_time_s
    assert after.feasible == before.feasible


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_random_plans_round_trip(data):
    instance = data.draw(instances())
    plan = data.draw(plans(instance))
    check_round_trip(instance, plan)


def feasible_plan(instance) -> Plan | None:
    """Serve the targets one sortie each, greedily, from wherever the vehicles are; None if stuck."""
    rnps = [instance.nodes[i].id for i in instance.rnp_indices]
    sorties: list[Sortie] = []
    here = instance.depot
    for target in [instance.nodes[i].id for i in instance.target_indices]:
        if target not in evaluate(instance, Plan(tuple(sorties))).uncovered:
            continue
        for end in [here, *rnps]:
            trial = Plan((*sorties, Sortie(here, (target,), end)))
            if not any(v.kind == ViolationKind.ENERGY for v in evaluate(instance, trial).violations):
                sorties.append(trial.sorties[-1])
                here = end
                break
        else:
            return None
    plan = Plan(tuple(sorties))
    return plan if evaluate(instance, plan).feasible else None


@settings(max_examples=30, deadline=None)
@given(instances())
def test_feasible_plans_round_trip(instance):
    plan = feasible_plan(instance)
    assume(plan is not None)
    check_round_trip(instance, plan)


@settings(max_examples=15, deadline=None)
@given(st.data())
def test_geodetic_action_plans_round_trip(data):
    instance = data.draw(instances()).replace(frame=Frame("geodetic", -33.9, 151.2))
    plan = data.draw(plans(instance))
    uav_doc, _ = action_plans(instance, plan)
    for a in uav_doc["actions"]:
        assert set(a["location"]) == {"lat", "lon"}
    check_round_trip(instance, plan)


def test_empty_plan_and_repositioning_flight():
    inst = tiny_instance()
    check_round_trip(inst, Plan())
    check_round_trip(inst, Plan((Sortie("R0", (), "R0"), Sortie("R0", (), "R1"))))


def test_malformed_plan_is_refused():
    with pytest.raises(ValueError, match="malformed plan"):
        action_plans(tiny_instance(), Plan((Sortie("R1", ("A0",), "R1"),)))


def test_files_for_another_mission_are_refused():
    uav_text, ugv_text = dump_action_plans(tiny_instance(), tiny_plan())
    with pytest.raises(MissionFileError, match=r"u.yaml:2: mission: this file is for mission 'other'"):
        parse_action_plans(tiny_instance(), uav_text.replace("mission: tiny", "mission: other"), ugv_text,
                           uav_source="u.yaml")


def test_moves_outside_a_sortie_are_refused():
    inst = tiny_instance()
    plan = Plan((Sortie("R0", ("A0",), "R0"),))  # the UGV waits at R0: no UGV moves
    uav_text, ugv_text = dump_action_plans(inst, plan)
    assert ugv_text.count("move_to_location") == 0
    drive = "  - {type: move_to_location, location: {x: 50.0, y: 0.0}, ins_id: 9, aoi_id: N0, end_time: 30.0}\n"
    with pytest.raises(MissionFileError, match=r"<ugv>:7: actions\[2\].type: .*never drives with the UAV docked"):
        parse_action_plans(inst, uav_text, ugv_text + drive)
    fly = "  - {type: move_to_location, location: {x: 50.0, y: 0.0}, ins_id: 9, aoi_id: N0, end_time: 30.0}\n"
    with pytest.raises(MissionFileError, match=r"<uav>:8: actions\[3\].type: move_to_location outside a sortie"):
        parse_action_plans(inst, uav_text + fly, ugv_text)


def test_wrong_location_in_geodetic_frame():
    inst = tiny_instance().replace(frame=Frame("geodetic", 40.0, -86.0))
    uav_text, ugv_text = dump_action_plans(inst, tiny_plan())
    parse_action_plans(inst, uav_text, ugv_text)
    bad = re.sub(r"lat: 40\.0010[0-9]*", "lat: 40.01", uav_text, count=1)
    assert bad != uav_text
    with pytest.raises(MissionFileError, match=r"actions\[1\]\.location: \(lat 40.01"):
        parse_action_plans(inst, bad, ugv_text)


def test_sortie_counts_and_pair_nodes_must_agree():
    inst = tiny_instance()
    uav_text, ugv_text = dump_action_plans(inst, tiny_plan())
    first_sortie_only = "".join(ugv_text.splitlines(keepends=True)[:8])
    with pytest.raises(MissionFileError, match=r"<uav>:8: actions\[3\].type: the UAV file has 2 sorties and the UGV"):
        parse_action_plans(inst, uav_text, first_sortie_only)
    # The UAV lands at R0 (location agreeing) while the UGV allows the landing at R1.
    lands_at_r0 = uav_text.replace("{type: land_on_UGV, location: {x: 100.0, y: 0.0}, ins_id: 5, aoi_id: R1",
                                   "{type: land_on_UGV, location: {x: 0.0, y: 0.0}, ins_id: 5, aoi_id: R0")
    assert lands_at_r0 != uav_text
    with pytest.raises(MissionFileError, match=r"<uav>:7: actions\[2\].aoi_id: land_on_UGV at 'R0' but its "
                                               r"allow_land_on_UGV \(<ugv>:8\) is at 'R1'"):
        parse_action_plans(inst, lands_at_r0, ugv_text)


def test_ugv_step_along_a_road_longer_than_the_shortest_path_is_refused():
    from coroute import Road

    inst = tiny_instance()
    # A direct road R0-R1 of 150 m next to the 100 m path through N0.
    detour = inst.replace(roads=(*inst.roads, Road("R0", "R1", 150.0)))
    uav_text, ugv_text = dump_action_plans(detour, tiny_plan())
    direct = ugv_text.replace(
        "  - {type: move_to_location, location: {x: 50.0, y: 0.0}, ins_id: 3, aoi_id: N0, end_time: 10.0}\n", "")
    with pytest.raises(MissionFileError, match=r"<ugv>:6: actions\[1\].aoi_id: the road 'R0'-'R1' \(150 m\) is longer"):
        parse_action_plans(detour, uav_text, direct)


@pytest.mark.parametrize("old, new, message", [
    ("agent: uav", "agent: ugv", r"u.yaml:3: agent: expected agent: uav in the UAV file \(got 'ugv'\)"),
    ("mission: tiny", "mission: [tiny]", r"u.yaml:2: mission: "),
    ("type: move_to_location, location: {x: 50.0, y: 120.0}",
     "type: allow_land_on_UGV, location: {x: 50.0, y: 120.0}",
     r"u.yaml:6: actions\[1\].type: unknown UAV action 'allow_land_on_UGV' \(allow_land_on_UGV is a UGV primitive\)"),
    ("ins_id: 2,", "ins_id: 1,", r"u.yaml:6: actions\[1\].ins_id: ins_id 1 does not increase"),
    ("aoi_id: A0", "aoi_id: A9", r"u.yaml:6: actions\[1\].aoi_id: unknown node 'A9'"),
    ("{x: 50.0, y: 120.0}", "{x: 50.0, y: 100.0}", r"u.yaml:6: actions\[1\].location: \(x 50.0, y 100.0\) is 20.000 m"),
    ("end_time: 13.0", "end_time: -1", r"u.yaml:6: actions\[1\].end_time: "),
])
def test_both_readers_refuse_a_bad_header_or_action_alike(old, new, message):
    # The plan from the mission's start and a typed plan as it stands are read by one header and action reader.
    from coroute.io.actions import parse_typed_action_plans

    uav_text, ugv_text = dump_action_plans(tiny_instance(), tiny_plan())
    assert old in uav_text
    bad = uav_text.replace(old, new, 1)
    errors = []
    for parse in (parse_action_plans, parse_typed_action_plans):
        with pytest.raises(MissionFileError, match=message) as info:
            parse(tiny_instance(), bad, ugv_text, uav_source="u.yaml")
        errors.append(str(info.value))
    # Alike but for the primitives each takes (the typed reader also takes the replanners' emergency ones).
    assert errors[0].split("; expected")[0] == errors[1].split("; expected")[0]
