"""The results file of a bench run, ``DIR/results.csv``: one row per finished (instance, solver, seed).

Rows are appended (and fsynced) one at a time as runs finish, so a run killed at any moment
leaves every finished row on disk and at most one torn last line, which :func:`read_results`
drops. ``mission_time_s`` is the evaluator's and is empty for an infeasible run;
``lower_bound_s`` is empty where the solver proved none. A row whose status is ``error``
records a solver that raised (its message in ``note``); it does not count as finished, so a
resumed run tries it again.
"""

from __future__ import annotations

import csv
import io
import os
from collections.abc import Sequence
from pathlib import Path

from ..io.atomic import atomic_write_text
from .layout import RESULTS_FILE

RESULT_FIELDS = ("suite", "instance", "solver", "seed", "mission_time_s", "status", "lower_bound_s",
                 "runtime_s", "feasible", "machine", "note")
#: The status of a row whose solver raised instead of answering.
ERROR_STATUS = "error"


def row_key(row: dict) -> tuple[str, str, str, int]:
    """What identifies a run: (suite, instance, solver, seed)."""
    return (row["suite"], row["instance"], row["solver"], int(row["seed"]))


def read_results(path: str | os.PathLike, fields: Sequence[str] = RESULT_FIELDS) -> list[dict]:
    """The rows of a results file, as strings keyed by ``fields`` (default :data:`RESULT_FIELDS`).

    A torn last line (a run killed mid-write: no line end, or fewer fields than the header)
    is dropped; a missing file gives no rows. Files written before the ``note`` column
    existed read with an empty note.
    """
    path = Path(path)
    if path.is_dir():
        path = path / RESULTS_FILE
    if not path.exists():
        return []
    text = path.read_text(encoding="utf-8")
    reader = csv.DictReader(io.StringIO(text))
    rows = list(reader)
    if rows and (not text.endswith("\n") or None in rows[-1] or any(v is None for v in rows[-1].values())):
        rows = rows[:-1]
    header = reader.fieldnames or ()
    for row in rows:
        for name in fields:
            if name not in header:
                row[name] = ""
    return rows


def write_results(path: str | os.PathLike, rows: list[dict], fields: Sequence[str] = RESULT_FIELDS) -> None:
    """(Re)write a results file atomically: the header and ``rows``."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=fields, lineterminator="\n", extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_text(path, buffer.getvalue())


def append_result(path: str | os.PathLike, row: dict, fields: Sequence[str] = RESULT_FIELDS) -> None:
    """Append one row and make it durable before returning (a kill after this keeps it)."""
    with open(path, "a", newline="", encoding="utf-8") as handle:
        csv.DictWriter(handle, fieldnames=fields, lineterminator="\n", extrasaction="ignore").writerow(row)
        handle.flush()
        os.fsync(handle.fileno())


def as_float(value: str | None) -> float | None:
    """A numeric cell, or None when it is empty."""
    return float(value) if value not in ("", None) else None
