"""Bench tasks on a Dask cluster (``coroute bench --dask tcp://HOST:8786``).

The same :func:`coroute.bench.task.run_task` runs on the cluster's workers as runs in a local
process pool; only the transport differs. Each task carries its state file's text, so the
workers need coroute and the solvers installed but no shared file system, and the results
come back here, where the bench folder is written. Needs ``dask[distributed]``.
"""

from __future__ import annotations

from collections.abc import Iterator

from .task import run_task

#: Seconds to wait for the scheduler before giving up.
CONNECT_TIMEOUT_S = 20


def dask_results(todo: list, submit_args, scheduler, run=None) -> Iterator[tuple[object, dict]]:
    """Run ``todo`` on a Dask cluster; yield ``(task, outcome)`` as each finishes.

    Parameters
    ----------
    todo
        The :class:`~coroute.bench.task.Task` objects to run.
    submit_args
        ``task -> (state_text, stop, params, solve)``, the rest of ``run``'s arguments.
    scheduler
        A scheduler address, or a ``distributed.Client`` already connected (left open).
    run
        What runs each task (default :func:`coroute.bench.run.run_task`).
    """
    try:
        from distributed import Client, as_completed
    except ImportError as exc:  # pragma: no cover - exercised only without dask installed
        raise ImportError("--dask needs dask.distributed: pip install 'dask[distributed]'") from exc

    run = run_task if run is None else run
    own = not isinstance(scheduler, Client)
    if own:
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError) as exc:
            raise ConnectionError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None
    else:
        client = scheduler
    tasks_of = {}
    try:
        for task in todo:
            # pure=False: Dask must not merge two runs whose arguments happen to be equal.
            future = client.submit(run, task, *submit_args(task), pure=False)
            tasks_of[future] = task
        for future in as_completed(list(tasks_of)):
            yield tasks_of.pop(future), future.result()
    finally:
        if tasks_of:
            client.cancel(list(tasks_of))
        if own:
            client.close()
