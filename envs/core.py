"""The batched core: N copies of one task stepped together by one compiled kernel.

Both the single Gymnasium environment (N = 1) and the natively batched one run through
:class:`TaskSimulator`, so they agree to the last bit. A step has three parts: clip and scale
the action (:func:`apply_actions`), integrate the plant over the control period, and compute
time, reward, goal, divergence and observation from the new state (:func:`finish_step`). On
the analytic engine one compiled call does all three per copy, so the per-step work never goes
back to Python per element; the pymunk engine calls the same two compiled functions around
its own integration, so the two engines differ in the physics only.

The pymunk engine stays a Python loop over the copies: each copy is a pymunk space of its own,
advanced one after the other (:meth:`fuzzygym.envs.pymunk_plants.PymunkBatch.advance`, the
inactive ones skipped), so a batch of N pymunk copies costs about what N single environments
do — only the compiled parts before and after the physics are batched. A batched rollout
(:func:`fuzzygym.controllers.rollout.run_batch`) gives such copies a simulator of their own.

What a task fixes (weights, reference, goal, bounds) reaches the compiled code as one
record, a numpy structured array of :func:`config_dtype` (one element; the kernels read
``config[0].field``); only the batch's state, the buffers a step fills and the per-copy torque
limits are arrays of their own. The record travels in its 1-element array: numba dispatches an
array in ~0.35 us and an ``np.void`` record in ~0.8 us (measured here); the single-environment
step went from ~3.2 to ~1.8 us when its 20 configuration arguments became this one.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable

import numpy as np
from numba import njit

from fuzzygym.envs import checks
from fuzzygym.envs.integrate import rk4_batch
from fuzzygym.envs.plants.kernels import plant_kernel, unbound
from fuzzygym.envs.pymunk_plants import PymunkBatch, get_build
from fuzzygym.envs.tasks import TaskSpec

TWO_PI = 2.0 * math.pi
INV_TWO_PI = 1.0 / TWO_PI


@functools.cache
def config_dtype(n_dof: int, n_actuated: int) -> np.dtype:
    """The record of a task's read-only configuration for ``n_dof`` joints and ``n_actuated``
    actuators: per-actuator, per-joint and per-observation subarrays, scalars float64 or int64.
    ``wrap`` is ``u1`` (numba takes no nested bool field); ``dt`` is ``h * substeps``."""
    d, m = n_dof, n_actuated
    return np.dtype(
        [
            ("w_act", "f8", (m,)),
            ("h", "f8"),  # RK4 step (s)
            ("substeps", "i8"),
            ("dt", "f8"),  # control period as the kernel advances time: h * substeps
            ("horizon_steps", "i8"),
            ("ref_offset", "f8", (d,)),
            ("ref_amplitude", "f8", (d,)),
            ("omega", "f8"),
            ("ref_phase", "f8", (d,)),
            ("w_pos", "f8", (d,)),  # normalised to sum 1
            ("inv_reach", "f8", (d,)),  # 1 / E_j of the reward's slope
            ("goal_pos_tol", "f8", (d,)),
            ("goal_vel_tol", "f8", (d,)),
            ("hold_time", "f8"),
            ("bonus", "f8"),
            ("penalty", "f8"),
            ("region", "f8", (d,)),  # |e_j| beyond it ends the episode (inf: no region)
            ("pos_bound", "f8", (d,)),
            ("vel_bound", "f8", (d,)),
            ("obs_high", "f8", (4 * d,)),
            ("wrap", "u1", (d,)),
        ],
        align=True,
    )


class _ConfigField:
    """A read-through view of one field of a simulator's configuration record (the attribute
    and what the kernels read are one memory). ``convert`` turns what the record holds into the
    attribute's type (``wrap``: the u1 bytes viewed as bool; scalars: a Python number)."""

    def __init__(self, convert: Callable | None = None):
        self.convert = convert

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    def __get__(self, sim: TaskSimulator | None, owner: type | None = None):
        if sim is None:
            return self
        value = sim.config[self.name][0]
        return value if self.convert is None else self.convert(value)


