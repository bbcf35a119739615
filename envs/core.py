"""The batched core: N copies of one task stepped together by one compiled kernel.

Both the single Gymnasium environment (N = 1) and the natively batched one run through
:class:`TaskSimulator`, so they agree to the last bit. A step has three parts: clip and scale
the action (:func:`apply_actions`), integrate the plant over the control period, and compute
time, reward, goal, divergence and observation from the new state (:func:`finish_step`). On
the analytic engine one compiled call does all three per copy, so the per-step work never goes
back to Python per element; the pymunk engine calls the same two compiled functions around
its own integration, so the two engines differ in the physics only.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable

import numpy as np
from numba import njit

from fuzzygym.envs import checks
from fuzzygym.envs.integrate import rk4_batch
from fuzzygym.envs.pymunk_plants import PymunkBatch, get_build
from fuzzygym.envs.tasks import TaskSpec

TWO_PI = 2.0 * math.pi
INV_TWO_PI = 1.0 / TWO_PI


@njit(inline="always", error_model="numpy")
def _reference(t, ref_offset, ref_amplitude, omega, ref_phase, ref_pos, ref_vel):
    for j in range(ref_offset.shape[0]):
        if ref_amplitude[j] == 0.0:  # a step: spare the trigonometry
            ref_pos[j] = ref_offset[j]
            ref_vel[j] = 0.0
        else:
            arg = omega * t + ref_phase[j]
            ref_pos[j] = ref_offset[j] + ref_amplitude[j] * math.sin(arg)
            ref_vel[j] = ref_amplitude[j] * omega * math.cos(arg)


@njit(inline="always", error_model="numpy")
def _write_observation(x, i, ref_pos, ref_vel, obs_high, obs):
    """Row ``i`` of ``obs`` from row ``i`` of ``x`` (2-D indexing: no per-row views)."""
    d = ref_pos.shape[0]
    for j in range(4 * d):
        if j < 2 * d:
            v = x[i, j]
        elif j < 3 * d:
            v = ref_pos[j - 2 * d]
        else:
            v = ref_vel[j - 3 * d]
        # Only a diverged state can leave the box; keep the observation inside it anyway.
        if v != v:
            v = 0.0
        elif v > obs_high[j]:
            v = obs_high[j]
        elif v < -obs_high[j]:
            v = -obs_high[j]
        obs[i, j] = v


@njit(error_model="numpy")
def observe(rows, t, x, ref_offset, ref_amplitude, omega, ref_phase, obs_high, obs):
    """Fill the observations of copies ``rows`` from their state and time (no step taken)."""
    d = ref_offset.shape[0]
    ref_pos, ref_vel = np.empty(d), np.empty(d)
    for i in rows:
        _reference(t[i], ref_offset, ref_amplitude, omega, ref_phase, ref_pos, ref_vel)
        _write_observation(x, i, ref_pos, ref_vel, obs_high, obs)


# inline="always": the analytic kernel then compiles one function, as fast as before the split
# (measured: a plain call cost ~0.5 us per single-environment step); the pymunk engine calls
# these two directly from Python.
@njit(inline="always", error_model="numpy")
def apply_actions(active, actions, torque_limit, w_act, torque, action_cost):
    """The part of a step before the physics, for every engine.

    Returns ``False`` (having changed nothing) if any action is NaN or infinite; otherwise clips
    each active copy's actions ``(N, n_actuated)`` to ``[-1, 1]``, writes the torques (plant
    unit) into ``torque`` and the action part of the cost into ``action_cost`` ``(N,)``.
    """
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
                torque[i, k] = a * torque_limit[k]
    return True


@njit(inline="always", error_model="numpy")
def finish_step(
    active,
    t,
    x,
    steps,
    dt,
    horizon_steps,
    ref_offset,
    ref_amplitude,
    omega,
    ref_phase,
    wrap,
    w_pos,
    w_vel,
    goal_pos_tol,
    goal_vel_tol,
    hold_time,
    bonus,
    penalty,
    pos_bound,
    vel_bound,
    obs_high,
    obs,
    reward,
    diverged,
    truncated,
    in_goal,
    goal_since,
    success,
    action_cost,
):
    """The part of a step after the physics, for every engine: with the new states ``x``
    ``(N, n_state)`` in place, advance time by ``dt`` (s) and compute reward, goal, success,
    divergence, truncation and the observation of every active copy."""
    n_env, n = x.shape
    d = n // 2
    ref_pos, ref_vel = np.empty(d), np.empty(d)
    for i in range(n_env):
        if not active[i]:
            continue
        t[i] += dt
        steps[i] += 1
        cost = action_cost[i]
        inside = True
        bad = False
        _reference(t[i], ref_offset, ref_amplitude, omega, ref_phase, ref_pos, ref_vel)
        for j in range(d):
            e = x[i, j] - ref_pos[j]
            if wrap[j]:
                e -= TWO_PI * math.floor((e + math.pi) * INV_TWO_PI)
            de = x[i, d + j] - ref_vel[j]
            cost += w_pos[j] * e * e + w_vel[j] * de * de
            if abs(e) > goal_pos_tol[j] or abs(de) > goal_vel_tol[j]:
                inside = False
            if not (abs(x[i, j]) <= pos_bound[j] and abs(x[i, d + j]) <= vel_bound[j]):
                bad = True  # also catches NaN, for which every comparison is False
        diverged[i] = bad
        in_goal[i] = inside and not bad
        if in_goal[i]:
            if goal_since[i] != goal_since[i]:
                goal_since[i] = t[i]
        else:
            goal_since[i] = np.nan
        success[i] = in_goal[i] and t[i] - goal_since[i] >= hold_time - 1e-9
        truncated[i] = steps[i] >= horizon_steps and not bad
        if bad:
            reward[i] = -penalty
        else:
            reward[i] = -cost * dt + (bonus * dt if in_goal[i] else 0.0)
        _write_observation(x, i, ref_pos, ref_vel, obs_high, obs)


@functools.cache
def step_kernel(derivative: Callable) -> Callable:
    """Compile the whole per-step update of the analytic engine for one plant's ``derivative``:
    :func:`apply_actions`, RK4 over the control period, :func:`finish_step`, in one call."""
    integrate = rk4_batch(derivative)

    @njit(error_model="numpy")
    def step(
        active,
        t,
        x,
        steps,
        actions,
        params,
        torque_limit,
        h,
        substeps,
        horizon_steps,
        ref_offset,
        ref_amplitude,
        omega,
        ref_phase,
        wrap,
        w_pos,
        w_vel,
        w_act,
        goal_pos_tol,
        goal_vel_tol,
        hold_time,
        bonus,
        penalty,
        pos_bound,
        vel_bound,
        obs_high,
        obs,
        reward,
        diverged,
        truncated,
        in_goal,
        goal_since,
        success,
        torque,
    ):
        action_cost = np.zeros(x.shape[0])
        if not apply_actions(active, actions, torque_limit, w_act, torque, action_cost):
            return False
        integrate(active, t, x, torque, params, h, substeps)
        finish_step(
            active,
            t,
            x,
            steps,
            h * substeps,
            horizon_steps,
            ref_offset,
            ref_amplitude,
            omega,
            ref_phase,
            wrap,
            w_pos,
            w_vel,
            goal_pos_tol,
            goal_vel_tol,
            hold_time,
            bonus,
            penalty,
            pos_bound,
            vel_bound,
            obs_high,
            obs,
            reward,
            diverged,
            truncated,
            in_goal,
            goal_since,
            success,
            action_cost,
        )
        return True

    return step


class TaskSimulator:
    """``num_envs`` copies of ``task``, their state, and the arrays one step fills.

    All arrays are batch-first: ``state`` is ``(N, 2 n_dof)`` float64, ``obs`` is
    ``(N, 4 n_dof)`` float32, ``torque`` ``(N, n_actuated)`` in the plant's unit. ``params`` is
    ``(N, n_params)``: each copy may carry its own plant parameters (robustness studies; the
    pymunk engine reads a copy's row when the copy is placed by :meth:`set_state`).

    ``task.engine`` picks the physics: ``"analytic"`` (the plant's ``derivative`` under RK4, the
    whole step one compiled call) or ``"pymunk"`` (the rigid-body build of
    :mod:`fuzzygym.envs.pymunk_plants`, whose ``state`` rows are read back from the bodies after each
    control period). Both share the compiled code before (:func:`apply_actions`) and after
    (:func:`finish_step`) the physics, so everything but the integration means the same.
    """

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
        self.truncated = np.zeros(n_env, dtype=np.bool_)
        self.in_goal = np.zeros(n_env, dtype=np.bool_)
        self.success = np.zeros(n_env, dtype=np.bool_)
        self.goal_since = np.full(n_env, np.nan)
        self.torque = np.zeros((n_env, m))
        self.all_active = np.ones(n_env, dtype=np.bool_)

        self.torque_limit = np.asarray(task.torque_limit, dtype=np.float64)
        self.h = task.control_period / task.substeps
        self.ref_offset, self.ref_amplitude, self.omega, self.ref_phase = task.reference.arrays()
        self.wrap = np.asarray(task.wrap or (False,) * d, dtype=np.bool_)
        self.w_pos = task.per_joint(task.position_weight, 1.0)
        self.w_vel = task.per_joint(task.velocity_weight, 0.0)
        self.w_act = np.asarray(task.action_weight or (0.0,) * m, dtype=np.float64)
        self.goal_pos_tol = np.asarray(task.goal_position_tolerance, dtype=np.float64)
        self.goal_vel_tol = np.asarray(task.goal_velocity_tolerance, dtype=np.float64)
        self.pos_bound = np.asarray(task.position_bound, dtype=np.float64)
        self.vel_bound = np.asarray(task.velocity_bound, dtype=np.float64)
        self.obs_high = np.concatenate([self.pos_bound, self.vel_bound] * 2)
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
        self.diverged[rows] = self.truncated[rows] = self.in_goal[rows] = False
        self.success[rows] = False
        if self.pymunk is not None:
            self.pymunk.place(rows, self.state[rows], self.params)
        observe(
            rows,
            self.time,
            self.state,
            self.ref_offset,
            self.ref_amplitude,
            self.omega,
            self.ref_phase,
            self.obs_high,
            self.obs,
        )

    def step(self, actions: np.ndarray, active: np.ndarray | None = None) -> None:
        """Advance every active copy one control period under ``actions`` ``(N, n_actuated)``.

        Raises ``ValueError`` (before changing anything) if an action is NaN or infinite.
        """
        active = self.all_active if active is None else active
        if self.pymunk is None:
            ok = self._step(
                active,
                self.time,
                self.state,
                self.steps,
                actions,
                self.params,
                self.torque_limit,
                self.h,
                self.task.substeps,
                self.task.horizon_steps,
                self.ref_offset,
                self.ref_amplitude,
                self.omega,
                self.ref_phase,
                self.wrap,
                self.w_pos,
                self.w_vel,
                self.w_act,
                self.goal_pos_tol,
                self.goal_vel_tol,
                self.task.hold_time,
                self.task.success_bonus,
                self.task.divergence_penalty,
                self.pos_bound,
                self.vel_bound,
                self.obs_high,
                self.obs,
                self.reward,
                self.diverged,
                self.truncated,
                self.in_goal,
                self.goal_since,
                self.success,
                self.torque,
            )
        else:
            ok = self._pymunk_step(actions, active)
        if not ok:
            bad = np.asarray(actions)[~np.isfinite(actions).all(axis=1)]
            raise ValueError(f"actions must be finite; got {bad.tolist()[:4]}")

    def _pymunk_step(self, actions: np.ndarray, active: np.ndarray) -> bool:
        """The pymunk engine's step: the shared compiled code around pymunk's integration."""
        cost = self._action_cost
        cost[:] = 0.0
        if not apply_actions(active, actions, self.torque_limit, self.w_act, self.torque, cost):
            return False
        self.pymunk.advance(active, self.time, self.torque, self.state)
        finish_step(
            active,
            self.time,
            self.state,
            self.steps,
            self.h * self.task.substeps,  # the analytic engine's dt, to the last bit
            self.task.horizon_steps,
            self.ref_offset,
            self.ref_amplitude,
            self.omega,
            self.ref_phase,
            self.wrap,
            self.w_pos,
            self.w_vel,
            self.goal_pos_tol,
            self.goal_vel_tol,
            self.task.hold_time,
            self.task.success_bonus,
            self.task.divergence_penalty,
            self.pos_bound,
            self.vel_bound,
            self.obs_high,
            self.obs,
            self.reward,
            self.diverged,
            self.truncated,
            self.in_goal,
            self.goal_since,
            self.success,
            cost,
        )
        return True
