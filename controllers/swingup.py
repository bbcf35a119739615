"""Energy-shaping swing-up with collocated partial feedback linearisation, caught by LQR.

The classical Pendubot baseline of CONTROLLERS.md §C ("a swing-up that users know ... switched
to LQR near the top"), in the form of Spong's collocated partial feedback linearisation with
an energy-pumping term, as the RealAIGym ``double_pendulum`` project's "energy shaping + PFL"
Pendubot entry uses it:

1. Partial feedback linearisation of the actuated joint: the plant is affine in the torque,
   ``q1'' = alpha(x) tau + beta(x)`` (``alpha``, ``beta`` evaluated from ``task.plant_model``
   every sample), so ``tau = (v - beta) / alpha`` makes ``q1'' = v``.
2. Outer loop: ``v = -kp q1~ - kv q1' + ke (E - E*) / dE * q2'`` where ``q1~`` is the shoulder
   error to the goal wrapped into ``[-pi, pi)``, ``E`` the plant's energy
   (``task.plant_model.energy``), ``E*`` its value at the upright goal and ``dE = E* - E(rest)``
   (the energy the swing-up must inject; ``rest`` is the task's initial state). While the
   energy is short (``E < E*``) the last term accelerates link 1 against link 2's motion and
   pumps energy in; the PD part draws link 1 to the top.
3. Catch: ``x~^T X x~ < rho`` (``x~`` the wrapped deviation from the goal, ``X`` the Riccati
   solution of the LQR below) switches to ``u = u* - K x~``; if the deviation grows past
   ``release * rho`` the LQR has missed and the swing-up resumes (so a failed catch is
   retried). With ``Q = I``, ``R = 1`` the saturated LQR recovers from every sampled start with
   ``x~^T X x~ < 10`` on the seed-002 Pendubot and ``< 4`` on the RealAIGym one (400 random
   starts, 3 s each).

Units: ``kp`` 1/s^2, ``kv`` 1/s and ``ke`` 1/s are gains on ``q1''`` and therefore the same kind
of number on both plants; ``rho`` is in the units of ``x~^T X x~`` (the LQR's cost-to-go).

How the defaults were found: a seeded random search (``numpy.random.default_rng(7)``, 250
samples, log-uniform ``kp`` in [2, 100], ``kv`` in [0.5, 20], ``ke`` in [1, 100], ``rho`` in
[2, 30], ``release`` in [2, 20]) on both swing-up tasks at once, each sample scored by success
from the nominal start and from four perturbed starts per task (10 episodes); the ten samples
scoring at least 9 were rerun through this class from the nominal start plus 12 random starts
per task (``|dq| <= 0.1 rad``, ``|dq'| <= 0.2 rad/s``) and the best kept, rounded to three
digits: sample 171, 25 of 26 successes on each of two such draws (seeds 11 and 12). From the
nominal starts it catches for good at 1.07 s (seed-002 Pendubot, third attempt) and 2.98 s
(RealAIGym, fifth attempt). ``rho`` lies above the LQR's verified region, so early catches are
attempts that the ``release`` test abandons and retries; the outcome of a single start is
sensitive (the swing-up is chaotic), the success rate over starts is what the search measured.
The same defaults serve both tasks.

On design A.0 (``realaigym-pendubot-a0``, the v1 board) those defaults do not swing up in 10 s;
its own defaults come from the same search run there (``default_rng(7)``, 250 samples, the same
ranges): 78 samples succeed from the nominal start; of those, the ones succeeding from all 8
starts spread by ``(0.1, 0.1, 0.2, 0.2)`` (seeds 1-8) were rerun from 16 more (seeds 100-115)
and, among those succeeding from all 16, the one with the highest v1 score kept (sample 72,
rounded to three digits; v1 0.872 from the nominal start).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from typing import ClassVar, cast

import numpy as np

from fuzzygym.controllers.base import Controller, Parameter
from fuzzygym.controllers.batch import BatchController
from fuzzygym.controllers.lqr import (
    PlantModel,
    batch_matvec,
    batch_quadratic,
    batch_state_error,
    goal_state,
    linearize_task,
    lqr_gain,
    lqr_parameters,
    lqr_weights,
    state_error,
    wrap_mask,
)
from fuzzygym.controllers.registry import register
from fuzzygym.envs.plants.kernels import plant_kernel, unbound
from fuzzygym.envs.tasks import TaskSpec

# Defaults per task (see the module docstring for how they were found).
DEFAULTS: dict[str, dict[str, float]] = {
    "pendubot-swingup": {"kp": 6.14, "kv": 4.66, "ke": 95.8, "rho": 26.2, "release": 2.2},
    "realaigym-pendubot": {"kp": 6.14, "kv": 4.66, "ke": 95.8, "rho": 26.2, "release": 2.2},
    "realaigym-pendubot-a0": {"kp": 5.66, "kv": 3.49, "ke": 3.68, "rho": 8.09, "release": 8.50},
}


@register
class EnergyLQR(Controller):
    """Energy-pumping collocated PFL swing-up switched to LQR near the top (module docstring).

    ``mode`` is ``"swingup"`` or ``"lqr"``; ``catch_time`` is the time of the last switch to
    LQR (s) or ``None``; ``catches`` counts the switches.
    """

    name = "energy-lqr"
    supported_tasks = ("pendubot-swingup", "realaigym-pendubot", "realaigym-pendubot-a0")
    batch_class: ClassVar[type[BatchController]]  # EnergyLQRBatch, set below

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        d = DEFAULTS[task.name]
        return (
            Parameter(
                "kp",
                d["kp"],
                0.5,
                200.0,
                "PD stiffness on the shoulder error, as q1'' per rad (1/s^2)",
                log=True,
            ),
            Parameter(
                "kv",
                d["kv"],
                0.05,
                50.0,
                "PD damping on the shoulder rate, as q1'' per rad/s (1/s)",
                log=True,
            ),
            Parameter("ke", d["ke"], 0.1, 200.0, "energy pumping gain on (E - E*)/dE * q2' (1/s)", log=True),
            Parameter(
                "rho", d["rho"], 0.1, 100.0, "catch when the LQR cost-to-go x~^T X x~ is below this", log=True
            ),
            Parameter(
                "release",
                d["release"],
                1.0,
                50.0,
                "give the LQR up when x~^T X x~ exceeds release * rho",
                log=True,
            ),
            *lqr_parameters(),
        )

    def __init__(self, task, params=None):
        super().__init__(task, params)
        self.model = PlantModel(self.task)
        self.x_goal = goal_state(self.task)
        a, b, self.u0 = linearize_task(self.task, self.x_goal)
        q, r = lqr_weights(self.task, self.params["q_angle"], self.params["q_velocity"], self.params["r"])
        self.K, self.X = lqr_gain(a, b, q, r)
        self.energy_goal = self.model.energy(self.x_goal)
        self.energy_gap = self.energy_goal - self.model.energy(
            np.asarray(self.task.initial_state, dtype=np.float64)
        )
        if not self.energy_gap > 0:
            raise ValueError(
                f"{self.task.name}: the goal has no more energy than the start; nothing to swing up"
            )
        self._mask = wrap_mask(self.task)
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.mode = "swingup"
        self.catch_time: float | None = None
        self.catches = 0
        self._step = 0

    def cost_to_go(self, error: np.ndarray) -> float:
        return float(error @ self.X @ error)

    def swingup_torque(self, x: np.ndarray, error: np.ndarray) -> float:
        p = self.params
        f, g = self.model.affine(x)
        alpha, beta = float(g[2, 0]), float(f[2])
        energy = (self.model.energy(x) - self.energy_goal) / self.energy_gap
        v = -p["kp"] * error[0] - p["kv"] * x[2] + p["ke"] * energy * x[3]
        return (v - beta) / alpha

    def act(self, observation: np.ndarray) -> np.ndarray:
        x = np.asarray(observation[: 2 * self.n_dof], dtype=np.float64)
        error = state_error(self.task, x, self.x_goal, self._mask)
        cost = self.cost_to_go(error)
        rho = self.params["rho"]
        if self.mode == "swingup" and cost < rho:
            self.mode = "lqr"
            self.catch_time = self._step * self.dt
            self.catches += 1
        elif self.mode == "lqr" and cost > self.params["release"] * rho:
            self.mode = "swingup"
        self._step += 1
        if self.mode == "lqr":
            return self.u0 - self.K @ error
        return np.array([self.swingup_torque(x, error)])


_derivative = unbound("_derivative")  # the plant's: bound per plant by affine_kernel


def _affine(x, p, f, g):  # pragma: no cover - compiled
    """:func:`affine_kernel`'s kernel, with ``_derivative`` bound."""
    n, m = x.shape[0], g.shape[2]
    tau = np.zeros(m)
    out = np.empty(x.shape[1])
    for k in range(n):
        tau[:] = 0.0
        _derivative(0.0, x[k], tau, p, f[k])
        for j in range(m):
            tau[:] = 0.0
            tau[j] = 1.0
            _derivative(0.0, x[k], tau, p, out)
            for i in range(x.shape[1]):
                g[k, i, j] = out[i] - f[k, i]


