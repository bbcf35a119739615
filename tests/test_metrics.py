"""The metrics against traces whose values are known by hand."""

import math

import numpy as np
import pytest

from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.envs import get_task
from fuzzygym.evaluation import metrics

TASK = get_task("hpend-step")  # one joint, reference 1 rad, not wrapped


def trace_of(position, dt=0.01, torque=None, reference=1.0):
    position = np.asarray(position, dtype=np.float64)
    n = len(position)
    velocity = np.gradient(position, dt)
    torque = np.zeros((n - 1, 1)) if torque is None else np.asarray(torque, dtype=np.float64).reshape(-1, 1)
    return EpisodeTrace(
        time=np.arange(n) * dt,
        state=np.column_stack([position, velocity]),
        reference=np.full((n, 1), reference),
        torque=torque,
        reward=np.zeros(n - 1),
        success=False,
        diverged=False,
        left_region=False,
    )


def second_order(zeta=0.5, wn=4.0, t_end=10.0, dt=0.001):
    t = np.arange(0.0, t_end + dt / 2, dt)
    wd = wn * math.sqrt(1 - zeta**2)
    phi = math.acos(zeta)
    return t, 1 - np.exp(-zeta * wn * t) / math.sqrt(1 - zeta**2) * np.sin(wd * t + phi)


def test_overshoot_of_a_second_order_step_is_the_textbook_one():
    for zeta in (0.2, 0.5, 0.7):
        _, y = second_order(zeta)
        expected = 100 * math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2))
        assert metrics.overshoot(trace_of(y, 0.001))[0] == pytest.approx(expected, rel=1e-3)


def test_rise_and_settling_time_of_a_first_order_step():
    tau = 0.5
    t = np.arange(0.0, 10.0, 0.001)
    y = 1 - np.exp(-t / tau)
    trace = trace_of(y, 0.001)
    assert metrics.rise_time(trace)[0] == pytest.approx(tau * math.log(9), abs=2e-3)  # 10 % -> 90 %
    assert metrics.settling_time(trace, TASK)[0] == pytest.approx(tau * math.log(50), abs=2e-3)  # 2 % band
    assert metrics.overshoot(trace)[0] == 0.0


def test_itae_iae_ise_of_a_first_order_step():
    tau, dt = 0.5, 0.0005
    t = np.arange(0.0, 20.0, dt)
    trace = trace_of(1 - np.exp(-t / tau), dt)
    # e = -exp(-t/tau): IAE = tau, ISE = tau/2, ITAE = tau^2
    assert metrics.iae(trace, TASK)[0] == pytest.approx(tau, rel=2e-3)
    assert metrics.ise(trace, TASK)[0] == pytest.approx(tau / 2, rel=2e-3)
    assert metrics.itae(trace, TASK)[0] == pytest.approx(tau**2, rel=2e-3)


def test_effort_peak_smoothness_and_steady_state_error():
    torque = np.array([1.0, -2.0, 3.0, 3.0])
    trace = trace_of([0.0, 0.5, 0.9, 0.95, 0.96], dt=0.5, torque=torque)
    assert metrics.control_effort(trace)[0] == pytest.approx((1 + 4 + 9 + 9) * 0.5)
    assert metrics.peak_torque(trace)[0] == 3.0
    assert metrics.torque_smoothness(trace)[0] == pytest.approx(np.std([-3.0, 5.0, 0.0]))
    assert metrics.steady_state_error(trace, TASK)[0] == pytest.approx(0.04)


def test_wrapped_error_and_swing_up_time():
    task = get_task("pendubot-swingup")
    dt = task.control_period
    n = 400
    q1 = np.concatenate(
        [np.linspace(-math.pi / 2, math.pi / 2 + 2 * math.pi, 200), np.full(200, math.pi / 2 + 2 * math.pi)]
    )
    state = np.column_stack([q1, np.zeros(n), np.gradient(q1, dt), np.zeros(n)])
    state[200:, 2] = 0.0
    trace = EpisodeTrace(
        time=np.arange(n) * dt,
        state=state,
        reference=np.tile([math.pi / 2, 0.0], (n, 1)),
        torque=np.zeros((n - 1, 1)),
        reward=np.zeros(n - 1),
        success=True,
        diverged=False,
        left_region=False,
    )
    assert abs(metrics.wrapped_error(trace, task)[-1, 0]) < 1e-12  # a full turn past the top is no error
    assert metrics.swingup_time(trace, task) == pytest.approx(200 * dt)
    assert metrics.closest_approach(trace, task) == pytest.approx(0.0, abs=1e-9)
