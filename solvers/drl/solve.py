"""The ``drl-greedy``, ``drl-sample`` and ``drl-aug`` solvers: a trained policy decoding plans.

``drl-greedy`` takes the policy's most likely action at every step (one rollout);
``drl-sample`` draws ``samples`` rollouts (default 1024; the paper's widest setting is
10240) and keeps the best; ``drl-aug`` (not in the paper) decodes greedily from every pair of
a symmetry of the map and an imposed first action (:mod:`~coroute_solvers.drl.augment`).
All three stop at a time limit in ``stop``: the clock is read before every decoding step, and
the result is then the best plan finished so far, with status ``timeout``.

The policy comes from a checkpoint: a path, or the name of one shipped in
``solvers/drl/checkpoints`` (``"paper-U15G5"``); by default the shipped one of the instance's
size, else the shipped one closest in size (the paper's generalisation setting: a U15G5 or
U30G10 policy on larger instances).

Every plan is scored by :func:`coroute.evaluate` through :meth:`SolveResult.of`. Where no
rollout finishes (an RNP target coverable only by a UGV detour, outside the policy's action
space, or a time limit too short for one rollout) the shared fallback plan
(:func:`coroute_solvers.common.fallback_plan`) is returned instead, and ``info["fallback"]``
(a :class:`~coroute_solvers.common.Fallback`) says so.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from functools import lru_cache, partial
from pathlib import Path

import torch

from coroute import Instance, SolveResult
from coroute.solver import (
    Progress,
    SolverParameterError,
    StoppingCriterion,
    TracePoint,
    check_number,
    check_parameters,
    time_limit_of,
)
from coroute_solvers.common import Fallback, fallback_plan

from . import checkpoint as checkpoints
from .augment import SYMMETRIES, first_actions, symmetric
from .batch import Batch, from_instances
from .model import AttentionModel
from .rollout import Rollout, decode, model_policy, run

DEFAULT_SAMPLES = 1024
#: Rollouts decoded together when sampling (memory grows with it).
SAMPLE_CHUNK = 1024
#: Under a time limit, the first chunk of samples; later ones are sized to the time left.
FIRST_TIMED_CHUNK = 32


def _size_of(name: str) -> tuple[int, int] | None:
    from coroute.generate import parse_size

    try:
        return parse_size(name.split("-", 1)[1])
    except (IndexError, ValueError):
        return None


def default_checkpoint(instance: Instance) -> str:
    """The shipped checkpoint for ``instance``: its own size if shipped, else the closest in size.

    Raises
    ------
    FileNotFoundError
        When no checkpoint is shipped.
    """
    names = checkpoints.available()
    if not names:
        raise FileNotFoundError("no DRL checkpoint is shipped in solvers/drl/checkpoints; "
                                "train one with `coroute train`")
    n_aoi, n_rnp = len(instance.aoi_indices), len(instance.rnp_indices)
    family = instance.mission.family or "paper"

    def distance(name):
        size = _size_of(name)
        if size is None:
            return (2, math.inf, name)
        return (0 if name.startswith(family + "-") else 1, abs(size[0] - n_aoi) + abs(size[1] - n_rnp), name)

    return min(names, key=distance)


@lru_cache(maxsize=8)
def _load(path: str, device: str) -> tuple[AttentionModel, dict]:
    return checkpoints.load_policy(path, device)


def load(checkpoint: str | Path | None, instance: Instance, device: str = "cpu") -> tuple[AttentionModel, dict, str]:
    """The policy named by ``checkpoint`` (path or shipped name; ``None``: :func:`default_checkpoint`)."""
    name = str(checkpoint) if checkpoint is not None else default_checkpoint(instance)
    path = Path(name)
    if not path.suffix and not path.exists():
        path = checkpoints.shipped(name)
    if not path.exists():
        known = ", ".join(checkpoints.available()) or "none"
        raise FileNotFoundError(f"DRL checkpoint {name!r} not found (shipped: {known})")
    model, info = _load(str(path), device)
    return model, info, name


@dataclass
class _Search:
    """The best rollout of one solve so far, the stopping criterion and the deadline.

    ``rollouts`` and ``since_improvement`` count episodes: an ``IterationLimit`` in ``stop``
    is a number of rollouts, checked between chunks.
    """

    stop: StoppingCriterion | None
    best: float = math.inf
    nodes: torch.Tensor | None = None
    trace: list = field(default_factory=list)
    rollouts: int = 0
    since_improvement: int = 0
    cut: bool = False

    def __post_init__(self):
        self.started = time.perf_counter()
        self.limit = time_limit_of(self.stop)

    @property
    def elapsed_s(self) -> float:
        return time.perf_counter() - self.started

    def past_deadline(self) -> bool:
        """Whether the time limit has passed (read by :func:`~coroute_solvers.drl.rollout.run` every step)."""
        return self.limit is not None and self.elapsed_s >= self.limit

    def offer(self, result: Rollout) -> None:
        """Keep the best finished episode of ``result``."""
        cost = torch.where(result.failed, torch.full_like(result.time, math.inf), result.time)
        row = int(cost.argmin())
        if float(cost[row]) < self.best:
            self.best, self.nodes = float(cost[row]), result.nodes[row]
            self.trace.append(TracePoint(self.elapsed_s, self.rollouts + row + 1, self.best))
            self.since_improvement = len(cost) - row - 1
        else:
            self.since_improvement += len(cost)
        self.rollouts += len(cost)
        self.cut |= result.cut

    def done(self) -> bool:
        """Cut by the deadline, or stopped by ``stop`` (asked between chunks)."""
        return self.cut or self.past_deadline() or (
            self.stop is not None and self.stop(Progress(self.rollouts, self.elapsed_s, self.since_improvement)))

    def chunk(self, left: int) -> int:
        """How many rollouts to decode next: fixed chunks, or under a time limit what fits the time left."""
        if self.limit is None:
            return min(SAMPLE_CHUNK, left)
        if not self.rollouts:
            return min(FIRST_TIMED_CHUNK, left)
        per_rollout = self.elapsed_s / self.rollouts  # an overestimate: larger chunks share more overhead
        fits = int((self.limit - self.elapsed_s) / per_rollout)
        return max(1, min(SAMPLE_CHUNK, left, fits))


def _greedy(search: _Search, model: AttentionModel, batch: Batch) -> dict:
    encoded = model.encode(batch.features, batch.n_rnp)
    search.offer(run(batch, model_policy(model, encoded), greedy=True, deadline=search.past_deadline))
    return {}


def _sample(search: _Search, model: AttentionModel, batch: Batch, samples: int, seed: int, device: str) -> dict:
    encoded = model.encode(batch.features, batch.n_rnp)
    generator = torch.Generator(device=device).manual_seed(seed)
    while search.rollouts < samples and not search.done():
        count = search.chunk(samples - search.rollouts)
        search.offer(run(batch.repeat(count), model_policy(model, encoded.repeat(count)), greedy=False,
                         generator=generator, deadline=search.past_deadline))
    return {"samples": search.rollouts}


def _augmented(search: _Search, model: AttentionModel, batch: Batch, symmetries: int) -> dict:
    starts = first_actions(batch)
    if not len(starts):  # nothing to do (every target served already): the one empty episode
        return _greedy(search, model, batch) | {"symmetries": 0, "starts": 0, "rollouts": search.rollouts}
    done = 0
    for k in range(symmetries):
        if search.done():
            break
        view = symmetric(batch, k)
        encoded = model.encode(view.features, view.n_rnp).repeat(len(starts))
        search.offer(run(view.repeat(len(starts)), model_policy(model, encoded), greedy=True, first=starts,
                         deadline=search.past_deadline))
        done += 1
    return {"symmetries": done, "starts": len(starts), "rollouts": search.rollouts}


def _options(solver: str, params: dict, **defaults) -> dict:
    """``params`` checked against what ``solver`` takes (``checkpoint``, ``device`` and ``defaults``'s keys).

    Raises
    ------
    SolverParameterError
        For an unknown parameter, a checkpoint that is not a name or path, a device torch does
        not know.
    """
    accepted = ("checkpoint", "device", *defaults)
    check_parameters(solver, params, accepted)
    options = {"checkpoint": None, "device": "cpu", **defaults, **params}
    if options["checkpoint"] is not None and not isinstance(options["checkpoint"], str | os.PathLike):
        raise SolverParameterError(solver, "checkpoint", f"must be a path or a shipped name (got "
                                   f"{options['checkpoint']!r})", checkpoints.available())
    try:
        options["device"] = str(torch.device(options["device"]))
    except (RuntimeError, TypeError):
        raise SolverParameterError(solver, "device", f"is not a torch device (got {options['device']!r})") from None
    return options


def _solve(instance: Instance, decoder, *, seed: int, stop: StoppingCriterion | None, checkpoint, device: str,
           solver: str) -> SolveResult:
    """Run ``decoder(search, model, batch) -> info`` on ``instance``; the best plan it found, or a fallback."""
    search = _Search(stop)
    model, trained, name = load(checkpoint, instance, device)
    info = {"checkpoint": name, "trained_on": f"{trained.get('family')}-{trained.get('size')}"}
    with torch.no_grad():
        info.update(decoder(search, model, from_instances([instance], device)))
    if search.nodes is None:  # no rollout finished: the policy's action space lacks a plan, or the clock ran out
        plan, used = fallback_plan(instance, seed=seed)
        reason = "the time limit came before any rollout finished" if search.cut else (
            "no rollout finished (a target the policy's actions cannot cover)")
        info["fallback"] = Fallback("decoding", reason, used)
    else:
        plan = decode(instance, search.nodes.tolist())
    return SolveResult.of(instance, plan, solver=solver, runtime_s=search.elapsed_s, seed=seed,
                          timed_out=search.cut or search.past_deadline(), trace=search.trace, info=info)


def solve_greedy(instance: Instance, *, seed: int = 0, stop: StoppingCriterion | None = None, **params) -> SolveResult:
    """``drl-greedy``: one greedy rollout of the policy.

    Parameters
    ----------
    instance
        The mission.
    seed
        Unused by the greedy decoding (kept for the solver protocol).
    stop
        A time limit inside it cuts the rollout (a fallback plan is then returned, with status
        ``timeout``).
    **params
        ``checkpoint`` (a checkpoint path or shipped name; default :func:`default_checkpoint`)
        and ``device`` (torch device, default ``"cpu"``); anything else is a
        :class:`~coroute.solver.SolverParameterError`.
    """
    options = _options("drl-greedy", params)
    return _solve(instance, _greedy, seed=seed, stop=stop, solver="drl-greedy", **options)


def solve_sample(instance: Instance, *, seed: int = 0, stop: StoppingCriterion | None = None, **params) -> SolveResult:
    """``drl-sample``: the best of ``samples`` sampled rollouts (same seed, same plan).

    Parameters
    ----------
    instance
        The mission.
    seed
        Seed of the sampling.
    stop
        A time limit inside it stops sampling (mid-chunk if need be: the rollouts not finished
        by then are dropped) and, since the chunks are then sized to the time left, makes the
        plan depend on the machine's speed; other criteria are asked between chunks, counting
        rollouts.
    **params
        ``samples`` (number of rollouts, default 1024; the paper's widest setting: 10240),
        ``checkpoint`` (a checkpoint path or shipped name; default :func:`default_checkpoint`)
        and ``device`` (torch device, default ``"cpu"``).
    """
    options = _options("drl-sample", params, samples=DEFAULT_SAMPLES)
    samples = check_number("drl-sample", "samples", options.pop("samples"), minimum=1, integer=True)
    return _solve(instance, partial(_sample, samples=samples, seed=seed, device=options["device"]), seed=seed,
                  stop=stop, solver="drl-sample", **options)


def solve_aug(instance: Instance, *, seed: int = 0, stop: StoppingCriterion | None = None, **params) -> SolveResult:
    """``drl-aug``: greedy rollouts from every (symmetry of the map, first action) pair; the best plan.

    Deterministic (no sampling). ``symmetries`` x (allowed first actions) rollouts, e.g. 8 x 20
    on a U15G5 instance.

    Parameters
    ----------
    instance
        The mission.
    seed
        Unused (kept for the solver protocol).
    stop
        A time limit inside it stops the decoding (the rollouts not finished by then are
        dropped; the symmetries are tried in order, the identity first).
    **params
        ``symmetries`` (how many of the 8 symmetries to use, default 8; 1: multiple starts
        only), ``checkpoint`` (a checkpoint path or shipped name; default
        :func:`default_checkpoint`) and ``device`` (torch device, default ``"cpu"``).
    """
    options = _options("drl-aug", params, symmetries=len(SYMMETRIES))
    symmetries = check_number("drl-aug", "symmetries", options.pop("symmetries"), minimum=1,
                              maximum=len(SYMMETRIES), integer=True)
    return _solve(instance, partial(_augmented, symmetries=symmetries), seed=seed, stop=stop, solver="drl-aug",
                  **options)
