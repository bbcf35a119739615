"""RealAIGym's robustness_v2 (fuzzygym.evaluation.realaigym_robustness) against its reference,
double_pendulum@1e8544e: the grids and categories as its files give them, each perturbation
against a re-implementation of its Simulator's step (one copy at a time), the scores as its
get_scores computes them, and two controllers' scores."""

import dataclasses
import math
import re

import numpy as np
import pytest

from fuzzygym.controllers import make
from fuzzygym.controllers.base import Controller
from fuzzygym.controllers.batch import BatchController, make_batch
from fuzzygym.controllers.registry import CONTROLLERS
from fuzzygym.controllers.rollout import run_batch
from fuzzygym.envs.batch_perturbations import (
    BatchAddedTorque,
    BatchMeasurementDelay,
    BatchObservationNoise,
    BatchTorqueNoise,
    BatchTorqueResponse,
    from_chains,
)
from fuzzygym.envs.tasks import configure, get_task
from fuzzygym.evaluation import realaigym_robustness as rr

# data/system_identification/identified_parameters/design_C.1/model_1.0/model_parameters.yml,
# then sim_parameters.py: set_motor_inertia(0.0), set_damping([0.0, 0.0]), set_cfric([0.0, 0.0]).
C1 = {
    "m1": 0.5234602302310271,
    "m2": 0.6255677234174437,
    "l1": 0.2,
    "l2": 0.3,
    "r1": 0.2,
    "r2": 0.25569305436052964,
    "I1": 0.031887199591513114,
    "I2": 0.05086984812807257,
    "Ir": 0.0,
    "gr": 6.0,
    "b1": 0.0,
    "b2": 0.0,
    "cf1": 0.0,
    "cf2": 0.0,
    "g": 9.81,
}
DT = 0.002


@pytest.fixture(scope="module")
def task():
    """The v2 board's plant whatever the plant file's defaults are: the reference's C.1 values."""
    return configure(get_task("realaigym-pendubot"), params=C1)


# --- the protocol as the reference defines it ------------------------------------------------


def test_grids_and_categories_are_the_references(task):
    # leaderboard/pendubot/robustness_v2/benchmark_controller.py
    n_var = 21
    mpar_vars = ["Ir", "m1r1", "I1", "b1", "cf1", "m2r2", "m2", "I2", "b2", "cf2"]

    def get_par_list(x0, min_rel, max_rel, n):  # analysis/utils.py
        if x0 != 0:
            if n % 2 == 0:
                n = n + 1
            li = np.linspace(min_rel, max_rel, n)
        else:
            li = np.linspace(0, max_rel, n)
        return li * x0

    m, r, inertia = (C1["m1"], C1["m2"]), (C1["r1"], C1["r2"]), (C1["I1"], C1["I2"])
    modelpar_var_lists = {
        "Ir": np.linspace(0.0, 1e-4, n_var),
        "m1r1": get_par_list(m[0] * r[0], 0.75, 1.25, n_var),
        "I1": get_par_list(inertia[0], 0.75, 1.25, n_var),
        "b1": np.linspace(-0.1, 0.1, n_var),
        "cf1": np.linspace(-0.2, 0.2, n_var),
        "m2r2": get_par_list(m[1] * r[1], 0.75, 1.25, n_var),
        "m2": get_par_list(m[1], 0.75, 1.25, n_var),
        "I2": get_par_list(inertia[1], 0.75, 1.25, n_var),
        "b2": np.linspace(-0.1, 0.1, n_var),
        "cf2": np.linspace(-0.2, 0.2, n_var),
    }
    protocol = rr.V2
    assert protocol.n_var == n_var and list(protocol.model_parameters) == mpar_vars
    levels = protocol.model_levels(task.plant_params().as_dict())
    assert list(levels) == mpar_vars
    for name in mpar_vars:
        np.testing.assert_array_equal(levels[name], modelpar_var_lists[name], err_msg=name)
    assert protocol.meas_noise_mode == "vel"
    np.testing.assert_array_equal(protocol.meas_noise_sigmas(), np.linspace(0.0, 0.5, n_var))
    np.testing.assert_array_equal(protocol.u_noise_sigmas(), np.linspace(0.0, 1.1, n_var))
    np.testing.assert_array_equal(protocol.u_responses(), np.linspace(0.1, 2.0, n_var))
    assert protocol.delay_mode == "posvel"
    np.testing.assert_array_equal(protocol.delays(), np.linspace(0.0, 0.04, n_var))
    # simulation.py get_measurement: n_delay = int(self.delay / dt) + 1, the state n_delay - 1 steps old
    assert protocol.delay_steps() == [int(d / DT) + 1 - 1 for d in np.linspace(0.0, 0.04, n_var)]
    assert protocol.delay_steps() == list(range(21))
    # benchmark.py benchmark(repetitions=10) is not overridden; the perturbation settings
    assert protocol.repetitions == 10 and protocol.perturbation_repetitions == 50
    assert protocol.perturbations_per_joint == 3 and protocol.perturbation_min_t_dist == 1.0
    assert protocol.perturbation_sigma_minmax == (0.05, 0.1)
    assert protocol.perturbation_amp_minmax == (0.5, 5.0)
    # eps = [0.35, 0.35, 1.0, 1.0]; check_only_final_state = True; sim_parameters.py
    assert protocol.epsilon == (0.35, 0.35, 1.0, 1.0) and protocol.goal == (np.pi, 0.0, 0.0, 0.0)
    assert (protocol.dt, protocol.t_final, protocol.x0) == (0.002, 10.0, (0.0, 0.0, 0.0, 0.0))
    assert protocol.horizon_steps == 5000 == task.horizon_steps
    assert rr.ACTUATOR_LIMIT == 6.0  # mpar.set_torque_limit([6.0, 0.0])
    # benchmark_scores.get_scores keys, in create_leaderboard.py's final_score order
    assert rr.CATEGORIES == (
        "model",
        "measurement_noise",
        "u_noise",
        "u_responsiveness",
        "delay",
        "perturbation",
    )
    chosen = rr.episodes(task)
    counts = {c: sum(e.category == c for e in chosen) for c in rr.CATEGORIES}
    assert counts == {
        "model": 210,
        "measurement_noise": 210,
        "u_noise": 210,
        "u_responsiveness": 21,
        "delay": 21,
        "perturbation": 50,
    }


