"""Strict construction: every public constructor refuses wrong types and values, naming the field.

Every refusal is an :class:`InstanceError` (a ``ValueError``) whose ``field`` is the dotted
path of the offending field, never a ``TypeError`` or ``AttributeError`` from deep inside,
and values whose consequences overflow are refused at the field that is wrong, without a
numpy warning.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from coroute import UAV, UGV, Agents, Frame, Instance, InstanceError, Mission, Node, Plan, Recharge, Road, Sortie

NODES = (Node("R0", "rnp", 0, 0), Node("N1", "road", 300, 0), Node("R2", "rnp", 600, 0), Node("A0", "aoi", 300, 400))
ROADS = (Road("R0", "N1"), Road("N1", "R2"))


def base(**changes) -> Instance:
    fields = dict(nodes=NODES, roads=ROADS, depot="R0", uav=UAV(10, 20_000, 100), ugv=UGV(5), recharge=Recharge(0, 50))
    fields.update(changes)
    return Instance(**fields)


def field_of(call) -> str:
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a numpy overflow warning on the way fails the test
        with pytest.raises(InstanceError) as err:
            call()
    assert isinstance(err.value, ValueError)
    return err.value.field


@pytest.mark.parametrize(("call", "field"), [
    (lambda: UAV(speed_mps=None, battery_j=1, power_w=1), "uav.speed_mps"),
    (lambda: UAV(speed_mps="10", battery_j=1, power_w=1), "uav.speed_mps"),
    (lambda: UAV(10, True, 1), "uav.battery_j"),
    (lambda: UAV(10, 100, "1"), "uav.power_w"),
    (lambda: UAV(10, 100, 1, wait_power_w=None), "uav.wait_power_w"),
    (lambda: UAV(10, 100, 1, safety_factor="1"), "uav.safety_factor"),
    (lambda: UAV(10, 100, 1, safety_factor=math.nan), "uav.safety_factor"),
    (lambda: UAV(10, 1e101, 1), "uav.battery_j"),
    (lambda: UGV(speed_mps=[5]), "ugv.speed_mps"),
    (lambda: Recharge(fixed_s="30"), "recharge.fixed_s"),
    (lambda: Recharge(rate_w=None), "recharge.rate_w"),
    (lambda: Node("A", "aoi", "1", 0), "nodes.A.x"),
    (lambda: Node("A", "aoi", 0, None), "nodes.A.y"),
    (lambda: Node("A", "aoi", 0, 1e200), "nodes.A.y"),
    (lambda: Node("A", 3, 0, 0), "nodes.A.type"),
    (lambda: Node(7, "aoi", 0, 0), "nodes"),
    (lambda: Road(1, "N1"), "road.a"),
    (lambda: Road("R0", None), "road.b"),
    (lambda: Road("R0", "N1", "450"), "road.length_m"),
    (lambda: Agents(None, "R0"), "agents.uav.node"),
    (lambda: Agents("R0", 0), "agents.ugv.node"),
    (lambda: Agents("R0", "R0", uav_state=None), "agents.uav.state"),
    (lambda: Agents("R0", "R0", uav_energy_j="full"), "agents.uav.energy_j"),
    (lambda: Agents("R0", "R0", uav_energy_j=-1.0), "agents.uav.energy_j"),
    (lambda: Mission(name=3), "mission.name"),
    (lambda: Mission(family=""), "mission.family"),
    (lambda: Mission(seed=1.5), "mission.seed"),
    (lambda: Mission(seed=True), "mission.seed"),
    (lambda: Frame(kind=None), "frame"),
    (lambda: Frame("geodetic", lat0="0"), "frame.lat0"),
    (lambda: Sortie(None), "sortie.start"),
    (lambda: Sortie("R0", visits="A0"), "sortie.visits"),
    (lambda: Sortie("R0", ("A0", 3)), "sortie.visits[1]"),
    (lambda: Sortie("R0", (), "R2", ("R0", None)), "sortie.ugv_route[1]"),
    (lambda: Sortie("R0", (), 2), "sortie.end"),
    (lambda: Plan([Sortie("R0"), ("R0", (), "R2")]), "sorties[1]"),
    (lambda: Plan(5), "sorties"),
])
def test_parts_name_the_bad_field(call, field):
    assert field_of(call) == field


@pytest.mark.parametrize(("changes", "field"), [
    ({"recharge": "fast"}, "recharge"),
    ({"recharge": None}, "recharge"),
    ({"frame": None}, "frame"),
    ({"uav": {"speed_mps": 10}}, "uav"),
    ({"ugv": 5}, "ugv"),
    ({"mission": "m"}, "mission"),
    ({"agents": ("R0", "R0")}, "agents"),
    ({"rnp_targets": "no"}, "rnp_targets"),
    ({"rnp_targets": 1}, "rnp_targets"),
    ({"depot": 0}, "depot"),
    ({"nodes": NODES + (("A1", "aoi", 1, 1),)}, "nodes[4]"),
    ({"nodes": "R0"}, "nodes"),
    ({"roads": ROADS + ("R0-R2",)}, "roads[2]"),
    ({"roads": None}, "roads"),
    ({"served": ("A0", None)}, "served[1]"),
])
def test_the_instance_names_the_bad_field(changes, field):
    assert field_of(lambda: base(**changes)) == field


def test_a_numpy_bool_is_a_bool():
    assert base(rnp_targets=np.True_).rnp_targets is True


@pytest.mark.parametrize(("changes", "field"), [
    ({"uav": UAV(1e-308, 20_000, 100)}, "uav.speed_mps"),  # flights of 1e311 s
    ({"uav": UAV(5e-324, 20_000, 100)}, "uav.speed_mps"),
    ({"ugv": UGV(1e-300)}, "ugv.speed_mps"),
    ({"uav": UAV(10, 1e99, 1e-5)}, "uav.battery_j"),  # a battery lasting 1e104 s
    ({"uav": UAV(10, 1e99, 1e99)}, "uav.power_w"),  # a leg of 50 s uses 5e100 J
    ({"uav": UAV(10, 1e99, 1e98, wait_power_w=1e99)}, "uav.wait_power_w"),
    ({"uav": UAV(10, 1e99, 1e98), "recharge": Recharge(0, 1e-5)}, "recharge.rate_w"),  # 1e104 s to recharge
])
def test_values_that_overflow_downstream_are_refused_at_their_field(changes, field):
    assert field_of(lambda: base(**changes)) == field


def test_huge_but_sane_values_are_accepted():
    # A 1 GJ battery at 1 MW, a UGV at 1 mm/s: odd, but every time and energy stays finite.
    inst = base(uav=UAV(10, 1e9, 1e6), ugv=UGV(1e-3))
    assert inst.drive_m[0, 2] == 600.0 and math.isfinite(inst.uav.endurance_s)
