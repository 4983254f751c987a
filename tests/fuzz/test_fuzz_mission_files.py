"""Fuzzing the mission files: mutated state, live-state, action-plan, plan, events and disturbance files
read, or are refused in one line.

A state file that reads must also write back equal, and plan: the default solver's plan is
feasible when it says so (by the evaluator), and its action plans read back to the same
mission time. Hostile files (alias bombs, recursive aliases, deep nesting, binary and
UTF-16 text, oversized files) are refused quickly and in bounded memory.
"""

from __future__ import annotations

import contextlib
import io
import shutil
import tempfile
from pathlib import Path

import pytest
from fuzzing import attempt, extreme_numbers, fuzz_settings, mutated_bytes, mutated_text, peak_memory
from hypothesis import given
from hypothesis import strategies as st
from missions import (
    DATA,
    DISTURBANCE,
    EVENTS,
    GEODETIC,
    HOSTILE_FILES,
    INSTANCE,
    LIVE_AIRBORNE,
    LIVE_DOCKED,
    MANY_ALIASES,
    PLAN,
    ROOMY,
    STATE,
    TYPED_UAV,
    TYPED_UGV,
    UAV,
    UGV,
    plan_and_check,
)

from coroute import evaluate
from coroute.cli import main
from coroute.io import (
    MissionFileError,
    decode_text,
    dump_live_state,
    parse_action_plans,
    parse_live_state,
    parse_plan,
    parse_state,
    read_state,
    text,
)
from coroute.io.actions import parse_typed_action_plans, typed_action_plan_doc
from coroute.io.emit import dump
from coroute.io.events import events_doc, parse_events
from coroute.sim.disturbance import parse_disturbance
from coroute.sim.output import read_result


def read_then_plan(target: str, text_: str) -> None:
    """Read a state text; when it reads, write it back, plan it and read its action plans back."""
    outcome, instance = attempt(target, lambda: parse_state(text_, "fuzz.state.yaml"), text_)
    if outcome == "ok":
        attempt("state+solve", lambda: plan_and_check(instance), text_)


@fuzz_settings(400)
@given(mutated_text(STATE) | mutated_text(ROOMY) | mutated_text(GEODETIC))
def test_mutated_state_files(text_):
    read_then_plan("state", text_)


@fuzz_settings(300)
@given(extreme_numbers(ROOMY) | extreme_numbers(GEODETIC) | extreme_numbers(STATE))
def test_extreme_numbers_in_state_files(text_):
    # 1e308, 5e-324, huge integers in every numeric field: refused at the field that is wrong (never a
    # numpy warning), or a mission that plans to a finite time and reads back.
    read_then_plan("state numbers", text_)


@fuzz_settings(100)
@given(mutated_bytes(STATE))
def test_state_files_that_are_not_utf8(data):
    attempt("state bytes", lambda: parse_state(decode_text(data, "fuzz.state.yaml"), "fuzz.state.yaml"), data)


@fuzz_settings(300)
@given(st.booleans().flatmap(lambda uav: mutated_text(UAV if uav else UGV).map(lambda t: (uav, t))))
def test_mutated_action_plans(case):
    mutated_uav, text_ = case
    uav, ugv = (text_, UGV) if mutated_uav else (UAV, text_)
    outcome, plan = attempt("action plans", lambda: parse_action_plans(INSTANCE, uav, ugv, uav_source="u.yaml",
                                                                     ugv_source="g.yaml"), text_)
    if outcome == "ok":
        attempt("action plans", lambda: evaluate(INSTANCE, plan), text_)


@fuzz_settings(200)
@given(st.booleans().flatmap(lambda uav: mutated_text(TYPED_UAV if uav else TYPED_UGV).map(lambda t: (uav, t))))
def test_mutated_typed_action_plans(case):
    mutated_uav, text_ = case
    uav, ugv = (text_, TYPED_UGV) if mutated_uav else (TYPED_UAV, text_)
    outcome, plans = attempt("typed action plans", lambda: parse_typed_action_plans(
        INSTANCE, uav, ugv, uav_source="u.yaml", ugv_source="g.yaml"), text_)
    if outcome == "ok":  # what reads writes back the same
        again = (dump(typed_action_plan_doc(INSTANCE, p)) for p in (plans.uav, plans.ugv))
        attempt("typed action plans", lambda: parse_typed_action_plans(INSTANCE, *again) == plans, text_)


