"""Learned policies on a batch (:class:`~fuzzygym.baselines.policy.PolicyBatch`,
:class:`~fuzzygym.baselines.catch.CaughtBatch`): one forward of the network per decision for
all copies, each copy to the bit the single controller.

Why to the bit and not within a tolerance. The obvious batched forward, ``model.predict`` on the
``(N, features)`` batch, is one matrix product per layer whose kernel sums in another order than
a single row's: measured on the seven shipped models (nominal seeds and robustness suite, one
batch per model against N single controllers, ``LoopBatch``), its torques were a few float32
ulps off (<= 4.4e-6 of the torque limit on the nominal episodes, 3.3e-5 on pendubot-balance) and
the nominal headline metrics within 2.8e-6 relative; but the perturbed closed loops amplify the
ulps: headline metrics up to 10 % apart (dr106-step 1.0e-1, pendubot-balance 7.3e-2,
realaigym-pendubot 3.9e-2, hpend-step 1.3e-2), other metrics of failing episodes up to 1.4x
(closest approach), whole torque traces apart by the full torque range, and one success flipped
(sac-lqr on pendubot-swingup, actuator k=0.1: failed alone, held in the batch), which changes
that row's robustness score. No tolerance two times such a spread would still tell a right row
from a wrong one. :func:`~fuzzygym.baselines.policy.batch_predict` runs every layer row for row
instead (a batched product of one-row matrices, which torch hands to the single row's ``addmm``
one matrix at a time): measured spread 0 on every episode of every shipped model, so the tests
below ask for equality, and the leaderboard's learned rows stay what N single controllers give.
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from fuzzygym import controllers
from fuzzygym.baselines import policy as policy_module
from fuzzygym.baselines.catch import CaughtBatch
from fuzzygym.baselines.policy import REPO_MODELS_DIR, ROBUST_SUFFIX, PolicyBatch, batch_predict
from fuzzygym.controllers.batch import LoopBatch, make_batch
from fuzzygym.controllers.rollout import run_batch
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation.robustness import suite
from fuzzygym.leaderboard import protocol

# (directory name, task): <controller> or <controller>-robust (trained on the suite's worlds)
SHIPPED = sorted((p.parent.name, p.parent.parent.name) for p in REPO_MODELS_DIR.glob("*/*/config.yaml"))
FIELDS = ("time", "state", "reference", "torque", "reward")


def model_dir(name: str, task: str):
    return REPO_MODELS_DIR / task / name


def controller_of(name: str) -> str:
    """The controller of a shipped model's directory name."""
    return name.removesuffix(ROBUST_SUFFIX)


def assert_same_traces(got, want):
    assert len(got) == len(want)
    for k, (a, b) in enumerate(zip(got, want)):
        for field in FIELDS:
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field), err_msg=f"copy {k}: {field}")
        assert (a.success, a.diverged, a.left_region) == (b.success, b.diverged, b.left_region), k


def test_every_shipped_model_is_batched_natively():
    assert {controller_of(name) for name, _ in SHIPPED} == {"ppo", "sac-lqr"}
    assert {name for name, _ in SHIPPED} >= {"ppo-robust", "sac-lqr-robust"} and len(SHIPPED) >= 14
    for name, task in SHIPPED:
        batch = make_batch(controller_of(name), task, [{"model": str(model_dir(name, task))}] * 3)
        caught = controller_of(name) == "sac-lqr"
        assert type(batch) is (CaughtBatch if caught else PolicyBatch), (name, task)
        (policy,) = batch.policies
        assert policy_module._rowwise_checked(policy.model), (name, task)  # one pass, not row by row


@pytest.mark.parametrize(("inputs", "outputs"), [(4, 64), (6, 64), (12, 128), (64, 1), (128, 3)])
def test_a_layer_run_row_for_row_is_each_row_alone(inputs, outputs):
    """Every shape a policy layer has (the first layers of the pendulums' policies are too small
    for torch to split them; the output layers too narrow to widen), before and after its weights
    change in place (the widened copy is made again)."""
    import torch

    torch.manual_seed(0)
    layer = torch.nn.Linear(inputs, outputs)
    x = torch.randn(23, inputs)
    with torch.no_grad():
        for _ in range(2):
            alone = torch.cat([layer(x[i : i + 1]) for i in range(len(x))])
            assert torch.equal(policy_module.rowwise_linear(layer, x), alone)
            layer.weight.mul_(1.5)


@pytest.mark.parametrize(("name", "task"), SHIPPED)
def test_one_forward_decides_every_recorded_observation_as_the_single_controller(name, task):
    """The observations recorded with each shipped model (reference_actions.npz), decided in one
    batch: each row's torque is the single controller's decision on it, to the bit."""
    directory = model_dir(name, task)
    with np.load(directory / "reference_actions.npz", allow_pickle=False) as data:
        observations = np.concatenate([data["observations"], data["sequence_observations"]])
    single = controllers.make(controller_of(name), task, model=directory)
    policy = single.policy if controller_of(name) == "sac-lqr" else single
    expected = []
    for observation in observations:
        policy.reset()
        expected.append(policy.act(observation).copy())
    inputs = policy.inputs(observations)
    np.testing.assert_array_equal(policy.decide(inputs), np.array(expected))
    for n in (1, 2, 5, 33):  # any batch size: a row's bits do not depend on its neighbours
        np.testing.assert_array_equal(policy.decide(inputs[:n]), np.array(expected[:n]))


