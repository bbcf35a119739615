"""The horizontal pendulum of seed 000 §4.1: a point mass on a massless rod turning in the
horizontal plane, so gravity does no work::

    J th'' = tau

Torque is in inch-ounces, as in the thesis, and ``J`` in in-oz s^2. The thesis does not print
``J``; the default 1.0 gives the fast, unovershooting step of its Fig. 4.5 with ``Tmax = 15``.
Its Fig. 4.10 varies the end-point mass with ``J = 6.58`` and ``12.58`` (pass ``params={"J": ...}``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from fuzzygym.envs.plants.base import Plant, PlantParams, param


@dataclass(frozen=True)
class HorizontalPendulumParams(PlantParams):
    J: float = param(1.0, "in-oz s^2", "moment of inertia about the pivot")


@njit(cache=True, error_model="numpy")
def derivative(t, x, tau, p, out):
    out[0] = x[1]
    out[1] = tau[0] / p[0]


def energy(x: np.ndarray, p: HorizontalPendulumParams) -> np.ndarray:
    """Kinetic energy ``1/2 J th'^2`` (in-oz)."""
    x = np.asarray(x, dtype=np.float64)
    return 0.5 * p.J * x[..., 1] ** 2


def mass_matrix(x: np.ndarray, p: HorizontalPendulumParams) -> np.ndarray:
    """``[[J]]`` (in-oz s^2), ``(..., 1, 1)``."""
    x = np.asarray(x, dtype=np.float64)
    return np.full((*x.shape[:-1], 1, 1), p.J)


def link_points(x: np.ndarray, p: HorizontalPendulumParams) -> list[tuple[float, float]]:
    th = float(x[0])  # seen from above: the rod in the horizontal plane
    return [(0.0, 0.0), (math.cos(th), math.sin(th))]


PLANT = Plant(
    name="horizontal-pendulum",
    joint_names=("theta",),
    actuated=(0,),
    params_type=HorizontalPendulumParams,
    derivative=derivative,
    energy=energy,
    link_points=link_points,
    torque_unit="in-oz",
    mass_matrix=mass_matrix,
)
