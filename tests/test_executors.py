"""The MAVSDK and Nav2 executors, translated against fakes that record every call.

Neither PX4 nor ROS 2 runs here. The MAVSDK fake is a ``System`` with the methods the
executor calls and a point-mass vehicle that follows the velocity setpoints; its clock and
``sleep`` are simulated, so a sortie takes no real time. The Nav2 executor is tested through
a fake port, and :class:`RclpyNav2` itself through fake ``rclpy`` / message modules.
"""

from __future__ import annotations

import asyncio
import math
import sys
import types
from types import SimpleNamespace

import pytest

from coroute.actions import ALLOW_LAND, ALLOW_TAKEOFF, EMERGENCY_LAND, LAND, MOVE, RECOVER, TAKEOFF, Action
from coroute.executors import ArrivalRule, MavsdkExecutor, Nav2Executor, RclpyNav2, velocity_command
from coroute.executors.arrival import bearing_deg
from coroute.io.coords import geodetic_of
from coroute.mission.executor import ExecutionError, Executor
from coroute.model import Frame

FRAME = Frame("geodetic", 47.397742, 8.545594)


def run(coro, timeout=20):
    return asyncio.run(asyncio.wait_for(coro, timeout))


# ---------------------------------------------------------------------------- arrival rule, controller
def test_arrival_rule_needs_the_dwell():
    rule = ArrivalRule(threshold_m=0.5, dwell_s=1.0)
    assert not rule.update(0.4, 0.0) and not rule.update(0.3, 0.9)
    assert not rule.update(0.6, 1.0)  # out again: the dwell restarts
    assert not rule.update(0.2, 1.5) and rule.update(0.1, 2.5)
    with pytest.raises(ValueError, match="threshold_m"):
        ArrivalRule(threshold_m=0)


def test_velocity_command_caps_speed_and_keeps_direction():
    assert velocity_command(3.0, 4.0, 0.0, gain=1.0, max_speed_mps=10, max_climb_mps=1) == (3.0, 4.0, 0.0)
    vn, ve, vd = velocity_command(30.0, 40.0, -5.0, gain=1.0, max_speed_mps=2.0, max_climb_mps=0.5)
    assert (vn, ve, vd) == pytest.approx((1.2, 1.6, -0.5))
    assert bearing_deg(0, 1) == 90.0 and bearing_deg(-1, 0) == 180.0


# ---------------------------------------------------------------------------- MAVSDK fake
class FakeVelocity(SimpleNamespace):
    def __init__(self, north_m_s, east_m_s, down_m_s, yaw_deg):
        super().__init__(north_m_s=north_m_s, east_m_s=east_m_s, down_m_s=down_m_s, yaw_deg=yaw_deg)


class FakeVehicle:
    """A point mass in the frame's local metres that follows offboard velocities, climbs and lands."""

    def __init__(self, x=0.0, y=0.0, follows=True):
        self.x, self.y, self.alt, self.v = x, y, 0.0, (0.0, 0.0, 0.0)
        self.offboard = self.armed = self.climbing = self.landing = False
        self.takeoff_alt, self.percent, self.follows, self.t = 2.5, 80.0, follows, 0.0

    @property
    def in_air(self) -> bool:
        return self.alt > 0.0

    def step(self, dt: float) -> None:
        self.t += dt
        if self.climbing:
            self.alt = min(self.takeoff_alt, self.alt + 1.0 * dt)
            self.climbing = self.alt < self.takeoff_alt
        elif self.landing:
            self.alt = max(0.0, self.alt - 1.0 * dt)
            self.landing = self.alt > 0.0
            self.armed = self.armed and self.alt > 0.0
        elif self.offboard and self.follows:
            vn, ve, vd = self.v
            self.x, self.y, self.alt = self.x + ve * dt, self.y + vn * dt, max(0.0, self.alt - vd * dt)
        self.percent -= 0.01 * dt


