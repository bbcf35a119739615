"""Seed 002's fuzzy Pendubot controller: tanh swing-up, fuzzy PD-like balancing, catch switch.

CONTROLLERS.md §E; seed 002 (Ma) equations (4.19), (4.24), (4.27) for the swing-up, (5.1) =
(8.10) for the balancing, §7.2 and the §9.2 flow chart for the switch and the dither.

Errors (radians): ``se = pi/2 - q1``, ``rse = -q1'``, ``ee = pi/2 - (q1 + q2)``,
``ree = -(q1' + q2')``.

Swing-up (two tanh rules per joint, quasi-linear mean, simplified Tsukamoto)::

    S = mu1 tanh(k1 se) + (1 - mu1) tanh(k2 rse)
    E = mu2 tanh(k3 ee) + (1 - mu2) tanh(k4 ree)
    tau = G (lambda S + (1 - lambda) E)

Balancing (fuzzy PD-like, elbow weighted by ``lambda_b``)::

    tau = -lambda_b (kp2 ee + kd2 ree) - (1 - lambda_b) (kp1 se + kd1 rse)

written exactly as printed: with ``ee``, ``se`` the *goal minus position* errors this is
positive feedback on the deviations ``dq = q - q_top``, ``tau = 16.46 dq1 + 16.24 dq2 +
3.13 dq1' + 2.06 dq2'`` for the printed gains, and the linearisation at the top has the
closed-loop poles ``-9.63 +- 3.76j, -10.94, -5.08`` (checked with :mod:`fuzzygym.envs.linearize`). Of
the 24 ways to give the four printed numbers to the garbled labels only one other is stable,
``kd1`` and ``kd2`` swapped, with a lightly damped pair ``-0.39 +- 3.93j``.

Switch (§7.2): while swinging, the balancing torque is computed every sample; once
``|q1 - pi/2| < catch_q1``, ``|q2| < catch_q2`` and ``|tau_bal| < catch_torque`` the
controller balances for good. In the balancing mode, within ``dither_band`` of the top in
``q1``, ``dither_amplitude sin(dither_frequency t) + dither_offset`` is added (the hardware's
dither; off by default since the model has no friction).

Angles: the observation's angles are not wrapped. The swing-up reads ``q1`` and the absolute
elbow angle ``q1 + q2`` modulo 2 pi in ``[-pi, pi)``, so ``se`` and ``ee`` lie in
``(-pi/2, 3 pi/2]`` as on the thesis's machine started hanging at ``q1 = -pi/2`` (``se = ee =
pi`` there); the balancing and the catch test use the errors wrapped into ``[-pi, pi)``.

Paper values: ``k1 = 1.0, k2 = 0.167, k3 = 1.0, k4 = 0.1`` (§8.2; the scan reads "k = 10" for
``k1``, ``k3`` but §4.3 says all four lie in [0, 1] and ``k1``, ``k3`` "close to 1"),
``mu1 = mu2 = 0.5``, ``G`` "about 31-36" (33 here), ``lambda > 0.5`` not printed exactly: 0.7,
the middle of the range 0.55-0.9 that CONTROLLERS.md §E checked (the thesis wants the shoulder
to lead, lambda > 0.5, while the elbow still counts). Balancing ``kp1 = 0.88, kd1 = 4.25,
kp2 = 21.65, kd2 = 2.75, lambda_b = 0.75``; catch ``0.1 rad, 0.2 rad, 6 V``.

Measured in this model (pendubot-swingup, 10 s): the paper set does not catch. Link 1 hangs
about 0.2 rad below the top while link 2 circles (q2 passes 136 rad by 10 s); the state passes
through the angle window but with link 2 too fast for ``|tau_bal| < 6``. On the grid
``lambda`` 0.50-0.95 (step 0.05) x ``G`` 31-36 (step 1) with the other printed values, 1 of 60
settings catches (``lambda = 0.7, G = 31`` at 1.67 s) and that catch is lost: the balancing
saturates and the arm spins up until the episode diverges; none succeeds.

A seeded random search over the eight swing-up numbers inside the bounds below (uniform, log
for ``k1``-``k4``; ``numpy.random.default_rng(0)``, batches of 500, balancing and catch at
their paper values) found 42 catching-and-holding settings in 4000 samples (about 1 in 95),
the first at sample 363. One of them, rounded (the test's ``TUNED``): ``k1 = 0.812,
k2 = 0.159, k3 = 0.0922, k4 = 0.0102, mu1 = 0.616, mu2 = 0.646, lambda = 0.756, G = 57.8``
catches at 2.12 s and holds, also from 8 of 8 starts perturbed by up to 0.05 rad / 0.1 rad/s:
near the printed shoulder numbers, with a larger ``G`` and an elbow term ten times weaker.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import ClassVar, cast

import numpy as np
from numba import njit

from fuzzygym.controllers.base import Controller, Parameter
from fuzzygym.controllers.batch import BatchController
from fuzzygym.controllers.fuzzy.reasoning import tsukamoto_pair
from fuzzygym.controllers.registry import register
from fuzzygym.envs.angles import wrap_angle
from fuzzygym.envs.tasks import TaskSpec

HALF_PI = 0.5 * math.pi

SWINGUP_NAMES = ("k1", "k2", "k3", "k4", "mu1", "mu2", "lam", "G")
BALANCE_NAMES = ("kp1", "kd1", "kp2", "kd2", "lambda_b")


def swingup_torque(q1, q2, dq1, dq2, k1, k2, k3, k4, mu1, mu2, lam, G):
    """Seed 002's swing-up torque (4.27) for scalars or arrays (any broadcastable shapes)."""
    se = HALF_PI - wrap_angle(q1)
    ee = HALF_PI - wrap_angle(np.asarray(q1) + q2)
    rse = -np.asarray(dq1, dtype=np.float64)
    ree = -(np.asarray(dq1, dtype=np.float64) + dq2)
    s = mu1 * tsukamoto_pair(se, k1) + (1.0 - mu1) * tsukamoto_pair(rse, k2)
    e = mu2 * tsukamoto_pair(ee, k3) + (1.0 - mu2) * tsukamoto_pair(ree, k4)
    return G * (lam * s + (1.0 - lam) * e)


