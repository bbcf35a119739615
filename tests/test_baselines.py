"""Learned baselines: a real SB3 training, its model as a controller, safe and clear loading,
the hyperparameter search on a real storage, and the shipped models."""

from __future__ import annotations

import base64
import dataclasses
import json
import pickle
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import optuna
import pytest
import yaml

from fuzzygym import controllers
from fuzzygym.baselines import hyperparams as hp
from fuzzygym.baselines.features import PolicyFeatures
from fuzzygym.baselines.optimize import OptimizeConfig, optimize
from fuzzygym.baselines.policy import REPO_MODELS_DIR
from fuzzygym.baselines.train import TrainConfig, evaluate_returns, train
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import get_task
from fuzzygym.leaderboard import protocol

ROOT = Path(__file__).resolve().parent.parent
TASK = "pendubot-balance"
SHIPPED = ("pendubot-balance", "pendubot-swingup", "dr106-step", "vpend-gerber")  # PPO on each
SHIPPED_MODELS = [(task, "ppo") for task in SHIPPED] + [("pendubot-balance", "sac"), ("dr106-step", "sac")]


def small_run(run_dir: Path | None, seed: int = 0, **changes) -> TrainConfig:
    """The issue's 2,000-step PPO run, evaluated once at its end (an evaluation is 2,000 steps)."""
    settings = dict(
        task=TASK,
        algo="ppo",
        timesteps=2000,
        seed=seed,
        n_envs=1,
        overrides={"n_steps": 500, "batch_size": 100},
        eval_freq=2000,
        eval_episodes=1,
        checkpoints=1,
        run_dir=None if run_dir is None else str(run_dir),
        progress=False,
    )
    return TrainConfig(**{**settings, **changes})


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("ppo") / "run"
    return train(small_run(run_dir))


def test_training_writes_the_run_directory_with_its_configuration(trained):
    files = {p.name for p in trained.model_dir.iterdir()}
    assert {
        "config.yaml",
        "best_model.zip",
        "model.zip",
        "best_normalization.npz",
        "evaluations.npz",
    } <= files
    assert any((trained.model_dir / "checkpoints").glob("model_*_steps.zip"))
    config = yaml.safe_load((trained.model_dir / "config.yaml").read_text())
    assert config["status"] == "finished" and config["task"] == TASK and config["timesteps"] == 2000
    assert config["hyperparams"]["n_steps"] == 500 and config["hyperparams"]["features"] == "trig"
    assert config["versions"]["stable_baselines3"]
    assert config["evaluation"]["mean_return"] == pytest.approx(trained.mean_return)
    assert np.isfinite(trained.mean_return) and trained.mean_return < 0  # costs are negative


def test_the_trained_model_acts_through_the_controller_adapter(trained):
    ctrl = controllers.make("ppo", TASK, model=trained.model_dir)
    trace = controllers.run_episode(ctrl, FuzzyGymEnv(TASK, horizon=0.5), seed=3)
    limit = get_task(TASK).torque_limit[0]
    assert trace.torque.shape == (100, 1) and np.all(np.abs(trace.torque) <= limit)
    assert np.ptp(trace.torque) > 0  # the policy reacts to the state, it is not a constant
    again = controllers.run_episode(ctrl, FuzzyGymEnv(TASK, horizon=0.5), seed=3)
    np.testing.assert_array_equal(trace.torque, again.torque)  # deterministic actions


def test_the_adapter_holds_actions_as_training_did(trained):
    """With frame_skip k the controller decides every k-th period and holds the action, so its
    episode is exactly the episode of the wrapped environment the policy was trained in."""
    from fuzzygym.baselines.features import ActionRepeat

    ctrl = controllers.make("ppo", TASK, model=trained.model_dir)
    skip = ctrl.frame_skip
    assert skip == hp.load("ppo", TASK)["frame_skip"] > 1
    trace = controllers.run_episode(ctrl, FuzzyGymEnv(TASK, horizon=1.0), seed=5)
    blocks = trace.torque.reshape(-1, skip, 1)
    np.testing.assert_array_equal(blocks, np.repeat(blocks[:, :1], skip, axis=1))
    env = ActionRepeat(PolicyFeatures(FuzzyGymEnv(TASK, horizon=1.0), "trig"), skip)
    obs, _ = env.reset(seed=5)
    total, done = 0.0, False
    while not done:
        action, _ = ctrl.model.predict(ctrl.normalizer.normalize_obs(obs), deterministic=True)
        obs, reward, terminated, truncated, _ = env.step(np.clip(action, -1, 1))
        total, done = total + reward, terminated or truncated
    assert total == pytest.approx(trace.reward.sum(), rel=1e-12)