@njit(inline="always", error_model="numpy")
def _reference(c, t, ref_pos, ref_vel):
    """The reference position and velocity at time ``t`` of the task whose record is ``c``."""
    ref_offset, ref_amplitude, ref_phase, omega = c.ref_offset, c.ref_amplitude, c.ref_phase, c.omega
    for j in range(ref_offset.shape[0]):
        if ref_amplitude[j] == 0.0:  # a step: spare the trigonometry
            ref_pos[j] = ref_offset[j]
            ref_vel[j] = 0.0
        else:
            arg = omega * t + ref_phase[j]
            ref_pos[j] = ref_offset[j] + ref_amplitude[j] * math.sin(arg)
            ref_vel[j] = ref_amplitude[j] * omega * math.cos(arg)


@njit(inline="always", error_model="numpy")
def clip_into(v, high):
    """``v`` clipped into ``[-high, high]``, NaN read as 0: only a diverged state leaves an
    observation's box, and the observation stays inside it anyway."""
    if v != v:
        return 0.0
    if v > high:
        return high
    if v < -high:
        return -high
    return v


@njit(inline="always", error_model="numpy")
def _write_observation(c, x, i, ref_pos, ref_vel, obs):
    """Row ``i`` of ``obs`` from row ``i`` of ``x`` (2-D indexing: no per-row views)."""
    d = ref_pos.shape[0]
    obs_high = c.obs_high
    for j in range(4 * d):
        if j < 2 * d:
            v = x[i, j]
        elif j < 3 * d:
            v = ref_pos[j - 2 * d]
        else:
            v = ref_vel[j - 3 * d]
        obs[i, j] = clip_into(v, obs_high[j])


@njit(cache=True, error_model="numpy")
def observe(config, rows, t, x, obs):
    """Fill the observations of copies ``rows`` from their state and time (no step taken)."""
    c = config[0]
    d = c.ref_offset.shape[0]
    ref_pos, ref_vel = np.empty(d), np.empty(d)
    for i in rows:
        _reference(c, t[i], ref_pos, ref_vel)
        _write_observation(c, x, i, ref_pos, ref_vel, obs)


# inline="always": the analytic kernel then compiles one function, as fast as before the split
# (measured: a plain call cost ~0.5 us per single-environment step); the pymunk engine calls
# these two directly from Python.
@njit(inline="always", cache=True, error_model="numpy")
def apply_actions(config, active, actions, torque_limits, torque, action_cost):
    """The part of a step before the physics, for every engine.

    Returns ``False`` (having changed nothing) if any action is NaN or infinite; otherwise clips
    each active copy's actions ``(N, n_actuated)`` to ``[-1, 1]``, writes the torques (plant
    unit: the action times the copy's row of ``torque_limits``) into ``torque`` and the action
    part of the cost into ``action_cost`` ``(N,)``.
    """
    w_act = config[0].w_act
    n_env, m = actions.shape
    for i in range(n_env):
        for k in range(m):
            a = actions[i, k]
            if not (a - a == 0.0):  # NaN or infinite
                return False
    for i in range(n_env):
        if active[i]:
            for k in range(m):
                a = min(1.0, max(-1.0, actions[i, k]))
                action_cost[i] += w_act[k] * a * a
                torque[i, k] = a * torque_limits[i, k]
    return True


