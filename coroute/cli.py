"""The ``coroute`` command: generate, solve, evaluate, bound, plot, bench, table, solvers.

User errors (a bad file, an unknown solver, an invalid instance, a bad option, an output
folder that cannot be written) print one line, ``coroute: error: ...``, and exit with
status 2; no traceback reaches the user, and nothing is half-written.
"""

from __future__ import annotations

import argparse
import errno
import json
import os
import sys
from pathlib import Path

from . import argtypes
from .json_ready import json_ready
from .model import InstanceError
from .solver import (
    AnyOf,
    IterationLimit,
    NoImprovement,
    SolverParameterError,
    TimeLimit,
    UnknownSolverError,
    available_solvers,
    default_solver,
)

EXIT_USAGE = 2


class UserError(Exception):
    """A mistake in what the user asked for: reported in one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line (``coroute: error: ...``), not usage and error."""

    def error(self, message: str):
        raise UserError(f"{message} (see '{self.prog} --help')")


def _print_json(payload) -> None:
    print(json.dumps(json_ready(payload), indent=2))


def _stop_from(args):
    criteria = []
    if getattr(args, "time_limit", None) is not None:
        criteria.append(TimeLimit(args.time_limit))
    if getattr(args, "iterations", None) is not None:
        criteria.append(IterationLimit(args.iterations))
    if getattr(args, "no_improvement", None) is not None:
        criteria.append(NoImprovement(args.no_improvement))
    if not criteria:
        return None
    return criteria[0] if len(criteria) == 1 else AnyOf(*criteria)


def _params(pairs: list[str] | None) -> dict:
    """``--param key=value`` pairs; values parsed as YAML scalars (numbers, booleans, strings).

    Which keys a solver takes, and which values, is the solver's to check (it raises a
    ``ValueError`` naming the parameter, which :func:`_solving` reports).
    """
    from .io import MissionFileError, load_yaml

    params = {}
    for pair in pairs or []:
        key, sep, value = pair.partition("=")
        if not sep or not key.strip():
            raise UserError(f"--param expects KEY=VALUE (got {pair!r})")
        try:
            params[key.strip().replace("-", "_")] = load_yaml(value, f"--param {key}").value
        except MissionFileError as exc:
            raise UserError(f"--param {pair!r}: {exc.reason}") from None
    return params


def _solving(name: str | None, run):
    """``run()``, with a solver's refusal (a ``ValueError``: a parameter it does not take, an
    instance outside what it handles) turned into a one-line user error."""
    try:
        return run()
    except InstanceError:
        raise
    except ValueError as exc:
        message, name = str(exc), name or "solver"
        raise UserError(message if message.startswith(f"{name}:") else f"{name}: {message}") from None


def _output_folder(path: str) -> Path:
    """``--out DIR`` made (with its parents) and checked writable before any work starts."""
    out = Path(path)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        raise UserError(f"--out {path}: is a file, not a folder") from None
    except OSError as exc:
        raise UserError(f"--out {path}: {exc.strerror or exc}") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise UserError(f"--out {path}: cannot write in this folder (permission denied or read-only)")
    return out


# --------------------------------------------------------------------- commands
def cmd_generate(args) -> int:
    from . import field_cli
    from .generate import generate
    from .io import write_state

    if args.family in field_cli.MAP_FAMILIES:
        return field_cli.cmd_generate_map(args, user_error=UserError)

    try:
        instances = generate(args.family, size=args.size, count=args.count, seed=args.seed)
    except (ValueError, TypeError) as exc:
        raise UserError(str(exc)) from None
    out = _output_folder(args.out)  # after the family's checks, so that a refused command makes no folder
    for instance in instances:
        write_state(instance, out / f"{instance.name}.yaml")
    print(f"wrote {len(instances)} state file(s) to {out}")
    return 0


