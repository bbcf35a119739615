"""The metrics of BENCHMARK.md, computed from one closed-loop episode.

Every function takes an :class:`~controllers.adapter.EpisodeTrace` (or its arrays) and returns
one number per joint where that applies. Errors are position minus reference, wrapped to
[-pi, pi) on joints the task wraps. Integrals are rectangle sums over the control periods
(torques are held, so ``sum tau^2 dt`` is exact for the applied signal).

:func:`compute` is the definition of an episode's metrics; :func:`compute_many` gives the same
numbers, to the bit, for many episodes at once (a batched rollout's, a tuner's checkpoints).
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable, Collection, Sequence
from typing import Any

import numpy as np

from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.envs.angles import wrap_angle
from fuzzygym.envs.tasks import TaskSpec

SETTLING_BAND = 0.02  # settling time: inside 2 % of the step
RISE_LOW, RISE_HIGH = 0.1, 0.9
STEADY_STATE_FRACTION = 0.1  # the last 10 % of the horizon


def wrapped_error(trace: EpisodeTrace, task: TaskSpec) -> np.ndarray:
    """Error per joint ``(T+1, n_dof)``, modulo 2 pi on wrapped joints."""
    error = trace.error.copy()
    for j, wrap in enumerate(task.wrap or ()):
        if wrap:
            error[:, j] = wrap_angle(error[:, j])
    return error


def _dt(trace: EpisodeTrace) -> float:
    return float(trace.time[1] - trace.time[0]) if len(trace.time) > 1 else 0.0


def iae(trace: EpisodeTrace, task: TaskSpec) -> np.ndarray:
    return np.abs(wrapped_error(trace, task))[1:].sum(axis=0) * _dt(trace)


def ise(trace: EpisodeTrace, task: TaskSpec) -> np.ndarray:
    return (wrapped_error(trace, task) ** 2)[1:].sum(axis=0) * _dt(trace)


def itae(trace: EpisodeTrace, task: TaskSpec) -> np.ndarray:
    error = np.abs(wrapped_error(trace, task))[1:]
    return (trace.time[1:, None] * error).sum(axis=0) * _dt(trace)


def _step_sizes(trace: EpisodeTrace) -> np.ndarray:
    """Reference minus initial position per joint (the step to be made)."""
    return trace.reference[-1] - trace.state[0, : trace.reference.shape[1]]


def overshoot(trace: EpisodeTrace) -> np.ndarray:
    """Peak travel past the final reference, in % of the step (0 if it never passes)."""
    step = _step_sizes(trace)
    position = trace.state[:, : step.shape[0]]
    start = trace.state[0, : step.shape[0]]
    with np.errstate(divide="ignore", invalid="ignore"):
        progress = (position - start) / step  # 1 at the reference
        peak = np.nanmax(progress, axis=0)
    return np.where(np.abs(step) > 1e-12, np.maximum(0.0, peak - 1.0) * 100.0, 0.0)


def rise_time(trace: EpisodeTrace) -> np.ndarray:
    """Time from 10 % to 90 % of the step (NaN if 90 % is never reached)."""
    step = _step_sizes(trace)
    start = trace.state[0, : step.shape[0]]
    result = np.full(step.shape[0], np.nan)
    for j in range(step.shape[0]):
        if abs(step[j]) < 1e-12:
            continue
        progress = (trace.state[:, j] - start[j]) / step[j]
        low, high = np.flatnonzero(progress >= RISE_LOW), np.flatnonzero(progress >= RISE_HIGH)
        if low.size and high.size:
            result[j] = trace.time[high[0]] - trace.time[low[0]]
    return result


def settling_time(trace: EpisodeTrace, task: TaskSpec) -> np.ndarray:
    """Last time the error was outside 2 % of the step (NaN if it ends outside)."""
    step = np.abs(_step_sizes(trace))
    error = np.abs(wrapped_error(trace, task))
    band = np.where(step > 1e-12, SETTLING_BAND * step, SETTLING_BAND)
    result = np.full(error.shape[1], np.nan)
    for j in range(error.shape[1]):
        outside = np.flatnonzero(error[:, j] > band[j])
        if outside.size == 0:
            result[j] = 0.0
        elif outside[-1] < len(trace.time) - 1:
            result[j] = trace.time[outside[-1] + 1]
    return result


def steady_state_error(trace: EpisodeTrace, task: TaskSpec) -> np.ndarray:
    error = np.abs(wrapped_error(trace, task))
    n = max(1, round(STEADY_STATE_FRACTION * (len(trace.time) - 1)))
    return error[-n:].mean(axis=0)


def control_effort(trace: EpisodeTrace) -> np.ndarray:
    """``integral tau^2 dt`` per actuated joint."""
    return (trace.torque**2).sum(axis=0) * _dt(trace)


def peak_torque(trace: EpisodeTrace) -> np.ndarray:
    return np.abs(trace.torque).max(axis=0) if len(trace.torque) else np.zeros(0)


def torque_smoothness(trace: EpisodeTrace) -> np.ndarray:
    """Standard deviation of the torque increments."""
    if len(trace.torque) < 2:
        return np.zeros(trace.torque.shape[1])
    return np.diff(trace.torque, axis=0).std(axis=0)


def in_goal(trace: EpisodeTrace, task: TaskSpec) -> np.ndarray:
    """Whether each sample is inside the task's goal region ``(T+1,)``."""
    error = np.abs(wrapped_error(trace, task))
    d = task.n_dof
    velocity_error = np.abs(trace.state[:, d : 2 * d])  # the goal references are at rest
    return np.all(error <= np.asarray(task.goal_position_tolerance), axis=1) & np.all(
        velocity_error <= np.asarray(task.goal_velocity_tolerance), axis=1
    )


