"""What the benchmark scripts share: the committed paper suites, the machine tag and CSV files.

The scripts run as ``python benchmarks/<script>.py``, so this module is imported as ``_common``.
"""

from __future__ import annotations

import contextlib
import csv
import fcntl
import io
import math
import os
from pathlib import Path

from coroute.bench.run import machine_tag
from coroute.io.atomic import atomic_write_text

ROOT = Path(__file__).resolve().parent.parent
SUITES = ROOT / "instances" / "paper"

__all__ = ["ROOT", "SUITES", "finite_float", "load_instance", "locked", "machine_tag", "read_csv", "write_atomic",
           "write_csv"]


def load_instance(suite: str, k: int):
    """Instance ``k`` of a paper suite: the committed state file, else the generator with seed ``k``."""
    path = SUITES / suite / f"{suite}-{k:04d}.yaml"
    if path.exists():
        from coroute.io import read_state

        return read_state(path)
    from coroute.generate import paper

    return paper(suite, k)


def read_csv(path: Path) -> list[dict]:
    """The rows of a CSV file, or none when it does not exist."""
    if not path.exists():
        return []
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def write_csv(path: Path, rows: list[dict], fields) -> None:
    """Write ``rows`` (extra keys ignored) atomically."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=fields, extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_text(path, buffer.getvalue())


def write_atomic(path: Path, text: str) -> None:
    """Write ``text`` atomically (missing folders created)."""
    atomic_write_text(path, text)


def finite_float(value) -> float | None:
    """A CSV cell as a finite float; None for an empty, malformed or infinite cell."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


@contextlib.contextmanager
def locked(path: str | os.PathLike | None):
    """Hold an exclusive ``flock`` on ``path`` for the duration (no lock when None), so that timed
    runs of scripts sharing one lock file take turns (and interleave between instances)."""
    if path is None:
        yield
        return
    with open(path, "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)
