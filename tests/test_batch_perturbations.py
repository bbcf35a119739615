"""The robustness suite on a batch: copy ``i`` of ``run_batch(..., perturbations=...)`` is, to
the last bit, ``run_episode`` in ``suite[i].make_env(task)`` with seed ``seeds[i]`` (every
category and level of the suite, model mismatch and the pymunk engine included), and copies of
one batch may mix categories, chains of wrappers and unperturbed copies."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.controllers.batch import make_batch
from fuzzygym.controllers.rollout import run_batch
from fuzzygym.envs import perturbations as single_wrappers
from fuzzygym.envs.batch_perturbations import (
    BatchInputDelay,
    BatchPerturbations,
    BatchTorqueNoise,
    batch_from_suite,
    from_chains,
)
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation.robustness import CATEGORIES, WRAPPERS, suite

HORIZON = 2.5  # s: a disturbance period (2 s) and its pulse, whatever the drawn phase


def assert_same(batched: EpisodeTrace, single: EpisodeTrace, what: str) -> None:
    for field in ("time", "state", "reference", "torque", "reward"):
        np.testing.assert_array_equal(
            getattr(batched, field), getattr(single, field), err_msg=f"{what}: {field}"
        )
    assert (batched.success, batched.diverged, batched.left_region) == (
        single.success,
        single.diverged,
        single.left_region,
    ), what


@pytest.mark.parametrize(
    ("name", "task"), [("pd", "hpend-step"), ("pd", "vpend-step"), ("lqr", "pendubot-balance")]
)
def test_the_whole_suite_on_one_batch_is_its_single_episodes_copy_for_copy(name, task):
    spec = get_task(task).replace(horizon=HORIZON)
    entries = suite(spec)
    assert {p.category for p in entries} == set(CATEGORIES)  # every category, every level
    seeds = [3 * i + 1 for i in range(len(entries))]
    traces = run_batch(make_batch(name, spec, len(entries)), seeds, spec, perturbations=entries)
    for perturbation, seed, trace in zip(entries, seeds, traces):
        single = controllers.run_episode(controllers.make(name, spec), perturbation.make_env(spec), seed=seed)
        assert_same(trace, single, perturbation.name)
        nominal = controllers.run_episode(controllers.make(name, spec), FuzzyGymEnv(spec), seed=seed)
        assert not np.array_equal(trace.state, nominal.state), f"{perturbation.name} changed nothing"


def _wrapped(spec, chain, params=None):
    env: gym.Env = FuzzyGymEnv(spec, params=params or {})
    for wrapper, kwargs in chain:
        env = WRAPPERS[wrapper](env, **kwargs)
    return env


def test_one_batch_mixes_categories_chains_and_unperturbed_copies():
    spec = get_task("vpend-step").replace(horizon=HORIZON)
    entries = {p.name: p for p in suite(spec)}
    mixed = [
        None,
        entries["noise/std=0.05"],
        entries["delay/3T"],
        None,
        entries["disturbance/0.5x0.1s/2s"],
        entries["engine/pymunk+friction"],
        entries["initial_state/±0.2"],
        entries["mismatch/inertia=oscillate"],
        entries["encoder/1250cpr/3"],
    ]
    seeds = list(range(len(mixed)))
    traces = run_batch(make_batch("pd", spec, len(mixed)), seeds, spec, perturbations=mixed)
    for entry, seed, trace in zip(mixed, seeds, traces):
        env = FuzzyGymEnv(spec) if entry is None else entry.make_env(spec)
        single = controllers.run_episode(controllers.make("pd", spec), env, seed=seed)
        assert_same(trace, single, "unperturbed" if entry is None else entry.name)

    # chains of several wrappers per copy, in different orders, and a long encoder window
    # (12 differences: averaged copy by copy, as numpy sums a single copy's history)
    chains = [
        (),
        (("InputDelay", {"steps": 2}), ("TorqueNoise", {"std": 0.1}), ("ObservationNoise", {"std": 0.01})),
        (("TorqueNoise", {"std": 0.2}), ("InputDelay", {"steps": 1})),
        (
            ("FirstOrderActuator", {"k": 0.3}),
            ("DisturbancePulses", {"magnitude": -0.4, "duration": 0.05, "period": 0.3}),
            ("EncoderQuantization", {"counts_per_rev": 500, "velocity_window": 12}),
            ("InitialSpread", {"spread": 0.1}),
        ),
        (
            ("EncoderQuantization", {"counts_per_rev": 2000, "velocity_window": 2}),
            ("InitialSpread", {"spread": 0.3}),
        ),
        (("InitialSpread", {"spread": 0.3}), ("ObservationNoise", {"std": [0.02, 0.0]})),
    ]
    plant = [None, None, {"J": 1.3}, None, {"inertia_schedule": "switch"}, None]
    batch = from_chains(spec, chains, params=plant)
    seeds = [11, 12, 13, 14, 15, 16]
    traces = run_batch(make_batch("pd", spec, len(chains)), seeds, spec, perturbations=batch)
    for chain, params, seed, trace in zip(chains, plant, seeds, traces):
        single = controllers.run_episode(
            controllers.make("pd", spec), _wrapped(spec, chain, params), seed=seed
        )
        assert_same(trace, single, repr(chain))


def test_explicit_starts_win_over_the_spread_and_plant_parameters_come_from_one_place():
    spec = get_task("hpend-step").replace(horizon=0.3)
    spread = suite(spec, categories=["initial_state"])
    starts = np.array([spec.initial_state] * 2) + np.array([[0.01, 0.0], [-0.02, 0.1]])
    traces = run_batch(make_batch("pd", spec, 2), [0, 1], spec, initial_states=starts, perturbations=spread)
    for perturbation, start, seed, trace in zip(spread, starts, [0, 1], traces):
        single = controllers.run_episode(
            controllers.make("pd", spec), perturbation.make_env(spec), seed=seed, options={"state": start}
        )
        assert_same(trace, single, perturbation.name)
    heavy = suite(spec, categories=["mismatch"])[:1]
    with pytest.raises(ValueError, match="both from plant_params"):
        run_batch(make_batch("pd", spec, 1), [0], spec, plant_params=[{"J": 9.0}], perturbations=heavy)
    with pytest.raises(ValueError, match="perturbations for 1 copies on a batch of 2"):
        run_batch(make_batch("pd", spec, 2), [0, 0], spec, perturbations=heavy)


def test_the_batched_layers_refuse_what_the_single_wrappers_refuse():
    spec = get_task("hpend-step")
    env = FuzzyGymEnv(spec)
    for layer, wrapper, kwargs in [
        (BatchInputDelay, single_wrappers.InputDelay, {"steps": -1}),
        (BatchTorqueNoise, single_wrappers.TorqueNoise, {"std": float("nan")}),
    ]:
        with pytest.raises(ValueError) as expected:
            wrapper(env, **kwargs)
        with pytest.raises(ValueError, match=str(expected.value).replace("(", r"\(").replace(")", r"\)")):
            layer(spec, [None, kwargs])
    for chain in (
        (("DisturbancePulses", {"magnitude": 0.2, "duration": 0.1, "period": 0.1}),),
        (("FirstOrderActuator", {"k": 0.0}),),
        (("EncoderQuantization", {"counts_per_rev": 0}),),
        (("ObservationNoise", {"std": -1.0}),),
        (("InitialSpread", {"spread": [0.1, 0.2, 0.3]}),),
    ):
        with pytest.raises(ValueError):
            _wrapped(spec, chain)
        with pytest.raises(ValueError):
            from_chains(spec, [chain])
    with pytest.raises(ValueError, match="unknown setting"):
        BatchInputDelay(spec, [{"steps": 1, "stesp": 2}])
    with pytest.raises(ValueError, match="unknown wrapper"):
        from_chains(spec, [(("Wobble", {}),)])
    with pytest.raises(ValueError, match="built for hpend-step"):
        run_batch(
            make_batch("lqr", "pendubot-balance", 1),
            perturbations=BatchPerturbations(1, [BatchInputDelay(spec, [{"steps": 1}])]),
        )
    assert batch_from_suite([None, None], spec).layers == []
