"""run_batch on large batches: the checkpoint hook (what run_episode's hook sees, and stopping
copies there), stopping a group when one of its copies diverges, ended copies dropped from the
controller and the perturbations (take) with the others unchanged to the bit, and the set-up
shared between equal parameter sets, plant parameters and seeds."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.controllers.batch import BatchController, LoopBatch, make_batch
from fuzzygym.controllers.natural import NaturalControlBatch
from fuzzygym.controllers.rollout import EpisodeEnd, run_batch, run_batch_ends, run_batch_traced
from fuzzygym.envs.batch_perturbations import BatchObservationNoise, from_chains
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import configure, get_task
from fuzzygym.evaluation.robustness import WRAPPERS, suite
from tests.test_batch_controllers import CASES, parameter_sets

FIELDS = ("time", "state", "reference", "torque", "reward")


def assert_same(batched: EpisodeTrace, single: EpisodeTrace, what: str) -> None:
    for field in FIELDS:
        np.testing.assert_array_equal(
            getattr(batched, field), getattr(single, field), err_msg=f"{what}: {field}"
        )
        assert getattr(batched, field).dtype == getattr(single, field).dtype, (what, field)
    assert (batched.success, batched.diverged, batched.left_region) == (
        single.success,
        single.diverged,
        single.left_region,
    ), what


def single_with_checkpoints(name, spec, values, seed, checkpoints, env=None):
    """run_episode's trace and its hook's partial traces ``{k: trace}``."""
    seen: dict[int, EpisodeTrace] = {}

    def hook(partial, k):
        seen[k] = partial

    env = FuzzyGymEnv(spec) if env is None else env
    trace = controllers.run_episode(
        controllers.make(name, spec, values), env, seed=seed, on_checkpoint=hook, checkpoints=checkpoints
    )
    return trace, seen


def acted_rows(traces: list[EpisodeTrace]) -> list[int]:
    """Per step, how many copies a controller acts for when each acts for its trace's steps."""
    return [sum(len(t.reward) > s for t in traces) for s in range(max(len(t.reward) for t in traces))]


class Counting:
    """Wraps a batch class so that every act records how many rows it was given."""

    @staticmethod
    def of(batch: BatchController, log: list[int]) -> BatchController:
        base = type(batch)

        class Counted(base):  # type: ignore[valid-type, misc]
            def act(self, observations):
                log.append(len(observations))
                return super().act(observations)

        return Counted(batch.singles)


def test_the_hook_sees_run_episodes_partial_traces_and_stops_copies_there():
    spec = get_task("dr106-step").replace(horizon=2.0)
    sets = parameter_sets("fpid", "dr106-step", 6, seed=5)
    seeds = [0, 1, 2, 0, 1, 2]
    singles = [single_with_checkpoints("fpid", spec, v, s, 4) for v, s in zip(sets, seeds)]
    seen: dict[int, dict[int, EpisodeTrace]] = {}
    stop_at = {1: [1, 4], 2: [2]}  # checkpoint k -> copies to stop there

    def hook(partial, k):
        seen[k] = partial
        for trace in partial.values():
            assert not trace.state.flags.writeable  # views of the batch's logs, read-only
        return stop_at.get(k)

    rows: list[int] = []
    batch = Counting.of(make_batch("fpid", spec, sets), rows)
    traces = run_batch(batch, seeds, checkpoints=4, on_checkpoint=hook)
    every = spec.horizon_steps // 4
    stopped = {1: 1, 4: 1, 2: 2}  # copy -> the checkpoint it stopped at
    for i, (trace, (single, partials)) in enumerate(zip(traces, singles)):
        running = [k for k in sorted(partials) if k <= stopped.get(i, len(partials))]
        assert sorted(k for k in seen if i in seen[k]) == running, i
        for k in running:
            assert_same(seen[k][i], partials[k], f"copy {i} at checkpoint {k}")
        if i in stopped:
            assert_same(trace, partials[stopped[i]], f"stopped copy {i}")
            assert len(trace.time) == stopped[i] * every + 1
        else:
            assert_same(trace, single, f"copy {i}")
    # a copy is acted on for the steps of its trace only: stopped copies are not stepped
    assert rows == acted_rows(traces)
    assert rows[: 2 * every + 1] == [6] * every + [4] * every + [3]


