"""The DRL plugin: environment vs evaluator, random-policy smoke, training, checkpoints, solvers."""

from __future__ import annotations

import math
import subprocess
import sys
import time

import pytest

torch = pytest.importorskip("torch")

from hypothesis import HealthCheck, given, settings  # noqa: E402
from strategies import instances, live_instances, random_instance  # noqa: E402

from coroute import InstanceError, evaluate  # noqa: E402
from coroute.generate import field, paper, rarp, uniform  # noqa: E402
from coroute_solvers.drl import env, solve_greedy, solve_sample  # noqa: E402
from coroute_solvers.drl.batch import from_instances, paper_batch, to_instances  # noqa: E402
from coroute_solvers.drl.checkpoint import export, load_policy  # noqa: E402
from coroute_solvers.drl.model import AttentionModel, ModelConfig  # noqa: E402
from coroute_solvers.drl.rollout import decode, random_policy, rollout, run  # noqa: E402
from coroute_solvers.drl.train import TrainConfig, Trainer  # noqa: E402

torch.set_num_threads(1)
TINY = ModelConfig(embed_dim=16, n_layers=1, n_heads=2, ff_dim=32).to_dict()


def _variants():
    """random_instance draws with every model feature: hover, rate/fixed recharge, targets on/off, partial start."""
    kinds = [dict(hover=True), dict(rate_w=math.inf, fixed_s=15.0), dict(rnp_targets=False, start_energy=0.5),
             dict(hover=True, alpha=0.9, start_energy=0.3), dict(explicit_lengths=True, n_road=3, n_rnp=4)]
    out = []
    for kw in kinds:
        found = 0
        for seed in range(40):
            try:
                out.append(random_instance(seed, **kw))
            except InstanceError:
                continue
            found += 1
            if found == 3:
                break
    return out


FAMILIES = {
    "paper": [paper("U15G5", s) for s in range(2)] + [paper("U30G10", 0)],
    "field": [field(s) for s in range(2)],
    "rarp": [rarp(s) for s in range(3)],
    "uniform": [uniform(seed=1), uniform(seed=2, road="grid", rnp_targets=False)],
    "random": _variants(),
}


def _agree(instance, samples=6, seed=0):
    """Random rollouts on ``instance``: every one finishes, and its time is the evaluator's."""
    g = torch.Generator().manual_seed(seed)
    batch = from_instances([instance] * samples)
    result = run(batch, random_policy(g), greedy=False, generator=g)
    assert not result.failed.any(), instance.name
    for row in range(samples):
        evaluation = evaluate(instance, decode(instance, result.nodes[row].tolist()))
        assert evaluation.feasible, (instance.name, evaluation.violations)
        assert float(result.time[row]) == pytest.approx(evaluation.mission_time_s, rel=1e-6, abs=1e-9)
    return result


# ---------------------------------------------------------------------------- environment
@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_environment_time_equals_evaluator_on_every_family(family):
    for instance in FAMILIES[family]:
        _agree(instance)


def test_variants_cover_every_rule():
    insts = FAMILIES["random"]
    assert any(i.uav.wait_power_w > 0 for i in insts)
    assert any(math.isinf(i.recharge.rate_w) for i in insts) and any(math.isfinite(i.recharge.rate_w) for i in insts)
    assert any(i.rnp_targets for i in insts) and any(not i.rnp_targets for i in insts)
    assert any(i.initial_deficit_j > 0 for i in insts)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances())
def test_environment_time_equals_evaluator_property(instance):
    _agree(instance, samples=3)


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_random_policy_completes_every_family(family):
    g = torch.Generator().manual_seed(1)
    for instance in FAMILIES[family]:
        batch = from_instances([instance] * 4)
        state = env.reset(batch)
        for _ in range(200):
            mask = env.action_mask(batch, state)
            state = env.fail_stuck(state, mask)
            if state.done.all():
                break
            logp = random_policy(g)(batch, state, mask | state.done.unsqueeze(1))
            state, _ = env.step(batch, state, torch.multinomial(logp.exp(), 1, generator=g).squeeze(1))
        assert state.done.all() and not state.failed.any()
        assert not (batch.target & ~state.covered).any()
        assert (state.fly == 0).all()  # every sortie closed


