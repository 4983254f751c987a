"""The mission manager: plans, dispatches, watches the mission, replans, and journals all of it.

The paper's central manager on a laptop. :class:`Manager`:

1. plans the mission with a registered solver (from the state file: the mission's start, or a
   docked live state) and waits for both agents' ``hello``;
2. starts the mission clock and sends each agent the mission and its action plan (version 0);
3. keeps the mission state from what the agents report: telemetry (the latest sample of each
   vehicle, fed to the replanner) and completions (the accounts: targets served, sorties,
   executed actions; :class:`~coroute.mission.ledger.Ledger`);
4. detects deviations: a move that completed more than ``late_s`` after it was due (``late``),
   a move or a flight to the rendezvous still under way ``missed_s`` after it was due
   (``missed_waypoint``), and calls the replanner at those, at each landing (``landed``), when
   targets change (``inserted``) and when an agent asks (``manual``); a changed answer is
   dispatched as a new plan version;
5. re-solves the pending targets at a rendezvous when targets were inserted or withdrawn (and at
   every rendezvous with ``resolve="rendezvous"``): the plans it dispatches then stop after the
   next landing, so that the UAV waits docked for the new plan instead of taking off on the old;
6. takes AOIs inserted (or withdrawn) while it runs, from an events file (at their mission
   time) or from ``insert`` messages;
7. ends the mission when every target is served and the UAV has landed and recharged (or when
   nothing more can be done), tells the agents, and writes the outputs (the same files as
   ``coroute simulate``).

Every decision is journalled before it is acted on (:mod:`coroute.mission.journal`), so that a
restarted manager (:meth:`Manager.resume`) goes on where the old one stood; agents keep
executing meanwhile (they synchronise with each other directly) and retransmit what the old
manager never acknowledged.

The manager's semantics follow :func:`coroute.sim.simulate` (the same triggers, due times
re-based on each take-off, re-solve rules and records), so that a networked mission and a
simulated one of the same plans and seed can be compared (``docs/mission.md``).
"""

from __future__ import annotations

import asyncio
import json
import logging
import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np

from ..actions import EMERGENCY_LAND, LAND, MOVE, RECOVER, TAKEOFF, ActionPlan, ActionPlans, plan_actions
from ..io.atomic import atomic_write_bytes
from ..io.live import dump_live_state
from ..json_ready import json_ready
from ..live import Airborne, Docked, Grounded, LiveState, Telemetry, UGVState
from ..model import InstanceError, Node
from ..replanner import NoReplanner, Replan, Trigger, answer_info, get_replanner, trigger_info
from ..sim.disturbance import Disturbance
from ..sim.output import write_outputs
from ..sim.planned import planned_mission_time
from ..sim.result import TRACE_COLUMNS, SimResult, Trace
from ..sim.triggers import TriggerRules
from ..solver import IterationLimit, TimeLimit, solve
from ..target_events import TargetEvent
from .clock import MissionClock
from .journal import JOURNAL_VERSION, Journal, read_journal
from .ledger import Ledger, plan_record
from .protocol import plan_to_wire
from .roads import ugv_place
from .transport import Address, Endpoint, Faults

log = logging.getLogger(__name__)

#: When to re-solve the pending targets at a rendezvous.
RESOLVE_WHEN = ("inserted", "rendezvous")
#: The live view's trails: a point every TRAIL_PERIOD_S mission seconds, the last TRAIL_LENGTH of them.
TRAIL_PERIOD_S = 0.5
TRAIL_LENGTH = 4000
TRAIL_SHOWN = 500
#: A re-solve starts at once (the UAV docked) only when its recharge has this long left (mission s):
#: time for the hold to reach the UAV before it would take off.
RESOLVE_AT_ONCE_MARGIN_S = 5.0


class ManagerError(RuntimeError):
    """The manager cannot run the mission (no feasible first plan, agents that never came, a bad journal)."""


