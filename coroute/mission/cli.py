"""The ``coroute mission`` commands (registered by :mod:`coroute.cli`).

::

    coroute mission run STATE --out DIR [--solver S] [--iterations N | --time-limit SEC] [--seed S]
        [--replanner none|rarp|...|resolve] [--energy-share F] [--disturbance none|paper|FILE]
        [--events FILE] [--time-scale K] [--loss P] [--duplicate P] [--reorder P] [--delay SEC]
        [--web-port P | --no-web] [--quiet]
    coroute mission manager STATE --out DIR [the planning options] [--host H] [--port P] [--resume]
    coroute mission agent --vehicle uav|ugv --executor sim --manager HOST:PORT [--host H] [--port P]
        [--vehicle-state FILE] [--completions-log FILE]

``run`` starts the manager and both simulated agents in one process, on loopback, and shows the
mission's progress (served targets, sortie, energy, replans) and the live web view's address;
``manager`` and ``agent`` run them as separate processes (a field deployment, or a test that
kills one). DIR gets the journal (``NAME.journal.jsonl``), the telemetry received
(``NAME.telemetry.jsonl``) and, at the end, the files of ``coroute simulate``: ``NAME.sim.json``,
``NAME.trace.csv``, ``NAME.actions.csv``, ``NAME.uav.yaml``, ``NAME.ugv.yaml``. Exit status 0 when
every target was served, 1 when the mission ended otherwise, 2 on a user error. See
``docs/mission.md``.
"""

from __future__ import annotations

import asyncio
import math
import sys
import time
from pathlib import Path

from .. import argtypes
from ..sim.cli import add_trigger_arguments

EXIT_INCOMPLETE = 1
DEFAULT_PORT = 47800


def register(sub, *, params_from, user_error) -> None:
    """Add ``coroute mission run|manager|agent`` to the ``coroute`` parser."""
    p = sub.add_parser("mission", help="run a mission through the manager and vehicle agents (UDP on loopback)")
    msub = p.add_subparsers(dest="mission_command", required=True, metavar="run|manager|agent")

    run = msub.add_parser("run", help="the manager and two simulated agents in one process, with a live view")
    _planning_arguments(run)
    _web_arguments(run)
    _fault_arguments(run)
    run.add_argument("--quiet", action="store_true", help="no progress lines")
    run.set_defaults(func=lambda args: _cmd_run(args, params_from, user_error))

    man = msub.add_parser("manager", help="the mission manager alone (agents connect to it)")
    _planning_arguments(man)
    _web_arguments(man)
    _fault_arguments(man)
    man.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    man.add_argument("--port", type=argtypes.port, default=DEFAULT_PORT, help=f"UDP port (default {DEFAULT_PORT})")
    man.add_argument("--resume", action="store_true", help="go on with the mission journalled in DIR")
    man.add_argument("--quiet", action="store_true", help="no progress lines")
    man.set_defaults(func=lambda args: _cmd_manager(args, params_from, user_error))

    ag = msub.add_parser("agent", help="one vehicle's agent")
    ag.add_argument("--vehicle", required=True, choices=("uav", "ugv"))
    ag.add_argument("--executor", default="sim", metavar="NAME",
                    help="sim (default): the disturbed vehicle model of coroute.sim, in the world the manager "
                         "names; mavsdk: the UAV on PX4 through MAVSDK; nav2: the UGV on ROS 2 Nav2")
    ag.add_argument("--manager", default=f"127.0.0.1:{DEFAULT_PORT}", metavar="HOST:PORT",
                    help=f"the manager's address (default 127.0.0.1:{DEFAULT_PORT})")
    ag.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    ag.add_argument("--port", type=argtypes.port, default=0, help="UDP port (default: any free one)")
    ag.add_argument("--vehicle-state", metavar="FILE",
                    help="sim: keep the simulated vehicle's state here, so that a restarted agent finds it")
    ag.add_argument("--origin", metavar="LAT,LON",
                    help="mavsdk, nav2: WGS84 position of a planar mission's (0, 0) (x east, y north); "
                         "geodetic missions take none")
    ag.add_argument("--connect", default="udpin://0.0.0.0:14540", metavar="URL",
                    help="mavsdk: the MAVSDK connection (default: PX4 SITL's udpin://0.0.0.0:14540)")
    ag.add_argument("--altitude", type=argtypes.positive, default=7.0, metavar="M",
                    help="mavsdk: cruise altitude above take-off (default 7)")
    ag.add_argument("--nav2-mode", default="gps", choices=("gps", "map"),
                    help="nav2: FollowGPSWaypoints (default) or map-frame NavigateToPose (local metres)")
    ag.add_argument("--completions-log", metavar="FILE", help="append every completion to FILE (JSON lines)")
    ag.add_argument("--connect-timeout", type=argtypes.positive, default=30.0, metavar="SEC",
                    help="give up when no manager answers within SEC wall seconds (default 30)")
    _fault_arguments(ag)
    ag.set_defaults(func=lambda args: _cmd_agent(args, user_error))


