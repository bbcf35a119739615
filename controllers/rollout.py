"""Episodes of a whole batch at once: a :class:`~fuzzygym.controllers.batch.BatchController`
closing the loop around the natively batched simulator (:class:`~fuzzygym.envs.core.TaskSimulator`),
one compiled call stepping every copy per control period.

:func:`run_batch` gives, per copy, the :class:`~fuzzygym.controllers.adapter.EpisodeTrace` that
:func:`~fuzzygym.controllers.adapter.run_episode` gives for that copy's controller in a fresh
environment with the same seed — to the last bit (test) — so metrics, tuners and the
leaderboard read batched episodes as they read single ones. Each copy may carry its own plant
parameters and its own initial state; a copy whose episode has ended (horizon, region,
divergence, or stopped by the caller) costs nothing from then on: the controller and the
perturbations go on with the copies still running only (:meth:`BatchController.take`), and the
simulator steps those rows only.

With ``perturbations`` each copy runs in its own perturbed world of the robustness suite
(:mod:`fuzzygym.envs.batch_perturbations`: the batched wrappers, plant mismatch, engines), and
its trace is the one ``run_episode`` gives in ``perturbation.make_env(task)`` with its seed.

:func:`run_batch_ends` runs the same batch keeping only how each episode ended
(:class:`EpisodeEnd`: its length, final state and flags), for an evaluation that reads nothing
else: no per-step logs, so its memory does not grow with the horizon. :func:`run_batch_traced`
keeps the traces of the batch's first copies and the ends of the others: two evaluations, one
that reads traces and one that reads ends, in one rollout.

Set-up is per distinct thing, not per copy: copies with equal plant-parameter overrides share
one checked parameter record, copies with equal seeds one drawn start (and, in the seeded
perturbations, one drawn stream), and :func:`~fuzzygym.controllers.batch.make_batch` builds one
single controller per distinct parameter set.
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Collection, Hashable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from gymnasium.utils import seeding
from numba import njit

from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.controllers.batch import BatchController, parameter_key
from fuzzygym.envs import checks
from fuzzygym.envs.batch_perturbations import BatchPerturbations, SuiteEntry, batch_from_suite
from fuzzygym.envs.core import TaskSimulator
from fuzzygym.envs.tasks import TaskSpec, configure

CheckpointHook = Callable[[dict[int, EpisodeTrace], int], Collection[int] | None]


def run_batch(
    controller: BatchController,
    seeds: Sequence[int] | None = None,
    task: TaskSpec | None = None,
    plant_params: Sequence[Mapping[str, Any] | None] | None = None,
    initial_states: np.ndarray | None = None,
    *,
    perturbations: BatchPerturbations | Sequence[SuiteEntry | None] | None = None,
    checkpoints: int = 0,
    on_checkpoint: CheckpointHook | None = None,
    groups: Sequence[Hashable] | None = None,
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
            copy of a robustness suite (``fuzzygym.evaluation.robustness.Perturbation``, or
            ``None`` for an unperturbed copy), turned into one by
            :func:`~fuzzygym.envs.batch_perturbations.batch_from_suite`. Copy ``i``'s trace is
            then ``run_episode`` in ``suite[i].make_env(task)`` with seed ``seeds[i]``. A copy
            may take its plant parameters from ``plant_params`` or from its perturbation, not
            both. Copies on another engine than ``task``'s (the ``engine`` category: pymunk)
            need a simulator of their own: the batch is then run once per engine group, each
            group a batch of its copies' controllers (``type(controller)(singles)``), and the
            traces are put back in copy order.
        checkpoints, on_checkpoint: the pruning hook. ``on_checkpoint(partial_traces, k)`` is
            called where :func:`~fuzzygym.controllers.adapter.run_episode` calls its hook with
            the same ``checkpoints``: after step ``s`` with ``s % every == 0``, ``every =
            max(1, horizon_steps // max(1, checkpoints))``, ``k = s // every``, for the copies
            still running after that step. ``partial_traces`` is ``{copy index: trace so far}``
            of those copies, each trace what ``run_episode`` hands its hook at that step, to the
            bit (``success``, ``diverged``, ``left_region`` all ``False``), its arrays read-only
            views of the batch's logs. The hook returns ``None`` or a collection of copy indices
            to stop: those copies end there, their returned trace that partial trace, and are
            not stepped again (the other copies go on exactly as they would have). Indices of
            copies that have already ended are ignored; an index that is not a copy raises
            ``ValueError``. ``checkpoints=0`` (the default) calls no hook.
        groups: per copy, a label (any hashable): copies with one label form a group, and when
            one of them diverges, every copy of its group still running stops at that step (its
            trace the partial trace up to it, as a stop by ``on_checkpoint``). E.g. the tuner's
            ``len(params) x len(scenarios)`` copies with the parameter set's index as label: a
            trial that fails in one scenario costs no more steps in the others.

    A stopped copy's trace ends before the horizon with ``diverged``, ``left_region`` and
    ``success`` all ``False`` (a copy that ran to the horizon has ``horizon_steps`` steps). When
    the batch runs once per engine group, the hook is called per group (each call with that
    group's copies, the groups one after the other) and a group of ``groups`` stops only within
    an engine group. The controller's and the perturbations' own state after the call is
    unspecified (they are reset before the episode).
    """
    ends = _run(
        controller,
        seeds,
        task,
        plant_params,
        initial_states,
        perturbations,
        checkpoints,
        on_checkpoint,
        groups,
        controller.n,
    )
    return [end for end in ends if isinstance(end, EpisodeTrace)]


