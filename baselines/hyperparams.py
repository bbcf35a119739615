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
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from fuzzygym.controllers.base import parse_error
from fuzzygym.envs.checks import integer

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
    "frame_stack",
    "action_rate",
    "catch",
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


def load(algo: str, task: str, path: str | Path | None = None, worlds: str = "nominal") -> dict[str, Any]:
    """The hyperparameters of ``algo`` on ``task``: the task's entry of ``path`` (default
    ``baselines/hyperparams/<algo>.yml``), else its ``default`` entry, checked. Training on
    other ``worlds`` (``suite``: :mod:`fuzzygym.baselines.worlds`) takes the entry
    ``<task>/<worlds>`` where the file has one."""
    if algo not in ALGORITHMS:
        raise ValueError(f"algo = {algo!r}; choose one of {list(ALGORITHMS)}")
    path = Path(path) if path is not None else HYPERPARAMS_DIR / f"{algo}.yml"
    if not path.is_file():
        raise ValueError(f"hyperparameter file {str(path)!r} does not exist")
    try:
        table = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise ValueError(
            f"hyperparameter file {str(path)!r} is not valid YAML: {parse_error(error)}"
        ) from None
    except (OSError, UnicodeDecodeError) as error:
        raise ValueError(f"hyperparameter file {str(path)!r} cannot be read: {error}") from None
    if not isinstance(table, Mapping):
        raise ValueError(f"hyperparameter file {str(path)!r} must map task names to settings")
    entry = table.get(f"{task}/{worlds}") if worlds != "nominal" else None
    entry = entry if entry is not None else table.get(task, table.get("default"))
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
    entry.setdefault("frame_stack", 1)
    if entry["policy"] != "MlpPolicy":
        raise ValueError(
            f"{where}: policy = {entry['policy']!r}; the observations are vectors: use MlpPolicy"
        )
    n_envs = entry["n_envs"]
    integer(f"{where}: n_envs", n_envs, 1)
    if "n_timesteps" in entry and not (
        isinstance(entry["n_timesteps"], (int, float)) and entry["n_timesteps"] >= 1
    ):
        raise ValueError(f"{where}: n_timesteps = {entry['n_timesteps']!r} must be a number >= 1")
    skip = entry["frame_skip"]
    integer(f"{where}: frame_skip", skip, 1)
    integer(f"{where}: frame_stack", entry["frame_stack"], 1)
    rate = entry.get("action_rate", 0.0)
    if isinstance(rate, bool) or not isinstance(rate, (int, float)) or not math.isfinite(rate) or rate < 0:
        raise ValueError(f"{where}: action_rate = {rate!r} must be a number >= 0 (a penalty per second)")
    if entry["features"] not in FEATURES:
        raise ValueError(f"{where}: features = {entry['features']!r}; choose one of {list(FEATURES)}")
    if not isinstance(entry["normalize"], (bool, Mapping)):
        raise ValueError(f"{where}: normalize = {entry['normalize']!r} must be true, false or a mapping")
    if entry.get("noise_type") not in (None, "normal", "ornstein-uhlenbeck"):
        raise ValueError(
            f"{where}: noise_type = {entry['noise_type']!r}; choose normal or ornstein-uhlenbeck"
        )
    cls = algorithm_class(algo)
    accepted = set(inspect.signature(cls.__init__).parameters) - {"self", "policy", "env"}
    unknown = sorted(set(entry) - set(RUN_KEYS) - accepted, key=str)
    if unknown:
        raise ValueError(f"{where}: unknown key(s) {unknown} for {algo.upper()}")
    for key, value in entry.items():
        if key in BOOLEANS and not isinstance(value, bool):
            raise ValueError(f"{where}: {key} = {value!r} must be true or false")
        if key in RANGES and not (key == "ent_coef" and algo == "sac" and _auto(value)):
            _check_range(where, key, value, *RANGES[key])
    if algo == "ppo" and entry.get("normalize_advantage", True) and entry.get("batch_size", 64) < 2:
        raise ValueError(
            f"{where}: batch_size = {entry['batch_size']!r}: PPO normalises the advantages of each "
            "mini-batch, which needs batch_size >= 2"
        )
    if "train_freq" in entry:
        _check_train_freq(where, entry["train_freq"])
    gradient_steps = entry.get("gradient_steps", 1)
    if (
        isinstance(gradient_steps, bool)
        or not isinstance(gradient_steps, int)
        or not (gradient_steps >= 1 or gradient_steps == -1)
    ):
        raise ValueError(f"{where}: gradient_steps = {gradient_steps!r} must be an integer >= 1 (or -1)")
    _check_policy_kwargs(where, cls, entry.get("policy_kwargs"))
    return entry


