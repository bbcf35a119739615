"""The learned swing-up caught by LQR (``sac-lqr``, :mod:`fuzzygym.baselines.catch`): the switch,
the training wrapper, the composite controller and its shipped models."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from fuzzygym import controllers
from fuzzygym.baselines.catch import CAUGHT_CONTROLLERS, Catch, CatchEnv, catch_parameters
from fuzzygym.baselines.features import ActionRepeat, PolicyFeatures
from fuzzygym.baselines.policy import ALGORITHM_CONTROLLERS, REPO_MODELS_DIR, find_model
from fuzzygym.baselines.publish import reference_torques
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import get_task
from fuzzygym.leaderboard import protocol

TASKS = ("pendubot-swingup", "realaigym-pendubot", "realaigym-pendubot-a0")
# (task, directory): each caught swing-up shipped, trained on the nominal plant and on the suite's worlds
SHIPPED = [(task, name) for task in TASKS for name in ("sac-lqr", "sac-lqr-robust")]


def default_catch(task: str) -> Catch:
    spec = get_task(task)
    return Catch(spec, {p.name: p.default for p in catch_parameters(spec)})


def near_goal(catch: Catch, fraction: float) -> np.ndarray:
    """A state on the ellipsoid ``x~^T S x~ = fraction * rho`` about the goal."""
    direction = np.array([0.3, -0.2, 1.0, -1.0])
    direction *= np.sqrt(fraction * catch.rho / (direction @ catch.S @ direction))
    return catch.x_goal + direction


@pytest.mark.parametrize("task", TASKS)
def test_the_switch_catches_in_the_basin_holds_on_and_releases_past_release_rho(task):
    catch = default_catch(task)
    assert not catch.update(np.asarray(get_task(task).initial_state))  # hanging: the policy acts
    assert catch.update(near_goal(catch, 0.5)) and catch.catches == 1
    assert catch.update(near_goal(catch, 0.99 * catch.release))  # inside release * rho: held
    assert not catch.update(near_goal(catch, 1.01 * catch.release))  # past it: released
    assert not catch.update(near_goal(catch, 2.0))  # outside rho again: no new catch
    assert catch.update(near_goal(catch, 0.9)) and catch.catches == 2
    x = near_goal(catch, 0.5)
    np.testing.assert_allclose(catch.torque(x), catch.u0 - catch.K @ (x - catch.x_goal))
    # a whole turn of either link is the same state
    turned = x + np.array([2 * np.pi, -2 * np.pi, 0, 0])
    assert catch.cost(turned) == pytest.approx(catch.cost(x))


def test_catch_env_runs_the_lqr_to_the_horizon_as_one_transition_with_the_env_reward():
    task = "realaigym-pendubot"
    catch = default_catch(task)
    start = near_goal(catch, 0.1)
    env = PolicyFeatures(CatchEnv(FuzzyGymEnv(task, horizon=2.0), catch, frame_skip=5), "trig")
    env.reset(seed=0, options={"state": start})
    obs, reward, terminated, truncated, info = env.step(np.array([1.0], dtype=np.float32))
    assert terminated and not truncated  # held to the horizon: nothing is bootstrapped
    assert info["lqr_steps"] == env.unwrapped.task.horizon_steps
    assert info["is_success"]
    # the same episode with the LQR alone, on the plain environment, reading the observation's
    # state as the controller does: the same rewards
    plain = FuzzyGymEnv(task, horizon=2.0)
    seen, _ = plain.reset(seed=0, options={"state": start})
    limit, total, done = np.asarray(plain.task.torque_limit), 0.0, False
    while not done:
        state = np.asarray(seen[:4], dtype=np.float64)
        action = np.clip(catch.torque(state) / limit, -1, 1).astype(np.float32)
        seen, r, term, trunc, info = plain.step(action)
        total, done = total + r, term or trunc
    assert reward == pytest.approx(total, rel=1e-12)
    assert obs.shape == PolicyFeatures(plain, "trig").observation_space.shape


@pytest.mark.parametrize("task", TASKS)
def test_catch_env_outside_the_basin_is_the_action_repeat(task):
    ours = PolicyFeatures(CatchEnv(FuzzyGymEnv(task), default_catch(task), frame_skip=4), "trig")
    theirs = ActionRepeat(PolicyFeatures(FuzzyGymEnv(task), "trig"), 4)
    a, _ = ours.reset(seed=3)
    b, _ = theirs.reset(seed=3)
    for action in (0.7, -1.0, 0.2):
        act = np.array([action], dtype=np.float32)
        a, ra, *_, ia = ours.step(act)
        b, rb, *_, ib = theirs.step(act)
        np.testing.assert_array_equal(a, b)
        assert ra == rb and ia["lqr_steps"] == 0 and ia["time"] == ib["time"]


def test_random_starts_draw_training_starts_and_leave_a_named_state_alone():
    task = "pendubot-swingup"
    env = CatchEnv(FuzzyGymEnv(task), default_catch(task), 4, random_starts=1.0)
    _, first = env.reset(seed=5)
    _, again = env.reset(seed=5)
    _, other = env.reset()
    np.testing.assert_array_equal(first["state"], again["state"])  # seeded
    assert not np.allclose(first["state"], get_task(task).initial_state)
    assert not np.allclose(other["state"], first["state"]) and np.all(np.abs(other["state"][2:]) <= 2.0)
    _, named = env.reset(seed=5, options={"state": [0.1, 0.0, 0.0, 0.0]})
    np.testing.assert_array_equal(named["state"], [0.1, 0.0, 0.0, 0.0])
    plain = CatchEnv(FuzzyGymEnv(task), default_catch(task), 4)
    np.testing.assert_array_equal(plain.reset(seed=5)[1]["state"], get_task(task).initial_state)


def test_sac_lqr_is_a_lazily_registered_learned_controller_of_the_swingups():
    assert "sac-lqr" in controllers.registry.names()
    cls = controllers.get_controller("sac-lqr")
    assert cls is CAUGHT_CONTROLLERS["sac-lqr"] and protocol.is_learned("sac-lqr")
    assert set(cls.supported_tasks) == set(TASKS)
    with pytest.raises(ValueError, match="does not support task"):
        controllers.make("sac-lqr", "pendubot-balance")


@pytest.mark.parametrize("task", TASKS)
def test_the_composite_acts_with_its_policy_outside_and_its_lqr_inside_the_basin(task):
    ctrl = controllers.make("sac-lqr", task)  # the shipped model (or a newer run of yours)
    policy = ALGORITHM_CONTROLLERS["sac"](task, model=ctrl.model_path)
    env = FuzzyGymEnv(task)
    hanging, _ = env.reset(seed=0)
    np.testing.assert_array_equal(ctrl.act(hanging), policy.act(hanging))
    assert not ctrl.lqr_active
    top, _ = env.reset(options={"state": near_goal(ctrl.catch, 0.5)})
    x = np.asarray(top[:4], dtype=np.float64)
    np.testing.assert_allclose(ctrl.act(top), ctrl.catch.u0 - ctrl.catch.K @ ctrl.catch.error(x))
    assert ctrl.lqr_active
    # released far from the goal: the policy decides afresh (no held action from before)
    policy.reset()
    np.testing.assert_array_equal(ctrl.act(hanging), policy.act(hanging))
    assert not ctrl.lqr_active
    # the catch's parameters are those the model was trained with, unless given
    trained = yaml.safe_load((ctrl.model_path.parent / "config.yaml").read_text())["catch"]
    assert ctrl.params["rho"] == trained["rho"]
    assert controllers.make("sac-lqr", task, rho=1.5).catch.rho == 1.5


@pytest.mark.parametrize(("task", "name"), SHIPPED)
def test_shipped_sac_lqr_models_act_as_recorded(task, name):
    directory = REPO_MODELS_DIR / task / name
    assert find_model(task, "sac-lqr", robust=name.endswith("-robust")) is not None
    config = yaml.safe_load((directory / "config.yaml").read_text())
    assert config["controller"] == "sac-lqr" and config["algo"] == "sac" and config["wall_seconds"] <= 1800
    with np.load(directory / "reference_actions.npz", allow_pickle=False) as data:
        reference = {key: data[key] for key in data.files}
    policy = ALGORITHM_CONTROLLERS["sac"](task, model=directory)
    decided, held = reference_torques(policy, reference["observations"], reference["sequence_observations"])
    limit = reference["torque_limit"]
    assert np.abs(decided - reference["torques"]).max() <= 1e-5 * limit.max()
    assert np.abs(held - reference["sequence_torques"]).max() <= 1e-5 * limit.max()


@pytest.mark.slow
@pytest.mark.parametrize(("task", "name"), SHIPPED)
def test_sac_lqr_swings_up_on_the_leaderboard_seeds(task, name):
    records = protocol.evaluate("sac-lqr", task, "robust" if name.endswith("-robust") else "trained")
    success = np.mean([r.metrics["success"] for r in records])
    assert success >= 0.8
    if task == "realaigym-pendubot":
        assert all(np.isfinite(r.metrics["score_v2"]) for r in records)


@pytest.mark.slow
def test_train_catch_end_to_end(tmp_path):
    from fuzzygym.baselines.catch import publish_catch, train_catch
    from fuzzygym.baselines.train import TrainConfig

    config = TrainConfig(
        task="pendubot-swingup",
        algo="sac",
        timesteps=300,
        n_envs=1,
        overrides={"learning_starts": 100, "batch_size": 32},
        eval_freq=300,
        eval_episodes=1,
        checkpoints=0,
        save_dir=str(tmp_path / "runs"),
        progress=False,
    )
    result = train_catch(config, {"rho": 4.0}, score_episodes=1)
    assert result.model_dir == tmp_path / "runs" / "pendubot-swingup" / "sac-lqr" / "0"
    settings = yaml.safe_load((result.model_dir / "config.yaml").read_text())
    assert settings["controller"] == "sac-lqr" and settings["catch"]["rho"] == 4.0
    assert settings["status"] == "finished" and len(settings["evaluation"]["seeds"]) == 1
    target = publish_catch(result.model_dir, tmp_path / "models")
    assert (target / "reference_actions.npz").is_file()
    ctrl = controllers.make("sac-lqr", "pendubot-swingup", model=target)
    assert ctrl.catch.rho == 4.0
    with pytest.raises(ValueError, match="trained with one of"):
        train_catch(TrainConfig(task="pendubot-swingup", algo="a2c"))


def test_train_baseline_catch_refuses_what_it_cannot_do_in_one_line(tmp_path):
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parent.parent / "scripts" / "train_baseline.py"

    def run(*args):
        return subprocess.run([sys.executable, str(script), *args], capture_output=True, text=True)

    wrong_task = run("--task", "dr106-step", "--algo", "sac", "--catch", "--save-dir", str(tmp_path))
    assert wrong_task.returncode == 2
    assert f"sac-lqr supports {list(TASKS)}, not dr106-step" in wrong_task.stderr
    nothing = run(
        "--task", "pendubot-swingup", "--algo", "sac", "--catch", "--publish", "--save-dir", str(tmp_path)
    )
    assert nothing.returncode == 2 and "no finished sac-lqr run on nominal worlds under" in nothing.stderr
    assert "Traceback" not in wrong_task.stderr + nothing.stderr
    assert not any(tmp_path.iterdir())  # nothing was written
