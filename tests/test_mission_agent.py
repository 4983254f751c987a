"""The vehicle agents on their own: plan versions, cancellation, the permission pairs, a restart.

Each test plays the manager with a bare endpoint and drives agents whose executor is scripted
(each action takes a fixed mission time), so that the agents' rules are checked by themselves.
"""

import asyncio

from coroute.actions import ALLOW_LAND, ALLOW_TAKEOFF, EMERGENCY_LAND, LAND, MOVE, RECOVER, TAKEOFF, Action, ActionPlan
from coroute.generate import generate
from coroute.io.live import dump_live_state
from coroute.live import LiveState, Telemetry
from coroute.mission.agent import Agent
from coroute.mission.clock import MissionClock
from coroute.mission.protocol import plan_to_wire
from coroute.mission.runner import simulated, world_config
from coroute.mission.transport import Endpoint
from coroute.sim.disturbance import Disturbance

SCALE = 200.0
TIMEOUT_S = 20.0
INSTANCE = generate("field", count=1, seed=0)[0]


class Scripted:
    """An executor whose actions take ``durations[kind]`` mission seconds; it logs what it is asked."""

    def __init__(self, vehicle, clock, durations=None, airborne=False):
        self.vehicle, self.clock = vehicle, clock
        self.durations = {TAKEOFF: 1.0, MOVE: 2.0, LAND: 1.0, ALLOW_TAKEOFF: 0.0, ALLOW_LAND: 0.0} | (durations or {})
        self.airborne = airborne if vehicle == "uav" else None
        self.log = []

    async def start(self):
        pass

    async def execute(self, action):
        self.log.append(("start", action.kind, action.ins_id, self.clock.now()))
        try:
            await self.clock.sleep(self.durations[action.kind])
        except asyncio.CancelledError:
            self.log.append(("cancelled", action.kind, action.ins_id, self.clock.now()))
            raise
        if action.kind == TAKEOFF:
            self.airborne = True
        if action.kind == LAND:
            self.airborne = False
        self.log.append(("end", action.kind, action.ins_id, self.clock.now()))

    async def recharge(self, seconds):
        await self.clock.sleep(seconds)

    def telemetry(self):
        return Telemetry(self.vehicle, self.clock.now(), 0.0, 0.0, 1000.0 if self.vehicle == "uav" else None,
                         None, 0, self.airborne)

    async def close(self):
        pass

    def started(self, ins_id):
        return [e for e in self.log if e[0] == "start" and e[2] == ins_id]


class FakeManager:
    """A manager endpoint: answers hellos with the mission, sends plans, collects completions."""

    def __init__(self, resume_after=0, world=None):
        self.clock = MissionClock(SCALE)
        self.world = world
        self.endpoint = Endpoint("manager", INSTANCE.name, clock=self.clock)
        self.agents, self.completions = {}, []
        self.resume_after = resume_after

    async def open(self):
        await self.endpoint.open()
        self.clock.start(lead_s=1.0)
        self._task = asyncio.create_task(self._serve())
        return self.endpoint.address

    async def _serve(self):
        while True:
            message, addr = await self.endpoint.inbox.get()
            if message["kind"] == "hello":
                self.agents[message["vehicle"]] = addr
                for vehicle, a in self.agents.items():
                    other = self.agents.get("ugv" if vehicle == "uav" else "uav")
                    self.endpoint.send("mission", {"state": dump_live_state(LiveState.at_start(INSTANCE)),
                                                   "epoch": self.clock.epoch, "scale": SCALE,
                                                   "peer": list(other) if other else None,
                                                   "resume_after": self.resume_after, "telemetry_period_s": 0.5,
                                                   "world": self.world, "recharge_until": None}, a)
            elif message["kind"] == "completion":
                self.completions.append(message)

    def plan(self, vehicle, version, actions):
        plan = ActionPlan(vehicle, tuple(actions), INSTANCE.name, version)
        self.endpoint.send("plan", {**plan_to_wire(plan), "issued_s": self.clock.now()}, self.agents[vehicle],
                           key=f"plan:{vehicle}")

    def done(self, vehicle):
        return [(c["ins_id"], c["status"]) for c in self.completions if c["vehicle"] == vehicle]

    def end(self):
        for a in self.agents.values():
            self.endpoint.send("end", {"outcome": "completed"}, a)

    def close(self):
        self._task.cancel()
        self.endpoint.close()


def move(ins_id, node="A0"):
    n = INSTANCE.node(node)
    return Action(MOVE, ins_id, node, n.x, n.y, 0.0)


