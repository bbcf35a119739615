"""Ship a finished training run with the repository: ``models/<task>/<algo>/``.

Only what acting needs is copied — the chosen model zip, its normalisation statistics, the
configuration (which records the command, the wall time and the evaluation score) and
EvalCallback's log — not the checkpoints.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import yaml

from baselines.policy import REPO_MODELS_DIR, model_files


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
    return target
