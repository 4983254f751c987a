"""The command line refuses bad options and unwritable outputs in one line, exit 2, writing nothing."""

from __future__ import annotations

import errno
import os
import subprocess
import sys
from pathlib import Path

import pytest

from coroute.cli import main
from coroute.io import atomic as atomic_module

TINY = Path(__file__).parent / "io" / "data" / "tiny.state.yaml"


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def assert_one_line_error(code: int, err: str, *fragments: str) -> None:
    assert code == 2, err
    assert err.startswith("coroute: error: ") and err.endswith("\n") and err.count("\n") == 1, err
    assert "Traceback" not in err
    for fragment in fragments:
        assert fragment in err, err


@pytest.mark.parametrize("options, fragments", [
    (["--time-limit", "nan"], ["--time-limit", "finite number of seconds above 0", "'nan'"]),
    (["--time-limit", "inf"], ["--time-limit", "'inf'"]),
    (["--time-limit", "-5"], ["--time-limit", "'-5'"]),
    (["--time-limit", "0"], ["--time-limit", "'0'"]),
    (["--time-limit", "soon"], ["--time-limit", "expected a number of seconds"]),
    (["--iterations", "-3"], ["--iterations", ">= 0", "'-3'"]),
    (["--iterations", "1e3"], ["--iterations", "whole number"]),
    (["--no-improvement", "0"], ["--no-improvement", ">= 1"]),
    (["--seed", "-1"], ["--seed", "from 0 to 2147483647"]),
    (["--seed", "9" * 30], ["--seed", "from 0 to 2147483647"]),
    (["--param", "novalue"], ["--param expects KEY=VALUE"]),
    (["--param", "=3"], ["--param expects KEY=VALUE"]),
    (["--param", "x={"], ["--param 'x={'", "invalid YAML"]),
    (["--param", "x=!!float abc"], ["--param", "invalid value 'abc'"]),
    (["--param", "x=&a [*a]"], ["--param", "recursive alias"]),
    (["--bogus"], ["unrecognized arguments: --bogus", "--help"]),
])
def test_bad_solve_options(options, fragments, tmp_path, capsys):
    out = tmp_path / "out"
    code, stdout, err = run(capsys, "solve", str(TINY), "--solver", "greedy", "--out", str(out), *options)
    assert_one_line_error(code, err, *fragments)
    assert stdout == "" and not out.exists()  # refused before any work


@pytest.mark.parametrize("argv, fragments", [
    (["generate", "paper", "--size", "U15G5", "--count", "0"], ["--count", ">= 1"]),
    (["generate", "paper", "--size", "U15G5", "--seed", "-2"], ["--seed"]),
    (["bench", str(TINY), "--seeds", "-1"], ["--seeds", ">= 1"]),
    (["bench", str(TINY), "--workers", "0"], ["--workers", ">= 1"]),
    (["bench", str(TINY), "--first", "-1"], ["--first", ">= 1"]),
    (["bench", str(TINY), "--tolerance", "nan"], ["--tolerance", "finite number >= 0"]),
    (["bench", str(TINY), "--time-limit", "-1"], ["--time-limit"]),
    (["bound", str(TINY), "--time-limit", "inf"], ["--time-limit"]),
    ([], ["the following arguments are required: COMMAND"]),
    (["solve"], ["required: STATE.yaml, --out"]),
])
def test_bad_options_of_other_commands(argv, fragments, tmp_path, capsys):
    code, _, err = run(capsys, *argv, *(["--out", str(tmp_path / "out")] if argv[:1] in (["generate"], ["bench"])
                                        else []))
    assert_one_line_error(code, err, *fragments)
    assert not (tmp_path / "out").exists()


def test_help_returns_zero_in_process(capsys):
    code, out, _ = run(capsys, "solve", "--help")
    assert code == 0 and "usage: coroute solve" in out


@pytest.mark.parametrize("command", ["solve", "generate"])
def test_an_out_that_is_a_file_is_refused_before_the_work(command, tmp_path, capsys):
    target = tmp_path / "taken"
    target.write_text("keep me")
    argv = [command, str(TINY), "--solver", "greedy"] if command == "solve" else [command, "paper", "--size", "U15G5"]
    code, _, err = run(capsys, *argv, "--out", str(target))
    assert_one_line_error(code, err, f"--out {target}: is a file, not a folder")
    assert target.read_text() == "keep me"


