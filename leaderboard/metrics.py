"""The metrics of BENCHMARK.md, computed from one closed-loop episode.

Every function takes an :class:`~controllers.adapter.EpisodeTrace` (or its arrays) and returns
one number per joint where that applies. Errors are position minus reference, wrapped to
[-pi, pi) on joints the task wraps. Integrals are rectangle sums over the control periods
(torques are held, so ``sum tau^2 dt`` is exact for the applied signal).
"""

from __future__ import annotations

import dataclasses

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
    n = max(1, int(round(STEADY_STATE_FRACTION * (len(trace.time) - 1))))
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
