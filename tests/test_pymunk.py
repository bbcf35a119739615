"""The pymunk engine against the analytic one: same environment, different physics.

Tolerances, measured with the default engine substeps (10 per control period) and stated here
with a margin of about 2x:

- Over 1 s with friction off, the pymunk state follows RK4 to 0.014 rad (Pendubot swinging from
  hanging under a 5 V sinusoid), 0.003 rad (vertical pendulum from (2, -1)) and 0.012 rad
  (horizontal pendulum under 15 in-oz). pymunk's integrator is semi-implicit Euler: it moves
  the bodies with the velocity of the previous substep, so the angles lag RK4 by about half a
  substep times the velocity, an error of first order in the substep (it halved from 10 to 20
  substeps). The bound is 0.03 rad.
- Energy of a free motion over 10 s, relative to the energy above the hanging rest: it
  oscillates within 0.50 % and ends at -0.03 % (Pendubot), within 0.16 % ending at +0.04 %
  (vertical pendulum), and stays exact to rounding (horizontal pendulum, whose pin carries no
  load). The bound on the largest deviation is 1 %.
"""

from __future__ import annotations

import math
import pickle
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from fuzzygym.envs import FuzzyGymEnv, get_task
from fuzzygym.envs.pymunk_plants import PYMUNK_BUILDS, pendubot

# task, start state, action amplitude of the 1 Hz sinusoid the cross-check applies
CROSS_CHECKS = {
    "pendubot-swingup": ((-math.pi / 2, 0.0, 0.0, 0.0), 0.5),
    "vpend-gerber": ((2.0, -1.0), 0.5),
    "hpend-step": ((0.0, 0.0), 0.1),
}
FREE_MOTIONS = {
    "pendubot-swingup": ((0.0, 0.5, 0.0, 0.0), (-math.pi / 2, 0.0, 0.0, 0.0)),
    "vpend-gerber": ((2.0, -1.0), (0.0, 0.0)),
    "hpend-step": ((0.0, 9.0), (0.0, 0.0)),  # 90 rad in 10 s, inside the 100 rad bound
}
PYMUNK_TASKS = sorted(CROSS_CHECKS)


def run(env: gym.Env, start, actions) -> np.ndarray:
    """States ``(len(actions) + 1, n_state)`` of one episode from ``start`` under ``actions``."""
    _, info = env.reset(seed=0, options={"state": list(start)})
    states = [info["state"]]
    for action in actions:
        _, _, terminated, _truncated, info = env.step(np.asarray(action, dtype=np.float32))
        states.append(info["state"])
        assert not terminated
    return np.array(states)


def sinusoid(task_name: str, amplitude: float, seconds: float) -> np.ndarray:
    dt = get_task(task_name).control_period
    steps = round(seconds / dt)
    return amplitude * np.sin(2 * math.pi * dt * np.arange(steps))[:, None]


@pytest.mark.parametrize("name", PYMUNK_TASKS)
def test_pymunk_follows_the_analytic_model_for_one_second(name):
    start, amplitude = CROSS_CHECKS[name]
    actions = sinusoid(name, amplitude, 1.0)
    analytic = run(gym.make(get_task(name).env_id), start, actions)
    rigid = run(gym.make(get_task(name).env_id, plant="pymunk"), start, actions)
    d = len(start) // 2
    assert np.abs(rigid[:, :d] - analytic[:, :d]).max() < 0.03
    assert np.abs(rigid[-1, :d] - start[:d]).max() > 0.1  # it did move


@pytest.mark.parametrize("name", PYMUNK_TASKS)
def test_free_motion_keeps_its_energy_for_ten_seconds(name):
    start, rest = FREE_MOTIONS[name]
    task = get_task(name)
    env = gym.make(task.env_id, plant="pymunk", horizon=10.0, termination_error=None)
    states = run(env, start, np.zeros((round(10.0 / task.control_period), 1)))
    plant, params = task.plant_model, task.plant_params()
    energy = plant.energy(states, params)
    swing = abs(energy[0] - plant.energy(np.array(rest), params))
    assert np.abs(energy - energy[0]).max() < 0.01 * swing


@pytest.mark.parametrize(
    ("name", "rest"), [("pendubot-swingup", (-math.pi / 2, 0, 0, 0)), ("vpend-step", (0, 0))]
)
def test_hanging_rest_is_an_equilibrium(name, rest):
    env = gym.make(get_task(name).env_id, plant="pymunk")
    states = run(env, rest, np.zeros((400, 1)))
    np.testing.assert_allclose(states, np.broadcast_to(rest, states.shape), atol=1e-9)