def test_model_levels_change_what_the_reference_changes(task):
    nominal = task.plant_params().as_dict()
    chosen = {(e.parameter, e.level): e for e in rr.episodes(task) if e.category == "model"}
    # benchmark.py check_modelpar_robustness: m1r1 -> com = [var / m1, r2], masses kept; ...
    assert chosen["m1r1", 0].params == {"r1": 0.75 * (nominal["m1"] * nominal["r1"]) / nominal["m1"]}
    assert chosen["m2r2", 20].params == {"r2": 1.25 * (nominal["m2"] * nominal["r2"]) / nominal["m2"]}
    assert chosen["m2", 0].params == {"m2": 0.75 * nominal["m2"]}
    assert chosen["b1", 0].params == {"b1": -0.1} and chosen["cf2", 20].params == {"cf2": 0.2}
    assert chosen["Ir", 20].params == {"Ir": 1e-4}


def test_final_state_success_is_check_goal_success():
    # benchmark.py check_goal_success: wrap_angles_top (x0 % 2pi, (x1 + pi) % 2pi - pi), strict <
    assert rr.final_state_success([np.pi, 0.0, 0.0, 0.0])
    assert rr.final_state_success([-np.pi + 0.34, 2 * np.pi - 0.3, 0.99, -0.99])
    assert not rr.final_state_success([np.pi + 0.35, 0.0, 0.0, 0.0])
    assert not rr.final_state_success([np.pi, 0.0, 1.0, 0.0])
    assert not rr.final_state_success([0.0, 0.0, 0.0, 0.0])
    assert not rr.final_state_success([np.pi, np.pi, 0.0, 0.0])


def test_scores_are_get_scores():
    successes = {
        "model": {"Ir": (True, False, True), "b1": (False, False, True)},  # 3 of 6
        # 6 of 10 passes (> 0.5); 5 of 10 does not
        "measurement_noise": ((True,) * 6 + (False,) * 4, (True,) * 5 + (False,) * 5),
        "u_noise": ((True,) * 10, (False,) * 10),
        "u_responsiveness": (True, True, False, True),
        "delay": (False, False, True, True),
        "perturbation": (True,) * 3 + (False,),
    }
    scores = rr.category_scores(successes)
    assert scores == {
        "model": 0.5,
        "measurement_noise": 0.5,
        "u_noise": 0.5,
        "u_responsiveness": 0.75,
        "delay": 0.5,
        "perturbation": 0.75,
    }
    assert rr.overall_score(scores) == pytest.approx((0.5 * 4 + 0.75 * 2) / 6, abs=1e-15)


# leaderboards/pendubot_simulation_robustness_leaderboard_v2.csv of real_ai_gym_leaderboard@81ea5bc,
# its rows in the file's order: controller, username, the six categories in % (the file's columns:
# Model, Velocity Noise, Torque Noise, Torque Step Response, Time delay, Perturbations), overall.
PUBLISHED_FILE = (
    ("mcpilco", "turcato-niccolo", (24.8, 76.2, 61.9, 95.2, 28.6, 82.0), 0.614),
    ("History SAC", "tfaust", (68.1, 47.6, 100.0, 100.0, 100.0, 46.0), 0.770),
    ("AR-EAPO", "rnilva", (87.6, 81.0, 100.0, 100.0, 81.0, 98.0), 0.913),
    ("iLQR Riccati Gains", "fwiebe", (5.2, 38.1, 9.5, 85.7, 14.3, 0.0), 0.255),
    ("evolsac", "AlbertoSinigaglia", (75.2, 57.1, 100.0, 100.0, 71.4, 68.0), 0.786),
    ("TVLQR", "fwiebe", (62.9, 90.5, 100.0, 100.0, 42.9, 64.0), 0.767),
    ("iLQR MPC stabilization", "fwiebe", (31.9, 90.5, 100.0, 100.0, 38.1, 44.0), 0.674),
)


