"""The UGV on ROS 2 Nav2 through rclpy: one navigation goal per road node, feedback as telemetry.

What each primitive does (the paper's UGV stack):

- ``move_to_location``: one Nav2 goal to the action's road node -- ``FollowGPSWaypoints`` with
  the node's WGS84 position (``mode="gps"``: Nav2 converts it to the map frame with
  robot_localization, as in the paper) or ``NavigateToPose`` in the ``map`` frame
  (``mode="map"``: the instance's local metres, x east, y north, must be the map frame). The
  goal's yaw points from the robot to the node. The action ends when Nav2 reports success;
  a goal Nav2 rejects, aborts or misses raises :class:`ExecutionError`. The plan lists every
  road node of the path, so the robot follows the road.
- ``allow_takeoff_from_UGV``, ``allow_land_on_UGV``, ``recover_UAV``: the robot stays still
  (no goal is active) and must be within ``position_tolerance_m`` of the node; the action then
  ends at once (ready / landing-ready).

Telemetry: the position from the GPS fix (``sensor_msgs/NavSatFix`` on ``fix_topic``,
converted with the instance's frame) or, in map mode, from ``NavigateToPose`` feedback
(``current_pose``); the action under way and the highest ``ins_id`` completed. A cancelled
action cancels the Nav2 goal (the robot stops) and re-raises.

The ROS side is :class:`RclpyNav2`, a thin adapter over ``rclpy`` action clients (import-guarded:
rclpy comes with a ROS 2 installation, not from PyPI); the executor talks to it through
:class:`Nav2Port`, so that the translation is tested with a fake port.
"""

from __future__ import annotations

import asyncio
import math
import threading
from collections.abc import Callable
from typing import Protocol

from ..actions import ALLOW_LAND, ALLOW_TAKEOFF, MOVE, RECOVER, Action
from ..io.coords import geodetic_of
from ..live import Telemetry
from ..mission.executor import ActionProgress, ExecutionError
from ..model import Frame
from .clock import MissionClock

NAV2_MODES = ("gps", "map")
#: What an agent or ``coroute fly`` says when ROS 2 (rclpy) cannot be imported.
NAV2_MISSING = ("the Nav2 executor needs ROS 2 (rclpy, nav2_msgs): source a ROS 2 Jazzy (or newer) installation "
                "with Nav2; rclpy is not on PyPI")
#: action_msgs/GoalStatus values.
STATUS_SUCCEEDED, STATUS_CANCELED, STATUS_ABORTED = 4, 5, 6
_STATUS = {STATUS_SUCCEEDED: "succeeded", STATUS_CANCELED: "canceled", STATUS_ABORTED: "aborted"}


class Nav2Port(Protocol):
    """What the executor needs of ROS 2 (see :class:`RclpyNav2`)."""

    async def start(self) -> None:
        """Connect and wait for the action servers."""

    async def follow_gps(self, lat: float, lon: float, yaw: float, on_feedback: Callable[[dict], None]) -> dict:
        """Run ``FollowGPSWaypoints`` to one GeoPose; return ``{"status", "missed", "error"}``."""

    async def navigate_to(self, x: float, y: float, yaw: float, on_feedback: Callable[[dict], None]) -> dict:
        """Run ``NavigateToPose`` in the map frame; return ``{"status", "error"}``."""

    async def cancel(self) -> None:
        """Cancel the active goal, if any (the robot stops)."""

    def fix(self) -> tuple[float, float] | None:
        """The latest GPS fix ``(lat, lon)``, or None."""

    async def close(self) -> None:
        """Shut the node down."""


