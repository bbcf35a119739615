"""Numerical linearisation of a plant about an operating point (for LQR and Takagi-Sugeno)."""

from __future__ import annotations

import numpy as np

from fuzzygym.envs.plants.base import Plant, PlantParams


def linearize(
    plant: Plant,
    params: PlantParams,
    x0: np.ndarray,
    tau0: np.ndarray | float = 0.0,
    eps: float = 1e-6,
) -> tuple[np.ndarray, np.ndarray]:
    """``(A, B)`` with ``d(dx)/dt = A dx + B dtau`` about ``(x0, tau0)``, by central differences.

    Shapes: ``A`` is ``(n_state, n_state)``, ``B`` is ``(n_state, n_actuated)``. The error of a
    central difference is O(eps^2) in the model's curvature, about 1e-10 for these plants.
    """
    x0 = np.asarray(x0, dtype=np.float64)
    tau0 = np.broadcast_to(np.asarray(tau0, dtype=np.float64), (plant.n_actuated,)).copy()
    if x0.shape != (plant.n_state,):
        raise ValueError(f"x0 has shape {x0.shape}; {plant.name} needs ({plant.n_state},)")
    a = np.empty((plant.n_state, plant.n_state))
    b = np.empty((plant.n_state, plant.n_actuated))
    for j in range(plant.n_state):
        step = np.zeros(plant.n_state)
        step[j] = eps
        a[:, j] = (plant.dxdt(x0 + step, tau0, params) - plant.dxdt(x0 - step, tau0, params)) / (2 * eps)
    for j in range(plant.n_actuated):
        step = np.zeros(plant.n_actuated)
        step[j] = eps
        b[:, j] = (plant.dxdt(x0, tau0 + step, params) - plant.dxdt(x0, tau0 - step, params)) / (2 * eps)
    return a, b
