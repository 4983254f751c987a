"""Stochastic execution of action plans: the disturbed world, the vehicle models, the mission loop.

- :func:`simulate` runs both action plans of a mission forward in simulated time under a
  :class:`Disturbance` (seeded), calls a replanner at each deviation trigger, re-solves at
  rendezvous when asked, feeds in inserted AOIs, and returns a :class:`SimResult`.
- :class:`UAVModel` and :class:`UGVModel` are the vehicle models on their own (state, one
  activity at a time, ``advance``/``step``), for executors that drive them in real time.

See ``docs/execution.md``.
"""

from ..target_events import TargetEvent
from .disturbance import PRESETS, Disturbance, parse_disturbance, read_disturbance, resolve_disturbance
from .engine import Resolve, SimulationError, simulate
from .result import OUTCOMES, ActionRecord, MissionEvent, SimResult, SortieRecord, Trace
from .triggers import TriggerRules
from .vehicles import Track, UAVModel, UGVModel
from .world import World

__all__ = [
    "OUTCOMES", "PRESETS", "ActionRecord", "Disturbance", "MissionEvent", "Resolve", "SimResult",
    "SimulationError", "SortieRecord", "TargetEvent", "Trace", "Track", "TriggerRules", "UAVModel", "UGVModel",
    "World", "parse_disturbance", "read_disturbance", "resolve_disturbance", "simulate",
]