def test_hand_checked_sortie_time():
    """One AOI between two RNPs on a straight road: fly R0 -> A0 -> R1 while the UGV drives R0 -> R1."""
    from coroute import UAV, UGV, Instance, Node, Recharge, Road

    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 100, 0), Node("A0", "aoi", 50, 50))
    uav = UAV(speed_mps=10, battery_j=10_000, power_w=100, wait_power_w=0)
    inst = Instance(nodes, (Road("R0", "R1"),), "R0", uav, UGV(1.0), Recharge(fixed_s=5, rate_w=50), rnp_targets=True)
    batch = from_instances([inst])
    state = env.reset(batch)
    # Actions: land R0, land R1, AOI A0, fly over R0, fly over R1. Landing back at R0 with no
    # visit does nothing; landing at R1 covers it; flying over R1 is offered only if landing is not.
    assert env.action_mask(batch, state).tolist() == [[False, True, True, False, False]]
    state, final = env.step(batch, state, torch.tensor([2]))
    assert not state.done.any() and final.tolist() == [-1]  # R1 is still to be covered
    assert env.action_mask(batch, state).tolist() == [[True, True, False, False, False]]
    state, final = env.step(batch, state, torch.tensor([1]))
    assert state.done.all() and final.tolist() == [-1]
    fly = 2 * math.hypot(50, 50) / 10
    drive = 100 / 1.0  # the UAV waits, landed, for the slow UGV: no energy
    assert float(state.time[0]) == pytest.approx(drive + 5 + 100 * fly / 50)
    assert float(state.time[0]) == pytest.approx(evaluate(inst, decode(inst, [2, 1])).mission_time_s)


def test_mask_forbids_unreachable_aoi():
    from coroute import UAV, UGV, Instance, Node, Recharge, Road

    # A1 is reachable (round trip 2 x 40 m = 8 s of 10 s); A2 needs 2 x 60 m: too far for one battery.
    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 10, 0), Node("A1", "aoi", 0, 40), Node("A2", "aoi", 0, -45))
    uav = UAV(speed_mps=10, battery_j=1_000, power_w=100)
    inst = Instance(nodes, (Road("R0", "R1"),), "R0", uav, UGV(5.0), Recharge(fixed_s=1), rnp_targets=False)
    batch = from_instances([inst])
    mask = env.action_mask(batch, env.reset(batch))
    assert mask[0, 2] and mask[0, 3]  # both fit from R0 alone
    state, _ = env.step(batch, env.reset(batch), torch.tensor([2]))  # fly to A1 (40 m: 4 s used)
    mask = env.action_mask(batch, state)
    assert not mask[0, 3]  # A1 -> A2 -> R is 85 m + > 45 m: beyond the 10 s budget
    assert mask[0, 0] and mask[0, 1]  # landing is possible at both RNPs


def test_paper_batch_matches_its_coroute_instances():
    g = torch.Generator().manual_seed(3)
    batch = paper_batch("U15G5", 6, g)
    insts = to_instances(batch)
    again = from_instances(insts)
    for name in ("fly", "drive", "features", "hop_dist"):
        assert torch.allclose(getattr(batch, name), getattr(again, name), rtol=1e-12), name
    for name in ("cover", "target", "start", "serve_node", "serve_rnp", "hop_ok"):
        assert torch.equal(getattr(batch, name), getattr(again, name)), name
    assert all(len(i.aoi_indices) == 15 and len(i.rnp_indices) == 5 for i in insts)


