"""``coroute simulate`` and ``coroute plot --execution`` end to end; user errors in one line."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from coroute.cli import main

DATA = Path(__file__).parent / "io" / "data"
STATE, UAV, UGV = DATA / "tiny.state.yaml", DATA / "tiny.uav.yaml", DATA / "tiny.ugv.yaml"


def run(capsys, *argv) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_simulate_prints_the_summary_and_writes_the_files(tmp_path, capsys):
    code, out, err = run(capsys, "simulate", STATE, UAV, UGV, "--seed", 1, "--out", tmp_path, "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["mission_time_s"] == pytest.approx(58.0) and doc["outcome"] == "completed"
    assert doc["served"] == ["R0", "A0", "R1", "A1"] and doc["pending"] == []
    assert [s["planned_s"] for s in doc["sorties"]] == [26.0, 12.0]
    for s in doc["sorties"]:
        assert {"planned_s", "executed_s", "energy_j", "usable_j", "violated"} <= set(s)
    assert [e["kind"] for e in doc["events"]] == ["landed", "landed"]
    for path in doc["files"].values():
        assert Path(path).exists()
    assert (tmp_path / "tiny.state.trace.csv").read_text().startswith("time_s,vehicle,x,y,x_est,y_est,energy_j")


def test_a_lost_uav_is_exit_status_1_and_said_so(tmp_path, capsys):
    slow = tmp_path / "slow.yaml"
    slow.write_text("coroute: 1\ndisturbance: {speed_factor: 0.8}\n")
    code, out, err = run(capsys, "simulate", STATE, UAV, UGV, "--seed", 1, "--out", tmp_path, "--disturbance", slow)
    assert code == 1 and "tiny: failed" in out and err == ""


def test_plot_draws_both_execution_figures(tmp_path, capsys):
    assert run(capsys, "simulate", STATE, UAV, UGV, "--seed", 1, "--out", tmp_path / "sim",
               "--disturbance", "paper", "--telemetry-hz", 5)[0] in (0, 1)
    for figure in ("energy", "timeline"):
        png = tmp_path / f"{figure}.png"
        code, out, err = run(capsys, "plot", STATE, "--execution", tmp_path / "sim" / "tiny.state.sim.json",
                             "--figure", figure, "--out", png)
        assert code == 0, err
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("extra, fragment", [
    (["--disturbance", "nowhere.yaml"], "no such file: nowhere.yaml"),
    (["--replanner", "bogus"], "unknown replanner 'bogus'"),
    (["--replan-at-rendezvous", "bogus"], "unknown solver 'bogus'"),
    (["--replan-time-limit", "1", "--replan-iterations", "5"], "give one of --replan-time-limit"),
    (["--replanner-param", "noequals"], "--param expects KEY=VALUE"),
])
def test_user_errors_are_one_line(tmp_path, capsys, extra, fragment):
    code, out, err = run(capsys, "simulate", STATE, UAV, UGV, "--seed", 1, "--out", tmp_path, *extra)
    assert code == 2 and fragment in err and err.startswith("coroute: error: ") and err.count("\n") == 1


def test_bad_events_file_names_file_line_and_key(tmp_path, capsys):
    events = tmp_path / "ev.yaml"
    events.write_text("coroute: 1\nmission: tiny\nevents:\n  - {time_s: -3, remove: [A0]}\n")
    code, _, err = run(capsys, "simulate", STATE, UAV, UGV, "--seed", 1, "--out", tmp_path, "--events", events)
    assert code == 2 and f"{events}:4: events[0].time_s" in err and err.count("\n") == 1


def test_plans_that_cannot_run_together_are_a_user_error(tmp_path, capsys):
    ugv = tmp_path / "ugv.yaml"
    text = UGV.read_text().splitlines()
    ugv.write_text("\n".join(line for line in text if "allow_land_on_UGV" not in line or "ins_id: 8" not in line)
                   + "\n")
    code, _, err = run(capsys, "simulate", STATE, UAV, ugv, "--seed", 1, "--out", tmp_path)
    assert code == 2 and "coroute: error:" in err and "ins_id 8" in err and err.count("\n") == 1


def test_bad_numbers_on_the_command_line(tmp_path, capsys):
    # A bad option is one line on stderr and exit status 2 (main returns it; the console script exits with it).
    for bad in (["--seed", "1", "--telemetry-hz", "0"], [],  # --seed is required
                ["--seed", "-1"], ["--seed", "1", "--replan-iterations", "-5"], ["--seed", "1", "--late-tolerance",
                                                                                 "nan"]):
        assert main(["simulate", str(STATE), str(UAV), str(UGV), "--out", str(tmp_path), *bad]) == 2
        err = capsys.readouterr().err
        assert err.startswith("coroute: error: ") and err.count("\n") == 1, err


def test_the_console_script(tmp_path):
    done = subprocess.run([sys.executable, "-m", "coroute.cli", "simulate", str(STATE), str(UAV), str(UGV), "--seed",
                           "2", "--out", str(tmp_path), "--disturbance", "bogus"], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 2 and done.stderr.startswith("coroute: error: no such file: bogus")


def test_simulate_goes_on_from_a_live_state_file(tmp_path, capsys):
    """The tiny mission 5 s in, airborne toward A0, written as a live state with the rest of its plans."""
    from coroute.actions import plan_actions
    from coroute.io.actions import write_typed_action_plans
    from coroute.io.live import write_live_state
    from coroute.live import Airborne, LiveState, UGVState
    from tests.io.iotiny import tiny_instance, tiny_plan

    inst = tiny_instance()
    plans = plan_actions(inst, tiny_plan())
    state = LiveState(inst, Airborne(50 / 130 * 50, 120 / 130 * 50, 2500.0, 5.0, 2), UGVState("R0", "N0", 25.0, 3),
                      clock_s=5.0, served=frozenset({"R0"}), next_ins_id=9)
    write_live_state(state, tmp_path / "live.yaml")
    rest = type(plans)(plans.uav.after(1), plans.ugv.after(1))
    write_typed_action_plans(inst, rest, tmp_path / "rest.uav.yaml", tmp_path / "rest.ugv.yaml")
    code, out, err = run(capsys, "simulate", tmp_path / "live.yaml", tmp_path / "rest.uav.yaml",
                         tmp_path / "rest.ugv.yaml", "--seed", 0, "--out", tmp_path / "out", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["mission_time_s"] == pytest.approx(58.0) and doc["served"] == ["R0", "A0", "R1", "A1"]