@pytest.mark.parametrize("name", [*PYMUNK_TASKS, "pendubot-balance"])
def test_torque_pushes_the_same_way_on_both_engines(name):
    """The velocity of the actuated joint after 4 steps of +0.3 minus that after -0.3."""
    task = get_task(name)
    start, d = task.initial_state, task.n_dof

    def response(**engine):
        env = gym.make(task.env_id, **engine)
        ends = [run(env, start, [[action]] * 4)[-1, d] for action in (0.3, -0.3)]
        return ends[0] - ends[1]

    analytic, rigid = response(), response(plant="pymunk")
    assert analytic > 0 and rigid > 0
    assert rigid == pytest.approx(analytic, rel=0.05)


def test_viscous_friction_dissipates_energy():
    task = get_task("pendubot-swingup")
    start, rest = FREE_MOTIONS["pendubot-swingup"]
    plant, params = task.plant_model, task.plant_params()
    swing = plant.energy(np.array(start), params) - plant.energy(np.array(rest), params)
    free = gym.make(task.env_id, plant="pymunk")
    damped = gym.make(task.env_id, plant="pymunk", viscous_friction=(0.01, 0.005))
    energy = {
        label: plant.energy(run(env, start, np.zeros((600, 1))), params)
        - plant.energy(np.array(rest), params)
        for label, env in (("free", free), ("damped", damped))
    }
    assert energy["free"][-1] > 0.99 * swing
    assert energy["damped"][-1] < 0.5 * swing
    # Second by second it only loses energy (within a step the integrator's own energy error,
    # about 1e-4 of the swing, can show through).
    assert np.all(np.diff(energy["damped"][::200]) < 0)


def test_the_direct_chipmunk_calls_step_as_pymunks_own_methods(monkeypatch):
    """A chain steps its space and sets its torques through the Chipmunk calls pymunk makes
    (simulator._chipmunk_calls); the episode is the one pymunk's own methods give, to the bit
    (friction and a joint's torque share on its parent included)."""
    from fuzzygym.envs.pymunk_plants import simulator

    task = get_task("pendubot-swingup")
    start, _ = FREE_MOTIONS["pendubot-swingup"]
    actions = sinusoid("pendubot-swingup", 0.5, 1.0)
    options = {"plant": "pymunk", "viscous_friction": (0.01, 0.005), "coulomb_friction": (0.02, 0.01)}
    env = gym.make(task.env_id, **options)
    direct = run(env, start, actions)
    chain = env.unwrapped.sim.pymunk.chains[0]
    assert chain._step_space != chain.space.step  # the direct call
    monkeypatch.setattr(simulator, "_chipmunk_calls", simulator._pymunk_calls)
    env = gym.make(task.env_id, **options)
    through_pymunk = run(env, start, actions)
    chain = env.unwrapped.sim.pymunk.chains[0]
    assert chain._step_space == chain.space.step
    assert direct.tobytes() == through_pymunk.tobytes()
    assert np.abs(direct[-1] - direct[0]).max() > 0.1  # it moved


def test_coulomb_friction_holds_a_joint_below_its_torque():
    # Horizontal pendulum (no gravity): 150 in-oz per unit action, Coulomb torque 10 in-oz.
    env = gym.make(
        "fuzzygym/HorizontalPendulumStep-v1", plant="pymunk", coulomb_friction=10.0, termination_error=None
    )
    held = run(env, (0.0, 0.0), [[0.06]] * 40)  # 9 in-oz < 10 in-oz
    np.testing.assert_allclose(held, 0.0, atol=1e-9)
    moved = run(env, (0.0, 0.0), [[0.1]] * 40)  # 15 in-oz: accelerates with the 5 in-oz excess
    assert moved[-1, 1] == pytest.approx(5.0 * 40 * 0.05, rel=1e-6)


@pytest.mark.parametrize("name", PYMUNK_TASKS)
def test_gymnasium_env_checker_passes_on_pymunk(name):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(gym.make(get_task(name).env_id, plant="pymunk", render_mode="rgb_array").unwrapped)


def test_same_seed_same_observations_even_after_another_episode():
    env = FuzzyGymEnv("pendubot-balance", plant="pymunk", viscous_friction=0.001, coulomb_friction=0.01)
    actions = np.random.default_rng(0).uniform(-1, 1, (200, 1)).astype(np.float32)

    def episode(seed):
        obs = [env.reset(seed=seed)[0]]
        rewards = []
        for action in actions:
            o, r, *_ = env.step(action)
            obs.append(o)
            rewards.append(r)
        return np.array(obs), np.array(rewards)

    first, first_rewards = episode(4)
    episode(5)
    again, again_rewards = episode(4)
    np.testing.assert_array_equal(first, again)
    np.testing.assert_array_equal(first_rewards, again_rewards)
    assert not np.allclose(first[0], episode(5)[0][0])