def test_paper_batch_distribution_matches_generator():
    """Mean AOI position and mean depot-to-AOI distance agree with coroute.generate.paper."""
    import numpy as np

    batch = paper_batch("U15G5", 400, torch.Generator().manual_seed(0))
    ours = batch.fly[:, 5:, :5].min(dim=2).values.mean().item()
    ref = np.mean([(paper("U15G5", s).fly_m[np.ix_(paper("U15G5", s).aoi_indices, paper("U15G5", s).rnp_indices)]
                    .min(axis=1) / paper("U15G5", s).uav.speed_mps).mean() for s in range(60)])
    assert ours == pytest.approx(ref, rel=0.08)


def test_batch_rejects_mixed_sizes():
    with pytest.raises(ValueError, match="one size"):
        from_instances([paper("U15G5", 0), paper("U30G10", 0)])


# ---------------------------------------------------------------------------- model and training
def test_model_logits_respect_mask_and_clip():
    model = AttentionModel(ModelConfig(**TINY))
    batch = paper_batch("U15G5", 4, torch.Generator().manual_seed(0))
    state = env.reset(batch)
    mask = env.action_mask(batch, state)
    with torch.no_grad():
        logp = model.log_probs(model.encode(batch.features, batch.n_rnp), state.current,
                               env.energy_left(batch, state), mask)
    assert torch.isneginf(logp[~mask]).all() and torch.isfinite(logp[mask]).all()
    assert torch.allclose(logp.exp().sum(1), torch.ones(4))
    # Logits clipped to [-10, 10]: two allowed actions' log-probabilities differ by at most 20.
    assert all(float(logp[r][mask[r]].max() - logp[r][mask[r]].min()) <= 20 + 1e-5 for r in range(4))


def test_start_context_starts_as_the_policy_it_extends():
    base = AttentionModel(ModelConfig(**TINY))
    extended = AttentionModel(ModelConfig(**{**TINY, "start_context": True}))
    extended.load_state_dict(base.state_dict(), strict=False)
    batch = paper_batch("U15G5", 6, torch.Generator().manual_seed(4))
    with torch.no_grad():
        a = rollout(base, batch, greedy=True)
        b = rollout(extended, batch, greedy=True)
    assert torch.equal(a.nodes, b.nodes) and torch.allclose(a.log_prob, b.log_prob)


def _config(**changes):
    base = dict(family="paper", size="U5G3", epochs=1, epoch_size=64, batch_size=32, val_size=32, heldout_size=32,
                lr=1e-3, seed=0, model=TINY)
    base.update(changes)
    return TrainConfig(**base)


def test_short_training_lowers_validation_cost():
    trainer = Trainer.new(_config(epochs=6, epoch_size=96))
    validation = trainer.validation_set()
    before = float(trainer.greedy_cost(trainer.policy, validation).mean())
    for _ in range(6):
        record = trainer.run_epoch(validation)
    assert record["val_cost_min"] * 60 < before
    assert trainer.history[0]["baseline_replaced"] in (True, False)


def test_checkpoint_resume_repeats_the_run(tmp_path):
    straight = Trainer.new(_config(epochs=2))
    validation = straight.validation_set()
    straight.run_epoch(validation)
    straight.save(tmp_path / "one.pt")
    straight.run_epoch(validation)

    resumed = Trainer.load(tmp_path / "one.pt")
    assert resumed.epoch == 1
    resumed.run_epoch(resumed.validation_set())
    for (k, a), b in zip(straight.policy.state_dict().items(), resumed.policy.state_dict().values(), strict=True):
        assert torch.equal(a, b), k
    timeless = lambda history: [{k: v for k, v in r.items() if k not in ("instances_per_s", "epoch_wall_s")}  # noqa: E731
                                for r in history]
    assert timeless(straight.history) == timeless(resumed.history)


# ---------------------------------------------------------------------------- solvers
@pytest.fixture(scope="module")
def tiny_checkpoint(tmp_path_factory):
    trainer = Trainer.new(_config())
    trainer.run_epoch(trainer.validation_set())
    path = tmp_path_factory.mktemp("drl") / "tiny.pt"
    export(trainer, path, note={"machine": "test"})
    return path


