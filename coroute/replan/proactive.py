"""The proactive replanner: RARP's decisions on durations predicted from the disturbance it learns.

The paper's future work: "predictive models of disturbances ... to enable proactive replanning,
early sortie termination". ``proactive`` (registered under ``coroute.replanners``) does three
things RARP does not:

- it **learns the disturbance** from every telemetry sample (:mod:`coroute.replan.estimate`:
  ground speed along the track and wind by recursive least squares, their spread, the UGV's
  pace);
- at every trigger in flight it runs Algorithm 1 (:func:`coroute.replan.rarp.rarp`) on the
  **predicted** durations, with a **margin** of ``z`` standard deviations of the predicted rest
  of the sortie taken off the budget, so that it trims or moves the rendezvous at the first
  sign of trouble, before the margin is gone; its new plans carry the predicted end times, so
  that later triggers fire on deviations from the prediction;
- at every rendezvous it **re-plans the rest** with a solver (the default one unless told) on
  the mission as the estimate sees it: the UAV at its estimated round-trip ground speed, the
  budget less the margin of a full sortie.

A target it has trimmed once, or that no sortie can serve within ``alpha E`` at the learned
speed, is served afterwards without the margin and under the relaxed budget (Algorithm 1's
phase 3), so that no target is trimmed forever. ``docs/replan.md`` gives the numbers.
"""

from __future__ import annotations

import dataclasses

from ..actions import MOVE, TAKEOFF, ActionPlan, plan_actions
from ..live import Airborne, Docked, LiveState, Telemetry
from ..model import InstanceError
from ..replanner import Replan, Trigger
from ..solver import default_solver, solve
from ..tables import Tables, recharge_time, sortie_energy
from .estimate import DisturbanceEstimate
from .rarp import RELAXED_ALPHA, answer, rarp, straight_to_safety
from .sortie import live_sortie


