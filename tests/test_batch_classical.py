"""The vectorised batches of the adaptive, LQR, energy-LQR, Pendubot fuzzy and Takagi-Sugeno
controllers: make_batch picks them, and on arbitrary observations they act exactly as the
reference LoopBatch (the N single controllers), their switches included, step after step."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.controllers.adaptive import AdaptiveFuzzyBatch
from fuzzygym.controllers.batch import LoopBatch, make_batch
from fuzzygym.controllers.lqr import LQRBatch, goal_state
from fuzzygym.controllers.pendubot_fuzzy import PendubotFuzzyBatch
from fuzzygym.controllers.pendubot_ts import PendubotTSBatch
from fuzzygym.controllers.swingup import EnergyLQRBatch
from fuzzygym.envs.tasks import get_task
from tests.test_batch_controllers import parameter_sets as draw_parameter_sets

N = 32
VECTORISED = {
    "adaptive": AdaptiveFuzzyBatch,
    "lqr": LQRBatch,
    "energy-lqr": EnergyLQRBatch,
    "pendubot-fuzzy": PendubotFuzzyBatch,
    "pendubot-ts": PendubotTSBatch,
}
CASES = [(name, task) for name in VECTORISED for task in controllers.get_controller(name).supported_tasks]


def parameter_sets(name: str, task: str, n: int = N, seed: int = 0) -> list[dict[str, float]]:
    return draw_parameter_sets(name, task, n, seed)


def pair(name: str, task: str, sets=None):
    sets = parameter_sets(name, task) if sets is None else sets
    return make_batch(name, task, sets), make_batch(name, task, sets, loop=True)


def assert_same_action(batch, loop, obs: np.ndarray) -> np.ndarray:
    obs = np.asarray(obs, dtype=np.float32)  # as the environments return it
    action = batch.act(obs)
    np.testing.assert_array_equal(action, loop.act(obs))
    assert action.shape == (batch.n, batch.task.plant_model.n_actuated) and action.dtype == np.float64
    return action


def around(rng, task: str, spread_q: float, spread_dq: float, n: int = N) -> np.ndarray:
    """Observations ``(n, 8)`` of the Pendubot around the task's goal, with its reference."""
    spec = get_task(task)
    goal = goal_state(spec)
    obs = np.zeros((n, 4 * spec.n_dof))
    obs[:, :2] = goal[:2] + rng.normal(0.0, spread_q, (n, 2))
    obs[:, 2:4] = rng.normal(0.0, spread_dq, (n, 2))
    obs[:, 4:6] = goal[:2]
    return obs


@pytest.mark.parametrize(("name", "task"), CASES)
def test_make_batch_picks_the_vectorised_class(name, task):
    batch = make_batch(name, task, 3)
    assert type(batch) is VECTORISED[name] and not isinstance(batch, LoopBatch)
    assert controllers.get_controller(name).batch_class is VECTORISED[name]
    assert isinstance(make_batch(name, task, 3, loop=True), LoopBatch)


@pytest.mark.parametrize("task", controllers.get_controller("adaptive").supported_tasks)
def test_adaptive_batch_adapts_each_copy_as_its_single(task):
    batch, loop = pair("adaptive", task)
    rng = np.random.default_rng(1)
    d = batch.n_dof
    x = rng.normal(0.0, 0.3, (N, 4 * d))
    for _ in range(12):
        x += rng.normal(0.0, 0.05, x.shape)  # a random walk: errors and their changes move
        assert_same_action(batch, loop, x)
    singles_d = np.array([single.d for single in loop.singles])
    np.testing.assert_array_equal(batch.d, singles_d)
    np.testing.assert_array_equal(batch.sse, np.array([single.sse for single in loop.singles]))
    assert np.unique(singles_d[:, -1]).size == N  # the copies adapted apart
    if d > 1:  # copies with and without the listing's defect (one dD for every joint)
        defect = (singles_d == singles_d[:, -1:]).all(axis=1)
        assert 0 < defect.sum() < N
    batch.reset(list(range(N)))
    loop.reset(list(range(N)))
    assert not batch.d.any()
    assert_same_action(batch, loop, x)  # the first sample again: no change of error, no adaptation


def test_lqr_batch_stacks_each_copys_gain():
    batch, loop = pair("lqr", "pendubot-balance")
    assert batch.K.shape == (N, 1, 4) and np.unique(batch.K[:, 0, 0]).size == N
    rng = np.random.default_rng(2)
    for spread in (0.01, 0.3, 4.0):  # near the top, off it, and angles beyond a turn (wrapped)
        assert_same_action(batch, loop, around(rng, "pendubot-balance", spread, 3 * spread))


