"""The networked mission's fault matrix, and its agreement with coroute simulate.

The scenario is the paper's dynamic field mission: ``instances/field/field-0000.yaml`` planned by
toursplit (200 iterations), executed under the ``paper`` disturbances while
``instances/field/field-0000.events.yaml`` inserts two AOIs, the rest re-solved at every
rendezvous with sorties planned to 85 % of the usable energy. The manager and both agents run
as separate processes on loopback (``coroute mission manager`` / ``agent``), at ``--time-scale``.

Faults, each alone and all together, ``--runs`` runs each (run k: disturbance and fault seed k):

- ``loss``: 20 % of the datagrams every process sends are dropped;
- ``duplicate``: 5 % are sent twice;
- ``reorder``: 10 % are held back 0.25-0.75 s so that later ones overtake them;
- ``delay``: every datagram arrives 200 ms late (mission time, as on the field network);
- ``agent restart``: one agent (the UAV's in even runs, the UGV's in odd ones) is killed
  (SIGKILL) and restarted once, while the UAV is docked after its first landing;
- ``manager restart``: the manager is killed and restarted (it resumes from its journal) once,
  at a mission time drawn in [20, 200] s;
- ``all``: everything above in the same run.

For each, it prints: missions completed, targets lost (pending at the end, or served by an agent
but missing from the manager's accounts; must be 0), targets counted twice (served records of
one target beyond the first, in the journal or the result; must be 0), and the mission time.

``--compare`` instead runs the same mission without faults N times and compares each with
``coroute.sim.simulate`` of the same first plan and seed: served targets (in order), the sortie
structure (take-off and landing RNPs) and the mission time.

::

    python benchmarks/bench_mission_faults.py --runs 3 --time-scale 25 --out out/mission-faults
    python benchmarks/bench_mission_faults.py --compare --runs 5 --time-scale 25 --out out/mission-compare
"""

from __future__ import annotations

import argparse
import json
import os
import random
import shutil
import statistics
import sys
import time
from pathlib import Path

from coroute.mission.processes import MissionProcesses

ROOT = Path(__file__).resolve().parent.parent
STATE = ROOT / "instances" / "field" / "field-0000.yaml"
EVENTS = ROOT / "instances" / "field" / "field-0000.events.yaml"
PLANNING = ["--solver", "toursplit", "--iterations", "200", "--disturbance", "paper", "--events", str(EVENTS),
            "--replanner", "resolve", "--energy-share", "0.85"]
FAULTS = {
    "none": [],
    "loss 20 %": ["--loss", "0.2"],
    "duplicate 5 %": ["--duplicate", "0.05"],
    "reorder 10 %": ["--reorder", "0.1"],
    "delay 200 ms": ["--delay", "0.2"],
    "agent restart": [],
    "manager restart": [],
}
ALL = ["--loss", "0.2", "--duplicate", "0.05", "--reorder", "0.1", "--delay", "0.2"]


def one_run(row: str, k: int, out: Path, scale: float, timeout_s: float) -> dict:
    """One mission with the faults of ``row``; its accounts."""
    shutil.rmtree(out, ignore_errors=True)
    net = ALL if row == "all" else FAULTS[row]
    net = net + (["--fault-seed", str(k)] if net else [])
    manager_args = [*PLANNING, "--seed", str(k), "--time-scale", str(scale), "--connect-timeout", "120",
                    "--mission-timeout", "5000", *net]
    agent_restart = row in ("agent restart", "all")
    manager_restart = row in ("manager restart", "all")
    kill_at = random.Random(k).uniform(20.0, 200.0)
    t0 = time.monotonic()
    with MissionProcesses(STATE, out, manager_args=manager_args, agent_args=net + ["--connect-timeout", "120"]) as m:
        m.start()
        pending = []
        if agent_restart:
            pending.append(("agent", lambda r: any(x["rec"] == "completion" and x["type"] == "land_on_UGV"
                                                   and x["status"] == "done" for x in r)))
        if manager_restart:
            pending.append(("manager", lambda r: bool(r) and (time.time() - r[0]["epoch"]) * r[0]["scale"] >= kill_at))
        while pending:
            m.wait_for(lambda r: any(cond(r) for _, cond in pending), timeout_s)
            records = m.records()
            for what, cond in list(pending):
                if cond(records):
                    m.restart("uav" if (what == "agent" and k % 2 == 0) else "ugv" if what == "agent" else "manager")
                    pending.remove((what, cond))
        rc = m.wait(timeout_s)
        records = m.records()
        agents = {v: m.completions_path(v) for v in ("uav", "ugv")}
    wall = time.monotonic() - t0
    summary = json.loads((out / "field-0000.sim.json").read_text())
    targets = set(summary["served"]) | set(summary["pending"])
    flown = set()
    for v, path in agents.items():
        if path.exists():
            for line in path.read_text().splitlines():
                d = json.loads(line)
                if d["type"] == "move_to_location" and (v == "uav" or d["aoi_id"] in targets):
                    flown.add(d["aoi_id"])
    served_records = [r["node"] for r in records if r["rec"] == "served"]
    lost = len(summary["pending"]) + len((flown & targets) - set(summary["served"]))
    double = (len(served_records) - len(set(served_records))) + (len(summary["served"]) - len(set(summary["served"])))
    restarts = [r.get("kind") for r in records if r["rec"] == "event" and r.get("kind", "").endswith("_restart")]
    end = next((r for r in records if r["rec"] == "end"), {})
    return {"row": row, "run": k, "rc": rc, "outcome": summary["outcome"], "mission_time_s": summary["mission_time_s"],
            "targets": len(targets), "served": len(summary["served"]), "lost": lost, "double": double,
            "inserted": len(summary["inserted"]), "sorties": len(summary["sorties"]),
            "violations": summary["violations"], "restarts": restarts, "link": end.get("link"), "wall_s": wall,
            "resolves": sum(e["kind"] == "resolve" for e in summary["events"])}


