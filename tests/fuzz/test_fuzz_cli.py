"""Fuzzing the command line: random command lines, good and bad options and files, run in process.

Each command line is drawn from a small grammar that knows which of its values are bad:
one bad value must give exit status 2 and one line on stderr, before anything is written;
a line of good values gives the command's answer (0, or 1 for an infeasible plan). A few
cases also go through the real console script in a subprocess.
"""

from __future__ import annotations

import contextlib
import io
import itertools
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from fuzzing import RECORD, attempt, check_exit, fuzz_settings
from hypothesis import given
from hypothesis import strategies as st
from missions import DISTURBANCE, EVENTS, INSTANCE, LIVE_AIRBORNE

import coroute.solver
from coroute.actions import ActionPlans, plan_actions
from coroute.cli import main
from coroute.io import read_action_plans, read_state
from coroute.io.actions import write_typed_action_plans

DATA = Path(__file__).resolve().parents[1] / "io" / "data"
WORK = tempfile.TemporaryDirectory(prefix="coroute-fuzz-cli-")
ROOT = Path(WORK.name)
_fresh = itertools.count()


def _make_files() -> dict[str, tuple[str, bool]]:
    """Paths a user may give for a file: name -> (path, is it a good one)."""
    (ROOT / "a-file").write_text("x")
    (ROOT / "binary.yaml").write_bytes(bytes(range(256)) * 8)
    (ROOT / "bomb.yaml").write_text("a0: &a0 [" + ", ".join(["x"] * 10) + "]\n" + "".join(
        f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * 10) + "]\n" for k in range(1, 12)))
    (ROOT / "utf16.yaml").write_bytes((DATA / "tiny.state.yaml").read_text().encode("utf-16"))
    (ROOT / "deep.yaml").write_text("a: " + "[" * 3000 + "]" * 3000 + "\n")
    if not (ROOT / "loop").is_symlink():
        os.symlink("loop", ROOT / "loop")
    return {"missing": (str(ROOT / "missing.yaml"), False), "directory": (str(ROOT), False),
            "through a file": (str(ROOT / "a-file" / "x.yaml"), False), "loop": (str(ROOT / "loop"), False),
            "too long": (str(ROOT / ("n" * 300)), False), "binary": (str(ROOT / "binary.yaml"), False),
            "bomb": (str(ROOT / "bomb.yaml"), False), "utf16": (str(ROOT / "utf16.yaml"), False),
            "deep": (str(ROOT / "deep.yaml"), False)}


BAD_FILES = _make_files()
EVENTS_FILE, DISTURBANCE_FILE = str(ROOT / "events.yaml"), str(ROOT / "disturbance.yaml")
Path(EVENTS_FILE).write_text(EVENTS)
Path(DISTURBANCE_FILE).write_text(DISTURBANCE)
STATE, UAV, UGV = (str(DATA / f"tiny.{k}.yaml") for k in ("state", "uav", "ugv"))
FINISHED = ROOT / "finished-bench"
with contextlib.redirect_stdout(io.StringIO()):
    assert main(["bench", STATE, "--solvers", "greedy", "--out", str(FINISHED)]) == 0
# coroute replan's inputs: the tiny mission 30 s in, the UAV on its way to A0, and the plans still to do.
LIVE_FILE, REST_UAV, REST_UGV = (str(ROOT / f"live.{k}.yaml") for k in ("state", "uav", "ugv"))
Path(LIVE_FILE).write_text(LIVE_AIRBORNE)
_plans = plan_actions(INSTANCE, read_action_plans(INSTANCE, UAV, UGV))
write_typed_action_plans(INSTANCE, ActionPlans(_plans.uav.after(1), _plans.ugv.after(1)), REST_UAV, REST_UGV)
# toursplit's kernels are compiled (numba) on first use, which on a cold cache and a loaded machine can
# take longer than the hang guard: compile them here, outside any timed case.
coroute.solver.solve(read_state(STATE), "toursplit", seed=0, stop=coroute.solver.IterationLimit(1))


def option(name: str, good: list[str], bad: list[str]):
    """``[]`` (left out), or ``[name, value]`` with whether the value is good (bad one time in four)."""
    choices = [st.just(([], True))] * (2 if good else 3)
    choices += [st.sampled_from(good).map(lambda v: ([name, v], True))] if good else []
    choices += [st.sampled_from(bad).map(lambda v: ([name, v], False))] if bad else []
    return st.one_of(*choices)


