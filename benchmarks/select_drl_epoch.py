"""Choose the epoch of a DRL training run to ship, on instances no reported table uses.

Usage::

    python benchmarks/select_drl_epoch.py --run runs/U15G5-ft --epochs 41:89:4 --size U15G5

A run's validation cost (``log.jsonl``) is its greedy rollout; the paper's headline decoder
samples (DRL(1024), DRL(10240)), and the two can disagree: as training goes on the policy
sharpens, greedy decoding gains and the best of many samples may lose. This scores each
listed epoch's training checkpoint (``<run>/epoch-<k>.pt``) by both decoders on ``--instances``
fresh paper-family instances, seeds from ``--seed-base`` on (far from the committed suites'
seeds 0..99, so that the choice does not look at the instances the tables report), and prints
the mean mission times (the evaluator's) per epoch; ``--out`` also writes them as CSV.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from statistics import mean

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import write_csv  # noqa: E402


def epochs_of(spec: str) -> list[int]:
    """``"41:89:4"`` -> 41, 45, ..., 89 (the end included); ``"10,20"`` -> 10, 20."""
    if ":" in spec:
        start, stop, step = (int(x) for x in spec.split(":"))
        return list(range(start, stop + 1, step))
    return [int(x) for x in spec.split(",")]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, required=True, help="a training run's folder (epoch-<k>.pt files)")
    parser.add_argument("--epochs", required=True, help="start:stop:step (stop included) or a comma list")
    parser.add_argument("--size", default="U15G5")
    parser.add_argument("--instances", type=int, default=100)
    parser.add_argument("--samples", type=int, default=1024)
    parser.add_argument("--seed-base", type=int, default=1_000_000)
    parser.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    parser.add_argument("--out", type=Path, default=None, help="a CSV of the per-epoch means")
    args = parser.parse_args(argv)

    import torch

    from coroute.generate import paper
    from coroute_solvers.drl import solve_greedy, solve_sample

    torch.set_num_threads(args.threads)
    instances = [paper(args.size, seed=args.seed_base + k) for k in range(args.instances)]
    rows = []
    print(f"| epoch | greedy (min) | DRL({args.samples}) (min) |\n|---:|---:|---:|")
    for epoch in epochs_of(args.epochs):
        path = args.run / f"epoch-{epoch}.pt"
        if not path.exists():
            print(f"| {epoch} | (no {path.name}) | |")
            continue
        greedy = mean(solve_greedy(i, checkpoint=str(path)).objective_s for i in instances) / 60
        sampled = mean(solve_sample(i, samples=args.samples, seed=0, checkpoint=str(path)).objective_s
                       for i in instances) / 60
        rows.append({"epoch": epoch, "greedy_min": f"{greedy:.3f}", f"sample{args.samples}_min": f"{sampled:.3f}"})
        print(f"| {epoch} | {greedy:.2f} | {sampled:.2f} |", flush=True)
    if args.out is not None and rows:
        write_csv(args.out, rows, list(rows[0]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