class Proactive:
    """The ``proactive`` replanner (see the module docstring).

    Parameters
    ----------
    alpha, relaxed_alpha
        The budgets of Algorithm 1's phases 1-2 and 3 (default: the instance's and 0.95).
    z
        The margin, in standard deviations of the predicted rest of the sortie.
    solver
        The solver that re-plans at each rendezvous (default: the default solver).
    resolve
        Re-plan the rest at each rendezvous (``False``: only trim and move in flight).
    seed
        The solver's seed.
    window_s, forgetting
        The estimator's speed windows and forgetting factor (:class:`DisturbanceEstimate`).
    """

    name = "proactive"

    def __init__(self, alpha: float | None = None, relaxed_alpha: float = RELAXED_ALPHA, z: float = 2.0,
                 plan_z: float = 0.0, solver: str | None = None, resolve: bool = True, seed: int = 0,
                 window_s: float = 3.0, forgetting: float = 0.98, prior_ratio_sd: float = 0.15,
                 prior_wind_sd: float = 0.1):
        for label, value in (("alpha", alpha), ("relaxed_alpha", relaxed_alpha)):
            if value is not None and not 0 < float(value) <= 1:
                raise ValueError(f"{label} must be in (0, 1] (got {value!r})")
        for label, value in (("z", z), ("plan_z", plan_z)):
            if not value >= 0:
                raise ValueError(f"{label} must be >= 0 (got {value!r})")
        self.alpha, self.relaxed_alpha, self.z, self.plan_z = alpha, float(relaxed_alpha), float(z), float(plan_z)
        self.solver, self.resolve, self.seed = solver, bool(resolve), int(seed)
        self._estimate_params = {"window_s": window_s, "forgetting": forgetting, "prior_ratio_sd": prior_ratio_sd,
                                 "prior_wind_sd": prior_wind_sd}
        DisturbanceEstimate(1.0, 1.0, **self._estimate_params)  # check the estimator's parameters now
        self.estimate: DisturbanceEstimate | None = None
        self._unseen: list[Telemetry] = []
        self._retried: set[str] = set()
        self._where: dict[int, tuple[str, float, float]] = {}  # UAV action ins_id -> (kind, x, y)
        self._done: tuple[int, float] | None = None  # the UAV's last completion seen: (ins_id, time)

    # ------------------------------------------------------------------ telemetry
    def observe(self, sample: Telemetry) -> None:
        """Learn from one sample (kept until the first call says which mission it belongs to)."""
        if self.estimate is None:
            self._unseen.append(sample)
            return
        self.estimate.observe(sample)
        if sample.vehicle == "uav":
            self._time_legs(sample)

    def _time_legs(self, sample: Telemetry) -> None:
        """A UAV sample that shows a move completed times the leg to it (when both ends are known)."""
        if self._done is not None and sample.completed <= self._done[0]:
            return
        last, self._done = self._done, (sample.completed, sample.time_s)
        if last is None or not sample.airborne:
            return
        end, start = self._where.get(sample.completed), self._where.get(last[0])
        if end is None or start is None or end[0] != MOVE or start[0] not in (MOVE, TAKEOFF):
            return
        if sample.completed - last[0] > 2:  # not consecutive flights (a replan in between)
            return
        timing = self.estimate.timing()
        self.estimate.learn_leg(sample.time_s - last[1], timing.speed_s(start[1], start[2], end[1], end[2]))

    def _remember(self, *plans: ActionPlan) -> None:
        for plan in plans:
            if plan.agent == "uav":
                for a in plan.actions:
                    self._where[a.ins_id] = (a.kind, a.x, a.y)

    def _estimate_of(self, state: LiveState) -> DisturbanceEstimate:
        if self.estimate is None:
            self.estimate = DisturbanceEstimate.of(state.instance, **self._estimate_params)
            for sample in self._unseen:
                self.estimate.observe(sample)
            self._unseen.clear()
        return self.estimate

    # ------------------------------------------------------------------ replanning
    def replan(self, state: LiveState, uav: ActionPlan, ugv: ActionPlan, trigger: Trigger) -> Replan:
        """In flight: Algorithm 1 on predicted durations with a margin; docked at a rendezvous: re-plan the rest."""
        estimate = self._estimate_of(state)
        self._remember(uav)
        if isinstance(state.uav, Airborne):
            out = self._in_flight(state, uav, ugv, estimate)
        elif (isinstance(state.uav, Docked) and self.resolve and trigger.kind in ("landed", "inserted")
                and state.pending):
            out = self._re_plan(state, uav, ugv, estimate)
        else:
            out = Replan(uav, ugv, changed=False)
        self._remember(out.uav)
        return out

    def _in_flight(self, state: LiveState, uav: ActionPlan, ugv: ActionPlan, estimate) -> Replan:
        instance = state.instance
        live = live_sortie(instance, state.uav, state.ugv, uav, ugv, state.clock_s)
        timing = estimate.timing()
        alpha = instance.uav.safety_factor if self.alpha is None else float(self.alpha)
        # A target trimmed once (or out of reach within the budget at the learned speed) is
        # served under the relaxed budget, without the margin: it is not trimmed forever.
        retried = bool(self._retried & set(live.visits))
        budget_alpha = self.relaxed_alpha if retried else alpha
        margin_s = 0.0
        if not retried:
            path = [(live.x, live.y)] + [live.position_of(v) for v in (*live.visits, live.rendezvous)]
            margin_s = self.z * estimate.path_spread_s(path)
        # Keep or roll back within the margin; failing that, within the budget itself (the
        # margin is a preference). Where even that fails the budget is broken whatever is done:
        # fly straight to where the UAV lands with the most energy left, if that stays within
        # the relaxed budget; else land where it is.
        cut = margin_s * instance.uav.power_w / instance.uav.battery_j  # the margin as a share of E
        decision = None
        for a in dict.fromkeys((budget_alpha - cut, budget_alpha)):
            decision = rarp(live, alpha=max(a, 1e-9), relaxed_alpha=max(a, 1e-9), timing=timing)
            if decision.phase <= 2:
                break
        else:
            decision = straight_to_safety(live, alpha=self.relaxed_alpha, timing=timing) or \
                rarp(live, alpha=budget_alpha, relaxed_alpha=budget_alpha, timing=timing)
        self._retried |= set(decision.trimmed)
        info = {"margin_s": margin_s, "speed_ratio": estimate.speed_ratio, "wind_mps": list(estimate.wind),
                "windows": estimate.windows}
        return answer(live, decision, state, uav, ugv, timing=timing, info=info)

    def _re_plan(self, state: LiveState, uav: ActionPlan, ugv: ActionPlan, estimate) -> Replan:
        """Re-solve the pending targets from this rendezvous, on the mission as the estimate sees it."""
        instance, node = state.instance, state.uav.node
        battery = instance.uav.battery_j
        # The recharge that started at touchdown ends with a full battery: the plan starts then.
        start = state.clock_s + float(recharge_time(Tables.of(instance).rule, battery - state.uav.energy_j))
        speed = _with_overhead(estimate.planning_speed_mps(), estimate.overhead_s, state)
        alpha = instance.uav.safety_factor if self.alpha is None else float(self.alpha)
        full_sortie_s = alpha * battery / instance.uav.power_w
        cut = self.plan_z * estimate.spread_s(full_sortie_s) * instance.uav.power_w / battery
        base = state.replace(uav=Docked(node, battery), clock_s=start).planning_instance()
        planning = None
        for a in dict.fromkeys((alpha - cut, alpha, max(alpha, self.relaxed_alpha))):
            uav_model = dataclasses.replace(instance.uav, speed_mps=speed, safety_factor=max(a, 1e-9))
            try:
                planning = base.replace(uav=uav_model)
                break
            except InstanceError:  # a target out of reach within this budget: try the next
                continue
        if planning is None:
            return Replan(uav, ugv, changed=False, info={"resolve": "no plan reaches every target"})
        if planning.uav.safety_factor > alpha:
            self._retried |= _out_of_reach(planning, alpha)
        name = self.solver or default_solver()
        result = solve(planning, name, seed=self.seed, stop=None)
        if not result.feasible:
            return Replan(uav, ugv, changed=False, info={"resolve": f"{name}: {result.status.value}"})
        first = max(state.next_ins_id, uav.last_ins_id + 1, ugv.last_ins_id + 1)
        plans = plan_actions(planning, result.plan, start_time_s=start, first_ins_id=first,
                             version=max(uav.version, ugv.version) + 1)
        return Replan(plans.uav, plans.ugv, changed=True, info={
            "resolve": name, "objective_s": result.objective_s, "sorties": len(result.plan),
            "planning_speed_mps": speed, "planning_alpha": planning.uav.safety_factor,
            "speed_ratio": estimate.speed_ratio, "wind_mps": list(estimate.wind)})


