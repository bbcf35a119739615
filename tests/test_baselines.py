"""Learned baselines: a real SB3 training, its model as a controller, safe and clear loading,
the hyperparameter search on a real storage, and the shipped models."""

from __future__ import annotations

import base64
import dataclasses
import json
import pickle
import re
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
from fuzzygym.baselines.policy import REPO_MODELS_DIR, ROBUST_SUFFIX
from fuzzygym.baselines.train import TrainConfig, evaluate_returns, train
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import get_task
from fuzzygym.leaderboard import protocol

ROOT = Path(__file__).resolve().parent.parent
TASK = "pendubot-balance"
SHIPPED = ("pendubot-balance", "vpend-gerber", "vpend-step", "hpend-step", "dr106-step", "pendubot-track")
# PPO on each of SHIPPED, trained on the nominal plant, and on these trained on the suite's worlds
ROBUST_SHIPPED = (
    "hpend-step",
    "pendubot-balance",
    "dr106-step",
    "vpend-step",
    "vpend-gerber",
    "pendubot-track",
)
SHIPPED_MODELS = [(task, "ppo") for task in SHIPPED] + [
    (task, "ppo" + ROBUST_SUFFIX) for task in ROBUST_SHIPPED
]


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
    return train(small_run(run_dir, tensorboard=True))


@pytest.mark.slow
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
    task = get_task(TASK)  # v1 rewards lie in [-action cost, (1 + bonus)] per second
    assert 0 < trained.mean_return <= task.horizon * (1 + task.success_bonus)


@pytest.mark.slow
def test_training_logs_to_tensorboard_and_plots_its_curve(trained):
    events = list((trained.model_dir / "tensorboard").rglob("events.out.tfevents.*"))
    assert events and all(path.stat().st_size > 0 for path in events)
    curve = trained.model_dir / "training_curve.png"
    assert curve.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and curve.stat().st_size > 5_000


def test_the_trained_model_acts_through_the_controller_adapter(trained):
    ctrl = controllers.make("ppo", TASK, model=trained.model_dir)
    # Without the region: the barely trained policy may drop the Pendubot within the 0.5 s.
    env = FuzzyGymEnv(TASK, horizon=0.5, termination_error=None)
    trace = controllers.run_episode(ctrl, env, seed=3)
    limit = get_task(TASK).torque_limit[0]
    assert trace.torque.shape == (100, 1) and np.all(np.abs(trace.torque) <= limit)
    assert np.ptp(trace.torque) > 0  # the policy reacts to the state, it is not a constant
    again = controllers.run_episode(ctrl, env, seed=3)
    np.testing.assert_array_equal(trace.torque, again.torque)  # deterministic actions


def test_the_adapter_holds_actions_as_training_did(trained):
    """With frame_skip k the controller decides every k-th period and holds the action, so its
    episode is exactly the episode of the wrapped environment the policy was trained in."""
    from fuzzygym.baselines.features import ActionRepeat

    ctrl = controllers.make("ppo", TASK, model=trained.model_dir)
    skip = ctrl.frame_skip
    assert skip == hp.load("ppo", TASK)["frame_skip"] > 1
    trace = controllers.run_episode(ctrl, FuzzyGymEnv(TASK, horizon=1.0, termination_error=None), seed=5)
    blocks = trace.torque.reshape(-1, skip, 1)
    np.testing.assert_array_equal(blocks, np.repeat(blocks[:, :1], skip, axis=1))
    env = ActionRepeat(PolicyFeatures(FuzzyGymEnv(TASK, horizon=1.0, termination_error=None), "trig"), skip)
    obs, _ = env.reset(seed=5)
    total, done = 0.0, False
    while not done:
        action, _ = ctrl.model.predict(ctrl.normalizer.normalize_obs(obs), deterministic=True)
        obs, reward, terminated, truncated, _ = env.step(np.clip(action, -1, 1))
        total, done = total + reward, terminated or truncated
    assert total == pytest.approx(trace.reward.sum(), rel=1e-12)