class FakeSystem:
    """The parts of mavsdk.System the executor uses; every call is recorded in ``calls``."""

    def __init__(self, vehicle: FakeVehicle, connects: bool = True, refuse: str | None = None):
        self.vehicle, self.calls, self.connects, self.refuse = vehicle, [], connects, refuse
        v, calls = vehicle, self.calls

        async def record(name, *args, **kwargs):
            calls.append((name, args, kwargs))
            if name == self.refuse:
                raise RuntimeError(f"COMMAND_DENIED: {name}")

        async def set_takeoff_altitude(alt):
            await record("action.set_takeoff_altitude", alt)
            v.takeoff_alt = alt

        async def arm():
            await record("action.arm")
            v.armed = True

        async def takeoff():
            await record("action.takeoff")
            v.climbing = True

        async def land():
            await record("action.land")
            v.landing, v.offboard = True, False

        async def hold():
            await record("action.hold")

        async def start():
            await record("offboard.start")
            v.offboard = True

        async def stop():
            await record("offboard.stop")
            v.offboard = False

        async def set_velocity_ned(sp):
            await record("offboard.set_velocity_ned", sp)
            v.v = (sp.north_m_s, sp.east_m_s, sp.down_m_s)

        async def connect(system_address=None):
            await record("connect", system_address=system_address)

        async def stream(make):
            while True:
                yield make()
                await asyncio.sleep(0)

        async def connection_state():
            while True:
                yield SimpleNamespace(is_connected=self.connects)
                await asyncio.sleep(0.005)

        def position():
            def sample():
                lat, lon = FRAME.to_geodetic(v.x, v.y)
                return SimpleNamespace(latitude_deg=lat, longitude_deg=lon, absolute_altitude_m=488 + v.alt,
                                       relative_altitude_m=v.alt)
            return stream(sample)

        self.connect = connect
        self.action = SimpleNamespace(set_takeoff_altitude=set_takeoff_altitude, arm=arm, takeoff=takeoff, land=land,
                                      hold=hold)
        self.offboard = SimpleNamespace(start=start, stop=stop, set_velocity_ned=set_velocity_ned)
        self.core = SimpleNamespace(connection_state=connection_state)
        self.telemetry = SimpleNamespace(
            position=position,
            battery=lambda: stream(lambda: SimpleNamespace(remaining_percent=v.percent)),
            in_air=lambda: stream(lambda: v.in_air),
            health=lambda: stream(lambda: SimpleNamespace(is_global_position_ok=True, is_home_position_ok=True)))

    def names(self) -> list[str]:
        return [c[0] for c in self.calls]


def mavsdk_executor(vehicle=None, **options):
    vehicle = vehicle or FakeVehicle(x=2.0, y=2.0)
    system = FakeSystem(vehicle, **{k: options.pop(k) for k in ("connects", "refuse") if k in options})

    async def sleep(dt):
        vehicle.step(dt)
        for _ in range(3):
            await asyncio.sleep(0)

    api = SimpleNamespace(System=lambda: system, VelocityNedYaw=FakeVelocity)
    executor = MavsdkExecutor(FRAME, altitude_m=2.5, speed_mps=1.0, battery_j=30_000.0, hover_dwell_s=0.5,
                              arrival=ArrivalRule(0.3, 0.5), clock=lambda: vehicle.t, sleep=sleep, api=api,
                              **options)
    return executor, system, vehicle


def act(kind, ins_id, x, y, node="R0", t=0.0):
    return Action(kind, ins_id, node, x, y, t)


def test_mavsdk_flies_a_sortie():
    executor, system, vehicle = mavsdk_executor()
    assert isinstance(executor, Executor)
    arrivals = []

    async def sortie():
        executor.on_arrival = arrivals.append
        await executor.start()
        await executor.execute(act(TAKEOFF, 1, 2.0, 2.0))
        assert vehicle.alt == pytest.approx(2.5) and executor.telemetry().airborne is True
        await executor.execute(act(MOVE, 2, 18.3, 5.3, "A4"))
        here = (vehicle.x, vehicle.y)
        await executor.execute(act(LAND, 3, 14.0, 2.0, "R1"))
        report = executor.telemetry()
        await executor.close()
        return here, report

    here, report = run(sortie())
    assert math.dist(here, (18.3, 5.3)) < 0.3
    assert math.dist((vehicle.x, vehicle.y), (14.0, 2.0)) < 0.3 and vehicle.alt == 0.0
    assert [a.ins_id for a in arrivals] == [2]
    names = system.names()
    assert system.calls[0] == ("connect", (), {"system_address": "udpin://0.0.0.0:14540"})
    assert names[1:4] == ["action.set_takeoff_altitude", "action.arm", "action.takeoff"]
    assert system.calls[1][1] == (2.5,)
    first_offboard = names.index("offboard.start")
    assert names[first_offboard - 1] == "offboard.set_velocity_ned"  # a setpoint before offboard starts
    assert names[-2:] == ["offboard.stop", "action.land"]
    setpoints = [c[1][0] for c in system.calls if c[0] == "offboard.set_velocity_ned"]
    assert max(math.hypot(s.north_m_s, s.east_m_s) for s in setpoints) <= 1.0 + 1e-12  # the plan's speed
    towards = setpoints[2]  # on the way to A4, from (2, 2): north-east-east
    assert towards.yaw_deg == pytest.approx(bearing_deg(5.3 - 2.0, 18.3 - 2.0), abs=1.0)
    # Telemetry -> the report: local metres, energy from the battery percentage, completion flags.
    assert (report.x, report.y) == pytest.approx((vehicle.x, vehicle.y), abs=1e-6)
    assert report.energy_j == pytest.approx(30_000 * vehicle.percent / 100, rel=1e-3)
    assert report.completed == 3 and report.ins_id is None and report.airborne is False


