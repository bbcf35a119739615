"""Seed 002's fuzzy Pendubot controller on the RealAIGym boards' tasks (its scaled defaults, its
LQR-derived balancing in the seed's form, the smooth hand-over and the rate limit, its batch),
the tuner's ``v1`` / ``v2`` board objectives, and the shipped tuned sets with the re-check in
the reference's simulation (scripts/realaigym_recheck.py)."""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from fuzzygym import controllers
from fuzzygym.controllers.batch import make_batch
from fuzzygym.controllers.lqr import PlantModel, goal_state, linearize_task, lqr_gain
from fuzzygym.controllers.pendubot_fuzzy import derived_balance_gains, handover_weight
from fuzzygym.controllers.rollout import run_batch
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.plants.pendubot import PendubotParams
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import realaigym, realaigym_robustness
from fuzzygym.tuners import TuneConfig, objective, tune
from fuzzygym.tuners.objective import Constraint, Cost, evaluate, evaluate_many, known_metrics

ROOT = Path(__file__).resolve().parent.parent
A0, C1 = "realaigym-pendubot-a0", "realaigym-pendubot"
BOARD = {A0: "v1", C1: "v2"}
TASKS = (A0, C1)


def tuned(task: str) -> dict[str, float]:
    return yaml.safe_load((ROOT / "tuned" / task / "pendubot-fuzzy.yaml").read_text())["params"]


def episode(task: str, params=None):
    spec = get_task(task)
    return controllers.run_episode(
        controllers.make("pendubot-fuzzy", spec, params), FuzzyGymEnv(spec), seed=0
    )


def board_score(task: str, trace) -> float:
    return realaigym.scores(trace, get_task(task).plant_params())[f"score_{BOARD[task]}"]


# --- the controller on the RealAIGym plant ---------------------------------------------------


@pytest.mark.parametrize("task", TASKS)
def test_defaults_are_the_seeds_numbers_scaled_to_the_plant(task):
    """G by the ratio of the stretched arm's gravity torques, the rate gains by the ratio of its
    time scales sqrt(inertia / torque), the catch torque by the torque limits; no hand-over."""
    p, s = get_task(task).plant_params(), PendubotParams()
    torque = p.g * (p.m1 * p.r1 + p.m2 * p.l1 + p.m2 * p.r2)
    inertia = p.I1 + p.I2 + p.m2 * p.l1**2 + 2 * p.m2 * p.l1 * p.r2
    seed_torque, seed_inertia = s.g * (s.theta4 + s.theta5), s.theta1 + s.theta2 + 2 * s.theta3
    time = math.sqrt(inertia / torque * seed_torque / seed_inertia)
    space = {q.name: q for q in controllers.get_controller("pendubot-fuzzy").parameter_space(get_task(task))}
    assert space["G"].default == pytest.approx(33.0 * torque / seed_torque, rel=1e-12)
    assert space["k2"].default == pytest.approx(0.167 * time, rel=1e-12)
    assert space["k4"].default == pytest.approx(0.1 * time, rel=1e-12)
    assert space["catch_torque"].default == pytest.approx(6.0 * 6.0 / 9.95, rel=1e-12)
    assert (space["k1"].default, space["mu1"].default, space["lam"].default) == (1.0, 0.5, 0.7)
    assert space["handover"].default == space["torque_rate"].default == 0.0  # the seed's hard switch
    # measured: the RealAIGym arms are 1.69 (A.0) and 1.43 (C.1) times the seed's gravity torque
    # (N m against V) and about 1.4 times slower
    ratio = {A0: (1.694, 1.393), C1: (1.435, 1.408)}[task]
    assert (torque / seed_torque, time) == pytest.approx(ratio, abs=1e-3)
    assert not {"kp1", "kd1", "kp2", "kd2", "lambda_b"} & set(space)  # derived, not tuned directly