@njit(inline="always", cache=True, error_model="numpy")
def finish_step(config, active, t, x, steps, obs, reward, flags, goal_since, action_cost):
    """The part of a step after the physics, for every engine: with the new states ``x``
    ``(N, n_state)`` in place, advance time by the record's ``dt`` (s) and compute reward, goal,
    success, divergence, leaving the region, truncation and the observation of every active
    copy (the reward of :func:`fuzzygym.envs.task_docs.render_task`, "Rewards")."""
    diverged, left, truncated, in_goal, success = flags  # the per-copy flags (N,) bool
    c = config[0]
    dt, horizon_steps, hold_time, bonus, penalty = c.dt, c.horizon_steps, c.hold_time, c.bonus, c.penalty
    wrap, w_pos, inv_reach, pos_bound, vel_bound = c.wrap, c.w_pos, c.inv_reach, c.pos_bound, c.vel_bound
    goal_pos_tol, goal_vel_tol, region = c.goal_pos_tol, c.goal_vel_tol, c.region
    n_env, n = x.shape
    d = n // 2
    ref_pos, ref_vel = np.empty(d), np.empty(d)
    for i in range(n_env):
        if not active[i]:
            continue
        t[i] += dt
        steps[i] += 1
        closeness = 0.0
        inside = True
        bad = False
        out = False
        _reference(c, t[i], ref_pos, ref_vel)
        for j in range(d):
            e = x[i, j] - ref_pos[j]
            if wrap[j]:
                e -= TWO_PI * math.floor((e + math.pi) * INV_TWO_PI)
            de = x[i, d + j] - ref_vel[j]
            narrow = e / goal_pos_tol[j]
            wide = e * inv_reach[j]
            closeness += w_pos[j] * 0.5 * (math.exp(-narrow * narrow) + 1.0 - min(1.0, wide * wide))
            if abs(e) > goal_pos_tol[j] or abs(de) > goal_vel_tol[j]:
                inside = False
            if abs(e) > region[j]:
                out = True
            if not (abs(x[i, j]) <= pos_bound[j] and abs(x[i, d + j]) <= vel_bound[j]):
                bad = True  # also catches NaN, for which every comparison is False
        diverged[i] = bad
        left[i] = out and not bad
        in_goal[i] = inside and not bad
        if in_goal[i]:
            if goal_since[i] != goal_since[i]:
                goal_since[i] = t[i]
        else:
            goal_since[i] = np.nan
        success[i] = in_goal[i] and t[i] - goal_since[i] >= hold_time - 1e-9
        truncated[i] = steps[i] >= horizon_steps and not (bad or out)
        if bad:
            reward[i] = -penalty
        else:
            reward[i] = (closeness - action_cost[i] + (bonus if success[i] else 0.0)) * dt
        _write_observation(c, x, i, ref_pos, ref_vel, obs)


_integrate = unbound("_integrate")  # RK4 for the plant: bound per plant by step_kernel


def _step(
    config, active, t, x, steps, actions, torque_limits, params, obs, reward, flags, goal_since, torque
):  # pragma: no cover - compiled
    """The analytic engine's whole step (:func:`step_kernel`), with ``_integrate`` bound."""
    action_cost = np.zeros(x.shape[0])
    if not apply_actions(config, active, actions, torque_limits, torque, action_cost):
        return False
    _integrate(active, t, x, torque, params, config[0].h, config[0].substeps)
    finish_step(config, active, t, x, steps, obs, reward, flags, goal_since, action_cost)
    return True


@functools.cache
def step_kernel(derivative: Callable) -> Callable:
    """Compile the whole per-step update of the analytic engine for one plant's ``derivative``:
    :func:`apply_actions`, RK4 over the control period, :func:`finish_step`, in one call.

    One module-level template, compiled per plant with its RK4 bound
    (:func:`~fuzzygym.envs.plants.kernels.plant_kernel`): a new process loads it from numba's
    cache instead of compiling it again (about 4 s per plant here)."""
    return plant_kernel(_step, {"_integrate": rk4_batch(derivative)}, error_model="numpy")