@pytest.mark.slow
def test_the_trained_model_runs_through_the_leaderboard_protocol(trained):
    records = protocol.evaluate("ppo", TASK, params=str(trained.model_dir))
    assert [r.seed for r in records] == list(protocol.NOMINAL_SEEDS)
    assert all(r.params_name == "run" and r.controller == "ppo" for r in records)
    assert all(np.isfinite(r.metrics["ise"]) for r in records)
    assert records[0].metrics["training_steps"] == 2000  # the cost columns: what training took
    (row,) = protocol.rows([dataclasses.asdict(r) for r in records])
    config = yaml.safe_load((trained.model_dir / "config.yaml").read_text())
    assert row["cost"] == "2 k steps" and row["periods"] == config["simulated_periods"] > 2000
    assert not row["cost_estimated"]


@pytest.mark.slow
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
        "reference_actions.npz",
    }
    shipped = controllers.make("ppo", TASK, model=target)
    assert action_deviation(shipped, load_reference(target)) == 0.0  # recorded by this process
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
    with pytest.raises(ValueError, match=re.escape("not a fuzzygym model directory: config.yaml is missing")):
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
    with pytest.raises(ValueError, match="use params 'trained', 'robust' or a model path"):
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
    bare = tmp_path / "bare.yml"  # a file without an entry for the task: its default applies
    bare.write_text(yaml.safe_dump({"default": hp.to_zoo(hp.load("ppo", "default"))}))
    assert hp.load("ppo", "hpend-step", bare) == hp.load("ppo", "default")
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
    bad.write_text("fuzzygym/PendubotBalance-v1: [1, 2]")
    with pytest.raises(ValueError, match="must be a mapping"):
        hp.load("ppo", TASK, bad)


@pytest.mark.slow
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


@pytest.mark.slow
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


@pytest.mark.slow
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


@pytest.mark.slow
def test_a_failing_trial_is_recorded_as_failed_and_the_study_goes_on(tmp_path):
    storage = str(tmp_path / "optuna.db")
    # Pinned to a huge learning rate with no gradient clipping, every trial's training diverges
    # into NaN (ValueError) after its first update.
    diverging = {"learning_rate": 1e6, "max_grad_norm": 1e9, "n_steps": 256}
    train_config = small_run(None, timesteps=500, save_dir=str(tmp_path / "models"), overrides=diverging)
    with pytest.raises(ValueError, match="no trial completed"):
        optimize(OptimizeConfig(train=train_config, trials=2, storage=storage, evaluations=2))
    study = optuna.load_study(study_name="rl-ppo-pendubot-balance", storage=f"sqlite:///{storage}")
    assert [t.state for t in study.trials] == [optuna.trial.TrialState.FAIL] * 2
    # A pinned value that can never train (PPO's batch of one) is refused before the study starts.
    unusable = small_run(None, save_dir=str(tmp_path / "models"), overrides={"batch_size": 1, "n_steps": 256})
    with pytest.raises(ValueError, match="batch_size = 1: PPO normalises the advantages"):
        optimize(OptimizeConfig(train=unusable, trials=2, storage=storage, evaluations=2))


# Arguments -> the message of the one line the command must end with. The other hyperparameter
# values the issue named (n_steps 0, batch_size 0, learning_rate "abc", policy_kwargs as text) take
# the same path and are checked in-process below.
BAD_COMMANDS = {
    "unknown task": (["--task", "nope"], "unknown task 'nope'"),
    "gamma 5": (["--hyperparams", "gamma: 5"], "gamma = 5 is outside [0, 1]"),
    "malformed yaml": (["--hyperparams", "gamma: [0.9"], "is not valid YAML: line 3, column 1:"),
    "save-dir under a file": (["--save-dir", "/dev/null/models"], "save directory '/dev/null/models' cannot"),
    "eval-freq -10": (["--eval-freq", "-10"], "eval_freq = -10 must be an integer >= 1"),
    "storage under a file": (
        ["--optimize", "--storage", "/dev/null/x.db"],
        "cannot open storage '/dev/null/x.db'",
    ),
    "journal without a file": (["--optimize", "--storage", "journal:"], "storage 'journal:'"),
    "diverging training": (
        ["--hyperparams", "learning_rate: 1.0e+6\n  n_steps: 64\n  batch_size: 64\n  max_grad_norm: 1.0e+9"],
        "training ppo on hpend-step failed after 64 steps: the policy's outputs became NaN",
    ),
}


