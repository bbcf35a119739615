"""Robust training of the learned baselines: domain randomisation over the suite's worlds on the
batched environment, stacked inputs, the training's cost in simulated control periods, and the
choice among checkpoints on validation worlds no training saw."""

from __future__ import annotations

import re

import numpy as np
import pytest
import torch
import yaml
from stable_baselines3.common.vec_env import DummyVecEnv, VecFrameStack, VecNormalize

from fuzzygym import controllers
from fuzzygym.baselines import validation
from fuzzygym.baselines.features import ActionRepeat, PolicyFeatures
from fuzzygym.baselines.train import TrainConfig, train
from fuzzygym.baselines.worlds import TrainingWorlds
from fuzzygym.controllers.batch import make_batch
from fuzzygym.controllers.rollout import run_batch
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation.robustness import DRAWN_CATEGORIES, suite

torch.set_num_threads(1)
TASK = "pendubot-balance"


@pytest.fixture(scope="module")
def robust_run(tmp_path_factory):
    """A short domain-randomised PPO run: 12 copies (3 nominal, 9 for the 8 categories), inputs
    of the last 3 decisions, validated on 16 worlds twice."""
    run_dir = tmp_path_factory.mktemp("robust") / "run"
    config = TrainConfig(
        task=TASK,
        algo="ppo",
        timesteps=3072,
        n_envs=12,
        seed=0,
        overrides={"n_steps": 128, "batch_size": 256, "frame_stack": 3, "frame_skip": 2},
        eval_freq=3072,
        eval_episodes=1,
        checkpoints=0,
        run_dir=str(run_dir),
        progress=False,
        worlds="suite",
        world_pool=32,
        validate_every=1536,
        validation_worlds=16,
    )
    return train(config)


def test_each_copy_of_a_randomised_training_keeps_one_category():
    worlds = TrainingWorlds("suite", pool=64, seed=0, nominal_share=0.25)
    per_copy = worlds.per_copy(get_task(TASK), 12)
    assert per_copy[:3] == [[None]] * 3
    categories = [{w.category for w in choices} for choices in per_copy[3:]]
    assert all(len(c) == 1 for c in categories)
    assert [c.pop() for c in categories] == [DRAWN_CATEGORIES[k % 8] for k in range(9)]
    with pytest.raises(ValueError, match="train on at least 10 copies"):
        worlds.per_copy(get_task(TASK), 8)
    with pytest.raises(ValueError, match=re.escape("nominal share = 1.5")):
        TrainingWorlds("suite", nominal_share=1.5)
    with pytest.raises(ValueError, match="worlds = 'mixed'"):
        TrainingWorlds("mixed")


@pytest.mark.slow
def test_a_randomised_training_counts_its_periods_and_ships_the_chosen_checkpoint(robust_run):
    config = yaml.safe_load((robust_run.model_dir / "config.yaml").read_text())
    assert config["worlds"] == {"kind": "suite", "pool": 32, "seed": 0, "ends": 0.0, "nominal_share": 0.25}
    # 3,072 decisions of 2 periods, fewer where an episode ended inside a decision
    assert 3072 < config["simulated_periods"] <= 2 * 3072
    assert config["cpu_seconds"] > 0
    scores = validation.read_scores(robust_run.model_dir / "validation.yaml")
    assert [s.steps for s in scores] == [1536, 3072]
    assert all(s.periods > 0 and 0.0 <= s.robustness <= 1.0 for s in scores)
    assert set(scores[0].categories) == set(DRAWN_CATEGORIES)
    assert scores[-1].training_periods == config["simulated_periods"]
    chosen = validation.choose(scores)
    assert config["validation"]["chosen"] == chosen.steps
    shipped = (robust_run.model_dir / "best_model.zip").read_bytes()
    assert shipped == (robust_run.model_dir / "checkpoints" / str(chosen.steps) / "model.zip").read_bytes()


