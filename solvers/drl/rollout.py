"""Running a policy through the environment, and decoding its actions into a coroute plan."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import torch

from coroute import Instance, Plan

from . import env
from .batch import Batch
from .model import AttentionModel, Encoded

#: Cost (seconds) added to a failed episode's time, so that training steers away from it.
FAILURE_PENALTY_S = 1e5

#: A policy without a network: given the batch, state and mask, the ``[B, M]`` log-probabilities.
Policy = Callable[[Batch, env.State, torch.Tensor], torch.Tensor]


@dataclass
class Rollout:
    """The result of one episode per batch row.

    Attributes
    ----------
    time
        ``[B]`` float64 mission seconds the environment accumulated.
    cost
        ``[B]`` the training cost: ``time``, plus :data:`FAILURE_PENALTY_S` where failed.
    log_prob
        ``[B]`` sum of the log-probabilities of the policy's choices (with grad when asked).
    failed
        ``[B]`` bool: the episode did not finish (no allowed action, or cut by the deadline).
    nodes
        ``[B, T]`` int64: the visited node sequence, policy choices and automatic final
        landings in order, ``-1`` as padding.
    cut
        The deadline stopped the episodes before all of them finished.
    """

    time: torch.Tensor
    cost: torch.Tensor
    log_prob: torch.Tensor
    failed: torch.Tensor
    nodes: torch.Tensor
    cut: bool = False


def max_steps(batch: Batch) -> int:
    """An upper bound on an episode's steps: each target costs at most one visit, one landing and R repositionings."""
    return int(batch.target.sum(dim=1).max()) * (batch.n_rnp + 2) + 2


def run(batch: Batch, policy: Policy, *, greedy: bool, generator: torch.Generator | None = None,
        first: torch.Tensor | None = None, deadline: Callable[[], bool] | None = None) -> Rollout:
    """One episode per row of ``batch`` under ``policy`` (argmax when ``greedy``, else sampled).

    Parameters
    ----------
    batch, policy
        The instances and the policy.
    greedy
        Take the most likely action (else sample with ``generator``).
    first
        ``[B]`` the first action of each episode, imposed (it must be allowed); the policy
        chooses from the second step on (multiple starts, as in POMO).
    deadline
        Asked before every step; once it returns True the episodes that have not finished
        are ended as failed and the result is marked ``cut``.
    """
    state = env.reset(batch)
    log_prob = torch.zeros(batch.size, device=batch.fly.device)
    sequence = []
    cut = False
    for k in range(max_steps(batch)):
        mask = env.action_mask(batch, state)
        state = env.fail_stuck(state, mask)
        if bool(state.done.all()):
            break
        if deadline is not None and deadline():
            cut = True
            break
        # Finished rows may pick anything (the environment ignores them): keeps every row a distribution.
        logp = policy(batch, state, mask | state.done.unsqueeze(1))
        if k == 0 and first is not None:
            if not bool((mask.gather(1, first.unsqueeze(1)).squeeze(1) | state.done).all()):
                raise ValueError("run: an imposed first action is not allowed")
            action = first
        elif greedy:
            action = logp.argmax(dim=1)
        else:
            action = torch.multinomial(logp.exp(), 1, generator=generator).squeeze(1)
        live = ~state.done
        chosen = logp.gather(1, action.unsqueeze(1)).squeeze(1)
        log_prob = log_prob + torch.where(live, chosen, torch.zeros_like(chosen))
        state, final = env.step(batch, state, action)
        sequence += [torch.where(live, action, torch.full_like(action, -1)), final]
    state = env.fail_stuck(state, torch.zeros(batch.size, 1, dtype=torch.bool, device=batch.fly.device))
    nodes = torch.stack(sequence, dim=1) if sequence else torch.zeros(batch.size, 0, dtype=torch.int64)
    cost = torch.where(state.failed, state.time + FAILURE_PENALTY_S, state.time)
    return Rollout(state.time, cost, log_prob, state.failed, nodes, cut)


def model_policy(model: AttentionModel, encoded: Encoded) -> Policy:
    """The network as a :data:`Policy`, on embeddings computed once."""

    def policy(batch: Batch, state: env.State, mask: torch.Tensor) -> torch.Tensor:
        return model.log_probs(encoded, state.current, env.energy_left(batch, state), mask, state.start)

    return policy


def random_policy(generator: torch.Generator | None = None) -> Policy:
    """Uniform over the allowed actions (for smoke tests; sample with ``greedy=False``)."""

    def policy(batch: Batch, state: env.State, mask: torch.Tensor) -> torch.Tensor:
        scores = torch.rand(mask.shape, generator=generator, device=mask.device)
        return scores.masked_fill(~mask, float("-inf")).log_softmax(dim=1)

    return policy


def rollout(model: AttentionModel, batch: Batch, *, greedy: bool, generator: torch.Generator | None = None) -> Rollout:
    """Encode ``batch`` and run the model on it."""
    encoded = model.encode(batch.features, batch.n_rnp)
    return run(batch, model_policy(model, encoded), greedy=greedy, generator=generator)


def decode(instance: Instance, nodes) -> Plan:
    """The plan that a row of :attr:`Rollout.nodes` describes, on ``instance``.

    Action ``j`` lands at ``instance.rnp_indices[j]`` for ``j < R``, visits an AOI for
    ``R <= j < M`` and flies over RNP ``j - M`` after.
    """
    order = list(instance.rnp_indices) + list(instance.aoi_indices)
    n_rnp = len(instance.rnp_indices)
    order += order[:n_rnp]  # actions M + k fly over RNP k
    start, visits, sorties = instance.start_index, [], []
    for j in (int(x) for x in nodes):
        if j < 0:
            continue
        if j < n_rnp:
            sorties.append((start, tuple(visits), order[j]))
            start, visits = order[j], []
        else:
            visits.append(order[j])
    return Plan.from_indices(instance, sorties)
