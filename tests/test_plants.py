"""Physics checks of the plant models: energy, equilibria, linearisation, the printed equations."""

import math

import numpy as np
import pytest
import scipy.linalg

from fuzzygym.envs import get_plant, linearize, simulate
from fuzzygym.envs.plants import PLANTS

# Released from rest away from equilibrium, plus a state with speed on every joint.
ENERGY_STARTS = {
    "horizontal-pendulum": [(0.3, 2.0)],
    "vertical-pendulum": [(1.0, 0.0), (2.5, 1.0)],
    "dr106": [(0.0, 0.3, -0.5, 0.0, 0.0, 0.0), (0.1, 1.0, -1.0, 0.5, -0.5, 0.4)],
    "pendubot": [(-1.0, 0.3, 0.0, 0.0), (1.2, 0.4, 0.0, 0.0), (0.3, 0.0, 0.0, 0.0)],
    "realaigym-pendubot": [(1.0, 0.5, 0.0, 0.0), (2.0, -0.5, 1.0, -1.0)],
}


@pytest.mark.parametrize("name", sorted(PLANTS))
def test_energy_is_conserved_without_torque(name):
    plant = get_plant(name)
    params = plant.params()
    for x0 in ENERGY_STARTS[name]:
        trajectory = simulate(plant, params, np.array(x0), np.zeros((1000, plant.n_actuated)), 0.001)
        energy = plant.energy(trajectory, params)
        drift = np.abs(energy - energy[0]).max() / abs(energy[0])
        assert drift < 1e-8, f"{name} from {x0}: relative energy drift {drift:.2e}"
        assert not np.allclose(trajectory[-1], trajectory[0]), "the plant did not move"


def test_energy_changes_under_torque_by_the_work_done():
    plant = get_plant("horizontal-pendulum")
    params = plant.params({"J": 2.0})
    trajectory = simulate(plant, params, np.zeros(2), np.full((100, 1), 3.0), 0.01)
    work = 3.0 * (trajectory[-1, 0] - trajectory[0, 0])
    assert plant.energy(trajectory[-1], params) == pytest.approx(work, rel=1e-12)


def test_dr106_follows_the_printed_equations():
    """The Christoffel form in the plant against MODELS.md §3's R written out by hand."""
    plant = get_plant("dr106")
    params = plant.params()
    g = params.g
    rng = np.random.default_rng(0)
    for _ in range(20):
        x = rng.uniform(-2, 2, 6)
        tau = rng.uniform(-100, 100, 3)
        th2, th3 = x[1], x[2]
        w1, w2, w3 = x[3:]
        c2, s2, c3, s3 = math.cos(th2), math.sin(th2), math.cos(th3), math.sin(th3)
        c23, s23 = math.cos(th2 + th3), math.sin(th2 + th3)
        m = np.array(
            [
                [26 + 8 * c23**2 + 29 * c2**2 + 24 * c2 * c23, 0, 0],
                [0, 43 + 24 * c3, 8 + 12 * c3],
                [0, 8 + 12 * c3, 8],
            ]
        )
        r = np.array(
            [
                (16 * c23 * s23 + 24 * c2 * s23) * w1 * (w2 + w3) + (24 * s2 * c23 + 58 * s2 * c2) * w1 * w2,
                -(8 * c23 * s23 + 12 * s2 * c23 + 12 * c2 * s23 + 29 * c2 * s2) * w1**2
                + 24 * s3 * w2 * w3
                + 12 * s3 * w3**2
                - 20 * g * c2
                - 6 * g * c23,
                -(8 * c23 * s23 + 12 * c2 * s23) * w1**2 - 12 * s3 * w2**2 - 6 * g * c23,
            ]
        )
        expected = np.linalg.solve(m, r + tau)
        np.testing.assert_allclose(plant.dxdt(x, tau, params)[3:], expected, rtol=1e-12, atol=1e-10)


def test_pendubot_follows_the_printed_equations():
    plant = get_plant("pendubot")
    p = plant.params()
    rng = np.random.default_rng(1)
    for _ in range(20):
        q1, q2, dq1, dq2 = rng.uniform(-3, 3, 4)
        tau = rng.uniform(-10, 10)
        d = np.array(
            [
                [p.theta1 + p.theta2 + 2 * p.theta3 * math.cos(q2), p.theta2 + p.theta3 * math.cos(q2)],
                [p.theta2 + p.theta3 * math.cos(q2), p.theta2],
            ]
        )
        c_qdot = np.array(
            [
                -p.theta3 * math.sin(q2) * (2 * dq1 * dq2 + dq2**2),
                p.theta3 * math.sin(q2) * dq1**2,
            ]
        )
        grav = np.array(
            [
                p.theta4 * p.g * math.cos(q1) + p.theta5 * p.g * math.cos(q1 + q2),
                p.theta5 * p.g * math.cos(q1 + q2),
            ]
        )
        expected = np.linalg.solve(d, np.array([tau, 0.0]) - c_qdot - grav)
        got = plant.dxdt([q1, q2, dq1, dq2], [tau], p)
        np.testing.assert_allclose(got[2:], expected, rtol=1e-12, atol=1e-10)


