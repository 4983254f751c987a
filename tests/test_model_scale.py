"""Values out of scale are refused at the field that is wrong, before any distance, time or energy overflows."""

from __future__ import annotations

import warnings

import pytest

from coroute import UAV, UGV, InstanceError, Node, Recharge, Road, evaluate
from coroute.model import MAX_MAGNITUDE
from coroute.solver import IterationLimit, solve
from tests.io.iotiny import tiny_instance


def build(**changes):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no numpy overflow on the way to the verdict
        return tiny_instance().replace(**changes)


@pytest.mark.parametrize("changes, field, fragment", [
    (dict(uav=UAV(5e-324, 3000, 100)), "uav.speed_mps", "the longest straight leg takes"),
    (dict(ugv=UGV(1e-308)), "ugv.speed_mps", "the longest road path takes"),
    (dict(recharge=Recharge(10.0, 1e-300)), "recharge.rate_w", "a full recharge takes"),
    (dict(uav=UAV(10, 1e99, 1e-90)), "uav.battery_j", "a full battery lasts"),
])
def test_derived_quantities_that_would_overflow_name_their_field(changes, field, fragment):
    with pytest.raises(InstanceError) as info:
        build(**changes)
    assert info.value.field == field and fragment in info.value.reason, str(info.value)
    assert "check the units" in info.value.reason


@pytest.mark.parametrize("make, field", [
    (lambda: Recharge(1e308), "recharge.fixed_s"),
    (lambda: UAV(10, 3000, 1e308), "uav.power_w"),
    (lambda: UAV(10, 3000, 100, 1e308), "uav.wait_power_w"),
    (lambda: Node("A0", "aoi", 1e308, 0.0), "nodes.A0.x"),
    (lambda: Road("R0", "N0", 1e200), "road.length_m"),
])
def test_fields_out_of_scale_are_refused_where_they_are(make, field):
    with pytest.raises(InstanceError) as info:
        make()
    assert info.value.field == field and f"beyond {MAX_MAGNITUDE:g}" in info.value.reason, str(info.value)


def test_large_but_finite_values_are_planned():
    # A slow, patient mission: every step far past any physical sense, yet inside the float limits.
    inst = build(uav=UAV(1e-6, 3e12, 1.0), ugv=UGV(1e-6), recharge=Recharge(1e50, 1e-40))
    assert MAX_MAGNITUDE >= 1e50
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = solve(inst, "greedy", seed=0, stop=IterationLimit(10))
        assert result.feasible and evaluate(inst, result.plan).mission_time_s < float("inf")