tiny_checkpoint_path = tiny_checkpoint  # the same fixture, for hypothesis tests (which refuse function-scoped ones)


def test_exported_checkpoint_loads_to_the_same_policy(tiny_checkpoint):
    model, info = load_policy(tiny_checkpoint)
    assert info["family"] == "paper" and info["epochs"] == 1 and info["machine"] == "test"
    batch = paper_batch("U5G3", 8, torch.Generator().manual_seed(5))
    with torch.no_grad():
        result = rollout(model, batch, greedy=True)
    assert not result.failed.any()


@pytest.mark.parametrize("instance", [paper("U15G5", 7), field(0), rarp(1), random_instance(3, hover=True)],
                         ids=lambda i: i.name)
def test_solvers_give_feasible_plans_covering_every_target(instance, tiny_checkpoint):
    greedy = solve_greedy(instance, checkpoint=tiny_checkpoint)
    sample = solve_sample(instance, checkpoint=tiny_checkpoint, samples=64, seed=3)
    for result in (greedy, sample):
        assert result.feasible and not result.evaluation.uncovered
        assert result.objective_s == evaluate(instance, result.plan).mission_time_s
    assert sample.info["samples"] == 64
    assert solve_sample(instance, checkpoint=tiny_checkpoint, samples=64, seed=3).plan == sample.plan


def test_sampling_trace_improves_to_the_objective(tiny_checkpoint):
    result = solve_sample(paper("U15G5", 2), checkpoint=tiny_checkpoint, samples=300, seed=0)
    objectives = [p.objective_s for p in result.trace]
    assert objectives == sorted(objectives, reverse=True) and len(set(objectives)) == len(objectives)
    assert objectives[-1] == pytest.approx(result.objective_s, rel=1e-6)


@pytest.mark.parametrize(("solver", "params", "parameter"), [
    ("drl-sample", {"samples": 0}, "samples"),
    ("drl-sample", {"samples": "many"}, "samples"),
    ("drl-sample", {"samples": 2.5}, "samples"),
    ("drl-aug", {"symmetries": 9}, "symmetries"),
    ("drl-greedy", {"device": "toaster"}, "device"),
    ("drl-greedy", {"checkpoint": 3}, "checkpoint"),
    ("drl-greedy", {"samples": 10}, "samples"),  # a parameter of drl-sample only
    ("drl-aug", {"colour": "red"}, "colour"),
])
def test_solver_bad_parameters_are_named(solver, params, parameter, tiny_checkpoint):
    from coroute import SolverParameterError
    from coroute.solver import get_solver

    with pytest.raises(SolverParameterError) as err:
        get_solver(solver)(paper("U15G5", 0), **{"checkpoint": tiny_checkpoint, **params})
    assert err.value.solver == solver and err.value.parameter == parameter


def test_solver_bad_input(tiny_checkpoint):
    with pytest.raises(FileNotFoundError, match="not found"):
        solve_greedy(paper("U15G5", 0), checkpoint="no-such-checkpoint")


def test_shipped_checkpoint_solves_paper_instance():
    from coroute_solvers.drl.checkpoint import available

    if "paper-U15G5" not in available():
        pytest.skip("no shipped U15G5 checkpoint")
    result = solve_greedy(paper("U15G5", 11))
    assert result.feasible and result.info["checkpoint"] == "paper-U15G5"


def test_importing_coroute_does_not_import_torch():
    code = "import sys, coroute, coroute.solver, coroute.generate; sys.exit('torch' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


