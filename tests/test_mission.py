"""Whole networked missions on loopback: the manager and two simulated agents, faults, restarts, insertion."""

import asyncio
import json

import pytest

from coroute.actions import plan_actions
from coroute.io.events import read_events
from coroute.io.live import read_live_state
from coroute.mission.agent import Agent
from coroute.mission.clock import MissionClock
from coroute.mission.manager import Manager, ManagerConfig, ManagerError
from coroute.mission.runner import run_mission, simulated, world_config
from coroute.mission.transport import Endpoint, Faults
from coroute.sim import simulate
from coroute.sim.disturbance import Disturbance
from coroute.solver import IterationLimit, solve

STATE = "instances/field/field-0000.yaml"
EVENTS = "instances/field/field-0000.events.yaml"
SCALE = 100.0       # the field mission (~3.5 min) in ~2 s
TIMEOUT_S = 60.0    # wall seconds, for any one mission


@pytest.fixture(scope="module")
def state():
    return read_live_state(STATE)


def config(state, disturbance=None, **kw):
    d = disturbance or Disturbance()
    return ManagerConfig(solver="toursplit", iterations=200, world=world_config(d, 0), time_scale=SCALE,
                         start_lead_wall_s=0.3, connect_timeout_s=20.0, mission_timeout_s=2000.0, **kw)


def journal(out, name="field-0000"):
    return [json.loads(line) for line in (out / f"{name}.journal.jsonl").read_text().splitlines()]


def assert_accounts(result, out, targets):
    """Every target served, each once, in the result and in the journal's served records."""
    assert result.outcome == "completed", [e for e in result.events if e.kind not in ("late", "missed_waypoint")]
    assert sorted(result.served) == sorted(targets) and not result.pending
    served_records = [r["node"] for r in journal(out) if r["rec"] == "served"]
    assert sorted(served_records) == sorted(targets)  # none lost, none counted twice


def first_plans(state):
    """The manager's first plan (toursplit, 200 iterations, seed 0), for coroute simulate."""
    inst = state.instance
    return plan_actions(inst, solve(inst, "toursplit", seed=0, stop=IterationLimit(200)).plan)


def test_the_field_mission_undisturbed_agrees_with_the_simulator(state, tmp_path):
    result = asyncio.run(asyncio.wait_for(run_mission(state, config(state), tmp_path), TIMEOUT_S))
    assert_accounts(result, tmp_path, state.pending)
    sim = simulate(state.instance, first_plans(state), seed=0)
    assert result.served == sim.served  # the same targets in the same order
    assert [(s.start, s.end) for s in result.sorties] == [(s.start, s.end) for s in sim.sorties]
    # Message latency (scaled x100) can only delay the networked mission, and not by much.
    assert sim.mission_time_s - 1e-6 <= result.mission_time_s <= sim.mission_time_s * 1.1
    for s in result.sorties:
        assert not s.violated
    # the outputs of coroute simulate, in its formats
    for suffix in ("sim.json", "trace.csv", "actions.csv", "uav.yaml", "ugv.yaml", "journal.jsonl"):
        assert (tmp_path / f"field-0000.{suffix}").exists()
    summary = json.loads((tmp_path / "field-0000.sim.json").read_text())
    assert summary["outcome"] == "completed" and summary["served"] == list(result.served)


def test_paper_disturbances_with_insertions_re_solved_at_each_rendezvous(state, tmp_path):
    events = read_events(EVENTS, state.instance)
    cfg = config(state, Disturbance.paper(state.instance.uav.speed_mps), resolve="rendezvous", energy_share=0.85)
    result = asyncio.run(asyncio.wait_for(run_mission(state, cfg, tmp_path, events=events), TIMEOUT_S))
    assert result.inserted == ("A6", "A7")
    assert_accounts(result, tmp_path, list(state.pending) + ["A6", "A7"])
    assert sum(e.kind == "resolve" for e in result.events) >= 2
    versions = [r["version"] for r in journal(tmp_path) if r["rec"] == "plan"]
    assert versions == sorted(set(versions)) and versions[0] == 0  # each dispatch a new version


def test_every_fault_at_once_on_every_datagram(state, tmp_path):
    faults = Faults(loss=0.2, duplicate=0.05, reorder=0.1, delay_s=0.2, seed=5)
    result = asyncio.run(asyncio.wait_for(run_mission(state, config(state), tmp_path, faults=faults), TIMEOUT_S))
    assert_accounts(result, tmp_path, state.pending)


async def start_agents(port, tmp_path, faults=None):
    agents = {v: Agent(v, simulated(v, snapshot=tmp_path / f"{v}.vehicle.json"), manager=("127.0.0.1", port),
                       faults=faults, completions_log=tmp_path / f"{v}.completions.jsonl")
              for v in ("uav", "ugv")}
    return agents, {v: asyncio.create_task(a.run()) for v, a in agents.items()}


async def until(condition, timeout_s=TIMEOUT_S):
    async def poll():
        while not condition():
            await asyncio.sleep(0.005)
    await asyncio.wait_for(poll(), timeout_s)