def test_the_published_board_is_the_reference_files_one_copy():
    from fuzzygym.evaluation import realaigym

    board = rr.PUBLISHED
    assert board is realaigym.PUBLISHED_BOARDS["robustness_v2"]  # one copy, shared
    assert (board.repo, board.commit, board.file) == (
        "dfki-ric-underactuated-lab/real_ai_gym_leaderboard",
        "81ea5bc877d4371d6d938b711a27e0c3fbb923f2",
        "leaderboards/pendubot_simulation_robustness_leaderboard_v2.csv",
    )
    assert board.design == "C.1 / model 1.0"
    got = [(e["controller"], e["username"], rr.published_percent(e), e["score"]) for e in board.entries]
    assert got == list(PUBLISHED_FILE)
    assert list(rr.BOARD_KEYS) == list(rr.CATEGORIES) == list(rr.BOARD_COLUMNS)
    for name, _, percent, score in PUBLISHED_FILE:
        # each overall is the mean of its six categories (their one-decimal rounding aside)
        assert abs(sum(percent) / 600 - score) <= 0.0006, name


# --- each perturbation against the reference's Simulator step --------------------------------


def _reference_rhs(x, tau, p):
    """model/plant.py ``DoublePendulumPlant.rhs`` (formulas "UnderactuatedLecture") with the
    Pendubot's ``B = [[1, 0], [0, 0]]`` (``torque_limit[1] == 0``): ``M^-1 (G + B tau - C q' - F)``,
    written out in floats (``M^-1`` as the 2 x 2 inverse; the reference calls np.linalg.inv)."""
    q1, q2, dq1, dq2 = x
    m1, m2, l1, r1, r2, I1, I2 = p["m1"], p["m2"], p["l1"], p["r1"], p["r2"], p["I1"], p["I2"]
    Ir, gr, g = p["Ir"], 6, p["g"]  # the benchmarker builds DoublePendulumPlant without gear_ratio: 6
    m00 = I1 + I2 + m2 * l1**2.0 + 2 * m2 * l1 * r2 * math.cos(q2) + gr**2.0 * Ir + Ir
    m01 = I2 + m2 * l1 * r2 * math.cos(q2) - gr * Ir
    m10 = I2 + m2 * l1 * r2 * math.cos(q2) - gr * Ir
    m11 = I2 + gr**2.0 * Ir
    C00 = -2 * m2 * l1 * r2 * math.sin(q2) * dq2
    C01 = -m2 * l1 * r2 * math.sin(q2) * dq2
    C10 = m2 * l1 * r2 * math.sin(q2) * dq1
    G0 = -m1 * g * r1 * math.sin(q1) - m2 * g * (l1 * math.sin(q1) + r2 * math.sin(q1 + q2))
    G1 = -m2 * g * r2 * math.sin(q1 + q2)
    F0 = p["b1"] * dq1 + p["cf1"] * math.atan(100 * dq1)
    F1 = p["b2"] * dq2 + p["cf2"] * math.atan(100 * dq2)
    f0 = G0 + (1 * tau[0] + 0 * tau[1]) - (C00 * dq1 + C01 * dq2) - F0
    f1 = G1 + (0 * tau[0] + 0 * tau[1]) - (C10 * dq1) - F1
    det = m00 * m11 - m01 * m10
    return (dq1, dq2, (m11 * f0 - m01 * f1) / det, (m00 * f1 - m10 * f0) / det)


class _PD(Controller):
    """A cheap state feedback that saturates and swings (the perturbations' tests: a swing-up
    controller costs too much per step in a Python loop): ``u = -8 e1 - q1' + q2' / 2``, ``e1``
    the wrapped shoulder error."""

    name = "test-pd"
    supported_tasks = ("realaigym-pendubot",)

    @classmethod
    def parameter_space(cls, task):
        return ()

    def act(self, observation):
        q1, dq1, dq2 = float(observation[0]), float(observation[2]), float(observation[3])
        error = (q1 - math.pi + math.pi) % (2 * math.pi) - math.pi
        return np.array([-8.0 * error - dq1 + 0.5 * dq2])


@pytest.fixture(scope="module")
def pd():
    with pytest.MonkeyPatch.context() as patch:
        patch.setitem(CONTROLLERS, _PD.name, _PD)
        yield _PD.name


