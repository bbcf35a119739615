"""The Pendubot controllers: LQR, energy swing-up + LQR, seed 002's fuzzy controller, TS tracking.

Few episodes (each 2000-5000 steps); the measured numbers behind the thresholds are in the
controllers' docstrings.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.controllers.lqr import wrap_angle
from fuzzygym.controllers.pendubot_fuzzy import HALF_PI
from fuzzygym.envs.linearize import linearize
from fuzzygym.envs.tasks import get_task

TOP = np.array([math.pi / 2, 0.0, 0.0, 0.0])

# A setting of the eight fuzzy swing-up numbers that catches and holds (found by a seeded random
# search inside the parameter bounds; see controllers/pendubot_fuzzy.py).
TUNED = dict(k1=0.812, k2=0.159, k3=0.0922, k4=0.0102, mu1=0.616, mu2=0.646, lam=0.756, G=57.8)


def closed_loop_poles(controller, task, x0):
    """Poles of the plant linearised at ``x0`` under the controller's own torque law."""
    a, b = linearize(task.plant_model, task.plant_params(), x0, 0.0)
    gain = np.empty(4)
    for j in range(4):
        step = np.zeros(4)
        step[j] = 1e-6
        obs_p = np.concatenate([x0 + step, np.zeros(4)])
        obs_m = np.concatenate([x0 - step, np.zeros(4)])
        gain[j] = (controller.act(obs_p)[0] - controller.act(obs_m)[0]) / 2e-6
    return np.linalg.eigvals(a + b @ gain[None, :])


def sorted_poles(poles):
    return np.array(sorted(poles, key=lambda z: (round(z.real, 3), z.imag)))


# --- LQR --------------------------------------------------------------------------------------


def test_lqr_gain_matches_models_md():
    ctrl = controllers.make("lqr", "pendubot-balance")
    np.testing.assert_allclose(ctrl.K[0], [-40.67, -40.23, -7.54, -5.29], atol=0.01)
    assert abs(ctrl.u0[0]) < 1e-9  # no holding torque at the top


def test_lqr_wraps_angle_errors():
    ctrl = controllers.make("lqr", "pendubot-balance")
    obs = np.array([math.pi / 2 + 0.05, -0.03, 0.1, -0.2, math.pi / 2, 0, 0, 0])
    turned = obs.copy()
    turned[0] += 2 * math.pi
    turned[1] -= 4 * math.pi
    np.testing.assert_allclose(ctrl.act(turned), ctrl.act(obs), atol=1e-9)


@pytest.mark.parametrize("offset", [[0.1, 0.0], [0.0, 0.1]], ids=["q1+0.1", "q2+0.1"])
def test_lqr_holds_from_off_the_top(offset):
    ctrl = controllers.make("lqr", "pendubot-balance")
    start = TOP + np.array([*offset, 0.0, 0.0])
    trace = controllers.run_episode(ctrl, options={"state": start})
    assert trace.success and not trace.diverged
    # the LQR first moves both links away (up to 0.3 rad; non-minimum-phase), then stays in the
    # goal region (0.1 rad, 0.2 rad, 1 rad/s) from about 1.1 s to the end; checked from 2 s
    late = trace.time >= 2.0
    assert np.all(np.abs(wrap_angle(trace.state[late, 0] - math.pi / 2)) < 0.1)
    assert np.all(np.abs(wrap_angle(trace.state[late, 1])) < 0.2)
    assert np.all(np.abs(trace.state[late, 2:]) < 1.0)
    assert np.abs(trace.state[-1] - TOP).max() < 1e-3


def test_lqr_is_balancing_only():
    with pytest.raises(ValueError, match="does not support"):
        controllers.make("lqr", "pendubot-swingup")
    with pytest.raises(ValueError, match="does not support"):
        controllers.make("lqr", "realaigym-pendubot")


# --- energy swing-up + LQR -----------------------------------------------------------------------


@pytest.mark.parametrize("task_name", ["pendubot-swingup", "realaigym-pendubot"])
def test_energy_lqr_swings_up_and_holds(task_name):
    ctrl = controllers.make("energy-lqr", task_name)
    trace = controllers.run_episode(ctrl)
    assert trace.success and not trace.diverged
    assert ctrl.mode == "lqr" and ctrl.catch_time is not None and ctrl.catch_time < 9.0
    goal = np.asarray(get_task(task_name).reference.offset)
    assert np.abs(wrap_angle(trace.state[-1, :2] - goal)).max() < 0.01
    assert np.abs(trace.torque).max() <= get_task(task_name).torque_limit[0] + 1e-9


def test_energy_lqr_linear_part_uses_the_task_goal():
    # RealAIGym: q = 0 hangs, goal (pi, 0); the catch LQR is built there and its gain is stabilising
    ctrl = controllers.make("energy-lqr", "realaigym-pendubot")
    np.testing.assert_allclose(ctrl.x_goal, [math.pi, 0, 0, 0])
    task = get_task("realaigym-pendubot")
    a, b = linearize(task.plant_model, task.plant_params(), ctrl.x_goal, 0.0)
    assert np.all(np.linalg.eigvals(a - b @ ctrl.K).real < 0)
    assert ctrl.energy_gap > 0