@pytest.mark.parametrize(("name", "task"), CASES)
def test_dropping_ended_copies_leaves_the_others_unchanged(name, task):
    """Every batch class's take(): two copies stopped early, the others to the bit their
    single episodes (and the stopped ones their partial traces)."""
    spec = get_task(task).replace(horizon=1.0)
    sets = parameter_sets(name, task, 5, seed=1)
    seeds = [0, 1, 2, 3, 4]
    every = spec.horizon_steps // 5
    stops = {1: [3], 2: [0]}
    traces = run_batch(
        make_batch(name, spec, sets), seeds, checkpoints=5, on_checkpoint=lambda p, k: stops.get(k)
    )
    for i, (values, seed, trace) in enumerate(zip(sets, seeds, traces)):
        single, partials = single_with_checkpoints(name, spec, values, seed, 5)
        k = {3: 1, 0: 2}.get(i)
        if k is not None and k in partials:
            assert_same(trace, partials[k], f"copy {i} stopped at checkpoint {k}")
            assert len(trace.reward) == k * every
        elif k is None:
            assert_same(trace, single, f"copy {i}")


def all_arrays(value, path=""):
    """(path, array) of every array in ``value``: an array, or inside tuples, lists and dicts."""
    if isinstance(value, np.ndarray):
        yield path, value
    elif isinstance(value, (tuple, list)):
        for k, member in enumerate(value):
            yield from all_arrays(member, f"{path}[{k}]")
    elif isinstance(value, dict):
        for key, member in value.items():
            yield from all_arrays(member, f"{path}[{key!r}]")


@pytest.mark.parametrize(("name", "task"), CASES)
def test_take_keeps_every_per_copy_attribute(name, task):
    n, keep = 11, np.array([0, 3, 4, 9])
    spec = get_task(task)
    batch = make_batch(name, spec, parameter_sets(name, task, n, seed=2))
    rng = np.random.default_rng(3)
    low, high = spec.plant_model.n_state, 4 * spec.n_dof
    observations = []
    for _ in range(4):
        obs = np.zeros((n, high), dtype=np.float32)
        obs[:, :low] = np.asarray(spec.initial_state) + rng.normal(0.0, 0.3, (n, low))
        obs[:, low:] = np.tile(np.concatenate(spec.reference.at(0.0)), (n, 1))
        observations.append(obs)
    batch.reset(list(range(n)))
    for obs in observations[:2]:
        batch.act(obs)
    taken = batch.take(keep)
    assert taken.n == len(keep) and batch.n == n
    for attribute, value in vars(taken).items():
        for path, array in all_arrays(value, attribute):
            assert not (array.ndim and array.shape[0] == n), f"{path} still has {n} rows: not in per_copy?"
    for obs in observations[2:]:  # both go on: the taken copies as they would in the whole batch
        np.testing.assert_array_equal(taken.act(obs[keep]), batch.act(obs)[keep])


def test_take_of_a_loop_batch_keeps_its_singles_and_a_batch_without_per_copy_cannot():
    batch = make_batch("fpd", "hpend-step", [{}, {"Tmax": 10.0}, {}], loop=True)
    taken = batch.take([0, 2])
    assert taken.singles == [batch.singles[0], batch.singles[2]] and taken.n == 2

    class Unnamed(BatchController):
        def act(self, observations):
            return np.zeros((self.n, 1))

    with pytest.raises(NotImplementedError, match="per_copy"):
        Unnamed(batch.singles).take([0])


class PushSome(NaturalControlBatch):
    """The natural PD, except the copies marked in ``push``: full torque, until they diverge."""

    per_copy = (*NaturalControlBatch.per_copy, "push")

    def act(self, observations):
        return np.where(self.push[:, None], 1e9, super().act(observations))


def test_a_group_stops_where_one_of_its_copies_diverges():
    spec = configure(get_task("vpend-step"), termination_error=None).replace(horizon=4.0)
    singles = make_batch("pd", spec, parameter_sets("pd", "vpend-step", 6, seed=4)).singles
    push = np.array([False, True, False, False, False, False])
    params = [None, {"J": 0.1}, None, None, None, None]  # copy 1 diverges at about 1 s
    free = PushSome(singles)
    free.push = push
    alone = run_batch(free, [0] * 6, plant_params=params)
    assert alone[1].diverged and not any(t.diverged for i, t in enumerate(alone) if i != 1)
    at = len(alone[1].reward)
    rows: list[int] = []
    grouped = Counting.of(PushSome(singles), rows)
    grouped.push = push
    traces = run_batch(grouped, [0] * 6, plant_params=params, groups=["a", "a", "a", 7, 7, 7])
    for i in (1, 3, 4, 5):
        assert_same(traces[i], alone[i], f"copy {i}")
    for i in (0, 2):  # stopped at the step copy 1 diverged: the prefix of their episodes
        assert len(traces[i].reward) == at and not (traces[i].diverged or traces[i].success)
        for field in FIELDS:
            whole = getattr(alone[i], field)
            np.testing.assert_array_equal(getattr(traces[i], field), whole[: len(getattr(traces[i], field))])
    assert rows == acted_rows(traces) == [6] * at + [3] * (spec.horizon_steps - at)


