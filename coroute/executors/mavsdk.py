"""The UAV on PX4 through MAVSDK-Python: take-off, offboard velocity guidance, landing, telemetry.

What each primitive does (the paper's UAV stack):

- ``takeoff_from_UGV``: ``action.set_takeoff_altitude``, ``action.arm``, ``action.takeoff``
  (PX4's own take-off), wait until the relative altitude reaches the cruise altitude, hover for
  ``hover_dwell_s``, then enter offboard mode (a zero setpoint first, as PX4 requires).
- ``move_to_location``: closed-loop guidance. Every ``1 / rate_hz`` s the UAV's position
  (``telemetry.position``, converted to the instance's local metres with its geodetic frame)
  gives the NED error to the target; :func:`~coroute.executors.arrival.velocity_command` turns it
  into a ``VelocityNedYaw`` setpoint (capped at the plan's cruise speed, yaw towards the
  target); the action ends when the paper's arrival rule holds (:class:`ArrivalRule`: error below
  ``threshold_m`` for ``dwell_s``). ``on_arrival(action)`` then runs (e.g. take the survey image).
- ``land_on_UGV``: fly over the rendezvous as above, stop offboard, ``action.land``, wait until
  ``telemetry.in_air`` is false (PX4 disarms after touchdown).
- ``emergency_land``: stop offboard and ``action.land`` where the UAV is.

Telemetry (:meth:`MavsdkExecutor.telemetry`): position -> local ``x, y``; battery
``remaining_percent`` (0-100) x ``battery_j`` -> ``energy_j``; ``in_air`` -> ``airborne``;
the action under way and the highest completed ``ins_id``. A cancelled action (a newer plan)
leaves the UAV hovering (a zero setpoint, or ``action.hold`` outside offboard); anything the
vehicle refuses or that exceeds its time limit raises :class:`ExecutionError`.

API version: this module is written against **MAVSDK-Python 3.x** (``pip install
'coroute[mavsdk]'`` pins ``mavsdk>=3,<4``): the asyncio gRPC API (``System``,
``offboard.set_velocity_ned``, telemetry async generators) with MAVSDK v3's connection URLs
(``udpin://0.0.0.0:14540``). From 4.0 the ``mavsdk`` name on PyPI is a different, native
binding with another API (the gRPC wrapper continues as ``mavsdk-grpc``), so 3.x is the last
major this code runs on unchanged. The 3.x wheel bundles ``mavsdk_server``, which ``System``
starts as a subprocess.
"""

from __future__ import annotations

import asyncio
import math
from collections.abc import Awaitable, Callable
from types import SimpleNamespace

from ..actions import EMERGENCY_LAND, LAND, MOVE, TAKEOFF, Action
from ..live import Telemetry
from ..mission.executor import ActionProgress, ExecutionError
from ..model import Frame
from .arrival import ArrivalRule, bearing_deg, velocity_command
from .clock import MissionClock

DEFAULT_ADDRESS = "udpin://0.0.0.0:14540"
#: What an agent or ``coroute fly`` says when MAVSDK-Python is not installed.
MAVSDK_MISSING = "the MAVSDK executor needs MAVSDK-Python 3: pip install 'coroute[mavsdk]'"


def mavsdk_api() -> SimpleNamespace:
    """The parts of MAVSDK-Python this executor uses; ImportError saying how to install it."""
    try:
        import mavsdk
        from mavsdk.offboard import VelocityNedYaw
    except ImportError:  # pragma: no cover - depends on the environment
        raise ImportError(MAVSDK_MISSING) from None
    return SimpleNamespace(System=mavsdk.System, VelocityNedYaw=VelocityNedYaw)


