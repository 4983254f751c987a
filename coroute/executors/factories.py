"""The hardware executors as an agent builds them: ``coroute mission agent --executor mavsdk|nav2``.

An agent learns the mission (its frame, the UAV's speed and battery) and the mission clock only
when the manager answers its ``hello``, so an agent is given an executor *factory*
(:data:`coroute.mission.agent.ExecutorFactory`); :func:`mavsdk` and :func:`nav2` make one from the
command line's options. They are registered under the entry-point group ``coroute.executors``
(:func:`coroute.mission.executor_registry.executor_factory` finds them by name), so that the mission
package never imports this one.

Both check first that their stack can be imported, so that a missing one is a one-line error
before the agent connects: MAVSDK-Python 3 (``pip install 'coroute[mavsdk]'``), ROS 2's rclpy
(from a ROS 2 installation; not on PyPI).
"""

from __future__ import annotations

import importlib.util

from ..live import LiveState
from ..model import Frame, Instance
from .mavsdk import DEFAULT_ADDRESS, MAVSDK_MISSING, MavsdkExecutor
from .nav2 import NAV2_MISSING, NAV2_MODES, Nav2Executor


def _installed(module: str) -> bool:
    return importlib.util.find_spec(module) is not None


def _check_vehicle(vehicle: str, wanted: str, what: str) -> None:
    if vehicle != wanted:
        raise ValueError(f"vehicle: {what} drives the {wanted.upper()}, not the {vehicle.upper()}")


def field_frame(instance: Instance, origin: tuple[float, float] | None, *, local: bool = False) -> Frame:
    """The frame an executor talks to its stack in: geodetic (a planar mission placed at ``origin``),
    or, with ``local`` and no origin, the mission's own local metres (Nav2's map frame).

    Raises
    ------
    coroute.io.export.ExportError
        A planar mission without an origin (where a geodetic frame is needed), a geodetic one with one.
    """
    from ..io.export import export_frame

    return instance.frame if local and origin is None else export_frame(instance, origin)


def mavsdk(vehicle: str, *, origin: tuple[float, float] | None = None, connect: str = DEFAULT_ADDRESS,
           altitude_m: float = 7.0):
    """A factory of :class:`MavsdkExecutor` s for the UAV's agent (PX4 through MAVSDK at ``connect``).

    Parameters
    ----------
    vehicle
        ``"uav"`` (the only one MAVSDK flies).
    origin
        ``(lat, lon)`` of a planar mission's ``(0, 0)``; ``None`` for a geodetic mission.
    connect
        MAVSDK connection URL (PX4 SITL: ``udpin://0.0.0.0:14540``).
    altitude_m
        Cruise altitude above take-off.

    Raises
    ------
    ImportError
        MAVSDK-Python 3 is not installed (the message says how to install it).
    ValueError
        ``vehicle`` is not the UAV.
    """
    _check_vehicle(vehicle, "uav", "the MAVSDK executor")
    if not _installed("mavsdk"):
        raise ImportError(MAVSDK_MISSING)

    def make(start: LiveState, clock, world: dict | None) -> MavsdkExecutor:
        inst = start.instance
        return MavsdkExecutor(field_frame(inst, origin), system_address=connect, altitude_m=altitude_m,
                              speed_mps=inst.uav.speed_mps, battery_j=inst.uav.battery_j, clock=clock)

    return make


def nav2(vehicle: str, *, origin: tuple[float, float] | None = None, mode: str = "gps"):
    """A factory of :class:`Nav2Executor` s for the UGV's agent (ROS 2 Nav2 through rclpy).

    Parameters
    ----------
    vehicle
        ``"ugv"`` (the only one Nav2 drives).
    origin
        ``(lat, lon)`` of a planar mission's ``(0, 0)`` for GPS goals; ``None`` for a geodetic
        mission, or for map-frame goals (``mode="map"``) in the mission's local metres.
    mode
        ``"gps"`` (``FollowGPSWaypoints``) or ``"map"`` (``NavigateToPose``).

    Raises
    ------
    ImportError
        rclpy cannot be imported (no ROS 2 sourced).
    ValueError
        ``vehicle`` is not the UGV, or ``mode`` is not one of :data:`~coroute.executors.nav2.NAV2_MODES`.
    """
    _check_vehicle(vehicle, "ugv", "the Nav2 executor")
    if mode not in NAV2_MODES:
        raise ValueError(f"mode: must be one of {', '.join(NAV2_MODES)} (got {mode!r})")
    if not _installed("rclpy"):
        raise ImportError(NAV2_MISSING)

    def make(start: LiveState, clock, world: dict | None) -> Nav2Executor:
        inst = start.instance
        return Nav2Executor(field_frame(inst, origin, local=mode == "map"), mode=mode, clock=clock)

    return make
