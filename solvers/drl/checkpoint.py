"""Inference checkpoints: small files of a trained policy, to ship and load.

An inference checkpoint (``format: coroute-drl/1``) holds the model configuration, the
weights in float16 (half the size; the policy runs in float32 after loading) and a record
of how it was trained. :func:`load_policy` also reads the policy out of a training checkpoint
(``format: coroute-drl-train/1``, written and resumed by :mod:`~coroute_solvers.drl.train`,
which this module does not import: serialising a policy needs no training code).
"""

from __future__ import annotations

import dataclasses
import io
import os
import platform
from importlib import resources
from pathlib import Path

import torch

from coroute.io.atomic import atomic_write_bytes

from .model import AttentionModel, ModelConfig

FORMAT = "coroute-drl/1"
#: The format tag of a training checkpoint (see :meth:`coroute_solvers.drl.train.Trainer.save`).
TRAINING_FORMAT = "coroute-drl-train/1"
#: Where the shipped checkpoints live (inside the package).
PACKAGE_CHECKPOINTS = "checkpoints"


def save(state: dict, path) -> None:
    """``torch.save`` of ``state`` to ``path``, atomically (a reader sees the old file or the new)."""
    buffer = io.BytesIO()
    torch.save(state, buffer)
    atomic_write_bytes(path, buffer.getvalue())


def export(trainer, path, note: dict | None = None) -> None:
    """Write ``trainer``'s policy (a :class:`~coroute_solvers.drl.train.Trainer`) as a small inference checkpoint."""
    config = trainer.config
    record = {"machine": f"{platform.machine()} {os.cpu_count()} cpu, {platform.system()}", "torch": torch.__version__,
              "train_wall_s": sum(r.get("epoch_wall_s", 0.0) for r in trainer.history),
              "instances": trainer.epoch * config.epoch_size}
    state = {
        "format": FORMAT,
        "model": trainer.policy.config.to_dict(),
        "state": {k: v.detach().cpu().half() for k, v in trainer.policy.state_dict().items()},
        "trained": {"family": config.family, "size": config.size, "epochs": trainer.epoch,
                    "config": dataclasses.asdict(config), "history": trainer.history, **record, **(note or {})},
    }
    save(state, path)


def shipped(name: str) -> Path:
    """Path of a checkpoint shipped with the package (``"paper-U15G5"`` -> ``checkpoints/paper-U15G5.pt``)."""
    return Path(str(resources.files(__package__).joinpath(PACKAGE_CHECKPOINTS, f"{name}.pt")))


def available() -> list[str]:
    """Names of the shipped checkpoints."""
    folder = Path(str(resources.files(__package__).joinpath(PACKAGE_CHECKPOINTS)))
    return sorted(p.stem for p in folder.glob("*.pt")) if folder.is_dir() else []


def load_policy(path, device="cpu") -> tuple[AttentionModel, dict]:
    """The policy (float32, eval mode) of an inference or training checkpoint, and its training record."""
    state = torch.load(path, map_location="cpu", weights_only=False)
    if state.get("format") == FORMAT:
        model = AttentionModel(ModelConfig(**state["model"]))
        model.load_state_dict({k: v.float() for k, v in state["state"].items()})
        info = state["trained"]
    elif state.get("format") == TRAINING_FORMAT:
        model = AttentionModel(ModelConfig(**state["config"]["model"]))
        model.load_state_dict(state["policy"])
        info = {"family": state["config"]["family"], "size": state["config"]["size"], "epochs": state["epoch"],
                "history": state["history"]}
    else:
        raise ValueError(f"{path}: not a coroute DRL checkpoint")
    return model.to(device).eval(), info