def test_realaigym_follows_the_printed_equations_with_friction():
    plant = get_plant("realaigym-pendubot")
    p = plant.params({"preset": "A.0", "b1": 0.01, "b2": 0.02, "cf1": 0.05, "cf2": 0.03, "Ir": 1e-4})
    rng = np.random.default_rng(2)
    for _ in range(20):
        q1, q2, dq1, dq2 = rng.uniform(-3, 3, 4)
        u = rng.uniform(-6, 6)
        s1, s2, s12 = math.sin(q1), math.sin(q2), math.sin(q1 + q2)
        c2 = math.cos(q2)
        k = p.m2 * p.l1 * p.r2
        m = np.array(
            [
                [
                    p.I1 + p.I2 + p.m2 * p.l1**2 + 2 * k * c2 + p.gr**2 * p.Ir + p.Ir,
                    p.I2 + k * c2 - p.gr * p.Ir,
                ],
                [p.I2 + k * c2 - p.gr * p.Ir, p.I2 + p.gr**2 * p.Ir],
            ]
        )
        c = np.array([[-2 * k * s2 * dq2, -k * s2 * dq2], [k * s2 * dq1, 0.0]])
        g_vec = np.array(
            [-p.g * p.m1 * p.r1 * s1 - p.g * p.m2 * (p.l1 * s1 + p.r2 * s12), -p.g * p.m2 * p.r2 * s12]
        )
        f = np.array([p.b1 * dq1 + p.cf1 * math.atan(100 * dq1), p.b2 * dq2 + p.cf2 * math.atan(100 * dq2)])
        expected = np.linalg.solve(m, np.array([u, 0.0]) - c @ np.array([dq1, dq2]) + g_vec - f)
        np.testing.assert_allclose(
            plant.dxdt([q1, q2, dq1, dq2], [u], p)[2:], expected, rtol=1e-12, atol=1e-10
        )


# The reference's model_parameters.yml (double_pendulum@1e8544e,
# data/system_identification/identified_parameters/design_<design>/model_<model>/), as printed.
REALAIGYM_YML = {
    "C.1": {  # model_1.0
        "I1": 0.031887199591513114,
        "I2": 0.05086984812807257,
        "Ir": 6.287203962819607e-05,
        "b1": 0.001,
        "b2": 0.001,
        "cf1": 0.16,
        "cf2": 0.12,
        "g": 9.81,
        "gr": 6.0,
        "l1": 0.2,
        "l2": 0.3,
        "m1": 0.5234602302310271,
        "m2": 0.6255677234174437,
        "r1": 0.2,
        "r2": 0.25569305436052964,
    },
    "A.0": {  # model_2.0
        "I1": 0.053470810264216295,
        "I2": 0.02392374528789766,
        "Ir": 7.659297952841183e-05,
        "b1": 0.001,
        "b2": 0.001,
        "cf1": 0.093,
        "cf2": 0.078,
        "g": 9.81,
        "gr": 6.0,
        "l1": 0.3,
        "l2": 0.2,
        "m1": 0.5593806151425046,
        "m2": 0.6043459469186889,
        "r1": 0.3,
        "r2": 0.18377686083653508,
    },
}
# What the boards' sim_parameters.py set after loading the file.
REALAIGYM_BOARD_ZEROS = {"Ir": 0.0, "b1": 0.0, "b2": 0.0, "cf1": 0.0, "cf2": 0.0}


def test_realaigym_presets_are_the_reference_files_with_the_boards_zeros():
    plant = get_plant("realaigym-pendubot")
    for design, yml in REALAIGYM_YML.items():
        assert plant.params({"preset": design}).as_dict() == {**yml, **REALAIGYM_BOARD_ZEROS}, design
        assert plant.params({"preset": f"{design}-identified"}).as_dict() == yml, design
    assert plant.params() == plant.params({"preset": "C.1"})  # the defaults are the v2 board's
    assert plant.params({"preset": "A.0", "m1": 0.6}).m1 == 0.6


