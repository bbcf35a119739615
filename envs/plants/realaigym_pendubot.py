"""The RealAIGym / AI Olympics Pendubot (the public ``double_pendulum`` project), so that results
sit beside that benchmark's published leaderboard. ``q = 0`` hangs straight down; the goal is
``(pi, 0)``. Motor on joint 1::

    M11 = I1 + I2 + m2 l1^2 + 2 m2 l1 r2 cos q2 + gr^2 Ir + Ir
    M12 = I2 + m2 l1 r2 cos q2 - gr Ir          M22 = I2 + gr^2 Ir
    C   = [[-2 m2 l1 r2 s2 q2', -m2 l1 r2 s2 q2'], [m2 l1 r2 s2 q1', 0]]
    G   = [-g m1 r1 s1 - g m2 (l1 s1 + r2 s12), -g m2 r2 s12]
    F_i = b_i q_i' + cf_i atan(100 q_i')
    q'' = M^-1 ([u, 0] - C q' + G - F)

Defaults are design C.1 / model 1.0 (the v2 simulation board) with ``Ir``, ``b`` and ``cf``
zero, as on the simulation boards; ``params={"preset": "A.0"}`` gives design A.0 / model 2.0
(the v1 board). Inertias ``I`` are about the joint axes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numba import njit

from fuzzygym.envs.plants.base import NONNEGATIVE, Plant, PlantParams, param


@dataclass(frozen=True)
class RealAIGymPendubotParams(PlantParams):
    m1: float = param(0.5235, "kg", "mass of link 1")
    m2: float = param(0.6256, "kg", "mass of link 2")
    l1: float = param(0.2, "m", "length of link 1")
    l2: float = param(0.3, "m", "length of link 2")
    r1: float = param(0.2, "m", "joint 1 to centre of mass of link 1")
    r2: float = param(0.2557, "m", "joint 2 to centre of mass of link 2")
    I1: float = param(0.03189, "kg m^2", "inertia of link 1 about joint 1")
    I2: float = param(0.05087, "kg m^2", "inertia of link 2 about joint 2")
    Ir: float = param(0.0, "kg m^2", "motor rotor inertia", NONNEGATIVE)
    gr: float = param(6.0, "1", "gear ratio")
    b1: float = param(0.0, "N m s", "viscous friction of joint 1", NONNEGATIVE)
    b2: float = param(0.0, "N m s", "viscous friction of joint 2", NONNEGATIVE)
    cf1: float = param(0.0, "N m", "Coulomb friction of joint 1", NONNEGATIVE)
    cf2: float = param(0.0, "N m", "Coulomb friction of joint 2", NONNEGATIVE)
    g: float = param(9.81, "m/s^2", "gravitational acceleration")

    presets: ClassVar = {
        "C.1": {
            "m1": 0.5235,
            "m2": 0.6256,
            "l1": 0.2,
            "l2": 0.3,
            "r1": 0.2,
            "r2": 0.2557,
            "I1": 0.03189,
            "I2": 0.05087,
        },
        "A.0": {
            "m1": 0.5594,
            "m2": 0.6043,
            "l1": 0.3,
            "l2": 0.2,
            "r1": 0.3,
            "r2": 0.1838,
            "I1": 0.05347,
            "I2": 0.02392,
        },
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
