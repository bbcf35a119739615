"""LQR balancing about a task's upright goal (the classical Pendubot baseline, CONTROLLERS.md §C).

The plant is linearised numerically (:func:`fuzzygym.envs.linearize.linearize`) at the goal state
``x* = (reference offset, 0)`` with the torque that holds it there, and
``u = u* - K (x - x*)`` with ``K = R^-1 B^T X`` from the continuous algebraic Riccati equation.
Angle errors of wrapped joints are taken modulo 2 pi into ``[-pi, pi)``; saturation is left to
the environment. With the defaults ``Q = I``, ``R = 1`` the seed-002 Pendubot gives
``K = [-40.67, -40.23, -7.54, -5.29]`` (MODELS.md §4).

The helpers here (:func:`wrap_angle`, :func:`goal_state`, :func:`equilibrium_torque`,
:func:`lqr_gain`, :class:`PlantModel`) are shared by the swing-up and Takagi-Sugeno controllers;
they reach the plant only through ``task.plant_model`` and ``task.plant_params()``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import ClassVar

import numpy as np
import scipy.linalg

from fuzzygym.controllers.base import Controller, Parameter
from fuzzygym.controllers.batch import BatchController
from fuzzygym.controllers.registry import register
from fuzzygym.envs.angles import wrap_angle
from fuzzygym.envs.linearize import linearize
from fuzzygym.envs.tasks import TaskSpec


def goal_state(task: TaskSpec) -> np.ndarray:
    """The constant goal ``(reference offset, zero velocities)`` of a regulation task."""
    offset = np.asarray(task.reference.offset, dtype=np.float64)
    return np.concatenate([offset, np.zeros_like(offset)])


def wrap_mask(task: TaskSpec) -> np.ndarray:
    """Per state entry: whether its error is taken modulo 2 pi (positions of wrapped joints)."""
    d = task.n_dof
    wrap = np.asarray(task.wrap or (False,) * d, dtype=bool)
    return np.concatenate([wrap, np.zeros(d, dtype=bool)])


def state_error(
    task: TaskSpec, x: np.ndarray, x_ref: np.ndarray, mask: np.ndarray | None = None
) -> np.ndarray:
    """``x - x_ref`` with the wrapped joints' angle errors in ``[-pi, pi)``."""
    mask = wrap_mask(task) if mask is None else mask
    error = np.asarray(x, dtype=np.float64) - x_ref
    error[mask] = wrap_angle(error[mask])
    return error