def test_mavsdk_arrival_waits_for_the_dwell():
    executor, system, vehicle = mavsdk_executor(vehicle=FakeVehicle(x=0.0, y=0.0))
    executor.arrival = ArrivalRule(threshold_m=0.3, dwell_s=2.0)

    async def go():
        await executor.start()
        await executor.execute(act(TAKEOFF, 1, 0.0, 0.0))
        start = vehicle.t
        await executor.execute(act(MOVE, 2, 0.0, 0.1, "A0"))  # already within the threshold
        return vehicle.t - start

    assert run(go()) >= 2.0


def test_mavsdk_cancel_leaves_the_uav_hovering():
    executor, system, vehicle = mavsdk_executor()

    async def go():
        await executor.start()
        await executor.execute(act(TAKEOFF, 1, 2.0, 2.0))
        task = asyncio.create_task(executor.execute(act(MOVE, 2, 40.0, 40.0, "A9")))
        while vehicle.t < 5.0:
            await asyncio.sleep(0)
        task.cancel()
        with pytest.raises(asyncio.CancelledError):
            await task
        return executor.telemetry()

    report = run(go())
    last = [c[1][0] for c in system.calls if c[0] == "offboard.set_velocity_ned"][-1]
    assert (last.north_m_s, last.east_m_s, last.down_m_s) == (0.0, 0.0, 0.0)
    assert report.ins_id is None and report.completed == 1


def test_mavsdk_refusals_and_timeouts_are_execution_errors():
    executor, system, _ = mavsdk_executor(refuse="action.arm")

    async def arm_refused():
        await executor.start()
        await executor.execute(act(TAKEOFF, 1, 2.0, 2.0))

    with pytest.raises(ExecutionError, match=r"takeoff_from_UGV \(ins_id 1, R0\): RuntimeError: COMMAND_DENIED"):
        run(arm_refused())
    stuck, _, _ = mavsdk_executor(vehicle=FakeVehicle(x=2.0, y=2.0, follows=False), min_timeout_s=5.0)

    async def never_arrives():
        await stuck.start()
        await stuck.execute(act(TAKEOFF, 1, 2.0, 2.0))
        await stuck.execute(act(MOVE, 2, 10.0, 2.0, "A1"))

    with pytest.raises(ExecutionError, match=r"move_to_location \(ins_id 2\) to A1: still 8.0 m away after 24 s"):
        run(never_arrives())
    offline, _, _ = mavsdk_executor(connects=False, connect_timeout_s=0.1)
    with pytest.raises(ExecutionError, match="no PX4 at udpin://0.0.0.0:14540"):
        run(offline.start())
    with pytest.raises(ValueError, match="needs a geodetic frame"):
        MavsdkExecutor(Frame())


def test_mavsdk_emergency_land_where_it_is():
    executor, system, vehicle = mavsdk_executor()

    async def go():
        await executor.start()
        await executor.execute(act(TAKEOFF, 1, 2.0, 2.0))
        await executor.execute(Action(EMERGENCY_LAND, 2, None, 2.0, 2.0, 10.0))

    run(go())
    assert system.names()[-2:] == ["offboard.stop", "action.land"] and vehicle.alt == 0.0


