"""The manager's journal: an append-only JSON-lines file, one record per line, fsynced per record.

Every record is ``{"rec": KIND, ...}``; the manager writes one when the mission starts (the
mission itself, the clock, the options), for every plan version it dispatches, every
completion it accepts, every target served, inserted or withdrawn, every trigger and replan,
and when the mission ends. A restarted manager replays the file (:func:`read_journal`) to
rebuild the live state, the plans (version, ``ins_id`` s) and the accounts, and goes on from
there, appending to the same file.

A record is written with one ``write`` of a whole line and fsynced before the manager acts on
it, so a crash leaves at most one partial line at the end, which :func:`read_journal` drops (and
says so); a partial line anywhere else is an error naming its line.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from ..json_ready import json_ready

JOURNAL_VERSION = 1


class JournalError(ValueError):
    """A journal that cannot be replayed (the message names the file and line)."""


class Journal:
    """Appends records to ``path`` (created when missing).

    Parameters
    ----------
    path
        The journal file.
    fsync
        fsync after each record (tests of the replay logic may turn it off).
    """

    def __init__(self, path: str | os.PathLike, *, fsync: bool = True):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fsync = fsync
        self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        self.records = 0

    def append(self, rec: str, **data) -> dict:
        """Write one record and make it durable; returns it."""
        if self._fd is None:
            raise ValueError(f"journal {self.path} is closed")
        record = {"rec": rec, **json_ready(data)}
        line = json.dumps(record, separators=(",", ":"), allow_nan=False) + "\n"
        os.write(self._fd, line.encode("utf-8"))
        if self._fsync:
            os.fsync(self._fd)
        self.records += 1
        return record

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def __enter__(self) -> Journal:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def read_journal(path: str | os.PathLike) -> tuple[list[dict], bool]:
    """The records of a journal, in order, and whether a torn last line was dropped.

    Raises
    ------
    JournalError
        When a line other than the last is not a JSON record, or the first record is not the
        mission's start.
    """
    path = Path(path)
    lines = path.read_bytes().split(b"\n")
    records: list[dict] = []
    torn = False
    last = len(lines) - 1
    while last >= 0 and not lines[last]:
        last -= 1
    for number, raw in enumerate(lines[:last + 1], start=1):
        try:
            record = json.loads(raw.decode("utf-8"))
            if not isinstance(record, dict) or not isinstance(record.get("rec"), str):
                raise ValueError("not a record")
        except ValueError as exc:
            if number == last + 1 and not raw.endswith(b"}"):
                torn = True  # the crash came in the middle of writing it
                break
            raise JournalError(f"{path}:{number}: not a journal record ({exc})") from None
        records.append(record)
    if records and records[0]["rec"] != "start":
        raise JournalError(f"{path}:1: a journal starts with the mission's 'start' record (got {records[0]['rec']!r})")
    if records and records[0].get("journal") != JOURNAL_VERSION:
        raise JournalError(f"{path}:1: journal version {records[0].get('journal')!r}; this version reads "
                           f"{JOURNAL_VERSION}")
    return records, torn
