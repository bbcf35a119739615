"""The ``observation="rl"`` option: the checkers, what it is a function of, batching, and the
default observation left as it was."""

import math
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

from fuzzygym.envs import TASKS, TaskSimulator
from fuzzygym.envs.observation import velocity_scale

IDS = sorted(task.env_id for task in TASKS.values())


def expected_rl(task, state, t):
    """The rl observation recomputed in numpy from the physical state and the time."""
    d = task.n_dof
    q, dq = state[:d], state[d:]
    ref_pos, ref_vel = task.reference.at(t)
    wrap = np.asarray(task.wrap or (False,) * d)
    e = q - ref_pos
    e = np.where(wrap, (e + math.pi) % (2 * math.pi) - math.pi, e)
    s = velocity_scale(task)
    trig = np.stack([np.cos(q), np.sin(q)], axis=-1).ravel()
    parts = [trig, e, dq / s, (dq - ref_vel) / s]
    _, amplitude, omega, _ = task.reference.arrays()
    if omega != 0 and np.any(amplitude != 0):
        parts.append([math.cos(omega * t), math.sin(omega * t)])
    return np.concatenate(parts)


def rollout(env, actions, seed):
    obs, info = env.reset(seed=seed)
    observations, infos, rewards = [obs], [info], []
    for action in actions:
        obs, reward, terminated, truncated, info = env.step(action)
        observations.append(obs)
        infos.append(info)
        rewards.append(reward)
        if terminated or truncated:
            break
    return np.array(observations), infos, np.array(rewards)


@pytest.mark.parametrize("env_id", IDS)
def test_gymnasium_env_checker(env_id):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the checker's warnings count as failures here
        gym_check_env(gym.make(env_id, observation="rl", render_mode="rgb_array").unwrapped)


@pytest.mark.parametrize("env_id", IDS)
def test_sb3_env_checker(env_id):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sb3_check_env(gym.make(env_id, observation="rl").unwrapped, warn=True)


@pytest.mark.parametrize("env_id", IDS)
def test_the_space_is_finite_float32_and_holds_every_observation(env_id):
    env = gym.make(env_id, observation="rl")
    space = env.observation_space
    task = env.unwrapped.task
    moving = task.reference.arrays()[2] != 0 and any(task.reference.amplitude or ())
    assert space.dtype == np.float32 and space.shape == (5 * task.n_dof + 2 * moving,)
    assert np.all(np.isfinite(space.high)) and np.array_equal(space.low, -space.high)
    rng = np.random.default_rng(0)
    obs, _ = env.reset(seed=0)
    for _ in range(200):  # random actions: some episodes diverge, which the box still holds
        assert space.contains(obs)
        obs, _, terminated, truncated, _ = env.step(rng.uniform(-1, 1, env.action_space.shape))
        if terminated or truncated:
            obs, _ = env.reset()


@pytest.mark.parametrize("env_id", IDS)
def test_the_rl_observation_is_a_function_of_the_state_and_time(env_id):
    env = gym.make(env_id, observation="rl")
    task = env.unwrapped.task
    actions = np.random.default_rng(2).uniform(-1, 1, (150, *env.action_space.shape))
    observations, infos, _ = rollout(env, actions, seed=4)
    for obs, info in zip(observations, infos):
        if info["diverged"]:
            continue  # then clipped into the box
        assert info["state"].dtype == np.float64 and info["state"].shape == (2 * task.n_dof,)
        np.testing.assert_allclose(obs, expected_rl(task, info["state"], info["time"]), rtol=1e-6, atol=1e-6)


def test_the_rl_and_state_observations_follow_the_same_physics():
    actions = np.random.default_rng(3).uniform(-1, 1, (200, 1))
    state_run = rollout(gym.make("fuzzygym/PendubotSwingup-v1"), actions, seed=1)
    rl_run = rollout(gym.make("fuzzygym/PendubotSwingup-v1", observation="rl"), actions, seed=1)
    np.testing.assert_array_equal(state_run[2], rl_run[2])
    for a, b in zip(state_run[1], rl_run[1]):
        np.testing.assert_array_equal(a["state"], b["state"])


