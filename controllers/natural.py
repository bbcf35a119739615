"""Classical "natural control" PD and PID (seed 000 §4.1, §4.2, ch. 5 and appendix 8.1).

The gains are matrices proportional to the plant's mass matrix, ``G = g M``, ``H = h M``,
``I = i M`` (Silverberg and Morton's natural control, ref. [17] of seed 000), so that on the
linear model ``M th'' = T`` every joint gets the same closed-loop poles:

- ``pid``: ``g = 3 alpha^2 + beta^2``, ``h = 3 alpha``, ``i = alpha (alpha^2 + beta^2)``, poles at
  ``-alpha`` and ``-alpha ± j beta``;
- ``pd``: ``g = alpha^2 + beta^2``, ``h = 2 alpha``, poles at ``-alpha ± j beta``.

With ``e = th - th_d`` (the seeds' sign), ``de = th' - th_d'`` and ``z = integral(e) dt``::

    T = -M(th) (g e + h de) - diag(i_j) M(th) z + s K e

``M`` is evaluated at the measured state, as the listing does (it puts ``th_d`` back into the trig
terms of its error state). ``K`` is the plant's linearised stiffness at the reference,
``K = -M d(th'')/d(th)`` at ``(th_d, 0)`` with the torque that holds it there (computed with
:func:`fuzzygym.envs.linearize`); ``s`` is the parameter ``linear_stiffness``:

- on the pendulums ``s = 1`` by default: seed 000 §4.2 linearises ``th'' + (g/L) sin th = tau``
  about the operating point and solves for ``g, h, i`` there, so the stiffness
  ``(g/L) cos th_d`` is folded into the gains and the linearised closed loop has exactly the
  design poles. Gravity's *bias* ``(g/L) sin th_d`` is not compensated: the PD leaves a
  steady-state error (about 0.47 rad on ``vpend-step`` with the defaults), the PID's integral
  removes it.
- on the DR-106 ``s = 0``: appendix 8.1 "simply drops the nonlinear terms" (``M th'' = T``), and
  ``G = g M`` exactly as listed.

The DR-106 PID has ``i_1 = 0`` (link 1, turning about the vertical, feels no gravity), as in the
listing; links 2 and 3 have ``i``. The listing's ``alpha = 2.46051702 = 2 + ln(10)/5`` and
``beta = 3.14``; the thesis prints no gains for the pendulums (Figs. 4.5, 4.16), so the same
``alpha, beta`` are the defaults there too.

Differences from the listing, by design: the torque is sampled and held over the control period
(the listing evaluates the PID inside every RK4 stage), the integral is the trapezoidal sum of
the sampled errors, and the output is saturated at ``Tmax`` (the listing does not saturate; the
environment clips at the task's torque limit anyway, which is the default ``Tmax`` except on
``hpend-step``, where Fig. 4.5 limits both PD and FPD to 15 in-oz).

Measured with the defaults (``tests/test_natural_adaptive.py``):

- the linearised ``vpend-step`` PID poles equal ``-alpha, -alpha ± j beta`` to better than
  1e-6 (with ``linear_stiffness = 0`` they move to about -1.64 and -2.87 ± 3.96j);
- ``pd`` on ``vpend-step`` settles 0.4685 rad short of 1 rad (the root of
  ``(J (alpha^2 + beta^2) - K) e + J (g/L) sin(1 + e) = 0``); ``pid`` reaches it (peak 1.14 rad);
- ``pd`` on ``hpend-step`` overshoots 9.3 % (the FPD of Fig. 4.5: none);
- ``pid`` on ``dr106-step`` ends the 10 s step with errors below 1e-4 rad on every joint, after
  peaks of 1.61 rad (link 2) and -2.08 rad (link 3) under the task's torque limits (1.35 and
  -1.62 rad unsaturated, the scale of seed 000 Figs. 5.5-5.6); ``pd`` there is left short by
  gravity, ``(0.000, -0.198, -0.111)`` rad.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import ClassVar, cast

import numpy as np

from fuzzygym.controllers.base import Controller, Parameter
from fuzzygym.controllers.batch import BatchController
from fuzzygym.controllers.registry import register
from fuzzygym.envs.linearize import linearize
from fuzzygym.envs.tasks import TaskSpec

PAPER_ALPHA = 2.46051702  # appendix 8.1 (DR-106 PID): "the exponential decay rate"
PAPER_BETA = 3.14  # appendix 8.1: "the operating frequency"

# Output saturation per task: Fig. 4.5's 15 in-oz for the horizontal pendulum, the task's
# torque limit elsewhere (the listings do not saturate).
PAPER_TMAX = {"hpend-step": (15.0,)}

# The DR-106 listing leaves link 1 without integral action (I1 = 0.0).
NO_INTEGRAL_JOINTS = {"dr106-step": (0,)}


def joint_names(task: TaskSpec, base: str) -> list[str]:
    """``base`` on a one-joint task, ``base_1, base_2, ...`` on a multi-joint one."""
    if task.n_dof == 1:
        return [base]
    return [f"{base}_{j + 1}" for j in range(task.n_dof)]


def mass_matrix_function(task: TaskSpec, overrides=None) -> Callable[[np.ndarray], np.ndarray]:
    """``state -> M`` for the task's plant with the task's parameters.

    Raises ``ValueError`` if the plant has no mass matrix or is not fully actuated (natural
    control needs a torque on every joint).
    """
    plant = task.plant_model
    if plant.mass_matrix is None:
        raise ValueError(f"plant {plant.name!r} provides no mass_matrix; natural control needs one")
    if plant.n_actuated != plant.n_dof:
        raise ValueError(f"plant {plant.name!r} is under-actuated; natural control needs every joint")
    params = task.plant_params(overrides)
    function = plant.mass_matrix
    return lambda state: function(state, params)


# Plants whose ``mass_matrix``, given a batch of states, returns to the bit the matrices it
# returns for the states one at a time (``tests/test_batch_fuzzy.py`` checks it).
BATCH_EXACT_MASS = ("horizontal-pendulum", "vertical-pendulum", "dr106")


def batch_mass_matrix_function(task: TaskSpec) -> Callable[[np.ndarray], np.ndarray]:
    """``states (N, 2 n_dof) -> M (N, n_dof, n_dof)``: matrix ``i`` is, to the bit, what
    :func:`mass_matrix_function` gives for ``states[i]`` alone.

    The plants' ``mass_matrix`` takes a batch, but its arithmetic on arrays need not be its
    arithmetic on one state (an array's ``c**2`` is ``c * c``, a numpy scalar's is ``pow(c, 2)``:
    a last bit apart about once in a thousand; the DR-106 evaluates every state, one or a batch,
    in one compiled loop for that reason). So only the plants of :data:`BATCH_EXACT_MASS` are
    evaluated on the whole batch; any other state by state.
    """
    single = mass_matrix_function(task)
    plant, params = task.plant_model, task.plant_params()
    function = plant.mass_matrix
    assert function is not None  # mass_matrix_function refused the plant otherwise
    if plant.name in BATCH_EXACT_MASS:
        return lambda states: function(np.asarray(states, dtype=np.float64), params)
    return lambda states: np.stack([single(state) for state in np.asarray(states, dtype=np.float64)])


def linear_stiffness(task: TaskSpec, t: float = 0.0) -> np.ndarray:
    """``K = -M d(th'')/d(th)`` at the reference ``(th_d(t), 0)``, held there by its bias torque.

    ``M th'' + K (th - th_d) = tau - tau_bias`` is the linearised plant; ``K = 0`` on the
    horizontal pendulum, ``J (g/L) cos th_d`` on the vertical one.
    """
    plant = task.plant_model
    params = task.plant_params()
    n = plant.n_dof
    reference, _ = task.reference.at(t)
    x0 = np.concatenate([reference, np.zeros(n)])
    mass_matrix = plant.mass_matrix
    if mass_matrix is None:
        raise ValueError(f"plant {plant.name!r} provides no mass_matrix; natural control needs one")
    mass = mass_matrix(x0, params)
    free = plant.dxdt(x0, np.zeros(plant.n_actuated), params)[n:]
    bias = -mass @ free  # the torque that holds th_d at rest
    a, _ = linearize(plant, params, x0, bias)
    return -mass @ a[n:, :n]


class NaturalControl(Controller):
    """Shared machinery of the natural-control PD and PID (see the module docstring)."""

    integral_action: bool = False
    batch_class: ClassVar[type[BatchController]]  # NaturalControlBatch, set below

    @classmethod
    def coefficients(cls, alpha: float, beta: float) -> tuple[float, float, float]:
        """``(g, h, i)`` that place the linear closed-loop poles."""
        if cls.integral_action:
            return 3 * alpha**2 + beta**2, 3 * alpha, alpha * (alpha**2 + beta**2)
        return alpha**2 + beta**2, 2 * alpha, 0.0

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        unit = task.plant_model.torque_unit
        stiffness_default = 0.0 if task.plant == "dr106" else 1.0
        params = [
            Parameter("alpha", PAPER_ALPHA, 0.05, 20.0, "decay rate of the design poles (1/s)", log=True),
            Parameter("beta", PAPER_BETA, 0.05, 30.0, "frequency of the design poles (rad/s)", log=True),
            Parameter(
                "linear_stiffness",
                stiffness_default,
                0.0,
                1.0,
                "fraction of the linearised gravity stiffness at the reference folded into G",
            ),
        ]
        tmax = PAPER_TMAX.get(task.name, task.torque_limit)
        for name, value, limit in zip(joint_names(task, "Tmax"), tmax, task.torque_limit):
            params.append(Parameter(name, value, limit / 100, limit, f"output saturation ({unit})", log=True))
        return tuple(params)

    def __init__(self, task, params=None):
        super().__init__(task, params)
        self.mass = mass_matrix_function(self.task)
        g, h, i = self.coefficients(self.params["alpha"], self.params["beta"])
        self.g, self.h = g, h
        self.i = np.full(self.n_dof, i)
        for joint in NO_INTEGRAL_JOINTS.get(self.task.name, ()):
            self.i[joint] = 0.0
        self.stiffness = self.params["linear_stiffness"] * linear_stiffness(self.task)
        self.tmax = np.array([self.params[name] for name in joint_names(self.task, "Tmax")])
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.integral = np.zeros(self.n_dof)
        self.last_error: np.ndarray | None = None

    def gains(self, state: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(G, H, I)`` at ``state``: ``T = -G e - H de - I z`` (``G`` net of the stiffness)."""
        mass = self.mass(np.asarray(state, dtype=np.float64))
        return self.g * mass - self.stiffness, self.h * mass, self.i[:, None] * mass

    def act(self, observation: np.ndarray) -> np.ndarray:
        position, velocity, reference, reference_velocity = self.split(observation)
        error = position - reference
        if self.integral_action and self.last_error is not None:
            self.integral += 0.5 * (self.last_error + error) * self.dt
        self.last_error = error
        G, H, I = self.gains(np.concatenate([position, velocity]))
        torque = -(G @ error) - H @ (velocity - reference_velocity) - I @ self.integral
        return np.clip(torque, -self.tmax, self.tmax)