# ---------------------------------------------------------------------------- batches, decoding beyond the paper
def test_paper_batch_subsets_convert_back_to_instances():
    batch = paper_batch("U15G5", 6, torch.Generator().manual_seed(8))
    whole = to_instances(batch)
    assert [i.xy.tolist() for i in to_instances(batch.select(slice(2, 4)))] == [i.xy.tolist() for i in whole[2:4]]
    assert [i.xy.tolist() for i in to_instances(batch.to("cpu"))] == [i.xy.tolist() for i in whole]
    with pytest.raises(ValueError, match="paper_batch"):
        to_instances(from_instances(whole))


def test_repeat_of_one_instance_is_a_view_with_the_same_rollouts():
    batch = from_instances([paper("U15G5", 4)])
    view, copy = batch.repeat(5), from_instances([paper("U15G5", 4)] * 5)
    assert view.fly.data_ptr() == batch.fly.data_ptr()
    a, b = (run(rows, random_policy(torch.Generator().manual_seed(0)), greedy=False,
                generator=torch.Generator().manual_seed(1)) for rows in (view, copy))
    assert torch.equal(a.nodes, b.nodes) and torch.equal(a.time, b.time)


def test_symmetries_change_only_the_policy_input():
    from coroute_solvers.drl.augment import SYMMETRIES, symmetric

    batch = paper_batch("U15G5", 3, torch.Generator().manual_seed(2))
    xy = batch.features[..., :2]
    distances = torch.cdist(xy, xy)
    seen = set()
    for k in range(len(SYMMETRIES)):
        view = symmetric(batch, k)
        assert torch.equal(view.fly, batch.fly) and torch.equal(view.features[..., 2], batch.features[..., 2])
        moved = view.features[..., :2]
        assert torch.allclose(moved.min(dim=1).values, torch.zeros(3, 2))  # measured from the lower-left corner
        assert torch.allclose(torch.cdist(moved, moved), distances, atol=1e-5)  # an isometry
        seen.add(tuple(moved[0].flatten().round(decimals=4).tolist()))
    assert len(seen) == 8 and torch.equal(symmetric(batch, 0).features, batch.features)


def test_imposed_first_actions_are_taken():
    from coroute_solvers.drl.augment import first_actions

    batch = from_instances([paper("U15G5", 5)])
    starts = first_actions(batch)
    result = run(batch.repeat(len(starts)), random_policy(torch.Generator().manual_seed(0)), greedy=True, first=starts)
    assert torch.equal(result.nodes[:, 0], starts) and not result.failed.any()
    with pytest.raises(ValueError, match="not allowed"):
        run(batch, random_policy(), greedy=True, first=torch.tensor([batch.start.item()]))  # landing where it is


@pytest.mark.parametrize("instance", [paper("U15G5", 3), field(1), random_instance(5, hover=True)],
                         ids=lambda i: i.name)
def test_aug_is_deterministic_and_never_worse_than_greedy(instance, tiny_checkpoint):
    from coroute_solvers.drl import solve_aug

    aug = solve_aug(instance, checkpoint=tiny_checkpoint)
    assert aug.feasible and not aug.evaluation.uncovered and aug.status == "feasible"
    assert aug.info["rollouts"] == aug.info["symmetries"] * aug.info["starts"] and aug.info["symmetries"] == 8
    # The identity with the greedy first action is the greedy rollout itself.
    assert aug.objective_s <= solve_greedy(instance, checkpoint=tiny_checkpoint).objective_s * (1 + 1e-9)
    assert solve_aug(instance, checkpoint=tiny_checkpoint).plan == aug.plan
    assert solve_aug(instance, checkpoint=tiny_checkpoint, symmetries=1).info["rollouts"] == aug.info["starts"]
    with pytest.raises(ValueError, match="symmetries"):
        solve_aug(instance, checkpoint=tiny_checkpoint, symmetries=9)


class _FakeClock:
    """A perf_counter that advances ``tick`` seconds at every reading: time limits without waiting on luck."""

    def __init__(self, tick):
        self.now, self.tick, self.readings = 0.0, tick, 0

    def __call__(self):
        self.now += self.tick
        self.readings += 1
        return self.now