def cmd_solve(args) -> int:
    from .io import atomic_write_files, dump_action_plans, dump_plan, read_state
    from .solver import solve

    instance = read_state(args.state)
    params = _params(args.param)
    out = _output_folder(args.out)
    result = _solving(args.solver, lambda: solve(instance, args.solver, seed=args.seed, stop=_stop_from(args),
                                                 **params))
    name = Path(args.state).name.removesuffix(".yaml").removesuffix(".yml")
    if result.plan is not None and result.feasible:
        uav_text, ugv_text = dump_action_plans(instance, result.plan)
        plan_text = dump_plan(result.plan, mission=instance.name, solver=result.solver, seed=args.seed,
                              mission_time_s=result.objective_s)
        # The three files of one answer: all written, or (disk full, ...) none replaced.
        atomic_write_files({out / f"{name}.uav.yaml": uav_text, out / f"{name}.ugv.yaml": ugv_text,
                            out / f"{name}.plan.yaml": plan_text})
    if args.json:
        _print_json(result.summary())
    else:
        line = f"{result.solver}: {result.status.value}"
        if result.feasible:
            line += f", mission time {result.objective_s / 60:.2f} min ({len(result.plan)} sorties)"
        if result.lower_bound_s is not None:
            line += f", lower bound {result.lower_bound_s / 60:.2f} min"
        print(line + f", {result.runtime_s:.2f} s")
        if result.feasible:
            print(f"wrote {out / (name + '.uav.yaml')}, {out / (name + '.ugv.yaml')}, {out / (name + '.plan.yaml')}")
    return 0 if result.feasible else 1


def cmd_evaluate(args) -> int:
    from .evaluate import evaluate
    from .io import read_action_plans, read_state

    instance = read_state(args.state)
    plan = read_action_plans(instance, args.uav, args.ugv)
    evaluation = evaluate(instance, plan)
    if args.json:
        _print_json(evaluation.to_dict())
    else:
        verdict = "feasible" if evaluation.feasible else "INFEASIBLE"
        print(f"mission time {evaluation.mission_time_min:.2f} min ({evaluation.mission_time_s:.1f} s), "
              f"{len(evaluation.sorties)} sorties, {verdict}")
        for v in evaluation.violations:
            print(f"  {v.kind.value}: {v.message}")
    return 0 if evaluation.feasible else 1


def cmd_bound(args) -> int:
    from importlib.metadata import entry_points

    from .io import read_state

    instance = read_state(args.state)
    bounders = {ep.name: ep for ep in entry_points(group="coroute.bounds")}
    if args.solver not in bounders:
        raise UserError(f"no lower-bound provider {args.solver!r} (installed: {', '.join(bounders) or 'none'})")
    bound = _solving(args.solver, lambda: bounders[args.solver].load()(instance, time_limit_s=args.time_limit))
    if args.json:
        _print_json({"lower_bound_s": bound, "lower_bound_min": bound / 60, "provider": args.solver})
    else:
        print(f"lower bound {bound / 60:.2f} min ({bound:.1f} s), by {args.solver}")
    if args.update_best:
        from .bench.best_known import record_bound

        folder = None if args.update_best is True else args.update_best
        try:
            path, raised = record_bound(args.state, instance.name, bound, args.solver, best_dir=folder,
                                        time_limit_s=args.time_limit)
        except ValueError as exc:
            raise UserError(str(exc)) from None
        if not args.json:
            print(f"best known: {'bound raised in' if raised else 'no higher than the bound in'} {path}")
    return 0


def cmd_plot(args) -> int:
    from .io import read_action_plans, read_state
    from .plot import save_mission_figure

    if (args.uav is None) != (args.ugv is None):
        raise UserError("give both action plans (UAV.yaml UGV.yaml) or neither")
    instance = read_state(args.state)
    if args.execution:
        from .plot_execution import save_execution_figure
        from .sim.output import read_result

        save_execution_figure(read_result(args.execution, instance), instance, args.figure, args.out)
        print(f"wrote {args.out}")
        return 0
    plan = read_action_plans(instance, args.uav, args.ugv) if args.uav else None
    save_mission_figure(instance, plan, args.out)
    print(f"wrote {args.out}")
    return 0