def test_the_choice_prefers_nominal_success_then_robustness_then_the_headline():
    def s(steps, success, robustness, headline):
        return validation.Score(steps, 0, headline, success, robustness)

    assert validation.choose([s(1, 0.8, 0.9, 0.1), s(2, 1.0, 0.2, 0.1)]).steps == 2
    assert validation.choose([s(1, 1.0, 0.5, 0.2), s(2, 1.0, 0.5, 0.1), s(3, 1.0, 0.4, 0.0)]).steps == 2
    assert validation.choose([s(1, 0.6, 0.0, 9.0), s(2, 0.8, 0.0, float("nan"))]).steps == 2
    assert validation.choose([s(1, 1.0, 0.5, 0.1), s(2, 1.0, 0.5, 0.1)]).steps == 1  # the earlier
    with pytest.raises(ValueError, match="no checkpoint"):
        validation.choose([])


@pytest.mark.slow
def test_a_stacked_policy_acts_as_it_was_trained_and_its_batch_as_its_singles(robust_run):
    """The controller stacks its last 3 decisions' normalised features as VecFrameStack over
    VecNormalize does in training; a batch of it is its single controllers, to the bit."""
    model_dir = robust_run.model_dir
    ctrl = controllers.make("ppo", TASK, model=model_dir)
    assert ctrl.frame_stack == 3 and ctrl.width == 3 * 12  # cos and sin of 4 angles, 4 velocities
    spec = get_task(TASK).replace(horizon=0.5)

    def make():
        return ActionRepeat(PolicyFeatures(FuzzyGymEnv(spec, termination_error=None), "trig"), 2)

    venv = VecNormalize(DummyVecEnv([make]), training=False, norm_reward=False)
    venv.obs_rms = ctrl.normalizer.obs_rms
    stacked = VecFrameStack(venv, 3)
    stacked.seed(4)
    obs = stacked.reset()
    env = FuzzyGymEnv(spec, termination_error=None)
    raw, _ = env.reset(seed=4)
    ctrl.reset()
    limit = np.asarray(spec.torque_limit)
    for _ in range(40):  # decisions
        action, _ = ctrl.model.predict(obs, deterministic=True)
        for _ in range(2):  # the controller acts every period, deciding every second
            torque = ctrl.act(raw)
            np.testing.assert_array_equal(torque, np.clip(action[0], -1, 1) * limit)
            raw, *_ = env.step(torque / limit)
        obs, _, _, _ = stacked.step(np.clip(action, -1, 1))

    worlds = [None, *(p for p in suite(spec) if p.category in ("delay", "encoder", "noise"))]
    seeds = list(range(len(worlds)))
    traces = run_batch(
        make_batch("ppo", spec, [{"model": str(model_dir)}] * len(worlds)), seeds, spec, perturbations=worlds
    )
    for world, seed, trace in zip(worlds, seeds, traces):
        env = FuzzyGymEnv(spec) if world is None else world.make_env(spec)
        single = controllers.run_episode(controllers.make("ppo", spec, model=model_dir), env, seed=seed)
        np.testing.assert_array_equal(trace.torque, single.torque)
        np.testing.assert_array_equal(trace.state, single.state)


@pytest.mark.slow
def test_a_robust_model_is_found_published_and_named_apart_from_the_nominal_one(
    robust_run, tmp_path, monkeypatch
):
    import shutil

    from fuzzygym.baselines import policy
    from fuzzygym.baselines.publish import publish
    from fuzzygym.leaderboard import protocol

    runs, shipped = tmp_path / "runs", tmp_path / "models"
    shutil.copytree(robust_run.model_dir, runs / TASK / "ppo" / "0")
    monkeypatch.setattr(policy, "RUNS_MODELS_DIR", runs)
    monkeypatch.setattr(policy, "REPO_MODELS_DIR", shipped)
    assert policy.find_model(TASK, "ppo", robust=True) == runs / TASK / "ppo" / "0"
    assert policy.find_model(TASK, "ppo") is None  # no nominal run, none shipped here
    target = publish(runs / TASK / "ppo" / "0", models_dir=shipped)
    assert target == shipped / TASK / "ppo-robust"
    shutil.rmtree(runs)
    assert policy.find_model(TASK, "ppo", robust=True) == target
    name, values, provenance = protocol.resolve("ppo", TASK, "robust")
    assert (name, values["model"]) == ("robust", str(target)) and provenance["worlds"]["kind"] == "suite"
    with pytest.raises(ValueError, match=r"no trained ppo model .* --algo ppo$"):
        protocol.resolve("ppo", TASK, "trained")


