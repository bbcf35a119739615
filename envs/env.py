"""The Gymnasium environment of every task (one generic class; the task supplies the physics).

``import fuzzygym.envs`` registers one id per task in the ``fuzzygym`` namespace, e.g.
``gymnasium.make("fuzzygym/PendubotSwingup-v1")``; ``env.unwrapped.__doc__`` (and docs/TASKS.md,
:mod:`fuzzygym.envs.task_docs`) documents each one in the sections of Gymnasium's environment pages.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from fuzzygym.envs import checks
from fuzzygym.envs.core import TaskSimulator
from fuzzygym.envs.observation import RLObservation, check_observation
from fuzzygym.envs.render import render_links
from fuzzygym.envs.task_docs import render_task
from fuzzygym.envs.tasks import TaskSpec, configure, get_task

# The action dtypes of the fast path of ``step`` (other real dtypes are accepted after a check).
_FLOATS = (np.dtype(np.float32), np.dtype(np.float64))


def _spaces(sim: TaskSimulator, rl: RLObservation | None = None) -> tuple[spaces.Box, spaces.Box]:
    """The observation space (the state's, or ``rl``'s) and the action space of ``sim``."""
    high = (sim.obs_high if rl is None else rl.high).astype(np.float32)
    observation_space = spaces.Box(-high, high, dtype=np.float32)
    action_space = spaces.Box(-1.0, 1.0, (sim.plant.n_actuated,), dtype=np.float32)
    return observation_space, action_space


def _check_render_mode(render_mode: str | None, allowed: list[str]) -> str | None:
    if render_mode is not None and render_mode not in allowed:
        raise ValueError(f"render_mode = {render_mode!r}; allowed: {allowed} or None")
    if render_mode == "human":
        try:
            import pygame  # noqa: F401  (an optional extra: checked here, used in _HumanWindow)
        except ImportError:
            raise gym.error.DependencyNotInstalled(
                'render_mode="human" draws through pygame: pip install "fuzzygym[human]"'
            ) from None
    return render_mode


# A human window shows at most this many frames per second of simulated time; the rest of the
# control periods are stepped without drawing, so that the window keeps real time.
HUMAN_FPS = 50


class _HumanWindow:
    """A pygame window that shows an environment's frames in real time: of the frames it is
    given (one a control period, the first at a reset) one every ``1 / HUMAN_FPS`` s of
    simulated time, paced by pygame's clock."""

    def __init__(self, dt: float):
        import pygame

        pygame.init()
        self.pygame = pygame
        self.every = max(1, round(1.0 / (HUMAN_FPS * dt)))
        self.fps = 1.0 / (self.every * dt)
        self.screen = None
        self.clock = pygame.time.Clock()
        self.given = 0  # frames given since the last reset

    def show(self, frame: np.ndarray, reset: bool = False) -> None:
        self.given = 0 if reset else self.given + 1
        if self.given % self.every:
            return
        pygame = self.pygame
        if self.screen is None:
            self.screen = pygame.display.set_mode(frame.shape[1::-1])
        pygame.event.pump()
        self.screen.blit(pygame.surfarray.make_surface(frame.swapaxes(0, 1)), (0, 0))
        pygame.display.flip()
        self.clock.tick(self.fps)

    def close(self) -> None:
        self.pygame.display.quit()
        self.pygame.quit()


