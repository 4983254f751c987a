"""Where everything of a bench lives: the bench folder's files and a suite folder's state files.

A leaf module (it imports nothing of :mod:`coroute.bench`), so that the runner, the tables,
the best-known files and the executors all read the layout from one place::

    DIR/results.csv       one row per finished (instance, solver, seed)   RESULTS_FILE
    DIR/config.json       the stopping criterion and parameters           CONFIG_FILE
    DIR/sessions.jsonl    the code version of each session                SESSIONS_FILE
    DIR/suites.json       where each suite folder lives                   SUITES_FILE
    DIR/plans/<suite>/<instance>.<solver>.s<seed>.plan.yaml               plan_path()
    instances/best_known/<family>-<size>.yaml                             BEST_KNOWN_DIR
"""

from __future__ import annotations

import errno
import os
from pathlib import Path

RESULTS_FILE = "results.csv"
CONFIG_FILE = "config.json"
SESSIONS_FILE = "sessions.jsonl"
SUITES_FILE = "suites.json"
PLANS_DIR = "plans"
#: The folder of best-known files, beside the families under ``instances/``.
BEST_KNOWN_DIR = "best_known"
#: Files in a suite folder that are not state files: action plans and plan files.
NOT_STATE_SUFFIXES = (".uav.yaml", ".ugv.yaml", ".plan.yaml")


def plan_path(out: str | os.PathLike, suite: str, instance: str, solver: str, seed: int) -> Path:
    """Where a bench run keeps the plan of one finished run."""
    return Path(out) / PLANS_DIR / suite / f"{instance}.{solver}.s{seed}.plan.yaml"


def suite_name(suite: str | os.PathLike) -> str:
    """A suite's name: its folder's name (for a single file, the folder holding it)."""
    path = Path(suite)
    return path.parent.name if path.is_file() else path.name


def suite_files(suite: str | os.PathLike, first: int | None = None) -> list[Path]:
    """The state files of a suite folder, sorted by name (or the one file given)."""
    path = Path(suite)
    if path.is_file():
        return [path]
    if not path.is_dir():
        path.stat()  # raises what is wrong: missing, a symbolic-link loop, a name too long, no permission
        raise NotADirectoryError(errno.ENOTDIR, "not a folder of state files nor a state file", str(path))
    files = sorted(p for p in path.glob("*.yaml") if not p.name.endswith(NOT_STATE_SUFFIXES))
    if not files:
        raise ValueError(f"suite {str(path)!r} holds no state YAML files")
    return files[:first] if first is not None else files