@dataclass(frozen=True)
class EpisodeEnd:
    """How one episode ended, without its steps: ``steps`` control periods run (the trace's
    ``len(time) - 1``), ``state`` the final state ``(2 n_dof,)`` (the trace's ``state[-1]``) and
    the trace's ``success``, ``diverged`` and ``left_region``."""

    steps: int
    state: np.ndarray
    success: bool
    diverged: bool
    left_region: bool

    @classmethod
    def of(cls, trace: EpisodeTrace) -> EpisodeEnd:
        """The end of ``trace``."""
        return cls(len(trace.time) - 1, trace.state[-1], trace.success, trace.diverged, trace.left_region)


def run_batch_ends(
    controller: BatchController,
    seeds: Sequence[int] | None = None,
    task: TaskSpec | None = None,
    plant_params: Sequence[Mapping[str, Any] | None] | None = None,
    initial_states: np.ndarray | None = None,
    *,
    perturbations: BatchPerturbations | Sequence[SuiteEntry | None] | None = None,
    groups: Sequence[Hashable] | None = None,
) -> list[EpisodeEnd]:
    """:func:`run_batch` (the same arguments, less the checkpoint hook, which reads partial
    traces) keeping only each copy's :class:`EpisodeEnd`: ``EpisodeEnd.of`` of the trace
    ``run_batch`` gives, to the bit (test), without logging any step. Memory is ``O(N)``, not
    ``O(N x horizon)`` (RealAIGym's robustness_v2, 722 ten-second episodes a set, needs 250 MB a
    set of traces)."""
    ends = _run(controller, seeds, task, plant_params, initial_states, perturbations, 0, None, groups, 0)
    return [end for end in ends if isinstance(end, EpisodeEnd)]


def run_batch_traced(
    controller: BatchController,
    seeds: Sequence[int] | None = None,
    task: TaskSpec | None = None,
    plant_params: Sequence[Mapping[str, Any] | None] | None = None,
    initial_states: np.ndarray | None = None,
    *,
    traced: int,
    perturbations: BatchPerturbations | Sequence[SuiteEntry | None] | None = None,
    groups: Sequence[Hashable] | None = None,
) -> tuple[list[EpisodeTrace], list[EpisodeEnd]]:
    """``(traces, ends)``: :func:`run_batch`'s traces of copies ``0 .. traced - 1`` and
    :func:`run_batch_ends`'s ends of the others, from one rollout (the same arguments as
    :func:`run_batch_ends`); each, to the bit, what those functions give (test). For evaluations
    that read traces of a few copies and only the ends of many (the leaderboard's suite and
    RealAIGym's robustness_v2 on one task): one loop over the steps instead of two."""
    traced = checks.integer("traced", traced, 0, controller.n)
    ends = _run(controller, seeds, task, plant_params, initial_states, perturbations, 0, None, groups, traced)
    return (
        [end for end in ends[:traced] if isinstance(end, EpisodeTrace)],
        [end for end in ends[traced:] if isinstance(end, EpisodeEnd)],
    )