def _reference_rhs(x, u, p):
    """The reference's ``DoublePendulumPlant.rhs`` (double_pendulum@1e8544e,
    src/python/double_pendulum/model/plant.py, formulas "UnderactuatedLecture"), operation for
    operation: ``M``, ``C``, ``G``, ``F`` as written there, then ``inv(M) . (B u - C q' + G - F)``."""
    m, l, com, inertia = (p.m1, p.m2), (p.l1, p.l2), (p.r1, p.r2), (p.I1, p.I2)
    b, cf = (p.b1, p.b2), (p.cf1, p.cf2)
    pos, vel = x[:2], x[2:]
    m00 = (
        inertia[0]
        + inertia[1]
        + m[1] * l[0] ** 2.0
        + 2 * m[1] * l[0] * com[1] * np.cos(pos[1])
        + p.gr**2.0 * p.Ir
        + p.Ir
    )
    m01 = inertia[1] + m[1] * l[0] * com[1] * np.cos(pos[1]) - p.gr * p.Ir
    m11 = inertia[1] + p.gr**2.0 * p.Ir
    mass = np.array([[m00, m01], [m01, m11]])
    c00 = -2 * m[1] * l[0] * com[1] * np.sin(pos[1]) * vel[1]
    c01 = -m[1] * l[0] * com[1] * np.sin(pos[1]) * vel[1]
    c10 = m[1] * l[0] * com[1] * np.sin(pos[1]) * vel[0]
    coriolis = np.array([[c00, c01], [c10, 0]])
    g0 = -m[0] * p.g * com[0] * np.sin(pos[0]) - m[1] * p.g * (
        l[0] * np.sin(pos[0]) + com[1] * np.sin(pos[0] + pos[1])
    )
    g1 = -m[1] * p.g * com[1] * np.sin(pos[0] + pos[1])
    friction = np.array([b[i] * vel[i] + cf[i] * np.arctan(100 * vel[i]) for i in range(2)])
    force = np.dot(np.eye(2), u) - np.dot(coriolis, vel) + np.array([g0, g1]) - friction
    acc = np.linalg.inv(mass).dot(force)
    return np.array([vel[0], vel[1], acc[0], acc[1]])


def _reference_free_motion(p, x0, steps, dt):
    """The reference's ``Simulator.step`` with ``integrator="runge_kutta"`` and zero torque:
    ``x += dt * (k1 + 2 (k2 + k3) + k4) / 6`` (simulation/simulation.py)."""
    x, u, out = np.array(x0, dtype=float), np.zeros(2), [np.array(x0, dtype=float)]
    for _ in range(steps):
        k1 = _reference_rhs(x, u, p)
        k2 = _reference_rhs(x + 0.5 * dt * k1, u, p)
        k3 = _reference_rhs(x + 0.5 * dt * k2, u, p)
        k4 = _reference_rhs(x + dt * k3, u, p)
        x = x + dt * ((k1 + 2.0 * (k2 + k3) + k4) / 6.0)
        out.append(x)
    return np.array(out)


# The 4-significant-digit values the plant had before it took the reference's files.
REALAIGYM_ROUNDED = {
    "C.1": {"m1": 0.5235, "m2": 0.6256, "r2": 0.2557, "I1": 0.03189, "I2": 0.05087},
    "A.0": {"m1": 0.5594, "m2": 0.6043, "r2": 0.1838, "I1": 0.05347, "I2": 0.02392},
}


@pytest.mark.parametrize("design", ["C.1", "A.0"])
def test_realaigym_free_motion_is_the_references(design):
    """From (0.5, -0.3, 0, 0) at rest, 2 s of free motion at the boards' 2 ms RK4: our plant
    and the reference's equations agree to round-off (measured 3.6e-15 on C.1, 1.2e-14 on A.0);
    the rounded parameters drift 3.2e-4 rad (C.1) and 2.0e-3 rad (A.0) away."""
    plant = get_plant("realaigym-pendubot")
    x0, steps, dt = (0.5, -0.3, 0.0, 0.0), 1000, 0.002
    params = plant.params({"preset": design})
    reference = _reference_free_motion(params, x0, steps, dt)
    ours = simulate(plant, params, np.array(x0), np.zeros((steps, 1)), dt)
    assert np.abs(reference[-1, :2] - np.array(x0[:2])).max() > 0.1, "the pendulum did not swing"
    assert np.abs(ours - reference).max() <= 1e-12
    rounded_params = plant.params({"preset": design, **REALAIGYM_ROUNDED[design]})
    rounded = simulate(plant, rounded_params, np.array(x0), np.zeros((steps, 1)), dt)
    assert np.abs(rounded[:, :2] - reference[:, :2]).max() > 1e-4


