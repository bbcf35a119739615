"""The quantised 49-rule Fuzzy-PD of seed 000 (ch. 3-4, appendix 8.2), its capture method,
and the hybrid Fuzzy-PID.

Per joint, every control period:

1. error ``e = th - th_d`` (position minus desired, the seed's sign);
2. change-in-error angle ``CEA = atan2(e(k) - e(k-1), dt)``, bounded to ±90° (0 on the first
   sample);
3. ``QE = 6 E_deg / Emax`` and ``QCEA = 6 CEA_deg / CEAmax``, clipped to [-6, 6];
4. seven half-sine terms LN..LP centred at -6, -4, ..., 6 per input, 49 rules of
   :data:`RULE_TABLE`, ``min`` AND, centre of gravity over the singleton consequents -> ``QI``;
5. torque ``QI * Tmax / 6``.

``fpd-capture`` re-quantises the error on a medium (±30°) and a fine (±15°) grid once it is
inside them, with their own output scales (15/6 and 17/6 per unit in the listing). ``fpid``
adds ``-diag(Ki) M(th) integral(e) dt`` (``M`` the mass matrix, ``J`` on one joint): with
``e = th - th_d`` the minus sign is what removes a gravity bias (a pendulum sagging below its
target has ``e < 0`` and needs more positive torque).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import ClassVar, cast

import numpy as np
from numba import njit

from fuzzygym.controllers.base import Controller, Parameter
from fuzzygym.controllers.batch import BatchController
from fuzzygym.controllers.fuzzy import GridRuleBase
from fuzzygym.controllers.fuzzy.rulebase import infer_graded
from fuzzygym.controllers.natural import batch_mass_matrix_function, mass_matrix_function
from fuzzygym.controllers.registry import register
from fuzzygym.envs.tasks import TaskSpec

CENTRES = (-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0)  # LN MN SN ZE SP MP LP
TERMS = ("LN", "MN", "SN", "ZE", "SP", "MP", "LP")


def rule_table() -> np.ndarray:
    """``U[E term, CEA term]`` of the listing, rows and columns in the order LN..LP.

    ``clip(-(c_E + c_CEA), -6, 6)`` except (E=SP, CEA=SN) = -2 and (E=SN, CEA=SP) = +2: the
    code values that reproduce Table 4.1 (the scan's comments call them zero).
    """
    centres = np.array(CENTRES)
    table = np.clip(-(centres[:, None] + centres[None, :]), -6.0, 6.0)
    table[TERMS.index("SP"), TERMS.index("SN")] = -2.0
    table[TERMS.index("SN"), TERMS.index("SP")] = 2.0
    return table


RULE_TABLE = rule_table()

# Output limits as printed, per task: Fig. 4.5's 15 in-oz on the horizontal pendulum and the
# listing's TOR_MAX on the DR-106. The vertical pendulum's is not printed: 7.64 N m is the value
# at which this model settles where Fig. 4.13 does (0.425 rad for a 1 rad step).
PAPER_TMAX = {
    "hpend-step": (15.0,),
    "vpend-step": (7.64,),
    "vpend-gerber": (7.64,),
    "dr106-step": (500.0, 500.0, 150.0),
}


def joint_names(task: TaskSpec, base: str) -> list[str]:
    """``Tmax`` on a one-joint task, ``Tmax_1, Tmax_2, ...`` on a multi-joint one."""
    if task.n_dof == 1:
        return [base]
    return [f"{base}_{j + 1}" for j in range(task.n_dof)]


def per_joint(params: dict[str, float], task: TaskSpec, base: str) -> np.ndarray:
    return np.array([params[name] for name in joint_names(task, base)])


@register
class FuzzyPD(Controller):
    """The 49-rule quantised Fuzzy-PD, one per joint.

    Parameters (per joint on the DR-106): ``Emax`` (deg), ``CEAmax`` (deg), ``Tmax`` (task's
    torque unit), and ``mf_width``, the half-width of the membership terms in quantised units
    (2: neighbours overlap by half, as printed).
    """

    name = "fpd"
    supported_tasks = tuple(PAPER_TMAX)
    batch_class: ClassVar[type[BatchController]]  # FuzzyPDBatch, set below

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        unit = task.plant_model.torque_unit
        params: list[Parameter] = []
        for name in joint_names(task, "Emax"):
            params.append(Parameter(name, 60.0, 5.0, 180.0, "error that saturates QE (deg)", log=True))
        for name in joint_names(task, "CEAmax"):
            params.append(Parameter(name, 90.0, 5.0, 90.0, "CEA that saturates QCEA (deg)", log=True))
        for name, tmax, limit in zip(joint_names(task, "Tmax"), PAPER_TMAX[task.name], task.torque_limit):
            params.append(Parameter(name, tmax, limit / 100, limit, f"torque at QI = 6 ({unit})", log=True))
        params.append(Parameter("mf_width", 2.0, 1.0, 4.0, "half-width of each membership term"))
        return tuple(params)

    def __init__(self, task, params=None):
        super().__init__(task, params)
        self.rules = GridRuleBase([CENTRES, CENTRES], RULE_TABLE, width=self.params["mf_width"])
        self.emax = per_joint(self.params, self.task, "Emax")
        self.ceamax = per_joint(self.params, self.task, "CEAmax")
        self.tmax = per_joint(self.params, self.task, "Tmax")
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.last_error: np.ndarray | None = None

    def errors(self, observation: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Error (rad) and change-in-error angle (rad) per joint; updates the error memory.
        One copy of the batch's compiled loop (:func:`_errors`), so single and batch agree to
        the bit on any CPU."""
        obs = np.asarray(observation, dtype=np.float64)
        d = self.n_dof
        if obs.shape != (4 * d,):  # the compiled loop reads by index: no bounds to stop it
            raise ValueError(
                f"observation of shape {obs.shape}; {self.name} on {self.task.name} reads ({4 * d},)"
            )
        started = self.last_error is not None
        error, cea = np.empty((1, d)), np.empty((1, d))
        last = self.last_error[None] if self.last_error is not None else error
        _errors(obs[None], last, np.array([started]), self.dt, error, cea)
        self.last_error = error[0]
        return error[0], cea[0]

    def quantised_output(self, error: np.ndarray, cea: np.ndarray, emax: np.ndarray) -> np.ndarray:
        """QI per joint for errors in rad, with the error grid ``emax`` (deg)."""
        qe = np.clip(6.0 * np.degrees(error) / emax, -6.0, 6.0)
        qcea = np.clip(6.0 * np.degrees(cea) / self.ceamax, -6.0, 6.0)
        return np.array([self.rules(a, b) for a, b in zip(qe, qcea)])

    def act(self, observation: np.ndarray) -> np.ndarray:
        error, cea = self.errors(observation)
        return self.quantised_output(error, cea, self.emax) * self.tmax / 6.0


# numpy's degrees is ``x * (180 / pi)``, this constant (the same double as numpy's 180.0 / NPY_PI).
RAD_TO_DEG = 180.0 / math.pi


@njit(cache=True, error_model="numpy")
def _errors(obs, last_error, started, dt, error, cea):  # pragma: no cover - compiled
    """Per copy ``k`` and joint ``j`` (``d`` joints: ``error.shape[1]``): ``error = position -
    reference`` from the observation's position and reference blocks, and the change-in-error
    angle ``cea = atan2(error - last_error, dt)``, 0 on a copy's first sample (``started``
    false). Returns whether every copy had started."""
    d = error.shape[1]
    every = True
    for k in range(error.shape[0]):
        every = every and started[k]
        for j in range(d):
            e = obs[k, j] - obs[k, 2 * d + j]
            error[k, j] = e
            cea[k, j] = math.atan2(e - last_error[k, j], dt) if started[k] else 0.0
    return every


@njit(cache=True, error_model="numpy")
def _integrate(integral, previous, error, started, dt, out):  # pragma: no cover - compiled
    """``out = integral + 0.5 * (previous + error) * dt`` (the trapezoid of the single's
    ``integral += ...``, operation for operation) on the copies that had a previous error
    (``started``), ``integral`` unchanged on the others."""
    for k in range(integral.shape[0]):
        for j in range(integral.shape[1]):
            if started[k]:
                out[k, j] = integral[k, j] + 0.5 * (previous[k, j] + error[k, j]) * dt
            else:
                out[k, j] = integral[k, j]


@njit(inline="always", error_model="numpy")
def _clip6(v):
    """``np.clip(v, -6.0, 6.0)`` of a float (NaN stays NaN)."""
    if v < -6.0:
        return -6.0
    if v > 6.0:
        return 6.0
    return v


@njit(cache=True, error_model="numpy")
def _fpd_torques(
    error, cea, emax, ceamax, width, tmax, terms, table, and_op, out
):  # pragma: no cover - compiled
    """``out[k, j]``: the single's ``quantised_output(...) * tmax / 6.0`` for element ``(k, j)``
    (``QE = clip(6 deg(e) / Emax)``, ``QCEA`` alike, the rule base of half-width ``width[k, j]``),
    operation for operation the single's numpy arithmetic, in one loop."""
    mu2 = np.empty(table.shape[1])
    for k in range(error.shape[0]):
        for j in range(error.shape[1]):
            qe = _clip6(6.0 * (error[k, j] * RAD_TO_DEG) / emax[k, j])
            qcea = _clip6(6.0 * (cea[k, j] * RAD_TO_DEG) / ceamax[k, j])
            w = width[k, j]
            out[k, j] = infer_graded(qe, qcea, terms, table, and_op, w, w, mu2) * tmax[k, j] / 6.0


class FuzzyPDBatch(BatchController):
    """N copies of :class:`FuzzyPD` at once, each with its own ``Emax``, ``CEAmax``, ``Tmax``
    and ``mf_width``: two compiled calls for all ``N x n_dof`` joints per step (the errors and
    change-in-error angles, which the single computes by the same loop on its one copy; then
    quantisation, the rule base with a per-element width, output scale), copy for copy the
    single's torque."""

    per_copy: ClassVar[tuple[str, ...]] = ("emax", "ceamax", "tmax", "width", "last_error", "started")

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        first = cast(FuzzyPD, self.singles[0])
        self.rules = first.rules  # centres, table, family and AND are the same in every copy
        self.dt = first.dt
        self.emax = self.stacked("emax")  # (N, n_dof)
        self.ceamax = self.stacked("ceamax")
        self.tmax = self.stacked("tmax")
        self.width = np.repeat(self.column("mf_width")[:, None], self.n_dof, axis=1)
        self.reset()

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        self.last_error = np.zeros((self.n, self.n_dof))
        self.started = np.zeros(self.n, dtype=np.bool_)  # has a last error (not the first sample)

    def errors(self, observations: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Errors and change-in-error angles ``(N, n_dof)``; updates the error memories."""
        obs = np.asarray(observations, dtype=np.float64)
        if obs.shape != (self.n, 4 * self.n_dof):  # the compiled loop reads by index
            raise ValueError(
                f"observations of shape {obs.shape} for a batch of {self.n}: ({self.n}, {4 * self.n_dof})"
            )
        error, cea = np.empty((self.n, self.n_dof)), np.empty((self.n, self.n_dof))
        every = _errors(obs, self.last_error, self.started, self.dt, error, cea)
        self.last_error = error
        if not every:
            self.started = np.ones(self.n, dtype=np.bool_)  # a new array: a caller may hold the old
        return error, cea

    def quantised_output(self, error: np.ndarray, cea: np.ndarray, emax: np.ndarray) -> np.ndarray:
        """QI ``(N, n_dof)`` for errors in rad, with the error grids ``emax`` (deg, ``(N, n_dof)``)."""
        qe = np.clip(6.0 * np.degrees(error) / emax, -6.0, 6.0)
        qcea = np.clip(6.0 * np.degrees(cea) / self.ceamax, -6.0, 6.0)
        return self.rules.batch(qe, qcea, width=self.width)

    def torques(self, error: np.ndarray, cea: np.ndarray, emax: np.ndarray, tmax: np.ndarray) -> np.ndarray:
        """``quantised_output(error, cea, emax) * tmax / 6.0`` in one compiled call (the same bits)."""
        out = np.empty(error.shape)
        rules = self.rules
        _fpd_torques(
            error, cea, emax, self.ceamax, self.width, tmax, rules.terms, rules.table, rules._and, out
        )
        return out

    def act(self, observations: np.ndarray) -> np.ndarray:
        error, cea = self.errors(observations)
        return self.torques(error, cea, self.emax, self.tmax)


@register
class FuzzyPDCapture(FuzzyPD):
    """The capture method: the error grid narrows to ±``Emax_medium`` and then ±``Emax_fine``
    once the error is inside them, each grid with its own output scale."""

    name = "fpd-capture"
    supported_tasks = ("hpend-step", "vpend-step", "vpend-gerber")
    batch_class: ClassVar[type[BatchController]]  # FuzzyPDCaptureBatch, set below

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        unit = task.plant_model.torque_unit
        limit = task.torque_limit[0]
        return (
            *super().parameter_space(task),
            Parameter("Emax_medium", 30.0, 2.0, 90.0, "medium error grid (deg)", log=True),
            Parameter("Emax_fine", 15.0, 1.0, 60.0, "fine error grid (deg)", log=True),
            Parameter(
                "Tmax_medium", 15.0, limit / 100, limit, f"torque at QI = 6, medium grid ({unit})", log=True
            ),
            Parameter(
                "Tmax_fine", 17.0, limit / 100, limit, f"torque at QI = 6, fine grid ({unit})", log=True
            ),
        )

    def act(self, observation: np.ndarray) -> np.ndarray:
        error, cea = self.errors(observation)
        error_deg = abs(math.degrees(float(error[0])))
        p = self.params
        if error_deg <= p["Emax_fine"]:
            emax, tmax = p["Emax_fine"], p["Tmax_fine"]
        elif error_deg <= p["Emax_medium"]:
            emax, tmax = p["Emax_medium"], p["Tmax_medium"]
        else:
            emax, tmax = self.emax[0], self.tmax[0]
        return self.quantised_output(error, cea, np.array([emax])) * tmax / 6.0


class FuzzyPDCaptureBatch(FuzzyPDBatch):
    """N copies of :class:`FuzzyPDCapture` at once: each copy picks its own grid per step."""

    per_copy = (*FuzzyPDBatch.per_copy, "grids")

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        self.grids = {
            name: self.column(name) for name in ("Emax_medium", "Emax_fine", "Tmax_medium", "Tmax_fine")
        }

    def act(self, observations: np.ndarray) -> np.ndarray:
        error, cea = self.errors(observations)
        error_deg = np.abs(np.degrees(error[:, 0]))
        g = self.grids
        fine = error_deg <= g["Emax_fine"]
        medium = ~fine & (error_deg <= g["Emax_medium"])
        emax = np.where(fine, g["Emax_fine"], np.where(medium, g["Emax_medium"], self.emax[:, 0]))
        tmax = np.where(fine, g["Tmax_fine"], np.where(medium, g["Tmax_medium"], self.tmax[:, 0]))
        return self.torques(error, cea, emax[:, None], tmax[:, None])  # one joint: (N, 1)


# FPID integral gains, per joint, in 1/s^3 (they multiply the mass matrix): appendix 8.2's
# i = alpha (alpha^2 + beta^2) with alpha = 0.46051702 (= ln(10)/5) and beta = 3.14 on DR-106
# links 2 and 3, none on link 1. The thesis prints no gain for the vertical pendulum (Fig. 4.16);
# the same i is used there (J = 1, so Ki * J = 4.64 N m per rad s).
FPID_ALPHA = 0.46051702
FPID_BETA = 3.14
FPID_I = FPID_ALPHA * (FPID_ALPHA**2 + FPID_BETA**2)
PAPER_KI = {
    "vpend-step": (FPID_I,),
    "vpend-gerber": (FPID_I,),
    "dr106-step": (0.0, FPID_I, FPID_I),
}


@register
class FuzzyPID(FuzzyPD):
    """The hybrid Fuzzy-PID of seed 000 §4.2.4 and appendix 8.2: the FPD of each joint plus a
    classical integral with the natural-control gain matrix::

        T = T_FPD - diag(Ki) M(th) z,      z = integral(th - th_d) dt

    ``M`` is the plant's mass matrix at the measured state (``task.plant_model.mass_matrix``);
    on a one-joint task it is ``[[J]]`` and the term is ``Ki J z``. On the DR-106 this is the
    listing's ``T2 += -i (M22 x4 + M23 x7)``, ``T3 += -i (M23 x4 + M33 x7)``, ``T1`` unchanged,
    with ``i = alpha (alpha^2 + beta^2) = 4.6382`` (``alpha = 0.46051702``, ``beta = 3.14``).
    The minus sign is what removes a gravity bias: a pendulum sagging below its target has
    ``e < 0`` and needs more positive torque.

    Parameters: those of ``fpd``, plus ``Ki`` (one joint) or ``Ki_1, Ki_2, Ki_3`` (1/s^3) with
    paper defaults ``(0, 4.6382, 4.6382)`` on the DR-106 and ``4.6382`` on the vertical
    pendulum (not printed for Fig. 4.16; the DR-106 value is reused).

    Sampled: the torque is held over the control period (as the listing does, which evaluates
    the fuzzy torque once per 0.01 s step) and ``z`` is the trapezoidal sum of the sampled
    errors (the listing integrates it in its RK4 state).

    Measured on ``dr106-step`` with the paper set (``tests/test_natural_adaptive.py``): final
    errors ``(0.0000, +0.0183, -0.0436)`` rad at 10 s, so each joint ends within 5 % of its
    unit step, link 3 only just (it creeps past -1 to -1.076 rad at about 6 s and is back
    inside 5 % from 8.5 s: the slow integral pole, ``alpha = 0.46``); link 2 peaks at 1.06 rad.
    Seed 000 Figs. 5.4-5.6 report the FPID reaching all three references, with a slower rise than
    PID but "considerably less overshoot" on link 2 and a quicker rise with "hardly any
    overshoot" on link 3. Link 2 agrees (the natural PID, ``pid``, peaks at 1.35 rad without
    saturation, 1.61 rad with the task's torque limits); on link 3 this FPID's 7.6 % creep is
    more than the figure's "hardly any" (``pid``: -1.62 rad unsaturated, -2.08 rad saturated),
    and it has not fully settled by 10 s. The figures cannot be read more closely in the scan.
    """

    name = "fpid"
    supported_tasks = tuple(PAPER_KI)
    batch_class: ClassVar[type[BatchController]]  # FuzzyPIDBatch, set below

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        return super().parameter_space(task) + tuple(
            Parameter(name, ki, 0.0, 100.0, "integral gain, times the mass matrix (1/s^3)")
            for name, ki in zip(joint_names(task, "Ki"), PAPER_KI[task.name])
        )

    def __init__(self, task, params=None):
        super().__init__(task, params)
        self.ki = per_joint(self.params, self.task, "Ki")
        self.mass = mass_matrix_function(self.task)

    def reset(self, seed: int | None = None) -> None:
        super().reset(seed)
        self.integral = np.zeros(self.n_dof)

    def act(self, observation: np.ndarray) -> np.ndarray:
        previous = self.last_error
        torque = super().act(observation)
        if previous is not None:
            self.integral += 0.5 * (previous + self.last_error) * self.dt
        position, velocity, _, _ = self.split(observation)
        mass = self.mass(np.concatenate([position, velocity]))
        return torque - self.ki * (mass @ self.integral)


class FuzzyPIDBatch(FuzzyPDBatch):
    """N copies of :class:`FuzzyPID` at once: the batched FPD plus each copy's integral, the
    mass matrices of all copies in one call
    (:func:`~fuzzygym.controllers.natural.batch_mass_matrix_function`) and ``M z`` by one
    stacked matmul (per copy numpy's same matrix-vector product as the single's
    ``mass @ integral``, to the bit; an ``einsum`` sums in another order and is not)."""

    per_copy = (*FuzzyPDBatch.per_copy, "ki", "integral")

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        self.ki = self.stacked("ki")  # (N, n_dof)
        self.mass = batch_mass_matrix_function(self.task)  # the task's model: one for every copy

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        super().reset(seeds)
        self.integral = np.zeros((self.n, self.n_dof))

    def act(self, observations: np.ndarray) -> np.ndarray:
        obs = np.asarray(observations, dtype=np.float64)  # once: the FPD part reads it as it is
        previous, had_previous = self.last_error, self.started
        torque = super().act(obs)
        integral = np.empty_like(self.integral)
        _integrate(self.integral, previous, self.last_error, had_previous, self.dt, integral)
        self.integral = integral  # a new array: ``take`` and callers may hold the old
        mass = self.mass(obs[:, : 2 * self.n_dof])  # (N, n_dof, n_dof) at the positions and velocities
        return torque - self.ki * np.matmul(mass, self.integral[:, :, None])[:, :, 0]


FuzzyPD.batch_class = FuzzyPDBatch
FuzzyPDCapture.batch_class = FuzzyPDCaptureBatch
FuzzyPID.batch_class = FuzzyPIDBatch
