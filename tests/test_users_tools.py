"""The tools users already run, with the environments: Gymnasium's time limits and time-aware
wrappers, sb3-contrib's TimeFeatureWrapper, RecordVideo at real time, pygame's human window."""

from __future__ import annotations

import sys

import gymnasium as gym
import numpy as np
import pytest

import fuzzygym.envs  # noqa: F401  (registers the ids)
from fuzzygym.envs import TASKS


@pytest.mark.parametrize("name", sorted(TASKS))
def test_each_id_registers_its_episode_length_and_truncates_where_it_always_did(name):
    """``spec.max_episode_steps`` is the horizon in control periods, and with Gymnasium's
    TimeLimit the episode ends on the very step (and with the same flags) as without it."""
    task = TASKS[name]
    limited = gym.make(task.env_id)
    bare = gym.make(task.env_id, max_episode_steps=-1)  # no TimeLimit: the env's own end
    assert limited.spec.max_episode_steps == task.horizon_steps == round(task.horizon / task.control_period)
    assert bare.spec.max_episode_steps is None
    ends = []
    for env in (limited, bare):
        env.reset(seed=3)
        zero = np.zeros(env.action_space.shape, dtype=np.float32)
        steps, done = 0, (False, False)
        while not any(done):
            _, _, *done, _ = env.step(zero)
            steps += 1
        ends.append((steps, tuple(done)))
    assert ends[0] == ends[1]
    assert ends[0][1][1] == (ends[0][0] == task.horizon_steps)  # truncated exactly at the horizon


def test_time_aware_wrappers_read_the_true_length():
    """TimeAwareObservation needs spec.max_episode_steps (it raised before); sb3-contrib's
    TimeFeatureWrapper takes it as its horizon instead of assuming 1,000 steps, so its feature
    stays inside the observation space over the 2,000-step swing-up."""
    from gymnasium.wrappers import TimeAwareObservation
    from sb3_contrib.common.wrappers import TimeFeatureWrapper

    aware = TimeAwareObservation(gym.make("fuzzygym/PendubotSwingup-v1"))
    obs, _ = aware.reset(seed=0)
    assert obs.shape == (9,) and obs[-1] == 0
    featured = TimeFeatureWrapper(gym.make("fuzzygym/PendubotSwingup-v1"))
    assert featured._max_steps == 2000
    obs, _ = featured.reset(seed=0)
    done, zero = False, np.zeros(1, dtype=np.float32)
    while not done:
        obs, _, terminated, truncated, _ = featured.step(zero)
        assert featured.observation_space.contains(obs)
        done = terminated or truncated
    assert obs[-1] == pytest.approx(0.0, abs=1e-6)  # the feature falls from 1 to 0 at the end


def test_a_horizon_override_warns_that_the_time_limit_must_follow():
    with pytest.warns(UserWarning, match=r"runs 4000 steps with these overrides.*max_episode_steps=4000"):
        gym.make("fuzzygym/PendubotSwingup-v1", horizon=20.0)
    env = gym.make("fuzzygym/PendubotSwingup-v1", horizon=20.0, max_episode_steps=4000)
    assert env.spec.max_episode_steps == 4000 == env.unwrapped.task.horizon_steps


def test_a_recorded_episode_lasts_as_long_as_the_simulated_one(tmp_path):
    """RecordVideo writes a frame per step at ``render_fps`` = 1 / control period: half a
    second of the 500 Hz RealAIGym Pendubot is a 0.5 s video of 250 frames."""
    from gymnasium.wrappers import RecordVideo
    from moviepy import VideoFileClip

    env = gym.make(
        "fuzzygym/RealAIGymPendubot-v2", render_mode="rgb_array", horizon=0.5, max_episode_steps=250
    )
    assert env.metadata["render_fps"] == 500.0
    env = RecordVideo(env, str(tmp_path), episode_trigger=lambda k: True, disable_logger=True)
    env.reset(seed=0)
    done = False
    while not done:
        _, _, terminated, truncated, _ = env.step(np.zeros(1, dtype=np.float32))
        done = terminated or truncated
    env.close()
    (video,) = tmp_path.glob("*.mp4")
    clip = VideoFileClip(str(video))
    assert clip.duration == pytest.approx(0.5, abs=0.01) and clip.fps == 500.0
    clip.close()


