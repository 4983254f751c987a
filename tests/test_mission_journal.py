"""The manager's journal and the ledger rebuilt from it: durable records, torn tails, hand-checked accounts."""

import json

import pytest

from coroute.actions import plan_actions
from coroute.generate import generate
from coroute.io.live import dump_live_state
from coroute.live import LiveState
from coroute.mission.journal import JOURNAL_VERSION, Journal, JournalError, read_journal
from coroute.mission.ledger import Ledger, plan_record
from coroute.solver import solve


def test_records_append_and_read_back(tmp_path):
    path = tmp_path / "m.journal.jsonl"
    with Journal(path) as j:
        j.append("start", journal=JOURNAL_VERSION, x=1.5)
        j.append("event", time_s=float("inf"), info={"a": [float("nan")]})  # JSON has no inf/nan: null
    records, torn = read_journal(path)
    assert not torn
    assert records == [{"rec": "start", "journal": JOURNAL_VERSION, "x": 1.5},
                       {"rec": "event", "time_s": None, "info": {"a": [None]}}]
    with Journal(path) as j:  # a restarted manager appends to the same file
        j.append("end", outcome="completed")
    assert [r["rec"] for r in read_journal(path)[0]] == ["start", "event", "end"]


def test_a_torn_last_line_is_dropped_and_said(tmp_path):
    path = tmp_path / "m.journal.jsonl"
    with Journal(path) as j:
        j.append("start", journal=JOURNAL_VERSION)
        j.append("event", time_s=1.0)
    with open(path, "ab") as f:
        f.write(b'{"rec":"completion","vehicle":"u')  # the crash came mid-write
    records, torn = read_journal(path)
    assert torn and [r["rec"] for r in records] == ["start", "event"]


def test_a_bad_line_before_the_end_names_its_line(tmp_path):
    path = tmp_path / "m.journal.jsonl"
    path.write_text('{"rec":"start","journal":1}\n{oops}\n{"rec":"end"}\n')
    with pytest.raises(JournalError, match=r"m.journal.jsonl:2: not a journal record"):
        read_journal(path)


@pytest.mark.parametrize("text, match", [
    ('{"rec":"event"}\n', "a journal starts with the mission's 'start' record"),
    ('{"rec":"start","journal":99}\n', "journal version 99; this version reads 1"),
])
def test_a_journal_must_start_with_its_start(tmp_path, text, match):
    path = tmp_path / "m.journal.jsonl"
    path.write_text(text)
    with pytest.raises(JournalError, match=match):
        read_journal(path)


# ----------------------------------------------------------------------------- the ledger
@pytest.fixture(scope="module")
def field():
    instance = generate("field", count=1, seed=0)[0]
    plans = plan_actions(instance, solve(instance, "greedy", seed=0).plan)
    return instance, plans


def completion(vehicle, a, start, end, **extra):
    return {"rec": "completion", "vehicle": vehicle, "ins_id": a.ins_id, "type": a.kind, "aoi_id": a.node,
            "version": 0, "start_s": start, "ready_s": extra.pop("ready_s", None), "end_s": end, "status": "done",
            "energy_j": extra.pop("energy_j", None), "waited_s": extra.pop("waited_s", None), **extra}


def start_records(instance, plans):
    state = LiveState.at_start(instance)
    return [{"rec": "start", "journal": JOURNAL_VERSION, "state": dump_live_state(state), "epoch": 1.0,
             "scale": 50.0, "options": {}},
            {"rec": "plan", **plan_record(plans.uav, plans.ugv, source="solver greedy", time_s=0.0), "cut": None}]