def test_a_restarted_manager_resumes_from_its_journal(state, tmp_path):
    events = read_events(EVENTS, state.instance)
    cfg = config(state, Disturbance.paper(state.instance.uav.speed_mps), resolve="rendezvous", energy_share=0.85)

    async def main():
        first = Manager(state, cfg, tmp_path, events=events)
        task = asyncio.create_task(first.run())
        await first.opened.wait()
        agents, tasks = await start_agents(first.port, tmp_path)
        await until(lambda: first.clock.started and first.clock.now() > 60.0)  # mid-sortie 1
        version = first.ledger.version
        task.cancel()  # the manager dies (its socket closes; the journal stays)
        with pytest.raises(asyncio.CancelledError):
            await task
        await asyncio.sleep(0.2)  # 20 s of mission without a manager; the agents go on
        second = Manager.resume(tmp_path / "field-0000.journal.jsonl", port=first.port, events=events)
        assert second.ledger.version == -1  # rebuilt when it runs
        result = await asyncio.wait_for(second.run(), TIMEOUT_S)
        assert second.ledger.version >= version
        await asyncio.wait(tasks.values(), timeout=5.0)
        return result, agents

    result, agents = asyncio.run(asyncio.wait_for(main(), 2 * TIMEOUT_S))
    assert_accounts(result, tmp_path, list(state.pending) + ["A6", "A7"])
    assert any(e.kind == "manager_restart" for e in result.events)
    assert all(a.stale_plans >= 1 for a in agents.values())  # the resent plan was no news to them


def test_a_restarted_agent_resumes_after_its_last_acknowledged_action(state, tmp_path):
    async def main():
        manager = Manager(state, config(state), tmp_path)
        task = asyncio.create_task(manager.run())
        await manager.opened.wait()
        agents, tasks = await start_agents(manager.port, tmp_path)
        # kill the UGV's agent while the UAV is docked, recharging after its first landing
        await until(lambda: manager.ledger.sorties and manager.clock.now() < manager.ledger.recharge_end - 10)
        acked = manager.ledger.completed["ugv"]
        tasks["ugv"].cancel()
        await asyncio.wait({tasks["ugv"]})
        agents["ugv"] = Agent("ugv", simulated("ugv", snapshot=tmp_path / "ugv.vehicle.json"),
                              manager=("127.0.0.1", manager.port), completions_log=tmp_path / "ugv.completions.jsonl")
        tasks["ugv"] = asyncio.create_task(agents["ugv"].run())
        await until(lambda: agents["ugv"].executor is not None)
        assert agents["ugv"].completed >= acked  # it resumes after what the manager acknowledged
        assert agents["ugv"].executor.restored   # and its vehicle is where it was
        result = await asyncio.wait_for(task, TIMEOUT_S)
        await asyncio.wait(tasks.values(), timeout=5.0)
        return result

    result = asyncio.run(asyncio.wait_for(main(), 2 * TIMEOUT_S))
    assert_accounts(result, tmp_path, state.pending)
    assert any(e.kind == "agent_restart" and e.vehicle == "ugv" for e in result.events)
    # the agents' own logs, recounted: each target served by some completion, and the UGV's
    # completions after its restart start where the manager's acknowledgement left it
    done = [json.loads(line) for v in ("uav", "ugv") for line in (tmp_path / f"{v}.completions.jsonl").open()]
    moves = {d["aoi_id"] for d in done if d["vehicle"] == "uav" and d["type"] == "move_to_location"}
    assert moves == set(state.pending)


def test_aois_inserted_by_a_message_while_it_runs(state, tmp_path):
    async def main():
        manager = Manager(state, config(state), tmp_path)
        task = asyncio.create_task(manager.run())
        await manager.opened.wait()
        _, tasks = await start_agents(manager.port, tmp_path)
        await until(lambda: manager.clock.started and manager.clock.now() > 30.0)
        operator = Endpoint("operator", state.instance.name, clock=MissionClock(SCALE))
        await operator.open()
        try:
            operator.send("insert", {"add": [{"id": "A8", "x": 30.0, "y": 10.0}], "remove": ["A3"]},
                          ("127.0.0.1", manager.port))
            operator.send("insert", {"add": [{"id": "A1", "x": 1.0, "y": 1.0}], "remove": []},  # id taken
                          ("127.0.0.1", manager.port))
            result = await asyncio.wait_for(task, TIMEOUT_S)
        finally:
            operator.close()
        await asyncio.wait(tasks.values(), timeout=5.0)
        return result

    result = asyncio.run(asyncio.wait_for(main(), 2 * TIMEOUT_S))
    assert result.inserted == ("A8",) and result.withdrawn == ("A3",)
    targets = [t for t in state.pending if t != "A3"] + ["A8"]
    assert_accounts(result, tmp_path, targets)
    refused = [e for e in result.events if e.kind == "insert_refused"]
    assert len(refused) == 1 and "A1" in refused[0].info["reason"]


