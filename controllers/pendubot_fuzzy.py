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

**On the RealAIGym Pendubot** (``realaigym-pendubot``, design C.1, the v2 board;
``realaigym-pendubot-a0``, design A.0, the v1 board; MODELS.md §5): the same three parts, in
N m within the task's 6 N m.

- Angles: the plant hangs at ``q1 = 0`` with the goal ``(pi, 0)``; the controller reads
  ``q1 - pi/2`` (the seed's angle from the horizontal), so every formula above applies as
  printed. Both plants turn ``q1`` the same way under a positive torque.
- Swing-up defaults, the seed's numbers scaled (:func:`plant_scales`): ``G`` by the ratio of the
  gravity torques of the arm held straight out horizontally (1.69 on A.0, 1.43 on C.1: 33 V
  becomes 55.9 and 47.3 N m, saturated at 6 N m as the seed's 33 V is at 9.95 V), the rate gains
  ``k2``, ``k4`` (s/rad) by the ratio of the time scales ``sqrt(inertia / torque)`` of that arm
  (1.39 and 1.41: the RealAIGym arms swing slower), ``k1``, ``k3``, ``mu1``, ``mu2``, ``lam``
  unchanged; the catch torque test 6 V of 9.95 V becomes 3.62 N m of 6, its angle windows stay.
  Scaled so, the paper set swings A.0 up at 2.60 s and holds it (v1 score 0.764) and does not
  catch C.1 in 10 s.
- Balancing, derived the way the thesis picked its gains ("from a controller designed by LQR"):
  the plant linearised at the top (:func:`fuzzygym.envs.linearize.linearize`, zero holding torque),
  the LQR gain ``u = -K dx`` for ``Q = diag(lqr_q1, lqr_q2, lqr_dq1, lqr_dq2)``, ``R = 1``
  (:func:`balance_lqr`), written as the four gains of (5.1) with ``lambda_b = 0.75``
  (:func:`derived_balance_gains`: four gains, four state weights, one-to-one for any
  ``lambda_b`` in (0, 1)); so the balancing is the seed's law and always stabilising at the
  top. ``Q = I``: ``kp1, kd1, kp2, kd2 = 1.63, 10.48, 59.85, 10.62`` on C.1 (poles -53.6,
  -4.76 +- 0.57j, -1.81) and ``1.12, 12.27, 43.60, 6.29`` on A.0 (-44.7, -4.97 +- 1.01j,
  -2.38). The tuner searches the four weights, not the gains.
- Hand-over, the one addition: the boards price torque jumps (v2's ``tau_smoothness`` with its
  normaliser 0.1 N m: one 3 N m step in 5,000 adds 0.042 to ``std(diff(u))``), and the switch
  to balancing is one. After the catch the torque is ``(1 - w) tau_swing + w tau_bal`` with
  ``w = 3 s^2 - 2 s^3``, ``s`` the time since the catch over ``handover`` (s): the controller's
  membership in "balancing" grows from 0 to 1 along a smooth fuzzy ramp instead of jumping (0,
  the default, is the seed's hard switch). ``torque_rate`` (N m/s, 0 = off) can limit
  ``|d tau/dt|`` too, the first torque excepted (the boards do not difference it); the tuned
  sets leave it off (it slows the balancing). The dither stays available, off.
- For robustness (RealAIGym's robustness_v2), two more options, off by default as the seed has
  them: ``release_q1`` / ``release_q2`` (rad) hand a balancing that has lost the arm (``|q1 -
  pi|`` or ``|q2|`` beyond the window) back to the swing-up, which the seed never does ("balances
  for good"); ``brake_speed`` (rad/s) brakes the shoulder, ``-limit tanh(q1')``, while the
  swinging arm turns faster than that, so a missed catch does not spin the arm up for the rest
  of the episode (the swing-up law alone keeps pumping: on robustness_v2's delay episodes the
  tuned v2 set ends spinning at 60-200 rad/s). Their effect on the shipped trade-off set is
  measured by switching each off (``tuned/realaigym-pendubot/tradeoff.yaml``, ``ablation``).
- Tuned by the boards' own scores (``scripts/tune.py --objective v1`` / ``v2``; the commands and
  costs in ``tuned/realaigym-pendubot*/pendubot-fuzzy.yaml``): v1 0.898 on A.0 (the board's
  first place, MC-PILCO, has 0.891) and v2 0.625 on C.1 (evolsac 0.596, History-SAC 0.682).
  Both swing up in one swing (up for good at 0.71 s and 0.76 s); A.0 is caught at 0.58 s with
  the shoulder still 0.75 rad short of the top and handed over in 0.17 s, C.1 at 1.02 s, 0.23
  rad past it, handed over in 0.32 s. ``scripts/realaigym_recheck.py`` re-simulates them in a
  re-implementation of the reference's simulator and scoring (float64 states) and gets the
  same scores to 3e-8.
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
from fuzzygym.envs.linearize import linearize
from fuzzygym.envs.plants.pendubot import PendubotParams
from fuzzygym.envs.plants.realaigym_pendubot import RealAIGymPendubotParams
from fuzzygym.envs.tasks import TaskSpec, get_task

HALF_PI = 0.5 * math.pi

SWINGUP_NAMES = ("k1", "k2", "k3", "k4", "mu1", "mu2", "lam", "G")
BALANCE_NAMES = ("kp1", "kd1", "kp2", "kd2", "lambda_b")
LQR_NAMES = ("lqr_q1", "lqr_q2", "lqr_dq1", "lqr_dq2")

SEED_TASKS = ("pendubot-swingup", "pendubot-balance")
# The RealAIGym boards' tasks (their plant is ``realaigym-pendubot``): design C.1 for the v2
# board, design A.0 for v1.
REALAIGYM_TASKS = ("realaigym-pendubot", "realaigym-pendubot-a0")
REALAIGYM_PLANT = "realaigym-pendubot"
SEED_TORQUE_LIMIT = 9.95  # V, the seed's amplifier (pendubot-swingup's torque limit)
# On the RealAIGym plant the balancing gains come from an LQR and are written in the seed's
# form with this elbow weight (any weight in (0, 1) gives the same law, see derived_balance_gains).
REALAIGYM_LAMBDA_B = 0.75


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


def outside_release_region(q1, q2, release_q1, release_q2):
    """The balancing has lost the arm: ``|q1 - pi/2| > release_q1`` or ``|q2| > release_q2``
    (wrapped; a window of 0 never releases). Arrays or scalars."""
    return ((release_q1 > 0.0) & (np.abs(wrap_angle(np.asarray(q1) - HALF_PI)) > release_q1)) | (
        (release_q2 > 0.0) & (np.abs(wrap_angle(q2)) > release_q2)
    )


def braked(swing, dq1, dq2, brake_speed, limit):
    """The swing-up torque, or, where the arm spins (``|q1'|`` or the elbow link's absolute
    rate ``|q1' + q2'|`` above ``brake_speed``, rad/s; 0: never), the brake ``-limit
    tanh(q1')``: the torque's power ``tau q1'`` is then negative, so the arm's energy falls until
    the swing-up can pump again. Arrays or scalars."""
    spinning = (brake_speed > 0.0) & (
        (np.abs(dq1) > brake_speed) | (np.abs(np.asarray(dq1) + dq2) > brake_speed)
    )
    return np.where(spinning, -limit * np.tanh(dq1), swing)


def handover_weight(s):
    """The balancing torque's share ``3 s^2 - 2 s^3`` at ``s`` in [0, 1] of the hand-over window
    (smoothstep: 0 and 1 with zero slope at the ends; scalars or arrays)."""
    return s * s * (3.0 - 2.0 * s)


def is_realaigym(task: TaskSpec) -> bool:
    return task.plant == REALAIGYM_PLANT


def stretched_arm(task: TaskSpec) -> tuple[float, float]:
    """``(gravity torque, inertia)`` of the arm held straight out horizontally, about the
    shoulder: the torque scale (torque unit) and, with it, the time scale
    ``sqrt(inertia / torque)`` (s) of a Pendubot; the seed's plant for the seed's tasks."""
    if is_realaigym(task):
        p = cast(RealAIGymPendubotParams, task.plant_params())
        torque = p.g * (p.m1 * p.r1 + p.m2 * (p.l1 + p.r2))
        inertia = p.I1 + p.I2 + p.m2 * p.l1**2 + 2.0 * p.m2 * p.l1 * p.r2 + (p.gr**2 + 1.0) * p.Ir
        return float(torque), float(inertia)
    s = PendubotParams() if task.name in SEED_TASKS else cast(PendubotParams, task.plant_params())
    return float(s.g * (s.theta4 + s.theta5)), float(s.theta1 + s.theta2 + 2.0 * s.theta3)


def plant_scales(task: TaskSpec) -> tuple[float, float]:
    """``(torque ratio, time ratio)`` of the task's plant to the seed's (both 1 on the seed's):
    the torque ratio multiplies the swing-up's output gain ``G``; the rate gains ``k2``, ``k4``
    (s/rad) are multiplied by the time ratio, so that ``tanh(k q')`` sees the same fraction of
    a swing's speed on the slower or faster plant."""
    seed_torque, seed_inertia = stretched_arm(get_task("pendubot-swingup"))
    torque, inertia = stretched_arm(task)
    return torque / seed_torque, math.sqrt((inertia / torque) / (seed_inertia / seed_torque))


def derived_balance_gains(
    k: np.ndarray, lambda_b: float = REALAIGYM_LAMBDA_B
) -> tuple[float, float, float, float]:
    """``(kp1, kd1, kp2, kd2)`` of the seed's balancing law (5.1) that equal ``u = -k dx``.

    With ``ee = -(dq1 + dq2)``, ``se = -dq1`` (deviations from the top) the law (5.1) is
    ``u = (lambda_b kp2 + (1 - lambda_b) kp1) dq1 + lambda_b kp2 dq2 + (lambda_b kd2 +
    (1 - lambda_b) kd1) dq1' + lambda_b kd2 dq2'``: four free gains, so every full-state
    feedback has exactly one such form for a given ``lambda_b`` in (0, 1)."""
    if not 0.0 < lambda_b < 1.0:
        raise ValueError(f"lambda_b = {lambda_b!r} must lie strictly between 0 and 1")
    a1, a2, a3, a4 = (-float(v) for v in np.asarray(k, dtype=np.float64).reshape(4))
    kp2, kd2 = a2 / lambda_b, a4 / lambda_b
    kp1, kd1 = (a1 - a2) / (1.0 - lambda_b), (a3 - a4) / (1.0 - lambda_b)
    return kp1, kd1, kp2, kd2


def balance_lqr(task: TaskSpec, weights: Sequence[float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(K, A, B)``: the LQR gain ``u = -K dx`` of the task's plant linearised at its upright
    goal ``(reference offset, 0, 0)`` (:func:`fuzzygym.envs.linearize.linearize`, zero
    holding torque: the top is an equilibrium of the unforced Pendubot), with
    ``Q = diag(weights)`` on ``(dq1, dq2, dq1', dq2')`` and ``R = 1`` (1/torque unit^2)."""
    import scipy.linalg

    goal = np.concatenate([np.asarray(task.reference.offset, dtype=np.float64), np.zeros(2)])
    a, b = linearize(task.plant_model, task.plant_params(), goal, 0.0)
    q = np.diag(np.asarray(weights, dtype=np.float64))
    r = np.eye(1)
    x = scipy.linalg.solve_continuous_are(a, b, q, r)
    return np.linalg.solve(r, b.T @ x), a, b


def fuzzy_parameters() -> tuple[Parameter, ...]:
    """The parameter space on the seed's Pendubot (its units: volts)."""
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


def realaigym_parameters(task: TaskSpec) -> tuple[Parameter, ...]:
    """The parameter space on a RealAIGym task (N m): the seed's swing-up numbers with ``G``
    and the rate gains scaled to the plant (:func:`plant_scales`), the balancing as LQR
    weights (the seed's four gains derived from them), the seed's catch with its torque test
    scaled by the torque limits, the hand-over and the rate limit (0 = off: the seed's hard
    switch), and the dither (off)."""
    torque, time = plant_scales(task)
    limit = float(task.torque_limit[0])
    return (
        Parameter("k1", 1.0, 0.05, 5.0, "swing-up scaling of the shoulder error se (1/rad)", log=True),
        Parameter(
            "k2", 0.167 * time, 0.005, 2.0, "swing-up scaling of the shoulder rate rse (s/rad)", log=True
        ),
        Parameter("k3", 1.0, 0.05, 5.0, "swing-up scaling of the elbow error ee (1/rad)", log=True),
        Parameter("k4", 0.1 * time, 0.005, 2.0, "swing-up scaling of the elbow rate ree (s/rad)", log=True),
        Parameter("mu1", 0.5, 0.0, 1.0, "swing-up weight of se against rse in S (quasi-linear mean)"),
        Parameter("mu2", 0.5, 0.0, 1.0, "swing-up weight of ee against ree in E (quasi-linear mean)"),
        Parameter("lam", 0.7, 0.0, 1.0, "swing-up weight of the shoulder S against the elbow E ('> 0.5')"),
        Parameter("G", 33.0 * torque, 0.5, 100.0, "swing-up output scaling G (N m); the seed's 33 V scaled"),
        *(
            Parameter(name, 1.0, 1e-3, 1e3, f"balancing LQR weight on {what} (1/{unit}^2)", log=True)
            for name, what, unit in (
                ("lqr_q1", "the shoulder deviation dq1", "rad"),
                ("lqr_q2", "the elbow deviation dq2", "rad"),
                ("lqr_dq1", "the shoulder rate dq1'", "(rad/s)"),
                ("lqr_dq2", "the elbow rate dq2'", "(rad/s)"),
            )
        ),
        Parameter("catch_q1", 0.1, 0.01, 1.0, "catch window on |q1 - pi| (rad)"),
        Parameter("catch_q2", 0.2, 0.01, 1.5, "catch window on |q2| (rad)"),
        Parameter(
            "catch_torque",
            6.0 * limit / SEED_TORQUE_LIMIT,
            0.1,
            2.0 * limit,
            "catch only while |tau_bal| is below this (N m); the seed's 6 V of 9.95 V scaled",
        ),
        Parameter(
            "handover",
            0.0,
            0.0,
            2.0,
            "after the catch, blend swing-up into balancing over so long (s); 0: switch",
        ),
        Parameter("torque_rate", 0.0, 0.0, 2000.0, "limit on |d tau/dt| (N m/s); 0 = none"),
        Parameter(
            "release_q1",
            0.0,
            0.0,
            math.pi,
            "back to the swing-up once balancing |q1 - pi| exceeds this (rad); 0: balance for good",
        ),
        Parameter(
            "release_q2",
            0.0,
            0.0,
            math.pi,
            "back to the swing-up once balancing |q2| exceeds this (rad); 0: balance for good",
        ),
        Parameter(
            "brake_speed",
            0.0,
            0.0,
            200.0,
            "while swinging up, brake the shoulder once |q1'| or |q1' + q2'| exceeds this (rad/s); 0: never",
        ),
        Parameter("dither_amplitude", 0.0, 0.0, 0.5 * limit, "dither amplitude A (N m); 0 = off"),
        Parameter("dither_frequency", 20.0, 0.0, 200.0, "dither angular frequency w (rad/s); not printed"),
        Parameter("dither_offset", 0.0, 0.0, 0.5 * limit, "dither constant offset (N m)"),
        Parameter("dither_band", 0.2, 0.0, 1.0, "dither only while |q1 - pi| is below this (rad)"),
    )


@register
class PendubotFuzzy(Controller):
    """Seed 002's fuzzy swing-up + fuzzy balancing with the §7.2 catch switch.

    On pendubot-balance it balances from the first sample if the start is inside the catch
    region (the same test as after a swing-up), else it swings up first. ``mode`` is
    ``"swingup"`` or ``"balance"``; ``catch_time`` the time of the last switch (s), or ``None``;
    ``catches`` counts the switches (more than one only with a release window).

    On the RealAIGym tasks (module docstring): the state is read in the seed's angles
    (``q1 - pi/2``), the balancing gains ``kp1 .. kd2`` (attributes, with ``lambda_b``) come
    from the LQR weights, the torque is limited to the task's, blended over ``handover`` s
    after the catch and rate-limited by ``torque_rate``; with ``release_q1`` / ``release_q2`` a
    balancing that loses the arm hands it back to the swing-up (0, the seed's: never; a window
    narrower than its catch window acts as the catch window).
    """

    name = "pendubot-fuzzy"
    supported_tasks = SEED_TASKS + REALAIGYM_TASKS
    # The options beyond the seed (RealAIGym tasks), each with the parameters it sets: at their
    # defaults the option is off (an ablation switches it off so: fuzzygym.leaderboard.tradeoff).
    options: ClassVar[dict[str, tuple[str, ...]]] = {
        "release": ("release_q1", "release_q2"),
        "brake": ("brake_speed",),
        "handover": ("handover",),
        "torque_rate": ("torque_rate",),
    }
    batch_class: ClassVar[type[BatchController]]  # PendubotFuzzyBatch, set below

    @classmethod
    def default_search(cls, task: TaskSpec) -> tuple[str, ...] | None:
        """On the swing-up, the eight swing-up numbers the thesis set by hand (its §10.3 asks
        for them to be tuned automatically); balancing, catch and dither keep their values.
        On a RealAIGym task also the balancing's LQR weights, the catch test and the hand-over
        (what the tuned sets searched: the boards price the catch's transient)."""
        if task.name == "pendubot-swingup":
            return SWINGUP_NAMES
        if is_realaigym(task):
            return (*SWINGUP_NAMES, *LQR_NAMES, "catch_q1", "catch_q2", "catch_torque", "handover")
        return None

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        return realaigym_parameters(task) if is_realaigym(task) else fuzzy_parameters()

    def __init__(self, task, params=None):
        super().__init__(task, params)
        p = self.params
        self._swing = tuple(p[n] for n in SWINGUP_NAMES)
        if is_realaigym(self.task):
            # the seed's angles: q1 = pi/2 upright, hanging at -pi/2 (RealAIGym: pi and 0)
            self.offset = HALF_PI - float(self.task.reference.offset[0])
            self.K, self.A, self.B = balance_lqr(self.task, [p[n] for n in LQR_NAMES])
            self.kp1, self.kd1, self.kp2, self.kd2 = derived_balance_gains(self.K)
            self._balance = (self.kp1, self.kd1, self.kp2, self.kd2, REALAIGYM_LAMBDA_B)
            self.limit: float | None = float(self.task.torque_limit[0])
            self.handover, self.torque_rate = p["handover"], p["torque_rate"]
            # a release window is never narrower than its catch window: inside it the switch
            # would chatter between catching and releasing
            self.release = tuple(
                max(p[name], p[window]) if p[name] > 0.0 else 0.0
                for name, window in (("release_q1", "catch_q1"), ("release_q2", "catch_q2"))
            )
            self.brake_speed = p["brake_speed"]
        else:
            self.offset = 0.0
            self._balance = tuple(p[n] for n in BALANCE_NAMES)
            self.limit, self.handover, self.torque_rate = None, 0.0, 0.0
            self.release = (0.0, 0.0)
            self.brake_speed = 0.0
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.mode = "swingup"
        self.catch_time: float | None = None
        self.catches = 0
        self._catch_step = 0
        self._step = 0
        self._last = 0.0  # the last torque: the rate limit's memory (the first one is free)

    def act(self, observation: np.ndarray) -> np.ndarray:
        q1, q2, dq1, dq2 = (float(v) for v in observation[:4])
        if self.offset:
            q1 += self.offset
        step = self._step
        t = step * self.dt
        self._step += 1
        p = self.params
        tau_bal = float(balance_torque(q1, q2, dq1, dq2, *self._balance))
        if self.mode == "balance" and outside_release_region(q1, q2, *self.release):
            self.mode = "swingup"
        if self.mode == "swingup" and in_catch_region(
            q1, q2, tau_bal, p["catch_q1"], p["catch_q2"], p["catch_torque"]
        ):
            self.mode = "balance"
            self.catch_time = t
            self.catches += 1
            self._catch_step = step
        if self.mode == "balance":
            tau = tau_bal
            if p["dither_amplitude"] or p["dither_offset"]:
                if abs(float(wrap_angle(q1 - HALF_PI))) < p["dither_band"]:
                    tau += p["dither_amplitude"] * math.sin(p["dither_frequency"] * t) + p["dither_offset"]
            if self.handover > 0.0:
                s = (step - self._catch_step) * self.dt / self.handover
                if s < 1.0:
                    w = handover_weight(s)
                    tau = (1.0 - w) * self._swingup(q1, q2, dq1, dq2) + w * tau
        else:
            tau = self._swingup(q1, q2, dq1, dq2)
        if self.limit is not None:
            tau = min(max(tau, -self.limit), self.limit)
            if self.torque_rate > 0.0 and step > 0:
                most = self.torque_rate * self.dt
                tau = self._last + min(max(tau - self._last, -most), most)
            self._last = tau
        return np.array([tau])

    def _swingup(self, q1: float, q2: float, dq1: float, dq2: float) -> float:
        tau = float(swingup_torque(q1, q2, dq1, dq2, *self._swing))
        if self.brake_speed > 0.0:
            tau = float(braked(tau, dq1, dq2, self.brake_speed, self.limit))
        return tau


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
    in ``catch_time`` (NaN until the catch); on the RealAIGym tasks the hand-over, the limit
    and the rate limit per copy too. The single controllers' ``mode`` and ``catch_time`` are
    not updated; read :attr:`modes` and :attr:`catch_time` here."""

    per_copy = (
        "_swing",
        "_balance",
        "_catch",
        "_dither",
        "_dither_band",
        "_dithers",
        "_handover",
        "_rate",
        "_release",
        "_brake",
        "caught",
        "catch_time",
        "catches",
        "_catch_step",
        "_last",
    )

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        first = cast(PendubotFuzzy, self.singles[0])
        self.dt = first.dt
        self.offset, self.limit = first.offset, first.limit  # the task's: one for every copy
        column = {name: self.column(name) for name in self.params[0]}
        self._swing = tuple(column[name] for name in SWINGUP_NAMES)
        balance = np.array([cast(PendubotFuzzy, s)._balance for s in self.distinct], dtype=np.float64)
        self._balance = tuple(balance[self.which, j].copy() for j in range(len(BALANCE_NAMES)))
        self._catch = (column["catch_q1"], column["catch_q2"], column["catch_torque"])
        self._dither = (column["dither_amplitude"], column["dither_frequency"], column["dither_offset"])
        self._dither_band = column["dither_band"]
        self._dithers = (column["dither_amplitude"] != 0.0) | (column["dither_offset"] != 0.0)
        self._handover = self.stacked("handover")
        self._rate = self.stacked("torque_rate")
        release = np.array([cast(PendubotFuzzy, s).release for s in self.distinct], dtype=np.float64)
        self._release = (release[self.which, 0].copy(), release[self.which, 1].copy())
        self._releases = bool((release > 0.0).any())
        self._brake = self.stacked("brake_speed")
        self._brakes = bool((self._brake > 0.0).any())
        self.reset()

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        self.caught = np.zeros(self.n, dtype=np.bool_)
        self.catch_time = np.full(self.n, np.nan)
        self.catches = np.zeros(self.n, dtype=np.int64)
        self._catch_step = np.zeros(self.n, dtype=np.int64)
        self._last = np.zeros(self.n)
        self._step = 0

    @property
    def modes(self) -> list[str]:
        """Per copy, the single controller's ``mode``: ``"balance"`` or ``"swingup"``."""
        return ["balance" if caught else "swingup" for caught in self.caught]

    def act(self, observations: np.ndarray) -> np.ndarray:
        obs = np.asarray(observations, dtype=np.float64)
        q1, q2, dq1, dq2 = obs[:, 0], obs[:, 1], obs[:, 2], obs[:, 3]
        if self.offset:
            q1 = q1 + self.offset
        step = self._step
        t = step * self.dt
        self._step += 1
        tau_bal = balance_torque(q1, q2, dq1, dq2, *self._balance)
        if self._releases:
            self.caught &= ~outside_release_region(q1, q2, *self._release)
        catch = ~self.caught & in_catch_region(q1, q2, tau_bal, *self._catch)
        self.caught |= catch
        self.catch_time[catch] = t
        self.catches += catch
        self._catch_step[catch] = step
        swing = swingup_torque(q1, q2, dq1, dq2, *self._swing)
        if self._brakes:
            swing = braked(swing, dq1, dq2, self._brake, self.limit)
        tau = np.where(self.caught, tau_bal, swing)
        dither = self.caught & self._dithers
        if dither.any():
            dither &= np.abs(wrap_angle(q1 - HALF_PI)) < self._dither_band
            amplitude, frequency, offset = (value[dither] for value in self._dither)
            tau[dither] += amplitude * _sines(frequency * t) + offset
        blending = self.caught & (self._handover > 0.0)
        if blending.any():
            rows = np.flatnonzero(blending)
            s = (step - self._catch_step[rows]) * self.dt / self._handover[rows]
            inside = s < 1.0
            rows, s = rows[inside], s[inside]
            w = handover_weight(s)
            tau[rows] = (1.0 - w) * swing[rows] + w * tau[rows]
        if self.limit is not None:
            tau = np.clip(tau, -self.limit, self.limit)
            limited = self._rate > 0.0
            if step > 0 and limited.any():
                most = self._rate[limited] * self.dt
                last = self._last[limited]
                tau[limited] = last + np.clip(tau[limited] - last, -most, most)
            self._last = tau.copy()
        return tau[:, None]


PendubotFuzzy.batch_class = PendubotFuzzyBatch
