"""The mission clock a hardware executor keeps when its agent gives none: seconds since it started.

(What every executor keeps of the actions, :class:`~coroute.mission.executor.ActionProgress`,
lives beside the Executor protocol, which the simulated executor shares.)
"""

from __future__ import annotations

import time
from collections.abc import Callable


class MissionClock:
    """Seconds since :meth:`start` (monotonic), 0 before it."""

    def __init__(self, now: Callable[[], float] = time.monotonic):
        self._now, self._t0 = now, None

    def start(self) -> None:
        self._t0 = self._now()

    def __call__(self) -> float:
        return 0.0 if self._t0 is None else self._now() - self._t0