class Nav2Executor:
    """The UGV's :class:`~coroute.mission.executor.Executor` on Nav2; see the module docstring.

    Parameters
    ----------
    frame
        The instance's frame. ``mode="gps"`` needs a geodetic one (the instance's, or a planar
        instance placed at an origin: :func:`coroute.io.export.export_frame`).
    mode
        ``"gps"`` (``FollowGPSWaypoints``) or ``"map"`` (``NavigateToPose``).
    port
        The ROS side (default: :class:`RclpyNav2` with ``node_name`` and ``fix_topic``).
    position_tolerance_m
        How far from its node the robot may be when it allows a take-off or a landing.
    clock
        The mission clock (default: seconds since :meth:`start`).
    """

    vehicle = "ugv"

    def __init__(self, frame: Frame, *, mode: str = "gps", port: Nav2Port | None = None,
                 node_name: str = "coroute_ugv", fix_topic: str = "/gps/fix", position_tolerance_m: float = 1.0,
                 clock: Callable[[], float] | None = None):
        if mode not in NAV2_MODES:
            raise ValueError(f"mode: must be one of {', '.join(NAV2_MODES)} (got {mode!r})")
        if mode == "gps" and frame.kind != "geodetic":
            raise ValueError("frame: GPS goals need a geodetic frame (the instance's, or a planar one placed at an "
                             "origin with coroute.io.export.export_frame); or use mode='map'")
        self.frame, self.mode, self.position_tolerance_m = frame, mode, float(position_tolerance_m)
        self.port = port or RclpyNav2(node_name=node_name, fix_topic=fix_topic)
        self._clock = MissionClock() if clock is None else None
        self.clock = clock or self._clock
        self.progress = ActionProgress()
        self._pose: tuple[float, float] | None = None  # map mode: the latest feedback pose
        self.feedback: dict = {}

    # ------------------------------------------------------------------ protocol
    async def start(self) -> None:
        await self.port.start()
        if self._clock is not None:
            self._clock.start()

    async def execute(self, action: Action) -> None:
        with self.progress.track(action):
            try:
                if action.kind == MOVE:
                    await self._drive(action)
                elif action.kind in (ALLOW_TAKEOFF, ALLOW_LAND, RECOVER):
                    self._check_at(action)
                else:
                    raise ExecutionError(f"{action.kind} (ins_id {action.ins_id}) is not a UGV primitive")
            except asyncio.CancelledError:
                await self.port.cancel()  # the robot stops
                raise

    async def recharge(self, seconds: float) -> None:
        raise ExecutionError("recharge: the UGV carries the charger; only the UAV recharges")

    def telemetry(self) -> Telemetry:
        x, y = self.position() or (math.nan, math.nan)
        return Telemetry("ugv", self.clock(), x, y, None, self.progress.current, self.progress.completed, None)

    async def close(self) -> None:
        await self.port.cancel()
        await self.port.close()

    # ------------------------------------------------------------------ helpers
    def position(self) -> tuple[float, float] | None:
        """The robot's local ``(x, y)``: from the GPS fix, else (map mode) the last feedback pose."""
        fix = self.port.fix()
        if fix is not None and self.frame.kind == "geodetic":
            return self.frame.to_local(*fix)
        return self._pose

    async def _drive(self, action: Action) -> None:
        here = self.position()
        yaw = math.atan2(action.y - here[1], action.x - here[0]) if here is not None else 0.0
        if self.mode == "gps":
            lat, lon = geodetic_of(self.frame, action.x, action.y)
            outcome = await self.port.follow_gps(lat, lon, yaw, self._on_feedback)
            if outcome.get("missed"):
                outcome = {**outcome, "status": STATUS_ABORTED}
        else:
            outcome = await self.port.navigate_to(action.x, action.y, yaw, self._on_feedback)
        if outcome.get("status") != STATUS_SUCCEEDED:
            status = _STATUS.get(outcome.get("status"), f"status {outcome.get('status')}")
            detail = f": {outcome['error']}" if outcome.get("error") else ""
            raise ExecutionError(f"move_to_location (ins_id {action.ins_id}) to {action.node}: Nav2 goal "
                                 f"{status}{detail}")

    def _on_feedback(self, feedback: dict) -> None:
        self.feedback = feedback
        if "x" in feedback and "y" in feedback:
            self._pose = (float(feedback["x"]), float(feedback["y"]))

    def _check_at(self, action: Action) -> None:
        here = self.position()
        if here is None:
            return  # no position source: trust the last goal's success
        off = math.hypot(action.x - here[0], action.y - here[1])
        if off > self.position_tolerance_m:
            raise ExecutionError(f"{action.kind} (ins_id {action.ins_id}): the UGV is {off:.1f} m from "
                                 f"{action.node}, more than {self.position_tolerance_m:g} m")


# ---------------------------------------------------------------------------- the ROS side
def _quaternion(yaw: float) -> tuple[float, float, float, float]:
    """``(x, y, z, w)`` of a rotation by ``yaw`` about the vertical (ENU)."""
    return 0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)


