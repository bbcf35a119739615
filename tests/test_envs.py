"""The Gymnasium environments: the libraries' own checkers, determinism, batching, episode ends."""

import pickle
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

from fuzzygym.envs import TASKS, TaskSimulator, configure, get_task

IDS = sorted(task.env_id for task in TASKS.values())
EXPECTED_IDS = {
    "hpend-step": "fuzzygym/HorizontalPendulumStep-v1",
    "vpend-step": "fuzzygym/VerticalPendulumStep-v1",
    "vpend-gerber": "fuzzygym/VerticalPendulumGerber-v1",
    "dr106-step": "fuzzygym/DR106Step-v1",
    "pendubot-swingup": "fuzzygym/PendubotSwingup-v1",
    "pendubot-balance": "fuzzygym/PendubotBalance-v1",
    "pendubot-track": "fuzzygym/PendubotTrack-v1",
    "realaigym-pendubot": "fuzzygym/RealAIGymPendubot-v2",
    "realaigym-pendubot-a0": "fuzzygym/RealAIGymPendubotA0-v1",
}


def rollout(env, actions, seed=0, options=None):
    obs, info = env.reset(seed=seed, options=options)
    observations, rewards = [obs], []
    for action in actions:
        obs, reward, terminated, truncated, info = env.step(action)
        observations.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            break
    return np.array(observations), np.array(rewards), info


def test_every_task_is_registered_under_its_id():
    assert {name: task.env_id for name, task in TASKS.items()} == EXPECTED_IDS
    for env_id in EXPECTED_IDS.values():
        assert env_id in gym.registry


@pytest.mark.parametrize("env_id", IDS)
def test_gymnasium_env_checker(env_id):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the checker's warnings count as failures here
        gym_check_env(gym.make(env_id, render_mode="rgb_array").unwrapped)


@pytest.mark.parametrize("env_id", IDS)
def test_sb3_env_checker(env_id):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sb3_check_env(gym.make(env_id).unwrapped, warn=True)


@pytest.mark.parametrize("env_id", IDS)
def test_observation_is_state_and_reference(env_id):
    env = gym.make(env_id)
    task = env.unwrapped.task
    obs, info = env.reset(seed=3)
    d = task.n_dof
    assert obs.dtype == np.float32 and obs.shape == (4 * d,)
    np.testing.assert_allclose(obs[: 2 * d], info["state"], rtol=1e-6, atol=1e-6)
    ref_pos, ref_vel = task.reference.at(0.0)
    np.testing.assert_allclose(obs[2 * d : 3 * d], ref_pos, rtol=1e-6)
    np.testing.assert_allclose(obs[3 * d :], ref_vel, rtol=1e-6, atol=1e-6)
    obs, _, _, _, info = env.step(env.action_space.sample())
    assert info["time"] == pytest.approx(task.control_period)
    assert set(info) >= {"state", "torque", "time", "diverged", "in_goal"}


def test_same_seed_same_episode_and_different_seed_differs():
    env = gym.make("fuzzygym/PendubotBalance-v1")
    actions = np.random.default_rng(0).uniform(-1, 1, (300, 1)).astype(np.float32)
    a, ra, _ = rollout(env, actions, seed=11)
    b, rb, _ = rollout(env, actions, seed=11)
    c, _, _ = rollout(env, actions, seed=12)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(ra, rb)
    assert not np.allclose(a[0], c[0])


def test_reset_state_option_sets_the_start_exactly():
    env = gym.make("fuzzygym/DR106Step-v1")
    start = [0.1, -0.2, 0.3, 0.0, 0.5, -0.5]
    _obs, info = env.reset(seed=0, options={"state": start})
    np.testing.assert_array_equal(info["state"], start)
    assert info["time"] == 0.0


def test_action_is_clipped_and_scaled_to_the_torque_limit():
    env = gym.make("fuzzygym/DR106Step-v1")
    env.reset(seed=0)
    _, _, _, _, info_big = env.step(np.array([5.0, -3.0, 0.5], dtype=np.float32))
    np.testing.assert_allclose(info_big["torque"], [500.0, -500.0, 75.0])
    env.reset(seed=0)
    env2 = gym.make("fuzzygym/DR106Step-v1")
    env2.reset(seed=0)
    a = env.step(np.array([5.0, -3.0, 0.5]))[0]
    b = env2.step(np.array([1.0, -1.0, 0.5]))[0]
    np.testing.assert_array_equal(a, b)


def test_horizon_truncates_the_episode_with_a_success_flag():
    env = gym.make("fuzzygym/HorizontalPendulumStep-v1", horizon=1.0)
    _obs, info = env.reset(seed=0)
    steps = 0
    while True:
        _obs, _reward, terminated, truncated, info = env.step(np.zeros(1, dtype=np.float32))
        steps += 1
        if terminated or truncated:
            break
    assert truncated and not terminated and steps == 20
    assert info["is_success"] is False  # never moved towards the 1 rad reference