@dataclass(frozen=True)
class ManagerConfig:
    """What the manager does, besides the mission itself (journalled with the mission).

    Parameters
    ----------
    solver
        The registered solver of the first plan and of the re-solves (``None``: the default).
    seed
        Seeds the solver (and, for simulated agents, the disturbance processes).
    iterations, time_limit_s
        The solver's budget (an iteration budget keeps runs reproducible); ``None``: its default.
    params
        Solver parameters.
    replanner, replanner_params
        The registered replanner called at each trigger (``"none"``: never changes anything).
    resolve
        ``"inserted"``: re-solve at the next rendezvous after targets changed (at once when the
        UAV is docked); ``"rendezvous"``: re-solve at every rendezvous (receding horizon).
    energy_share
        Re-solved sorties plan to this share of the usable energy (``coroute.sim.Resolve``).
    late_s, missed_s, ugv_triggers
        The deviation triggers' tolerances (``coroute.sim.TriggerRules``).
    telemetry_period_s
        The agents' telemetry period, mission seconds.
    world
        The simulated world for ``sim`` executors: ``{"disturbance": {...}, "seed": S}`` (or ``None``).
    time_scale
        Mission seconds per wall second.
    start_lead_wall_s
        Wall-clock seconds between dispatching the first plans and the mission's start on the
        clock (time for the agents to be ready).
    connect_timeout_s
        Wall-clock seconds to wait for both agents' hello.
    mission_timeout_s
        The mission ends (outcome ``pending``) at this mission time.
    """

    solver: str | None = None
    seed: int = 0
    iterations: int | None = None
    time_limit_s: float | None = None
    params: dict = field(default_factory=dict)
    replanner: str = "none"
    replanner_params: dict = field(default_factory=dict)
    resolve: str = "inserted"
    energy_share: float = 1.0
    late_s: float | None = 1.0
    missed_s: float | None = 5.0
    ugv_triggers: bool = True
    telemetry_period_s: float = 0.5
    world: dict | None = None
    time_scale: float = 1.0
    start_lead_wall_s: float = 0.5
    connect_timeout_s: float = 30.0
    mission_timeout_s: float = 7200.0

    def __post_init__(self):
        if self.resolve not in RESOLVE_WHEN:
            raise ValueError(f"resolve must be one of {', '.join(RESOLVE_WHEN)} (got {self.resolve!r})")
        if not 0 < self.energy_share <= 1:
            raise ValueError(f"energy_share must be in (0, 1] (got {self.energy_share!r})")
        if not (math.isfinite(self.time_scale) and self.time_scale > 0):
            raise ValueError(f"time_scale must be a positive number (got {self.time_scale!r})")

    @property
    def stop(self):
        if self.iterations is not None:
            return IterationLimit(self.iterations)
        if self.time_limit_s is not None:
            return TimeLimit(self.time_limit_s)
        return None

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass
class _Vehicle:
    """What the manager knows of one agent."""

    addr: Address | None = None
    boot: str | None = None
    tseq: int = -1
    last: dict | None = None
    trail: deque = field(default_factory=lambda: deque(maxlen=TRAIL_LENGTH))  # (t, x, y, energy) for the view


