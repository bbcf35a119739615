"""Episodes of a whole batch at once: a :class:`~fuzzygym.controllers.batch.BatchController`
closing the loop around the natively batched simulator (:class:`~fuzzygym.envs.core.TaskSimulator`),
one compiled call stepping every copy per control period.

:func:`run_batch` gives, per copy, the :class:`~fuzzygym.controllers.adapter.EpisodeTrace` that
:func:`~fuzzygym.controllers.adapter.run_episode` gives for that copy's controller in a fresh
environment with the same seed — to the last bit (test) — so metrics, tuners and the
leaderboard read batched episodes as they read single ones. Each copy may carry its own plant
parameters and its own initial state; a copy whose episode has ended (horizon, region,
divergence) stops being stepped while the others go on.

With ``perturbations`` each copy runs in its own perturbed world of the robustness suite
(:mod:`fuzzygym.envs.batch_perturbations`: the batched wrappers, plant mismatch, engines), and
its trace is the one ``run_episode`` gives in ``perturbation.make_env(task)`` with its seed.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from gymnasium.utils import seeding

from fuzzygym.controllers.adapter import EpisodeTrace, torque_to_action
from fuzzygym.controllers.batch import BatchController
from fuzzygym.envs.batch_perturbations import BatchPerturbations, SuiteEntry, batch_from_suite
from fuzzygym.envs.core import TaskSimulator
from fuzzygym.envs.tasks import TaskSpec, configure


def run_batch(
    controller: BatchController,
    seeds: Sequence[int] | None = None,
    task: TaskSpec | None = None,
    plant_params: Sequence[Mapping[str, Any] | None] | None = None,
    initial_states: np.ndarray | None = None,
    *,
    perturbations: BatchPerturbations | Sequence[SuiteEntry | None] | None = None,
) -> list[EpisodeTrace]:
    """One episode per copy of ``controller``; returns their traces in copy order.

    Args:
        seeds: per copy, the seed of its reset (default ``0, 0, ...``: every copy the episode
            ``run_episode(..., seed=0)`` runs); it draws the start, seeds the controller and
            seeds the copy's perturbations as the single wrappers seed theirs.
        task: the task to simulate (default the controller's; e.g. the same task with a longer
            horizon).
        plant_params: per copy, plant-parameter overrides (``None``: nominal).
        initial_states: ``(N, n_state)`` starts instead of the seeded draws (they win over an
            initial-spread perturbation, as ``options["state"]`` does over the wrapper).
        perturbations: per copy, the perturbed world it runs in: a
            :class:`~fuzzygym.envs.batch_perturbations.BatchPerturbations`, or one entry per
            copy of a robustness suite (``fuzzygym.leaderboard.robustness.Perturbation``, or
            ``None`` for an unperturbed copy), turned into one by
            :func:`~fuzzygym.envs.batch_perturbations.batch_from_suite`. Copy ``i``'s trace is
            then ``run_episode`` in ``suite[i].make_env(task)`` with seed ``seeds[i]``. A copy
            may take its plant parameters from ``plant_params`` or from its perturbation, not
            both. Copies on another engine than ``task``'s (the ``engine`` category: pymunk)
            need a simulator of their own: the batch is then run once per engine group, each
            group a batch of its copies' controllers (``type(controller)(singles)``), and the
            traces are put back in copy order.
    """
    task = task or controller.task
    n = controller.n
    seeds = [0] * n if seeds is None else [int(seed) for seed in seeds]
    if len(seeds) != n:
        raise ValueError(f"{len(seeds)} seeds for a batch of {n} copies")
    if plant_params is not None and len(plant_params) != n:
        raise ValueError(f"{len(plant_params)} plant parameter sets for a batch of {n} copies")
    starts = None if initial_states is None else np.asarray(initial_states)
    if starts is not None and starts.shape[0] != n:
        raise ValueError(f"{starts.shape[0]} initial states for a batch of {n} copies")
    if perturbations is None:
        return _run(controller, seeds, task, plant_params, starts, None)
    if not isinstance(perturbations, BatchPerturbations):
        perturbations = batch_from_suite(list(perturbations), task)
    if perturbations.n != n:
        raise ValueError(f"perturbations for {perturbations.n} copies on a batch of {n} copies")
    perturbations.check_task(task)
    params: list[Mapping[str, Any] | None] = list(plant_params) if plant_params is not None else [None] * n
    for i, mismatch in enumerate(perturbations.params):
        if mismatch:
            if params[i]:
                raise ValueError(
                    f"copy {i} has plant parameters both from plant_params ({dict(params[i] or {})!r})"
                    f" and from its perturbation ({mismatch!r}); give them in one place"
                )
            params[i] = mismatch
    groups = perturbations.engine_groups()
    if len(groups) == 1 and not groups[0][0]:
        return _run(controller, seeds, task, params, starts, perturbations)
    traces: list[EpisodeTrace | None] = [None] * n
    for engine, copies in groups:
        group = controller if len(copies) == n else type(controller)([controller.singles[i] for i in copies])
        group_traces = _run(
            group,
            [seeds[i] for i in copies],
            configure(task, **engine) if engine else task,
            [params[i] for i in copies],
            None if starts is None else starts[copies],
            perturbations.subset(copies),
        )
        for i, trace in zip(copies, group_traces):
            traces[int(i)] = trace
    return [trace for trace in traces if trace is not None]


def _run(
    controller: BatchController,
    seeds: list[int],
    task: TaskSpec,
    plant_params: Sequence[Mapping[str, Any] | None] | None,
    initial_states: np.ndarray | None,
    perturbations: BatchPerturbations | None,
) -> list[EpisodeTrace]:
    """The batch on one simulator of ``task`` (every copy on its engine); the arguments are
    :func:`run_batch`'s, checked there."""
    n = controller.n
    sim = TaskSimulator(task, n)
    if plant_params is not None:
        sim.params[:] = [task.plant_params(overrides).to_array() for overrides in plant_params]
    if perturbations is not None:
        perturbations.reset(seeds, task.horizon_steps)
    if initial_states is None:
        starts = np.array([sim.sample_initial_state(seeding.np_random(seed)[0]) for seed in seeds])
        if perturbations is not None:
            starts = perturbations.start(starts)
            for i in perturbations.spread_rows:
                starts[i] = sim.check_state(starts[i])  # as the environment checks options["state"]
    else:
        starts = np.array([sim.check_state(state) for state in initial_states])
    controller.reset(seeds)
    sim.set_state(np.arange(n), starts)
    d, limit = task.n_dof, np.asarray(task.torque_limit, dtype=np.float64)
    active = np.ones(n, dtype=np.bool_)
    lengths = np.zeros(n, dtype=np.int64)
    times, states, refs = [sim.time.copy()], [sim.state.copy()], [sim.obs[:, 2 * d : 3 * d].copy()]
    torques, rewards = [], []
    # float64: the float32 actions exactly, and what an action-side perturbation passes inward
    commanded = np.zeros((n, task.plant_model.n_actuated))
    actions = np.zeros((n, task.plant_model.n_actuated))
    step = 0
    obs = sim.obs.copy() if perturbations is None else perturbations.observe(sim.obs, sim.state, step)
    while active.any():
        torque = controller.act(obs)
        commanded[active] = torque_to_action(torque[active], limit)
        if perturbations is None:
            actions[active] = commanded[active]
        else:
            actions[active] = perturbations.act(commanded, step)[active]
        sim.step(actions, active)
        step += 1
        lengths[active] += 1
        times.append(sim.time.copy())
        states.append(sim.state.copy())
        refs.append(sim.obs[:, 2 * d : 3 * d].copy())
        torques.append(sim.torque.copy())
        rewards.append(sim.reward.copy())
        active &= ~(sim.diverged | sim.left_region | sim.truncated)
        obs = sim.obs.copy()  # float32, as each single environment returns it
        if perturbations is not None and active.any():
            # the copies that go on see their perturbed observations; those that ended keep the
            # simulator's (finite, clipped) ones, which no trace reads
            obs[active] = perturbations.observe(sim.obs, sim.state, step)[active]
    time, state, ref = np.array(times), np.array(states), np.array(refs, dtype=np.float64)
    torque_log, reward_log = np.array(torques), np.array(rewards)
    return [
        EpisodeTrace(
            time=time[: lengths[i] + 1, i],
            state=state[: lengths[i] + 1, i],
            reference=ref[: lengths[i] + 1, i],
            torque=torque_log[: lengths[i], i],
            reward=reward_log[: lengths[i], i],
            success=bool(sim.success[i]),
            diverged=bool(sim.diverged[i]),
            left_region=bool(sim.left_region[i]),
        )
        for i in range(n)
    ]
