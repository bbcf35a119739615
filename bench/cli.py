"""Speed, measured side by side with a reference run in the same process.

    python scripts/bench.py            # environments (the default)
    python scripts/bench.py envs --seconds 3
    python scripts/bench.py fuzzy      # the 49-rule FPD next to simpful and scikit-fuzzy
    python scripts/bench.py tune       # batched studies beside one trial at a time; 2 workers vs 1
    python scripts/bench.py pymunk     # the pymunk engine next to the analytic one
    python scripts/bench.py train      # SB3 PPO and SAC training steps/s, next to Pendulum-v1

``envs``: environment steps per second of ``fuzzygym/PendubotSwingup-v1`` through
``gymnasium.make`` (one environment) and ``gymnasium.make_vec(..., num_envs=1024,
vectorization_mode="vector_entry_point")``, next to Gymnasium's own ``Acrobot-v1`` (a
two-link pendulum with RK4 in numpy), with the ratios. Each figure is the best of three
timed runs after a warm-up (which includes numba's compilation), with uniformly random actions
drawn afresh for every step, as an untrained policy explores.

``pymunk``: single-environment steps per second of ``fuzzygym/PendubotSwingup-v1`` and
``fuzzygym/VerticalPendulumGerber-v1`` on the pymunk engine (``plant="pymunk"``, its default
engine substeps) next to the analytic engine, with the ratio; timed the same way.

``train``: environment steps per second of Stable-Baselines3 training (PPO with 1 and 8
environments, SAC with 1) on ``pendubot-balance`` as ``baselines.train`` builds it (features,
VecNormalize, frame_skip 1 so that a step is one control period), next to the same algorithm on
Gymnasium's ``Pendulum-v1`` in the same run: how much of the learning time is the
environment's. Then PPO with 64 environments: Pendulum-v1 and pendubot-balance on SB3's
DummyVecEnv and pendubot-balance on the batched VecEnv (``baselines/vec_env.py``), learning and
collecting rollouts alone, with the batched / DummyVecEnv ratio. One thread
(``torch.set_num_threads(1)``).
"""

from __future__ import annotations

import argparse

from fuzzygym import envs  # noqa: F401
from fuzzygym.bench.board import bench_leaderboard
from fuzzygym.bench.envs import bench_envs, bench_pymunk
from fuzzygym.bench.fuzzy import bench_fuzzy
from fuzzygym.bench.training import bench_train
from fuzzygym.bench.tuning import bench_tune


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="what")
    envs_parser = sub.add_parser("envs", help="environment steps per second (default)")
    fuzzy_parser = sub.add_parser("fuzzy", help="fuzzy inference evaluations per second")
    tune_parser = sub.add_parser("tune", help="tuning: batched studies beside one trial at a time")
    pymunk_parser = sub.add_parser(
        "pymunk", help="pymunk engine steps per second next to the analytic engine"
    )
    train_parser = sub.add_parser("train", help="SB3 training steps per second")
    board_parser = sub.add_parser("leaderboard", help="run-all's evaluations: batched vs episode by episode")
    board_parser.add_argument("--workers", type=int, default=2, help="evaluation processes of each run")
    board_parser.add_argument(
        "--suite", default="robust", choices=("nominal", "robust"), help="run-all's suite"
    )
    train_parser.add_argument("--steps", type=int, default=8192, help="PPO steps per run (SAC: 1/20)")
    tune_parser.add_argument("--trials", type=int, default=300, help="trials of the nominal study")
    tune_parser.add_argument("--batch", type=int, default=25, help="trials asked together")
    tune_parser.add_argument("--quick", action="store_true", help="smaller studies (a smoke run)")
    for p in (parser, envs_parser, fuzzy_parser, tune_parser, pymunk_parser):
        p.add_argument("--seconds", type=float, default=2.0, help="length of each timed run")
    for p in (parser, envs_parser):
        p.add_argument("--num-envs", type=int, default=1024, help="batch size of the batched run")
    fuzzy_parser.add_argument("--batch", type=int, default=100_000, help="inputs in the batched run")
    args = parser.parse_args()
    if args.seconds <= 0:
        parser.error("--seconds must be > 0")
    if args.what == "leaderboard":
        if args.workers < 1:
            parser.error("--workers must be >= 1")
        bench_leaderboard(args.workers, args.suite)
    elif args.what == "train":
        if args.steps < 1:
            parser.error("--steps must be >= 1")
        bench_train(args.steps)
    elif args.what == "tune":
        if args.trials < 1:
            parser.error("--trials must be >= 1")
        if args.batch < 2:
            parser.error("--batch must be >= 2")
        bench_tune(args.trials, args.batch, args.quick)
    elif args.what == "pymunk":
        bench_pymunk(args.seconds)
    elif args.what == "fuzzy":
        if args.batch < 1:
            parser.error("--batch must be >= 1")
        bench_fuzzy(args.seconds, args.batch)
    else:
        if args.num_envs < 1:
            parser.error("--num-envs must be >= 1")
        bench_envs(args.seconds, args.num_envs)