@pytest.mark.slow
def test_the_command_reports_bad_input_in_one_line(tmp_path):
    """Each bad input ends the command with one ``train_baseline.py: error:`` line and status 2,
    before anything trains (the diverging training: as soon as it produces NaN). The commands run
    side by side: each is a fresh interpreter that imports torch."""
    processes = {}
    for name, (arguments, _) in BAD_COMMANDS.items():
        if arguments[0] == "--hyperparams":
            path = tmp_path / f"{name.replace(' ', '-')}.yml"
            path.write_text(f"default:\n  {arguments[1]}\n")
            arguments = ["--hyperparams", str(path)]
        command = [
            sys.executable, str(ROOT / "scripts" / "train_baseline.py"), "--task", "hpend-step",
            "--timesteps", "640", "--n-envs", "1", "--eval-episodes", "1", "--eval-freq", "100000",
            "--no-progress", "--trials", "1", "--save-dir", str(tmp_path / "models"), *arguments,
        ]  # fmt: skip
        processes[name] = subprocess.Popen(
            command, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
        )
    for name, process in processes.items():
        _, stderr = process.communicate(timeout=300)
        assert process.returncode == 2, (name, stderr[-2000:])
        assert len(stderr.strip().splitlines()) == 1, (name, stderr[-2000:])
        assert stderr.startswith("train_baseline.py: error: ") and BAD_COMMANDS[name][1] in stderr, (
            name,
            stderr,
        )
    assert not (tmp_path / "models" / "hpend-step" / "ppo" / "0_2").exists()  # only the diverging one ran
    failed = yaml.safe_load((tmp_path / "models" / "hpend-step" / "ppo" / "0" / "config.yaml").read_text())
    assert failed["status"] == "failed" and "became NaN" in failed["error"]


@pytest.mark.parametrize(
    ("change", "fragment"),
    [
        ({"gamma": 1.5}, "gamma = 1.5 is outside [0, 1]"),
        ({"gamma": "high"}, "gamma = 'high' must be a number in [0, 1]"),
        ({"learning_rate": 0}, "learning_rate = 0 is outside (0, inf)"),
        ({"learning_rate": float("nan")}, "learning_rate = nan must be a number"),
        ({"n_steps": 2.5}, "n_steps = 2.5 must be an integer"),
        ({"batch_size": 1}, "batch_size = 1: PPO normalises the advantages"),
        ({"n_epochs": 0}, "n_epochs = 0 is outside [1, inf)"),
        ({"clip_range": -0.2}, "clip_range = -0.2 is outside (0, inf)"),
        ({"normalize_advantage": "yes"}, "normalize_advantage = 'yes' must be true or false"),
        ({"n_steps": 0}, "n_steps = 0 is outside [1, inf)"),
        ({"batch_size": 0}, "batch_size = 0 is outside [1, inf)"),
        ({"learning_rate": "abc"}, "learning_rate = 'abc' must be a number in (0, inf)"),
        ({"policy_kwargs": "dict(net_arch=[8])"}, "policy_kwargs = 'dict(net_arch=[8])' must be a mapping"),
        ({"policy_kwargs": {"net_arch": [64, 0]}}, "net_arch = [64, 0] must be a list of layer sizes"),
        ({"policy_kwargs": {"net_arch": "64,64"}}, "net_arch = '64,64' must be a list"),
        ({"policy_kwargs": {"layers": [64]}}, "unknown policy_kwargs key(s) ['layers']"),
        ({"policy_kwargs": {"log_std_init": "low"}}, "log_std_init = 'low' must be a number"),
    ],
)
def test_ppo_hyperparameters_are_checked_against_what_sb3_works_with(change, fragment):
    with pytest.raises(ValueError) as error:
        hp.check("ppo", {**hp.load("ppo", TASK), **change})
    assert fragment in str(error.value)


