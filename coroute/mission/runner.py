"""A whole networked mission in one process: the manager and two simulated agents on loopback.

:func:`run_mission` is what ``coroute mission run`` does: it starts a :class:`Manager` and one
:class:`Agent` per vehicle, each with its own UDP socket on the loopback interface, the agents
driving :class:`~coroute.mission.sim_executor.SimExecutor` s in a shared disturbed world, all on
one mission clock; it returns when the manager has ended the mission. The processes of a field
deployment run the same classes apart (``coroute mission manager``, ``coroute mission agent``).
"""

from __future__ import annotations

import asyncio
import contextlib
from collections.abc import Callable, Sequence
from pathlib import Path

from ..live import LiveState
from ..sim.disturbance import Disturbance
from ..sim.result import SimResult
from ..sim.world import World
from ..target_events import TargetEvent
from .agent import Agent, ExecutorFactory
from .clock import MissionClock
from .manager import Manager, ManagerConfig
from .sim_executor import SimExecutor
from .transport import Faults

#: Agents finish at most this many wall seconds after the manager ended the mission.
AGENT_GRACE_S = 5.0


def world_config(disturbance: Disturbance, seed: int) -> dict:
    """The simulated world's settings as the ``mission`` message carries them to ``sim`` executors."""
    return {"disturbance": disturbance.to_dict(), "seed": int(seed)}


def simulated(vehicle: str, *, snapshot: str | Path | None = None) -> ExecutorFactory:
    """An executor factory for ``vehicle``: a :class:`SimExecutor` in the world the manager names."""

    def make(start: LiveState, clock: MissionClock, world: dict | None) -> SimExecutor:
        world = world or {}
        d = Disturbance(**world["disturbance"]) if world.get("disturbance") else Disturbance()
        return SimExecutor(vehicle, start, World(d, int(world.get("seed", 0))), clock, snapshot=snapshot)

    return make


async def run_mission(state: LiveState, config: ManagerConfig, out: str | Path, *, name: str | None = None,
                      events: Sequence[TargetEvent] = (), faults: Faults | None = None,
                      on_update: Callable[[dict], None] | None = None, on_manager=None) -> SimResult:
    """Run a mission with the manager and two simulated agents in this process (see the module docstring).

    ``on_manager`` is called with the manager once its socket is open (to serve the web view).
    """
    manager = Manager(state, config, out, name=name, events=events, faults=faults, on_update=on_update)
    manager_task = await manager.start()
    if on_manager is not None:
        on_manager(manager)
    agents = [Agent(v, simulated(v), manager=(manager.host, manager.port), faults=faults, retry_s=0.5,
                    connect_timeout_s=config.connect_timeout_s, mission_timeout_s=config.mission_timeout_s + 60.0)
              for v in ("uav", "ugv")]
    agent_tasks = [asyncio.create_task(a.run()) for a in agents]
    try:
        done, _ = await asyncio.wait({manager_task, *agent_tasks}, return_when=asyncio.FIRST_EXCEPTION)
        for task in done:
            if task.exception() is not None:
                raise task.exception()
        result = await manager_task
        await asyncio.wait(agent_tasks, timeout=AGENT_GRACE_S)
        return result
    finally:
        for task in (manager_task, *agent_tasks):
            if not task.done():
                task.cancel()
        for task in (manager_task, *agent_tasks):
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await task