STOP = [option("--time-limit", ["30", "1e3"], ["nan", "inf", "-inf", "-1", "0", "soon", "", "1e400"]),
        option("--iterations", ["0", "3"], ["-1", "1.5", "1e3", "x", "-0x1"]),
        option("--no-improvement", ["2"], ["0", "-4", "two"]),
        option("--seed", ["0", "7", "2147483647"], ["-1", "2147483648", "9" * 40, "x", "1.0"])]
PARAM = option("--param", [], ["novalue", "=1", "x={", "x=!!float abc", "x=&a [*a]", "x=*undefined"])


def out_folder(draw) -> tuple[str, bool]:
    kind = draw(st.sampled_from(["fresh", "fresh", "fresh", "file", "through a file", "too long"]))
    if kind == "fresh":
        return str(ROOT / f"out-{next(_fresh)}"), True
    return {"file": str(ROOT / "a-file"), "through a file": str(ROOT / "a-file" / "sub"),
            "too long": str(ROOT / ("o" * 300))}[kind], False


def a_file(draw, good: str) -> tuple[str, bool]:
    name = draw(st.sampled_from(["good"] * 3 * len(BAD_FILES) + sorted(BAD_FILES)))  # bad one time in four
    return (good, True) if name == "good" else BAD_FILES[name]


COMMANDS = ("solve", "evaluate", "generate", "bench", "table", "export", "simulate", "solvers")


@st.composite
def command_lines(draw) -> tuple[list[str], set[int]]:
    command = draw(st.sampled_from(["solve", *COMMANDS, "other"]))
    argv, good = [command], True

    def add(drawn):
        nonlocal good
        tokens, ok = drawn
        argv.extend(tokens)
        good = good and ok

    if command == "solve":
        path, ok = a_file(draw, STATE)
        add(([path], ok))
        add(draw(st.sampled_from([(["--solver", "greedy"], True), (["--solver", "toursplit", "--iterations", "3"],
                                                                      True), (["--solver", "nope"], False)])))
        for stop in STOP[1:]:  # toursplit with a time limit would take that long
            add(draw(stop))
        add(draw(PARAM))
        path, ok = out_folder(draw)
        add((["--out", path], ok))
        if draw(st.booleans()):
            argv.append("--json")
        return argv, {0, 1} if good else {2}
    if command == "evaluate":
        for good_file in (STATE, UAV, UGV):
            path, ok = a_file(draw, good_file)
            add(([path], ok))
        return argv, {0, 1} if good else {2}
    if command == "generate":
        family = draw(st.sampled_from(["paper", "uniform", "nope"]))
        add(([family], family != "nope"))
        add(([*draw(st.sampled_from([[], ["--size", "U5G3"], ["--size", "U3G15"], ["--size", "X"]]))], True))
        add(draw(option("--count", ["1", "2"], ["0", "-1", "x"])))
        add(draw(STOP[3]))
        path, ok = out_folder(draw)
        add((["--out", path], ok))
        return argv, {0, 2} if good else {2}  # a family may refuse a size another takes
    if command == "bench":
        path, ok = a_file(draw, STATE)
        add(([path], ok))
        add(draw(st.sampled_from([(["--solvers", "greedy"], True), (["--solvers", "greedy,nope"], False),
                                  (["--solvers", ","], False)])))
        add(draw(option("--seeds", ["1", "2"], ["0", "-1"])))
        add(draw(option("--workers", ["1"], ["0", "-2"])))
        add(draw(option("--first", ["1"], ["0", "-1"])))
        add(draw(STOP[0]))
        path, ok = out_folder(draw)
        add((["--out", path], ok))
        return argv, {0} if good else {2}
    if command == "table":
        folder = draw(st.sampled_from([(str(FINISHED), True), (str(ROOT), False), (BAD_FILES["missing"][0], False)]))
        add(([folder[0]], folder[1]))
        add(draw(option("--suites", ["data"], [])))
        return argv, {0} if good else {2}
    if command == "export":
        for good_file in (STATE, UAV, UGV):
            path, ok = a_file(draw, good_file)
            add(([path], ok))
        add(draw(st.sampled_from([(["--format", f], True) for f in ("qgc", "nav2", "geojson", "kml")] +
                                 [(["--format", "gpx"], False)])))
        add(draw(option("--origin", ["47.4,8.5"], ["nan,8", "95,8", "47", "x,y"])))
        add(draw(option("--altitude", ["12"], ["nan", "-3", "0", "inf"])))
        name = draw(st.sampled_from([("mission.out", True), ("a-file/x.out", False), ("o" * 300, False)]))
        add((["--out", str(ROOT / f"export-{next(_fresh)}" / name[0]) if name[1] else str(ROOT / name[0])], name[1]))
        return argv, {0, 2} if good else {2}  # a planar mission needs --origin for some formats
    if command == "simulate":
        for good_file in (STATE, UAV, UGV):
            path, ok = a_file(draw, good_file)
            add(([path], ok))
        add(draw(st.sampled_from([(["--seed", "3"], True), (["--seed", "-1"], False), ([], False)])))
        add(draw(option("--disturbance", ["none", "paper", DISTURBANCE_FILE], ["windy", BAD_FILES["bomb"][0]])))
        add(draw(option("--events", [EVENTS_FILE], [BAD_FILES["binary"][0], STATE])))
        add(draw(option("--telemetry-hz", ["2"], ["0", "nan", "-1"])))
        path, ok = out_folder(draw)
        add((["--out", path], ok))
        return argv, {0, 1} if good else {2}
    if command == "solvers":
        return argv, {0}
    return [draw(st.sampled_from(["", "--bogus", "nope", "solve"]))], {2}


