"""A trained SB3 policy as a :class:`~controllers.base.Controller`, loaded without unpickling.

    ctrl = controllers.make("ppo", "pendubot-balance")            # the trained model of the task
    ctrl = controllers.make("ppo", "pendubot-balance", model="runs/models/pendubot-balance/ppo/0")

The controller sees the same observation as every other controller, turns it into the
policy's features (:mod:`fuzzygym.baselines.features`), normalises it with the statistics saved beside
the model, and returns the deterministic action times the torque limit, so the leaderboard
runs it through the same protocol and robustness suite as the fuzzy and classical rows.

Where models are looked for. Without a ``model`` argument a controller takes, first match
wins, the newest finished run under ``runs/models/<task>/<algo>/<seed>[_<n>]/`` (your own training)
and then the model shipped in ``models/<task>/<algo>/``. Nothing else is searched: a model file
anywhere else is loaded only when its path is named explicitly.

Why loading is safe. SB3's model zip stores some entries (policy class, spaces, schedules,
buffers) as cloudpickle, which runs code when unpickled. :func:`load_model` never unpickles
them: every pickled entry is replaced through SB3's ``custom_objects`` by an object rebuilt
from the task and the plain-YAML ``config.yaml`` saved with the model; the weights are read by
``torch.load(weights_only=True)``; the normalisation statistics are a plain ``.npz``. A file that
is not such a model directory (no ``config.yaml``, not a zip, another task's or algorithm's
model, a corrupt archive) is refused with a ``ValueError`` saying why.
"""

from __future__ import annotations

import json
import weakref
import zipfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any, ClassVar, cast

import numpy as np
import yaml

from fuzzygym.baselines import hyperparams as hp
from fuzzygym.baselines.features import FeatureMap, PolicyFeatures
from fuzzygym.controllers.base import Controller, Parameter
from fuzzygym.controllers.batch import BatchController
from fuzzygym.controllers.registry import register
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import TASKS, TaskSpec, get_task
from fuzzygym.models import SHIPPED_MODELS_DIR

REPO_MODELS_DIR = SHIPPED_MODELS_DIR
RUNS_MODELS_DIR = Path("runs/models")


ROBUST_SUFFIX = "-robust"  # models/<task>/<controller>-robust/: trained on the suite's worlds


def is_robust(config: dict[str, Any]) -> bool:
    """Whether a training configuration trained on randomised worlds (``--worlds suite``)."""
    worlds = config.get("worlds") or {}
    return isinstance(worlds, dict) and worlds.get("kind", "nominal") != "nominal"


def find_model(task: str, algo: str, robust: bool = False) -> Path | None:
    """The model directory ``ppo``/``sac``/... uses on ``task`` when none is named, or ``None``:
    the newest finished run in ``runs/models/<task>/<algo>/``, else the shipped model. With
    ``robust``, of the runs trained on the suite's worlds and ``models/<task>/<algo>-robust/``;
    without, of the others and ``models/<task>/<algo>/``."""
    runs = RUNS_MODELS_DIR / task / algo
    finished = []
    if runs.is_dir():
        for config_path in runs.glob("*/config.yaml"):
            try:
                config = yaml.safe_load(config_path.read_text()) or {}
            except yaml.YAMLError:
                continue
            finished_run = isinstance(config, dict) and config.get("status") == "finished"
            if finished_run and is_robust(config) == robust:
                finished.append(config_path.parent)
    if finished:
        return max(finished, key=lambda p: (p / "config.yaml").stat().st_mtime)
    shipped = REPO_MODELS_DIR / task / (algo + ROBUST_SUFFIX if robust else algo)
    return shipped if (shipped / "config.yaml").is_file() else None


