"""``coroute mission run|manager|agent``: a whole run, its files, and one-line errors for bad input."""

import contextlib
import json

import pytest

from coroute.cli import main

STATE = "instances/field/field-0000.yaml"
FAST = ["--solver", "toursplit", "--iterations", "200", "--time-scale", "100", "--connect-timeout", "20"]


def test_mission_run_writes_the_journal_and_the_simulators_files(tmp_path, capsys):
    rc = main(["mission", "run", STATE, *FAST, "--disturbance", "paper", "--events",
               "instances/field/field-0000.events.yaml", "--replanner", "resolve", "--energy-share", "0.85",
               "--loss", "0.1", "--fault-seed", "2", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert rc == 0, out
    assert "live view: http://127.0.0.1:" in out
    assert "field-0000: completed" in out and "8 served (2 inserted), 0 pending" in out
    assert any(line.startswith("t=") and "served" in line and "sortie" in line and "UAV" in line
               for line in out.splitlines())  # the progress lines
    summary = json.loads((tmp_path / "field-0000.sim.json").read_text())
    assert summary["outcome"] == "completed" and summary["inserted"] == ["A6", "A7"]
    assert summary["resolver"] == "toursplit" and summary["disturbance"]["speed_factor"] == 0.85
    for name in ("journal.jsonl", "telemetry.jsonl", "trace.csv", "actions.csv", "uav.yaml", "ugv.yaml"):
        assert (tmp_path / f"field-0000.{name}").stat().st_size > 0
    header = (tmp_path / "field-0000.trace.csv").read_text().splitlines()[0]
    assert header == "time_s,vehicle,x,y,x_est,y_est,energy_j,ins_id,completed,airborne"


@pytest.mark.parametrize("argv, message", [
    (["mission", "run", STATE, "--replanner", "nope"], "unknown replanner 'nope'"),
    (["mission", "run", STATE, "--solver", "nope"], "unknown solver 'nope'"),
    (["mission", "run", STATE, "--iterations", "5", "--time-limit", "1"], "give one of --iterations and --time-limit"),
    (["mission", "run", STATE, "--energy-share", "1.5"], "--energy-share must be in (0, 1]"),
    (["mission", "run", STATE, "--no-such-option"], "unrecognized arguments: --no-such-option"),
    (["mission", "run", "missing.yaml"], "no such file: missing.yaml"),
    (["mission", "run", STATE, "--events", STATE], "unknown key 'frame'"),
    (["mission", "run", STATE, "--web-host", "0.0.0.0"], "listens on loopback only"),
    (["mission", "agent", "--vehicle", "uav", "--manager", "nowhere"], "--manager expects HOST:PORT"),
    (["mission", "manager", STATE, "--resume"], "--resume: no journal at"),
])
def test_bad_input_is_one_line_and_status_2(argv, message, tmp_path, capsys):
    with pytest.raises(SystemExit) if message is None else contextlib.nullcontext():
        rc = main(argv + ["--out", str(tmp_path)] if argv[1] in ("run", "manager") else argv)
        assert rc == 2
    err = capsys.readouterr().err
    if message is not None:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("coroute: error: ") and message in lines[0], err
        assert "Traceback" not in err


def test_an_agent_without_a_manager_gives_up_in_time(capsys):
    from coroute.mission.processes import free_udp_port

    rc = main(["mission", "agent", "--vehicle", "ugv", "--manager", f"127.0.0.1:{free_udp_port()}",
               "--connect-timeout", "0.3"])
    assert rc == 2
    assert "ugv: no manager answered at 127.0.0.1:" in capsys.readouterr().err


def test_a_mission_in_flight_is_refused(tmp_path, capsys):
    airborne = tmp_path / "airborne.yaml"
    from coroute.io.live import read_live_state, write_live_state
    from coroute.live import Airborne

    state = read_live_state(STATE)
    write_live_state(state.replace(uav=Airborne(10.0, 10.0, 20000.0, 30.0, 3), next_ins_id=5), airborne)
    rc = main(["mission", "run", str(airborne), "--out", str(tmp_path / "out")])
    assert rc == 2
    assert "agents.uav.state: the manager plans from a UAV docked on the UGV (it is airborne)" in \
        capsys.readouterr().err
