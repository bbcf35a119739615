"""Controllers on a batch: copy for copy the single controller, through a batched rollout that
is copy for copy :func:`run_episode` (every registered controller on every task it supports)."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.controllers.batch import LoopBatch, make_batch
from fuzzygym.controllers.rollout import run_batch
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import get_task

HORIZON = 1.0  # seconds of each episode: enough for every controller's state to move


def parameter_sets(name: str, task: str, n: int, seed: int = 0) -> list[dict[str, float]]:
    """The paper set, then ``n - 1`` sets drawn inside the parameter space (log-uniform where
    the parameter is searched on a log scale), so copies of one batch differ in every value."""
    rng = np.random.default_rng(seed)
    space = controllers.get_controller(name).parameter_space(get_task(task))
    sets: list[dict[str, float]] = [{}]
    for _ in range(n - 1):
        values = {}
        for p in space:
            if p.log:
                values[p.name] = float(np.exp(rng.uniform(np.log(p.low), np.log(p.high))))
            else:
                values[p.name] = float(rng.uniform(p.low, p.high))
        sets.append(values)
    return sets


CASES = [
    (name, task)
    for name in sorted(controllers.CONTROLLERS)
    if not getattr(controllers.CONTROLLERS[name], "learned", False)
    for task in controllers.CONTROLLERS[name].supported_tasks
]


@pytest.mark.parametrize(("name", "task"), CASES)
def test_a_batch_is_its_single_controllers_copy_for_copy(name, task):
    spec = get_task(task).replace(horizon=HORIZON)
    sets = parameter_sets(name, task, 4)
    seeds = [0, 1, 2, 3]
    batch = make_batch(name, spec, sets)
    traces = run_batch(batch, seeds)
    for values, seed, trace in zip(sets, seeds, traces):
        single = controllers.run_episode(controllers.make(name, spec, values), FuzzyGymEnv(spec), seed=seed)
        for field in ("time", "state", "reference", "torque", "reward"):
            np.testing.assert_array_equal(getattr(trace, field), getattr(single, field), err_msg=field)
        assert (trace.success, trace.diverged, trace.left_region) == (
            single.success,
            single.diverged,
            single.left_region,
        )


def test_the_loop_batch_is_the_reference_and_make_batch_checks_like_make():
    batch = make_batch("fpd", "hpend-step", 3, loop=True)
    assert isinstance(batch, LoopBatch) and batch.n == 3 and batch.params[0] == batch.params[2]
    with pytest.raises(ValueError, match=r"Tmax = 1000000.0 is outside its range"):
        make_batch("fpd", "hpend-step", [{}, {"Tmax": 1e6}])
    with pytest.raises(ValueError, match="a batch needs at least one copy"):
        make_batch("fpd", "hpend-step", 0)
    with pytest.raises(ValueError, match="give a list of parameter sets"):
        make_batch("fpd", "hpend-step", {"Tmax": 20.0})


def test_copies_carry_their_own_plant_and_start_and_end_on_their_own():
    spec = get_task("pendubot-balance")
    batch = make_batch("lqr", spec, 3)
    heavy = {"theta1": spec.plant_params().theta1 * 1.25}
    starts = np.array([spec.initial_state, spec.initial_state, (np.pi / 2 + 0.7, 0.0, 0.0, 0.0)])
    traces = run_batch(batch, [0, 0, 0], plant_params=[None, heavy, None], initial_states=starts)
    nominal = controllers.run_episode(
        controllers.make("lqr", spec), FuzzyGymEnv(spec), options={"state": starts[0]}
    )
    np.testing.assert_array_equal(traces[0].state, nominal.state)
    other = FuzzyGymEnv(spec, params=heavy)
    np.testing.assert_array_equal(
        traces[1].state,
        controllers.run_episode(controllers.make("lqr", spec), other, options={"state": starts[1]}).state,
    )
    assert not np.array_equal(traces[0].state, traces[1].state)
    assert traces[2].left_region and len(traces[2].time) < len(traces[0].time)  # 0.7 rad off: it falls