def reference_steps(
    controller,
    p,
    trace,
    *,
    meas=None,
    unoise=None,
    response=1.0,
    delay=0,
    delay_mode="posvel",
    pert=None,
    action_limit=6.0,
):
    """simulation.py ``Simulator.controller_step``, step by step along ``trace``: from the
    trace's state ``x_k`` (and, for the delay, its earlier states) the reference's measurement
    (``get_measurement``: delay, then noise ``meas = (sigmas, z)``), the controller's command,
    the torque it applies (``get_real_applied_u``: responsiveness, noise ``unoise = (sigma, z)``,
    clip to ``[6, 0]``, perturbation ``pert[j][int(t / dt)]`` with ``t`` accumulated) and its
    RK4 step to ``x_{k+1}``. Returns ``(x_{k+1} per step, torque on joint 1 per step)``; stepping
    from the trace's own states keeps the comparison free of the chaos of a swing-up, which
    would blow rounding differences up over an episode. Written in floats, element by element
    as the reference's numpy operations on its 2- and 4-vectors.

    The controller is fed as this project feeds every controller: the measured state as a
    float32 observation (noise added to it in float64), its torque reaching the plant as a float32
    action of the task's ``torque_limit`` (``action_limit``)."""
    states = np.asarray(trace.state)
    steps = len(states) - 1
    nexts, applied = np.empty((steps, 4)), np.empty(steps)
    t, last = 0.0, None
    controller.reset(0)
    obs = np.array([0.0, 0.0, 0.0, 0.0, np.pi, 0.0, 0.0, 0.0], dtype=np.float32)
    for k in range(steps):
        x = states[k].tolist()
        x_meas = list(x)
        if delay + 1 > 1:  # n_delay = int(delay / dt) + 1; x_values[max(-n_delay, -len_X)]
            old = states[max(k - delay, 0)].tolist()
            x_meas = old if delay_mode == "posvel" else x_meas[:2] + old[2:]
        obs[:4] = x_meas
        if meas is not None:  # np.random.normal(x_meas, sigmas) = x_meas + sigmas z
            obs[:4] = obs[:4].astype(np.float64) + meas[1][k] * meas[0]
        action = np.float32(min(1.0, max(-1.0, float(controller.act(obs)[0]) / action_limit)))
        u0 = float(action) * action_limit
        last0, last1 = last if last is not None else (0.0, 0.0)
        nu0 = last0 + response * (u0 - last0)
        nu1 = last1 + response * (0.0 - last1)
        if unoise is not None:
            nu0 = nu0 + unoise[0] * unoise[1][k]
        nu0 = min(6.0, max(-6.0, nu0))
        nu1 = 0.0  # np.clip(nu[1], -0.0, 0.0)
        if pert is not None:
            index = int(t / DT)
            if index < len(pert[0]):
                nu0 += pert[0][index]
            if index < len(pert[1]):
                nu1 += pert[1][index]
        tau = (nu0, nu1)
        k1 = _reference_rhs(x, tau, p)
        k2 = _reference_rhs([x[j] + 0.5 * DT * k1[j] for j in range(4)], tau, p)
        k3 = _reference_rhs([x[j] + 0.5 * DT * k2[j] for j in range(4)], tau, p)
        k4 = _reference_rhs([x[j] + DT * k3[j] for j in range(4)], tau, p)
        nexts[k] = [x[j] + DT * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]) / 6.0 for j in range(4)]
        applied[k] = nu0
        t += DT
        last = tau
    return nexts, applied


def _reference_of(episode, task, controller, trace):
    """The reference's steps along ``trace`` of one protocol episode, its settings re-derived
    from the reference's definitions."""
    p = {**task.plant_params().as_dict()}
    steps = len(trace.state) - 1
    kwargs = {}
    if episode.category == "model":
        value = episode.value
        if episode.parameter == "m1r1":
            p["r1"] = value / p["m1"]
        elif episode.parameter == "m2r2":
            p["r2"] = value / p["m2"]
        else:
            p[episode.parameter] = value
    elif episode.category == "measurement_noise":
        z = np.random.default_rng([episode.seed, BatchObservationNoise.salt]).normal(0.0, 1.0, (steps + 1, 4))
        kwargs["meas"] = (np.array([0.0, 0.0, episode.value, episode.value]), z)
    elif episode.category == "u_noise":
        z = np.random.default_rng([episode.seed, BatchTorqueNoise.salt]).normal(0.0, 1.0, (steps + 1, 1))
        kwargs["unoise"] = (episode.value, z[:, 0])
    elif episode.category == "u_responsiveness":
        kwargs["response"] = episode.value
    elif episode.category == "delay":
        kwargs["delay"] = int(episode.value / DT)
    elif episode.category == "perturbation":
        drawn = rr.gauss_perturbation(np.random.default_rng([0, rr.PERTURBATION_SALT, episode.repetition]))
        kwargs["pert"] = drawn["array"]
        kwargs["action_limit"] = 6.0 + rr.PERTURBATION_ROOM
    return reference_steps(controller, p, trace, **kwargs)


