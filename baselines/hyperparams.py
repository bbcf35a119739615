"""Hyperparameters per task and algorithm: rl-baselines3-zoo's files, read as plain data.

``baselines/hyperparams/<algo>.yml`` is a file of the zoo's own format: Gymnasium ids (and
``default``) map to the algorithm's keyword arguments and the zoo's run keys (``n_timesteps``,
``policy``, ``n_envs``, ``normalize``, ``frame_stack``, ``noise_type``, ``noise_std``), with
what the policy sees and how often it acts as the zoo's ``env_wrapper`` /
``vec_env_wrapper`` entries and ``policy_kwargs`` as the zoo's string, so that
``python -m rl_zoo3.train --gym-packages fuzzygym.envs -conf baselines/hyperparams/ppo.yml``
trains with the same settings. An entry ``<id>/suite`` (never an id, so the zoo never picks it)
is the one for training on the robustness suite's worlds; it may add ``catch`` (the LQR switch
of a caught swing-up, :mod:`fuzzygym.baselines.catch`), which has no zoo equivalent.

:func:`load` translates an entry into the flat form the rest of the package and every model's
``config.yaml`` use (:data:`RUN_KEYS`: ``features``, ``frame_skip``, ``action_rate`` instead of
wrappers, ``activation_fn: tanh`` instead of ``nn.Tanh``), plain data that ``yaml.safe_load``
reads back; :func:`to_zoo` is its inverse. :func:`algorithm_kwargs` turns the names into objects
only when an algorithm is built.
"""

from __future__ import annotations

import ast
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
from fuzzygym.envs.tasks import TASKS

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
# activation_fn's names here -> torch.nn's (the zoo's files write nn.Tanh).
TORCH_ACTIVATIONS = {"tanh": "Tanh", "relu": "ReLU", "elu": "ELU", "leaky_relu": "LeakyReLU", "gelu": "GELU"}
ACTIVATIONS = tuple(TORCH_ACTIVATIONS)
# The zoo's wrapper entries that stand for a flat key: (wrapper class, its argument, the key).
ENV_WRAPPERS = {
    "fuzzygym.baselines.features.PolicyFeatures": ("features", "features"),
    "fuzzygym.baselines.features.ActionRepeat": ("frame_skip", "frame_skip"),
}
VEC_ENV_WRAPPERS = {"fuzzygym.baselines.shaping.ActionRatePenalty": ("weight", "action_rate")}
FLAT_DEFAULTS = {"features": "raw", "frame_skip": 1, "action_rate": 0.0}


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
        raise ValueError(f"hyperparameter file {str(path)!r} must map Gymnasium ids to settings")
    named = sorted(str(key) for key in table if str(key).split("/")[0] in TASKS)
    if named:
        raise ValueError(
            f"hyperparameter file {str(path)!r} keys entries by task name ({named[0]!r}); rl-zoo3's "
            f"files key them by Gymnasium id: {TASKS[named[0].split('/')[0]].env_id!r}"
        )
    env_id = TASKS[task].env_id if task in TASKS else task
    key = f"{env_id}/{worlds}" if worlds != "nominal" and f"{env_id}/{worlds}" in table else env_id
    key = key if key in table else "default"
    if key not in table:
        raise ValueError(f"{str(path)!r} has no entry for {env_id!r} and no 'default' entry")
    where = f"{path.name}[{key}]"
    return check(algo, from_zoo(table[key], where), where=where)


def from_zoo(entry: Any, where: str = "hyperparameters") -> dict[str, Any]:
    """A zoo entry in the flat form (module docstring), or ``ValueError`` naming what has none."""
    if not isinstance(entry, Mapping):
        raise ValueError(f"{where} must be a mapping of names to values, got {entry!r}")
    flat: dict[str, Any] = {}
    for key, value in entry.items():
        if key in FLAT_DEFAULTS:
            wrapper = {**ENV_WRAPPERS, **VEC_ENV_WRAPPERS}
            name = next(n for n, (_, k) in wrapper.items() if k == key)
            which = "vec_env_wrapper" if name in VEC_ENV_WRAPPERS else "env_wrapper"
            raise ValueError(
                f"{where}: {key} is not a key of rl-zoo3's files; write {which}: "
                f"[{name}: {{{wrapper[name][0]}: {value!r}}}]"
            )
        if key in ("env_wrapper", "vec_env_wrapper"):
            known = ENV_WRAPPERS if key == "env_wrapper" else VEC_ENV_WRAPPERS
            for name, arguments in _wrappers(where, key, value):
                if name not in known:
                    raise ValueError(f"{where}: {key} {name!r}: fuzzygym trains with {list(known)}")
                argument, flat_key = known[name]
                if set(arguments) != {argument}:
                    raise ValueError(f"{where}: {name} takes {{{argument}: ...}}, got {arguments!r}")
                flat[flat_key] = arguments[argument]
        elif key == "policy_kwargs":
            flat[key] = _policy_kwargs(where, value)
        elif key == "normalize" and isinstance(value, str):
            flat[key] = _expression(where, key, value)
        else:
            flat[key] = copy.deepcopy(value)
    return flat