def test_the_trained_model_runs_through_the_leaderboard_protocol(trained):
    records = protocol.evaluate("ppo", TASK, params=str(trained.model_dir))
    assert [r.seed for r in records] == list(protocol.NOMINAL_SEEDS)
    assert all(r.params_name == "run" and r.controller == "ppo" for r in records)
    assert all(np.isfinite(r.metrics["ise"]) for r in records)
    assert records[0].metrics["training_steps"] == 2000  # the cost column: what training took
    (row,) = protocol.rows([dataclasses.asdict(r) for r in records])
    assert row["cost"].startswith("2000 steps")


def test_the_same_seed_gives_the_same_evaluation_and_another_seed_does_not(trained, tmp_path):
    same = train(small_run(tmp_path / "same"))
    assert same.mean_return == trained.mean_return
    np.testing.assert_array_equal(
        np.load(same.model_dir / "evaluations.npz")["results"],
        np.load(trained.model_dir / "evaluations.npz")["results"],
    )
    other = train(small_run(tmp_path / "other", seed=1))
    assert other.mean_return != trained.mean_return


def test_publishing_ships_what_acting_needs_and_indexes_it(trained, tmp_path):
    from fuzzygym.baselines.publish import publish

    target = publish(trained.model_dir, models_dir=tmp_path)
    assert target == tmp_path / TASK / "ppo"
    assert {p.name for p in target.iterdir()} == {
        "best_model.zip",
        "best_normalization.npz",
        "evaluations.npz",
        "config.yaml",
    }
    shipped = controllers.make("ppo", TASK, model=target)
    original = controllers.make("ppo", TASK, model=trained.model_dir)
    obs = FuzzyGymEnv(TASK).reset(seed=1)[0]
    np.testing.assert_array_equal(shipped.act(obs), original.act(obs))
    index = (tmp_path / "README.md").read_text()
    assert f"| `{TASK}` | ppo | 2,000 |" in index


def test_a_missing_corrupt_or_foreign_model_is_refused_with_a_clear_error(trained, tmp_path):
    with pytest.raises(ValueError, match="does not exist"):
        controllers.make("ppo", TASK, model=tmp_path / "nowhere")
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    shutil.copy(trained.model_dir / "model.zip", foreign / "model.zip")  # an SB3 zip, no config
    with pytest.raises(ValueError, match="not a fuzzygym model directory: config.yaml is missing"):
        controllers.make("ppo", TASK, model=foreign / "model.zip")
    corrupt = tmp_path / "corrupt"
    shutil.copytree(trained.model_dir, corrupt)
    (corrupt / "best_model.zip").write_bytes(b"these bytes are not a zip archive")
    with pytest.raises(ValueError, match="corrupt or not an SB3 model"):
        controllers.make("ppo", TASK, model=corrupt)
    with pytest.raises(ValueError, match="was trained on pendubot-balance, not on pendubot-swingup"):
        controllers.make("ppo", "pendubot-swingup", model=trained.model_dir)
    with pytest.raises(ValueError, match="is a ppo model, not sac"):
        controllers.make("sac", TASK, model=trained.model_dir)
    with pytest.raises(ValueError, match="use params 'trained' or a model path"):
        protocol.evaluate("ppo", TASK, params="paper")


class _Touch:
    """Unpickling this creates a file: proof that a pickled entry was executed."""

    def __init__(self, path: Path):
        self.path = path

    def __reduce__(self):
        return (Path.touch, (self.path,))


