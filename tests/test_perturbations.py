"""The robustness suite's perturbation wrappers (envs/perturbations.py) and the suite itself
(evaluation/robustness.py)."""

import math

import numpy as np
import pytest

from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.perturbations import (
    DisturbancePulses,
    EncoderQuantization,
    FirstOrderActuator,
    InitialSpread,
    InputDelay,
    ObservationNoise,
    TorqueNoise,
)
from fuzzygym.envs.tasks import TASKS, get_task
from fuzzygym.evaluation.robustness import CATEGORIES, Perturbation, robustness_score, suite

RES = 2 * math.pi / 1250


def _actions(n, seed=0, shape=(1,)):
    return np.random.default_rng(seed).uniform(-1.0, 1.0, (n, *shape))


def _torques(env, actions, seed=0):
    env.reset(seed=seed)
    out = []
    for a in actions:
        *_, info = env.step(a)
        out.append(info["torque"].copy())
    return np.asarray(out)


# --- delay ---------------------------------------------------------------------------------


@pytest.mark.parametrize("k", [0, 1, 3, 10])
def test_delay_shifts_applied_torque_by_exactly_k_steps(k):
    actions = _actions(60)
    limit = get_task("hpend-step").torque_limit[0]
    torques = _torques(InputDelay(FuzzyGymEnv("hpend-step"), k), actions)
    expected = np.zeros_like(torques)
    expected[k:] = actions[: len(actions) - k] * limit
    np.testing.assert_allclose(torques, expected, rtol=0, atol=1e-4)  # float32 actions
    if k:
        assert np.all(torques[:k] == 0.0)
        assert not np.allclose(torques[k:], actions[k:] * limit, atol=1e-3)  # not undelayed


# --- measurement ---------------------------------------------------------------------------


def _encoder_run(task="vpend-gerber", steps=150):
    env = EncoderQuantization(FuzzyGymEnv(task), counts_per_rev=1250, velocity_window=3)
    n = env.unwrapped.task.n_dof
    obs, info = env.reset(seed=0)
    records = [(obs, info)]
    for _ in range(steps):
        obs, _, terminated, _truncated, info = env.step(np.zeros(env.action_space.shape))
        records.append((obs, info))
        assert not terminated
    return env, n, records


def test_encoder_angles_are_floor_multiples_of_the_resolution():
    _env, n, records = _encoder_run()
    moved = set()
    for obs, info in records:
        measured = info["measured_state"][:n]
        true = info["state"][:n]
        counts = np.round(measured / RES)
        assert np.all(np.abs(measured - counts * RES) <= 1e-12)
        np.testing.assert_array_equal(measured, np.floor(true / RES) * RES)
        assert np.all(measured <= true) and np.all(true - measured < RES)
        np.testing.assert_array_equal(obs[:n], measured.astype(np.float32))
        moved.add(float(counts[0]))
    assert len(moved) > 20  # the pendulum swings through many counts


def test_encoder_velocity_is_mean_of_last_three_differences():
    env, n, records = _encoder_run()
    dt = env.unwrapped.task.control_period
    angles = np.array([info["measured_state"][:n] for _, info in records])
    velocities = np.array([info["measured_state"][n:] for _, info in records])
    assert np.all(velocities[0] == 0.0)  # a single sample at reset
    for i in range(3, len(records)):
        diffs = np.diff(angles[i - 3 : i + 1], axis=0) / dt
        np.testing.assert_allclose(velocities[i], diffs.mean(axis=0), rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(records[i][0][n : 2 * n], velocities[i].astype(np.float32), rtol=1e-6)
    # not the true velocity, nor a single difference
    true = np.array([info["state"][n:] for _, info in records])
    assert np.max(np.abs(velocities[3:] - true[3:])) > 1e-3
    single = np.diff(angles, axis=0) / dt
    assert np.max(np.abs(velocities[3:] - single[2:])) > 1e-3


def test_encoder_leaves_reference_part_alone():
    env, n, records = _encoder_run("pendubot-track", steps=20)
    obs, _ = records[-1]
    np.testing.assert_array_equal(obs[2 * n :], env.unwrapped.sim.obs[0][2 * n :])


def test_measurement_noise_spread_and_seed():
    std = 0.01

    def run(seed):
        env = ObservationNoise(FuzzyGymEnv("hpend-step", horizon=120.0), std)
        obs, info = env.reset(seed=seed)
        noise = [obs[:2] - info["state"]]
        for _ in range(2000):
            obs, _, _, _, info = env.step(np.zeros(1))
            noise.append(obs[:2] - info["state"])
        return np.asarray(noise, dtype=np.float64)

    a, b, c = run(3), run(3), run(4)
    for j in range(2):
        assert abs(a[:, j].std() - std) < 0.1 * std
        assert abs(a[:, j].mean()) < 0.1 * std
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)