@pytest.mark.parametrize("tau", [0.0, 1.0, -1.5])
def test_pendubot_stays_on_its_equilibrium_manifold(tau):
    plant = get_plant("pendubot")
    p = plant.params()
    q1 = math.acos(tau / (p.theta4 * p.g))
    x0 = np.array([q1, math.pi / 2 - q1, 0.0, 0.0])
    np.testing.assert_allclose(plant.dxdt(x0, [tau], p), 0.0, atol=1e-12)
    trajectory = simulate(plant, p, x0, np.full((200, 1), tau), 0.005)  # 1 s
    # Unstable equilibrium: round-off grows, but only at round-off scale in 1 s.
    assert np.abs(trajectory - x0).max() < 1e-6


def test_pendubot_leaves_a_point_off_the_manifold():
    plant = get_plant("pendubot")
    p = plant.params()
    x0 = np.array([0.5, 0.0, 0.0, 0.0])
    assert np.abs(plant.dxdt(x0, [0.0], p)[2:]).max() > 1.0


def test_pendubot_lqr_gain_at_the_top_matches_models_md():
    plant = get_plant("pendubot")
    a, b = linearize(plant, plant.params(), np.array([math.pi / 2, 0, 0, 0]), 0.0)
    p = scipy.linalg.solve_continuous_are(a, b, np.eye(4), np.eye(1))
    k = (b.T @ p).ravel()
    np.testing.assert_allclose(k, [-40.67, -40.23, -7.54, -5.29], rtol=0.01)
    # and the loop it closes is stable
    assert np.linalg.eigvals(a - b @ k[None, :]).real.max() < 0


def test_linearisation_of_the_pendulums_is_the_textbook_one():
    hp = get_plant("horizontal-pendulum")
    a, b = linearize(hp, hp.params({"J": 6.58}), np.zeros(2))
    np.testing.assert_allclose(a, [[0, 1], [0, 0]], atol=1e-9)
    np.testing.assert_allclose(b, [[0], [1 / 6.58]], atol=1e-9)
    vp = get_plant("vertical-pendulum")
    params = vp.params({"L": 0.5})
    a, b = linearize(vp, params, np.zeros(2))
    np.testing.assert_allclose(a, [[0, 1], [-9.81 / 0.5, 0]], atol=1e-6)
    a_top, _ = linearize(vp, params, np.array([math.pi, 0.0]))
    np.testing.assert_allclose(a_top, [[0, 1], [9.81 / 0.5, 0]], atol=1e-6)


def test_vertical_pendulum_inertia_schedules():
    plant = get_plant("vertical-pendulum")
    x = np.array([0.0, 0.0])
    torque = [1.0]

    def accel(schedule, t, th=0.0):
        return plant.dxdt(np.array([th, 0.0]), torque, plant.params({"inertia_schedule": schedule}), t)[1]

    assert accel("constant", 5.0) == pytest.approx(1.0)
    assert accel("switch", 2.9) == pytest.approx(1 / 2.0)
    assert accel("switch", 3.1) == pytest.approx(1 / 0.5)
    assert accel("oscillate", 0.25) == pytest.approx(1 / 2.0)
    assert accel("oscillate", 0.75) == pytest.approx(1 / 0.2)
    assert plant.dxdt(x, torque, plant.params({"inertia_schedule": "angle"}))[1] == pytest.approx(1 / 2.0)


@pytest.mark.parametrize(
    "plant_name, overrides, fragment",
    [
        ("horizontal-pendulum", {"J": -1.0}, "J = -1.0 must be > 0"),
        ("dr106", {"m33": 0.0}, "m33 = 0.0 must be > 0"),
        ("pendubot", {"theta9": 1.0}, "unknown parameter(s) ['theta9']"),
        ("pendubot", {"theta1": float("nan")}, "theta1 = nan must be finite"),
        ("pendubot", {"theta1": "big"}, "theta1 = 'big' must be a real number"),
        ("realaigym-pendubot", {"b1": -0.1}, "b1 = -0.1 must be >= 0"),
        ("realaigym-pendubot", {"preset": "Z.9"}, "unknown preset 'Z.9'"),
        ("vertical-pendulum", {"inertia_schedule": "random"}, "'random' is not one of"),
    ],
)
def test_bad_parameters_are_named(plant_name, overrides, fragment):
    with pytest.raises(ValueError) as error:
        get_plant(plant_name).params(overrides)
    assert fragment in str(error.value)


def test_unknown_plant_is_named():
    with pytest.raises(ValueError, match="unknown plant 'cartpole'"):
        get_plant("cartpole")
