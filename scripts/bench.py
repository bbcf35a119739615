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
import contextlib
import os
import subprocess
import sys
import time
from collections.abc import Callable, Iterator, Sequence

os.environ.setdefault("OMP_NUM_THREADS", "1")  # one core, as the targets are stated

import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402
from rich.console import Console  # noqa: E402
from rich.table import Table  # noqa: E402

from fuzzygym import envs  # noqa: E402,F401


def rate(step: Callable[[], int], seconds: float, repeats: int = 3) -> float:
    """Best steps per second over ``repeats`` runs of at least ``seconds`` each."""
    best = 0.0
    for _ in range(repeats):
        done, start = 0, time.perf_counter()
        while (elapsed := time.perf_counter() - start) < seconds:
            done += step()
        best = max(best, done / elapsed)
    return best


def single_env_stepper(env_id: str, chunk: int = 1000, **kwargs: object) -> Callable[[], int]:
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
    bank = np.random.default_rng(0).uniform(-1, 1, (chunk, num_envs) + vec.single_action_space.shape)
    bank = bank.astype(np.float32)

    def run() -> int:
        for actions in bank:
            vec.step(actions)
        return chunk * num_envs

    run()
    return run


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


def bench_train(steps: int) -> None:
    """SB3 training throughput on a fuzzygym task next to Pendulum-v1, per algorithm."""
    import torch
    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.env_util import make_vec_env as sb3_make_vec_env

    from fuzzygym.baselines.train import make_vec_env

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


# PPO at 64 copies: a rollout of 64 x 64 = 4,096 steps, 4 minibatches of 1,024, SB3's 10 epochs.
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

    from fuzzygym.baselines.train import make_vec_env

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
        for _ in range(3):
            start = time.perf_counter()
            model.collect_rollouts(model.env, callback, model.rollout_buffer, MANY_N_STEPS)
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


def bench_fuzzy(seconds: float, batch: int) -> None:
    """The 49-rule FPD: scalar calls and one batch, next to simpful and scikit-fuzzy."""
    from fuzzygym.controllers.fpd import CENTRES, RULE_TABLE
    from fuzzygym.controllers.fpd_simpful import simpful_eval, simpful_fpd
    from fuzzygym.controllers.fuzzy import GridRuleBase

    rules = GridRuleBase([CENTRES, CENTRES], RULE_TABLE)
    rng = np.random.default_rng(0)
    inputs = rng.uniform(-6, 6, (batch, 2))
    pairs = [(float(a), float(b)) for a, b in inputs[:1000]]

    def ours_scalar() -> int:
        for a, b in pairs:
            rules(a, b)
        return len(pairs)

    def ours_batch() -> int:
        rules.batch(inputs[:, 0], inputs[:, 1])
        return batch

    system = simpful_fpd()

    def simpful_scalar() -> int:
        for a, b in pairs[:50]:
            simpful_eval(system, a, b)
        return 50

    rows = [
        ("fuzzygym GridRuleBase, scalar call", rate(ours_scalar, seconds)),
        (f"fuzzygym GridRuleBase, batch of {batch:,}", rate(ours_batch, seconds)),
        ("simpful Sugeno_inference, scalar call", rate(simpful_scalar, seconds)),
    ]
    try:
        skfuzzy_step = _skfuzzy_fpd()
    except ImportError:
        rows.append(("scikit-fuzzy (not installed: pip install -e '.[bench]')", float("nan")))
    else:

        def skfuzzy_scalar() -> int:
            for a, b in pairs[:10]:
                skfuzzy_step(a, b)
            return 10

        rows.append(("scikit-fuzzy control API (Mamdani stand-in), scalar", rate(skfuzzy_scalar, seconds)))
    ours = rows[0][1]
    table = Table(title="49-rule Fuzzy-PD evaluations (one process, OMP_NUM_THREADS=1)")
    for column in ("implementation", "evaluations/s", "time per evaluation", "fuzzygym scalar is"):
        table.add_column(column, justify="left" if column == "implementation" else "right")
    for label, value in rows:
        per = f"{1e6 / value:,.2f} us" if value == value else "-"
        ratio = f"{ours / value:,.0f}x faster" if value == value and label.find("fuzzygym") < 0 else ""
        table.add_row(label, f"{value:,.0f}" if value == value else "-", per, ratio)
    Console(width=120).print(table)
    print("targets: scalar call <= 5 us; batch >= 5,000,000 evaluations/s on one core")