# ---------------------------------------------------------------------------- Nav2, through a fake port
class FakePort:
    """Records each goal; a goal succeeds (the robot is then at it) unless ``outcome`` says otherwise."""

    def __init__(self, fix=None, outcome=None):
        self.calls, self._fix, self.outcome = [], fix, outcome

    async def start(self):
        self.calls.append(("start",))

    async def follow_gps(self, lat, lon, yaw, on_feedback):
        self.calls.append(("follow_gps", lat, lon, yaw))
        on_feedback({"current_waypoint": 0})
        if self.outcome is None:
            self._fix = (lat, lon)
        return self.outcome or {"status": 4, "missed": [], "error": ""}

    async def navigate_to(self, x, y, yaw, on_feedback):
        self.calls.append(("navigate_to", x, y, yaw))
        on_feedback({"x": x, "y": y, "distance_remaining": 0.0})
        return self.outcome or {"status": 4, "error": ""}

    async def cancel(self):
        self.calls.append(("cancel",))

    def fix(self):
        return self._fix

    async def close(self):
        self.calls.append(("close",))


def test_nav2_gps_leg_sends_one_goal_per_road_node():
    port = FakePort(fix=FRAME.to_geodetic(2.0, 2.0))
    executor = Nav2Executor(FRAME, port=port, clock=lambda: 0.0)
    assert isinstance(executor, Executor)
    leg = [act(ALLOW_TAKEOFF, 1, 2.0, 2.0), act(MOVE, 5, 14.0, 2.0, "N1"), act(MOVE, 6, 26.0, 2.0, "R2"),
           act(MOVE, 7, 26.0, 16.0, "R5"), act(ALLOW_LAND, 8, 26.0, 16.0, "R5")]

    async def go():
        await executor.start()
        reports = []
        for a in leg:
            await executor.execute(a)
            reports.append(executor.telemetry())
        await executor.close()
        return reports

    reports = run(go())
    goals = [c for c in port.calls if c[0] == "follow_gps"]
    assert len(goals) == 3
    for (_, lat, lon, yaw), a, heading in zip(goals, leg[1:4], (0.0, 0.0, math.pi / 2), strict=True):
        assert (lat, lon) == geodetic_of(FRAME, a.x, a.y)
        assert yaw == pytest.approx(heading, abs=1e-6)
    assert [r.completed for r in reports] == [1, 5, 6, 7, 8]
    assert (reports[-1].x, reports[-1].y) == pytest.approx((26.0, 16.0), abs=1e-6)
    assert port.calls[-2:] == [("cancel",), ("close",)]


def test_nav2_map_mode_needs_no_gps_and_reports_feedback_poses():
    port = FakePort()
    executor = Nav2Executor(Frame(), mode="map", port=port, clock=lambda: 3.0)
    run(executor.execute(act(MOVE, 2, 10.0, 5.0, "N1")))
    assert port.calls == [("navigate_to", 10.0, 5.0, 0.0)]
    report = executor.telemetry()
    assert (report.x, report.y, report.time_s, report.completed) == (10.0, 5.0, 3.0, 2)
    with pytest.raises(ValueError, match="GPS goals need a geodetic frame"):
        Nav2Executor(Frame(), port=port)


@pytest.mark.parametrize("outcome, message", [
    ({"status": 6, "error": "planner failed"}, "Nav2 goal aborted: planner failed"),
    ({"status": 4, "missed": [0], "error": ""}, "Nav2 goal aborted"),
    ({"status": 5, "error": ""}, "Nav2 goal canceled"),
])
def test_nav2_failed_goals_are_execution_errors(outcome, message):
    executor = Nav2Executor(FRAME, port=FakePort(outcome=outcome), clock=lambda: 0.0)
    with pytest.raises(ExecutionError, match=f"move_to_location \\(ins_id 4\\) to N1: {message}"):
        run(executor.execute(act(MOVE, 4, 14.0, 2.0, "N1")))
    assert executor.telemetry().ins_id is None and executor.telemetry().completed == 0