# --- actuator ------------------------------------------------------------------------------


def test_torque_noise_spread_clip_and_seed():
    limit = get_task("hpend-step").torque_limit[0]

    def run(seed, action=0.0, std=0.1):
        env = TorqueNoise(FuzzyGymEnv("hpend-step", horizon=120.0), std)
        return _torques(env, np.full((2000, 1), action), seed=seed)[:, 0] / limit

    a, b, c = run(1), run(1), run(2)
    assert abs(a.std() - 0.1) < 0.01 and abs(a.mean()) < 0.01
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    saturated = run(1, action=1.0)
    assert saturated.max() <= 1.0 + 1e-12 and np.sum(saturated == 1.0) > 800


def test_first_order_actuator_follows_recursion_exactly():
    limit = get_task("hpend-step").torque_limit[0]
    commands = _actions(50, seed=5)
    env = FirstOrderActuator(FuzzyGymEnv("hpend-step"), k=0.3)
    for _ in range(2):  # previous returns to 0 on reset
        torques = _torques(env, commands)[:, 0]
        previous, expected = 0.0, []
        for c in commands[:, 0]:
            previous = previous + 0.3 * (c - previous)
            expected.append(previous)
        np.testing.assert_allclose(torques, np.asarray(expected) * limit, rtol=1e-12, atol=1e-12)
    ideal = _torques(FirstOrderActuator(FuzzyGymEnv("hpend-step"), k=1.0), commands)[:, 0]
    np.testing.assert_allclose(ideal, commands[:, 0] * limit, rtol=1e-12)


# --- disturbance ---------------------------------------------------------------------------


def test_disturbance_pulses_magnitude_duration_period():
    task = get_task("hpend-step")  # control period 0.05 s
    limit = task.torque_limit[0]
    phases = set()
    for seed in range(6):
        env = DisturbancePulses(FuzzyGymEnv(task), magnitude=0.3, duration=0.1, period=1.0)
        torques = _torques(env, np.zeros((task.horizon_steps, 1)), seed=seed)[:, 0] / limit
        on = np.isclose(torques, 0.3, rtol=0, atol=1e-12)
        assert np.all(on | (torques == 0.0))
        starts = np.flatnonzero(on & ~np.r_[False, on[:-1]])
        ends = np.flatnonzero(on & ~np.r_[on[1:], False])
        assert len(starts) >= 11
        assert np.all(np.diff(starts) == 20)  # 1 s period
        assert np.all((ends - starts + 1)[:-1] == 2)  # 0.1 s pulses
        assert 0 <= starts[0] < 20
        assert starts[0] == env.phase_steps
        phases.add(int(starts[0]))
        again = DisturbancePulses(FuzzyGymEnv(task), magnitude=0.3, duration=0.1, period=1.0)
        np.testing.assert_array_equal(
            _torques(again, np.zeros((40, 1)), seed=seed)[:, 0] / limit, torques[:40]
        )
    assert len(phases) > 1  # the phase is random across seeds


# --- initial conditions --------------------------------------------------------------------


def test_initial_spread_bounds_and_reproducible():
    task = get_task("vpend-gerber")  # nominal (2.0, -1.0)
    spread = np.array([0.1, 0.5])
    env = InitialSpread(FuzzyGymEnv(task), spread)
    nominal = np.asarray(task.initial_state)
    states = np.array([env.reset(seed=s)[1]["state"] for s in range(200)])
    offsets = states - nominal
    assert np.all(np.abs(offsets) <= spread)
    assert np.all(offsets.max(axis=0) > 0.8 * spread) and np.all(offsets.min(axis=0) < -0.8 * spread)
    np.testing.assert_array_equal(env.reset(seed=7)[1]["state"], states[7])
    assert not np.array_equal(states[7], states[8])
    _, info = env.reset(seed=7, options={"state": [0.5, 0.0]})
    np.testing.assert_array_equal(info["state"], [0.5, 0.0])
    # scalar spread; zero spread is the nominal point even where the task has its own spread
    balance = get_task("pendubot-balance")
    fixed = InitialSpread(FuzzyGymEnv(balance), 0.0)
    np.testing.assert_array_equal(fixed.reset(seed=1)[1]["state"], balance.initial_state)


# --- arguments -----------------------------------------------------------------------------


def _hpend():
    return FuzzyGymEnv("hpend-step")


