"""The Executor protocol: how a vehicle agent drives one vehicle's autonomy stack.

An agent (one per vehicle) receives action plans from the mission manager, does the
coordination, and hands each action to its **executor**. The coordination is the simulator's
(``coroute.sim``), so that a networked mission and a simulated one agree: a
``takeoff_from_UGV`` starts once the UGV's ``allow_takeoff_from_UGV`` (same ``ins_id``) is active,
i.e. the UGV stands ready at the node, and both complete when the UAV is clear of the platform;
a ``land_on_UGV`` descends once the UGV's ``allow_land_on_UGV`` is active (the paper's
landing-ready flag: the UGV stands still at the node), and both complete at the touchdown, which is
their planned ``end_time``; the recharge between a landing and the next take-off is the agent's
wait. The executor performs the motion on the vehicle: simulated
(``coroute.mission`` drives the disturbed vehicle models of ``coroute.sim``), PX4 through
MAVSDK, or ROS 2 Nav2 (``coroute.executors``, import-guarded extras).

What ``execute`` does per primitive (positions in the instance's local metres; an executor that
talks to a geodetic stack converts with the instance's :class:`~coroute.model.Frame`):

==========================  =====  ===============================================================
primitive                   who    ``await execute(action)`` returns when
==========================  =====  ===============================================================
``takeoff_from_UGV``        UAV    armed, climbed to cruise altitude and hovering stable for the
                                   dwell time (clear of the platform)
``move_to_location``        UAV    the arrival rule holds: position error below the threshold for
                                   the dwell time (the paper's rule)
``land_on_UGV``             UAV    touchdown on the UGV at the action's position
``emergency_land``          UAV    touchdown on the ground where it is
``move_to_location``        UGV    at the road node within the goal tolerance (it follows the road:
                                   the plan gives every node of the path)
``allow_takeoff_from_UGV``  UGV    stationary at the node with the platform clear (ready; the agent
                                   completes the action when the UAV reports its take-off done)
``allow_land_on_UGV``       UGV    stationary at the node, landing-ready (the agent completes the
                                   action when the UAV reports its touchdown)
``recover_UAV``             UGV    stationary at the node, ready to take the UAV on board
==========================  =====  ===============================================================

Cancellation: when a newer plan replaces the one being executed, the agent cancels the running
``execute`` (``asyncio`` cancellation); the executor then brings the vehicle to a safe hold
(hover, stop) and re-raises :class:`asyncio.CancelledError`. An action that cannot be done raises
:class:`ExecutionError`, which the agent reports to the manager.

How the agent (:mod:`coroute.mission.agent`) uses it: before a ``land_on_UGV`` it flies the
approach as a ``move_to_location`` to the landing's position with the landing's ``ins_id`` (so
that a replan can still send the UAV elsewhere), waits there for the UGV's landing-ready flag,
then calls ``execute`` with the ``land_on_UGV`` itself; the completion flags it reports are its
own, not the executor's. Three optional extensions, used when an executor has them (the
simulated one does; hardware executors need none):

- ``async wait_for_partner(ready: asyncio.Event)``: wait over the rendezvous until ``ready`` is
  set, drawing the waiting power (without it the vehicle simply holds);
- ``async recover(action)`` (UGV, ``recover_UAV``): once the grounded UAV is down beside the
  UGV, take it aboard; the agent calls it after the touchdown and completes the action when it
  returns (the simulated UGV stands still for the world's ``recovery_s``, as ``coroute.sim``
  does; without it the action completes at the touchdown);
- ``execute(action, *, chained: bool)``, ``recharge(seconds, *, chained: bool)`` and
  ``recover(action, *, chained: bool)``: ``chained``
  says the agent went straight on from the previous action, so that a simulated vehicle does
  not count the agent's own latency (scaled up by a fast mission clock) as vehicle time.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from ..actions import Action
from ..live import Telemetry


class ExecutionError(RuntimeError):
    """The vehicle could not perform an action (the message says what happened and where)."""


@runtime_checkable
class Executor(Protocol):
    """One vehicle's stack, as its agent sees it (see the module docstring)."""

    #: ``"uav"`` or ``"ugv"``.
    vehicle: str

    async def start(self) -> None:
        """Connect to the vehicle and wait until it can take commands."""

    async def execute(self, action: Action) -> None:
        """Perform ``action`` to its end (see the table above)."""

    async def recharge(self, seconds: float) -> None:
        """UAV only: stay docked for ``seconds`` while the battery is refilled.

        A simulated vehicle refills its model battery; on hardware this is the field trials'
        simulated recharge (the vehicle waits) unless a real charger is wired in.
        """

    def telemetry(self) -> Telemetry:
        """The vehicle's latest state (mission clock, local metres, energy left)."""

    async def close(self) -> None:
        """Release the vehicle (stop streaming setpoints, disconnect)."""


@dataclass
class ActionProgress:
    """The action under way and the highest ``ins_id`` completed.

    What every executor's :class:`~coroute.live.Telemetry` reports (``ins_id``, ``completed``:
    the completion flags the other vehicle waits on).
    """

    current: int | None = None
    completed: int = 0

    def begin(self, action: Action) -> None:
        self.current = action.ins_id

    def finish(self, action: Action) -> None:
        self.current = None
        self.completed = max(self.completed, action.ins_id)

    def abandon(self) -> None:
        """The running action was cancelled or failed: nothing is under way."""
        self.current = None

    @contextmanager
    def track(self, action: Action) -> Iterator[None]:
        """``with progress.track(action):`` -- under way inside, completed if the block ends normally."""
        self.begin(action)
        try:
            yield
        except BaseException:  # cancelled or failed: not completed, and nothing under way
            self.abandon()
            raise
        self.finish(action)
