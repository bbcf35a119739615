"""Timing helpers of the benchmarks: a rate measured over repeats, steppers of a single and a
batched environment, a clock around a class's methods."""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable, Iterator, Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from fuzzygym import envs  # noqa: F401


def rate(step: Callable[[], int], seconds: float, repeats: int = 3) -> float:
    """Best steps per second over ``repeats`` runs of at least ``seconds`` each."""
    best = 0.0
    for _ in range(repeats):
        done, start = 0, time.perf_counter()
        while (elapsed := time.perf_counter() - start) < seconds:
            done += step()
        best = max(best, done / elapsed)
    return best


def single_env_stepper(env_id: str, chunk: int = 1000, **kwargs: Any) -> Callable[[], int]:
    env = gym.make(env_id, **kwargs)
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
    bank = np.random.default_rng(0).uniform(-1, 1, (chunk, num_envs, *(vec.single_action_space.shape or ())))
    bank = bank.astype(np.float32)

    def run() -> int:
        for actions in bank:
            vec.step(actions)
        return chunk * num_envs

    run()
    return run


@contextlib.contextmanager
def method_clock(cls: type, names: Sequence[str]) -> Iterator[list[float]]:
    """Seconds spent in ``cls``'s methods ``names`` while the block runs (``[total]``, read after
    the block): the methods timed in place, then restored."""
    total = [0.0]
    saved = {name: getattr(cls, name) for name in names}

    def timed(method: Callable) -> Callable:
        def call(*args, **kwargs):
            start = time.perf_counter()
            try:
                return method(*args, **kwargs)
            finally:
                total[0] += time.perf_counter() - start

        return call

    for name, method in saved.items():
        setattr(cls, name, timed(method))
    try:
        yield total
    finally:
        for name, method in saved.items():
            setattr(cls, name, method)
