"""Bad input gets a ValueError that names the bad value and what is allowed."""

import re

import gymnasium as gym
import numpy as np
import pytest

from fuzzygym.envs import get_task

ID = "fuzzygym/HorizontalPendulumStep-v1"


def test_unknown_task_is_named_with_the_choices():
    with pytest.raises(ValueError, match=r"unknown task 'hpend-stpe'; choose one of \[.*'hpend-step'"):
        get_task("hpend-stpe")


def test_unknown_gymnasium_id_is_named():
    with pytest.raises(gym.error.Error, match=r"HorizontalPendulum-v9|HorizontalPendulum"):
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
        ({"render_mode": "ansi"}, "render_mode = 'ansi'; allowed: ['rgb_array', 'human']"),
        ({"observation": "foo"}, "observation = 'foo'; allowed: ['state', 'rl']"),
        ({"observation": "RL"}, "observation = 'RL'; allowed: ['state', 'rl']"),
        ({"observation": None}, "observation = None; allowed: ['state', 'rl']"),
        ({"observation": ["rl"]}, "observation = ['rl']; allowed: ['state', 'rl']"),
        ({"frobnicate": 1}, "allowed: ['params', 'render_mode', 'observation',"),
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
    env = gym.make("fuzzygym/DR106Step-v1")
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
    with pytest.raises(ValueError, match=r"observation = 'foo'; allowed: \['state', 'rl'\]"):
        gym.make_vec(ID, num_envs=2, vectorization_mode="vector_entry_point", observation="foo")
    vec = gym.make_vec(ID, num_envs=3, vectorization_mode="vector_entry_point")
    vec.reset(seed=0)
    with pytest.raises(ValueError, match="actions must be finite"):
        vec.step(np.array([[0.0], [np.nan], [0.0]]))
    with pytest.raises(ValueError, match=r"actions must have shape \(3, 1\)"):
        vec.step(np.zeros((2, 1)))
    with pytest.raises(ValueError, match="2 seeds given for 3 environments"):
        vec.reset(seed=[1, 2])


# --- actions are taken exactly as the action space says, never broadcast ---------------------

DR106 = "fuzzygym/DR106Step-v1"


@pytest.mark.parametrize(
    "action, fragment",
    [
        (np.array([0.5]), "got an array of dtype float64 and shape (1,)"),
        (0.2, "got a float"),
        ([[0.5, 0.5, 0.5]], "got a list of shape (1, 3)"),
        ("0.5", "got a str"),
        (np.array([1j, 0.0, 0.0]), "dtype complex128"),
        (np.zeros(3, dtype=np.complex64), "dtype complex64"),
        (None, "got None"),
        ([True, False, True], "got a list (not all real numbers)"),
        (np.array([True, False, True]), "dtype bool"),
        (np.array([0.5, 0.5, 0.5], dtype=object), "dtype object"),
        (np.array(["0.5", "0.5", "0.5"]), "dtype <U3"),
        ([0.5, None, 0.5], "not all real numbers"),
    ],
)
def test_action_of_another_shape_or_kind_is_refused_before_the_state_changes(action, fragment):
    env = gym.make(DR106)
    env.reset(seed=0)
    env.step(np.full(3, 0.1))
    before = env.unwrapped.sim.state.copy()
    with pytest.raises(ValueError, match=r"must be \(3,\) numbers in \[-1, 1\]") as error:
        env.step(action)
    assert fragment in str(error.value)
    np.testing.assert_array_equal(env.unwrapped.sim.state, before)


@pytest.mark.parametrize("action", [[0.5, -0.25, 1.0], (0.5, -0.25, 1.0), np.array([1, 0, -1]) / 2])
def test_real_actions_of_the_right_shape_are_accepted(action):
    reference, env = gym.make(DR106), gym.make(DR106)
    reference.reset(seed=0)
    env.reset(seed=0)
    expected = reference.step(np.asarray(action, dtype=np.float64))
    got = env.step(action)
    np.testing.assert_array_equal(got[0], expected[0])
    np.testing.assert_array_equal(got[4]["torque"], expected[4]["torque"])


