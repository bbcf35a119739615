"""Episodes of a whole batch at once: a :class:`~fuzzygym.controllers.batch.BatchController`
closing the loop around the natively batched simulator (:class:`~fuzzygym.envs.core.TaskSimulator`),
one compiled call stepping every copy per control period.

:func:`run_batch` gives, per copy, the :class:`~fuzzygym.controllers.adapter.EpisodeTrace` that
:func:`~fuzzygym.controllers.adapter.run_episode` gives for that copy's controller in a fresh
environment with the same seed — to the last bit (test) — so metrics, tuners and the
leaderboard read batched episodes as they read single ones. Each copy may carry its own plant
parameters and its own initial state; a copy whose episode has ended (horizon, region,
divergence) stops being stepped while the others go on.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from gymnasium.utils import seeding

from fuzzygym.controllers.adapter import EpisodeTrace, torque_to_action
from fuzzygym.controllers.batch import BatchController
from fuzzygym.envs.core import TaskSimulator
from fuzzygym.envs.tasks import TaskSpec


def run_batch(
    controller: BatchController,
    seeds: Sequence[int] | None = None,
    task: TaskSpec | None = None,
    plant_params: Sequence[Mapping[str, Any] | None] | None = None,
    initial_states: np.ndarray | None = None,
) -> list[EpisodeTrace]:
    """One episode per copy of ``controller``; returns their traces in copy order.

    Args:
        seeds: per copy, the seed of its reset (default ``0, 0, ...``: every copy the episode
            ``run_episode(..., seed=0)`` runs); it draws the start and seeds the controller.
        task: the task to simulate (default the controller's; e.g. the same task with a longer
            horizon).
        plant_params: per copy, plant-parameter overrides (``None``: nominal).
        initial_states: ``(N, n_state)`` starts instead of the seeded draws.
    """
    task = task or controller.task
    n = controller.n
    seeds = [0] * n if seeds is None else [int(seed) for seed in seeds]
    if len(seeds) != n:
        raise ValueError(f"{len(seeds)} seeds for a batch of {n} copies")
    sim = TaskSimulator(task, n)
    if plant_params is not None:
        if len(plant_params) != n:
            raise ValueError(f"{len(plant_params)} plant parameter sets for a batch of {n} copies")
        sim.params[:] = [task.plant_params(overrides).to_array() for overrides in plant_params]
    if initial_states is None:
        starts = np.array([sim.sample_initial_state(seeding.np_random(seed)[0]) for seed in seeds])
    else:
        starts = np.array([sim.check_state(state) for state in initial_states])
        if starts.shape[0] != n:
            raise ValueError(f"{starts.shape[0]} initial states for a batch of {n} copies")
    controller.reset(seeds)
    sim.set_state(np.arange(n), starts)
    d, limit = task.n_dof, np.asarray(task.torque_limit, dtype=np.float64)
    active = np.ones(n, dtype=np.bool_)
    lengths = np.zeros(n, dtype=np.int64)
    times, states, refs = [sim.time.copy()], [sim.state.copy()], [sim.obs[:, 2 * d : 3 * d].copy()]
    torques, rewards = [], []
    actions = np.zeros((n, task.plant_model.n_actuated), dtype=np.float32)
    while active.any():
        obs = sim.obs.copy()  # float32, as each single environment returns it
        torque = controller.act(obs)
        actions[active] = torque_to_action(torque[active], limit)
        sim.step(actions, active)
        lengths[active] += 1
        times.append(sim.time.copy())
        states.append(sim.state.copy())
        refs.append(sim.obs[:, 2 * d : 3 * d].copy())
        torques.append(sim.torque.copy())
        rewards.append(sim.reward.copy())
        active &= ~(sim.diverged | sim.left_region | sim.truncated)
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