def _run(
    controller: BatchController,
    seeds: Sequence[int] | None,
    task: TaskSpec | None,
    plant_params: Sequence[Mapping[str, Any] | None] | None,
    initial_states: np.ndarray | None,
    perturbations: BatchPerturbations | Sequence[SuiteEntry | None] | None,
    checkpoints: int,
    on_checkpoint: CheckpointHook | None,
    groups: Sequence[Hashable] | None,
    traced: int,
) -> list[EpisodeTrace | EpisodeEnd]:
    """:func:`run_batch` (``traced`` all), :func:`run_batch_ends` (``traced`` 0) or
    :func:`run_batch_traced`: the traces of copies ``0 .. traced - 1``, the others' ends."""
    task = task or controller.task
    n = controller.n
    seeds = [0] * n if seeds is None else [int(seed) for seed in seeds]
    starts = None if initial_states is None else np.asarray(initial_states)
    _check_per_copy(n, seeds, plant_params, starts, groups)
    checkpoints = checks.integer("checkpoints", checkpoints, 0)
    if on_checkpoint is not None and not callable(on_checkpoint):
        raise ValueError(f"on_checkpoint = {on_checkpoint!r} must be a function (partial_traces, k)")
    hook = None if on_checkpoint is None or checkpoints == 0 else on_checkpoint
    every = max(1, task.horizon_steps // max(1, checkpoints))
    codes = None
    if groups is not None:
        labels: dict[Hashable, int] = {}
        codes = np.array([labels.setdefault(label, len(labels)) for label in groups], dtype=np.int64)
    loop = _Loop(n, hook, every, codes, traced)
    if perturbations is None:
        return loop.run(controller, seeds, task, plant_params, starts, None, np.arange(n))
    if not isinstance(perturbations, BatchPerturbations):
        perturbations = batch_from_suite(list(perturbations), task)
    if perturbations.n != n:
        raise ValueError(f"perturbations for {perturbations.n} copies on a batch of {n} copies")
    perturbations.check_task(task)
    params = _with_mismatches(n, plant_params, perturbations)
    engine_groups = perturbations.engine_groups()
    if len(engine_groups) == 1 and not engine_groups[0][0]:
        return loop.run(controller, seeds, task, params, starts, perturbations, np.arange(n))
    traces: list[EpisodeTrace | EpisodeEnd | None] = [None] * n
    for engine, copies in engine_groups:
        group = controller if len(copies) == n else type(controller)([controller.singles[i] for i in copies])
        group_traces = loop.run(
            group,
            [seeds[i] for i in copies],
            configure(task, **engine) if engine else task,
            [params[i] for i in copies],
            None if starts is None else starts[copies],
            perturbations.subset(copies),
            copies,
        )
        for i, trace in zip(copies, group_traces):
            traces[int(i)] = trace
    return [trace for trace in traces if trace is not None]


def _check_per_copy(n: int, seeds, plant_params, starts, groups) -> None:
    """``ValueError`` unless every per-copy argument has one entry per copy."""
    if len(seeds) != n:
        raise ValueError(f"{len(seeds)} seeds for a batch of {n} copies")
    if plant_params is not None and len(plant_params) != n:
        raise ValueError(f"{len(plant_params)} plant parameter sets for a batch of {n} copies")
    if starts is not None and starts.shape[0] != n:
        raise ValueError(f"{starts.shape[0]} initial states for a batch of {n} copies")
    if groups is not None and len(groups) != n:
        raise ValueError(f"{len(groups)} group labels for a batch of {n} copies")


def _with_mismatches(
    n: int, plant_params: Sequence[Mapping[str, Any] | None] | None, perturbations: BatchPerturbations
) -> list[Mapping[str, Any] | None]:
    """Each copy's plant parameters: ``plant_params``' or its perturbation's mismatch, never both."""
    params: list[Mapping[str, Any] | None] = list(plant_params) if plant_params is not None else [None] * n
    for i, mismatch in enumerate(perturbations.params):
        if mismatch:
            if params[i]:
                raise ValueError(
                    f"copy {i} has plant parameters both from plant_params ({dict(params[i] or {})!r})"
                    f" and from its perturbation ({mismatch!r}); give them in one place"
                )
            params[i] = mismatch
    return params


def plant_arrays(task: TaskSpec, plant_params: Sequence[Mapping[str, Any] | None]) -> np.ndarray:
    """``(N, n_params)``: per copy, ``task.plant_params(overrides).to_array()``, each distinct
    override set built and checked once."""
    built: dict[tuple, np.ndarray] = {}
    rows = []
    for overrides in plant_params:
        key = parameter_key(overrides)
        row = built.get(key) if key is not None else None
        if row is None:
            row = task.plant_params(overrides).to_array()
            if key is not None:
                built[key] = row
        rows.append(row)
    return np.array(rows)


@njit(cache=True)
def _commands(torque, limits, copies, rows, out):  # pragma: no cover - compiled
    """``out[rows[r]]``: :func:`~fuzzygym.controllers.adapter.torque_to_action` of ``torque[r]``
    under copy ``copies[r]``'s torque limits (``clip(torque / limit, -1, 1)`` as float32; NaN
    stays NaN, for the simulator to refuse), held as float64."""
    for r in range(torque.shape[0]):
        for k in range(torque.shape[1]):
            a = torque[r, k] / limits[copies[r], k]
            if a < -1.0:
                a = -1.0
            elif a > 1.0:
                a = 1.0
            out[rows[r], k] = np.float64(np.float32(a))


# Steps logged step-major into a chunk buffer, then moved into the copy-major logs a chunk at a
# time: writing each step straight into N far-apart trace rows costs a cache miss per copy.
CHUNK = 32


@njit(cache=True)
def _record(rows, slot, t, x, obs, torque, reward, buffers):  # pragma: no cover - compiled
    """Write one step of the copies ``rows`` (time, state, the reference read from the float32
    observation, the step's torque and reward) into slot ``slot`` of the chunk buffers."""
    bt, bx, bref, btq, brw = buffers
    d = bref.shape[2]
    for i in rows:
        bt[slot, i] = t[i]
        for j in range(x.shape[1]):
            bx[slot, i, j] = x[i, j]
        for j in range(d):
            bref[slot, i, j] = obs[i, 2 * d + j]
        for j in range(torque.shape[1]):
            btq[slot, i, j] = torque[i, j]
        brw[slot, i] = reward[i]


@njit(cache=True)
def _flush(rows, first, count, buffers, logs):  # pragma: no cover - compiled
    """Move slots ``0 .. count - 1`` (steps ``first .. first + count - 1``) of the copies ``rows``
    from the chunk buffers into the logs (a step's torque and reward at index ``step - 1``)."""
    bt, bx, bref, btq, brw = buffers
    times, states, refs, torques, rewards = logs
    for i in rows:
        for s in range(count):
            step = first + s
            times[i, step] = bt[s, i]
            for j in range(bx.shape[2]):
                states[i, step, j] = bx[s, i, j]
            for j in range(bref.shape[2]):
                refs[i, step, j] = bref[s, i, j]
            for j in range(btq.shape[2]):
                torques[i, step - 1, j] = btq[s, i, j]
            rewards[i, step - 1] = brw[s, i]


def _simulator(controller, seeds, task, plant_params, initial_states, perturbations) -> TaskSimulator:
    """The simulator of ``controller``'s copies at their starts, the controller and the
    perturbations reset (:meth:`_Loop.run`'s arguments)."""
    n = controller.n
    sim = TaskSimulator(task, n)
    if plant_params is not None:
        sim.params[:] = plant_arrays(task, plant_params)
    if perturbations is not None:
        perturbations.reset(seeds, task.horizon_steps)
        sim.torque_limits[:] = perturbations.torque_limits(sim.torque_limits)
    if initial_states is None:
        drawn: dict[int, np.ndarray] = {}  # equal seeds draw equal starts
        for seed in seeds:
            if seed not in drawn:
                drawn[seed] = sim.sample_initial_state(seeding.np_random(seed)[0])
        starts = np.array([drawn[seed] for seed in seeds])
        if perturbations is not None:
            starts = perturbations.start(starts)
            for i in perturbations.spread_rows:
                starts[i] = sim.check_state(starts[i])  # as the environment checks options["state"]
    else:
        starts = np.array([sim.check_state(state) for state in initial_states])
    controller.reset(seeds)
    sim.set_state(np.arange(n), starts)
    return sim


def _logs(
    sim: TaskSimulator, n_log: int, steps: int
) -> tuple[tuple[np.ndarray, ...], tuple[np.ndarray, ...]]:
    """The logs of the ``n_log`` traced copies, copy-major (a copy's trace is a contiguous slice
    of each: times, states, references, torques, rewards), their first sample filled, and the
    chunk buffers a step is recorded into before :func:`_flush` moves it."""
    d, m = sim.task.n_dof, sim.task.plant_model.n_actuated
    times = np.empty((n_log, steps + 1))
    states = np.empty((n_log, steps + 1, sim.state.shape[1]))
    refs = np.empty((n_log, steps + 1, d))
    torques = np.empty((n_log, steps, m))
    rewards = np.empty((n_log, steps))
    times[:, 0], states[:, 0] = sim.time[:n_log], sim.state[:n_log]
    refs[:, 0] = sim.obs[:n_log, 2 * d : 3 * d]
    chunk = min(CHUNK, steps) if n_log > 0 else 1
    buffers = (
        np.empty((chunk, n_log)),
        np.empty((chunk, n_log, states.shape[2])),
        np.empty((chunk, n_log, d)),
        np.empty((chunk, n_log, m)),
        np.empty((chunk, n_log)),
    )
    return (times, states, refs, torques, rewards), buffers


def _observe(sim: TaskSimulator, rows: np.ndarray, pert: BatchPerturbations | None, step: int, n: int):
    """What the running copies ``rows`` observe (through their perturbations)."""
    if rows.size == n:
        return sim.obs.copy() if pert is None else pert.observe(sim.obs, sim.state, step)
    obs = sim.obs[rows]
    return obs if pert is None else pert.observe(obs, sim.state[rows], step)


def _act_held(ctrl: BatchController, held: np.ndarray, obs: np.ndarray, rows: np.ndarray):
    """A controller that acts on every copy (no ``per_copy``): the ended copies' last observations
    held, its running rows' torques."""
    held[rows] = obs
    return ctrl.act(held)[rows]


def _group_stops(sim: TaskSimulator, rows: np.ndarray, ended: np.ndarray, codes: np.ndarray, everyone: bool):
    """The running copies of a group one of whose copies diverged this step, or ``None``."""
    diverged = sim.diverged if everyone else sim.diverged[rows]
    if not diverged.any():
        return None
    row_codes = codes[rows]
    return np.isin(row_codes, row_codes[diverged]) & ~ended


class _Loop:
    """The closed loop of :func:`run_batch` on one simulator, with the batch-wide settings:
    ``n`` copies in all, the checkpoint hook and its period, the group codes (or ``None``), and
    the copies ``0 .. traced - 1`` of the batch whose every step is logged (traces; the others
    keep only their end, :class:`EpisodeEnd`). The hook reads traces: it needs every copy's."""

    def __init__(
        self, n: int, hook: CheckpointHook | None, every: int, codes: np.ndarray | None, traced: int
    ):
        assert hook is None or traced == n
        self.n, self.hook, self.every, self.codes, self.traced = n, hook, every, codes, traced

    def run(
        self,
        controller: BatchController,
        seeds: list[int],
        task: TaskSpec,
        plant_params: Sequence[Mapping[str, Any] | None] | None,
        initial_states: np.ndarray | None,
        perturbations: BatchPerturbations | None,
        copies: np.ndarray,
    ) -> list[EpisodeTrace | EpisodeEnd]:
        """The batch on one simulator of ``task`` (every copy on its engine); ``copies`` are the
        copies' indices in the whole batch (what the hook sees and returns). The arguments are
        :func:`run_batch`'s, checked there."""
        n = controller.n
        sim = _simulator(controller, seeds, task, plant_params, initial_states, perturbations)
        m, steps = task.plant_model.n_actuated, task.horizon_steps
        limits = sim.torque_limits
        # ``copies`` increase, so this simulator's traced copies are its first ``n_log``.
        n_log = int(np.searchsorted(copies, self.traced))
        log = n_log > 0
        logs, buffers = _logs(sim, n_log, steps)
        times, states, refs, torques, rewards = logs
        chunk = buffers[0].shape[0]
        first = 1  # the first step in the buffers; chunk_rows: the copies running at it
        lengths = np.full(n, steps, dtype=np.int64)
        stopped = np.zeros(n, dtype=np.bool_)
        active = np.ones(n, dtype=np.bool_)  # the simulator's rows still stepped
        rows = np.arange(n)  # the copies still running, in order: row k of the controller is rows[k]
        logged = rows[:n_log]  # those of them whose steps are logged
        local = {int(c): i for i, c in enumerate(copies)}
        codes = None if self.codes is None else self.codes[copies]
        # float64: the float32 actions exactly, and what an action-side perturbation passes inward
        actions = np.zeros((n, m))
        commanded = np.zeros((n, m))  # the running copies' commanded actions, in their rows' order
        positions = np.arange(n)
        ctrl, pert = controller, perturbations
        compact = type(controller).per_copy is not None  # else it acts on every row, as before
        held = sim.obs.copy() if not compact else None  # such a controller's observations
        step = 0
        obs = _observe(sim, rows, pert, step, n)
        chunk_rows = logged
        while rows.size:
            everyone = rows.size == n
            torque = np.asarray(
                ctrl.act(obs) if held is None else _act_held(ctrl, held, obs, rows), dtype=np.float64
            )
            if pert is None:
                _commands(torque, limits, rows, rows, actions)
            else:
                _commands(torque, limits, rows, positions[: rows.size], commanded)
                acted = pert.act(commanded[: rows.size], step)
                actions[slice(None) if everyone else rows] = acted
            sim.step(actions, active)
            step += 1
            if log:
                _record(logged, step - first, sim.time, sim.state, sim.obs, sim.torque, sim.reward, buffers)
            ended = sim.diverged | sim.left_region | sim.truncated
            if not everyone:
                ended = ended[rows]
            checkpoint = self.hook is not None and step % self.every == 0
            if log and (step - first + 1 == chunk or checkpoint):
                _flush(chunk_rows, first, step - first + 1, buffers, logs)
                first, chunk_rows = step + 1, logged
            stop = _group_stops(sim, rows, ended, codes, everyone) if codes is not None else None
            if checkpoint:
                running = ~ended if stop is None else ~(ended | stop)
                if running.any():
                    chosen = self._checkpoint(rows, running, local, copies, step, logs)
                    stop = chosen if stop is None else stop | chosen
            end = ended if stop is None else ended | stop
            if end.any():
                finished = rows[end]
                lengths[finished] = step
                if stop is not None:
                    stopped[rows[stop]] = True
                active[finished] = False
                keep = np.flatnonzero(~end)
                rows = rows[keep]
                if log:
                    logged = rows[: np.searchsorted(rows, n_log)]
                if not rows.size:
                    break
                if compact:
                    ctrl = ctrl.take(keep)
                if pert is not None:
                    pert = pert.take(keep)
            obs = _observe(sim, rows, pert, step, n)
        if log and first <= step:
            _flush(chunk_rows, first, step - first + 1, buffers, logs)
        ends: list[EpisodeTrace | EpisodeEnd] = [
            EpisodeTrace(
                time=times[i, : lengths[i] + 1],
                state=states[i, : lengths[i] + 1],
                reference=refs[i, : lengths[i] + 1],
                torque=torques[i, : lengths[i]],
                reward=rewards[i, : lengths[i]],
                success=bool(sim.success[i]) and not stopped[i],
                diverged=bool(sim.diverged[i]),
                left_region=bool(sim.left_region[i]),
            )
            for i in range(n_log)
        ]
        ends += [
            EpisodeEnd(
                steps=int(lengths[i]),
                state=sim.state[i].copy(),
                success=bool(sim.success[i]) and not stopped[i],
                diverged=bool(sim.diverged[i]),
                left_region=bool(sim.left_region[i]),
            )
            for i in range(n_log, n)
        ]
        return ends

    def _checkpoint(self, rows, running, local, copies, step, logs) -> np.ndarray:
        """Call the hook on the running copies' partial traces; the rows it stops (mask over rows)."""
        times, states, refs, torques, rewards = logs
        partial = {}
        for i in rows[running].tolist():
            views = (
                times[i, : step + 1],
                states[i, : step + 1],
                refs[i, : step + 1],
                torques[i, :step],
                rewards[i, :step],
            )
            for view in views:
                view.flags.writeable = False
            partial[int(copies[i])] = EpisodeTrace(*views, success=False, diverged=False, left_region=False)
        assert self.hook is not None
        chosen = self.hook(partial, step // self.every)
        stop = np.zeros(rows.size, dtype=np.bool_)
        if chosen is None:
            return stop
        position = {i: k for k, i in enumerate(rows.tolist())}
        for index in chosen:
            try:
                copy = operator.index(index)
            except TypeError:
                raise ValueError(f"on_checkpoint returned {index!r}; give copy indices (integers)") from None
            if not 0 <= copy < self.n:
                raise ValueError(
                    f"on_checkpoint returned copy {copy}; the batch has copies 0 to {self.n - 1}"
                )
            k = position.get(local.get(copy, -1))
            if k is not None and running[k]:
                stop[k] = True
        return stop
