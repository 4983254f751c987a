"""Test-time augmentation: the 8 symmetries of the plane and multiple starts (as in POMO).

A mission's cost does not change when the map is rotated or mirrored: flight and road
times are distances. The policy, though, reads coordinates, so each of the 8 symmetries
of the square (4 rotations, each optionally mirrored) shows it a different input and can
lead it to a different plan. Multiple starts impose each allowed first action in turn and
let the policy choose from the second step on. ``drl-aug`` decodes greedily from every
(symmetry, start) pair and keeps the best plan.
"""

from __future__ import annotations

from dataclasses import replace

import torch

from . import env
from .batch import Batch

#: The 8 symmetries as (swap x and y, negate x, negate y); the identity first.
SYMMETRIES = ((False, False, False), (False, True, False), (False, False, True), (False, True, True),
              (True, False, False), (True, True, False), (True, False, True), (True, True, True))


def symmetric(batch: Batch, k: int) -> Batch:
    """``batch`` with its map transformed by symmetry ``k`` of :data:`SYMMETRIES` (0: unchanged).

    Only the policy's input changes: coordinates are mapped, then measured again from the
    new lower-left corner (as :mod:`~coroute_solvers.drl.batch` measures them).
    """
    swap, negate_x, negate_y = SYMMETRIES[k]
    xy = batch.features[..., :2]
    if swap:
        xy = xy.flip(-1)
    xy = xy * torch.tensor([-1.0 if negate_x else 1.0, -1.0 if negate_y else 1.0], device=xy.device)
    xy = xy - xy.min(dim=1, keepdim=True).values
    return replace(batch, features=torch.cat([xy, batch.features[..., 2:]], dim=-1))


def first_actions(batch: Batch) -> torch.Tensor:
    """The allowed first actions of a batch of one instance, ascending (``[A]`` int64)."""
    if batch.size != 1:
        raise ValueError(f"first_actions needs a batch of one instance (got {batch.size})")
    return env.action_mask(batch, env.reset(batch))[0].nonzero().squeeze(1)
