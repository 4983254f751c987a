"""The recorded bounds and plans: every bound below every feasible plan ever recorded for its instance.

Reads the committed best-known files (``instances/best_known/*.yaml``) and every results CSV
under ``benchmarks/results`` that names instances. Each best-known plan is re-scored by
:func:`coroute.evaluate` on its instance; each proven lower bound (from a best-known entry or
from a run's row) must not exceed the mission time of any feasible plan recorded anywhere
for that instance, nor a run's own objective.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import pytest

from coroute import Plan, Sortie, evaluate
from coroute.bench.best_known import read_best_known
from coroute.solver import OPTIMALITY_TOLERANCE

ROOT = Path(__file__).resolve().parent.parent
BEST = sorted((ROOT / "instances" / "best_known").glob("*.yaml"))
RESULTS = sorted((ROOT / "benchmarks" / "results").glob("*.csv"))


def _number(value) -> float | None:
    try:
        x = float(value)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def _recorded_runs() -> list[dict]:
    """Every row of the results CSVs with an instance name: its file, mission time (if feasible) and bound."""
    rows = []
    for path in RESULTS:
        with path.open(newline="") as f:
            for row in csv.DictReader(f):
                if not row.get("instance"):
                    continue
                feasible = str(row.get("feasible", "True")).strip().lower() not in ("false", "0", "")
                time_s = _number(row.get("mission_time_s")) if feasible else None
                rows.append({"file": path.name, "instance": row["instance"], "mission_time_s": time_s,
                             "lower_bound_s": _number(row.get("lower_bound_s"))})
    return rows


def _instance(name: str):
    """The committed paper state of ``U45G15-0003``-style names (the generator when absent)."""
    size, seed = name.rsplit("-", 1)
    path = ROOT / "instances" / "paper" / size / f"{name}.yaml"
    if path.exists():
        from coroute.io import read_state

        return read_state(path)
    from coroute.generate import paper

    return paper(size, int(seed))


def test_the_files_exist():
    assert BEST and RESULTS


@pytest.mark.parametrize("path", BEST, ids=lambda p: p.name)
def test_each_best_known_plan_is_feasible_and_scores_its_mission_time(path):
    for name, entry in read_best_known(path).items():
        if "plan" not in entry:  # a bound alone (coroute bound --update-best on an instance with no plan)
            assert entry.get("mission_time_s") is None and entry["lower_bound_s"] > 0, name
            continue
        plan = Plan(tuple(Sortie(s["start"], tuple(s["visits"]), s["end"], tuple(s["ugv_route"]))
                          for s in entry["plan"]))
        evaluation = evaluate(_instance(name), plan)
        assert evaluation.feasible, (name, [v.message for v in evaluation.violations])
        assert evaluation.mission_time_s == pytest.approx(entry["mission_time_s"], rel=1e-9), name
        bound = entry.get("lower_bound_s")
        if bound is not None:
            assert bound <= entry["mission_time_s"] * (1 + OPTIMALITY_TOLERANCE), name
        assert (entry["status"] == "optimal") == (bound is not None and entry["mission_time_s"] - bound
                                                   <= OPTIMALITY_TOLERANCE * entry["mission_time_s"]), name


def test_every_bound_is_below_every_recorded_feasible_plan():
    runs = _recorded_runs()
    least: dict[str, float] = {}  # least feasible mission time recorded per instance
    for row in runs:
        if row["mission_time_s"] is not None:
            least[row["instance"]] = min(least.get(row["instance"], math.inf), row["mission_time_s"])
    bounds = [(row["file"], row["instance"], row["lower_bound_s"]) for row in runs if row["lower_bound_s"]]
    for path in BEST:
        for name, entry in read_best_known(path).items():
            if entry.get("mission_time_s") is not None:
                least[name] = min(least.get(name, math.inf), entry["mission_time_s"])
            if entry.get("lower_bound_s") is not None:
                bounds.append((path.name, name, entry["lower_bound_s"]))
    assert bounds
    for where, name, bound in bounds:
        if name in least:
            assert bound <= least[name] * (1 + OPTIMALITY_TOLERANCE), (where, name, bound, least[name])


# ---------------------------------------------------------------- recording a bound
def _suite(tmp_path, name="U15G5-0001"):
    """A copy of one paper state under ``tmp/instances/paper/U15G5`` and the committed best-known file."""
    import shutil

    folder = tmp_path / "instances" / "paper" / "U15G5"
    folder.mkdir(parents=True)
    shutil.copy(ROOT / "instances" / "paper" / "U15G5" / f"{name}.yaml", folder / f"{name}.yaml")
    best = tmp_path / "instances" / "best_known"
    best.mkdir()
    shutil.copy(ROOT / "instances" / "best_known" / "paper-U15G5.yaml", best / "paper-U15G5.yaml")
    return folder / f"{name}.yaml", best / "paper-U15G5.yaml"


def test_record_bound_only_raises_and_never_above_the_plan(tmp_path):
    from coroute.bench.best_known import record_bound

    state, best = _suite(tmp_path)
    entry = read_best_known(best)["U15G5-0001"]
    optimum = entry["mission_time_s"]
    path, raised = record_bound(state, "U15G5-0001", optimum * 0.5, "test")
    assert path == best and not raised and read_best_known(best)["U15G5-0001"] == entry  # lower: kept
    with pytest.raises(ValueError, match="exceeds the best known mission time"):
        record_bound(state, "U15G5-0001", optimum * 1.01, "test")
    _, raised = record_bound(state, "U15G5-0099", 1234.5, "test")  # no plan recorded: a bound-only entry
    fresh = read_best_known(best)["U15G5-0099"]
    assert raised and fresh["lower_bound_s"] == 1234.5 and fresh["bound_solver"] == "test" and "plan" not in fresh
    _, raised = record_bound(state, "U15G5-0099", 2000.0, "test", time_limit_s=5.0)
    assert raised and read_best_known(best)["U15G5-0099"]["lower_bound_s"] == 2000.0
    assert read_best_known(best)["U15G5-0001"] == entry  # the others untouched


def test_coroute_bound_update_best_records_the_exact_bound(tmp_path, capsys):
    from coroute.cli import main

    state, best = _suite(tmp_path)
    entries = read_best_known(best)
    entries["U15G5-0001"].pop("lower_bound_s")
    from coroute.bench.best_known import dump_best_known

    best.write_text(dump_best_known({"family": "paper", "size": "U15G5", "instances": entries}))
    assert main(["bound", str(state), "--time-limit", "60", "--update-best"]) == 0
    assert "bound raised in" in capsys.readouterr().out
    entry = read_best_known(best)["U15G5-0001"]
    assert entry["bound_solver"] == "exact" and entry["status"] == "optimal"
    assert entry["lower_bound_s"] == pytest.approx(entry["mission_time_s"], rel=1e-6)