def assert_same_end(end: EpisodeEnd, trace: EpisodeTrace, what: str) -> None:
    want = EpisodeEnd.of(trace)
    assert (end.steps, end.success, end.diverged, end.left_region) == (
        want.steps,
        want.success,
        want.diverged,
        want.left_region,
    ), what
    assert end.state.tobytes() == want.state.tobytes(), what  # to the bit, NaN included


def test_run_batch_ends_is_how_each_trace_ends():
    """The whole suite (the pymunk copies on their own simulator) with a diverging copy, and a
    group that stops where one of its copies diverges: each end is its trace's, to the bit."""
    spec = get_task("vpend-step").replace(horizon=2.5)
    entries = [*suite(spec), None]
    seeds = [2 * i + 1 for i in range(len(entries))]
    assert any(p is not None and p.engine for p in entries)
    batch = make_batch("pd", spec, len(entries))
    traces = run_batch(batch, seeds, spec, perturbations=entries)
    ends = run_batch_ends(batch, seeds, spec, perturbations=entries)
    assert len(ends) == len(entries)
    for entry, end, trace in zip(entries, ends, traces):
        assert_same_end(end, trace, "nominal" if entry is None else entry.name)

    spec = configure(get_task("vpend-step"), termination_error=None).replace(horizon=4.0)
    pushed = PushSome(make_batch("pd", spec, parameter_sets("pd", "vpend-step", 6, seed=4)).singles)
    pushed.push = np.array([False, True, False, False, False, False])
    params = [None, {"J": 0.1}, None, None, None, None]  # copy 1 diverges at about 1 s
    labels = ["a", "a", "a", 7, 7, 7]
    traces = run_batch(pushed, [0] * 6, plant_params=params, groups=labels)
    ends = run_batch_ends(pushed, [0] * 6, plant_params=params, groups=labels)
    assert ends[1].diverged and ends[0].steps == ends[1].steps < ends[3].steps == spec.horizon_steps
    for i, (end, trace) in enumerate(zip(ends, traces)):
        assert_same_end(end, trace, f"copy {i}")


