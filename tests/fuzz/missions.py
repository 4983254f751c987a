"""The mission files the fuzz tests mutate, and what a user does next with a state that reads."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from coroute import evaluate
from coroute.actions import EMERGENCY_LAND, RECOVER, Action, plan_actions
from coroute.io import dump_action_plans, dump_live_state, dump_state, parse_action_plans, parse_state
from coroute.io.actions import typed_action_plan_doc
from coroute.io.emit import dump
from coroute.live import Airborne, Docked, LiveState, UGVState
from coroute.solver import IterationLimit, solve

DATA = Path(__file__).resolve().parents[1] / "io" / "data"

STATE = (DATA / "tiny.state.yaml").read_text()
UAV = (DATA / "tiny.uav.yaml").read_text()
UGV = (DATA / "tiny.ugv.yaml").read_text()
PLAN = (DATA / "tiny.plan.yaml").read_text()
GEODETIC = """\
coroute: 1
mission: {name: purdue, family: field, seed: null}
frame: geodetic
frame_origin: {lat: 40.43, lon: -86.92}
uav: {speed_mps: 2.0, battery_j: 10000.0, power_w: 100.0, wait_power_w: 0.0, safety_factor: 0.9}
ugv: {speed_mps: 1.0}
recharge: {fixed_s: 5.0, rate_w: 50.0}
depot: R0
agents:
  uav: {node: R0, state: docked, energy_j: 8000.0}
  ugv: {node: R0}
nodes:
  - {id: R0, type: rnp, lat: 40.4300, lon: -86.9200}
  - {id: R1, type: rnp, lat: 40.4302, lon: -86.9196}
  - {id: A0, type: aoi, lat: 40.4304, lon: -86.9198}
roads:
  - {from: R0, to: R1, length_m: 45.0}
"""
INSTANCE = parse_state(STATE)  # the hand-checked tiny mission of tests/io
ROOMY = STATE.replace("battery_j: 3000.0", "battery_j: 300000.0")  # every target within reach of the depot


LIVE_AIRBORNE = dump_live_state(LiveState(INSTANCE, Airborne(60.0, 70.0, 1800.0, 9.5, ins_id=2),
                                          UGVState("N0", "R1", 20.0, ins_id=4), clock_s=30.0,
                                          served=frozenset({"A0"}), next_ins_id=5))
LIVE_DOCKED = dump_live_state(LiveState(INSTANCE, Docked("R1", 1200.0), UGVState("R1"), clock_s=90.0,
                                        served=frozenset({"A0", "R0"}), next_ins_id=7))


def _typed_plans() -> tuple[str, str]:
    """A replanner's typed plans, mid-mission: version 3, ins_ids from 10, the clock at 100 s, and an
    emergency landing off any node that the UGV recovers at R1."""
    plans = plan_actions(INSTANCE, parse_action_plans(INSTANCE, UAV, UGV), start_time_s=100.0, first_ins_id=10,
                         version=3)
    last = plans.next_ins_id
    uav = plans.uav.with_actions([*plans.uav, Action(EMERGENCY_LAND, last, None, 80.0, 40.0, 300.0)])
    ugv = plans.ugv.with_actions([*plans.ugv, Action(RECOVER, last, "R1", 100.0, 0.0, 320.0)])
    return dump(typed_action_plan_doc(INSTANCE, uav)), dump(typed_action_plan_doc(INSTANCE, ugv))


TYPED_UAV, TYPED_UGV = _typed_plans()


EVENTS = """\
coroute: 1
mission: tiny
events:
  - {time_s: 10.0, add: [{id: A5, x: 40.0, y: 30.0}], remove: [A1]}
  - {time_s: 25.5, add: [{id: A6, x: 60.0, y: 20.0}, {id: A7, x: 90.0, y: 10.0}]}
  - {time_s: 40.0, remove: [A5]}
"""
DISTURBANCE = """\
coroute: 1
disturbance: {preset: paper, wind_speed_mps: 1.5, wind_from_deg: 270.0, takeoff_s: 4.0, speed_factor: 0.9}
"""


def plan_and_check(instance) -> None:
    """What a user does next with a state that reads: write it back, solve it, write and read the actions."""
    assert parse_state(dump_state(instance)) == instance
    result = solve(instance, "greedy", seed=0, stop=IterationLimit(50))
    if result.plan is None:
        return
    evaluation = evaluate(instance, result.plan)
    assert evaluation.feasible == result.feasible  # never an infeasible plan called feasible
    if result.feasible:
        assert math.isfinite(evaluation.mission_time_s)
        uav, ugv = dump_action_plans(instance, result.plan)
        back = parse_action_plans(instance, uav, ugv)
        assert evaluate(instance, back).mission_time_s == pytest.approx(evaluation.mission_time_s, rel=1e-9)


def billion_laughs(levels: int = 12) -> str:
    lines = ["b0: &b0 [" + ", ".join(["lol"] * 10) + "]"]
    lines += [f"b{k}: &b{k} [" + ", ".join([f"*b{k - 1}"] * 10) + "]" for k in range(1, levels)]
    return STATE + "x-bomb:\n" + "".join(f"  {line}\n" for line in lines)


HOSTILE_FILES = {
    "alias bomb (10**12 values)": billion_laughs(),
    "merge-key bomb": STATE + "x-m0: &m0 {a: 1, b: 2, c: 3}\n" + "".join(
        f"x-m{k}: &m{k} [" + ", ".join([f"*m{k - 1}"] * 12) + "]\n" for k in range(1, 10)),
    "recursive alias": STATE + "x-loop: &loop {self: *loop}\n",
    "recursive alias via a list": STATE.replace("roads:\n", "roads: &r\n  - *r\n"),
    "nesting 100000 deep": STATE + "x-deep: " + "[" * 100_000 + "]" * 100_000 + "\n",
    "block nesting 500 deep": STATE + "".join(" " * (2 * i) + f"k{i}:\n" for i in range(500)) + " " * 1000 + "v\n",
    "control characters": STATE.replace("name: tiny", "name: ti\x1bny"),
    "NUL bytes": STATE.replace("id: A0", "id: A\x000"),
    "two documents": STATE + "---\n" + STATE,
    "bad tags": STATE.replace("speed_mps: 5.0", "speed_mps: !!float five"),
    "a tag on a key": STATE.replace("speed_mps: 5.0", "!!float speed_mps: 5.0"),
    "dates for strings": STATE.replace("name: tiny", "name: 2024-05-01").replace("id: A1", "id: 2024-05-02"),
    "an integer past a float": STATE.replace("x: 100.0", "x: " + "9" * 400),
    "empty file": "",
    "only a comment": "# nothing here\n",
    "a scalar document": "just words\n",
    "a list document": "- 1\n- 2\n",
    "binary": bytes(range(256)) * 64,
    "UTF-16": STATE.encode("utf-16"),
    "UTF-32": STATE.encode("utf-32"),
    "latin-1": STATE.replace("tiny", "tïny").encode("latin-1"),
    "a stray 0xff": STATE.encode() + b"x-z: \xff\n",
}

#: A legitimate file heavy in aliases: it reads, in memory proportional to its size.
MANY_ALIASES = STATE + "x-a: &a {k: 1}\nx-many: [" + ", ".join(["*a"] * 50_000) + "]\n"
