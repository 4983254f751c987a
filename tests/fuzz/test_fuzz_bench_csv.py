"""Fuzzing a bench folder's results.csv: read, or refused naming the line; what reads tabulates and
writes back to the same rows; ``coroute table`` on it exits 0 or 2 in one line."""

from __future__ import annotations

import contextlib
import io
import itertools
import tempfile
from pathlib import Path

from fuzzing import attempt, check_exit, fuzz_settings
from hypothesis import given
from hypothesis import strategies as st

from coroute.bench.results import RESULT_FIELDS, parse_results, write_results
from coroute.bench.table import format_table, summarise
from coroute.cli import main

HEADER = ",".join(RESULT_FIELDS)
ROWS = [
    "U15G5,U15G5-0000,greedy,0,5852.25,feasible,,0.0021,True,host-x86_64-2cpu-py3.11,",
    "U15G5,U15G5-0000,toursplit,0,4211.5,timeout,3900.0,2.0,True,host-x86_64-2cpu-py3.11,",
    "U15G5,U15G5-0001,exact,0,4100.0,optimal,4100.0,1.25,True,host-x86_64-2cpu-py3.11,",
    "U15G5,U15G5-0001,greedy,1,,infeasible,,0.003,False,host-x86_64-2cpu-py3.11,",
    'U30G10,U30G10-0000,drl-sample,0,,error,,0.0,False,host,"RuntimeError: out of memory, at x.py:3"',
]
BASE = "\n".join([HEADER, *ROWS]) + "\n"
CELLS = ("", "x", "NaNx", "nan", "inf", "-inf", "-1", "-0.0", "1e309", "1e-320", "9" * 400, "0x10", "1_0", " 1",
         "True", "False", "true", "yes", "feasible", "error", "optimal", "timeout", "infeasible", "unknown",
         '"', '"a,b"', '""', "\x00", "é", "\x1b[2J", "a" * 300, "U15G5", "greedy", "0", "2.5")
_CELL = st.sampled_from(CELLS)


@st.composite
def mutated_results(draw) -> str:
    lines = BASE.splitlines()
    for _ in range(draw(st.integers(1, 3))):
        how = draw(st.sampled_from(["cell", "cell", "delete", "duplicate", "swap", "garbage", "header", "cut",
                                    "column", "blank"]))
        i = draw(st.integers(0, len(lines) - 1)) if lines else 0
        if not lines:
            lines = [""]
        if how == "cell":
            cells = lines[i].split(",")
            cells[draw(st.integers(0, len(cells) - 1))] = draw(_CELL)
            lines[i] = ",".join(cells)
        elif how == "delete":
            del lines[i]
        elif how == "duplicate":
            lines.insert(draw(st.integers(0, len(lines))), lines[i])
        elif how == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        elif how == "garbage":
            lines.insert(i, draw(st.sampled_from(["\x00\x01\x02", "<<<<<<< HEAD", "garbage", ",,,,", "#", "a,b"])))
        elif how == "header":
            names = HEADER.split(",")
            names[draw(st.integers(0, len(names) - 1))] = draw(st.sampled_from(["solvr", "", "seed", "x"]))
            lines[0] = ",".join(names)
        elif how == "cut":
            at = draw(st.integers(0, len(lines[i])))
            lines[i] = lines[i][:at]
        elif how == "column":
            lines = [line + "," + draw(_CELL) for line in lines]
        else:
            lines.insert(i, "")
    text = "\n".join(lines)
    return text + ("\n" if draw(st.booleans()) else "")


_folders = itertools.count()
_BASE_DIR = tempfile.TemporaryDirectory(prefix="coroute-fuzz-csv-")


def tabulate_and_rewrite(rows: list[dict]) -> None:
    cells = summarise(rows)
    format_table(cells)
    format_table(cells, layout="long")
    path = Path(_BASE_DIR.name) / f"rewrite-{next(_folders)}.csv"
    write_results(path, rows)
    assert parse_results(path.read_text(), str(path)) == [{k: r[k] for k in RESULT_FIELDS} for r in rows]


def table_command(text: str) -> tuple[int, str]:
    folder = Path(_BASE_DIR.name) / f"bench-{next(_folders)}"
    folder.mkdir()
    (folder / "results.csv").write_text(text, encoding="utf-8", newline="")
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(["table", str(folder)])
    return code, err.getvalue()


@fuzz_settings(300)
@given(mutated_results())
def test_mutated_results_files(text):
    outcome, rows = attempt("results.csv", lambda: parse_results(text, "DIR/results.csv"), text)
    if outcome == "ok":
        attempt("results.csv", lambda: tabulate_and_rewrite(rows), text)
    _, (code, err) = attempt("coroute table", lambda: table_command(text), text)
    check_exit("coroute table", code, err, {0} if outcome == "ok" else {2}, text)