def modes_and_times(loop, caught_mode: str) -> tuple[np.ndarray, np.ndarray]:
    modes = np.array([single.mode == caught_mode for single in loop.singles])
    times = np.array([np.nan if s.catch_time is None else s.catch_time for s in loop.singles])
    return modes, times


@pytest.mark.parametrize("task", controllers.get_controller("energy-lqr").supported_tasks)
def test_energy_lqr_batch_catches_and_releases_per_copy(task):
    batch, loop = pair("energy-lqr", task)
    rng = np.random.default_rng(3)
    hanging = np.asarray(get_task(task).initial_state, dtype=np.float64)
    obs = around(rng, task, 1e-3, 1e-3)  # every copy at the top: each cost far below its rho
    obs[N // 2 :, :4] = hanging + rng.normal(0.0, 0.2, (N // 2, 4))  # half hanging: swinging up
    assert_same_action(batch, loop, obs)
    first, _ = modes_and_times(loop, "lqr")
    assert first[: N // 2].all() and first[N // 2 :].sum() < N // 4  # (a copy with a tiny X may catch)
    obs[: N // 4, :4] = hanging  # a quarter falls back: most of it released, swinging again
    obs[N // 2 :, :4] = around(rng, task, 1e-3, 1e-3)[N // 2 :, :4]  # the swinging half is caught
    for _ in range(2):
        assert_same_action(batch, loop, obs)
        obs[:, :4] += rng.normal(0.0, 1e-3, (N, 4))
    caught, times = modes_and_times(loop, "lqr")
    assert (first & ~caught).sum() >= N // 8 and (~first & caught).sum() >= N // 4
    np.testing.assert_array_equal(batch.caught, caught)
    assert batch.modes == [single.mode for single in loop.singles]
    np.testing.assert_array_equal(batch.catch_time, times)
    assert np.unique(times[~np.isnan(times)]).size == 2  # caught at two different steps
    np.testing.assert_array_equal(batch.catches, [single.catches for single in loop.singles])
    for _ in range(3):  # and anywhere in the state space
        assert_same_action(batch, loop, around(rng, task, 2.0, 4.0))


@pytest.mark.parametrize("task", controllers.get_controller("pendubot-fuzzy").supported_tasks)
def test_pendubot_fuzzy_batch_switches_per_copy(task):
    sets = parameter_sets("pendubot-fuzzy", task)
    for values in sets[1::4]:
        values["dither_amplitude"] = values["dither_offset"] = 0.0  # some copies without dither
    for values in sets:
        if "release_q1" in values:  # the seed's switch, for good (the release has its own tests)
            values["release_q1"] = values["release_q2"] = 0.0
    batch, loop = pair("pendubot-fuzzy", task, sets)
    rng = np.random.default_rng(4)
    obs = around(rng, task, 1e-4, 1e-4)  # at the top: inside every copy's catch region
    obs[N // 2 :, :2] = (-np.pi / 2, 0.0)  # hanging: swinging up
    obs[N // 2 :, 2:4] = rng.normal(0.0, 0.5, (N // 2, 2))
    for step in range(4):
        assert_same_action(batch, loop, obs)
        if step == 0:
            caught, _ = modes_and_times(loop, "balance")
            assert caught[: N // 2].all() and not caught[N // 2 :].any()
        # the balancing copies move in and out of their dither bands
        obs[: N // 2, :2] += rng.normal(0.0, 0.05, (N // 2, 2))
        obs[N // 2 : 3 * N // 4, :4] = around(rng, task, 1e-4, 1e-4)[: N // 4, :4]  # later catches
    caught, times = modes_and_times(loop, "balance")
    assert caught[: 3 * N // 4].all() and not caught[3 * N // 4 :].any()
    np.testing.assert_array_equal(batch.caught, caught)
    assert batch.modes == [single.mode for single in loop.singles]
    np.testing.assert_array_equal(batch.catch_time, times)
    assert np.unique(times[~np.isnan(times)]).size == 2  # caught at two different steps


def test_pendubot_ts_batch_blends_different_numbers_of_models():
    sets = parameter_sets("pendubot-ts", "pendubot-track")
    for i, values in enumerate(sets[1:]):
        values["n_side"] = float(i % 5)  # 1 to 9 local models
    batch, loop = pair("pendubot-ts", "pendubot-track", sets)
    assert batch.present.sum(axis=1).tolist() == [len(single.centres) for single in loop.singles]
    rng = np.random.default_rng(5)
    spec = get_task("pendubot-track")
    for spread in (0.05, 0.5, 2.0, 7.0):  # inside the models' span, beyond it (held), wrapped
        obs = around(rng, "pendubot-track", spread, spread)
        t = rng.uniform(0.0, spec.horizon, N)
        obs[:, 4:6], obs[:, 6:8] = spec.reference.at(t)
        assert_same_action(batch, loop, obs)