class Manager:
    """The mission manager (see the module docstring).

    Parameters
    ----------
    state
        The mission as it starts (a state file read as a live state: the UAV docked).
    config
        The manager's options.
    out
        The output folder (journal, telemetry log, and at the end the ``coroute simulate`` files).
    name
        The files' base name (default: the mission's name).
    events
        AOIs inserted or withdrawn at mission times (an events file).
    host, port
        Where the manager listens (loopback by default).
    faults
        What the network does to what the manager sends.
    on_update
        Called with the live view's snapshot a few times a second (the web view, the terminal).
    """

    def __init__(self, state: LiveState, config: ManagerConfig, out: str | Path, *, name: str | None = None,
                 events: Sequence[TargetEvent] = (), host: str = "127.0.0.1", port: int = 0,
                 faults: Faults | None = None, on_update: Callable[[dict], None] | None = None,
                 _records: list[dict] | None = None):
        if not isinstance(state.uav, Docked):
            raise ManagerError(f"the manager plans a mission from a UAV docked on the UGV (it is {state.uav.state}); "
                               "start from a state file or a docked live state")
        self.config = config
        self.start_state = state
        self.name = name or state.instance.name
        self.out = Path(out)
        self.events = tuple(sorted(events, key=lambda e: e.time_s))
        self.host, self.port = host, port
        self.clock = MissionClock(config.time_scale)
        self.endpoint = Endpoint("manager", state.instance.name, clock=self.clock, faults=faults)
        self.on_update = on_update
        self.ledger = Ledger()
        self.vehicles = {"uav": _Vehicle(), "ugv": _Vehicle()}
        self.replanner = get_replanner(config.replanner, **config.replanner_params)
        self.triggers = TriggerRules(config.late_s, config.missed_s, config.ugv_triggers)
        self.passive = type(self.replanner) is NoReplanner
        self.solving = False
        self.resumed = _records is not None
        self.restarts = 0
        self._records = _records or []
        self._journal: Journal | None = None
        self._telemetry_log = None
        self._end_sent = False
        self._applied_events: set[int] = set()
        self._resolve_task: asyncio.Task | None = None
        self.opened = asyncio.Event()

    # ================================================================== files
    @property
    def journal_path(self) -> Path:
        return self.out / f"{self.name}.journal.jsonl"

    @property
    def telemetry_path(self) -> Path:
        return self.out / f"{self.name}.telemetry.jsonl"

    @classmethod
    def resume(cls, journal: str | Path, *, host: str = "127.0.0.1", port: int = 0, faults: Faults | None = None,
               events: Sequence[TargetEvent] = (), on_update=None) -> Manager:
        """A manager that goes on with the mission of ``journal`` (written by a manager that stopped)."""
        journal = Path(journal)
        records, torn = read_journal(journal)
        if not records:
            raise ManagerError(f"{journal}: an empty journal (the mission never started)")
        if any(r["rec"] == "end" for r in records):
            raise ManagerError(f"{journal}: this mission has ended; start a new one in another folder")
        if torn:
            log.warning("%s: the last record was cut short by the crash; it is dropped", journal)
            atomic_write_bytes(journal, b"".join(json.dumps(r, separators=(",", ":")).encode() + b"\n"
                                                 for r in records))
        start = records[0]
        ledger = Ledger()
        ledger.apply(start)
        config = ManagerConfig(**start["options"])
        name = journal.name.removesuffix(".journal.jsonl")
        manager = cls(ledger.state, config, journal.parent, name=name, events=events, host=host, port=port,
                      faults=faults, on_update=on_update, _records=records)
        return manager

    # ================================================================== life
    async def start(self) -> asyncio.Task:
        """Run in the background: the task of :meth:`run`, once the manager listens (its error if it fails first)."""
        task = asyncio.create_task(self.run())
        listening = asyncio.create_task(self.opened.wait())
        await asyncio.wait({task, listening}, return_when=asyncio.FIRST_COMPLETED)
        listening.cancel()
        if task.done():
            task.result()
        return task

    async def run(self) -> SimResult:
        """Run the mission to its end; returns what happened (also written to the output folder)."""
        self.out.mkdir(parents=True, exist_ok=True)
        await self.endpoint.open(self.host, self.port)
        self.port = self.endpoint.address[1]
        self.opened.set()
        try:
            if self.resumed:
                self._replay()
            else:
                if self.journal_path.exists():
                    raise ManagerError(f"{self.journal_path} exists: resume that mission, or use another folder")
                await self._begin()
            self._telemetry_log = open(self.telemetry_path, "a", encoding="utf-8")  # noqa: SIM115
            for vehicle in ("uav", "ugv"):
                if self.vehicles[vehicle].addr is not None:
                    self._send_mission(vehicle)
            await self._loop()
            await self._finish()
            return self.result()
        finally:
            if self._resolve_task is not None and not self._resolve_task.done():
                self._resolve_task.cancel()  # a solve still running in its thread is left to finish unheard
            self.endpoint.close()
            if self._journal is not None:
                self._journal.close()
            if self._telemetry_log is not None:
                self._telemetry_log.close()

    async def _begin(self) -> None:
        """Plan, wait for both agents, start the clock, journal the start and dispatch the first plans."""
        state = self.start_state
        instance = state.planning_instance()
        result = await asyncio.to_thread(solve, instance, self.config.solver, seed=self.config.seed,
                                         stop=self.config.stop, **self.config.params)
        if not result.feasible:
            raise ManagerError(f"no feasible first plan: {result.solver} ended {result.status.value}")
        plans = plan_actions(instance, result.plan, start_time_s=state.clock_s, first_ins_id=state.next_ins_id)
        await self._await_agents()
        self.clock.start(lead_s=self.config.start_lead_wall_s * self.clock.scale - state.clock_s)
        self._journal = Journal(self.journal_path)
        self._record("start", journal=JOURNAL_VERSION, mission=state.instance.name, state=dump_live_state(state),
                     epoch=self.clock.epoch, scale=self.clock.scale, options=self.config.to_dict())
        for vehicle, v in self.vehicles.items():
            self._record("agent", vehicle=vehicle, addr=list(v.addr), boot=v.boot)
        self._dispatch(plans.uav, plans.ugv, source=f"solver {result.solver}", initial=True)

    async def _await_agents(self) -> None:
        loop = asyncio.get_running_loop()
        deadline = loop.time() + self.config.connect_timeout_s
        while any(v.addr is None for v in self.vehicles.values()):
            remaining = deadline - loop.time()
            if remaining <= 0:
                missing = [k for k, v in self.vehicles.items() if v.addr is None]
                raise ManagerError(f"no hello from the {' and '.join(m.upper() for m in missing)} agent within "
                                   f"{self.config.connect_timeout_s:g} s (manager on {self.host}:{self.port})")
            try:
                message, addr = await self.endpoint.receive(remaining)
            except TimeoutError:
                continue
            if message["kind"] == "hello" and message["vehicle"] in self.vehicles:
                v = self.vehicles[message["vehicle"]]
                v.addr, v.boot = addr, message["boot"]

    def _replay(self) -> None:
        """Rebuild the accounts from the journal; go on appending to it."""
        for record in self._records:
            self.ledger.apply(record)
            if record["rec"] == "targets" and record.get("event_index") is not None:
                self._applied_events.add(record["event_index"])
        self.clock.epoch, self.clock.scale = self.ledger.epoch, self.ledger.scale
        for vehicle, a in self.ledger.agents.items():
            self.vehicles[vehicle].addr, self.vehicles[vehicle].boot = a["addr"], a["boot"]
        self._journal = Journal(self.journal_path)
        self.restarts = sum(1 for e in self.ledger.events if e.kind == "manager_restart") + 1
        self._log("manager_restart", None, None, records=len(self._records), version=self.ledger.version)

    async def _loop(self) -> None:
        tick = min(0.05, max(0.002, self.clock.wall_s(0.1)))
        updates_every = max(1, round(0.25 / tick))  # a snapshot four times a wall second, if anyone wants one
        n = 0
        while self.ledger.outcome is None:
            try:
                message, addr = await self.endpoint.receive(tick)
                self._handle(message, addr)
                while not self.endpoint.inbox.empty():
                    self._handle(*self.endpoint.inbox.get_nowait())
            except TimeoutError:
                pass
            await self._tick()
            n += 1
            if self.on_update is not None and n % updates_every == 0:
                self.on_update(self.snapshot())

    async def _finish(self) -> None:
        """Tell the agents the mission is over (bounded wait for their acknowledgements); write the outputs."""
        for vehicle in ("uav", "ugv"):
            addr = self.vehicles[vehicle].addr
            if addr is not None:
                self.endpoint.send("end", {"outcome": self.ledger.outcome}, addr, key=f"end:{vehicle}")
        for _ in range(100):
            if not self.endpoint.unacknowledged:
                break
            await asyncio.sleep(0.01)
        write_outputs(self.result(), self.out, name=self.name)
        if self.on_update is not None:
            self.on_update(self.snapshot())

    # ================================================================== journal
    def _record(self, rec: str, **data) -> list[str]:
        record = self._journal.append(rec, **data)
        return self.ledger.apply(record)

    def _log(self, kind: str, vehicle: str | None, ins_id: int | None, **info) -> None:
        self._record("event", time_s=self.clock.now(), kind=kind, vehicle=vehicle, ins_id=ins_id,
                     info=json_ready(info))

    # ================================================================== messages
    def _handle(self, message: dict, addr: Address) -> None:
        if self.ledger.outcome is not None:
            return  # the mission is over: what still comes in changes nothing
        kind = message["kind"]
        if kind == "hello":
            self._on_hello(message, addr)
        elif kind == "telemetry":
            self._on_telemetry(message, addr)
        elif kind == "completion":
            self._on_completion(message)
        elif kind == "replan_request":
            self._on_replan_request(message)
        elif kind == "insert":
            self._on_insert(message)

    def _on_hello(self, message: dict, addr: Address) -> None:
        vehicle = message["vehicle"]
        if vehicle not in self.vehicles:
            return
        v = self.vehicles[vehicle]
        if (v.addr, v.boot) != (addr, message["boot"]):
            restarted = v.boot is not None and v.boot != message["boot"]
            v.addr, v.boot, v.tseq = addr, message["boot"], -1
            self._record("agent", vehicle=vehicle, addr=list(addr), boot=message["boot"])
            if restarted:
                self._log("agent_restart", vehicle, None, resume_after=self.ledger.completed[vehicle])
        self._send_mission(vehicle)
        other = "ugv" if vehicle == "uav" else "uav"
        if self.vehicles[other].addr is not None:
            self._send_mission(other)  # the other agent learns where this one is now

    def _send_mission(self, vehicle: str) -> None:
        v, other = self.vehicles[vehicle], self.vehicles["ugv" if vehicle == "uav" else "uav"]
        body = {"state": dump_live_state(self.ledger.state), "epoch": self.clock.epoch, "scale": self.clock.scale,
                "peer": list(other.addr) if other.addr is not None else None,
                "resume_after": self.ledger.completed[vehicle], "telemetry_period_s": self.config.telemetry_period_s,
                "world": self.config.world,
                "recharge_until": self.ledger.recharge_end if math.isfinite(self.ledger.recharge_end) else None}
        self.endpoint.send("mission", body, v.addr, key=f"mission:{vehicle}")
        self._send_plan(vehicle)

    def _send_plan(self, vehicle: str) -> None:
        v = self.vehicles[vehicle]
        plan = self.ledger.plans.get(vehicle)
        if v.addr is None or plan is None:
            return
        remaining = plan.with_actions(a for a in plan.actions if a.ins_id not in self.ledger.done[vehicle])
        self.endpoint.send("plan", {**plan_to_wire(remaining), "issued_s": self.clock.now()}, v.addr,
                           key=f"plan:{vehicle}")

    def _on_telemetry(self, message: dict, addr: Address) -> None:
        vehicle = message["vehicle"]
        v = self.vehicles.get(vehicle)
        if v is None:
            return
        if message["boot"] == v.boot and message["tseq"] <= v.tseq:
            return  # overtaken by a newer sample
        if message["boot"] != v.boot or v.addr != addr:
            v.addr, v.boot = addr, message["boot"]
            if self._journal is not None:
                self._record("agent", vehicle=vehicle, addr=list(addr), boot=message["boot"])
        v.tseq, v.last = message["tseq"], message
        truth = message.get("truth") or [message["x"], message["y"]]
        if not v.trail or message["t"] - v.trail[-1][0] >= TRAIL_PERIOD_S:
            v.trail.append((message["t"], truth[0], truth[1], message["energy_j"]))
        self._telemetry_log.write(json.dumps({"t": message["t"], "vehicle": vehicle, "x": truth[0], "y": truth[1],
                                              "x_est": message["x"], "y_est": message["y"],
                                              "energy_j": message["energy_j"], "ins_id": message["ins_id"] or 0,
                                              "completed": message["completed"],
                                              "airborne": int(bool(message["airborne"]))}) + "\n")
        if not self.passive:
            self.replanner.observe(Telemetry(vehicle, message["t"], message["x"], message["y"], message["energy_j"],
                                             message["ins_id"], message["completed"], message["airborne"]))

    def _on_completion(self, message: dict) -> None:
        vehicle, ins_id = message["vehicle"], message["ins_id"]
        if ins_id in self.ledger.reported[vehicle]:
            return  # a retransmission (or a restarted agent re-reporting what it did)
        body = {k: message.get(k) for k in ("vehicle", "ins_id", "type", "aoi_id", "version", "start_s", "ready_s",
                                            "end_s", "status", "energy_j", "waited_s", "error")}
        due = self._due(vehicle, ins_id)
        served = self._record("completion", **body)
        for node in served:
            if node not in self.ledger.served_records:
                self._record("served", node=node, time_s=self.ledger.served[node][0], vehicle=vehicle)
        status, kind = message["status"], message["type"]
        if status == "failed":
            self._on_failure(message)
            return
        if status != "done":
            return
        if kind == MOVE and due is not None:
            self._check_late(vehicle, ins_id, message["end_s"] - due)
        if vehicle == "uav" and kind == TAKEOFF:
            self._past_hold(ins_id)
        if vehicle == "uav" and kind == LAND:
            self._at_rendezvous(ins_id, message["aoi_id"])
        if vehicle == "ugv" and kind == RECOVER:
            self._after_recovery(message["aoi_id"])

    def _due(self, vehicle: str, ins_id: int) -> float | None:
        for a in self.ledger.remaining(vehicle):
            if a.ins_id == ins_id:
                return a.end_time_s
        return None

    def _on_failure(self, message: dict) -> None:
        vehicle = message["vehicle"]
        self._log("action_failed", vehicle, message["ins_id"], error=message.get("error"))
        if vehicle == "uav" and "lost" in (message.get("error") or ""):
            self._log("uav_lost", "uav", message["ins_id"])
            self._end("failed", None)

    def _on_replan_request(self, message: dict) -> None:
        vehicle = message["vehicle"]
        if message["ins_id"] is None and self.ledger.remaining(vehicle):
            self._send_plan(vehicle)  # it asked before the plan the manager has for it arrived
            return
        answer = self._fire(Trigger("manual", self.clock.now(), message["vehicle"], message["ins_id"]),
                            detail=message["detail"])
        if answer is None or not answer.changed:
            self._log("replan_unanswered", message["vehicle"], message["ins_id"], detail=message["detail"])
            self._end("failed", None)

    def _on_insert(self, message: dict) -> None:
        try:
            added = [Node(str(n["id"]), "aoi", float(n["x"]), float(n["y"])) for n in message["add"]]
            self.ledger.live_base().with_targets(added, [str(r) for r in message["remove"]])
        except (KeyError, TypeError, ValueError) as exc:
            self._log("insert_refused", None, None, reason=str(exc))
            return
        self._change_targets(added, [str(r) for r in message["remove"]], event_index=None)

    # ================================================================== the mission's course
    async def _tick(self) -> None:
        now = self.clock.now()
        for k, event in enumerate(self.events):
            if k not in self._applied_events and event.time_s <= now:
                self._change_targets(event.added, event.removed, event_index=k)
        self._check_missed(now)
        if not self.solving:
            if self._resolve_due() and self.ledger.pending() and self._docked_idle():
                self._start_resolve()
            else:
                self._check_end(now)

    def _change_targets(self, added, removed, *, event_index: int | None) -> None:
        added_ids = [n.id for n in added]
        if event_index is not None:
            self._applied_events.add(event_index)
        try:
            self._record("targets", time_s=self.clock.now(), added=[{"id": n.id, "x": n.x, "y": n.y} for n in added],
                         removed=list(removed), event_index=event_index)
        except InstanceError as exc:
            self._log("insert_refused", None, None, reason=str(exc))
            return
        self._log("targets", None, None, added=added_ids, removed=[r for r in removed if r not in self.ledger.served])
        answer = self._fire(Trigger("inserted", self.clock.now()))
        if answer is not None and answer.changed:
            return
        if self._resolve_at_once():
            self._hold()
        else:
            self._cut_after_next_landing()

    def _at_rendezvous(self, ins_id: int, node: str | None) -> None:
        answer = self._fire(Trigger("landed", self.clock.now(), "uav", ins_id))
        if answer is not None and answer.changed:
            return
        if self.ledger.pending() and self._resolve_due():
            self._start_resolve()
        elif self._holding_uav():
            self._continue_intended()

    def _after_recovery(self, node: str | None) -> None:
        if self.ledger.pending() and self._resolve_due() and node is not None and \
                self.ledger.instance.node(node).kind == "rnp":
            self._start_resolve()

    def _resolve_due(self) -> bool:
        return self.ledger.targets_changed or self.config.resolve == "rendezvous"

    def _docked_idle(self) -> bool:
        """The UAV sits on the UGV at an RNP with nothing to do (its plan is done)."""
        if self.ledger.remaining("uav") or self.ledger.grounded_id is not None or self.ledger.open_sortie is not None:
            return False
        return self._uav_node() is not None

    def _uav_node(self) -> str | None:
        """The RNP where the docked UAV is (the UAV's last landing), or None."""
        for a in reversed(self.ledger.executed["uav"]):
            if a.kind == LAND:
                return a.node
            if a.kind in (TAKEOFF, EMERGENCY_LAND):
                return None
        state = self.ledger.state
        return state.uav.node if isinstance(state.uav, Docked) else None

    def _resolve_at_once(self) -> bool:
        """Docked before a take-off that cannot start for a while: hold it and re-solve now."""
        if self.ledger.open_sortie is not None or self._uav_node() is None:
            return False
        uav = self.vehicles["uav"].last
        if uav is not None and uav.get("phase") == "locked":
            return False
        return self.ledger.recharge_end - self.clock.now() > RESOLVE_AT_ONCE_MARGIN_S

    # ------------------------------------------------------------------ dispatch
    def _dispatch(self, uav: ActionPlan, ugv: ActionPlan, *, source: str, initial: bool = False,
                  cut: int | None = None) -> None:
        """Journal and send a new plan version (``cut``: the agents get it only up to that landing's id)."""
        version = 0 if initial else self.ledger.version + 1
        uav, ugv = uav.with_actions(uav.actions, version=version), ugv.with_actions(ugv.actions, version=version)
        if cut is None and self.config.resolve == "rendezvous":
            cut = _first_landing(uav)
        self._record("plan", **plan_record(uav, ugv, source=source, time_s=self.clock.now()), cut=cut)
        for vehicle in ("uav", "ugv"):
            self._send_plan(vehicle)

    def _intended(self) -> tuple[ActionPlan, ActionPlan]:
        """The plans as last decided (before any cut), the actions not completed yet."""
        return tuple(self.ledger.intended[v].with_actions(self.ledger.remaining(v, intended=True))
                     for v in ("uav", "ugv"))

    def _hold(self) -> None:
        """Both vehicles stop taking new actions (a re-solve is about to replace the plans)."""
        uav, ugv = self._intended()
        takeoff = next((a.ins_id for a in uav if a.kind == TAKEOFF), None)
        cut = 0 if takeoff is None else takeoff - 1
        self._dispatch(uav, ugv, source="hold", cut=cut)

    def _cut_after_next_landing(self) -> None:
        uav, ugv = self._intended()
        cut = _first_landing(uav)
        if cut is not None and self.ledger.cut != cut:
            self._dispatch(uav, ugv, source="cut", cut=cut)

    def _holding_uav(self) -> bool:
        """True when the dispatched UAV plan is cut short of the intended one."""
        uav, _ = self._intended()
        return any(a.ins_id > (self.ledger.cut if self.ledger.cut is not None else math.inf) for a in uav)

    def _continue_intended(self) -> None:
        """No re-solve after all: dispatch the intended plans on to the next landing after this one."""
        uav, ugv = self._intended()
        self._dispatch(uav, ugv, source="continue")

    def _past_hold(self, takeoff_id: int) -> None:
        """The UAV took off past a hold (the hold came too late): let the sortie run to its landing."""
        cut = self.ledger.cut
        if cut is not None and takeoff_id > cut:
            self._cut_after_next_landing()

    # ------------------------------------------------------------------ re-solve
    def _start_resolve(self) -> None:
        """Re-solve in the background (the manager keeps listening meanwhile); one at a time."""
        if not self.solving:
            self.solving = True
            self._resolve_task = asyncio.get_running_loop().create_task(self._resolve())

    async def _resolve(self) -> None:
        """Re-solve the pending targets from the docked UAV after its recharge; dispatch the plans."""
        try:
            while True:
                targets_seen = len(self.ledger.inserted) + len(self.ledger.withdrawn)
                node = self._uav_node()
                if node is None:
                    return
                start = max(self.clock.now(), self.ledger.recharge_end)
                pending = self.ledger.pending()
                try:
                    instance = self._resolve_instance(node, start)
                    result = await asyncio.to_thread(solve, instance, self.config.solver, seed=self.config.seed,
                                                     stop=self.config.stop, **self.config.params)
                except InstanceError as exc:
                    self._log("resolve_failed", "uav", None, solver=self.config.solver, reason=str(exc),
                              pending=pending)
                    self._after_failed_resolve()
                    return
                if len(self.ledger.inserted) + len(self.ledger.withdrawn) != targets_seen:
                    continue  # targets changed while it solved: solve again with them
                if not result.feasible:
                    self._log("resolve_failed", "uav", None, solver=result.solver, reason=result.status.value,
                              pending=pending)
                    self._after_failed_resolve()
                    return
                plans = plan_actions(instance, result.plan, start_time_s=start, first_ins_id=self.ledger.max_id + 1)
                self._dispatch(plans.uav, plans.ugv, source=f"solver {result.solver}")
                self._log("resolve", "uav", None, solver=result.solver, objective_s=result.objective_s,
                          sorties=len(result.plan), version=self.ledger.version, start_s=start, pending=pending)
                return
        finally:
            self.solving = False

    def _resolve_instance(self, node: str, start: float):
        """The planning instance of the rest of the mission: docked at ``node``, full after the recharge."""
        inst = self.ledger.instance
        state = self.ledger.live_base().replace(uav=Docked(node, inst.uav.battery_j), ugv=UGVState(node),
                                                clock_s=start)
        return state.resolve_instance(self.config.energy_share)

    def _after_failed_resolve(self) -> None:
        if self._holding_uav():
            self._continue_intended()
        else:
            self.ledger.targets_changed = False  # nothing more to try until targets change again

    # ------------------------------------------------------------------ triggers
    def _check_late(self, vehicle: str, ins_id: int, lateness: float) -> None:
        if self.triggers.is_late(vehicle, lateness) and ("late", vehicle, ins_id) not in self.ledger.fired:
            self._fire(Trigger("late", self.clock.now(), vehicle, ins_id, lateness))

    def _check_missed(self, now: float) -> None:
        for vehicle in ("uav", "ugv"):
            a = self.ledger.current(vehicle)
            last = self.vehicles[vehicle].last
            if a is None or last is None or last["ins_id"] != a.ins_id or last.get("phase") != "moving":
                continue
            if (self.triggers.watches(vehicle, a.kind) and self.triggers.is_missed(a.end_time_s, now)
                    and ("missed_waypoint", vehicle, a.ins_id) not in self.ledger.fired):
                self._fire(Trigger("missed_waypoint", now, vehicle, a.ins_id, now - a.end_time_s))

    def _fire(self, trigger: Trigger, **extra) -> Replan | None:
        """Log a trigger, let the replanner answer it, dispatch a changed answer."""
        info = trigger_info(self.replanner, trigger, **extra)
        if self.passive:
            self._log(trigger.kind, trigger.vehicle, trigger.ins_id, changed=False, **info)
            return None
        state = self.live_state()
        if state is None:
            self._log(trigger.kind, trigger.vehicle, trigger.ins_id, changed=False, skipped=True, **info)
            return None
        uav, ugv = self._intended()
        answer = self.replanner.replan(state, uav, ugv, trigger)
        info.update(answer_info(answer))
        if answer.changed:
            problem = self._check_answer(answer)
            if problem is not None:
                info.update(changed=False, refused=problem)
                answer = replace(answer, changed=False)
            else:
                self._dispatch(answer.uav, answer.ugv, source=f"replanner {self.replanner.name}")
                info["version"] = self.ledger.version
        self._log(trigger.kind, trigger.vehicle, trigger.ins_id, **info)
        return answer

    def _check_answer(self, answer: Replan) -> str | None:
        """Why a replanner's answer cannot be adopted (ids reused for other actions), or None."""
        known = self.ledger.actions
        for plan in (answer.uav, answer.ugv):
            for a in plan:
                old = known.get((plan.agent, a.ins_id))
                if old is not None and (old[0].kind, old[0].node) != (a.kind, a.node):
                    return f"ins_id {a.ins_id} is a {old[0].kind} at {old[0].node}, not a {a.kind} at {a.node}"
                if old is None and a.ins_id <= self.ledger.max_id:
                    return (f"new action with ins_id {a.ins_id}, already used (the next free one is "
                            f"{self.ledger.max_id + 1})")
        return None

    # ------------------------------------------------------------------ the end
    def _check_end(self, now: float) -> None:
        led = self.ledger
        if now >= self.config.mission_timeout_s:
            self._log("timeout", None, None, mission_timeout_s=self.config.mission_timeout_s)
            self._end("pending", None)
            return
        uav_plan, ugv_plan = self._intended()
        if uav_plan.actions or ugv_plan.actions or led.grounded_id is not None or self._uav_node() is None:
            return
        if now < led.recharge_end:
            return
        if led.pending():
            if self._resolve_due():
                return  # the tick re-solves
            self._end("pending", None)
            return
        last = max([r.end_s for r in led.records if r.status == "done"], default=led.state.clock_s)
        self._end("completed", max(last, led.recharge_end))

    def _end(self, outcome: str, mission_time_s: float | None) -> None:
        if self.ledger.outcome is None:
            self._record("end", outcome=outcome, mission_time_s=mission_time_s, time_s=self.clock.now(),
                         link=asdict(self.endpoint.stats))

    # ================================================================== views
    def live_state(self) -> LiveState | None:
        """The mission now as telemetry shows it (``None`` when the UAV has no live-state form)."""
        led = self.ledger
        uav, ugv = self.vehicles["uav"].last, self.vehicles["ugv"].last
        if uav is None or ugv is None:
            return None
        inst = led.instance
        now = self.clock.now()
        ugv_cur, uav_cur = led.current("ugv"), led.current("uav")
        ugv_state = ugv_place(inst, ugv["x"], ugv["y"], ugv_cur.ins_id if ugv_cur is not None else None)
        energy = min(inst.uav.battery_j, max(0.0, uav["energy_j"] if uav["energy_j"] is not None
                                             else inst.uav.battery_j))
        # A landing's completion can come before the telemetry that shows the UAV down: the
        # ledger's closed sortie is the later word (a replanner asked at that landing needs it docked).
        if uav["airborne"] and led.open_sortie is not None:
            elapsed = now - led.open_sortie.takeoff_s
            uav_state = Airborne(uav["x"], uav["y"], energy, max(0.0, elapsed),
                                 uav_cur.ins_id if uav_cur is not None else None)
        elif led.grounded_id is not None:
            uav_state = Grounded(uav["x"], uav["y"], energy, led.grounded_id)
        else:
            node = self._uav_node()
            if node is None or not (ugv_state.at_node and ugv_state.node == node):
                return None
            uav_state = Docked(node, energy)
        served = frozenset(n for n in led.served if n in inst.index)
        return LiveState(inst, uav_state, ugv_state, clock_s=now, served=served, next_ins_id=led.max_id + 1)

    def snapshot(self) -> dict:
        """The live view's state: the clock, both vehicles, targets, sorties, plans, events.

        Built a few times a second while the mission runs, so it is kept cheap: the trails are
        thinned to at most :data:`TRAIL_SHOWN` points, and only the latest 50 events go.
        """
        led = self.ledger
        vehicles = {}
        for vehicle in ("uav", "ugv"):
            last = self.vehicles[vehicle].last
            vehicles[vehicle] = None if last is None else {
                k: last.get(k) for k in ("t", "x", "y", "energy_j", "ins_id", "completed", "ready", "airborne",
                                         "phase", "version", "truth")}
        uav = led.instance.uav
        return {
            "mission": self.name, "t": self.clock.now(), "scale": self.clock.scale, "outcome": led.outcome,
            "mission_time_s": led.mission_time_s, "version": led.version,
            "served": list(led.served), "pending": led.pending(), "inserted": list(led.inserted),
            "withdrawn": list(led.withdrawn), "vehicles": vehicles,
            "battery_j": uav.battery_j, "usable_j": uav.battery_j * uav.safety_factor,
            "sortie": len(led.sorties) + (1 if led.open_sortie is not None else 0),
            "airborne_sortie": led.open_sortie is not None,
            "replans": sum(1 for e in led.events if e.info.get("changed")),
            "resolves": sum(1 for e in led.events if e.kind == "resolve"),
            "sorties": json_ready([asdict(s) for s in led.sorties]),
            "plans": {v: [{"ins_id": a.ins_id, "type": a.kind, "aoi_id": a.node, "end_time": a.end_time_s,
                           "x": a.x, "y": a.y} for a in led.remaining(v)] for v in ("uav", "ugv")},
            "actions": [{"vehicle": r.vehicle, "ins_id": r.ins_id, "type": r.kind, "aoi_id": r.node,
                         "start_s": r.start_s, "end_s": r.end_s, "status": r.status, "version": r.version}
                        for r in led.records],
            "events": json_ready([e.to_dict() for e in led.events[-50:]]),
            "nodes": [{"id": n.id, "type": n.kind, "x": n.x, "y": n.y} for n in led.instance.nodes],
            "trails": {v: _thinned(self.vehicles[v].trail) for v in ("uav", "ugv")},
        }

    def result(self) -> SimResult:
        """The mission as executed, as :func:`coroute.sim.simulate` reports one."""
        led = self.ledger
        trace = self._trace()
        world = self.config.world or {}
        disturbance = Disturbance(**world["disturbance"]) if world.get("disturbance") else Disturbance()
        first = led.first_plans.get("uav")
        planned = None if first is None else planned_mission_time(led.instance, first, led.state.uav.energy_j)
        served = tuple(n for n, _ in sorted(led.served.items(), key=lambda kv: kv[1][0]) if n in led.instance.index)
        name = led.instance.name
        # in execution order, which is id order (reports may have come in out of it)
        executed = ActionPlans(*(ActionPlan(v, tuple(sorted(led.executed[v], key=lambda a: a.ins_id)), name,
                                            max(led.version, 0)) for v in ("uav", "ugv")))
        outcome = led.outcome or "pending"
        return SimResult(
            mission=name, outcome=outcome, mission_time_s=led.mission_time_s if outcome == "completed" else None,
            planned_mission_time_s=planned, served=served, pending=tuple(led.pending()),
            inserted=tuple(led.inserted), withdrawn=tuple(led.withdrawn), sorties=tuple(led.sorties),
            actions=tuple(sorted(led.records, key=lambda r: (r.start_s, r.vehicle != "uav", r.ins_id))),
            events=tuple(led.events), trace=trace, executed=executed, final_instance=led.instance,
            seed=self.config.seed, disturbance=disturbance, replanner=self.replanner.name,
            resolver=self.config.solver if (self.config.resolve == "rendezvous" or led.inserted) else None)

    def _trace(self) -> Trace:
        rows = []
        if self.telemetry_path.exists():
            with open(self.telemetry_path, encoding="utf-8") as f:
                for line in f:
                    try:
                        rows.append(json.loads(line))
                    except ValueError:
                        continue  # a line torn by a crash
        rows.sort(key=lambda r: (r["t"], r["vehicle"] != "uav"))
        cols = {}
        for c in TRACE_COLUMNS:
            values = [r.get(c if c != "time_s" else "t") for r in rows]
            if c == "vehicle":
                cols[c] = np.array(values, dtype=str) if values else np.array([], dtype=str)
            elif c in ("ins_id", "completed", "airborne"):
                cols[c] = np.array([int(v or 0) for v in values], dtype=np.int64)
            else:
                cols[c] = np.array([math.nan if v is None else float(v) for v in values], dtype=float)
        return Trace(cols)


def _thinned(trail) -> list[list]:
    """At most TRAIL_SHOWN points of a trail, evenly spread, the latest always in."""
    points = list(trail)
    step = max(1, math.ceil(len(points) / TRAIL_SHOWN))
    shown = points[::-1][::step][::-1]
    return [[t, x, y, e] for t, x, y, e in shown]


def _first_landing(plan: ActionPlan) -> int | None:
    """The ``ins_id`` of the first landing (on the UGV or an emergency one) in ``plan``."""
    return next((a.ins_id for a in plan if a.kind in (LAND, EMERGENCY_LAND)), None)

