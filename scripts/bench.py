"""Speed, measured side by side with a reference run in the same process.

    python scripts/bench.py            # environments (the default)
    python scripts/bench.py envs --seconds 3

``envs``: environment steps per second of ``fuzzygym/PendubotSwingup-v0`` through
``gymnasium.make`` (one environment) and ``gymnasium.make_vec(..., num_envs=1024,
vectorization_mode="vector_entry_point")``, next to Gymnasium's own ``Acrobot-v1`` (a
two-link pendulum with RK4 in numpy), with the ratios. Each figure is the best of three
timed runs after a warm-up (which includes numba's compilation), with uniformly random actions
drawn afresh for every step, as an untrained policy explores.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable

os.environ.setdefault("OMP_NUM_THREADS", "1")  # one core, as the targets are stated

import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402
from rich.console import Console  # noqa: E402
from rich.table import Table  # noqa: E402

import envs  # noqa: E402,F401


def rate(step: Callable[[], int], seconds: float, repeats: int = 3) -> float:
    """Best steps per second over ``repeats`` runs of at least ``seconds`` each."""
    best = 0.0
    for _ in range(repeats):
        done, start = 0, time.perf_counter()
        while (elapsed := time.perf_counter() - start) < seconds:
            done += step()
        best = max(best, done / elapsed)
    return best


def single_env_stepper(env_id: str, chunk: int = 1000) -> Callable[[], int]:
    env = gym.make(env_id)
    env.reset(seed=0)
    env.action_space.seed(0)
    bank = [env.action_space.sample() for _ in range(chunk)]

    def run() -> int:
        for action in bank:
            _, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                env.reset()
        return chunk

    run()  # warm-up: compiles the kernels
    return run


def vector_env_stepper(env_id: str, num_envs: int, chunk: int = 20) -> Callable[[], int]:
    vec = gym.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point")
    vec.reset(seed=0)
    # Fresh uniform actions every step, as an untrained policy explores (drawn ahead of time so
    # that drawing them is not timed).
    bank = np.random.default_rng(0).uniform(-1, 1, (chunk, num_envs) + vec.single_action_space.shape)
    bank = bank.astype(np.float32)

    def run() -> int:
        for actions in bank:
            vec.step(actions)
        return chunk * num_envs

    run()
    return run


def bench_envs(seconds: float, num_envs: int) -> None:
    pendubot = "fuzzygym/PendubotSwingup-v0"
    acrobot = rate(single_env_stepper("Acrobot-v1"), seconds)
    single = rate(single_env_stepper(pendubot), seconds)
    batched = rate(vector_env_stepper(pendubot, num_envs), seconds)
    table = Table(title="Environment steps per second (one process, OMP_NUM_THREADS=1)")
    for column in ("run", "steps/s", "vs Acrobot-v1", "target"):
        table.add_column(column, justify="right" if column != "run" else "left")
    table.add_row("Acrobot-v1 (gymnasium.make)", f"{acrobot:,.0f}", "1.00x", "reference")
    table.add_row(f"{pendubot} (gymnasium.make)", f"{single:,.0f}", f"{single / acrobot:.2f}x", ">= 3x")
    table.add_row(
        f"{pendubot} (make_vec, N={num_envs})",
        f"{batched:,.0f}",
        f"{batched / acrobot:.0f}x",
        ">= 3,000,000 steps/s",
    )
    Console(width=120).print(table)


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="what")
    envs_parser = sub.add_parser("envs", help="environment steps per second (default)")
    for p in (parser, envs_parser):
        p.add_argument("--seconds", type=float, default=2.0, help="length of each timed run")
        p.add_argument("--num-envs", type=int, default=1024, help="batch size of the batched run")
    args = parser.parse_args()
    if args.seconds <= 0 or args.num_envs < 1:
        parser.error("--seconds must be > 0 and --num-envs >= 1")
    bench_envs(args.seconds, args.num_envs)


if __name__ == "__main__":
    main()