@pytest.mark.parametrize("solver", ["drl-greedy", "drl-sample", "drl-aug"])
def test_time_limit_cuts_the_decoding(solver, tiny_checkpoint, monkeypatch):
    from coroute.solver import TimeLimit, get_solver
    from coroute_solvers.drl import solve as module

    instance = paper("U15G5", 6)
    params = {"samples": 10**6} if solver == "drl-sample" else {}
    clock = _FakeClock(0.05)
    monkeypatch.setattr(module.time, "perf_counter", clock)
    # 0.3 fake seconds: 6 readings of the clock, fewer than one episode's 20 steps at least.
    result = get_solver(solver)(instance, stop=TimeLimit(0.3), checkpoint=tiny_checkpoint, **params)
    assert result.status == "timeout" and result.feasible and not result.evaluation.uncovered
    assert result.runtime_s < 0.3 + 0.5  # stopped within 10 readings of the clock after the limit
    if solver == "drl-sample":
        assert result.info["samples"] < 10**6


def test_sampling_stops_at_a_real_time_limit(tiny_checkpoint):
    """A large instance, where one chunk of 1024 rollouts takes longer than the limit (tens of seconds)."""
    from coroute.solver import TimeLimit

    instance = paper("U45G15", 0)
    started = time.perf_counter()
    result = solve_sample(instance, checkpoint=tiny_checkpoint, samples=10**6, stop=TimeLimit(0.5))
    assert result.status == "timeout" and result.feasible and 0 < result.info["samples"] < 10**6
    assert time.perf_counter() - started < 0.5 + 4.0  # generous (the rule: within max(1 s, 5 %)); was 30 s and more


def test_serialising_a_policy_does_not_import_training():
    code = ("import sys, coroute_solvers.drl.checkpoint, coroute_solvers.drl; "
            "sys.exit('coroute_solvers.drl.train' in sys.modules)")
    assert subprocess.run([sys.executable, "-c", code], timeout=120).returncode == 0


def test_decoder_reads_shared_keys_as_it_reads_copies():
    """Rollouts of one instance (keys expanded, matrix products) score as copies of it (broadcast sums)."""
    model = AttentionModel(ModelConfig(**TINY))
    batch = from_instances([paper("U15G5", 9)])
    with torch.no_grad():
        shared = model.encode(batch.features, batch.n_rnp).repeat(4)
        copied = model.encode(batch.repeat(4).features.contiguous(), batch.n_rnp)
        state = env.reset(batch.repeat(4))
        mask = env.action_mask(batch.repeat(4), state)
        energy = env.energy_left(batch.repeat(4), state)
        a = model.log_probs(shared, state.current, energy, mask)
        b = model.log_probs(copied, state.current, energy, mask)
    assert shared.glimpse_key.stride(0) == 0 and copied.glimpse_key.stride(0) != 0
    assert torch.allclose(a, b, atol=1e-5) and torch.equal(torch.isinf(a), ~mask)


# ---------------------------------------------------------------------------- live start
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(live_instances())
def test_environment_time_equals_evaluator_from_a_live_start(instance):
    """Start RNP away from the depot, any charge, some targets served: the environment still times as the evaluator."""
    _agree(instance, samples=3)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(live_instances())
def test_solvers_plan_from_a_live_start(tiny_checkpoint_path, instance):
    from coroute_solvers.drl import solve_aug

    for result in (solve_greedy(instance, checkpoint=tiny_checkpoint_path),
                   solve_sample(instance, checkpoint=tiny_checkpoint_path, samples=8, seed=1),
                   solve_aug(instance, checkpoint=tiny_checkpoint_path, symmetries=2)):
        assert result.feasible and not result.evaluation.uncovered, (result.solver, result.evaluation.violations)
        if result.plan.sorties:
            assert result.plan.sorties[0].start == instance.start


