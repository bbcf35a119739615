"""Mass matrices, the DR-106 FPID, the natural-control PD/PID and Gerber's adaptive fuzzy
controller (CONTROLLERS.md §B, §C, §D)."""

from __future__ import annotations

import inspect
import math

import gymnasium as gym
import numpy as np
import pytest
from scipy.optimize import brentq

from fuzzygym import controllers
from fuzzygym.controllers import adaptive, fpd, make, natural, run_episode
from fuzzygym.envs import get_plant, get_task, linearize

PID_ALPHA, PID_BETA = 2.46051702, 3.14  # seed 000 appendix 8.1
FPID_I = 0.46051702 * (0.46051702**2 + 3.14**2)  # seed 000 appendix 8.2


def tail_error(trace, fraction=0.1):
    """Mean |position - reference| per joint over the last ``fraction`` of the episode."""
    n = max(1, round(fraction * len(trace.error)))
    return np.abs(trace.error[-n:]).mean(axis=0)


# --- mass matrices ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "plant_name, overrides",
    [
        ("dr106", {}),
        ("dr106", {"m23_c3": 5.0, "m11_c2sq": 40.0}),
        ("horizontal-pendulum", {"J": 6.58}),
        ("vertical-pendulum", {"J": 1.7}),
        ("vertical-pendulum", {"inertia_schedule": "angle"}),
        ("vertical-pendulum", {"inertia_schedule": "switch"}),
    ],
)
def test_mass_matrix_maps_acceleration_change_to_torque(plant_name, overrides):
    # M (qdd(tau) - qdd(0)) = tau at t = 0, for any state: M is the plant's own inertia.
    plant = get_plant(plant_name)
    params = plant.params(overrides)
    rng = np.random.default_rng(1)
    n = plant.n_dof
    for _ in range(5):
        x = rng.uniform(-2, 2, plant.n_state)
        tau = rng.uniform(-50, 50, n)
        delta = plant.dxdt(x, tau, params)[n:] - plant.dxdt(x, np.zeros(n), params)[n:]
        mass = plant.mass_matrix(x, params)
        assert mass.shape == (n, n)
        np.testing.assert_allclose(mass @ delta, tau, rtol=1e-10, atol=1e-9)
        np.testing.assert_allclose(mass, mass.T)
    batch = rng.uniform(-2, 2, (4, 3, plant.n_state))
    assert plant.mass_matrix(batch, params).shape == (4, 3, n, n)


def test_mass_matrix_is_optional_and_controllers_do_not_import_plants():
    assert get_plant("pendubot").mass_matrix is None
    for module in (natural, adaptive, fpd):
        assert "envs.plants" not in inspect.getsource(module)
    with pytest.raises(ValueError, match="mass_matrix"):
        natural.mass_matrix_function(get_task("pendubot-balance"))


# --- FPID (§B) -------------------------------------------------------------------------------


def defaults(name, task):
    return {p.name: p.default for p in controllers.get_controller(name).parameter_space(get_task(task))}


def test_fpid_paper_defaults_are_the_listing_gains():
    space = defaults("fpid", "dr106-step")
    assert space["Ki_1"] == 0.0
    assert space["Ki_2"] == pytest.approx(FPID_I) and space["Ki_3"] == pytest.approx(FPID_I)
    assert (space["Tmax_1"], space["Tmax_2"], space["Tmax_3"]) == (500.0, 500.0, 150.0)
    assert FPID_I == pytest.approx(4.6382, abs=1e-4)


