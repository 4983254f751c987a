"""Executors by name: what ``coroute mission agent --executor NAME`` builds.

``sim`` (:func:`coroute.mission.runner.simulated`) is built in; the others are registered under
the entry-point group ``coroute.executors`` (coroute's own: ``mavsdk`` and ``nav2``,
:mod:`coroute.executors.factories`), as solvers and replanners are, so that this package never
imports the hardware executors (the execution chain runs one way: mission -> executors) and a
third party adds one by installing a package.
"""

from __future__ import annotations

from importlib.metadata import entry_points

#: Entry-point group of executor factories: ``name = "package.module:function"``, the function
#: taking ``(vehicle, **options)`` and returning an agent's executor factory
#: (:data:`coroute.mission.agent.ExecutorFactory`). ``mavsdk`` and ``nav2`` are coroute's own
#: (:mod:`coroute.executors.factories`); ``sim`` is built in.
ENTRY_POINT_GROUP = "coroute.executors"


class UnknownExecutorError(LookupError):
    """No installed executor has the requested name."""


def available_executors() -> dict[str, str]:
    """Executor names mapped to where they come from (built in, or an entry point's target)."""
    found = {"sim": "coroute.mission.runner:simulated (built in)"}
    found.update({ep.name: ep.value for ep in entry_points(group=ENTRY_POINT_GROUP)})
    return dict(sorted(found.items()))


def executor_factory(name: str, vehicle: str, **options):
    """The executor factory registered as ``name``, for ``vehicle``, with ``options``.

    Raises
    ------
    UnknownExecutorError
        Listing the installed names when ``name`` is not among them.
    ImportError
        The executor's stack is not installed (its message says how to install it).
    ValueError
        An option the executor refuses, or a vehicle it does not drive.
    """
    if name == "sim":
        from .runner import simulated

        return simulated(vehicle, **options)
    matches = [ep for ep in entry_points(group=ENTRY_POINT_GROUP) if ep.name == name]
    if not matches:
        raise UnknownExecutorError(f"unknown executor {name!r} (installed: {', '.join(available_executors())})")
    return matches[0].load()(vehicle, **options)