def _skfuzzy_fpd():
    """The same 49 rules in scikit-fuzzy's control API. It has no singleton (Sugeno) outputs,
    so each consequent is a narrow triangle and the output a centroid: a stand-in for timing,
    not a numerical match."""
    import skfuzzy as fuzz
    from skfuzzy import control as ctrl

    from fuzzygym.controllers.fpd import CENTRES, RULE_TABLE, TERMS
    from fuzzygym.controllers.fuzzy import half_sine

    universe = np.linspace(-6, 6, 241)
    qe, qcea = ctrl.Antecedent(universe, "QE"), ctrl.Antecedent(universe, "QCEA")
    qi = ctrl.Consequent(np.linspace(-6.5, 6.5, 261), "QI")
    for variable in (qe, qcea):
        for centre, term in zip(CENTRES, TERMS):
            variable[term] = half_sine(universe, centre)
    for value in sorted({float(v) for v in RULE_TABLE.ravel()}):
        qi[f"U{value:g}"] = fuzz.trimf(qi.universe, [value - 0.1, value, value + 0.1])
    rules = [
        ctrl.Rule(qe[TERMS[i]] & qcea[TERMS[j]], qi[f"U{float(RULE_TABLE[i, j]):g}"])
        for i in range(7)
        for j in range(7)
    ]
    simulation = ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules))

    def step(a: float, b: float) -> float:
        simulation.input["QE"] = a
        simulation.input["QCEA"] = b
        simulation.compute()
        return simulation.output["QI"]

    return step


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