def test_fpid_integral_is_the_listing_mass_matrix_term():
    # T_FPID - T_FPD = -i (M22 z2 + M23 z3), -i (M23 z2 + M33 z3) on links 2, 3; nothing on link 1.
    task = get_task("dr106-step")
    fpid, fpd_only = make("fpid", task), make("fpd", task)
    plant, params = task.plant_model, task.plant_params()
    reference = np.array([1.0, 1.0, -1.0])
    states = [np.array([0.2, 0.3, -0.1, 0.5, 1.0, -2.0]), np.array([0.25, 0.4, -0.2, 0.4, 0.9, -1.5])]
    z = 0.5 * ((states[0][:3] - reference) + (states[1][:3] - reference)) * task.control_period
    for state in states:
        obs = np.concatenate([state, reference, np.zeros(3)])
        difference = fpid.act(obs) - fpd_only.act(obs)
    m = plant.mass_matrix(states[1], params)
    expected = np.array(
        [0.0, -FPID_I * (m[1, 1] * z[1] + m[1, 2] * z[2]), -FPID_I * (m[1, 2] * z[1] + m[2, 2] * z[2])]
    )
    np.testing.assert_allclose(difference, expected, rtol=1e-12, atol=1e-12)


def test_fpid_reaches_the_dr106_references_where_fpd_sags():
    trace = run_episode(make("fpid", "dr106-step"))
    final = np.abs(trace.error[-1])
    assert trace.time[-1] == pytest.approx(10.0)
    assert np.all(final < 0.05), final  # within 5 % of (1, 1, -1) at 10 s
    sagging = np.abs(run_episode(make("fpid", "dr106-step", Ki_2=0.0, Ki_3=0.0)).error[-1])
    assert sagging[1] > 0.1 and sagging[2] > 0.1  # gravity bias without the integral


# --- natural control (§C) --------------------------------------------------------------------


def closed_loop_poles(controller, task):
    """Eigenvalues of the linearised plant at the reference under the controller's gains,
    state ``[integral of e, e, de]`` (gravity's bias removed: linearised about the holding torque)."""
    plant, params = task.plant_model, task.plant_params()
    n = plant.n_dof
    x0 = np.concatenate([task.reference.at(0.0)[0], np.zeros(n)])
    bias = -plant.mass_matrix(x0, params) @ plant.dxdt(x0, np.zeros(n), params)[n:]
    a, b = linearize(plant, params, x0, bias)
    G, H, I = controller.gains(x0)
    bq = b[n:]
    top = np.hstack([np.zeros((n, n)), np.eye(n), np.zeros((n, n))])
    middle = np.hstack([np.zeros((n, n)), np.zeros((n, n)), np.eye(n)])
    bottom = np.hstack([-bq @ I, a[n:, :n] - bq @ G, a[n:, n:] - bq @ H])
    return np.linalg.eigvals(np.vstack([top, middle, bottom]))


def pole_mismatch(actual, expected):
    """Largest distance when each expected pole is matched to its nearest remaining actual one."""
    remaining = list(np.asarray(actual, dtype=complex))
    assert len(remaining) == len(expected)
    worst = 0.0
    for pole in expected:
        k = int(np.argmin([abs(r - pole) for r in remaining]))
        worst = max(worst, abs(remaining.pop(k) - pole))
    return worst


def assert_same_poles(actual, expected, tol=1e-6):
    assert pole_mismatch(actual, expected) < tol, (actual, expected)


@pytest.mark.parametrize("alpha, beta", [(PID_ALPHA, PID_BETA), (1.3, 2.0)])
def test_pid_places_the_linearised_vertical_pendulum_poles(alpha, beta):
    task = get_task("vpend-step")
    poles = closed_loop_poles(make("pid", task, alpha=alpha, beta=beta), task)
    assert_same_poles(poles, [-alpha, -alpha + 1j * beta, -alpha - 1j * beta])
    # Without folding in the linearised gravity stiffness the poles are elsewhere.
    off = closed_loop_poles(make("pid", task, alpha=alpha, beta=beta, linear_stiffness=0.0), task)
    assert pole_mismatch(off, [-alpha, -alpha + 1j * beta, -alpha - 1j * beta]) > 0.1


