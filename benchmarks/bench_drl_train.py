"""Training throughput of the DRL plugin: instances per second of REINFORCE steps, variants side by side.

Usage (timings: run it while no other benchmark runs)::

    nice -n 5 python benchmarks/bench_drl_train.py \\
        --ref bb978e3 --new HEAD --variants ref,float32,bfloat16,bfloat16+compile --size U15G5 --steps 6

A step is what ``Trainer.train_batch`` does in the steady state (after the first epoch): draw
a batch, one sampled rollout with gradient, one greedy rollout of the baseline policy, the
backward pass and an Adam step. Each variant runs in its own process (``--rounds`` times,
interleaved, so that a change of the machine's load hits every variant alike), warms up with
``--warmup`` steps (compiling, where it compiles), then times ``--steps`` steps; the table gives
the median over the rounds and the ratio to the first variant.

Variants: ``ref`` runs the code of ``--ref`` (a git commit: its ``coroute`` and ``solvers`` are
extracted to a temporary folder and imported instead of this checkout's); the others run this
checkout (or the commit ``--new``, extracted likewise) with the named accelerations
(``float32``: none; ``bfloat16``: the encoder under bfloat16 autocast; ``+compile``: the
decoder step compiled by ``torch.compile``).

Results: ``benchmarks/results/drl_train_<size>.csv`` (one row per round and variant) and
``drl_train_<size>.md``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from io import BytesIO
from pathlib import Path

# No project import at the top: a worker first puts the commit it measures on the path.
ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
FIELDS = ("size", "variant", "round", "batch_size", "threads", "steps", "instances_per_s", "instances_per_cpu_s",
          "warmup_s", "load_1min", "machine")


def worker(args: argparse.Namespace) -> dict:
    """Time ``args.steps`` training steps in this process; the result as a dict."""
    if args.tree:  # an extracted commit: its own coroute and coroute_solvers first on the path
        sys.path.insert(0, args.tree)
    import torch

    from coroute_solvers.drl.train import TrainConfig, Trainer

    torch.set_num_threads(args.threads)
    options = {}
    if args.variant != "ref":
        options = {"bfloat16": "bfloat16" in args.variant, "compile": "compile" in args.variant}
    trainer = Trainer.new(TrainConfig(size=args.size, batch_size=args.batch_size, seed=0, **options))
    trainer.epoch = 1  # the steady state: the baseline is the frozen policy's greedy rollout
    generator = torch.Generator().manual_seed(1)
    started = time.perf_counter()
    for _ in range(args.warmup):
        trainer.train_batch(trainer.source.batch(args.batch_size, generator))
    warmup = time.perf_counter() - started
    started, cpu_started = time.perf_counter(), time.process_time()
    for _ in range(args.steps):
        trainer.train_batch(trainer.source.batch(args.batch_size, generator))
    elapsed, cpu = time.perf_counter() - started, time.process_time() - cpu_started
    import coroute
    import coroute_solvers

    code = {str(Path(m.__file__).resolve().parent.parent) for m in (coroute, coroute_solvers)}
    instances = args.steps * args.batch_size
    return {"instances_per_s": instances / elapsed, "instances_per_cpu_s": instances / cpu, "warmup_s": warmup,
            "code": sorted(code)}


def extract(commit: str, folder: Path) -> Path:
    """The ``coroute`` and ``solvers`` folders of ``commit``, importable from ``folder``."""
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", commit, "coroute", "solvers"], check=True,
                             capture_output=True, timeout=120).stdout
    folder.mkdir(parents=True)
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        tar.extractall(folder, filter="data")
    (folder / "coroute_solvers").symlink_to(folder / "solvers")  # the installed name of solvers/
    return folder


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="U15G5", help="paper size to train on")
    parser.add_argument("--variants", default="ref,float32,bfloat16,bfloat16+compile",
                        help="comma-separated: ref, float32, bfloat16, and either with +compile")
    parser.add_argument("--ref", default="main", help="git commit of the 'ref' variant (default: main)")
    parser.add_argument("--new", default=None,
                        help="git commit of the other variants (default: this checkout as it is on disk)")
    parser.add_argument("--batch-size", type=int, default=256)
    parser.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    parser.add_argument("--steps", type=int, default=6, help="timed steps per round")
    parser.add_argument("--warmup", type=int, default=2, help="untimed steps first (compiling happens here)")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--out", default=None, help="results stem (default: benchmarks/results/drl_train_<size>)")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--variant", default="float32", help=argparse.SUPPRESS)
    parser.add_argument("--tree", default=None, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        print(json.dumps(worker(args)))
        return 0

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from _common import machine_tag, write_atomic, write_csv

    variants = args.variants.split(",")
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench_drl_train_") as tmp:
        tree = extract(args.ref, Path(tmp) / "ref") if "ref" in variants else None
        new_tree = extract(args.new, Path(tmp) / "new") if args.new else None
        for k in range(args.rounds):
            for variant in variants:
                command = [sys.executable, __file__, "--worker", "--variant", variant, "--size", args.size,
                           "--batch-size", str(args.batch_size), "--threads", str(args.threads),
                           "--steps", str(args.steps), "--warmup", str(args.warmup)]
                code = tree if variant == "ref" else new_tree
                if code is not None:
                    command += ["--tree", str(code)]
                done = subprocess.run(command, capture_output=True, text=True, timeout=3600)
                if done.returncode:
                    raise SystemExit(f"bench_drl_train: variant {variant} failed:\n{done.stderr[-2000:]}")
                result = json.loads(done.stdout.strip().splitlines()[-1])
                if code is not None and result["code"] != [str(code.resolve())]:
                    raise RuntimeError(f"variant {variant} imported {result['code']}, not the extracted commit")
                row = {"size": args.size, "variant": variant, "round": k, "batch_size": args.batch_size,
                       "threads": args.threads, "steps": args.steps,
                       "instances_per_s": f"{result['instances_per_s']:.1f}",
                       "instances_per_cpu_s": f"{result['instances_per_cpu_s']:.1f}",
                       "warmup_s": f"{result['warmup_s']:.1f}",
                       "load_1min": f"{os.getloadavg()[0]:.2f}", "machine": machine_tag()}
                rows.append(row)
                print(f"round {k} {variant}: {row['instances_per_s']} instances/s, {row['instances_per_cpu_s']} "
                      f"per CPU second (warm-up {row['warmup_s']} s, load {row['load_1min']})", file=sys.stderr,
                      flush=True)
    stem = Path(args.out) if args.out else RESULTS / f"drl_train_{args.size}"
    write_csv(stem.with_suffix(".csv"), rows, FIELDS)
    def median(variant: str, column: str) -> float:
        return statistics.median(float(r[column]) for r in rows if r["variant"] == variant)

    loads = [float(r["load_1min"]) for r in rows]
    lines = [
        f"# DRL training throughput, {args.size}",
        "",
        f"Written by `python benchmarks/bench_drl_train.py --size {args.size} --variants {args.variants} "
        f"--ref {args.ref}{f' --new {args.new}' if args.new else ''} --batch-size {args.batch_size} "
        f"--threads {args.threads} --steps {args.steps} "
        f"--rounds {args.rounds}` on {machine_tag()}; load average {min(loads):.1f}-{max(loads):.1f} while it ran "
        "(other jobs shared the cores: compare the ratios, measured in one run, not the absolute rates; the rate "
        "per CPU second, the process's own CPU time, depends least on how much of a core the others left it).",
        "",
        f"| variant | instances/s (median of {args.rounds}) | ratio | instances per CPU second (median) | ratio "
        "| warm-up s (median) |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    first = variants[0]
    for v in variants:
        wall, cpu = median(v, "instances_per_s"), median(v, "instances_per_cpu_s")
        lines.append(f"| {v} | {wall:.1f} | {wall / median(first, 'instances_per_s'):.2f} | {cpu:.1f} "
                     f"| {cpu / median(first, 'instances_per_cpu_s'):.2f} | {median(v, 'warmup_s'):.1f} |")
    lines.append(f"\nRatios are to `{first}`.")
    table = "\n".join(lines) + "\n"
    write_atomic(stem.with_suffix(".md"), table)
    print(table)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