def swingup_time(trace: EpisodeTrace, task: TaskSpec) -> float:
    """Entry into the goal region for good (staying to the end); NaN if it ends outside."""
    inside = in_goal(trace, task)
    if not inside[-1]:
        return float("nan")
    outside = np.flatnonzero(~inside)
    return float(trace.time[outside[-1] + 1]) if outside.size else 0.0


def closest_approach(trace: EpisodeTrace, task: TaskSpec) -> float:
    """Smallest goal-normalised distance reached, ``max_j max(|e_j| / tol_j, |de_j| / vtol_j)``
    over joints (1 = the edge of the goal region; velocities count where the goal bounds them,
    so racing through the top counts as far from holding it)."""
    d = task.n_dof
    distance = np.abs(wrapped_error(trace, task)) / np.asarray(task.goal_position_tolerance)
    velocity_tolerance = np.asarray(task.goal_velocity_tolerance, dtype=np.float64)
    bounded = np.isfinite(velocity_tolerance)
    if bounded.any():
        velocity = np.abs(trace.state[:, d : 2 * d])[:, bounded] / velocity_tolerance[bounded]
        distance = np.concatenate([distance, velocity], axis=1)
    return float(distance.max(axis=1).min())


def held_to_horizon(trace: EpisodeTrace, task: TaskSpec) -> EpisodeTrace:
    """An episode that left the task's region (``trace.left_region``), continued to the horizon
    with its last state held while the reference goes on: the metrics then score the early end
    as the failure to hold it was, never as a shorter and so cheaper episode. The padding's
    torques and rewards are zero (no effort is invented). Any other trace is returned as it is."""
    missing = task.horizon_steps - (len(trace.time) - 1)
    if not trace.left_region or missing <= 0:
        return trace
    time = trace.time[-1] + task.control_period * np.arange(1, missing + 1)
    reference, _ = task.reference.at(time)
    return dataclasses.replace(
        trace,
        time=np.concatenate([trace.time, time]),
        state=np.vstack([trace.state, np.repeat(trace.state[-1:], missing, axis=0)]),
        reference=np.vstack([trace.reference, reference]),
        torque=np.vstack([trace.torque, np.zeros((missing, trace.torque.shape[1]))]),
        reward=np.concatenate([trace.reward, np.zeros(missing)]),
    )