def model_files(path: str | Path) -> tuple[Path, Path, dict[str, Any]]:
    """``(zip, directory, config)`` of a model directory or of a zip inside one."""
    path = Path(path)
    if path.is_dir():
        directory = path
        config = _read_config(directory)
        zip_path = directory / str(config.get("model", "model.zip"))
    elif path.is_file():
        directory, zip_path = path.parent, path
        config = _read_config(directory)
    else:
        raise ValueError(f"model {str(path)!r} does not exist")
    if not zip_path.is_file():
        raise ValueError(f"model {str(path)!r}: {zip_path.name} is missing from {str(directory)!r}")
    return zip_path, directory, config


def _read_config(directory: Path) -> dict[str, Any]:
    config_path = directory / "config.yaml"
    if not config_path.is_file():
        raise ValueError(
            f"{str(directory)!r} is not a fuzzygym model directory: config.yaml is missing "
            "(train one with scripts/train_baseline.py)"
        )
    try:
        config = yaml.safe_load(config_path.read_text())
    except yaml.YAMLError as error:
        raise ValueError(f"{str(config_path)!r} is not valid YAML: {error}") from None
    if not isinstance(config, dict) or not {"task", "algo", "hyperparams"} <= set(config):
        raise ValueError(f"{str(config_path)!r} is not a fuzzygym training configuration")
    return config


def load_model(zip_path: Path, config: dict[str, Any], task: TaskSpec):
    """The SB3 model in ``zip_path``, every pickled entry replaced (see the module docstring)."""
    from gymnasium import spaces
    from stable_baselines3.common.buffers import ReplayBuffer, RolloutBuffer
    from stable_baselines3.common.type_aliases import TrainFreq, TrainFrequencyUnit

    algo = config["algo"]
    entry = hp.check(algo, config["hyperparams"], where=f"{zip_path.parent / 'config.yaml'}")
    try:
        with zipfile.ZipFile(zip_path) as archive:
            names = archive.namelist()
            if "data" not in names or "policy.pth" not in names:
                raise ValueError(f"model {str(zip_path)!r} is not an SB3 model archive (no data/policy.pth)")
            data = json.loads(archive.read("data"))
    except (zipfile.BadZipFile, OSError, json.JSONDecodeError, UnicodeDecodeError) as error:
        raise ValueError(f"model {str(zip_path)!r} is corrupt or not an SB3 model: {error}") from None
    n_act = task.plant_model.n_actuated
    observation_box = stacked_space(
        FeatureMap(task, entry["features"]).space(task_observation_space(task)), entry["frame_stack"]
    )
    cls = hp.algorithm_class(algo)
    kwargs = hp.algorithm_kwargs(entry, n_act)
    replacements: dict[str, Any] = {
        "policy_class": cls.policy_aliases["MlpPolicy"],
        "observation_space": observation_box,
        "action_space": spaces.Box(-1.0, 1.0, (n_act,), dtype=np.float32),
        "policy_kwargs": kwargs.get("policy_kwargs", {}),
        "lr_schedule": lambda _: 0.0,  # training state: not used by a policy that only acts
        "learning_rate": 0.0,
        "clip_range": lambda _: 0.2,
        "clip_range_vf": None,
        "rollout_buffer_class": RolloutBuffer,
        "replay_buffer_class": ReplayBuffer,
        "train_freq": TrainFreq(1, TrainFrequencyUnit.STEP),
        "action_noise": None,
        "buffer_size": 1,  # plain data, but a loaded off-policy model need not allocate its buffer
    }
    # Only the pickled entries need replacing; an unknown one becomes None (never unpickled).
    pickled = [key for key, value in data.items() if isinstance(value, dict) and ":serialized:" in value]
    custom = {key: replacements.get(key) for key in pickled}
    custom["buffer_size"] = replacements["buffer_size"]
    try:
        return cls.load(zip_path, device="cpu", custom_objects=custom)
    except (RuntimeError, KeyError, ValueError, zipfile.BadZipFile, OSError) as error:
        first = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
        raise ValueError(
            f"model {str(zip_path)!r} does not load as a {algo.upper()} policy for {task.name}: {first}"
        ) from None


