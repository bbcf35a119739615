"""The RealAIGym v1/v2 scores (leaderboard.realaigym) on hand-computed and real episodes."""

import math

import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.envs.tasks import get_task
from fuzzygym.leaderboard import realaigym

PARAMS = {"l1": 0.2, "l2": 0.3}


def _trace(time, state, torque) -> EpisodeTrace:
    time = np.asarray(time, dtype=np.float64)
    state = np.asarray(state, dtype=np.float64)
    torque = np.asarray(torque, dtype=np.float64).reshape(len(time) - 1, -1)
    return EpisodeTrace(
        time=time,
        state=state,
        reference=np.tile([math.pi, 0.0], (len(time), 1)),
        torque=torque,
        reward=np.zeros(len(time) - 1),
        success=False,
        diverged=False,
        left_region=False,
    )


def _worked_example() -> EpisodeTrace:
    pi = math.pi
    return _trace(
        time=[0.0, 0.5, 1.0, 1.5, 2.0],
        state=[
            [0.0, 0.0, 0.0, 0.0],  # hanging: down
            [1.0, 0.0, 2.0, 0.0],  # height -0.5 cos 1 < 0: down
            [pi, 0.0, 1.0, 1.0],  # upright: up from here on
            [pi, 0.0, 0.0, 2.0],
            [pi, 0.0, 0.0, 0.0],
        ],
        torque=[2.0, -1.0, 3.0, 0.0],
    )


def test_worked_example_costs_and_scores():
    result = realaigym.scores(_worked_example(), PARAMS)
    # by hand: dt = 0.5, u = (2, -1, 3, 0), dq1 increments (1, pi - 1, 0, 0)
    smoothness = math.sqrt(98 / 9)  # du = (-3, 4, -3): mean -2/3, variance 98/9
    expected = {
        "swingup_time": 1.0,
        "max_tau": 3.0,
        "energy": 2.0 + (math.pi - 1.0),  # |1 * 2| + |(pi - 1) * (-1)|
        "integ_tau": (2 + 1 + 3 + 0) * 0.5,
        "tau_cost": (4 + 1 + 9 + 0) * 0.5,
        "tau_smoothness": smoothness,
        "velocity_cost": (0 + 4 + 2 + 4) * 0.5,  # |q'|^2 over the first four states
    }
    for name, value in expected.items():
        assert result[name] == pytest.approx(value, rel=1e-12), name
    assert result["success"] == 1.0
    v1 = 1.0 - (
        0.2 * 1.0 / 10
        + 0.1 * 3.0 / 6
        + 0.1 * (1.0 + math.pi) / 100
        + 0.1 * 3.0 / 60
        + 0.1 * 7.0 / 360
        + 0.2 * smoothness / 12
        + 0.2 * 5.0 / 1000
    )
    v2 = 1.0 - 0.2 * (
        math.tanh(math.pi * 1.0 / 20)
        + math.tanh(math.pi * (1.0 + math.pi) / 60)
        + math.tanh(math.pi * 7.0 / 20)
        + math.tanh(math.pi * smoothness / 0.1)
        + math.tanh(math.pi * 5.0 / 400)
    )
    assert result["score_v1"] == pytest.approx(v1, rel=1e-12)
    assert result["score_v2"] == pytest.approx(v2, rel=1e-12)
    assert 0.0 < result["score_v2"] < result["score_v1"] < 1.0


def test_failure_scores_zero():
    trace = _worked_example()
    trace.state[-1, :2] = 0.0  # falls on the last sample: not up at the end
    result = realaigym.scores(trace, PARAMS)
    assert result["success"] == 0.0
    assert math.isnan(result["swingup_time"])
    assert result["score_v1"] == 0.0 and result["score_v2"] == 0.0
    # the other criteria are still reported
    assert result["max_tau"] == 3.0

    only_last = _worked_example()
    only_last.state[1:4, :2] = 0.0  # up at the final sample only: never stayed up
    assert realaigym.scores(only_last, PARAMS)["success"] == 0.0

    never = _worked_example()
    never.state[:, :2] = 0.0
    assert realaigym.scores(never, PARAMS)["score_v1"] == 0.0