def test_the_action_rate_penalty_charges_each_decisions_change_per_second():
    from fuzzygym.baselines.shaping import ActionRatePenalty
    from fuzzygym.baselines.vec_env import BatchedVecEnv

    spec = get_task(TASK).replace(horizon=0.1)  # 5 decisions of 4 periods (0.02 s)
    plain, shaped = (
        BatchedVecEnv(spec, 2, "trig", 4),
        ActionRatePenalty(BatchedVecEnv(spec, 2, "trig", 4), 10.0, 0.02),
    )
    for venv in (plain, shaped):
        venv.seed(3)
        venv.reset()
    actions = np.array(
        [[0.5, -0.2], [0.1, 0.3], [2.0, 0.3], [0.0, 0.0], [0.0, 1.0], [0.4, 0.4]], dtype=np.float32
    )
    previous, ended = np.zeros(2), []
    for action in actions:
        a = np.stack([action[:1], action[1:]])  # (2 copies, 1 actuator)
        _, reward, done, _ = plain.step(a)
        _, penalised, done_too, _ = shaped.step(a)
        applied = np.clip(a[:, 0].astype(np.float64), -1, 1)
        np.testing.assert_allclose(
            reward - penalised, 10.0 * 0.02 * (applied - previous) ** 2, rtol=1e-5, atol=1e-7
        )
        assert np.array_equal(done, done_too)
        previous = np.where(done, 0.0, applied)  # a new episode starts from no action
        ended.append(bool(done.all()))
    assert ended == [False, False, False, False, True, False]  # the 6th decision starts anew
    with pytest.raises(ValueError, match="action_rate = -1"):
        ActionRatePenalty(plain, -1.0, 0.02)


@pytest.mark.slow
def test_a_warm_start_begins_from_the_models_weights_and_counts_its_cost(robust_run, tmp_path):
    """With a learning rate of 1e-30 (no weight moves but by about that) the run ends where it
    began: the source model, whose training's periods are added to its own."""
    source = yaml.safe_load((robust_run.model_dir / "config.yaml").read_text())
    config = TrainConfig(
        task=TASK,
        algo="ppo",
        timesteps=1536,
        n_envs=12,
        overrides={
            "n_steps": 128,
            "batch_size": 256,
            "frame_stack": 3,
            "frame_skip": 2,
            "learning_rate": 1e-30,
        },
        eval_freq=1536,
        eval_episodes=1,
        checkpoints=1,  # a checkpoint pickles the VecNormalize, the fixed statistics with it
        run_dir=str(tmp_path / "warm"),
        progress=False,
        worlds="suite",
        world_pool=32,
        validate_every=0,
        init_from=str(robust_run.model_dir),
    )
    result = train(config)
    settings = yaml.safe_load((result.model_dir / "config.yaml").read_text())
    assert settings["warm_start"]["simulated_periods"] == source["simulated_periods"]
    assert (
        source["simulated_periods"] < settings["simulated_periods"] <= source["simulated_periods"] + 2 * 1536
    )
    before = controllers.make("ppo", TASK, model=robust_run.model_dir).model.policy.state_dict()
    after = controllers.make("ppo", TASK, model=result.model_dir / "model.zip").model.policy.state_dict()
    assert list(before) == list(after)
    for name in before:
        assert torch.allclose(before[name], after[name], rtol=1e-6, atol=1e-20), name
    with (
        np.load(robust_run.model_dir / "best_normalization.npz") as a,
        np.load(result.model_dir / "normalization.npz") as b,
    ):
        for key in ("mean", "var"):  # the observation statistics stay the loaded policy's
            np.testing.assert_array_equal(a[key], b[key])
    with pytest.raises(ValueError, match="is a ppo model of pendubot-balance, not ppo on hpend-step"):
        train(
            TrainConfig(
                task="hpend-step",
                algo="ppo",
                timesteps=64,
                init_from=str(robust_run.model_dir),
                run_dir=str(tmp_path / "other"),
                progress=False,
            )
        )