@pytest.mark.parametrize("task", TASKS)
@pytest.mark.parametrize("weights", [(1.0, 1.0, 1.0, 1.0), (30.0, 0.5, 2.0, 0.05)])
def test_balancing_is_the_lqr_written_in_the_seeds_form(task, weights):
    spec = get_task(task)
    names = ("lqr_q1", "lqr_q2", "lqr_dq1", "lqr_dq2")
    ctrl = controllers.make("pendubot-fuzzy", spec, dict(zip(names, weights)))
    a, b, u0 = linearize_task(spec, goal_state(spec))  # the LQR module's own path to the gain
    k, _ = lqr_gain(a, b, np.diag(weights), np.eye(1))
    assert abs(u0[0]) < 1e-9
    np.testing.assert_allclose(ctrl.K, k, rtol=1e-9)
    assert np.all(np.linalg.eigvals(a - b @ k).real < 0)
    # the seed's law (5.1) with the derived gains, linearised at the top by finite differences of
    # the controller's own torque, is u = -K dx
    ctrl.mode = "balance"
    top = goal_state(spec)
    gain = np.empty(4)
    for j in range(4):
        step = np.zeros(4)
        step[j] = 1e-7
        plus = ctrl.act(np.concatenate([top + step, top]))[0]
        minus = ctrl.act(np.concatenate([top - step, top]))[0]
        gain[j] = (plus - minus) / 2e-7
    np.testing.assert_allclose(gain, -k[0], rtol=1e-5)
    assert (ctrl.kp1, ctrl.kd1, ctrl.kp2, ctrl.kd2) == derived_balance_gains(ctrl.K, 0.75)
    assert derived_balance_gains(ctrl.K, 0.75) == pytest.approx(derived_balance_gains(k, 0.75), rel=1e-9)
    with pytest.raises(ValueError, match=re.escape("lambda_b = 1.0 must lie strictly between 0 and 1")):
        derived_balance_gains(k, 1.0)


def test_the_swingup_reads_the_state_in_the_seeds_angles():
    # hanging at rest, RealAIGym (0, 0) is the seed's (-pi/2, 0): se = ee = pi, no rates
    obs = np.array([0.0, 0.0, 0.0, 0.0, math.pi, 0.0, 0.0, 0.0], dtype=np.float32)
    ctrl = controllers.make("pendubot-fuzzy", C1, {"G": 4.0})
    assert ctrl.act(obs)[0] == pytest.approx(4.0 * (0.7 * 0.5 + 0.3 * 0.5) * math.tanh(math.pi), rel=1e-12)
    obs[0] += 2 * math.pi  # a turn further round: the same torque
    ctrl.reset()
    assert ctrl.act(obs)[0] == pytest.approx(4.0 * 0.5 * math.tanh(math.pi), rel=1e-6)
    # the default G, the seed's 33 V scaled to 47 N m, saturates at the task's 6 N m
    assert controllers.make("pendubot-fuzzy", C1).act(obs)[0] == 6.0
    # on the seed's own Pendubot nothing is limited in the controller (the task clips)
    assert controllers.make("pendubot-fuzzy", "pendubot-swingup").limit is None


def test_torque_keeps_to_the_limit_and_the_rate_limit():
    rng = np.random.default_rng(0)
    ctrl = controllers.make("pendubot-fuzzy", C1, {"G": 40.0, "torque_rate": 50.0})
    free = controllers.make("pendubot-fuzzy", C1, {"G": 40.0})
    obs = np.zeros((200, 8))
    obs[:, :4] = rng.normal(0.0, [2.0, 2.0, 8.0, 8.0], (200, 4))
    taus = np.array([ctrl.act(row)[0] for row in obs])
    assert taus[0] == free.act(obs[0])[0]  # the first torque is not rate-limited
    assert np.abs(taus).max() <= 6.0
    assert np.abs(np.diff(taus)).max() <= 50.0 * 0.002 * (1 + 1e-12)
    assert np.abs(np.diff(taus)).max() == pytest.approx(0.1)  # and it binds on random states


def test_the_handover_blends_swingup_into_balancing_over_its_window():
    """Caught at the first sample (inside the catch region), the torque starts as the swing-up's
    and reaches the balancing law's after ``handover`` s along 3 s^2 - 2 s^3; with 0 it jumps."""
    obs = np.array([math.pi - 0.05, 0.08, 0.3, -0.4, math.pi, 0.0, 0.0, 0.0])
    common = {"G": 3.0, "catch_q1": 0.2, "catch_q2": 0.3, "catch_torque": 6.0}
    never = controllers.make("pendubot-fuzzy", C1, {**common, "catch_q1": 0.01})
    switch = controllers.make("pendubot-fuzzy", C1, common)
    blend = controllers.make("pendubot-fuzzy", C1, {**common, "handover": 0.1})  # 50 samples
    swing, bal = never.act(obs)[0], switch.act(obs)[0]
    assert abs(swing - bal) > 1.0 and switch.catch_time == 0.0  # a torque jump of over 1 N m
    taus = np.array([blend.act(obs)[0] for _ in range(60)])
    assert blend.mode == "balance" and blend.catch_time == 0.0
    s = np.arange(60) * 0.002 / 0.1
    expected = np.where(s < 1.0, (1 - handover_weight(s)) * swing + handover_weight(s) * bal, bal)
    np.testing.assert_allclose(taus, expected, rtol=1e-12, atol=1e-12)
    assert taus[0] == swing and np.all(taus[50:] == bal)
    assert np.abs(np.diff(taus)).max() < 0.04 * abs(swing - bal)  # 1.5 |jump| / 50 at the steepest
    assert handover_weight(0.0) == 0.0 and handover_weight(1.0) == 1.0 and handover_weight(0.5) == 0.5