def fault_matrix(args) -> None:
    rows = list(FAULTS) + ["all"]
    results = []
    for row in rows:
        for k in range(args.runs):
            r = one_run(row, k, Path(args.out) / f"{row.replace(' ', '-').replace('%', 'pc')}-{k}", args.time_scale,
                        args.timeout)
            results.append(r)
            print(f"  {row:16s} run {k}: {r['outcome']}, {r['served']}/{r['targets']} served, lost {r['lost']}, "
                  f"double {r['double']}, mission time {r['mission_time_s']}, restarts {r['restarts']}, "
                  f"{r['wall_s']:.0f} s wall", file=sys.stderr, flush=True)
    (Path(args.out) / "results.json").write_text(json.dumps(results, indent=2))
    print(f"field-0000 (paper disturbances, 2 AOIs inserted, re-solved at every rendezvous), processes on loopback "
          f"at {args.time_scale:g}x, {args.runs} runs per row, load average {os.getloadavg()[0]:.1f}")
    print("| faults | missions completed | targets lost | targets counted twice | mission time (s): mean, min, max |")
    print("|---|---|---|---|---|")
    for row in rows:
        rs = [r for r in results if r["row"] == row]
        times = [r["mission_time_s"] for r in rs if r["mission_time_s"] is not None]
        span = f"{statistics.mean(times):.1f}, {min(times):.1f}, {max(times):.1f}" if times else "-"
        print(f"| {row} | {sum(r['outcome'] == 'completed' for r in rs)} of {len(rs)} | "
              f"{sum(r['lost'] for r in rs)} | {sum(r['double'] for r in rs)} | {span} |")


def compare(args) -> None:
    from coroute.actions import plan_actions
    from coroute.io import read_state
    from coroute.io.events import read_events
    from coroute.sim import Resolve, simulate
    from coroute.solver import IterationLimit, solve

    instance = read_state(STATE)
    events = read_events(EVENTS, instance)
    print(f"field-0000, networked (processes on loopback, {args.time_scale:g}x, no faults) against coroute simulate "
          f"(same first plan, seed, re-solves), load average {os.getloadavg()[0]:.1f}")
    print("| seed | served in the same order | same sorties (start, end) | mission time: networked, simulated (s) |"
          " difference (s) |")
    print("|---|---|---|---|---|")
    diffs = []
    for k in range(args.runs):
        net = one_run("none", k, Path(args.out) / f"compare-{k}", args.time_scale, args.timeout)
        doc = json.loads((Path(args.out) / f"compare-{k}" / "field-0000.sim.json").read_text())
        plans = plan_actions(instance, solve(instance, "toursplit", seed=k, stop=IterationLimit(200)).plan)
        sim = simulate(instance, plans, seed=k, disturbance="paper", events=events,
                       resolve=Resolve("toursplit", every_rendezvous=True, stop=IterationLimit(200), energy_share=0.85))
        same_served = tuple(doc["served"]) == sim.served
        same_sorties = [(s["start"], s["end"]) for s in doc["sorties"]] == [(s.start, s.end) for s in sim.sorties]
        t_net, t_sim = net["mission_time_s"], sim.mission_time_s
        diff = None if t_net is None or t_sim is None else t_net - t_sim
        if diff is not None:
            diffs.append(diff)
        print(f"| {k} | {'yes' if same_served else 'no'} | {'yes' if same_sorties else 'no'} | "
              f"{t_net if t_net is None else round(t_net, 1)}, {t_sim if t_sim is None else round(t_sim, 1)} | "
              f"{'-' if diff is None else f'{diff:+.1f}'} |", flush=True)
    if diffs:
        print(f"mean difference {statistics.mean(diffs):+.2f} s, largest {max(diffs, key=abs):+.2f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3, help="runs per row (seeds 0..N-1)")
    parser.add_argument("--time-scale", type=float, default=25.0, help="mission seconds per wall second")
    parser.add_argument("--timeout", type=float, default=300.0, help="wall seconds allowed to one mission")
    parser.add_argument("--compare", action="store_true", help="compare with coroute simulate instead")
    parser.add_argument("--out", default="out/mission-faults", help="the runs' folders")
    args = parser.parse_args()
    Path(args.out).mkdir(parents=True, exist_ok=True)
    (compare if args.compare else fault_matrix)(args)


if __name__ == "__main__":
    main()