def compute(trace: EpisodeTrace, task: TaskSpec) -> dict[str, float]:
    """Every metric: summed over joints (``itae``), and per joint (``itae_1``, ...). An episode
    that left the task's region is scored as :func:`held_to_horizon` continues it (a failure)."""
    left_region = trace.left_region
    trace = held_to_horizon(trace, task)
    per_joint = {
        "iae": iae(trace, task),
        "ise": ise(trace, task),
        "itae": itae(trace, task),
        "overshoot": overshoot(trace),
        "rise_time": rise_time(trace),
        "settling_time": settling_time(trace, task),
        "steady_state_error": steady_state_error(trace, task),
    }
    per_actuator = {
        "effort": control_effort(trace),
        "peak_torque": peak_torque(trace),
        "smoothness": torque_smoothness(trace),
    }
    result: dict[str, float] = {}
    for name, values in {**per_joint, **per_actuator}.items():
        if name in ("rise_time", "settling_time"):  # the slowest joint; NaN if one never gets there
            aggregate = float("nan") if np.isnan(values).any() else values.max()
        elif name == "overshoot":
            aggregate = values.max()
        else:
            aggregate = values.sum()
        result[name] = float(aggregate)
        if len(values) > 1:
            for j, value in enumerate(values):
                result[f"{name}_{j + 1}"] = float(value)
    result["success"] = float(trace.success)
    result["diverged"] = float(trace.diverged)
    result["left_region"] = float(left_region)
    result["swingup_time"] = swingup_time(trace, task)
    result["closest_approach"] = closest_approach(trace, task)
    return result


# The metrics :func:`compute` returns, in its order: per joint, per actuator (each also as
# ``<name>_<j>`` where there is more than one), then the episode's flags and goal metrics.
PER_JOINT = ("iae", "ise", "itae", "overshoot", "rise_time", "settling_time", "steady_state_error")
PER_ACTUATOR = ("effort", "peak_torque", "smoothness")
NAMES = (*PER_JOINT, *PER_ACTUATOR, "success", "diverged", "left_region", "swingup_time", "closest_approach")
# Samples (traces x their length) stacked per pass of :func:`compute_many`: few enough that its
# arrays stay in cache, enough that numpy's fixed cost per call is spread over many traces.
CHUNK_SAMPLES = 2**16