def test_integer_and_float16_actions_are_accepted_as_the_numbers_they_are():
    env = gym.make(DR106)
    env.reset(seed=0)
    np.testing.assert_array_equal(env.step(np.array([1, 0, -1]))[4]["torque"], [500.0, 0.0, -150.0])
    np.testing.assert_array_equal(env.step(np.full(3, 0.5, np.float16))[4]["torque"], [250.0, 250.0, 75.0])


@pytest.mark.parametrize(
    "actions, fragment",
    [
        (0.5, "got a float"),
        (np.array([0.5, 0.5, 0.5]), "shape (3,)"),
        (np.zeros((1, 3)), "shape (1, 3)"),
        (np.zeros((2, 3), dtype=bool), "dtype bool"),
        (np.zeros((2, 3), dtype=complex), "dtype complex128"),
        ("0", "got a str"),
        (None, "got None"),
    ],
)
def test_batched_actions_must_be_exactly_one_row_per_environment(actions, fragment):
    vec = gym.make_vec(DR106, num_envs=2, vectorization_mode="vector_entry_point")
    vec.reset(seed=0)
    before = vec.unwrapped.sim.state.copy()
    with pytest.raises(ValueError, match=r"actions must have shape \(2, 3\)") as error:
        vec.step(actions)
    assert fragment in str(error.value)
    np.testing.assert_array_equal(vec.unwrapped.sim.state, before)
    vec.step([[0.5, 0.5, 0.5], [0, 0, 0]])  # a list of rows is fine
    np.testing.assert_array_equal(vec.unwrapped.sim.torque[1], 0.0)


# --- impossible start states and horizons -------------------------------------------------------


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        ({"initial_spread": [np.inf, 0.0]}, "initial_spread = (inf, 0.0) must be finite"),
        ({"initial_spread": [np.nan, 0.0]}, "initial_spread = (nan, 0.0) must be finite"),
        ({"initial_spread": [-0.1, 0.0]}, "must be non-negative"),
        (
            {"initial_state": [200.0, 0.0]},
            "initial_state theta = 200.0 reaches 200.0, outside the position_bound |theta| <= 100.0",
        ),
        (
            {"initial_state": [99.0, 0.0], "initial_spread": [2.0, 0.0]},
            "initial_state theta = 99.0 ± initial_spread 2.0 reaches 101.0, outside the position_bound",
        ),
        ({"initial_state": [0.0, -600.0]}, "outside the velocity_bound |dtheta| <= 500.0"),
    ],
)
def test_impossible_start_distributions_are_refused(kwargs, fragment):
    with pytest.raises(ValueError) as error:
        gym.make(ID, **kwargs)
    assert fragment in str(error.value)


def test_a_start_on_the_bound_is_allowed():
    env = gym.make(ID, initial_state=[99.0, 0.0], initial_spread=[1.0, 0.0])
    obs, _info = env.reset(seed=0, options={"state": [-100.0, 500.0]})
    np.testing.assert_array_equal(obs[:2], [-100.0, 500.0])


@pytest.mark.parametrize(
    "state, fragment",
    [
        ([200.0, 0.0], "has theta = 200.0 outside the position_bound |theta| <= 100.0 of hpend-step"),
        ([-100.5, 0.0], "theta = -100.5 outside the position_bound"),
        ([0.0, 501.0], "dtheta = 501.0 outside the velocity_bound |dtheta| <= 500.0"),
        ([True, False], "is not a vector of numbers"),
        (["0", "1"], "is not a vector of numbers"),
        ([0.0, 1j], "is not a vector of numbers"),
    ],
)
def test_reset_state_outside_the_observation_bounds_or_not_real_is_refused(state, fragment):
    env = gym.make(ID)
    with pytest.raises(ValueError) as error:
        env.reset(options={"state": state})
    assert fragment in str(error.value)
    vec = gym.make_vec(ID, num_envs=2, vectorization_mode="vector_entry_point")
    with pytest.raises(ValueError) as error:
        vec.reset(options={"state": [state, state]})
    assert fragment in str(error.value)


