"""A bench folder's results.csv: garbled files refused with the line named, safe repairs made,
and a finished folder read (and resumed) without writing anything."""

from __future__ import annotations

from pathlib import Path

import pytest

from coroute.bench import run_bench
from coroute.bench.results import RESULT_FIELDS, ResultsFileError, parse_results, read_results
from coroute.cli import main
from coroute.io import atomic as atomic_module

TINY = Path(__file__).parent / "io" / "data" / "tiny.state.yaml"
HEADER = ",".join(RESULT_FIELDS)
GOOD = "S,I,greedy,0,58.0,feasible,,0.01,True,m,"
INFEASIBLE = "S,J,greedy,0,,infeasible,,0.01,False,m,"
ERROR = "S,I,greedy,0,,error,,0.0,False,m,ValueError: boom"


def text(*rows: str, header: str = HEADER) -> str:
    return "\n".join((header, *rows)) + "\n"


@pytest.mark.parametrize("rows, line, fragments", [
    ([GOOD, "S,I,greedy,x,58.0,feasible,,0.01,True,m,"], 3, ["seed: must be a whole number >= 0 (got 'x')"]),
    ([GOOD.replace(",0,", ",-1,")], 2, ["seed:", "'-1'"]),
    ([GOOD.replace("58.0", "NaNx")], 2, ["mission_time_s: must be a finite number >= 0 or empty (got 'NaNx')"]),
    ([GOOD.replace("58.0", "nan")], 2, ["mission_time_s:", "'nan'"]),
    ([GOOD.replace("58.0", "inf")], 2, ["mission_time_s:", "'inf'"]),
    ([GOOD.replace(",,0.01", ",-3,0.01")], 2, ["lower_bound_s:", "'-3'"]),
    ([GOOD.replace("0.01", "")], 2, ["runtime_s: must be a finite number >= 0 (got '')"]),
    ([GOOD.replace("feasible,", "great,")], 2, ["status: must be one of", "'great'"]),
    ([GOOD.replace("True", "yes")], 2, ["feasible: must be True or False"]),
    ([GOOD.replace("True", "False")], 2, ["feasible: disagrees with the status 'feasible'"]),
    ([INFEASIBLE.replace(",,infeasible", ",12.0,infeasible")], 2, ["mission_time_s: must be empty"]),
    ([GOOD.replace("S,", ",", 1)], 2, ["suite: must not be empty"]),
    ([GOOD, "\x1b[2J garbage, more, garbage", INFEASIBLE], 3, ["has 3 fields, the header 11"]),
    ([GOOD, GOOD.replace("58.0", "61.0")], 3, ["already recorded at line 2, with other values"]),
])
def test_a_garbled_row_is_refused_with_its_line_and_column(rows, line, fragments):
    with pytest.raises(ResultsFileError) as info:
        parse_results(text(*rows), "DIR/results.csv")
    err = info.value
    assert err.line == line and str(err).startswith(f"DIR/results.csv:{line}: "), str(err)
    assert "correct or delete the line" in str(err) and "\n" not in str(err)
    for fragment in fragments:
        assert fragment in str(err), str(err)


@pytest.mark.parametrize("header, fragment", [
    ("suite,instance,solvr,seed,mission_time_s,status,lower_bound_s,runtime_s,feasible,machine", "lacks solver"),
    ("garbage", "lacks suite, instance"),
    (HEADER + ",seed", "repeats a column"),
])
def test_a_broken_header_is_refused(header, fragment):
    with pytest.raises(ResultsFileError, match=f"results.csv:1: header: not a results header: it {fragment}"):
        parse_results(text(GOOD, header=header), "results.csv")


def test_nul_bytes_and_non_utf8_bytes_are_refused_with_a_line(tmp_path):
    path = tmp_path / "results.csv"
    path.write_text(text(GOOD, "S,K,greedy,0,1.0,feas\0ible,,0.1,True,m,"))
    with pytest.raises(ResultsFileError, match=r"results.csv:3: status: .* \(got 'feas\\x00ible'\)"):
        read_results(path)
    path.write_text(text(GOOD, 'S,K,greedy,0,1.0,feasible,,0.1,True,m,"' + "x" * 200_000 + '"'))
    with pytest.raises(ResultsFileError, match=r"results.csv:3: not CSV: field larger than field limit"):
        read_results(path)
    path.write_bytes(text(GOOD).encode() + b"S,K,gr\xffedy,0,,infeasible,,0.1,False,m,\n")
    with pytest.raises(Exception, match=r"results.csv:3: is not UTF-8 text: byte 0xff"):
        read_results(path)


