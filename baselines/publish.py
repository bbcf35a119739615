"""Ship a finished training run with the repository: ``models/<task>/<algo>/``.

Only what acting needs is copied — the chosen model zip, its normalisation statistics, the
configuration (which records the command, the wall time and the evaluation score) and
EvalCallback's log — not the checkpoints.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import yaml

from fuzzygym.baselines.policy import REPO_MODELS_DIR, model_files


def publish(run_dir: str | Path, models_dir: Path = REPO_MODELS_DIR) -> Path:
    """Copy the run in ``run_dir`` to ``models_dir/<task>/<algo>/`` (replacing what is there)."""
    zip_path, directory, config = model_files(run_dir)
    if config.get("status") != "finished":
        raise ValueError(f"run {str(run_dir)!r} has not finished (status {config.get('status')!r})")
    target = models_dir / config["task"] / config["algo"]
    if target.exists():
        shutil.rmtree(target)
    target.mkdir(parents=True)
    shutil.copy2(zip_path, target / zip_path.name)
    prefix = "best_" if zip_path.name.startswith("best_") else ""
    for name in (f"{prefix}normalization.npz", "evaluations.npz"):
        if (directory / name).is_file():
            shutil.copy2(directory / name, target / name)
    config["published_from"] = str(directory)
    (target / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    write_index(models_dir)
    return target


def write_index(models_dir: Path = REPO_MODELS_DIR) -> Path:
    """``models_dir/README.md``: one line per shipped model, from the configurations beside them."""
    lines = [
        "# Shipped models",
        "",
        "Written by `scripts/train_baseline.py --publish` from each model's `config.yaml` (which also",
        "holds the hyperparameters and library versions). Evaluation: mean episode return and success",
        "rate of the deterministic policy on five held-out seeds, through the controller adapter.",
        "",
        "| task | algo | steps | frame skip | wall time | evaluation: mean return | success | command |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for config_path in sorted(models_dir.glob("*/*/config.yaml")):
        config = yaml.safe_load(config_path.read_text())
        score = config.get("evaluation", {})
        lines.append(
            f"| `{config['task']}` | {config['algo']} | {config['timesteps']:,} "
            f"| {config['hyperparams'].get('frame_skip', 1)} | {config.get('wall_seconds', 0):.0f} s "
            f"| {score.get('mean_return', float('nan')):.3f} ± {score.get('std_return', float('nan')):.3f} "
            f"| {score.get('success_rate', float('nan')):.0%} | `{config.get('command', '')}` |"
        )
    path = models_dir / "README.md"
    path.write_text("\n".join(lines) + "\n")
    return path
