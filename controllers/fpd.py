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
adds ``-Ki * integral(e) dt``: with ``e = th - th_d`` the minus sign is what removes a gravity
bias (a pendulum sagging below its target has ``e < 0`` and needs more positive torque).
"""

from __future__ import annotations

import math

import numpy as np

from controllers.base import Controller, Parameter
from controllers.fuzzy import GridRuleBase
from controllers.registry import register
from envs.tasks import TaskSpec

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
        """Error (rad) and change-in-error angle (rad) per joint; updates the error memory."""
        position, _, reference, _ = self.split(observation)
        error = position - reference
        if self.last_error is None:
            cea = np.zeros_like(error)
        else:
            cea = np.arctan2(error - self.last_error, self.dt)
        self.last_error = error
        return error, cea

    def quantised_output(self, error: np.ndarray, cea: np.ndarray, emax: np.ndarray) -> np.ndarray:
        """QI per joint for errors in rad, with the error grid ``emax`` (deg)."""
        qe = np.clip(6.0 * np.degrees(error) / emax, -6.0, 6.0)
        qcea = np.clip(6.0 * np.degrees(cea) / self.ceamax, -6.0, 6.0)
        return np.array([self.rules(a, b) for a, b in zip(qe, qcea)])

    def act(self, observation: np.ndarray) -> np.ndarray:
        error, cea = self.errors(observation)
        return self.quantised_output(error, cea, self.emax) * self.tmax / 6.0


@register
class FuzzyPDCapture(FuzzyPD):
    """The capture method: the error grid narrows to ±``Emax_medium`` and then ±``Emax_fine``
    once the error is inside them, each grid with its own output scale."""

    name = "fpd-capture"
    supported_tasks = ("hpend-step", "vpend-step", "vpend-gerber")

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        unit = task.plant_model.torque_unit
        limit = task.torque_limit[0]
        return super().parameter_space(task) + (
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


@register
class FuzzyPID(FuzzyPD):
    """Fuzzy-PD plus integral action ``-Ki * integral(th - th_d) dt`` per joint."""

    name = "fpid"
    supported_tasks = ("vpend-step", "vpend-gerber", "dr106-step")

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        unit = task.plant_model.torque_unit
        return super().parameter_space(task) + tuple(
            Parameter(name, 5.0, 0.0, 1000.0, f"integral gain ({unit} per rad s)")
            for name in joint_names(task, "Ki")
        )

    def __init__(self, task, params=None):
        super().__init__(task, params)
        self.ki = per_joint(self.params, self.task, "Ki")

    def reset(self, seed: int | None = None) -> None:
        super().reset(seed)
        self.integral = np.zeros(self.n_dof)

    def act(self, observation: np.ndarray) -> np.ndarray:
        torque = super().act(observation)
        self.integral += self.last_error * self.dt
        return torque - self.ki * self.integral