class PolicyController(Controller):
    """A trained policy acting as a controller (deterministic action, torque = action x limit).

    Args:
        task: the task (its name must match the task the model was trained on).
        params: unused (a learned policy has no paper or tuned parameter set), except that a
            ``model`` entry is taken as the ``model`` argument.
        model: a model directory or a zip inside one; by default :func:`find_model`.
    """

    learned: ClassVar[bool] = True
    algo: ClassVar[str]
    supported_tasks = tuple(TASKS)
    batch_class: ClassVar[type[BatchController]]  # PolicyBatch, set below

    def __init__(
        self, task: TaskSpec | str, params: dict[str, Any] | None = None, model: str | Path | None = None
    ):
        params = dict(params or {})
        model = params.pop("model", model)
        super().__init__(task, params)
        if model is None:
            model = find_model(self.task.name, self.algo)
            if model is None:
                raise ValueError(
                    f"no trained {self.algo} model for {self.task.name}: run "
                    f"scripts/train_baseline.py --task {self.task.name} --algo {self.algo}"
                )
        zip_path, _, config = model_files(model)
        if config["algo"] != self.algo:
            raise ValueError(f"model {str(model)!r} is a {config['algo']} model, not {self.algo}")
        if get_task(config["task"]).name != self.task.name:
            raise ValueError(f"model {str(model)!r} was trained on {config['task']}, not on {self.task.name}")
        self.model_path, self.config = zip_path, config
        self.features = FeatureMap(self.task, config["hyperparams"].get("features", "raw"))
        self.frame_skip = int(config["hyperparams"].get("frame_skip", 1))
        self.frame_stack = int(config["hyperparams"].get("frame_stack", 1))
        self._held: np.ndarray | None = None
        self._since = 0
        self.model = load_model(zip_path, config, self.task)
        self.normalizer = _normalizer(zip_path, self.task, self.features.features, config)
        self.torque_limit = np.asarray(self.task.torque_limit, dtype=np.float64)
        self.width = int(np.prod(self.model.observation_space.shape))  # the policy's input, stacked
        self._stack = np.zeros(self.width, dtype=np.float32)

    @classmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        return ()

    def reset(self, seed: int | None = None) -> None:
        self.release()
        self._stack[:] = 0.0

    def release(self) -> None:
        """Decide afresh at the next action (the history of ``frame_stack`` is kept)."""
        self._held, self._since = None, 0

    def act(self, observation: np.ndarray) -> np.ndarray:
        """The policy's torque; with ``frame_skip`` k it decides every k-th call and holds it;
        with ``frame_stack`` n it sees its last n decisions' inputs (SB3's VecFrameStack: zeros
        before the episode's first)."""
        if self._held is not None and self._since < self.frame_skip:
            self._since += 1
            return self._held
        inputs = self.inputs(observation)
        if self.frame_stack > 1:
            self._stack = stack_inputs(self._stack, inputs)
            inputs = self._stack
        action, _ = self.model.predict(inputs, deterministic=True)
        self._held = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0) * self.torque_limit
        self._since = 1
        return self._held

    def inputs(self, observations: np.ndarray) -> np.ndarray:
        """The network's inputs of one decision, before stacking: the features, normalised."""
        features = self.features(observations)
        if self.normalizer is not None:
            features = self.normalizer.normalize_obs(features)
        return features

    def decide(self, inputs: np.ndarray) -> np.ndarray:
        """The policy's torques ``(N, n_actuated)`` for network inputs ``(N, width)`` (of
        :meth:`inputs`, stacked where the policy stacks them), every row deciding now: row ``i``
        is, to the bit, what :meth:`act` decides on ``inputs[i]``, the network run once for all
        rows (:func:`batch_predict`)."""
        return np.clip(batch_predict(self.model, inputs), -1.0, 1.0) * self.torque_limit


def stack_inputs(stack: np.ndarray, inputs: np.ndarray) -> np.ndarray:
    """The history ``stack`` (``(..., n_stack * width)``, oldest first) with ``inputs``
    (``(..., width)``) appended and the oldest dropped, as SB3's ``StackedObservations``."""
    width = inputs.shape[-1]
    stack = np.roll(stack, -width, axis=-1)
    stack[..., -width:] = inputs
    return stack