def test_the_ledger_keeps_the_accounts_of_the_first_sortie(field):
    instance, plans = field
    led = Ledger()
    for r in start_records(instance, plans):
        led.apply(r)
    uav, ugv = plans.uav.actions, plans.ugv.actions
    takeoff, first_move = uav[0], uav[1]
    land = next(a for a in uav if a.kind == "land_on_UGV")
    E = instance.uav.battery_j
    assert led.apply(completion("uav", takeoff, 0.0, 2.0, ready_s=1.0, energy_j=E - 300.0)) == []
    assert led.shift == 1.0  # the take-off was 1 s late: the rest of the sortie is due 1 s later
    served = led.apply(completion("uav", first_move, 2.0, first_move.end_time_s + 4.0))
    assert served == [first_move.node]
    assert led.records[-1].due_s == first_move.end_time_s + 1.0
    # The same completion again (a retransmission after a restart) would not count twice:
    assert led.apply(completion("uav", first_move, 2.0, first_move.end_time_s + 4.0)) == []
    assert list(led.served).count(first_move.node) == 1
    touchdown = land.end_time_s + 5.0
    led.apply(completion("uav", land, 50.0, touchdown, ready_s=touchdown - 3.0, waited_s=2.0, energy_j=E * 0.2))
    (sortie,) = led.sorties
    assert sortie.takeoff_s == 1.0 and sortie.touchdown_s == touchdown
    assert sortie.executed_s == pytest.approx(touchdown - 1.0)
    assert sortie.waiting_s == 2.0 and sortie.moving_s == pytest.approx(touchdown - 3.0)
    assert sortie.usable_j == pytest.approx(E - (1 - instance.uav.safety_factor) * E)  # it took off full
    # field recharges are a fixed 30 s
    assert led.recharge_end == pytest.approx(touchdown + 30.0)
    assert led.completed == {"uav": land.ins_id, "ugv": 0}
    assert led.remaining("ugv") == tuple(a.shifted(1.0) for a in ugv)


def test_a_cut_plan_gives_the_agents_the_actions_up_to_a_landing(field):
    instance, plans = field
    led = Ledger()
    records = start_records(instance, plans)
    land = next(a for a in plans.uav if a.kind == "land_on_UGV")
    records[1]["cut"] = land.ins_id
    for r in records:
        led.apply(r)
    assert led.plans["uav"].last_ins_id == land.ins_id
    assert led.plans["ugv"].actions[-1].ins_id == land.ins_id  # the UGV's allow_land_on_UGV
    assert led.intended["uav"] == plans.uav


def test_inserted_targets_join_the_mission(field):
    instance, plans = field
    led = Ledger()
    for r in start_records(instance, plans):
        led.apply(r)
    led.apply({"rec": "targets", "time_s": 5.0, "added": [{"id": "A9", "x": 20.0, "y": 20.0}], "removed": []})
    assert "A9" in led.pending() and led.inserted == ["A9"] and led.targets_changed
    assert led.instance.node("A9").kind == "aoi"
    led.apply({"rec": "plan", **plan_record(plans.uav, plans.ugv, source="solver greedy", time_s=9.0)})
    assert not led.targets_changed  # a solver's plan takes them in


def test_an_unknown_record_is_refused():
    with pytest.raises(ValueError, match="unknown journal record 'magic'"):
        Ledger().apply({"rec": "magic"})


def test_json_of_the_records_is_what_the_journal_holds(tmp_path, field):
    instance, plans = field
    path = tmp_path / "j.jsonl"
    with Journal(path) as j:
        for r in start_records(instance, plans):
            j.append(r.pop("rec"), **r)
    replayed = Ledger()
    for r in read_journal(path)[0]:
        replayed.apply(r)
    assert replayed.plans["uav"] == plans.uav.with_actions(plans.uav.actions, version=0)
    assert json.loads(path.read_text().splitlines()[1])["source"] == "solver greedy"


def test_a_completion_overtaken_by_the_next_keeps_its_action_pending(field):
    instance, plans = field
    led = Ledger()
    for r in start_records(instance, plans):
        led.apply(r)
    uav = plans.uav.actions
    led.apply(completion("uav", uav[0], 0.0, 0.0, ready_s=0.0))
    led.apply(completion("uav", uav[2], 20.0, 30.0))  # the report of uav[1] is still on its way
    assert led.completed["uav"] == uav[2].ins_id
    assert [a.ins_id for a in led.remaining("uav")][:1] == [uav[1].ins_id]
    assert uav[1].node not in led.served
    led.apply(completion("uav", uav[1], 10.0, 20.0))
    assert uav[1].node in led.served and uav[1].ins_id not in [a.ins_id for a in led.remaining("uav")]
