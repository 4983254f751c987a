"""Compare this checkout with another one: the same plans and mission times, and toursplit's speed.

A refactor must leave every deterministic result as it was and the solvers as fast. Make the
other checkout a plain source tree (no install needed), then run from this repository's root::

    git archive main | tar -x -C /tmp/main-tree
    nice -n 15 python benchmarks/compare_checkouts.py plans /tmp/main-tree
    nice -n 5 python benchmarks/compare_checkouts.py speed /tmp/main-tree

``plans`` runs greedy, toursplit (IterationLimit(300)), maini, ortools (IterationLimit(30)) and
exact on the first paper instances, rarp and field, each with a full and a 40 % start, in both
checkouts, and lists every run whose plan or mission time (to the bit) differs. ``speed`` runs
toursplit on U30G10's first 5 instances (IterationLimit(2000), seed 0; ``--suite``,
``--first`` and ``--iterations`` change them; the instances are this checkout's) in both,
alternately, and prints the CPU seconds of each round and the median ratio (for a fixed
number of iterations, the inverse ratio of iterations per second). Each checkout runs in a
subprocess of this interpreter with its own ``coroute`` and ``coroute_solvers`` first on the path.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]

PLANS = r'''
import glob, json, sys
from coroute import Agents, IterationLimit, solve
from coroute.io import read_state
root = sys.argv[1]
def files():
    for suite, k in [("paper/U15G5", 10), ("paper/U30G10", 5), ("paper/U45G15", 3), ("paper/U75G25", 2)]:
        yield from sorted(glob.glob(f"{root}/instances/{suite}/*.yaml"))[:k]
    yield from sorted(glob.glob(f"{root}/instances/rarp/*.yaml"))
    yield from sorted(f for f in glob.glob(f"{root}/instances/field/*.yaml") if ".events." not in f)
budgets = {"greedy": {}, "toursplit": {"stop": IterationLimit(300)}, "maini": {},
           "ortools": {"stop": IterationLimit(30)}, "exact": {}}
exact_on = ("rarp", "field", "U15G5-0000.yaml", "U15G5-0001.yaml")
out = {}
for path in files():
    name, small = path.split("/")[-1], any(s in path for s in ("U15G5", "rarp", "field"))
    inst = read_state(path)
    part = inst.replace(agents=Agents(inst.depot, inst.depot, uav_energy_j=0.4 * inst.uav.battery_j))
    for variant, ins in (("full", inst), ("partial", part)):
        if variant == "partial" and not small:
            continue
        for solver, budget in budgets.items():
            if solver == "exact" and not any(s in path for s in exact_on):
                continue
            if solver in ("ortools", "maini") and not (small or name.endswith("0000.yaml")):
                continue
            r = solve(ins, solver, seed=0, **budget)
            plan = [[s.start, list(s.visits), s.end, list(s.ugv_route)] for s in r.plan] if r.plan else None
            out[f"{name}|{variant}|{solver}"] = {"time": repr(r.objective_s), "plan": plan}
print(json.dumps(out))
'''

SPEED = r'''
import sys, time
from coroute import IterationLimit
from coroute.io import read_state
from coroute_solvers.toursplit import solve
suite, first, iterations = sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
insts = [read_state(f"{sys.argv[5]}/instances/paper/{suite}/{suite}-{k:04d}.yaml") for k in range(first)]
solve(insts[0], seed=0, stop=IterationLimit(20))  # compile (or load) the kernels first
started = time.process_time()
objectives = [solve(i, seed=0, stop=IterationLimit(iterations)).objective_s for i in insts]
print(time.process_time() - started, repr(objectives))
'''


def run_in(tree: Path, code: str, paths: Path, *args: str) -> str:
    """Run ``code`` (arguments: ``tree``, then ``args``) with ``tree``'s coroute and solvers first on the path.

    Returns its stdout.
    """
    env = {**os.environ, "PYTHONPATH": str(paths)}
    # cwd: python -c puts the working directory first on the path, ahead of PYTHONPATH.
    done = subprocess.run([sys.executable, "-c", code, str(tree), *args], env=env, cwd=paths, capture_output=True,
                          text=True, check=True, timeout=6 * 3600)
    return done.stdout


def path_folder(tree: Path, where: Path) -> Path:
    """A folder that puts ``tree``'s ``coroute`` and ``solvers`` (as ``coroute_solvers``) on the path."""
    where.mkdir(parents=True, exist_ok=True)
    for name, target in (("coroute", tree / "coroute"), ("coroute_solvers", tree / "solvers")):
        (where / name).symlink_to(target.resolve(), target_is_directory=True)
    return where


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("what", choices=("plans", "speed"))
    parser.add_argument("other", type=Path, help="the other checkout's source tree")
    parser.add_argument("--rounds", type=int, default=4, help="speed: rounds per checkout")
    parser.add_argument("--suite", default="U30G10", help="speed: the paper suite (default U30G10)")
    parser.add_argument("--first", type=int, default=5, help="speed: its first N instances (default 5)")
    parser.add_argument("--iterations", type=int, default=2000, help="speed: toursplit's IterationLimit (default 2000)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        trees = {"other": (args.other, path_folder(args.other, Path(tmp) / "other")),
                 "this": (HERE, path_folder(HERE, Path(tmp) / "this"))}
        if args.what == "plans":
            runs = {k: json.loads(run_in(tree, PLANS, p)) for k, (tree, p) in trees.items()}
            differ = [k for k in runs["other"] if runs["other"][k] != runs["this"].get(k)]
            for key in differ:
                a, b = runs["other"][key], runs["this"].get(key, {})
                same = a["plan"] == b.get("plan")
                print(f"{key}: {a['time']} -> {b.get('time')}" + ("" if same else " (plan differs)"))
            print(f"{len(runs['other'])} runs, {len(differ)} differ")
            return 0
        seconds: dict[str, list[float]] = {k: [] for k in trees}
        objectives = {}
        for r in range(args.rounds):
            for name in (list(trees) if r % 2 == 0 else list(trees)[::-1]):
                tree, paths = trees[name]
                out = run_in(tree, SPEED, paths, args.suite, str(args.first), str(args.iterations), str(HERE))
                cpu, objective = out.split(" ", 1)
                seconds[name].append(float(cpu))
                objectives[name] = objective.strip()
                print(f"round {r} {name}: {float(cpu):.3f} s CPU", flush=True)
        ratio = statistics.median(seconds["this"]) / statistics.median(seconds["other"])
        print(f"median CPU this/other: {ratio:.3f}; same objectives: {objectives['this'] == objectives['other']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