def test_the_human_window_runs_at_real_time_and_says_which_extra_it_needs(monkeypatch):
    """``render_mode="human"`` opens a pygame window (a dummy display here) showing every k-th
    step at 50 frames per simulated second; without pygame, a one-line error names the extra."""
    import time

    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    env = gym.make("fuzzygym/PendubotBalance-v1", render_mode="human", horizon=0.4, max_episode_steps=80)
    window = env.unwrapped._window
    assert window.every == 4 and window.fps == pytest.approx(50.0)  # 5 ms periods: every 4th shown
    start = time.perf_counter()
    env.reset(seed=0)
    for _ in range(80):
        env.step(np.zeros(1, dtype=np.float32))
    assert time.perf_counter() - start >= 0.3  # paced to the 0.4 s simulated (the first frame free)
    env.close()
    monkeypatch.setitem(sys.modules, "pygame", None)
    with pytest.raises(gym.error.DependencyNotInstalled, match=r'pip install "fuzzygym\[human\]"'):
        gym.make("fuzzygym/PendubotBalance-v1", render_mode="human")


def test_the_batched_ids_truncate_where_a_time_limit_would():
    """gymnasium.make_vec passes max_episode_steps to the batched entry point: the copies end
    there when it comes before the horizon (as TimeLimit around one environment), else at it."""
    vec = gym.make_vec(
        "fuzzygym/DR106Step-v1", num_envs=2, vectorization_mode="vector_entry_point", max_episode_steps=3
    )
    vec.reset(seed=0)
    flags = [vec.step(np.zeros((2, 3)))[3].tolist() for _ in range(3)]
    assert flags == [[False, False], [False, False], [True, True]]
    assert vec.unwrapped.task.horizon_steps == 3
    full = gym.make_vec("fuzzygym/DR106Step-v1", num_envs=2, vectorization_mode="vector_entry_point")
    assert full.unwrapped.task.horizon_steps == TASKS["dr106-step"].horizon_steps  # the id's own


