"""When execution deviates enough to call the replanner: the deviation triggers' rules.

Two triggers watch the moves (``move_to_location``) of both vehicles, and the UAV's flight to
its rendezvous (``land_on_UGV`` before touchdown), against each action's *due* time: its
planned ``end_time`` re-based on the executed take-offs (a sortie that takes off ``d`` seconds
late is due ``d`` seconds later throughout, so one late take-off does not make every later
action "late"; the take-off's own delay is what the next take-off sees):

- ``late``: a move completed more than ``late_s`` after it was due;
- ``missed_waypoint``: a move, or the flight to the rendezvous, still under way ``missed_s``
  after it was due (fired once per action, while it runs).

Besides these, the simulator calls the replanner at each landing (``landed``) and when targets
are inserted or withdrawn (``inserted``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..actions import LAND, MOVE


@dataclass(frozen=True)
class TriggerRules:
    """Tolerances of the deviation triggers (seconds; ``None`` turns a trigger off).

    Parameters
    ----------
    late_s
        A move that completes more than this after it was due fires ``late``.
    missed_s
        A move (or the flight to the rendezvous) still under way this long after it was due
        fires ``missed_waypoint``.
    ugv
        Whether the UGV's moves fire triggers too (the UAV's always do).
    """

    late_s: float | None = 1.0
    missed_s: float | None = 5.0
    ugv: bool = True

    def __post_init__(self):
        for name in ("late_s", "missed_s"):
            value = getattr(self, name)
            if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))
                                      or not math.isfinite(value) or value < 0):
                raise ValueError(f"triggers.{name} must be a finite number >= 0 or None (got {value!r})")

    # The rules themselves, which the simulator and the mission manager both apply (each to its
    # own view of the actions: exact times in simulation, telemetry on the network).
    def watches(self, vehicle: str, kind: str) -> bool:
        """Whether ``missed_waypoint`` watches a ``kind`` action of ``vehicle``: the UAV's moves and
        its flight to the rendezvous, the UGV's moves (when :attr:`ugv`)."""
        if vehicle == "ugv":
            return self.ugv and kind == MOVE
        return kind in (MOVE, LAND)

    def is_late(self, vehicle: str, lateness_s: float) -> bool:
        """``late``: a move of ``vehicle`` completed ``lateness_s`` after it was due, over :attr:`late_s`."""
        return self.late_s is not None and (vehicle != "ugv" or self.ugv) and lateness_s > self.late_s

    def is_missed(self, due_s: float, now_s: float) -> bool:
        """``missed_waypoint``: a watched action due at ``due_s`` still under way at ``now_s``, :attr:`missed_s` on."""
        return self.missed_s is not None and now_s >= due_s + self.missed_s