def compute_many(
    traces: Sequence[EpisodeTrace], task: TaskSpec, names: Collection[str] | str | None = None
) -> list[dict[str, float]]:
    """``[compute(trace, task) for trace in traces]``, to the bit, computed for many at once.

    The traces are grouped by shape (after :func:`held_to_horizon`), each group stacked, about
    :data:`CHUNK_SAMPLES` samples at a time, into ``(T+1, N, ...)`` arrays (samples first, as
    in a trace) and every metric taken with array operations over the group; each reduction
    runs over a trace's samples in the order :func:`compute`'s does, so the results are its
    bits (tests). A trace of a single sample is left to :func:`compute`.

    ``names``: only these metrics (and only the work they need), each one of :data:`NAMES`
    or a per-joint key such as ``itae_2`` (standing for its metric, ``itae``); a single
    string is one name; anything else raises ``ValueError`` (the tuner's ``swingup`` cost is
    not a metric: it reads ``success``, ``swingup_time`` and ``closest_approach``). Each trace's
    dict then holds, in :func:`compute`'s order, exactly the named metrics' keys: ``<name>``,
    and ``<name>_1``, ``<name>_2``, ... where :func:`compute` gives them (a per-joint or
    per-actuator metric of more than one joint or actuator); so ``{"itae"}`` on ``dr106-step``
    gives ``itae, itae_1, itae_2, itae_3``, and on ``hpend-step`` only ``itae``. ``None``: all.
    """
    wanted = _wanted(names)
    traces = list(traces)
    steps = task.horizon_steps
    padded = [
        held_to_horizon(trace, task) if trace.left_region and len(trace.time) <= steps else trace
        for trace in traces
    ]
    results: list[dict[str, float]] = [{}] * len(padded)  # each replaced
    groups: dict[tuple, list[int]] = {}  # stacked together: the same shapes and dtypes
    for i, trace in enumerate(padded):
        if len(trace.time) < 2:
            results[i] = _select(compute(traces[i], task), wanted)
            continue
        time, state, reference, torque = trace.time, trace.state, trace.reference, trace.torque
        shapes = (time.shape, state.shape, reference.shape, torque.shape)
        groups.setdefault((*shapes, time.dtype, state.dtype, reference.dtype, torque.dtype), []).append(i)
    for key, rows in groups.items():
        size = max(1, CHUNK_SAMPLES // key[0][0])  # traces per pass
        for start in range(0, len(rows), size):
            chunk = rows[start : start + size]
            left = [traces[i].left_region for i in chunk]
            results_of_chunk = _stacked_metrics([padded[i] for i in chunk], left, task, wanted)
            for i, result in zip(chunk, results_of_chunk):
                results[i] = result
    return results


def _wanted(names: Collection[str] | str | None) -> frozenset[str]:
    """The metrics of :data:`NAMES` that ``names`` asks for (``itae_2`` asks for ``itae``)."""
    if names is None:
        return frozenset(NAMES)
    wanted = set()
    for name in (names,) if isinstance(names, str) else names:
        base, _, joint = name.rpartition("_")
        if name in NAMES:
            wanted.add(name)
        elif base in (*PER_JOINT, *PER_ACTUATOR) and joint.isdigit() and int(joint) > 0:
            wanted.add(base)
        else:
            raise ValueError(
                f"unknown metric {name!r}; choose from {list(NAMES)} or a per-joint key such as itae_1"
            )
    return frozenset(wanted)


def _select(values: dict[str, float], wanted: frozenset[str]) -> dict[str, float]:
    """The entries of ``values`` that belong to the ``wanted`` metrics."""
    return {key: value for key, value in values.items() if key in wanted or key.rpartition("_")[0] in wanted}


def _samples(arrays: list[np.ndarray]) -> np.ndarray:
    """Per-trace ``(L,)`` or ``(L, k)`` arrays of one dtype as one ``(L, N)`` or ``(L, N, k)``:
    samples on axis 0 as in each trace. (A sample's ``k`` values are copied as one item, which
    numpy does much faster than ``k`` numbers at a time.)"""
    first = arrays[0]
    if (
        first.ndim != 2
        or not first.shape[1]
        or first.dtype.hasobject
        or any(a.strides[1] != a.itemsize for a in arrays)
    ):
        return np.stack(arrays, axis=1)
    sample = np.dtype((np.void, first.itemsize * first.shape[1]))
    rows = np.concatenate([a.view(sample) for a in arrays], axis=1)  # (L, N) of (L, 1) each
    return rows.view(first.dtype).reshape(*rows.shape, first.shape[1])


def _over_samples(reduce: Callable[..., np.ndarray], x: np.ndarray) -> np.ndarray:
    """``reduce(..., axis=0)`` (``np.sum``, ``np.mean``, ``np.std``) of each trace's ``(L, k)``
    samples in ``x`` ``(L, N, k)``, ``(N, k)``, in the order numpy takes it of that trace's own
    contiguous ``(L, k)`` array: row after row where ``k > 1`` (which ``x`` gives as it is), and
    pairwise along the trace's ``L`` samples where ``k = 1`` (which needs them contiguous)."""
    if x.shape[2] > 1:
        return reduce(x, axis=0)
    return reduce(np.ascontiguousarray(x[:, :, 0].T), axis=1)[:, None]


def _last(mask: np.ndarray) -> np.ndarray:
    """The index of the last true sample of ``mask`` along axis 0 (where there is one)."""
    return len(mask) - 1 - mask[::-1].argmax(axis=0)


def _stacked_metrics(
    traces: list[EpisodeTrace], left_region: list[bool], task: TaskSpec, wanted: frozenset[str]
) -> list[dict[str, float]]:
    """:func:`compute`, restricted to ``wanted``, of traces of one shape taken together.

    Each step mirrors the single-trace function it stands for on ``(T+1, N, ...)`` arrays
    (samples on axis 0 as there, traces on axis 1), each metric ``(N, joints)``."""
    n, d = len(traces), traces[0].reference.shape[1]
    clock = _Clock(_samples([trace.time for trace in traces]))  # (T+1, N)
    values: dict[str, np.ndarray] = {}

    goal = {"swingup_time", "closest_approach"} & wanted
    on_error = wanted & {"iae", "ise", "itae", "settling_time", "steady_state_error"} or goal
    on_step = wanted & {"overshoot", "rise_time", "settling_time"}
    position = _samples([trace.state[:, :d] for trace in traces]) if on_error or on_step else None
    absolute = None
    if on_error:
        assert position is not None
        reference = _samples([trace.reference for trace in traces])
        last_reference = reference[-1]
        absolute = _error_metrics(position, reference, bool(on_step), task, clock, wanted, values)
    elif on_step:
        last_reference = np.stack([trace.reference[-1] for trace in traces])
    if on_step:
        assert position is not None
        _step_metrics(position, last_reference, absolute, clock, wanted, values)
    if wanted & set(PER_ACTUATOR):
        _torque_metrics(_samples([trace.torque for trace in traces]), clock, wanted, values)

    flags = {
        "success": [t.success for t in traces],
        "diverged": [t.diverged for t in traces],
        "left_region": left_region,
    }
    scalars = {name: np.array(flags[name], dtype=np.float64) for name in flags if name in wanted}
    if goal:
        assert absolute is not None
        velocity = np.abs(_samples([trace.state[:, d : 2 * d] for trace in traces]))
        _goal_metrics(absolute, velocity, task, clock, wanted, scalars)
    return _rows(n, values, scalars)


@dataclasses.dataclass
class _Clock:
    """The sample times ``(T+1, N)`` of stacked traces, with what the metrics read of them."""

    time: np.ndarray

    def __post_init__(self) -> None:
        self.steps = len(self.time) - 1
        self.dt = (self.time[1] - self.time[0])[:, None]
        self.columns = np.arange(self.time.shape[1])


def _error_metrics(position, reference, keep_position, task, clock, wanted, values) -> np.ndarray:
    """``wrapped_error``'s |e| ``(T+1, N, d)`` and the metrics of it alone (ISE, IAE, ITAE, the
    steady-state error); into ``reference``'s memory unless the positions are read again."""
    time, dt = clock.time, clock.dt
    error = np.subtract(position, reference, out=None if keep_position else reference)
    for j, wrap in enumerate(task.wrap or ()):
        if wrap:
            error[:, :, j] = wrap_angle(error[:, :, j])
    if "ise" in wanted:
        values["ise"] = _over_samples(np.sum, (error**2)[1:]) * dt
    absolute = np.abs(error, out=error)
    if "iae" in wanted:
        values["iae"] = _over_samples(np.sum, absolute[1:]) * dt
    if "itae" in wanted:
        weighted = np.empty_like(absolute[1:])
        for j in range(
            absolute.shape[2]
        ):  # joint by joint: broadcast on the last axis makes numpy's loops short
            np.multiply(time[1:], absolute[1:, :, j], out=weighted[:, :, j])
        values["itae"] = _over_samples(np.sum, weighted) * dt
    if "steady_state_error" in wanted:
        count = max(1, round(STEADY_STATE_FRACTION * clock.steps))
        values["steady_state_error"] = _over_samples(np.mean, absolute[-count:])
    return absolute


def _step_metrics(position, last_reference, absolute, clock, wanted, values) -> None:
    """``_step_sizes`` and the step response's overshoot, rise and settling times."""
    time, columns, steps = clock.time, clock.columns, clock.steps
    start = position[0]
    step = last_reference - start
    if wanted & {"overshoot", "rise_time"}:
        with np.errstate(divide="ignore", invalid="ignore"):
            progress = (position - start) / step
        if "overshoot" in wanted:
            peak = np.nanmax(progress, axis=0)
            values["overshoot"] = np.where(np.abs(step) > 1e-12, np.maximum(0.0, peak - 1.0) * 100.0, 0.0)
        if "rise_time" in wanted:
            low, high = progress >= RISE_LOW, progress >= RISE_HIGH
            rise = time[high.argmax(axis=0), columns[:, None]] - time[low.argmax(axis=0), columns[:, None]]
            reached = ~(np.abs(step) < 1e-12) & low.any(axis=0) & high.any(axis=0)
            values["rise_time"] = np.where(reached, rise, np.nan)
    if "settling_time" in wanted:
        size = np.abs(step)
        outside = absolute > np.where(size > 1e-12, SETTLING_BAND * size, SETTLING_BAND)  # (N, d): long loops
        last = _last(outside)
        settled = np.where(last < steps, time[np.minimum(last + 1, steps), columns[:, None]], np.nan)
        values["settling_time"] = np.where(outside.any(axis=0), settled, 0.0)


def _torque_metrics(torque, clock, wanted, values) -> None:
    """Effort, peak torque and smoothness of the torques ``(T, N, n_act)``."""
    if "effort" in wanted:
        values["effort"] = _over_samples(np.sum, torque**2) * clock.dt
    if "peak_torque" in wanted:
        values["peak_torque"] = np.abs(torque).max(axis=0)
    if "smoothness" in wanted:
        smooth = (
            _over_samples(np.std, np.diff(torque, axis=0)) if clock.steps >= 2 else np.zeros(torque.shape[1:])
        )
        values["smoothness"] = smooth


def _goal_metrics(absolute, velocity, task, clock, wanted, scalars) -> None:
    """``in_goal``'s swing-up time and the closest approach, joint by joint (the reductions over
    joints as elementwise ones, which numpy runs faster)."""
    time, columns, steps = clock.time, clock.columns, clock.steps
    d = absolute.shape[2]
    tolerance = np.asarray(task.goal_position_tolerance)
    velocity_tolerance = np.asarray(task.goal_velocity_tolerance, dtype=np.float64)
    if "swingup_time" in wanted:  # in_goal
        inside = np.ones(time.shape, dtype=bool)
        for j in range(d):
            inside &= (absolute[:, :, j] <= tolerance[j]) & (velocity[:, :, j] <= velocity_tolerance[j])
        outside_goal = ~inside
        entered = np.where(
            outside_goal.any(axis=0), time[np.minimum(_last(outside_goal) + 1, steps), columns], 0.0
        )
        scalars["swingup_time"] = np.where(inside[-1], entered, np.nan)
    if "closest_approach" in wanted:
        distances = [absolute[:, :, j] / tolerance[j] for j in range(d)]
        distances += [
            velocity[:, :, j] / velocity_tolerance[j] for j in range(d) if np.isfinite(velocity_tolerance[j])
        ]
        scalars["closest_approach"] = functools.reduce(np.maximum, distances).min(axis=0)


def _rows(n: int, values: dict[str, np.ndarray], scalars: dict[str, np.ndarray]) -> list[dict[str, float]]:
    """Per trace (``n``), :func:`compute`'s dict from the metrics ``(n, joints)`` (aggregated over
    the joints here as there) and the one-number ones ``(n,)``, each present one in its order."""
    keys, columns = [], []
    for name in NAMES:
        if name in values:
            per = values[name]
            if name in ("rise_time", "settling_time"):
                aggregate = np.where(np.isnan(per).any(axis=1), np.nan, per.max(axis=1))
            elif name == "overshoot":
                aggregate = per.max(axis=1)
            else:
                aggregate = per.sum(axis=1)
            keys.append(name)
            columns.append(aggregate)
            if per.shape[1] > 1:
                keys += [f"{name}_{j + 1}" for j in range(per.shape[1])]
                columns += list(per.T)
        elif name in scalars:
            keys.append(name)
            columns.append(scalars[name])
    if not keys:
        return [{} for _ in range(n)]
    return [dict(zip(keys, row)) for row in np.column_stack(columns).tolist()]


METRICS = (
    "iae",
    "ise",
    "itae",
    "overshoot",
    "rise_time",
    "settling_time",
    "steady_state_error",
    "effort",
    "peak_torque",
    "smoothness",
    "success",
    "swingup_time",
)


# The seeds of a board row's nominal episodes.
NOMINAL_SEEDS = (0, 1, 2, 3, 4)


def headline_metric(task: TaskSpec) -> str:
    """The metric a task is ranked by: its tuning metric, or the swing-up time."""
    return task.tuning_metric if task.tuning_metric in METRICS else "swingup_time"


def higher_is_better(metric: Any) -> bool:
    """Scores (``score_v1``, ``score_v2``, ``success``, ...) rank descending, costs (errors,
    times, energies) ascending."""
    return str(metric).startswith("score") or str(metric) in ("success", "robustness", "reward", "return")
