"""The batched core: N copies of one task stepped together by one compiled kernel.

Both the single Gymnasium environment (N = 1) and the natively batched one run through
:class:`TaskSimulator`, so they agree to the last bit. One call of the kernel, per copy,
clips and scales the action, integrates the plant over the control period, and computes the
observation, the reward, the goal test and the divergence test — the per-step work never goes
back to Python per element.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable

import numpy as np
from numba import njit

from envs.integrate import rk4_batch
from envs.tasks import TaskSpec

TWO_PI = 2.0 * math.pi
INV_TWO_PI = 1.0 / TWO_PI


@functools.cache
def step_kernel(derivative: Callable) -> Callable:
    """Compile the whole per-step update for one plant's ``derivative``."""
    integrate = rk4_batch(derivative)

    @njit(inline="always", error_model="numpy")
    def reference(t, ref_offset, ref_amplitude, omega, ref_phase, ref_pos, ref_vel):
        for j in range(ref_offset.shape[0]):
            if ref_amplitude[j] == 0.0:  # a step: spare the trigonometry
                ref_pos[j] = ref_offset[j]
                ref_vel[j] = 0.0
            else:
                arg = omega * t + ref_phase[j]
                ref_pos[j] = ref_offset[j] + ref_amplitude[j] * math.sin(arg)
                ref_vel[j] = ref_amplitude[j] * omega * math.cos(arg)

    @njit(inline="always", error_model="numpy")
    def write_observation(x, i, ref_pos, ref_vel, obs_high, obs):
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
        d = ref_offset.shape[0]
        ref_pos, ref_vel = np.empty(d), np.empty(d)
        for i in rows:
            reference(t[i], ref_offset, ref_amplitude, omega, ref_phase, ref_pos, ref_vel)
            write_observation(x, i, ref_pos, ref_vel, obs_high, obs)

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
        n_env, n = x.shape
        d = n // 2
        m = actions.shape[1]
        for i in range(n_env):
            for k in range(m):
                a = actions[i, k]
                if not (a - a == 0.0):  # NaN or infinite
                    return False
        ref_pos, ref_vel = np.empty(d), np.empty(d)
        dt = h * substeps
        action_cost = np.zeros(n_env)
        for i in range(n_env):
            if active[i]:
                for k in range(m):
                    a = min(1.0, max(-1.0, actions[i, k]))
                    action_cost[i] += w_act[k] * a * a
                    torque[i, k] = a * torque_limit[k]
        integrate(active, t, x, torque, params, h, substeps)
        for i in range(n_env):
            if not active[i]:
                continue
            t[i] += dt
            steps[i] += 1
            cost = action_cost[i]
            inside = True
            bad = False
            reference(t[i], ref_offset, ref_amplitude, omega, ref_phase, ref_pos, ref_vel)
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
            write_observation(x, i, ref_pos, ref_vel, obs_high, obs)
        return True

    return step, observe


class TaskSimulator:
    """``num_envs`` copies of ``task``, their state, and the arrays one step fills.

    All arrays are batch-first: ``state`` is ``(N, 2 n_dof)`` float64, ``obs`` is
    ``(N, 4 n_dof)`` float32, ``torque`` ``(N, n_actuated)`` in the plant's unit. ``params`` is
    ``(N, n_params)``: each copy may carry its own plant parameters (robustness studies).
    """

    def __init__(self, task: TaskSpec, num_envs: int):
        if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
            raise ValueError(f"num_envs = {num_envs!r} must be an integer >= 1")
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
        self._step, self._observe = step_kernel(self.plant.derivative)

    def sample_initial_state(self, rng: np.random.Generator) -> np.ndarray:
        return self.initial_state + rng.uniform(-1.0, 1.0, self.initial_state.shape) * self.initial_spread

    def check_state(self, state: object) -> np.ndarray:
        """A caller-chosen initial state as a float64 vector, or ``ValueError``."""
        try:
            array = np.asarray(state, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"state = {state!r} is not a vector of numbers") from None
        names = self.plant.state_names
        if array.shape != (len(names),):
            raise ValueError(f"state has shape {array.shape}; {self.task.name} needs {len(names)} {names}")
        if not np.all(np.isfinite(array)):
            raise ValueError(f"state = {array.tolist()} must be finite")
        return array

    def set_state(self, index: int | np.ndarray, state: np.ndarray) -> None:
        """Start copy ``index`` (or the copies in an index array, one state row each) at
        ``state``, time 0, and fill their observations."""
        rows = np.atleast_1d(np.asarray(index, dtype=np.int64))
        self.state[rows] = state
        self.time[rows] = 0.0
        self.steps[rows] = 0
        self.goal_since[rows] = np.nan
        self.torque[rows] = 0.0
        self.diverged[rows] = self.truncated[rows] = self.in_goal[rows] = False
        self.success[rows] = False
        self._observe(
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
        ok = self._step(
            self.all_active if active is None else active,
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
        if not ok:
            bad = np.asarray(actions)[~np.isfinite(actions).all(axis=1)]
            raise ValueError(f"actions must be finite; got {bad.tolist()[:4]}")