@pytest.mark.parametrize(
    ("algo", "change", "fragment"),
    [
        ("sac", {"tau": 0}, "tau = 0 is outside (0, 1]"),
        ("sac", {"buffer_size": 0}, "buffer_size = 0 is outside [1, inf)"),
        ("sac", {"learning_starts": -1}, "learning_starts = -1 is outside [0, inf)"),
        ("sac", {"train_freq": 0}, "train_freq = 0 must be an integer >= 1"),
        ("sac", {"gradient_steps": 0}, "gradient_steps = 0 must be an integer >= 1 (or -1)"),
        ("sac", {"ent_coef": "auto_x"}, "ent_coef = 'auto_x' must be a number"),
        ("td3", {"policy_delay": 0}, "policy_delay = 0 is outside [1, inf)"),
        ("td3", {"noise_type": "normal", "noise_std": 0}, "noise_std = 0 is outside (0, inf)"),
        ("a2c", {"n_steps": 0}, "n_steps = 0 is outside [1, inf)"),
    ],
)
def test_off_policy_and_a2c_hyperparameters_are_checked(algo, change, fragment):
    with pytest.raises(ValueError) as error:
        hp.check(algo, {**hp.load(algo, TASK), **change})
    assert fragment in str(error.value)
    for good in ({"ent_coef": "auto"}, {"ent_coef": "auto_0.1"}, {"train_freq": [1, "episode"]}):
        hp.check("sac", {**hp.load("sac", TASK), **good})  # SAC's own spellings stay accepted


def test_a_ppo_rollout_of_one_step_is_refused_before_training():
    with pytest.raises(ValueError, match=r"n_steps x n_envs = 1 x 1 must be > 1 for PPO"):
        small_run(None, n_envs=1, overrides={"n_steps": 1, "batch_size": 2}).resolved()
    small_run(None, n_envs=2, overrides={"n_steps": 1, "batch_size": 2}).resolved()


def tiny_run(save_dir: Path, **changes) -> TrainConfig:
    """A 200-step PPO run on hpend-step (240-step episodes), evaluated once."""
    settings = dict(
        task="hpend-step",
        timesteps=200,
        n_envs=1,
        overrides={"n_steps": 100, "batch_size": 100},
        eval_freq=200,
        eval_episodes=1,
        checkpoints=0,
        save_dir=str(save_dir),
        progress=False,
    )
    return TrainConfig(**{**settings, **changes})


@pytest.mark.slow
def test_a_second_run_of_the_same_seed_gets_the_next_run_id_and_keeps_the_first(tmp_path, monkeypatch):
    from fuzzygym.baselines import find_model

    monkeypatch.chdir(tmp_path)  # find_model looks in ./runs/models
    config = tiny_run(Path("runs/models"))
    first = train(config)
    assert first.model_dir == Path("runs/models/hpend-step/ppo/0")
    first_files = {p.name: p.read_bytes() for p in first.model_dir.iterdir() if p.is_file()}
    second = train(config)
    assert second.model_dir == Path("runs/models/hpend-step/ppo/0_2")
    assert {p.name: p.read_bytes() for p in first.model_dir.iterdir() if p.is_file()} == first_files
    assert find_model("hpend-step", "ppo") == second.model_dir  # the newest finished run
    assert config.latest_finished_run() == second.model_dir
    assert train(config).model_dir.name == "0_3"
    with pytest.raises(ValueError, match="already holds a run; name a new one"):
        train(tiny_run(Path("runs/models"), run_dir=str(first.model_dir)))
    assert {p.name: p.read_bytes() for p in first.model_dir.iterdir() if p.is_file()} == first_files


