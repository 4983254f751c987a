"""The paper's Fig. 10 for one replanned sortie: its timeline (a) and its map (b).

:func:`replanned_sortie_figure` simulates one mission of the study again (it is deterministic),
recording the replanner's answers, and draws the sortie it names (or the first that a
replanner changed):

(a) the UAV's actions of the sortie as planned at take-off, as each replan rewrote them, and
    as executed, against the seconds since take-off, with the 90 s budget and the 100 s
    battery; ``v_k`` is the take-off plan's k-th ``move_to_location``;
(b) the map: the sortie as planned (dashed), each replan's path (thin), the UAV's and the
    UGV's executed tracks, the trimmed visits (crosses) and the rendezvous.

matplotlib is imported inside the function, as in :mod:`coroute.plot`.
"""

from __future__ import annotations

import os

from ..actions import EMERGENCY_LAND, LAND, MOVE, TAKEOFF
from ..plot import plot_mission


class _Recorder:
    """Pass every call on to ``inner``; keep each answer with its time."""

    def __init__(self, inner):
        self.inner, self.name, self.answers = inner, inner.name, []

    def observe(self, sample) -> None:
        self.inner.observe(sample)

    def replan(self, state, uav, ugv, trigger):
        answer = self.inner.replan(state, uav, ugv, trigger)
        self.answers.append((state.clock_s, trigger, answer))
        return answer


def _sortie_of(actions, takeoff_id: int) -> list:
    """The UAV actions of the sortie that takes off with ``takeoff_id`` (take-off to landing)."""
    out, inside = [], False
    for a in actions:
        if a.ins_id == takeoff_id:
            inside = True
        if inside:
            out.append(a)
            if a.kind in (LAND, EMERGENCY_LAND):
                break
    return out


def _flight(actions) -> list:
    """The in-flight actions of a replan's answer: up to its first landing."""
    out = []
    for a in actions:
        out.append(a)
        if a.kind in (LAND, EMERGENCY_LAND):
            break
    return out


