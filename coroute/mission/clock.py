"""The mission clock: seconds since the mission started, real or scaled, shared by every process.

The manager fixes the clock when the mission starts: an *epoch* (the wall-clock instant,
``time.time()``, of mission time 0) and a *scale* (mission seconds per wall second: 1 on real
vehicles, 50 for a simulated field mission that runs in seconds). Both travel in the
``mission`` message, so that the manager, the agents and their simulated vehicle models read
the same mission time, and they are journalled, so that a restarted manager goes on with the
same clock. Processes on one machine share its wall clock; vehicles in the field share
GPS/NTP time.

Every duration in :mod:`coroute.mission` (retransmission intervals, telemetry periods, the
faults' delays, timeouts of the mission) is in mission seconds, so that a run at 50x behaves
as the same run at 1x would, only faster.
"""

from __future__ import annotations

import asyncio
import math
import time
from collections.abc import Callable


class MissionClock:
    """Mission time from a shared epoch and scale.

    Parameters
    ----------
    scale
        Mission seconds per wall-clock second (> 0).
    epoch
        Wall-clock time (``time.time()``) of mission time 0; ``None`` until the mission
        starts (the clock then reads 0).
    wall
        The wall clock (tests may pass a fake).
    """

    def __init__(self, scale: float = 1.0, epoch: float | None = None, *, wall: Callable[[], float] = time.time):
        if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not math.isfinite(scale) or scale <= 0:
            raise ValueError(f"time scale must be a positive number (got {scale!r})")
        self.scale = float(scale)
        self.epoch = epoch
        self._wall = wall

    @property
    def started(self) -> bool:
        """True once the epoch is set."""
        return self.epoch is not None

    def start(self, lead_s: float = 0.0) -> float:
        """Set the epoch so that mission time 0 comes ``lead_s`` mission seconds from now; returns it."""
        self.epoch = self._wall() + lead_s / self.scale
        return self.epoch

    def now(self) -> float:
        """Mission seconds since the epoch (negative before it, 0 when not started)."""
        if self.epoch is None:
            return 0.0
        return (self._wall() - self.epoch) * self.scale

    def __call__(self) -> float:
        return self.now()

    def wall_s(self, mission_s: float) -> float:
        """How many wall-clock seconds ``mission_s`` mission seconds last."""
        return mission_s / self.scale

    async def sleep(self, mission_s: float) -> None:
        """Sleep ``mission_s`` mission seconds."""
        await asyncio.sleep(max(0.0, mission_s) / self.scale)

    async def sleep_until(self, t: float) -> None:
        """Sleep until mission time ``t`` (at once if it has passed)."""
        delay = t - self.now()
        if delay > 0:
            await asyncio.sleep(delay / self.scale)
