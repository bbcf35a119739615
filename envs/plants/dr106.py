"""The DR-106 three-link revolute manipulator (seed 000 ch. 5 and appendix 8.1, seed 001 ch. IV).

Link 1 turns about the vertical axis; links 2 and 3 move in a vertical plane. With
``c2 = cos th2``, ``c3 = cos th3``, ``c23 = cos(th2 + th3)`` (and ``s`` likewise)::

    M(th) th'' = R(th, th') + T
    M11 = 26 + 8 c23^2 + 29 c2^2 + 24 c2 c23      M12 = M13 = 0
    M22 = 43 + 24 c3      M23 = 8 + 12 c3         M33 = 8
    R1 = (16 c23 s23 + 24 c2 s23) th1' (th2' + th3') + (24 s2 c23 + 58 s2 c2) th1' th2'
    R2 = -(8 c23 s23 + 12 s2 c23 + 12 c2 s23 + 29 c2 s2) th1'^2 + 24 s3 th2' th3'
         + 12 s3 th3'^2 - 20 g c2 - 6 g c23
    R3 = -(8 c23 s23 + 12 c2 s23) th1'^2 - 12 s3 th2'^2 - 6 g c23

Each printed coefficient is a parameter (defaults as printed; the seeds give no units, SI is
assumed). ``R`` is written from the coefficients of ``M`` through its Christoffel symbols, so a
perturbed plant is still a mechanical system that conserves
``E = 1/2 th'^T M th' + grav2 g sin th2 + grav3 g sin(th2 + th3)`` with no torque.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from fuzzygym.envs.plants.base import Plant, PlantParams, param


@dataclass(frozen=True)
class DR106Params(PlantParams):
    m11_const: float = param(26.0, "kg m^2", "M11 constant term")
    m11_c23sq: float = param(8.0, "kg m^2", "M11 coefficient of cos^2(th2+th3)")
    m11_c2sq: float = param(29.0, "kg m^2", "M11 coefficient of cos^2(th2)")
    m11_c2c23: float = param(24.0, "kg m^2", "M11 coefficient of cos(th2) cos(th2+th3)")
    m22_const: float = param(43.0, "kg m^2", "M22 constant term")
    m22_c3: float = param(24.0, "kg m^2", "M22 coefficient of cos(th3)")
    m23_const: float = param(8.0, "kg m^2", "M23 constant term")
    m23_c3: float = param(12.0, "kg m^2", "M23 coefficient of cos(th3)")
    m33: float = param(8.0, "kg m^2", "M33")
    grav2: float = param(20.0, "kg m", "gravity moment of links 2+3 about joint 2")
    grav3: float = param(6.0, "kg m", "gravity moment of link 3 about joint 3")
    g: float = param(9.81, "m/s^2", "gravitational acceleration (9.8 in seed 000's Fortran)")


@njit(cache=True, error_model="numpy")
def derivative(t, x, tau, p, out):
    th2, th3 = x[1], x[2]
    w1, w2, w3 = x[3], x[4], x[5]
    a, b, c, d = p[0], p[1], p[2], p[3]
    e, f, m23_0, h, m33 = p[4], p[5], p[6], p[7], p[8]
    grav2, grav3, g = p[9], p[10], p[11]
    c2, s2 = math.cos(th2), math.sin(th2)
    c3, s3 = math.cos(th3), math.sin(th3)
    c23 = c2 * c3 - s2 * s3
    s23 = s2 * c3 + c2 * s3

    m11 = a + b * c23 * c23 + c * c2 * c2 + d * c2 * c23
    m22 = e + f * c3
    m23 = m23_0 + h * c3
    # Half the partial derivatives of M11 with respect to th2 and th3 (Christoffel symbols).
    half_dm11_d2 = -(b * c23 * s23 + c * c2 * s2 + 0.5 * d * (s2 * c23 + c2 * s23))
    half_dm11_d3 = -(b * c23 * s23 + 0.5 * d * c2 * s23)

    r1 = -2.0 * (half_dm11_d2 * w2 + half_dm11_d3 * w3) * w1
    r2 = half_dm11_d2 * w1 * w1 + f * s3 * w2 * w3 + h * s3 * w3 * w3 - grav2 * g * c2 - grav3 * g * c23
    r3 = half_dm11_d3 * w1 * w1 - 0.5 * f * s3 * w2 * w2 - grav3 * g * c23

    rhs1 = r1 + tau[0]
    rhs2 = r2 + tau[1]
    rhs3 = r3 + tau[2]
    inv_det = 1.0 / (m22 * m33 - m23 * m23)
    out[0] = w1
    out[1] = w2
    out[2] = w3
    out[3] = rhs1 / m11
    out[4] = (m33 * rhs2 - m23 * rhs3) * inv_det
    out[5] = (m22 * rhs3 - m23 * rhs2) * inv_det


def energy(x: np.ndarray, p: DR106Params) -> np.ndarray:
    x = np.asarray(x, dtype=np.float64)
    th2, th3 = x[..., 1], x[..., 2]
    w1, w2, w3 = x[..., 3], x[..., 4], x[..., 5]
    c2, c3, c23 = np.cos(th2), np.cos(th3), np.cos(th2 + th3)
    m11 = p.m11_const + p.m11_c23sq * c23**2 + p.m11_c2sq * c2**2 + p.m11_c2c23 * c2 * c23
    m22 = p.m22_const + p.m22_c3 * c3
    m23 = p.m23_const + p.m23_c3 * c3
    kinetic = 0.5 * (m11 * w1**2 + m22 * w2**2 + 2 * m23 * w2 * w3 + p.m33 * w3**2)
    potential = p.grav2 * p.g * np.sin(th2) + p.grav3 * p.g * np.sin(th2 + th3)
    return kinetic + potential


def mass_matrix(x: np.ndarray, p: DR106Params) -> np.ndarray:
    """``M(th)`` of the module docstring, ``(3, 3)`` for one state (``(..., 3, 3)`` for a batch):
    one compiled loop (:func:`mass_matrices`), so a batch gives each state's bits as that state
    alone does, on any CPU, and a batch of 25 costs about 4.5 µs where numpy's took 17 µs."""
    x = np.asarray(x, dtype=np.float64)
    if x.ndim == 0 or x.shape[-1] != 6:  # the compiled loop reads by index
        raise ValueError(
            f"states of shape {x.shape}: a DR-106 state is (th1, th2, th3, w1, w2, w3), (..., 6)"
        )
    states = x.reshape(-1, x.shape[-1])  # a view where it can be (a batch's columns of observations)
    out = np.empty((states.shape[0], 3, 3))
    mass_matrices(states, _coefficients(p), 2.0, out)
    return out.reshape((*x.shape[:-1], 3, 3))