def test_nav2_allows_only_at_its_node_and_cancels_on_replan():
    port = FakePort(fix=FRAME.to_geodetic(5.0, 2.0))
    executor = Nav2Executor(FRAME, port=port, position_tolerance_m=1.0, clock=lambda: 0.0)
    with pytest.raises(ExecutionError, match=r"allow_land_on_UGV \(ins_id 3\): the UGV is 3.0 m from R0"):
        run(executor.execute(act(ALLOW_LAND, 3, 2.0, 2.0)))
    run(executor.execute(act(RECOVER, 4, 5.5, 2.0, "N1")))

    class SlowPort(FakePort):
        async def follow_gps(self, lat, lon, yaw, on_feedback):
            self.calls.append(("follow_gps", lat, lon, yaw))
            await asyncio.sleep(10)

    slow = SlowPort(fix=FRAME.to_geodetic(0.0, 0.0))
    executor = Nav2Executor(FRAME, port=slow, clock=lambda: 0.0)

    async def replan():
        task = asyncio.create_task(executor.execute(act(MOVE, 5, 14.0, 2.0, "N1")))
        await asyncio.sleep(0.01)
        task.cancel()
        with pytest.raises(asyncio.CancelledError):
            await task

    run(replan())
    assert slow.calls[-1] == ("cancel",)
    with pytest.raises(ExecutionError, match="only the UAV recharges"):
        run(executor.recharge(30))


# ---------------------------------------------------------------------------- RclpyNav2 on fake ROS modules
class _Msg(SimpleNamespace):
    pass


def _point():
    return _Msg(x=0.0, y=0.0, z=0.0)


def _quat():
    return _Msg(x=0.0, y=0.0, z=0.0, w=1.0)


class _Done:
    """An rclpy-like future that is already done."""

    def __init__(self, value):
        self.value = value

    def result(self):
        return self.value

    def add_done_callback(self, callback):
        callback(self)


@pytest.fixture
def fake_ros(monkeypatch):
    log = SimpleNamespace(goals=[], subscriptions=[], servers=[], inited=[])

    class ActionClient:
        def __init__(self, node, action_type, name):
            self.name, self.type = name, action_type
            log.servers.append(name)

        def wait_for_server(self, timeout_sec=None):
            return True

        def send_goal_async(self, goal, feedback_callback=None):
            log.goals.append((self.name, goal))
            feedback = (_Msg(current_waypoint=0) if self.name == "follow_gps_waypoints" else
                        _Msg(current_pose=_Msg(pose=_Msg(position=_Msg(x=1.5, y=2.5, z=0.0))), distance_remaining=3.0))
            feedback_callback(_Msg(feedback=feedback))
            result = _Msg(status=4, result=_Msg(missed_waypoints=[], error_msg=""))
            return _Done(_Msg(accepted=True, get_result_async=lambda: _Done(result),
                              cancel_goal_async=lambda: _Done(None)))

    class Node:
        def create_subscription(self, msg_type, topic, callback, depth):
            log.subscriptions.append((msg_type, topic, callback))

        def destroy_node(self):
            log.inited.append("destroyed")

    class SingleThreadedExecutor:
        def add_node(self, node):
            pass

        def spin_once(self, timeout_sec=None):
            import time

            time.sleep(0.005)

    rclpy = types.ModuleType("rclpy")
    rclpy.ok = lambda: bool(log.inited)
    rclpy.init = lambda: log.inited.append("init")
    rclpy.create_node = lambda name: Node()
    action = types.ModuleType("rclpy.action")
    action.ActionClient = ActionClient
    executors = types.ModuleType("rclpy.executors")
    executors.SingleThreadedExecutor = SingleThreadedExecutor
    nav2_action = types.ModuleType("nav2_msgs.action")
    nav2_action.FollowGPSWaypoints = SimpleNamespace(Goal=lambda: _Msg(gps_poses=[], number_of_loops=0))
    nav2_action.NavigateToPose = SimpleNamespace(Goal=lambda: _Msg(pose=None, behavior_tree=""))
    geographic = types.ModuleType("geographic_msgs.msg")
    geographic.GeoPose = lambda: _Msg(position=_Msg(latitude=0.0, longitude=0.0, altitude=0.0), orientation=_quat())
    geometry = types.ModuleType("geometry_msgs.msg")
    geometry.PoseStamped = lambda: _Msg(header=_Msg(frame_id=""), pose=_Msg(position=_point(), orientation=_quat()))
    sensor = types.ModuleType("sensor_msgs.msg")
    sensor.NavSatFix = type("NavSatFix", (), {})
    for name, module in {"rclpy": rclpy, "rclpy.action": action, "rclpy.executors": executors,
                         "nav2_msgs": types.ModuleType("nav2_msgs"), "nav2_msgs.action": nav2_action,
                         "geographic_msgs": types.ModuleType("geographic_msgs"), "geographic_msgs.msg": geographic,
                         "geometry_msgs": types.ModuleType("geometry_msgs"), "geometry_msgs.msg": geometry,
                         "sensor_msgs": types.ModuleType("sensor_msgs"), "sensor_msgs.msg": sensor}.items():
        monkeypatch.setitem(sys.modules, name, module)
    return log


