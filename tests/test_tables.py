"""coroute.tables: the sortie rules on hand-checked numbers, their array and compiled forms, the cached tables."""

from __future__ import annotations

import gc
import math
import weakref

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from coroute import UAV, UGV, Agents, Instance, Node, Recharge, Road
from coroute import tables as tables_module
from coroute.tables import (
    SortieRule,
    Tables,
    energy_limit,
    flight_energy,
    flight_limit_s,
    recharge_time,
    rule_from_array,
    sortie_duration,
    sortie_energies,
    sortie_energy,
    sortie_time,
    sortie_times,
    within_budget,
)

NODES = (Node("R0", "rnp", 0, 0), Node("N1", "road", 300, 0), Node("R2", "rnp", 600, 0), Node("A0", "aoi", 300, 400))
ROADS = (Road("R0", "N1"), Road("N1", "R2"))


def instance(**changes) -> Instance:
    fields = dict(nodes=NODES, roads=ROADS, depot="R0", uav=UAV(10, 20_000, 100, wait_power_w=50, safety_factor=0.9),
                  ugv=UGV(5), recharge=Recharge(10, 50))
    fields.update(changes)
    return Instance(**fields)


# ------------------------------------------------------------------ the rules, by hand
def test_the_rules_on_hand_checked_numbers():
    rule = SortieRule.of(instance())
    # Flight 100 s, drive 120 s: 100 W x 100 s + 50 W x 20 s of waiting.
    assert sortie_energy(rule, 100.0, 120.0) == 11_000.0
    assert sortie_energy(rule, 120.0, 100.0) == 12_000.0  # the UGV waits: that costs nothing
    assert flight_energy(rule, 100.0) == 10_000.0
    assert sortie_duration(100.0, 120.0) == 120.0 and sortie_duration(130.0, 120.0) == 130.0
    assert recharge_time(rule, 11_000.0) == 10.0 + 11_000.0 / 50.0
    assert sortie_time(rule, 100.0, 120.0) == 120.0 + 10.0 + 220.0
    assert energy_limit(rule) == pytest.approx(18_000.0) and within_budget(rule, 18_000.0)
    assert not within_budget(rule, 18_000.1)
    assert flight_limit_s(rule) == pytest.approx(180.0)


def test_a_partly_charged_start_has_its_own_budget_and_first_refill():
    # 12 000 J aboard, reserve 0.1 x 20 000: the first sortie may use 10 000 J, and the first
    # recharge refills the 8 000 J missing besides what the sortie used.
    rule = SortieRule.of(instance(agents=Agents("R0", "R0", uav_energy_j=12_000)))
    assert (rule.first_usable_j, rule.first_deficit_j) == pytest.approx((10_000.0, 8_000.0))
    assert within_budget(rule, 10_000.0, first=True) and not within_budget(rule, 10_001.0, first=True)
    assert recharge_time(rule, 1_000.0, first=True) == pytest.approx(10.0 + 9_000.0 / 50.0)
    assert recharge_time(rule, 1_000.0) == pytest.approx(10.0 + 1_000.0 / 50.0)


def test_a_fixed_time_recharge():
    rule = SortieRule.of(instance(recharge=Recharge(30.0)))
    assert rule.s_per_j == 0.0 and recharge_time(rule, 1e6) == 30.0


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.floats(0, 1e4), st.floats(0, 1e4)), min_size=1, max_size=20),
       st.floats(0, 500), st.floats(0, 500), st.booleans())
def test_the_array_forms_equal_the_scalar_rules_bit_for_bit(pairs, power, wait_power, first):
    rule = SortieRule(power + 1.0, wait_power, 7.0, 1 / 311.0, 1e6, 5e5, 1234.5, 1e6, 5e5)
    fly, drive = (np.array(x) for x in zip(*pairs, strict=True))
    energies = sortie_energies(rule, fly, drive)
    times, again = sortie_times(rule, fly, drive, first)
    for k, (f, d) in enumerate(pairs):
        assert energies[k] == again[k] == sortie_energy(rule, f, d)
        assert times[k] == sortie_time(rule, f, d, first)


