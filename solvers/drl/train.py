"""Training: REINFORCE with a greedy-rollout baseline (Kool et al.), and the ``coroute train`` command.

- The gradient is ``mean((cost - baseline) * log p(actions))`` over a batch of instances
  drawn on the fly from a family (:class:`InstanceSource`); the cost is the environment's
  mission time in seconds.
- Baseline: during the first epoch an exponential moving average of the batch mean cost
  (``beta`` = 0.8, the warm-up; skipped by a run that starts from a trained policy); afterwards
  the greedy rollout of a frozen copy of the policy. At each epoch's end the policy's greedy
  costs on a held-out set are compared with the frozen copy's by a one-sided paired t-test;
  the copy is replaced only when the policy is better at ``alpha`` = 0.05 (and the held-out
  set is then drawn anew).
- Adam (lr 1e-4), the rate multiplied by 0.995 after every epoch, gradients clipped to a
  norm of 1.
- Every epoch: the mean greedy cost on a fixed validation set is logged (JSON lines), and
  a training checkpoint written (``last.pt`` and ``epoch-<k>.pt``, :meth:`Trainer.save`), from
  which ``--resume`` goes on exactly where it stopped.

With the same seed, the same configuration and one CPU thread, a run repeats exactly.
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import torch
from scipy import stats

from .batch import Batch, from_instances, paper_batch
from .checkpoint import TRAINING_FORMAT, export, load_policy, save
from .model import AttentionModel, ModelConfig
from .rollout import rollout


# ---------------------------------------------------------------------------- instances
@dataclass(frozen=True)
class InstanceSource:
    """Where training instances come from: a family of :mod:`coroute.generate` and a size.

    The ``paper`` family is drawn straight in torch (:func:`~coroute_solvers.drl.batch.paper_batch`);
    the others are generated as coroute instances with seeds drawn from the generator and
    converted (:func:`~coroute_solvers.drl.batch.from_instances`). A batch must be of one size, so
    ``uniform`` needs ``size``.
    """

    family: str = "paper"
    size: str | None = "U15G5"

    def batch(self, count: int, generator: torch.Generator, device="cpu") -> Batch:
        if self.family == "paper":
            return paper_batch(self.size or "U15G5", count, generator, device)
        from coroute.generate import RARP_SCENARIOS, generate

        seeds = torch.randint(0, 2**31 - 1, (count,), generator=generator).tolist()
        if self.family == "rarp":
            instances = [generate("rarp", seed=RARP_SCENARIOS[s % len(RARP_SCENARIOS)])[0] for s in seeds]
        else:
            instances = [generate(self.family, size=self.size, seed=s)[0] for s in seeds]
        return from_instances(instances, device)


# ---------------------------------------------------------------------------- configuration
@dataclass
class TrainConfig:
    """Everything a training run depends on (saved in its checkpoints)."""

    family: str = "paper"
    size: str | None = "U15G5"
    epochs: int = 10
    epoch_size: int = 10_240
    batch_size: int = 256
    val_size: int = 512
    heldout_size: int = 1024
    lr: float = 1e-4
    lr_decay: float = 0.995
    max_grad_norm: float = 1.0
    #: The first epoch's baseline is a moving average of the batch cost (for a policy that starts
    #: untrained); off, the greedy rollout of the starting policy is the baseline from the first
    #: step (for a run that starts from a trained policy: ``--init``).
    warmup: bool = True
    warmup_beta: float = 0.8
    alpha: float = 0.05
    seed: int = 0
    device: str = "cpu"
    threads: int = 1
    #: How the policy runs (see ``AttentionModel.accelerate``): the same function up to rounding.
    bfloat16: bool = False
    compile: bool = False
    model: dict = field(default_factory=lambda: ModelConfig().to_dict())


@dataclass
class Trainer:
    """A training run's mutable state: policy, baseline, optimiser and the random streams."""

    config: TrainConfig
    policy: AttentionModel
    baseline: AttentionModel
    optimizer: torch.optim.Optimizer
    scheduler: torch.optim.lr_scheduler.LRScheduler
    generator: torch.Generator
    heldout_generator: torch.Generator
    sampler: torch.Generator
    epoch: int = 0
    ema: float | None = None
    heldout: Batch | None = None
    heldout_cost: torch.Tensor | None = None
    history: list[dict] = field(default_factory=list)

    @property
    def source(self) -> InstanceSource:
        return InstanceSource(self.config.family, self.config.size)

    @classmethod
    def new(cls, config: TrainConfig) -> Trainer:
        torch.manual_seed(config.seed)
        policy = AttentionModel(ModelConfig(**config.model)).to(config.device)
        policy.accelerate(compile=config.compile, bfloat16=config.bfloat16)
        optimizer = torch.optim.Adam(policy.parameters(), lr=config.lr)
        scheduler = torch.optim.lr_scheduler.LambdaLR(optimizer, lambda epoch: config.lr_decay**epoch)
        # Instances are drawn on the CPU (same batches on every device); actions on the device.
        return cls(config, policy, copy.deepcopy(policy), optimizer, scheduler,
                   torch.Generator().manual_seed(config.seed), torch.Generator().manual_seed(config.seed + 2),
                   torch.Generator(device=config.device).manual_seed(config.seed + 3))

    # ------------------------------------------------------------------ checkpoints
    def save(self, path) -> None:
        """Write the whole state to ``path`` (atomically), from which :meth:`load` goes on exactly.

        Configuration, policy and baseline weights, optimiser and learning-rate schedule, the
        random streams, the epoch, the warm-up average, the held-out set of the baseline test
        with its costs, and the log so far.
        """
        heldout = None if self.heldout is None else self.heldout.to_fields()
        save({"format": TRAINING_FORMAT, "config": asdict(self.config),
              "policy": self.policy.state_dict(), "baseline": self.baseline.state_dict(),
              "optimizer": self.optimizer.state_dict(), "scheduler": self.scheduler.state_dict(),
              "generator": self.generator.get_state(), "heldout_generator": self.heldout_generator.get_state(),
              "sampler": self.sampler.get_state(), "epoch": self.epoch, "ema": self.ema, "heldout": heldout,
              "heldout_cost": self.heldout_cost, "history": self.history}, path)

    @classmethod
    def load(cls, path, device=None) -> Trainer:
        """The trainer saved at ``path`` by :meth:`save` (on ``device``, default: as saved)."""
        state = torch.load(path, map_location="cpu", weights_only=False)
        if not isinstance(state, dict) or state.get("format") != TRAINING_FORMAT:
            raise ValueError(f"{path}: not a coroute DRL training checkpoint")
        config = TrainConfig(**state["config"])
        if device is not None:
            config.device = device
        trainer = cls.new(config)
        trainer.policy.load_state_dict(state["policy"])
        trainer.baseline.load_state_dict(state["baseline"])
        trainer.optimizer.load_state_dict(state["optimizer"])
        trainer.scheduler.load_state_dict(state["scheduler"])
        trainer.generator.set_state(state["generator"])
        trainer.heldout_generator.set_state(state["heldout_generator"])
        if "sampler" in state:  # checkpoints written before the sampler had its own stream used the data stream
            trainer.sampler.set_state(state["sampler"])
        else:
            trainer.sampler = trainer.generator
        trainer.epoch = state["epoch"]
        trainer.ema = state["ema"]
        if state["heldout"] is not None:
            trainer.heldout = Batch.from_fields(state["heldout"]).to(config.device)
            trainer.heldout_cost = state["heldout_cost"].to(config.device)
        trainer.history = list(state["history"])
        return trainer

    def validation_set(self) -> Batch:
        """The fixed validation instances (seed + 1), the same for every epoch and every resume."""
        return self.source.batch(self.config.val_size, torch.Generator().manual_seed(self.config.seed + 1),
                                 self.config.device)

    # ------------------------------------------------------------------ the steps
    def _baseline_cost(self, batch: Batch, cost: torch.Tensor) -> torch.Tensor:
        if self.epoch == 0 and self.config.warmup:  # exponential moving average of the batch mean
            mean = float(cost.mean())
            beta = self.config.warmup_beta
            self.ema = mean if self.ema is None else beta * self.ema + (1 - beta) * mean
            return torch.full_like(cost, self.ema)
        with torch.no_grad():
            return rollout(self.baseline, batch, greedy=True).cost

    def train_batch(self, batch: Batch) -> float:
        """One REINFORCE step; returns the batch's mean cost (seconds)."""
        self.policy.train()
        result = rollout(self.policy, batch, greedy=False, generator=self.sampler)
        advantage = (result.cost - self._baseline_cost(batch, result.cost)).float()
        loss = (advantage * result.log_prob).mean()
        self.optimizer.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(self.policy.parameters(), self.config.max_grad_norm)
        self.optimizer.step()
        return float(result.cost.mean())

    def greedy_cost(self, model: AttentionModel, batch: Batch) -> torch.Tensor:
        model.eval()
        with torch.no_grad():
            return torch.cat([rollout(model, batch.select(slice(i, i + self.config.batch_size)), greedy=True).cost
                              for i in range(0, batch.size, self.config.batch_size)])

    def update_baseline(self) -> dict:
        """The end-of-epoch t-test; replaces the baseline when the policy is significantly better."""
        if self.heldout is None:
            self.heldout = self.source.batch(self.config.heldout_size, self.heldout_generator, self.config.device)
            self.heldout_cost = self.greedy_cost(self.baseline, self.heldout)
        candidate = self.greedy_cost(self.policy, self.heldout)
        diff = float((candidate - self.heldout_cost).mean())
        p_value = 1.0
        if diff < 0:
            t = stats.ttest_rel(candidate.cpu().numpy(), self.heldout_cost.cpu().numpy())
            p_value = float(t.pvalue) / 2  # one-sided
        replaced = diff < 0 and p_value < self.config.alpha
        if replaced:
            self.baseline.load_state_dict(self.policy.state_dict())
            self.heldout = None
        return {"baseline_replaced": replaced, "heldout_diff_s": diff, "p_value": p_value}

    def run_epoch(self, validation: Batch, progress=None) -> dict:
        started = time.perf_counter()
        n_batches = math.ceil(self.config.epoch_size / self.config.batch_size)
        costs = []
        for k in range(n_batches):
            count = min(self.config.batch_size, self.config.epoch_size - k * self.config.batch_size)
            batch = self.source.batch(count, self.generator, self.config.device)
            costs.append(self.train_batch(batch))
            if progress is not None:
                progress(k + 1, n_batches, costs[-1])
        train_s = time.perf_counter() - started
        record = {"epoch": self.epoch, "train_cost_min": sum(costs) / len(costs) / 60,
                  "lr": self.optimizer.param_groups[0]["lr"]}
        record.update(self.update_baseline())
        record["val_cost_min"] = float(self.greedy_cost(self.policy, validation).mean()) / 60
        record["instances_per_s"] = self.config.epoch_size / train_s
        record["epoch_wall_s"] = time.perf_counter() - started
        self.scheduler.step()
        self.epoch += 1
        self.history.append(record)
        return record