def test_rclpy_adapter_builds_the_nav2_goals(fake_ros):
    port = RclpyNav2(fix_topic="/fix")
    feedback = []

    async def go():
        await port.start()
        (_, topic, on_fix) = fake_ros.subscriptions[0]
        on_fix(_Msg(latitude=47.3978, longitude=8.5457))
        gps = await port.follow_gps(47.3979, 8.5458, math.pi / 2, feedback.append)
        pose = await port.navigate_to(12.0, -3.0, math.pi, feedback.append)
        await asyncio.sleep(0)  # feedback arrives through the event loop
        await port.close()
        return topic, gps, pose

    topic, gps, pose = run(go())
    assert topic == "/fix" and port.fix() == (47.3978, 8.5457) and fake_ros.inited[0] == "init"
    assert fake_ros.servers == ["follow_gps_waypoints", "navigate_to_pose"]
    (name, goal), (name2, goal2) = fake_ros.goals
    assert name == "follow_gps_waypoints" and len(goal.gps_poses) == 1
    p = goal.gps_poses[0]
    assert (p.position.latitude, p.position.longitude) == (47.3979, 8.5458)
    assert (p.orientation.z, p.orientation.w) == pytest.approx((math.sin(math.pi / 4), math.cos(math.pi / 4)))
    assert name2 == "navigate_to_pose" and goal2.pose.header.frame_id == "map"
    assert (goal2.pose.pose.position.x, goal2.pose.pose.position.y) == (12.0, -3.0)
    assert gps == {"status": 4, "missed": [], "error": ""} and pose["status"] == 4
    assert {"current_waypoint": 0} in feedback
    assert {"x": 1.5, "y": 2.5, "distance_remaining": 3.0} in feedback


def test_rclpy_missing_is_a_clear_import_error(monkeypatch):
    monkeypatch.setitem(sys.modules, "rclpy", None)
    with pytest.raises(ImportError, match="source a ROS 2 Jazzy"):
        run(RclpyNav2().start())


# ---------------------------------------------------------------------------- one vehicle alone
def test_run_alone_flies_the_field_plan_with_its_recharges():
    from pathlib import Path

    from coroute.actions import plan_actions
    from coroute.executors import run_alone
    from coroute.io import read_action_plans, read_state

    root = Path(__file__).resolve().parents[1]
    instance = read_state(root / "instances" / "field" / "field-0000.yaml")
    plan = read_action_plans(instance, root / "tests/fixtures/field/field-0000.uav.yaml",
                             root / "tests/fixtures/field/field-0000.ugv.yaml")
    actions = plan_actions(instance, plan)
    executor, system, vehicle = mavsdk_executor(vehicle=FakeVehicle(x=2.0, y=2.0))
    recharges = []
    recharge = executor.recharge

    async def record(seconds):
        recharges.append(seconds)
        await recharge(seconds)

    executor.recharge = record
    done = []
    reports = run(run_alone(executor, actions.uav, lambda a, t: done.append((a.ins_id, t.completed))))
    assert [i for i, _ in done] == [a.ins_id for a in actions.uav] == [i for _, i in done]
    assert recharges == [pytest.approx(30.0)]  # landing at 76 s, next take-off planned at 106 s
    visits = [a for a in actions.uav if a.kind == MOVE]
    assert len([c for c in system.calls if c[0] == "action.takeoff"]) == 2 and len(visits) == 6
    assert reports[-1].airborne is False and system.names()[-1] == "action.land"
    # Nav2 alone on the same plan's UGV actions: one goal per road node after each start.
    port = FakePort(fix=FRAME.to_geodetic(2.0, 2.0))
    run(run_alone(Nav2Executor(FRAME, port=port, clock=lambda: 0.0), actions.ugv))
    assert [c[0] for c in port.calls].count("follow_gps") == sum(a.kind == MOVE for a in actions.ugv) == 4


