"""Replanners behind one protocol: what execution does when it deviates from the plan.

See :mod:`coroute.replan.protocol`. The paper's Rendezvous-Aware Replanner (:class:`RARP`,
Algorithm 1 as the pure function :func:`rarp`) and the :class:`Proactive` replanner, which
learns the disturbance from telemetry, are registered under ``coroute.replanners`` (``rarp``,
``proactive``); ``docs/replan.md`` describes them and the replanner study
(:mod:`coroute.replan.study`, ``coroute study rarp``).
"""

from .proactive import Proactive
from .protocol import (
    ENTRY_POINT_GROUP,
    TRIGGER_KINDS,
    NoReplanner,
    Replan,
    Replanner,
    Trigger,
    UnknownReplannerError,
    available_replanners,
    get_replanner,
)
from .rarp import RARP, Decision, rarp
from .sortie import LiveSortie, PlanStateError, live_sortie

__all__ = [
    "ENTRY_POINT_GROUP", "TRIGGER_KINDS", "Decision", "LiveSortie", "NoReplanner", "PlanStateError", "Proactive",
    "RARP", "Replan", "Replanner", "Trigger", "UnknownReplannerError", "available_replanners", "get_replanner",
    "live_sortie", "rarp",
]
