"""The simulated executor: a vehicle agent drives the disturbed vehicle models of coroute.sim in real time.

:class:`SimExecutor` is an :class:`~coroute.mission.executor.Executor` whose vehicle is a
:class:`~coroute.sim.UAVModel` or :class:`~coroute.sim.UGVModel` in a
:class:`~coroute.sim.World` (the disturbance processes, seeded): the same models, the same
disturbance draws and the same primitives' semantics as :func:`coroute.sim.simulate`, run on
the shared mission clock (scaled real time). Each ``execute`` starts the model's activity, sleeps
until it ends on the mission clock and commits the motion up to that instant exactly. An action
the agent issues straight after the last one (``chained=True``) starts where the vehicle's time
stands, so that the agent's own latency, which a time scale of 50 would turn into seconds, is
not vehicle time; one issued after the agent waited for something (a flag of the other vehicle,
a plan) starts now, the vehicle having idled meanwhile (a UAV in the air hovers at cruise power,
as the simulator's does).

What it adds to the protocol (optional methods the agent uses when an executor has them):

- ``wait_for_partner(ready)``: over the rendezvous, wait for the UGV at the waiting power
  ``P_wait`` until the event ``ready`` is set (without it an agent lets the vehicle hold, which
  for a simulated UAV is hovering at ``P``);
- ``true_position()``: where the vehicle really is (telemetry carries the GPS estimate).

``telemetry()`` reports the vehicle's latest state: while an activity runs, its state now;
otherwise the state at the instant the last activity ended (so an agent that reads it right
after ``execute`` gets the exact completion time, not the time it woke up).

A simulated vehicle outlives its agent, as a real one does: with ``snapshot`` the executor
writes its state (time, position, battery, mode, place on the road) to a file as it goes, and
an executor started on the same file for the same mission (epoch) goes on from there; the
vehicle held still (a UAV in the air hovering) while no agent drove it.
"""

from __future__ import annotations

import asyncio
import json
import math
import os
from pathlib import Path

from ..actions import ALLOW_LAND, ALLOW_TAKEOFF, EMERGENCY_LAND, LAND, MOVE, RECOVER, TAKEOFF, Action
from ..live import Docked, LiveState, Telemetry, UGVState
from ..sim.vehicles import MODES, UAVModel, UGVModel
from ..sim.world import World
from .clock import MissionClock
from .executor import ActionProgress, ExecutionError
from .roads import ugv_place

#: Snapshots are written at most this often (mission seconds, and never more than 20 times a wall
#: second), and at every action's end.
SNAPSHOT_PERIOD_S = 0.2
SNAPSHOT_MIN_WALL_S = 0.05