def test_the_array_form_round_trips():
    rule = SortieRule.of(instance())
    assert rule_from_array(rule.as_array()) == rule


def test_compiled_rules_agree_with_their_python_source():
    pytest.importorskip("numba")
    rule = SortieRule.of(instance(agents=Agents("R0", "R0", uav_energy_j=12_000)))
    rng = np.random.default_rng(1)
    compiled = tables_module.rule_from_array_jit(rule.as_array())
    assert tuple(compiled) == tuple(rule)
    for fly, drive in rng.uniform(0, 300, size=(50, 2)):
        assert tables_module.sortie_energy_jit(rule, fly, drive) == sortie_energy(rule, fly, drive)
        assert tables_module.flight_energy_jit(rule, fly) == flight_energy(rule, fly)
        assert tables_module.sortie_duration_jit(fly, drive) == sortie_duration(fly, drive)
        for first in (False, True):
            assert tables_module.recharge_time_jit(rule, fly, first) == recharge_time(rule, fly, first)
            assert tables_module.energy_limit_jit(rule, first) == energy_limit(rule, first)
            assert tables_module.flight_limit_jit(rule, first) == flight_limit_s(rule, first)


def test_an_unknown_attribute_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'sortie_energy_typo'"):
        tables_module.sortie_energy_typo  # noqa: B018


# ------------------------------------------------------------------ the tables
def test_tables_are_built_once_and_kept_outside_the_instance():
    inst = instance()
    tb = Tables.of(inst)
    assert Tables.of(inst) is tb
    assert not any(isinstance(v, Tables) for v in vars(inst).values())  # the frozen instance is untouched
    assert tb.start == inst.start_index and tb.rule == SortieRule.of(inst)
    assert tb.fly_s[0][3] == pytest.approx(50.0) and tb.drive_s[0][2] == pytest.approx(120.0)
    assert tb.target_mask == 1 << 3
    assert tb.path_mask[0][2] == 0b111 and tb.expand_route([0, 2]) == [0, 1, 2]


def test_tables_leave_with_their_instance():
    inst = instance()
    Tables.of(inst)
    key, alive = id(inst), weakref.ref(inst)
    assert key in Tables._cache
    del inst
    gc.collect()
    assert alive() is None and key not in Tables._cache


def test_equal_instances_have_tables_of_their_own():
    a, b = instance(), instance()
    assert a == b and Tables.of(a) is not Tables.of(b)


def test_road_paths():
    inst = instance()
    paths = inst.road_paths
    assert paths.path(0, 2) == [0, 1, 2] and paths.path(2, 2) == [2]
    assert paths.on_road(1) and not paths.on_road(3)
    assert inst.expand_route([0, 2, 0]) == [0, 1, 2, 1, 0]
    with pytest.raises(ValueError, match="'A0' is not on the road"):
        inst.road_path(0, 3)
    with pytest.raises(ValueError, match="'A0' is not on the road"):
        inst.expand_route([0, 3])
    assert not paths.order.flags.writeable and not paths.predecessors.flags.writeable
    assert math.isinf(inst.drive_m[0, 3])


# ------------------------------------------------------------------ the core's imports
def test_the_core_imports_nothing_else_of_the_project():
    import ast
    from pathlib import Path

    core = {"tables", "model", "plan", "evaluate"}
    root = Path(tables_module.__file__).resolve().parent
    for name in core:
        tree = ast.parse((root / f"{name}.py").read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                assert node.module in core | {"jit"}, f"coroute/{name}.py imports .{node.module}"
            if isinstance(node, ast.Import) or (isinstance(node, ast.ImportFrom) and node.level == 0):
                modules = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module]
                assert not any(m.split(".")[0] in ("coroute", "coroute_solvers") for m in modules)


def test_import_coroute_loads_no_heavy_dependency():
    import subprocess
    import sys

    code = ("import sys, coroute, coroute.tables, coroute.evaluate, coroute.solver; "
            "print(','.join(m for m in ('numba', 'torch', 'ortools', 'matplotlib') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True)
    assert done.stdout.strip() == ""