def bench_tune(trials: int, batch: int, quick: bool) -> None:
    """The tuner's targets, each new path timed beside its reference in this run (SQLite file
    storage unless the row says otherwise).

    1. The robust study ``--task dr106-step --controller fpid --robust 16 --trials 100``: its
       episodes (every trial's parameter set in every scenario) run one by one through
       ``run_episode``, against the study's wall time asked in batches; beside it the same study
       told one trial at a time.
    2. A nominal 300-trial ``dr106-step`` ``fpid`` study: trials/s asked in batches against one at
       a time (``study.optimize``), TPE (with a constant liar in batches) and CMA-ES; for TPE, the
       batched study's time in the sampler's own calls and in its rollouts, timed in place.
    3. Two PostgreSQL workers against one, on the batched nominal study: the median of five pairs.
    4. Per storage, what Optuna's own writes cost per trial (a trivial objective), the floor under
       any study on that storage.
    """
    import tempfile
    from pathlib import Path

    import optuna
    from optuna.trial import TrialState

    from fuzzygym import controllers
    from fuzzygym.envs import get_task
    from fuzzygym.tuners import TuneConfig, rdb_batch, tune
    from fuzzygym.tuners import optuna_internals as internals
    from fuzzygym.tuners.local_postgres import local_postgres, postgres_bin
    from fuzzygym.tuners.objective import Objective, draw_scenarios
    from fuzzygym.tuners.storage import open_storage

    optuna.logging.set_verbosity(optuna.logging.ERROR)
    folder = Path(tempfile.mkdtemp(prefix="fuzzygym-bench-"))
    task = get_task("dr106-step")
    robust_trials, nominal_trials = (20, 60) if quick else (100, trials)

    def study(label: str, storage: str | None = None, **settings) -> tuple[float, optuna.Study]:
        config = TuneConfig(
            task="dr106-step",
            controller="fpid",
            storage=storage or str(folder / f"{label}.db"),
            study_name=label,
            progress=False,
            **settings,
        )
        start = time.perf_counter()
        result = tune(config)
        return time.perf_counter() - start, result

    # numba's compilation and the imports an RDB storage makes (alembic), on neither side's clock
    study("warm-up", trials=2, batch=2)
    study("warm-up-robust", trials=2, batch=2, robust=16)
    table = Table(title="Tuning: the new path beside its reference in this run (OMP_NUM_THREADS=1)")
    for column in ("what", "reference", "new", "ratio", "target"):
        table.add_column(column, justify="left" if column in ("what", "target") else "right")

    # 1. the robust study
    new_wall, robust = study("robust", trials=robust_trials, robust=16, batch=batch)
    seq_wall, _ = study("robust-sequential", trials=robust_trials, robust=16)
    scenarios = draw_scenarios(task, 16, 0)
    fixed = controllers.make("fpid", task).params
    start = time.perf_counter()
    for trial in robust.get_trials():
        ctrl = controllers.make("fpid", task, {**fixed, **trial.params})
        for scenario in scenarios:
            controllers.run_episode(ctrl, scenario.make_env(task), seed=0)
    one_by_one = time.perf_counter() - start
    episodes = 16 * len(robust.get_trials())
    table.add_row(
        f"robust study, {robust_trials} trials x 16 scenarios: {episodes} episodes one by one vs"
        f" the study in batches of {batch}",
        f"{one_by_one:.1f} s",
        f"{new_wall:.1f} s",
        f"{one_by_one / new_wall:.1f}x",
        ">= 20x",
    )
    table.add_row(
        "  the same study told one trial at a time (prunes after each scenario) vs in batches",
        f"{seq_wall:.1f} s",
        f"{new_wall:.1f} s",
        f"{seq_wall / new_wall:.1f}x",
        "",
    )

    # 2. the nominal study
    for sampler in ("tpe", "cmaes"):
        old, _ = study(f"nominal-{sampler}-1", trials=nominal_trials, sampler=sampler)
        sampling_calls = ("sample_relative", "sample_independent")
        with (
            method_clock(optuna.samplers.TPESampler, sampling_calls) as sampling,
            method_clock(Objective, ("evaluate_sets",)) as rollouts,
        ):
            new, _ = study(f"nominal-{sampler}-{batch}", trials=nominal_trials, sampler=sampler, batch=batch)
        table.add_row(
            f"nominal {nominal_trials}-trial study, {sampler}: trials/s one at a time vs in batches"
            f" of {batch}",
            f"{nominal_trials / old:.1f}/s",
            f"{nominal_trials / new:.1f}/s",
            f"{old / new:.1f}x",
            ">= 10x",
        )
        if sampler == "tpe":
            table.add_row(
                f"  TPE's own sampling in the batched study: {sampling[0]:.2f} s of its {new:.2f} s;"
                " the reference's time over that alone (no evaluation or storage could pass it)",
                f"{old:.1f} s",
                f"{sampling[0]:.2f} s",
                f"{old / sampling[0]:.1f}x",
                "",
            )
            table.add_row(
                f"  the batched study less its rollouts ({rollouts[0]:.2f} s in evaluate_sets): the"
                " reference's time over that (what no faster rollout could pass)",
                f"{old:.1f} s",
                f"{new - rollouts[0]:.2f} s",
                f"{old / (new - rollouts[0]):.1f}x",
                "",
            )
    journal_old, _ = study("journal-1", f"journal:{folder / 'j1.log'}", trials=nominal_trials)
    journal_new, _ = study("journal-b", f"journal:{folder / 'jb.log'}", trials=nominal_trials, batch=batch)
    table.add_row(
        f"  the same, tpe on Optuna's journal file: one at a time vs in batches of {batch}",
        f"{nominal_trials / journal_old:.1f}/s",
        f"{nominal_trials / journal_new:.1f}/s",
        f"{journal_old / journal_new:.1f}x",
        "",
    )

    # 3. PostgreSQL workers
    def span_rate(result: optuna.Study) -> float:
        """Finished trials per second from the first trial's start to the last one's end: the
        workers' process start (imports, numba's cache) is not the storage's doing."""
        done = [t for t in result.get_trials() if t.state in (TrialState.COMPLETE, TrialState.PRUNED)]
        first = min(t.datetime_start for t in result.get_trials() if t.datetime_start is not None)
        last = max(t.datetime_complete for t in done if t.datetime_complete is not None)
        return len(done) / (last - first).total_seconds()

    # What two processes can gain on this machine at all: two CPU-bound loops at once against
    # one alone (vCPUs shared with other tenants gave 1.07x to 3.2x here, so it is measured beside
    # each pair of studies, and the pairs are run five times: the median is the figure).
    spin = [sys.executable, "-c", "x = 0\nfor i in range(6_000_000): x += i * i % 7"]

    def ceiling() -> float:
        start = time.perf_counter()
        subprocess.run(spin, check=True)
        alone = time.perf_counter() - start
        start = time.perf_counter()
        pair = [subprocess.Popen(spin) for _ in range(2)]
        for process in pair:
            process.wait()
        return 2 * alone / (time.perf_counter() - start)

    rounds = 5
    ceilings, rates, walls = [], [], []
    if postgres_bin() is not None:
        with local_postgres() as url:
            for r in range(rounds):
                ceilings.append(ceiling())
                one_wall, one_study = study(f"pg-1-{r}", url, trials=nominal_trials, batch=batch)
                two_wall, two_study = study(f"pg-2-{r}", url, trials=nominal_trials, batch=batch, workers=2)
                rates.append((span_rate(one_study), span_rate(two_study)))
                walls.append((one_wall, two_wall))
        ratios = [two / one for one, two in rates]
        middle = sorted(range(rounds), key=lambda r: ratios[r])[rounds // 2]
        one, two = rates[middle]
        table.add_row(
            "PostgreSQL, batched nominal study: trials/s of 1 worker vs 2 (first start to last end;"
            f" the median of {rounds} pairs: {', '.join(f'{x:.2f}x' for x in ratios)})",
            f"{one:.1f}/s",
            f"{two:.1f}/s",
            f"{ratios[middle]:.2f}x",
            ">= 1.8x",
        )
        one_wall, two_wall = walls[middle]
        table.add_row(
            "  the same pair's tune() wall times (2 workers' process starts included)",
            f"{one_wall:.2f} s",
            f"{two_wall:.2f} s",
            f"{one_wall / two_wall:.2f}x",
            "",
        )
    else:
        table.add_row("PostgreSQL workers", "-", "-", "-", "server binaries not installed")
        ceilings = [ceiling() for _ in range(rounds)]
    table.add_row(
        "  this machine's ceiling: 2 CPU-bound loops at once vs 1, work done per second (beside"
        f" each pair: {', '.join(f'{x:.2f}x' for x in ceilings)})",
        "",
        "",
        f"{sorted(ceilings)[rounds // 2]:.2f}x",
        "",
    )
    Console(width=160).print(table)

    # 4. what a storage costs per trial, whatever the study does
    floor = Table(title="Optuna's own cost per trial (13 parameters, a trivial objective)")
    for column in (
        "storage",
        "study.optimize",
        "one write of a whole trial",
        "a batch of 25 reserved, written and ended together",
    ):
        floor.add_column(column, justify="left" if column == "storage" else "right")
    names = [f"x{i}" for i in range(13)]
    for label, spec in {
        "SQLite file": str(folder / "floor.db"),
        "journal file": f"journal:{folder / 'floor.log'}",
    }.items():
        storage = open_storage(spec)
        plain = optuna.create_study(storage=storage, study_name="plain")
        start = time.perf_counter()
        plain.optimize(lambda t: sum(t.suggest_float(n, 0, 1) for n in names), n_trials=30)
        per_trial = (time.perf_counter() - start) / 30
        whole = optuna.create_study(storage=storage, study_name="whole")
        distributions = {n: optuna.distributions.FloatDistribution(0, 1) for n in names}
        start = time.perf_counter()
        for _ in range(30):
            whole.add_trial(
                optuna.trial.create_trial(
                    params={n: 0.5 for n in names}, distributions=distributions, value=1.0
                )
            )
        one_write = (time.perf_counter() - start) / 30
        together = "- (journal: Optuna's calls)"
        if rdb_batch.supports(storage):
            batched = optuna.create_study(storage=storage, study_name="batched")
            template = optuna.trial.create_trial(
                state=TrialState.RUNNING, params={n: 0.5 for n in names}, distributions=distributions
            )
            start = time.perf_counter()
            for _ in range(4):
                ids = rdb_batch.reserve_running_trials(storage, internals.study_id(batched), 25, True)
                rdb_batch.fill_running_trials(storage, [i for i, _ in ids], [template] * 25)
                rdb_batch.end_trials(
                    storage,
                    [
                        rdb_batch.Ending(i, TrialState.COMPLETE, [1.0], {"metrics": {"itae": 1.0}})
                        for i, _ in ids
                    ],
                )
            together = f"{(time.perf_counter() - start) / 100 * 1000:.1f} ms"
        floor.add_row(label, f"{per_trial * 1000:.1f} ms", f"{one_write * 1000:.1f} ms", together)
    Console(width=160).print(floor)


# Before the timed runs, per task a controller that is not learned evaluated by both paths (the
# batched one on its robust suite, the episode-by-episode one on a nominal episode, both with
# robustness_v2 on a small grid): both then find their kernels in numba's cache, as they do from
# a user's second run on. After an edit of a kernel's file (or in a fresh clone) the first run
# compiles them instead, in every worker that meets them (the batched run measured 23-27 s here
# right after such edits, 17.5 s warm).
WARM_KERNELS = """
import json, sys, dataclasses
from fuzzygym.leaderboard import protocol
from fuzzygym.evaluation import realaigym_robustness as rr
suite, jobs = sys.argv[1], json.loads(sys.argv[2])
small = dataclasses.replace(rr.V2, n_var=1, repetitions=1, perturbation_repetitions=1)
seen = set()
for controller, task, params, _ in jobs:
    if task in seen or protocol.is_learned(controller):
        continue
    seen.add(task)
    protocol.evaluate_sets(controller, task, [params], suite, (0,), robustness_v2_protocol=small)
    protocol.evaluate_episodes(controller, task, params, "nominal", (0,), robustness_v2_protocol=small)
"""


def bench_leaderboard(workers: int, suite: str) -> None:
    """``scripts/leaderboard.py run-all``'s evaluations timed both ways in the same run, the same
    jobs with the same number of worker processes, each into a temporary store (no figures, no
    docs): the episode-by-episode protocol as run-all ran it before the batches
    (``run_jobs(..., reference=True)``: one job at a time, every episode through ``run_episode``)
    and run-all now (a controller's rows on a task as one batched rollout, the groups handed
    out longest first to the worker that has compiled their plant). Then whether the two stores
    give the same rows, and where the batched run's time goes: each group's seconds in its worker,
    and the numba compilation a fresh process pays before its first step on each plant."""
    import importlib.util
    import json
    import subprocess
    import sys
    import tempfile
    from pathlib import Path

    from fuzzygym.leaderboard.protocol import rows
    from fuzzygym.leaderboard.store import ResultStore

    script = Path(__file__).resolve().parent / "leaderboard.py"
    spec = importlib.util.spec_from_file_location("leaderboard_script", script)
    assert spec is not None and spec.loader is not None
    board = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(board)
    jobs = board.jobs_for_all(suite)
    warm = time.perf_counter()
    subprocess.run([sys.executable, "-c", WARM_KERNELS, suite, json.dumps(jobs)], check=True)
    print(f"warm-up (both paths' compiled kernels into numba's cache): {time.perf_counter() - warm:.1f} s")
    runs = {"episode by episode (before)": True, "batched (run-all now)": False}
    timings: dict[str, float] = {}
    tables: dict[str, list[dict]] = {}
    group_seconds: dict = {}
    load = [os.getloadavg()[0]]
    with tempfile.TemporaryDirectory(prefix="fuzzygym-bench-leaderboard-") as folder:
        for label, reference in runs.items():
            with ResultStore(Path(folder) / f"{'reference' if reference else 'batched'}.db") as store:
                start = time.perf_counter()
                seconds = board.run_jobs(jobs, store, workers, progress=False, reference=reference)
                timings[label] = time.perf_counter() - start
                tables[label] = rows(store.query())
            group_seconds.update(seconds)  # the batched run's (the reference returns none)
            load.append(os.getloadavg()[0])
    before = timings["episode by episode (before)"]
    table = Table(
        title=(
            f"scripts/leaderboard.py run-all evaluations: {len(jobs)} jobs, --suite {suite},"
            f" {workers} worker(s), OMP_NUM_THREADS=1 (no figures or docs)"
        )
    )
    for column in ("protocol", "wall time", "jobs/s", "speed vs before", "target"):
        table.add_column(column, justify="left" if column == "protocol" else "right")
    for label, wall in timings.items():
        target = "reference" if runs[label] else ">= 5x"
        table.add_row(label, f"{wall:.1f} s", f"{len(jobs) / wall:.2f}", f"{before / wall:.2f}x", target)
    Console(width=130).print(table)
    print(
        "the machine's 1-minute load average before, between and after the runs: "
        + ", ".join(f"{value:.1f}" for value in load)
        + f" ({os.cpu_count()} CPUs; other processes share them)"
    )

    def key(row: dict) -> str:
        return json.dumps({k: v for k, v in row.items() if k != "code_version"}, sort_keys=True, default=str)

    old, new = ({key(row) for row in table_rows} for table_rows in tables.values())
    differing = sorted(
        {
            (r["controller"], r["params"], r["task"])
            for r in tables["batched (run-all now)"]
            if key(r) not in old
        }
    )
    print(
        f"rows: {len(new)} batched, {len(old)} episode by episode;"
        f" {'identical' if old == new else f'{len(differing)} differ: {differing}'}"
    )
    profile = Table(title="Batched run: each group's seconds in its worker (longest first)")
    for column in ("controller", "task", "params", "worker", "seconds", "estimate"):
        profile.add_column(column, justify="right" if column in ("worker", "seconds", "estimate") else "left")
    for group, (worker, wall) in sorted(group_seconds.items(), key=lambda item: -item[1][1]):
        estimate = board.group_cost(group)
        profile.add_row(
            group[0], group[1], ", ".join(group[2]), str(worker), f"{wall:.2f}", f"{estimate:.2f}"
        )
    for worker in sorted({worker for worker, _ in group_seconds.values()}):
        mine = [wall for w, wall in group_seconds.values() if w == worker]
        profile.add_row(f"worker {worker}", f"{len(mine)} groups", "", "", f"{sum(mine):.1f}", "")
    Console(width=130).print(profile)
    probe = (
        "import time, numpy as np\n"
        "from fuzzygym.envs.core import TaskSimulator\n"
        "from fuzzygym.envs.tasks import TASKS, configure\n"
        "from fuzzygym.envs.pymunk_plants import PYMUNK_BUILDS\n"
        "seen, total = set(), 0.0\n"
        "for task in TASKS.values():\n"
        "    for engine in ('analytic', 'pymunk'):\n"
        "        key = (task.plant, engine)\n"
        "        if key in seen or (engine == 'pymunk' and task.plant not in PYMUNK_BUILDS):\n"
        "            continue\n"
        "        seen.add(key)\n"
        "        t = configure(task, plant=engine) if engine == 'pymunk' else task\n"
        "        start = time.perf_counter()\n"
        "        sim = TaskSimulator(t, 1)\n"
        "        sim.set_state(np.arange(1), np.array([t.initial_state], dtype=float))\n"
        "        sim.step(np.zeros((1, t.plant_model.n_actuated)), np.ones(1, bool))\n"
        "        total += time.perf_counter() - start\n"
        "print(f'{total:.1f} {len(seen)}')\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    compiled, kernels = done.stdout.split()
    print(
        f"numba: a fresh process compiles {kernels} plant/engine step kernels in {float(compiled):.1f} s"
        " before their first steps; every worker of both runs pays it for each plant it meets."
    )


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


if __name__ == "__main__":
    main()
