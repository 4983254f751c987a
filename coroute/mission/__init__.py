"""The mission manager and the vehicle agents (the paper's communication stack).

- :class:`Manager` (:mod:`coroute.mission.manager`): plans, dispatches both action plans, keeps
  the mission state from telemetry and completions, detects deviations, replans, takes inserted
  AOIs, journals everything (:mod:`coroute.mission.journal`) and resumes from its journal;
- :class:`Agent` (:mod:`coroute.mission.agent`): one per vehicle, executes its plan through an
  :class:`Executor` (:mod:`coroute.mission.executor`) in step with the other vehicle;
- :class:`SimExecutor`: the disturbed vehicle models of :mod:`coroute.sim` on the mission clock;
- the protocol (:mod:`coroute.mission.protocol`), the UDP endpoints with their faults
  (:mod:`coroute.mission.transport`), the clock (:mod:`coroute.mission.clock`), the live web view
  (:mod:`coroute.mission.web`), a whole mission in one process (:func:`run_mission`) or as
  processes (:class:`MissionProcesses`).

See ``docs/mission.md``. The heavier parts are imported when first used, so that executors
importing :mod:`coroute.mission.executor` pull in nothing else.
"""

from importlib import import_module

from .executor import ExecutionError, Executor

_LAZY = {
    "Agent": "agent", "Endpoint": "transport", "Faults": "transport", "LiveView": "web", "Manager": "manager",
    "ManagerConfig": "manager", "ManagerError": "manager", "MissionClock": "clock", "MissionProcesses": "processes",
    "SimExecutor": "sim_executor", "run_mission": "runner",
}

__all__ = ["ExecutionError", "Executor", *sorted(_LAZY)]


def __getattr__(name: str):
    if name in _LAZY:
        return getattr(import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
