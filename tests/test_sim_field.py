"""The paper's dynamic field mission: two AOIs inserted while the mission runs, under the paper's
disturbances, re-solved at every rendezvous (examples/field_dynamic_mission.py, docs/execution.md)."""

from __future__ import annotations

from pathlib import Path

import pytest

from coroute import solve
from coroute.actions import plan_actions
from coroute.cli import main
from coroute.io import read_state
from coroute.io.events import read_events
from coroute.sim import Resolve, simulate
from coroute.sim.output import read_result, write_outputs

FIELD = Path(__file__).resolve().parents[1] / "instances" / "field"


@pytest.fixture(scope="module")
def field():
    instance = read_state(FIELD / "field-0000.yaml")
    plan = solve(instance, "toursplit", seed=0)
    return instance, plan, read_events(FIELD / "field-0000.events.yaml", instance)


@pytest.fixture(scope="module")
def dynamic(field):
    """The dynamic mission re-solved with a margin (energy share 0.85), seed 0."""
    instance, plan, events = field
    return simulate(instance, plan_actions(instance, plan.plan), seed=0, disturbance="paper", events=events,
                    resolve=Resolve("toursplit", energy_share=0.85))


def test_every_aoi_inserted_ones_included_is_served(field, dynamic):
    instance, plan, events = field
    r = dynamic
    assert r.outcome == "completed" and r.pending == ()
    assert r.inserted == ("A6", "A7")
    assert sorted(r.served) == sorted(f"A{k}" for k in range(8)) and len(set(r.served)) == len(r.served)
    assert len(r.sorties) > len(plan.plan)  # the inserted AOIs need a sortie more, as in the paper's trial
    assert not any(s.lost for s in r.sorties)
    usable = instance.uav.safety_factor * instance.uav.battery_j
    assert all(s.planned_energy_j <= 0.85 * usable * (1 + 1e-9) for s in r.sorties[1:])  # the re-solved ones
    assert r.mission_time_s > r.planned_mission_time_s == pytest.approx(plan.objective_s)
    kinds = [e.kind for e in r.events]
    assert kinds.count("targets") == 2 and kinds.count("resolve") >= 2
    for vehicle_plan in (r.executed.uav, r.executed.ugv):
        ids = [a.ins_id for a in vehicle_plan]
        assert ids == sorted(set(ids))


def test_the_outputs_read_back_with_the_inserted_aois(field, dynamic, tmp_path, capsys):
    """The executed plans visit A6 and A7, which the state file does not hold: the outputs carry
    their positions, so that read_result and ``coroute plot --execution`` work from the state file."""
    instance = field[0]
    paths = write_outputs(dynamic, tmp_path)
    back = read_result(paths["json"], instance)
    assert back.final_instance.nodes == dynamic.final_instance.nodes
    assert {"A6", "A7"} <= {a.node for a in back.executed.uav}
    assert back.executed == dynamic.executed and back.sorties == dynamic.sorties
    png = tmp_path / "timeline.png"
    assert main(["plot", str(FIELD / "field-0000.yaml"), "--execution", str(paths["json"]), "--figure", "timeline",
                 "--out", str(png)]) == 0, capsys.readouterr().err
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_energy_share_is_a_share():
    for share in (0.0, 1.5, True):
        with pytest.raises(ValueError, match="energy_share"):
            Resolve(energy_share=share)


@pytest.mark.parametrize("seed", [0, 1])
def test_planning_to_the_limit_loses_the_uav_but_not_the_accounts(field, seed):
    """Re-solved to the full usable energy, a 15 % slower cruise empties the battery: the mission
    fails, and every AOI is still either served or pending."""
    instance, plan, events = field
    r = simulate(instance, plan_actions(instance, plan.plan), seed=seed, disturbance="paper", events=events,
                 resolve="toursplit")
    assert set(r.served) | set(r.pending) == {f"A{k}" for k in range(8)}
    assert not set(r.served) & set(r.pending)
    assert r.failed and r.sorties[-1].lost and r.sorties[-1].violated