def test_pd_places_two_poles_and_leaves_the_gravity_error():
    task = get_task("vpend-step")
    ctrl = make("pd", task)
    a, b = ctrl.params["alpha"], ctrl.params["beta"]
    poles = closed_loop_poles(ctrl, task)
    # The integral state of a PD is uncoupled: one pole at 0 beside the design pair.
    assert_same_poles(poles, [0.0, -a + 1j * b, -a - 1j * b])
    trace = run_episode(ctrl)
    # Uncompensated gravity: (g_pd J - K) e + J (g/L) sin(th_d + e) = 0 at rest.
    params = task.plant_params()
    stiffness = params.J * (a * a + b * b) - params.J * params.g / params.L * math.cos(1.0)
    expected = brentq(lambda e: stiffness * e + params.J * params.g / params.L * math.sin(1.0 + e), -1.0, 0.0)
    assert trace.error[-1, 0] == pytest.approx(expected, abs=1e-3)
    assert expected < -0.3
    pid = run_episode(make("pid", task))
    assert tail_error(pid)[0] < 0.02


def test_pd_on_the_horizontal_pendulum_overshoots_more_than_fpd():
    pd_trace = run_episode(make("pd", "hpend-step"))
    fpd_trace = run_episode(make("fpd", "hpend-step"))
    assert pd_trace.success and np.abs(pd_trace.torque).max() <= 15.0 * (1 + 1e-6)  # Fig. 4.5's 15 in-oz
    assert pd_trace.state[:, 0].max() - 1.0 > 0.05 > fpd_trace.state[:, 0].max() - 1.0


def test_pid_reaches_the_dr106_references():
    space = defaults("pid", "dr106-step")
    assert (space["alpha"], space["beta"], space["linear_stiffness"]) == (PID_ALPHA, PID_BETA, 0.0)
    ctrl = make("pid", "dr106-step")
    i = PID_ALPHA * (PID_ALPHA**2 + PID_BETA**2)
    np.testing.assert_allclose(ctrl.i, [0.0, i, i])  # the listing's I1 = 0
    assert (ctrl.g, ctrl.h) == pytest.approx((3 * PID_ALPHA**2 + PID_BETA**2, 3 * PID_ALPHA))
    trace = run_episode(ctrl)
    assert np.all(np.abs(trace.error[-1]) < 0.05), trace.error[-1]
    assert trace.success
    # The PD (no integral) is left short by gravity on links 2 and 3.
    pd_final = np.abs(run_episode(make("pd", "dr106-step")).error[-1])
    assert pd_final[0] < 0.01 and pd_final[1] > 0.1 and pd_final[2] > 0.05


# --- adaptive fuzzy (§D) ---------------------------------------------------------------------


def test_adaptive_rule_table_is_the_clipped_pd_plane_updated_in_place():
    ctrl = make("adaptive", "vpend-gerber")
    c = np.array(adaptive.CENTRES)
    np.testing.assert_allclose(ctrl.rules[0].table, np.clip(-(c[:, None] + c[None, :]), -6, 6), atol=1e-12)
    table = ctrl.rules[0].table
    obs = np.array([0.5, 0.0, 1.0, 0.0])
    ctrl.act(obs)
    ctrl.act(obs)
    assert ctrl.rules[0].table is table and ctrl.d[0] > 0
    np.testing.assert_allclose(table, np.clip(-(c[:, None] + c[None, :]) + ctrl.d[0], -6, 6), atol=1e-12)
    # With a tilted plane the slopes follow tan(phi) / tan(theta) and tan(phi).
    tilted = make("adaptive", "vpend-gerber", theta=0.6, phi=0.9)
    plane = -math.tan(0.9) * c[:, None] / math.tan(0.6) - math.tan(0.9) * c[None, :]
    np.testing.assert_allclose(tilted.rules[0].table, np.clip(plane, -6, 6), atol=1e-12)


