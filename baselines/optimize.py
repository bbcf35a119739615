"""Optuna search of RL hyperparameters, pruned on the intermediate evaluations of each training.

    result = optimize(OptimizeConfig(TrainConfig(task="pendubot-balance", algo="ppo", timesteps=50_000),
                                     trials=20, storage="runs/optuna.db"))

Each trial samples hyperparameters (define-by-run: :func:`sample` is the search space, as in
rl-baselines3-zoo's samplers), trains with them for the run's budget from the task's entry in
``baselines/hyperparams/<algo>.yml``, and reports the mean return of every EvalCallback
evaluation; the median pruner stops trials that fall behind. The value is the mean return of
the last evaluation. Storage is the tuners' (:func:`fuzzygym.tuners.storage.open_storage`): an SQLite
file by default, ``journal:`` or ``postgresql://`` for several workers, each running the same
command with its own ``--worker`` number. A trial whose training fails (e.g. a diverging
loss) is recorded as failed and the study goes on; a killed study resumes when the command is
run again, until ``trials`` trials have completed or been pruned.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import optuna
import yaml

from fuzzygym.baselines import hyperparams as hp
from fuzzygym.baselines.train import TrainConfig, train
from fuzzygym.envs.checks import integer
from fuzzygym.envs.cli_args import option
from fuzzygym.envs.tasks import TASKS
from fuzzygym.tuners.storage import DEFAULT_STORAGE, open_storage

NET_ARCHS = {"small": [64, 64], "medium": [128, 128], "large": [256, 256]}


def sample(trial: optuna.Trial, algo: str, n_envs: int) -> dict[str, Any]:
    """Hyperparameters for one trial, as plain data in the layout of the YAML files."""
    net_arch = NET_ARCHS[trial.suggest_categorical("net_arch", list(NET_ARCHS))]
    activation = trial.suggest_categorical("activation_fn", ["tanh", "relu"])
    gamma = trial.suggest_categorical("gamma", [0.95, 0.98, 0.99, 0.995, 0.999])
    learning_rate = trial.suggest_float("learning_rate", 1e-5, 3e-3, log=True)
    params: dict[str, Any] = {
        "gamma": gamma,
        "learning_rate": learning_rate,
        "policy_kwargs": {"net_arch": net_arch, "activation_fn": activation},
    }
    if algo == "ppo":
        n_steps = trial.suggest_categorical("n_steps", [256, 512, 1024, 2048])
        batch_size = trial.suggest_categorical("batch_size", [64, 128, 256])
        if batch_size > n_steps * n_envs:
            raise optuna.TrialPruned(f"batch_size {batch_size} > n_steps x n_envs = {n_steps * n_envs}")
        params |= {
            "n_steps": n_steps,
            "batch_size": batch_size,
            "n_epochs": trial.suggest_categorical("n_epochs", [5, 10, 20]),
            "gae_lambda": trial.suggest_categorical("gae_lambda", [0.9, 0.95, 0.98, 0.99]),
            "clip_range": trial.suggest_categorical("clip_range", [0.1, 0.2, 0.3]),
            "ent_coef": trial.suggest_float("ent_coef", 1e-8, 1e-2, log=True),
            "max_grad_norm": trial.suggest_categorical("max_grad_norm", [0.3, 0.5, 1.0, 2.0]),
        }
    elif algo == "a2c":
        params |= {
            "n_steps": trial.suggest_categorical("n_steps", [5, 8, 16, 32]),
            "gae_lambda": trial.suggest_categorical("gae_lambda", [0.9, 0.95, 0.98, 1.0]),
            "ent_coef": trial.suggest_float("ent_coef", 1e-8, 1e-2, log=True),
        }
    else:  # sac, td3: off-policy
        train_freq = trial.suggest_categorical("train_freq", [1, 4, 8, 16])
        params |= {
            "batch_size": trial.suggest_categorical("batch_size", [64, 128, 256]),
            "buffer_size": trial.suggest_categorical("buffer_size", [10_000, 100_000]),
            "learning_starts": trial.suggest_categorical("learning_starts", [0, 1000]),
            "tau": trial.suggest_categorical("tau", [0.005, 0.01, 0.02, 0.05]),
            "train_freq": train_freq,
            "gradient_steps": train_freq,
        }
        if algo == "td3":
            params["noise_type"] = "normal"
            params["noise_std"] = trial.suggest_float("noise_std", 0.05, 0.5)
    return params


@dataclass
class OptimizeConfig:
    """A study of ``trials`` trainings configured by ``train`` (its ``timesteps`` per trial). The
    fields with help are ``scripts/train_baseline.py --optimize``'s options."""

    train: TrainConfig
    trials: int = option(20, "trials of --optimize (default: %(default)s)", type=int)
    storage: str = option(DEFAULT_STORAGE, "Optuna storage of --optimize (default: %(default)s)")
    study: str | None = option(None, "study name (default: rl-<algo>-<task>)")
    worker: int = option(0, "this worker's number in a shared study (sampler seed)", type=int)
    evaluations: int = 5  # pruning points per trial

    def study_name(self) -> str:
        return self.study or f"rl-{self.train.algo}-{self.train.resolved()[0]}"


