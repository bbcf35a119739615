"""Train one SB3 policy on one task, the way rl-baselines3-zoo does it.

    result = train(TrainConfig(task="pendubot-balance", algo="ppo", timesteps=200_000, seed=0))
    result.model_dir  # runs/models/pendubot-balance/ppo/0/

One run, top to bottom: hyperparameters from ``baselines/hyperparams/<algo>.yml``; ``n_envs``
training copies of the task (seeded ``seed``, ``seed + 1``, ...), optionally observation and
reward normalisation (VecNormalize); a separate evaluation copy seeded ``seed + 10_000``,
evaluated every ``eval_freq`` steps by EvalCallback, which keeps the best model; checkpoints;
a progress bar. The run directory holds:

- ``config.yaml``: the exact configuration (task, algorithm, seed, budget, hyperparameters,
  library versions, the command) and, at the end, the wall time and the evaluation score;
- ``best_model.zip`` (EvalCallback's best) and ``model.zip`` (the last), with
  ``best_normalization.npz`` / ``normalization.npz``: the observation statistics as plain arrays
  (no pickle), when the run normalises;
- ``evaluations.npz`` (EvalCallback's log) and ``checkpoints/``.

A run never replaces another: a second run of the same task, algorithm and seed goes to
``<seed>_2/``, then ``<seed>_3/``, ... (rl-baselines3-zoo numbers its runs ``<task>_<n>`` the same
way), and a ``run_dir`` named explicitly must be new or empty. The newest finished run is the one
:func:`fuzzygym.baselines.policy.find_model` (``--params trained``) and ``--publish`` take.

The evaluation score is measured through :class:`fuzzygym.baselines.policy.PolicyController` — the
same adapter the leaderboard uses — on ``eval_episodes`` seeds of its own.
"""

from __future__ import annotations

import importlib.util
import itertools
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import yaml

from fuzzygym.baselines import hyperparams as hp
from fuzzygym.baselines import validation
from fuzzygym.baselines.features import ActionRepeat, PolicyFeatures
from fuzzygym.baselines.policy import load_model, load_policy_controller, model_files
from fuzzygym.baselines.validation import choose
from fuzzygym.baselines.worlds import KINDS, RandomizedWorlds, TrainingWorlds
from fuzzygym.controllers import run_episode
from fuzzygym.envs.checks import integer
from fuzzygym.envs.cli_args import option
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation.robustness import VALIDATION_WORLDS

RUNS_DIR = Path("runs/models")
EVAL_SEED_OFFSET = 10_000  # evaluation episodes never reuse a training seed
SCORE_SEED_OFFSET = 20_000