def _assert_steps_match(trace, expected, label):
    nexts, applied = expected
    state_error = np.abs(np.asarray(trace.state)[1:] - nexts).max()
    torque_error = np.abs(np.asarray(trace.torque)[:, 0] - applied).max()
    assert state_error < 1e-11 and torque_error < 1e-11, (label, state_error, torque_error)


def test_each_perturbation_is_the_references_step(task, pd):
    """One or two episodes of every kind, whole, batched together as robustness_v2 batches them,
    each step against the reference's step."""
    picks = {
        ("model", "b1", 0),
        ("model", "cf2", 0),
        ("model", "m1r1", 20),
        ("model", "m2r2", 0),
        ("model", "Ir", 20),
        ("measurement_noise", None, 15),
        ("u_noise", None, 12),
        ("u_responsiveness", None, 0),
        ("u_responsiveness", None, 20),
        ("delay", None, 12),
        ("perturbation", None, 1),
    }
    everything = rr.episodes(task)
    noisy = ("measurement_noise", "u_noise")
    chosen = [
        e
        for e in everything
        if (e.category, e.parameter, e.level) in picks
        and e.repetition
        in ((0, 3) if e.category in noisy else (e.level,) if e.category == "perturbation" else (0,))
    ]
    assert len(chosen) == len(picks) + 2  # the noise levels' repetitions 0 and 3
    controller = make(pd, task)
    # 3 s of each, the perturbation episode whole (its pulses come after 1 s, the last near 10 s)
    short = [e for e in chosen if e.category != "perturbation"]
    pulsed = [e for e in chosen if e.category == "perturbation"]
    traces = rr.run_episodes(pd, task, {}, short, horizon=3.0) + rr.run_episodes(pd, task, {}, pulsed)
    for episode, trace in zip(short + pulsed, traces):
        assert len(trace.time) == (5001 if episode.category == "perturbation" else 1501)
        label = (episode.category, episode.parameter, episode.level)
        _assert_steps_match(trace, _reference_of(episode, task, controller, trace), label)
    assert np.abs(np.asarray(pulsed[0].layer[1]["torque"])).max() > 1.0  # a pulse hit joint 1


def test_perturbation_torque_is_indexed_by_accumulated_time():
    array = np.arange(10.0).reshape(1, -1).repeat(2, axis=0)
    protocol = dataclasses.replace(rr.V2, t_final=0.02)
    torque = rr.perturbation_torque(array, protocol)
    t, expected = 0.0, []
    for _ in range(protocol.horizon_steps):
        expected.append(array[0][int(t / DT)])
        t += DT
    np.testing.assert_array_equal(torque[:, 0], expected)
    full = rr.perturbation_torque(np.arange(5000.0).reshape(1, -1).repeat(2, axis=0))
    lags = np.flatnonzero(full[:, 0] != np.arange(5000))
    assert len(lags) > 1000 and np.all(full[lags, 0] == lags - 1)  # int(t / dt) lags by one there


def test_gauss_perturbation_is_the_references_draw():
    drawn = rr.gauss_perturbation(np.random.default_rng(5))
    mu, sigma, amplitude = drawn["mu"], drawn["sigma"], drawn["amplitude"]
    centres = np.sort(mu.ravel())
    assert centres[0] >= 1.0 and np.all(np.diff(centres) >= 1.0) and centres[-1] <= 10.0
    assert np.all((sigma >= 0.05) & (sigma <= 0.1))
    assert np.all((np.abs(amplitude) >= 0.5) & (np.abs(amplitude) <= 5.0))
    t = np.arange(0, 10.0, DT)
    for j in range(2):
        expected = sum(
            amplitude[j][i] * np.exp(-((t - mu[j][i]) ** 2) / (2 * sigma[j][i] ** 2)) for i in range(3)
        )
        np.testing.assert_allclose(drawn["array"][j], expected, rtol=0, atol=1e-12)


# --- the new batched layers, copy for copy ---------------------------------------------------