def test_holding_the_goal_counts_as_success():
    env = gym.make("fuzzygym/HorizontalPendulumStep-v1", horizon=2.0)
    env.reset(options={"state": [1.0, 0.0]})  # start on the reference, at rest
    for _ in range(40):
        _, reward, _terminated, truncated, info = env.step(np.zeros(1))
    assert truncated and info["is_success"] is True and info["in_goal"] is True
    assert reward == pytest.approx(env.unwrapped.task.control_period)  # closeness 1, no action


def test_divergence_ends_the_episode_with_a_flag_not_an_exception():
    env = gym.make("fuzzygym/VerticalPendulumStep-v1", initial_state=[0.0, 199.0], termination_error=None)
    env.reset(seed=0)
    for _ in range(100):
        obs, reward, terminated, truncated, info = env.step(np.ones(1))
        if terminated:
            break
    assert terminated and not truncated
    assert info["diverged"] is True and info["is_success"] is False
    assert reward == -env.unwrapped.task.divergence_penalty
    assert env.observation_space.contains(obs)


def test_non_finite_state_counts_as_diverged():
    env = gym.make("fuzzygym/PendubotBalance-v1")
    env.reset(seed=0)
    env.unwrapped.sim.params[0, 0] = np.nan  # a broken plant, as a robustness study might make
    obs, _reward, terminated, _truncated, info = env.step(np.zeros(1))
    assert terminated and info["diverged"] and np.all(np.isfinite(obs))


def test_keyword_arguments_override_the_task():
    env = gym.make("fuzzygym/HorizontalPendulumStep-v1", params={"J": 6.58}, horizon=3.0, control_period=0.01)
    task = env.unwrapped.task
    assert task.horizon == 3.0 and task.control_period == 0.01 and task.horizon_steps == 300
    assert env.unwrapped.sim.plant_params.J == 6.58
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.ones(1))
    # J th'' = 150 in-oz for 0.01 s from rest: th = 150 / 6.58 * 0.01**2 / 2
    assert info["state"][0] == pytest.approx(150 / 6.58 * 0.01**2 / 2, rel=1e-12)


def test_render_returns_an_image_of_the_links():
    env = gym.make("fuzzygym/PendubotSwingup-v1", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    env.step(np.ones(1))
    for _ in range(100):
        env.step(np.ones(1))
    assert not np.array_equal(frame, env.render())


@pytest.mark.parametrize("env_id", IDS)
def test_batched_environment_agrees_with_single_environments(env_id):
    n, steps, seed = 4, 60, 5
    vec = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point")
    rng = np.random.default_rng(1)
    actions = rng.uniform(-1.2, 1.2, (steps, n, *vec.single_action_space.shape))
    obs, _ = vec.reset(seed=seed)
    batched = [obs]
    batched_rewards = []
    for a in actions:
        obs, reward, _terminated, _truncated, _info = vec.step(a)
        batched.append(obs)
        batched_rewards.append(reward)
    batched = np.array(batched)
    batched_rewards = np.array(batched_rewards)
    for i in range(n):
        single = gym.make(env_id)
        obs_i, rewards_i, _ = rollout(single, actions[:, i], seed=seed + i)
        length = len(rewards_i)  # to the end of the first episode (the batch then resets the copy)
        np.testing.assert_array_equal(batched[: length + 1, i], obs_i)
        np.testing.assert_array_equal(batched_rewards[:length, i], rewards_i)


def test_batched_environment_autoresets_on_the_next_step():
    vec = gym.make_vec(
        "fuzzygym/PendubotBalance-v1", num_envs=3, vectorization_mode="vector_entry_point", horizon=0.02
    )
    first, _ = vec.reset(seed=0)
    for _ in range(4):
        obs, reward, _terminated, truncated, info = vec.step(np.zeros((3, 1)))
    assert truncated.all() and info["_is_success"].all()
    obs, reward, _terminated, truncated, info = vec.step(np.zeros((3, 1)))
    assert not truncated.any() and np.all(reward == 0)
    np.testing.assert_array_equal(info["time"], 0.0)
    assert not np.array_equal(obs, first)  # fresh draws from each sub-environment's generator


@pytest.mark.parametrize("observation", ["state", "rl"])
def test_batched_environment_passes_the_vector_checks(observation):
    vec = gym.make_vec(
        "fuzzygym/DR106Step-v1", num_envs=8, vectorization_mode="vector_entry_point", observation=observation
    )
    single = gym.make("fuzzygym/DR106Step-v1", observation=observation)
    assert vec.single_observation_space == single.observation_space
    obs, info = vec.reset(seed=0)
    assert obs.dtype == np.float32
    assert vec.observation_space.contains(obs)
    obs, reward, terminated, truncated, info = vec.step(vec.action_space.sample())
    assert vec.observation_space.contains(obs)
    assert reward.shape == terminated.shape == truncated.shape == (8,)
    assert info["state"].shape == (8, 6) and info["_state"].all()
    assert vec.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP


@pytest.mark.parametrize(
    ("env_id", "observation"),
    [
        ("fuzzygym/PendubotBalance-v1", "state"),
        ("fuzzygym/DR106Step-v1", "state"),
        ("fuzzygym/PendubotTrack-v1", "rl"),
    ],
)
def test_environment_pickles_and_the_copy_steps_to_the_last_bit(env_id, observation):
    env = gym.make(env_id, observation=observation)
    env.reset(seed=2)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (60, *env.action_space.shape))
    for a in actions[:20]:
        env.step(a)
    copy = pickle.loads(pickle.dumps(env))
    for a in actions[20:]:
        expected, got = env.step(a), copy.step(a)
        np.testing.assert_array_equal(got[0], expected[0])
        assert got[1:4] == expected[1:4]