@functools.lru_cache(maxsize=64)
def _coefficients(p: DR106Params) -> np.ndarray:
    array = p.to_array()  # 3.4 µs a call: once per parameter set (a frozen, hashable dataclass)
    array.flags.writeable = False
    return array


@njit(cache=True, error_model="numpy")
def mass_matrices(states, p, two, out):  # pragma: no cover - compiled
    """``out[i]`` = ``M`` at ``states[i]`` (``p``: :meth:`DR106Params.to_array`). The squares are
    ``pow(c, two)`` with ``two = 2.0`` passed in at run time: libm's ``pow``, the bits numpy's
    ``float_power`` gave before this loop (a constant 2.0 would be compiled to ``c * c``, a last
    bit apart about once in a thousand)."""
    for i in range(states.shape[0]):
        th2, th3 = states[i, 1], states[i, 2]
        c2, c3, c23 = math.cos(th2), math.cos(th3), math.cos(th2 + th3)
        c23_sq, c2_sq = math.pow(c23, two), math.pow(c2, two)
        m23 = p[6] + p[7] * c3
        out[i, 0, 0] = p[0] + p[1] * c23_sq + p[2] * c2_sq + p[3] * c2 * c23
        out[i, 0, 1] = out[i, 0, 2] = out[i, 1, 0] = out[i, 2, 0] = 0.0
        out[i, 1, 1] = p[4] + p[5] * c3
        out[i, 1, 2] = out[i, 2, 1] = m23
        out[i, 2, 2] = p[8]


def link_points(x: np.ndarray, p: DR106Params) -> list[tuple[float, float]]:
    # A side view of the arm in its vertical plane, foreshortened by the base rotation th1.
    # The listings give no link lengths: 1.0 and 0.6 are schematic.
    th1, th2, th3 = float(x[0]), float(x[1]), float(x[2])
    reach = math.cos(th1)
    shoulder = (0.0, 0.3)
    elbow = (shoulder[0] + reach * math.cos(th2), shoulder[1] + math.sin(th2))
    tip = (elbow[0] + 0.6 * reach * math.cos(th2 + th3), elbow[1] + 0.6 * math.sin(th2 + th3))
    return [(0.0, 0.0), shoulder, elbow, tip]


PLANT = Plant(
    name="dr106",
    joint_names=("theta1", "theta2", "theta3"),
    actuated=(0, 1, 2),
    params_type=DR106Params,
    derivative=derivative,
    energy=energy,
    link_points=link_points,
    mass_matrix=mass_matrix,
)
