"""The batched environment: docs/model.md's transition rules on tensors, one immutable state per step.

The UAV's state is (current node, flight seconds so far in this sortie, the sortie's start
RNP, the time so far). An action is a node of the :class:`~coroute_solvers.drl.batch.Batch`:

- an **AOI**: fly to it (``fly += fly[cur, a]``), covering it;
- an uncovered **RNP target flown over** (action ``M + k``), offered only where landing at
  it does not fit the budget (with a hovering UAV the wait for the UGV can make the landing
  dearer than flying over it and on);
- an **RNP** ``r``: land there, closing the sortie that took off at ``s``. The UGV drives
  ``s -> r`` on the shortest road path, covering every RNP on it. The sortie lasts
  ``max(fly, drive)``, uses the energy of the core's rule (:func:`coroute.tables.sortie_energies`)
  and is followed by its recharge (:func:`coroute.tables.recharge_time`; the first one also
  refills a partial start's deficit); the next sortie takes off at ``r`` with a full battery.

When every target is covered the open sortie (if any) lands at the RNP that ends it
soonest (duration plus recharge), and the episode is over. The accumulated ``time`` is
then the evaluator's mission time of the decoded plan.

The feasibility mask (:func:`action_mask`), applied at every step:

- an AOI is allowed when it is uncovered and, after it, the UAV can still land at some
  RNP within the sortie's budget (waiting energy included: the UGV must get there too);
- in an open sortie (one visit or more), landing at ``r`` is allowed when it closes the
  sortie within budget;
- in an empty sortie (just landed), landing is "not needed now" unless it does something:
  it covers an uncovered RNP target on the UGV's road path; or, when no AOI can be served
  from here, it repositions the vehicles strictly closer (over full-battery empty hops) to
  an RNP from which some uncovered target can be served; or it recharges in place a
  partially charged start. This forbids landing twice in a row for nothing and makes
  every episode finish in a bounded number of steps.

An element with no allowed action left (possible only when some RNP target can be
covered solely by a UGV detour off the shortest path, which this action space lacks) is
ended as ``failed``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import torch

from .batch import Batch


@dataclass(frozen=True)
class State:
    """One step of a batch of episodes (every tensor has the batch as its first dimension).

    Attributes
    ----------
    current
        ``[B]`` node the UAV is at (an RNP right after a landing).
    start
        ``[B]`` RNP where the open sortie took off.
    fly
        ``[B]`` flight seconds of the open sortie so far.
    budget
        ``[B]`` usable joules of the open sortie (with the evaluator's tolerance).
    deficit
        ``[B]`` energy the next recharge refills on top of what the sortie used.
    covered
        ``[B, M]`` bool: nodes covered so far.
    empty
        ``[B]`` bool: the open sortie has no visit yet.
    time
        ``[B]`` mission seconds accumulated by the closed sorties.
    done, failed
        ``[B]`` bool.
    """

    current: torch.Tensor
    start: torch.Tensor
    fly: torch.Tensor
    budget: torch.Tensor
    deficit: torch.Tensor
    covered: torch.Tensor
    empty: torch.Tensor
    time: torch.Tensor
    done: torch.Tensor
    failed: torch.Tensor


def energy_left(batch: Batch, state: State) -> torch.Tensor:
    """``[B]`` float32 ``(budget - P fly) / (alpha E)``: the normalised energy left in the sortie."""
    return ((state.budget - batch.flight_energy(state.fly)) / batch.rule.limit_j).float()


def reset(batch: Batch) -> State:
    """The start of every episode: both vehicles at the start RNP, the UAV docked with its start energy.

    The start RNP is covered (and the targets served before the mission's state are not
    targets of the batch at all).
    """
    b, m = batch.size, batch.n_nodes
    rows = torch.arange(b, device=batch.fly.device)
    covered = torch.zeros(b, m, dtype=torch.bool, device=batch.fly.device)
    covered[rows, batch.start] = True
    zeros = torch.zeros(b, dtype=batch.fly.dtype, device=batch.fly.device)
    false = torch.zeros(b, dtype=torch.bool, device=batch.fly.device)
    state = State(current=batch.start.clone(), start=batch.start.clone(), fly=zeros,
                  budget=batch.rule.first_limit_j.clone(), deficit=batch.rule.first_deficit_j.clone(), covered=covered,
                  empty=~false, time=zeros.clone(), done=false, failed=false.clone())
    return replace(state, done=_all_covered(batch, state))


def _all_covered(batch: Batch, state: State) -> torch.Tensor:
    return ~(batch.target & ~state.covered).any(dim=1)


def _landing(batch: Batch, state: State):
    """Per RNP r: the open sortie's flight, drive and energy if it lands at r, and whether that fits."""
    rows = torch.arange(batch.size, device=batch.fly.device)
    n_rnp = batch.n_rnp
    fly = state.fly.unsqueeze(1) + batch.fly[rows, state.current, :n_rnp]
    drive = batch.drive[rows, state.start]
    energy = batch.energy(fly, drive)
    return fly, drive, energy, energy <= state.budget.unsqueeze(1)


def _closable_after(batch: Batch, state: State, drive: torch.Tensor, shortcut: bool) -> torch.Tensor:
    """``[B, M]`` bool: after flying on to node ``j``, some RNP still closes the sortie within budget.

    ``drive`` is ``[B, R]``, the UGV's road time from the sortie's start to each RNP. With
    ``shortcut`` (no row spends energy waiting) the sortie's energy depends on its flight
    alone and grows with it, and floating-point rounding keeps that order: some RNP closes it
    exactly when the nearest one does, one ``[B, M]`` test instead of ``[B, M, R]``.
    """
    rows = torch.arange(batch.size, device=batch.fly.device)
    to_node = state.fly.unsqueeze(1) + batch.fly[rows, state.current]  # [B, M]
    if shortcut:
        return batch.flight_energy(to_node + batch.nearest_rnp) <= state.budget.unsqueeze(1)
    via = to_node.unsqueeze(2) + batch.fly[:, :, : batch.n_rnp]  # [B, M, R]
    return (batch.energy(via, drive.unsqueeze(1)) <= state.budget.view(-1, 1, 1)).any(dim=2)


def action_mask(batch: Batch, state: State) -> torch.Tensor:
    """``[B, M + R]`` bool: the allowed actions (all False for finished episodes). A pure function.

    Actions ``j < R`` land at RNP ``j``; ``R <= j < M`` fly to AOI ``j``; ``M + k`` flies over
    RNP ``k`` without landing (an RNP target that no landing can cover).
    """
    rows = torch.arange(batch.size, device=batch.fly.device)
    n_rnp = batch.n_rnp
    _, drive, _, land_ok = _landing(batch, state)
    uncovered = batch.target & ~state.covered
    fly_ok = _closable_after(batch, state, drive, shortcut=batch.waits_free) & uncovered  # [B, M]
    # Landings from an empty sortie must do something.
    open_rnp_targets = uncovered[:, :n_rnp]
    covers_new = (batch.cover[rows, state.start] & open_rnp_targets.unsqueeze(1)).any(dim=2)
    useful = (batch.serve_node & uncovered.unsqueeze(1)).any(dim=2) | (
        batch.serve_rnp & open_rnp_targets.unsqueeze(1)).any(dim=2)
    inf = torch.full_like(batch.hop_dist, float("inf"))
    to_useful = torch.where(useful.unsqueeze(1), batch.hop_dist, inf).min(dim=2).values  # [B, R]
    here = to_useful[rows, state.start]
    is_start = torch.nn.functional.one_hot(state.start, n_rnp).bool()
    reposition = (~fly_ok.any(dim=1)).unsqueeze(1) & (to_useful < here.unsqueeze(1)) & ~is_start
    recharge = is_start & (state.budget < batch.rule.limit_j).unsqueeze(1)
    empty_ok = (land_ok & (covers_new | reposition) & ~is_start) | recharge
    land = torch.where(state.empty.unsqueeze(1), empty_ok, land_ok)
    # Flying over an RNP is offered only where landing there is not (else it would be a choice
    # between two ways of covering it, and landing covers more).
    over = fly_ok[:, :n_rnp] & ~land_ok
    mask = torch.cat([land, fly_ok[:, n_rnp:], over], dim=1)
    return mask & ~state.done.unsqueeze(1)


def _land(batch: Batch, state: State, where: torch.Tensor, rnp: torch.Tensor) -> State:
    """Close the open sortie at RNP ``rnp`` for the rows where ``where`` holds."""
    rows = torch.arange(batch.size, device=batch.fly.device)
    fly = state.fly + batch.fly[rows, state.current, rnp]
    drive = batch.drive[rows, state.start, rnp]
    energy = batch.energy(fly, drive)
    duration = torch.maximum(fly, drive) + batch.recharge(energy + state.deficit)
    path = batch.cover[rows, state.start, rnp] & where.unsqueeze(1)  # [B, R]
    covered = state.covered | torch.nn.functional.pad(path, (0, batch.n_nodes - batch.n_rnp))
    w = where
    return replace(
        state,
        current=torch.where(w, rnp, state.current),
        start=torch.where(w, rnp, state.start),
        fly=torch.where(w, torch.zeros_like(fly), state.fly),
        budget=torch.where(w, batch.rule.limit_j, state.budget),
        deficit=torch.where(w, torch.zeros_like(state.deficit), state.deficit),
        covered=covered,
        empty=state.empty | w,
        time=torch.where(w, state.time + duration, state.time),
    )


def best_landing(batch: Batch, state: State) -> torch.Tensor:
    """``[B]`` the RNP that closes the open sortie soonest (duration + recharge) within budget."""
    fly, drive, energy, ok = _landing(batch, state)
    cost = torch.maximum(fly, drive) + batch.recharge(energy + state.deficit.unsqueeze(1))
    return torch.where(ok, cost, torch.full_like(cost, float("inf"))).argmin(dim=1)


def step(batch: Batch, state: State, action: torch.Tensor) -> tuple[State, torch.Tensor]:
    """Apply ``action`` ``[B]`` (ignored for finished rows); returns the new state and the final landings.

    The second value is ``[B]``: the RNP where an open sortie was closed automatically because
    every target became covered, ``-1`` where none was.
    """
    rows = torch.arange(batch.size, device=batch.fly.device)
    n_rnp = batch.n_rnp
    live = ~state.done
    is_land = live & (action < n_rnp)
    is_visit = live & (action >= n_rnp)
    # Visits: an AOI, or an RNP flown over (action M + k).
    node = torch.where(action >= batch.n_nodes, action - batch.n_nodes, action)
    leg = batch.fly[rows, state.current, node]
    # Elementwise rather than indexed by is_visit: no data-dependent shapes (torch.compile traces it whole).
    visited = (torch.arange(batch.n_nodes, device=node.device) == node.unsqueeze(1)) & is_visit.unsqueeze(1)
    state = replace(
        state,
        fly=torch.where(is_visit, state.fly + leg, state.fly),
        current=torch.where(is_visit, node, state.current),
        empty=state.empty & ~is_visit,
        covered=state.covered | visited,
    )
    # Landings chosen by the policy.
    state = _land(batch, state, is_land, action.clamp(max=n_rnp - 1))
    # Finished: close an open sortie at its best RNP.
    finished = live & _all_covered(batch, state)
    closing = finished & ~state.empty
    final = best_landing(batch, state)
    state = _land(batch, state, closing, final)
    return replace(state, done=state.done | finished), torch.where(closing, final, torch.full_like(final, -1))


def fail_stuck(state: State, mask: torch.Tensor) -> State:
    """End, as failed, the live episodes that have no allowed action."""
    stuck = ~state.done & ~mask.any(dim=1)
    return replace(state, done=state.done | stuck, failed=state.failed | stuck)
