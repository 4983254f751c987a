"""The proactive replanner and its disturbance estimate, on synthetic telemetry and hand-built states."""

from __future__ import annotations

import math

import numpy as np
import pytest

from coroute.actions import LAND, MOVE, TAKEOFF
from coroute.live import Docked, LiveState, Telemetry, UGVState
from coroute.replan.estimate import DisturbanceEstimate
from coroute.replan.rarp import rarp
from coroute.replanner import Trigger, get_replanner
from tests.test_rarp import at_a0, live_state, plans, tiny


def samples(legs, *, speed_mps: float, wind=(0.0, 0.0), hz: float = 1.0, gps=None):
    """Samples of a UAV flying the headings ``legs`` ((angle, seconds) pairs) at airspeed ``speed_mps`` plus
    the along-track ``wind``, one action (ins_id) per leg."""
    t, x, y = 0.0, 0.0, 0.0
    for ins_id, (angle, seconds) in enumerate(legs, start=1):
        ux, uy = math.cos(angle), math.sin(angle)
        speed = speed_mps + wind[0] * ux + wind[1] * uy
        for k in range(int(seconds * hz) + 1):
            dt = k / hz
            px, py = x + speed * ux * dt, y + speed * uy * dt
            if gps is not None:
                px, py = px + gps.normal(0, 0.3), py + gps.normal(0, 0.3)
            yield Telemetry("uav", t + dt, px, py, 1000.0, ins_id, ins_id - 1, True)
        t, x, y = t + seconds, x + speed * ux * seconds, y + speed * uy * seconds


def fly(estimate: DisturbanceEstimate, legs, *, ratio: float, **kw) -> None:
    for sample in samples(legs, speed_mps=ratio * estimate.v, **kw):
        estimate.observe(sample)


LEGS = [(0.0, 20), (math.pi / 2, 20), (math.pi, 20), (-math.pi / 2, 20), (math.pi / 4, 20)]


def test_the_estimate_learns_a_slower_cruise():
    e = DisturbanceEstimate(2.0, 1.0)
    assert e.speed_ratio == 1.0 and e.windows == 0
    fly(e, LEGS, ratio=0.85)
    assert e.speed_ratio == pytest.approx(0.85, abs=0.01)
    assert np.hypot(*e.wind) < 0.02
    assert e.planning_speed_mps() == pytest.approx(1.7, abs=0.03)


def test_the_estimate_separates_airspeed_from_a_steady_wind():
    e = DisturbanceEstimate(2.0, 1.0, forgetting=1.0)
    fly(e, LEGS * 2, ratio=0.9, wind=(0.3, -0.2))
    assert e.speed_ratio == pytest.approx(0.9, abs=0.01)
    assert e.wind == pytest.approx((0.3, -0.2), abs=0.02)
    # Into the wind is slower than with it; a round trip's speed is below the airspeed.
    assert e.speed(-1.0, 0.0) < e.speed(1.0, 0.0)
    assert e.planning_speed_mps() < 1.8


def test_noisy_positions_still_give_the_speed_and_a_spread_that_grows_with_the_flight():
    e = DisturbanceEstimate(2.0, 1.0)
    fly(e, LEGS * 3, ratio=0.85, gps=np.random.default_rng(3))
    assert e.speed_ratio == pytest.approx(0.85, abs=0.03)
    assert 0 < e.spread_s(20.0) < e.spread_s(80.0)
    assert e.path_spread_s([(0, 0), (30, 0), (30, 30)]) > 0


def test_hovering_and_docked_samples_are_not_flight():
    e = DisturbanceEstimate(2.0, 1.0)
    for k in range(30):  # hovering in place, then docked
        e.observe(Telemetry("uav", float(k), 5.0, 5.0, 1000.0, 7, 6, True))
        e.observe(Telemetry("uav", 30.0 + k, 5.0, 5.0, 1000.0, None, 7, False))
    assert e.windows == 0 and e.speed_ratio == 1.0


def test_the_ugv_pace_and_the_arrival_overhead():
    e = DisturbanceEstimate(2.0, 1.0)
    for k in range(40):
        e.observe(Telemetry("ugv", float(k), 0.8 * k, 0.0, None, 3, 2, None))
    assert e.ugv_ratio == pytest.approx(0.8, abs=1e-6)
    for _ in range(60):
        e.learn_leg(12.0, 11.0)
    assert e.overhead_s == pytest.approx(1.0, abs=0.05)
    assert e.timing().fly_s(0, 0, 10, 0) == pytest.approx(10 / e.speed(1, 0) + e.overhead_s)


@pytest.mark.parametrize("params", [{"window_s": 0}, {"forgetting": 0}, {"forgetting": 1.5}])
def test_bad_estimator_parameters(params):
    with pytest.raises(ValueError):
        DisturbanceEstimate(2.0, 1.0, **params)