@fuzz_settings(200)
@given(mutated_text(PLAN))
def test_mutated_plan_files(text_):
    outcome, plan_file = attempt("plan file", lambda: parse_plan(text_, "fuzz.plan.yaml", instance=INSTANCE), text_)
    if outcome == "ok":
        attempt("plan file", lambda: evaluate(INSTANCE, plan_file.plan), text_)


@fuzz_settings(200)
@given(mutated_text(LIVE_AIRBORNE) | mutated_text(LIVE_DOCKED))
def test_mutated_live_states(text_):
    outcome, live = attempt("live state", lambda: parse_live_state(text_, "fuzz.live.yaml"), text_)
    if outcome == "ok":
        attempt("live state", lambda: parse_live_state(dump_live_state(live)), text_)
        if live.uav.state == "docked":  # the rest of the mission, for a planner
            attempt("live state", lambda: parse_state(text_, "fuzz.live.yaml"), text_)


@fuzz_settings(200)
@given(mutated_text(EVENTS) | extreme_numbers(EVENTS))
def test_mutated_events_files(text_):
    outcome, events = attempt("events", lambda: parse_events(text_, INSTANCE, source="fuzz.events.yaml"), text_)
    if outcome == "ok":
        attempt("events", lambda: parse_events(dump(events_doc(INSTANCE, events)), INSTANCE) == events, text_)


@fuzz_settings(100)
@given(mutated_text(DISTURBANCE) | extreme_numbers(DISTURBANCE))
def test_mutated_disturbance_files(text_):
    attempt("disturbance", lambda: parse_disturbance(text_, INSTANCE, source="fuzz.disturbance.yaml"), text_)


def _simulation_record() -> Path:
    """A folder of ``coroute simulate``'s outputs for the tiny mission; the path of its ``.sim.json``."""
    out = Path(tempfile.mkdtemp(prefix="coroute-fuzz-sim-"))
    with contextlib.redirect_stdout(io.StringIO()):
        files = [str(DATA / f"tiny.{k}.yaml") for k in ("state", "uav", "ugv")]
        assert main(["simulate", *files, "--seed", "1", "--out", str(out)]) == 0
    return next(out.glob("*.sim.json"))


SIM_RECORD = _simulation_record()
SIM_JSON = SIM_RECORD.read_text()


@fuzz_settings(100)
@given(mutated_text(SIM_JSON) | extreme_numbers(SIM_JSON))
def test_mutated_simulation_records(text_):
    """What ``coroute plot --execution`` reads: a simulation's record, mutated, reads or is refused in one line."""
    folder = Path(tempfile.mkdtemp(prefix="coroute-fuzz-sim-"))
    try:
        for path in SIM_RECORD.parent.iterdir():
            shutil.copy(path, folder / path.name)
        (folder / SIM_RECORD.name).write_text(text_)
        attempt("simulation record", lambda: read_result(folder / SIM_RECORD.name, INSTANCE), text_)
    finally:
        shutil.rmtree(folder)


@pytest.mark.parametrize("name", sorted(HOSTILE_FILES))
def test_hostile_state_files_are_refused_in_one_line(name, tmp_path):
    path = tmp_path / "hostile.state.yaml"
    content = HOSTILE_FILES[name]
    path.write_bytes(content if isinstance(content, bytes) else content.encode("utf-8"))
    outcome, error = attempt("hostile file", lambda: read_state(path), name)
    assert outcome == "refused", f"{name}: read as {error!r}"
    assert error.path == str(path)
    if name not in ("binary",):
        assert error.line is not None, str(error)


@pytest.mark.parametrize("name", ["alias bomb (10**12 values)", "merge-key bomb", "nesting 100000 deep",
                                  "recursive alias", "50000 aliases"])
def test_bombs_fail_in_bounded_memory(name):
    content = HOSTILE_FILES.get(name, MANY_ALIASES)
    peak = peak_memory(name, lambda: parse_state(content, "bomb.yaml"))
    assert peak < 20 * len(content) + 8 * 2**20  # bytes: proportional to the file, nothing expanded


def test_a_file_past_the_size_limit_is_refused_before_it_is_read(tmp_path, monkeypatch):
    monkeypatch.setattr(text, "MAX_DOCUMENT_CHARS", 2**20)
    path = tmp_path / "huge.state.yaml"
    path.write_bytes(STATE.encode() + b"x-pad: '" + b"p" * 2**21 + b"'\n")
    peak = peak_memory("file past the limit", lambda: read_state(path))
    assert peak < 2 * 2**20 + 2**20
    with pytest.raises(MissionFileError, match="is larger than 1 MiB"):
        read_state(path)