# ---------------------------------------------------------------------------- the command
def add_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of ``coroute train``."""
    d = TrainConfig()
    parser.add_argument("--family", default=d.family, help="instance family to train on (default: paper)")
    parser.add_argument("--size", default=d.size, help="instance size U<n>G<m> (default: U15G5)")
    parser.add_argument("--epochs", type=int, default=d.epochs, help="total epochs (a resumed run stops there too)")
    parser.add_argument("--epoch-size", type=int, default=d.epoch_size, help="instances per epoch")
    parser.add_argument("--batch-size", type=int, default=d.batch_size)
    parser.add_argument("--val-size", type=int, default=d.val_size, help="fixed validation instances")
    parser.add_argument("--heldout-size", type=int, default=d.heldout_size, help="instances of the baseline's t-test")
    parser.add_argument("--lr", type=float, default=None,
                        help=f"Adam learning rate (default {d.lr}; with --resume: change the run's rate from here on)")
    parser.add_argument("--lr-decay", type=float, default=d.lr_decay, help="learning-rate factor per epoch")
    parser.add_argument("--seed", type=int, default=d.seed)
    parser.add_argument("--device", default=None, help="torch device (default: cpu)")
    parser.add_argument("--threads", type=int, default=d.threads, help="CPU threads for torch (default: 1)")
    parser.add_argument("--bfloat16", action=argparse.BooleanOptionalAction, default=None,
                        help="run the encoder's matrix products in bfloat16 (fast on CPUs with AMX; default: off, "
                             "with --resume: as the run was)")
    parser.add_argument("--compile", action=argparse.BooleanOptionalAction, default=None,
                        help="compile the decoder step (torch.compile; default: off, with --resume: as the run was)")
    parser.add_argument("--embed-dim", type=int, default=ModelConfig.embed_dim)
    parser.add_argument("--layers", type=int, default=ModelConfig.n_layers)
    parser.add_argument("--heads", type=int, default=ModelConfig.n_heads)
    parser.add_argument("--ff-dim", type=int, default=ModelConfig.ff_dim)
    parser.add_argument("--start-context", action="store_true",
                        help="also feed the sortie's start RNP (the UGV's position) to the decoder (not in the paper)")
    parser.add_argument("--out", default="runs/drl", help="directory for checkpoints and the log (default: runs/drl)")
    parser.add_argument("--resume", default=None, help="a training checkpoint (.pt) to go on from")
    parser.add_argument("--init", default=None,
                        help="start a new run from the policy of this checkpoint (e.g. a smaller size's); "
                             "its greedy rollout is the baseline from the first step (no warm-up)")
    parser.add_argument("--warmup", action=argparse.BooleanOptionalAction, default=None,
                        help="first epoch's baseline: a moving average of the cost (default: on, off with --init)")
    parser.add_argument("--export", default=None,
                        help="also write the final policy as a small inference checkpoint here")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser


def _progress_bar(enabled: bool, epoch: int, total: int):
    if not enabled:
        return None, lambda: None
    try:
        from tqdm import tqdm
    except ImportError:  # a plain line per batch instead
        def report(done, n, cost):
            print(f"\repoch {epoch + 1}/{total} batch {done}/{n} cost {cost / 60:.1f} min", end="", file=sys.stderr)
        return report, lambda: print(file=sys.stderr)
    bar = tqdm(desc=f"epoch {epoch + 1}/{total}", unit="batch", file=sys.stderr, leave=False)

    def report(done, n, cost):
        bar.total = n
        bar.update(1)
        bar.set_postfix(cost_min=f"{cost / 60:.1f}")
    return report, bar.close


def run(args: argparse.Namespace) -> int:
    """Train from parsed arguments; returns the exit status."""
    d = TrainConfig()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.resume:
        trainer = Trainer.load(args.resume, device=args.device)
        trainer.config.epochs = args.epochs
        if args.lr is not None and args.lr != trainer.config.lr:
            trainer.config.lr = args.lr
            trainer.scheduler.base_lrs = [args.lr]
            for group in trainer.optimizer.param_groups:
                group["lr"] = args.lr * trainer.config.lr_decay**trainer.epoch
    else:
        device = args.device or "cpu"
        if device.startswith("cuda") and not torch.cuda.is_available():
            print("coroute train: --device cuda, but CUDA is not available", file=sys.stderr)
            return 2
        config = TrainConfig(
            family=args.family, size=args.size, epochs=args.epochs, epoch_size=args.epoch_size,
            batch_size=args.batch_size, val_size=args.val_size, heldout_size=args.heldout_size,
            lr=d.lr if args.lr is None else args.lr,
            lr_decay=args.lr_decay, seed=args.seed, device=device, threads=args.threads,
            warmup=not args.init if args.warmup is None else args.warmup,
            model=ModelConfig(args.embed_dim, args.layers, args.heads, args.ff_dim,
                              start_context=args.start_context).to_dict(),
        )
        trainer = Trainer.new(config)
        if args.init:
            initial, _ = load_policy(args.init, device)
            # Non-strict: a policy without the optional start context keeps its zero projection.
            trainer.policy.load_state_dict(initial.state_dict(), strict=not config.model["start_context"])
            trainer.baseline.load_state_dict(trainer.policy.state_dict())
    for option in ("bfloat16", "compile"):
        if getattr(args, option) is not None:
            setattr(trainer.config, option, getattr(args, option))
    for model in (trainer.policy, trainer.baseline):
        model.accelerate(compile=trainer.config.compile, bfloat16=trainer.config.bfloat16)
    torch.set_num_threads(trainer.config.threads)
    validation = trainer.validation_set()
    log = out / "log.jsonl"
    while trainer.epoch < trainer.config.epochs:
        report, close = _progress_bar(not args.no_progress, trainer.epoch, trainer.config.epochs)
        record = trainer.run_epoch(validation, report)
        close()
        with log.open("a", encoding="utf-8") as f:
            f.write(json.dumps(record) + "\n")
        trainer.save(out / "last.pt")
        trainer.save(out / f"epoch-{trainer.epoch}.pt")
        print(f"epoch {record['epoch'] + 1}: val {record['val_cost_min']:.2f} min, "
              f"{record['instances_per_s']:.0f} instances/s, baseline "
              f"{'replaced' if record['baseline_replaced'] else 'kept'} (p={record['p_value']:.3g})", file=sys.stderr)
    if args.export:
        export(trainer, args.export)
    return 0


def register_cli(subparsers) -> argparse.ArgumentParser:
    """Add ``train`` to a CLI's ``argparse`` subparsers; the handler is ``args.func(args) -> int``."""
    parser = subparsers.add_parser("train", help="train the DRL policy (REINFORCE, greedy-rollout baseline)")
    add_arguments(parser)
    parser.set_defaults(func=run)
    return parser


def main(argv=None) -> int:
    """``python -m coroute_solvers.drl.train [options]``: the same as ``coroute train``."""
    parser = add_arguments(argparse.ArgumentParser(prog="coroute train", description=__doc__.splitlines()[0]))
    return run(parser.parse_args(argv))


__all__ = ["InstanceSource", "TrainConfig", "Trainer", "add_arguments", "main", "register_cli", "run"]

if __name__ == "__main__":
    raise SystemExit(main())