def test_a_manager_without_agents_gives_up_in_time(state, tmp_path):
    cfg = config(state)
    cfg = ManagerConfig(**{**cfg.to_dict(), "connect_timeout_s": 0.3})
    with pytest.raises(ManagerError, match="no hello from the UAV and UGV agent within 0.3 s"):
        asyncio.run(asyncio.wait_for(Manager(state, cfg, tmp_path).run(), TIMEOUT_S))


def test_a_mission_folder_with_a_journal_is_not_overwritten(state, tmp_path):
    (tmp_path / "field-0000.journal.jsonl").write_text('{"rec":"start","journal":1}\n')
    cfg = ManagerConfig(**{**config(state).to_dict(), "connect_timeout_s": 0.2})

    async def main():
        manager = Manager(state, cfg, tmp_path)
        task = asyncio.create_task(manager.run())
        await manager.opened.wait()
        _, tasks = await start_agents(manager.port, tmp_path)
        try:
            return await asyncio.wait_for(task, TIMEOUT_S)
        finally:
            for t in tasks.values():
                t.cancel()
            await asyncio.wait(tasks.values(), timeout=5.0)

    with pytest.raises(ManagerError, match="exists: resume that mission, or use another folder"):
        asyncio.run(main())
    assert (tmp_path / "field-0000.journal.jsonl").read_text() == '{"rec":"start","journal":1}\n'


class Renumbering:
    """A replanner that, at the first deviation in the air, answers with the same plans under fresh ids
    (the actions under way keep theirs): the agents must take it in without losing a step."""

    name = "renumbering"

    def __init__(self):
        self.answers = 0

    def observe(self, sample):
        pass

    def replan(self, state, uav, ugv, trigger):
        from dataclasses import replace

        from coroute.replanner import Replan

        if self.answers or trigger.kind not in ("late", "missed_waypoint") or state.uav.state != "airborne":
            return Replan(uav, ugv)
        self.answers += 1
        keep = {p.actions[0].ins_id for p in (uav, ugv) if p.actions}
        ids = sorted({a.ins_id for p in (uav, ugv) for a in p} - keep)
        fresh = dict(zip(ids, range(state.next_ins_id, state.next_ins_id + len(ids))))

        def renamed(plan):
            return plan.with_actions(replace(a, ins_id=fresh.get(a.ins_id, a.ins_id)) for a in plan)

        return Replan(renamed(uav), renamed(ugv), changed=True, info={"renamed": len(fresh)})


def run_with_replanner(state, cfg, tmp_path, replanner):
    """The mission run by a manager that asks ``replanner`` (not passive) and two agents, to its end."""
    async def main():
        manager = Manager(state, cfg, tmp_path)
        manager.replanner, manager.passive = replanner, False
        task = await manager.start()
        _, tasks = await start_agents(manager.port, tmp_path)
        result = await asyncio.wait_for(task, TIMEOUT_S)
        await asyncio.wait(tasks.values(), timeout=5.0)
        return result

    return asyncio.run(asyncio.wait_for(main(), 2 * TIMEOUT_S))


def test_a_replanners_answer_in_flight_is_dispatched_and_taken_in(state, tmp_path):
    cfg = config(state, Disturbance.paper(state.instance.uav.speed_mps))
    result = run_with_replanner(state, cfg, tmp_path, Renumbering())
    assert_accounts(result, tmp_path, state.pending)
    (changed,) = [e for e in result.events if e.info.get("changed")]
    assert changed.info["version"] == 1 and changed.info["replan_info"]["renamed"] > 0
    plans = [r for r in journal(tmp_path) if r["rec"] == "plan"]
    assert [p["source"] for p in plans] == ["solver toursplit", "replanner renumbering"]
    renamed = {a["ins_id"] for a in plans[1]["uav"]}
    done = {r.ins_id for r in result.actions if r.vehicle == "uav" and r.status == "done"}
    assert renamed - {plans[1]["uav"][0]["ins_id"]} <= done  # the new ids are the ones flown


class Confused(Renumbering):
    """Answers once with a plan that gives an old ins_id to another action: the manager refuses it."""

    name = "confused"

    def replan(self, state, uav, ugv, trigger):
        from dataclasses import replace

        from coroute.replanner import Replan

        moves = [k for k, a in enumerate(uav.actions) if a.kind == "move_to_location"][1:]
        if self.answers or trigger.kind not in ("late", "missed_waypoint") or not moves:
            return Replan(uav, ugv)
        self.answers += 1
        k = moves[0]
        other = next(n for n in state.pending if n != uav.actions[k].node)
        wrong = replace(uav.actions[k], node=other)
        return Replan(uav.with_actions(uav.actions[:k] + (wrong,) + uav.actions[k + 1:]), ugv, changed=True)


def test_a_replanners_answer_that_breaks_the_id_rule_is_refused(state, tmp_path):
    result = run_with_replanner(state, config(state, Disturbance.paper(state.instance.uav.speed_mps)), tmp_path,
                                Confused())
    assert_accounts(result, tmp_path, state.pending)
    (refused,) = [e for e in result.events if "refused" in e.info]
    assert "is a move_to_location at" in refused.info["refused"] and refused.info["changed"] is False
    assert [r["source"] for r in journal(tmp_path) if r["rec"] == "plan"] == ["solver toursplit"]