def stacked_space(space, n_stack: int):
    """The observation space of ``n_stack`` stacked ``space`` s (VecFrameStack's, last axis)."""
    from gymnasium import spaces

    if n_stack == 1:
        return space
    low, high = np.tile(space.low, n_stack), np.tile(space.high, n_stack)
    return spaces.Box(low=low, high=high, dtype=space.dtype)


# The shapes of torch's matrix products that ``baddbmm`` hands, one matrix of the batch at a time,
# to the ``addmm`` a single row's ``nn.Linear`` calls (torch 2.x splits a batched product along the
# batch when each product has at least this many multiply-adds, and below it sums in a loop of its
# own; see ``bmm_out_or_baddbmm_`` in ATen's LinearAlgebra.cpp).
ROWWISE_MIN_PRODUCT = 400


def rowwise_linear(layer: Any, x: Any) -> Any:
    """``layer(x[i : i + 1])`` for every row ``i`` of ``x`` ``(N, in)``, to the bit, as ``(N, out)``.

    ``layer(x)`` on the whole batch is one matrix product whose kernel sums in another order than
    the product of one row does (a few float32 ulps apart). A batched product of ``N`` one-row
    matrices, ``baddbmm``, is one ``addmm`` per row: the single row's own call, without N trips
    through Python. A product too small for torch to split that way is made big enough with
    outputs of zero weight where it has many outputs (a first layer of 4 inputs x 64: the kernel
    that sums each of 64 outputs sums each of 100 the same way), and is called row by row where
    it has few (an output layer of 64 inputs x 1: one output takes another kernel than several)."""
    import torch

    weight_t, bias = layer.weight.t(), layer.bias
    n, (k, m) = x.shape[0], weight_t.shape
    if bias is None:
        bias = torch.zeros(m, dtype=weight_t.dtype)
    if k * m < ROWWISE_MIN_PRODUCT and m < WIDE_OUTPUTS:
        return torch.cat([torch.addmm(bias, row, weight_t) for row in x.unsqueeze(1)])
    if k * m < ROWWISE_MIN_PRODUCT:
        weight_t, bias = _widened(layer, weight_t, bias)
    wide = weight_t.shape[1]
    out = torch.baddbmm(bias.expand(n, 1, wide), x.unsqueeze(1), weight_t.expand(n, k, wide)).squeeze(1)
    return out[:, :m] if wide > m else out


WIDE_OUTPUTS = 16  # outputs from which a product's kernel is the same for more outputs (measured)
_WIDENED: weakref.WeakKeyDictionary[Any, tuple[int, int, Any, Any]] = weakref.WeakKeyDictionary()