def test_horizon_must_be_a_whole_number_of_control_periods():
    with pytest.raises(ValueError) as error:
        gym.make("fuzzygym/PendubotSwingup-v1", horizon=0.007)
    assert str(error.value) == (
        "horizon = 0.007 is 1.4 control periods of 0.005 s, not a whole number;"
        " use horizon = 0.005 or 0.01 (1 or 2 steps)"
    )
    with pytest.raises(ValueError, match=re.escape("use horizon = 12.3 or 12.35")):
        gym.make(ID, horizon=12.31)


@pytest.mark.parametrize(
    "horizon, control_period, steps",
    [(10.0, 0.005, 2000), (0.3, 0.1, 3), (12.35, 0.05, 247), (1.0, 0.002, 500)],
)
def test_whole_horizons_survive_floating_point(horizon, control_period, steps):
    env = gym.make("fuzzygym/PendubotSwingup-v1", horizon=horizon, control_period=control_period)
    assert env.unwrapped.task.horizon_steps == steps


# --- absurd sizes, numpy scalars, seeds ---------------------------------------------------------


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        (
            {"horizon": 1e300},
            "horizon = 1e+300 at control_period = 0.05 is 2e+301 control periods;"
            " the cap is 1,000,000,000 per episode",
        ),
        ({"control_period": 1e-320}, "is inf control periods; the cap is 1,000,000,000"),
        ({"horizon": 1e9, "control_period": 0.5}, "the cap is 1,000,000,000 per episode"),
        ({"substeps": 2**70}, "substeps = 1180591620717411303424 is more than the cap of 1,000,000"),
        ({"substeps": np.int64(10**7)}, "substeps = 10000000 is more than the cap"),
        ({"substeps": True}, "substeps = True must be an integer >= 1"),
        ({"horizon": np.True_}, "must be a number of seconds"),
        ({"horizon": 1e-320, "control_period": 1e-320, "substeps": 10**6}, "underflows to a zero RK4 step"),
        (
            {"plant": "pymunk", "engine_substeps": 2**70},
            "engine_substeps = 1180591620717411303424 is more than",
        ),
        (
            {"plant": "pymunk", "engine_substeps": np.float64(2)},
            "engine_substeps = np.float64(2.0) must be an integer",
        ),
    ],
)
def test_absurd_sizes_are_refused_naming_the_cap(kwargs, fragment):
    with pytest.raises(ValueError) as error:
        gym.make(ID, **kwargs)
    assert fragment in str(error.value)


def test_numpy_scalars_are_numbers():
    env = gym.make(
        ID,
        horizon=np.float32(5),
        control_period=np.float64(0.05),
        substeps=np.int64(2),
        params={"J": np.float32(2)},
    )
    task = env.unwrapped.task
    assert (task.horizon, task.horizon_steps, task.substeps) == (5.0, 100, 2)
    assert type(task.horizon) is float and type(task.substeps) is int
    assert task.plant_params().J == 2.0
    plain = gym.make(ID, horizon=5.0, control_period=0.05, substeps=2, params={"J": 2.0})
    first, _ = env.reset(seed=np.int64(3))
    np.testing.assert_array_equal(first, plain.reset(seed=3)[0])
    np.testing.assert_array_equal(env.step(np.array([0.5]))[0], plain.step(np.array([0.5]))[0])
    pymunk = gym.make(ID, plant="pymunk", engine_substeps=np.int32(4))
    assert pymunk.unwrapped.task.pymunk_substeps == 4