@register
class NaturalPD(NaturalControl):
    """Natural-control PD: ``G = (alpha^2 + beta^2) M``, ``H = 2 alpha M`` (poles ``-alpha ± j beta``)."""

    name = "pd"
    supported_tasks = ("hpend-step", "vpend-step", "vpend-gerber", "dr106-step")
    integral_action = False


@register
class NaturalPID(NaturalControl):
    """Natural-control PID: ``G = (3 alpha^2 + beta^2) M``, ``H = 3 alpha M``,
    ``I = alpha (alpha^2 + beta^2) M`` (poles ``-alpha``, ``-alpha ± j beta``); DR-106 link 1
    has no integral, as listed."""

    name = "pid"
    supported_tasks = ("vpend-step", "vpend-gerber", "dr106-step")
    integral_action = True


class NaturalControlBatch(BatchController):
    """N copies of a natural-control PD or PID at once, each with its own ``alpha``, ``beta``,
    ``linear_stiffness`` and ``Tmax``: the mass matrices of all copies in one call
    (:func:`batch_mass_matrix_function`) and the gain products by stacked matmuls (per copy
    numpy's same matrix-vector product as the single's ``G @ error``, to the bit; an ``einsum``
    sums in another order and is not)."""

    per_copy: ClassVar[tuple[str, ...]] = (
        "g",
        "h",
        "i",
        "stiffness",
        "tmax",
        "integral",
        "last_error",
        "started",
    )

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        first = cast(NaturalControl, self.singles[0])
        self.integral_action = first.integral_action
        self.mass = batch_mass_matrix_function(self.task)  # the task's model: one for every copy
        self.dt = first.dt
        self.g = self.stacked("g")[:, None, None]  # (N, 1, 1)
        self.h = self.stacked("h")[:, None, None]
        self.i = self.stacked("i")[:, :, None]  # (N, n_dof, 1)
        self.stiffness = self.stacked("stiffness")  # (N, n_dof, n_dof)
        self.tmax = self.stacked("tmax")  # (N, n_dof)
        self.reset()

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        self.integral = np.zeros((self.n, self.n_dof))
        self.last_error = np.zeros((self.n, self.n_dof))
        self.started = np.zeros(self.n, dtype=np.bool_)  # has a last error (not the first sample)

    def act(self, observations: np.ndarray) -> np.ndarray:
        obs = np.asarray(observations, dtype=np.float64)
        position, velocity, reference, reference_velocity = self.split(obs)
        error = position - reference
        if self.integral_action:
            step = 0.5 * (self.last_error + error) * self.dt
            if self.started.all():  # past every copy's first sample (the rollout's case)
                self.integral = self.integral + step
            elif self.started.any():
                self.integral = np.where(self.started[:, None], self.integral + step, self.integral)
        self.last_error = error
        if not self.started.all():
            self.started = np.ones(self.n, dtype=np.bool_)
        mass = self.mass(obs[:, : 2 * self.n_dof])  # (N, n_dof, n_dof) at the positions and velocities
        G, H, I = self.g * mass - self.stiffness, self.h * mass, self.i * mass
        torque = (
            -np.matmul(G, error[:, :, None])
            - np.matmul(H, (velocity - reference_velocity)[:, :, None])
            - np.matmul(I, self.integral[:, :, None])
        )[:, :, 0]
        return np.clip(torque, -self.tmax, self.tmax)


NaturalPD.batch_class = NaturalControlBatch
NaturalPID.batch_class = NaturalControlBatch