def to_zoo(entry: Mapping[str, Any]) -> dict[str, Any]:
    """The zoo entry of a flat ``entry`` (:func:`from_zoo`'s inverse; defaults left out)."""
    zoo: dict[str, Any] = {}
    wrappers = [
        {name: {argument: entry[key]}}
        for name, (argument, key) in ENV_WRAPPERS.items()
        if entry.get(key, FLAT_DEFAULTS[key]) != FLAT_DEFAULTS[key]
    ]
    for key, value in entry.items():
        if key in FLAT_DEFAULTS or (key == "frame_stack" and value == 1):
            continue
        zoo[key] = _zoo_text(value) if key == "policy_kwargs" else copy.deepcopy(value)
        if key == "normalize" and wrappers:
            zoo["env_wrapper"] = wrappers
    if wrappers and "env_wrapper" not in zoo:
        zoo["env_wrapper"] = wrappers
    rate = entry.get("action_rate", 0.0)
    if rate:
        zoo["vec_env_wrapper"] = [
            {name: {argument: rate}} for name, (argument, _) in VEC_ENV_WRAPPERS.items()
        ]
    return zoo


def _wrappers(where: str, key: str, value: Any) -> list[tuple[str, dict[str, Any]]]:
    """The zoo's wrapper entry (a name, a ``{name: kwargs}``, or a list of them) as pairs."""
    pairs: list[tuple[str, dict[str, Any]]] = []
    for item in value if isinstance(value, list) else [value]:
        if isinstance(item, str):
            pairs.append((item, {}))
        elif isinstance(item, Mapping) and len(item) == 1:
            name, arguments = next(iter(item.items()))
            if not isinstance(arguments, Mapping):
                raise ValueError(f"{where}: {key} {name!r} takes a mapping of arguments, got {arguments!r}")
            pairs.append((str(name), dict(arguments)))
        else:
            raise ValueError(f"{where}: {key} = {value!r} must be a class name or {{name: arguments}} each")
    return pairs


def _policy_kwargs(where: str, value: Any) -> Any:
    """The zoo's ``policy_kwargs`` string (``dict(net_arch=[64], activation_fn=nn.Tanh)``) as data."""
    if isinstance(value, str):
        return _expression(where, "policy_kwargs", value)
    if isinstance(value, Mapping) and "activation_fn" in value:
        raise ValueError(
            f"{where}: policy_kwargs = {dict(value)!r}: an activation is a class, which the zoo "
            'reads from its string form: policy_kwargs: "dict(activation_fn=nn.Tanh, ...)"'
        )
    return value


def _expression(where: str, key: str, text: str) -> Any:
    """The value of a zoo expression of literals, ``dict(...)`` and ``nn.<activation>``, never run."""
    try:
        tree = ast.parse(text, mode="eval").body
    except SyntaxError as error:
        raise ValueError(f"{where}: {key} = {text!r} is not a Python expression: {error.msg}") from None

    def value(node: ast.expr) -> Any:
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "dict":
            if node.args or any(keyword.arg is None for keyword in node.keywords):
                raise ValueError(f"{where}: {key} = {text!r}: write dict(name=value, ...)")
            return {keyword.arg: value(keyword.value) for keyword in node.keywords}
        if isinstance(node, ast.Dict):
            return {value(k): value(v) for k, v in zip(node.keys, node.values, strict=True) if k is not None}
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id == "nn":
            names = {torch_name: name for name, torch_name in TORCH_ACTIVATIONS.items()}
            if node.attr not in names:
                raise ValueError(
                    f"{where}: {key}: nn.{node.attr}; choose one of {['nn.' + n for n in names]}"
                )
            return names[node.attr]
        try:
            return ast.literal_eval(node)
        except ValueError:
            raise ValueError(
                f"{where}: {key} = {text!r}: {ast.unparse(node)!r} is not a number, string, list, "
                "dict(...) or nn.<activation>"
            ) from None

    return value(tree)


def _zoo_text(value: Any, activation: bool = False) -> str:
    """``value`` written as the zoo's expression (:func:`_expression` reads it back)."""
    if isinstance(value, Mapping):
        items = (f"{key}={_zoo_text(item, key == 'activation_fn')}" for key, item in value.items())
        return f"dict({', '.join(items)})"
    return f"nn.{TORCH_ACTIVATIONS[value]}" if activation else repr(value)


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
        policy_kwargs["activation_fn"] = getattr(torch.nn, TORCH_ACTIVATIONS[policy_kwargs["activation_fn"]])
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
