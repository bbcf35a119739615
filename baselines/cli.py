"""Train a Stable-Baselines3 policy on a task, or search its hyperparameters with Optuna.

    python scripts/train_baseline.py --task pendubot-balance --algo ppo --timesteps 200000 --seed 0
    python scripts/train_baseline.py --task dr106-step --algo sac --timesteps 20000 --n-envs 1
    python scripts/train_baseline.py --task pendubot-balance --algo ppo --optimize --trials 20 \
        --timesteps 50000
    python scripts/train_baseline.py --task pendubot-balance --algo ppo --seed 0 --publish
    python scripts/train_baseline.py --task pendubot-swingup --algo sac --catch --eval-episodes 1

A run writes runs/models/<task>/<algo>/<seed>/ (config.yaml, best_model.zip, model.zip, the
normalisation statistics, evaluations.npz, checkpoints/); a later run of the same seed goes to
<seed>_2/, <seed>_3/, ... (never over an earlier one). It prints where the model went and
its evaluation score: the mean episode return and success rate of the deterministic policy on
held-out seeds, measured through the same controller adapter the leaderboard uses.
Hyperparameters come from baselines/hyperparams/<algo>.yml (``--hyperparams`` for another
file, e.g. the one ``--optimize`` writes). ``--timesteps`` and ``--n-envs`` default to the entry.

``--optimize`` runs an Optuna study (``--trials``, each trial a training of ``--timesteps``
steps, pruned on its intermediate evaluations) on ``--storage`` (default runs/optuna.db; also
journal:file.log or postgresql://... where several workers share one study: start this command
once per worker). A killed study resumes where it stopped; the best hyperparameters are written
to runs/models/<task>/<algo>/optimize/hyperparams.yml.

``--catch`` trains RealAIGym's SAC + LQR design (the controller ``<algo>-lqr``,
fuzzygym.baselines.catch): the policy swings up and an LQR takes over inside its basin; it
trains on that closed loop, its runs go to runs/models/<task>/<algo>-lqr/<seed>/ and
``--catch --publish`` publishes the newest to models/<task>/<algo>-lqr/.

``--publish`` copies the newest finished run of ``--seed`` (its chosen model, configuration and a
batch of reference actions) to models/<task>/<algo>/, the folder shipped with the repository that
the leaderboard falls back on.

Every value is checked before anything runs (hyperparameters against the ranges SB3 works in,
the save directory, the storage); a bad one, or a training that diverges, ends with one line
``train_baseline.py: error: ...`` and exit status 2.

Loading a model zip with SB3 would unpickle data; fuzzygym's loader replaces every pickled
entry (see baselines/policy.py) and only looks in runs/models/ and models/ unless you name a path.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from fuzzygym.baselines import catch
from fuzzygym.baselines.optimize import OptimizeConfig
from fuzzygym.baselines.train import TrainCommand, TrainConfig
from fuzzygym.envs.cli_args import add_options, values


def build_parser() -> argparse.ArgumentParser:
    """The options of :class:`TrainConfig`, :class:`TrainCommand` and :class:`OptimizeConfig`,
    whose fields hold their defaults and help."""

    parser = argparse.ArgumentParser(
        prog="train_baseline.py", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_options(parser, TrainConfig, TrainCommand, OptimizeConfig)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)

    try:
        config = TrainConfig(**values(TrainConfig, args))
        task, _, timesteps, n_envs = config.resolved()  # every bad value is reported before anything runs
        # The command that reproduces this run even after the hyperparameter file's budget changes.
        config.command = (
            f"python scripts/train_baseline.py --task {task} --algo {args.algo} --seed {args.seed}"
            f" --timesteps {timesteps} --n-envs {n_envs}"
            + (f" --hyperparams {args.hyperparams_file}" if args.hyperparams_file else "")
            + config.worlds_options()
        )
        if args.optimize:
            from fuzzygym.baselines.optimize import optimize

            searched = optimize(OptimizeConfig(train=config, **values(OptimizeConfig, args)))
            print(f"study {searched.study_name!r} on {args.storage}: {searched.finished} trials finished")
            print(f"best mean return {searched.best_value:.3f} with {searched.best_params}")
            print(f"hyperparameters written to {searched.hyperparams_path}")
            return 0
        if args.catch:
            return _caught(config, args)
        if args.publish:
            from fuzzygym.baselines.publish import publish

            run = config.latest_finished_run()
            target = publish(run)
            print(f"published {run} -> {target}")
            return 0
        from fuzzygym.baselines.train import train

        result = train(config)
    except ValueError as error:
        # One line, whatever the message (a library's may span several).
        parser.exit(2, f"train_baseline.py: error: {' '.join(str(error).split())}\n")
    print(f"model: {result.model_path}")
    print(
        f"evaluation: mean return {result.mean_return:.3f} +/- {result.std_return:.3f}, "
        f"success {result.success_rate:.0%} ({config.eval_episodes} held-out episodes); "
        f"{result.timesteps} steps in {result.wall_seconds:.0f} s"
    )
    return 0


def _caught(config, args) -> int:
    """``--catch``: train (or with ``--publish`` publish) the policy of ``<algo>-lqr``."""
    import yaml

    if args.optimize:
        raise ValueError("--catch trains one run; --optimize searches the plain policy's hyperparameters")
    name = f"{config.algo}-lqr"
    if args.publish:
        from fuzzygym.baselines.policy import is_robust

        runs = Path(config.save_dir) / config.task / name
        robust = config.worlds != "nominal"
        settings = {p.parent: yaml.safe_load(p.read_text()) or {} for p in runs.glob("*/config.yaml")}
        finished = [
            d for d, s in settings.items() if s.get("status") == "finished" and is_robust(s) == robust
        ]
        if not finished:
            raise ValueError(
                f"no finished {name} run on {config.worlds} worlds under {runs}: train one with --catch first"
            )
        target = catch.publish_catch(max(finished, key=lambda p: (p / "config.yaml").stat().st_mtime))
        print(f"published -> {target}")
        return 0
    config.command += " --catch" + (f" --random-starts {args.random_starts:g}" if args.random_starts else "")
    if config.eval_episodes != 5:
        config.command += f" --eval-episodes {config.eval_episodes}"
    result = catch.train_catch(config, random_starts=args.random_starts)
    print(f"model: {result.model_path}")
    print(
        f"evaluation of {name}: mean return {result.mean_return:.3f} +/- {result.std_return:.3f}, "
        f"success {result.success_rate:.0%}; {result.timesteps} steps in {result.wall_seconds:.0f} s"
    )
    return 0