def test_a_release_window_hands_a_lost_arm_back_to_the_swingup_and_zero_balances_for_good():
    """Caught at the first sample, the balancing runs while the arm stays inside the release
    windows; once ``|q2|`` (or ``|q1 - pi|``) leaves its window the swing-up's torque is back,
    and a later state inside the catch region catches again. Windows of 0: balance for good."""
    inside = np.array([math.pi - 0.05, 0.08, 0.3, -0.4, math.pi, 0.0, 0.0, 0.0])
    lost = np.array([math.pi - 0.3, 1.2, 2.0, -3.0, math.pi, 0.0, 0.0, 0.0])
    common = {"G": 3.0, "catch_q1": 0.2, "catch_q2": 0.3, "catch_torque": 6.0}
    released = controllers.make("pendubot-fuzzy", C1, {**common, "release_q1": 1.0, "release_q2": 1.0})
    for_good = controllers.make("pendubot-fuzzy", C1, common)
    swinging = controllers.make("pendubot-fuzzy", C1, {**common, "catch_q1": 0.01})
    for ctrl in (released, for_good):
        ctrl.act(inside)
        assert ctrl.mode == "balance"
    assert released.act(lost)[0] == swinging.act(lost)[0]  # |q2| = 1.2 > 1: the swing-up again
    assert released.mode == "swingup"
    assert for_good.act(lost)[0] != released.act(lost)[0] and for_good.mode == "balance"
    released.act(inside)
    assert released.mode == "balance" and released.catch_time == pytest.approx(3 * 0.002)
    shoulder = controllers.make("pendubot-fuzzy", C1, {**common, "release_q1": 0.25})
    shoulder.act(inside)
    shoulder.act(np.array([math.pi - 0.3, 0.08, 0.3, -0.4, math.pi, 0.0, 0.0, 0.0]))  # |q1 - pi| = 0.3
    assert shoulder.mode == "swingup"
    narrow = controllers.make("pendubot-fuzzy", C1, {**common, "release_q1": 0.05, "release_q2": 0.25})
    assert narrow.release == (0.2, 0.3)  # no narrower than the catch windows: no chatter
    narrow.act(inside)
    narrow.act(np.array([math.pi - 0.1, 0.25, 0.3, -0.4, math.pi, 0.0, 0.0, 0.0]))
    assert narrow.mode == "balance"


def test_a_spinning_arm_is_braked_and_loses_energy_until_the_swingup_can_pump_again():
    """With ``brake_speed``, a swing-up state whose shoulder or elbow link turns faster gets
    ``-limit tanh(q1')``: the torque's power on the plant (``tau q1'``) is negative, so the arm's
    energy falls; slower states get the seed's swing-up torque; 0 never brakes."""
    common = {"G": 6.0, "catch_q1": 0.01, "catch_q2": 0.01}
    braking = controllers.make("pendubot-fuzzy", C1, {**common, "brake_speed": 15.0})
    free = controllers.make("pendubot-fuzzy", C1, common)
    spinning = np.array([1.0, 2.0, 3.0, 40.0, math.pi, 0.0, 0.0, 0.0])  # |q1' + q2'| = 43 > 15
    slow = np.array([1.0, 2.0, 3.0, 4.0, math.pi, 0.0, 0.0, 0.0])
    assert braking.act(spinning)[0] == pytest.approx(-6.0 * math.tanh(3.0), rel=1e-12)
    assert braking.act(spinning)[0] * spinning[2] < 0  # it takes energy out
    assert braking.act(slow)[0] == free.act(slow)[0]
    assert free.act(spinning)[0] != braking.act(spinning)[0]
    spec = get_task(C1).replace(horizon=1.0)
    energy, spun = PlantModel(spec).energy, {"state": [0.0, 0.0, 0.0, 60.0]}  # the elbow spun up
    runs = [
        controllers.run_episode(
            controllers.make("pendubot-fuzzy", spec, values), FuzzyGymEnv(spec), options=spun
        )
        for values in ({**common, "brake_speed": 15.0}, common)
    ]
    rest = float(energy(np.zeros(4)))
    braked, unbraked = (float(energy(trace.state[500])) - rest for trace in runs)  # after 1 s
    start = float(energy(runs[0].state[0])) - rest
    assert braked < 0.1 * start < unbraked  # measured: 6.1 J above rest against 91.6 and 60.3