# --- seed 002's fuzzy controller ---------------------------------------------------------------


def test_fuzzy_balancing_poles_as_in_controllers_md():
    task = get_task("pendubot-balance")
    ctrl = controllers.make("pendubot-fuzzy", task)
    ctrl.mode = "balance"  # the balancing law alone
    poles = sorted_poles(closed_loop_poles(ctrl, task, TOP))
    expected = sorted_poles(np.array([-9.6 + 3.8j, -9.6 - 3.8j, -10.9, -5.1]))
    np.testing.assert_allclose(poles, expected, atol=0.1)
    assert np.all(poles.real < 0)


def test_fuzzy_swingup_formula_at_rest():
    # hanging at rest: se = ee = pi, rse = ree = 0 -> tau = G (lam mu1 + (1 - lam) mu2) tanh(pi)
    ctrl = controllers.make("pendubot-fuzzy", "pendubot-swingup")
    obs = np.array([-HALF_PI, 0, 0, 0, HALF_PI, 0, 0, 0], dtype=np.float32)
    expected = 33.0 * (0.7 * 0.5 + 0.3 * 0.5) * math.tanh(math.pi)
    assert ctrl.act(obs)[0] == pytest.approx(expected, rel=1e-5)
    # the same state a full turn further round gives the same torque
    obs[0] += 2 * math.pi
    ctrl.reset()
    assert ctrl.act(obs)[0] == pytest.approx(expected, rel=1e-5)


def test_fuzzy_paper_settings_do_not_catch():
    ctrl = controllers.make("pendubot-fuzzy", "pendubot-swingup", "paper")
    trace = controllers.run_episode(ctrl)
    assert not trace.success
    assert ctrl.catch_time is None and ctrl.mode == "swingup"


def test_fuzzy_tuned_swingup_catches_and_holds():
    ctrl = controllers.make("pendubot-fuzzy", "pendubot-swingup", TUNED)  # inside the bounds
    trace = controllers.run_episode(ctrl)
    assert trace.success and not trace.diverged
    assert ctrl.mode == "balance" and 1.0 < ctrl.catch_time < 4.0
    assert np.abs(wrap_angle(trace.state[-1, :2] - TOP[:2])).max() < 0.01


def test_fuzzy_balancing_holds_near_the_top():
    ctrl = controllers.make("pendubot-fuzzy", "pendubot-balance")
    start = TOP + np.array([0.05, 0.05, 0.1, -0.1])
    trace = controllers.run_episode(ctrl, options={"state": start})
    assert ctrl.catch_time == 0.0  # balancing from the first sample
    assert trace.success and not trace.diverged
    assert np.abs(trace.state[-1] - TOP).max() < 1e-3


# --- Takagi-Sugeno tracking ----------------------------------------------------------------------


def test_ts_local_models_solve_the_regulator_equations():
    ctrl = controllers.make("pendubot-ts", "pendubot-track")
    assert len(ctrl.centres) == 3
    np.testing.assert_allclose(ctrl.centres, [math.pi / 2 - 0.4, math.pi / 2, math.pi / 2 + 0.4])
    plant = get_task("pendubot-track").plant_params()
    np.testing.assert_allclose(ctrl.u_eq, plant.theta4 * plant.g * np.cos(ctrl.centres), atol=1e-6)
    c = np.array([[1.0, 0, 0, 0]])
    for i, q1 in enumerate(ctrl.centres):
        a, b, pi, gamma = ctrl.A[i], ctrl.B[i], ctrl.Pi[i], ctrl.Gamma[i]
        np.testing.assert_allclose(pi @ ctrl.S, a @ pi + b @ gamma, atol=1e-8)
        np.testing.assert_allclose(c @ pi + [[-1.0, 0.0, q1 - ctrl.ref_centre]], 0.0, atol=1e-10)
        assert np.all(np.linalg.eigvals(a - b @ ctrl.K[i]).real < 0)


def test_ts_recovers_the_exosystem_state():
    task = get_task("pendubot-track")
    ctrl = controllers.make("pendubot-ts", task)
    t = 0.37
    ref, dref = task.reference.at(t)
    obs = np.concatenate([TOP, ref, dref])
    w = ctrl.exosystem_state(obs)
    arg = 2 * math.pi * task.reference.frequency * t
    np.testing.assert_allclose(w, [0.3 * math.sin(arg), 0.3 * math.cos(arg), 1.0], atol=1e-12)


def test_ts_tracks_the_sinusoid():
    ctrl = controllers.make("pendubot-ts", "pendubot-track")
    trace = controllers.run_episode(ctrl)
    assert not trace.diverged and trace.success
    late = trace.time >= 5.0
    # measured: 0.013 rad on q1 and 0.035 rad on q2 over the last 5 s
    assert np.abs(trace.error[late, 0]).max() < 0.03
    assert np.abs(trace.error[late, 1]).max() < 0.1