def replanned_sortie_figure(state_text: str, sorties, *, seed: int, row: str = "rarp", disturbance: str = "paper",
                            sortie: int | None = None, path: str | os.PathLike | None = None):
    """Simulate one study mission and draw one of its sorties as the paper's Fig. 10.

    Parameters
    ----------
    state_text, sorties
        The scenario's state file and the static plan's sorties (as the study passes them).
    seed
        The disturbance draw.
    row
        The study row (:data:`coroute.replan.study.ROWS`).
    disturbance
        The simulator's disturbance.
    sortie
        The sortie (1-based) to draw; ``None``: the one with the most changed replans.
    path
        Where to save the PNG (``None``: do not save).

    Returns
    -------
    figure, info
        The figure, and what it shows (scenario, seed, sortie, its planned and executed
        durations, the replans: time, trigger, phase, rendezvous, trimmed).
    """
    from matplotlib.figure import Figure

    from ..actions import plan_actions
    from ..plan import Plan, Sortie
    from ..replanner import get_replanner
    from ..sim import Resolve, simulate
    from .study import ROWS, _parsed

    instance = _parsed(state_text)
    spec = ROWS[row]
    recorder = _Recorder(get_replanner(spec.replanner, **spec.params))
    plans = plan_actions(instance, Plan(tuple(Sortie(s, tuple(v), e, tuple(r)) for s, v, e, r in sorties)))
    result = simulate(instance, plans, seed=seed, disturbance=disturbance, replanner=recorder,
                      resolve=Resolve(every_rendezvous=True) if spec.resolve else None)
    # Changed answers in flight (a landing's answer plans the next sorties, not this one).
    changed = [(t, trig, ans) for t, trig, ans in recorder.answers if ans.changed and trig.kind != "landed"]
    if sortie is None:
        counts = [sum(s.takeoff_s <= t <= s.touchdown_s for t, _, _ in changed) for s in result.sorties]
        sortie = 1 + max(range(len(counts)), key=lambda k: (counts[k], -k)) if counts else 1
    record = result.sorties[sortie - 1]
    t0 = record.takeoff_s
    # The plan in force at take-off: the last one, before it, that holds the take-off.
    in_force = plans.uav.actions
    for t, _, ans in recorder.answers:  # landing answers included: they plan the next take-offs
        if ans.changed and t <= t0 and any(a.ins_id == record.takeoff_ins_id for a in ans.uav.actions):
            in_force = ans.uav.actions
    planned = _sortie_of(in_force, record.takeoff_ins_id)
    names = {a.node: f"v{k}" for k, a in enumerate((a for a in planned if a.kind == MOVE), start=1)}
    replans = [(t, trig, ans) for t, trig, ans in changed if t0 < t <= record.touchdown_s]
    executed = [r for r in result.actions if r.vehicle == "uav" and t0 <= r.start_s <= record.touchdown_s
                and r.kind != TAKEOFF]

    fig = Figure(figsize=(13.0, 5.4), layout="constrained")
    ax_time, ax_map = fig.subplots(1, 2, width_ratios=(1.25, 1.0))

    def label(kind: str, node) -> str:
        if kind == MOVE:
            return names.get(node, node)
        return "land" if kind == EMERGENCY_LAND else f"land {node}"

    lanes = [("planned at take-off", [(a.kind, a.node, a.end_time_s) for a in planned if a.kind != TAKEOFF],
              "tab:blue")]
    for k, (t, trig, ans) in enumerate(replans, start=1):
        lanes.append((f"replan {k}: {trig.kind} at {t - t0:.1f} s, phase {ans.phase}",
                      [(a.kind, a.node, a.end_time_s) for a in _flight(ans.uav.actions)], "tab:orange"))
    y_exec = len(lanes)
    for y, (_, actions, colour) in enumerate(lanes):
        # The take-off plan's times count from its planned take-off; a replan's are on the true clock.
        origin = planned[0].end_time_s if y == 0 else t0
        start = origin if y == 0 else replans[y - 1][0]
        for kind, node, end in actions:
            ax_time.barh(y, end - start, left=start - origin, height=0.55, color=colour, alpha=0.55,
                         edgecolor="black", linewidth=0.6)
            ax_time.text((start + end) / 2 - origin, y, label(kind, node), ha="center", va="center", fontsize=7)
            start = end
    start = t0
    for r in executed:
        end = r.end_s if r.end_s == r.end_s else record.touchdown_s  # unfinished: NaN
        ax_time.barh(y_exec, end - r.start_s, left=r.start_s - t0, height=0.55,
                     color="tab:green" if r.status == "done" else "0.8", edgecolor="black", linewidth=0.6,
                     hatch=None if r.status == "done" else "//")
        if r.status == "done":
            ax_time.text((r.start_s + end) / 2 - t0, y_exec, label(r.kind, r.node), ha="center", va="center",
                         fontsize=7)
    budget_s = instance.uav.safety_factor * instance.uav.endurance_s
    ax_time.axvline(budget_s, color="tab:red", linestyle="--", linewidth=1.2, label=f"budget {budget_s:.0f} s")
    ax_time.axvline(instance.uav.endurance_s, color="black", linestyle=":", linewidth=1.2,
                    label=f"battery {instance.uav.endurance_s:.0f} s")
    for t, _, _ in replans:
        ax_time.axvline(t - t0, color="tab:orange", linestyle=":", linewidth=1.0)
    ax_time.set_yticks(range(y_exec + 1), [name for name, _, _ in lanes] + ["executed"], fontsize=8)
    ax_time.invert_yaxis()
    ax_time.set_xlabel("seconds since take-off")
    ax_time.legend(loc="lower right", fontsize=8)
    ax_time.set_title(f"(a) sortie {sortie}: planned {record.planned_s:.1f} s, executed {record.executed_s:.1f} s"
                      f"{' (violated)' if record.violated else ''}", fontsize=10)

    plot_mission(instance, ax=ax_map, title="", labels=True)
    xy = {n.id: (n.x, n.y) for n in instance.nodes}
    first = [xy[planned[0].node]] if planned else []
    path_xy = first + [(a.x, a.y) for a in planned[1:]]
    if path_xy:
        ax_map.plot(*zip(*path_xy), color="tab:blue", linestyle="--", linewidth=1.4, label="planned at take-off")
    for k, (t, _, ans) in enumerate(replans, start=1):
        here = result.trace.of("uav")
        i = int(abs(here["time_s"] - t).argmin())
        pts = [(here["x"][i], here["y"][i])] + [(a.x, a.y) for a in _flight(ans.uav.actions)]
        ax_map.plot(*zip(*pts), color="tab:orange", linewidth=1.0, alpha=0.9, label=f"replan {k}")
    for vehicle, colour in (("uav", "tab:green"), ("ugv", "tab:purple")):
        cols = result.trace.of(vehicle)
        keep = (cols["time_s"] >= t0) & (cols["time_s"] <= record.touchdown_s)
        ax_map.plot(cols["x"][keep], cols["y"][keep], color=colour, linewidth=2.2 if vehicle == "uav" else 3.0,
                    alpha=0.8, label=f"{vehicle.upper()} executed")
    trimmed = sorted({n for _, _, ans in replans for n in ans.trimmed})
    if trimmed:
        ax_map.scatter([xy[n][0] for n in trimmed], [xy[n][1] for n in trimmed], marker="x", s=120,
                       color="tab:red", linewidth=2.5, zorder=8, label="trimmed")
    if record.end:
        ax_map.scatter([xy[record.end][0]], [xy[record.end][1]], marker="*", s=260, color="gold", edgecolor="black",
                       zorder=9, label=f"rendezvous {record.end}")
    ax_map.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False)
    ax_map.set_title(f"(b) {instance.name}, draw {seed}", fontsize=10)
    if path is not None:
        fig.savefig(path, dpi=130)
    info = {"mission": instance.name, "seed": seed, "row": row, "sortie": sortie, "planned_s": record.planned_s,
            "executed_s": record.executed_s, "violated": record.violated, "end": record.end,
            "replans": [{"at_s": t - t0, "trigger": trig.kind, "phase": ans.phase, "rendezvous": ans.rendezvous,
                         "trimmed": list(ans.trimmed)} for t, trig, ans in replans]}
    return fig, info