# --------------------------------------------------------------------- arguments
def _planning_arguments(p) -> None:
    p.add_argument("state", metavar="STATE.yaml", help="a state file (or a live-state file, the UAV docked)")
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("--solver", help="registered solver of the first plan and the re-solves (default: the best)")
    p.add_argument("--iterations", type=int, metavar="N", help="the solver's iteration budget (reproducible)")
    p.add_argument("--time-limit", type=argtypes.positive, metavar="SEC", help="the solver's time budget")
    p.add_argument("--param", action="append", metavar="KEY=VALUE", help="a solver parameter")
    p.add_argument("--seed", type=argtypes.seed, default=0, help="seeds the solver and the simulated world (default 0)")
    p.add_argument("--replanner", default="none",
                   help="registered replanner called at each deviation (default: none); 'resolve' re-solves "
                        "the pending targets at every rendezvous")
    p.add_argument("--replanner-param", action="append", metavar="KEY=VALUE", help="a replanner parameter")
    p.add_argument("--energy-share", type=argtypes.positive, default=1.0, metavar="F",
                   help="re-solved sorties plan to this share of the usable energy (default 1)")
    p.add_argument("--disturbance", default="none", metavar="none|paper|FILE",
                   help="the simulated agents' world (default: none)")
    p.add_argument("--events", metavar="FILE", help="AOIs inserted or withdrawn mid-mission (an events file)")
    p.add_argument("--time-scale", type=argtypes.positive, default=1.0, metavar="K",
                   help="mission seconds per wall second (default 1; e.g. 50)")
    add_trigger_arguments(p)
    p.add_argument("--telemetry-period", type=argtypes.positive, default=0.5, metavar="SEC",
                   help="the agents' telemetry period, mission seconds (default 0.5)")
    p.add_argument("--mission-timeout", type=argtypes.positive, default=7200.0, metavar="SEC",
                   help="end the mission (pending) at this mission time (default 7200)")
    p.add_argument("--connect-timeout", type=argtypes.positive, default=30.0, metavar="SEC",
                   help="wall seconds to wait for both agents (default 30)")


def _web_arguments(p) -> None:
    p.add_argument("--web-port", type=argtypes.port, default=0, metavar="P",
                   help="the live view's port (default: any free one)")
    p.add_argument("--web-host", default="127.0.0.1", metavar="ADDR",
                   help="the live view's address (default 127.0.0.1)")
    p.add_argument("--allow-remote", action="store_true", help="let the live view listen on a non-loopback address")
    p.add_argument("--no-web", action="store_true", help="no live web view")
    p.add_argument("--web-linger", type=argtypes.non_negative, default=0.0, metavar="SEC",
                   help="keep the live view up SEC wall seconds after the mission ends (default 0)")