@pytest.mark.parametrize(
    ("task", "overrides"),
    [
        ("pendubot-track", {"substeps": 3, "torque_limit": (7.5,)}),  # a sinusoid, wrapped joints
        ("dr106-step", {"substeps": 2, "horizon": 3.0}),  # three joints, three actuators
    ],
)
def test_the_kernels_record_holds_the_tasks_configuration(task, overrides):
    """Field by field against the task itself, so that a field filled from the wrong setting
    (or a new one left out here) fails; the simulator's attributes read the same memory."""
    spec = configure(task, **overrides)
    sim = TaskSimulator(spec, 3)
    d, m = sim.plant.n_dof, sim.plant.n_actuated
    ref = spec.reference
    h = spec.control_period / spec.substeps
    expected = {
        "w_act": spec.action_weight or (0.0,) * m,
        "h": h,
        "substeps": spec.substeps,
        "dt": h * spec.substeps,
        "horizon_steps": spec.horizon_steps,
        "ref_offset": ref.offset,
        "ref_amplitude": ref.amplitude or (0.0,) * d,
        "omega": 2.0 * np.pi * ref.frequency,
        "ref_phase": ref.phase or (0.0,) * d,
        "w_pos": np.asarray(spec.position_weight or (1.0,) * d) / sum(spec.position_weight or (1.0,) * d),
        "inv_reach": [
            1.0 / (r if np.isfinite(r) else np.pi) for r in spec.termination_error or (np.inf,) * d
        ],
        "goal_pos_tol": spec.goal_position_tolerance,
        "goal_vel_tol": spec.goal_velocity_tolerance,
        "hold_time": spec.hold_time,
        "bonus": spec.success_bonus,
        "penalty": spec.divergence_penalty,
        "region": spec.termination_error or (np.inf,) * d,
        "pos_bound": spec.position_bound,
        "vel_bound": spec.velocity_bound,
        "obs_high": spec.position_bound + spec.velocity_bound + spec.position_bound + spec.velocity_bound,
        "wrap": spec.wrap or (False,) * d,
    }
    record = sim.config[0]
    assert sim.config.shape == (1,)
    assert set(record.dtype.names) == set(expected)
    for name, value in expected.items():
        np.testing.assert_array_equal(record[name], np.asarray(value, dtype=np.float64), err_msg=name)
    assert record.dtype["wrap"].base == np.uint8  # numba takes no nested bool field
    for name in ("ref_offset", "w_pos", "goal_vel_tol", "obs_high", "wrap"):
        assert np.shares_memory(getattr(sim, name), sim.config), name
    # each copy's torque of a full action, the task's until a batch gives a copy its own
    np.testing.assert_array_equal(sim.torque_limits, np.tile(spec.torque_limit, (3, 1)))
    assert sim.wrap.dtype == np.bool_ and sim.h == h and type(sim.omega) is float


def test_the_changed_realaigym_task_has_a_new_id_and_says_what_changed():
    """realaigym-pendubot changed (the reference's exact parameters, scored on v2 only): its id
    is v2, Gymnasium refuses the old one naming the new, and its Version History says why;
    the A.0 task, new with the change, stays v1 without that entry."""
    with pytest.raises(gym.error.DeprecatedEnv, match="fuzzygym/RealAIGymPendubot-v2"):
        gym.make("fuzzygym/RealAIGymPendubot-v1")
    c1, a0 = get_task("realaigym-pendubot"), get_task("realaigym-pendubot-a0")
    assert c1.env_id.endswith("-v2") and "- v2: the plant's parameters" in c1.version_history()
    assert a0.env_id.endswith("-v1") and "- v2" not in a0.version_history()
    assert "### Version History\n\n- v2: the plant's parameters" in gym.make(c1.env_id).unwrapped.__doc__