def test_reset_state_places_the_bodies_exactly():
    env = FuzzyGymEnv("pendubot-swingup", plant="pymunk")
    start = [0.3, -1.2, 2.0, -3.5]
    _obs, info = env.reset(options={"state": start})
    np.testing.assert_array_equal(info["state"], start)
    chain = env.sim.pymunk.chains[0]
    read = np.zeros(4)
    chain.read(read)
    np.testing.assert_allclose(read, start, rtol=0, atol=1e-15)
    shoulder, elbow = chain.bodies
    link1 = chain.links[0]
    # The pivots sit where the kinematics put them and move as the joints let them.
    np.testing.assert_allclose(shoulder.local_to_world((0, 0)), (0, 0), atol=1e-15)
    np.testing.assert_allclose(shoulder.velocity_at_local_point((0, 0)), (0, 0), atol=1e-15)
    l1 = link1.distal_joint[0]
    np.testing.assert_allclose(elbow.position, (l1 * math.cos(0.3), l1 * math.sin(0.3)), atol=1e-15)
    np.testing.assert_allclose(
        elbow.velocity_at_local_point((0, 0)),
        shoulder.velocity_at_local_point(link1.distal_joint),
        atol=1e-14,
    )
    env.sim.set_state(0, np.array([-0.4, 0.7, -1.0, 0.5]))
    chain = env.sim.pymunk.chains[0]
    chain.read(read)
    np.testing.assert_allclose(read, [-0.4, 0.7, -1.0, 0.5], atol=1e-15)


def test_pendubot_links_reproduce_the_grouped_parameters():
    base = get_task("pendubot-swingup").plant_params()
    for overrides in ({}, {"theta3": 0.004, "theta4": 0.1}, {"theta4": 0.05}):
        p = base.with_overrides(overrides)
        q = pendubot.physical_links(p.to_array())
        assert min(q["m1"], q["m2"], q["I1"], q["I2"], q["l1"]) > 0
        grouped = (
            q["m1"] * q["lc1"] ** 2 + q["m2"] * q["l1"] ** 2 + q["I1"],
            q["m2"] * q["lc2"] ** 2 + q["I2"],
            q["m2"] * q["l1"] * q["lc2"],
            q["m1"] * q["lc1"] + q["m2"] * q["l1"],
            q["m2"] * q["lc2"],
        )
        np.testing.assert_allclose(grouped, [p.theta1, p.theta2, p.theta3, p.theta4, p.theta5], rtol=1e-12)


def test_batched_pymunk_agrees_with_single_environments():
    n, seed = 3, 7
    vec = gym.make_vec(  # no region: the copies run on through their falls, never reset
        "fuzzygym/PendubotBalance-v1",
        num_envs=n,
        vectorization_mode="vector_entry_point",
        plant="pymunk",
        termination_error=None,
    )
    actions = np.random.default_rng(2).uniform(-1, 1, (50, n, 1))
    batched = [vec.reset(seed=seed)[0]]
    for a in actions:
        batched.append(vec.step(a)[0])
    batched = np.array(batched)
    for i in range(n):
        single = gym.make("fuzzygym/PendubotBalance-v1", plant="pymunk", termination_error=None)
        obs = [single.reset(seed=seed + i)[0]]
        obs += [single.step(a)[0] for a in actions[:, i]]
        np.testing.assert_array_equal(batched[:, i], np.array(obs))


def test_pymunk_info_and_episode_end_mean_the_same():
    env = gym.make("fuzzygym/HorizontalPendulumStep-v1", plant="pymunk", horizon=2.0)
    env.reset(options={"state": [1.0, 0.0]})
    for _ in range(40):
        _, reward, terminated, truncated, info = env.step(np.zeros(1))
    assert truncated and not terminated and info["is_success"] is True
    assert set(info) == {"state", "torque", "time", "diverged", "left_region", "in_goal", "is_success"}
    assert info["time"] == pytest.approx(2.0) and reward == pytest.approx(env.unwrapped.task.control_period)