@dataclass
class TrainConfig:
    """One training run. ``timesteps`` and ``n_envs`` default to the hyperparameter entry. The
    fields with help are ``scripts/train_baseline.py``'s options (:mod:`fuzzygym.envs.cli_args`)."""

    task: str = option(help="task name, e.g. pendubot-balance")
    algo: str = option("ppo", "ppo, sac, td3 or a2c (default: %(default)s)")
    timesteps: int | None = option(None, "training steps (default: the entry's)", type=int)
    seed: int = option(0, "seed of the run (default: %(default)s)", type=int)
    n_envs: int | None = option(None, "training environments (default: the entry's)", type=int)
    hyperparams_file: str | None = option(
        None, "a YAML file in the layout of baselines/hyperparams/", flag="--hyperparams"
    )
    overrides: dict[str, Any] = field(default_factory=dict)  # on top of the file's entry
    eval_freq: int | None = option(None, "steps between evaluations (default: 1/10)", type=int)
    eval_episodes: int = option(
        5, "episodes of each evaluation and of the final score (default: %(default)s)", type=int
    )
    checkpoints: int = 4  # checkpoints kept through the run (0: none)
    save_dir: str = option(
        str(RUNS_DIR), "where runs go, as <save-dir>/<task>/<algo>/<seed>/ (default: %(default)s)"
    )
    run_dir: str | None = None  # instead of <save_dir>/<task>/<algo>/<seed>
    progress: bool = option(True, "no progress bar", flag="--no-progress", action="store_false")
    tensorboard: bool = option(
        False,
        "also log SB3's training curves to <run>/tensorboard (needs the tensorboard package)",
        flag="--tensorboard",
        action="store_true",
    )
    score: bool = True  # measure the evaluation score at the end (the optimiser skips it)
    command: str = ""
    worlds: str = option(
        "nominal",
        "what the training episodes run in: nominal (the task's plant) or suite (domain"
        " randomisation over the robustness suite's kinds, the robust studies' worlds;"
        " fuzzygym.baselines.worlds) (default: %(default)s)",
        choices=KINDS,
    )
    world_ends: float = option(
        0.0, "with --worlds suite: the share of worlds at the ends of the suite's spans", type=float
    )
    nominal_share: float = option(
        0.25,
        "with --worlds suite: the share of episodes on the nominal plant (default: %(default)s)",
        type=float,
    )
    worlds_seed: int = option(0, "with --worlds suite: the seed of the worlds' draw (default: 0)", type=int)
    world_pool: int = option(
        256,
        "with --worlds suite: how many drawn worlds the episodes choose from (default: %(default)s)",
        type=int,
    )
    validate_every: int | None = option(
        None,
        "steps between validations: a checkpoint scored on the nominal seeds and on worlds no"
        " training saw, the most robust chosen (default: ten a run with --worlds suite, none"
        " without; 0: none)",
        type=int,
    )
    validation_worlds: int = option(
        VALIDATION_WORLDS, "worlds of each validation (default: %(default)s)", type=int
    )
    init_from: str | None = option(
        None,
        "start from this trained model's weights and observation statistics (kept fixed; a model"
        " directory of the same task, algorithm and inputs); its training's periods and CPU-seconds"
        " count in this run's",
        flag="--init-from",
    )

    def training_worlds(self) -> TrainingWorlds:
        """The worlds of the training episodes, checked."""
        return TrainingWorlds(
            self.worlds, self.world_pool, self.worlds_seed, self.world_ends, self.nominal_share
        )

    def worlds_options(self) -> str:
        """The command-line options of this run's evaluations, worlds, validations and warm start
        where they are not the defaults (for the command that reproduces it)."""
        default = TrainConfig(task=self.task)
        flags = (
            ("--eval-freq", "eval_freq"),
            ("--worlds", "worlds"),
            ("--world-ends", "world_ends"),
            ("--nominal-share", "nominal_share"),
            ("--worlds-seed", "worlds_seed"),
            ("--world-pool", "world_pool"),
            ("--validate-every", "validate_every"),
            ("--validation-worlds", "validation_worlds"),
            ("--init-from", "init_from"),
        )
        return "".join(
            f" {flag} {getattr(self, name):g}"
            if isinstance(getattr(self, name), float)
            else f" {flag} {getattr(self, name)}"
            for flag, name in flags
            if getattr(self, name) != getattr(default, name)
        )

    def validation_every(self, timesteps: int) -> int:
        """Steps between validations (0: none): ``validate_every``, by default ten a run when
        the training is domain-randomised."""
        if self.validate_every is not None:
            return integer("validate_every", self.validate_every, 0)
        return max(timesteps // 10, 1) if self.worlds != "nominal" else 0

    def resolved(self) -> tuple[str, dict[str, Any], int, int]:
        """``(task name, checked hyperparameters, timesteps, n_envs)`` or ``ValueError``. The run's
        own settings are checked first: they need no hyperparameters (nor torch) to be judged."""
        task = get_task(self.task).name
        integer("seed", self.seed, 0)
        for name, value, low in (
            ("eval_episodes", self.eval_episodes, 1),
            ("eval_freq", self.eval_freq, 1),
            ("checkpoints", self.checkpoints, 0),
        ):
            if value is None and name == "eval_freq":
                continue
            integer(name, value, low)
        self.training_worlds()
        integer("validation_worlds", self.validation_worlds, 1)
        if self.tensorboard and importlib.util.find_spec("tensorboard") is None:
            raise ValueError("--tensorboard needs the tensorboard package: pip install tensorboard")
        if self.run_dir is None:
            check_writable(Path(self.save_dir), "save directory")
        else:
            check_writable(Path(self.run_dir), "run directory")
        entry = hp.load(self.algo, task, self.hyperparams_file, self.worlds)
        entry = hp.check(self.algo, {**entry, **self.overrides}, where=f"{self.algo} on {task}")
        timesteps = self.timesteps if self.timesteps is not None else int(entry.get("n_timesteps", 100_000))
        timesteps = integer("timesteps", timesteps, 1)
        n_envs = self.n_envs if self.n_envs is not None else entry["n_envs"]
        n_envs = integer("n_envs", n_envs, 1)
        if self.algo in ON_POLICY:
            self.training_worlds().per_copy(task, n_envs)  # enough copies for every category
        if self.algo == "ppo" and entry.get("n_steps", 2048) * n_envs < 2:
            raise ValueError(
                f"n_steps x n_envs = {entry['n_steps']} x {n_envs} must be > 1 for PPO "
                "(a rollout of one step has no advantage to normalise)"
            )
        return task, entry, timesteps, n_envs

    def evaluation_every(self, timesteps: int) -> int:
        """Steps between EvalCallback's evaluations: ``eval_freq``, by default ten per run."""
        return self.eval_freq or max(timesteps // 10, 1)

    def model_dir(self) -> Path:
        """The run directory's name: ``run_dir``, or ``<save_dir>/<task>/<algo>/<seed>`` (whose
        later runs are ``<seed>_2``, ``<seed>_3``, ...: :meth:`runs`)."""
        if self.run_dir is not None:
            return Path(self.run_dir)
        return Path(self.save_dir) / get_task(self.task).name / self.algo / str(self.seed)

    def runs(self) -> list[Path]:
        """The existing run directories of this task, algorithm and seed, oldest first."""
        if self.run_dir is not None:
            return [Path(self.run_dir)] if Path(self.run_dir).is_dir() else []
        base = self.model_dir()
        numbered = []
        for path in base.parent.glob(f"{base.name}_*") if base.parent.is_dir() else ():
            suffix = path.name[len(base.name) + 1 :]
            if path.is_dir() and suffix.isdigit() and int(suffix) >= 2:
                numbered.append((int(suffix), path))
        return ([base] if base.is_dir() else []) + [path for _, path in sorted(numbered)]

    def latest_finished_run(self) -> Path:
        """The newest run of this seed that finished on this config's kind of worlds (``--worlds``:
        the nominal plant, or the suite's), or ``ValueError``."""
        for path in reversed(self.runs()):
            try:
                run = yaml.safe_load((path / "config.yaml").read_text()) or {}
            except (OSError, yaml.YAMLError):
                continue
            kind = (run.get("worlds") or {}).get("kind", "nominal") if isinstance(run, dict) else None
            if isinstance(run, dict) and run.get("status") == "finished" and kind == self.worlds:
                return path
        raise ValueError(
            f"no finished run of seed {self.seed} on {self.worlds} worlds in {str(self.model_dir().parent)!r}"
        )


def check_writable(path: Path, what: str) -> None:
    """``ValueError`` unless ``path`` is, or can be created as, a directory this process writes."""
    existing = path
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise ValueError(f"{what} {str(path)!r} cannot be created: {str(existing)!r} is not a directory")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise ValueError(f"{what} {str(path)!r} is not writable ({str(existing)!r} is read-only to you)")


def claim_run_dir(config: TrainConfig) -> Path:
    """A new run directory for ``config``, created here; nothing earlier is touched.

    Without ``run_dir``: the first free one of ``<seed>``, ``<seed>_2``, ... (created atomically, so
    that two runs started together get different ones). A ``run_dir`` named explicitly must be new or
    empty.
    """
    try:
        if config.run_dir is not None:
            path = Path(config.run_dir)
            if path.exists() and (not path.is_dir() or any(path.iterdir())):
                raise ValueError(
                    f"run directory {str(path)!r} already holds a run; name a new one (nothing was replaced)"
                )
            path.mkdir(parents=True, exist_ok=True)
            return path
        base = config.model_dir()
        base.parent.mkdir(parents=True, exist_ok=True)
        for number in itertools.count(1):
            path = base if number == 1 else base.with_name(f"{base.name}_{number}")
            try:
                path.mkdir()
                return path
            except FileExistsError:
                continue
    except OSError as error:
        raise ValueError(f"cannot create the run directory under {config.save_dir!r}: {error}") from None
    raise AssertionError("unreachable")  # itertools.count never ends


@dataclass
class TrainCommand:
    """What ``scripts/train_baseline.py`` does instead of one training run (its other options are
    :class:`TrainConfig`'s and :class:`fuzzygym.baselines.optimize.OptimizeConfig`'s)."""

    optimize: bool = option(False, "search hyperparameters with Optuna", action="store_true")
    publish: bool = option(
        False,
        "copy the run to models/<task>/<algo>/ (<algo>-robust/ for one on the suite's worlds)",
        action="store_true",
    )
    catch: bool = option(
        False,
        "train the swing-up policy caught by LQR inside its basin, the controller <algo>-lqr"
        " (fuzzygym.baselines.catch); with --publish, publish its newest run",
        action="store_true",
    )
    random_starts: float = option(
        0.0, "with --catch: the fraction of training episodes started from random states", type=float
    )


@dataclass
class TrainResult:
    model_dir: Path
    model_path: Path
    mean_return: float
    std_return: float
    success_rate: float
    wall_seconds: float
    timesteps: int


ON_POLICY = ("ppo", "a2c")  # trained on the batched VecEnv (one compiled call steps every copy)


def base_env(task: str, worlds: TrainingWorlds | None = None) -> gym.Env:
    """The environment under the policy's wrappers, its control periods counted
    (:class:`~fuzzygym.baselines.vec_env.CountedPeriods`): the task's, or with randomised
    ``worlds`` a :class:`~fuzzygym.baselines.worlds.RandomizedWorlds` of their pool."""
    from fuzzygym.baselines.vec_env import CountedPeriods

    if worlds is None or not worlds.randomized:
        return CountedPeriods(FuzzyGymEnv(task))
    return CountedPeriods(RandomizedWorlds(task, worlds.pool_of(task), worlds.nominal_share))


def make_vec_env(
    task: str,
    features: str,
    frame_skip: int,
    n_envs: int,
    seed: int,
    normalize: dict[str, Any] | None,
    batched: bool = False,
    worlds: TrainingWorlds | None = None,
    action_rate: float = 0.0,
):
    """``n_envs`` monitored copies of ``task`` as the policy sees them: SB3's DummyVecEnv, or with
    ``batched`` (on the analytic engine) :class:`fuzzygym.baselines.vec_env.BatchedVecEnv`, which
    equals it step for step and steps every copy in one compiled call. ``worlds``: where the
    episodes run (default: the task's plant; :mod:`fuzzygym.baselines.worlds`); ``action_rate``:
    :class:`fuzzygym.baselines.shaping.ActionRatePenalty`'s weight (under the normalisation)."""
    from stable_baselines3.common.env_util import make_vec_env as sb3_make_vec_env
    from stable_baselines3.common.vec_env import VecEnv

    def make() -> gym.Env:
        env = PolicyFeatures(base_env(task, worlds), features)
        return ActionRepeat(env, frame_skip) if frame_skip > 1 else env

    monitor_keywords = ("is_success",)
    venv: VecEnv
    if batched and get_task(task).engine == "analytic":
        from fuzzygym.baselines.vec_env import BatchedVecEnv

        venv = BatchedVecEnv(
            task,
            n_envs,
            features,
            frame_skip,
            monitor=True,
            info_keywords=monitor_keywords,
            worlds=None if worlds is None else worlds.per_copy(task, n_envs),
        )
        venv.action_space.seed(seed)  # as sb3_make_vec_env seeds the first copy's (DummyVecEnv's)
        venv.seed(seed)
    else:
        venv = sb3_make_vec_env(
            make, n_envs=n_envs, seed=seed, monitor_kwargs={"info_keywords": monitor_keywords}
        )
    return with_shaping(venv, get_task(task), frame_skip, normalize, action_rate)


def with_shaping(venv, task, frame_skip: int, normalize: dict[str, Any] | None, action_rate: float = 0.0):
    """``venv`` with the training's reward terms (:mod:`fuzzygym.baselines.shaping`) and then
    VecNormalize, when the entry normalises."""
    from stable_baselines3.common.vec_env import VecNormalize

    if action_rate:
        from fuzzygym.baselines.shaping import ActionRatePenalty

        venv = ActionRatePenalty(venv, action_rate, frame_skip * task.control_period)
    return VecNormalize(venv, **normalize) if normalize is not None else venv


def save_normalization(venv, path: Path) -> None:
    """The observation statistics of a VecNormalize as plain arrays, loadable without pickle."""
    np.savez(
        path,
        mean=venv.obs_rms.mean,
        var=venv.obs_rms.var,
        count=np.array(venv.obs_rms.count),
        clip_obs=np.array(venv.clip_obs),
        epsilon=np.array(venv.epsilon),
    )


def _callbacks(config: TrainConfig, model_dir: Path, eval_env, timesteps: int, n_envs: int, after_eval):
    from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback, EvalCallback

    class SaveBestNormalization(BaseCallback):
        """Keeps the statistics that belong to ``best_model.zip`` (the zoo does the same)."""

        def _on_step(self) -> bool:
            venv = self.model.get_vec_normalize_env()
            if venv is not None:
                save_normalization(venv, model_dir / "best_normalization.npz")
            return True

    eval_freq = config.evaluation_every(timesteps)
    callbacks: list[BaseCallback] = [
        EvalCallback(
            eval_env,
            n_eval_episodes=config.eval_episodes,
            eval_freq=max(eval_freq // n_envs, 1),
            best_model_save_path=str(model_dir),
            log_path=str(model_dir),
            deterministic=True,
            callback_on_new_best=SaveBestNormalization(),
            callback_after_eval=after_eval,
            verbose=0,
        )
    ]
    if config.checkpoints > 0:
        callbacks.append(
            CheckpointCallback(
                save_freq=max(timesteps // (config.checkpoints * n_envs), 1),
                save_path=str(model_dir / "checkpoints"),
                name_prefix="model",
                save_vecnormalize=True,
            )
        )
    return callbacks


def versions() -> dict[str, str]:
    import gymnasium
    import stable_baselines3
    import torch

    return {
        "python": sys.version.split()[0],
        "stable_baselines3": stable_baselines3.__version__,
        "torch": str(torch.__version__),
        "gymnasium": gymnasium.__version__,
        "numpy": np.__version__,
    }


def train(
    config: TrainConfig,
    after_eval=None,
    vec_env_factory=None,
    controller: str | None = None,
    described: dict[str, Any] | None = None,
) -> TrainResult:
    """Train, save, evaluate. ``after_eval``: an SB3 callback run after each of EvalCallback's
    evaluations (its ``parent`` is the EvalCallback; returning ``False`` stops training — the
    optimiser's pruning). ``vec_env_factory``: builds the training and evaluation VecEnvs in
    place of :func:`make_vec_env`, with its arguments plus ``evaluation`` (``True`` for the
    evaluation copy) and ``worlds`` (the training copies' :class:`TrainingWorlds`, nominal for
    the evaluation copy): rl-baselines3-zoo's env wrapper hook (a caught swing-up's
    :func:`fuzzygym.baselines.catch.train_catch` wraps its environments so). ``controller``: the
    controller a checkpoint is validated as (default: the algorithm's policy; ``sac-lqr`` for
    a caught swing-up); ``described``: what ``config.yaml`` adds about the run (a caught swing-up's
    ``controller`` and ``catch``, which its checkpoints carry too).

    ``config.yaml`` records what the training cost: ``simulated_periods`` (the control periods
    its training copies simulated) and ``cpu_seconds`` (this process's CPU time in ``learn``,
    validations aside), and, with validations (``validation.yaml``), the chosen checkpoint, which
    becomes ``best_model.zip``."""
    import torch

    from fuzzygym.baselines.vec_env import simulated_periods

    torch.set_num_threads(int(os.environ.get("OMP_NUM_THREADS", "1")))  # see README: shared cores
    task, entry, timesteps, n_envs = config.resolved()
    algo_cls = hp.algorithm_class(config.algo)
    model_dir = claim_run_dir(config)
    normalize = hp.normalize_kwargs(entry)
    worlds = config.training_worlds()
    settings = {
        "task": task,
        "algo": config.algo,
        "seed": config.seed,
        "timesteps": timesteps,
        "n_envs": n_envs,
        "hyperparams": entry,
        "eval": {"freq": config.evaluation_every(timesteps), "episodes": config.eval_episodes},
        "worlds": worlds.as_dict(),
        "command": config.command,
        "versions": versions(),
        "status": "running",
        **(described or {}),
    }
    _write_config(model_dir, settings)

    skip, batched = entry["frame_skip"], config.algo in ON_POLICY
    if vec_env_factory is None:

        def vec_env_factory(task, features, skip, n_envs, seed, normalize, batched, **keywords):
            keywords.pop("evaluation")
            return make_vec_env(task, features, skip, n_envs, seed, normalize, batched, **keywords)

    rate = float(entry.get("action_rate", 0.0))
    venv = vec_env_factory(
        task,
        entry["features"],
        skip,
        n_envs,
        config.seed,
        normalize,
        batched,
        evaluation=False,
        worlds=worlds,
        action_rate=rate,
    )
    eval_env = vec_env_factory(  # wrapped as the training copies, so that VecNormalize syncs
        task,
        entry["features"],
        skip,
        1,
        config.seed + EVAL_SEED_OFFSET,
        normalize,
        batched,
        evaluation=True,
        worlds=TrainingWorlds(),
        action_rate=rate,
    )
    if normalize is not None:
        eval_env.training, eval_env.norm_reward = False, False
    if entry["frame_stack"] > 1:  # rl-baselines3-zoo's order: the normalised features stacked
        from stable_baselines3.common.vec_env import VecFrameStack

        venv, eval_env = (
            VecFrameStack(venv, entry["frame_stack"]),
            VecFrameStack(eval_env, entry["frame_stack"]),
        )
    n_actions = int(np.prod(venv.action_space.shape))
    model = algo_cls(
        entry["policy"],
        venv,
        seed=config.seed,
        device="cpu",
        verbose=0,
        tensorboard_log=str(model_dir / "tensorboard") if config.tensorboard else None,
        **hp.algorithm_kwargs(entry, n_actions),
    )
    inherited = _warm_start(model, config, task) if config.init_from else {}
    if inherited:
        settings["warm_start"] = inherited
        _write_config(model_dir, settings)
    callbacks = _callbacks(config, model_dir, eval_env, timesteps, n_envs, after_eval)
    start, cpu_start = time.perf_counter(), time.process_time()
    validation = None
    if config.validation_every(timesteps):
        every = config.validation_every(timesteps)
        validation = _validation(
            config, task, entry, model, venv, model_dir, controller, cpu_start, every, inherited
        )
        callbacks.append(validation)
    try:
        model.learn(total_timesteps=timesteps, callback=callbacks, progress_bar=config.progress)
    except (ValueError, RuntimeError, FloatingPointError) as error:
        # A diverging training ends in torch's check of the action distribution, whose message
        # prints the NaN tensors over dozens of lines: one line, and the run marked failed.
        text = " ".join(str(error).split())
        if "nan" in text.lower() or "invalid values" in text:
            why = "the policy's outputs became NaN (training diverged; try a smaller learning_rate)"
        else:
            why = text[:300] or type(error).__name__
        message = f"training {config.algo} on {task} failed after {model.num_timesteps} steps: {why}"
        settings.update(status="failed", error=message)
        _write_config(model_dir, settings)
        venv.close()
        eval_env.close()
        raise ValueError(message) from None
    wall = time.perf_counter() - start
    cpu = time.process_time() - cpu_start - (validation.seconds if validation is not None else 0.0)
    model.save(model_dir / "model.zip")
    if normalize is not None:
        save_normalization(venv, model_dir / "normalization.npz")
    settings.update(
        simulated_periods=simulated_periods(venv) + int(inherited.get("simulated_periods", 0)),
        cpu_seconds=round(cpu + float(inherited.get("cpu_seconds", 0.0)), 1),
    )
    venv.close()
    eval_env.close()

    if validation is not None:
        chosen = _ship_chosen(model_dir, validation.scores)
        settings["validation"] = {
            "chosen": chosen.steps,
            "periods": sum(s.periods for s in validation.scores),
            "cpu_seconds": round(validation.seconds, 1),
        }
    chosen_zip = model_dir / ("best_model.zip" if (model_dir / "best_model.zip").is_file() else "model.zip")
    plot_training_curve(model_dir, f"{config.algo.upper()} on {task}")
    settings.update(status="finished", wall_seconds=round(wall, 1), model=chosen_zip.name)
    _write_config(model_dir, settings)
    if not config.score:
        evaluations = np.load(model_dir / "evaluations.npz")["results"]
        last = evaluations[-1] if len(evaluations) else np.array([np.nan])
        return TrainResult(
            model_dir, chosen_zip, float(np.mean(last)), float(np.std(last)), float("nan"), wall, timesteps
        )
    score = evaluate_returns(
        load_policy_controller(chosen_zip, task, config.algo), config.seed, config.eval_episodes
    )
    settings["evaluation"] = score
    _write_config(model_dir, settings)
    return TrainResult(
        model_dir=model_dir,
        model_path=chosen_zip,
        mean_return=score["mean_return"],
        std_return=score["std_return"],
        success_rate=score["success_rate"],
        wall_seconds=wall,
        timesteps=timesteps,
    )


def _validation(
    config: TrainConfig,
    task: str,
    entry,
    model,
    venv,
    model_dir: Path,
    controller,
    cpu_start,
    every: int,
    inherited: dict[str, Any],
):
    """The :mod:`fuzzygym.baselines.validation` callback of a training: its checkpoints are
    model directories (the model, its normalisation, a ``config.yaml`` naming them)."""
    from fuzzygym.baselines.vec_env import simulated_periods

    spec = get_task(task)
    worlds = validation.validation_worlds(spec, config.world_ends, config.validation_worlds)
    base = {"task": task, "algo": config.algo, "hyperparams": entry, "model": "model.zip"}

    def save(directory: Path) -> None:
        model.save(directory / "model.zip")
        normalizer = model.get_vec_normalize_env()
        if normalizer is not None:
            save_normalization(normalizer, directory / "normalization.npz")
        _write_config(directory, {**base, **_checkpoint_extra(model_dir)})

    described = {
        "worlds": {
            "drawn_suite": task,
            "n": len(worlds),
            "seed": validation.VALIDATION_SEED,
            "ends": config.world_ends,
        },
        "nominal_seeds": list(validation.NOMINAL_SEEDS),
        "controller": controller or config.algo,
    }
    return validation.make_callback(
        controller or config.algo,
        spec,
        model_dir,
        every,
        worlds,
        described,
        save,
        lambda: simulated_periods(venv) + int(inherited.get("simulated_periods", 0)),
        lambda: time.process_time() - cpu_start + float(inherited.get("cpu_seconds", 0.0)),
    )


def _warm_start(model, config: TrainConfig, task: str) -> dict[str, Any]:
    """Load ``config.init_from``'s policy weights and observation statistics into ``model`` (and
    its VecNormalize), or ``ValueError`` where the two differ (task, algorithm, inputs); what
    that model's training cost (its ``simulated_periods`` and ``cpu_seconds``), which this run's
    cost includes."""
    from fuzzygym.baselines.vec_env import FrozenStatistics

    zip_path, directory, source = model_files(config.init_from or "")
    if (get_task(source["task"]).name, source["algo"]) != (task, config.algo):
        raise ValueError(
            f"--init-from {config.init_from!r} is a {source['algo']} model of {source['task']},"
            f" not {config.algo} on {task}"
        )
    trained = load_model(zip_path, source, get_task(task))
    if trained.observation_space.shape != model.observation_space.shape:
        raise ValueError(
            f"--init-from {config.init_from!r} sees inputs of shape {trained.observation_space.shape}, this"
            f" run {model.observation_space.shape} (features and frame_stack must be the same)"
        )
    try:
        model.policy.load_state_dict(trained.policy.state_dict())
    except RuntimeError as error:
        first = str(error).strip().splitlines()[0]
        raise ValueError(
            f"--init-from {config.init_from!r}: its network is not this run's ({first})"
        ) from None
    normalizer = model.get_vec_normalize_env()
    prefix = "best_" if zip_path.name.startswith("best_") else ""
    statistics = directory / f"{prefix}normalization.npz"
    if normalizer is not None and statistics.is_file():
        # Kept as they are: statistics that went on learning the randomised worlds' observations
        # (noise, encoders) would move the inputs under the loaded policy (vpend-step's lost the
        # goal within 0.2 M decisions at any learning rate so); the rewards' go on.
        with np.load(statistics, allow_pickle=False) as saved:
            normalizer.obs_rms = FrozenStatistics(saved["mean"], saved["var"], float(saved["count"]))
    cost: dict[str, Any] = {"model": str(directory)}
    if "simulated_periods" in source:
        cost.update(
            simulated_periods=int(source["simulated_periods"]), cpu_seconds=float(source["cpu_seconds"])
        )
    else:  # trained before training counted its periods: its decisions' periods, its wall time
        skip = int((source.get("hyperparams") or {}).get("frame_skip", 1))
        cost.update(
            simulated_periods=int(source.get("timesteps", 0)) * skip,
            cpu_seconds=float(source.get("wall_seconds", 0.0)),
            estimated=True,
        )
    return cost


def _checkpoint_extra(model_dir: Path) -> dict[str, Any]:
    """What a caught swing-up's checkpoint needs of its run's ``config.yaml`` (its ``catch``)."""
    try:
        run = yaml.safe_load((model_dir / "config.yaml").read_text()) or {}
    except (OSError, yaml.YAMLError):
        return {}
    return {key: run[key] for key in ("catch", "controller") if key in run}


def _ship_chosen(model_dir: Path, scores) -> Any:
    """Copy the chosen checkpoint (:func:`fuzzygym.baselines.validation.choose`) to
    ``best_model.zip`` (and its normalisation to ``best_normalization.npz``)."""
    import shutil

    chosen = choose(scores)
    directory = model_dir / "checkpoints" / str(chosen.steps)
    shutil.copyfile(directory / "model.zip", model_dir / "best_model.zip")
    if (directory / "normalization.npz").is_file():
        shutil.copyfile(directory / "normalization.npz", model_dir / "best_normalization.npz")
    return chosen


def plot_training_curve(model_dir: Path, title: str) -> Path | None:
    """``<run>/training_curve.png``: EvalCallback's mean return (± one std over its episodes)
    against training steps, from the run's ``evaluations.npz``; ``None`` if nothing was
    evaluated."""
    path = model_dir / "evaluations.npz"
    if not path.is_file():
        return None
    data = np.load(path)
    steps, results = data["timesteps"], data["results"]
    if len(steps) == 0:
        return None
    from matplotlib.figure import Figure

    mean, std = results.mean(axis=1), results.std(axis=1)
    figure = Figure(figsize=(6.0, 3.6))
    ax = figure.add_subplot()
    ax.plot(steps, mean, marker="o", ms=3, label="mean evaluation return")
    ax.fill_between(steps, mean - std, mean + std, alpha=0.25, label="± one std over episodes")
    ax.set_xlabel("training steps (decisions)")
    ax.set_ylabel("episode return")
    ax.set_title(title, fontsize=10)
    ax.grid(True, lw=0.4)
    ax.legend(fontsize=8)
    figure.tight_layout()
    out = model_dir / "training_curve.png"
    figure.savefig(out, dpi=110)
    return out


def evaluate_returns(controller, seed: int, episodes: int) -> dict[str, Any]:
    """Episode returns of a controller on seeds of its own (deterministic actions)."""

    seeds = [seed + SCORE_SEED_OFFSET + k for k in range(episodes)]
    traces = [run_episode(controller, seed=s) for s in seeds]
    returns = np.array([trace.reward.sum() for trace in traces])
    return {
        "mean_return": float(returns.mean()),
        "std_return": float(returns.std()),
        "success_rate": float(np.mean([trace.success for trace in traces])),
        "seeds": seeds,
    }


def _write_config(model_dir: Path, settings: dict[str, Any]) -> None:
    text = yaml.safe_dump(_plain(settings), sort_keys=False)
    (model_dir / "config.yaml").write_text(text)


def _plain(value: Any) -> Any:
    """``value`` as YAML-safe plain data (numpy scalars -> Python numbers)."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value