def test_new_layers_batched_copy_for_copy_with_copies_stopped(task, pd):
    """Copies of the three new layers with different settings (and an unperturbed one) in a
    batch, some stopped at a checkpoint: every copy, step by step, is the reference's step (the
    stopped ones up to their stop)."""
    steps = 1000
    controller = make(pd, task)
    p = task.plant_params().as_dict()

    def run(on, chains, stop_at):
        return run_batch(
            make_batch(pd, task, len(chains)),
            [0] * len(chains),
            task=on,
            perturbations=from_chains(on, chains),
            checkpoints=4,
            on_checkpoint=lambda partial, k: [i for i, at in stop_at.items() if at == k and i in partial],
        )

    short = configure(rr.sweep_task(task), horizon=steps * DT)
    chains = [
        (("MeasurementDelay", {"steps": 3}),),
        (("MeasurementDelay", {"steps": 7, "mode": "vel"}),),
        (("TorqueResponse", {"k": 0.3}),),
        (("TorqueResponse", {"k": 1.7}),),
        (),
    ]
    settings = [{"delay": 3}, {"delay": 7, "delay_mode": "vel"}, {"response": 0.3}, {"response": 1.7}, {}]
    stop_at = {0: 1, 3: 2}
    for i, (trace, kwargs) in enumerate(zip(run(short, chains, stop_at), settings)):
        assert len(trace.state) == steps // 4 * stop_at.get(i, 4) + 1, i
        _assert_steps_match(trace, reference_steps(controller, p, trace, **kwargs), i)

    wide = 6.0 + rr.PERTURBATION_ROOM
    widened = configure(short, torque_limit=(wide,))
    pulses = np.zeros((2, steps, 1))
    pulses[0, 20:60, 0] = 4.5  # while the command is still +6 N m
    pulses[0, 600:640, 0] = -3.0
    pulses[1, 100:400, 0] = -5.0
    chains = [(("AddedTorque", {"torque": pulse, "limit": 6.0}),) for pulse in pulses]
    traces = run(widened, chains, {1: 2})
    for i, trace in enumerate(traces):
        assert len(trace.state) == (steps // 2 + 1 if i == 1 else steps + 1), i
        # over these 2 s the reference's index int(t / dt) lags the step by one from step 1007 on only
        pert = np.zeros((2, steps + 1))
        pert[0, 1:] = pulses[i, :, 0]  # so that pert[0][int(t / dt)] is pulse[step] ...
        pert[0, :] = np.concatenate([pulses[i, :, 0], [0.0]])  # ... where int(t / dt) == step
        _assert_steps_match(trace, reference_steps(controller, p, trace, pert=pert, action_limit=wide), i)
    assert np.abs(traces[0].torque).max() > 6.0  # the widened limit lets the pulse through beyond 6 N m
    # The same copies given their own torque limit on the task's, beside a copy of its 6 N m:
    # each as on its own task, to the bit.
    own = [(("AddedTorque", {"torque": pulse, "limit": 6.0, "torque_limit": wide}),) for pulse in pulses]
    mixed = run(short, [*own, ()], {1: 2})
    for got, want in zip(mixed, [*traces, run(short, [()], {})[0]], strict=True):
        np.testing.assert_array_equal(got.state, want.state)
        np.testing.assert_array_equal(got.torque, want.torque)


def test_unperturbed_copy_on_the_sweep_task_is_the_nominal_episode(task):
    nominal = run_batch(make_batch("energy-lqr", task, 1), task=configure(task, horizon=1.0))[0]
    swept = run_batch(make_batch("energy-lqr", task, 1), task=configure(rr.sweep_task(task), horizon=1.0))[0]
    np.testing.assert_array_equal(swept.state, nominal.state)
    assert rr.sweep_task(task).plant_params({"b1": -0.1, "cf2": -0.2}).b1 == -0.1
    with pytest.raises(ValueError, match="b1"):
        task.plant_params({"b1": -0.1})  # the task's own record refuses it


def test_torque_response_at_most_one_is_the_first_order_actuator(task):
    short = configure(task, horizon=0.5)
    chains = [(("TorqueResponse", {"k": 0.4}),), (("FirstOrderActuator", {"k": 0.4}),)]
    traces = run_batch(
        make_batch("energy-lqr", task, 2), task=short, perturbations=from_chains(short, chains)
    )
    np.testing.assert_array_equal(traces[0].state, traces[1].state)


# --- bad input -------------------------------------------------------------------------------


def test_bad_input_is_refused_naming_the_value(task):
    with pytest.raises(ValueError, match="unknown controller 'nope'"):
        rr.robustness_v2("nope", task)
    with pytest.raises(ValueError, match="plant = 'pendubot'"):
        rr.robustness_v2("energy-lqr", "pendubot-swingup")
    with pytest.raises(ValueError, match=re.escape("horizon = 5.0")):
        rr.robustness_v2("energy-lqr", configure(task, horizon=5.0))
    with pytest.raises(ValueError, match="seed"):
        rr.robustness_v2("energy-lqr", task, seed=-1)
    with pytest.raises(ValueError, match="params = 3"):
        rr.robustness_v2("energy-lqr", task, params=3)
    with pytest.raises(ValueError, match="n_var"):
        dataclasses.replace(rr.V2, n_var=0)
    with pytest.raises(ValueError, match="meas_noise_mode = 'pos'"):
        dataclasses.replace(rr.V2, meas_noise_mode="pos")
    with pytest.raises(ValueError, match=r"k = 2.5 must be in \(0, 2\]"):
        BatchTorqueResponse(task, [{"k": 2.5}])
    with pytest.raises(ValueError, match=r"k = 0 must be in \(0, 2\]"):
        BatchTorqueResponse(task, [{"k": 0}])
    with pytest.raises(ValueError, match="steps"):
        BatchMeasurementDelay(task, [{"steps": -1}])
    with pytest.raises(ValueError, match="mode = 'pos'"):
        BatchMeasurementDelay(task, [{"steps": 1, "mode": "pos"}])
    with pytest.raises(ValueError, match=r"exceeds the task's torque_limit \[6.0\]"):
        BatchAddedTorque(task, [{"torque": [0.0, 1.0], "limit": 6.0}])
    with pytest.raises(ValueError, match=r"exceeds the copy's torque_limit \[8.0\]"):
        BatchAddedTorque(task, [{"torque": [0.0, 3.0], "limit": 6.0, "torque_limit": 8.0}])
    with pytest.raises(ValueError, match="torque_limit = 0"):
        BatchAddedTorque(task, [{"torque": [0.0], "limit": 6.0, "torque_limit": 0}])
    with pytest.raises(ValueError, match="torque_limit"):
        BatchAddedTorque(task, [{"torque": [0.0], "limit": 6.0, "torque_limit": -7.0}])
    with pytest.raises(ValueError, match="added torque"):
        BatchAddedTorque(task, [{"torque": "loud", "limit": 6.0}])


# --- scores ----------------------------------------------------------------------------------


class _Still(Controller):
    """Never moves: zero torque always."""

    name = "test-still"
    supported_tasks = ("realaigym-pendubot",)

    @classmethod
    def parameter_space(cls, task):
        return ()

    def act(self, observation):
        return np.zeros(1)


class _StillBatch(BatchController):
    per_copy = ()

    def act(self, observations):
        return np.zeros((len(observations), 1))


_Still.batch_class = _StillBatch  # type: ignore[attr-defined]

SMALL = dataclasses.replace(rr.V2, n_var=3, repetitions=2, perturbation_repetitions=3)


def test_the_leaderboard_runs_it_on_the_v2_boards_task_only(task):
    """robustness_v2 is on the rows of the task that declares the v2 board (design C.1), not on
    the v1 board's task (A.0) nor a task of no board; its episode count is the protocol's."""
    assert rr.applies(get_task("realaigym-pendubot")) and rr.applies(task)
    assert not rr.applies(get_task("realaigym-pendubot-a0")) and not rr.applies(get_task("pendubot-swingup"))
    assert rr.episode_count(task) == len(rr.episodes(task)) == 722
    assert rr.episode_count(task, SMALL) == len(rr.episodes(task, 0, SMALL)) == 51
    result = rr.RobustnessResult(
        "c", "t", {}, 0, dict(zip(rr.CATEGORIES, [0.5, 0, 1, 1, 0.25, 0.75])), 0.6, {}, {}, 1, 0.0
    )
    assert rr.as_metrics(result) == {
        "score_robustness_v2": 0.6,
        "robustness_v2_model": 0.5,
        "robustness_v2_measurement_noise": 0,
        "robustness_v2_u_noise": 1,
        "robustness_v2_u_responsiveness": 1,
        "robustness_v2_delay": 0.25,
        "robustness_v2_perturbation": 0.75,
    }


def test_a_controller_that_never_moves_scores_zero(task, monkeypatch):
    monkeypatch.setitem(CONTROLLERS, _Still.name, _Still)
    result = rr.robustness_v2(_Still.name, task, protocol=SMALL)
    assert result.episodes == 51
    assert result.categories == dict.fromkeys(rr.CATEGORIES, 0.0) and result.score == 0.0
    tiny = dataclasses.replace(SMALL, n_var=1, repetitions=1, perturbation_repetitions=1)
    assert rr.robustness_v2_score(_Still.name, task, None, 3, protocol=tiny) == 0.0


def test_many_parameter_sets_in_one_batch_are_each_sets_own_evaluation(task, monkeypatch):
    """robustness_v2_results / robustness_v2_scores: three sets of energy-lqr (three different
    scores), every episode of the three in the same batched rollout; each set's result is
    the one robustness_v2 gives it alone, episode for episode."""
    sets = [None, {"ke": 3.0}, {"kp": 20.0, "kv": 3.0}]
    sizes = []
    real = rr.run_batch_ends  # the score reads how episodes end, not their traces

    def counted(batch, *args, **kwargs):
        sizes.append(batch.n)
        return real(batch, *args, **kwargs)

    monkeypatch.setattr(rr, "run_batch_ends", counted)
    together = rr.robustness_v2_results("energy-lqr", task, sets, seed=2, protocol=SMALL)
    assert sizes == [51 * 3]  # every episode of all three, the perturbation ones' copies widened
    alone = [rr.robustness_v2("energy-lqr", task, params, seed=2, protocol=SMALL) for params in sets]
    assert len({r.score for r in alone}) == 3  # the sets differ: the test can tell them apart
    for got, want in zip(together, alone, strict=True):
        assert {**got.as_dict(), "seconds": 0} == {**want.as_dict(), "seconds": 0}
    scores = rr.robustness_v2_scores("energy-lqr", task, sets, 2, protocol=SMALL)
    assert scores == [r.score for r in alone]
    with pytest.raises(ValueError, match=r"params_list\[1\]: params = 3"):
        rr.robustness_v2_scores("energy-lqr", task, [None, 3], protocol=SMALL)
    with pytest.raises(ValueError, match="params_list = \\[\\]"):
        rr.robustness_v2_scores("energy-lqr", task, [], protocol=SMALL)
    with pytest.raises(ValueError, match=re.escape("params_list = 'paper.yaml': give a list")):
        rr.robustness_v2_scores("energy-lqr", task, "paper.yaml", protocol=SMALL)
    with pytest.raises(ValueError, match="kp"):  # a bad value of one set fails before any episode
        rr.robustness_v2_scores("energy-lqr", task, [None, {"kp": -1.0}], protocol=SMALL)


# energy-lqr (paper defaults, seed 0) on the C.1 plant, measured here. The tolerance allows a few
# episodes to come out the other way on another machine's floating point (a swing-up is chaotic):
# one episode moves the full protocol's score by at most 1/6 * 1/21 = 0.008 (the small one's by
# up to 1/6 * 1/3 = 0.056).
ENERGY_LQR_SMALL = 0.7277777777777779
ENERGY_LQR_TOLERANCE_SMALL = 0.06
ENERGY_LQR_TOLERANCE = 0.025


def test_energy_lqr_small_protocol(task):
    result = rr.robustness_v2("energy-lqr", task, protocol=SMALL)
    assert result.score == pytest.approx(ENERGY_LQR_SMALL, abs=ENERGY_LQR_TOLERANCE_SMALL)
    assert result.categories["u_responsiveness"] == 1.0  # k = 0.1, 1.05, 2.0 all swing up
    assert result.successes["measurement_noise"][0] == (True, True)  # sigma = 0 is the nominal episode
    assert result.score == rr.overall_score(result.categories)


@pytest.mark.slow
def test_energy_lqr_full_protocol(task):
    result = rr.robustness_v2("energy-lqr", task, seed=0)
    assert result.episodes == 722
    assert result.score == pytest.approx(rr.ENERGY_LQR_V2["score"], abs=ENERGY_LQR_TOLERANCE)
    for name in rr.CATEGORIES:
        assert result.categories[name] == pytest.approx(rr.ENERGY_LQR_V2["categories"][name], abs=0.1), name
    assert not math.isnan(result.score)


# --- the archived robustness_v1 (design A.0) ---------------------------------------------------


def test_robustness_v1_counts_an_episode_that_passes_through_the_goal_and_scores_five_categories():
    """robustness_v1 (check_only_final_state=False): an episode succeeds when any state passes
    the (0.1, 0.1, 0.5, 0.5) window, even one that falls again; robustness_v2 asks the final
    state. Its overall is 0.2 of each of its five categories (no perturbations); an episode's
    end alone cannot be tested there."""
    from fuzzygym.controllers.adapter import EpisodeTrace
    from fuzzygym.controllers.rollout import EpisodeEnd

    states = np.zeros((11, 4))
    states[5] = (math.pi + 0.05, -0.05, 0.3, -0.3)  # through the goal once, then down again
    trace = EpisodeTrace(
        time=np.arange(11) * 0.002,
        state=states,
        reference=np.zeros((11, 2)),
        torque=np.zeros((10, 1)),
        reward=np.zeros(10),
        success=False,
        diverged=False,
        left_region=False,
    )
    assert rr.episode_success(trace, 10, rr.V1) and not rr.episode_success(trace, 10, rr.V2)
    states[5, 2] = 0.6  # too fast for v1's 0.5 rad/s
    assert not rr.episode_success(trace, 10, rr.V1)
    with pytest.raises(ValueError, match="robustness_v1 tests every state of an episode: give its trace"):
        rr.episode_success(EpisodeEnd.of(trace), 10, rr.V1)
    assert rr.V1.categories == rr.CATEGORIES[:5] and rr.V1.epsilon == (0.1, 0.1, 0.5, 0.5)
    scores = dict(zip(rr.CATEGORIES[:5], (0.5, 1.0, 0.25, 0.75, 0.0)))
    assert rr.overall_score(scores, rr.V1) == 0.2 * 0.5 + 0.2 * 1.0 + 0.2 * 0.25 + 0.2 * 0.75
    a0 = get_task("realaigym-pendubot-a0")
    assert rr.episode_count(a0, rr.V1) == 210 + 210 + 210 + 21 + 21  # 672: no perturbation draws
    assert {e.category for e in rr.episodes(a0, 0, rr.V1)} == set(rr.CATEGORIES[:5])
    with pytest.raises(ValueError, match=r"categories = \('wind',\): choose some of"):
        dataclasses.replace(rr.V1, categories=("wind",))