def short_episodes(task: str, horizon: float):
    """The nominal seeds and one perturbation of each category (engines included), on a
    shortened horizon."""
    spec = get_task(task).replace(horizon=horizon)
    picked = {}
    for perturbation in suite(spec):
        picked.setdefault(perturbation.category, perturbation)
    entries = [None] * len(protocol.NOMINAL_SEEDS) + list(picked.values())
    seeds = list(protocol.NOMINAL_SEEDS) + [0] * len(picked)
    return spec, entries, seeds


@pytest.mark.parametrize(("name", "task"), SHIPPED)
def test_a_batch_of_a_shipped_model_is_its_single_controllers_episode_for_episode(name, task):
    spec, entries, seeds = short_episodes(task, 1.0)
    values = [{"model": str(model_dir(name, task))}] * len(entries)
    batched = run_batch(make_batch(controller_of(name), spec, values), seeds, perturbations=entries)
    looped = run_batch(make_batch(controller_of(name), spec, values, loop=True), seeds, perturbations=entries)
    assert_same_traces(batched, looped)


@pytest.mark.parametrize("task", ["pendubot-swingup", "realaigym-pendubot"])
def test_caught_copies_switch_hold_and_release_each_as_their_single(task):
    """Copies starting in the basin (the LQR catches at once), just outside it, on the edge of
    the release and hanging (the policy acts), two catch parameter sets side by side: each copy
    catches, holds and releases (the policy deciding afresh) as its single controller does."""
    directory = model_dir("sac-lqr", task)
    ctrl = controllers.make("sac-lqr", task, model=directory)
    catch, spec = ctrl.catch, get_task(task).replace(horizon=1.5)
    direction = np.array([0.3, -0.2, 1.0, -1.0])
    unit = direction / np.sqrt(direction @ catch.S @ direction)
    fractions = [0.5, 1.2, 0.95 * catch.release, 4.0 * catch.release]
    starts = [catch.x_goal + unit * np.sqrt(f * catch.rho) for f in fractions]
    starts.append(np.asarray(spec.initial_state, dtype=np.float64))
    starts = np.array(starts + starts)
    sets = [{"model": str(directory)}] * 5 + [{"model": str(directory), "rho": 25.0, "release": 1.5}] * 5
    batched = run_batch(make_batch("sac-lqr", spec, sets), [0] * 10, initial_states=starts)
    singles = make_batch("sac-lqr", spec, sets, loop=True)
    assert isinstance(singles, LoopBatch)
    assert_same_traces(batched, run_batch(singles, [0] * 10, initial_states=starts))
    catches = [single.catch.catches for single in singles.singles]
    assert min(catches) >= 1 and max(catches) >= 2  # every copy caught; some released and caught again


def test_a_policy_the_row_wise_forward_does_not_know_acts_row_by_row(monkeypatch):
    """Where the row-wise forward is not the single forward (here: it refuses the policy), the
    batch decides row by row through model.predict, as single controllers do."""
    ctrl = controllers.make("ppo", "pendubot-balance", model=model_dir("ppo", "pendubot-balance"))

    def refuse(policy, obs):
        raise policy_module._NotRowwise("a policy of another kind")

    monkeypatch.setattr(policy_module, "_rowwise_actions", refuse)
    rows = (
        np.random.default_rng(1)
        .standard_normal((6, ctrl.model.observation_space.shape[0]))
        .astype(np.float32)
    )
    expected = np.stack([ctrl.model.predict(row, deterministic=True)[0] for row in rows])
    np.testing.assert_array_equal(batch_predict(ctrl.model, rows), expected)
    assert policy_module._ROWWISE[ctrl.model] is False


def test_copies_of_two_models_in_one_batch_each_act_as_their_own(tmp_path):
    """A batch whose copies name different model directories runs one forward per model."""
    import shutil

    task = "vpend-gerber"
    other = tmp_path / "other"
    shutil.copytree(model_dir("ppo", task), other)
    config = yaml.safe_load((other / "config.yaml").read_text())
    config["hyperparams"]["frame_skip"] = 3  # acts differently: another action repeat
    (other / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    spec = get_task(task).replace(horizon=0.5)
    sets = [{"model": str(model_dir("ppo", task))}, {"model": str(other)}] * 2
    batch = make_batch("ppo", spec, sets)
    assert isinstance(batch, PolicyBatch) and len(batch.policies) == 2
    assert_same_traces(
        run_batch(batch, [0, 0, 1, 1]), run_batch(make_batch("ppo", spec, sets, loop=True), [0, 0, 1, 1])
    )


# The whole suite for three of the seven models keeps the suite inside its time budget (all
# seven took 178 s): the chaotic balance PPO, the DR-106 PPO and the caught SAC swing-up. Every
# model's batch is checked against its single controllers on one perturbation per category above.
FULL_PROTOCOL = [("ppo", "pendubot-balance"), ("ppo", "dr106-step"), ("sac-lqr", "pendubot-swingup")]


@pytest.mark.slow
@pytest.mark.parametrize(("name", "task"), FULL_PROTOCOL)
def test_a_learned_row_is_the_episode_by_episode_protocols_row(name, task):
    """The whole protocol (nominal seeds and robustness suite as one batch) against the
    reference path (every episode alone through run_episode): the same records, to the bit."""
    assert (name, task) in SHIPPED
    from tests.test_protocol import same_records

    same_records(
        protocol.evaluate(name, task, "trained", "robust"),
        protocol.evaluate_episodes(name, task, "trained", "robust"),
    )