@pytest.mark.parametrize("seed", [-1, 1.5, "x", True])
def test_bad_single_seed_is_named(seed):
    env = gym.make(ID)
    with pytest.raises(ValueError, match=r"seed = .* must be None or an integer >= 0"):
        env.reset(seed=seed)


def test_batched_reset_takes_numpy_integer_seeds():
    vec = gym.make_vec(ID, num_envs=3, vectorization_mode="vector_entry_point", initial_spread=[0.5, 0.5])
    plain = vec.reset(seed=1)[0]
    np.testing.assert_array_equal(vec.reset(seed=np.int64(1))[0], plain)
    np.testing.assert_array_equal(vec.reset(seed=np.arange(1, 4))[0], plain)
    np.testing.assert_array_equal(vec.reset(seed=[np.int32(1), 2, np.uint8(3)])[0], plain)


@pytest.mark.parametrize(
    "seed, fragment",
    [
        ("x", "seed = 'x' must be None, an integer >= 0 (sub-environment i gets seed + i) or a list of 3"),
        (1.5, "seed = 1.5 must be None, an integer >= 0"),
        (-1, "seed = -1 must be None or an integer >= 0"),
        ([1, "x", 3], "seed entry = 'x' must be None or an integer >= 0"),
        ([1, 2], "2 seeds given for 3 environments"),
    ],
)
def test_batched_bad_seeds_are_named(seed, fragment):
    vec = gym.make_vec(ID, num_envs=3, vectorization_mode="vector_entry_point")
    with pytest.raises(ValueError) as error:
        vec.reset(seed=seed)
    assert fragment in str(error.value)


@pytest.mark.parametrize(
    "state, fragment",
    [
        (1.0, "state has shape (); hpend-step needs 2"),
        (np.zeros((3, 1, 2)), "state has shape (3, 1, 2); give one state (2,) for every environment"),
        (np.zeros((2, 2)), "2 states given for 3 environments"),
        (np.zeros((3, 3)), "state has shape (3, 3)"),
        ("up", "state = 'up' is not a vector of numbers (nor one per environment)"),
    ],
)
def test_batched_bad_reset_states_are_named(state, fragment):
    vec = gym.make_vec(ID, num_envs=3, vectorization_mode="vector_entry_point")
    with pytest.raises(ValueError) as error:
        vec.reset(options={"state": state})
    assert fragment in str(error.value)
    obs, _ = vec.reset(options={"state": [0.5, 0.0]})  # one state for every copy still works
    np.testing.assert_array_equal(obs[:, 0], 0.5)


@pytest.mark.parametrize("controller", ["fpd", "fpid"])
def test_an_fpd_observation_of_another_shape_is_named_not_read_past_its_end(controller):
    """The errors are computed by a compiled loop that reads by index: a short observation would
    be read past its end, so its shape is checked first (single and batch)."""
    from fuzzygym import controllers
    from fuzzygym.controllers.batch import make_batch

    task = get_task("dr106-step")
    single = controllers.make(controller, task)
    with pytest.raises(ValueError, match=r"observation of shape \(6,\); .* reads \(12,\)"):
        single.act(np.zeros(6))
    batch = make_batch(controller, task, [{}, {}])
    with pytest.raises(ValueError, match=r"observations of shape \(2, 6\) for a batch of 2: \(2, 12\)"):
        batch.act(np.zeros((2, 6)))
    with pytest.raises(ValueError, match=r"observations of shape \(3, 12\) for a batch of 2"):
        batch.act(np.zeros((3, 12)))


def test_a_dr106_mass_matrix_of_states_of_another_shape_is_named():
    from fuzzygym.envs.plants import dr106

    params = get_task("dr106-step").plant_params()
    assert dr106.mass_matrix(np.zeros(6), params).shape == (3, 3)
    for bad in (np.zeros(3), np.zeros((4, 5)), np.float64(0.0)):
        with pytest.raises(ValueError, match=r"states of shape .*: a DR-106 state is .*\(\.\.\., 6\)"):
            dr106.mass_matrix(bad, params)
