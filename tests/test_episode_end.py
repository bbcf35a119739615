"""The v1 tasks: episodes end outside their region, the bonus pays for holding the goal only,
the reward is bounded, and the leaderboard scores an early end as a failure."""

from __future__ import annotations

import math
import re

import gymnasium as gym
import numpy as np
import pytest

import fuzzygym.envs  # noqa: F401  (registers the ids)
from fuzzygym import controllers
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import TASKS, get_task
from fuzzygym.evaluation import metrics


def episode(env: gym.Env, actions=None, seed=0, options=None):
    """Rewards, the last info and whether it terminated, of one episode under ``actions``
    (zero torque by default; a callable gets the observation)."""
    obs, info = env.reset(seed=seed, options=options)
    rewards = []
    while True:
        action = np.zeros(env.action_space.shape) if actions is None else actions(obs)
        obs, reward, terminated, truncated, info = env.step(action)
        rewards.append(reward)
        if terminated or truncated:
            return np.array(rewards), info, terminated


def test_a_falling_pendubot_ends_the_balance_episode():
    _rewards, info, terminated = episode(gym.make("fuzzygym/PendubotBalance-v1"))
    assert terminated and info["left_region"] is True and info["diverged"] is False
    assert info["is_success"] is False
    error = info["state"][:2] - np.array([math.pi / 2, 0.0])
    assert abs(error[0]) > 0.8 or abs(error[1]) > 1.2  # outside the documented region
    assert info["time"] < 1.0  # about 0.4 s: it ends with the fall, not at the horizon
    # Without the region the same fall runs on to the horizon (the v0 episode end).
    _, info, terminated = episode(gym.make("fuzzygym/PendubotBalance-v1", termination_error=None))
    assert not terminated and info["time"] == pytest.approx(10.0)


def test_a_pass_through_the_goal_earns_no_bonus_and_holding_it_does():
    task = get_task("pendubot-swingup")
    dt = task.control_period
    # Through the top at 0.8 rad/s: inside the goal (|e1| <= 0.1, |de| <= 1) for about 0.25 s.
    env = gym.make(task.env_id)
    rewards, _info, _ = episode(env, options={"state": [math.pi / 2 - 0.1, 0.0, 0.8, -0.8]})
    assert rewards.max() <= dt + 1e-12  # closeness at most 1 per second: no bonus
    # Held by LQR on the balance task: the bonus comes once the goal has been held for 5 s.
    balance = get_task("pendubot-balance")
    lqr = controllers.make("lqr", balance)
    trace = controllers.run_episode(lqr, FuzzyGymEnv(balance), seed=0)
    assert trace.success
    held = trace.time[1:] >= balance.hold_time + 0.2
    assert np.all(trace.reward[held] > dt * balance.success_bonus)
    assert np.all(trace.reward[trace.time[1:] < balance.hold_time - 0.2] <= dt * 1.0 + 1e-12)


@pytest.mark.parametrize("name", sorted(TASKS))
def test_the_reward_stays_in_its_documented_bounds(name):
    task = get_task(name)
    low = -sum(task.action_weight or (0.0,)) * task.control_period
    high = (1 + task.success_bonus) * task.control_period
    rng = np.random.default_rng(0)
    vec = gym.make_vec(task.env_id, num_envs=16, vectorization_mode="vector_entry_point")
    vec.reset(seed=0)
    for _ in range(300):
        _, reward, _terminated, *_ = vec.step(rng.uniform(-1.5, 1.5, (16, *vec.single_action_space.shape)))
        assert np.all((reward >= low - 1e-12) & (reward <= high + 1e-12)), reward
    from fuzzygym.envs.task_docs import render_task

    stated = re.search(r"The reward lies in \[([^,]+), ([^\]]+)\]", render_task(task))
    assert stated and (float(stated[1]), float(stated[2])) == pytest.approx((low, high), rel=1e-3)


def test_a_region_must_hold_the_goal_and_is_an_argument():
    with pytest.raises(ValueError, match=r"termination_error .*joint 2's region 0\.1 must be wider"):
        FuzzyGymEnv("pendubot-balance", termination_error=(0.6, 0.1))
    with pytest.raises(ValueError, match="termination_error = 'wide'"):
        FuzzyGymEnv("pendubot-balance", termination_error="wide")
    assert FuzzyGymEnv("dr106-step", termination_error=2.0).task.termination_error == (2.0, 2.0, 2.0)


def test_a_runaway_link_ends_a_step_episode():
    env = gym.make("fuzzygym/VerticalPendulumStep-v1")
    _, info, terminated = episode(env, actions=lambda obs: np.ones(1))  # full torque, one way
    assert terminated and info["left_region"] and abs(info["state"][0] - 1.0) > math.pi


def test_an_episode_that_leaves_its_region_is_scored_as_a_failure_to_the_horizon():
    task = get_task("pendubot-balance")

    class Idle:
        """No torque at all: the Pendubot falls."""

        def __init__(self):
            self.task = task

        def reset(self, seed=None):
            pass

        def act(self, observation):
            return np.zeros(1)

    trace = controllers.run_episode(Idle(), FuzzyGymEnv(task), seed=0)
    assert trace.left_region and len(trace.time) < task.horizon_steps
    scored = metrics.compute(trace, task)
    assert scored["success"] == 0.0 and scored["left_region"] == 1.0
    padded = metrics.held_to_horizon(trace, task)
    assert len(padded.time) == task.horizon_steps + 1
    assert padded.time[-1] == pytest.approx(task.horizon)
    np.testing.assert_array_equal(padded.state[-1], trace.state[-1])
    # Its ISE counts the last error to the horizon: more than the short episode's own sum.
    short = (metrics.wrapped_error(trace, task) ** 2)[1:].sum() * task.control_period
    last = (metrics.wrapped_error(trace, task)[-1] ** 2).sum()
    missing = task.horizon_steps - (len(trace.time) - 1)
    assert scored["ise"] == pytest.approx(short + missing * last * task.control_period, rel=1e-6)
    assert scored["ise"] > 10 * short
