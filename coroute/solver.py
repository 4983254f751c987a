"""The solver protocol, its result, stopping criteria, and the registry of installed solvers.

A solver is any callable ``solve(instance, *, seed, stop, **params) -> SolveResult``
registered under the entry-point group ``coroute.solvers``; a third party adds one by
installing a package, without touching coroute. :func:`solve` finds it by name, runs it,
and re-scores its plan with :func:`coroute.evaluate`, so every objective that leaves
coroute is the evaluator's.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from enum import StrEnum
from importlib.metadata import entry_points
from typing import Any, Protocol

from .evaluate import Evaluation, evaluate
from .model import Instance
from .plan import Plan

ENTRY_POINT_GROUP = "coroute.solvers"
#: Relative tolerance under which a lower bound proves a plan optimal.
OPTIMALITY_TOLERANCE = 1e-6
#: Solvers tried, in order, when none is named: the best installed one wins.
DEFAULT_SOLVERS: tuple[str, ...] = ("toursplit", "greedy")


class Status(StrEnum):
    """How a solve ended."""

    OPTIMAL = "optimal"  #: proven: the lower bound meets the objective
    FEASIBLE = "feasible"  #: a feasible plan, no optimality proof
    INFEASIBLE = "infeasible"  #: no feasible plan was found
    TIMEOUT = "timeout"  #: stopped by the time limit with the best plan (and bound) so far


# --------------------------------------------------------------------- stopping criteria
@dataclass(frozen=True)
class Progress:
    """What a stopping criterion sees: iterations done, seconds elapsed, iterations since the last improvement."""

    iterations: int
    elapsed_s: float
    since_improvement: int


class StoppingCriterion(Protocol):
    def __call__(self, progress: Progress) -> bool: ...


@dataclass(frozen=True)
class TimeLimit:
    """Stop once ``seconds`` of wall time have passed. Not reproducible across machines."""

    seconds: float

    def __call__(self, progress: Progress) -> bool:
        return progress.elapsed_s >= self.seconds


@dataclass(frozen=True)
class IterationLimit:
    """Stop after ``iterations`` iterations: same seed and budget give the same plan."""

    iterations: int

    def __call__(self, progress: Progress) -> bool:
        return progress.iterations >= self.iterations


@dataclass(frozen=True)
class NoImprovement:
    """Stop after ``iterations`` consecutive iterations without a better plan."""

    iterations: int

    def __call__(self, progress: Progress) -> bool:
        return progress.since_improvement >= self.iterations


@dataclass(frozen=True)
class AnyOf:
    """Stop as soon as any of the given criteria says so."""

    criteria: tuple[StoppingCriterion, ...]

    def __init__(self, *criteria: StoppingCriterion):
        object.__setattr__(self, "criteria", tuple(criteria))

    def __call__(self, progress: Progress) -> bool:
        return any(c(progress) for c in self.criteria)


def _tightest(stop: StoppingCriterion | None, kind: type, value: Callable[[Any], float]):
    """The least ``value`` of the criteria of type ``kind`` in ``stop`` (through :class:`AnyOf`), or None."""
    if isinstance(stop, kind):
        return value(stop)
    if isinstance(stop, AnyOf):
        found = [v for v in (_tightest(c, kind, value) for c in stop.criteria) if v is not None]
        return min(found) if found else None
    return None


def time_limit_of(stop: StoppingCriterion | None) -> float | None:
    """The tightest time limit inside ``stop`` (for backends that take one), or None."""
    return _tightest(stop, TimeLimit, lambda c: c.seconds)


def less_time(stop: StoppingCriterion | None, spent_s: float) -> StoppingCriterion | None:
    """``stop`` with ``spent_s`` seconds taken off every :class:`TimeLimit` in it (through :class:`AnyOf`).

    The time already spent before a solver starts (loading it) is thus counted against its limit;
    a limit never goes below zero. Other criteria are returned as they are.
    """
    if spent_s <= 0.0:
        return stop
    if isinstance(stop, TimeLimit):
        return TimeLimit(max(0.0, stop.seconds - spent_s))
    if isinstance(stop, AnyOf):
        return AnyOf(*(less_time(c, spent_s) for c in stop.criteria))
    return stop


def iteration_limit_of(stop: StoppingCriterion | None) -> int | None:
    """The tightest :class:`IterationLimit` inside ``stop`` (for backends that size a search by it), or None."""
    return _tightest(stop, IterationLimit, lambda c: c.iterations)


# --------------------------------------------------------------------- parameters
class SolverParameterError(ValueError):
    """A solver was given a parameter it does not take, or a value it cannot use.

    Parameters
    ----------
    solver
        The solver's name.
    parameter
        The offending parameter.
    message
        What is wrong with it.
    accepted
        The parameters (or, for a bad value, the values) that would be accepted; listed
        in the message.
    """

    def __init__(self, solver: str, parameter: str, message: str, accepted: Iterable[str] = ()):
        self.solver, self.parameter, self.accepted = solver, parameter, tuple(accepted)
        self.reason = message
        text = f"{solver}: parameter {parameter!r} {message}"
        if self.accepted:
            text += f" (accepted: {', '.join(self.accepted)})"
        super().__init__(text)


def check_parameters(solver: str, params: Mapping[str, Any], accepted: Iterable[str]) -> None:
    """Refuse any key of ``params`` outside ``accepted``.

    Raises
    ------
    SolverParameterError
        Naming the first unknown parameter (in sorted order) and listing the accepted ones.
    """
    accepted = tuple(accepted)
    unknown = sorted(set(params) - set(accepted))
    if unknown:
        raise SolverParameterError(solver, unknown[0], "is not a parameter of this solver", accepted)


def check_number(solver: str, name: str, value: Any, *, minimum: float | None = None,
                 maximum: float | None = None, integer: bool = False, strict: bool = False) -> float | int:
    """``value`` as a finite number within bounds, or a :class:`SolverParameterError` naming ``name``.

    Parameters
    ----------
    minimum, maximum
        Inclusive bounds (``strict``: the minimum is exclusive).
    integer
        The value must be a whole number (an ``int``, or a float with no fraction).

    Returns
    -------
    float or int
        The value, as an ``int`` when ``integer``.
    """
    kind = "an integer" if integer else "a number"
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise SolverParameterError(solver, name, f"must be {kind} (got {value!r})")
    if integer and value != int(value):
        raise SolverParameterError(solver, name, f"must be {kind} (got {value!r})")
    if minimum is not None and (value <= minimum if strict else value < minimum):
        raise SolverParameterError(solver, name, f"must be {'>' if strict else '>='} {minimum:g} (got {value!r})")
    if maximum is not None and value > maximum:
        raise SolverParameterError(solver, name, f"must be <= {maximum:g} (got {value!r})")
    return int(value) if integer else float(value)


class SearchClock:
    """Counts iterations and improvements for a search loop and asks its stopping criterion.

    >>> clock = SearchClock(IterationLimit(3))
    >>> while not clock.done():
    ...     clock.tick(improved=False)
    >>> clock.iterations
    3
    """

    def __init__(self, stop: StoppingCriterion | None):
        self.stop = stop
        self.started = time.perf_counter()
        self.iterations = 0
        self.since_improvement = 0

    @property
    def elapsed_s(self) -> float:
        return time.perf_counter() - self.started

    def tick(self, improved: bool) -> None:
        self.iterations += 1
        self.since_improvement = 0 if improved else self.since_improvement + 1

    def done(self) -> bool:
        if self.stop is None:
            return False
        return self.stop(Progress(self.iterations, self.elapsed_s, self.since_improvement))


# --------------------------------------------------------------------- results
@dataclass(frozen=True)
class TracePoint:
    """An improvement: when (seconds, iteration) the incumbent reached ``objective_s``."""

    elapsed_s: float
    iteration: int
    objective_s: float


@dataclass(frozen=True)
class SolveResult:
    """A solver's answer, scored by the evaluator.

    Build it with :meth:`of`, which computes the objective with :func:`coroute.evaluate`
    (never the solver's own number) and checks the status against the bound.
    """

    solver: str
    plan: Plan | None
    evaluation: Evaluation | None
    objective_s: float
    lower_bound_s: float | None
    status: Status
    runtime_s: float
    seed: int | None = None
    trace: tuple[TracePoint, ...] = ()
    info: dict[str, Any] = field(default_factory=dict, compare=False)

    @classmethod
    def of(
        cls,
        instance: Instance,
        plan: Plan | None,
        *,
        solver: str,
        runtime_s: float,
        seed: int | None = None,
        lower_bound_s: float | None = None,
        timed_out: bool = False,
        trace: Sequence[TracePoint] = (),
        info: dict[str, Any] | None = None,
    ) -> SolveResult:
        """Score ``plan`` and derive the status.

        The status is ``optimal`` when the bound meets the objective within
        :data:`OPTIMALITY_TOLERANCE`, ``infeasible`` when there is no feasible plan,
        ``timeout`` when ``timed_out`` and ``feasible`` otherwise.
        """
        evaluation = evaluate(instance, plan) if plan is not None else None
        feasible = evaluation is not None and evaluation.feasible
        objective = evaluation.mission_time_s if feasible else math.inf
        if lower_bound_s is not None and feasible and lower_bound_s > objective * (1 + OPTIMALITY_TOLERANCE):
            raise ValueError(f"{solver}: lower bound {lower_bound_s} exceeds the evaluated objective {objective}")
        if not feasible:
            status = Status.INFEASIBLE
        elif lower_bound_s is not None and objective - lower_bound_s <= OPTIMALITY_TOLERANCE * objective:
            status = Status.OPTIMAL
        else:
            status = Status.TIMEOUT if timed_out else Status.FEASIBLE
        return cls(solver, plan, evaluation, objective, lower_bound_s, status, runtime_s, seed,
                   tuple(trace), dict(info or {}))

    @property
    def feasible(self) -> bool:
        return self.evaluation is not None and self.evaluation.feasible

    @property
    def gap_bound(self) -> float | None:
        """``(objective - bound) / bound`` when a positive bound exists."""
        if self.lower_bound_s is None or self.lower_bound_s <= 0 or not self.feasible:
            return None
        return (self.objective_s - self.lower_bound_s) / self.lower_bound_s

    def summary(self) -> dict:
        """The JSON summary ``coroute solve --json`` prints."""
        return {
            "solver": self.solver,
            "status": self.status.value,
            "mission_time_s": self.objective_s if self.feasible else None,
            "lower_bound_s": self.lower_bound_s,
            "runtime_s": self.runtime_s,
            "feasible": self.feasible,
        }


class Solver(Protocol):
    """What a solver is: ``solve(instance, *, seed, stop, **params) -> SolveResult``.

    It plans from ``instance.start`` for the pending targets (``instance.target_indices``),
    raises :class:`SolverParameterError` for a parameter it does not take or a bad value,
    and returns a :class:`SolveResult` built with :meth:`SolveResult.of`. :func:`get_solver`
    returns one.
    """

    def __call__(self, instance: Instance, *, seed: int, stop: StoppingCriterion | None, **params) -> SolveResult: ...


# --------------------------------------------------------------------- registry
class UnknownSolverError(LookupError):
    """No installed solver has the requested name."""


def available_solvers() -> dict[str, str]:
    """Registered solver names mapped to their ``module:attribute`` entry points."""
    return {ep.name: ep.value for ep in sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name)}


def get_solver(name: str) -> Solver:
    """Load the solver registered as ``name``.

    Raises
    ------
    UnknownSolverError
        Listing the installed names when ``name`` is not among them.
    """
    matches = [ep for ep in entry_points(group=ENTRY_POINT_GROUP) if ep.name == name]
    if not matches:
        known = ", ".join(available_solvers()) or "none"
        raise UnknownSolverError(f"unknown solver {name!r} (installed: {known})")
    return matches[0].load()


def default_solver() -> str:
    """The name of the best installed solver (the first of :data:`DEFAULT_SOLVERS` present)."""
    installed = available_solvers()
    for name in DEFAULT_SOLVERS:
        if name in installed:
            return name
    raise UnknownSolverError("no solver is installed (is coroute installed with `pip install -e .`?)")


def solve(
    instance: Instance,
    solver: str | None = None,
    *,
    seed: int = 0,
    stop: StoppingCriterion | None = None,
    **params,
) -> SolveResult:
    """Solve ``instance`` with the named solver (``None``: the best installed one).

    Parameters
    ----------
    instance
        The mission.
    solver
        A registered name (see :func:`available_solvers`).
    seed
        Random seed; with an iteration-based ``stop``, the same seed gives the same plan.
    stop
        Stopping criterion (:class:`TimeLimit`, :class:`IterationLimit`,
        :class:`NoImprovement`, :class:`AnyOf`); ``None`` leaves it to the solver.
    **params
        Solver-specific parameters.

    Returns
    -------
    SolveResult
        Re-scored by the evaluator, whatever the solver reported.
    """
    name = solver or default_solver()
    started = time.perf_counter()
    run = get_solver(name)
    # A time limit counts from this call: loading the plugin (torch, a checkpoint's module, numba
    # caches) comes out of the solver's own budget, so the call returns near the limit.
    result = run(instance, seed=seed, stop=less_time(stop, time.perf_counter() - started), **params)
    rescored = SolveResult.of(
        instance, result.plan, solver=name, runtime_s=result.runtime_s, seed=seed,
        lower_bound_s=result.lower_bound_s, timed_out=result.status == Status.TIMEOUT,
        trace=result.trace, info=result.info,
    )
    return replace(rescored, plan=rescored.plan.expanded(instance) if rescored.plan is not None else None)