def cmd_solvers(args) -> int:
    installed = available_solvers()
    try:
        best = default_solver()
    except UnknownSolverError:
        best = None
    for name, target in installed.items():
        print(f"{name:12s} {target}{'  (default)' if name == best else ''}")
    return 0


# --------------------------------------------------------------------- parser
def _add_stop_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--time-limit", type=argtypes.seconds, metavar="SEC", help="stop after SEC seconds")
    p.add_argument("--iterations", type=argtypes.integer(0), metavar="N", help="stop after N iterations (reproducible)")
    p.add_argument("--no-improvement", type=argtypes.integer(1), metavar="N",
                   help="stop after N iterations without improvement")
    p.add_argument("--param", action="append", metavar="KEY=VALUE", help="a solver-specific parameter (repeatable)")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="coroute", description="Cooperative UAV-UGV routing under energy limits.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("generate", help="write one state YAML per generated instance")
    p.add_argument("family", help="paper, field, rarp or uniform; coverage or osm from map files")
    p.add_argument("--size", help="instance size, e.g. U15G5 for the paper family")
    p.add_argument("--count", type=argtypes.integer(1), default=1,
                   help="number of instances (instance k uses seed SEED+k)")
    p.add_argument("--seed", type=argtypes.seed, default=0)
    p.add_argument("--out", required=True, metavar="DIR")
    p.set_defaults(func=cmd_generate)
    from .field_cli import add_generate_arguments
    from .field_cli import register as register_field

    add_generate_arguments(p)

    p = sub.add_parser("solve", help="plan a mission; write the UAV and UGV action plans and the plan file")
    p.add_argument("state", metavar="STATE.yaml")
    p.add_argument("--solver", help="registered solver name (default: the best installed)")
    p.add_argument("--seed", type=argtypes.seed, default=0)
    _add_stop_arguments(p)
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("--json", action="store_true", help="print a JSON summary on stdout")
    p.set_defaults(func=cmd_solve)

    p = sub.add_parser("evaluate", help="score action plans: mission time, feasibility, violations")
    p.add_argument("state", metavar="STATE.yaml")
    p.add_argument("uav", metavar="UAV.yaml")
    p.add_argument("ugv", metavar="UGV.yaml")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_evaluate)

    p = sub.add_parser("bound", help="a proven lower bound on the mission time")
    p.add_argument("state", metavar="STATE.yaml")
    p.add_argument("--time-limit", type=argtypes.seconds, metavar="SEC")
    p.add_argument("--solver", default="exact", help="lower-bound provider (default: exact)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--update-best", nargs="?", const=True, default=None, metavar="DIR",
                   help="record the bound in the suite's best-known file (default folder: instances/best_known "
                        "beside the state's instances folder); it only ever rises")
    p.set_defaults(func=cmd_bound)

    p = sub.add_parser("plot", help="draw the mission (and a plan with its energy profile) to a PNG")
    p.add_argument("state", metavar="STATE.yaml")
    p.add_argument("uav", nargs="?", metavar="UAV.yaml")
    p.add_argument("ugv", nargs="?", metavar="UGV.yaml")
    p.add_argument("--out", required=True, metavar="FILE.png")
    p.add_argument("--execution", metavar="NAME.sim.json",
                   help="draw a simulated mission (coroute simulate's output) instead of the plan")
    p.add_argument("--figure", choices=("energy", "timeline"), default="energy",
                   help="with --execution: planned vs executed energy, or the two-lane timeline")
    p.set_defaults(func=cmd_plot)

    p = sub.add_parser("solvers", help="list the registered solvers")
    p.set_defaults(func=cmd_solvers)

    from .bench.cli import register as register_bench

    register_bench(sub, add_stop_arguments=_add_stop_arguments, stop_from=_stop_from, params_from=_params,
                   user_error=UserError)
    register_field(sub, user_error=UserError)
    from .sim.cli import register as register_simulate

    register_simulate(sub, params_from=_params, user_error=UserError)
    from .replan.cli import register as register_replan

    register_replan(sub, params_from=_params, user_error=UserError, print_json=_print_json)
    from .mission.cli import register as register_mission

    register_mission(sub, params_from=_params, user_error=UserError)
    _register_plugin_commands(sub)
    return parser