def _fault_arguments(p) -> None:
    g = p.add_argument_group("network faults injected on what this process sends (mission seconds)")
    g.add_argument("--loss", type=argtypes.probability, default=0.0, metavar="P",
                   help="drop a datagram with probability P")
    g.add_argument("--duplicate", type=argtypes.probability, default=0.0, metavar="P",
                   help="send it twice with probability P")
    g.add_argument("--reorder", type=argtypes.probability, default=0.0, metavar="P",
                   help="hold it back with probability P, so that later ones overtake it")
    g.add_argument("--delay", type=argtypes.non_negative, default=0.0, metavar="SEC",
                   help="deliver every datagram SEC late")
    g.add_argument("--fault-seed", type=argtypes.seed, help="seed of the fault draws")


def _faults(args):
    from .transport import Faults

    return Faults(loss=args.loss, duplicate=args.duplicate, reorder=args.reorder, delay_s=args.delay,
                  seed=args.fault_seed)


def _address(text: str, user_error) -> tuple[str, int]:
    host, sep, port = text.rpartition(":")
    if not sep or not host or not port.isdigit():
        raise user_error(f"--manager expects HOST:PORT (got {text!r})")
    return host.strip("[]"), int(port)


# --------------------------------------------------------------------- the mission
def _check_web(args, user_error) -> None:
    from .transport import is_loopback

    if not args.no_web and not is_loopback(args.web_host) and not args.allow_remote:
        raise user_error(f"--web-host {args.web_host}: the live view has no login and listens on loopback only; "
                         "add --allow-remote to serve it on another interface")


def _mission(args, params_from, user_error):
    """The start state, the manager's configuration, the events and the files' name."""
    _check_web(args, user_error)
    from ..io.events import read_events
    from ..io.live import read_live_state
    from ..live import Docked
    from ..replanner import UnknownReplannerError, get_replanner
    from ..sim.disturbance import resolve_disturbance
    from ..solver import UnknownSolverError, available_solvers
    from .manager import ManagerConfig
    from .runner import world_config

    state = read_live_state(args.state)
    if not isinstance(state.uav, Docked):
        raise user_error(f"{args.state}: agents.uav.state: the manager plans from a UAV docked on the UGV "
                         f"(it is {state.uav.state})")
    instance = state.instance
    if args.solver is not None and args.solver not in available_solvers():
        raise UnknownSolverError(f"unknown solver {args.solver!r} (installed: {', '.join(available_solvers())})")
    if args.iterations is not None and args.time_limit is not None:
        raise user_error("give one of --iterations and --time-limit")
    if args.iterations is not None and args.iterations < 1:
        raise user_error(f"--iterations must be >= 1 (got {args.iterations})")
    if not 0 < args.energy_share <= 1:
        raise user_error(f"--energy-share must be in (0, 1] (got {args.energy_share})")
    replanner, resolve = args.replanner, "inserted"
    if replanner == "resolve":
        replanner, resolve = "none", "rendezvous"
    try:
        get_replanner(replanner, **params_from(args.replanner_param))
    except UnknownReplannerError as exc:
        raise user_error(f"{exc}; or 'resolve' (re-solve at every rendezvous)") from None
    except TypeError as exc:
        raise user_error(f"--replanner-param: {exc}") from None
    disturbance = resolve_disturbance(args.disturbance, instance)
    events = read_events(args.events, instance) if args.events else ()
    config = ManagerConfig(
        solver=args.solver, seed=args.seed, iterations=args.iterations, time_limit_s=args.time_limit,
        params=params_from(args.param), replanner=replanner, replanner_params=params_from(args.replanner_param),
        resolve=resolve, energy_share=args.energy_share, late_s=args.late_tolerance, missed_s=args.missed_tolerance,
        telemetry_period_s=args.telemetry_period, world=world_config(disturbance, args.seed),
        time_scale=args.time_scale, connect_timeout_s=args.connect_timeout, mission_timeout_s=args.mission_timeout)
    name = Path(args.state).name.removesuffix(".yaml").removesuffix(".yml")
    return state, config, events, name