@pytest.mark.parametrize("task", TASKS)
def test_the_batch_is_its_singles_through_catches_handovers_and_rate_limits(task):
    spec = get_task(task).replace(horizon=2.0)  # the tuned sets catch before 1 s
    base = tuned(task)
    sets = [
        base,
        {**base, "handover": 0.0},
        {**base, "handover": 0.05, "torque_rate": 300.0},
        {**base, "handover": 0.4, "torque_rate": 30.0},
        {**base, "dither_amplitude": 0.2, "dither_offset": 0.05},
        {**base, "release_q1": 1.0, "release_q2": 1.5, "G": 0.9 * base["G"]},
        {**base, "release_q1": 1.0, "release_q2": 1.5, "lqr_q1": 0.01},
        {**base, "release_q1": 1.0, "release_q2": 1.5, "brake_speed": 12.0, "G": 0.9 * base["G"]},
        {},
    ]
    batch = make_batch("pendubot-fuzzy", spec, sets)
    traces = run_batch(batch, [0] * len(sets))
    for values, trace in zip(sets, traces):
        single = controllers.run_episode(controllers.make("pendubot-fuzzy", spec, values), FuzzyGymEnv(spec))
        for field in ("time", "state", "torque", "reward"):
            np.testing.assert_array_equal(getattr(trace, field), getattr(single, field), err_msg=field)
    caught = ~np.isnan(batch.catch_time)
    assert caught[:5].all()  # the tuned set and its variants catch, each blending its own way
    assert len({trace.torque.tobytes() for trace in traces}) == len(sets)


def test_released_copies_catch_again_as_their_singles_do():
    """From starts spread about the rest (A.0, whose tuned swing-up then catches and loses the
    arm often), release windows give several catches in 3 s; batch and singles agree on every
    trace and on each copy's count."""
    spec = get_task(A0).replace(horizon=3.0, initial_spread=(0.5, 0.5, 1.0, 1.0))
    values = {**tuned(A0), "release_q1": 1.0, "release_q2": 1.5}
    seeds = list(range(8))
    batch = make_batch("pendubot-fuzzy", spec, [values] * len(seeds))
    traces = run_batch(batch, seeds)
    counts = []
    for seed, trace in zip(seeds, traces):
        single = controllers.make("pendubot-fuzzy", spec, values)
        expected = controllers.run_episode(single, FuzzyGymEnv(spec), seed=seed)
        np.testing.assert_array_equal(trace.torque, expected.torque)
        counts.append(single.catches)
    assert batch.catches.tolist() == counts
    assert max(counts) >= 3  # lost, handed back to the swing-up and caught again, twice


# --- the tuner's board objectives ------------------------------------------------------------


def test_board_objectives_are_refused_where_the_task_has_no_such_board():
    assert known_metrics(get_task(A0))[-2:] == ["swingup", "v1"]
    assert known_metrics(get_task(C1))[-3:] == ["swingup", "v2", "robustness_v2"]
    assert "v1" not in known_metrics(get_task("pendubot-swingup"))
    with pytest.raises(ValueError, match=r"objective 'v1' is the RealAIGym realaigym-v1 board's score; task"):
        Cost.parse("v1", get_task(C1))
    with pytest.raises(ValueError, match=r"objective 'v2' is .* task 'realaigym-pendubot-a0' is not scored"):
        Cost.parse("v2", get_task(A0))
    with pytest.raises(ValueError, match=r"objective 'v1' .* task 'pendubot-swingup'"):
        Cost.parse("v1", get_task("pendubot-swingup"))
    with pytest.raises(ValueError, match=r"unknown metric 'v3'; .*or the board score 'v2'"):
        Cost.parse("v3", get_task(C1))
    refused = r"objective 'robustness_v2' is .*realaigym-v2.* task 'realaigym-pendubot-a0'"
    with pytest.raises(ValueError, match=refused):
        Cost.parse("robustness_v2", get_task(A0))
    with pytest.raises(ValueError, match=r"unknown metric 'v1' in constraint"):
        Constraint.parse("v1<=0.2", get_task(A0))
    with pytest.raises(ValueError, match=r"objective 'v2' is the RealAIGym realaigym-v2 board's score"):
        TuneConfig(task=A0, objective="v2", controller="pendubot-fuzzy").validate()
    assert Cost.parse("v1", get_task(A0)).terms == ((1.0, "v1"),)
    assert Cost.parse("2*v2", get_task(C1)).terms == ((2.0, "v2"),)