@pytest.mark.parametrize(
    "build, shown",
    [
        (lambda: EncoderQuantization(_hpend(), counts_per_rev=0), "counts_per_rev = 0"),
        (lambda: EncoderQuantization(_hpend(), counts_per_rev=12.5), "counts_per_rev = 12.5"),
        (lambda: EncoderQuantization(_hpend(), velocity_window=-2), "velocity_window = -2"),
        (lambda: TorqueNoise(_hpend(), std=-0.1), "-0.1"),
        (lambda: TorqueNoise(_hpend(), std=float("nan")), "nan"),
        (lambda: FirstOrderActuator(_hpend(), k=0), "k = 0"),
        (lambda: FirstOrderActuator(_hpend(), k=1.5), "k = 1.5"),
        (lambda: FirstOrderActuator(_hpend(), k="fast"), "fast"),
        (lambda: DisturbancePulses(_hpend(), magnitude=float("inf"), duration=0.1, period=1.0), "inf"),
        (lambda: DisturbancePulses(_hpend(), magnitude=0.2, duration=0.01, period=1.0), "0.01"),
        (lambda: DisturbancePulses(_hpend(), magnitude=0.2, duration=-1.0, period=1.0), "-1.0"),
        (lambda: DisturbancePulses(_hpend(), magnitude=0.2, duration=0.5, period=0.5), "period = 0.5"),
        (lambda: InitialSpread(_hpend(), spread=-1.0), "-1.0"),
        (lambda: InitialSpread(_hpend(), spread=[0.1, 0.2, 0.3]), r"\[0.1, 0.2, 0.3\]"),
        (lambda: InputDelay(_hpend(), 2.5), "2.5"),
        (lambda: ObservationNoise(_hpend(), -0.3), "-0.3"),
        (lambda: suite("hpend-step", categories=["wind"]), "wind"),
        (lambda: suite("hpend-step", levels={"delay": ["7T"]}), "7T"),
    ],
)
def test_bad_arguments_raise_value_error_naming_the_value(build, shown):
    with pytest.raises(ValueError, match=shown):
        build()


# --- the suite -----------------------------------------------------------------------------


def test_suite_categories_and_levels():
    perturbations = suite("hpend-step")
    assert {p.category for p in perturbations} == set(CATEGORIES)
    for category in CATEGORIES:
        count = sum(p.category == category for p in perturbations)
        assert 1 <= count <= (4 if category != "mismatch" else 20), category
    names = [p.name for p in perturbations]
    assert len(set(names)) == len(names)
    assert {"mismatch/J=6.58", "mismatch/J=12.58", "mismatch/Jx0.75", "mismatch/Jx1.25"} <= set(names)
    vpend = {p.level for p in suite("vpend-gerber", categories=["mismatch"])}
    assert {"inertia=switch", "inertia=oscillate", "inertia=angle"} <= vpend
    assert not any("inertia" in p.level for p in suite("dr106-step"))
    assert "delay/10T" in names and "encoder/1250cpr/3" in names
    subset = suite("hpend-step", categories=["delay", "actuator"], levels={"delay": ["1T", "10T"]})
    assert [p.name for p in subset] == [
        "delay/1T",
        "delay/10T",
        "actuator/k=0.5",
        "actuator/k=0.2",
        "actuator/k=0.1",
    ]


def test_suite_mismatch_changes_the_plant():
    task = get_task("hpend-step")
    (heavy,) = [p for p in suite(task) if p.level == "J=12.58"]
    assert heavy.make_env(task).unwrapped.sim.plant_params.J == 12.58
    (scaled,) = [p for p in suite(task) if p.level == "Jx0.75"]
    assert scaled.make_env(task).unwrapped.sim.plant_params.J == 0.75


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(TASKS))
def test_suite_envs_reset_and_step(name):
    task = get_task(name)
    for perturbation in suite(task):
        env = perturbation.make_env(task)
        obs, info = env.reset(seed=0)
        assert obs.shape == env.observation_space.shape and obs.dtype == np.float32
        for _ in range(2):
            obs, reward, _terminated, _truncated, info = env.step(np.zeros(env.action_space.shape))
        assert np.all(np.isfinite(obs)) and math.isfinite(reward), perturbation.name
        assert np.all(np.isfinite(info["state"]))


def test_robustness_score_by_hand():
    p = Perturbation("delay", "1T")
    results = [
        ("delay", True),
        (p, False),
        {"category": "delay", "success": True},
        {"category": "noise", "is_success": False},
        ("noise", False),
        ("encoder", True),
    ]
    score = robustness_score(results)
    assert score["categories"] == pytest.approx({"delay": 2 / 3, "noise": 0.0, "encoder": 1.0})
    assert score["overall"] == pytest.approx((2 / 3 + 0.0 + 1.0) / 3)
    with pytest.raises(ValueError, match="empty"):
        robustness_score([])
    with pytest.raises(ValueError, match="category"):
        robustness_score([{"success": True}])