def _with_overhead(speed_mps: float, overhead_s: float, state: LiveState) -> float:
    """The speed that flies a typical leg of the pending targets in its time plus the arrival overhead.

    A typical leg: the mean distance from each pending target to its nearest other target or RNP.
    """
    instance = state.instance
    if overhead_s <= 0:
        return speed_mps
    pending = [instance.index[t] for t in state.pending]
    ends = sorted(set(pending) | set(instance.rnp_indices))
    legs = [min(instance.fly_m[t, e] for e in ends if e != t) for t in pending if len(ends) > 1]
    if not legs:
        return speed_mps
    leg = sum(legs) / len(legs)
    return leg / (leg / speed_mps + overhead_s)


def _out_of_reach(instance, alpha: float) -> set[str]:
    """Pending targets that no sortie serving them alone keeps within ``alpha E`` on ``instance``."""
    tb = Tables.of(instance)
    limit = alpha * instance.uav.battery_j
    rnps = instance.rnp_indices
    far = set()
    for t in instance.target_indices:
        best = min(float(sortie_energy(tb.rule, tb.fly_s[a][t] + tb.fly_s[t][b], tb.drive_s[a][b]))
                   for a in rnps for b in rnps)
        if best > limit:
            far.add(instance.nodes[t].id)
    return far
