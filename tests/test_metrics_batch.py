"""compute_many: the metrics of many episodes at once, to the bit what compute gives one by one."""

import math

import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.envs import get_task
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.evaluation import metrics

HALF_PI = math.pi / 2


def bits(results):
    """Each dict as its keys in order with each value's type and bits (so NaN matches NaN)."""
    return [[(key, type(value), np.float64(value).tobytes()) for key, value in r.items()] for r in results]


def one_by_one(traces, task, names=None):
    """``compute`` of each trace, keeping the keys ``compute_many(..., names)`` documents."""
    results = [metrics.compute(trace, task) for trace in traces]
    if names is None:
        return results
    bases = {name if name in metrics.NAMES else name.rpartition("_")[0] for name in names}
    return [
        {k: v for k, v in r.items() if k in bases or (k.rpartition("_")[0] in bases and k[-1].isdigit())}
        for r in results
    ]


def episode(task_name, controller, state=None, params=None):
    task = get_task(task_name)
    env = FuzzyGymEnv(task, params=params) if params else FuzzyGymEnv(task)
    options = None if state is None else {"state": np.asarray(state, dtype=np.float64)}
    return controllers.run_episode(controllers.make(controller, task), env, seed=0, options=options)


def partial(trace, steps):
    """The first ``steps`` control periods of ``trace``, as a tuner's checkpoint sees them."""
    return EpisodeTrace(
        time=trace.time[: steps + 1],
        state=trace.state[: steps + 1],
        reference=trace.reference[: steps + 1],
        torque=trace.torque[:steps],
        reward=trace.reward[:steps],
        success=False,
        diverged=False,
        left_region=False,
    )


@pytest.fixture(scope="module")
def episodes():
    """Per task, real episodes: steps from several starts, swing-ups caught and not, an episode
    that leaves its region (padded by held_to_horizon) and ones that diverge at once."""
    return {
        "dr106-step": [
            episode("dr106-step", "fpid"),
            episode("dr106-step", "fpid", (0.2, -0.1, 0.3, 0.0, 0.0, 0.0)),
            episode("dr106-step", "pd", (-0.25, 0.2, -0.1, 0.5, 0.0, -0.3)),
        ],
        "hpend-step": [episode("hpend-step", "fpd"), episode("hpend-step", "fpd", (0.3, 0.5))],
        "vpend-step": [
            episode("vpend-step", "pid"),
            episode("vpend-step", "pid", (0.0, 0.0), {"J": 1e-4}),  # diverges at the first step
            episode("vpend-step", "pid", (1.0, 0.0), {"J": 2e-4}),  # at the third
        ],
        "pendubot-swingup": [
            episode("pendubot-swingup", "energy-lqr"),
            episode("pendubot-swingup", "pendubot-fuzzy"),
        ],
        "pendubot-balance": [
            episode("pendubot-balance", "pendubot-fuzzy"),
            episode("pendubot-balance", "lqr", (HALF_PI + 0.7, 0.0, 0.0, 0.0)),  # falls: leaves the region
        ],
        "pendubot-track": [episode("pendubot-track", "pendubot-ts")],
    }


def test_the_episodes_cover_what_they_should(episodes):
    flat = [trace for traces in episodes.values() for trace in traces]
    assert any(trace.left_region for trace in flat)
    assert sum(trace.diverged for trace in flat) == 2
    swingups = [
        metrics.compute(trace, get_task("pendubot-swingup")) for trace in episodes["pendubot-swingup"]
    ]
    assert [math.isnan(m["swingup_time"]) for m in swingups] == [False, True]