@functools.cache
def affine_kernel(derivative: Callable) -> Callable:
    """A compiled ``kernel(x, p, f, g)`` writing, for every row of the states ``x`` ``(N, n)``,
    ``f = dx/dt(x, 0)`` ``(N, n)`` and ``g[:, :, j] = dx/dt(x, e_j) - f`` ``(N, n, m)`` of the
    plant ``derivative`` (parameters ``p``): :meth:`PlantModel.affine` row by row, the same
    calls in the same order. Compiled per plant from one template and cached on disk
    (:func:`~fuzzygym.envs.plants.kernels.plant_kernel`)."""
    return plant_kernel(_affine, {"_derivative": derivative}, error_model="numpy")


def batch_affine(model: PlantModel, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(f, G)`` of :meth:`PlantModel.affine` for states ``(N, n)``: ``(N, n)``, ``(N, n, m)``."""
    x = np.ascontiguousarray(x, dtype=np.float64)
    f = np.empty((x.shape[0], model.n_state))
    g = np.empty((x.shape[0], model.n_state, model.n_act))
    affine_kernel(model.plant.derivative)(x, model.p, f, g)
    return f, g


class EnergyLQRBatch(BatchController):
    """:class:`EnergyLQR` on N copies. Per copy: the LQR ``K``, ``X`` (from its q/r), gains,
    ``rho`` and ``release`` stacked; the catch state in arrays (``caught``, ``catch_time`` with
    NaN for none yet, ``catches``). The single controllers' ``mode`` and ``catch_time`` are not
    updated; read :attr:`modes` and :attr:`catch_time` here."""

    per_copy = (
        "x_goal",
        "u0",
        "K",
        "X",
        "energy_goal",
        "energy_gap",
        "kp",
        "kv",
        "ke",
        "rho",
        "release",
        "caught",
        "catch_time",
        "catches",
    )

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        first = cast(EnergyLQR, self.singles[0])
        self.model = first.model  # the task's nominal plant: one for every copy
        self.dt = first.dt
        self.x_goal = self.stacked("x_goal")
        self.u0 = self.stacked("u0")
        self.K = self.stacked("K")
        self.X = self.stacked("X")
        self.energy_goal = self.stacked("energy_goal")
        self.energy_gap = self.stacked("energy_gap")
        self.kp, self.kv, self.ke, self.rho, self.release = (
            self.column(name) for name in ("kp", "kv", "ke", "rho", "release")
        )
        self._mask = wrap_mask(self.task)
        self.reset()

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        self.caught = np.zeros(self.n, dtype=np.bool_)
        self.catch_time = np.full(self.n, np.nan)
        self.catches = np.zeros(self.n, dtype=np.int64)
        self._step = 0

    @property
    def modes(self) -> list[str]:
        """Per copy, the single controller's ``mode``: ``"lqr"`` or ``"swingup"``."""
        return ["lqr" if caught else "swingup" for caught in self.caught]

    def swingup_torque(self, x: np.ndarray, error: np.ndarray) -> np.ndarray:
        """:meth:`EnergyLQR.swingup_torque` per row, ``(N,)``."""
        f, g = batch_affine(self.model, x)
        alpha, beta = g[:, 2, 0], f[:, 2]
        energy = (self.model.plant.energy(x, self.model.params) - self.energy_goal) / self.energy_gap
        v = -self.kp * error[:, 0] - self.kv * x[:, 2] + self.ke * energy * x[:, 3]
        return (v - beta) / alpha

    def act(self, observations: np.ndarray) -> np.ndarray:
        x = np.asarray(observations, dtype=np.float64)[:, : 2 * self.n_dof]
        error = batch_state_error(x, self.x_goal, self._mask)
        cost = batch_quadratic(self.X, error)
        catch = ~self.caught & (cost < self.rho)
        release = self.caught & (cost > self.release * self.rho)
        self.caught = (self.caught | catch) & ~release
        self.catch_time[catch] = self._step * self.dt
        self.catches += catch
        self._step += 1
        with np.errstate(all="ignore"):  # the branch a copy does not take may overflow
            lqr = self.u0 - batch_matvec(self.K, error)
            swing = self.swingup_torque(x, error)
        return np.where(self.caught[:, None], lqr, swing[:, None])


EnergyLQR.batch_class = EnergyLQRBatch
