"""Hyperparameters per task and algorithm, as plain YAML in rl-baselines3-zoo's layout.

``baselines/hyperparams/<algo>.yml`` maps task names (and ``default``) to the algorithm's
keyword arguments plus a few keys of the run itself (:data:`RUN_KEYS`). Everything stays plain
data — numbers, strings, lists — so that a configuration can be written next to a model and
read back with ``yaml.safe_load``; :func:`algorithm_kwargs` turns the names into objects
(``activation_fn: tanh`` -> ``torch.nn.Tanh``, ``noise_type: normal`` -> an action noise) only
when an algorithm is built.
"""

from __future__ import annotations

import copy
import inspect
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

HYPERPARAMS_DIR = Path(__file__).resolve().parent / "hyperparams"
ALGORITHMS = ("ppo", "sac", "td3", "a2c")
# Keys of a hyperparameter entry that configure the run, not the SB3 algorithm.
RUN_KEYS = (
    "n_timesteps",
    "policy",
    "n_envs",
    "normalize",
    "features",
    "frame_skip",
    "noise_type",
    "noise_std",
)
FEATURES = ("raw", "trig")
ACTIVATIONS = ("tanh", "relu", "elu", "leaky_relu", "gelu")


def algorithm_class(algo: str):
    """The SB3 class of ``algo`` (imported here: torch loads only when a policy is needed)."""
    import stable_baselines3

    if algo not in ALGORITHMS:
        raise ValueError(f"algo = {algo!r}; choose one of {list(ALGORITHMS)}")
    return getattr(stable_baselines3, algo.upper())


def load(algo: str, task: str, path: str | Path | None = None) -> dict[str, Any]:
    """The hyperparameters of ``algo`` on ``task``: the task's entry of ``path`` (default
    ``baselines/hyperparams/<algo>.yml``), else its ``default`` entry, checked."""
    if algo not in ALGORITHMS:
        raise ValueError(f"algo = {algo!r}; choose one of {list(ALGORITHMS)}")
    path = Path(path) if path is not None else HYPERPARAMS_DIR / f"{algo}.yml"
    if not path.is_file():
        raise ValueError(f"hyperparameter file {str(path)!r} does not exist")
    try:
        table = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise ValueError(f"hyperparameter file {str(path)!r} is not valid YAML: {error}") from None
    if not isinstance(table, Mapping):
        raise ValueError(f"hyperparameter file {str(path)!r} must map task names to settings")
    entry = table.get(task, table.get("default"))
    if entry is None:
        raise ValueError(f"{str(path)!r} has no entry for task {task!r} and no 'default' entry")
    return check(algo, entry, where=f"{path.name}[{task}]")


def check(algo: str, entry: Any, where: str = "hyperparameters") -> dict[str, Any]:
    """``entry`` as a fresh dict, or ``ValueError`` naming the first bad key or value."""
    if not isinstance(entry, Mapping):
        raise ValueError(f"{where} must be a mapping of names to values, got {entry!r}")
    entry = copy.deepcopy(dict(entry))
    entry.setdefault("policy", "MlpPolicy")
    entry.setdefault("n_envs", 1)
    entry.setdefault("normalize", False)
    entry.setdefault("features", "raw")
    entry.setdefault("frame_skip", 1)
    if entry["policy"] != "MlpPolicy":
        raise ValueError(
            f"{where}: policy = {entry['policy']!r}; the observations are vectors: use MlpPolicy"
        )
    n_envs = entry["n_envs"]
    if isinstance(n_envs, bool) or not isinstance(n_envs, int) or n_envs < 1:
        raise ValueError(f"{where}: n_envs = {n_envs!r} must be an integer >= 1")
    if "n_timesteps" in entry and not (
        isinstance(entry["n_timesteps"], (int, float)) and entry["n_timesteps"] >= 1
    ):
        raise ValueError(f"{where}: n_timesteps = {entry['n_timesteps']!r} must be a number >= 1")
    skip = entry["frame_skip"]
    if isinstance(skip, bool) or not isinstance(skip, int) or skip < 1:
        raise ValueError(f"{where}: frame_skip = {skip!r} must be an integer >= 1")
    if entry["features"] not in FEATURES:
        raise ValueError(f"{where}: features = {entry['features']!r}; choose one of {list(FEATURES)}")
    if not isinstance(entry["normalize"], (bool, Mapping)):
        raise ValueError(f"{where}: normalize = {entry['normalize']!r} must be true, false or a mapping")
    if entry.get("noise_type") not in (None, "normal", "ornstein-uhlenbeck"):
        raise ValueError(
            f"{where}: noise_type = {entry['noise_type']!r}; choose normal or ornstein-uhlenbeck"
        )
    activation = (entry.get("policy_kwargs") or {}).get("activation_fn")
    if activation is not None and activation not in ACTIVATIONS:
        raise ValueError(f"{where}: activation_fn = {activation!r}; choose one of {list(ACTIVATIONS)}")
    accepted = set(inspect.signature(algorithm_class(algo).__init__).parameters) - {"self", "policy", "env"}
    unknown = sorted(set(entry) - set(RUN_KEYS) - accepted)
    if unknown:
        raise ValueError(f"{where}: unknown key(s) {unknown} for {algo.upper()}")
    return entry


def algorithm_kwargs(entry: Mapping[str, Any], n_actions: int) -> dict[str, Any]:
    """The keyword arguments of the SB3 constructor for a checked ``entry`` (names -> objects)."""
    import torch

    kwargs = {key: copy.deepcopy(value) for key, value in entry.items() if key not in RUN_KEYS}
    policy_kwargs = kwargs.get("policy_kwargs")
    if policy_kwargs and "activation_fn" in policy_kwargs:
        policy_kwargs["activation_fn"] = {
            "tanh": torch.nn.Tanh,
            "relu": torch.nn.ReLU,
            "elu": torch.nn.ELU,
            "leaky_relu": torch.nn.LeakyReLU,
            "gelu": torch.nn.GELU,
        }[policy_kwargs["activation_fn"]]
    if entry.get("noise_type"):
        from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise

        noise = NormalActionNoise if entry["noise_type"] == "normal" else OrnsteinUhlenbeckActionNoise
        std = float(entry.get("noise_std", 0.1))
        kwargs["action_noise"] = noise(mean=np.zeros(n_actions), sigma=std * np.ones(n_actions))
    return kwargs


def normalize_kwargs(entry: Mapping[str, Any]) -> dict[str, Any] | None:
    """VecNormalize's arguments, or ``None`` when the entry does not normalise."""
    normalize = entry.get("normalize", False)
    if normalize is False:
        return None
    return {} if normalize is True else dict(normalize)
