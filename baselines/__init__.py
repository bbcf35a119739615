"""Learned baselines: Stable-Baselines3 policies trained on the benchmark's tasks.

    from fuzzygym.baselines import TrainConfig, train
    result = train(TrainConfig(task="pendubot-balance", algo="ppo", timesteps=200_000, seed=0))
    ctrl = controllers.make("ppo", "pendubot-balance", model=result.model_dir)

``train`` (:mod:`fuzzygym.baselines.train`) follows rl-baselines3-zoo's conventions: hyperparameters per
task in ``baselines/hyperparams/<algo>.yml``, EvalCallback on a separate environment,
checkpoints, the exact configuration beside the model. ``optimize`` (:mod:`fuzzygym.baselines.optimize`)
searches the hyperparameters with Optuna on the tuners' storages. ``ppo``, ``sac``, ``td3`` and
``a2c`` are controllers like any other: :func:`fuzzygym.controllers.make` imports
:mod:`fuzzygym.baselines.policy`, which registers them, the first time one is asked for (nothing
needs to import this package first); torch and SB3 load only when a policy is trained or loaded.
"""

from fuzzygym.baselines.policy import (
    ALGORITHM_CONTROLLERS,
    PolicyController,
    find_model,
    load_policy_controller,
)
from fuzzygym.baselines.train import TrainConfig, TrainResult, train

__all__ = [
    "ALGORITHM_CONTROLLERS",
    "PolicyController",
    "TrainConfig",
    "TrainResult",
    "find_model",
    "load_policy_controller",
    "train",
]
