"""The RealAIGym (``double_pendulum`` project) leaderboard scores of one Pendubot episode.

So that the project's controllers can be placed beside that benchmark's published simulation
entries (BENCHMARK.md, Metrics). The criteria follow the public definitions of
``double_pendulum.analysis.leaderboard`` (``get_energy``, ``get_integrated_torque``, ...), mapped
onto an :class:`~controllers.adapter.EpisodeTrace`: ``time`` ``(T+1,)``, ``state`` ``(T+1, 4)``
and ``torque`` ``(T, n_act)`` where ``torque[k]`` is held over ``[time[k], time[k+1])``. Their
CSVs carry one torque per time row and drop the last one (``U[:-1]``); here the trace's ``T``
applied torques are exactly those. Unactuated joints have zero torque and add nothing.

Criteria (``dt_k = time[k+1] - time[k]``, sums over ``k = 0 .. T-1`` and over actuated joints):

- ``swingup_time``: the time of entering "up" for good (see :func:`swingup`); ``nan`` if the
  episode does not end up.
- ``max_tau``: ``max |u|``.
- ``energy``: ``sum_k sum_i |(q_i[k+1] - q_i[k]) u_i[k]|``, the mechanical work the motor does
  counted unsigned. **Choice**: the public ``get_energy`` multiplies the *position increment*
  by the torque (no ``dt``, no velocity) and so does this; that equals ``sum |q_i' u_i| dt`` to
  first order in ``dt`` (J).
- ``integ_tau``: ``sum_k |u[k]| dt_k`` (N m s).
- ``tau_cost``: ``sum_k u[k]^T u[k] dt_k`` (R = identity).
- ``tau_smoothness``: ``std(diff(u))`` per actuated joint (population std, ``ddof = 0``), summed
  over joints.
- ``velocity_cost``: ``sum_k q'[k]^T q'[k] dt_k`` over the first ``T`` states (Q = identity).

"Up": the end-effector height above the shoulder pivot, ``-(l1 cos q1 + l2 cos(q1 + q2))``
(``q = 0`` hangs, tip at ``-(l1 + l2)``), strictly greater than ``0.9 (l1 + l2)``. Success: the
last sample is up; the swing-up time is the time of the first sample of the final unbroken run
of up samples (0 if every sample is up). **Choice**: the public ``get_swingup_time`` scans from
the second-to-last sample and never looks at the last one (an episode that drops out on the very
last sample still counts there); here, as BENCHMARK.md says, the last sample must be up too. Its
success test ``swingup_time < T[-1]`` means an episode up only at its final sample fails; the
same holds here (a run of one final sample is not "staying up").

Scores (``success`` in {0, 1}):

- v1: ``S = success * (1 - sum_i w_i c_i / n_i)`` with :data:`V1_WEIGHTS` and
  :data:`V1_NORMALISERS` (design A.0 / model 2.0 on the v1 board).
- v2: ``S = success * (1 - 1/5 sum_i tanh(pi c_i / n_i))`` over the five criteria of
  :data:`V2_NORMALISERS` (design C.1 / model 1.0 on the v2 board).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from fuzzygym.controllers.adapter import EpisodeTrace

UP_FRACTION = 0.9

CRITERIA = (
    "swingup_time",
    "max_tau",
    "energy",
    "integ_tau",
    "tau_cost",
    "tau_smoothness",
    "velocity_cost",
)

V1_WEIGHTS: dict[str, float] = {
    "swingup_time": 0.2,
    "max_tau": 0.1,
    "energy": 0.1,
    "integ_tau": 0.1,
    "tau_cost": 0.1,
    "tau_smoothness": 0.2,
    "velocity_cost": 0.2,
}
V1_NORMALISERS: dict[str, float] = {
    "swingup_time": 10.0,
    "max_tau": 6.0,
    "energy": 100.0,
    "integ_tau": 60.0,
    "tau_cost": 360.0,
    "tau_smoothness": 12.0,
    "velocity_cost": 1000.0,
}
V2_NORMALISERS: dict[str, float] = {
    "swingup_time": 20.0,
    "energy": 60.0,
    "tau_cost": 20.0,
    "tau_smoothness": 0.1,
    "velocity_cost": 400.0,
}

# The boards a task declares in ``TaskSpec.peer_scores`` (fuzzygym.envs.tasks.PEER_SCORES) ->
# the board's score version: its published scores are PUBLISHED_SCORES[version], its score is
# the key ``score_<version>`` of :func:`scores` (and of the leaderboard's metrics).
BOARDS: dict[str, str] = {"realaigym-v1": "v1", "realaigym-v2": "v2"}

PUBLISHED_SCORES: dict[str, dict[str, float]] = {
    "v1": {
        "MC-PILCO": 0.891,
        "SAC + LQR": 0.876,
        "iLQR-MPC": 0.861,
        "TVLQR": 0.827,
        "energy shaping + PFL": 0.594,
    },
    "v2": {
        "History-SAC": 0.682,
        "AR-EAPO": 0.659,
        "TVLQR": 0.526,
    },
}
"""RealAIGym simulation-board Pendubot scores as BENCHMARK.md quotes them (for comparison only)."""


def _lengths(params: Any) -> tuple[float, float]:
    """``(l1, l2)`` from a plant-parameter record or a mapping with those keys."""
    if isinstance(params, Mapping):
        l1, l2 = params["l1"], params["l2"]
    else:
        l1, l2 = params.l1, params.l2
    l1, l2 = float(l1), float(l2)
    if not (l1 > 0 and l2 > 0 and math.isfinite(l1 + l2)):
        raise ValueError(f"link lengths l1 = {l1}, l2 = {l2} must be positive and finite")
    return l1, l2


def end_effector_height(state: np.ndarray, params: Any) -> np.ndarray:
    """Tip height above the shoulder pivot (m, positive up) for states ``(..., >= 2)``."""
    l1, l2 = _lengths(params)
    state = np.asarray(state, dtype=np.float64)
    q1, q2 = state[..., 0], state[..., 1]
    return -(l1 * np.cos(q1) + l2 * np.cos(q1 + q2))


def is_up(state: np.ndarray, params: Any, fraction: float = UP_FRACTION) -> np.ndarray:
    """Whether the tip is strictly above ``fraction (l1 + l2)``."""
    l1, l2 = _lengths(params)
    return end_effector_height(state, params) > fraction * (l1 + l2)


def swingup(trace: EpisodeTrace, params: Any) -> tuple[bool, float]:
    """``(success, swing-up time)``: up at the end and staying up; the time of entering up for
    good (``nan`` on failure). A final run of a single sample does not count as staying up."""
    up = is_up(trace.state, params)
    if len(up) < 2 or not up[-1] or not up[-2]:
        return False, float("nan")
    down = np.flatnonzero(~up)
    first = int(down[-1]) + 1 if down.size else 0
    return True, float(trace.time[first] - trace.time[0])


def costs(trace: EpisodeTrace, params: Any) -> dict[str, float]:
    """The seven RealAIGym criteria of one episode (module docstring for the definitions)."""
    time = np.asarray(trace.time, dtype=np.float64)
    state = np.asarray(trace.state, dtype=np.float64)
    torque = np.asarray(trace.torque, dtype=np.float64).reshape(len(time) - 1, -1)
    n_dof = state.shape[1] // 2
    n_act = torque.shape[1]
    dt = np.diff(time)
    # actuated joints come first (the Pendubot drives joint 1)
    dq_pos = np.diff(state[:, :n_act], axis=0)
    velocity = state[:-1, n_dof : 2 * n_dof]
    _, swingup_time = swingup(trace, params)
    return {
        "swingup_time": swingup_time,
        "max_tau": float(np.abs(torque).max()) if torque.size else 0.0,
        "energy": float(np.abs(dq_pos * torque).sum()),
        "integ_tau": float((np.abs(torque) * dt[:, None]).sum()),
        "tau_cost": float(((torque**2) * dt[:, None]).sum()),
        "tau_smoothness": float(np.diff(torque, axis=0).std(axis=0).sum()) if len(torque) >= 2 else 0.0,
        "velocity_cost": float(((velocity**2).sum(axis=1) * dt).sum()),
    }


def score_v1(criteria: Mapping[str, float], success: bool) -> float:
    if not success:
        return 0.0
    return float(1.0 - sum(V1_WEIGHTS[k] * criteria[k] / V1_NORMALISERS[k] for k in V1_WEIGHTS))


def score_v2(criteria: Mapping[str, float], success: bool) -> float:
    if not success:
        return 0.0
    total = sum(math.tanh(math.pi * criteria[k] / n) for k, n in V2_NORMALISERS.items())
    return float(1.0 - total / len(V2_NORMALISERS))


def scores(trace: EpisodeTrace, params: Any) -> dict[str, float]:
    """Criteria, ``success`` (0/1), ``score_v1`` and ``score_v2`` of one episode.

    ``params``: the episode's plant parameters (a ``RealAIGymPendubotParams`` such as
    ``task.plant_params()`` or a mapping with ``l1`` and ``l2``). Both scores are computed from
    the same trace; each board uses its own design (A.0 for v1, C.1 for v2), so run the episode
    on the matching plant for a comparable number.
    """
    success, _ = swingup(trace, params)
    result = costs(trace, params)
    result["success"] = float(success)
    result["score_v1"] = score_v1(result, success)
    result["score_v2"] = score_v2(result, success)
    return result


CHUNK = 64  # episodes per pass of scores_many


def scores_many(traces: Sequence[EpisodeTrace], params: Any) -> list[dict[str, float]]:
    """``[scores(trace, params) for trace in traces]``, to the bit, computed for many at once.

    ``params``: one plant-parameter record (or mapping) for every episode, or a sequence of them,
    one per episode. The episodes are grouped by shape and each group's criteria taken with array
    operations over it, each sum in the order :func:`costs` takes it of one episode (tests); an
    episode of fewer than two control periods is left to :func:`scores`.
    """
    traces = list(traces)
    if isinstance(params, Mapping) or hasattr(params, "l1"):
        per_trace = [params] * len(traces)
    else:
        per_trace = list(params)
        if len(per_trace) != len(traces):
            raise ValueError(f"{len(per_trace)} plant-parameter sets for {len(traces)} episodes")
    lengths = [_lengths(p) for p in per_trace]
    results: list[dict[str, float]] = [{} for _ in traces]
    arrays: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}  # as costs reads them
    groups: dict[tuple, list[int]] = {}  # stacked together: the same shapes
    for i, trace in enumerate(traces):
        time = np.asarray(trace.time, dtype=np.float64)
        if len(time) < 3:
            results[i] = scores(trace, per_trace[i])
            continue
        state = np.asarray(trace.state, dtype=np.float64)
        torque = np.asarray(trace.torque, dtype=np.float64).reshape(len(time) - 1, -1)
        arrays[i] = (time, state, torque)
        groups.setdefault((time.shape, state.shape, torque.shape), []).append(i)
    for rows in groups.values():
        for start in range(0, len(rows), CHUNK):
            chunk = rows[start : start + CHUNK]
            time, state, torque = (np.stack([arrays[i][k] for i in chunk]) for k in range(3))
            for i, result in zip(
                chunk, _stacked_scores(time, state, torque, np.array([lengths[i] for i in chunk]))
            ):
                results[i] = result
    return results


def _stacked_scores(
    time: np.ndarray, state: np.ndarray, torque: np.ndarray, lengths: np.ndarray
) -> list[dict[str, float]]:
    """:func:`scores` of episodes of one shape: ``time`` ``(N, T+1)``, ``state`` ``(N, T+1, 2 n)``,
    ``torque`` ``(N, T, n_act)``, ``lengths`` ``(N, 2)`` (``l1, l2``); each line mirrors
    :func:`swingup` or :func:`costs` with the samples on axis 1."""
    n_dof, n_act, steps = state.shape[2] // 2, torque.shape[2], time.shape[1] - 1
    l1, l2 = lengths[:, :1], lengths[:, 1:]
    dt = np.diff(time, axis=1)
    q1, q2 = state[:, :, 0], state[:, :, 1]
    up = -(l1 * np.cos(q1) + l2 * np.cos(q1 + q2)) > UP_FRACTION * (l1 + l2)  # is_up
    success = up[:, -1] & up[:, -2]
    down = ~up
    first = np.where(down.any(axis=1), steps - down[:, ::-1].argmax(axis=1) + 1, 0)
    entered = time[np.arange(len(time)), np.minimum(first, steps)] - time[:, 0]
    velocity = state[:, :-1, n_dof : 2 * n_dof]
    criteria = {
        "swingup_time": np.where(success, entered, np.nan),
        "max_tau": np.abs(torque).max(axis=(1, 2)),
        "energy": np.abs(np.diff(state[:, :, :n_act], axis=1) * torque).sum(axis=(1, 2)),
        "integ_tau": (np.abs(torque) * dt[:, :, None]).sum(axis=(1, 2)),
        "tau_cost": ((torque**2) * dt[:, :, None]).sum(axis=(1, 2)),
        "tau_smoothness": np.diff(torque, axis=1).std(axis=1).sum(axis=1),
        "velocity_cost": ((velocity**2).sum(axis=2) * dt).sum(axis=1),
    }
    columns = {name: values.tolist() for name, values in criteria.items()}
    results = []
    for i, ok in enumerate(success.tolist()):
        result = {name: column[i] for name, column in columns.items()}
        result["success"] = float(ok)
        result["score_v1"] = score_v1(result, ok)
        result["score_v2"] = score_v2(result, ok)
        results.append(result)
    return results