def at(kind, ins_id, node):
    n = INSTANCE.node(node)
    return Action(kind, ins_id, node, n.x, n.y, 0.0)


async def until(condition):
    async def poll():
        while not condition():
            await asyncio.sleep(0.002)
    await asyncio.wait_for(poll(), TIMEOUT_S)


async def with_agents(vehicles, script, *, durations=None, airborne=False, resume_after=0, world=None,
                      executor=None):
    """Run ``script`` against agents of ``vehicles``; their executors are Scripted, or made by
    ``executor(vehicle)`` (an executor factory) in the simulated ``world``."""
    manager = FakeManager(resume_after, world)
    address = await manager.open()
    executors = {}

    def factory(vehicle):
        def make(start, clock, world):
            executors[vehicle] = (executor(vehicle)(start, clock, world) if executor is not None else
                                  Scripted(vehicle, clock, (durations or {}).get(vehicle), airborne))
            return executors[vehicle]
        return make

    agents = {v: Agent(v, factory(v), manager=address) for v in vehicles}
    tasks = [asyncio.create_task(a.run()) for a in agents.values()]
    try:
        await until(lambda: all(v in manager.agents for v in vehicles) and len(executors) == len(vehicles))
        await script(manager, agents, executors)
        manager.end()
        await asyncio.wait_for(asyncio.gather(*tasks), TIMEOUT_S)
    finally:
        for t in tasks:
            t.cancel()
        manager.close()
    return manager, agents, executors


def test_a_stale_plan_version_is_ignored():
    async def script(manager, agents, ex):
        manager.plan("ugv", 2, [move(5, "N1")])
        await until(lambda: manager.done("ugv") == [(5, "done")])
        manager.plan("ugv", 1, [move(6, "R2")])  # older than what it holds
        await until(lambda: agents["ugv"].stale_plans == 1)

    manager, agents, ex = asyncio.run(asyncio.wait_for(with_agents(["ugv"], script), 2 * TIMEOUT_S))
    assert manager.done("ugv") == [(5, "done")] and not ex["ugv"].started(6)
    assert agents["ugv"].plan.version == 2


def test_a_newer_plan_cancels_the_action_it_drops_and_continues_the_one_it_keeps():
    async def script(manager, agents, ex):
        manager.plan("ugv", 0, [move(5, "N1"), move(6, "R2")])
        await until(lambda: ex["ugv"].started(5))
        manager.plan("ugv", 1, [move(5, "N1"), move(8, "R4")])  # keeps 5 (under way), drops 6
        await until(lambda: (8, "done") in manager.done("ugv"))
        manager.plan("ugv", 2, [move(9, "N3"), move(10, "R4")])
        await until(lambda: ex["ugv"].started(9))
        manager.plan("ugv", 3, [move(11, "N1")])  # drops 9 while it runs
        await until(lambda: (11, "done") in manager.done("ugv"))

    manager, agents, ex = asyncio.run(asyncio.wait_for(
        with_agents(["ugv"], script, durations={"ugv": {MOVE: 20.0}}), 2 * TIMEOUT_S))
    assert manager.done("ugv") == [(5, "done"), (8, "done"), (9, "cancelled"), (11, "done")]
    assert len(ex["ugv"].started(5)) == 1  # continued, not started again
    assert not ex["ugv"].started(6) and not ex["ugv"].started(10)


def test_take_off_and_landing_wait_for_the_ugv_and_the_ugv_for_them():
    async def script(manager, agents, ex):
        manager.plan("uav", 0, [at(TAKEOFF, 1, "R0"), move(2, "A0"), at(LAND, 4, "R2")])
        manager.plan("ugv", 0, [at(ALLOW_TAKEOFF, 1, "R0"), move(3, "R2"), at(ALLOW_LAND, 4, "R2")])
        await until(lambda: (4, "done") in manager.done("ugv"))

    # The UGV needs 10 s to stand ready for the take-off and 30 s to reach the rendezvous; the UAV
    # flies 2 s to its AOI and its approach: it must wait twice.
    durations = {"ugv": {ALLOW_TAKEOFF: 10.0, MOVE: 30.0}, "uav": {MOVE: 2.0}}
    manager, agents, ex = asyncio.run(asyncio.wait_for(
        with_agents(["uav", "ugv"], script, durations=durations), 2 * TIMEOUT_S))
    uav, ugv = ex["uav"].log, ex["ugv"].log

    def t(log, what, kind, ins_id):
        return next(e[3] for e in log if e[:3] == (what, kind, ins_id))

    assert t(uav, "start", TAKEOFF, 1) >= t(ugv, "end", ALLOW_TAKEOFF, 1)   # the UGV stood ready first
    assert t(ugv, "start", MOVE, 3) >= t(uav, "end", TAKEOFF, 1)            # it left once the UAV was clear
    assert t(uav, "start", LAND, 4) >= t(ugv, "end", ALLOW_LAND, 4)         # the descent waited for it
    assert t(uav, "end", MOVE, 4) < t(ugv, "end", ALLOW_LAND, 4)            # the UAV waited over the rendezvous
    done = {c["ins_id"]: c for c in manager.completions if c["vehicle"] == "ugv"}
    assert done[4]["end_s"] >= next(c["end_s"] for c in manager.completions if c["vehicle"] == "uav"
                                    and c["ins_id"] == 4)  # the UGV completes the landing after the touchdown
    land = next(c for c in manager.completions if c["vehicle"] == "uav" and c["ins_id"] == 4)
    assert land["waited_s"] > 20.0  # about 30 - 2 - 2 s of waiting over the rendezvous


