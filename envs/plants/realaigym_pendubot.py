"""The RealAIGym / AI Olympics Pendubot (the public ``double_pendulum`` project), so that results
sit beside that benchmark's published leaderboard. ``q = 0`` hangs straight down; the goal is
``(pi, 0)``. Motor on joint 1::

    M11 = I1 + I2 + m2 l1^2 + 2 m2 l1 r2 cos q2 + gr^2 Ir + Ir
    M12 = I2 + m2 l1 r2 cos q2 - gr Ir          M22 = I2 + gr^2 Ir
    C   = [[-2 m2 l1 r2 s2 q2', -m2 l1 r2 s2 q2'], [m2 l1 r2 s2 q1', 0]]
    G   = [-g m1 r1 s1 - g m2 (l1 s1 + r2 s12), -g m2 r2 s12]
    F_i = b_i q_i' + cf_i atan(100 q_i')
    q'' = M^-1 ([u, 0] - C q' + G - F)

Parameters are the reference's own, to the last digit: :data:`IDENTIFIED` copies
``data/system_identification/identified_parameters/design_*/model_*/model_parameters.yml`` of
``dfki-ric-underactuated-lab/double_pendulum`` (commit 1e8544e). The simulation boards load
that file and then zero the motor inertia, the damping and the Coulomb friction
(``leaderboard/pendubot/simulation_v1/sim_parameters.py`` and ``simulation_v2/...``:
``set_motor_inertia(0.0)``, ``set_damping([0, 0])``, ``set_cfric([0, 0])``; with ``Ir = 0`` the gear
ratio ``gr = 6`` has no effect) and limit the torque to ``[6, 0]`` N m (the task's
``torque_limit``; the file's ``tl = 10`` N m is the hardware's). The presets are those board
plants (:data:`SIMULATION_BOARD`): ``"C.1"`` (design C.1 / model 1.0, the v2 board; also the
defaults) and ``"A.0"`` (design A.0 / model 2.0, the v1 board). ``"C.1-identified"`` and
``"A.0-identified"`` keep the file's ``Ir``, ``b`` and ``cf``, for robustness studies.

Free motion from ``(0.5, -0.3, 0, 0)`` over 2 s at 2 ms: within 1.2e-14 (state) of the
reference's ``plant.py`` equations under its ``Simulator`` RK4, re-implemented in
``tests/test_plants.py``; within 2.6e-14 rad (angles) and 1.9e-13 rad/s (velocities) of its
sympy plant (``SymbolicDoublePendulum``, which the boards simulate with, its constants folded
by sympy). The 4-significant-digit values used before drifted 3.2e-4 rad (C.1) and 2.0e-3 rad
(A.0) from it. Inertias ``I`` are about the joint axes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numba import njit

from fuzzygym.envs.plants.base import NONNEGATIVE, Plant, PlantParams, param

# The reference's identified parameters, exactly as its model_parameters.yml gives them
# (double_pendulum@1e8544e, data/system_identification/identified_parameters/); both files also
# give tl1 = tl2 = 10.0 N m, the hardware's torque limits, which no board here uses.
IDENTIFIED: dict[str, dict[str, float]] = {
    "C.1": {  # design_C.1/model_1.0: the v2 simulation board's plant
        "m1": 0.5234602302310271,
        "m2": 0.6255677234174437,
        "l1": 0.2,
        "l2": 0.3,
        "r1": 0.2,
        "r2": 0.25569305436052964,
        "I1": 0.031887199591513114,
        "I2": 0.05086984812807257,
        "Ir": 6.287203962819607e-05,
        "gr": 6.0,
        "b1": 0.001,
        "b2": 0.001,
        "cf1": 0.16,
        "cf2": 0.12,
        "g": 9.81,
    },
    "A.0": {  # design_A.0/model_2.0: the v1 simulation board's plant
        "m1": 0.5593806151425046,
        "m2": 0.6043459469186889,
        "l1": 0.3,
        "l2": 0.2,
        "r1": 0.3,
        "r2": 0.18377686083653508,
        "I1": 0.053470810264216295,
        "I2": 0.02392374528789766,
        "Ir": 7.659297952841183e-05,
        "gr": 6.0,
        "b1": 0.001,
        "b2": 0.001,
        "cf1": 0.093,
        "cf2": 0.078,
        "g": 9.81,
    },
}
# What the simulation boards' sim_parameters.py change after loading the file: no motor inertia,
# no damping, no Coulomb friction (the torque limit [6, 0] N m is the task's torque_limit).
SIMULATION_BOARD: dict[str, float] = {"Ir": 0.0, "b1": 0.0, "b2": 0.0, "cf1": 0.0, "cf2": 0.0}
_C1 = {**IDENTIFIED["C.1"], **SIMULATION_BOARD}  # the defaults


@dataclass(frozen=True)
class RealAIGymPendubotParams(PlantParams):
    m1: float = param(_C1["m1"], "kg", "mass of link 1")
    m2: float = param(_C1["m2"], "kg", "mass of link 2")
    l1: float = param(_C1["l1"], "m", "length of link 1")
    l2: float = param(_C1["l2"], "m", "length of link 2")
    r1: float = param(_C1["r1"], "m", "joint 1 to centre of mass of link 1")
    r2: float = param(_C1["r2"], "m", "joint 2 to centre of mass of link 2")
    I1: float = param(_C1["I1"], "kg m^2", "inertia of link 1 about joint 1")
    I2: float = param(_C1["I2"], "kg m^2", "inertia of link 2 about joint 2")
    Ir: float = param(_C1["Ir"], "kg m^2", "motor rotor inertia", NONNEGATIVE)
    gr: float = param(_C1["gr"], "1", "gear ratio")
    b1: float = param(_C1["b1"], "N m s", "viscous friction of joint 1", NONNEGATIVE)
    b2: float = param(_C1["b2"], "N m s", "viscous friction of joint 2", NONNEGATIVE)
    cf1: float = param(_C1["cf1"], "N m", "Coulomb friction of joint 1", NONNEGATIVE)
    cf2: float = param(_C1["cf2"], "N m", "Coulomb friction of joint 2", NONNEGATIVE)
    g: float = param(_C1["g"], "m/s^2", "gravitational acceleration")

    presets: ClassVar = {
        "C.1": {**IDENTIFIED["C.1"], **SIMULATION_BOARD},
        "A.0": {**IDENTIFIED["A.0"], **SIMULATION_BOARD},
        "C.1-identified": IDENTIFIED["C.1"],
        "A.0-identified": IDENTIFIED["A.0"],
    }


@njit(cache=True, error_model="numpy")
def derivative(t, x, tau, p, out):
    q1, q2, dq1, dq2 = x[0], x[1], x[2], x[3]
    m1, m2, l1, r1, r2, I1, I2 = (
        p[0],
        p[1],
        p[2],
        p[4],
        p[5],
        p[6],
        p[7],
    )  # p[3] = l2: no role in the dynamics
    Ir, gr, b1, b2, cf1, cf2, g = p[8], p[9], p[10], p[11], p[12], p[13], p[14]
    c1, s1 = math.cos(q1), math.sin(q1)
    c2, s2 = math.cos(q2), math.sin(q2)
    s12 = s1 * c2 + c1 * s2
    coupling = m2 * l1 * r2
    m11 = I1 + I2 + m2 * l1 * l1 + 2.0 * coupling * c2 + gr * gr * Ir + Ir
    m12 = I2 + coupling * c2 - gr * Ir
    m22 = I2 + gr * gr * Ir
    coriolis1 = -2.0 * coupling * s2 * dq2 * dq1 - coupling * s2 * dq2 * dq2
    coriolis2 = coupling * s2 * dq1 * dq1
    gravity1 = -g * m1 * r1 * s1 - g * m2 * (l1 * s1 + r2 * s12)
    gravity2 = -g * m2 * r2 * s12
    friction1 = b1 * dq1 + cf1 * math.atan(100.0 * dq1)
    friction2 = b2 * dq2 + cf2 * math.atan(100.0 * dq2)
    rhs1 = tau[0] - coriolis1 + gravity1 - friction1
    rhs2 = -coriolis2 + gravity2 - friction2
    inv_det = 1.0 / (m11 * m22 - m12 * m12)
    out[0] = dq1
    out[1] = dq2
    out[2] = (m22 * rhs1 - m12 * rhs2) * inv_det
    out[3] = (m11 * rhs2 - m12 * rhs1) * inv_det


def energy(x: np.ndarray, p: RealAIGymPendubotParams) -> np.ndarray:
    """Kinetic ``1/2 q'^T M q'`` plus potential, zero potential at the pivots' height."""
    x = np.asarray(x, dtype=np.float64)
    q1, q2, dq1, dq2 = x[..., 0], x[..., 1], x[..., 2], x[..., 3]
    c2 = np.cos(q2)
    coupling = p.m2 * p.l1 * p.r2
    m11 = p.I1 + p.I2 + p.m2 * p.l1**2 + 2 * coupling * c2 + p.gr**2 * p.Ir + p.Ir
    m12 = p.I2 + coupling * c2 - p.gr * p.Ir
    m22 = p.I2 + p.gr**2 * p.Ir
    kinetic = 0.5 * (m11 * dq1**2 + 2 * m12 * dq1 * dq2 + m22 * dq2**2)
    potential = -p.g * (p.m1 * p.r1 * np.cos(q1) + p.m2 * (p.l1 * np.cos(q1) + p.r2 * np.cos(q1 + q2)))
    return kinetic + potential


def link_points(x: np.ndarray, p: RealAIGymPendubotParams) -> list[tuple[float, float]]:
    q1, q2 = float(x[0]), float(x[1])
    elbow = (p.l1 * math.sin(q1), -p.l1 * math.cos(q1))
    tip = (elbow[0] + p.l2 * math.sin(q1 + q2), elbow[1] - p.l2 * math.cos(q1 + q2))
    return [(0.0, 0.0), elbow, tip]


PLANT = Plant(
    name="realaigym-pendubot",
    joint_names=("q1", "q2"),
    actuated=(0,),
    params_type=RealAIGymPendubotParams,
    derivative=derivative,
    energy=energy,
    link_points=link_points,
)