# How closely a shipped model must repeat what it did when it was published, on any CPU.
#
# Actions (reference_actions.npz: 64 observations, 48 on the model's own scoring episode and 16
# drawn around them, each decided after a reset, and 32 consecutive ones acted on in order, which
# checks the action repeat). The network runs in float32; what differs between CPUs is the BLAS
# kernel torch's MKL picks. Measured on the recording machine (Xeon, AVX-512), the torques of
# every shipped model against the recorded ones, as a fraction of the torque limit:
#   MKL_CBWR=AVX512 (the default path), ATEN_CPU_CAPABILITY=default, NPY_DISABLE_CPU_FEATURES=AVX512*,
#   NUMBA_CPU_NAME=generic: 0 (bit-identical);  MKL_CBWR=AVX2: <= 4.8e-7;  MKL_CBWR=COMPATIBLE
#   (SSE4.2 kernels), also with all the others at once: <= 5.5e-7 (a few float32 ulps).
# A model that acts differently moves them by far more (test below): its weights scaled by
# 1 + 1e-4: >= 5.1e-5; the normalisation variance 1 % off: >= 1.0e-3; frame skip off by one:
# >= 3.0e-3; cos/sin features swapped: >= 0.17. The tolerance sits between: 18x the largest
# difference between CPUs, 5x under the smallest deliberate change.
ACTION_TOLERANCE = 1e-5  # x the torque limit

# Episodes (mean return over the recorded seeds, relative to the value recorded on the training
# machine, an AMD EPYC with AVX2). A closed loop amplifies last-bit differences, so each model has
# the spread measured under (i) the three MKL paths above plus the recording machine and (ii) its
# float32 policy inputs moved by one ulp, up or down at random, at every decision (8 draws): a
# far larger disturbance than a change of CPU. The tolerance is about 2x the larger of the two.
# Relative spread (i) / (ii) -> tolerance; and which deliberate changes (see WRONG) it still catches:
#   vpend-gerber/ppo       1.9e-9 / 1.4e-5 -> 3e-5: variance 1 % off (5e-3), frame skip +1 (4.8e-5);
#                          -1 not (2.9e-5)
#   vpend-step/ppo         3.9e-7 / 1.0e-4 -> 2e-4: variance 1 % off (3e-2); frame skip +-1 not (1e-4)
#   hpend-step/ppo         2.4e-9 / 2.3e-5 -> 5e-5: frame skip +1 (53 %); variance 1 % off not (2.5e-5)
#   pendubot-balance/ppo   3.4e-9 / 1.3e-3 -> 3e-3: frame skip +1 (9.7e-3); -1 (1.3e-4) and variance
#                          1 % off (4.3e-4) not (the action test catches them). Its 1-ulp returns are
#                          bimodal: 6 draws within 1.5e-5 of the recorded 59.193, 2 at 59.11.
# (the four v1 models above measured on the recording machine, an Intel Xeon: default MKL path, AVX2,
# COMPATIBLE.)
#   dr106-step/ppo         2.0e-8 / 2.7e-8 -> 6e-8 (v1, 900k steps; measured on the training machine:
#                          default MKL path, AVX2, COMPATIBLE; deliberate changes not measured)
# A chaotic model (none shipped now; the v0 pendubot-balance/ppo was one) would get a band in
# CHAOTIC_BAND instead: its episode test checks only that the return lies in the band.
EPISODE_TOLERANCE = {
    ("vpend-gerber", "ppo"): 3e-5,
    ("vpend-step", "ppo"): 2e-4,
    ("hpend-step", "ppo"): 5e-5,
    ("pendubot-balance", "ppo"): 3e-3,
    ("dr106-step", "ppo"): 6e-8,
    # trained on the suite's worlds, measured on the training machine (an AMD EPYC, AVX-512) as
    # above: (i) the default MKL path, AVX2 and COMPATIBLE, (ii) 8 draws of 1-ulp input noise
    ("hpend-step", "ppo-robust"): 4e-7,  # 1.7e-7 / 1.6e-7
    ("pendubot-balance", "ppo-robust"): 2e-9,  # 1.5e-10 / 5.9e-10
    ("dr106-step", "ppo-robust"): 8e-9,  # 2.2e-9 / 4.0e-9
    ("vpend-gerber", "ppo-robust"): 1.4e-8,  # 6.6e-9 / 4.6e-9
    ("pendubot-track", "ppo"): 6e-8,  # 3.2e-8 / 2.2e-8
    ("pendubot-track", "ppo-robust"): 8e-8,  # 1.4e-8 / 4.1e-8
    ("vpend-step", "ppo-robust"): 3e-8,  # 3.4e-10 / 1.6e-8
}
CHAOTIC_BAND: dict[tuple[str, str], tuple[float, float]] = {}