def test_render_draws_the_pymunk_space():
    env = gym.make("fuzzygym/PendubotSwingup-v1", plant="pymunk", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.shape == (400, 400, 3)
    for _ in range(100):
        env.step(np.ones(1))
    assert not np.array_equal(frame, env.render())


def test_switched_inertia_schedule_matches_the_analytic_engine():
    start, actions = (0.5, 0.0), np.full((400, 1), 0.2)  # 4 s: across the switch at 3 s
    analytic = run(
        gym.make("fuzzygym/VerticalPendulumGerber-v1", params={"inertia_schedule": "switch"}), start, actions
    )
    rigid = run(
        gym.make("fuzzygym/VerticalPendulumGerber-v1", params={"inertia_schedule": "switch"}, plant="pymunk"),
        start,
        actions,
    )
    assert np.abs(rigid[:, 0] - analytic[:, 0]).max() < 0.03


@pytest.mark.parametrize(
    ("overrides", "named"),
    [
        ({"plant": "bullet"}, "'bullet'"),
        ({"plant": "pymunk", "viscous_friction": -0.1}, "viscous_friction"),
        ({"plant": "pymunk", "coulomb_friction": (0.1, float("nan"))}, "coulomb_friction"),
        ({"plant": "pymunk", "viscous_friction": (0.1, 0.1, 0.1)}, "viscous_friction"),
        ({"viscous_friction": 0.1}, "viscous_friction"),
        ({"coulomb_friction": 0.1}, "coulomb_friction"),
        ({"engine_substeps": 5}, "engine_substeps"),
        ({"plant": "pymunk", "engine_substeps": 0}, "engine_substeps"),
        ({"plant": "pymunk", "substeps": 4}, "substeps"),
        ({"plant": "pymunk", "params": {"theta3": 0.03}}, "theta3"),
    ],
)
def test_bad_engine_options_raise_value_error_naming_them(overrides, named):
    with pytest.raises(ValueError, match=named):
        gym.make("fuzzygym/PendubotBalance-v1", **overrides)


@pytest.mark.parametrize("name", ["dr106-step", "realaigym-pendubot"])
def test_plants_without_a_pymunk_build_refuse_it(name):
    with pytest.raises(ValueError, match=get_task(name).plant):
        FuzzyGymEnv(name, plant="pymunk")
    assert get_task(name).plant not in PYMUNK_BUILDS


@pytest.mark.parametrize(
    ("env_id", "overrides"),
    [
        ("fuzzygym/PendubotBalance-v1", {}),
        ("fuzzygym/PendubotSwingup-v1", {"viscous_friction": 0.01, "coulomb_friction": (0.05, 0.0)}),
        ("fuzzygym/VerticalPendulumGerber-v1", {"params": {"inertia_schedule": "oscillate"}}),
        ("fuzzygym/HorizontalPendulumStep-v1", {"engine_substeps": 3}),
    ],
)
def test_pymunk_environment_pickles_and_the_copy_steps_to_the_last_bit(env_id, overrides):
    fresh = pickle.loads(pickle.dumps(gym.make(env_id, plant="pymunk", **overrides)))  # never reset
    fresh.reset(seed=1)
    env = gym.make(env_id, plant="pymunk", **overrides)
    env.reset(seed=1)
    rng = np.random.default_rng(3)
    for _ in range(40):  # mid-episode: the joints carry warm-start impulses
        action = rng.uniform(-1, 1, env.action_space.shape).astype(np.float32)
        env.step(action)
        fresh.step(action)
    copy = pickle.loads(pickle.dumps(env))
    for _ in range(200):
        action = rng.uniform(-1, 1, env.action_space.shape).astype(np.float32)
        expected, got = env.step(action), copy.step(action)
        np.testing.assert_array_equal(got[0], expected[0])
        np.testing.assert_array_equal(got[4]["state"], expected[4]["state"])
        assert got[1:4] == expected[1:4]
        np.testing.assert_array_equal(fresh.step(action)[4]["state"], expected[4]["state"])
    np.testing.assert_array_equal(copy.reset(seed=5)[0], env.reset(seed=5)[0])


def test_batched_pymunk_environment_pickles():
    vec = gym.make_vec(
        "fuzzygym/PendubotBalance-v1", num_envs=2, vectorization_mode="vector_entry_point", plant="pymunk"
    )
    vec.reset(seed=0)
    actions = np.random.default_rng(4).uniform(-1, 1, (60, 2, 1))
    for a in actions[:30]:
        vec.step(a)
    copy = pickle.loads(pickle.dumps(vec))
    for a in actions[30:]:
        np.testing.assert_array_equal(copy.step(a)[0], vec.step(a)[0])