class RclpyNav2:
    """:class:`Nav2Port` on rclpy: action clients ``follow_gps_waypoints`` and ``navigate_to_pose``.

    rclpy, nav2_msgs, geographic_msgs, geometry_msgs and sensor_msgs come with a ROS 2 (Jazzy or
    newer, where Nav2 has ``FollowGPSWaypoints``) installation: source it before running. A
    background thread spins the node; results and feedback come back to the event loop.
    """

    def __init__(self, *, node_name: str = "coroute_ugv", fix_topic: str = "/gps/fix",
                 server_timeout_s: float = 30.0):
        self.node_name, self.fix_topic, self.server_timeout_s = node_name, fix_topic, server_timeout_s
        self._fix: tuple[float, float] | None = None
        self._goal = None
        self._ready: dict[str, bool] = {}
        self._stop = threading.Event()

    async def start(self) -> None:
        try:
            import rclpy
            from nav2_msgs.action import FollowGPSWaypoints, NavigateToPose
            from rclpy.action import ActionClient
            from rclpy.executors import SingleThreadedExecutor
            from sensor_msgs.msg import NavSatFix
        except ImportError:
            raise ImportError(NAV2_MISSING) from None
        if not rclpy.ok():
            rclpy.init()
        self._rclpy = rclpy
        self.node = rclpy.create_node(self.node_name)
        self.node.create_subscription(NavSatFix, self.fix_topic, self._on_fix, 10)
        self._gps = ActionClient(self.node, FollowGPSWaypoints, "follow_gps_waypoints")
        self._pose = ActionClient(self.node, NavigateToPose, "navigate_to_pose")
        self._executor = SingleThreadedExecutor()
        self._executor.add_node(self.node)
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()
        loop = asyncio.get_running_loop()
        for client, name in ((self._gps, "follow_gps_waypoints"), (self._pose, "navigate_to_pose")):
            self._ready[name] = await loop.run_in_executor(
                None, lambda c=client: bool(c.wait_for_server(timeout_sec=self.server_timeout_s)))
        if not any(self._ready.values()):
            raise ExecutionError(f"no Nav2 action server (follow_gps_waypoints, navigate_to_pose) came up within "
                                 f"{self.server_timeout_s:g} s: is Nav2 running?")

    def _spin(self) -> None:
        while not self._stop.is_set():
            self._executor.spin_once(timeout_sec=0.05)

    def _on_fix(self, msg) -> None:
        if math.isfinite(msg.latitude) and math.isfinite(msg.longitude):
            self._fix = (float(msg.latitude), float(msg.longitude))

    def fix(self) -> tuple[float, float] | None:
        return self._fix

    async def follow_gps(self, lat, lon, yaw, on_feedback) -> dict:
        from geographic_msgs.msg import GeoPose
        from nav2_msgs.action import FollowGPSWaypoints

        pose = GeoPose()
        pose.position.latitude, pose.position.longitude, pose.position.altitude = float(lat), float(lon), 0.0
        pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = _quaternion(yaw)
        goal = FollowGPSWaypoints.Goal()
        goal.gps_poses = [pose]
        result = await self._run(self._gps, goal,
                                 lambda fb: on_feedback({"current_waypoint": int(fb.current_waypoint)}))
        missed = list(getattr(result.result, "missed_waypoints", []))
        return {"status": result.status, "missed": missed, "error": getattr(result.result, "error_msg", "")}

    async def navigate_to(self, x, y, yaw, on_feedback) -> dict:
        from geometry_msgs.msg import PoseStamped
        from nav2_msgs.action import NavigateToPose

        target = PoseStamped()
        target.header.frame_id = "map"
        target.pose.position.x, target.pose.position.y = float(x), float(y)
        q = _quaternion(yaw)
        target.pose.orientation.x, target.pose.orientation.y, target.pose.orientation.z = q[:3]
        target.pose.orientation.w = q[3]
        goal = NavigateToPose.Goal()
        goal.pose = target

        def feedback(fb) -> None:
            p = fb.current_pose.pose.position
            on_feedback({"x": p.x, "y": p.y, "distance_remaining": float(fb.distance_remaining)})

        result = await self._run(self._pose, goal, feedback)
        return {"status": result.status, "error": getattr(result.result, "error_msg", "")}

    async def _run(self, client, goal, on_feedback):
        name = "follow_gps_waypoints" if client is self._gps else "navigate_to_pose"
        if not self._ready.get(name):
            raise ExecutionError(f"Nav2's {name} action server is not running (Jazzy or newer has "
                                 "follow_gps_waypoints)")
        loop = asyncio.get_running_loop()

        def deliver(fb_msg) -> None:  # called on the spin thread
            loop.call_soon_threadsafe(on_feedback, fb_msg.feedback)

        handle = await _awaitable(loop, client.send_goal_async(goal, feedback_callback=deliver))
        if not handle.accepted:
            raise ExecutionError("Nav2 rejected the goal")
        self._goal = handle
        try:
            return await _awaitable(loop, handle.get_result_async())
        finally:
            self._goal = None

    async def cancel(self) -> None:
        if self._goal is not None:
            await _awaitable(asyncio.get_running_loop(), self._goal.cancel_goal_async())
            self._goal = None

    async def close(self) -> None:
        self._stop.set()
        if getattr(self, "_thread", None) is not None:
            self._thread.join(timeout=5)
            self.node.destroy_node()


def _awaitable(loop: asyncio.AbstractEventLoop, ros_future) -> asyncio.Future:
    """An asyncio future resolved when an rclpy future completes (on the spin thread)."""
    future = loop.create_future()

    def done(f) -> None:
        loop.call_soon_threadsafe(lambda: future.done() or future.set_result(f.result()))

    ros_future.add_done_callback(done)
    return future
