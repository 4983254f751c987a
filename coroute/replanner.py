"""The replanner protocol: what the simulator and the mission manager call when execution deviates.

It sits in the core, beside the solver protocol (:mod:`coroute.solver`), so that the execution
chain runs one way: the simulator (:mod:`coroute.sim`) and the mission manager call replanners
through it, and the replanners (:mod:`coroute.replan`: RARP, the proactive one, the study that
runs them on the simulator) implement it.

A replanner is an object with two methods:

- ``observe(sample)`` sees every :class:`~coroute.live.Telemetry` sample (a replanner that
  estimates the disturbance online learns from them; most ignore them);
- ``replan(state, uav, ugv, trigger)`` answers a :class:`Trigger` (an action later than its
  planned ``end_time``, a missed waypoint, a landing at a rendezvous, targets inserted) with a
  :class:`Replan`: the action plans to execute from now on, unchanged or new.

Replanners are registered as factories under the entry-point group ``coroute.replanners``
(``name = "package.module:factory"``, the factory taking keyword parameters and returning a
replanner), like solvers, so that a third party adds one by installing a package:
:func:`get_replanner` builds one by name. ``none`` (never changes anything) is built in.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from typing import Any, Protocol

from .actions import ActionPlan
from .live import LiveState, Telemetry

ENTRY_POINT_GROUP = "coroute.replanners"

#: What can trigger a replan.
TRIGGER_KINDS: tuple[str, ...] = (
    "late",             # an action finished (or is still running) later than its end_time + tolerance
    "missed_waypoint",  # a waypoint not reached in time
    "landed",           # the UAV landed at a rendezvous (receding-horizon replanning)
    "inserted",         # targets were added to or withdrawn from the mission
    "manual",           # an operator or a test asked
)


@dataclass(frozen=True)
class Trigger:
    """Why a replanner is called.

    Parameters
    ----------
    kind
        One of :data:`TRIGGER_KINDS`.
    time_s
        Mission clock when it fired.
    vehicle
        The vehicle concerned (``"uav"``/``"ugv"``), if any.
    ins_id
        The action concerned, if any.
    lateness_s
        How late the action is (``late``), seconds.
    """

    kind: str
    time_s: float
    vehicle: str | None = None
    ins_id: int | None = None
    lateness_s: float = 0.0

    def __post_init__(self):
        if self.kind not in TRIGGER_KINDS:
            raise ValueError(f"unknown trigger kind {self.kind!r} (expected one of {', '.join(TRIGGER_KINDS)})")


@dataclass(frozen=True)
class Replan:
    """A replanner's answer.

    Parameters
    ----------
    uav, ugv
        The action plans to execute from now on: the actions still to do (for an airborne
        UAV, starting with the action it is flying), with fresh ``ins_id`` s where they are
        new. Unchanged plans are returned as they came.
    changed
        False when the plans are the ones that came in.
    phase
        The replanner's own label of what it did (RARP: 1-4), if it has one.
    rendezvous
        The RNP where the current sortie now ends, if it changed.
    trimmed
        Targets taken out of the current plans; they stay pending (a later plan serves them).
    emergency
        True when the answer is an emergency landing.
    info
        Anything else worth logging (JSON-ready values).
    """

    uav: ActionPlan
    ugv: ActionPlan
    changed: bool = False
    phase: int | None = None
    rendezvous: str | None = None
    trimmed: tuple[str, ...] = ()
    emergency: bool = False
    info: dict[str, Any] = field(default_factory=dict, compare=False)


def trigger_info(replanner: Replanner, trigger: Trigger, **extra) -> dict:
    """What a mission's event log records of a trigger: the replanner asked, how late the action was.

    The simulator and the mission manager log the same fields (``docs/execution.md``).
    """
    info: dict = {"replanner": replanner.name, **extra}
    if trigger.lateness_s:
        info["lateness_s"] = trigger.lateness_s
    return info


def answer_info(answer: Replan) -> dict:
    """What a mission's event log records of a replanner's answer (after :func:`trigger_info`)."""
    info = {"changed": bool(answer.changed), "phase": answer.phase, "rendezvous": answer.rendezvous,
            "trimmed": list(answer.trimmed), "emergency": bool(answer.emergency)}
    if answer.info:
        info["replan_info"] = answer.info
    return info


class Replanner(Protocol):
    """What a replanner is (see the module docstring)."""

    name: str

    def observe(self, sample: Telemetry) -> None: ...

    def replan(self, state: LiveState, uav: ActionPlan, ugv: ActionPlan, trigger: Trigger) -> Replan: ...


class NoReplanner:
    """The ``none`` replanner: execution goes on with the plans it has."""

    name = "none"

    def observe(self, sample: Telemetry) -> None:
        """Ignore telemetry."""

    def replan(self, state: LiveState, uav: ActionPlan, ugv: ActionPlan, trigger: Trigger) -> Replan:
        """Keep both plans."""
        return Replan(uav, ugv, changed=False)


class UnknownReplannerError(LookupError):
    """No installed replanner has the requested name."""


_BUILT_IN: dict[str, Callable[..., Replanner]] = {"none": NoReplanner}


def available_replanners() -> dict[str, str]:
    """Replanner names mapped to where they come from (built in, or an entry point's target)."""
    found = {name: "coroute.replanner (built in)" for name in _BUILT_IN}
    found.update({ep.name: ep.value for ep in entry_points(group=ENTRY_POINT_GROUP)})
    return dict(sorted(found.items()))


def get_replanner(name: str, **params) -> Replanner:
    """Build the replanner registered as ``name`` with ``params``.

    Raises
    ------
    UnknownReplannerError
        Listing the installed names when ``name`` is not among them.
    """
    if name in _BUILT_IN:
        return _BUILT_IN[name](**params)
    matches = [ep for ep in entry_points(group=ENTRY_POINT_GROUP) if ep.name == name]
    if not matches:
        raise UnknownReplannerError(f"unknown replanner {name!r} (installed: {', '.join(available_replanners())})")
    return matches[0].load()(**params)