# ----------------------------------------------------------------------------- the replanner
def taught(ratio: float = 0.85):
    """A proactive replanner that has watched the UAV (planned at 1 m/s) fly 100 s at ``ratio`` m/s."""
    replanner = get_replanner("proactive")
    for sample in samples(LEGS, speed_mps=ratio):
        replanner.observe(sample)
    return replanner


def test_proactive_trims_where_rarp_keeps_because_it_knows_the_uav_is_slower():
    """From A0 at 25 s, 60 s of nominal flight fit the 65 s left: RARP keeps. At 0.85 of the speed they
    take 70.6 s: the proactive replanner trims A2 at once."""
    assert rarp(at_a0(25.0)).phase == 1
    replanner = taught(0.85)
    ap = plans()
    state = live_state(25.0, UGVState("R1", "R2", 0.0, 6))
    r = replanner.replan(state, ap.uav, ap.ugv, Trigger("late", 25.0, "uav", 2, 3.0))
    assert r.changed and r.phase == 2 and r.trimmed == ("A2",)
    assert replanner.estimate.speed_ratio == pytest.approx(0.85, abs=0.02)
    move = r.uav.actions[0]
    assert move.kind == MOVE and move.node == "A1"
    # Its end times are predictions at the learned speed (20 m at 0.85 m/s), not the plan's 1 m/s.
    assert move.end_time_s - 25.0 == pytest.approx(20 / 0.85, rel=0.03)
    assert r.info["margin_s"] > 0


def test_proactive_keeps_what_fits_at_the_learned_speed():
    replanner = taught(1.0)
    ap = plans()
    state = live_state(10.0, UGVState("R1", "R2", 0.0, 6))
    r = replanner.replan(state, ap.uav, ap.ugv, Trigger("late", 10.0, "uav", 2, 1.5))
    assert not r.changed and r.phase == 1


def test_proactive_re_plans_the_rest_at_each_rendezvous_with_the_learned_speed():
    replanner = taught(0.85)
    ap = plans()
    instance = tiny()
    # Landed at R2 after sortie 1 (A0-A2 served), 20 J left: the 10 s recharge ends at 110 s.
    state = LiveState(instance, Docked("R2", 20.0), UGVState("R2"), clock_s=100.0,
                      served=frozenset({"A0", "A1", "A2"}), next_ins_id=8)
    rest_uav, rest_ugv = ap.uav.after(7), ap.ugv.after(7)
    r = replanner.replan(state, rest_uav, rest_ugv, Trigger("landed", 100.0, "uav", 7))
    assert r.changed and r.info["resolve"]
    first = r.uav.actions[0]
    assert first.kind == TAKEOFF and first.node == "R2" and first.end_time_s == pytest.approx(110.0)
    assert {a.node for a in r.uav.actions if a.kind == MOVE} == {"A3"}
    assert min(a.ins_id for a in r.uav.actions) >= 8
    assert r.info["planning_speed_mps"] == pytest.approx(0.85, abs=0.03)
    # A3 needs 94 s from R3 and back at 0.85 m/s: only the relaxed budget (95 s) reaches it.
    assert r.info["planning_alpha"] == 0.95
    # R2 -> A3 -> R3 (84.7 m) is beyond even that at the learned speed: a hop to R3 first, then R3 -> A3 -> R3.
    takeoffs = [a for a in r.uav.actions if a.kind == TAKEOFF]
    lands = [a for a in r.uav.actions if a.kind == LAND]
    assert [a.node for a in takeoffs] == ["R2", "R3"] and [a.node for a in lands] == ["R3", "R3"]
    speed = r.info["planning_speed_mps"]
    assert lands[0].end_time_s - takeoffs[0].end_time_s == pytest.approx(20 / speed, rel=1e-6)
    assert lands[1].end_time_s - takeoffs[1].end_time_s == pytest.approx(80 / speed, rel=1e-6)


def test_proactive_without_resolving_leaves_a_docked_uav_alone():
    replanner = get_replanner("proactive", resolve=False)
    ap = plans()
    state = LiveState(tiny(), Docked("R2", 20.0), UGVState("R2"), clock_s=100.0,
                      served=frozenset({"A0", "A1", "A2"}), next_ins_id=8)
    assert not replanner.replan(state, ap.uav.after(7), ap.ugv.after(7), Trigger("landed", 100.0)).changed


@pytest.mark.parametrize("params", [{"z": -1}, {"plan_z": -0.5}, {"alpha": 2}, {"window_s": -1}])
def test_proactive_rejects_bad_parameters(params):
    with pytest.raises(ValueError):
        get_replanner("proactive", **params)