class SimExecutor:
    """A simulated vehicle behind the Executor protocol (see the module docstring).

    Parameters
    ----------
    vehicle
        ``"uav"`` or ``"ugv"``.
    start
        The mission as it starts (the live state: where each vehicle is, the UAV's battery).
    world
        The disturbance processes (``World(disturbance, seed)``: the same seed as
        ``coroute simulate`` gives the same draws).
    clock
        The shared mission clock.
    snapshot
        A file where the vehicle's state is kept (see the module docstring), or ``None``.
    """

    def __init__(self, vehicle: str, start: LiveState, world: World, clock: MissionClock, *,
                 snapshot: str | os.PathLike | None = None):
        if vehicle not in ("uav", "ugv"):
            raise ValueError(f"vehicle must be 'uav' or 'ugv' (got {vehicle!r})")
        if not isinstance(start.uav, Docked):
            raise ExecutionError(f"the simulated vehicles start with the UAV docked (it is {start.uav.state})")
        self.vehicle = vehicle
        self.start_state = start
        self.instance = start.instance
        self.world = world
        self.clock = clock
        self.snapshot = Path(snapshot) if snapshot is not None else None
        self.progress = ActionProgress()
        self.model: UAVModel | UGVModel | None = None
        self.restored = False
        self._over: tuple[float, float] | None = None  # the point the UAV last arrived over (and held)
        self._snapshot_s = -math.inf

    # ================================================================== protocol
    async def start(self) -> None:
        """Create the vehicle model at the mission's start (or restore it from its snapshot).

        Before the clock reaches the start the vehicle stands ready: a first action that needs no
        motion (the UGV's permission at the depot) is done at once, at the start's instant.
        """
        saved = self._load()
        if saved is not None:
            self._restore(saved)
            return
        t0 = self.start_state.clock_s
        inst, s = self.instance, self.start_state
        if self.vehicle == "uav":
            x, y = s.ugv_position()
            self.model = UAVModel(inst.uav, self.world, x=x, y=y, energy_j=s.uav.energy_j, time_s=t0, mode="docked")
        else:
            self.model = UGVModel(inst, self.world, at=UGVState(s.ugv.node, s.ugv.toward, s.ugv.offset_m), time_s=t0)
        self._save(force=True)

    async def execute(self, action: Action, *, chained: bool = False) -> None:
        """Perform one primitive on the model (see :mod:`coroute.mission.executor`).

        ``chained``: the agent went straight on from the last action, so this one starts where the
        vehicle's time stands (the agent's own latency is not vehicle time); otherwise it starts now.
        """
        with self.progress.track(action):
            if not chained:
                self._catch_up()
            try:
                if self.vehicle == "uav":
                    await self._uav(action)
                else:
                    await self._ugv(action)
            except asyncio.CancelledError:
                self._hold()
                raise
            finally:
                self._save(force=True)

    async def recharge(self, seconds: float, *, chained: bool = False) -> None:
        """Docked (or aboard after a recovery): refill the battery over ``seconds`` (``chained``: from
        the end of the landing, else from now)."""
        if not chained:
            self._catch_up()
        m = self._uav_model()
        if m.grounded:
            m.board(m.x, m.y)  # the UGV took it aboard where it landed
        if m.airborne:
            raise ExecutionError("the UAV is in the air; it cannot recharge")
        m.recharge(float(seconds))
        await self._to_the_end()

    async def recover(self, action: Action, *, chained: bool = False) -> None:
        """UGV, ``recover_UAV`` after the UAV's touchdown: stand still for the world's ``recovery_s``
        while the UAV is taken aboard (``chained``: from where the UGV's time stands, else from now)."""
        if self.vehicle != "ugv" or action.kind != RECOVER:
            raise ExecutionError(f"only the UGV recovers the UAV (got {action.kind} on the {self.vehicle.upper()})")
        if not chained:
            self._catch_up()
        m = self.model
        m.stop(until=m.time_s + self.world.disturbance.recovery_s)
        await self._to_the_end()

    async def wait_for_partner(self, ready: asyncio.Event) -> None:
        """Over the rendezvous: wait for the UGV at ``P_wait`` from the arrival until ``ready`` is set."""
        m = self._uav_model()
        m.wait()
        try:
            await ready.wait()
        finally:
            self._hold()

    def telemetry(self) -> Telemetry:
        t, x, y, energy = self._now_state()
        airborne = None
        if self.vehicle == "uav":
            airborne = self.model.airborne
            ex, ey = self.world.gps_error_at([t])[0]
            x, y = x + float(ex), y + float(ey)
        else:
            energy = None
        self._save(state=(t, x, y, energy))
        return Telemetry(self.vehicle, t, x, y, energy, self.progress.current, self.progress.completed, airborne)

    def true_position(self) -> tuple[float, float]:
        """Where the vehicle is (without the GPS error)."""
        _, x, y, _ = self._now_state()
        return x, y

    async def close(self) -> None:
        self._save(force=True)

    # ================================================================== primitives
    async def _uav(self, a: Action) -> None:
        m = self._uav_model()
        if a.kind == TAKEOFF:
            self._require(m.docked, a, "docked on the UGV")
            m.take_off()
            await self._finish()
            self._over = None
        elif a.kind == MOVE:
            self._require(m.airborne, a, "in the air")
            await self._fly(a)
        elif a.kind == LAND:
            self._require(m.airborne, a, "in the air")
            if self._over != (a.x, a.y):
                await self._fly(a)
            m.descend()
            await self._finish()
            m.touch_down(a.x, a.y, on_ugv=True)
            self._over = None
        elif a.kind == EMERGENCY_LAND:
            self._require(m.airborne, a, "in the air")
            if a.node is not None and self._over != (a.x, a.y) and math.hypot(a.x - m.x, a.y - m.y) > 0:
                await self._fly(a)
            m.descend()
            await self._finish()
            m.touch_down(m.x, m.y, on_ugv=False)
            self._over = None
        else:
            raise ExecutionError(f"{a.kind} (ins_id {a.ins_id}) is not a UAV primitive")

    async def _fly(self, a: Action) -> None:
        self.model.fly_to(a.x, a.y)
        await self._finish()
        self._over = (a.x, a.y)

    async def _ugv(self, a: Action) -> None:
        m: UGVModel = self.model
        if a.kind == MOVE:
            m.drive_to(a.node)
            await self._finish()
        elif a.kind in (ALLOW_TAKEOFF, ALLOW_LAND, RECOVER):
            if not (m.place.at_node and m.place.node == a.node):
                m.drive_to(a.node)
                await self._finish()
            m.stop()  # stationary at the node: ready
        else:
            raise ExecutionError(f"{a.kind} (ins_id {a.ins_id}) is not a UGV primitive")

    def _require(self, ok: bool, a: Action, what: str) -> None:
        if not ok:
            raise ExecutionError(f"{a.kind} (ins_id {a.ins_id}, {a.node}) needs the UAV {what}; it is "
                                 f"{('lost' if self.model.lost else ('docked' if self.model.docked else 'grounded'))}")

    # ================================================================== time
    async def _finish(self) -> None:
        """Sleep until the model's activity ends (mission clock) and commit it to that instant."""
        m = self.model
        while True:
            end = m.finish_s
            if not math.isfinite(end):
                raise ExecutionError(f"the {self.vehicle.upper()}'s activity has no end")
            await self.clock.sleep_until(end)
            m.advance(max(end, m.time_s))
            if getattr(m, "lost", False):
                raise ExecutionError(f"the UAV's battery ran out at {m.time_s:.1f} s: the UAV is lost")
            if not m.busy:
                return

    async def _to_the_end(self) -> None:
        """:meth:`_finish` the activity just begun; a cancellation holds the vehicle where it is."""
        try:
            await self._finish()
        except asyncio.CancelledError:
            self._hold()
            raise
        finally:
            self._save(force=True)

    def _catch_up(self) -> None:
        """Bring the model to now: an open-ended hold ends now; otherwise it idled (a UAV in the air hovers)."""
        m = self.model
        now = max(m.time_s, self.clock.now())
        if m.activity is not None and not math.isfinite(m.activity.end_s):
            m.advance(now)
            m.cancel()
        elif now > m.time_s:
            m.advance(min(now, m.finish_s) if m.busy else now)
        if getattr(m, "lost", False):
            raise ExecutionError(f"the UAV's battery ran out at {m.time_s:.1f} s: the UAV is lost")

    def _hold(self) -> None:
        """A cancelled or ended wait: commit up to now and stop where the vehicle is."""
        m = self.model
        now = max(m.time_s, self.clock.now())
        m.advance(min(now, m.finish_s) if m.busy and math.isfinite(m.finish_s) else now)
        m.cancel()

    def _now_state(self) -> tuple[float, float, float, float]:
        """(t, x, y, energy) of the latest state, without committing anything."""
        m = self.model
        a = m.activity
        if a is None or not m.busy:
            return m.time_s, m.x, m.y, m.energy_j
        t = min(max(m.time_s, self.clock.now()), a.end_s)
        x, y = a.position(t)
        energy = m.energy_j - a.power_w * (t - m.time_s)
        if self.vehicle == "uav":
            energy = min(self.instance.uav.battery_j, max(0.0, energy))
        return t, x, y, energy

    def _uav_model(self) -> UAVModel:
        if self.vehicle != "uav":
            raise ExecutionError("only the UAV recharges or waits for a partner")
        return self.model

    # ================================================================== snapshots
    def _save(self, *, force: bool = False, state: tuple | None = None) -> None:
        if self.snapshot is None or self.model is None:
            return
        t, x, y, energy = state if state is not None else self._now_state()
        if not force and t - self._snapshot_s < max(SNAPSHOT_PERIOD_S, SNAPSHOT_MIN_WALL_S * self.clock.scale):
            return
        self._snapshot_s = t
        if self.vehicle == "uav":
            tx, ty = self.true_position()
            body = {"x": tx, "y": ty, "energy_j": energy, "mode": MODES[self.model.mode]}
        else:
            place = ugv_place(self.instance, x, y)
            body = {"place": [place.node, place.toward, place.offset_m]}
        doc = {"epoch": self.clock.epoch, "vehicle": self.vehicle, "t": t, **body}
        tmp = self.snapshot.with_name(f".{self.snapshot.name}.tmp")
        tmp.parent.mkdir(parents=True, exist_ok=True)
        tmp.write_text(json.dumps(doc), encoding="utf-8")
        os.replace(tmp, self.snapshot)  # atomic; durability across a killed process needs no fsync

    def _load(self) -> dict | None:
        if self.snapshot is None or not self.snapshot.exists():
            return None
        try:
            doc = json.loads(self.snapshot.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None
        if doc.get("epoch") != self.clock.epoch or doc.get("vehicle") != self.vehicle:
            return None  # another mission's vehicle
        return doc

    def _restore(self, doc: dict) -> None:
        inst, t = self.instance, float(doc["t"])
        if self.vehicle == "uav":
            self.model = UAVModel(inst.uav, self.world, x=doc["x"], y=doc["y"], energy_j=doc["energy_j"], time_s=t,
                                  mode=doc["mode"])
        else:
            node, toward, offset = doc["place"]
            self.model = UGVModel(inst, self.world, at=UGVState(node, toward, offset), time_s=t)
        self.restored = True