@pytest.mark.parametrize("task", TASKS)
def test_the_board_objective_is_one_minus_the_board_score(task):
    """Batched (evaluate_many) and one by one (evaluate), the cost of a parameter set is
    1 - realaigym.scores(its episode)[score_vN]; a failed swing-up scores 0 and costs 1."""
    spec, name = get_task(task), BOARD[task]
    failing = {"G": 0.5}  # 0.5 N m cannot lift the arm
    sets = [tuned(task), failing]
    costs = [Cost.parse(name, spec)]
    results = evaluate_many("pendubot-fuzzy", spec, sets, costs)
    for values, result in zip(sets, results):
        assert isinstance(result, tuple)
        trace = episode(task, values)
        expected = 1.0 - realaigym.scores(trace, spec.plant_params())[f"score_{name}"]
        assert result[0] == [expected]
        assert result[1][f"score_{name}"] == 1.0 - expected  # recorded with the trial's metrics
    assert results[1][0] == [1.0] and results[0][0][0] < 0.5
    assert evaluate("pendubot-fuzzy", spec, sets[0], costs)[0] == results[0][0]


def test_a_batched_study_on_v1_tells_optuna_one_minus_the_score(tmp_path):
    """Through the study's batched path: each trial's value is 1 - its recorded score_v1; the
    tuned set (enqueued as the base) scores 0.898, weaker pushes fail (cost 1), and an episode
    whose arm spins past the task's velocity bound is a failed trial, pruned with its reason."""
    config = TuneConfig(
        task=A0,
        controller="pendubot-fuzzy",
        objective="v1",
        search=["G", "handover"],
        base_params=str(ROOT / "tuned" / A0 / "pendubot-fuzzy.yaml"),
        ranges={"G": (0.5, 5.0), "handover": (0.1, 0.3)},
        trials=4,
        batch=4,
        sampler="random",
        storage=str(tmp_path / "v1.db"),
        progress=False,
    )
    trials = tune(config).trials
    values = [trial.value for trial in trials]
    for trial in trials:
        if trial.value is None:
            assert trial.user_attrs["failure"].startswith("simulation diverged at t = ")
        else:
            assert trial.value == 1.0 - trial.user_attrs["metrics"]["score_v1"]
    assert values[0] == pytest.approx(1.0 - RECORDED[A0], abs=5e-9)  # the base set, trial 0 (below)
    assert values.count(1.0) == 2 and values.count(None) == 1  # measured: two fail, one spins up


# A smaller robustness_v2 (51 episodes): the same code as the board's 722, in a test's time.
SMALL_V2 = dataclasses.replace(realaigym_robustness.V2, n_var=3, repetitions=2, perturbation_repetitions=3)


def test_the_robustness_objective_is_one_minus_the_sets_robustness_v2(monkeypatch):
    """``robustness_v2`` costs 1 - robustness_v2_scores of the set (at the study's seed), batched
    and one by one, alone and weighted beside ``v2``; it is recorded as score_robustness_v2."""
    monkeypatch.setattr(objective, "ROBUSTNESS_V2_PROTOCOL", SMALL_V2)
    monkeypatch.setattr(objective, "SETS_PER_ROBUSTNESS_RUN", 2)  # three sets: two runs
    spec = get_task(C1)
    sets = [tuned(C1), {}, {**tuned(C1), "handover": 0.2}]
    costs = [Cost.parse("robustness_v2", spec), Cost.parse("v2+0.5*robustness_v2", spec)]
    expected = realaigym_robustness.robustness_v2_scores("pendubot-fuzzy", spec, sets, 3, protocol=SMALL_V2)
    assert expected[0] > 0.3 and expected[1] == 0.0  # measured: 0.506 and 0 (the paper set fails)
    results = evaluate_many("pendubot-fuzzy", spec, sets, costs, seed=3)
    for values, result, score in zip(sets, results, expected):
        assert isinstance(result, tuple)
        assert result[1]["score_robustness_v2"] == score
        assert result[0] == [1.0 - score, 1.0 - result[1]["score_v2"] + 0.5 * (1.0 - score)]
        assert evaluate("pendubot-fuzzy", spec, values, costs, seed=3)[0] == result[0]


