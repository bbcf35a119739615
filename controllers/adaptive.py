"""The adaptive PD-plane fuzzy controller of seed 001 (Gerber 1993, ch. III and appendix C).

Per joint, every control period:

1. ``e = th - th_d`` (the seed's sign), ``CEA = atan2(e(k) - e(k-1), dt)`` (0 on the first
   sample), ``QE = 6 e / (pi/3)`` and ``QCEA = 6 CEA / (pi/2)`` (radians; ``Emax = 60°``,
   ``CEAmax = 90°`` as in the FPD), clipped to [-6, 6].
2. 49 rules at the grid points ``(X, Y) in {-6, -4, ..., 6}^2`` on the half-sine terms of the
   FPD, ``min`` AND, approximate centre of gravity. The consequent of each rule is the PD plane
   at its point, clipped to ±6::

       U(X, Y) = -tan(phi) X / tan(theta) - tan(phi) Y + d tan(phi) / tan(theta)

   ``theta`` (rotation) and ``phi`` (inclination) stay fixed; ``d`` (the plane's offset along
   the QE axis) is adapted.
3. Torque ``QI * Tmax / 6`` (the listing's ``TOR_MAX``).

Adaptation, per joint, from the second sample on and before the torque (the listing's order:
state, estimate, adapt, then the rule base with the new ``d``):

- ``Ebar = e + lambda Ebar_prev``, ``V2bar = v^2 + lambda V2bar_prev`` with ``v = th' - th_d'``
  the velocity error; ``sse = Ebar^3 / (gamma V2bar + Ebar^2)`` (0 when both sums vanish).
- ``QSSE = 6 sse / SSE_RANGE`` clipped to ±6; a 7-rule SISO rule base LP->LN, MP->MN, SP->SN,
  ZE->ZE, SN->SP, MN->MP, LN->LP on the same terms, centre of gravity -> ``QdD``;
  ``dD = QdD * MAX_dD / 6``; ``d = clip(d + dD, -d_limit, d_limit)``.

Signs: a joint that sags below its target (gravity) has ``e < 0``, so ``sse < 0``, ``dD > 0`` and
``d`` grows; ``U = d`` at the origin of the phase plane, i.e. a positive bias torque
``d Tmax / 6`` that holds the joint where ``e = 0``. The adapted ``d`` acts as an integrator
(the thesis's "pseudo-fuzzy PID").

Parameters (defaults as printed unless said): ``lambda_`` (forgetting factor, 0.5; named with
the underscore because ``lambda`` is a Python keyword), ``gamma`` (velocity penalty, 50; 80 on
the DR-106 as in Fig. 17 — the C listing itself hard-codes 50), ``sse_range`` (5),
``max_dD`` (1), ``theta`` and ``phi`` (pi/4 rad), ``d_limit`` (20), ``Emax`` (60°), ``CEAmax``
(90°), ``Tmax`` / ``Tmax_1..3`` (the listing's ``TOR_MAX = 500, 500, 150`` on the DR-106; not
printed for the pendulums: 20 N m, the task's torque limit, on the vertical pendulum — it must
exceed the 8.25 N m that holds 1 rad against gravity — and Fig. 4.5's 15 in-oz on the
horizontal one), and on the DR-106 ``listing_defect`` (0 or 1; values >= 0.5 switch it on):
the C listing computes every joint's ``dD`` into one variable and adds the last one (joint 3's)
to all three ``d``; default 0 adapts each joint by its own estimate. The listing also reads
the link-3 forgetting factor as ``LAMBDA = 5`` (an OCR loss of ``.5``, surely: with 5 the
running sums grow as 5^k);
0.5 is used on every joint.

Measured (``tests/test_natural_adaptive.py`` checks the pass/fail parts):

- ``vpend-gerber``: mean ``|e|`` over the last 10 % of the horizon 4e-4 rad (final -3e-4), with
  ``d`` converging to 2.475, i.e. ``6 * 8.255 / Tmax``: the torque that holds 1 rad against
  gravity. ``fpd`` (paper set) leaves 0.570 rad there. ``vpend-step``: 1e-4 rad.
- ``dr106-step`` (per joint, ``gamma = 80``): final errors ``(0.0000, -0.0000, -0.0005)`` rad,
  ``d = (0.00, 1.98, 2.35)``; link 1 overshoots to 1.42 rad. With ``listing_defect = 1`` every
  ``d`` is 2.35 (link 3's) and link 1, which feels no gravity, is pushed to 1.39 rad and stays
  (final errors ``(0.393, 0.065, -0.000)``).
- Stability (thesis: "unstable for lambda > 0.85" and "for gamma < 1.0" on the vertical
  pendulum). On ``vpend-gerber`` stretched to 20 s, max ``|e|`` over the last 2 s, one parameter
  changed at a time: ``lambda_`` 0.90 -> 3e-8, 0.93 -> 2e-5, 0.94 -> 0.33 (a limit cycle), 0.95
  -> 0.42, 0.99 -> diverges; ``gamma`` 0.3 -> 3e-8, 0.2 -> 85 (the pendulum turns over and
  over). So both instabilities exist, but the limits here are ``lambda ~ 0.935`` and
  ``gamma ~ 0.25``, not 0.85 and 1.0. They move with ``Tmax`` (the pendulum's ``TOR_MAX`` is not
  printed): with ``Tmax = 14`` the ``gamma`` limit is between 0.8 and 1.0 (as printed) while
  ``lambda = 0.9`` is still stable; with ``Tmax = 10`` the ``lambda`` limit is between 0.87 and
  0.9 (close to the printed 0.85) but ``gamma`` must then exceed 2. No single ``Tmax`` gives both
  printed limits in this model. The delay claim (stable up to about 10 periods) is not checked
  here: the environments have no input delay.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import ClassVar, cast

import numpy as np
from numba import njit

from fuzzygym.controllers.base import Controller, Parameter
from fuzzygym.controllers.batch import BatchController
from fuzzygym.controllers.fpd import CENTRES, joint_names
from fuzzygym.controllers.fuzzy import GridRuleBase
from fuzzygym.controllers.fuzzy.rulebase import infer_graded
from fuzzygym.controllers.registry import register
from fuzzygym.envs.tasks import TaskSpec

ADAPTER_TABLE = -np.array(CENTRES)  # LP -> LN, ..., ZE -> ZE, ..., LN -> LP

PAPER_TMAX = {
    "hpend-step": (15.0,),
    "vpend-step": (20.0,),
    "vpend-gerber": (20.0,),
    "dr106-step": (500.0, 500.0, 150.0),  # C listing: MAX1 = 500, MAX2 = 500, MAX3 = 150
}
PAPER_GAMMA = {"dr106-step": 80.0}  # Fig. 17; 50 elsewhere (Figs. 14-15)


@register
class AdaptiveFuzzy(Controller):
    """Gerber's adaptive PD-plane fuzzy controller, one per joint (see the module docstring)."""

    name = "adaptive"
    supported_tasks = tuple(PAPER_TMAX)
    batch_class: ClassVar[type[BatchController]]  # AdaptiveFuzzyBatch, set below

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        unit = task.plant_model.torque_unit
        params = [
            Parameter("lambda_", 0.5, 0.0, 0.99, "forgetting factor of the running sums"),
            Parameter("gamma", PAPER_GAMMA.get(task.name, 50.0), 0.01, 1000.0, "velocity penalty", log=True),
            Parameter("sse_range", 5.0, 0.1, 50.0, "steady-state error at QSSE = 6 (rad)", log=True),
            Parameter("max_dD", 1.0, 0.01, 10.0, "change in d per period at QdD = 6", log=True),
            Parameter("theta", math.pi / 4, 0.05, math.pi / 2 - 0.05, "rotation of the PD plane (rad)"),
            Parameter("phi", math.pi / 4, 0.05, math.pi / 2 - 0.05, "inclination of the PD plane (rad)"),
            Parameter("d_limit", 20.0, 1.0, 100.0, "bound on |d| (quantised error units)", log=True),
            Parameter("Emax", 60.0, 5.0, 180.0, "error at QE = 6 (deg)", log=True),
            Parameter("CEAmax", 90.0, 5.0, 90.0, "change-in-error angle at QCEA = 6 (deg)", log=True),
        ]
        for name, tmax, limit in zip(joint_names(task, "Tmax"), PAPER_TMAX[task.name], task.torque_limit):
            params.append(Parameter(name, tmax, limit / 100, limit, f"torque at QI = 6 ({unit})", log=True))
        if task.n_dof > 1:
            params.append(
                Parameter("listing_defect", 0.0, 0.0, 1.0, "1: add the last joint's dD to every d (listing)")
            )
        return tuple(params)

    def __init__(self, task, params=None):
        super().__init__(task, params)
        p = self.params
        tan_phi, tan_theta = math.tan(p["phi"]), math.tan(p["theta"])
        x = np.array(CENTRES)[:, None]  # rows: QE terms
        y = np.array(CENTRES)[None, :]  # columns: QCEA terms
        self.plane = -tan_phi * x / tan_theta - tan_phi * y  # the plane without its offset
        self.offset_slope = tan_phi / tan_theta
        # One rule base per joint; their tables are overwritten in place when d changes.
        self.rules = [GridRuleBase([CENTRES, CENTRES], self.plane.copy()) for _ in range(self.n_dof)]
        self.adapter = GridRuleBase([CENTRES], ADAPTER_TABLE)
        self.tmax = np.array([p[name] for name in joint_names(self.task, "Tmax")])
        self.qe_scale = 6.0 / math.radians(p["Emax"])
        self.qcea_scale = 6.0 / math.radians(p["CEAmax"])
        self.listing_defect = p.get("listing_defect", 0.0) >= 0.5
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.d = np.zeros(self.n_dof)
        self.error_sum = np.zeros(self.n_dof)
        self.velocity_sum = np.zeros(self.n_dof)
        self.sse = np.zeros(self.n_dof)
        self.last_error: np.ndarray | None = None
        for j in range(self.n_dof):
            self._set_table(j)

    def _set_table(self, joint: int) -> None:
        np.clip(self.plane + self.d[joint] * self.offset_slope, -6.0, 6.0, out=self.rules[joint].table)

    def steady_state_error(self, error: np.ndarray, velocity_error: np.ndarray) -> np.ndarray:
        """Update the running sums and return the estimate ``sse`` per joint."""
        lam, gamma = self.params["lambda_"], self.params["gamma"]
        self.error_sum = error + lam * self.error_sum
        self.velocity_sum = velocity_error**2 + lam * self.velocity_sum
        e3 = self.error_sum**3
        denominator = gamma * self.velocity_sum + self.error_sum**2
        safe = np.where(denominator > 0.0, denominator, 1.0)
        return np.where(denominator > 0.0, e3 / safe, 0.0)

    def adapt(self, sse: np.ndarray) -> np.ndarray:
        """``dD`` per joint from the SISO adaptation rule base."""
        qsse = np.clip(sse * 6.0 / self.params["sse_range"], -6.0, 6.0)
        return np.array([self.adapter(q) for q in qsse]) * self.params["max_dD"] / 6.0

    def act(self, observation: np.ndarray) -> np.ndarray:
        position, velocity, reference, reference_velocity = self.split(observation)
        error = position - reference
        if self.last_error is None:
            cea = np.zeros_like(error)
        else:
            cea = np.arctan2(error - self.last_error, self.dt)
            self.sse = self.steady_state_error(error, velocity - reference_velocity)
            dd = self.adapt(self.sse)
            if self.listing_defect:
                dd = np.full_like(dd, dd[-1])
            limit = self.params["d_limit"]
            self.d = np.clip(self.d + dd, -limit, limit)
            for j in range(self.n_dof):
                self._set_table(j)
        self.last_error = error
        qe = np.clip(error * self.qe_scale, -6.0, 6.0)
        qcea = np.clip(cea * self.qcea_scale, -6.0, 6.0)
        qi = np.array([rules(a, b) for rules, a, b in zip(self.rules, qe, qcea)])
        return qi * self.tmax / 6.0


