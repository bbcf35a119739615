"""The observations an environment can give: ``observation="state"`` (the default) or ``"rl"``.

``"state"`` is the physical state and the reference, what the controllers read (angles
unwrapped, velocities in rad/s; the simulator's own ``obs`` buffer, :mod:`fuzzygym.envs.core`).

``"rl"`` is what a reinforcement-learning library expects, float32 in a finite box (for a
task with finite bounds), in this order for ``d`` joints:

- ``cos q_j, sin q_j`` per joint, interleaved as Acrobot gives them
  (``[cos q1, sin q1, cos q2, sin q2, ...]``);
- the tracking errors ``e_j = q_j - r_j`` (rad): on a joint the task wraps (``TaskSpec.wrap``)
  taken modulo 2 pi into ``[-pi, pi)``, the reward's own error; on any other joint as it is,
  as the reward takes it (so a pendulum that turned over reads 2 pi more);
- the velocities ``dq_j / s_j``;
- the velocity errors ``(dq_j - dr_j) / s_j``;
- on a task whose reference moves (a nonzero amplitude and frequency), the reference's phase
  ``cos(omega t), sin(omega t)``.

The velocity scale ``s_j`` is ``velocity_bound_j / 20`` (10 rad/s on the tasks bounded at
200 rad/s; 10 rad/s where the bound is infinite), so ``|dq_j / s_j| <= 20`` inside the bounds
and a swing-up's ~25 rad/s peak reads ~2.5. The box: 1 for cos, sin and phase; pi for a
wrapped error, ``position_bound_j + |offset_j| + |amplitude_j|`` for another; 20 for a
velocity and ``(velocity_bound_j + |amplitude_j omega|) / s_j`` for a velocity error. Only a
diverged state leaves it; its entries are clipped into the box (NaN reads 0).

It is Markov: the dynamics and the reward are 2 pi-periodic in a wrapped joint's angle, which
``cos, sin`` give; an unwrapped joint's angle is ``e_j + r_j``; the reference ``(r, dr)`` at
time ``t`` is a function of the phase ``omega t`` (constant on a step task), so the observation
fixes everything the next reward and observation depend on. It is computed from the state and
time by :func:`rl_observe` (compiled, one call per step for the whole batch), and ``info["state"]``
stays the physical state.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from fuzzygym.envs.core import INV_TWO_PI, TWO_PI, _reference, clip_into

if TYPE_CHECKING:
    from fuzzygym.envs.core import TaskSimulator
    from fuzzygym.envs.tasks import TaskSpec

OBSERVATIONS = ("state", "rl")
# s_j = velocity_bound_j / VELOCITY_DIVISOR: the bound reads 20 (a swing-up's peak ~2.5).
VELOCITY_DIVISOR = 20.0
# The scale where a task's velocity bound is infinite (the registered tasks' 200 / 20).
UNBOUNDED_VELOCITY_SCALE = 10.0


def check_observation(observation: object) -> str:
    """``observation`` if it is one of :data:`OBSERVATIONS`, else ``ValueError`` naming them."""
    if not isinstance(observation, str) or observation not in OBSERVATIONS:
        raise ValueError(f"observation = {observation!r}; allowed: {list(OBSERVATIONS)}")
    return observation


def has_phase(task: TaskSpec) -> bool:
    """Whether the task's reference moves, so that the rl observation carries its phase."""
    _, amplitude, omega, _ = task.reference.arrays()
    return bool(omega != 0.0 and np.any(amplitude != 0.0))


def velocity_scale(task: TaskSpec) -> np.ndarray:
    """``s_j`` (rad/s) per joint: ``velocity_bound_j / 20``, 10 where the bound is infinite."""
    bound = np.asarray(task.velocity_bound, dtype=np.float64)
    return np.where(np.isfinite(bound), bound / VELOCITY_DIVISOR, UNBOUNDED_VELOCITY_SCALE)


def rl_observation_names(task: TaskSpec) -> tuple[str, ...]:
    joints = task.plant_model.joint_names
    trig = tuple(f"{f}({j})" for j in joints for f in ("cos", "sin"))
    names = trig + tuple(f"e_{j}" for j in joints)
    names += tuple(f"d{j}/s" for j in joints) + tuple(f"de_{j}/s" for j in joints)
    return names + (("cos(omega t)", "sin(omega t)") if has_phase(task) else ())


def rl_observation_high(task: TaskSpec) -> np.ndarray:
    """The rl observation's bound per entry (float64; the space is ``[-high, high]``)."""
    d = task.n_dof
    offset, amplitude, omega, _ = task.reference.arrays()
    wrap = np.asarray(task.wrap or (False,) * d, dtype=bool)
    scale = velocity_scale(task)
    position = np.asarray(task.position_bound, dtype=np.float64)
    velocity = np.asarray(task.velocity_bound, dtype=np.float64)
    error = np.where(wrap, math.pi, position + np.abs(offset) + np.abs(amplitude))
    parts = [np.ones(2 * d), error, velocity / scale, (velocity + np.abs(amplitude * omega)) / scale]
    if has_phase(task):
        parts.append(np.ones(2))
    return np.concatenate(parts)


class RLObservation:
    """The rl observation of a simulator's copies: ``fill()`` writes ``obs`` ``(N, 5 d [+ 2])``
    float32 from ``sim.state`` and ``sim.time`` and returns it; ``high`` bounds it."""

    def __init__(self, sim: TaskSimulator):
        self.sim = sim
        self.high = rl_observation_high(sim.task)
        self.inv_scale = 1.0 / velocity_scale(sim.task)
        self.phase = has_phase(sim.task)
        self.obs = np.zeros((sim.num_envs, self.high.size), dtype=np.float32)

    def fill(self) -> np.ndarray:
        sim = self.sim
        rl_observe(sim.config, self.inv_scale, self.high, self.phase, sim.time, sim.state, self.obs)
        return self.obs


@njit(inline="always", error_model="numpy")
def _put(obs, i, k, v, high):
    obs[i, k] = clip_into(v, high[k])


@njit(error_model="numpy")
def rl_observe(config, inv_scale, high, phase, t, x, obs):
    """Fill ``obs`` ``(N, 5 d [+ 2])`` with the rl observation of every row of ``x`` at ``t``;
    the reference and the wrapped error are computed as :func:`fuzzygym.envs.core.finish_step`
    computes them for the reward."""
    c = config[0]
    wrap = c.wrap
    n_env, n = x.shape
    d = n // 2
    ref_pos, ref_vel = np.empty(d), np.empty(d)
    for i in range(n_env):
        _reference(c, t[i], ref_pos, ref_vel)
        for j in range(d):
            q, dq = x[i, j], x[i, d + j]
            _put(obs, i, 2 * j, math.cos(q), high)
            _put(obs, i, 2 * j + 1, math.sin(q), high)
            e = q - ref_pos[j]
            if wrap[j]:
                e -= TWO_PI * math.floor((e + math.pi) * INV_TWO_PI)
            _put(obs, i, 2 * d + j, e, high)
            _put(obs, i, 3 * d + j, dq * inv_scale[j], high)
            _put(obs, i, 4 * d + j, (dq - ref_vel[j]) * inv_scale[j], high)
        if phase:
            arg = c.omega * t[i]
            _put(obs, i, 5 * d, math.cos(arg), high)
            _put(obs, i, 5 * d + 1, math.sin(arg), high)