def test_a_study_on_robustness_v2_tells_optuna_one_minus_the_score(tmp_path, monkeypatch):
    monkeypatch.setattr(objective, "ROBUSTNESS_V2_PROTOCOL", SMALL_V2)
    config = TuneConfig(
        task=C1,
        controller="pendubot-fuzzy",
        objective="robustness_v2",
        search=["handover"],
        base_params=str(ROOT / "tuned" / C1 / "pendubot-fuzzy.yaml"),
        trials=2,
        batch=2,
        sampler="random",
        storage=str(tmp_path / "rv2.db"),
        progress=False,
    )
    trials = tune(config).trials
    assert len(trials) == 2
    for trial in trials:
        score = trial.user_attrs["metrics"]["score_robustness_v2"]
        assert trial.value == 1.0 - score
        again = realaigym_robustness.robustness_v2_scores(
            "pendubot-fuzzy", get_task(C1), [{**tuned(C1), **trial.params}], 0, protocol=SMALL_V2
        )
        assert again == [score]


# --- the shipped tuned sets ------------------------------------------------------------------

# Measured with these files on this code (scripts/realaigym_recheck.py prints them beside the
# reference simulation's): the board score of the episode in the task's environment.
RECORDED = {A0: 0.8979203921571466, C1: 0.6245354328606498}
TARGET = {A0: 0.891, C1: 0.60}  # the v1 board's first place (MC-PILCO); above evolsac's 0.596


@pytest.mark.parametrize("task", TASKS)
def test_the_tuned_sets_beat_the_targets_on_their_boards(task):
    score = board_score(task, episode(task, tuned(task)))
    assert score >= TARGET[task]
    # the same machine code gives the same bits; elsewhere last-bit differences may move it:
    # measured, starting q1 1e-12 rad off moves the score by up to 1.0e-9 (A.0; the float32
    # observations round the change into steps) and 1.4e-11 (C.1), 1e-9 rad off by 1.1e-9 and
    # 2.0e-9, so 5e-9
    assert score == pytest.approx(RECORDED[task], abs=5e-9)


def test_the_recheck_refuses_a_task_without_a_board(capsys, command_module):
    recheck = command_module("realaigym_recheck")
    assert recheck.main(["--task", "pendubot-swingup"]) == 2
    assert "task 'pendubot-swingup' is not a RealAIGym board task" in capsys.readouterr().err
    assert recheck.main(["--task", C1, "--params", "/nonexistent.yaml"]) == 2
    assert "'/nonexistent.yaml' does not exist" in capsys.readouterr().err


def test_the_reference_plant_is_the_tasks_plant(command_module):
    """The re-check's independent plant gives our plant's derivative to rounding."""
    recheck = command_module("realaigym_recheck")
    rng = np.random.default_rng(3)
    for task, (design, _) in recheck.BOARDS.items():
        spec = get_task(task)
        plant = recheck.ReferencePlant(design)
        for _ in range(20):
            x = rng.normal(0.0, [3.0, 3.0, 10.0, 10.0])
            u = float(rng.uniform(-6, 6))
            ours = spec.plant_model.dxdt(x, np.array([u]), spec.plant_params())
            np.testing.assert_allclose(plant.rhs(0.0, x, np.array([u, 0.0])), ours, rtol=1e-12, atol=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("task", TASKS)
def test_the_tuned_sets_score_the_same_in_the_reference_simulation(task, command_module):
    result = command_module("realaigym_recheck").recheck(task, "pendubot-fuzzy", tuned(task))
    assert result["steps"] == {"fuzzygym": 5000, "reference": 5000}
    published = "reference, published rows" if task == A0 else "reference"
    assert result[published]["score"] >= TARGET[task]
    # measured: 2.5e-9 (A.0) and 4.1e-8 (C.1) apart, float64 states against float32 observations
    assert result[published]["score"] == pytest.approx(result["fuzzygym"]["score"], abs=1e-7)
