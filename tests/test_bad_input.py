"""Bad input gets a ValueError that names the bad value and what is allowed."""

import gymnasium as gym
import numpy as np
import pytest

from fuzzygym.envs import get_task

ID = "fuzzygym/HorizontalPendulumStep-v0"


def test_unknown_task_is_named_with_the_choices():
    with pytest.raises(ValueError, match=r"unknown task 'hpend-stpe'; choose one of \[.*'hpend-step'"):
        get_task("hpend-stpe")


def test_unknown_gymnasium_id_is_named():
    with pytest.raises(gym.error.Error, match="HorizontalPendulum-v9|HorizontalPendulum"):
        gym.make("fuzzygym/HorizontalPendulum-v9")


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        ({"frobnicate": 1}, "unknown argument(s) ['frobnicate']"),
        ({"horizon": "long"}, "horizon = 'long' must be a number of seconds"),
        ({"horizon": -1.0}, "horizon = -1.0 must be a finite number of seconds > 0"),
        ({"control_period": 0}, "control_period = 0 must be a finite number of seconds > 0"),
        ({"control_period": float("inf")}, "control_period = inf"),
        ({"control_period": 20.0}, "control_period = 20.0 is longer than horizon"),
        ({"substeps": 0}, "substeps = 0 must be an integer >= 1"),
        ({"substeps": 2.5}, "substeps = 2.5 must be an integer >= 1"),
        ({"torque_limit": -5}, "torque_limit = (-5.0,) must be"),
        ({"torque_limit": [1.0, 2.0]}, "torque_limit = (1.0, 2.0) must have 1 entries"),
        ({"torque_limit": "lots"}, "torque_limit = 'lots' must be a number"),
        ({"initial_state": [0.0]}, "initial_state = (0.0,) must have 2 entries"),
        ({"initial_state": [0.0, float("nan")]}, "must be finite"),
        ({"params": {"J": -1.0}}, "J = -1.0 must be > 0"),
        ({"params": {"mass": 1.0}}, "unknown parameter(s) ['mass']"),
        ({"params": [1.0]}, "params = [1.0] must be a dict"),
        ({"render_mode": "ansi"}, "render_mode = 'ansi'; allowed: ['rgb_array']"),
    ],
)
def test_bad_keyword_arguments(kwargs, fragment):
    with pytest.raises(ValueError) as error:
        gym.make(ID, **kwargs)
    assert fragment in str(error.value)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_actions_are_refused_before_the_state_changes(bad):
    env = gym.make(ID)
    env.reset(seed=0)
    env.step(np.array([0.5]))
    before = env.unwrapped.sim.state.copy()
    with pytest.raises(ValueError, match="actions must be finite"):
        env.step(np.array([bad], dtype=np.float32))
    np.testing.assert_array_equal(env.unwrapped.sim.state, before)


def test_wrong_action_shape_is_named():
    env = gym.make("fuzzygym/DR106Step-v0")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"must be \(3,\) numbers"):
        env.step(np.zeros(2))
    with pytest.raises(ValueError, match=r"must be \(3,\) numbers"):
        env.step("left")


@pytest.mark.parametrize(
    "options, fragment",
    [
        ({"state": [0.0]}, "state has shape (1,); hpend-step needs 2"),
        ({"state": [0.0, np.nan]}, "must be finite"),
        ({"state": "up"}, "state = 'up' is not a vector of numbers"),
        ({"start": [0.0, 0.0]}, "unknown reset option(s) ['start']"),
    ],
)
def test_bad_reset_options(options, fragment):
    env = gym.make(ID)
    with pytest.raises(ValueError) as error:
        env.reset(options=options)
    assert fragment in str(error.value)


def test_batched_environment_bad_input():
    with pytest.raises(ValueError, match="num_envs = 0 must be an integer >= 1"):
        gym.make_vec(ID, num_envs=0, vectorization_mode="vector_entry_point")
    vec = gym.make_vec(ID, num_envs=3, vectorization_mode="vector_entry_point")
    vec.reset(seed=0)
    with pytest.raises(ValueError, match="actions must be finite"):
        vec.step(np.array([[0.0], [np.nan], [0.0]]))
    with pytest.raises(ValueError, match=r"actions must have shape \(3, 1\)"):
        vec.step(np.zeros((2, 1)))
    with pytest.raises(ValueError, match="2 seeds given for 3 environments"):
        vec.reset(seed=[1, 2])
