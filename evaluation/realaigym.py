"""The RealAIGym (``double_pendulum`` project) leaderboard scores of one Pendubot episode,
computed the way its simulation boards compute them.

So that the project's controllers can be placed beside that benchmark's published simulation
entries (BENCHMARK.md, Metrics). Reference: ``dfki-ric-underactuated-lab/double_pendulum`` at
1e8544e, ``src/python/double_pendulum/analysis/leaderboard.py`` (``leaderboard_scores`` and its
``get_*`` criteria), applied to the CSV each board keeps of an entry's simulated episode
(``sim_swingup.csv`` in ``real_ai_gym_leaderboard/data/pendubot/simulation*/``).

**The board's bookkeeping, exactly.** An :class:`~controllers.adapter.EpisodeTrace` holds
``time`` ``t_0 .. t_T`` ``(T+1,)``, ``state`` ``x_0 .. x_T`` ``(T+1, 4)`` and ``torque``
``u_0 .. u_{T-1}`` ``(T, n_act)``, ``u_k`` held over ``[t_k, t_{k+1})``. A board's CSV has ``T``
rows, and the two boards' CSVs pair them differently (checked on all 15 published CSVs: each
row's state is one RK4 step of our plant, 9e-16 .. 4e-15, from the row before under the torque
:func:`board_samples` pairs with it):

- v1 (design A.0, ``data/pendubot/simulation/``): rows ``(t_{k+1}, x_{k+1}, u_k)``,
  ``k = 0 .. T-1``: from the state after the first step to the final state; ``x_0`` is not in it.
- v2 (design C.1, ``data/pendubot/simulation_v2/``): rows ``(t_k, x_k, u_k)``: from the initial
  state; the final state ``x_T`` is not in it (``save_trajectory`` cuts every column to the
  ``T`` torques).

On those rows (``n = T``; ``dt = diff(T)``; sums over joints, the unactuated one's torque 0):

- ``swingup_time``: ``T[i]`` for the first row ``i >= 1`` of the final unbroken run of "up" rows
  ending at row ``n - 2``: the reference's loop runs ``i = n-2, ..., 1`` and never reads the last
  row (nor row 0). ``T[n-1]`` if row ``n - 2`` is not up; ``inf`` if ``T[-1] < 0.99 t_final``
  (an episode that ended early). ``success``: ``swingup_time < T[-1]``.
- ``max_tau``: ``max |U|`` over all ``n`` torques.
- ``energy``: ``sum_{i < n-1} |(X_q[i+1] - X_q[i]) U[i]|``: the position increment between rows
  times the torque of the first row (no ``dt``); on v1 that is the increment of step ``k + 1``
  times ``u_k``, one step apart.
- ``integ_tau``: ``sum_{i < n-1} |U[i]| dt_i``; ``tau_cost``: ``sum_{i < n-1} U[i]^2 dt_i``
  (``R = I``): ``T - 1`` torques, the last one dropped.
- ``tau_smoothness``: ``std(diff(U))`` over all ``n`` torques (population std), per joint, summed
  (0 for fewer than two torques).
- ``velocity_cost``: ``sum_{i < n-1} |X_dq[i]|^2 dt_i`` (``Q = I``).

"Up": the end-effector height above the shoulder pivot, ``-(l1 cos q1 + l2 cos(q1 + q2))``,
strictly above ``0.9 (l1 + l2)``. Scores (``success`` in {0, 1}):

- v1: ``S = success * (1 - sum_i w_i c_i / n_i)`` with :data:`V1_WEIGHTS` and
  :data:`V1_NORMALISERS` (design A.0 / model 2.0).
- v2: ``S = success * (1 - 1/5 sum_i tanh(pi c_i / n_i))`` over the five criteria of
  :data:`V2_NORMALISERS` (design C.1 / model 1.0).

Re-scored this way, the 15 published CSVs give their published scores (``scores.csv`` beside
each, to full precision) to 8.9e-16 (``tests/test_realaigym_reference.py`` re-scores the ones
committed under ``evaluation/realaigym_reference/``). The way this
module scored before (every step paired ``(x_k -> x_{k+1}, u_k)``, all ``T`` velocities and
torques in the sums, "up" read at every sample including the final one) gives, on the same
episodes (the CSV rows plus the state each board leaves out), scores off by up to 9.0e-5 on
v1 (iLQR MPC; all of it the energy, whose v1 pairing is one step apart) and 1.4e-7 on v2,
none enough to change the 3 decimals the boards publish.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from fuzzygym.controllers.adapter import EpisodeTrace

UP_FRACTION = 0.9
# The boards' t_final (leaderboard_scores' default; sim_parameters.py's t_final = 10.0): an
# episode whose last row is before 0.99 t_final fails.
BOARD_T_FINAL = 10.0
VERSIONS = ("v1", "v2")
# The robustness_v2 board's categories, as its CSV's columns (percent of runs that succeed).
ROBUSTNESS_CATEGORIES = (
    "model",
    "velocity_noise",
    "torque_noise",
    "torque_step_response",
    "time_delay",
    "perturbations",
)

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

LEADERBOARD_REPO = "dfki-ric-underactuated-lab/real_ai_gym_leaderboard"
LEADERBOARD_COMMIT = "81ea5bc877d4371d6d938b711a27e0c3fbb923f2"


@dataclass(frozen=True)
class PublishedBoard:
    """One published RealAIGym Pendubot board as data, with its source: ``file`` of ``repo`` at
    ``commit``; ``design`` is the plant its entries ran on. ``entries`` in the file's order,
    each the controller's name as the board prints it, its ``username``, its data ``folder`` in
    ``repo`` and the board's numbers as printed (criteria keyed as :data:`CRITERIA`, in the
    file's units and rounding; a robustness board's categories in %; ``score``)."""

    title: str
    design: str
    file: str
    entries: tuple[Mapping[str, Any], ...]
    repo: str = LEADERBOARD_REPO
    commit: str = LEADERBOARD_COMMIT

    def scores(self) -> dict[str, float]:
        """Controller name -> published score."""
        return {entry["controller"]: entry["score"] for entry in self.entries}


def _entries(folder: str, columns: Sequence[str], rows: Sequence[tuple]) -> tuple[dict[str, Any], ...]:
    """Board entries from ``(controller, username, data folder, *numbers)`` rows: the numbers
    keyed by ``columns``, the folder under ``folder``."""
    return tuple(
        {
            "controller": name,
            "username": user,
            "folder": folder + sub,
            **dict(zip(columns, numbers, strict=True)),
        }
        for name, user, sub, *numbers in rows
    )


# Each board's rows as its CSV lists them: controller, username, data folder, then its numbers.
_V1_ROWS = (  # CRITERIA, then score
    (
        "iLQR MPC stabilization",
        "fwiebe",
        "ilqr_ilqrmpc_lqr",
        4.19,
        1.75,
        9.14,
        2.8,
        2.04,
        0.019,
        136.95,
        0.845,
    ),
    ("SAC LQR", "chiniklas", "sac_lqr", 0.66, 5.0, 9.29, 2.14, 8.51, 0.174, 44.99, 0.876),
    ("iLQR Riccati Gains", "fwiebe", "ilqr_riccati_lqr", 4.2, 1.66, 9.06, 2.64, 1.97, 0.008, 137.2, 0.847),
    ("mcpilco", "turcato-niccolo", "mcpilco", 1.43, 2.4, 12.67, 3.48, 7.77, 0.07, 94.68, 0.891),
    ("Energy PFL", "fwiebe", "pflcol_lqr", 4.8, 3.0, 53.75, 12.28, 33.06, 0.136, 870.16, 0.594),
    ("DQN LQR", "theovincent", "dqn_lqr", 1.95, 5.0, 14.44, 5.92, 25.44, 1.452, 34.79, 0.815),
    ("iLQR MPC", "fwiebe", "ilqrfree", 0.65, 6.0, 9.98, 2.39, 10.56, 0.026, 44.16, 0.861),
    ("TVLQR", "fwiebe", "ilqr_tvlqr_lqr", 4.2, 2.82, 9.06, 2.57, 2.0, 0.031, 137.31, 0.827),
)
_V2_ROWS = (  # V2_NORMALISERS' criteria, then score
    ("mcpilco", "turcato-niccolo", "mcpilco", 1.14, 8.35, 2.42, 0.054, 114.26, 0.48),
    ("History SAC", "tfaust", "history_sac", 1.15, 7.67, 2.36, 0.007, 62.07, 0.682),
    ("AR-EAPO", "rnilva", "ar_eapo", 1.15, 7.72, 2.43, 0.01, 64.33, 0.659),
    ("iLQR Riccati Gains", "fwiebe", "ilqr_riccati_lqr", 4.13, 9.53, 1.25, 0.005, 211.34, 0.536),
    ("evolsac", "AlbertoSinigaglia", "evolsac", 0.71, 9.83, 4.37, 0.014, 58.15, 0.596),
    ("TVLQR", "fwiebe", "ilqr_tvlqr_lqr", 4.13, 9.53, 1.26, 0.007, 211.12, 0.526),
    ("iLQR MPC stabilization", "fwiebe", "ilqr_ilqrmpc_lqr", 4.12, 9.91, 1.77, 0.083, 211.98, 0.353),
)
_ROBUSTNESS_V2_ROWS = (  # ROBUSTNESS_CATEGORIES (%), then score
    ("mcpilco", "turcato-niccolo", "mcpilco", 24.8, 76.2, 61.9, 95.2, 28.6, 82.0, 0.614),
    ("History SAC", "tfaust", "history_sac", 68.1, 47.6, 100.0, 100.0, 100.0, 46.0, 0.77),
    ("AR-EAPO", "rnilva", "ar_eapo", 87.6, 81.0, 100.0, 100.0, 81.0, 98.0, 0.913),
    ("iLQR Riccati Gains", "fwiebe", "ilqr_riccati_lqr", 5.2, 38.1, 9.5, 85.7, 14.3, 0.0, 0.255),
    ("evolsac", "AlbertoSinigaglia", "evolsac", 75.2, 57.1, 100.0, 100.0, 71.4, 68.0, 0.786),
    ("TVLQR", "fwiebe", "ilqr_tvlqr_lqr", 62.9, 90.5, 100.0, 100.0, 42.9, 64.0, 0.767),
    ("iLQR MPC stabilization", "fwiebe", "ilqr_ilqrmpc_lqr", 31.9, 90.5, 100.0, 100.0, 38.1, 44.0, 0.674),
)
_ROBUSTNESS_V1_ROWS = (  # ROBUSTNESS_CATEGORIES[:5] (%), then score
    ("iLQR MPC stabilization", "fwiebe", "ilqr_ilqrmpc_lqr", 44.3, 100.0, 100.0, 100.0, 85.7, 0.86),
    ("SAC LQR", "chiniklas", "sac_lqr", 71.9, 100.0, 100.0, 100.0, 76.2, 0.896),
    ("iLQR Riccati Gains", "fwiebe", "ilqr_riccati_lqr", 10.5, 100.0, 61.9, 90.5, 33.3, 0.592),
    ("mcpilco", "turcato-niccolo", "mcpilco", 45.2, 90.5, 100.0, 100.0, 90.5, 0.852),
    ("Energy PFL", "fwiebe", "pflcol_lqr", 11.0, 9.5, 9.5, 9.5, 19.0, 0.117),
    ("DQN LQR", "theovincent", "dqn_lqr", 17.6, 4.8, 9.5, 52.4, 28.6, 0.226),
    ("iLQR MPC", "fwiebe", "ilqrfree", 19.0, 4.8, 4.8, 61.9, 9.5, 0.2),
    ("TVLQR", "fwiebe", "ilqr_tvlqr_lqr", 75.2, 100.0, 100.0, 100.0, 100.0, 0.95),
)
PUBLISHED_BOARDS: dict[str, PublishedBoard] = {
    "v1": PublishedBoard(
        title="Pendubot simulation performance leaderboard v1 (archived)",
        design="A.0 / model 2.0",
        file="archived_leaderboards/pendubot_simulation_performance_leaderboard_v1.csv",
        entries=_entries("data/pendubot/simulation/", (*CRITERIA, "score"), _V1_ROWS),
    ),
    "v2": PublishedBoard(
        title="Pendubot simulation performance leaderboard v2",
        design="C.1 / model 1.0",
        file="leaderboards/pendubot_simulation_performance_leaderboard_v2.csv",
        entries=_entries("data/pendubot/simulation_v2/", (*V2_NORMALISERS, "score"), _V2_ROWS),
    ),
    "robustness_v2": PublishedBoard(
        title="Pendubot simulation robustness leaderboard v2",
        design="C.1 / model 1.0",
        file="leaderboards/pendubot_simulation_robustness_leaderboard_v2.csv",
        entries=_entries(
            "data/pendubot/robustness_v2/", (*ROBUSTNESS_CATEGORIES, "score"), _ROBUSTNESS_V2_ROWS
        ),
    ),
    "robustness_v1": PublishedBoard(
        title="Pendubot simulation robustness leaderboard v1 (archived)",
        design="A.0 / model 2.0",
        file="archived_leaderboards/pendubot_simulation_robustness_leaderboard_v1.csv",
        entries=_entries(
            "data/pendubot/robustness/", (*ROBUSTNESS_CATEGORIES[:5], "score"), _ROBUSTNESS_V1_ROWS
        ),
    ),
}
"""The published RealAIGym Pendubot simulation boards, complete: the performance boards v1 (on
A.0) and v2 (on C.1), the robustness_v2 board (on C.1) and the archived robustness_v1 board (on
A.0; both protocols are :mod:`fuzzygym.evaluation.realaigym_robustness`'s)."""

PUBLISHED_SCORES: dict[str, dict[str, float]] = {
    version: PUBLISHED_BOARDS[version].scores() for version in VERSIONS
}
"""Per performance board (``v1``, ``v2``), controller -> published score: what the leaderboard
pages rank our rows among (:data:`PUBLISHED_BOARDS` has their sources and criteria)."""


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


def _version(version: str) -> str:
    if version not in VERSIONS:
        raise ValueError(f"board version {version!r} is not one of {VERSIONS}")
    return version


def _arrays(trace: EpisodeTrace) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``time`` ``(T+1,)``, ``state`` ``(T+1, 2 n_dof)``, ``torque`` ``(T, n_act)`` of a trace of
    at least one control period, checked."""
    time = np.asarray(trace.time, dtype=np.float64)
    state = np.asarray(trace.state, dtype=np.float64)
    if time.ndim != 1 or len(time) < 2 or state.shape[0] != len(time) or state.ndim != 2:
        raise ValueError(
            f"an episode of time {time.shape} and state {state.shape} is not one of T >= 1 control"
            " periods: time (T+1,), state (T+1, 2 n_dof)"
        )
    torque = np.asarray(trace.torque, dtype=np.float64).reshape(len(time) - 1, -1)
    return time, state, torque


# The rows of an episode's samples ``t_0 .. t_T``, ``x_0 .. x_T`` that each board's CSV holds
# (module docstring): v1 from the first step's end to the final state, v2 up to the last step's start.
BOARD_ROWS = {"v1": slice(1, None), "v2": slice(None, -1)}


def board_samples(trace: EpisodeTrace, version: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The episode as board ``version``'s CSV holds it (module docstring): ``(T, X, U)`` with
    ``T`` ``(n,)`` s, ``X`` ``(n, 2 n_dof)`` (rad, rad/s) and ``U`` ``(n, n_dof)`` N m, one torque
    column per joint (the actuated joints first, as the Pendubot drives joint 1; the others 0)."""
    time, state, torque = _arrays(trace)
    rows = BOARD_ROWS[_version(version)]
    padded = np.zeros((len(torque), state.shape[1] // 2))
    padded[:, : torque.shape[1]] = torque
    return time[rows], state[rows], padded


def criteria(
    time: np.ndarray, state: np.ndarray, torque: np.ndarray, params: Any, t_final: float = BOARD_T_FINAL
) -> dict[str, float]:
    """The reference's seven criteria and ``success`` (0/1) of one board CSV's rows: ``time``
    ``(n,)`` s, ``state`` ``(n, 2 n_dof)``, ``torque`` ``(n, n_dof)`` N m (as
    :func:`board_samples` gives them, or as a published ``sim_swingup.csv`` has them)."""
    time = np.asarray(time, dtype=np.float64)
    state = np.asarray(state, dtype=np.float64)
    torque = np.asarray(torque, dtype=np.float64)
    if not (time.ndim == 1 and len(time) >= 1 and state.shape[:1] == torque.shape[:1] == time.shape):
        raise ValueError(
            f"time {time.shape}, state {state.shape} and torque {torque.shape} must have the same n >= 1 rows"
        )
    columns = _criteria(
        time[None].copy(), state.T[None].copy(), torque.T[None].copy(), np.array([_lengths(params)]), t_final
    )
    return {name: values[0] for name, values in columns.items()}


def _criteria(
    time: np.ndarray, state: np.ndarray, torque: np.ndarray, lengths: np.ndarray, t_final: float
) -> dict[str, list[float]]:
    """:func:`criteria` of ``N`` CSVs of ``n`` rows at once, time on the last, contiguous axis:
    ``time`` ``(N, n)``, ``state`` ``(N, 2 n_dof, n)``, ``torque`` ``(N, n_dof, n)``, ``lengths``
    ``(N, 2)``. Every sum runs along one episode's contiguous rows, per joint, the joints added
    in order, as the reference's 1-D sums do; so an episode's criteria do not depend on which
    others are stacked with it (tests)."""
    n_dof, n = torque.shape[1], time.shape[1]
    dt = np.diff(time, axis=1)
    l1, l2 = lengths[:, :1], lengths[:, 1:]
    q1, q2 = state[:, 0], state[:, 1]
    up = -(l1 * np.cos(q1) + l2 * np.cos(q1 + q2)) > UP_FRACTION * (l1 + l2)  # is_up
    # get_swingup_time: time_index = n - 1; for i in n-2 .. 1: if up[i]: time_index = i, else stop
    read = up[:, 1 : n - 1]
    index = np.full(len(time), n - 1)
    if read.shape[1]:
        down = ~read
        last_down = read.shape[1] - 1 - down[:, ::-1].argmax(axis=1)
        first_of_run = np.where(down.any(axis=1), last_down + 1, 0) + 1
        index = np.where(read[:, -1], first_of_run, n - 1)
    swingup_time = np.where(time[:, -1] < 0.99 * t_final, np.inf, time[np.arange(len(time)), index])
    energy = integ_tau = tau_cost = tau_smoothness = velocity_cost = np.zeros(len(time))
    for j in range(n_dof):
        u, v = torque[:, j], state[:, n_dof + j, :-1]
        energy = energy + np.abs(np.diff(state[:, j], axis=1) * u[:, :-1]).sum(axis=1)
        integ_tau = integ_tau + (np.abs(u[:, :-1]) * dt).sum(axis=1)
        tau_cost = tau_cost + (u[:, :-1] * u[:, :-1] * dt).sum(axis=1)
        if n >= 2:
            tau_smoothness = tau_smoothness + np.diff(u, axis=1).std(axis=1)
        velocity_cost = velocity_cost + (v * v * dt).sum(axis=1)
    columns = {
        "swingup_time": swingup_time,
        "max_tau": np.abs(torque).max(axis=(1, 2)),
        "energy": energy,
        "integ_tau": integ_tau,
        "tau_cost": tau_cost,
        "tau_smoothness": tau_smoothness,
        "velocity_cost": velocity_cost,
        "success": (swingup_time < time[:, -1]).astype(np.float64),
    }
    return {name: values.tolist() for name, values in columns.items()}


def score_v1(criteria: Mapping[str, float], success: bool) -> float:
    """``success * (1 - sum w_i c_i / n_i)``, the terms added in :data:`V1_WEIGHTS` order as the
    reference writes them."""
    if not success:
        return 0.0
    return float(1.0 - sum(V1_WEIGHTS[k] * criteria[k] / V1_NORMALISERS[k] for k in V1_WEIGHTS))


def score_v2(criteria: Mapping[str, float], success: bool) -> float:
    """``success * (1 - 1/5 sum tanh(pi c_i / n_i))`` with the reference's ``np.tanh`` and its
    ``1.0 / 5 * (...)``."""
    if not success:
        return 0.0
    total = sum(float(np.tanh(np.pi * criteria[k] / n)) for k, n in V2_NORMALISERS.items())
    return float(1.0 - 1.0 / len(V2_NORMALISERS) * total)


SCORE = {"v1": score_v1, "v2": score_v2}


def _result(per_board: Mapping[str, Mapping[str, float]]) -> dict[str, float]:
    """One flat record: each board's criteria and success as ``<name>_<version>``, then its
    score as ``score_<version>``."""
    result: dict[str, float] = {}
    for version, values in per_board.items():
        result.update({f"{name}_{version}": value for name, value in values.items()})
    for version, values in per_board.items():
        result[f"score_{version}"] = SCORE[version](values, bool(values["success"]))
    return result


def scores(trace: EpisodeTrace, params: Any, t_final: float = BOARD_T_FINAL) -> dict[str, float]:
    """Both boards' criteria, ``success`` (0/1) and scores of one episode, each computed on the
    rows that board's CSV would hold (:func:`board_samples`): ``swingup_time_v1`` ...
    ``success_v1``, ``swingup_time_v2`` ... ``success_v2``, then ``score_v1`` and ``score_v2``.

    ``params``: the episode's plant parameters (a ``RealAIGymPendubotParams`` such as
    ``task.plant_params()`` or a mapping with ``l1`` and ``l2``). Each board uses its own design
    (A.0 for v1, C.1 for v2): only the score of the board whose plant ran the episode is a board
    entry (``TaskSpec.peer_scores`` names it). ``t_final``: the boards' 10 s (an episode that
    ends before 0.99 of it fails).
    """
    return _result(
        {version: criteria(*board_samples(trace, version), params, t_final) for version in VERSIONS}
    )


CHUNK = 64  # episodes per pass of scores_many


def scores_many(
    traces: Sequence[EpisodeTrace], params: Any, t_final: float = BOARD_T_FINAL
) -> list[dict[str, float]]:
    """``[scores(trace, params) for trace in traces]``, to the bit, computed for many at once.

    ``params``: one plant-parameter record (or mapping) for every episode, or a sequence of them,
    one per episode. The episodes are grouped by shape and each group's criteria taken by
    :func:`_criteria` over it, the very code :func:`scores` runs on one (tests).
    """
    traces = list(traces)
    if isinstance(params, Mapping) or hasattr(params, "l1"):
        per_trace = [params] * len(traces)
    else:
        per_trace = list(params)
        if len(per_trace) != len(traces):
            raise ValueError(f"{len(per_trace)} plant-parameter sets for {len(traces)} episodes")
    lengths = [_lengths(p) for p in per_trace]
    samples = [{version: board_samples(trace, version) for version in VERSIONS} for trace in traces]
    groups: dict[tuple, list[int]] = {}  # stacked together: the same shapes
    for i, trace in enumerate(traces):
        groups.setdefault((np.shape(trace.time), np.shape(trace.state), np.shape(trace.torque)), []).append(i)
    results: list[dict[str, float]] = [{} for _ in traces]
    for rows in groups.values():
        for start in range(0, len(rows), CHUNK):
            chunk = rows[start : start + CHUNK]
            per_board = {}
            for version in VERSIONS:
                # as criteria lays out one episode: time on the last, contiguous axis
                time, state, torque = (np.stack([samples[i][version][k].T for i in chunk]) for k in range(3))
                per_board[version] = _criteria(
                    time, state, torque, np.array([lengths[i] for i in chunk]), t_final
                )
            for position, i in enumerate(chunk):
                results[i] = _result(
                    {
                        version: {name: column[position] for name, column in columns.items()}
                        for version, columns in per_board.items()
                    }
                )
    return results