def study_figures(out: str | os.PathLike, rows=("rarp", "proactive")) -> dict:
    """Draw Fig. 10 for a finished study folder: one replanned risky sortie per row, on one draw.

    The sortie is the first (in scenario, run, sortie order) risky sortie of the first row that
    its replanner changed at least twice (the paper's example was replanned twice), else the
    most replanned one; every other row is drawn on the same scenario and draw (its most
    replanned sortie). Writes ``fig10_<row>.png`` and ``fig10.json`` (what they show) into
    ``out``; returns that.
    """
    import json
    from pathlib import Path

    from ..bench.results import read_results
    from ..io import read_plan, read_state
    from ..io.atomic import atomic_write_text
    from .study import CONFIG_FILE, PLANS_DIR, SORTIE_FIELDS, SORTIES_FILE

    out = Path(out)
    config = json.loads((out / CONFIG_FILE).read_text(encoding="utf-8"))
    rows = [r for r in rows if r in config["rows"]]
    sorties = [s for s in read_results(out / SORTIES_FILE, SORTIE_FIELDS) if s["replanner"] == rows[0]]
    if not rows or not sorties:
        return {}
    risky = [s for s in sorties if s["risky"] == "True"] or sorties
    pick = next((s for s in risky if int(s["replans"]) >= 2), max(risky, key=lambda s: int(s["replans"])))
    scenario, run = pick["scenario"], int(pick["run"])
    state_path = next(p for p in _scenario_paths(config, out) if Path(p).stem == scenario)
    state_text = Path(state_path).read_text(encoding="utf-8")
    plan = read_plan(out / PLANS_DIR / f"{scenario}.plan.yaml", read_state(state_path)).plan
    static = [(s.start, s.visits, s.end, s.ugv_route) for s in plan]
    shown = {}
    for row in rows:
        fig, info = replanned_sortie_figure(state_text, static, seed=config["seed"] + run, row=row,
                                            disturbance=config["disturbance"],
                                            sortie=int(pick["sortie"]) if row == rows[0] else None,
                                            path=out / f"fig10_{row}.png")
        shown[row] = info
    atomic_write_text(out / "fig10.json", json.dumps(shown, indent=2) + "\n")
    return shown


def _scenario_paths(config: dict, out) -> list[str]:
    """Where the study's scenario files are (recorded in its config, relative to the folder)."""
    return [str(out / p) for p in config["scenario_files"]]