class Progress:
    """The terminal's progress lines: one every ``period_s`` wall seconds (overwritten on a terminal)."""

    def __init__(self, *, quiet: bool = False, period_s: float = 1.0, stream=None):
        self.quiet, self.period_s = quiet, period_s
        self.stream = stream or sys.stdout
        self.tty = self.stream.isatty()
        self._last = -math.inf

    def __call__(self, s: dict) -> None:
        if self.quiet:
            return
        now = time.monotonic()
        final = s.get("outcome") is not None
        if now - self._last < self.period_s and not final:
            return
        self._last = now
        line = progress_line(s)
        if self.tty:
            self.stream.write("\r" + line.ljust(100) + ("\n" if final else ""))
        else:
            self.stream.write(line + "\n")
        self.stream.flush()


def progress_line(s: dict) -> str:
    """One line of the mission's progress: clock, targets, sortie, UAV energy, replans."""
    uav = s["vehicles"].get("uav") or {}
    energy = uav.get("energy_j")
    pct = "-" if energy is None else f"{100 * energy / s['battery_j']:.0f}%"
    where = "in the air" if uav.get("airborne") else "docked"
    total = len(s["served"]) + len(s["pending"])
    line = (f"t={s['t']:7.1f} s  served {len(s['served'])}/{total} (inserted {len(s['inserted'])})  "
            f"sortie {s['sortie']}  UAV {pct} {where}  replans {s['replans']}  re-solves {s['resolves']}  "
            f"plan v{s['version']}")
    if s.get("outcome"):
        line += f"  -> {s['outcome']}"
    return line


def _summary(result, out: Path, name: str) -> None:
    time_s = f"{result.mission_time_s:.1f} s" if result.mission_time_s is not None else "-"
    planned = result.planned_mission_time_s
    replans = sum(1 for e in result.events if e.info.get("changed"))
    resolves = sum(1 for e in result.events if e.kind == "resolve")
    print(f"{result.mission}: {result.outcome}, mission time {time_s}"
          + (f" (first plan {planned:.1f} s)" if planned is not None else "")
          + f", {len(result.sorties)} sorties ({sum(s.violated for s in result.sorties)} over the energy margin), "
          f"{len(result.served)} served ({len(result.inserted)} inserted), {len(result.pending)} pending, "
          f"{replans} replans, {resolves} re-solves")
    print(f"wrote {out / (name + '.journal.jsonl')}, {out / (name + '.sim.json')} and the trace, actions and plans")


async def _serve_view(manager, args):
    from .web import LiveView, map_of

    view = LiveView(map_of(manager.ledger.instance if manager.ledger.instance is not None
                           else manager.start_state.instance))
    await view.start(args.web_host, args.web_port, allow_remote=args.allow_remote)
    return view


def _errors():
    from ..sim.engine import SimulationError
    from .agent import AgentError
    from .journal import JournalError
    from .manager import ManagerError
    from .web import WebViewError

    return ManagerError, AgentError, JournalError, WebViewError, SimulationError, OSError


def _watched(args, user_error, out: Path, name: str, launch, banner) -> int:
    """Run ``launch(on_update, on_manager)`` with the progress lines and the live view; the exit status."""
    progress = Progress(quiet=args.quiet)

    async def main():
        view, holder = None, {}
        listening = asyncio.Event()

        def update(snapshot):
            progress(snapshot)
            if view is not None:
                view.publish(snapshot)

        def on_manager(manager):
            holder["manager"] = manager
            listening.set()

        wanted = not (args.quiet and args.no_web)  # nobody reads the snapshots otherwise
        task = asyncio.create_task(launch(update if wanted else None, on_manager))
        ready = asyncio.create_task(listening.wait())
        await asyncio.wait({task, ready}, return_when=asyncio.FIRST_COMPLETED)
        ready.cancel()
        try:
            if "manager" in holder:
                if not args.no_web:
                    view = await _serve_view(holder["manager"], args)
                if not args.quiet:
                    print(banner(holder["manager"], view), flush=True)
            result = await task
            if view is not None and args.web_linger:
                await asyncio.sleep(args.web_linger)
            return result
        finally:
            if not task.done():
                task.cancel()
            if view is not None:
                await view.close()

    try:
        result = asyncio.run(main())
    except _errors() as exc:
        raise user_error(str(exc)) from None
    _summary(result, out, name)
    return 0 if result.outcome == "completed" else EXIT_INCOMPLETE