def test_cli_fly_without_mavsdk_says_how_to_install(capsys, monkeypatch):
    from pathlib import Path

    from coroute.cli import main

    monkeypatch.setitem(sys.modules, "mavsdk", None)
    root = Path(__file__).resolve().parents[1]
    fixtures = root / "tests" / "fixtures" / "field"
    args = ["fly", str(root / "instances/field/field-0000.yaml"), str(fixtures / "field-0000.uav.yaml"),
            str(fixtures / "field-0000.ugv.yaml"), "--vehicle", "uav"]
    assert main(args) == 2
    assert "origin: mission 'field-0000' is planar" in capsys.readouterr().err
    assert main([*args, "--origin", "47.397742,8.545594"]) == 2
    assert capsys.readouterr().err.strip() == ("coroute: error: the MAVSDK executor needs MAVSDK-Python 3: "
                                               "pip install 'coroute[mavsdk]'")


def test_field_modules_import_without_their_optional_stacks():
    import subprocess

    code = ("import sys, coroute, coroute.io.export, coroute.coverage, coroute.osm, coroute.detect, "
            "coroute.executors, coroute.field_cli; "
            "print(sorted(m for m in ('shapely', 'jsonschema', 'mavsdk', 'rclpy', 'torch', 'ortools') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True)
    assert out.stdout.strip() == "[]"


# ---------------------------------------------------------------------- coroute mission agent --executor
def test_mission_agent_hardware_executors_say_what_is_missing_in_one_line(capsys, monkeypatch):
    from coroute.cli import main

    monkeypatch.setitem(sys.modules, "mavsdk", None)
    monkeypatch.setitem(sys.modules, "rclpy", None)
    for argv, message in [
        (["--vehicle", "uav", "--executor", "mavsdk"], "the MAVSDK executor needs MAVSDK-Python 3: pip install "
                                                       "'coroute[mavsdk]'"),
        (["--vehicle", "ugv", "--executor", "nav2"], "the Nav2 executor needs ROS 2 (rclpy, nav2_msgs)"),
        (["--vehicle", "ugv", "--executor", "mavsdk"], "the MAVSDK executor drives the UAV, not the UGV"),
        (["--vehicle", "uav", "--executor", "nav2"], "the Nav2 executor drives the UGV, not the UAV"),
        (["--vehicle", "uav", "--executor", "bogus"], "unknown executor 'bogus' (installed: mavsdk, nav2, sim)"),
        (["--vehicle", "uav", "--executor", "mavsdk", "--origin", "47"], "--origin: expected LAT,LON"),
        (["--vehicle", "uav", "--executor", "mavsdk", "--vehicle-state", "v.json"], "--vehicle-state is the sim"),
    ]:
        assert main(["mission", "agent", "--connect-timeout", "1", *argv]) == 2
        err = capsys.readouterr().err
        assert err.startswith("coroute: error: ") and message in err and err.count("\n") == 1, err


def test_the_agents_executor_factories_build_the_executors_from_the_mission(monkeypatch):
    """What the agent gets once the manager sends the mission: the stack's executor in the mission's
    frame (a planar mission placed at --origin), on the mission clock."""
    from coroute.executors import factories
    from coroute.io import read_state
    from coroute.io.export import ExportError
    from coroute.live import LiveState
    from coroute.mission.clock import MissionClock
    from coroute.mission.executor_registry import executor_factory

    monkeypatch.setattr(factories, "_installed", lambda module: True)
    start = LiveState.at_start(read_state("instances/field/field-0000.yaml"))
    clock = MissionClock(50.0)
    origin = (47.397742, 8.545594)
    uav = executor_factory("mavsdk", "uav", origin=origin, connect="udpin://0.0.0.0:14541", altitude_m=9.0)(
        start, clock, None)
    assert isinstance(uav, MavsdkExecutor) and (uav.frame.kind, uav.frame.lat0, uav.frame.lon0) == ("geodetic", *origin)
    assert (uav.system_address, uav.altitude_m, uav.clock) == ("udpin://0.0.0.0:14541", 9.0, clock)
    assert (uav.speed_mps, uav.battery_j) == (start.instance.uav.speed_mps, start.instance.uav.battery_j)
    ugv = executor_factory("nav2", "ugv", mode="map")(start, clock, None)
    assert isinstance(ugv, Nav2Executor) and ugv.frame == start.instance.frame and ugv.clock is clock
    with pytest.raises(ExportError, match="origin"):  # GPS goals for a planar mission need its origin
        executor_factory("nav2", "ugv", mode="gps")(start, clock, None)
