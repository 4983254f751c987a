"""Run solvers over instance suites, scoring every plan with the evaluator.

Every (instance, solver, seed) is one :class:`Task`. Tasks run here, in a pool of local
processes, or on a Dask cluster (:mod:`coroute.bench.dask_executor`); whichever ran it,
the result comes back to this process, which writes the plan to
``DIR/plans/<suite>/<instance>.<solver>.s<seed>.plan.yaml`` and then appends the row to
``DIR/results.csv``. A killed run therefore resumes where it stopped: rows already in the
file are never recomputed. ``DIR/config.json`` records the stopping criterion and solver
parameters, so that a resume cannot silently mix results made under different budgets, and
``DIR/sessions.jsonl`` the code version (git commit) each session ran with.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path

from ..io.atomic import atomic_write_text
from ..io.emit import dump
from ..io.text import read_text
from .dask_executor import dask_results
from .layout import CONFIG_FILE, RESULTS_FILE, SESSIONS_FILE, SUITES_FILE, plan_path, suite_files, suite_name
from .progress import ProgressBar
from .results import ERROR_STATUS, append_result, read_folder_json, read_results, row_key, write_results
from .task import Task, machine_tag, run_task


class BenchConfigError(ValueError):
    """A bench folder holds results made under another stopping criterion or other parameters."""


@dataclass(frozen=True)
class BenchRun:
    """What :func:`run_bench` did.

    Attributes
    ----------
    out
        The bench folder.
    rows
        Every row of ``results.csv`` for the tasks of this bench, finished now or before.
    ran
        How many tasks ran in this call (the rest were already finished).
    errors
        Rows of tasks whose solver raised (status ``error``, message in ``note``).
    """

    out: Path
    rows: list[dict]
    ran: int
    errors: list[dict] = field(default_factory=list)


def bench_tasks(suites: Iterable[str | os.PathLike], solvers: Sequence[str], *, seeds: int = 1,
                first: int | None = None) -> list[Task]:
    """Every (instance, solver, seed) of the bench, instance by instance.

    Raises
    ------
    ValueError
        When two different suites share a name (their rows could not be told apart).
    """
    suites = list(suites)
    files = {suite: suite_files(suite, first) for suite in suites}  # each suite exists before it is resolved
    seen: dict[str, Path] = {}
    for suite in suites:
        name, where = suite_name(suite), Path(suite).resolve()
        where = where.parent if where.is_file() else where
        if seen.setdefault(name, where) != where:
            raise ValueError(f"suites {str(seen[name])!r} and {str(where)!r} are both named {name!r}")
    return [Task(suite_name(suite), str(path), solver, seed)
            for suite in suites for path in files[suite] for solver in solvers for seed in range(seeds)]


def describe_stop(stop) -> str | None:
    """A stopping criterion as recorded in ``config.json`` (its repr: the dataclasses spell their budget)."""
    return None if stop is None else repr(stop)


def _check_states(tasks: list[Task]) -> None:
    """Read every state file of the bench before anything is written or run, so that a broken
    one is named at once, not hours into a bench that it then stops."""
    from ..io import parse_state

    for path in dict.fromkeys(t.path for t in tasks):
        parse_state(read_text(path), source=path)


def _check_config(out: Path, stop, params: dict) -> None:
    config = {"stop": describe_stop(stop), "params": params}
    path = out / CONFIG_FILE
    if path.exists():
        recorded = read_folder_json(path)
        if recorded != json.loads(json.dumps(config)):
            raise BenchConfigError(
                f"{out} holds results made with stop={recorded.get('stop')} params={recorded.get('params')}, "
                f"not stop={config['stop']} params={params}; give another --out to compare budgets")
    else:
        atomic_write_text(path, json.dumps(config, indent=2, sort_keys=True) + "\n")


def _record_suites(out: Path, suites) -> None:
    """Remember where each suite lives (relative to ``out``, so the folder can move with its
    repository), so that tables can find the suite's best-known file."""
    path = out / SUITES_FILE
    recorded = read_folder_json(path) if path.exists() else {}
    known = dict(recorded)
    for suite in suites:
        folder = Path(suite).resolve()
        folder = folder.parent if folder.is_file() else folder
        known[suite_name(suite)] = Path(os.path.relpath(folder, out.resolve())).as_posix()
    if known != recorded:  # a finished folder that cannot be written is still read
        atomic_write_text(path, json.dumps(known, indent=2, sort_keys=True) + "\n")