def balance_torque(q1, q2, dq1, dq2, kp1, kd1, kp2, kd2, lambda_b):
    """Seed 002's balancing torque (5.1) with the errors wrapped into [-pi, pi)."""
    se = -wrap_angle(np.asarray(q1) - HALF_PI)
    ee = -wrap_angle(np.asarray(q1) + q2 - HALF_PI)
    rse = -np.asarray(dq1, dtype=np.float64)
    ree = -(np.asarray(dq1, dtype=np.float64) + dq2)
    return -lambda_b * (kp2 * ee + kd2 * ree) - (1.0 - lambda_b) * (kp1 * se + kd1 * rse)


def in_catch_region(q1, q2, tau_bal, catch_q1, catch_q2, catch_torque):
    """The §7.2 catch test (arrays or scalars)."""
    return (
        (np.abs(wrap_angle(np.asarray(q1) - HALF_PI)) < catch_q1)
        & (np.abs(wrap_angle(q2)) < catch_q2)
        & (np.abs(tau_bal) < catch_torque)
    )


def fuzzy_parameters() -> tuple[Parameter, ...]:
    return (
        # swing-up (4.19), (4.24), (4.27)
        Parameter("k1", 1.0, 0.05, 5.0, "swing-up scaling of the shoulder error se (1/rad)", log=True),
        Parameter("k2", 0.167, 0.005, 2.0, "swing-up scaling of the shoulder rate rse (s/rad)", log=True),
        Parameter("k3", 1.0, 0.05, 5.0, "swing-up scaling of the elbow error ee (1/rad)", log=True),
        Parameter("k4", 0.1, 0.005, 2.0, "swing-up scaling of the elbow rate ree (s/rad)", log=True),
        Parameter("mu1", 0.5, 0.0, 1.0, "swing-up weight of se against rse in S (quasi-linear mean)"),
        Parameter("mu2", 0.5, 0.0, 1.0, "swing-up weight of ee against ree in E (quasi-linear mean)"),
        Parameter("lam", 0.7, 0.0, 1.0, "swing-up weight of the shoulder S against the elbow E ('> 0.5')"),
        Parameter("G", 33.0, 1.0, 100.0, "swing-up output scaling G (V); the thesis: 'about 31-36'"),
        # balancing (5.1)
        Parameter("kp1", 0.88, 0.0, 20.0, "balancing shoulder proportional gain (V/rad)"),
        Parameter("kd1", 4.25, 0.0, 20.0, "balancing shoulder derivative gain (V s/rad)"),
        Parameter("kp2", 21.65, 0.0, 100.0, "balancing elbow proportional gain (V/rad)"),
        Parameter("kd2", 2.75, 0.0, 20.0, "balancing elbow derivative gain (V s/rad)"),
        Parameter("lambda_b", 0.75, 0.0, 1.0, "balancing weight of the elbow state against the shoulder"),
        # catch switch (§7.2)
        Parameter("catch_q1", 0.1, 0.01, 1.0, "catch window on |q1 - pi/2| (rad)"),
        Parameter("catch_q2", 0.2, 0.01, 1.5, "catch window on |q2| (rad)"),
        Parameter("catch_torque", 6.0, 0.5, 20.0, "catch only while |tau_bal| is below this (V)"),
        # dither (§7.2, §9.2), off by default
        Parameter("dither_amplitude", 0.0, 0.0, 3.0, "dither amplitude A (V); 0 = off"),
        Parameter("dither_frequency", 20.0, 0.0, 200.0, "dither angular frequency w (rad/s); not printed"),
        Parameter("dither_offset", 0.0, 0.0, 3.0, "dither constant offset (V)"),
        Parameter("dither_band", 0.2, 0.0, 1.0, "dither only while |q1 - pi/2| is below this (rad)"),
    )


