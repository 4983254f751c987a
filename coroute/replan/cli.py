"""The ``coroute replan`` and ``coroute study rarp`` commands (registered by :mod:`coroute.cli`).

``coroute replan LIVE_STATE UAV UGV --replanner rarp --out DIR --json`` answers one trigger: the
live state of a mission in progress and the current action plans in, the replanner's answer out
(``DIR/<name>.uav.yaml`` and ``.ugv.yaml``, and a JSON summary: ``phase``, ``alpha``,
``rendezvous``, ``trimmed``, the plan files). For users, and for replaying a field log.

``coroute study rarp [SCENARIOS] --runs N --seed S [--workers K | --dask ADDRESS] --out DIR`` runs
the replanner study (:mod:`coroute.replan.study`) and prints the Table III analogue
(:mod:`coroute.replan.study_table`), also written to ``DIR/table.md``.
"""

from __future__ import annotations

from pathlib import Path

#: Where the study's scenarios live in the repository.
DEFAULT_SCENARIOS = "instances/rarp"


def register(sub, *, params_from, user_error, print_json) -> None:
    """Add ``replan`` and ``study`` to the ``coroute`` command's sub-parsers."""

    def cmd_replan(args) -> int:
        from ..actions import ActionPlans
        from ..io import read_live_state
        from ..io.actions import read_typed_action_plans, write_typed_action_plans
        from ..replanner import TRIGGER_KINDS, Trigger, UnknownReplannerError, get_replanner

        state = read_live_state(args.live_state)
        plans = read_typed_action_plans(state.instance, args.uav, args.ugv)
        if args.trigger not in TRIGGER_KINDS:
            raise user_error(f"--trigger must be one of {', '.join(TRIGGER_KINDS)} (got {args.trigger!r})")
        try:
            replanner = get_replanner(args.replanner, **params_from(args.param))
        except UnknownReplannerError as exc:
            raise user_error(str(exc)) from None
        except (TypeError, ValueError) as exc:
            raise user_error(f"replanner {args.replanner!r}: {exc}") from None
        trigger = Trigger(args.trigger, state.clock_s, "uav", getattr(state.uav, "ins_id", None))
        try:
            answer = replanner.replan(state, plans.uav, plans.ugv, trigger)
        except ValueError as exc:  # plans that do not fit the state (coroute.replan.sortie.PlanStateError)
            raise user_error(f"{args.replanner}: {exc}") from None
        out = Path(args.out)
        name = Path(args.live_state).name.removesuffix(".yaml").removesuffix(".yml")
        uav_path, ugv_path = out / f"{name}.{args.replanner}.uav.yaml", out / f"{name}.{args.replanner}.ugv.yaml"
        write_typed_action_plans(state.instance, ActionPlans(answer.uav, answer.ugv), uav_path, ugv_path)
        summary = {"replanner": args.replanner, "trigger": args.trigger, "changed": answer.changed,
                   "phase": answer.phase, "alpha": answer.info.get("alpha"), "rendezvous": answer.rendezvous,
                   "trimmed": list(answer.trimmed), "emergency": answer.emergency,
                   "uav": str(uav_path), "ugv": str(ugv_path), "info": answer.info}
        if args.json:
            print_json(summary)
        else:
            what = "keeps the plans" if not answer.changed else (
                "emergency landing" if answer.emergency else f"rendezvous {answer.rendezvous}")
            trimmed = f", trimmed {', '.join(answer.trimmed)}" if answer.trimmed else ""
            print(f"{args.replanner}: phase {answer.phase}, {what}{trimmed}")
            print(f"wrote {uav_path}, {ugv_path}")
        return 0

    def cmd_study(args) -> int:
        from ..io.atomic import atomic_write_text
        from .study import ROWS, StudyConfigError, run_study
        from .study_table import format_by_scenario, format_table, summarise

        rows = [r for r in args.replanners.split(",") if r]
        unknown = [r for r in rows if r not in ROWS]
        if unknown:
            raise user_error(f"unknown study row(s) {', '.join(unknown)}: expected some of {', '.join(ROWS)}")
        if args.dask and args.workers > 1:
            raise user_error("give --workers or --dask, not both")
        try:
            study = run_study(args.scenarios or [DEFAULT_SCENARIOS], out=args.out, runs=args.runs, seed=args.seed,
                              rows=rows, disturbance=args.disturbance, solver=args.solver,
                              workers=args.workers, dask=args.dask)
        except (StudyConfigError, ValueError, ConnectionError, ImportError) as exc:
            raise user_error(str(exc)) from None
        table = format_table(summarise(study.missions, study.sorties, rows), missions=study.missions)
        by_scenario = format_by_scenario(study.missions, study.sorties, rows)
        header = "\n".join(f"- `{r}`: {ROWS[r].runs}" for r in rows)
        atomic_write_text(Path(args.out) / "table.md", f"{table}\n\n{header}\n\nBy scenario:\n\n{by_scenario}\n")
        print(table)
        print(f"\n{len(study.missions)} missions in {Path(args.out) / 'missions.csv'} ({study.ran} run now)")
        if not args.no_figures:
            from .figure import study_figures

            shown = study_figures(args.out)
            for row, info in shown.items():
                print(f"wrote {Path(args.out) / f'fig10_{row}.png'}: {info['mission']} draw {info['seed']} "
                      f"sortie {info['sortie']}, {len(info['replans'])} replans")
        errors = [m for m in study.missions if m["outcome"] in ("error", "timeout")]
        for m in errors:
            print(f"coroute study: {m['outcome']}: {m['scenario']} run {m['run']} {m['replanner']}: {m['note']}")
        return 1 if errors else 0

    p = sub.add_parser("replan", help="answer one replanning trigger: live state and plans in, new plans out")
    p.add_argument("live_state", metavar="LIVE_STATE.yaml")
    p.add_argument("uav", metavar="UAV.yaml")
    p.add_argument("ugv", metavar="UGV.yaml")
    p.add_argument("--replanner", default="rarp", help="registered replanner (default: rarp)")
    p.add_argument("--param", action="append", metavar="KEY=VALUE", help="a replanner parameter (repeatable)")
    p.add_argument("--trigger", default="late", help="the trigger kind (default: late)")
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("--json", action="store_true", help="print a JSON summary on stdout")
    p.set_defaults(func=cmd_replan)

    p = sub.add_parser("study", help="run a study: `coroute study rarp` is the replanner study (Table III)")
    p.add_argument("study", choices=["rarp"], help="which study")
    p.add_argument("scenarios", nargs="*", metavar="SCENARIO", help=f"state files or folders (default: "
                                                                     f"{DEFAULT_SCENARIOS})")
    p.add_argument("--runs", type=int, default=200, metavar="N", help="disturbance draws per scenario (default 200)")
    p.add_argument("--seed", type=int, default=0, help="the first draw's seed")
    p.add_argument("--replanners", default="none,rarp,proactive", metavar="ROWS",
                   help="comma-separated rows (none, rarp, proactive, rarp+resolve)")
    p.add_argument("--disturbance", default="paper", help="a disturbance preset or file (default: paper)")
    p.add_argument("--solver", help="the static plans' solver (default: the default solver)")
    p.add_argument("--workers", type=int, default=1, metavar="K", help="parallel local processes")
    p.add_argument("--dask", metavar="ADDRESS", help="run on a Dask cluster (scheduler address)")
    p.add_argument("--out", required=True, metavar="DIR", help="the study folder (resumed if present)")
    p.add_argument("--no-figures", action="store_true", help="do not draw Fig. 10 (fig10_<row>.png in DIR)")
    p.set_defaults(func=cmd_study)