def test_safe_repairs():
    # A line repeated word for word, an error a later run replaced, an error after an answer,
    # blank lines, a file without the note column, and a torn last line.
    rows = parse_results(text(GOOD, "", GOOD, INFEASIBLE, ERROR, "S,I,greedy,1,,error,,0.0,False,m,x",
                              "S,I,greedy,1,57.0,timeout,,5.0,True,m,", "S,I,greedy,2,5"))
    assert [(r["instance"], r["seed"], r["status"]) for r in rows] == [
        ("I", "0", "feasible"), ("J", "0", "infeasible"), ("I", "1", "timeout")]
    old = parse_results("\n".join([HEADER.removesuffix(",note"), GOOD.removesuffix(",")]) + "\n")
    assert old[0]["note"] == "" and old[0]["mission_time_s"] == "58.0"
    assert parse_results("") == [] and parse_results(HEADER + "\n") == []


@pytest.fixture()
def finished(tmp_path) -> Path:
    out = tmp_path / "bench"
    assert main(["bench", str(TINY), "--solvers", "greedy", "--seeds", "2", "--out", str(out)]) == 0
    return out


def test_a_finished_folder_is_read_and_resumed_without_writing(finished, capsys, monkeypatch):
    capsys.readouterr()
    before = {p: p.read_bytes() for p in finished.rglob("*") if p.is_file()}

    def refuse(*args, **kwargs):
        raise PermissionError(13, "Read-only file system", str(finished))

    monkeypatch.setattr(atomic_module.tempfile, "mkstemp", refuse)
    monkeypatch.setattr("coroute.bench.run._log_session", refuse)
    assert main(["table", str(finished)]) == 0
    table = capsys.readouterr().out
    assert main(["bench", str(TINY), "--solvers", "greedy", "--seeds", "2", "--out", str(finished)]) == 0
    out = capsys.readouterr().out
    assert table.strip() in out and "(0 run now)" in out
    assert {p: p.read_bytes() for p in finished.rglob("*") if p.is_file()} == before


def test_a_bench_resumes_a_repaired_file_and_writes_it_clean(finished):
    results = finished / "results.csv"
    clean = results.read_text()
    lines = clean.splitlines(keepends=True)
    results.write_text("".join(lines + lines[1:2]) + "S,tiny.state,greedy,1,5")  # a repeated row, a torn one
    run = run_bench([TINY], ["greedy"], out=finished, seeds=2)
    assert run.ran == 0 and results.read_text() == clean


@pytest.mark.parametrize("name, content, fragment", [
    ("results.csv", text(GOOD, "S,I,greedy,0,58.0,feasible,,0.01,True", INFEASIBLE), "results.csv:3: has 9 fields"),
    ("results.csv", text(GOOD.replace("0.01", "fast")), "results.csv:2: runtime_s:"),
    ("suites.json", "{not json", "suites.json:1: not valid JSON"),
    ("suites.json", "[1, 2]", "suites.json:1: must hold a JSON object"),
])
def test_table_on_a_garbled_folder_is_one_line(finished, capsys, name, content, fragment):
    (finished / name).write_text(content)
    capsys.readouterr()
    code = main(["table", str(finished)])
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("coroute: error: ") and err.count("\n") == 1
    assert fragment in err and str(finished) in err


def test_bench_on_a_garbled_config_is_one_line(finished, capsys):
    (finished / "config.json").write_text('{"stop": ')
    capsys.readouterr()
    code = main(["bench", str(TINY), "--solvers", "greedy", "--out", str(finished)])
    err = capsys.readouterr().err
    assert code == 2 and "config.json:1: not valid JSON" in err and err.count("\n") == 1


def test_a_file_of_other_rows_is_checked_for_its_structure_only():
    fields = ("mission", "outcome", "time_s")
    rows = parse_results("mission,outcome,time_s\nm1,done,12.5\nm2,error,\nm3,do", "study.csv", fields)
    assert [r["mission"] for r in rows] == ["m1", "m2"]  # any values; the torn last line dropped
    with pytest.raises(ResultsFileError, match=r"study.csv:3: has 2 fields, the header 3"):
        parse_results("mission,outcome,time_s\nm1,done,12.5\nm2,error\nm3,done,1.0\n", "study.csv", fields)