def test_live_start_hand_checked():
    """Vehicles at R1 with half a battery, A0 already served: one sortie R1 -> A1 -> R1, the recharge refills all."""
    from coroute import UAV, UGV, Agents, Instance, Node, Recharge, Road

    nodes = (Node("R0", "rnp", 0, 0), Node("R1", "rnp", 100, 0), Node("A0", "aoi", 0, 50), Node("A1", "aoi", 100, 30))
    uav = UAV(speed_mps=10, battery_j=10_000, power_w=100)
    inst = Instance(nodes, (Road("R0", "R1"),), "R0", uav, UGV(5.0), Recharge(fixed_s=2, rate_w=50),
                    rnp_targets=False, agents=Agents("R1", "R1", uav_energy_j=5_000), served=("A0",))
    batch = from_instances([inst])
    assert batch.start.tolist() == [1] and batch.target.tolist() == [[False, False, False, True]]
    state = env.reset(batch)
    state, _ = env.step(batch, state, torch.tensor([3]))  # fly to A1: all pending targets covered
    assert state.done.all() and int(state.start[0]) == 1
    fly = 2 * 30 / 10
    assert float(state.time[0]) == pytest.approx(fly + 2 + (100 * fly + 5_000) / 50)
    assert float(state.time[0]) == pytest.approx(evaluate(inst, decode(inst, [3, 1])).mission_time_s)


def test_mask_shortcut_without_waiting_energy_is_exact():
    """Paper batches (P_wait = 0): the nearest-RNP test gives the [B, M, R] test's answer in every state."""
    from coroute_solvers.drl.env import _closable_after, _landing

    batch = paper_batch("U15G5", 32, torch.Generator().manual_seed(6))
    assert batch.waits_free and not from_instances([random_instance(3, hover=True)]).waits_free
    g = torch.Generator().manual_seed(2)
    state, checked = env.reset(batch), 0
    while not state.done.all():
        drive = _landing(batch, state)[1]
        assert torch.equal(_closable_after(batch, state, drive, True), _closable_after(batch, state, drive, False))
        mask = env.action_mask(batch, state)
        logp = random_policy(g)(batch, state, mask | state.done.unsqueeze(1))
        state, _ = env.step(batch, state, torch.multinomial(logp.exp(), 1, generator=g).squeeze(1))
        checked += 1
    assert checked > 15


def test_bfloat16_encoder_approximates_float32():
    """The bfloat16 encoder (a speed option) computes the same policy up to bfloat16 rounding."""
    model = AttentionModel(ModelConfig(**TINY))
    batch = paper_batch("U15G5", 8, torch.Generator().manual_seed(3))
    state = env.reset(batch)
    mask = env.action_mask(batch, state)
    with torch.no_grad():
        exact = model.log_probs(model.encode(batch.features, batch.n_rnp), state.current,
                                env.energy_left(batch, state), mask)
        model.accelerate(bfloat16=True)
        rounded = model.log_probs(model.encode(batch.features, batch.n_rnp), state.current,
                                  env.energy_left(batch, state), mask)
    assert rounded.dtype == torch.float32
    assert torch.allclose(rounded.exp(), exact.exp(), atol=0.02) and torch.equal(torch.isinf(rounded), ~mask)


def test_a_run_from_a_trained_policy_skips_the_warm_up(tmp_path, tiny_checkpoint):
    from coroute_solvers.drl.train import main

    out = tmp_path / "init"
    assert main(["--size", "U5G3", "--epochs", "1", "--epoch-size", "32", "--batch-size", "32", "--val-size", "32",
                 "--heldout-size", "32", "--embed-dim", "16", "--layers", "1", "--heads", "2", "--ff-dim", "32",
                 "--init", str(tiny_checkpoint), "--no-progress", "--out", str(out)]) == 0
    trainer = Trainer.load(out / "last.pt")
    assert not trainer.config.warmup and trainer.ema is None  # the baseline was the starting policy's rollout
    assert Trainer.new(_config()).config.warmup
