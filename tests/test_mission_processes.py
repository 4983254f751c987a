"""The mission as three processes: an agent and the manager killed (SIGKILL) and restarted mid-mission."""

import json

from coroute.mission.processes import MissionProcesses

STATE = "instances/field/field-0000.yaml"
WALL_TIMEOUT_S = 150.0


def completions(records, vehicle, kind):
    return [r for r in records if r["rec"] == "completion" and r["vehicle"] == vehicle and r["type"] == kind]


def test_an_agent_and_the_manager_killed_and_restarted(tmp_path):
    faults = ["--loss", "0.1", "--duplicate", "0.05", "--fault-seed", "1"]
    manager_args = ["--solver", "toursplit", "--iterations", "200", "--time-scale", "50", "--disturbance", "paper",
                    "--connect-timeout", "60", "--mission-timeout", "3000", *faults]
    with MissionProcesses(STATE, tmp_path, manager_args=manager_args, agent_args=faults) as mission:
        mission.start()
        # The UAV's agent dies while the UAV is docked after its first landing, and comes back.
        mission.wait_for(lambda r: completions(r, "uav", "land_on_UGV"), WALL_TIMEOUT_S)
        mission.restart("uav")
        # The manager dies during the second sortie, and resumes from its journal.
        mission.wait_for(lambda r: len(completions(r, "uav", "takeoff_from_UGV")) >= 2, WALL_TIMEOUT_S)
        mission.restart("manager")
        rc = mission.wait(WALL_TIMEOUT_S)
        records = mission.records()
        assert rc == 0, (tmp_path / "manager.2.log").read_text()
    summary = json.loads((tmp_path / "field-0000.sim.json").read_text())
    targets = ["A0", "A1", "A2", "A3", "A4", "A5"]
    assert summary["outcome"] == "completed" and sorted(summary["served"]) == targets
    served = [r["node"] for r in records if r["rec"] == "served"]
    assert sorted(served) == targets  # none lost, none counted twice
    kinds = [r.get("kind") for r in records if r["rec"] == "event"]
    assert "agent_restart" in kinds and "manager_restart" in kinds
    # What the agents logged: every target flown over, and the restarted UAV agent went on after
    # the manager's acknowledgement (it never flew the first sortie again).
    uav = [json.loads(line) for line in (tmp_path / "uav.completions.jsonl").read_text().splitlines()]
    assert {u["aoi_id"] for u in uav if u["type"] == "move_to_location"} == set(targets)
    boots = list(dict.fromkeys(u["boot"] for u in uav))
    assert len(boots) == 2
    first_ids = {u["ins_id"] for u in uav if u["boot"] == boots[0]}
    assert not first_ids & {u["ins_id"] for u in uav if u["boot"] == boots[1]}
