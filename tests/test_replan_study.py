"""The replanner study (coroute study rarp), its table, and coroute replan: small, bounded runs."""

from __future__ import annotations

import json
import math

import pytest

pytest.importorskip("coroute.sim", reason="the study runs on the simulator (coroute.sim)")

from coroute.actions import plan_actions  # noqa: E402
from coroute.cli import main  # noqa: E402
from coroute.generate import rarp as rarp_scenario  # noqa: E402
from coroute.live import Airborne, LiveState, UGVState  # noqa: E402
from coroute.replan.study import StudyConfigError, run_study  # noqa: E402
from coroute.replan.study_table import format_table, summarise, wilson  # noqa: E402
from coroute.solver import solve  # noqa: E402

SCENARIO = "instances/rarp/rarp-S1.yaml"


def test_wilson_interval_by_hand():
    p, lo, hi = wilson(1, 5)
    assert p == 0.2 and lo == pytest.approx(0.0362, abs=1e-4) and hi == pytest.approx(0.6245, abs=1e-4)
    assert wilson(0, 10)[1] == 0.0 and wilson(10, 10)[2] == 1.0
    assert all(math.isnan(x) for x in wilson(0, 0))


def test_a_small_study_accounts_for_every_target_and_resumes(tmp_path):
    out = tmp_path / "study"
    study = run_study([SCENARIO], out=out, runs=2, rows=("none", "rarp"), solver="greedy")
    assert study.ran == 4 and len(study.missions) == 4
    for m in study.missions:
        assert int(m["served"]) + int(m["pending"]) == int(m["targets"]) == 10  # nothing lost
        assert m["outcome"] in ("completed", "failed", "pending")
    by_mission = {(m["run"], m["replanner"]): int(m["sorties"]) for m in study.missions}
    for key, n in by_mission.items():
        assert sum((s["run"], s["replanner"]) == key for s in study.sorties) == n
    # The same draw for every row: run k is seed k.
    assert {m["seed"] for m in study.missions if m["run"] == "1"} == {"1"}
    again = run_study([SCENARIO], out=out, runs=2, rows=("none", "rarp"), solver="greedy")
    assert again.ran == 0 and again.missions == study.missions
    more = run_study([SCENARIO], out=out, runs=3, rows=("none", "rarp"), solver="greedy")
    assert more.ran == 2 and len(more.missions) == 6
    with pytest.raises(StudyConfigError, match="rows"):
        run_study([SCENARIO], out=out, runs=2, rows=("rarp",), solver="greedy")


def test_the_study_is_deterministic_and_the_table_says_what_it_measured(tmp_path):
    a = run_study([SCENARIO], out=tmp_path / "a", runs=1, rows=("rarp",), solver="greedy")
    b = run_study([SCENARIO], out=tmp_path / "b", runs=1, rows=("rarp",), solver="greedy")
    strip = [{k: v for k, v in m.items() if k != "wall_s"} for m in a.missions]
    assert strip == [{k: v for k, v in m.items() if k != "wall_s"} for m in b.missions]
    table = format_table(summarise(a.missions, a.sorties, ["rarp"]), missions=a.missions)
    assert "energy-margin violation rate" in table and "83.33 % -> 20.00 %" in table
    assert "targets left unserved" in table and "MISMATCH" not in table
    assert "served + pending = all" in table


