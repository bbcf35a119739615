"""RealAIGym's robustness leaderboard, ``robustness_v2`` (Pendubot), as a leaderboard suite.

The protocol of the public ``double_pendulum`` project (:data:`REFERENCE`), as data
(:class:`Protocol`, :data:`V2`) and code: :func:`robustness_v2` runs every episode of it as
batched rollouts that keep only how each episode ends
(:func:`fuzzygym.controllers.rollout.run_batch_ends`) and scores them as the reference does;
:func:`robustness_v2_score` is the overall score alone, for a tuner, and
:func:`robustness_v2_scores` (:func:`robustness_v2_results`) that of many sets in one batch. The
published board is :data:`PUBLISHED` (``realaigym.PUBLISHED_BOARDS["robustness_v2"]``).
On the leaderboard (:func:`fuzzygym.leaderboard.protocol.robustness_metrics`), every row of
a task that declares the v2 board (:func:`applies`) carries its robustness_v2 of seed 0 as
metrics (:func:`as_metrics`), ranked in that task's section among :data:`PUBLISHED`.

What the reference does (``leaderboard/pendubot/robustness_v2/benchmark_controller.py`` and
``sim_parameters.py``, ``src/python/double_pendulum/analysis/benchmark.py`` (``benchmarker``),
``analysis/benchmark_scores.py``, ``simulation/simulation.py`` (``Simulator``),
``simulation/perturbations.py``, ``model/plant.py``, ``analysis/utils.py``), and how it is done here:

- Plant: design C.1 / model 1.0 with ``Ir``, ``b``, ``cf`` zero and torque limit ``[6, 0]`` N m,
  RK4 at ``dt = 0.002`` s for ``t_final = 10`` s from ``x0 = (0, 0, 0, 0)`` (5000 steps: the
  reference's ``while t < tf`` with ``t += dt`` stops there too). Here: the task's own plant
  (``realaigym-pendubot``; its nominal parameters are read from the task when the suite runs),
  which must have that period, horizon, start and limit.
- Success (``check_only_final_state=True``): the final state, angles wrapped as its
  ``wrap_angles_top`` (``q1 mod 2 pi``, ``q2`` into ``[-pi, pi)``), strictly within
  ``epsilon = (0.35, 0.35, 1, 1)`` of ``goal = (pi, 0, 0, 0)`` (:func:`final_state_success`).
  An episode that the simulator ends early (the state left the task's bounds: diverged) fails.
- ``model``: 10 parameters, 21 levels each, one episode per level, the others nominal:
  ``Ir`` in ``linspace(0, 1e-4)``; ``m1r1``, ``I1``, ``m2r2``, ``m2``, ``I2`` at
  ``linspace(0.75, 1.25)`` times nominal (``get_par_list``; ``m1r1`` and ``m2r2`` change
  ``r1 = m1r1 / m1`` and ``r2 = m2r2 / m2``, the masses kept); ``b1``, ``b2`` in
  ``linspace(-0.1, 0.1)``; ``cf1``, ``cf2`` in ``linspace(-0.2, 0.2)``. The negative damping and
  friction the reference sweeps through are outside this project's plant checks: these episodes
  run on a copy of the task whose parameter record lets ``b`` and ``cf`` take any finite value
  (same dynamics, same compiled step; :func:`sweep_task`). The Ir sweep uses the reference
  plant's gear ratio, ``DoublePendulumPlant(gear_ratio=6)`` (its benchmarker passes none): the
  task's ``gr``, which is 6.
- ``measurement_noise``: Gaussian noise on the measured velocities (``meas_noise_mode="vel"``),
  sigma in ``linspace(0, 0.5)`` rad/s, 10 repetitions a level (the benchmarker's default
  ``repetitions``); a level passes when more than half of them succeed. Here: the observation
  noise layer (:class:`~fuzzygym.envs.batch_perturbations.BatchObservationNoise`) with std
  ``(0, 0, sigma, sigma)``.
- ``u_noise``: Gaussian noise on the applied torque of joint 1 (``u_noise_sigmas`` is sigma
  where the torque limit is not 0), sigma in ``linspace(0, 1.1)`` N m, then clipped to the
  limit; 10 repetitions, a level passes above half. Here: the torque-noise layer with std
  ``sigma / 6`` (action units).
- ``u_responsiveness``: ``nu = last + k (u - last)`` clipped to the limit, ``last`` the torque
  applied one step before, k in ``linspace(0.1, 2.0)``; one episode a level. Here:
  :class:`~fuzzygym.envs.batch_perturbations.BatchTorqueResponse`.
- ``delay``: the measured state (``delay_mode="posvel"``: positions and velocities) delayed by
  ``int(delay / dt)`` steps, the start until then, delay in ``linspace(0, 0.04)`` s (0 to 20
  steps); one episode a level. Here: :class:`~fuzzygym.envs.batch_perturbations.BatchMeasurementDelay`.
- ``perturbation``: 50 episodes, each with 3 Gaussian torque pulses per joint
  (``get_random_gauss_perturbation_array``: 6 centres at least ``min_t_dist = 1`` s apart,
  shuffled over the joints; widths sigma uniform in ``[0.05, 0.1]`` s, amplitudes of magnitude
  uniform in ``[0.5, 5]`` N m with a random sign), sampled on ``arange(0, 10, dt)`` and added
  after the torque limit at index ``int(t / dt)`` of the simulator's accumulated time (which
  lags the step index by one over much of the episode: reproduced). The pulses drawn for joint
  2 reach no joint: the Pendubot's input matrix ``B = [[1, 0], [0, 0]]`` (``torque_limit[1] ==
  0``) drops them. Here: :class:`~fuzzygym.envs.batch_perturbations.BatchAddedTorque`, the
  copy's torque limit widened by :data:`PERTURBATION_ROOM` (the controller's command is still
  clipped at 6 N m).
- Score per category: ``model`` the fraction of its 210 successes, the noise categories the
  fraction of passing levels, the others the fraction of successes; overall
  ``1/6 model + 1/6 measurement_noise + ... + 1/6 perturbation`` (``create_leaderboard.py``).

Where the project's conventions differ from the reference's arithmetic (not its model): the
controller reads a float32 observation and its torque reaches the plant as a float32 action
clipped to the limit (so the responsiveness filter sees the clipped command; the reference's
controllers clip their own outputs); random draws come from seeded streams
(``numpy.random.default_rng``) instead of the reference's unseeded global ``numpy.random``, so
a seed gives the same score every time. Episode ``r`` of a repeated category has the seed
``seed * SEED_STRIDE + r`` (the same noise stream, scaled, at every level of a category); the
perturbation pulses of episode ``r`` are drawn from ``default_rng([seed, PERTURBATION_SALT, r])``.

Measured here (one core, ``OMP_NUM_THREADS=1``): ``energy-lqr`` (paper defaults, seed 0) scores
:data:`ENERGY_LQR_V2` (0.736 overall: model 73.8 %, velocity noise 47.6 %, torque noise 85.7 %,
torque response 95.2 %, delay 57.1 %, perturbations 82 %); its 722 episodes, as one batch, took 3.8-4.8 s
(4.6 s as the two batches they were before; 12 s, keeping every trace, on an earlier, slower
machine of this project).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from fuzzygym.controllers import load_parameter_file, make
from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.controllers.batch import make_batch, parameter_key
from fuzzygym.controllers.rollout import EpisodeEnd, run_batch, run_batch_ends
from fuzzygym.envs import checks
from fuzzygym.envs.batch_perturbations import from_chains
from fuzzygym.envs.plants import Plant, get_plant
from fuzzygym.envs.plants.base import FINITE
from fuzzygym.envs.tasks import TaskSpec, configure, get_task
from fuzzygym.evaluation import realaigym

REFERENCE = {
    "repo": "dfki-ric-underactuated-lab/double_pendulum",
    "commit": "1e8544e67f3da72a51ee52fbbb278e131ce2a43f",
    "files": (
        "leaderboard/pendubot/robustness_v2/benchmark_controller.py",
        "leaderboard/pendubot/robustness_v2/sim_parameters.py",
        "leaderboard/pendubot/robustness_v2/create_leaderboard.py",
        "src/python/double_pendulum/analysis/benchmark.py",
        "src/python/double_pendulum/analysis/benchmark_scores.py",
        "src/python/double_pendulum/analysis/utils.py",
        "src/python/double_pendulum/simulation/simulation.py",
        "src/python/double_pendulum/simulation/perturbations.py",
        "src/python/double_pendulum/model/plant.py",
    ),
}
"""Where the protocol comes from."""

# The categories, in the order of the reference's score dict and of create_leaderboard.py's sum.
CATEGORIES = ("model", "measurement_noise", "u_noise", "u_responsiveness", "delay", "perturbation")
# The published board's column titles for them (create_leaderboard.py's header).
BOARD_COLUMNS = {
    "model": "Model [%]",
    "measurement_noise": "Velocity Noise [%]",
    "u_noise": "Torque Noise [%]",
    "u_responsiveness": "Torque Step Response [%]",
    "delay": "Time delay [%]",
    "perturbation": "Perturbations [%]",
}
MODEL_PARAMETERS = ("Ir", "m1r1", "I1", "b1", "cf1", "m2r2", "m2", "I2", "b2", "cf2")
SIGNED_PARAMETERS = ("b1", "b2", "cf1", "cf2")  # swept through negative values
SEED_STRIDE = 1000  # episode r of a repeated category: seed * SEED_STRIDE + r
PERTURBATION_SALT = 4243
ACTUATOR_LIMIT = 6.0  # N m, sim_parameters.py: mpar.set_torque_limit([6.0, 0.0])


@dataclasses.dataclass(frozen=True)
class Protocol:
    """The robustness_v2 protocol's settings (:data:`V2`; the defaults are the reference's).

    Grids are ``numpy.linspace(low, high, n_var)``, the relative model grids ``get_par_list``
    (``n_var`` made odd). A smaller protocol (``dataclasses.replace(V2, n_var=3, ...)``) runs
    the same code on fewer episodes."""

    n_var: int = 21
    model_parameters: tuple[str, ...] = MODEL_PARAMETERS
    relative: tuple[float, float] = (0.75, 1.25)
    ir_range: tuple[float, float] = (0.0, 1e-4)
    b_range: tuple[float, float] = (-0.1, 0.1)
    cf_range: tuple[float, float] = (-0.2, 0.2)
    meas_noise_mode: str = "vel"
    meas_noise_range: tuple[float, float] = (0.0, 0.5)
    u_noise_range: tuple[float, float] = (0.0, 1.1)
    u_response_range: tuple[float, float] = (0.1, 2.0)
    delay_mode: str = "posvel"
    delay_range: tuple[float, float] = (0.0, 0.04)
    repetitions: int = 10
    perturbation_repetitions: int = 50
    perturbations_per_joint: int = 3
    perturbation_min_t_dist: float = 1.0
    perturbation_sigma_minmax: tuple[float, float] = (0.05, 0.1)
    perturbation_amp_minmax: tuple[float, float] = (0.5, 5.0)
    epsilon: tuple[float, float, float, float] = (0.35, 0.35, 1.0, 1.0)
    goal: tuple[float, float, float, float] = (math.pi, 0.0, 0.0, 0.0)
    dt: float = 0.002
    t_final: float = 10.0
    x0: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    # The categories run and scored (the overall is their mean), and the success test: the final
    # state within ``epsilon`` (robustness_v2), or any state of the episode (robustness_v1's
    # ``check_only_final_state=False``).
    categories: tuple[str, ...] = CATEGORIES
    final_state_only: bool = True
    name: str = "robustness_v2"

    def __post_init__(self) -> None:
        checks.integer("n_var", self.n_var, 1)
        checks.integer("repetitions", self.repetitions, 1, SEED_STRIDE)
        checks.integer("perturbation_repetitions", self.perturbation_repetitions, 1, SEED_STRIDE)
        checks.integer("perturbations_per_joint", self.perturbations_per_joint, 1)
        unknown = sorted(set(self.model_parameters) - set(MODEL_PARAMETERS))
        if unknown:
            raise ValueError(f"unknown model parameter(s) {unknown}; choose from {list(MODEL_PARAMETERS)}")
        if self.meas_noise_mode not in ("vel", "posvel"):
            raise ValueError(f"meas_noise_mode = {self.meas_noise_mode!r}; choose 'vel' or 'posvel'")
        if self.delay_mode not in ("vel", "posvel"):
            raise ValueError(f"delay_mode = {self.delay_mode!r}; choose 'vel' or 'posvel'")
        unknown = sorted(set(self.categories) - set(CATEGORIES))
        if unknown or not self.categories:
            raise ValueError(f"categories = {self.categories!r}: choose some of {list(CATEGORIES)}")

    def _grid(self, bounds: tuple[float, float]) -> np.ndarray:
        return np.linspace(bounds[0], bounds[1], self.n_var)

    def model_levels(self, nominal: Mapping[str, float]) -> dict[str, np.ndarray]:
        """Per swept parameter, its values (``benchmark_controller.py``'s ``modelpar_var_lists``)."""
        lo, hi = self.relative
        m1r1 = nominal["m1"] * nominal["r1"]
        m2r2 = nominal["m2"] * nominal["r2"]
        grids = {
            "Ir": self._grid(self.ir_range),
            "m1r1": par_list(m1r1, lo, hi, self.n_var),
            "I1": par_list(nominal["I1"], lo, hi, self.n_var),
            "b1": self._grid(self.b_range),
            "cf1": self._grid(self.cf_range),
            "m2r2": par_list(m2r2, lo, hi, self.n_var),
            "m2": par_list(nominal["m2"], lo, hi, self.n_var),
            "I2": par_list(nominal["I2"], lo, hi, self.n_var),
            "b2": self._grid(self.b_range),
            "cf2": self._grid(self.cf_range),
        }
        return {name: grids[name] for name in self.model_parameters}

    def meas_noise_sigmas(self) -> np.ndarray:
        return self._grid(self.meas_noise_range)

    def u_noise_sigmas(self) -> np.ndarray:
        return self._grid(self.u_noise_range)

    def u_responses(self) -> np.ndarray:
        return self._grid(self.u_response_range)

    def delays(self) -> np.ndarray:
        return self._grid(self.delay_range)

    def delay_steps(self) -> list[int]:
        """Steps of delay per level: the reference's ``n_delay - 1 = int(delay / dt)``."""
        return [int(delay / self.dt) for delay in self.delays()]

    @property
    def horizon_steps(self) -> int:
        """The reference's step count: ``t += dt`` while ``t < t_final``."""
        return len(_step_indices(self.dt, self.t_final))


@functools.cache
def _step_indices(dt: float, t_final: float) -> np.ndarray:
    """Per step of the reference's loop (``t += dt`` while ``t < t_final``), ``int(t / dt)`` of
    its accumulated time ``t`` at the step's start (read-only)."""
    t, indices = 0.0, []
    while t < t_final:
        indices.append(int(t / dt))
        t += dt
    out = np.array(indices, dtype=np.int64)
    out.flags.writeable = False
    return out


V2 = Protocol()
# The archived robustness_v1 board's protocol (robustness_v1/benchmark_controller.py and
# sim_parameters.py, design A.0 / model 2.0): the same grids, no perturbation category, an
# episode succeeds when any of its states is within (0.1, 0.1, 0.5, 0.5) of the goal
# (check_only_final_state=False), the overall 0.2 of each of the five categories.
V1 = Protocol(
    categories=CATEGORIES[:5], epsilon=(0.1, 0.1, 0.5, 0.5), final_state_only=False, name="robustness_v1"
)
"""robustness_v2 as the reference runs it (722 episodes)."""

PERTURBATION_ROOM = 2.0 * V2.perturbation_amp_minmax[1]  # N m the perturbation copies' limit is widened by


def par_list(x0: float, min_rel: float, max_rel: float, n: int) -> np.ndarray:
    """The reference's ``get_par_list`` (``analysis/utils.py``): ``linspace(min_rel, max_rel, n)
    * x0`` with ``n`` made odd, or ``linspace(0, max_rel, n) * x0`` where ``x0`` is 0."""
    if x0 != 0:
        if n % 2 == 0:
            n = n + 1
        li = np.linspace(min_rel, max_rel, n)
    else:
        li = np.linspace(0, max_rel, n)
    return li * x0


def final_state_success(state: np.ndarray, protocol: Protocol = V2) -> bool:
    """The reference's ``check_goal_success`` with ``check_only_final_state``: ``state`` (the
    final one) wrapped as ``wrap_angles_top`` and strictly within ``epsilon`` of ``goal``."""
    x = np.asarray(state, dtype=np.float64)
    y = np.copy(x)
    y[0] = x[0] % (2 * np.pi)
    y[1] = (x[1] + np.pi) % (2 * np.pi) - np.pi
    return bool(all(abs(y[j] - protocol.goal[j]) < protocol.epsilon[j] for j in range(4)))


def gauss_perturbation(rng: np.random.Generator, protocol: Protocol = V2) -> dict[str, np.ndarray]:
    """One draw of the reference's ``get_random_gauss_perturbation_array(t_final, dt,
    n_per_joint, min_t_dist, sigma_minmax, amplitude_min_max)``, the same operations on a seeded
    ``Generator``: ``{"array": (2, len(arange(0, t_final, dt))), "mu", "sigma", "amplitude":
    (2, n_per_joint)}`` (N m, s)."""
    n_per_joint, min_t_dist = protocol.perturbations_per_joint, protocol.perturbation_min_t_dist
    n = 2 * n_per_joint
    wiggle_room = (protocol.t_final - (n + 1) * min_t_dist) / n
    mu: list[float] = []
    for i in range(n):
        if i == 0:
            mu.append(min_t_dist + rng.random() * wiggle_room)
        else:
            mu.append(mu[-1] + min_t_dist + rng.random() * wiggle_room)
    rng.shuffle(mu)
    mus = np.reshape(mu, (2, n_per_joint))
    smin, smax = protocol.perturbation_sigma_minmax
    sigma = smin + rng.random((2, n_per_joint)) * (smax - smin)
    amin, amax = protocol.perturbation_amp_minmax
    amp_range = amax - amin
    amplitude = rng.uniform(-amp_range, amp_range, size=(2, n_per_joint))
    amplitude += amin * np.sign(amplitude)
    t = np.arange(0, protocol.t_final, protocol.dt)
    rows = []
    for j in range(2):
        gauss = [
            amplitude[j][i] * np.exp(-np.power(t - mus[j][i], 2.0) / (2 * sigma[j][i] ** 2.0))
            for i in range(n_per_joint)
        ]
        rows.append(np.sum(gauss, axis=0))
    return {"array": np.asarray(rows), "mu": mus, "sigma": sigma, "amplitude": amplitude}


def perturbation_torque(array: np.ndarray, protocol: Protocol = V2) -> np.ndarray:
    """The torque ``(steps, 1)`` added to joint 1 in each step: the reference's
    ``perturbation_array[0][int(t / dt)]`` with ``t`` its accumulated time (``t += dt``), 0 past
    the array's end. Joint 2's row is dropped by the Pendubot's input matrix."""
    indices = _step_indices(protocol.dt, protocol.t_final)
    torque = np.zeros((len(indices), 1))
    inside = indices < array.shape[1]
    torque[inside, 0] = array[0][indices[inside]]
    return torque


# --- the plant the model sweep needs -------------------------------------------------------


@functools.cache
def _signed_plant(plant: Plant) -> Plant:
    """``plant`` whose parameter record lets :data:`SIGNED_PARAMETERS` take any finite value
    (same fields in the same order, same defaults, same derivative)."""
    base = plant.params_type
    fields = []
    for f in dataclasses.fields(base):
        if f.name in SIGNED_PARAMETERS:
            metadata = {**f.metadata, "check": FINITE}
            fields.append((f.name, float, dataclasses.field(default=f.default, metadata=metadata)))
    signed = dataclasses.make_dataclass(f"{base.__name__}Signed", fields, bases=(base,), frozen=True)
    return dataclasses.replace(plant, params_type=signed)


@dataclasses.dataclass(frozen=True)
class SweepTask(TaskSpec):
    """A task whose plant parameters ``b1, b2, cf1, cf2`` may be negative (the reference's
    model sweep); everything else, the compiled step included, is the task's."""

    @property
    def plant_model(self) -> Plant:
        return _signed_plant(get_plant(self.plant))


def sweep_task(task: TaskSpec) -> SweepTask:
    """``task`` as a :class:`SweepTask`."""
    if isinstance(task, SweepTask):
        return task
    swept = SweepTask(**{f.name: getattr(task, f.name) for f in dataclasses.fields(TaskSpec)})
    swept.validate()
    return swept


def check_task(task: TaskSpec, protocol: Protocol = V2, horizon: bool = True) -> None:
    """Refuse a task the protocol is not defined on (``sim_parameters.py``), naming what differs."""
    expected = {
        "plant": "realaigym-pendubot",
        "engine": "analytic",
        "control_period": protocol.dt,
        "substeps": 1,
        "initial_state": tuple(protocol.x0),
        "torque_limit": (ACTUATOR_LIMIT,),
        "reference offset": tuple(protocol.goal[:2]),
    }
    if horizon:
        expected["horizon"] = protocol.t_final
    actual = {name: getattr(task, name) for name in expected if name != "reference offset"}
    actual["reference offset"] = tuple(task.reference.offset)
    for name, value in expected.items():
        got = actual[name]
        if isinstance(value, tuple):
            same = len(got) == len(value) and all(float(a) == float(b) for a, b in zip(got, value))
        else:
            same = got == value
        if not same:
            raise ValueError(
                f"task {task.name!r} has {name} = {got!r}; RealAIGym's {protocol.name} is defined for"
                f" {name} = {value!r} (the Pendubot of its sim_parameters.py)"
            )
    if task.horizon_steps != protocol.horizon_steps and horizon:
        raise ValueError(
            f"task {task.name!r} runs {task.horizon_steps} steps; the protocol {protocol.horizon_steps}"
        )


# --- the episodes ----------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Episode:
    """One episode of the protocol: its category, level (index into the category's grid; for
    ``model`` into ``parameter``'s), the level's value, repetition, seed, plant-parameter
    overrides and perturbation layer (``(name, settings)`` of
    :data:`~fuzzygym.envs.batch_perturbations.BATCH_LAYERS`, or ``None``)."""

    category: str
    level: int
    value: float
    repetition: int
    seed: int
    parameter: str | None = None
    params: Mapping[str, float] = dataclasses.field(default_factory=dict)
    layer: tuple[str, Mapping[str, Any]] | None = None


def episodes(task: TaskSpec, seed: int = 0, protocol: Protocol = V2) -> list[Episode]:
    """Every episode of ``protocol`` on ``task``, in category order."""
    seed = checks.integer("seed", seed, 0)
    nominal = task.plant_params().as_dict()
    out: list[Episode] = []
    for name, values in protocol.model_levels(nominal).items() if "model" in protocol.categories else ():
        for level, value in enumerate(values):
            value = float(value)
            if name == "m1r1":
                params = {"r1": value / nominal["m1"]}
            elif name == "m2r2":
                params = {"r2": value / nominal["m2"]}
            else:
                params = {name: value}
            out.append(Episode("model", level, value, 0, seed * SEED_STRIDE, name, params))
    limit = float(task.torque_limit[0])
    layer: tuple[str, dict[str, Any]]
    for level, sigma in enumerate(protocol.meas_noise_sigmas()):
        sigma = float(sigma)
        std = [0.0, 0.0, sigma, sigma] if protocol.meas_noise_mode == "vel" else [sigma] * 4
        for r in range(protocol.repetitions):
            layer = ("ObservationNoise", {"std": std})
            out.append(Episode("measurement_noise", level, sigma, r, seed * SEED_STRIDE + r, layer=layer))
    for level, sigma in enumerate(protocol.u_noise_sigmas()):
        sigma = float(sigma)
        for r in range(protocol.repetitions):
            layer = ("TorqueNoise", {"std": [sigma / limit]})
            out.append(Episode("u_noise", level, sigma, r, seed * SEED_STRIDE + r, layer=layer))
    for level, k in enumerate(protocol.u_responses()):
        layer = ("TorqueResponse", {"k": float(k)})
        out.append(Episode("u_responsiveness", level, float(k), 0, seed * SEED_STRIDE, layer=layer))
    for level, (delay, steps) in enumerate(zip(protocol.delays(), protocol.delay_steps())):
        layer = ("MeasurementDelay", {"steps": steps, "mode": protocol.delay_mode})
        out.append(Episode("delay", level, float(delay), 0, seed * SEED_STRIDE, layer=layer))
    for r in range(protocol.perturbation_repetitions if "perturbation" in protocol.categories else 0):
        drawn = gauss_perturbation(np.random.default_rng([seed, PERTURBATION_SALT, r]), protocol)
        torque = perturbation_torque(drawn["array"], protocol)
        layer = ("AddedTorque", {"torque": torque, "limit": limit, "torque_limit": limit + PERTURBATION_ROOM})
        out.append(Episode("perturbation", r, float(r), r, seed * SEED_STRIDE + r, layer=layer))
    return [e for e in out if e.category in protocol.categories]


def _resolve_params(params: Mapping[str, Any] | str | Path | None) -> dict[str, Any]:
    if params is None:
        return {}
    if isinstance(params, Mapping):
        return dict(params)
    if isinstance(params, (str, Path)):
        return load_parameter_file(params)
    raise ValueError(f"params = {params!r}: give None (the paper set), a dict of values or a parameter file")


def run_episodes(
    controller_name: str,
    task: TaskSpec,
    params: Mapping[str, Any] | None,
    chosen: Sequence[Episode],
    horizon: float | None = None,
    *,
    per_episode: Sequence[Mapping[str, Any] | None] | None = None,
) -> list[EpisodeTrace]:
    """The traces of ``chosen`` episodes, as one batch on :func:`sweep_task` (``horizon``: a
    shorter episode, for tests; the perturbation episodes' copies with their torque limit
    widened by :data:`PERTURBATION_ROOM`). The controller has ``params`` in every episode, or
    ``per_episode[i]`` in episode ``i`` (several parameter sets' episodes in the same batch)."""
    ends = _run(controller_name, task, params, chosen, horizon, per_episode, True)
    return [end for end in ends if isinstance(end, EpisodeTrace)]


def run_episode_ends(
    controller_name: str,
    task: TaskSpec,
    params: Mapping[str, Any] | None,
    chosen: Sequence[Episode],
    horizon: float | None = None,
    *,
    per_episode: Sequence[Mapping[str, Any] | None] | None = None,
) -> list[EpisodeEnd]:
    """:func:`run_episodes` keeping only how each episode ended (what the score reads), through
    :func:`~fuzzygym.controllers.rollout.run_batch_ends`: each the ``EpisodeEnd.of`` of its
    trace, without the traces' memory."""
    ends = _run(controller_name, task, params, chosen, horizon, per_episode, False)
    return [end for end in ends if isinstance(end, EpisodeEnd)]


def _run(
    controller_name: str,
    task: TaskSpec,
    params: Mapping[str, Any] | None,
    chosen: Sequence[Episode],
    horizon: float | None,
    per_episode: Sequence[Mapping[str, Any] | None] | None,
    log: bool,
) -> list[EpisodeTrace | EpisodeEnd]:
    """:func:`run_episodes` (``log``) or :func:`run_episode_ends`."""
    if per_episode is None:
        per_episode = [params] * len(chosen)
    elif len(per_episode) != len(chosen):
        raise ValueError(f"{len(per_episode)} parameter sets for {len(chosen)} episodes")
    swept: TaskSpec = sweep_task(task)
    if horizon is not None:
        swept = configure(swept, horizon=horizon)
    batch = make_batch(controller_name, task, list(per_episode))
    perturbations = from_chains(swept, _chains(chosen), params=[e.params for e in chosen])
    seeds = [e.seed for e in chosen]
    if log:
        return list(run_batch(batch, seeds, task=swept, perturbations=perturbations))
    return list(run_batch_ends(batch, seeds, task=swept, perturbations=perturbations))


def _chains(chosen: Sequence[Episode]) -> list[tuple[tuple[str, Mapping[str, Any]], ...]]:
    return [() if e.layer is None else (e.layer,) for e in chosen]


def episode_success(end: EpisodeEnd | EpisodeTrace, steps: int, protocol: Protocol = V2) -> bool:
    """Success of one episode of ``steps`` steps. With ``protocol.final_state_only`` (``end``:
    how it ended, e.g. ``EpisodeEnd.of`` a trace): it ran to the end and its final state passes
    :func:`final_state_success`. Otherwise (``end``: its trace): some state of it, the start
    included, passes that test (the reference loops over the whole trajectory)."""
    if protocol.final_state_only:
        if isinstance(end, EpisodeTrace):
            end = EpisodeEnd.of(end)
        return end.steps == steps and not end.diverged and final_state_success(end.state, protocol)
    if not isinstance(end, EpisodeTrace):
        raise ValueError(f"{protocol.name} tests every state of an episode: give its trace, not its end")
    return any_state_success(np.asarray(end.state), protocol)


def any_state_success(states: np.ndarray, protocol: Protocol) -> bool:
    """Whether some row of ``states`` ``(T, 4)`` passes :func:`final_state_success`."""
    x = np.asarray(states, dtype=np.float64)
    y = np.empty_like(x)
    y[:, 0] = x[:, 0] % (2 * np.pi)
    y[:, 1] = (x[:, 1] + np.pi) % (2 * np.pi) - np.pi
    y[:, 2:] = x[:, 2:4]
    inside = np.ones(len(x), dtype=bool)
    for j in range(4):
        inside &= np.abs(y[:, j] - protocol.goal[j]) < protocol.epsilon[j]
    return bool(inside.any())


# --- the score -------------------------------------------------------------------------------


def category_scores(successes: Mapping[str, Any]) -> dict[str, float]:
    """The reference's ``get_scores`` (``benchmark_scores.py``) of per-level successes shaped as
    :attr:`RobustnessResult.successes`: ``model`` all successes over all episodes; the noise
    categories the fraction of levels whose repetitions succeed on average more than half; the
    others the fraction of successes."""
    scores = {}
    if "model" in successes:
        model = [bool(s) for values in successes["model"].values() for s in values]
        scores["model"] = float(np.sum(model) / len(model))
    for name in ("measurement_noise", "u_noise"):
        if name not in successes:
            continue
        passed = np.where(np.average(np.asarray(successes[name], dtype=float), axis=1) > 0.5, True, False)
        scores[name] = float(np.sum(passed) / len(passed))
    for name in ("u_responsiveness", "delay", "perturbation"):
        if name not in successes:
            continue
        values = np.asarray(successes[name], dtype=bool)
        scores[name] = float(np.sum(values) / len(values))
    return scores


def overall_score(scores: Mapping[str, float], protocol: Protocol = V2) -> float:
    """``create_leaderboard.py``'s ``final_score``: ``1/6`` of each of robustness_v2's six
    categories (robustness_v1's: ``0.2`` of each of its five), summed in order."""
    weight = 1.0 / len(protocol.categories)  # 1.0 / 6 is the reference's 1.0 / 6.0, bit for bit
    total = 0.0
    for name in protocol.categories:
        total = total + weight * scores[name]
    return float(total)


@dataclasses.dataclass(frozen=True)
class RobustnessResult:
    """One robustness_v2 evaluation.

    ``categories``: the six scores (0 to 1); ``score``: their overall; ``successes`` and
    ``levels`` per category: ``model`` ``{parameter: (per level)}``, the noise categories
    ``(per level, per repetition)``, ``u_responsiveness`` and ``delay`` per level,
    ``perturbation`` per repetition (``levels`` there: the repetition's index); ``levels``
    also has ``delay_steps``, the delay levels in control periods."""

    controller: str
    task: str
    params: dict[str, Any]
    seed: int
    categories: dict[str, float]
    score: float
    successes: dict[str, Any]
    levels: dict[str, Any]
    episodes: int
    seconds: float
    periods: int = 0  # the control periods its episodes simulated (a diverged one up to its end)

    def as_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def robustness_v2(
    controller_name: str,
    task: TaskSpec | str = "realaigym-pendubot",
    params: Mapping[str, Any] | str | Path | None = None,
    *,
    seed: int = 0,
    protocol: Protocol = V2,
) -> RobustnessResult:
    """RealAIGym's robustness_v2 of controller ``controller_name`` (built on ``task`` with
    ``params``: ``None`` the paper set, a dict, or a parameter file) on ``task``
    (``realaigym-pendubot``: design C.1), every episode batched (module docstring)."""
    values = _resolve_params(params)  # a bad one named as itself, not as a list's entry
    return robustness_v2_results(controller_name, task, [values], seed=seed, protocol=protocol)[0]


def robustness_v2_results(
    controller_name: str,
    task: TaskSpec | str,
    params_list: Sequence[Mapping[str, Any] | str | Path | None],
    *,
    seed: int = 0,
    protocol: Protocol = V2,
) -> list[RobustnessResult]:
    """:func:`robustness_v2` of each parameter set of ``params_list`` (each ``None``, a dict
    or a parameter file), every episode of every set in the same batched rollout; each
    result, ``seconds`` aside (the whole call's), is the one :func:`robustness_v2` gives that set
    alone (each copy runs as it runs alone: tests). Only how each episode ends is kept
    (:func:`run_episode_ends`), so memory hardly grows with the sets (measured, energy-lqr, the
    full protocol, in a process that had run one set before: 183 MB peak for one set, 189 MB for
    two, where keeping the traces took 426 MB and 678 MB); time about in proportion (3.8-4.8 s
    for one set, 9.1 s for two, here, twice each)."""
    start = time.perf_counter()
    copies = prepare(controller_name, task, params_list, seed=seed, protocol=protocol)
    if protocol.final_state_only:
        ends = run_episode_ends(
            controller_name, copies.task, None, copies.episodes, per_episode=copies.values
        )
        return copies.results(ends, time.perf_counter() - start)
    # Every state counts: the traces, one set at a time (about 190 MB a set).
    traces: list[EpisodeTrace] = []
    n = len(copies.chosen)
    for k in range(len(copies.sets)):
        chunk = slice(k * n, (k + 1) * n)
        traced = run_episodes(
            controller_name, copies.task, None, copies.episodes[chunk], per_episode=copies.values[chunk]
        )
        traces += traced
    return copies.results(traces, time.perf_counter() - start)


@dataclasses.dataclass(frozen=True)
class Copies:
    """The copies of robustness_v2 for several parameter sets, checked, that a batched rollout
    runs (:func:`prepare`): ``episodes`` and ``values`` per copy (every set's episodes, set after
    set), to run on :attr:`swept` as :func:`run_episode_ends` runs them; :meth:`results` scores
    how they ended. A caller may run them in a larger batch of its own (the leaderboard, with a
    task's suite: :func:`fuzzygym.leaderboard.protocol.evaluate_sets`)."""

    controller: str
    task: TaskSpec
    sets: tuple[dict[str, Any], ...]
    chosen: tuple[Episode, ...]  # one set's episodes
    seed: int
    protocol: Protocol

    @property
    def episodes(self) -> list[Episode]:
        return list(self.chosen) * len(self.sets)

    @property
    def values(self) -> list[dict[str, Any]]:
        return [values for values in self.sets for _ in self.chosen]

    @property
    def swept(self) -> TaskSpec:
        """The task the copies run on (:func:`sweep_task`)."""
        return sweep_task(self.task)

    def chains(self) -> list[tuple[tuple[str, Mapping[str, Any]], ...]]:
        """Per copy, its perturbation layers (:func:`~fuzzygym.envs.batch_perturbations.from_chains`)."""
        return _chains(self.episodes)

    def plant_params(self) -> list[Mapping[str, float]]:
        return [e.params for e in self.episodes]

    def seeds(self) -> list[int]:
        return [e.seed for e in self.episodes]

    def results(self, ends: Sequence[EpisodeEnd | EpisodeTrace], seconds: float) -> list[RobustnessResult]:
        """Each set's result from how its copies ended (``ends`` in copy order; their traces
        where the protocol tests every state)."""
        n = len(self.chosen)
        if len(ends) != n * len(self.sets):
            raise ValueError(f"{len(ends)} episode ends for {n * len(self.sets)} copies")
        return [
            _result(
                self.controller,
                self.task,
                values,
                self.seed,
                self.protocol,
                self.chosen,
                ends[k * n : (k + 1) * n],
                seconds,
            )
            for k, values in enumerate(self.sets)
        ]


def prepare(
    controller_name: str,
    task: TaskSpec | str,
    params_list: Sequence[Mapping[str, Any] | str | Path | None],
    *,
    seed: int = 0,
    protocol: Protocol = V2,
) -> Copies:
    """The checked :class:`Copies` of :func:`robustness_v2_results` (its arguments): a bad
    protocol, task, controller or parameter set fails here, before any episode runs."""
    if not isinstance(protocol, Protocol):
        raise ValueError(f"protocol = {protocol!r} must be a Protocol (e.g. V2)")
    spec = get_task(task) if isinstance(task, str) else task
    if not isinstance(spec, TaskSpec):
        raise ValueError(f"task = {task!r}: give a task's name or a TaskSpec")
    check_task(spec, protocol)
    if isinstance(params_list, (str, Path, Mapping)) or not isinstance(params_list, Sequence):
        raise ValueError(f"params_list = {params_list!r}: give a list of parameter sets")
    if not params_list:
        raise ValueError("params_list = []: give at least one parameter set")
    sets = []
    for k, params in enumerate(params_list):
        try:
            sets.append(_resolve_params(params))
        except ValueError as error:
            raise ValueError(f"params_list[{k}]: {error}") from None
    checked: set[tuple] = set()
    for values in sets:  # an unknown controller or a bad value fails here, not mid-run
        key = parameter_key(values)
        if key is None or key not in checked:
            make(controller_name, spec, values)
        if key is not None:
            checked.add(key)
    return Copies(
        controller_name, spec, tuple(sets), tuple(episodes(spec, seed, protocol)), int(seed), protocol
    )


def _result(
    controller_name: str,
    spec: TaskSpec,
    values: dict[str, Any],
    seed: int,
    protocol: Protocol,
    chosen: Sequence[Episode],
    ends: Sequence[EpisodeEnd | EpisodeTrace],
    seconds: float,
) -> RobustnessResult:
    """One set's result from how its episodes ``chosen`` ended."""
    steps = protocol.horizon_steps
    won = [episode_success(end, steps, protocol) for end in ends]
    successes: dict[str, Any] = {"model": {}}
    levels: dict[str, Any] = {"model": {}}
    for name in protocol.model_parameters if "model" in protocol.categories else ():
        picked = [(e, s) for e, s in zip(chosen, won) if e.category == "model" and e.parameter == name]
        successes["model"][name] = tuple(s for _, s in picked)
        levels["model"][name] = tuple(e.value for e, _ in picked)
    for name in ("measurement_noise", "u_noise"):
        if name not in protocol.categories:
            continue
        picked = [(e, s) for e, s in zip(chosen, won) if e.category == name]
        n_levels = max(e.level for e, _ in picked) + 1
        successes[name] = tuple(tuple(s for e, s in picked if e.level == k) for k in range(n_levels))
        levels[name] = tuple(next(e.value for e, _ in picked if e.level == k) for k in range(n_levels))
    for name in ("u_responsiveness", "delay", "perturbation"):
        if name not in protocol.categories:
            continue
        picked = [(e, s) for e, s in zip(chosen, won) if e.category == name]
        successes[name] = tuple(s for _, s in picked)
        levels[name] = tuple(e.value for e, _ in picked)
    if "model" not in protocol.categories:
        del successes["model"], levels["model"]
    levels["delay_steps"] = tuple(protocol.delay_steps())
    scores = category_scores(successes)
    return RobustnessResult(
        controller=controller_name,
        task=spec.name,
        params=values,
        seed=seed,
        categories=scores,
        score=overall_score(scores, protocol),
        successes=successes,
        levels=levels,
        episodes=len(chosen),
        seconds=seconds,
        periods=int(sum(end.steps if isinstance(end, EpisodeEnd) else len(end.time) - 1 for end in ends)),
    )


def robustness_v2_score(
    controller_name: str,
    task: TaskSpec | str,
    params: Mapping[str, Any] | str | Path | None,
    seed: int = 0,
    *,
    protocol: Protocol = V2,
) -> float:
    """The overall robustness_v2 score of one parameter set (0 to 1, higher is better), for a
    tuner's objective: :func:`robustness_v2`'s ``score``."""
    return robustness_v2(controller_name, task, params, seed=seed, protocol=protocol).score


def robustness_v2_scores(
    controller_name: str,
    task: TaskSpec | str,
    params_list: Sequence[Mapping[str, Any] | str | Path | None],
    seed: int = 0,
    *,
    protocol: Protocol = V2,
) -> list[float]:
    """The overall robustness_v2 score of each parameter set of ``params_list``, all their
    episodes in one batched rollout (:func:`robustness_v2_results`), for a tuner: set ``k``'s is
    ``robustness_v2_score(controller_name, task, params_list[k], seed)``, copy for copy."""
    return [
        r.score
        for r in robustness_v2_results(controller_name, task, params_list, seed=seed, protocol=protocol)
    ]


# --- the published board ---------------------------------------------------------------------

PUBLISHED = realaigym.PUBLISHED_BOARDS["robustness_v2"]
"""The published Pendubot robustness_v2 board, with its source (``repo``, ``commit``, ``file``):
:data:`fuzzygym.evaluation.realaigym.PUBLISHED_BOARDS`'s, the one copy of it."""
# Each of CATEGORIES -> the key of that category's percentage in a PUBLISHED entry (the board's
# CSV column; realaigym.ROBUSTNESS_CATEGORIES, in the same order).
BOARD_KEYS = dict(zip(CATEGORIES, realaigym.ROBUSTNESS_CATEGORIES, strict=True))


def published_percent(entry: Mapping[str, Any], categories: Sequence[str] = CATEGORIES) -> tuple[float, ...]:
    """A published entry's categories in % (the board's rounding), in ``categories``' order
    (robustness_v2's six by default)."""
    return tuple(float(entry[BOARD_KEYS[name]]) for name in categories)


# --- on the leaderboard ----------------------------------------------------------------------

# The board whose declaration (TaskSpec.peer_scores) puts robustness_v2 on a task's rows: the v2
# performance board, whose plant (design C.1, sim_parameters.py's) is the one robustness_v2 runs on.
DECLARED_BY = "realaigym-v2"
LEADERBOARD_SEED = 0  # the seed of every leaderboard row's robustness scores
METRIC = "score_robustness_v2"  # a record's overall robustness_v2; each category: METRIC_PREFIX + name
METRIC_PREFIX = "robustness_v2_"


@dataclasses.dataclass(frozen=True)
class RobustnessBoard:
    """A RealAIGym robustness board as the leaderboard scores it: its ``protocol``, its
    ``published`` entries, the performance board whose declaration (``TaskSpec.peer_scores``)
    puts it on a task's rows (``declared_by``: that board's plant is the one the protocol runs
    on), the metric of a record's overall score and the prefix of its categories' metrics; a
    row keeps the categories as ``<name>_by_category``."""

    protocol: Protocol
    published: realaigym.PublishedBoard
    declared_by: str
    metric: str
    prefix: str

    @property
    def name(self) -> str:
        return self.protocol.name

    @property
    def categories(self) -> tuple[str, ...]:
        return self.protocol.categories

    @property
    def row_field(self) -> str:
        return f"{self.name}_by_category"


BOARDS = (
    RobustnessBoard(V2, PUBLISHED, DECLARED_BY, METRIC, METRIC_PREFIX),
    RobustnessBoard(
        V1,
        realaigym.PUBLISHED_BOARDS["robustness_v1"],
        "realaigym-v1",
        "score_robustness_v1",
        "robustness_v1_",
    ),
)
"""The robustness boards rows are scored on: robustness_v2 on design C.1 (the v2 board's task),
the archived robustness_v1 on design A.0 (the v1 board's)."""


def board_for(task: TaskSpec) -> RobustnessBoard | None:
    """The robustness board ``task``'s rows are scored on (the one whose performance board the
    task declares), or ``None``."""
    declared = tuple(getattr(task, "peer_scores", ()))
    return next((board for board in BOARDS if board.declared_by in declared), None)


def applies(task: TaskSpec) -> bool:
    """Whether the leaderboard scores ``task``'s rows on robustness_v2: the task declares the v2
    board (:data:`DECLARED_BY` in its ``peer_scores``), so it is that board's plant, design C.1
    (:func:`check_task` then holds it to the protocol's settings)."""
    return DECLARED_BY in tuple(getattr(task, "peer_scores", ()))


def as_metrics(result: RobustnessResult, board: RobustnessBoard = BOARDS[0]) -> dict[str, float]:
    """A result as leaderboard metrics: the board's metric the overall score, ``<prefix><category>``
    each of its categories (0 to 1)."""
    return {
        board.metric: result.score,
        **{board.prefix + name: result.categories[name] for name in board.categories},
    }


def episode_count(task: TaskSpec, protocol: Protocol = V2) -> int:
    """How many episodes :func:`robustness_v2` runs on ``task`` (``len(episodes(task))``)."""
    counts = {
        "model": sum(len(values) for values in protocol.model_levels(task.plant_params().as_dict()).values()),
        "measurement_noise": protocol.n_var * protocol.repetitions,
        "u_noise": protocol.n_var * protocol.repetitions,
        "u_responsiveness": protocol.n_var,
        "delay": protocol.n_var,
        "perturbation": protocol.perturbation_repetitions,
    }
    return sum(counts[name] for name in protocol.categories)


ENERGY_LQR_V2: dict[str, Any] = {
    "score": 0.7358730158730158,
    "categories": {
        "model": 0.7380952380952381,
        "measurement_noise": 0.47619047619047616,
        "u_noise": 0.8571428571428571,
        "u_responsiveness": 0.9523809523809523,
        "delay": 0.5714285714285714,
        "perturbation": 0.82,
    },
}
"""``robustness_v2("energy-lqr", "realaigym-pendubot", seed=0)`` (paper defaults) as measured
here on the reference's C.1 parameters (tests/test_realaigym_robustness.py holds it to a tolerance)."""
