"""A vehicle agent: executes its vehicle's action plan through an Executor, in step with the other.

One agent runs per vehicle (the paper's UAV and UGV onboard computers). It says ``hello`` to
the manager, gets the mission (its state, the mission clock, the other agent's address, the
last completion the manager acknowledged) and its plan, and executes the plan's actions in
order through its :class:`~coroute.mission.executor.Executor`, reporting each completion
(reliably) and streaming telemetry to the manager and to the other agent.

Coordination, the paper's permission pairs (matched ``ins_id`` s):

- UAV ``takeoff_from_UGV`` k: after the recharge, it waits docked until the UGV stands
  *ready* for k (its ``allow_takeoff_from_UGV`` k is active at the node), then climbs;
- UAV ``land_on_UGV`` k: it flies over the rendezvous (the approach, a ``move_to_location``
  with id k), waits there until the UGV is ready for k, then descends and recharges;
- UGV ``allow_takeoff_from_UGV`` / ``allow_land_on_UGV`` k: it drives to the node if it is not
  there, raises its ready flag for k and completes k when the UAV has (cleared the platform,
  touched down);
- the emergency pair: the UAV's ``emergency_land`` k lands where it is; the UGV's
  ``recover_UAV`` k drives to the node and, when the UAV is down, takes it aboard (the
  executor's optional ``recover``: the simulated one takes the world's ``recovery_s``, as
  :func:`coroute.sim.simulate` does) and completes; the UAV then recharges aboard.

The ready and completion flags travel in each vehicle's telemetry, straight from agent to
agent, so that a mission goes on while the manager restarts.

Plans: a plan with a version no newer than the one held is stale and ignored. A newer plan
replaces the old one: the action under way goes on when the new plan keeps it (same
``ins_id``), is cancelled otherwise (the executor holds the vehicle), except a climb, a
descent or a recovery under way, which cannot be undone and finishes first. Actions whose
``ins_id`` is already completed are skipped (ids keep their identity over the mission).

Restart: a restarted agent resumes after the last completion the manager acknowledged (or the
last one in its own journal, which it sends again); an action that the vehicle's state shows
done (a take-off while airborne, a landing while docked) is completed without being executed
again.
"""

from __future__ import annotations

import asyncio
import contextlib
import inspect
import json
import logging
import math
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..actions import ALLOW_LAND, ALLOW_TAKEOFF, EMERGENCY_LAND, LAND, MOVE, RECOVER, TAKEOFF, Action, ActionPlan
from ..io.live import parse_live_state
from ..live import LiveState
from ..model import Instance
from ..tables import SortieRule, recharge_time
from .clock import MissionClock
from .executor import ExecutionError, Executor
from .protocol import ProtocolError, plan_from_wire
from .transport import Address, Endpoint, Faults

log = logging.getLogger(__name__)

#: An executor factory: the mission as it started, its clock and the simulated world's settings (or None).
ExecutorFactory = Callable[[LiveState, MissionClock, dict | None], Executor]

#: Telemetry ``phase`` values: what the vehicle is doing.
PHASES = ("idle", "moving", "ready", "locked")


class AgentError(RuntimeError):
    """The agent cannot go on (no manager answered, the mission timed out)."""


@dataclass
class PeerView:
    """What an agent knows of the other vehicle: its latest telemetry and its completions."""

    boot: str | None = None
    tseq: int = -1
    ready: int | None = None
    ins_id: int | None = None
    phase: str = "idle"
    completed: int = 0
    changed: asyncio.Event = field(default_factory=asyncio.Event)

    def update(self, message: dict) -> None:
        if message["boot"] == self.boot and message["tseq"] <= self.tseq:
            return  # an older sample overtaken by a newer one
        self.boot, self.tseq = message["boot"], message["tseq"]
        self.ready, self.ins_id = message["ready"], message["ins_id"]
        self.phase = message.get("phase", "idle")
        self.completed = max(self.completed, message["completed"])  # a completion stays done
        self.changed.set()

    async def until(self, condition: Callable[[], bool]) -> None:
        """Wait until ``condition()`` holds (checked at every update)."""
        while not condition():
            self.changed.clear()
            await self.changed.wait()