@njit(cache=True, error_model="numpy")
def _infer_tables(x1, x2, terms, tables, and_op, out):  # pragma: no cover - compiled
    """``out[k, j]``: the rule base with table ``tables[k, j]`` at ``(x1[k, j], x2[k, j])``, by
    the single :class:`GridRuleBase`'s own compiled inference."""
    mu2 = np.empty(tables.shape[3])
    for k in range(x1.shape[0]):
        for j in range(x1.shape[1]):
            out[k, j] = infer_graded(
                x1[k, j], x2[k, j], terms, tables[k, j], and_op, terms[0, 1], terms[1, 1], mu2
            )


@njit(cache=True, error_model="numpy")
def _infer_one_table(x1, terms, table, and_op, out):  # pragma: no cover - compiled
    """``out[k, j]``: the one-input rule base ``table`` at ``x1[k, j]``."""
    mu2 = np.empty(table.shape[1])
    for k in range(x1.shape[0]):
        for j in range(x1.shape[1]):
            out[k, j] = infer_graded(x1[k, j], 0.0, terms, table, and_op, terms[0, 1], terms[1, 1], mu2)


class AdaptiveFuzzyBatch(BatchController):
    """:class:`AdaptiveFuzzy` on N copies: the running sums, ``d`` and the last error per copy
    and joint in ``(N, n_dof)`` arrays; each step the copies' PD-plane tables ``(N, n_dof, 7, 7)``
    are set from their ``d`` and all ``N n_dof`` inferences run in one compiled loop (the
    single rule base's inference, term for term)."""

    per_copy = (
        "plane",
        "offset_slope",
        "tmax",
        "qe_scale",
        "qcea_scale",
        "listing_defect",
        "lambda_",
        "gamma",
        "sse_range",
        "max_dD",
        "d_limit",
        "d",
        "error_sum",
        "velocity_sum",
        "sse",
        "last_error",
        "started",
        "tables",
    )

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        first = cast(AdaptiveFuzzy, self.singles[0])
        self.dt = first.dt
        self.plane = self.stacked("plane")  # (N, 7, 7)
        self.offset_slope = self.stacked("offset_slope")
        self.tmax = self.stacked("tmax")  # (N, n_dof)
        self.qe_scale = self.stacked("qe_scale")[:, None]
        self.qcea_scale = self.stacked("qcea_scale")[:, None]
        self.listing_defect = np.array([cast(AdaptiveFuzzy, s).listing_defect for s in self.distinct])[
            self.which
        ]
        self.lambda_, self.gamma, self.sse_range, self.max_dD, self.d_limit = (
            self.column(name)[:, None]  # (N, 1)
            for name in ("lambda_", "gamma", "sse_range", "max_dD", "d_limit")
        )
        rules = first.rules[0]  # every joint's and copy's terms are the same; the tables differ
        self._terms, self._and = rules.terms, rules._and
        self._adapter = (first.adapter.terms, first.adapter.table, first.adapter._and)
        self.reset()

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        shape = (self.n, self.n_dof)
        self.d = np.zeros(shape)
        self.error_sum = np.zeros(shape)
        self.velocity_sum = np.zeros(shape)
        self.sse = np.zeros(shape)
        self.last_error = np.zeros(shape)
        self.started = np.zeros(self.n, dtype=np.bool_)  # a copy has seen its first sample
        self._set_tables()

    def _set_tables(self) -> None:
        offset = self.d[:, :, None, None] * self.offset_slope[:, None, None, None]
        self.tables = np.clip(self.plane[:, None] + offset, -6.0, 6.0)

    def steady_state_error(self, error: np.ndarray, velocity_error: np.ndarray) -> np.ndarray:
        """:meth:`AdaptiveFuzzy.steady_state_error` for every copy (updates the running sums)."""
        self.error_sum = error + self.lambda_ * self.error_sum
        self.velocity_sum = velocity_error**2 + self.lambda_ * self.velocity_sum
        e3 = self.error_sum**3
        denominator = self.gamma * self.velocity_sum + self.error_sum**2
        safe = np.where(denominator > 0.0, denominator, 1.0)
        return np.where(denominator > 0.0, e3 / safe, 0.0)

    def adapt(self, sse: np.ndarray) -> np.ndarray:
        """``dD`` per copy and joint, ``(N, n_dof)``."""
        qsse = np.clip(sse * 6.0 / self.sse_range, -6.0, 6.0)
        out = np.empty_like(qsse)
        _infer_one_table(qsse, *self._adapter, out)
        return out * self.max_dD / 6.0

    def act(self, observations: np.ndarray) -> np.ndarray:
        position, velocity, reference, reference_velocity = self.split(observations)
        error = position - reference
        started = self.started[:, None]
        if self.started.any():
            cea = np.where(started, np.arctan2(error - self.last_error, self.dt), 0.0)
            sums = (self.error_sum, self.velocity_sum)
            sse = self.steady_state_error(error, velocity - reference_velocity)
            self.error_sum = np.where(started, self.error_sum, sums[0])
            self.velocity_sum = np.where(started, self.velocity_sum, sums[1])
            self.sse = np.where(started, sse, self.sse)
            dd = self.adapt(self.sse)
            dd = np.where(self.listing_defect[:, None], dd[:, -1:], dd)
            d = np.clip(self.d + dd, -self.d_limit, self.d_limit)
            self.d = np.where(started, d, self.d)
            self._set_tables()
        else:
            cea = np.zeros_like(error)
        self.started[:] = True
        self.last_error = error
        qe = np.clip(error * self.qe_scale, -6.0, 6.0)
        qcea = np.clip(cea * self.qcea_scale, -6.0, 6.0)
        qi = np.empty_like(qe)
        _infer_tables(qe, qcea, self._terms, self.tables, self._and, qi)
        return qi * self.tmax / 6.0


AdaptiveFuzzy.batch_class = AdaptiveFuzzyBatch
