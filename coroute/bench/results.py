"""The results file of a bench run, ``DIR/results.csv``: one row per finished (instance, solver, seed).

Rows are appended (and fsynced) one at a time as runs finish, so a run killed at any moment
leaves every finished row on disk and at most one torn last line, which :func:`read_results`
drops. ``mission_time_s`` is the evaluator's and is empty for an infeasible run;
``lower_bound_s`` is empty where the solver proved none. A row whose status is ``error``
records a solver that raised (its message in ``note``); it does not count as finished, so a
resumed run tries it again.

Reading checks every row (a whole seed, a known status, finite numbers, a feasible flag that
agrees with the mission time) and refuses a file that fails, with the line and the column
(:class:`ResultsFileError`): a table is never made from a garbled file. What is safe to
repair is repaired: a torn last line, a row repeated word for word, an error row that a later
run of the same task replaced.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import re
from collections.abc import Sequence
from pathlib import Path

from ..io.atomic import atomic_write_text
from ..io.errors import MissionFileError, shown
from ..io.text import read_text
from ..solver import Status
from .layout import RESULTS_FILE

RESULT_FIELDS = ("suite", "instance", "solver", "seed", "mission_time_s", "status", "lower_bound_s",
                 "runtime_s", "feasible", "machine", "note")
#: The status of a row whose solver raised instead of answering.
ERROR_STATUS = "error"


class ResultsFileError(MissionFileError):
    """A results file that cannot be read: the file, the line, the column and what is wrong."""


#: The columns every results file has (``note`` came later; files without it read with an empty note).
_REQUIRED = RESULT_FIELDS[:-1]
_STATUSES = frozenset(s.value for s in Status) | {ERROR_STATUS}
_ANSWERED = frozenset({Status.OPTIMAL.value, Status.FEASIBLE.value, Status.TIMEOUT.value})
_SEED = re.compile(r"[0-9]+")
_FIX = "; correct or delete the line (a deleted run is made again by the next bench)"


def row_key(row: dict) -> tuple[str, str, str, int]:
    """What identifies a run: (suite, instance, solver, seed)."""
    return (row["suite"], row["instance"], row["solver"], int(row["seed"]))


def read_results(path: str | os.PathLike, fields: Sequence[str] = RESULT_FIELDS) -> list[dict]:
    """The rows of a results file, as strings keyed by ``fields`` (default :data:`RESULT_FIELDS`).

    A torn last line (a run killed mid-write: no line end, or fewer fields than the header)
    is dropped; a missing file gives no rows. Files written before the ``note`` column
    existed read with an empty note. Another file of rows (``fields`` of its own, as the
    replanner study's) is checked for its structure only: CSV, and every row as long as the header.

    Raises
    ------
    ResultsFileError
        For a header that is not a results header, or a row that cannot be read (wrong
        number of fields, a bad seed, an unknown status, a number that is not finite, the
        same run recorded twice with different values), naming the file, line and column.
    MissionFileError
        For a file that is not UTF-8 text.
    """
    path = Path(path)
    if path.is_dir():
        path = path / RESULTS_FILE
    if not path.exists():
        return []
    return parse_results(read_text(path), str(path), fields)


def parse_results(text: str, source: str = "<results>", fields: Sequence[str] = RESULT_FIELDS) -> list[dict]:
    """The rows of results-file text; see :func:`read_results`."""
    bench = tuple(fields) == RESULT_FIELDS
    records: list[tuple[int, list[str]]] = []
    reader = csv.reader(io.StringIO(text))
    try:
        for record in reader:
            records.append((reader.line_num, record))
    except csv.Error as exc:  # a NUL byte, a field past the csv module's size limit
        raise ResultsFileError(source, "", max(1, reader.line_num), f"not CSV: {exc}{_FIX}") from None
    if not records:
        return []
    line, header = records[0]
    missing = [name for name in _REQUIRED if name not in header] if bench else []
    if missing or len(set(header)) != len(header):
        why = f"lacks {', '.join(missing)}" if missing else "repeats a column"
        raise ResultsFileError(source, "header", line, f"not a results header: it {why} (expected "
                                                       f"{','.join(fields)})")
    body = [(n, r) for n, r in records[1:] if r]  # blank lines hold nothing
    if body and (not text.endswith(("\n", "\r")) or len(body[-1][1]) != len(header)):
        body.pop()  # torn by a kill mid-write
    rows: list[dict] = []
    seen: dict[tuple, tuple[int, int]] = {}  # key -> (position in rows, line)
    for line, record in body:
        if len(record) != len(header):
            raise ResultsFileError(source, "", line, f"has {len(record)} fields, the header {len(header)}{_FIX}")
        row = dict(zip(header, record))
        for name in fields:
            row.setdefault(name, "")
        if not bench:
            rows.append(row)
            continue
        _check_row(row, line, source)
        key = row_key(row)
        if key not in seen:
            seen[key] = (len(rows), line)
            rows.append(row)
            continue
        at, first = seen[key]
        if rows[at] == row or row["status"] == ERROR_STATUS:
            continue  # the same line again, or an error after an answer: the first stands
        if rows[at]["status"] == ERROR_STATUS:
            rows[at] = row  # a retried run answered
            seen[key] = (at, line)
            continue
        raise ResultsFileError(source, "", line, f"the run {key[1]} {key[2]} seed {key[3]} of suite {key[0]} is "
                                                 f"already recorded at line {first}, with other values{_FIX}")
    return rows


def _check_row(row: dict, line: int, source: str) -> None:
    def fail(column: str, message: str):
        raise ResultsFileError(source, column, line, f"{message} (got {shown(row[column])}){_FIX}")

    for name in ("suite", "instance", "solver"):
        if not row[name]:
            fail(name, "must not be empty")
    if not _SEED.fullmatch(row["seed"]):
        fail("seed", "must be a whole number >= 0")
    if row["status"] not in _STATUSES:
        fail("status", f"must be one of {', '.join(sorted(_STATUSES))}")
    for name, required in (("mission_time_s", False), ("lower_bound_s", False), ("runtime_s", True)):
        if row[name] == "" and not required:
            continue
        try:
            value = float(row[name])
        except ValueError:
            value = math.nan
        if not math.isfinite(value) or value < 0:
            fail(name, "must be a finite number >= 0" + ("" if required else " or empty"))
    if row["feasible"] not in ("True", "False"):
        fail("feasible", "must be True or False")
    answered = row["status"] in _ANSWERED
    if (row["feasible"] == "True") != answered:
        fail("feasible", f"disagrees with the status {row['status']!r}")
    if (row["mission_time_s"] != "") != answered:
        fail("mission_time_s", f"must be {'given' if answered else 'empty'} for the status {row['status']!r}")


def write_results(path: str | os.PathLike, rows: list[dict], fields: Sequence[str] = RESULT_FIELDS) -> bool:
    """(Re)write a results file atomically: the header and ``rows``.

    A file that already holds exactly that text is left alone, so that a finished bench
    folder can be read, and resumed with nothing to do, where it cannot be written.

    Returns
    -------
    bool
        Whether the file was written.
    """
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=fields, lineterminator="\n", extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    text = buffer.getvalue()
    path = Path(path)
    try:
        if path.read_bytes() == text.encode("utf-8"):
            return False
    except FileNotFoundError:
        pass
    atomic_write_text(path, text)
    return True


def append_result(path: str | os.PathLike, row: dict, fields: Sequence[str] = RESULT_FIELDS) -> None:
    """Append one row and make it durable before returning (a kill after this keeps it)."""
    with open(path, "a", newline="", encoding="utf-8") as handle:
        csv.DictWriter(handle, fieldnames=fields, lineterminator="\n", extrasaction="ignore").writerow(row)
        handle.flush()
        os.fsync(handle.fileno())


def read_folder_json(path: str | os.PathLike) -> dict:
    """One of a bench folder's small JSON files (``config.json``, ``suites.json``): a JSON object.

    Raises
    ------
    ResultsFileError
        When it is not a JSON object (or not UTF-8 text), naming the file and line.
    """
    path = Path(path)
    try:
        value = json.loads(read_text(path))
    except json.JSONDecodeError as exc:
        raise ResultsFileError(str(path), "", exc.lineno, f"not valid JSON: {exc.msg} (column {exc.colno}); "
                                                          "correct or delete the file") from None
    if not isinstance(value, dict):
        raise ResultsFileError(str(path), "", 1, f"must hold a JSON object (got {shown(value)}); correct or "
                                                 "delete the file")
    return value


def as_float(value: str | None) -> float | None:
    """A numeric cell, or None when it is empty."""
    return float(value) if value not in ("", None) else None
