"""What a simulated mission returns: sorties, executed actions, events, telemetry trace, accounts.

:class:`SimResult` is the simulator's answer (:func:`coroute.sim.simulate`); ``to_dict()`` is the
JSON that ``coroute simulate --json`` prints, and :func:`coroute.sim.output.write_outputs` writes
it with the trace and the executed action plans.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from ..actions import ActionPlans
from ..model import Instance
from .disturbance import Disturbance

#: How a mission ended.
OUTCOMES: tuple[str, ...] = (
    "completed",  # every target served, the UAV docked and recharged
    "pending",    # the plans ran out with targets unserved (listed in ``pending``)
    "failed",     # the UAV's battery ran out in the air: the UAV is lost
)


@dataclass(frozen=True)
class SortieRecord:
    """One executed sortie, take-off to touchdown.

    Parameters
    ----------
    index
        1-based, in execution order.
    start, end
        Take-off node, and the node of touchdown (``None`` after an emergency landing away
        from any node, or when the UAV was lost).
    takeoff_ins_id, landing_ins_id
        The take-off's and the landing's ``ins_id`` (``None`` when it never landed).
    takeoff_s, touchdown_s
        Mission clock when the UAV left the UGV and when it touched down (or was lost).
    planned_takeoff_s
        The take-off's ``end_time`` in the plan in force at take-off.
    planned_s
        Take-off to landing in the plan in force at take-off (``land.end_time -
        takeoff.end_time``).
    executed_s
        Take-off to touchdown as executed, hover waiting included.
    moving_s, waiting_s
        Executed time flying (cruise, holding over waypoints, climb, descent) and waiting for
        the UGV; ``executed_s = moving_s + waiting_s``.
    planned_energy_j
        ``P * fly + P_wait * wait`` of the planned sortie (its geometry at the nominal speed).
    energy_j
        Executed energy, ``P * moving_s + P_wait * waiting_s``.
    usable_j
        The sortie's usable energy: its take-off energy less the reserve ``(1 - alpha) E``
        (``alpha E`` from a full battery).
    violated
        ``energy_j`` above ``usable_j`` (the energy margin is broken).
    emergency
        It ended in an emergency landing.
    lost
        The battery ran out in the air.
    replans
        How many times a replanner changed the plans during it.
    replan_phases
        The ``phase`` of every answer the replanner gave during it, in order (changed or not;
        ``None`` for a replanner that gives none).
    """

    index: int
    start: str | None
    end: str | None
    takeoff_ins_id: int | None
    landing_ins_id: int | None
    takeoff_s: float
    touchdown_s: float
    planned_takeoff_s: float
    planned_s: float
    executed_s: float
    moving_s: float
    waiting_s: float
    planned_energy_j: float
    energy_j: float
    usable_j: float
    violated: bool
    emergency: bool = False
    lost: bool = False
    replans: int = 0
    replan_phases: tuple = ()

    @property
    def deviation(self) -> float:
        """``|executed - planned| / planned`` (the paper's deviation rate of one sortie)."""
        return abs(self.executed_s - self.planned_s) / self.planned_s if self.planned_s > 0 else 0.0


@dataclass(frozen=True)
class ActionRecord:
    """One action as executed.

    ``planned_end_s`` is the action's ``end_time`` in its plan; ``due_s`` the same re-based on
    the executed take-offs (a plan delayed at take-off by ``d`` is due ``d`` later); ``start_s``
    when the vehicle began it and ``end_s`` when it completed. ``ready_s`` splits a synchronised
    action: a take-off waits docked (for the recharge and the UGV) until ``ready_s`` and climbs
    after it; a landing flies to the rendezvous until ``ready_s`` and waits there and descends
    after it; the UGV's allow/recover drives to its node until ``ready_s`` and waits for the
    UAV after it (NaN for other actions).
    ``status``: ``done``, ``cancelled`` (a new plan replaced it) or ``unfinished`` (the mission
    ended during it).
    """

    vehicle: str
    ins_id: int
    kind: str
    node: str | None
    version: int
    planned_end_s: float
    due_s: float
    start_s: float
    ready_s: float
    end_s: float
    status: str

    @property
    def lateness_s(self) -> float:
        """How much later than due it ended."""
        return self.end_s - self.due_s


@dataclass(frozen=True)
class MissionEvent:
    """Something that happened to the plans: a trigger, a replan, a re-solve, targets inserted.

    ``kind``: a trigger kind (``late``, ``missed_waypoint``, ``landed``, ``inserted``; the
    replanner's answer in ``info``: ``changed``, ``phase``, ``rendezvous``, ``trimmed``,
    ``emergency``), ``resolve`` (a solver re-planned the rest: ``solver``, ``objective_s``,
    ``sorties``, ``version``), ``resolve_failed``, ``targets`` (targets inserted or withdrawn:
    ``added``, ``removed``), ``uav_lost``.
    """

    time_s: float
    kind: str
    vehicle: str | None = None
    ins_id: int | None = None
    info: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"time_s": self.time_s, "kind": self.kind, "vehicle": self.vehicle, "ins_id": self.ins_id,
                **self.info}