class Agent:
    """One vehicle's agent (see the module docstring).

    Parameters
    ----------
    vehicle
        ``"uav"`` or ``"ugv"``.
    make_executor
        Builds the executor once the mission is known: ``(start, clock, world)``, the mission as
        it started (a live state), the mission clock and the simulated world's settings.
    manager
        The manager's address.
    host, port
        Where this agent listens (loopback and any free port by default).
    faults
        What the network does to what this agent sends.
    retry_s
        Retransmission interval, mission seconds.
    connect_timeout_s
        Give up when no manager answers the hello within this many wall-clock seconds.
    mission_timeout_s
        Give up when the mission has not ended by this mission time.
    completions_log
        The agent's own journal: every completion is appended to it (a JSON line, written before
        it is sent); a restarted agent sends the mission's completions in it again and goes on
        after the last, so that a completion the manager never acknowledged is not lost with the
        killed process. ``None``: no journal (the manager's acknowledgements alone).
    """

    def __init__(self, vehicle: str, make_executor: ExecutorFactory, *, manager: Address, host: str = "127.0.0.1",
                 port: int = 0, faults: Faults | None = None, retry_s: float = 0.5, connect_timeout_s: float = 30.0,
                 mission_timeout_s: float = 7200.0, completions_log: str | os.PathLike | None = None):
        if vehicle not in ("uav", "ugv"):
            raise ValueError(f"vehicle must be 'uav' or 'ugv' (got {vehicle!r})")
        self.vehicle, self.partner = vehicle, "ugv" if vehicle == "uav" else "uav"
        self.make_executor = make_executor
        self.manager, self.host, self.port = tuple(manager), host, port
        self.connect_timeout_s, self.mission_timeout_s = connect_timeout_s, mission_timeout_s
        self.clock = MissionClock()
        self.endpoint = Endpoint(vehicle, None, clock=self.clock, faults=faults, retry_s=retry_s)
        self.completions_log = Path(completions_log) if completions_log is not None else None
        self.start: LiveState | None = None
        self.instance: Instance | None = None
        self.executor: Executor | None = None
        self.plan: ActionPlan | None = None
        self.completed = 0
        self.current: Action | None = None
        self.phase = "idle"
        self.ready: int | None = None
        self.peer = PeerView()
        self.peer_addr: Address | None = None
        self.telemetry_period_s = 0.5
        self.outcome: str | None = None
        self.stale_plans = 0
        self._tseq = 0
        self._plan_changed = asyncio.Event()
        self._action_task: asyncio.Task | None = None
        self._locked = False
        self._recharged_at = -math.inf   # mission time the current recharge ends
        self._recharge_task: asyncio.Task | None = None
        self._ended = asyncio.Event()
        self._resume_recharge_s: float | None = None
        self._chains = False      # the executor takes execute(action, chained=...)
        self._chained = True      # the next action starts where the vehicle's time stands
        self._marks = (math.nan, math.nan)  # start and ready time of the action under way (for its report)
        self._stranded_version = -2

    # ================================================================== life
    async def run(self) -> str:
        """Run until the manager ends the mission; returns its outcome."""
        await self.endpoint.open(self.host, self.port)
        tasks: list[asyncio.Task] = []
        try:
            await self._connect()
            await self.executor.start()
            self._chains = "chained" in inspect.signature(self.executor.execute).parameters
            if self.vehicle == "uav" and self._resume_recharge_s is not None and \
                    self.executor.telemetry().airborne is False:
                # A restart after a landing: the charger went on while no agent ran; the battery is
                # full when the recharge the manager knows of ends (at once if that has passed).
                self._chained = False
                self._start_recharge(max(0.0, self._resume_recharge_s))
            tasks = [asyncio.create_task(self._receive()), asyncio.create_task(self._telemetry()),
                     asyncio.create_task(self._runner())]
            deadline = self.mission_timeout_s - self.clock.now()
            try:
                async with asyncio.timeout(self.clock.wall_s(max(deadline, 0.0))):
                    await self._ended.wait()
            except TimeoutError:
                raise AgentError(f"{self.vehicle}: the mission did not end by mission time "
                                 f"{self.mission_timeout_s:g} s") from None
            failed = [t for t in tasks if t.done() and not t.cancelled() and t.exception() is not None]
            if failed:
                raise failed[0].exception()
            await self._drain()
            return self.outcome
        finally:
            for t in tasks + [self._action_task, self._recharge_task]:
                if t is not None and not t.done():
                    t.cancel()
            for t in tasks + [self._action_task, self._recharge_task]:
                if t is not None:
                    with contextlib.suppress(asyncio.CancelledError, Exception):
                        await t
            if self.executor is not None:
                with contextlib.suppress(Exception):
                    await self.executor.close()
            self.endpoint.close()

    async def _connect(self) -> None:
        """Say hello until the manager sends the mission (bounded), then build the executor."""
        self.endpoint.send("hello", {"vehicle": self.vehicle, "version": -1, "completed": self.completed},
                           self.manager)
        loop = asyncio.get_running_loop()
        deadline = loop.time() + self.connect_timeout_s
        early = []
        while True:
            remaining = deadline - loop.time()
            if remaining <= 0:
                raise AgentError(f"{self.vehicle}: no manager answered at {self.manager[0]}:{self.manager[1]} "
                                 f"within {self.connect_timeout_s:g} s")
            try:
                message, addr = await self.endpoint.receive(remaining)
            except TimeoutError:
                continue
            if message["kind"] == "mission":
                break
            early.append((message, addr))
        self._on_mission(message)
        self._resend_logged()
        self.executor = self.make_executor(self.start, self.clock, message.get("world"))
        for item in early:  # a plan (or the partner's telemetry) that overtook the mission message
            self.endpoint.inbox.put_nowait(item)

    async def _drain(self) -> None:
        """Give the last completions a moment to be acknowledged (bounded)."""
        for _ in range(20):
            if not self.endpoint.unacknowledged:
                return
            await asyncio.sleep(0.01)

    # ================================================================== messages
    async def _receive(self) -> None:
        while True:
            message, addr = await self.endpoint.inbox.get()
            kind = message["kind"]
            try:
                if kind == "plan":
                    self._on_plan(message)
                elif kind == "telemetry" and message["vehicle"] == self.partner:
                    self.peer.update(message)
                    self.peer_addr = self.peer_addr or addr
                elif kind == "mission":
                    self._on_mission(message)
                elif kind == "end":
                    self.outcome = message["outcome"]
                    self._ended.set()
            except ProtocolError as exc:
                log.warning("%s: ignored a %s: %s", self.vehicle, kind, exc)

    def _on_mission(self, message: dict) -> None:
        if self.instance is None:
            self.start = parse_live_state(message["state"], source="<mission message>")
            self.instance = self.start.instance
            self.endpoint.mission = message["mission"]
            self.clock.scale = float(message["scale"])
            self.clock.epoch = float(message["epoch"])
            self.completed = max(self.completed, message["resume_after"])
            until = message.get("recharge_until")
            self._resume_recharge_s = None if until is None else until - self.clock.now()
        self.telemetry_period_s = float(message["telemetry_period_s"])
        if message["peer"] is not None:
            self.peer_addr = (message["peer"][0], int(message["peer"][1]))

    def _on_plan(self, message: dict) -> None:
        if message["vehicle"] != self.vehicle:
            return
        version = message["version"]
        if self.plan is not None and version <= self.plan.version:
            self.stale_plans += 1
            log.info("%s: ignored plan version %d (holding %d)", self.vehicle, version, self.plan.version)
            return
        self.plan = plan_from_wire(message)
        cur = self.current
        keeps_current = cur is not None and any(a.ins_id == cur.ins_id for a in self.plan)
        # A permission whose partner has completed is done (it completes as soon as its agent sees it).
        partner_done = cur is not None and self.phase == "ready" and self.peer.completed >= cur.ins_id
        running = self._action_task is not None and not self._action_task.done()
        if running and not (keeps_current or self._locked or partner_done):
            self._action_task.cancel()
        self._plan_changed.set()
        self._send_telemetry()

    # ================================================================== telemetry
    async def _telemetry(self) -> None:
        while True:
            self._send_telemetry()
            await self.clock.sleep(self.telemetry_period_s)

    def _send_telemetry(self) -> None:
        if self.executor is None:
            return
        t = self.executor.telemetry()
        self._tseq += 1
        body = {"vehicle": self.vehicle, "tseq": self._tseq, "t": self.clock.now(), "x": _num(t.x), "y": _num(t.y),
                "energy_j": None if t.energy_j is None else _num(t.energy_j),
                "ins_id": self.current.ins_id if self.current is not None and self.phase != "ready" else None,
                "completed": self.completed, "ready": self.ready,
                "airborne": t.airborne, "version": self.plan.version if self.plan is not None else -1,
                "phase": self.phase}
        truth = getattr(self.executor, "true_position", None)
        if truth is not None:
            body["truth"] = [_num(v) for v in truth()]
        self.endpoint.send("telemetry", body, self.manager)
        if self.peer_addr is not None:
            self.endpoint.send("telemetry", body, self.peer_addr)

    # ================================================================== execution
    def _next_action(self) -> Action | None:
        if self.plan is None:
            return None
        for a in self.plan:
            if a.ins_id > self.completed:
                return a
        return None

    async def _runner(self) -> None:
        while True:
            action = self._next_action()
            if action is None:
                self._ask_if_stranded()
                self._plan_changed.clear()
                self._chained = False  # waiting for a plan: the vehicle idles meanwhile
                await self._plan_changed.wait()
                continue
            self._plan_changed.clear()
            self.current = action
            self._action_task = asyncio.create_task(self._perform(action))
            await asyncio.wait({self._action_task})
            task, self._action_task = self._action_task, None
            self.current, self.phase, self.ready, self._locked = None, "idle", None, False
            if task.cancelled():
                self._chained = False  # the executor held the vehicle where it was, now
                self._report(action, "cancelled", *self._marks)
            elif task.exception() is not None:
                exc = task.exception()
                if not isinstance(exc, ExecutionError):
                    raise exc
                self._report(action, "failed", *self._marks, error=str(exc))
                self.endpoint.send("replan_request", {"vehicle": self.vehicle, "reason": "manual",
                                                      "ins_id": action.ins_id, "detail": str(exc)}, self.manager)
                self.plan = self.plan.with_actions(())  # nothing more until the manager answers
            self._send_telemetry()

    def _ask_if_stranded(self) -> None:
        """A UAV in the air with nothing left to do asks the manager for a plan (once per plan version)."""
        version = self.plan.version if self.plan is not None else -1
        if self.vehicle != "uav" or self.executor.telemetry().airborne is not True or version == self._stranded_version:
            return
        self._stranded_version = version
        self.endpoint.send("replan_request", {"vehicle": "uav", "reason": "manual", "ins_id": None,
                                              "detail": "in the air with no action left"}, self.manager)

    def _now(self) -> float:
        """When the vehicle's next action begins: where its own time stands if the agent went straight
        on from the last one, the mission clock if it waited for something."""
        t = self.executor.telemetry().time_s
        return t if self._chained else max(t, self.clock.now())

    async def _wait(self, condition: Callable[[], bool]) -> None:
        """Wait for the other vehicle's flags; a wait that blocks breaks the chain of actions."""
        if not condition():
            self._chained = False
            await self.peer.until(condition)

    async def _perform(self, action: Action) -> None:
        """Execute one action with its coordination; report it done."""
        start = self._now()
        self._marks = (start, math.nan)
        ready = math.nan
        waited = None
        kind = action.kind
        airborne = self.executor.telemetry().airborne
        if self.vehicle == "uav":
            if kind == TAKEOFF and airborne:
                pass  # a restart: the vehicle is already in the air, the take-off was done
            elif kind == LAND and airborne is False:
                pass  # a restart: it already touched down
            elif kind == TAKEOFF:
                await self._recharged()
                if self.peer.ready != action.ins_id:
                    self.phase, self.ready = "ready", action.ins_id
                    self._send_telemetry()
                await self._wait(lambda: self.peer.ready == action.ins_id)
                self.ready = None
                ready = self._now()
                await self._execute(action, locked=True)
            elif kind == LAND:
                # The approach: over the rendezvous first (it can still be replanned), then the wait.
                await self._execute(Action(MOVE, action.ins_id, action.node, action.x, action.y, action.end_time_s))
                ready = self._now()
                self._marks = (start, ready)
                if self.peer.ready != action.ins_id:
                    self.phase, self.ready = "ready", action.ins_id
                    self._send_telemetry()
                    await self._wait_for_partner(action)
                waited = self._now() - ready
                await self._execute(action, locked=True)
                self._start_recharge()
            elif kind == EMERGENCY_LAND:
                await self._execute(action, locked=True)
            else:
                await self._execute(action)
        else:
            if kind in (ALLOW_TAKEOFF, ALLOW_LAND, RECOVER):
                await self._execute(action)
                ready = self._now()
                self._marks = (start, ready)
                self.phase, self.ready = "ready", action.ins_id
                self._send_telemetry()
                await self._wait(lambda: self.peer.completed >= action.ins_id or self._partner_locked(action))
                if self.peer.completed < action.ins_id:  # the UAV is climbing or descending on it
                    self._locked = True
                    await self._wait(lambda: self.peer.completed >= action.ins_id)
                self.ready = None
                if kind == RECOVER:
                    await self._recover(action)
            else:
                await self._execute(action)
        self.completed = max(self.completed, action.ins_id)
        self._report(action, "done", start, ready, waited=waited)
        if self.vehicle == "uav" and kind == EMERGENCY_LAND:
            # Grounded: the UGV's recover_UAV with the same id takes it aboard; it recharges there.
            self.phase, self.ready = "ready", action.ins_id
            await self._wait(lambda: self.peer.completed >= action.ins_id)
            self._start_recharge()

    async def _recover(self, action: Action) -> None:
        """The UAV is down beside the UGV: take it aboard (the executor's ``recover``, if it has one).

        As in :func:`coroute.sim.simulate`, the recovery takes the world's ``recovery_s`` once
        both are there, cannot be undone once begun, and the UAV's recharge starts when it ends
        (the UAV waits for this action's completion).
        """
        recover = getattr(self.executor, "recover", None)
        if recover is None:
            return
        self.phase, self._locked = "locked", True
        self._send_telemetry()
        await (recover(action, chained=self._chained) if self._chains else recover(action))
        self._chained = True

    def _partner_locked(self, action: Action) -> bool:
        return self.peer.ins_id == action.ins_id and self.peer.phase == "locked"

    async def _execute(self, action: Action, *, locked: bool = False) -> None:
        self.phase = "locked" if locked else "moving"
        self._locked = locked
        self._send_telemetry()
        if self._chains:
            await self.executor.execute(action, chained=self._chained)
        else:
            await self.executor.execute(action)
        self._chained = True

    async def _wait_for_partner(self, action: Action) -> None:
        """Over the rendezvous: wait for the UGV's landing-ready flag, at the waiting power if the executor can."""
        ready = asyncio.Event()

        async def watch():
            await self.peer.until(lambda: self.peer.ready == action.ins_id)
            ready.set()

        watcher = asyncio.create_task(watch())
        try:
            waiting = getattr(self.executor, "wait_for_partner", None)
            if waiting is not None:
                await waiting(ready)  # it waits from where the vehicle's time stands, to now
            else:
                self._chained = False
                await ready.wait()
        finally:
            watcher.cancel()
        self.ready = None

    # ------------------------------------------------------------------ recharge
    def _start_recharge(self, seconds: float | None = None) -> None:
        """After a touchdown (or a recovery): refill the battery (the recharge rule of the mission)."""
        if seconds is None:
            t = self.executor.telemetry()
            inst = self.instance
            energy = t.energy_j if t.energy_j is not None else inst.uav.battery_j
            seconds = float(recharge_time(SortieRule.of(inst), max(0.0, inst.uav.battery_j - energy)))
        kw = {"chained": self._chained} if self._chains else {}
        self._recharge_task = asyncio.create_task(self.executor.recharge(seconds, **kw))

    async def _recharged(self) -> None:
        """The recharge under way, to its end (the vehicle's own activity: the chain goes on)."""
        if self._recharge_task is not None:
            await asyncio.shield(self._recharge_task)

    # ------------------------------------------------------------------ reports
    def _report(self, action: Action, status: str, start: float, ready: float, *, waited: float | None = None,
                error: str | None = None) -> None:
        t = self.executor.telemetry()
        body = {"vehicle": self.vehicle, "ins_id": action.ins_id, "type": action.kind, "aoi_id": action.node,
                "version": self.plan.version if self.plan is not None else -1, "start_s": _num(start),
                "ready_s": None if math.isnan(ready) else ready, "end_s": t.time_s, "status": status,
                "energy_j": None if t.energy_j is None else _num(t.energy_j), "waited_s": waited}
        if error is not None:
            body["error"] = error
        if self.completions_log is not None and status == "done":
            # Logged before it is sent, in one unbuffered write: a killed agent loses nothing it did.
            line = json.dumps({"epoch": self.clock.epoch, "boot": self.endpoint.boot, **body})
            fd = os.open(self.completions_log, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
            try:
                os.write(fd, (line + "\n").encode())
            finally:
                os.close(fd)
        self.endpoint.send("completion", body, self.manager)

    def _resend_logged(self) -> None:
        """A restart: send again every completion of this mission in the log (the manager drops the
        ones it has), so that none done but never acknowledged is lost with the old process."""
        if self.completions_log is None or not self.completions_log.exists():
            return
        for line in self.completions_log.read_text(encoding="utf-8").splitlines():
            try:
                logged = json.loads(line)
            except ValueError:
                continue  # a line cut by the kill
            if logged.get("epoch") != self.clock.epoch or logged.get("vehicle") != self.vehicle:
                continue
            body = {k: v for k, v in logged.items() if k not in ("epoch", "boot")}
            self.completed = max(self.completed, body["ins_id"])
            self.endpoint.send("completion", body, self.manager)


def _num(value: float) -> float:
    """A finite float for the wire (NaN positions of a vehicle without a fix travel as 0)."""
    value = float(value)
    return value if math.isfinite(value) else 0.0
