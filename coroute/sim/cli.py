"""The ``coroute simulate`` command (registered by :mod:`coroute.cli`).

::

    coroute simulate STATE UAV UGV --seed S --out DIR [--json]
        [--disturbance none|paper|FILE] [--replanner NAME [--replanner-param K=V ...]]
        [--replan-at-rendezvous SOLVER] [--replan-time-limit SEC | --replan-iterations N]
        [--replan-energy-share F]
        [--events FILE] [--late-tolerance SEC] [--missed-tolerance SEC] [--telemetry-hz HZ]

STATE is a state file (the mission from its start) or a live-state file (a mission in progress:
the UAV docked, airborne or grounded, the UGV part-way along a road), with the action plans still
to do. It writes ``DIR/NAME.sim.json`` (the summary), ``NAME.trace.csv`` (telemetry), ``NAME.actions.csv``
(the executed actions) and ``NAME.uav.yaml``/``NAME.ugv.yaml`` (the plans as executed), with NAME
the state file's name; ``--json`` prints the summary. Exit status 0 when every target was served,
1 when some are pending or the UAV was lost, 2 on a user error.
"""

from __future__ import annotations

import json
from pathlib import Path

from .. import argtypes

EXIT_INCOMPLETE = 1


def add_trigger_arguments(p) -> None:
    """The deviation triggers' tolerances (:class:`~coroute.sim.triggers.TriggerRules`), as
    ``coroute simulate`` and ``coroute mission`` take them."""
    p.add_argument("--late-tolerance", type=argtypes.non_negative, default=1.0, metavar="SEC",
                   help="a move ending this late fires the 'late' trigger (default 1)")
    p.add_argument("--missed-tolerance", type=argtypes.non_negative, default=5.0, metavar="SEC",
                   help="a move still under way this long after it was due fires 'missed_waypoint' (default 5)")


def register(sub, *, params_from, user_error) -> None:
    """Add the ``simulate`` sub-command to the ``coroute`` parser."""

    count = argtypes.integer(0)

    def cmd_simulate(args) -> int:
        from ..io.actions import read_typed_action_plans
        from ..io.events import read_events
        from ..io.live import read_live_state
        from ..json_ready import json_ready
        from ..replanner import UnknownReplannerError, get_replanner
        from ..solver import IterationLimit, TimeLimit, UnknownSolverError, available_solvers
        from .engine import Resolve, SimulationError, simulate
        from .output import write_outputs
        from .triggers import TriggerRules

        state = read_live_state(args.state)  # a state file is a live state at the mission's start
        instance = state.instance
        plans = read_typed_action_plans(instance, args.uav, args.ugv)
        events = read_events(args.events, instance) if args.events else ()
        try:
            replanner = get_replanner(args.replanner, **params_from(args.replanner_param))
        except UnknownReplannerError as exc:
            raise user_error(str(exc)) from None
        except TypeError as exc:
            raise user_error(f"--replanner-param: {exc}") from None
        if args.replan_time_limit is not None and args.replan_iterations is not None:
            raise user_error("give one of --replan-time-limit and --replan-iterations")
        stop = (TimeLimit(args.replan_time_limit) if args.replan_time_limit is not None
                else IterationLimit(args.replan_iterations) if args.replan_iterations is not None else None)
        solver = args.replan_at_rendezvous
        if solver is not None and solver not in available_solvers():
            raise UnknownSolverError(f"unknown solver {solver!r} (installed: {', '.join(available_solvers())})")
        try:
            resolve = Resolve(solver, every_rendezvous=solver is not None, stop=stop,
                              params=params_from(args.replan_param), energy_share=args.replan_energy_share)
        except ValueError as exc:
            raise user_error(f"--replan-energy-share: {exc}") from None
        triggers = TriggerRules(late_s=args.late_tolerance, missed_s=args.missed_tolerance)
        try:
            result = simulate(state, plans, seed=args.seed, disturbance=args.disturbance, replanner=replanner,
                              resolve=resolve, events=events, triggers=triggers, telemetry_hz=args.telemetry_hz)
        except SimulationError as exc:
            raise user_error(f"cannot execute the plans: {exc}") from None
        name = Path(args.state).name.removesuffix(".yaml").removesuffix(".yml")
        paths = write_outputs(result, args.out, name=name)
        if args.json:
            summary = json_ready(result.to_dict())
            summary["files"] = {k: str(v) for k, v in paths.items()}
            print(json.dumps(summary, indent=2))
        else:
            time = f"{result.mission_time_s:.1f} s" if result.mission_time_s is not None else "-"
            planned = result.planned_mission_time_s
            violations = sum(s.violated for s in result.sorties)
            print(f"{result.mission}: {result.outcome}, mission time {time}"
                  + (f" (planned {planned:.1f} s)" if planned is not None else "")
                  + f", {len(result.sorties)} sorties ({violations} over the energy margin), "
                  f"{len(result.served)} served, {len(result.pending)} pending, {len(result.events)} events")
            print(f"wrote {', '.join(str(p) for p in paths.values())}")
        return 0 if result.outcome == "completed" else EXIT_INCOMPLETE

    p = sub.add_parser("simulate", help="execute action plans under disturbances, with replanning")
    p.add_argument("state", metavar="STATE.yaml")
    p.add_argument("uav", metavar="UAV.yaml")
    p.add_argument("ugv", metavar="UGV.yaml")
    p.add_argument("--seed", type=count, required=True, help="seed of the disturbance processes (>= 0)")
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("--json", action="store_true", help="print the JSON summary on stdout")
    p.add_argument("--disturbance", default="none", metavar="none|paper|FILE",
                   help="a preset or a disturbance file (default: none, the plan executed exactly)")
    p.add_argument("--replanner", default="none", help="registered replanner called at each trigger (default: none)")
    p.add_argument("--replanner-param", action="append", metavar="KEY=VALUE", help="a replanner parameter")
    p.add_argument("--replan-at-rendezvous", metavar="SOLVER",
                   help="re-solve the pending targets with SOLVER at every landing")
    p.add_argument("--replan-time-limit", type=argtypes.positive, metavar="SEC", help="the re-solve's time budget")
    p.add_argument("--replan-iterations", type=count, metavar="N",
                   help="the re-solve's iteration budget (reproducible)")
    p.add_argument("--replan-energy-share", type=float, default=1.0, metavar="F",
                   help="re-planned sorties use at most this share of the usable energy (default 1)")
    p.add_argument("--replan-param", action="append", metavar="KEY=VALUE", help="a parameter of the re-solve's solver")
    p.add_argument("--events", metavar="FILE", help="AOIs inserted or withdrawn mid-mission")
    add_trigger_arguments(p)
    p.add_argument("--telemetry-hz", type=argtypes.positive, default=1.0, metavar="HZ",
                   help="telemetry rate (default 1)")
    p.set_defaults(func=cmd_simulate)