def _register_plugin_commands(sub) -> None:
    """Sub-commands that plugins add through the ``coroute.commands`` entry points.

    Each entry point names a ``main(argv) -> int``; it is loaded only when its command runs,
    so ``coroute --help`` does not import a plugin's heavy dependencies (torch, ...).
    """
    from importlib.metadata import entry_points

    for ep in sorted(entry_points(group="coroute.commands"), key=lambda e: e.name):
        sub.add_parser(ep.name, help=f"(plugin {ep.value.split(':')[0]}) see `coroute {ep.name} --help`",
                       add_help=False)


def _plugin_command(argv: list[str]):
    """The plugin command ``argv`` starts with, with its own arguments, or None.

    Plugin commands parse their own arguments, so they are dispatched before the main
    parser sees options such as ``--help`` meant for them.
    """
    from importlib.metadata import entry_points

    if not argv:
        return None
    for ep in entry_points(group="coroute.commands"):
        if ep.name == argv[0]:
            return lambda: ep.load()(argv[1:])
    return None


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``coroute`` console script.

    Returns the exit status: 0 done, 1 an answer that is not a success (an infeasible
    plan, a regression), 2 a user error (printed in one line), 130 interrupted.
    """
    from .io.errors import MissionFileError

    argv = sys.argv[1:] if argv is None else list(argv)
    _escape_unprintable_output()
    try:
        plugin = _plugin_command(argv)
        if plugin is not None:
            return plugin()
        try:
            args = build_parser().parse_args(argv)
        except SystemExit as exc:  # --help: argparse printed it and asks to exit
            return exc.code if isinstance(exc.code, int) else 0
        return args.func(args)
    except (UserError, MissionFileError, InstanceError, UnknownSolverError, SolverParameterError) as exc:
        _print_error(str(exc))
    except BrokenPipeError:  # `coroute table DIR | head`: the reader left; nothing to report
        _silence_stdout()
        return 1
    except OSError as exc:
        _print_error(_describe_os_error(exc))
    except KeyboardInterrupt:
        print("coroute: interrupted", file=sys.stderr)
        return 130
    return EXIT_USAGE


def _describe_os_error(exc: OSError) -> str:
    """A file-system error in words, naming the path (the only thing the user can act on)."""
    name = exc.filename if exc.filename is not None else ""
    name = os.fsdecode(name) if isinstance(name, bytes) else str(name)
    if isinstance(exc, FileNotFoundError):
        return f"no such file: {name}" if name else str(exc)
    if isinstance(exc, IsADirectoryError):
        return f"is a directory: {name}"
    if isinstance(exc, NotADirectoryError) and exc.strerror == os.strerror(errno.ENOTDIR):
        return f"not a directory (a part of the path is a file): {name}"
    if isinstance(exc, PermissionError):
        return f"permission denied: {name}"
    reason = exc.strerror or str(exc)
    if exc.filename2 is not None:
        name += f" -> {exc.filename2}"
    return f"{name}: {reason}" if name else reason


def _print_error(message: str) -> None:
    # One line, whatever a file name or a message holds.
    print("coroute: error: " + message.replace("\r", "\\r").replace("\n", "\\n"), file=sys.stderr)


def _escape_unprintable_output() -> None:
    """Print paths that are not valid text (undecodable bytes in a file name) escaped, not as a crash."""
    reconfigure = getattr(sys.stdout, "reconfigure", None)
    if reconfigure is not None and getattr(sys.stdout, "errors", None) == "strict":
        try:
            reconfigure(errors="backslashreplace")
        except (ValueError, OSError):  # pragma: no cover - a stream that cannot change
            pass


def _silence_stdout() -> None:
    """After a broken pipe, point stdout at nothing so that Python's exit flush does not fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):  # pragma: no cover - stdout without a descriptor (captured)
        pass


if __name__ == "__main__":
    sys.exit(main())