def test_a_restarted_uav_agent_does_not_take_off_again_in_the_air():
    async def script(manager, agents, ex):
        manager.plan("uav", 1, [at(TAKEOFF, 9, "R0"), move(10, "A0")])
        await until(lambda: (10, "done") in manager.done("uav"))

    manager, agents, ex = asyncio.run(asyncio.wait_for(
        with_agents(["uav"], script, airborne=True, resume_after=8), 2 * TIMEOUT_S))
    assert manager.done("uav") == [(9, "done"), (10, "done")]
    assert not ex["uav"].started(9)  # the vehicle's state says it was done
    assert agents["uav"].completed == 10


def test_a_restarted_agent_sends_its_logged_completions_again(tmp_path):
    log = tmp_path / "ugv.completions.jsonl"

    async def main():
        manager = FakeManager()
        address = await manager.open()
        clocks = []

        def make(start, clock, world):
            clocks.append(clock)
            return Scripted("ugv", clock)

        first = Agent("ugv", make, manager=address, completions_log=log)
        task = asyncio.create_task(first.run())
        try:
            await until(lambda: "ugv" in manager.agents and clocks)
            manager.plan("ugv", 0, [move(5, "N1"), move(6, "R2")])
            await until(lambda: len(manager.done("ugv")) == 2)
        finally:
            task.cancel()
            await asyncio.wait({task})
        manager.completions.clear()  # as if the manager never heard of them
        second = Agent("ugv", make, manager=address, completions_log=log)
        task = asyncio.create_task(second.run())
        try:
            await until(lambda: len(manager.done("ugv")) == 2)
            assert second.completed == 6  # it goes on after what it logged
        finally:
            manager.end()
            await asyncio.wait({task}, timeout=TIMEOUT_S)
            manager.close()
        return manager

    manager = asyncio.run(asyncio.wait_for(main(), 2 * TIMEOUT_S))
    assert sorted(manager.done("ugv")) == [(5, "done"), (6, "done")]


def test_the_recovery_takes_the_worlds_recovery_s_as_in_the_simulator():
    """The UAV lands on the ground at A0; the UGV's recover_UAV completes recovery_s (here 8 s) after
    the touchdown, standing still, and only then does the UAV recharge aboard (coroute.sim's rule)."""
    async def script(manager, agents, ex):
        a0 = INSTANCE.node("A0")
        manager.plan("uav", 0, [at(TAKEOFF, 1, "R0"), move(2, "A0"), Action(EMERGENCY_LAND, 3, None, a0.x, a0.y, 0.0)])
        manager.plan("ugv", 0, [at(ALLOW_TAKEOFF, 1, "R0"), at(RECOVER, 3, "R0")])
        await until(lambda: (3, "done") in manager.done("ugv") and (3, "done") in manager.done("uav"))
        await until(lambda: ex["uav"].telemetry().energy_j > 0.999 * INSTANCE.uav.battery_j)  # recharged aboard

    manager, _, _ = asyncio.run(asyncio.wait_for(with_agents(
        ["uav", "ugv"], script, world=world_config(Disturbance(recovery_s=8.0), 0), executor=simulated), 2 * TIMEOUT_S))
    done = {(c["vehicle"], c["ins_id"]): c for c in manager.completions if c["status"] == "done"}
    touchdown, recovered = done[("uav", 3)]["end_s"], done[("ugv", 3)]["end_s"]
    # recovery_s, plus the message latency (scaled x200: seconds when the machine is loaded); without
    # the recovery the UGV completed well under a second after the touchdown.
    assert 8.0 <= recovered - touchdown <= 8.0 + 10.0