def test_an_out_below_a_file_or_too_long_is_one_line(tmp_path, capsys):
    (tmp_path / "f").write_text("x")
    code, _, err = run(capsys, "solve", str(TINY), "--solver", "greedy", "--out", str(tmp_path / "f" / "sub"))
    assert_one_line_error(code, err, "--out", "Not a directory")
    code, _, err = run(capsys, "solve", str(TINY), "--solver", "greedy", "--out", str(tmp_path / ("n" * 300)))
    assert_one_line_error(code, err, "--out", "File name too long")


def test_a_full_disk_writes_none_of_the_three_files(tmp_path, capsys, monkeypatch):
    out = tmp_path / "out"

    def full(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(atomic_module.os, "fsync", full)
    code, _, err = run(capsys, "solve", str(TINY), "--solver", "greedy", "--out", str(out))
    assert_one_line_error(code, err, "tiny.state.uav.yaml: No space left on device")
    assert os.listdir(out) == []  # no temporary file, no plan without its action plans


def test_an_unwritable_out_folder_is_refused_before_solving(tmp_path, capsys, monkeypatch):
    out = tmp_path / "out"
    out.mkdir()
    real_access = os.access
    monkeypatch.setattr(os, "access", lambda path, mode: False if Path(path) == out else real_access(path, mode))
    code, stdout, err = run(capsys, "solve", str(TINY), "--solver", "greedy", "--out", str(out))
    assert_one_line_error(code, err, f"--out {out}: cannot write in this folder")
    assert stdout == ""


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() == 0, reason="root writes into read-only folders")
def test_a_read_only_out_folder(tmp_path, capsys):
    out = tmp_path / "ro"
    out.mkdir()
    out.chmod(0o500)
    try:
        code, _, err = run(capsys, "solve", str(TINY), "--solver", "greedy", "--out", str(out))
    finally:
        out.chmod(0o700)
    assert_one_line_error(code, err, "cannot write in this folder")


def test_a_solver_refusing_its_parameters_is_one_line(tmp_path, capsys, monkeypatch):
    import coroute.solver

    def picky(instance, name=None, *, seed=0, stop=None, **params):
        raise ValueError(f"unknown parameter {sorted(params)[0]!r} (takes: rounds)")

    monkeypatch.setattr(coroute.solver, "solve", picky)
    code, _, err = run(capsys, "solve", str(TINY), "--solver", "greedy", "--param", "ronuds=3", "--out",
                       str(tmp_path))
    assert_one_line_error(code, err, "greedy: unknown parameter 'ronuds' (takes: rounds)")


@pytest.mark.parametrize("make", [
    lambda d: d / "missing.yaml",
    lambda d: d,  # a directory
    lambda d: (d / "f").write_text("x") or d / "f" / "state.yaml",  # through a file
    lambda d: os.symlink("loop", d / "loop") or d / "loop",
    lambda d: d / ("n" * 300 + ".yaml"),
])
def test_state_paths_that_cannot_be_read(make, tmp_path, capsys):
    path = make(tmp_path)
    code, _, err = run(capsys, "solve", str(path), "--out", str(tmp_path / "out"))
    assert_one_line_error(code, err, str(path))


def test_the_console_script_escapes_what_it_cannot_print(tmp_path):
    name = os.fsdecode(b"caf\xff")  # not UTF-8: the name holds a surrogate escape
    out = tmp_path / name
    env = {**os.environ, "PYTHONIOENCODING": "utf-8"}
    proc = subprocess.run([sys.executable, "-m", "coroute.cli", "generate", "paper", "--size", "U15G5", "--out",
                           os.fsencode(out)], capture_output=True, timeout=120, env=env)
    assert proc.returncode == 0 and b"Traceback" not in proc.stderr, proc.stderr
    assert b"caf\\udcff" in proc.stdout
    proc = subprocess.run([sys.executable, "-m", "coroute.cli", "solve", os.fsencode(tmp_path / name / "x.yaml"),
                           "--out", os.fsencode(out)], capture_output=True, timeout=120, env=env)
    assert proc.returncode == 2 and proc.stderr.count(b"\n") == 1 and b"Traceback" not in proc.stderr