def test_loading_never_unpickles_the_entries_a_model_zip_carries(trained, tmp_path):
    planted = tmp_path / "planted"
    shutil.copytree(trained.model_dir, planted)
    marker = tmp_path / "code-ran"
    payload = {
        ":type:": "<class 'type'>",
        ":serialized:": base64.b64encode(pickle.dumps(_Touch(marker))).decode(),
    }
    archive_path = planted / "best_model.zip"
    with zipfile.ZipFile(archive_path) as archive:
        entries = {name: archive.read(name) for name in archive.namelist()}
    data = json.loads(entries["data"])
    data["policy_class"] = payload
    data["observation_space"] = payload
    data["an_unknown_entry"] = payload
    entries["data"] = json.dumps(data).encode()
    with zipfile.ZipFile(archive_path, "w") as archive:
        for name, content in entries.items():
            archive.writestr(name, content)
    pickle.loads(base64.b64decode(payload[":serialized:"]))  # the payload does run when unpickled
    assert marker.exists()
    marker.unlink()
    ctrl = controllers.make("ppo", TASK, model=planted)
    assert np.all(np.isfinite(ctrl.act(np.zeros(8))))
    assert not marker.exists()


def test_hyperparameter_files_are_checked_and_name_the_bad_value(tmp_path):
    entry = hp.load("ppo", TASK)
    assert entry["features"] == "trig" and entry["policy_kwargs"]["activation_fn"] == "tanh"
    assert hp.load("ppo", "hpend-step") == hp.load("ppo", "default")
    with pytest.raises(ValueError, match=r"unknown key\(s\) \['n_step'\]"):
        hp.check("ppo", {"n_step": 512})
    with pytest.raises(ValueError, match="activation_fn = 'sigmoidal'"):
        hp.check("ppo", {"policy_kwargs": {"activation_fn": "sigmoidal"}})
    with pytest.raises(ValueError, match="algo = 'dqn'"):
        hp.load("dqn", TASK)
    with pytest.raises(ValueError, match="timesteps = 0"):
        TrainConfig(task=TASK, timesteps=0).resolved()
    with pytest.raises(ValueError, match="unknown task"):
        TrainConfig(task="pendubot-upsidedown").resolved()
    bad = tmp_path / "bad.yml"
    bad.write_text("pendubot-balance: [1, 2]")
    with pytest.raises(ValueError, match="must be a mapping"):
        hp.load("ppo", TASK, bad)


def test_every_algorithm_builds_and_learns_a_few_steps(tmp_path):
    for algo in ("sac", "td3", "a2c"):
        config = TrainConfig(
            task="vpend-gerber",
            algo=algo,
            timesteps=200,
            n_envs=1,
            overrides={"learning_starts": 100} if algo in ("sac", "td3") else {},
            eval_freq=10**9,
            eval_episodes=1,
            checkpoints=0,
            run_dir=str(tmp_path / algo),
            progress=False,
        )
        result = train(config)
        assert result.model_path.name == "model.zip"  # no evaluation ran, so no best model
        ctrl = controllers.make(algo, "vpend-gerber", model=result.model_dir)
        assert ctrl.act(np.zeros(4)).shape == (1,)


@pytest.mark.filterwarnings("ignore:.*different from the unwrapped version")  # the wrapper is the point
def test_policy_features_pass_the_libraries_checkers():
    from gymnasium.utils.env_checker import check_env as gymnasium_check_env
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    env = PolicyFeatures(FuzzyGymEnv("pendubot-swingup"), "trig")
    gymnasium_check_env(env, skip_render_check=True)
    sb3_check_env(env, warn=True)
    obs, _ = env.reset(seed=0, options={"state": [np.pi / 2 + 2 * np.pi, 0.0, 0.0, 0.0]})
    upright, _ = env.reset(seed=0, options={"state": [np.pi / 2, 0.0, 0.0, 0.0]})
    np.testing.assert_allclose(obs, upright, atol=1e-6)  # a full turn is the same state to the policy


