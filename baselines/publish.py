"""Ship a finished training run with the repository: ``models/<task>/<algo>/``.

Only what acting needs is copied — the chosen model zip, its normalisation statistics, the
configuration (which records the command, the wall time and the evaluation score),
EvalCallback's log and the checkpoints' validation scores (``validation.yaml``, what the board's
one-axis comparison reads) — not the checkpoints. Beside them goes ``reference_actions.npz``
(:func:`record_reference`): observations and the torques the published controller gave for
them, the check that a loaded model still acts as it did, to a tolerance that holds on any CPU
(a closed-loop episode need not: see ``tests/test_baselines.py``).
"""

from __future__ import annotations

import platform
import shutil
from pathlib import Path

import numpy as np
import yaml

from fuzzygym.baselines.policy import (
    REPO_MODELS_DIR,
    ROBUST_SUFFIX,
    PolicyController,
    is_robust,
    load_policy_controller,
    model_files,
)
from fuzzygym.baselines.train import SCORE_SEED_OFFSET
from fuzzygym.controllers import run_episode

REFERENCE_FILE = "reference_actions.npz"


def publish(run_dir: str | Path, models_dir: Path = REPO_MODELS_DIR) -> Path:
    """Copy the run in ``run_dir`` to ``models_dir/<task>/<controller>/`` (replacing what is
    there): ``<controller>`` is the run's ``controller`` (a caught swing-up's ``sac-lqr``) or else
    its ``algo``, and ``<controller>-robust`` for a run trained on the suite's worlds."""
    zip_path, directory, config = model_files(run_dir)
    if config.get("status") != "finished":
        raise ValueError(f"run {str(run_dir)!r} has not finished (status {config.get('status')!r})")
    name = config.get("controller", config["algo"]) + (ROBUST_SUFFIX if is_robust(config) else "")
    target = models_dir / config["task"] / name
    if target.exists():
        shutil.rmtree(target)
    target.mkdir(parents=True)
    shutil.copy2(zip_path, target / zip_path.name)
    prefix = "best_" if zip_path.name.startswith("best_") else ""
    for name in (f"{prefix}normalization.npz", "evaluations.npz", "validation.yaml"):
        if (directory / name).is_file():
            shutil.copy2(directory / name, target / name)
    config["published_from"] = str(directory)
    (target / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    record_reference(target)
    write_index(models_dir)
    return target


class _Recorder:
    """A controller passing every observation it acts on to ``seen``."""

    def __init__(self, controller: PolicyController):
        self.controller, self.task = controller, controller.task
        self.seen: list[np.ndarray] = []

    def reset(self, seed: int | None = None) -> None:
        self.controller.reset(seed)

    def act(self, observation: np.ndarray) -> np.ndarray:
        self.seen.append(np.array(observation, dtype=np.float64))
        return self.controller.act(observation)


def reference_observations(
    controller: PolicyController, seed: int, visited: int = 48, random: int = 16, sequence: int = 32
) -> tuple[np.ndarray, np.ndarray]:
    """``(batch, sequence)`` of observations for :func:`record_reference`.

    ``batch``: ``visited`` observations at evenly spaced decisions of one closed-loop episode
    (seed ``seed``) and ``random`` drawn uniformly from the box those span, widened by half its
    width (states near but off the policy's path). ``sequence``: the episode's first ``sequence``
    observations in order, acted on one after another (the action repeat of ``frame_skip``).
    """

    recorder = _Recorder(controller)
    run_episode(recorder, seed=seed)
    seen = np.array(recorder.seen)
    decisions = seen[:: controller.frame_skip]
    picked = decisions[np.linspace(0, len(decisions) - 1, visited).round().astype(int)]
    low, high = seen.min(axis=0), seen.max(axis=0)
    middle, half = (low + high) / 2, np.maximum((high - low) * 0.75, 1e-3)
    drawn = np.random.default_rng(seed).uniform(middle - half, middle + half, (random, seen.shape[1]))
    return np.concatenate([picked, drawn]), seen[:sequence]


def reference_torques(controller: PolicyController, batch: np.ndarray, sequence: np.ndarray):
    """The torques of ``controller``: on each ``batch`` observation after a reset (a decision on
    each), and on ``sequence`` acted on in order after one reset."""
    decided = []
    for observation in batch:
        controller.reset()
        decided.append(controller.act(observation))
    controller.reset()
    held = [controller.act(observation) for observation in sequence]
    return np.array(decided, dtype=np.float64), np.array(held, dtype=np.float64)


def record_reference(model_dir: str | Path) -> Path:
    """``model_dir/reference_actions.npz``: the observations of :func:`reference_observations`
    (seeded with the model's score seed), the torques the model's controller gives for them,
    and the machine that recorded them."""

    _, directory, config = model_files(model_dir)

    controller = load_policy_controller(directory, config["task"], config["algo"])
    batch, sequence = reference_observations(controller, int(config["seed"]) + SCORE_SEED_OFFSET)
    decided, held = reference_torques(controller, batch, sequence)
    path = directory / REFERENCE_FILE
    np.savez(
        path,
        observations=batch,
        torques=decided,
        sequence_observations=sequence,
        sequence_torques=held,
        torque_limit=np.asarray(controller.task.torque_limit, dtype=np.float64),
        recorded_on=np.array(f"{platform.machine()} {_cpu_name()}, torch {_torch_capability()}"),
    )
    return path


def _torch_capability() -> str:
    import torch

    return f"{torch.__version__} ({torch.backends.cpu.get_cpu_capability()})"


def _cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def write_index(models_dir: Path = REPO_MODELS_DIR) -> Path:
    """``models_dir/README.md``: one line per shipped model, from the configurations beside them."""
    lines = [
        "# Shipped models",
        "",
        "Written by `scripts/train_baseline.py --publish` from each model's `config.yaml` (which also",
        "holds the hyperparameters and library versions). Evaluation: mean episode return and success",
        "rate of the deterministic policy on five held-out seeds, through the controller adapter.",
        "",
        "| task | controller | steps | frame skip | wall time | evaluation: mean return | success"
        " | command |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for config_path in sorted(models_dir.glob("*/*/config.yaml")):
        config = yaml.safe_load(config_path.read_text())
        score = config.get("evaluation", {})
        name = config.get("controller", config["algo"]) + (" (suite's worlds)" if is_robust(config) else "")
        lines.append(
            f"| `{config['task']}` | {name} | {config['timesteps']:,} "
            f"| {config['hyperparams'].get('frame_skip', 1)} | {config.get('wall_seconds', 0):.0f} s "
            f"| {score.get('mean_return', float('nan')):.3f} ± {score.get('std_return', float('nan')):.3f} "
            f"| {score.get('success_rate', float('nan')):.0%} | `{config.get('command', '')}` |"
        )
    path = models_dir / "README.md"
    path.write_text("\n".join(lines) + "\n")
    return path