# Numbers SB3 takes, with the range it works in: (integer?, low, high, low excluded?). SB3 checks
# few of them itself (with ``assert``, or not at all: gamma 5 trains into NaN).
RANGES: dict[str, tuple[bool, float, float, bool]] = {
    "gamma": (False, 0.0, 1.0, False),
    "gae_lambda": (False, 0.0, 1.0, False),
    "learning_rate": (False, 0.0, math.inf, True),
    "n_steps": (True, 1, math.inf, False),
    "batch_size": (True, 1, math.inf, False),
    "n_epochs": (True, 1, math.inf, False),
    "clip_range": (False, 0.0, math.inf, True),
    "clip_range_vf": (False, 0.0, math.inf, True),
    "ent_coef": (False, 0.0, math.inf, False),
    "vf_coef": (False, 0.0, math.inf, False),
    "max_grad_norm": (False, 0.0, math.inf, True),
    "target_kl": (False, 0.0, math.inf, True),
    "rms_prop_eps": (False, 0.0, math.inf, True),
    "sde_sample_freq": (True, -1, math.inf, False),
    "stats_window_size": (True, 1, math.inf, False),
    "buffer_size": (True, 1, math.inf, False),
    "learning_starts": (True, 0, math.inf, False),
    "tau": (False, 0.0, 1.0, True),
    "target_update_interval": (True, 1, math.inf, False),
    "policy_delay": (True, 1, math.inf, False),
    "target_policy_noise": (False, 0.0, math.inf, False),
    "target_noise_clip": (False, 0.0, math.inf, False),
    "noise_std": (False, 0.0, math.inf, True),
}
BOOLEANS = ("use_sde", "normalize_advantage", "use_rms_prop", "optimize_memory_usage", "use_sde_at_warmup")


def _check_range(where: str, key: str, value: Any, integer: bool, low: float, high: float, open_low: bool):
    kind = "an integer" if integer else "a number"
    if value is None and key in ("clip_range_vf", "target_kl"):
        return  # SB3's "off"
    good_type = isinstance(value, int) if integer else isinstance(value, (int, float))
    if isinstance(value, bool) or not good_type or not math.isfinite(value):
        raise ValueError(f"{where}: {key} = {value!r} must be {kind} in {_interval(low, high, open_low)}")
    if value < low or value > high or (open_low and value == low):
        raise ValueError(f"{where}: {key} = {value!r} is outside {_interval(low, high, open_low)}")


def _interval(low: float, high: float, open_low: bool) -> str:
    return f"{'(' if open_low else '['}{low:g}, {'inf)' if math.isinf(high) else f'{high:g}]'}"


def _auto(value: Any) -> bool:
    """SAC's learned entropy coefficient: ``auto`` or ``auto_<initial value>``."""
    if value == "auto":
        return True
    if isinstance(value, str) and value.startswith("auto_"):
        try:
            return float(value[len("auto_") :]) > 0
        except ValueError:
            return False
    return False


def _check_train_freq(where: str, value: Any) -> None:
    steps = (
        value[0] if isinstance(value, list) and len(value) == 2 and value[1] in ("step", "episode") else value
    )
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
        raise ValueError(f"{where}: train_freq = {value!r} must be an integer >= 1 or [n, step|episode]")


def _check_policy_kwargs(where: str, cls, policy_kwargs: Any) -> None:
    if policy_kwargs is None:
        return
    if not isinstance(policy_kwargs, Mapping):
        raise ValueError(
            f"{where}: policy_kwargs = {policy_kwargs!r} must be a mapping, e.g. "
            "{net_arch: [64, 64], activation_fn: tanh}"
        )
    policy = cls.policy_aliases["MlpPolicy"]
    accepted = set(inspect.signature(policy.__init__).parameters) - {
        "self", "observation_space", "action_space", "lr_schedule"
    }  # fmt: skip
    unknown = sorted(set(policy_kwargs) - accepted, key=str)
    if unknown:
        raise ValueError(f"{where}: unknown policy_kwargs key(s) {unknown} for {cls.__name__}'s MlpPolicy")
    activation = policy_kwargs.get("activation_fn")
    if activation is not None and activation not in ACTIVATIONS:
        raise ValueError(f"{where}: activation_fn = {activation!r}; choose one of {list(ACTIVATIONS)}")
    net_arch = policy_kwargs.get("net_arch")
    layers = list(net_arch.values()) if isinstance(net_arch, Mapping) else [net_arch]
    for layer in layers:
        if net_arch is not None and not (
            isinstance(layer, list)
            and all(isinstance(n, int) and not isinstance(n, bool) and n >= 1 for n in layer)
        ):
            raise ValueError(
                f"{where}: net_arch = {net_arch!r} must be a list of layer sizes >= 1 "
                "(or a mapping of such lists, e.g. {pi: [64, 64], vf: [64, 64]})"
            )
    log_std = policy_kwargs.get("log_std_init")
    if log_std is not None and (
        isinstance(log_std, bool) or not isinstance(log_std, (int, float)) or not math.isfinite(log_std)
    ):
        raise ValueError(f"{where}: log_std_init = {log_std!r} must be a number")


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