class FuzzyGymEnv(gym.Env[np.ndarray, np.ndarray]):
    """One task of the benchmark as a Gymnasium environment.

    Args:
        task: task name or :class:`~envs.tasks.TaskSpec` (set by the registered id).
        render_mode: ``None``, ``"rgb_array"`` or ``"human"`` (a pygame window at real time, the
            optional extra ``fuzzygym[human]``). ``metadata["render_fps"]`` is ``1 / control
            period``: a recording of every step (Gymnasium's ``RecordVideo``) lasts as long as
            the simulated episode.
        observation: ``"state"`` (default): the physical state and the reference, what the
            controllers read; ``"rl"``: what a reinforcement-learning library expects, ``cos``
            and ``sin`` of the angles, the tracking errors (wrapped as the reward wraps them),
            scaled velocities and velocity errors and, if the reference moves, its phase
            (:mod:`fuzzygym.envs.observation`; Markov, in a finite box). Anything else is a
            ``ValueError`` naming the two.
        **overrides: ``params`` (plant parameters), ``horizon``, ``control_period``,
            ``substeps``, ``torque_limit``, ``initial_state``, ``initial_spread``; the physics
            engine ``plant="analytic"`` (default) or ``plant="pymunk"`` (rigid bodies,
            :mod:`fuzzygym.envs.pymunk_plants`) and, on pymunk only, ``viscous_friction``,
            ``coulomb_friction`` (per joint, scalar or tuple) and ``engine_substeps``.

    ``step`` takes exactly ``action_space.shape`` real numbers (an array or a list; never
    broadcast) and refuses with ``ValueError``, naming what it got, anything else: another shape,
    booleans, complex numbers, strings, ``None``, and NaN or infinite actions (before the state
    changes). ``reset`` takes a ``seed`` that is ``None`` or an integer >= 0 (Python or numpy) and
    ``options={"state": ...}``, refused outside the observation's bounds. The environment
    pickles, on the pymunk engine too (an unpickled copy steps to the last bit as the original).

    ``step`` returns the observation (float32: the state and reference, or the rl observation),
    the reward, whether the simulation diverged or left the task's region (``terminated``),
    whether the horizon was reached (``truncated``) and ``info`` with the physical ``state``
    (float64, in both observation modes), the applied ``torque`` (plant units), the ``time`` (s),
    ``diverged``, ``left_region`` and ``in_goal``; at the end of an episode also ``is_success``.
    """

    # Gymnasium declares metadata an instance attribute of Env: a ClassVar here would contradict it
    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 30}  # noqa: RUF012

    def __init__(
        self,
        task: TaskSpec | str,
        render_mode: str | None = None,
        observation: str = "state",
        **overrides: Any,
    ):
        self.observation = check_observation(observation)
        self.task = configure(task, **overrides)
        if {"horizon", "control_period"} & set(overrides):
            registered = get_task(self.task.name).horizon_steps
            if self.task.horizon_steps != registered:
                gym.logger.warn(
                    f"{self.task.env_id} runs {self.task.horizon_steps} steps with these overrides: made"
                    f" by gymnasium.make without max_episode_steps={self.task.horizon_steps}, the id's"
                    f" TimeLimit truncates it at {registered}"
                )
        self.__doc__ = render_task(self.task)  # env.unwrapped.__doc__ documents this very task
        self.render_mode = _check_render_mode(render_mode, self.metadata["render_modes"])
        self.sim = TaskSimulator(self.task, 1)
        self._rl = RLObservation(self.sim) if observation == "rl" else None
        self.observation_space, self.action_space = _spaces(self.sim, self._rl)
        # one frame per control period: a recording at this rate plays in real time
        self.metadata = {**self.metadata, "render_fps": 1.0 / self.task.control_period}
        self._window = _HumanWindow(self.task.control_period) if self.render_mode == "human" else None
        self._action = np.zeros((1, self.sim.plant.n_actuated))
        self._action_row = self._action[0]  # a view: row[...] = a is the quickest copy in
        self._action_shape = (self.sim.plant.n_actuated,)

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._action_row = self._action[0]  # pickle stores the view as an array of its own

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=checks.seed(seed))
        options = options or {}
        unknown = sorted(set(options) - {"state"})
        if unknown:
            raise ValueError(f"unknown reset option(s) {unknown}; allowed: ['state']")
        if "state" in options:
            state = self.sim.check_state(options["state"])
        else:
            state = self.sim.sample_initial_state(self.np_random)
        self.sim.set_state(0, state)
        if self._window is not None:
            self._window.show(render_copy(self.sim, 0), reset=True)
        return self._observation(), self._info()

    def step(self, action: np.ndarray):
        # The fast path (what a policy or action_space.sample() gives): a float ndarray of the
        # action space's shape; anything else is checked, and refused unless it is one exactly.
        if not (
            type(action) is np.ndarray and action.shape == self._action_shape and action.dtype in _FLOATS
        ):
            action = checks.action(action, self._action_shape)
        self._action_row[...] = action
        sim = self.sim
        sim.step(self._action)
        info = self._info()
        terminated = info["diverged"] or info["left_region"]  # already read from sim
        truncated = bool(sim.truncated[0])
        if terminated or truncated:
            info["is_success"] = bool(sim.success[0])
        if self._window is not None:
            self._window.show(render_copy(self.sim, 0))
        return self._observation(), float(sim.reward[0]), terminated, truncated, info

    def _observation(self) -> np.ndarray:
        if self._rl is None:
            return self.sim.obs[0].copy()
        return self._rl.fill()[0].copy()

    def _info(self) -> dict[str, Any]:
        sim = self.sim
        return {
            "state": sim.state[0].copy(),
            "torque": sim.torque[0].copy(),
            "time": float(sim.time[0]),
            "diverged": bool(sim.diverged[0]),
            "left_region": bool(sim.left_region[0]),
            "in_goal": bool(sim.in_goal[0]),
        }

    def render(self):
        if self.render_mode == "rgb_array":
            return render_copy(self.sim, 0)
        return None  # a human window draws itself at every step

    def close(self) -> None:
        if self._window is not None:
            self._window.close()
            self._window = None
        super().close()


def render_copy(sim: TaskSimulator, index: int) -> np.ndarray:
    """Copy ``index`` of ``sim`` as an RGB image ``(400, 400, 3)`` uint8, the goal drawn faintly:
    drawn from the pymunk space's shapes on the pymunk engine, from the analytic plant's link
    geometry otherwise."""
    goal = np.concatenate([sim.ref_offset, np.zeros_like(sim.ref_offset)])
    if sim.pymunk is not None:
        return sim.pymunk.chains[index].render(goal)
    return render_links(sim.plant, sim.plant_params, sim.state[index], goal)