@pytest.mark.parametrize("env_id", IDS)
def test_batched_copy_i_is_the_single_environment_with_seed_s_plus_i(env_id):
    n, steps, seed = 3, 50, 5
    horizon = 20 * gym.make(env_id).unwrapped.task.control_period  # episodes end and autoreset
    vec = gym.make_vec(
        env_id, num_envs=n, vectorization_mode="vector_entry_point", observation="rl", horizon=horizon
    )
    actions = np.random.default_rng(1).uniform(-1.2, 1.2, (steps, n, *vec.single_action_space.shape))
    obs, _ = vec.reset(seed=seed)
    batched = [obs]
    for a in actions:
        obs, *_ = vec.step(a)
        assert vec.observation_space.contains(obs)
        batched.append(obs)
    batched = np.array(batched)
    for i in range(n):
        single = gym.make(env_id, observation="rl", horizon=horizon)
        obs, _ = single.reset(seed=seed + i)
        expected, done = [obs], False
        for a in actions[:, i]:  # the vector environment's NEXT_STEP autoreset, by hand
            if done:
                obs, _ = single.reset()
                done = False
            else:
                obs, _, terminated, truncated, _ = single.step(a)
                done = terminated or truncated
            expected.append(obs)
        np.testing.assert_array_equal(batched[:, i], np.array(expected))


@pytest.mark.parametrize("env_id", ["fuzzygym/PendubotSwingup-v1", "fuzzygym/PendubotTrack-v1"])
def test_a_wrapped_joint_turned_by_two_pi_reads_the_same(env_id):
    env = gym.make(env_id, observation="rl")
    rng = np.random.default_rng(0)
    for _ in range(20):
        state = rng.uniform(-2, 2, 4) * np.array([math.pi, math.pi, 5, 5])
        turned = state + np.array([2 * math.pi, -4 * math.pi, 0, 0])
        a, _ = env.reset(options={"state": state})
        b, _ = env.reset(options={"state": turned})
        np.testing.assert_array_equal(a[:4], b[:4])  # cos, sin
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-6)  # the errors wrap as the reward wraps


def test_an_unwrapped_joint_turned_by_two_pi_keeps_its_error():
    # The horizontal pendulum's reward takes the error as it is: cos and sin agree, e differs by 2 pi.
    env = gym.make("fuzzygym/HorizontalPendulumStep-v1", observation="rl")
    a, _ = env.reset(options={"state": [0.3, 0.5]})
    b, _ = env.reset(options={"state": [0.3 + 2 * math.pi, 0.5]})
    np.testing.assert_array_equal(a[:2], b[:2])
    assert b[2] - a[2] == pytest.approx(2 * math.pi, abs=1e-6)
    np.testing.assert_array_equal(a[3:], b[3:])


def test_a_diverged_state_is_clipped_into_the_box():
    env = gym.make("fuzzygym/PendubotSwingup-v1", observation="rl")
    env.reset(seed=0)
    sim = env.unwrapped.sim
    sim.state[0] = [np.nan, 5e3, 1e4, -np.inf]
    obs = env.unwrapped._rl.fill()[0]
    assert np.all(np.isfinite(obs)) and env.observation_space.contains(obs)


@pytest.mark.parametrize("env_id", IDS)
def test_the_default_observation_is_the_simulators_state_and_reference(env_id):
    # Bit for bit: omitting the option, observation="state" and the compiled core stepped directly.
    actions = np.random.default_rng(5).uniform(-1.3, 1.3, (120, *gym.make(env_id).action_space.shape))
    default, infos, rewards = rollout(gym.make(env_id), actions, seed=9)
    explicit, _, explicit_rewards = rollout(gym.make(env_id, observation="state"), actions, seed=9)
    np.testing.assert_array_equal(default, explicit)
    np.testing.assert_array_equal(rewards, explicit_rewards)
    sim = TaskSimulator(gym.make(env_id).unwrapped.task, 1)
    sim.set_state(0, infos[0]["state"])
    direct = [sim.obs[0].copy()]
    for a in actions[: len(default) - 1]:
        sim.step(a[None].astype(np.float64))
        direct.append(sim.obs[0].copy())
    np.testing.assert_array_equal(default, np.array(direct))


def test_controllers_keep_the_physical_state():
    from fuzzygym.controllers import make
    from fuzzygym.controllers.adapter import run_episode

    trace = run_episode(make("fpd", "hpend-step"), seed=0)
    assert trace.state.shape[1] == 2 and trace.reference.shape[1] == 1