def test_the_search_records_trials_on_sqlite_resumes_and_writes_its_best(tmp_path):
    storage = str(tmp_path / "optuna.db")
    # hpend-step: 240-step episodes, so that the evaluations that drive the pruning are short
    train_config = small_run(None, task="hpend-step", timesteps=1000, save_dir=str(tmp_path / "models"))
    config = OptimizeConfig(train=train_config, trials=2, storage=storage, evaluations=2)
    result = optimize(config)
    study = optuna.load_study(study_name="rl-ppo-hpend-step", storage=f"sqlite:///{storage}")
    states = [t.state for t in study.trials]
    assert len(states) == 2 and optuna.trial.TrialState.COMPLETE in states
    written = hp.load("ppo", "hpend-step", result.hyperparams_path)
    assert written["learning_rate"] == study.best_params["learning_rate"]
    resumed = optimize(OptimizeConfig(train=train_config, trials=3, storage=storage, evaluations=2))
    assert (
        resumed.finished == 3
        and len(optuna.load_study(study_name=result.study_name, storage=f"sqlite:///{storage}").trials) == 3
    )


def test_two_workers_share_one_search_on_postgresql(postgres_url, tmp_path):
    command = [
        sys.executable,
        str(ROOT / "scripts" / "train_baseline.py"),
        "--task", "hpend-step", "--algo", "ppo", "--timesteps", "500", "--n-envs", "1",
        "--eval-episodes", "1", "--no-progress", "--optimize", "--trials", "2",
        "--storage", postgres_url, "--save-dir", str(tmp_path / "models"),
    ]  # fmt: skip
    workers = [
        subprocess.Popen(
            [*command, "--worker", str(k)], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE
        )
        for k in (0, 1)
    ]
    for worker in workers:
        _, stderr = worker.communicate(timeout=300)
        assert worker.returncode == 0, stderr.decode()[-2000:]
    study = optuna.load_study(study_name="rl-ppo-hpend-step", storage=postgres_url)
    completed = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    assert len(completed) >= 2
    assert {t.user_attrs["worker"] for t in completed} == {0, 1}  # both worked on the one study


def test_a_failing_trial_is_recorded_as_failed_and_the_study_goes_on(tmp_path):
    storage = str(tmp_path / "optuna.db")
    # Pinned to a batch of one, SB3 refuses to normalise advantages: every trial fails in training.
    train_config = small_run(
        None, timesteps=500, save_dir=str(tmp_path / "models"), overrides={"batch_size": 1, "n_steps": 256}
    )
    with pytest.raises(ValueError, match="no trial completed"):
        optimize(OptimizeConfig(train=train_config, trials=2, storage=storage, evaluations=2))
    study = optuna.load_study(study_name="rl-ppo-pendubot-balance", storage=f"sqlite:///{storage}")
    assert [t.state for t in study.trials] == [optuna.trial.TrialState.FAIL] * 2


def test_the_command_reports_bad_input_in_one_line():
    result = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "train_baseline.py"), "--task", "nope", "--algo", "ppo"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert result.returncode == 2
    assert result.stderr.strip().startswith("train_baseline.py: error: unknown task 'nope'")
    assert len(result.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize(("task", "algo"), SHIPPED_MODELS)
def test_shipped_models_reproduce_their_recorded_evaluation(task, algo):
    directory = REPO_MODELS_DIR / task / algo
    config = yaml.safe_load((directory / "config.yaml").read_text())
    assert config["command"].startswith("python scripts/train_baseline.py") and config["wall_seconds"] > 0
    ctrl = controllers.make(algo, task, model=directory)
    score = evaluate_returns(ctrl, config["seed"], len(config["evaluation"]["seeds"]))
    assert score["mean_return"] == pytest.approx(config["evaluation"]["mean_return"], rel=1e-9)
    assert score["success_rate"] == config["evaluation"]["success_rate"]


def test_the_leaderboard_has_a_row_for_every_shipped_model():
    import importlib.util

    spec = importlib.util.spec_from_file_location("leaderboard_script", ROOT / "scripts" / "leaderboard.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    jobs = script.jobs_for_all("robust")
    for task, algo in SHIPPED_MODELS:
        assert (algo, task, "trained", "robust") in jobs
    assert not [job for job in jobs if job[0] == "ppo" and job[2] != "trained"]  # no paper set