def action_deviation(ctrl, reference) -> float:
    """The largest difference of ``ctrl``'s torques from the recorded ones, x the torque limit."""
    from fuzzygym.baselines.publish import reference_torques

    decided, held = reference_torques(ctrl, reference["observations"], reference["sequence_observations"])
    limit = reference["torque_limit"]
    return max(
        float(np.max(np.abs(decided - reference["torques"]) / limit)),
        float(np.max(np.abs(held - reference["sequence_torques"]) / limit)),
    )


def load_reference(directory: Path):
    with np.load(directory / "reference_actions.npz", allow_pickle=False) as data:
        return {key: data[key] for key in data.files}


@pytest.mark.parametrize(("task", "algo"), SHIPPED_MODELS)
def test_shipped_models_act_as_recorded(task, algo):
    directory = REPO_MODELS_DIR / task / algo
    reference = load_reference(directory)
    assert reference["observations"].shape[0] == 64 and reference["sequence_observations"].shape[0] == 32
    assert str(reference["recorded_on"])
    ctrl = controllers.make(algo.removesuffix(ROBUST_SUFFIX), task, model=directory)
    assert action_deviation(ctrl, reference) <= ACTION_TOLERANCE


def _scaled_weights(ctrl, directory):
    import torch

    with torch.no_grad():
        for parameter in ctrl.model.policy.parameters():
            parameter.mul_(1 + 1e-4)
    return ctrl


def _swapped_features(ctrl, directory):
    trig, n = ctrl.features, len(ctrl.features.angles)

    class Swapped:  # cos and sin of the wrapped angles in each other's place
        features = trig.features

        def __call__(self, observation):
            f = trig(observation)
            return np.concatenate([f[..., n : 2 * n], f[..., :n], f[..., 2 * n :]], axis=-1)

    ctrl.features = Swapped()
    return ctrl