def _cmd_run(args, params_from, user_error) -> int:
    from .runner import run_mission

    state, config, events, name = _mission(args, params_from, user_error)
    out = Path(args.out)

    def launch(update, on_manager):
        return run_mission(state, config, out, name=name, events=events, faults=_faults(args), on_update=update,
                           on_manager=on_manager)

    return _watched(args, user_error, out, name, launch,
                    lambda m, view: f"live view: {view.url}" if view is not None else f"manager on port {m.port}")


def _cmd_manager(args, params_from, user_error) -> int:
    from .manager import Manager

    out = Path(args.out)
    _check_web(args, user_error)
    if args.resume:
        from ..io.events import read_events
        from ..io.live import read_live_state

        journal = out / (Path(args.state).name.removesuffix(".yaml").removesuffix(".yml") + ".journal.jsonl")
        if not journal.exists():
            raise user_error(f"--resume: no journal at {journal}")
        instance = read_live_state(args.state).instance
        events = read_events(args.events, instance) if args.events else ()
        name = journal.name.removesuffix(".journal.jsonl")

        def make():
            return Manager.resume(journal, host=args.host, port=args.port, faults=_faults(args), events=events)
    else:
        state, config, events, name = _mission(args, params_from, user_error)

        def make():
            return Manager(state, config, out, name=name, events=events, host=args.host, port=args.port,
                           faults=_faults(args))

    async def launch(update, on_manager):
        manager = make()
        manager.on_update = update
        task = await manager.start()
        on_manager(manager)
        return await task

    def banner(m, view):
        return f"manager on {m.host}:{m.port}" + (f", live view: {view.url}" if view is not None else "")

    return _watched(args, user_error, out, name, launch, banner)


def _executor_options(args, user_error) -> dict:
    """The options of ``--executor``: each executor takes its own."""
    if args.executor == "sim":
        return {"snapshot": args.vehicle_state}
    if args.vehicle_state is not None:
        raise user_error(f"--vehicle-state is the sim executor's (not {args.executor}'s)")
    origin = None
    if args.origin is not None:
        from ..io.export import ExportError, parse_origin

        try:
            origin = parse_origin(args.origin)
        except ExportError as exc:
            raise user_error(f"--{exc}") from None
    if args.executor == "mavsdk":
        return {"origin": origin, "connect": args.connect, "altitude_m": args.altitude}
    if args.executor == "nav2":
        return {"origin": origin, "mode": args.nav2_mode}
    return {}


def _cmd_agent(args, user_error) -> int:
    from ..io.export import ExportError
    from .agent import Agent
    from .executor_registry import UnknownExecutorError, executor_factory

    manager = _address(args.manager, user_error)
    try:
        factory = executor_factory(args.executor, args.vehicle, **_executor_options(args, user_error))
    except (UnknownExecutorError, ImportError, ValueError) as exc:
        raise user_error(f"--executor {args.executor}: {exc}") from None
    agent = Agent(args.vehicle, factory, manager=manager,
                  host=args.host, port=args.port, faults=_faults(args), connect_timeout_s=args.connect_timeout,
                  completions_log=args.completions_log)
    try:
        outcome = asyncio.run(agent.run())
    except (*_errors(), ExportError, ImportError) as exc:  # the mission's frame, a stack found wanting
        raise user_error(str(exc)) from None
    print(f"{args.vehicle}: the mission ended ({outcome})")
    return 0 if outcome == "completed" else EXIT_INCOMPLETE