class PlantModel:
    """Fast access to a task's plant model for controllers that evaluate it every step."""

    def __init__(self, task: TaskSpec):
        self.plant = task.plant_model
        self.params = task.plant_params()
        self.p = self.params.to_array()
        self.n_state = self.plant.n_state
        self.n_act = self.plant.n_actuated
        self._out = np.empty(self.n_state)
        self._tau = np.zeros(self.n_act)

    def dxdt(self, x: np.ndarray, tau) -> np.ndarray:
        self._tau[:] = tau
        self.plant.derivative(0.0, np.asarray(x, dtype=np.float64), self._tau, self.p, self._out)
        return self._out.copy()

    def affine(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(f, G)`` with ``dx/dt = f + G tau`` at ``x`` (the plants are affine in the torque)."""
        f = self.dxdt(x, 0.0)
        g = np.empty((self.n_state, self.n_act))
        for j in range(self.n_act):
            tau = np.zeros(self.n_act)
            tau[j] = 1.0
            g[:, j] = self.dxdt(x, tau) - f
        return f, g

    def energy(self, x: np.ndarray) -> float:
        return float(self.plant.energy(np.asarray(x, dtype=np.float64), self.params))


def equilibrium_torque(task: TaskSpec, x0: np.ndarray, tol: float = 1e-6) -> np.ndarray:
    """The torque that makes ``x0`` (zero velocities) an equilibrium: ``dx/dt(x0, u0) = 0``.

    Solved by least squares on the accelerations (the plant is affine in the torque); raises
    ``ValueError`` if ``x0`` is no equilibrium for any torque.
    """
    model = PlantModel(task)
    f, g = model.affine(np.asarray(x0, dtype=np.float64))
    d = task.n_dof
    u0, *_ = np.linalg.lstsq(g[d:], -f[d:], rcond=None)
    residual = np.abs(f[d:] + g[d:] @ u0).max()
    if residual > tol * max(1.0, np.abs(f).max()):
        raise ValueError(
            f"{np.asarray(x0).tolist()} is not an equilibrium of {task.plant} (residual {residual:.3g})"
        )
    return u0


def lqr_gain(a: np.ndarray, b: np.ndarray, q: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(K, X)``: the continuous-time LQR gain (``u = -K x``) and the Riccati solution."""
    x = scipy.linalg.solve_continuous_are(a, b, q, r)
    k = np.linalg.solve(r, b.T @ x)
    return k, x


def batch_matvec(matrices: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """``matrices[i] @ vectors[i]`` for every copy ``i``: ``(N, m, n)`` times ``(N, n)`` -> ``(N, m)``.

    One stacked ``matmul``, which hands each copy to the same BLAS call (``dot`` for one row,
    ``gemv`` for several) that a single ``M @ v`` makes, so every row is the single product to
    the last bit (an ``einsum`` or ``v @ M.T`` may sum in another order)."""
    return np.matmul(matrices, vectors[:, :, None])[:, :, 0]


def batch_quadratic(matrices: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """``vectors[i] @ matrices[i] @ vectors[i]`` per copy, ``(N,)``, as the single ``v @ X @ v``
    computes it (row vector times matrix, then a dot product)."""
    rows = np.matmul(vectors[:, None, :], matrices)  # (N, 1, n): the single's ``v @ X``
    return np.matmul(rows, vectors[:, :, None])[:, 0, 0]


def linearize_task(task: TaskSpec, x0: np.ndarray, u0: np.ndarray | None = None):
    """``(A, B, u0)``: the task's plant linearised at ``x0`` under its holding torque."""
    x0 = np.asarray(x0, dtype=np.float64)
    if u0 is None:
        u0 = equilibrium_torque(task, x0)
    a, b = linearize(task.plant_model, task.plant_params(), x0, u0)
    return a, b, np.asarray(u0, dtype=np.float64)


def lqr_parameters(
    prefix: str = "", defaults: tuple[float, float, float] = (1.0, 1.0, 1.0)
) -> tuple[Parameter, ...]:
    q_angle, q_velocity, r = defaults
    return (
        Parameter(
            f"{prefix}q_angle", q_angle, 1e-3, 1e3, "LQR state weight on each angle error (1/rad^2)", log=True
        ),
        Parameter(
            f"{prefix}q_velocity",
            q_velocity,
            1e-3,
            1e3,
            "LQR state weight on each velocity error (s^2/rad^2)",
            log=True,
        ),
        Parameter(f"{prefix}r", r, 1e-3, 1e3, "LQR torque weight (1/unit^2 of the task's torque)", log=True),
    )


def lqr_weights(task: TaskSpec, q_angle: float, q_velocity: float, r: float) -> tuple[np.ndarray, np.ndarray]:
    d = task.n_dof
    q = np.diag([q_angle] * d + [q_velocity] * d)
    return q, np.eye(task.plant_model.n_actuated) * r


@register
class LQR(Controller):
    """LQR balancing about the upright goal: ``u = u* - K (x - x*)`` (angle errors wrapped).

    ``Q = diag(q_angle, q_angle, q_velocity, q_velocity)``, ``R = r``; the defaults ``Q = I``,
    ``R = 1`` are the check of MODELS.md §4 (no seed prints an LQR design; the thesis says it
    "analysed the data of a controller designed by LQR" to pick its fuzzy balancing gains).
    Balancing only: on a swing-up task an LQR alone does not belong.
    """

    name = "lqr"
    supported_tasks = ("pendubot-balance",)
    batch_class: ClassVar[type[BatchController]]  # LQRBatch, set below

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        return lqr_parameters()

    def __init__(self, task, params=None):
        super().__init__(task, params)
        self.x_goal = goal_state(self.task)
        a, b, self.u0 = linearize_task(self.task, self.x_goal)
        q, r = lqr_weights(self.task, self.params["q_angle"], self.params["q_velocity"], self.params["r"])
        self.K, self.X = lqr_gain(a, b, q, r)
        self.A, self.B = a, b
        self._mask = wrap_mask(self.task)

    def act(self, observation: np.ndarray) -> np.ndarray:
        x = np.asarray(observation[: 2 * self.n_dof], dtype=np.float64)
        error = state_error(self.task, x, self.x_goal, self._mask)
        return self.u0 - self.K @ error


def batch_state_error(x: np.ndarray, x_ref: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """:func:`state_error` for ``(N, n_state)`` states (``x_ref`` broadcast against them)."""
    error = np.asarray(x, dtype=np.float64) - x_ref
    error[:, mask] = wrap_angle(error[:, mask])
    return error


class LQRBatch(BatchController):
    """:class:`LQR` on N copies: their gains ``K`` ``(N, m, n)`` (one per q/r set), holding
    torques and goals stacked; ``u = u* - K x~`` per copy in one stacked product."""

    per_copy = ("K", "u0", "x_goal")

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        self.K = self.stacked("K")
        self.u0 = self.stacked("u0")
        self.x_goal = self.stacked("x_goal")
        self._mask = wrap_mask(self.task)

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        """Stateless: nothing to forget."""

    def act(self, observations: np.ndarray) -> np.ndarray:
        x = np.asarray(observations, dtype=np.float64)[:, : 2 * self.n_dof]
        error = batch_state_error(x, self.x_goal, self._mask)
        return self.u0 - batch_matvec(self.K, error)


LQR.batch_class = LQRBatch