def test_study_command(tmp_path, capsys):
    out = tmp_path / "cli"
    assert main(["study", "rarp", SCENARIO, "--runs", "1", "--replanners", "none,rarp", "--solver", "greedy",
                 "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "risky sorties" in printed and (out / "table.md").exists()
    assert main(["study", "rarp", SCENARIO, "--replanners", "rarp,bogus", "--out", str(out)]) == 2
    assert "unknown study row(s) bogus" in capsys.readouterr().err


# ----------------------------------------------------------------------------- coroute replan
@pytest.fixture
def live_files(tmp_path):
    """A live state 10 s into the second sortie of rarp-S1's greedy plan, 15 % behind, and its plans."""
    from coroute.io import write_live_state
    from coroute.io.actions import write_typed_action_plans

    instance = rarp_scenario(1)
    ap = plan_actions(instance, solve(instance, "greedy", seed=0).plan)
    takeoffs = [k for k, a in enumerate(ap.uav.actions) if a.kind == "takeoff_from_UGV"]
    first_move = ap.uav.actions[takeoffs[1] + 1]
    start = instance.node(ap.uav.actions[takeoffs[1]].node)
    # Far behind: 60 s into the sortie, a fifth of the way to its first visit, with 60 s of energy used.
    x = start.x + 0.2 * (first_move.x - start.x)
    y = start.y + 0.2 * (first_move.y - start.y)
    uav = ap.uav.with_actions(ap.uav.actions[takeoffs[1] + 1:])
    ugv_rest = [a for a in ap.ugv.actions if a.ins_id > ap.uav.actions[takeoffs[1]].ins_id]
    ugv = ap.ugv.with_actions(ugv_rest)
    clock = ap.uav.actions[takeoffs[1]].end_time_s + 60.0
    served = {a.node for a in ap.uav.actions[:takeoffs[1]] if a.kind == "move_to_location"}
    state = LiveState(instance, Airborne(x, y, instance.uav.battery_j - 60 * instance.uav.power_w, 60.0,
                                         first_move.ins_id), UGVState(start.id), clock_s=clock,
                      served=frozenset(served), next_ins_id=ap.next_ins_id)
    write_live_state(state, tmp_path / "live.yaml")
    from coroute.actions import ActionPlans

    write_typed_action_plans(instance, ActionPlans(uav, ugv), tmp_path / "uav.yaml", tmp_path / "ugv.yaml")
    return tmp_path


def test_replan_command_writes_the_answer_and_its_summary(live_files, capsys):
    d = live_files
    assert main(["replan", str(d / "live.yaml"), str(d / "uav.yaml"), str(d / "ugv.yaml"), "--replanner", "rarp",
                 "--out", str(d / "out"), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["phase"] in (2, 3, 4) and summary["changed"]
    assert summary["alpha"] in (0.9, 0.95)
    assert isinstance(summary["trimmed"], list)
    from coroute.io import read_live_state
    from coroute.io.actions import read_typed_action_plans

    live = read_live_state(d / "live.yaml")
    plans = read_typed_action_plans(live.instance, summary["uav"], summary["ugv"])
    assert plans.uav.actions[0].ins_id >= live.next_ins_id


def test_replan_command_errors_in_one_line(live_files, capsys):
    d = live_files
    assert main(["replan", str(d / "live.yaml"), str(d / "uav.yaml"), str(d / "ugv.yaml"), "--replanner", "nope",
                 "--out", str(d / "out")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("coroute: error: unknown replanner 'nope'") and err.count("\n") == 1
    # The UAV and UGV files swapped: one line naming the file and the key.
    swapped = [str(d / "live.yaml"), str(d / "ugv.yaml"), str(d / "uav.yaml")]
    assert main(["replan", *swapped, "--out", str(d / "out")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("coroute: error:") and "agent" in err and err.count("\n") == 1


def test_fig10_draws_a_replanned_sortie(tmp_path):
    from coroute.io import read_plan
    from coroute.replan.figure import study_figures

    out = tmp_path / "fig"
    run_study([SCENARIO], out=out, runs=2, rows=("rarp", "proactive"), solver="greedy")
    shown = study_figures(out)
    assert set(shown) == {"rarp", "proactive"}
    assert shown["rarp"]["mission"] == shown["proactive"]["mission"] == "rarp-S1"
    assert shown["rarp"]["seed"] == shown["proactive"]["seed"]
    assert (out / "fig10_rarp.png").stat().st_size > 10_000 and (out / "fig10.json").exists()
    assert all(r["trigger"] in ("late", "missed_waypoint") for r in shown["rarp"]["replans"])
    assert read_plan(out / "plans" / "rarp-S1.plan.yaml").plan  # the static plan the figure re-ran
