"""Stable-Baselines3 training speed on a task beside Gymnasium's Pendulum-v1, and PPO on the
batched VecEnv beside DummyVecEnv."""

from __future__ import annotations

import time

import numpy as np
from rich.console import Console
from rich.table import Table

from fuzzygym import envs  # noqa: F401
from fuzzygym.baselines.train import make_vec_env


def bench_train(steps: int) -> None:
    """SB3 training throughput on a fuzzygym task next to Pendulum-v1, per algorithm."""
    import torch
    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.env_util import make_vec_env as sb3_make_vec_env

    torch.set_num_threads(1)
    warm = make_vec_env("pendubot-balance", "trig", 1, 1, 0, None)  # numba compiles the step here
    warm.reset()
    warm.step(np.zeros((1, 1), dtype=np.float32))
    table = Table(title=f"SB3 training, environment steps per second ({steps} steps each, one thread)")
    for column in ("algorithm", "envs", "Pendulum-v1", "pendubot-balance", "ratio"):
        table.add_column(column, justify="left" if column == "algorithm" else "right")
    runs = [("PPO", PPO, 1, steps), ("PPO", PPO, 8, steps), ("SAC", SAC, 1, max(steps // 20, 300))]
    for name, algo, n_envs, budget in runs:
        rates = []
        for venv in (
            sb3_make_vec_env("Pendulum-v1", n_envs=n_envs, seed=0),
            make_vec_env("pendubot-balance", "trig", 1, n_envs, 0, {} if algo is PPO else None),
        ):
            kwargs = {"n_steps": 256} if algo is PPO else {"learning_starts": 100}
            model = algo("MlpPolicy", venv, seed=0, device="cpu", **kwargs)
            start = time.perf_counter()
            model.learn(budget)
            rates.append(budget / (time.perf_counter() - start))
        table.add_row(
            name, str(n_envs), f"{rates[0]:,.0f}", f"{rates[1]:,.0f}", f"{rates[1] / rates[0]:.2f}x"
        )
    Console(width=120).print(table)
    bench_train_batched(steps)


MANY_ENVS, MANY_N_STEPS, MANY_BATCH = 64, 64, 1024


def bench_train_batched(steps: int) -> None:
    """PPO with 64 copies: Pendulum-v1 and pendubot-balance on SB3's DummyVecEnv next to
    pendubot-balance on the batched VecEnv (:class:`fuzzygym.baselines.vec_env.BatchedVecEnv`, one
    compiled call steps every copy), in the same run. Two figures per row, each the best of three:
    ``learn`` (collection and PPO's updates), collection alone (``collect_rollouts``: the policy
    acting, the environments stepping, the rollout buffer filling; no gradient step) and the
    VecEnv's ``step`` alone (uniformly random actions, VecNormalize included where the run has it)."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env as sb3_make_vec_env

    rollout = MANY_ENVS * MANY_N_STEPS
    budget = max(steps, 2 * rollout) // rollout * rollout

    def rates(venv) -> tuple[float, float, float, float]:
        model = PPO(
            "MlpPolicy", venv, seed=0, device="cpu", n_steps=MANY_N_STEPS, batch_size=MANY_BATCH, verbose=0
        )
        model.learn(rollout)  # warm-up
        learn, collect = 0.0, 0.0
        for _ in range(3):
            start = time.perf_counter()
            model.learn(budget, reset_num_timesteps=False)
            learn = max(learn, budget / (time.perf_counter() - start))
        _, callback = model._setup_learn(rollout, reset_num_timesteps=False)
        callback.on_training_start(locals(), globals())
        model_env = model.get_env()
        assert model_env is not None
        for _ in range(3):
            start = time.perf_counter()
            model.collect_rollouts(model_env, callback, model.rollout_buffer, MANY_N_STEPS)
            collect = max(collect, rollout / (time.perf_counter() - start))
        update = 0.0  # PPO's gradient steps on one full rollout buffer, as steps per second
        for _ in range(3):
            start = time.perf_counter()
            model.train()
            update = max(update, rollout / (time.perf_counter() - start))
        bank = np.random.default_rng(0).uniform(-1, 1, (MANY_N_STEPS, MANY_ENVS, 1)).astype(np.float32)
        step = 0.0
        for _ in range(3):
            start = time.perf_counter()
            for actions in bank:
                venv.step(actions)
            step = max(step, rollout / (time.perf_counter() - start))
        venv.close()
        return learn, collect, step, update

    runs = [
        ("Pendulum-v1, DummyVecEnv", lambda: sb3_make_vec_env("Pendulum-v1", n_envs=MANY_ENVS, seed=0)),
        (
            "pendubot-balance, DummyVecEnv",
            lambda: make_vec_env("pendubot-balance", "trig", 1, MANY_ENVS, 0, {}, batched=False),
        ),
        (
            "pendubot-balance, batched VecEnv",
            lambda: make_vec_env("pendubot-balance", "trig", 1, MANY_ENVS, 0, {}, batched=True),
        ),
    ]
    results = [(label, *rates(build())) for label, build in runs]
    table = Table(
        title=(
            f"PPO, {MANY_ENVS} envs: environment steps per second (n_steps {MANY_N_STEPS}, rollout"
            f" {rollout:,}, batch_size {MANY_BATCH}, n_epochs 10, {budget:,} steps per timed learn;"
            " one thread)"
        )
    )
    for column in ("run", "learn steps/s", "collection steps/s", "VecEnv.step steps/s", "update steps/s"):
        table.add_column(column, justify="left" if column == "run" else "right")
    for label, *figures in results:
        table.add_row(label, *(f"{figure:,.0f}" for figure in figures))
    ratios = [ours / dummy for dummy, ours in zip(results[1][1:], results[2][1:])]
    table.add_row("batched / DummyVecEnv (target >= 3x)", *(f"{ratio:.2f}x" for ratio in ratios[:3]), "")
    Console(width=150).print(table)
    # learn = collection + update: even a free collection leaves the update's time.
    _, learn, _, _, update = results[1]
    print(
        f"PPO's update alone (n_epochs 10, batch_size {MANY_BATCH}) takes {learn / update:.0%} of the"
        f" DummyVecEnv run's learn time: no VecEnv can make learn faster than {update / learn:.2f}x it."
    )
