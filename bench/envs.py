"""Environment steps per second: the single and the batched environment beside Gymnasium's
Acrobot-v1, and the pymunk engine beside the analytic one."""

from __future__ import annotations

from rich.console import Console
from rich.table import Table

from fuzzygym import envs
from fuzzygym.bench.timing import rate, single_env_stepper, vector_env_stepper


def bench_envs(seconds: float, num_envs: int) -> None:
    pendubot = "fuzzygym/PendubotSwingup-v1"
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


def bench_pymunk(seconds: float) -> None:
    """The pymunk engine's steps per second beside the analytic engine's, per task."""
    table = Table(title="Pymunk engine vs analytic engine, gymnasium.make (one process, OMP_NUM_THREADS=1)")
    for column in (
        "task",
        "control period",
        "engine substeps",
        "analytic steps/s",
        "pymunk steps/s",
        "ratio",
    ):
        table.add_column(column, justify="left" if column == "task" else "right")
    for env_id in ("fuzzygym/PendubotSwingup-v1", "fuzzygym/VerticalPendulumGerber-v1"):
        task = envs.get_task(env_id)
        pymunk_task = envs.configure(task, plant="pymunk")
        analytic = rate(single_env_stepper(env_id), seconds)
        rigid = rate(single_env_stepper(env_id, plant="pymunk"), seconds)
        table.add_row(
            env_id,
            f"{task.control_period * 1000:g} ms",
            str(pymunk_task.pymunk_substeps),
            f"{analytic:,.0f}",
            f"{rigid:,.0f}",
            f"analytic {analytic / rigid:.1f}x faster",
        )
    Console(width=140).print(table)