def test_adaptive_steady_state_estimate_and_adapter_signs():
    ctrl = make("adaptive", "vpend-gerber")
    # 0/0 (no error, no velocity) is guarded.
    assert ctrl.steady_state_error(np.zeros(1), np.zeros(1))[0] == 0.0
    ctrl.reset()
    sse = ctrl.steady_state_error(np.array([-0.3]), np.array([0.0]))
    assert sse[0] == pytest.approx(-0.3)  # Ebar^3 / Ebar^2 with no velocity
    sse = ctrl.steady_state_error(np.array([-0.3]), np.array([0.2]))
    ebar, v2 = -0.3 + 0.5 * -0.3, 0.04
    assert sse[0] == pytest.approx(ebar**3 / (50.0 * v2 + ebar**2))
    # Below the target (e < 0) d must grow; above it, shrink; |dD| <= MAX_dD.
    assert ctrl.adapt(np.array([-1.0]))[0] > 0 > ctrl.adapt(np.array([1.0]))[0]
    assert ctrl.adapt(np.array([-100.0]))[0] == pytest.approx(1.0)
    assert ctrl.adapt(np.array([0.0]))[0] == 0.0


def test_adaptive_removes_the_steady_state_error_that_fpd_leaves():
    adaptive_trace = run_episode(make("adaptive", "vpend-gerber"))
    fpd_trace = run_episode(make("fpd", "vpend-gerber"))
    assert tail_error(adaptive_trace)[0] < 0.02
    assert tail_error(fpd_trace)[0] > 0.1


def test_adaptive_offset_converges_to_the_gravity_holding_torque():
    ctrl = make("adaptive", "vpend-gerber")
    run_episode(ctrl)
    params = get_task("vpend-gerber").plant_params()
    holding = params.J * params.g / params.L * math.sin(1.0)
    # At rest on target U = d tan(phi)/tan(theta) = d, so d -> 6 * holding / Tmax.
    assert ctrl.d[0] == pytest.approx(6.0 * holding / ctrl.params["Tmax"], abs=0.02)


def test_adaptive_dr106_per_joint_and_the_listing_defect():
    ctrl = make("adaptive", "dr106-step")
    assert ctrl.params["gamma"] == 80.0 and tuple(ctrl.tmax) == (500.0, 500.0, 150.0)
    trace = run_episode(ctrl)
    assert np.all(np.abs(trace.error[-1]) < 0.05), trace.error[-1]
    assert abs(ctrl.d[0]) < 0.05 < ctrl.d[1]  # no gravity on link 1, so no offset there
    defect = make("adaptive", "dr106-step", listing_defect=1.0)
    defect_trace = run_episode(defect)
    assert defect.d[0] == defect.d[1] == defect.d[2]
    assert abs(defect_trace.error[-1, 0]) > 0.1  # link 1 is pushed off by link 3's offset


def test_adaptive_can_be_destabilised_by_extreme_lambda_and_gamma():
    # The thesis: unstable for lambda > 0.85 or gamma < 1 (its TOR_MAX for the pendulum is not
    # printed). Here the limits lie further out (see controllers/adaptive.py) but they exist.
    for overrides in ({"lambda_": 0.99}, {"gamma": 0.1}):
        trace = run_episode(make("adaptive", "vpend-gerber", **overrides))
        assert trace.diverged or tail_error(trace)[0] > 0.2, overrides
    for overrides in ({"lambda_": 0.85}, {"gamma": 1.0}):
        assert tail_error(run_episode(make("adaptive", "vpend-gerber", **overrides)))[0] < 0.02, overrides


def test_adaptive_supports_the_pendulums_and_resets():
    for task in ("hpend-step", "vpend-step"):
        ctrl = make("adaptive", task)
        first = run_episode(ctrl)
        second = run_episode(ctrl)
        np.testing.assert_array_equal(first.torque, second.torque)
        assert first.success, task
    with pytest.raises(ValueError):
        make("adaptive", "vpend-gerber", listing_defect=1.0)  # one joint: no such parameter


def test_registry_names_and_tasks():
    four = {"hpend-step", "vpend-step", "vpend-gerber", "dr106-step"}
    assert set(controllers.supported("pd")) == four
    assert set(controllers.supported("pid")) == four - {"hpend-step"}
    assert set(controllers.supported("adaptive")) == four
    env = gym.make("fuzzygym/VerticalPendulumGerber-v1", params={"inertia_schedule": "switch"})
    assert not run_episode(make("adaptive", "vpend-gerber"), env=env).diverged
