"""A learned swing-up caught by LQR: RealAIGym's SAC + LQR design as a controller.

    ctrl = controllers.make("sac-lqr", "realaigym-pendubot")   # the shipped (or newest) model
    result = train_catch(TrainConfig(task="realaigym-pendubot", algo="sac", timesteps=60_000))

The controller ``sac-lqr`` runs a trained SB3 policy until the state
enters the LQR's basin about the upright goal and then hands over to the LQR, as RealAIGym's
``CombinedController`` does with its SAC swing-up and LQR stabiliser
(``double_pendulum/controller/combined_controller.py``, the switch ``x~^T S x~ < rho``):

- ``x~`` is the deviation from the goal ``(reference offset, 0)`` with the wrapped angles taken
  into ``[-pi, pi)``; ``S`` the Riccati solution of the LQR (``Q = diag(q_angle, q_angle,
  q_velocity, q_velocity)``, ``R = r``, linearised at the goal, as :mod:`fuzzygym.controllers.lqr`);
- the catch: ``x~^T S x~ < rho`` switches to ``u = u* - K x~``; if ``x~^T S x~`` grows past
  ``release * rho`` the LQR has missed and the policy takes over again (the rule of
  ``energy-lqr``, :mod:`fuzzygym.controllers.swingup`).

``rho``: sampled on the ellipsoid ``x~^T S x~ = c`` (60 directions, uniform on its surface, 3 s
of the saturated LQR each, success = back to ``x~^T S x~ < 0.05``), with ``Q = I``, ``R = 1`` the
LQR recovers from 60/60 at ``c = 1``, 59/60 (seed-002 Pendubot) and 55/60 (RealAIGym) at ``c = 2``,
42/60 and 37/60 at ``c = 4``, 25/60 and 21/60 at ``c = 8``. The defaults ``rho = 10``,
``release = 3`` lie past that verified region on purpose: the policy learns on the closed loop
with the switch in it, so it learns to bring the state where this LQR does hold (``S`` is very
elongated, eigenvalues 0.01 to 271 on the seed-002 plant, so ``x~^T S x~ < 10`` admits large
errors along its flat direction), and a catch that misses is released and retried. On
``pendubot-swingup``, with ``rho = 3`` no evaluation of the first 32,000 steps caught (an
exploration run on a stand-in for the v1 reward); with ``rho = 10`` the first evaluation, at
10,000 steps, already held.

Training (:func:`train_catch`). The policy learns on the closed loop it will run in:
:class:`CatchEnv` wraps the task's environment (the reward stays the environment's) and, once the
state is in the basin, runs the LQR itself, to the end of the episode or until it releases, as
one transition of the policy whose reward is the sum of the environment's rewards on the way (a
catch held to the horizon ends that transition with ``terminated``: nothing is left to earn, so
nothing is bootstrapped). The policy's action is held for ``frame_skip`` control periods, as
:class:`fuzzygym.baselines.features.ActionRepeat` holds it, but the basin is checked every
control period, as the controller checks it. Everything else is :func:`fuzzygym.baselines.train.train`:
the hyperparameters of ``baselines/hyperparams/<algo>.yml``, EvalCallback (on a wrapped copy, so
the best model is the best composite), the run directory's files. Runs go to
``runs/models/<task>/<algo>-lqr/<seed>[_<n>]/``; ``config.yaml`` adds ``controller``, ``catch``
(the switch's parameters) and ``random_starts``, and its ``evaluation`` is the composite's.
``train_catch`` hands ``train`` its environments through ``vec_env_factory`` (DummyVecEnv of
:class:`CatchEnv` copies; off-policy algorithms train on DummyVecEnv anyway).

``random_starts`` (a fraction of the training episodes that start from a random state; the
evaluation copy always starts where the task does): hanging at rest is a local optimum of the
v1 reward (joint 2's error is zero there, half the closeness term). On ``realaigym-pendubot``
SAC from the task's start alone sat still for 30,000 steps (minimum ``x~^T S x~`` along its
evaluation episode 2,283); with half the episodes from random states its evaluation caught at
25,000 steps. ``pendubot-swingup`` learned without them.

The shipped models (``models/<task>/sac-lqr/``) were trained with
``python -m fuzzygym.baselines.catch --task pendubot-swingup --algo sac --eval-freq 5000`` and
``... --task realaigym-pendubot --algo sac --eval-freq 5000 --random-starts 0.5``; their
``config.yaml`` holds the wall time, steps and score.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, ClassVar, cast

import gymnasium as gym
import numpy as np
import yaml

from fuzzygym.baselines.features import PolicyFeatures
from fuzzygym.baselines.policy import (
    ALGORITHM_CONTROLLERS,
    REPO_MODELS_DIR,
    RUNS_MODELS_DIR,
    PolicyBatch,
    PolicyController,
    find_model,
    model_files,
)
from fuzzygym.baselines.publish import publish
from fuzzygym.baselines.train import TrainConfig, _write_config, evaluate_returns, train, with_shaping
from fuzzygym.baselines.worlds import RandomizedWorlds, TrainingWorlds
from fuzzygym.controllers.base import Controller, Parameter
from fuzzygym.controllers.batch import BatchController
from fuzzygym.controllers.lqr import (
    batch_matvec,
    batch_quadratic,
    batch_state_error,
    goal_state,
    linearize_task,
    lqr_gain,
    lqr_parameters,
    lqr_weights,
    state_error,
    wrap_mask,
)
from fuzzygym.controllers.registry import register
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import TaskSpec, get_task

SUPPORTED = ("pendubot-swingup", "realaigym-pendubot", "realaigym-pendubot-a0")
DEFAULTS: dict[str, dict[str, float]] = {
    "pendubot-swingup": {"rho": 10.0, "release": 3.0},
    "realaigym-pendubot": {"rho": 10.0, "release": 3.0},
    "realaigym-pendubot-a0": {"rho": 10.0, "release": 3.0},
}
CATCH_KEYS = ("rho", "release", "q_angle", "q_velocity", "r")


def catch_parameters(task: TaskSpec) -> tuple[Parameter, ...]:
    d = DEFAULTS[task.name]
    return (
        Parameter(
            "rho", d["rho"], 0.01, 100.0, "catch when the LQR cost-to-go x~^T S x~ is below this", log=True
        ),
        Parameter(
            "release",
            d["release"],
            1.0,
            50.0,
            "give the LQR up when x~^T S x~ exceeds release * rho",
            log=True,
        ),
        *lqr_parameters(),
    )


class Catch:
    """The LQR about the goal and the switch to it: ``update(state)`` says whether the LQR acts."""

    def __init__(self, task: TaskSpec, params: dict[str, float]):
        self.task = task
        self.rho, self.release = float(params["rho"]), float(params["release"])
        self.x_goal = goal_state(task)
        a, b, self.u0 = linearize_task(task, self.x_goal)
        q, r = lqr_weights(task, params["q_angle"], params["q_velocity"], params["r"])
        self.K, self.S = lqr_gain(a, b, q, r)
        self._mask = wrap_mask(task)
        self.reset()

    def reset(self) -> None:
        self.active = False
        self.catches = 0

    def error(self, state: np.ndarray) -> np.ndarray:
        return state_error(self.task, np.asarray(state, dtype=np.float64), self.x_goal, self._mask)

    def cost(self, state: np.ndarray) -> float:
        e = self.error(state)
        return float(e @ self.S @ e)

    def update(self, state: np.ndarray) -> bool:
        """Switch on entering the basin, off past ``release * rho``; whether the LQR acts now."""
        cost = self.cost(state)
        if not self.active and cost < self.rho:
            self.active = True
            self.catches += 1
        elif self.active and cost > self.release * self.rho:
            self.active = False
        return self.active

    def torque(self, state: np.ndarray) -> np.ndarray:
        return self.u0 - self.K @ self.error(state)


class CatchEnv(gym.Wrapper):
    """The environment as the policy of a caught swing-up sees it (module docstring).

    Wraps the task's environment, under the policy's
    :class:`~fuzzygym.baselines.features.PolicyFeatures`: the switch and the LQR read the state
    the observation gives, as :class:`CaughtPolicy` does (in a perturbed world the measured
    one); ``frame_skip`` replaces :class:`~fuzzygym.baselines.features.ActionRepeat`.
    ``info["lqr_steps"]``: the control periods the LQR acted in this transition.
    ``random_starts``: the fraction of episodes (reset without a ``state``) that start from a
    random state instead of the task's (angles uniform on the circle, velocities uniform in
    +-2 rad/s): exploration for training, where hanging still is a local optimum of the reward
    (joint 2's error is zero there).
    """

    def __init__(self, env: gym.Env, catch: Catch, frame_skip: int = 1, random_starts: float = 0.0):
        super().__init__(env)
        self.catch, self.frame_skip = catch, int(frame_skip)
        self.random_starts = float(random_starts)
        self.limit = np.asarray(catch.task.torque_limit, dtype=np.float64)
        self._state = np.asarray(catch.task.initial_state, dtype=np.float64)
        self._rng = np.random.default_rng()

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        if self.random_starts > 0 and not options and self._rng.random() < self.random_starts:
            d = self.catch.task.n_dof
            angles = self.catch.x_goal[:d] + self._rng.uniform(-np.pi, np.pi, d)
            options = {"state": np.concatenate([angles, self._rng.uniform(-2.0, 2.0, d)])}
        obs, info = self.env.reset(seed=seed, options=options)
        self.catch.reset()
        self._state = self._measured(obs)
        return obs, info

    def _measured(self, observation: np.ndarray) -> np.ndarray:
        """The state the observation gives, as the controller reads it."""
        return np.asarray(observation[: 2 * self.catch.task.n_dof], dtype=np.float64)

    def _lqr_action(self) -> np.ndarray:
        return np.clip(self.catch.torque(self._state) / self.limit, -1.0, 1.0).astype(np.float32)

    def step(self, action):
        total, lqr_steps, k = 0.0, 0, 0
        while True:
            if self.catch.update(self._state):
                applied = self._lqr_action()
                lqr_steps += 1
            elif lqr_steps:  # released: the policy decides afresh
                break
            elif k < self.frame_skip:
                applied = action
                k += 1
            else:
                break
            obs, reward, terminated, truncated, info = self.env.step(applied)
            self._state = self._measured(obs)
            total += float(reward)
            if terminated or truncated:
                if truncated and self.catch.active:  # held to the horizon: nothing left to earn
                    terminated, truncated = True, False
                break
        info = dict(info, lqr_steps=lqr_steps)
        return obs, total, terminated, truncated, info


class CaughtPolicy(Controller):
    """A trained policy switched to LQR in the basin of the goal (module docstring).

    Args:
        params: the catch's parameters (``rho``, ``release``, LQR weights); those not given are
            the ones the model was trained with (its ``config.yaml``'s ``catch``), else the
            defaults. A ``model`` entry is taken as the ``model`` argument.
        model: a model directory written by :func:`train_catch`; by default the newest finished
            run in ``runs/models/<task>/<name>/`` or the shipped ``models/<task>/<name>/``.

    ``lqr_active`` says whether the LQR acts now, ``catch.catches`` counts the switches.
    """

    learned: ClassVar[bool] = True
    algo: ClassVar[str]
    supported_tasks = SUPPORTED
    batch_class: ClassVar[type[BatchController]]  # CaughtBatch, set below

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        return catch_parameters(task)

    def __init__(
        self, task: TaskSpec | str, params: dict[str, Any] | None = None, model: str | Path | None = None
    ):
        params = dict(params or {})
        model = params.pop("model", model)
        spec = get_task(task) if isinstance(task, str) else task
        if spec.name not in self.supported_tasks:
            raise ValueError(
                f"controller {self.name!r} does not support task {spec.name!r}; "
                f"it supports {list(self.supported_tasks)}"
            )
        if model is None:
            model = find_model(spec.name, self.name)
            if model is None:
                raise ValueError(
                    f"no trained {self.name} model for {spec.name}: train one with "
                    f"fuzzygym.baselines.catch.train_catch (task {spec.name}, algo {self.algo})"
                )
        _, _directory, config = model_files(model)
        trained = {k: v for k, v in (config.get("catch") or {}).items() if k in CATCH_KEYS}
        super().__init__(task, {**trained, **params})
        if config["algo"] != self.algo:
            raise ValueError(f"model {str(model)!r} is a {config['algo']} model, not {self.algo}")
        self.policy = ALGORITHM_CONTROLLERS[self.algo](self.task, model=model)
        self.model_path = self.policy.model_path
        self.catch = Catch(self.task, self.params)
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.policy.reset(seed)
        self.catch.reset()
        self.lqr_active = False

    def act(self, observation: np.ndarray) -> np.ndarray:
        state = np.asarray(observation[: 2 * self.n_dof], dtype=np.float64)
        was = self.lqr_active
        self.lqr_active = self.catch.update(state)
        if self.lqr_active:
            return self.catch.torque(state)
        if was:  # released: the policy decides afresh, as in training
            self.policy.release()
        return self.policy.act(observation)


class CaughtBatch(PolicyBatch):
    """:class:`CaughtPolicy` on N copies: the policies as :class:`PolicyBatch` (one forward per
    decision for the copies the LQR does not hold), each copy's switch in arrays (``lqr_active``,
    ``catches``) with its own LQR (``K``, ``S``, ``u0``: one per parameter set) and thresholds;
    the costs and LQR torques as the single :class:`Catch` computes them, row for row
    (:func:`~fuzzygym.controllers.lqr.batch_quadratic`, :func:`~fuzzygym.controllers.lqr.batch_matvec`).
    """

    per_copy = (*PolicyBatch.per_copy, "K", "S", "u0", "rho", "release", "lqr_active", "catches")

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        catches = [cast(CaughtPolicy, single).catch for single in self.singles]
        self.x_goal = catches[0].x_goal
        self._mask = catches[0]._mask
        self.K, self.S, self.u0 = (
            np.stack([getattr(catch, name) for catch in catches]) for name in ("K", "S", "u0")
        )
        self.rho = np.array([catch.rho for catch in catches])
        self.release = np.array([catch.release for catch in catches])
        self.reset()

    @staticmethod
    def policy_of(single: Controller) -> PolicyController:
        return cast(CaughtPolicy, single).policy

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        super().reset(seeds)
        self.lqr_active = np.zeros(self.n, dtype=np.bool_)
        self.catches = np.zeros(self.n, dtype=np.int64)

    def act(self, observations: np.ndarray) -> np.ndarray:
        state = np.asarray(observations, dtype=np.float64)[:, : 2 * self.n_dof]
        error = batch_state_error(state, self.x_goal, self._mask)
        cost = batch_quadratic(self.S, error)
        was = self.lqr_active
        catch = ~was & (cost < self.rho)
        self.lqr_active = np.where(was, ~(cost > self.release * self.rho), catch)
        self.catches += catch
        released = np.flatnonzero(was & ~self.lqr_active)
        if released.size:  # the policy decides afresh, as in training
            self.release_policy(released)
        torque = np.empty((self.n, self.task.plant_model.n_actuated))
        lqr = np.flatnonzero(self.lqr_active)
        if lqr.size:
            torque[lqr] = self.u0[lqr] - batch_matvec(self.K[lqr], error[lqr])
        policy = np.flatnonzero(~self.lqr_active)
        if policy.size:
            torque[policy] = self.policy_act(observations, policy)
        return torque


CaughtPolicy.batch_class = CaughtBatch


CAUGHT_CONTROLLERS: dict[str, type[CaughtPolicy]] = {}
for _algo in ("sac",):  # the one trained and shipped; ppo and td3 would be one more name each
    CAUGHT_CONTROLLERS[f"{_algo}-lqr"] = register(
        type(
            f"{_algo.upper()}LQR",
            (CaughtPolicy,),
            {
                "name": f"{_algo}-lqr",
                "algo": _algo,
                "__doc__": f"A trained SB3 {_algo.upper()} swing-up caught by LQR (module docstring).",
            },
        )
    )


EnvFactory = Callable[[str], gym.Env]


def _default_env(task: str) -> gym.Env:

    return FuzzyGymEnv(task)


def make_catch_vec_env(
    task: str,
    features: str,
    frame_skip: int,
    n_envs: int,
    seed: int,
    normalize: dict[str, Any] | None,
    catch_params: dict[str, float],
    base_env: EnvFactory = _default_env,
    random_starts: float = 0.0,
    worlds: TrainingWorlds | None = None,
    action_rate: float = 0.0,
):
    """``n_envs`` monitored :class:`CatchEnv` copies (DummyVecEnv), optionally VecNormalize'd:
    :func:`fuzzygym.baselines.train.make_vec_env` with the catch in place of the action repeat
    (randomised ``worlds``: each episode in a world of their pool,
    :class:`~fuzzygym.baselines.worlds.RandomizedWorlds`, in place of ``base_env``)."""
    from stable_baselines3.common.env_util import make_vec_env as sb3_make_vec_env

    from fuzzygym.baselines.vec_env import CountedPeriods

    spec = get_task(task)
    randomized = worlds if worlds is not None and worlds.randomized else None
    pool = randomized.pool_of(spec) if randomized is not None else []

    def make() -> gym.Env:
        inner = (
            base_env(task) if randomized is None else RandomizedWorlds(spec, pool, randomized.nominal_share)
        )
        caught = CatchEnv(CountedPeriods(inner), Catch(spec, catch_params), frame_skip, random_starts)
        return PolicyFeatures(caught, features)

    venv = sb3_make_vec_env(make, n_envs=n_envs, seed=seed, monitor_kwargs={"info_keywords": ("is_success",)})
    return with_shaping(venv, spec, frame_skip, normalize, action_rate)


def _catch_vec_env_factory(catch_params: dict[str, float], base_env: EnvFactory, random_starts: float = 0.0):
    """The ``vec_env_factory`` of :func:`fuzzygym.baselines.train.train` that builds
    :func:`make_catch_vec_env` environments (``random_starts`` on the training copies only: the
    evaluation copy starts where the task starts)."""

    def factory(
        task, features, frame_skip, n_envs, seed, normalize, batched, *, evaluation, worlds, action_rate
    ):
        starts = 0.0 if evaluation else random_starts
        return make_catch_vec_env(
            task,
            features,
            frame_skip,
            n_envs,
            seed,
            normalize,
            catch_params,
            base_env,
            starts,
            worlds,
            action_rate,
        )

    return factory


def catch_run_dir(save_dir: str | Path, task: str, name: str, seed: int) -> Path:
    """The first free ``<save_dir>/<task>/<name>/<seed>``, ``<seed>_2``, ... (not created)."""
    base = Path(save_dir) / task / name
    for number in itertools.count(1):
        path = base / (str(seed) if number == 1 else f"{seed}_{number}")
        if not path.exists():
            return path
    raise AssertionError("unreachable")


def train_catch(
    config,
    catch: dict[str, float] | None = None,
    base_env: EnvFactory = _default_env,
    score_episodes: int | None = None,
    random_starts: float = 0.0,
):
    """Train the policy of ``<config.algo>-lqr`` on :class:`CatchEnv` (module docstring).

    ``config``: a :class:`fuzzygym.baselines.train.TrainConfig` (its ``run_dir``, when ``None``,
    becomes :func:`catch_run_dir` under ``config.save_dir``); ``catch``: the switch's parameters
    (default: the hyperparameter entry's ``catch``, else the controller's defaults). Returns the
    :class:`TrainResult`, its score that of the composite controller.
    """
    from dataclasses import replace

    name = f"{config.algo}-lqr"
    if name not in CAUGHT_CONTROLLERS:
        raise ValueError(
            f"algo {config.algo!r}: a caught swing-up is trained with one of {sorted(CAUGHT_CONTROLLERS)}"
        )
    spec = get_task(config.task)
    if spec.name not in SUPPORTED:
        raise ValueError(f"{name} supports {list(SUPPORTED)}, not {spec.name}")
    space = {p.name: p for p in catch_parameters(spec)}
    values = {k: p.default for k, p in space.items()}
    entry = config.resolved()[1]  # the hyperparameter entry's catch, then the caller's
    for key, value in {**(entry.get("catch") or {}), **(catch or {})}.items():
        if key not in space:
            raise ValueError(f"unknown catch parameter {key!r}; allowed: {list(space)}")
        values[key] = space[key].check(value)
    if config.run_dir is None:
        config = replace(config, run_dir=str(catch_run_dir(config.save_dir, spec.name, name, config.seed)))
    if not 0.0 <= random_starts <= 1.0:
        raise ValueError(f"random_starts = {random_starts!r} must be a fraction in [0, 1]")
    factory = _catch_vec_env_factory(values, base_env, random_starts)
    described = {"controller": name, "catch": values, "random_starts": random_starts}
    result = train(
        replace(config, score=False), vec_env_factory=factory, controller=name, described=described
    )
    directory = result.model_dir
    settings = yaml.safe_load((directory / "config.yaml").read_text())
    ctrl = CAUGHT_CONTROLLERS[name](spec, model=result.model_path)
    score = evaluate_returns(ctrl, config.seed, score_episodes or config.eval_episodes)
    settings["evaluation"] = score
    _write_config(directory, settings)
    result.mean_return, result.std_return = score["mean_return"], score["std_return"]
    result.success_rate = score["success_rate"]
    return result


def publish_catch(run_dir: str | Path, models_dir: Path = REPO_MODELS_DIR) -> Path:
    """Copy a finished :func:`train_catch` run to ``models_dir/<task>/<controller>/`` with its
    ``reference_actions.npz``, as :func:`fuzzygym.baselines.publish.publish` publishes any run."""

    _, _, config = model_files(run_dir)
    if "controller" not in config:
        raise ValueError(f"run {str(run_dir)!r} is not a train_catch run (its config names no controller)")
    return publish(run_dir, models_dir)


__all__ = [
    "CAUGHT_CONTROLLERS",
    "Catch",
    "CatchEnv",
    "CaughtPolicy",
    "make_catch_vec_env",
    "publish_catch",
    "train_catch",
]


def main(argv: list[str] | None = None) -> int:
    """``python -m fuzzygym.baselines.catch --task T --algo sac [--timesteps N] [--publish]``."""
    import argparse
    import shlex
    import sys

    parser = argparse.ArgumentParser(
        prog="python -m fuzzygym.baselines.catch", description=__doc__.split("\n")[0]
    )
    parser.add_argument("--task", required=True, choices=SUPPORTED)
    parser.add_argument("--algo", default="sac", choices=[name[:-4] for name in CAUGHT_CONTROLLERS])
    parser.add_argument("--timesteps", type=int, default=None)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--eval-freq", type=int, default=None)
    parser.add_argument(
        "--eval-episodes", type=int, default=1, help="episodes per evaluation (the start is fixed)"
    )
    parser.add_argument("--score-episodes", type=int, default=5)
    parser.add_argument("--rho", type=float, default=None)
    parser.add_argument("--release", type=float, default=None)
    parser.add_argument(
        "--random-starts", type=float, default=0.0, help="fraction of training episodes from random states"
    )
    parser.add_argument("--save-dir", default=str(RUNS_MODELS_DIR))
    parser.add_argument("--publish", action="store_true", help="copy the run to models/<task>/<algo>-lqr/")
    args = parser.parse_args(argv)
    catch = {k: v for k, v in (("rho", args.rho), ("release", args.release)) if v is not None}
    command = "python -m fuzzygym.baselines.catch " + shlex.join(sys.argv[1:] if argv is None else argv)
    config = TrainConfig(
        task=args.task,
        algo=args.algo,
        timesteps=args.timesteps,
        seed=args.seed,
        eval_freq=args.eval_freq,
        eval_episodes=args.eval_episodes,
        save_dir=args.save_dir,
        checkpoints=0,
        progress=False,
        command=command,
    )
    result = train_catch(config, catch, score_episodes=args.score_episodes, random_starts=args.random_starts)
    print(
        f"{result.model_dir}: {result.timesteps} steps in {result.wall_seconds:.0f} s; composite return "
        f"{result.mean_return:.3f} ± {result.std_return:.3f}, success {result.success_rate:.0%}"
    )
    if args.publish:
        print("published to", publish_catch(result.model_dir))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