def test_run_batch_traced_is_run_batch_for_its_first_copies_and_run_batch_ends_for_the_rest():
    """The suite twice over (its pymunk copies on their own simulator among the traced and the
    untraced ones), with a copy that leaves its region midway in each part: the first copies'
    traces are run_batch's, the others' ends run_batch_ends', to the bit."""
    spec = get_task("vpend-step").replace(horizon=2.5)
    entries = [*suite(spec), None] * 2
    traced = len(entries) // 2 + 3  # a few of the second suite's copies traced too
    seeds = [2 * i + 1 for i in range(len(entries))]
    light = (len(entries) // 2 - 1, len(entries) - 1)  # unperturbed copies, one in each part
    params = [{"J": 1e-3} if i in light else None for i in range(len(entries))]
    batch = make_batch("pd", spec, len(entries))
    full = run_batch(batch, seeds, spec, params, perturbations=entries)
    assert all(full[i].left_region and len(full[i].time) < 200 for i in light)
    assert any(p is not None and p.engine for p in entries[:traced])
    assert any(p is not None and p.engine for p in entries[traced:])
    traces, ends = run_batch_traced(batch, seeds, spec, params, perturbations=entries, traced=traced)
    assert len(traces) == traced and len(ends) == len(entries) - traced
    for i, (got, want) in enumerate(zip(traces, full)):
        for field in ("time", "state", "reference", "torque", "reward"):
            assert getattr(got, field).tobytes() == getattr(want, field).tobytes(), (i, field)
        assert (got.success, got.diverged, got.left_region) == (want.success, want.diverged, want.left_region)
    for i, (end, trace) in enumerate(zip(ends, full[traced:])):
        assert_same_end(end, trace, f"copy {traced + i}")
    none_traced = run_batch_traced(batch, seeds, spec, params, perturbations=entries, traced=0)
    assert none_traced[0] == [] and len(none_traced[1]) == len(entries)
    for i, (end, trace) in enumerate(zip(none_traced[1], full)):
        assert_same_end(end, trace, f"untraced copy {i}")
    with pytest.raises(ValueError, match="traced"):
        run_batch_traced(batch, seeds, spec, traced=len(entries) + 1)


def test_the_suite_with_copies_stopped_midway_is_still_its_single_episodes():
    """Every perturbation layer's take(): the suite twice over (one simulator: no engine
    category), one of each entry's two copies stopped at the first checkpoint, so that every
    layer goes on with some of its rows; those go on to the bit their single episodes."""
    spec = get_task("vpend-step").replace(horizon=2.5)
    once = [p for p in suite(spec) if not p.engine]
    entries = once + once
    seeds = [3 * i + 1 for i in range(len(entries))]
    stop = [i for i in range(len(entries)) if (i % 2 == 0) == (i < len(once))]
    traces = run_batch(
        make_batch("pd", spec, len(entries)),
        seeds,
        spec,
        perturbations=entries,
        checkpoints=2,
        on_checkpoint=lambda partial, k: stop if k == 1 else None,
    )
    for i, (perturbation, seed, trace) in enumerate(zip(entries, seeds, traces)):
        single, partials = single_with_checkpoints("pd", spec, {}, seed, 2, perturbation.make_env(spec))
        if i in stop and 1 in partials:
            assert_same(trace, partials[1], perturbation.name)
        elif i not in stop:
            assert_same(trace, single, perturbation.name)


def test_equal_seeds_and_settings_share_their_draws_and_give_the_single_episodes():
    spec = get_task("hpend-step").replace(horizon=1.0)
    chains = [
        (("ObservationNoise", {"std": 0.02}), ("InputDelay", {"steps": 2})),
        (("ObservationNoise", {"std": 0.02}), ("InputDelay", {"steps": 2})),
        (("TorqueNoise", {"std": 0.1}), ("InitialSpread", {"spread": 0.2})),
        (("TorqueNoise", {"std": 0.1}), ("InitialSpread", {"spread": 0.2})),
        (("DisturbancePulses", {"magnitude": 0.3, "duration": 0.1, "period": 0.5}),),
        (("DisturbancePulses", {"magnitude": 0.3, "duration": 0.1, "period": 0.5}),),
    ]
    seeds = [5, 5, 6, 6, 7, 8]
    batch = from_chains(spec, chains)
    traces = run_batch(make_batch("pd", spec, len(chains)), seeds, spec, perturbations=batch)
    for chain, seed, trace in zip(chains, seeds, traces):
        env = FuzzyGymEnv(spec)
        for wrapper, kwargs in chain:
            env = WRAPPERS[wrapper](env, **kwargs)
        assert_same(trace, controllers.run_episode(controllers.make("pd", spec), env, seed=seed), repr(chain))
    (noise,) = [layer for layer in batch.layers if layer.wrapper == "ObservationNoise"]
    assert noise._noise.shape[1] == 1  # one seed among its rows: one stream drawn
    # settings are shared only when equal bit for bit (an array's repr would round them)
    close = BatchObservationNoise(
        spec, [{"std": np.array([0.1234567891, 0.0])}, {"std": np.array([0.1234567892, 0.0])}]
    )
    assert close.std[0, 0] != close.std[1, 0]


def test_make_batch_builds_each_distinct_parameter_set_once():
    sets = [{}, {"Tmax": 10.0}, None, {"Tmax": 10.0}, {}, {"Tmax": 10}]
    batch = make_batch("fpd", "hpend-step", sets)
    ids = [id(single) for single in batch.singles]
    assert ids[0] == ids[2] == ids[4] and ids[1] == ids[3] and len(set(ids)) == 3  # 10 and 10.0 apart
    signed = make_batch("fpid", "vpend-step", [{"Ki": 0.0}, {"Ki": -0.0}, {"Ki": 0.0}]).singles
    assert signed[0] is signed[2] and signed[0] is not signed[1]  # 0.0 and -0.0 apart
    assert batch.stacked("tmax")[:, 0].tolist() == [15.0, 10.0, 15.0, 10.0, 15.0, 10.0]
    loop = make_batch("fpd", "hpend-step", sets, loop=True)
    assert isinstance(loop, LoopBatch) and len({id(single) for single in loop.singles}) == len(sets)
    with pytest.raises(ValueError, match="outside its range"):
        make_batch("fpd", "hpend-step", [{}, {"Tmax": 1e6}, {"Tmax": 1e6}])


def test_the_hook_and_groups_refuse_what_they_cannot_use():
    spec = get_task("hpend-step").replace(horizon=0.5)
    batch = make_batch("pd", spec, 2)
    with pytest.raises(ValueError, match="the batch has copies 0 to 1"):
        run_batch(batch, checkpoints=2, on_checkpoint=lambda partial, k: [2])
    with pytest.raises(ValueError, match="give copy indices"):
        run_batch(batch, checkpoints=2, on_checkpoint=lambda partial, k: [0.5])
    with pytest.raises(ValueError, match="must be a function"):
        run_batch(batch, checkpoints=2, on_checkpoint=3)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="checkpoints = -1"):
        run_batch(batch, checkpoints=-1)
    with pytest.raises(ValueError, match="3 group labels for a batch of 2"):
        run_batch(batch, groups=[0, 0, 1])
    calls = []
    run_batch(batch, on_checkpoint=lambda partial, k: calls.append(k))  # checkpoints=0: none
    assert calls == []
    # indices of copies that already ended are ignored: stop copy 0 twice
    traces = run_batch(batch, checkpoints=5, on_checkpoint=lambda partial, k: [0])
    assert len(traces[0].reward) == spec.horizon_steps // 5 and len(traces[1].reward) == spec.horizon_steps