def test_up_criterion_at_the_boundary():
    l1, l2 = PARAMS["l1"], PARAMS["l2"]
    hanging = np.zeros(4)
    assert realaigym.end_effector_height(hanging, PARAMS) == pytest.approx(-(l1 + l2))
    upright = np.array([math.pi, 0.0, 0.0, 0.0])
    assert realaigym.end_effector_height(upright, PARAMS) == l1 + l2  # cos(pi) = -1 exactly
    # the threshold is strict: exactly at the line is not up
    assert not realaigym.is_up(upright, PARAMS, fraction=1.0)
    assert realaigym.is_up(upright, PARAMS, fraction=1.0 - 1e-9)
    # at 0.9 (l1 + l2): q2 = 0, cos q1 = -0.9; 1e-6 rad either side moves the tip ~2e-7 m
    q1 = math.acos(-0.9)
    above = np.array([q1 + 1e-6, 0.0, 0.0, 0.0])
    below = np.array([q1 - 1e-6, 0.0, 0.0, 0.0])
    assert realaigym.is_up(above, PARAMS) and not realaigym.is_up(below, PARAMS)
    # a bent elbow: q1 = pi, q2 = acos(0.5) gives 0.2 + 0.15 = 0.35 < 0.45
    bent = np.array([math.pi, math.acos(0.5), 0.0, 0.0])
    assert realaigym.end_effector_height(bent, PARAMS) == pytest.approx(0.35)
    assert not realaigym.is_up(bent, PARAMS)
    # a plant-parameter record works as well as a mapping
    params = get_task("realaigym-pendubot").plant_params()
    assert realaigym.is_up(upright, params)
    with pytest.raises(ValueError, match="l1"):
        realaigym.is_up(upright, {"l1": 0.0, "l2": 0.3})


def test_published_scores_table():
    assert realaigym.PUBLISHED_SCORES["v1"]["MC-PILCO"] == 0.891
    assert realaigym.PUBLISHED_SCORES["v1"]["energy shaping + PFL"] == 0.594
    assert realaigym.PUBLISHED_SCORES["v2"]["TVLQR"] == 0.526
    assert sum(realaigym.V1_WEIGHTS.values()) == pytest.approx(1.0)
    assert len(realaigym.V2_NORMALISERS) == 5


@pytest.fixture(scope="module")
def energy_lqr_episode() -> EpisodeTrace:
    return controllers.run_episode(controllers.make("energy-lqr", get_task("realaigym-pendubot")), seed=0)


def test_energy_lqr_episode_scores(energy_lqr_episode):
    task = get_task("realaigym-pendubot")
    trace = energy_lqr_episode
    result = realaigym.scores(trace, task.plant_params())
    assert result["success"] == 1.0, result
    assert 0.0 < result["score_v1"] <= 1.0, result
    assert 0.0 < result["score_v2"] <= 1.0, result
    assert 0.0 < result["swingup_time"] < task.horizon
    assert result["max_tau"] <= 6.0 + 1e-9


def bits(results):
    """Each dict as its keys in order with each value's type and bits (so NaN matches NaN)."""
    return [[(key, type(value), np.float64(value).tobytes()) for key, value in r.items()] for r in results]


def _prefix(trace: EpisodeTrace, steps: int) -> EpisodeTrace:
    return _trace(trace.time[: steps + 1], trace.state[: steps + 1], trace.torque[:steps])


def test_scores_many_is_scores_to_the_bit(energy_lqr_episode):
    params = get_task("realaigym-pendubot").plant_params()
    episode = energy_lqr_episode
    worked = _worked_example()
    falls, only_last = _worked_example(), _worked_example()
    falls.state[-1, :2] = 0.0
    only_last.state[1:4, :2] = 0.0
    traces = [episode, worked, falls, only_last, _prefix(episode, 2), _prefix(episode, 1500), episode]
    assert bits(realaigym.scores_many(traces, params)) == bits([realaigym.scores(t, params) for t in traces])
    # one parameter record per episode (a mapping or a record)
    each = [PARAMS, params, {"l1": 0.4, "l2": 0.1}]
    assert bits(realaigym.scores_many([worked, episode, worked], each)) == bits(
        [realaigym.scores(t, p) for t, p in zip([worked, episode, worked], each)]
    )
    assert realaigym.scores_many([], params) == []
    with pytest.raises(ValueError, match="2 plant-parameter sets for 3 episodes"):
        realaigym.scores_many([worked] * 3, [PARAMS, PARAMS])
    with pytest.raises(ValueError, match="l1"):
        realaigym.scores_many([worked], {"l1": -1.0, "l2": 0.3})


def test_scores_many_sums_in_the_order_scores_does():
    """Torques and velocities over sixteen orders of magnitude; tips up part of the time."""
    rng = np.random.default_rng(3)
    traces = []
    for steps in (1, 2, 3, 8, 9, 17, 129, 1000):
        for _ in range(3):
            up_from = int(rng.integers(0, steps + 1))
            state = rng.standard_normal((steps + 1, 4)) * 10.0 ** rng.integers(-8, 8, (steps + 1, 4))
            state[up_from:, 0] = math.pi + rng.uniform(-0.1, 0.1, steps + 1 - up_from)
            state[up_from:, 1] = rng.uniform(-0.1, 0.1, steps + 1 - up_from)
            torque = rng.standard_normal(steps) * 10.0 ** rng.integers(-8, 8, steps)
            traces.append(_trace(np.cumsum(rng.uniform(0.001, 0.01, steps + 1)), state, torque))
    many = realaigym.scores_many(traces, PARAMS)
    assert bits(many) == bits([realaigym.scores(t, PARAMS) for t in traces])
    assert 0 < sum(result["success"] for result in many) < len(traces)
