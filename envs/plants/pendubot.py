"""The Pendubot of seed 002 (Ma): a two-link arm with a motor on the shoulder only.

``q1`` is the shoulder angle from the horizontal, ``q2`` the elbow angle relative to link 1.
Hanging at rest is ``(q1, q2) = (-pi/2, 0)``; upright is ``(pi/2, 0)``. The five grouped
parameters were identified on the real machine (002 §3.2) with the torque expressed in
amplifier volts, so they carry units of V s^2 (and V s^2 / m for the gravity terms)::

    D(q) q'' + C(q, q') q' + g(q) = [tau, 0]
    D = [[th1 + th2 + 2 th3 cos q2, th2 + th3 cos q2], [th2 + th3 cos q2, th2]]
    C q' = [-th3 sin q2 (2 q1' q2' + q2'^2), th3 sin q2 q1'^2]
    g = [th4 g cos q1 + th5 g cos(q1 + q2), th5 g cos(q1 + q2)]

Under a constant torque ``tau`` the equilibria satisfy ``cos q1 = tau / (th4 g)`` and
``q1 + q2 = pi/2 (mod pi)``.

The thesis identified no friction (its model omits it, 002 §3.1; its hardware needed a dither
to hold the top "due to friction", §7.2). :data:`FRICTION_PLANT` is the same arm with joint
friction in RealAIGym's smooth law (:mod:`fuzzygym.envs.plants.realaigym_pendubot`),
``F_i = b_i q_i' + cf_i atan(100 q_i')`` subtracted from joint ``i``'s generalised force (``q2'``
the elbow's relative velocity), ``b`` in V s, ``cf`` in V: :class:`PendubotFrictionParams`, zero
by default, where it steps to the bit as :data:`PLANT`. It is not in the plant registry and no
task uses it: it is the analytic reference the pymunk engine's friction is checked against
(``tests/test_robustness_engine.py``). The law is stiff near ``q' = 0`` (a damping of
``100 cf``): at the tasks' 5 ms periods RK4 needs about 10 substeps for ``cf`` of 0.05 V.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from fuzzygym.envs.plants.base import NONNEGATIVE, Plant, PlantParams, param


@dataclass(frozen=True)
class PendubotParams(PlantParams):
    theta1: float = param(0.0308, "V s^2", "grouped inertia theta1")
    theta2: float = param(0.0106, "V s^2", "grouped inertia theta2 (link 2)")
    theta3: float = param(0.0095, "V s^2", "grouped coupling theta3")
    theta4: float = param(0.2087, "V s^2/m", "grouped gravity term of link 1")
    theta5: float = param(0.0630, "V s^2/m", "grouped gravity term of link 2")
    g: float = param(9.81, "m/s^2", "gravitational acceleration")


@dataclass(frozen=True)
class PendubotFrictionParams(PendubotParams):
    """:class:`PendubotParams` and the joints' friction of :data:`FRICTION_PLANT` (none by default)."""

    b1: float = param(0.0, "V s", "viscous friction of the shoulder", NONNEGATIVE)
    b2: float = param(0.0, "V s", "viscous friction of the elbow", NONNEGATIVE)
    cf1: float = param(0.0, "V", "Coulomb friction of the shoulder (smooth: cf atan(100 q'))", NONNEGATIVE)
    cf2: float = param(0.0, "V", "Coulomb friction of the elbow (smooth: cf atan(100 q'))", NONNEGATIVE)


@njit(inline="always", cache=True, error_model="numpy")
def _motion(x, tau1, friction1, friction2, p, out):
    """``dx/dt`` under the shoulder torque ``tau1`` and the joints' friction torques."""
    q1, q2, dq1, dq2 = x[0], x[1], x[2], x[3]
    theta1, theta2, theta3, theta4, theta5, g = p[0], p[1], p[2], p[3], p[4], p[5]
    c1, s1 = math.cos(q1), math.sin(q1)
    c2, s2 = math.cos(q2), math.sin(q2)
    gravity2 = theta5 * g * (c1 * c2 - s1 * s2)  # cos(q1 + q2) by angle addition: no extra trig
    d11 = theta1 + theta2 + 2.0 * theta3 * c2
    d12 = theta2 + theta3 * c2
    d22 = theta2
    h = theta3 * s2
    # ``- 0.0`` leaves every double as it is (-0.0 included): no friction is the bits of none
    rhs1 = tau1 + h * (2.0 * dq1 * dq2 + dq2 * dq2) - theta4 * g * c1 - gravity2 - friction1
    rhs2 = -h * dq1 * dq1 - gravity2 - friction2
    inv_det = 1.0 / (d11 * d22 - d12 * d12)
    out[0] = dq1
    out[1] = dq2
    out[2] = (d22 * rhs1 - d12 * rhs2) * inv_det
    out[3] = (d11 * rhs2 - d12 * rhs1) * inv_det


@njit(cache=True, error_model="numpy")
def derivative(t, x, tau, p, out):
    _motion(x, tau[0], 0.0, 0.0, p, out)


@njit(cache=True, error_model="numpy")
def derivative_with_friction(t, x, tau, p, out):
    """:func:`derivative` with ``p = (theta1..theta5, g, b1, b2, cf1, cf2)`` (RealAIGym's law)."""
    dq1, dq2 = x[2], x[3]
    friction1 = p[6] * dq1 + p[8] * math.atan(100.0 * dq1)
    friction2 = p[7] * dq2 + p[9] * math.atan(100.0 * dq2)
    _motion(x, tau[0], friction1, friction2, p, out)


def energy(x: np.ndarray, p: PendubotParams) -> np.ndarray:
    """Kinetic ``1/2 q'^T D q'`` plus potential ``th4 g sin q1 + th5 g sin(q1 + q2)``, in V s^2/s^2."""
    x = np.asarray(x, dtype=np.float64)
    q1, q2, dq1, dq2 = x[..., 0], x[..., 1], x[..., 2], x[..., 3]
    c2 = np.cos(q2)
    d11 = p.theta1 + p.theta2 + 2 * p.theta3 * c2
    d12 = p.theta2 + p.theta3 * c2
    kinetic = 0.5 * (d11 * dq1**2 + 2 * d12 * dq1 * dq2 + p.theta2 * dq2**2)
    potential = p.theta4 * p.g * np.sin(q1) + p.theta5 * p.g * np.sin(q1 + q2)
    return kinetic + potential


def link_points(x: np.ndarray, p: PendubotParams) -> list[tuple[float, float]]:
    # The grouped parameters hide the link lengths; draw the hardware's proportions (002 ch. 2).
    l1, l2 = 0.2032, 0.2286
    q1, q2 = float(x[0]), float(x[1])
    elbow = (l1 * math.cos(q1), l1 * math.sin(q1))
    tip = (elbow[0] + l2 * math.cos(q1 + q2), elbow[1] + l2 * math.sin(q1 + q2))
    return [(0.0, 0.0), elbow, tip]


PLANT = Plant(
    name="pendubot",
    joint_names=("q1", "q2"),
    actuated=(0,),
    params_type=PendubotParams,
    derivative=derivative,
    energy=energy,
    link_points=link_points,
    torque_unit="V",
)
FRICTION_PLANT = Plant(
    name="pendubot-friction",
    joint_names=PLANT.joint_names,
    actuated=PLANT.actuated,
    params_type=PendubotFrictionParams,
    derivative=derivative_with_friction,
    energy=energy,
    link_points=link_points,
    torque_unit=PLANT.torque_unit,
)