class MavsdkExecutor:
    """The UAV's :class:`~coroute.mission.executor.Executor` on PX4 through MAVSDK; see the module docstring.

    Parameters
    ----------
    frame
        The geodetic frame of the instance's local metres (the instance's own, or a planar
        instance placed at an origin: :func:`coroute.io.export.export_frame`).
    system_address
        MAVSDK connection URL (PX4 SITL: ``udpin://0.0.0.0:14540``).
    altitude_m
        Cruise altitude above the take-off point.
    speed_mps
        Cruise speed cap (the plan's UAV speed, so that its timing holds).
    battery_j
        Battery capacity, to report energy from the remaining percentage (``None``: no energy).
    arrival
        The arrival rule of ``move_to_location``.
    gain, max_climb_mps, rate_hz
        The velocity controller: proportional gain (1/s), vertical speed cap, setpoint rate.
    hover_dwell_s
        Hover time after the take-off climb.
    min_timeout_s, timeout_factor
        A move fails after ``max(min_timeout_s, timeout_factor * distance / speed)``; a
        take-off or landing after ``min_timeout_s + timeout_factor * altitude / max_climb``.
    on_arrival
        Awaited (or called) with the action when a ``move_to_location`` arrives.
    clock, sleep, api
        The mission clock, the pause between setpoints and the MAVSDK API (tests pass fakes).
    """

    vehicle = "uav"

    def __init__(self, frame: Frame, *, system_address: str = DEFAULT_ADDRESS, altitude_m: float = 7.0,
                 speed_mps: float = 1.0, battery_j: float | None = None, arrival: ArrivalRule | None = None,
                 gain: float = 0.8, max_climb_mps: float = 1.0, rate_hz: float = 20.0, hover_dwell_s: float = 2.0,
                 min_timeout_s: float = 30.0, timeout_factor: float = 3.0, connect_timeout_s: float = 60.0,
                 on_arrival: Callable[[Action], Awaitable[None] | None] | None = None,
                 clock: Callable[[], float] | None = None, sleep: Callable[[float], Awaitable[None]] = asyncio.sleep,
                 api: SimpleNamespace | None = None):
        if frame.kind != "geodetic":
            raise ValueError("frame: the MAVSDK executor needs a geodetic frame (the instance's, or a planar one "
                             "placed at an origin with coroute.io.export.export_frame)")
        for name, value in (("altitude_m", altitude_m), ("speed_mps", speed_mps), ("gain", gain),
                            ("max_climb_mps", max_climb_mps), ("rate_hz", rate_hz)):
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name}: must be a positive number (got {value!r})")
        self.frame, self.system_address = frame, system_address
        self.altitude_m, self.speed_mps, self.battery_j = float(altitude_m), float(speed_mps), battery_j
        self.arrival = arrival or ArrivalRule()
        self.gain, self.max_climb_mps, self.rate_hz = float(gain), float(max_climb_mps), float(rate_hz)
        self.hover_dwell_s, self.min_timeout_s, self.timeout_factor = hover_dwell_s, min_timeout_s, timeout_factor
        self.connect_timeout_s, self.on_arrival = connect_timeout_s, on_arrival
        self._clock = MissionClock() if clock is None else None
        self.clock = clock or self._clock
        self._sleep, self._api = sleep, api
        self.progress = ActionProgress()
        self.system = None
        self._position = None  # the latest telemetry.position() sample
        self._remaining_percent: float | None = None
        self._in_air = False
        self._yaw_deg = 0.0
        self._offboard = False
        self._tasks: list[asyncio.Task] = []

    # ------------------------------------------------------------------ protocol
    async def start(self) -> None:
        """Connect (``System.connect``), wait for the link and a global position, start the telemetry."""
        api = self._api or mavsdk_api()
        self._api = api
        self.system = api.System()
        await self.system.connect(system_address=self.system_address)
        try:
            await asyncio.wait_for(self._wait_ready(), self.connect_timeout_s)
        except TimeoutError:
            raise ExecutionError(f"no PX4 at {self.system_address} with a global position within "
                                 f"{self.connect_timeout_s:g} s") from None
        self._tasks = [asyncio.create_task(self._follow(self.system.telemetry.position(), "_position")),
                       asyncio.create_task(self._follow(self.system.telemetry.battery(), "_battery")),
                       asyncio.create_task(self._follow(self.system.telemetry.in_air(), "_in_air"))]
        while self._position is None:  # the first sample
            await self._sleep(1.0 / self.rate_hz)
        if self._clock is not None:
            self._clock.start()

    async def execute(self, action: Action) -> None:
        """Perform one UAV primitive (see the module docstring)."""
        with self.progress.track(action):
            try:
                await self._perform(action)
            except asyncio.CancelledError:
                await self._hold()
                raise
            except ExecutionError:
                raise
            except Exception as exc:  # the vehicle refused (mavsdk's ActionError, OffboardError ...)
                raise ExecutionError(f"{action.kind} (ins_id {action.ins_id}, {action.node}): "
                                     f"{type(exc).__name__}: {exc}") from exc

    async def _perform(self, action: Action) -> None:
        if action.kind == TAKEOFF:
            await self._takeoff(action)
        elif action.kind == MOVE:
            await self._fly_to(action)
            if self.on_arrival is not None:
                outcome = self.on_arrival(action)
                if asyncio.iscoroutine(outcome):
                    await outcome
        elif action.kind == LAND:
            await self._fly_to(action)
            await self._land(action)
        elif action.kind == EMERGENCY_LAND:
            await self._land(action)
        else:
            raise ExecutionError(f"{action.kind} (ins_id {action.ins_id}) is not a UAV primitive")

    async def recharge(self, seconds: float) -> None:
        """Stay docked for ``seconds`` (the field trials' simulated recharge)."""
        await self._sleep(float(seconds))

    def telemetry(self) -> Telemetry:
        x, y = self._local()[:2] if self._position is not None else (math.nan, math.nan)
        energy = None
        if self.battery_j is not None and self._remaining_percent is not None:
            energy = self.battery_j * self._remaining_percent / 100.0
        return Telemetry("uav", self.clock(), x, y, energy, self.progress.current, self.progress.completed,
                         bool(self._in_air))

    async def close(self) -> None:
        """Stop offboard mode and the telemetry streams."""
        if self._offboard and self.system is not None:
            try:
                await self.system.offboard.stop()
            finally:
                self._offboard = False
        for task in self._tasks:
            task.cancel()
        for task in self._tasks:
            try:
                await task
            except asyncio.CancelledError:
                pass
        self._tasks = []

    # ------------------------------------------------------------------ primitives
    async def _takeoff(self, action: Action) -> None:
        act = self.system.action
        await act.set_takeoff_altitude(self.altitude_m)
        await act.arm()
        await act.takeoff()
        deadline = self.clock() + self._vertical_timeout()
        while self._relative_altitude() < self.altitude_m - self.arrival.threshold_m:
            if self.clock() > deadline:
                raise ExecutionError(f"take-off (ins_id {action.ins_id}) did not reach {self.altitude_m:g} m "
                                     f"in {self._vertical_timeout():g} s")
            await self._sleep(1.0 / self.rate_hz)
        await self._sleep(self.hover_dwell_s)
        await self._setpoint(0.0, 0.0, 0.0)  # PX4 needs a setpoint before offboard starts
        await self.system.offboard.start()
        self._offboard = True

    async def _fly_to(self, action: Action) -> None:
        if not self._offboard:
            await self._setpoint(0.0, 0.0, 0.0)
            await self.system.offboard.start()
            self._offboard = True
        self.arrival.reset()
        x, y, _ = self._local()
        limit = max(self.min_timeout_s, self.timeout_factor * math.hypot(action.x - x, action.y - y) / self.speed_mps)
        deadline = self.clock() + limit
        while True:
            x, y, altitude = self._local()
            north, east, down = action.y - y, action.x - x, altitude - self.altitude_m
            error = math.hypot(north, east)
            if self.arrival.update(error, self.clock()):
                await self._setpoint(0.0, 0.0, 0.0)
                return
            if self.clock() > deadline:
                await self._setpoint(0.0, 0.0, 0.0)
                raise ExecutionError(f"{action.kind} (ins_id {action.ins_id}) to {action.node}: still {error:.1f} m "
                                     f"away after {limit:.0f} s")
            if error > self.arrival.threshold_m:
                self._yaw_deg = bearing_deg(north, east)
            vn, ve, vd = velocity_command(north, east, down, gain=self.gain, max_speed_mps=self.speed_mps,
                                          max_climb_mps=self.max_climb_mps)
            await self._setpoint(vn, ve, vd)
            await self._sleep(1.0 / self.rate_hz)

    async def _land(self, action: Action) -> None:
        if self._offboard:
            await self._setpoint(0.0, 0.0, 0.0)
            await self.system.offboard.stop()
            self._offboard = False
        await self.system.action.land()
        deadline = self.clock() + self._vertical_timeout()
        while self._in_air:
            if self.clock() > deadline:
                raise ExecutionError(f"{action.kind} (ins_id {action.ins_id}): still in the air after "
                                     f"{self._vertical_timeout():g} s")
            await self._sleep(1.0 / self.rate_hz)

    async def _hold(self) -> None:
        """Hover where the UAV is: a zero setpoint in offboard mode, else PX4's hold mode."""
        if self.system is None or not self._in_air:
            return
        if self._offboard:
            await self._setpoint(0.0, 0.0, 0.0)
        else:
            await self.system.action.hold()

    # ------------------------------------------------------------------ helpers
    async def _setpoint(self, vn: float, ve: float, vd: float) -> None:
        await self.system.offboard.set_velocity_ned(self._api.VelocityNedYaw(vn, ve, vd, self._yaw_deg))

    async def _wait_ready(self) -> None:
        async for state in self.system.core.connection_state():
            if state.is_connected:
                break
        async for health in self.system.telemetry.health():
            if health.is_global_position_ok and health.is_home_position_ok:
                break

    async def _follow(self, stream, field: str) -> None:
        async for sample in stream:
            if field == "_battery":
                self._remaining_percent = float(sample.remaining_percent)
            else:
                setattr(self, field, sample)

    def _local(self) -> tuple[float, float, float]:
        p = self._position
        x, y = self.frame.to_local(p.latitude_deg, p.longitude_deg)
        return x, y, float(p.relative_altitude_m)

    def _relative_altitude(self) -> float:
        return float(self._position.relative_altitude_m)

    def _vertical_timeout(self) -> float:
        return self.min_timeout_s + self.timeout_factor * self.altitude_m / self.max_climb_mps
