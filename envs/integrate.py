"""Fixed-step RK4 with the control held constant over each control period (zero-order hold).

``rk4_batch(derivative)`` compiles, once per plant, the in-place update of a batch of states
over ``substeps`` RK4 steps; the environments' simulator and :func:`simulate` both call it, so
a single environment and a batch of thousands run the very same arithmetic.
"""

from __future__ import annotations

import functools
from collections.abc import Callable

import numpy as np
from numba import njit

from fuzzygym.envs.plants.base import Plant, PlantParams


@functools.cache
def rk4_batch(derivative: Callable) -> Callable:
    """Compile, once per plant, ``integrate(active, t, x, tau, params, h, substeps)``.

    Advances every row ``i`` of ``x`` (shape ``(N, n_state)``) with ``active[i]`` in place over
    ``substeps`` RK4 steps of size ``h`` from time ``t[i]``, holding ``tau[i]`` (shape
    ``(N, n_actuated)``) and using ``params[i]``. ``t`` is not changed.
    """

    def integrate(active, t, x, tau, params, h, substeps):
        n_env, n = x.shape
        # Scratch allocated here, not passed in: the compiler then knows it aliases nothing,
        # which measured 1.5x faster than caller-owned buffers.
        k1, k2, k3, k4, y = np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n)
        for i in range(n_env):
            if not active[i]:
                continue
            xi, taui, pi, ti = x[i], tau[i], params[i], t[i]
            for _ in range(substeps):
                derivative(ti, xi, taui, pi, k1)
                for j in range(n):
                    y[j] = xi[j] + 0.5 * h * k1[j]
                derivative(ti + 0.5 * h, y, taui, pi, k2)
                for j in range(n):
                    y[j] = xi[j] + 0.5 * h * k2[j]
                derivative(ti + 0.5 * h, y, taui, pi, k3)
                for j in range(n):
                    y[j] = xi[j] + h * k3[j]
                derivative(ti + h, y, taui, pi, k4)
                for j in range(n):
                    xi[j] += (h / 6.0) * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j])
                ti += h

    return njit(error_model="numpy")(_named_for(integrate, derivative))


def _named_for(function: Callable, derivative: Callable) -> Callable:
    """``function`` (made in a factory for ``derivative``) with the plant's function in its
    qualified name. numba names a compiled function after its qualified name and a counter of
    its process; a kernel loaded from the cache carries the names its compiling process gave
    the functions compiled into it. Two plants' RK4s of one name and count, compiled in two
    processes (two test workers, two run-all workers), then collide in a third that loads both
    kernels: measured here, the second plant's step ran the first plant's RK4
    (realaigym-pendubot's after an A2C training on vpend-gerber). With the plant in the name
    they cannot."""
    source = getattr(derivative, "py_func", derivative)
    where = f"{source.__module__}.{source.__qualname__}".replace(".", "_")
    function.__qualname__ = f"{function.__qualname__.rpartition('.')[0]}.{function.__name__}_{where}"
    return function


@functools.cache
def _trajectory_kernel(derivative: Callable) -> Callable:
    integrate = rk4_batch(derivative)

    @njit(error_model="numpy")
    def trajectory(t0, x0, taus, p, h, substeps):
        steps, n = taus.shape[0], x0.shape[0]
        out = np.empty((steps + 1, n))
        x = x0.copy().reshape(1, n)
        params = p.reshape(1, p.shape[0])
        active = np.ones(1, dtype=np.bool_)
        t = np.full(1, t0)
        out[0] = x[0]
        for i in range(steps):
            integrate(active, t, x, taus[i : i + 1], params, h, substeps)
            t[0] += h * substeps
            out[i + 1] = x[0]
        return out

    return trajectory


def simulate(
    plant: Plant,
    params: PlantParams,
    x0: np.ndarray,
    torques: np.ndarray,
    control_period: float,
    substeps: int = 1,
    t0: float = 0.0,
) -> np.ndarray:
    """Open-loop simulation: the state after each held torque.

    Args:
        x0: initial state, shape ``(2 * n_dof,)``.
        torques: shape ``(steps, n_actuated)`` in the plant's torque unit, each held for one
            control period.
        control_period: seconds per torque sample; ``substeps`` RK4 steps are taken in each.

    Returns:
        States of shape ``(steps + 1, 2 * n_dof)``, the first being ``x0``.
    """
    torques = np.asarray(torques, dtype=np.float64).reshape(-1, plant.n_actuated)
    kernel = _trajectory_kernel(plant.derivative)
    h = control_period / substeps
    return kernel(float(t0), np.asarray(x0, dtype=np.float64), torques, params.to_array(), h, substeps)
