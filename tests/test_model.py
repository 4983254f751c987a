"""The instance model: validation errors naming their field, immutability, road paths, frames.

The base instance (planar, metres)::

    R0 (0,0) -- N1 (300,0) -- R2 (600,0)      A0 (300, 400) off the road
                  |
                  R3 (300,-400)

UAV 10 m/s, E = 20 000 J, P = 100 W (200 s, 2 000 m of flight); UGV 5 m/s.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from coroute import UAV, UGV, Agents, Frame, Instance, InstanceError, Node, Recharge, Road
from coroute.tables import SortieRule, recharge_time

NODES = (Node("R0", "rnp", 0, 0), Node("N1", "road", 300, 0), Node("R2", "rnp", 600, 0),
         Node("R3", "rnp", 300, -400), Node("A0", "aoi", 300, 400))
ROADS = (Road("R0", "N1"), Road("N1", "R2"), Road("N1", "R3"))
UAV_OK = UAV(speed_mps=10, battery_j=20_000, power_w=100)


def base(**changes) -> Instance:
    fields = dict(nodes=NODES, roads=ROADS, depot="R0", uav=UAV_OK, ugv=UGV(5), recharge=Recharge(0, 50))
    fields.update(changes)
    return Instance(**fields)


def field_of(call) -> str:
    with pytest.raises(InstanceError) as err:
        call()
    assert err.value.reason and err.value.field in str(err.value)
    return err.value.field


# ------------------------------------------------------------------ nodes and depot
def test_base_is_valid():
    inst = base()
    assert inst.rnp_indices == (0, 2, 3) and inst.aoi_indices == (4,) and inst.target_indices == (4,)
    assert base(rnp_targets=True).target_indices == (4, 0, 2, 3)


def test_duplicate_node_id():
    assert field_of(lambda: base(nodes=NODES + (Node("A0", "aoi", 1, 1),))) == "nodes.A0"


def test_bad_nodes():
    assert field_of(lambda: Node("X", "lake", 0, 0)) == "nodes.X.type"
    assert field_of(lambda: Node("X", "aoi", math.nan, 0)) == "nodes.X.x"
    assert field_of(lambda: Node("X", "aoi", 0, math.inf)) == "nodes.X.y"
    assert field_of(lambda: Node("", "aoi", 0, 0)) == "nodes"


def test_depot_must_be_a_known_rnp():
    assert field_of(lambda: base(depot="R9")) == "depot"
    assert field_of(lambda: base(depot="N1")) == "depot"
    assert field_of(lambda: base(depot="A0")) == "depot"


def test_no_rnp_at_all():
    nodes = (Node("N0", "road", 0, 0), Node("N1", "road", 1, 0))
    assert field_of(lambda: base(nodes=nodes, roads=(Road("N0", "N1"),), depot="N0")) == "nodes"


# ------------------------------------------------------------------ roads
def test_disconnected_road():
    err = pytest.raises(InstanceError, base, roads=ROADS[:2])
    assert err.value.field == "roads" and "R3" in err.value.reason


def test_road_errors_name_the_road():
    assert field_of(lambda: base(roads=ROADS + (Road("R3", "A0"),))) == "roads[3]"  # AOI on a road
    assert field_of(lambda: base(roads=ROADS + (Road("R3", "Q"),))) == "roads[3]"  # unknown node
    assert field_of(lambda: base(roads=ROADS + (Road("R2", "R2"),))) == "roads[3]"  # self-loop
    assert field_of(lambda: base(roads=ROADS + (Road("R2", "N1"),))) == "roads[3]"  # duplicate, reversed


@pytest.mark.parametrize("length", [0.0, -5.0, math.nan, math.inf])
def test_bad_road_length(length):
    assert field_of(lambda: Road("R0", "N1", length)) == "road.length_m"


def test_a_zero_straight_length_names_the_road():
    nodes = (Node("R0", "rnp", 0, 0), Node("N1", "road", 0, 0)) + NODES[2:]
    assert field_of(lambda: base(nodes=nodes)) == "roads[0].length_m"


def test_explicit_length_is_used():
    inst = base(roads=(Road("R0", "N1", 450.0),) + ROADS[1:])
    assert inst.drive_m[0, 1] == 450.0 and inst.drive_m[0, 2] == 750.0  # 450 + 300
    assert inst.fly_m[0, 1] == 300.0


# ------------------------------------------------------------------ vehicles and recharge
@pytest.mark.parametrize(("make", "field"), [
    (lambda v: UAV(speed_mps=v, battery_j=1, power_w=1), "uav.speed_mps"),
    (lambda v: UAV(speed_mps=1, battery_j=v, power_w=1), "uav.battery_j"),
    (lambda v: UAV(speed_mps=1, battery_j=1, power_w=v), "uav.power_w"),
    (lambda v: UGV(speed_mps=v), "ugv.speed_mps"),
])
@pytest.mark.parametrize("value", [0.0, -1.0, math.nan, math.inf])
def test_positive_parameters(make, field, value):
    assert field_of(lambda: make(value)) == field


def test_wait_power_may_be_zero_not_negative():
    assert UAV(1, 1, 1, wait_power_w=0).wait_power_w == 0.0
    assert field_of(lambda: UAV(1, 1, 1, wait_power_w=-1)) == "uav.wait_power_w"


@pytest.mark.parametrize("alpha", [0.0, -0.1, 1.01, math.nan])
def test_safety_factor_in_zero_one(alpha):
    assert field_of(lambda: UAV(1, 1, 1, safety_factor=alpha)) == "uav.safety_factor"


def test_safety_factor_one_is_allowed():
    assert UAV(1, 10, 2, safety_factor=1).usable_j == 10.0
    assert UAV(1, 10, 2, safety_factor=0.5).usable_j == 5.0 and UAV(1, 10, 2).endurance_s == 5.0


def test_recharge_rules():
    assert field_of(lambda: Recharge(fixed_s=-1)) == "recharge.fixed_s"
    assert field_of(lambda: Recharge(fixed_s=math.inf)) == "recharge.fixed_s"
    assert field_of(lambda: Recharge(rate_w=0)) == "recharge.rate_w"
    assert field_of(lambda: Recharge(rate_w=-3)) == "recharge.rate_w"
    fixed = base(recharge=Recharge(fixed_s=30))
    assert recharge_time(SortieRule.of(fixed), 1e6) == 30.0  # rate inf: fixed time
    rated = base(recharge=Recharge(fixed_s=10, rate_w=50))
    assert recharge_time(SortieRule.of(rated), 1000) == 30.0  # 10 + 1000 / 50


# ------------------------------------------------------------------ serviceability
def test_unservable_aoi():
    far = Node("A9", "aoi", 300, 1500)  # >= 1 500 m from every RNP: out and back > 2 000 m
    assert field_of(lambda: base(nodes=NODES + (far,))) == "nodes.A9"


def test_aoi_at_exactly_the_range_limit_is_servable():
    # (0, 1000): R0 -> A -> R0 flies 2 000 m = 200 s = 20 000 J, exactly the battery; 1 m more does not fit.
    assert base(nodes=NODES + (Node("A8", "aoi", 0, 1000),)).index["A8"] == 5
    assert field_of(lambda: base(nodes=NODES + (Node("A8", "aoi", 0, 1001),))) == "nodes.A8"


def test_unservable_rnp_target():
    # R9 at the end of a 5 km road, hovering UAV: neither flying to it nor waiting for the UGV fits.
    nodes = NODES + (Node("R9", "rnp", 5300, 0),)
    roads = ROADS + (Road("R2", "R9"),)
    hover = UAV(speed_mps=10, battery_j=20_000, power_w=100, wait_power_w=100)
    assert field_of(lambda: base(nodes=nodes, roads=roads, uav=hover, rnp_targets=True)) == "nodes.R9"
    assert base(nodes=nodes, roads=roads, uav=hover, rnp_targets=False).index["R9"] == 5
    # Landed waiting is free, so the UGV can fetch the coverage of R9 while the UAV sits.
    assert base(nodes=nodes, roads=roads, rnp_targets=True).index["R9"] == 5


# ------------------------------------------------------------------ agents
def test_agents_rules():
    assert field_of(lambda: base(agents=Agents("R9", "R0"))) == "agents.uav.node"
    assert field_of(lambda: base(agents=Agents("R0", "R9"))) == "agents.ugv.node"
    assert field_of(lambda: base(agents=Agents("R0", "R2"))) == "agents.uav.node"  # docked apart
    assert base(agents=Agents("R2", "R2")).start == "R2"  # away from the depot: a live start
    assert field_of(lambda: base(agents=Agents("N1", "N1"))) == "agents.uav.node"  # a plain road node
    assert field_of(lambda: base(agents=Agents("A0", "A0"))) == "agents.uav.node"  # an AOI
    assert field_of(lambda: base(agents=Agents("R0", "R0", uav_state="flying"))) == "agents.uav.state"
    assert field_of(lambda: base(agents=Agents("R0", "R0", uav_energy_j=-1))) == "agents.uav.energy_j"
    assert field_of(lambda: base(agents=Agents("R0", "R0", uav_energy_j=20_001))) == "agents.uav.energy_j"


def test_default_agents_and_start_energy():
    inst = base()
    assert inst.agents == Agents("R0", "R0")
    assert inst.initial_usable_j == 20_000.0 and inst.initial_deficit_j == 0.0
    alpha = base(uav=UAV(10, 20_000, 100, safety_factor=0.9), agents=Agents("R0", "R0", uav_energy_j=15_000))
    assert alpha.initial_usable_j == pytest.approx(13_000.0)  # 15 000 - 0.1 * 20 000
    assert alpha.initial_deficit_j == pytest.approx(5_000.0)
    low = alpha.replace(agents=Agents("R0", "R0", uav_energy_j=1_000))
    assert low.initial_usable_j == 0.0  # below the 2 000 J reserve: nothing to fly on


# ------------------------------------------------------------------ immutability
def test_instance_is_frozen_and_arrays_read_only():
    inst = base()
    with pytest.raises(dataclasses.FrozenInstanceError):
        inst.depot = "R2"
    with pytest.raises(dataclasses.FrozenInstanceError):
        inst.uav.power_w = 1.0
    for array in (inst.fly_m, inst.drive_m, inst.xy):
        assert not array.flags.writeable
        with pytest.raises(ValueError):
            array[0, 0] = 1.0
    assert isinstance(inst.nodes, tuple) and isinstance(inst.roads, tuple)


def test_replace_revalidates():
    inst = base()
    # agents were defaulted to the depot at construction, so a new depot needs them reset too
    assert inst.replace(depot="R2", agents=None).depot_index == 2
    assert field_of(lambda: inst.replace(depot="N1")) == "depot"


# ------------------------------------------------------------------ distances and paths
def test_distance_matrices():
    inst = base()
    i = inst.index
    assert inst.fly_m[i["R0"], i["A0"]] == 500.0 and inst.fly_m[i["A0"], i["R2"]] == 500.0
    assert inst.drive_m[i["R2"], i["R3"]] == 700.0  # 300 + 400 through N1
    assert math.isinf(inst.drive_m[i["A0"], i["R0"]]) and math.isinf(inst.drive_m[i["R0"], i["A0"]])
    assert (inst.fly_m == inst.fly_m.T).all()


def test_road_path_and_expand_route():
    inst = base()
    i = inst.index
    assert inst.ids(inst.road_path(i["R0"], i["R3"])) == ("R0", "N1", "R3")
    assert inst.ids(inst.road_path(i["R2"], i["R2"])) == ("R2",)
    assert inst.ids(inst.expand_route([i["R0"], i["R2"], i["R3"]])) == ("R0", "N1", "R2", "N1", "R3")
    assert inst.expand_route([i["R3"]]) == [i["R3"]] and inst.expand_route([]) == []
    with pytest.raises(ValueError, match="A0"):
        inst.road_path(i["R0"], i["A0"])


def test_road_path_takes_the_shortest_way_round_a_cycle():
    # A long direct road R0-R2 (2 000 m) loses to R0-N1-R2 (600 m).
    inst = base(roads=ROADS + (Road("R0", "R2", 2_000.0),))
    i = inst.index
    assert inst.ids(inst.road_path(i["R0"], i["R2"])) == ("R0", "N1", "R2")
    assert inst.drive_m[i["R0"], i["R2"]] == 600.0


def test_node_lookup():
    inst = base()
    assert inst.node("A0").kind == "aoi" and not inst.node("A0").on_road and inst.node("N1").on_road
    with pytest.raises(KeyError, match="Q"):
        inst.node("Q")


# ------------------------------------------------------------------ frames
def test_frame_kind():
    assert field_of(lambda: Frame("mercator")) == "frame"


@pytest.mark.parametrize(("lat0", "lon0"), [(45.0, 7.0), (0.0, 0.0), (-33.9, 151.2), (64.1, -21.9)])
def test_geodetic_round_trip(lat0, lon0):
    frame = Frame("geodetic", lat0, lon0)
    assert frame.to_local(lat0, lon0) == (0.0, 0.0)
    for x, y in [(1234.5, -987.6), (-20_000.0, 15_000.0), (0.0, 3.0)]:
        lat, lon = frame.to_geodetic(x, y)
        assert frame.to_local(lat, lon) == pytest.approx((x, y), abs=1e-6)


def test_geodetic_known_distances():
    # One degree of latitude is 110 574 m at the equator and 111 132 m at 45 deg (WGS84);
    # one degree of longitude at the equator is 111 320 m.
    x, y = Frame("geodetic", 45.0, 0.0).to_local(45.001, 0.0)
    assert x == 0.0 and y == pytest.approx(111.132, abs=0.01)
    _, y = Frame("geodetic", 0.0, 0.0).to_local(0.001, 0.0)
    assert y == pytest.approx(110.574, abs=0.01)
    x, _ = Frame("geodetic", 0.0, 0.0).to_local(0.0, 0.001)
    assert x == pytest.approx(111.319, abs=0.01)
    # At 60 deg a degree of longitude is about half that at the equator (cos 60 = 0.5, ~55 800 m).
    x, _ = Frame("geodetic", 60.0, 0.0).to_local(60.0, 0.001)
    assert x == pytest.approx(55.800, abs=0.05)


def test_replacing_the_depot_moves_default_agents_with_it():
    from coroute import UAV, UGV, Instance, Node, Road

    instance = Instance((Node("R0", "rnp", 0, 0), Node("R1", "rnp", 100, 0)), (Road("R0", "R1"),), "R0",
                        UAV(10, 1000, 1), UGV(5))
    moved = instance.replace(depot="R1")
    assert moved.depot == "R1" and moved.agents.uav_node == "R1" and moved.agents.ugv_node == "R1"


@pytest.mark.parametrize("lat0, lon0, field", [(float("nan"), 0.0, "frame.lat0"), (0.0, float("inf"), "frame.lon0"),
                                               (91.0, 0.0, "frame.lat0")])
def test_frame_origin_must_be_a_finite_angle(lat0, lon0, field):
    from coroute import Frame, InstanceError

    with pytest.raises(InstanceError) as error:
        Frame("geodetic", lat0, lon0)
    assert error.value.field == field
