"""Re-check a tuned set in the RealAIGym reference's own simulation and scoring, re-implemented.

    python scripts/realaigym_recheck.py --task realaigym-pendubot-a0        # v1 board, design A.0
    python scripts/realaigym_recheck.py --task realaigym-pendubot           # v2 board, design C.1
    python scripts/realaigym_recheck.py --task realaigym-pendubot --params my.yaml --json

The episode is simulated twice and the two scores printed side by side:

1. **fuzzygym**: the task's environment (:class:`fuzzygym.envs.env.FuzzyGymEnv`, float32
   observations) scored by :func:`fuzzygym.evaluation.realaigym.scores` on the board's rows;
2. **reference**: this file's independent re-implementation of ``dfki-ric-underactuated-lab/
   double_pendulum`` (at 1e8544e), written from its sources, importing nothing of fuzzygym's
   plant, integrator or scoring:

   - the plant of ``model/symbolic_plant.py`` (``SymbolicDoublePendulum``, formulas
     "UnderactuatedLecture"): ``M``, ``C``, ``G``, ``F`` as there, ``forward_dynamics`` =
     ``inv(M) (B u - C q' + G - F)`` with ``B = I`` (the constructor's default torque limit,
     not the model's, picks ``B``) and the parameters of the board's ``sim_parameters.py``: the
     design's ``model_parameters.yml`` (copied below, exactly) with ``Ir``, ``b``, ``cf`` zero and
     the torque limit ``[6, 0]``;
   - the loop of ``simulation/simulation.py`` (``Simulator.simulate``): ``while t < tf``, the
     controller reads the float64 state (no noise, no delay: ``C = I``, ``D = 0``), the applied
     torque is ``last + 1.0 (u - last)`` clipped to ``[-6, 6]`` and ``[0, 0]``, one RK4 step
     ``x + dt (k1 + 2 (k2 + k3) + k4) / 6``, ``t += dt``, and the record ``(t, x, u)``;
   - the CSV of ``utils/csv_trajectory.py`` (``save_trajectory(T, X_meas=X, U_con=U)`` cuts every
     column to the ``N`` torques: rows ``(t_k, x_k, u_k)``, ``k < N``);
   - the criteria and scores of ``analysis/leaderboard.py`` (``get_swingup_time`` by height,
     ``get_max_tau``, ``get_energy``, ``get_integrated_torque``, ``get_torque_cost``,
     ``get_tau_smoothness``, ``get_velocity_cost``; ``leaderboard_scores`` v1 and v2 with the
     weights and normalisers of the boards' ``calculate_leaderboard_score.py``).

   The published v1 board's CSVs pair each torque with the state *after* its step (rows
   ``(t_{k+1}, x_{k+1}, u_k)``, see :mod:`fuzzygym.evaluation.realaigym`), unlike the current
   ``save_trajectory``; on the v1 task both pairings are scored ("reference, published rows").

Only the controller is fuzzygym's (it is what is being checked). The two simulations differ in
the plant's floating-point evaluation (sympy's expression order, a matrix inverse) and in the
observation's precision (float32 in the environment, float64 in the reference), so a chaotic
swing-up can part; a difference in the third decimal says the tuned set is fragile.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import realaigym

# The reference's data/system_identification/identified_parameters/design_*/model_*/model_parameters.yml
# (at 1e8544e), as its simulation boards load them; sim_parameters.py then sets Ir, b, cf to zero.
REFERENCE_PARAMETERS: dict[str, dict[str, Any]] = {
    "A.0": {  # design_A.0/model_2.0: the v1 board
        "m": (0.5593806151425046, 0.6043459469186889),
        "l": (0.3, 0.2),
        "r": (0.3, 0.18377686083653508),
        "I": (0.053470810264216295, 0.02392374528789766),
        "g": 9.81,
        "gr": 6.0,
    },
    "C.1": {  # design_C.1/model_1.0: the v2 board
        "m": (0.5234602302310271, 0.6255677234174437),
        "l": (0.2, 0.3),
        "r": (0.2, 0.25569305436052964),
        "I": (0.031887199591513114, 0.05086984812807257),
        "g": 9.81,
        "gr": 6.0,
    },
}
BOARDS = {  # task -> (design, board version)
    "realaigym-pendubot-a0": ("A.0", "v1"),
    "realaigym-pendubot": ("C.1", "v2"),
}
TORQUE_LIMIT = (6.0, 0.0)
DT, T0, T_FINAL = 0.002, 0.0, 10.0
X0 = (0.0, 0.0, 0.0, 0.0)
GOAL = (math.pi, 0.0)
# leaderboard/pendubot/simulation_v1|v2/calculate_leaderboard_score.py
V1_WEIGHTS = {
    "swingup_time": 0.2,
    "max_tau": 0.1,
    "energy": 0.1,
    "integ_tau": 0.1,
    "tau_cost": 0.1,
    "tau_smoothness": 0.2,
    "velocity_cost": 0.2,
}
V1_NORMALIZE = {
    "swingup_time": 10.0,
    "max_tau": 6.0,
    "energy": 100.0,
    "integ_tau": 60.0,
    "tau_cost": 360.0,
    "tau_smoothness": 12.0,
    "velocity_cost": 1000,
}
V2_WEIGHTS = {
    "swingup_time": 1.0,
    "max_tau": 0.0,
    "energy": 1.0,
    "integ_tau": 0.0,
    "tau_cost": 1.0,
    "tau_smoothness": 1.0,
    "velocity_cost": 1.0,
}
V2_NORMALIZE = {
    "swingup_time": 20.0,
    "max_tau": 1.0,
    "energy": 60.0,
    "integ_tau": 1.0,
    "tau_cost": 20.0,
    "tau_smoothness": 0.1,
    "velocity_cost": 400,
}
CRITERIA = ("swingup_time", "max_tau", "energy", "integ_tau", "tau_cost", "tau_smoothness", "velocity_cost")


class ReferencePlant:
    """``SymbolicDoublePendulum``'s dynamics (formulas "UnderactuatedLecture") with ``Ir``,
    ``b``, ``cf`` zero, evaluated term by term as its matrices read."""

    def __init__(self, design: str):
        p = REFERENCE_PARAMETERS[design]
        self.m1, self.m2 = p["m"]
        self.l1, self.l2 = p["l"]
        self.r1, self.r2 = p["r"]
        self.I1, self.I2 = p["I"]
        self.g, self.gr = p["g"], p["gr"]
        self.Ir = 0.0
        self.b = (0.0, 0.0)
        self.cf = (0.0, 0.0)
        self.B = np.array([[1, 0], [0, 1]])

    def mass_matrix(self, x):
        c2 = math.cos(x[1])
        m11 = (
            self.I1
            + self.I2
            + self.m2 * self.l1**2.0
            + 2 * self.m2 * self.l1 * self.r2 * c2
            + self.gr**2.0 * self.Ir
            + self.Ir
        )
        m12 = self.I2 + self.m2 * self.l1 * self.r2 * c2 - self.gr * self.Ir
        m22 = self.I2 + self.gr**2.0 * self.Ir
        return np.array([[m11, m12], [m12, m22]], dtype=float)

    def coriolis_matrix(self, x):
        s2 = math.sin(x[1])
        k = self.m2 * self.l1 * self.r2 * s2
        return np.array([[-2 * k * x[3], -k * x[3]], [k * x[2], 0.0]], dtype=float)

    def gravity_vector(self, x):
        s1, s12 = math.sin(x[0]), math.sin(x[0] + x[1])
        g1 = -self.m1 * self.g * self.r1 * s1 - self.m2 * self.g * (self.l1 * s1 + self.r2 * s12)
        g2 = -self.m2 * self.g * self.r2 * s12
        return np.array([g1, g2], dtype=float)

    def coulomb_vector(self, x):
        f1 = self.b[0] * x[2] + self.cf[0] * math.atan(100 * x[2])
        f2 = self.b[1] * x[3] + self.cf[1] * math.atan(100 * x[3])
        return np.array([f1, f2], dtype=float)

    def rhs(self, t, x, u):
        vel = np.copy(x[2:])
        minv = np.linalg.inv(self.mass_matrix(x))
        force = np.dot(self.B, u) - np.dot(self.coriolis_matrix(x), vel) + self.gravity_vector(x)
        force = force - self.coulomb_vector(x)
        accn = minv.dot(force)
        return np.array([x[2], x[3], accn[0], accn[1]])

    def forward_kinematics(self, pos):
        ee1_y = -self.l1 * np.cos(pos[0])
        ee2_y = ee1_y - self.l2 * np.cos(pos[0] + pos[1])
        return ee2_y


def simulate(plant: ReferencePlant, control) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``Simulator.simulate`` with the leaderboard's settings: ``(T, X, U)`` as recorded
    (``N + 1`` times and states, ``N`` applied torques). ``control(x, t)`` returns ``(2,)``."""
    t, x = T0, np.array(X0, dtype=float)
    t_values, x_values = [t], [list(x)]
    tau_values: list[list[float]] = []
    while t < T_FINAL:
        x_meas = np.copy(x)
        u = np.asarray(control(x_meas, t), dtype=float)
        last = np.asarray(tau_values[-1]) if tau_values else np.zeros(2)
        nu = last + 1.0 * (u - last)
        nu[0] = np.clip(nu[0], -TORQUE_LIMIT[0], TORQUE_LIMIT[0])
        nu[1] = np.clip(nu[1], -TORQUE_LIMIT[1], TORQUE_LIMIT[1])
        k1 = plant.rhs(t, x, nu)
        k2 = plant.rhs(t + 0.5 * DT, x + 0.5 * DT * k1, nu)
        k3 = plant.rhs(t + 0.5 * DT, x + 0.5 * DT * k2, nu)
        k4 = plant.rhs(t + DT, x + DT * k3, nu)
        x = np.add(x, DT * ((k1 + 2.0 * (k2 + k3) + k4) / 6.0), casting="unsafe")
        t += DT
        t_values.append(t)
        x_values.append(list(x))
        tau_values.append(list(nu))
    return np.asarray(t_values), np.asarray(x_values), np.asarray(tau_values)