def code_version() -> str:
    """The coroute version and, in a git checkout, the commit (``+dirty`` with uncommitted changes)."""
    import subprocess

    from .. import __version__

    root = Path(__file__).resolve().parents[2]
    try:
        described = subprocess.run(["git", "describe", "--always", "--dirty=+dirty"], cwd=root, capture_output=True,
                                   text=True, timeout=10, check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return __version__
    return f"{__version__}@{described}" if described else __version__


def _log_session(out: Path, todo: list[Task]) -> None:
    """Append what code this session runs with: results made in several sessions say so."""
    line = {"started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "code": code_version(),
            "runs": len(todo), "solvers": sorted({t.solver for t in todo}), "machine": machine_tag()}
    with open(out / SESSIONS_FILE, "a", encoding="utf-8") as handle:
        handle.write(json.dumps(line) + "\n")


def execute(todo: list, submit_args, *, run: Callable | None = None, workers: int = 1,
            dask: str | object | None = None) -> Iterator[tuple[object, object]]:
    """Run ``run(task, *submit_args(task))`` for every task of ``todo``; yield ``(task, outcome)`` as each finishes.

    In this process (``workers == 1``), in a pool of ``workers`` local processes, or on a Dask
    cluster (``dask``: a scheduler address or a ``distributed.Client``). ``run`` (default
    :func:`run_task`) must be picklable for a pool or Dask; ``submit_args`` is called here,
    lazily, so that a task's inputs are read only when it is about to run. Other studies than
    ``coroute bench`` (``coroute study rarp``) run their tasks through this.
    """
    run = run_task if run is None else run
    if dask is not None:
        return dask_results(todo, submit_args, dask, run=run)
    if workers > 1 and len(todo) > 1:
        return _process_pool(todo, submit_args, workers, run)
    return _serial(todo, submit_args, run)


def _serial(todo: list, submit_args, run: Callable) -> Iterator[tuple[object, object]]:
    for task in todo:
        yield task, run(task, *submit_args(task))


def _exit_with_parent(parent: int) -> None:
    """Pool-worker initializer: end this worker when the bench process dies.

    A bench killed with SIGKILL cannot shut its pool down, and its workers would otherwise go
    on solving (and holding CPUs) for nobody; a daemon thread notices the new parent and exits.
    """
    import threading

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(0.5)
        os._exit(1)

    threading.Thread(target=watch, name="coroute-bench-parent-watch", daemon=True).start()


def _process_pool(todo: list, submit_args, workers: int, run: Callable) -> Iterator[tuple[object, object]]:
    pool = ProcessPoolExecutor(max_workers=workers, initializer=_exit_with_parent, initargs=(os.getpid(),))
    try:
        # Keep only a few tasks queued per worker so that the state texts are read lazily.
        pending: dict = {}
        queue = iter(todo)
        for task in queue:
            pending[pool.submit(run, task, *submit_args(task))] = task
            if len(pending) >= 2 * workers:
                break
        while pending:
            finished, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in finished:
                task = pending.pop(future)
                yield task, future.result()
                nxt = next(queue, None)
                if nxt is not None:
                    pending[pool.submit(run, nxt, *submit_args(nxt))] = nxt
    finally:
        pool.shutdown(wait=False, cancel_futures=True)


def run_bench(suites, solvers, *, out: str | os.PathLike, seeds: int = 1, first: int | None = None, stop=None,
              workers: int = 1, params: dict | None = None, dask: str | object | None = None,
              solve: Callable | None = None, progress: bool | None = None) -> BenchRun:
    """Run every solver on every instance of every suite, resuming what ``out`` already holds.

    Parameters
    ----------
    suites
        Folders of state YAMLs (the suite is named after the folder) or single files.
    solvers
        Registered solver names.
    out
        Folder of ``results.csv``, ``config.json`` and ``plans/``; rows already there are
        kept and not recomputed.
    seeds
        Seeds ``0 .. seeds-1`` per (instance, solver).
    first
        Only the first ``first`` instances of each suite.
    stop
        Stopping criterion passed to every solver; must match the one ``out`` was made with.
    workers
        Parallel local processes (1: run in this process).
    params
        Solver parameters: ``key`` goes to every solver, ``solver.key`` to that solver only.
    dask
        A Dask scheduler address (``tcp://host:8786``) or a ``distributed.Client``: run the
        tasks on that cluster instead of locally.
    solve
        The function that runs one solver, ``solve(instance, name, seed=, stop=, **params)``
        (default :func:`coroute.solver.solve`); must be picklable for ``workers > 1`` or Dask.
    progress
        Draw a progress bar (default: when standard error is a terminal).

    Returns
    -------
    BenchRun
        The rows of this bench and what ran now.

    Raises
    ------
    BenchConfigError
        When ``out`` holds results made with another ``stop`` or ``params``.
    """
    out = Path(out)
    params = dict(params or {})
    tasks = bench_tasks(suites, solvers, seeds=seeds, first=first)
    _check_states(tasks)
    out.mkdir(parents=True, exist_ok=True)
    _check_config(out, stop, params)
    _record_suites(out, suites)
    results = out / RESULTS_FILE
    wanted = {t.key for t in tasks}
    old = read_results(results)
    # Finished rows stay; error rows of tasks in this bench are dropped so that they run again.
    kept = [r for r in old if r["status"] != ERROR_STATUS or row_key(r) not in wanted]
    write_results(results, kept)  # rewrite cleanly where needed: drops a torn line, writes the header
    done = {row_key(r) for r in kept if r["status"] != ERROR_STATUS}
    todo = [t for t in tasks if t.key not in done]

    if todo:
        _log_session(out, todo)

    def submit_args(task: Task):
        return (read_text(task.path), stop, params, solve)

    stream = execute(todo, submit_args, workers=workers, dask=dask)
    bar = ProgressBar(len(tasks), len(tasks) - len(todo), enabled=progress)
    fresh: list[dict] = []
    try:
        for task, outcome in stream:
            row = outcome["row"]
            if outcome["plan"] is not None:
                where = plan_path(out, task.suite, task.instance, task.solver, task.seed)
                atomic_write_text(where, dump(outcome["plan"]))  # the plan first: a row implies its plan
            append_result(results, row)
            fresh.append(row)
            bar.advance(task.label)
    finally:
        bar.close()
    rows = [r for r in read_results(results) if row_key(r) in wanted]
    errors = [r for r in rows if r["status"] == ERROR_STATUS]
    return BenchRun(out, rows, len(fresh), errors)