@register
class PendubotFuzzy(Controller):
    """Seed 002's fuzzy swing-up + fuzzy balancing with the §7.2 catch switch.

    On pendubot-balance it balances from the first sample if the start is inside the catch
    region (the same test as after a swing-up), else it swings up first. ``mode`` is
    ``"swingup"`` or ``"balance"``; ``catch_time`` the time of the switch (s), or ``None``.
    """

    name = "pendubot-fuzzy"
    supported_tasks = ("pendubot-swingup", "pendubot-balance")
    batch_class: ClassVar[type[BatchController]]  # PendubotFuzzyBatch, set below

    @classmethod
    def default_search(cls, task: TaskSpec) -> tuple[str, ...] | None:
        """On the swing-up, the eight swing-up numbers the thesis set by hand (its §10.3 asks
        for them to be tuned automatically); balancing, catch and dither keep their values."""
        if task.name == "pendubot-swingup":
            return ("k1", "k2", "k3", "k4", "mu1", "mu2", "lam", "G")
        return None

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        return fuzzy_parameters()

    def __init__(self, task, params=None):
        super().__init__(task, params)
        p = self.params
        self._swing = tuple(p[n] for n in SWINGUP_NAMES)
        self._balance = tuple(p[n] for n in BALANCE_NAMES)
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.mode = "swingup"
        self.catch_time: float | None = None
        self._step = 0

    def act(self, observation: np.ndarray) -> np.ndarray:
        q1, q2, dq1, dq2 = (float(v) for v in observation[:4])
        t = self._step * self.dt
        self._step += 1
        p = self.params
        tau_bal = float(balance_torque(q1, q2, dq1, dq2, *self._balance))
        if self.mode == "swingup" and in_catch_region(
            q1, q2, tau_bal, p["catch_q1"], p["catch_q2"], p["catch_torque"]
        ):
            self.mode = "balance"
            self.catch_time = t
        if self.mode == "balance":
            tau = tau_bal
            if p["dither_amplitude"] or p["dither_offset"]:
                if abs(float(wrap_angle(q1 - HALF_PI))) < p["dither_band"]:
                    tau += p["dither_amplitude"] * math.sin(p["dither_frequency"] * t) + p["dither_offset"]
        else:
            tau = float(swingup_torque(q1, q2, dq1, dq2, *self._swing))
        return np.array([tau])


@njit(cache=True, error_model="numpy")
def _sines(x):  # pragma: no cover - compiled
    """``math.sin`` of every entry (the libm sine the single controller's ``math.sin`` calls;
    a numpy ``sin`` may be a SIMD approximation that differs in the last bit)."""
    out = np.empty_like(x)
    for i in range(x.shape[0]):
        out[i] = math.sin(x[i])
    return out


class PendubotFuzzyBatch(BatchController):
    """:class:`PendubotFuzzy` on N copies: the swing-up, balancing and catch formulas on arrays
    of the copies' states and parameters, the mode per copy in ``caught`` and the switch time
    in ``catch_time`` (NaN until the catch). The single controllers' ``mode`` and
    ``catch_time`` are not updated; read :attr:`modes` and :attr:`catch_time` here."""

    per_copy = ("_swing", "_balance", "_catch", "_dither", "_dither_band", "_dithers", "caught", "catch_time")

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        self.dt = cast(PendubotFuzzy, self.singles[0]).dt
        column = {name: self.column(name) for name in self.params[0]}
        self._swing = tuple(column[name] for name in SWINGUP_NAMES)
        self._balance = tuple(column[name] for name in BALANCE_NAMES)
        self._catch = (column["catch_q1"], column["catch_q2"], column["catch_torque"])
        self._dither = (column["dither_amplitude"], column["dither_frequency"], column["dither_offset"])
        self._dither_band = column["dither_band"]
        self._dithers = (column["dither_amplitude"] != 0.0) | (column["dither_offset"] != 0.0)
        self.reset()

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        self.caught = np.zeros(self.n, dtype=np.bool_)
        self.catch_time = np.full(self.n, np.nan)
        self._step = 0

    @property
    def modes(self) -> list[str]:
        """Per copy, the single controller's ``mode``: ``"balance"`` or ``"swingup"``."""
        return ["balance" if caught else "swingup" for caught in self.caught]

    def act(self, observations: np.ndarray) -> np.ndarray:
        obs = np.asarray(observations, dtype=np.float64)
        q1, q2, dq1, dq2 = obs[:, 0], obs[:, 1], obs[:, 2], obs[:, 3]
        t = self._step * self.dt
        self._step += 1
        tau_bal = balance_torque(q1, q2, dq1, dq2, *self._balance)
        catch = ~self.caught & in_catch_region(q1, q2, tau_bal, *self._catch)
        self.caught |= catch
        self.catch_time[catch] = t
        tau = np.where(self.caught, tau_bal, swingup_torque(q1, q2, dq1, dq2, *self._swing))
        dither = self.caught & self._dithers
        if dither.any():
            dither &= np.abs(wrap_angle(q1 - HALF_PI)) < self._dither_band
            amplitude, frequency, offset = (value[dither] for value in self._dither)
            tau[dither] += amplitude * _sines(frequency * t) + offset
        return tau[:, None]


PendubotFuzzy.batch_class = PendubotFuzzyBatch