@dataclass
class OptimizeResult:
    study_name: str
    finished: int
    best_value: float
    best_params: dict[str, Any]
    hyperparams_path: Path


def report_to_trial(trial: optuna.Trial):
    """An SB3 callback for after each evaluation: report its mean return to ``trial`` and stop
    the training when Optuna prunes it (``callback.pruned`` then says so). SB3 is imported
    here so that importing this module does not load torch."""
    from stable_baselines3.common.callbacks import BaseCallback, EvalCallback

    class ReportToTrial(BaseCallback):
        def __init__(self) -> None:
            super().__init__()
            self.evaluations = 0
            self.pruned = False

        def _on_step(self) -> bool:
            self.evaluations += 1
            # The parent is the EvalCallback this callback is attached to (callback_after_eval).
            assert isinstance(self.parent, EvalCallback)
            trial.report(float(self.parent.last_mean_reward), self.evaluations)
            self.pruned = trial.should_prune()
            return not self.pruned

    return ReportToTrial()


def next_free(base: Path) -> Path:
    """``base``, or ``base_2``, ``base_3``, ... the first that does not exist (a trial of an earlier
    study on another storage keeps its directory)."""
    path, number = base, 1
    while path.exists():
        number += 1
        path = base.with_name(f"{base.name}_{number}")
    return path


def optimize(config: OptimizeConfig) -> OptimizeResult:
    integer("trials", config.trials, 1)
    task, entry, timesteps, n_envs = config.train.resolved()
    algo = config.train.algo
    root = config.train.model_dir().parent / "optimize"
    integer("worker", config.worker, 0)
    try:
        storage = open_storage(config.storage)
    except OSError as error:  # e.g. a file path under something that is not a directory
        raise ValueError(f"cannot open storage {config.storage!r}: {error}") from None
    study = optuna.create_study(
        study_name=config.study_name(), storage=storage, direction="maximize", load_if_exists=True
    )
    # The sampler's seed moves on with the trials already stored, so that a resumed study (or
    # another worker) does not propose the points it already tried, and stays reproducible.
    study.sampler = optuna.samplers.TPESampler(
        seed=config.train.seed + 1000 * config.worker + len(study.trials), n_startup_trials=5
    )
    study.pruner = optuna.pruners.MedianPruner(n_startup_trials=3, n_warmup_steps=1)

    def objective(trial: optuna.Trial) -> float:
        # What the run pins (its overrides) stays fixed; the rest is searched.
        overrides = {**sample(trial, algo, n_envs), **config.train.overrides}
        hp.check(algo, {**entry, **overrides}, where=f"trial {trial.number}")
        trial.set_user_attr("hyperparams", overrides)
        trial.set_user_attr("worker", config.worker)
        report = report_to_trial(trial)
        run = dataclasses.replace(
            config.train,
            overrides=overrides,
            run_dir=str(next_free(root / f"trial-{trial.number}")),
            eval_freq=max(timesteps // config.evaluations, 1),
            checkpoints=0,
            score=False,
            progress=False,
        )
        result = train(run, after_eval=report)
        if report.pruned:
            raise optuna.TrialPruned(f"pruned after {report.evaluations} evaluations")
        if result.mean_return != result.mean_return:
            raise ValueError(f"trial {trial.number} finished without an evaluation")
        return result.mean_return

    done = (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.PRUNED)
    remaining = config.trials - len(study.get_trials(deepcopy=False, states=done))
    if remaining > 0:
        # n_trials bounds this process (failed trials count, so a broken setup ends); the
        # callback stops every worker of a shared study once enough trials are done.
        study.optimize(
            objective,
            n_trials=remaining,
            callbacks=[optuna.study.MaxTrialsCallback(config.trials, states=done)],
            # SB3 checks its arguments with assert; a diverging loss raises ValueError.
            catch=(ValueError, RuntimeError, FloatingPointError, AssertionError),
            show_progress_bar=config.train.progress,
        )
    finished = len(study.get_trials(deepcopy=False, states=done))
    completed = study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
    if not completed:
        raise ValueError(f"study {study.study_name!r}: no trial completed ({finished} pruned or failed)")
    best = study.best_trial
    best_entry = {**entry, **best.user_attrs["hyperparams"], "n_timesteps": timesteps, "n_envs": n_envs}
    root.mkdir(parents=True, exist_ok=True)
    path = root / "hyperparams.yml"
    header = f"# best of study {study.study_name!r} (trial {best.number}, mean return {best.value:.4g})\n"
    zoo_entry = {TASKS[task].env_id: hp.to_zoo(best_entry)}  # a file rl-zoo3 reads as it is
    path.write_text(header + yaml.safe_dump(zoo_entry, sort_keys=False))
    assert best.value is not None  # the best trial of a single-objective study is complete
    return OptimizeResult(study.study_name, finished, float(best.value), dict(best.params), path)