def run_in_process(argv: list[str]) -> tuple[int, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, err.getvalue()


@fuzz_settings(120)
@given(command_lines())
def test_random_command_lines(case):
    argv, allowed = case
    target = f"cli {argv[0] if argv[0] in COMMANDS else 'other'}"
    _, (code, err) = attempt(target, lambda: run_in_process(argv), argv)
    check_exit(target, code, err, allowed, argv)
    if allowed == {2} and "--out" in argv:
        out = Path(argv[argv.index("--out") + 1])
        if out.name.startswith("out-") and out.is_dir():  # a fresh folder: a refused command wrote nothing
            assert not [p for p in out.rglob("*") if p.is_file()], argv


@st.composite
def one_bad_value(draw, command: list[str], files: list[str], options: list[tuple[str, list[str], list[str]]]):
    """``command`` with ``files`` and ``options`` (name, good values, bad values): all good (a run), or exactly one
    value bad (a bad file or option), so that the runs these commands make are frequent enough to count."""
    slots = len(files) + len(options) + 1  # the last one: --out
    bad = draw(st.sampled_from([None, *range(slots)]))
    argv = list(command)
    for k, good_file in enumerate(files):
        argv.append(draw(st.sampled_from([v[0] for v in BAD_FILES.values()])) if bad == k else good_file)
    for k, (name, good, bad_values) in enumerate(options, start=len(files)):
        if bad == k:
            argv += [name, draw(st.sampled_from(bad_values))]
        elif good and draw(st.booleans()):
            argv += [name, draw(st.sampled_from(good))]
    path, ok = out_folder(draw) if bad == slots - 1 else (str(ROOT / f"out-{next(_fresh)}"), True)
    argv += ["--out", path]
    return argv, {2} if bad is not None and (bad != slots - 1 or not ok) else {0, 1}


def run_checked(target: str, case) -> None:
    argv, allowed = case
    _, (code, err) = attempt(target, lambda: run_in_process(argv), argv)
    check_exit(target, code, err, allowed, argv)


@fuzz_settings(20)
@given(one_bad_value(["mission", "run"], [STATE], [
    # A good run flies the tiny mission at 200x on loopback, about a second. (At 1000x one run in some
    # hundreds failed on a machine at load 6, as tests/test_mission.py did once: the mission's wall-clock
    # pacing has little slack there; not this suite's subject.)
    ("--solver", ["greedy"], ["nope"]), ("--time-scale", ["200"], ["0", "nan", "-5"]),
    ("--iterations", ["5"], ["0", "-3", "x"]), ("--seed", ["2"], ["-1", "2147483648"]),
    ("--disturbance", ["paper", DISTURBANCE_FILE], ["windy", BAD_FILES["deep"][0], STATE]),
    ("--events", [EVENTS_FILE], [BAD_FILES["utf16"][0], UAV]), ("--web-port", [], ["70000", "-1", "http"]),
    ("--loss", ["0.1"], ["1", "nan", "-0.5"]), ("--fault-seed", ["4"], ["-5", "x"]),
    ("--energy-share", ["0.9"], ["0", "inf"]), ("--mission-timeout", ["600"], ["nan", "-1"]),
    ("--param", [], ["bogus=1", "x={", "novalue"]), ("--replanner", [], ["nope"]),
]).map(lambda case: (case[0] + ["--quiet", "--no-web"] + (["--time-scale", "200"] if "--time-scale" not in case[0]
                                                             else []), case[1])))
def test_mission_command_lines(case):
    run_checked("cli mission", case)


def test_a_mission_run_with_rarp():
    """RARP asked at a landing whose completion came before the telemetry showing the UAV down
    (it was a PlanStateError traceback: the live state still said airborne)."""
    code, err = run_in_process(["mission", "run", STATE, "--replanner", "rarp", "--solver", "greedy", "--time-scale",
                                "1000", "--quiet", "--no-web", "--out", str(ROOT / f"out-{next(_fresh)}")])
    assert code == 0, err  # the tiny mission completes


@fuzz_settings(25)
@given(one_bad_value(["replan"], [LIVE_FILE, REST_UAV, REST_UGV], [
    ("--replanner", ["rarp", "proactive", "none"], ["nope", ""]), ("--trigger", ["late"], ["soon", ""]),
    ("--param", [], ["bogus=1", "x=!!float abc", "=1"]),
]))
def test_replan_command_lines(case):
    run_checked("cli replan", case)


@pytest.mark.parametrize("solver", ["greedy", "toursplit", "maini", "ortools", "exact"])
def test_unknown_solver_parameters_are_one_line(solver, tmp_path):
    instance = read_state(STATE)
    with pytest.raises(coroute.solver.SolverParameterError, match="ronuds"):
        coroute.solver.solve(instance, solver, stop=coroute.solver.IterationLimit(1), ronuds=3)
    code, err = run_in_process(["solve", STATE, "--solver", solver, "--param", "ronuds=3", "--out", str(tmp_path)])
    check_exit("command line", code, err, {2}, solver)
    assert "ronuds" in err


CONSOLE = [
    (["solve", STATE, "--solver", "greedy", "--time-limit", "nan", "--out", str(ROOT / "c0")], 2),
    (["solve", BAD_FILES["bomb"][0], "--out", str(ROOT / "c1")], 2),
    (["solve", BAD_FILES["binary"][0], "--out", str(ROOT / "c2")], 2),
    (["table", str(ROOT)], 2),
    (["solve", STATE, "--solver", "greedy", "--out", str(ROOT / "c3")], 0),
]


@pytest.mark.parametrize("argv, expected", CONSOLE, ids=["nan limit", "bomb", "binary", "no results", "good"])
def test_the_console_script(argv, expected):
    script = Path(sys.executable).with_name("coroute")
    command = [str(script)] if script.exists() else [sys.executable, "-m", "coroute.cli"]
    start = time.perf_counter()
    proc = subprocess.run(command + argv, capture_output=True, text=True, timeout=120)
    RECORD.add("console script", "ran", time.perf_counter() - start, " ".join(argv))
    check_exit("console script", proc.returncode, proc.stderr, {expected}, argv)


@pytest.mark.parametrize("argv", [["solvers"], ["--help"], ["table", str(FINISHED)]], ids=["solvers", "help", "table"])
def test_a_reader_that_left_is_no_error(argv):
    """``coroute table DIR | head``: the pipe closes before the output is written; no traceback, no message."""
    script = Path(sys.executable).with_name("coroute")
    command = [str(script)] if script.exists() else [sys.executable, "-m", "coroute.cli"]
    read_end, write_end = os.pipe()
    os.close(read_end)  # the reader has gone before the first line
    try:
        proc = subprocess.run(command + argv, stdout=write_end, stderr=subprocess.PIPE, text=True, timeout=120)
    finally:
        os.close(write_end)
    assert proc.stderr == "" and proc.returncode in (0, 1), (proc.returncode, proc.stderr)