def csv_rows(T, X, U, published_v1: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The rows a board's CSV keeps: ``save_trajectory`` cuts to the ``N`` torques,
    ``(t_k, x_k, u_k)``; the published v1 CSVs hold ``(t_{k+1}, x_{k+1}, u_k)``."""
    n = len(U)
    if published_v1:
        return T[1 : n + 1], X[1 : n + 1], U
    return T[:n], X[:n], U


def reference_criteria(T, X, U, plant: ReferencePlant) -> dict[str, float]:
    """``leaderboard_scores``' criteria of one CSV's rows (height method, has_to_stay)."""
    if T[-1] < 0.99 * T_FINAL:
        swingup_time = np.inf
    else:
        ee_y = plant.forward_kinematics(X.T[:2])
        up = np.where(ee_y > 0.9 * (plant.l1 + plant.l2), True, False)
        time_index = len(T) - 1
        for i in range(len(up) - 2, 0, -1):
            if up[i]:
                time_index = i
            else:
                break
        swingup_time = T[time_index]
    delta_t = np.diff(T)
    energy = np.sum(np.abs(np.diff(X.T[0]) * U.T[0][:-1])) + np.sum(np.abs(np.diff(X.T[1]) * U.T[1][:-1]))
    integ = np.sum(np.abs(U.T[0][:-1]) * delta_t) + np.sum(np.abs(U.T[1][:-1]) * delta_t)
    r = np.diag([1.0, 1.0])
    tau_cost = np.einsum("ij, i, jk, ik", U[:-1], delta_t, r, U[:-1])
    smooth = np.std(np.diff(U.T[0])) + np.std(np.diff(U.T[1]))
    v = X.T[2:].T
    velocity_cost = np.einsum("ij, i, jk, ik", v[:-1], delta_t, r, v[:-1])
    values = {
        "swingup_time": swingup_time,
        "max_tau": np.max(np.abs(U)),
        "energy": energy,
        "integ_tau": integ,
        "tau_cost": tau_cost,
        "tau_smoothness": smooth,
        "velocity_cost": velocity_cost,
    }
    result = {k: float(v) for k, v in values.items()}
    result["success"] = float(int(swingup_time < T[-1]))
    return result


def reference_score(c: dict[str, float], version: str) -> float:
    """``leaderboard_scores``' v1 or v2 formula."""
    if version == "v1":
        w, n = V1_WEIGHTS, V1_NORMALIZE
        return float(c["success"] * (1.0 - sum(w[k] * c[k] / n[k] for k in CRITERIA)))
    w, n = V2_WEIGHTS, V2_NORMALIZE
    nonzero = sum(1 for k in w if w[k] != 0.0)
    total = sum(np.tanh(np.pi * w[k] * c[k] / n[k]) for k in CRITERIA)
    return float(c["success"] * (1.0 - 1.0 / nonzero * total))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="realaigym_recheck.py", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--task", default="realaigym-pendubot-a0", help=f"one of {sorted(BOARDS)}")
    parser.add_argument(
        "--controller", default="pendubot-fuzzy", help="controller name (default: %(default)s)"
    )
    parser.add_argument(
        "--params", default=None, help="parameter file (default: tuned/<task>/<controller>.yaml), or paper"
    )
    parser.add_argument("--json", action="store_true", help="print a machine-readable result")
    return parser


def recheck(task_name: str, controller_name: str, params) -> dict:
    """Both simulations' criteria and board score (module docstring)."""
    from fuzzygym import controllers

    if task_name not in BOARDS:
        raise ValueError(f"task {task_name!r} is not a RealAIGym board task; choose one of {sorted(BOARDS)}")
    design, version = BOARDS[task_name]
    task = get_task(task_name)
    ctrl = controllers.make(controller_name, task, params)
    trace = controllers.run_episode(ctrl, FuzzyGymEnv(task), seed=0)
    ours = realaigym.scores(trace, task.plant_params())
    fuzzygym = {k: float(ours[f"{k}_{version}"]) for k in (*CRITERIA, "success")}
    fuzzygym["score"] = float(ours[f"score_{version}"])

    plant = ReferencePlant(design)
    reference_ctrl = controllers.make(controller_name, task, params)
    reference_ctrl.reset(seed=0)
    goal = np.array([*GOAL, 0.0, 0.0])

    def control(x, t):
        observation = np.concatenate([x, goal])  # float64, as the reference hands it over
        return np.array([float(reference_ctrl.act(observation)[0]), 0.0])

    T, X, U = simulate(plant, control)
    layouts = {"reference": False}
    if version == "v1":
        layouts["reference, published rows"] = True
    result: dict[str, Any] = {"task": task_name, "design": design, "board": version, "fuzzygym": fuzzygym}
    for label, published in layouts.items():
        c = reference_criteria(*csv_rows(T, X, U, published), plant)
        c["score"] = reference_score(c, version)
        result[label] = c
    n = min(len(trace.time), len(T))
    result["max_state_difference"] = float(np.abs(trace.state[:n] - X[:n]).max())
    result["steps"] = {"fuzzygym": len(trace.torque), "reference": len(U)}
    return result


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    params = args.params
    if params is None:
        params = str(Path(__file__).resolve().parents[2] / "tuned" / args.task / f"{args.controller}.yaml")
    try:
        if args.task not in BOARDS:
            raise ValueError(
                f"task {args.task!r} is not a RealAIGym board task; choose one of {sorted(BOARDS)}"
            )
        from fuzzygym.controllers.base import load_parameter_file

        values = {} if params == "paper" else load_parameter_file(params)
        result = recheck(args.task, args.controller, values)
    except ValueError as error:
        print(f"realaigym_recheck.py: error: {error}", file=sys.stderr)
        return 2
    result["params"] = params
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    columns = [k for k in result if k in ("fuzzygym", "reference", "reference, published rows")]
    print(f"{args.task} (design {result['design']}, board {result['board']}), params {params}")
    print(f"{'':16}" + "".join(f"{c:>28}" for c in columns))
    for key in (*CRITERIA, "success", "score"):
        print(f"{key:16}" + "".join(f"{result[c][key]:>28.12g}" for c in columns))
    print(
        f"steps: {result['steps']}; largest state difference over the episode"
        f" {result['max_state_difference']:.3g}"
    )
    return 0