def test_a_controller_from_a_package_outside_the_project_is_tuned_and_ranked(tmp_path):
    """docs/examples/my_controllers (the walk-through's package), copied outside the project:
    ``tune.py --controller my_controllers.pd:MyPD`` tunes it and saves its set under a file
    name without the colon, ``leaderboard.py evaluate`` puts its tuned set on the board and
    ``show`` lists the row beside any other."""
    import os
    import shutil
    import subprocess
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    shutil.copytree(root / "docs" / "examples" / "my_controllers", tmp_path / "pkg" / "my_controllers")
    env = {**os.environ, "PYTHONPATH": str(tmp_path / "pkg"), "OMP_NUM_THREADS": "1"}
    spec = "my_controllers.pd:MyPD"

    def run(script, *args):
        done = subprocess.run(
            [sys.executable, str(root / "scripts" / script), *args],
            cwd=tmp_path,
            env=env,
            capture_output=True,
            text=True,
        )
        assert done.returncode == 0, done.stderr
        return done.stdout

    run(
        "tune.py",
        "--task",
        "hpend-step",
        "--controller",
        spec,
        "--trials",
        "8",
        "--no-plots",
        "--storage",
        "runs/my.db",
    )
    saved = tmp_path / "runs" / "tuned" / "hpend-step" / "my_controllers.pd.MyPD.yaml"
    assert saved.is_file()
    out = run("leaderboard.py", "evaluate", "--task", "hpend-step", "--controller", spec, "--params", "tuned")
    assert "my_controllers.pd:MyPD" in out and "tuned" in out
    assert "my_controllers.pd:MyPD" in run("leaderboard.py", "show")
    refused = subprocess.run(
        [sys.executable, str(root / "scripts" / "tune.py"), "--controller", "my_controllers.nope:MyPD"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
    )
    assert refused.returncode == 2 and "cannot import module 'my_controllers.nope'" in refused.stderr
    assert len(refused.stderr.strip().splitlines()) == 1


def test_a_study_names_its_values_for_optunas_plots_and_dashboard(tmp_path):
    """Optuna's plots and the dashboard label a value by the study's metric names: the tuned
    metric as written, a board's score as the cost told (``1 - score``)."""
    import optuna

    from fuzzygym.tuners.config import TuneConfig
    from fuzzygym.tuners.run import tune
    from fuzzygym.tuners.study import metric_names

    study = tune(
        TuneConfig(
            task="hpend-step", controller="fpd", trials=3, storage=str(tmp_path / "s.db"), progress=False
        )
    )
    assert study.metric_names == ["itae"]
    again = optuna.load_study(study_name=study.study_name, storage=f"sqlite:///{tmp_path / 's.db'}")
    assert again.metric_names == ["itae"]  # stored with the study
    assert metric_names(["v2", "robustness_v2", "itae+0.01*effort"]) == [
        "1 - v2",
        "1 - robustness_v2",
        "itae+0.01*effort",
    ]


def test_a_video_of_a_policy_that_repeats_its_action_stays_at_real_time(tmp_path):
    """Under ActionRepeat a frame is recorded per decision: its ``render_fps`` falls by the
    frame skip, so that 0.2 s of the Pendubot (40 periods, 10 decisions of 4) is a 0.2 s video."""
    from gymnasium.wrappers import RecordVideo
    from moviepy import VideoFileClip

    from fuzzygym.baselines.features import ActionRepeat

    env = ActionRepeat(gym.make("fuzzygym/PendubotBalance-v1", render_mode="rgb_array"), 4)
    assert env.metadata["render_fps"] == 50.0 and env.unwrapped.metadata["render_fps"] == 200.0
    env = RecordVideo(env, str(tmp_path), episode_trigger=lambda k: True, disable_logger=True)
    env.reset(seed=0)
    for _ in range(10):
        env.step(np.zeros(1, dtype=np.float32))
    env.close()
    (video,) = tmp_path.glob("*.mp4")
    clip = VideoFileClip(str(video))
    assert clip.duration == pytest.approx(0.2, abs=0.01)
    clip.close()


def _zoo_entries():
    import yaml

    from fuzzygym.baselines import hyperparams as hp

    for algo in hp.ALGORITHMS:
        table = yaml.safe_load((hp.HYPERPARAMS_DIR / f"{algo}.yml").read_text())
        yield from ((algo, key) for key in table if key in gym.registry)


@pytest.mark.parametrize(("algo", "env_id"), list(_zoo_entries()))
def test_rl_zoo3_builds_each_shipped_entry_as_fuzzygym_trains_it(algo, env_id, tmp_path, monkeypatch):
    """rl-zoo3's own ExperimentManager reads each entry of the shipped files and builds the model
    fuzzygym's training builds: the same observation (features), action repeat, normalisation,
    algorithm settings and network."""
    import argparse

    import torch
    from rl_zoo3.exp_manager import ExperimentManager
    from stable_baselines3.common.vec_env import VecNormalize

    from fuzzygym.baselines import hyperparams as hp
    from fuzzygym.baselines.features import PolicyFeatures
    from fuzzygym.envs.tasks import ENV_IDS

    monkeypatch.chdir(tmp_path)
    task = ENV_IDS[env_id]
    entry = hp.load(algo, task)
    manager = ExperimentManager(
        argparse.Namespace(), algo, env_id, str(tmp_path), n_timesteps=1, seed=0, verbose=0,
        eval_freq=-1, config=str(hp.HYPERPARAMS_DIR / f"{algo}.yml"),
    )  # fmt: skip
    model, _ = manager.setup_experiment()
    venv = model.get_env()
    assert venv.num_envs == entry["n_envs"]
    assert isinstance(venv, VecNormalize) == bool(entry["normalize"])
    expected = PolicyFeatures(gym.make(env_id), entry["features"]).observation_space
    assert model.observation_space.shape == expected.shape
    skips = venv.get_attr("frame_skip") if entry["frame_skip"] > 1 else [1] * venv.num_envs
    assert skips == [entry["frame_skip"]] * venv.num_envs
    for key, value in hp.algorithm_kwargs(entry, 1).items():
        if key in ("gamma", "learning_rate", "batch_size", "n_steps", "buffer_size", "tau", "n_epochs"):
            actual = getattr(model, key)
            assert (actual(1.0) if callable(actual) else actual) == value, key  # the zoo's schedules
    kwargs = entry["policy_kwargs"]
    activation = getattr(torch.nn, hp.TORCH_ACTIVATIONS[kwargs["activation_fn"]])
    layers = [m for m in model.policy.modules() if isinstance(m, torch.nn.Linear)]
    assert layers[0].out_features == kwargs["net_arch"][0]
    assert any(isinstance(m, activation) for m in model.policy.modules())
    if "log_std_init" in kwargs:
        assert torch.allclose(model.policy.log_std, torch.tensor(kwargs["log_std_init"]))
    venv.close()


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "pendubot-balance:\n  gamma: 0.9\n",
            "'pendubot-balance'.*Gymnasium id: 'fuzzygym/PendubotBalance-v1'",
        ),
        ("default:\n  frame_skip: 4\n", r"frame_skip is not a key .*ActionRepeat: \{frame_skip: 4\}"),
        (
            "default:\n  env_wrapper: [rl_zoo3.wrappers.HistoryWrapper]\n",
            "env_wrapper 'rl_zoo3.wrappers.Hist",
        ),
        (
            "default:\n  policy_kwargs: \"dict(net_arch=__import__('os').getcwd())\"\n",
            "is not a number, string",
        ),
    ],
    ids=["keyed by task name", "flat key", "unknown wrapper", "code in policy_kwargs"],
)
def test_a_hyperparameter_file_outside_the_zoos_format_is_refused_naming_its_spelling(
    text, message, tmp_path
):
    from fuzzygym.baselines import hyperparams as hp

    path = tmp_path / "hyperparams.yml"
    path.write_text(text)
    with pytest.raises(ValueError, match=message):
        hp.load("ppo", "pendubot-balance", path)