def _edited_copy(directory, tmp_path, config_change=None, statistics_change=None):
    copy = tmp_path / "model"
    shutil.copytree(directory, copy)
    if config_change:
        config = yaml.safe_load((copy / "config.yaml").read_text())
        config_change(config["hyperparams"])
        (copy / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    if statistics_change:
        with np.load(copy / "best_normalization.npz") as data:
            stats = {key: data[key] for key in data.files}
        statistics_change(stats)
        np.savez(copy / "best_normalization.npz", **stats)
    return copy


WRONG = {
    "weights x (1 + 1e-4)": lambda ctrl, directory, tmp_path: _scaled_weights(ctrl, directory),
    "cos/sin features swapped": lambda ctrl, directory, tmp_path: _swapped_features(ctrl, directory),
    "normalisation variance 1 % off": lambda ctrl, directory, tmp_path: controllers.make(
        "ppo",
        TASK,
        model=_edited_copy(directory, tmp_path, statistics_change=lambda s: s.update(var=s["var"] * 1.01)),
    ),
    "normalisation mean off by 1 % of a std": lambda ctrl, directory, tmp_path: controllers.make(
        "ppo",
        TASK,
        model=_edited_copy(
            directory,
            tmp_path,
            statistics_change=lambda s: s.update(mean=s["mean"] + 0.01 * np.sqrt(s["var"])),
        ),
    ),
    "frame skip 4 -> 3": lambda ctrl, directory, tmp_path: controllers.make(
        "ppo", TASK, model=_edited_copy(directory, tmp_path, config_change=lambda h: h.update(frame_skip=3))
    ),
    "frame skip 4 -> 5": lambda ctrl, directory, tmp_path: controllers.make(
        "ppo", TASK, model=_edited_copy(directory, tmp_path, config_change=lambda h: h.update(frame_skip=5))
    ),
}


@pytest.mark.parametrize("change", list(WRONG))
def test_a_model_that_acts_differently_fails_the_action_check(change, tmp_path):
    directory = REPO_MODELS_DIR / TASK / "ppo"
    reference = load_reference(directory)
    ctrl = WRONG[change](controllers.make("ppo", TASK, model=directory), directory, tmp_path)
    assert action_deviation(ctrl, reference) > 5 * ACTION_TOLERANCE


def test_a_model_without_its_normalisation_statistics_is_refused(tmp_path):
    directory = REPO_MODELS_DIR / TASK / "ppo"
    missing = tmp_path / "missing"
    shutil.copytree(directory, missing)
    (missing / "best_normalization.npz").unlink()
    with pytest.raises(
        ValueError, match=re.escape("says normalize: true but best_normalization.npz is missing")
    ):
        controllers.make("ppo", TASK, model=missing)
    extra = tmp_path / "extra"  # statistics beside a model whose config says it trained without them
    shutil.copytree(directory, extra)
    config = yaml.safe_load((extra / "config.yaml").read_text())
    config["hyperparams"]["normalize"] = False
    (extra / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    with pytest.raises(
        ValueError, match=re.escape("says normalize: false but best_normalization.npz is there")
    ):
        controllers.make("ppo", TASK, model=extra)


@pytest.mark.slow
@pytest.mark.parametrize(("task", "algo"), SHIPPED_MODELS)
def test_shipped_models_reproduce_their_recorded_evaluation(task, algo):
    directory = REPO_MODELS_DIR / task / algo
    config = yaml.safe_load((directory / "config.yaml").read_text())
    assert config["command"].startswith("python scripts/train_baseline.py") and config["wall_seconds"] > 0
    ctrl = controllers.make(algo.removesuffix(ROBUST_SUFFIX), task, model=directory)
    score = evaluate_returns(ctrl, config["seed"], len(config["evaluation"]["seeds"]))
    assert score["success_rate"] == config["evaluation"]["success_rate"]
    if (task, algo) in CHAOTIC_BAND:
        low, high = CHAOTIC_BAND[task, algo]
        assert low <= config["evaluation"]["mean_return"] <= high
        assert low <= score["mean_return"] <= high
    else:
        tolerance = EPISODE_TOLERANCE[task, algo]
        assert score["mean_return"] == pytest.approx(config["evaluation"]["mean_return"], rel=tolerance)


def test_the_leaderboard_has_a_row_for_every_shipped_model():
    from fuzzygym.leaderboard.schedule import jobs_for_all

    jobs = jobs_for_all("robust")
    shipped = [(p.parent.name, p.parent.parent.name) for p in REPO_MODELS_DIR.glob("*/*/config.yaml")]
    assert set(SHIPPED_MODELS) <= {(task, name) for name, task in shipped}
    assert ("sac-lqr", "realaigym-pendubot") in shipped  # the caught swing-ups (lazily registered) too
    for name, task in shipped:  # <controller>-robust: the one trained on the suite's worlds
        controller = name.removesuffix(ROBUST_SUFFIX)
        assert (controller, task, "robust" if controller != name else "trained", "robust") in jobs
    assert not [
        job for job in jobs if job[0] == "ppo" and job[2] not in ("trained", "robust")
    ]  # no paper set


@pytest.mark.parametrize("config_path", sorted((ROOT / "models").glob("*/*/config.yaml")), ids=str)
def test_each_shipped_model_was_trained_with_its_entry_of_the_zoo_files(config_path):
    """One source: each shipped model's recorded hyperparameters are its task's entry of
    ``baselines/hyperparams/<algo>.yml`` (rl-zoo3's format) translated into the flat form, bit
    for bit (models trained before ``frame_stack`` existed record none: 1)."""
    config = yaml.safe_load(config_path.read_text())
    kind = (config.get("worlds") or {}).get("kind", "nominal")
    recorded = {"frame_stack": 1, **config["hyperparams"]}
    assert hp.load(config["algo"], config["task"], worlds=kind) == recorded
