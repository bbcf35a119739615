"""The vertical pendulum of seeds 000 §4.2 and 001 ch. III: a point mass on a massless rod on a
frictionless pin, written per unit inertia as the seeds do::

    th'' + (g / L) sin(th) = tau / J(t, th)

``th`` is measured from hanging straight down. The small-angle approximation is not made.

``inertia_schedule`` reproduces seed 001 Fig. 18, with ``J`` scaling each schedule:

- ``constant``: ``J``.
- ``switch``: ``2.0 J`` until 3 s, then ``0.5 J`` (a tool change).
- ``oscillate``: between ``2.0 J`` and ``0.2 J`` at 1 Hz, ``J (1.1 + 0.9 sin(2 pi t))``.
- ``angle``: ``J (1.1 + 0.9 cos(2 th))``, between 0.2 J and 2.0 J. The thesis does not print the
  law it used; this one spans the same range as the oscillating case. As in the thesis the
  equation keeps its form (no ``dJ/dth`` term), so energy is not conserved under it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from fuzzygym.envs.plants.base import Plant, PlantParams, choice, param

INERTIA_SCHEDULES = ("constant", "switch", "oscillate", "angle")


@dataclass(frozen=True)
class VerticalPendulumParams(PlantParams):
    g: float = param(9.81, "m/s^2", "gravitational acceleration")
    L: float = param(1.0, "m", "rod length")
    J: float = param(1.0, "kg m^2", "moment of inertia about the pin (scales every schedule)")
    inertia_schedule: str = choice("constant", INERTIA_SCHEDULES, "how J varies (seed 001 Fig. 18)")


@njit(cache=True, error_model="numpy")
def inertia(t, th, p):
    schedule = p[3]
    if schedule == 1.0:
        return p[2] * (2.0 if t < 3.0 else 0.5)
    if schedule == 2.0:
        return p[2] * (1.1 + 0.9 * math.sin(2.0 * math.pi * t))
    if schedule == 3.0:
        return p[2] * (1.1 + 0.9 * math.cos(2.0 * th))
    return p[2]


@njit(cache=True, error_model="numpy")
def derivative(t, x, tau, p, out):
    th, dth = x[0], x[1]
    out[0] = dth
    out[1] = tau[0] / inertia(t, th, p) - (p[0] / p[1]) * math.sin(th)


def energy(x: np.ndarray, p: VerticalPendulumParams) -> np.ndarray:
    """``J (1/2 th'^2 + (g/L)(1 - cos th))``, zero hanging at rest (constant inertia only)."""
    x = np.asarray(x, dtype=np.float64)
    th, dth = x[..., 0], x[..., 1]
    return p.J * (0.5 * dth**2 + (p.g / p.L) * (1.0 - np.cos(th)))


def mass_matrix(x: np.ndarray, p: VerticalPendulumParams) -> np.ndarray:
    """``[[J(t=0, th)]]``, ``(..., 1, 1)``: the schedule's inertia at the start of an episode.

    A state carries no time, so the time-varying schedules are taken at ``t = 0`` (``2.0 J`` for
    ``switch``, ``1.1 J`` for ``oscillate``); ``angle`` follows ``th``. A model-based controller
    therefore sees the nominal inertia, not the switched or oscillating one.
    """
    x = np.asarray(x, dtype=np.float64)
    packed = p.to_array()
    th = x[..., 0].ravel()
    values = np.array([inertia(0.0, float(angle), packed) for angle in th])
    return values.reshape((*x.shape[:-1], 1, 1))


def link_points(x: np.ndarray, p: VerticalPendulumParams) -> list[tuple[float, float]]:
    th = float(x[0])
    return [(0.0, 0.0), (p.L * math.sin(th), -p.L * math.cos(th))]


PLANT = Plant(
    name="vertical-pendulum",
    joint_names=("theta",),
    actuated=(0,),
    params_type=VerticalPendulumParams,
    derivative=derivative,
    energy=energy,
    link_points=link_points,
    mass_matrix=mass_matrix,
)
