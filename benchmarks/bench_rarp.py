"""Per-call time of the RARP replanner at the ``rarp`` scenarios' deviation triggers (goal: median <= 1 ms).

The simulator executes the default solver's plan of each scenario under the ``paper`` disturbance
(``--runs`` draws each) with ``rarp``; every call it makes at a deviation trigger (``late``,
``missed_waypoint``) is recorded. The calls are then replayed, mission by mission and in order, on
a fresh replanner, each timed with ``perf_counter_ns``; the replay is repeated ``--repeat``
times and each call's median kept. Reported: median and 99th percentile of

- ``decision``: Algorithm 1 alone (:func:`coroute.replan.rarp.rarp` on the sortie read from the
  state, :func:`coroute.replan.sortie.live_sortie` included);
- ``call``: the whole ``RARP.replan`` (the decision and its new plans: the sortie in flight, the
  later sorties spliced and timed by the evaluator), by phase too, with the re-anchored
  instances the splice times later sorties on already built (they are built once per mission
  instance and RNP, a few milliseconds each);
- ``call, cold``: the same replayed once with none built at the start of each mission (the
  first mission on an instance);
- for reference, the ``proactive`` replanner's calls in flight and at rendezvous (its re-solve
  with the default solver, which is not meant to fit in a millisecond).

Run it on a quiet machine (no other benchmark at the same time)::

    nice -n 5 python benchmarks/bench_rarp.py --runs 20

Writes ``benchmarks/results/rarp_study/bench_rarp.json`` and prints a table.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

from coroute.actions import plan_actions
from coroute.bench.layout import suite_files
from coroute.bench.run import code_version
from coroute.bench.task import machine_tag
from coroute.io import read_state
from coroute.io.atomic import atomic_write_text
from coroute.live import Airborne
from coroute.replan.compose import _ANCHORED
from coroute.replan.rarp import rarp
from coroute.replan.sortie import live_sortie
from coroute.replanner import get_replanner
from coroute.sim import simulate
from coroute.solver import default_solver, solve

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "rarp_study" / "bench_rarp.json"


class Recorder:
    """A replanner that records every call it passes on (the state and plans are immutable)."""

    def __init__(self, inner):
        self.inner, self.name, self.calls = inner, inner.name, []

    def observe(self, sample) -> None:
        self.calls.append(("observe", sample))
        self.inner.observe(sample)

    def replan(self, state, uav, ugv, trigger):
        answer = self.inner.replan(state, uav, ugv, trigger)
        self.calls.append(("replan", (state, uav, ugv, trigger, answer.phase)))
        return answer


def record(name: str, instance, plans, seed: int) -> list:
    recorder = Recorder(get_replanner(name))
    simulate(instance, plans, seed=seed, disturbance="paper", replanner=recorder)
    return recorder.calls


def percentile(values: list[float], q: float) -> float:
    values = sorted(values)
    k = min(len(values) - 1, max(0, round(q / 100 * (len(values) - 1))))
    return values[k]


def summary(times_ns: list[float]) -> dict:
    ms = [t / 1e6 for t in times_ns]
    return {"calls": len(ms), "median_ms": statistics.median(ms), "p99_ms": percentile(ms, 99),
            "mean_ms": statistics.fmean(ms), "max_ms": max(ms)} if ms else {"calls": 0}


def replay(name: str, missions: list[list], repeat: int, *, decision: bool = False,
           cold: bool = False) -> list[tuple[float, object, str]]:
    """Each recorded replan call's median time over ``repeat`` replays: (ns, phase, trigger kind).

    ``cold``: each mission starts with no re-anchored instance built (as the first mission on a
    mission instance does); otherwise they are built at their first use and kept.
    """
    per_call: dict[tuple[int, int], list[float]] = {}
    meta: dict[tuple[int, int], tuple[object, str]] = {}
    for _ in range(repeat):
        for m, calls in enumerate(missions):
            replanner = get_replanner(name)
            if cold:
                _ANCHORED.clear()
            for c, (what, payload) in enumerate(calls):
                if what == "observe":
                    replanner.observe(payload)
                    continue
                state, uav, ugv, trigger, phase = payload
                if trigger.kind not in ("late", "missed_waypoint") and name == "rarp":
                    continue
                if decision:
                    if not isinstance(state.uav, Airborne):
                        continue
                    t0 = time.perf_counter_ns()
                    rarp(live_sortie(state.instance, state.uav, state.ugv, uav, ugv, state.clock_s))
                else:
                    t0 = time.perf_counter_ns()
                    replanner.replan(state, uav, ugv, trigger)
                per_call.setdefault((m, c), []).append(time.perf_counter_ns() - t0)
                meta[(m, c)] = (phase, trigger.kind)
    return [(statistics.median(v), *meta[k]) for k, v in per_call.items()]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", type=int, default=20, help="disturbance draws per scenario (default 20)")
    parser.add_argument("--repeat", type=int, default=5, help="replays of every call (default 5)")
    parser.add_argument("--scenarios", default=str(ROOT / "instances" / "rarp"))
    parser.add_argument("--out", default=str(OUT))
    args = parser.parse_args(argv)
    solver = default_solver()
    recorded: dict[str, list[list]] = {"rarp": [], "proactive": []}
    for path in suite_files(args.scenarios):
        instance = read_state(path)
        plans = plan_actions(instance, solve(instance, solver, seed=0).plan)
        for seed in range(args.runs):
            for name in recorded:
                recorded[name].append(record(name, instance, plans, seed))
    report = {"machine": machine_tag(), "code": code_version(), "runs": args.runs, "repeat": args.repeat,
              "solver": solver, "disturbance": "paper"}
    report["rarp_decision"] = summary([t for t, _, _ in replay("rarp", recorded["rarp"], args.repeat,
                                                                 decision=True)])
    calls = replay("rarp", recorded["rarp"], args.repeat)
    report["rarp_call"] = summary([t for t, _, _ in calls])
    report["rarp_call_by_phase"] = {str(p): summary([t for t, q, _ in calls if q == p]) for p in (1, 2, 3, 4)}
    cold = replay("rarp", recorded["rarp"], 1, cold=True)
    report["rarp_call_cold"] = summary([t for t, _, _ in cold])
    report["rarp_call_cold_changed"] = summary([t for t, q, _ in cold if q != 1])
    proactive = replay("proactive", recorded["proactive"], 1)
    report["proactive_in_flight"] = summary([t for t, p, k in proactive if k != "landed"])
    report["proactive_at_rendezvous"] = summary([t for t, p, k in proactive if k == "landed"])
    out = Path(args.out)
    atomic_write_text(out, json.dumps(report, indent=2) + "\n")
    print(f"{'what':34s} {'calls':>6s} {'median ms':>10s} {'p99 ms':>8s} {'max ms':>8s}")
    rows = [("rarp decision (Algorithm 1)", report["rarp_decision"]), ("rarp call (decision + plans)",
                                                                       report["rarp_call"])]
    rows += [(f"  rarp call, phase {p}", s) for p, s in report["rarp_call_by_phase"].items()]
    rows += [("rarp call, cold caches", report["rarp_call_cold"]),
             ("  cold, phases 2-4", report["rarp_call_cold_changed"])]
    rows += [("proactive in flight", report["proactive_in_flight"]),
             ("proactive at rendezvous (re-solve)", report["proactive_at_rendezvous"])]
    for label, s in rows:
        if s.get("calls"):
            print(f"{label:34s} {s['calls']:6d} {s['median_ms']:10.3f} {s['p99_ms']:8.3f} {s['max_ms']:8.3f}")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
