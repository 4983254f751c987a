"""coroute: energy-constrained cooperative routing of a fuel-limited UAV and a road-bound UGV.

The core defines the problem (:class:`Instance`), plans (:class:`Plan`, :class:`Sortie`),
the one scorer (:func:`evaluate`), instance families (:mod:`coroute.generate`), the mission
files (:mod:`coroute.io`) and the solver protocol and registry (:func:`solve`). Solvers
live in the separate ``solvers`` package and are found through entry points, so importing
coroute never imports a backend.
"""

from .evaluate import Evaluation, SortieSchedule, Violation, ViolationKind, evaluate, quick_mission_time
from .model import UAV, UGV, Agents, Frame, Instance, InstanceError, Mission, Node, Recharge, Road
from .plan import Plan, Sortie
from .solver import (
    AnyOf,
    IterationLimit,
    NoImprovement,
    SolveResult,
    SolverParameterError,
    Status,
    TimeLimit,
    available_solvers,
    get_solver,
    solve,
)

__version__ = "0.1.0"

__all__ = [
    "UAV", "UGV", "Agents", "AnyOf", "Evaluation", "Frame", "Instance", "InstanceError",
    "IterationLimit", "Mission", "NoImprovement", "Node", "Plan", "Recharge", "Road",
    "SolveResult", "SolverParameterError", "Sortie", "SortieSchedule", "Status", "TimeLimit", "Violation",
    "ViolationKind", "available_solvers", "evaluate", "get_solver", "quick_mission_time", "solve",
]