@pytest.mark.parametrize(
    "task_name",
    ["dr106-step", "hpend-step", "vpend-step", "pendubot-swingup", "pendubot-balance", "pendubot-track"],
)
def test_compute_many_is_compute_to_the_bit(episodes, task_name):
    task = get_task(task_name)
    traces = episodes[task_name]
    longest = max(len(trace.time) for trace in traces) - 1
    partials = [
        partial(trace, k) for trace in traces for k in (1, 2, longest // 3) if k < len(trace.time) - 1
    ]
    mixed = traces + partials + traces[::-1]  # several lengths, and copies, in one call
    assert bits(metrics.compute_many(mixed, task)) == bits(one_by_one(mixed, task))
    for names in (
        {"itae"},
        {"itae", "effort", "success"},
        {"swingup_time", "closest_approach"},
        {"rise_time_1"},
    ):
        assert bits(metrics.compute_many(mixed, task, names)) == bits(one_by_one(mixed, task, names))


def test_padded_and_diverged_episodes_in_one_call(episodes):
    task = get_task("pendubot-balance")
    held, fallen = episodes["pendubot-balance"]
    assert fallen.left_region and len(fallen.time) < task.horizon_steps
    result = metrics.compute_many([fallen, held, fallen], task)
    assert bits(result) == bits(one_by_one([fallen, held, fallen], task))
    assert result[0]["left_region"] == 1.0 and result[1]["left_region"] == 0.0

    task = get_task("vpend-step")
    traces = episodes["vpend-step"]
    assert [len(trace.time) for trace in traces] == [task.horizon_steps + 1, 2, 4]
    assert bits(metrics.compute_many(traces, task)) == bits(one_by_one(traces, task))


def test_the_summation_order_is_compute_s():
    """Values over sixteen orders of magnitude: any other order of the sums would change bits."""
    rng = np.random.default_rng(7)
    for task_name in ("hpend-step", "pendubot-balance", "dr106-step"):  # 1, 2 and 3 joints
        task = get_task(task_name)
        d, m = task.n_dof, task.plant_model.n_actuated
        traces = []
        for steps in (1, 2, 7, 8, 9, 16, 17, 129, 300, 1000):
            for _ in range(3):
                scale = 10.0 ** rng.integers(-8, 8, (steps + 1, 2 * d))
                traces.append(
                    EpisodeTrace(
                        time=np.arange(steps + 1) * task.control_period,
                        state=rng.standard_normal((steps + 1, 2 * d)) * scale,
                        reference=np.tile(rng.standard_normal(d), (steps + 1, 1)),
                        torque=rng.standard_normal((steps, m)) * 10.0 ** rng.integers(-8, 8, (steps, m)),
                        reward=np.zeros(steps),
                        success=bool(rng.integers(2)),
                        diverged=False,
                        left_region=False,
                    )
                )
        assert bits(metrics.compute_many(traces, task)) == bits(one_by_one(traces, task)), task_name


def test_names_choose_the_keys(episodes):
    task = get_task("dr106-step")
    traces = episodes["dr106-step"]
    full = metrics.compute(traces[0], task)
    (itae,) = metrics.compute_many(traces[:1], task, {"itae"})
    assert list(itae) == ["itae", "itae_1", "itae_2", "itae_3"]
    assert itae == {key: full[key] for key in itae}
    assert metrics.compute_many(traces[:1], task, {"itae_2"}) == [itae]  # a joint's key asks for its metric
    assert metrics.compute_many(traces[:1], task, "itae") == [itae]  # one name as a string
    (chosen,) = metrics.compute_many(traces[:1], task, ["success", "effort", "itae"])
    assert list(chosen) == [
        "itae",
        "itae_1",
        "itae_2",
        "itae_3",
        "effort",
        "effort_1",
        "effort_2",
        "effort_3",
        "success",
    ]
    assert (
        list(metrics.compute_many(traces[:1], task)[0])
        == list(full)
        == list(metrics.compute(traces[0], task))
    )
    (one_joint,) = metrics.compute_many(
        episodes["hpend-step"][:1], get_task("hpend-step"), {"itae", "effort"}
    )
    assert list(one_joint) == ["itae", "effort"]  # one joint: no per-joint keys, as compute gives
    assert metrics.compute_many(traces[:1], task, ()) == [{}]
    assert metrics.compute_many([], task) == []
    for bad in ("swingup", "success_1", "itae_0", "itae_x", "ITAE"):
        with pytest.raises(ValueError, match="unknown metric"):
            metrics.compute_many(traces[:1], task, {bad})


def test_a_single_sample_trace_is_left_to_compute():
    task = get_task("hpend-step")
    trace = EpisodeTrace(
        time=np.zeros(1),
        state=np.zeros((1, 2)),
        reference=np.ones((1, 1)),
        torque=np.zeros((0, 1)),
        reward=np.zeros(0),
        success=False,
        diverged=True,
        left_region=False,
    )
    assert bits(metrics.compute_many([trace], task)) == bits([metrics.compute(trace, task)])