#: Columns of the telemetry trace, in order.
TRACE_COLUMNS: tuple[str, ...] = ("time_s", "vehicle", "x", "y", "x_est", "y_est", "energy_j", "ins_id",
                                  "completed", "airborne")


@dataclass(frozen=True)
class Trace:
    """The telemetry trace: one row per vehicle per sample, sorted by time (UAV before UGV).

    Columns as :data:`TRACE_COLUMNS`; ``vehicle`` is ``"uav"``/``"ugv"``, ``ins_id`` 0 when
    idle, ``energy_j`` NaN for the UGV, ``airborne`` 0/1 (always 0 for the UGV).
    """

    columns: dict[str, np.ndarray]

    def __len__(self) -> int:
        return len(self.columns["time_s"])

    def of(self, vehicle: str) -> dict[str, np.ndarray]:
        """The rows of one vehicle."""
        mask = self.columns["vehicle"] == vehicle
        return {k: v[mask] for k, v in self.columns.items()}


@dataclass(frozen=True)
class SimResult:
    """A simulated mission (see the module docstring).

    Parameters
    ----------
    mission
        The mission's name.
    outcome
        One of :data:`OUTCOMES`.
    mission_time_s
        From the first take-off to the end of the final recharge (``None`` when failed).
    planned_mission_time_s
        The same for the plans the simulation started with, as planned.
    served
        Targets served, in the order they were served (each once).
    pending
        Targets left unserved (normally empty).
    inserted, withdrawn
        AOIs inserted and withdrawn mid-mission.
    sorties, actions, events
        The executed sorties, actions and events, in order.
    trace
        The telemetry samples.
    executed
        The action plans as executed: every completed action, in order, each with its
        planned ``end_time``.
    final_instance
        The mission at the end (inserted AOIs included).
    seed, disturbance, replanner, resolver
        What produced it.
    """

    mission: str
    outcome: str
    mission_time_s: float | None
    planned_mission_time_s: float | None
    served: tuple[str, ...]
    pending: tuple[str, ...]
    inserted: tuple[str, ...]
    withdrawn: tuple[str, ...]
    sorties: tuple[SortieRecord, ...]
    actions: tuple[ActionRecord, ...]
    events: tuple[MissionEvent, ...]
    trace: Trace = field(repr=False)
    executed: ActionPlans = field(repr=False)
    final_instance: Instance = field(repr=False)
    seed: int = 0
    disturbance: Disturbance = field(default_factory=Disturbance)
    replanner: str = "none"
    resolver: str | None = None

    @property
    def failed(self) -> bool:
        """True when the UAV was lost."""
        return self.outcome == "failed"

    def inserted_aois(self) -> list[dict]:
        """The inserted AOIs still in the mission at its end, ``{"id", "x", "y"}`` in local metres.

        With them, and the withdrawn ids, the mission as it ended can be rebuilt from the
        mission as it started (:func:`coroute.sim.output.read_result` does).
        """
        inserted = set(self.inserted)
        return [{"id": n.id, "x": n.x, "y": n.y} for n in self.final_instance.nodes if n.id in inserted]

    def to_dict(self) -> dict:
        """The JSON summary: times, accounts, sorties, events (see ``docs/execution.md``)."""
        return {
            "mission": self.mission,
            "outcome": self.outcome,
            "failed": self.failed,
            "mission_time_s": self.mission_time_s,
            "planned_mission_time_s": self.planned_mission_time_s,
            "served": list(self.served),
            "pending": list(self.pending),
            "inserted": list(self.inserted),
            "withdrawn": list(self.withdrawn),
            "inserted_aois": self.inserted_aois(),
            "sorties": [asdict(s) for s in self.sorties],
            "violations": sum(s.violated for s in self.sorties),
            "events": [e.to_dict() for e in self.events],
            "seed": self.seed,
            "disturbance": self.disturbance.to_dict(),
            "replanner": self.replanner,
            "resolver": self.resolver,
        }


def finite_or_none(value: float) -> float | None:
    """``value``, or ``None`` when it is not finite (JSON has no infinity)."""
    return value if value is not None and math.isfinite(value) else None