@pytest.mark.slow
def test_rl_zoo3_trains_and_enjoys_a_policy_from_the_shipped_file(tmp_path):
    """``python -m rl_zoo3.train`` on the shipped ppo.yml (a short budget: 2,048 decisions), then
    ``rl_zoo3.enjoy`` on its model: the episode's success flag reaches the zoo's report. (The
    full budget's policy holds the goal: the README's command, 100 % of 20 episodes.)"""
    import os
    import subprocess

    import yaml

    from fuzzygym.baselines import hyperparams as hp

    zoo = [sys.executable, "-m"]
    common = ["--algo", "ppo", "--env", "fuzzygym/PendubotBalance-v1", "--gym-packages", "fuzzygym.envs"]
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    train = subprocess.run(
        [*zoo, "rl_zoo3.train", *common, "-conf", str(hp.HYPERPARAMS_DIR / "ppo.yml"), "-n", "2048",
         "--seed", "0", "-f", str(tmp_path), "--eval-freq", "-1"],
        cwd=tmp_path, capture_output=True, text=True, timeout=300, env=env,
    )  # fmt: skip
    assert train.returncode == 0, train.stderr[-3000:]
    (saved,) = tmp_path.glob("ppo/*/fuzzygym-PendubotBalance-v1/config.yml")
    config = dict(yaml.unsafe_load(saved.read_text()))  # the zoo writes its settings as pairs
    assert {"fuzzygym.baselines.features.ActionRepeat": {"frame_skip": 4}} in config["env_wrapper"]
    enjoy = subprocess.run(
        [*zoo, "rl_zoo3.enjoy", *common, "-f", str(tmp_path), "--exp-id", "1", "--no-render",
         "--deterministic", "-n", "600"],
        cwd=tmp_path, capture_output=True, text=True, timeout=300, env=env,
    )  # fmt: skip
    assert enjoy.returncode == 0, enjoy.stderr[-3000:]
    assert "Success rate:" in enjoy.stdout