class TaskSimulator:
    """``num_envs`` copies of ``task``, their state, and the arrays one step fills.

    All arrays are batch-first: ``state`` is ``(N, 2 n_dof)`` float64, ``obs`` is
    ``(N, 4 n_dof)`` float32, ``torque`` ``(N, n_actuated)`` in the plant's unit. ``params`` is
    ``(N, n_params)``: each copy may carry its own plant parameters (robustness studies; the
    pymunk engine reads a copy's row when the copy is placed by :meth:`set_state`).
    ``torque_limits`` ``(N, n_actuated)``: per copy, the torque of a full action (plant unit),
    the task's ``torque_limit`` unless a batch gives a copy its own (RealAIGym's perturbation
    pulses, added beyond the actuator's limit: a copy on ``configure(task, torque_limit=...)``
    to the last bit).

    ``task.engine`` picks the physics: ``"analytic"`` (the plant's ``derivative`` under RK4, the
    whole step one compiled call) or ``"pymunk"`` (the rigid-body build of
    :mod:`fuzzygym.envs.pymunk_plants`, whose ``state`` rows are read back from the bodies after each
    control period). Both share the compiled code before (:func:`apply_actions`) and after
    (:func:`finish_step`) the physics, so everything but the integration means the same.

    ``config`` is the task's read-only configuration, one record of :func:`config_dtype` in a
    1-element array, which the kernels read; ``h``, ``ref_offset``, ...,
    ``obs_high`` read its fields (the arrays are views of the record; ``wrap`` as bool).
    """

    h = _ConfigField(float)
    ref_offset = _ConfigField()
    ref_amplitude = _ConfigField()
    omega = _ConfigField(float)
    ref_phase = _ConfigField()
    wrap = _ConfigField(lambda field: field.view(np.bool_))
    w_pos = _ConfigField()
    inv_reach = _ConfigField()
    region = _ConfigField()
    w_act = _ConfigField()
    goal_pos_tol = _ConfigField()
    goal_vel_tol = _ConfigField()
    pos_bound = _ConfigField()
    vel_bound = _ConfigField()
    obs_high = _ConfigField()

    def __init__(self, task: TaskSpec, num_envs: int):
        num_envs = checks.integer("num_envs", num_envs, 1)
        self.task = task
        self.plant = task.plant_model
        self.plant_params = task.plant_params()
        self.num_envs = n_env = num_envs
        n, d, m = self.plant.n_state, self.plant.n_dof, self.plant.n_actuated

        self.params = np.tile(self.plant_params.to_array(), (n_env, 1))
        self.state = np.zeros((n_env, n))
        self.time = np.zeros(n_env)
        self.steps = np.zeros(n_env, dtype=np.int64)
        self.obs = np.zeros((n_env, 4 * d), dtype=np.float32)
        self.reward = np.zeros(n_env)
        self.diverged = np.zeros(n_env, dtype=np.bool_)
        self.left_region = np.zeros(n_env, dtype=np.bool_)
        self.truncated = np.zeros(n_env, dtype=np.bool_)
        self.in_goal = np.zeros(n_env, dtype=np.bool_)
        self.success = np.zeros(n_env, dtype=np.bool_)
        # one argument of the compiled step (its arrays, written in place, stay these)
        self.flags = (self.diverged, self.left_region, self.truncated, self.in_goal, self.success)
        self.goal_since = np.full(n_env, np.nan)
        self.torque = np.zeros((n_env, m))
        self.torque_limits = np.tile(np.asarray(task.torque_limit, dtype=np.float64), (n_env, 1))
        self.all_active = np.ones(n_env, dtype=np.bool_)

        self.config = config = np.zeros(1, dtype=config_dtype(d, m))
        h = task.control_period / task.substeps
        config["w_act"] = task.action_weight or (0.0,) * m
        config["h"], config["substeps"], config["dt"] = h, task.substeps, h * task.substeps
        config["horizon_steps"] = task.horizon_steps
        offset, amplitude, omega, phase = task.reference.arrays()
        config["ref_offset"], config["ref_amplitude"], config["omega"] = offset, amplitude, omega
        config["ref_phase"] = phase
        config["wrap"] = task.wrap or (False,) * d
        config["w_pos"] = task.reward_weights()
        config["inv_reach"] = 1.0 / task.reward_reach()
        config["goal_pos_tol"] = task.goal_position_tolerance
        config["goal_vel_tol"] = task.goal_velocity_tolerance
        config["hold_time"] = task.hold_time
        config["bonus"] = task.success_bonus
        config["penalty"] = task.divergence_penalty
        config["region"] = task.per_joint(task.termination_error, np.inf)
        config["pos_bound"] = task.position_bound
        config["vel_bound"] = task.velocity_bound
        config["obs_high"] = np.concatenate([task.position_bound, task.velocity_bound] * 2)
        self.initial_state = np.asarray(task.initial_state, dtype=np.float64)
        self.initial_spread = np.asarray(task.initial_spread or (0.0,) * n, dtype=np.float64)
        self.pymunk: PymunkBatch | None = None
        if task.engine == "pymunk":
            self.pymunk = PymunkBatch(
                get_build(task.plant),
                n_env,
                viscous=task.per_joint(task.viscous_friction, 0.0),
                coulomb=task.per_joint(task.coulomb_friction, 0.0),
                actuated=self.plant.actuated,
                substeps=task.pymunk_substeps,
                control_period=task.control_period,
                params=self.params,
            )
            self._action_cost = np.zeros(n_env)
        else:
            self._step = step_kernel(self.plant.derivative)

    def sample_initial_state(self, rng: np.random.Generator) -> np.ndarray:
        return self.initial_state + rng.uniform(-1.0, 1.0, self.initial_state.shape) * self.initial_spread

    def check_state(self, state: object) -> np.ndarray:
        """A caller-chosen initial state as a float64 vector, or ``ValueError``: it must be real
        numbers, finite, and inside the observation's bounds (``|position| <= position_bound``,
        ``|velocity| <= velocity_bound``), where the observation reports it as it is (beyond
        them the observation would be clipped and the episode diverged at once)."""
        array = checks.real_array(state)
        if array is None:
            raise ValueError(f"state = {state!r} is not a vector of numbers")
        array = array.astype(np.float64)
        names = self.plant.state_names
        if array.shape != (len(names),):
            raise ValueError(f"state has shape {array.shape}; {self.task.name} needs {len(names)} {names}")
        if not np.all(np.isfinite(array)):
            raise ValueError(f"state = {array.tolist()} must be finite")
        outside = np.flatnonzero(~(np.abs(array) <= self.obs_high[: len(names)]))
        if outside.size:
            j = int(outside[0])
            kind = "position_bound" if j < self.plant.n_dof else "velocity_bound"
            raise ValueError(
                f"state = {array.tolist()} has {names[j]} = {float(array[j])!r} outside the {kind}"
                f" |{names[j]}| <= {float(self.obs_high[j])!r} of {self.task.name} (the observation's bound)"
            )
        return array

    def set_state(self, index: int | np.ndarray, state: np.ndarray) -> None:
        """Start copy ``index`` (or the copies in an index array, one state row each) at
        ``state``, time 0, and fill their observations. On the pymunk engine the copies are
        rebuilt from their ``params`` rows and their bodies put exactly at ``state``."""
        rows = np.atleast_1d(np.asarray(index, dtype=np.int64))
        self.state[rows] = state
        self.time[rows] = 0.0
        self.steps[rows] = 0
        self.goal_since[rows] = np.nan
        self.torque[rows] = 0.0
        self.diverged[rows] = self.left_region[rows] = self.truncated[rows] = self.in_goal[rows] = False
        self.success[rows] = False
        if self.pymunk is not None:
            self.pymunk.place(rows, self.state[rows], self.params)
        observe(self.config, rows, self.time, self.state, self.obs)

    def step(self, actions: np.ndarray, active: np.ndarray | None = None) -> None:
        """Advance every active copy one control period under ``actions`` ``(N, n_actuated)``.

        Raises ``ValueError`` (before changing anything) if an action is NaN or infinite.
        """
        active = self.all_active if active is None else active
        if self.pymunk is None:
            ok = self._step(
                self.config,
                active,
                self.time,
                self.state,
                self.steps,
                actions,
                self.torque_limits,
                self.params,
                self.obs,
                self.reward,
                self.flags,
                self.goal_since,
                self.torque,
            )
        else:
            ok = self._pymunk_step(actions, active)
        if not ok:
            bad = np.asarray(actions)[~np.isfinite(actions).all(axis=1)]
            raise ValueError(f"actions must be finite; got {bad.tolist()[:4]}")

    def _pymunk_step(self, actions: np.ndarray, active: np.ndarray) -> bool:
        """The pymunk engine's step: the shared compiled code around pymunk's integration, which
        is a loop over the active copies in Python (one pymunk space per copy), not a kernel."""
        cost = self._action_cost
        cost[:] = 0.0
        if not apply_actions(self.config, active, actions, self.torque_limits, self.torque, cost):
            return False
        batch = self.pymunk
        assert batch is not None  # step() takes this path only on the pymunk engine
        batch.advance(active, self.time, self.torque, self.state)
        finish_step(
            self.config,  # dt: h * substeps, the analytic engine's, to the last bit
            active,
            self.time,
            self.state,
            self.steps,
            self.obs,
            self.reward,
            self.flags,
            self.goal_since,
            cost,
        )
        return True
