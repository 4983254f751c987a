"""Replanners: what execution does when it deviates from the plan.

They implement the protocol of :mod:`coroute.replanner` (``Trigger``, ``Replan``,
``get_replanner``). The paper's Rendezvous-Aware Replanner (:class:`RARP`, Algorithm 1 as the
pure function :func:`rarp`) and the :class:`Proactive` replanner, which learns the disturbance
from telemetry, are registered under ``coroute.replanners`` (``rarp``, ``proactive``);
``docs/replan.md`` describes them and the replanner study (:mod:`coroute.replan.study`,
``coroute study rarp``), which runs them on the simulator.
"""

from .compose import Decision
from .proactive import Proactive
from .rarp import RARP, rarp
from .sortie import LiveSortie, PlanStateError, live_sortie

__all__ = ["Decision", "LiveSortie", "PlanStateError", "Proactive", "RARP", "live_sortie", "rarp"]