def _widened(layer: Any, weight_t: Any, bias: Any) -> tuple[Any, Any]:
    """``layer``'s transposed weights and bias with zero outputs appended up to
    :data:`ROWWISE_MIN_PRODUCT` multiply-adds per row; kept until the layer's weights change."""
    import torch

    versions = (layer.weight._version, -1 if layer.bias is None else layer.bias._version)
    kept = _WIDENED.get(layer)
    if kept is None or kept[:2] != versions:
        k, m = weight_t.shape
        wide = -(-ROWWISE_MIN_PRODUCT // k)
        padded_weight = torch.zeros(wide, k, dtype=weight_t.dtype)  # laid out as nn.Linear's weight
        padded_weight[:m] = layer.weight
        padded_bias = torch.zeros(wide, dtype=bias.dtype)
        padded_bias[:m] = bias
        kept = (*versions, padded_weight.t(), padded_bias)
        _WIDENED[layer] = kept
    return kept[2], kept[3]


def _rowwise_elementwise(module: Any, x: Any) -> Any:
    """An elementwise activation on every row as on one row alone. torch runs such an op in
    vector registers over 16 (AVX2) or 32 (AVX-512) elements at a time and the rest of a tensor
    one element at a time, and the two may round differently (``tanh``): rows whose width is a
    multiple of 64 go through the vector path whole either way; rows narrower than 16 go through
    the scalar path alone, which a strided view of the batch forces for all of them."""
    import torch

    width = x.shape[1]
    if width % 64 == 0:
        return module(x)
    if width < 16:
        spread = torch.empty(x.shape[0], 2 * width, dtype=x.dtype)[:, ::2]
        spread.copy_(x)
        return module(spread).contiguous()
    return torch.cat([module(row) for row in x.unsqueeze(1)])


def _rowwise_sequential(modules: Any, x: Any) -> Any:
    from torch import nn

    for module in modules:
        if isinstance(module, nn.Linear):
            x = rowwise_linear(module, x)
        elif isinstance(module, (nn.Tanh, nn.ReLU, nn.ELU, nn.LeakyReLU, nn.Sigmoid, nn.Identity)):
            x = _rowwise_elementwise(module, x)
        else:
            raise _NotRowwise(f"{type(module).__name__} in the network")
    return x


class _NotRowwise(Exception):
    """A policy :func:`_rowwise_actions` does not know how to run row for row."""


def _rowwise_actions(policy: Any, obs: Any) -> Any:
    """The deterministic actions of SB3 ``policy`` for the float32 rows ``obs``, each row as
    ``policy._predict`` computes it for that row alone: the MLP policies of PPO and A2C (the
    Gaussian's mean), SAC (tanh of the squashed Gaussian's mean) and TD3 (its actor)."""
    import torch
    from stable_baselines3.common.distributions import DiagGaussianDistribution
    from stable_baselines3.common.policies import ActorCriticPolicy
    from stable_baselines3.common.torch_layers import FlattenExtractor

    if isinstance(policy, ActorCriticPolicy):
        extractor = policy.pi_features_extractor
        if not isinstance(extractor, FlattenExtractor) or not isinstance(
            policy.action_dist, DiagGaussianDistribution
        ):
            raise _NotRowwise("not an MLP policy with a Gaussian action")
        latent = _rowwise_sequential(policy.mlp_extractor.policy_net, extractor(obs))
        return rowwise_linear(policy.action_net, latent)
    actor = getattr(policy, "actor", None)
    if actor is None or not isinstance(actor.features_extractor, FlattenExtractor):
        raise _NotRowwise(f"{type(policy).__name__}")
    features = actor.features_extractor(obs)
    if hasattr(actor, "latent_pi"):  # SAC: tanh of the mean of the squashed Gaussian
        if getattr(actor, "use_sde", False):
            raise _NotRowwise("gSDE")
        mean = rowwise_linear(actor.mu, _rowwise_sequential(actor.latent_pi, features))
        return _rowwise_elementwise(torch.nn.Tanh(), mean)
    return _rowwise_sequential(actor.mu, features)  # TD3: the actor's MLP, tanh last


def batch_predict(model: Any, observations: np.ndarray) -> np.ndarray:
    """``model.predict(observations[i], deterministic=True)[0]`` for every row ``i``, to the bit,
    as one array ``(N, n_actions)``, the network run once for all rows where it can be.

    Why not ``model.predict(observations)``: a whole batch through ``nn.Linear`` is one matrix
    product that sums in another order than a single row's (measured on the shipped models: a few
    float32 ulps per action; over an episode the closed loops make up to a few percent of that in
    their metrics, see ``tests/test_batch_learned.py``). The rows are run as
    :func:`rowwise_linear` runs them instead. The first call for a model checks the row-wise
    forward on probe rows against ``model.predict`` row by row; a model whose row-wise forward
    is not its single forward to the bit there (a policy of another kind, another torch) acts
    row by row through ``model.predict``, as N single controllers would."""
    obs = np.asarray(observations)
    rowwise = _rowwise_checked(model)
    if not rowwise:
        return np.stack([model.predict(row, deterministic=True)[0] for row in obs])
    return _predict_rows(model, obs)


def _predict_rows(model: Any, obs: np.ndarray) -> np.ndarray:
    """What ``policy.predict`` does around ``_predict`` (tensor, no gradient, reshape, unscale
    or clip), with :func:`_rowwise_actions` in place of ``_predict``."""
    import torch
    from gymnasium import spaces

    policy = model.policy
    if policy.training:
        policy.set_training_mode(False)
    with torch.no_grad():
        tensor = torch.as_tensor(np.asarray(obs)).float()  # preprocess_obs of a Box: .float()
        actions = _rowwise_actions(policy, tensor).cpu().numpy()
    actions = actions.reshape((-1, *policy.action_space.shape))
    if isinstance(policy.action_space, spaces.Box):
        if policy.squash_output:
            return policy.unscale_action(actions)
        return np.clip(actions, policy.action_space.low, policy.action_space.high)
    return actions


_ROWWISE: weakref.WeakKeyDictionary[Any, bool] = weakref.WeakKeyDictionary()
PROBE_ROWS = (1, 3, 17)  # batch sizes of the check: one row, a few, more than the vector width


def _rowwise_checked(model: Any) -> bool:
    """Whether :func:`_predict_rows` is ``model.predict`` row by row, to the bit, on probe rows
    (standard-normal inputs of the observation space's shape, fixed seed); decided once per model."""
    verdict = _ROWWISE.get(model)
    if verdict is None:
        shape = model.observation_space.shape
        probe = np.random.default_rng(0).standard_normal((max(PROBE_ROWS), *shape)).astype(np.float32)
        try:
            single = np.stack([model.predict(row, deterministic=True)[0] for row in probe])
            verdict = all(np.array_equal(_predict_rows(model, probe[:n]), single[:n]) for n in PROBE_ROWS)
        except _NotRowwise:
            verdict = False
        _ROWWISE[model] = verdict
    return verdict


class PolicyBatch(BatchController):
    """:class:`PolicyController` on N copies: per decision one forward of the network for every
    copy that decides (:meth:`PolicyController.decide`: the same features and normalisation per
    row, deterministic actions), each copy's action repeat in arrays (``held``, ``since``,
    ``holding``). Copies of different models (a ``model`` per parameter set) are one forward
    per model.

    Each copy acts, to the bit, as its single controller would (:func:`batch_predict`), so a
    batched episode is the episode of :func:`~fuzzygym.controllers.adapter.run_episode` (test).
    """

    per_copy: ClassVar[tuple[str, ...]] = ("policy_index", "frame_skip", "held", "since", "holding", "stacks")

    def __init__(self, singles: Sequence[Controller]):
        super().__init__(singles)
        policies = [self.policy_of(single) for single in self.singles]
        distinct: dict[int, int] = {}
        self.policies: list[PolicyController] = []
        index = []
        for policy in policies:  # one network per loaded model (copies of one single share it)
            if id(policy.model) not in distinct:
                distinct[id(policy.model)] = len(self.policies)
                self.policies.append(policy)
            index.append(distinct[id(policy.model)])
        self.policy_index = np.array(index, dtype=np.int64)
        self.frame_skip = np.array([policy.frame_skip for policy in policies], dtype=np.int64)
        self.torque_limit = np.asarray(self.task.torque_limit, dtype=np.float64)
        self.reset()

    @staticmethod
    def policy_of(single: Controller) -> PolicyController:
        """The :class:`PolicyController` that acts for ``single``."""
        return cast(PolicyController, single)

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        self.held = np.zeros((self.n, self.task.plant_model.n_actuated))
        self.since = np.zeros(self.n, dtype=np.int64)
        self.holding = np.zeros(self.n, dtype=np.bool_)
        self.stacks = np.zeros((self.n, max(policy.width for policy in self.policies)), dtype=np.float32)

    def act(self, observations: np.ndarray) -> np.ndarray:
        return self.policy_act(observations, np.arange(self.n))

    def policy_act(self, observations: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """:meth:`PolicyController.act` of the copies ``rows`` (their action repeat advances;
        the other copies' does not): torques ``(len(rows), n_actuated)``."""
        deciding = ~self.holding[rows] | (self.since[rows] >= self.frame_skip[rows])
        self.since[rows[~deciding]] += 1
        decide = rows[deciding]
        if decide.size:
            obs = np.asarray(observations)
            for k, policy in enumerate(self.policies):
                which = decide if len(self.policies) == 1 else decide[self.policy_index[decide] == k]
                if which.size:
                    inputs = policy.inputs(obs[which])
                    if policy.frame_stack > 1:
                        width = policy.width
                        self.stacks[which, :width] = stack_inputs(self.stacks[which, :width], inputs)
                        inputs = self.stacks[which, :width]
                    self.held[which] = policy.decide(inputs)
            self.since[decide] = 1
            self.holding[decide] = True
        return self.held[rows]

    def release_policy(self, rows: np.ndarray) -> None:
        """The copies ``rows`` decide afresh at their next action (as :meth:`PolicyController.reset`)."""
        self.holding[rows] = False
        self.since[rows] = 0


PolicyController.batch_class = PolicyBatch


def task_observation_space(task: TaskSpec):

    return FuzzyGymEnv(task).observation_space


def _normalizer(zip_path: Path, task: TaskSpec, features: str, config: dict[str, Any]):
    """A frozen VecNormalize holding the statistics saved for this model (the ``best_`` ones for
    ``best_model.zip``), or ``None`` when the model was trained without normalisation.

    Whether it was is what ``config.yaml`` says (``normalize``); a model that was normalised but
    lacks its statistics, or has statistics it was not trained with, is refused: acting on
    unnormalised inputs would give a different (and much worse) policy without any error.
    """
    from stable_baselines3.common.running_mean_std import RunningMeanStd
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    prefix = "best_" if zip_path.name.startswith("best_") else ""
    path = zip_path.parent / f"{prefix}normalization.npz"
    normalized = hp.normalize_kwargs(config["hyperparams"]) is not None
    if normalized != path.is_file():
        said = "normalize: true" if normalized else "normalize: false"
        state = "is missing" if normalized else "is there"
        raise ValueError(
            f"model {str(zip_path)!r}: its config.yaml says {said} but {path.name} {state}; "
            "copy the model directory whole (scripts/train_baseline.py --publish does)"
        )
    if not normalized:
        return None
    try:
        with np.load(path, allow_pickle=False) as stats:
            mean, var, count = stats["mean"], stats["var"], float(stats["count"])
            clip_obs, epsilon = float(stats["clip_obs"]), float(stats["epsilon"])
    except (OSError, ValueError, KeyError) as error:
        raise ValueError(f"normalisation statistics {str(path)!r} are unreadable: {error}") from None
    venv = DummyVecEnv([lambda: PolicyFeatures(FuzzyGymEnv(task), features)])
    if mean.shape != venv.observation_space.shape:
        raise ValueError(
            f"{str(path)!r} holds statistics of shape {mean.shape}, not {venv.observation_space.shape}"
        )
    normalizer = VecNormalize(venv, training=False, norm_reward=False, clip_obs=clip_obs, epsilon=epsilon)
    # A Box observation space has one RunningMeanStd; SB3 declares obs_rms as a Dict space's dict.
    obs_rms = cast(RunningMeanStd, normalizer.obs_rms)
    obs_rms.mean, obs_rms.var, obs_rms.count = mean, var, count
    return normalizer


def load_policy_controller(model: str | Path, task: str, algo: str) -> PolicyController:
    return ALGORITHM_CONTROLLERS[algo](task, model=model)


ALGORITHM_CONTROLLERS: dict[str, type[PolicyController]] = {}
for _algo in hp.ALGORITHMS:
    ALGORITHM_CONTROLLERS[_algo] = register(
        type(
            f"{_algo.upper()}Policy",
            (PolicyController,),
            {
                "name": _algo,
                "algo": _algo,
                "__doc__": f"A trained SB3 {_algo.upper()} policy as a controller.",
            },
        )
    )
