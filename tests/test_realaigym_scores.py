"""The RealAIGym v1/v2 scores (leaderboard.realaigym) on hand-computed and real episodes."""

import dataclasses
import math
import re

import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import realaigym

PARAMS = {"l1": 0.2, "l2": 0.3}


def _trace(time, state, torque) -> EpisodeTrace:
    time = np.asarray(time, dtype=np.float64)
    state = np.asarray(state, dtype=np.float64)
    torque = np.asarray(torque, dtype=np.float64).reshape(len(time) - 1, -1)
    return EpisodeTrace(
        time=time,
        state=state,
        reference=np.tile([math.pi, 0.0], (len(time), 1)),
        torque=torque,
        reward=np.zeros(len(time) - 1),
        success=False,
        diverged=False,
        left_region=False,
    )


def _worked_example() -> EpisodeTrace:
    pi = math.pi
    return _trace(
        time=[0.0, 0.5, 1.0, 1.5, 2.0],
        state=[
            [0.0, 0.0, 0.0, 0.0],  # hanging: down
            [1.0, 0.0, 2.0, 0.0],  # height -0.5 cos 1 < 0: down
            [pi, 0.0, 1.0, 1.0],  # upright: up from here on
            [pi, 0.0, 0.0, 2.0],
            [pi, 0.0, 0.0, 0.0],
        ],
        torque=[2.0, -1.0, 3.0, 0.0],
    )


# The worked example's last row is at 1.5 s (v2) or 2 s (v1): the boards' early-end test
# (T[-1] < 0.99 t_final fails) against a 1.5 s t_final passes both.
T_FINAL = 1.5


def test_each_board_holds_the_episode_as_its_csv_does():
    """v1 rows (t_{k+1}, x_{k+1}, u_k); v2 rows (t_k, x_k, u_k); T rows each, the torque column of
    the unactuated joint zero."""
    trace = _worked_example()
    t1, x1, u1 = realaigym.board_samples(trace, "v1")
    t2, x2, u2 = realaigym.board_samples(trace, "v2")
    np.testing.assert_array_equal(t1, trace.time[1:])
    np.testing.assert_array_equal(x1, trace.state[1:])
    np.testing.assert_array_equal(t2, trace.time[:-1])
    np.testing.assert_array_equal(x2, trace.state[:-1])
    for u in (u1, u2):
        np.testing.assert_array_equal(u, [[2.0, 0.0], [-1.0, 0.0], [3.0, 0.0], [0.0, 0.0]])
    with pytest.raises(ValueError, match="board version 'v3' is not one of"):
        realaigym.board_samples(trace, "v3")


def test_worked_example_costs_and_scores():
    result = realaigym.scores(_worked_example(), PARAMS, t_final=T_FINAL)
    # by hand: dt = 0.5, u = (2, -1, 3, 0), dq1 increments (1, pi - 1, 0, 0)
    smoothness = math.sqrt(98 / 9)  # du = (-3, 4, -3): mean -2/3, variance 98/9, all four torques
    common = {
        "max_tau": 3.0,
        "integ_tau": (2 + 1 + 3) * 0.5,  # the last torque is not summed
        "tau_cost": (4 + 1 + 9) * 0.5,
        "tau_smoothness": smoothness,
    }
    expected = {
        # v2 rows x0..x3: up from x2 (t = 1); increments x0->x1->x2->x3 times u0, u1, u2
        "v2": common
        | {"swingup_time": 1.0, "energy": 2.0 + (math.pi - 1.0), "velocity_cost": (0 + 4 + 2) * 0.5},
        # v1 rows x1..x4: up from x2 (t = 1); increments x1->x2->x3->x4 times u0, u1, u2
        "v1": common
        | {"swingup_time": 1.0, "energy": 2.0 * (math.pi - 1.0), "velocity_cost": (4 + 2 + 4) * 0.5},
    }
    for version, values in expected.items():
        for name, value in values.items():
            assert result[f"{name}_{version}"] == pytest.approx(value, rel=1e-12), (version, name)
        assert result[f"success_{version}"] == 1.0
    v1_energy, v2_energy = expected["v1"]["energy"], expected["v2"]["energy"]
    v1 = 1.0 - (
        0.2 * 1.0 / 10
        + 0.1 * 3.0 / 6
        + 0.1 * v1_energy / 100
        + 0.1 * 3.0 / 60
        + 0.1 * 7.0 / 360
        + 0.2 * smoothness / 12
        + 0.2 * 5.0 / 1000
    )
    v2 = 1.0 - 0.2 * (
        math.tanh(math.pi * 1.0 / 20)
        + math.tanh(math.pi * v2_energy / 60)
        + math.tanh(math.pi * 7.0 / 20)
        + math.tanh(math.pi * smoothness / 0.1)
        + math.tanh(math.pi * 3.0 / 400)
    )
    assert result["score_v1"] == pytest.approx(v1, rel=1e-12)
    assert result["score_v2"] == pytest.approx(v2, rel=1e-12)
    assert 0.0 < result["score_v2"] < result["score_v1"] < 1.0


def test_success_as_the_boards_read_it():
    """The reference's loop reads the rows n-2 .. 1 only: neither board looks at the last row of
    its CSV, and v2's CSV lacks the final state; an episode that ends early fails."""
    falls_last = _worked_example()
    falls_last.state[-1, :2] = 0.0  # x4 down: no board reads it
    result = realaigym.scores(falls_last, PARAMS, t_final=T_FINAL)
    assert result["success_v1"] == result["success_v2"] == 1.0 and result["score_v1"] > 0

    falls_before = _worked_example()
    falls_before.state[3, :2] = 0.0  # x3 down: v1 reads it (row 2), v2 reads x1, x2 only
    result = realaigym.scores(falls_before, PARAMS, t_final=T_FINAL)
    assert (result["success_v1"], result["success_v2"]) == (0.0, 1.0)
    assert result["score_v1"] == 0.0 and result["score_v2"] > 0
    assert result["swingup_time_v1"] == falls_before.time[-1]  # the reference's T[-1]: a failure
    assert result["max_tau_v1"] == 3.0  # the other criteria are still reported

    only_last = _worked_example()
    only_last.state[1:4, :2] = 0.0  # up at the final sample only: never stayed up
    result = realaigym.scores(only_last, PARAMS, t_final=T_FINAL)
    assert result["success_v1"] == result["success_v2"] == 0.0

    never = _worked_example()
    never.state[:, :2] = 0.0
    result = realaigym.scores(never, PARAMS, t_final=T_FINAL)
    assert result["score_v1"] == result["score_v2"] == 0.0

    # the boards' t_final = 10 s: this 2 s episode ended early, so it fails with infinite time
    result = realaigym.scores(_worked_example(), PARAMS)
    assert result["success_v1"] == result["success_v2"] == 0.0
    assert result["swingup_time_v1"] == result["swingup_time_v2"] == math.inf


def test_bad_episodes_are_refused_naming_their_shapes():
    no_step = {"time": np.zeros(1), "state": np.zeros((1, 4)), "torque": np.zeros((0, 1))}
    empty = dataclasses.replace(_worked_example(), **no_step)
    with pytest.raises(ValueError, match=r"time \(1,\) and state \(1, 4\) is not one of T >= 1"):
        realaigym.scores(empty, PARAMS)
    with pytest.raises(ValueError, match=r"time \(3,\), state \(2, 4\) and torque \(3, 2\)"):
        realaigym.criteria(np.zeros(3), np.zeros((2, 4)), np.zeros((3, 2)), PARAMS)


def test_up_criterion_at_the_boundary():
    l1, l2 = PARAMS["l1"], PARAMS["l2"]
    hanging = np.zeros(4)
    assert realaigym.end_effector_height(hanging, PARAMS) == pytest.approx(-(l1 + l2))
    upright = np.array([math.pi, 0.0, 0.0, 0.0])
    assert realaigym.end_effector_height(upright, PARAMS) == l1 + l2  # cos(pi) = -1 exactly
    # the threshold is strict: exactly at the line is not up
    assert not realaigym.is_up(upright, PARAMS, fraction=1.0)
    assert realaigym.is_up(upright, PARAMS, fraction=1.0 - 1e-9)
    # at 0.9 (l1 + l2): q2 = 0, cos q1 = -0.9; 1e-6 rad either side moves the tip ~2e-7 m
    q1 = math.acos(-0.9)
    above = np.array([q1 + 1e-6, 0.0, 0.0, 0.0])
    below = np.array([q1 - 1e-6, 0.0, 0.0, 0.0])
    assert realaigym.is_up(above, PARAMS) and not realaigym.is_up(below, PARAMS)
    # a bent elbow: q1 = pi, q2 = acos(0.5) gives 0.2 + 0.15 = 0.35 < 0.45
    bent = np.array([math.pi, math.acos(0.5), 0.0, 0.0])
    assert realaigym.end_effector_height(bent, PARAMS) == pytest.approx(0.35)
    assert not realaigym.is_up(bent, PARAMS)
    # a plant-parameter record works as well as a mapping
    params = get_task("realaigym-pendubot").plant_params()
    assert realaigym.is_up(upright, params)
    with pytest.raises(ValueError, match="l1"):
        realaigym.is_up(upright, {"l1": 0.0, "l2": 0.3})


# The published boards as their files print them (real_ai_gym_leaderboard at 81ea5bc): per
# entry the controller, its data folder and the score column, in the file's order.
REFERENCE_BOARDS = {
    "v1": (  # archived_leaderboards/pendubot_simulation_performance_leaderboard_v1.csv
        "archived_leaderboards/pendubot_simulation_performance_leaderboard_v1.csv",
        [
            ("iLQR MPC stabilization", "data/pendubot/simulation/ilqr_ilqrmpc_lqr", 0.845),
            ("SAC LQR", "data/pendubot/simulation/sac_lqr", 0.876),
            ("iLQR Riccati Gains", "data/pendubot/simulation/ilqr_riccati_lqr", 0.847),
            ("mcpilco", "data/pendubot/simulation/mcpilco", 0.891),
            ("Energy PFL", "data/pendubot/simulation/pflcol_lqr", 0.594),
            ("DQN LQR", "data/pendubot/simulation/dqn_lqr", 0.815),
            ("iLQR MPC", "data/pendubot/simulation/ilqrfree", 0.861),
            ("TVLQR", "data/pendubot/simulation/ilqr_tvlqr_lqr", 0.827),
        ],
    ),
    "v2": (
        "leaderboards/pendubot_simulation_performance_leaderboard_v2.csv",
        [
            ("mcpilco", "data/pendubot/simulation_v2/mcpilco", 0.48),
            ("History SAC", "data/pendubot/simulation_v2/history_sac", 0.682),
            ("AR-EAPO", "data/pendubot/simulation_v2/ar_eapo", 0.659),
            ("iLQR Riccati Gains", "data/pendubot/simulation_v2/ilqr_riccati_lqr", 0.536),
            ("evolsac", "data/pendubot/simulation_v2/evolsac", 0.596),
            ("TVLQR", "data/pendubot/simulation_v2/ilqr_tvlqr_lqr", 0.526),
            ("iLQR MPC stabilization", "data/pendubot/simulation_v2/ilqr_ilqrmpc_lqr", 0.353),
        ],
    ),
    "robustness_v2": (
        "leaderboards/pendubot_simulation_robustness_leaderboard_v2.csv",
        [
            ("mcpilco", "data/pendubot/robustness_v2/mcpilco", 0.614),
            ("History SAC", "data/pendubot/robustness_v2/history_sac", 0.770),
            ("AR-EAPO", "data/pendubot/robustness_v2/ar_eapo", 0.913),
            ("iLQR Riccati Gains", "data/pendubot/robustness_v2/ilqr_riccati_lqr", 0.255),
            ("evolsac", "data/pendubot/robustness_v2/evolsac", 0.786),
            ("TVLQR", "data/pendubot/robustness_v2/ilqr_tvlqr_lqr", 0.767),
            ("iLQR MPC stabilization", "data/pendubot/robustness_v2/ilqr_ilqrmpc_lqr", 0.674),
        ],
    ),
    "robustness_v1": (  # archived: five categories, design A.0
        "archived_leaderboards/pendubot_simulation_robustness_leaderboard_v1.csv",
        [
            ("iLQR MPC stabilization", "data/pendubot/robustness/ilqr_ilqrmpc_lqr", 0.860),
            ("SAC LQR", "data/pendubot/robustness/sac_lqr", 0.896),
            ("iLQR Riccati Gains", "data/pendubot/robustness/ilqr_riccati_lqr", 0.592),
            ("mcpilco", "data/pendubot/robustness/mcpilco", 0.852),
            ("Energy PFL", "data/pendubot/robustness/pflcol_lqr", 0.117),
            ("DQN LQR", "data/pendubot/robustness/dqn_lqr", 0.226),
            ("iLQR MPC", "data/pendubot/robustness/ilqrfree", 0.200),
            ("TVLQR", "data/pendubot/robustness/ilqr_tvlqr_lqr", 0.950),
        ],
    ),
}
# Two entries' every number as the files print them (criteria, robustness categories in %).
REFERENCE_ROWS = {
    (
        "v1",
        "DQN LQR",
    ): {  # swing-up time, energy, max torque, integrated torque, torque cost, smoothness, velocity cost
        "swingup_time": 1.95,
        "energy": 14.44,
        "max_tau": 5.0,
        "integ_tau": 5.92,
        "tau_cost": 25.44,
        "tau_smoothness": 1.452,
        "velocity_cost": 34.79,
    },
    ("v2", "evolsac"): {
        "swingup_time": 0.71,
        "energy": 9.83,
        "tau_cost": 4.37,
        "tau_smoothness": 0.014,
        "velocity_cost": 58.15,
    },
    ("robustness_v2", "AR-EAPO"): {
        "model": 87.6,
        "velocity_noise": 81.0,
        "torque_noise": 100.0,
        "torque_step_response": 100.0,
        "time_delay": 81.0,
        "perturbations": 98.0,
    },
    ("robustness_v1", "SAC LQR"): {
        "model": 71.9,
        "velocity_noise": 100.0,
        "torque_noise": 100.0,
        "torque_step_response": 100.0,
        "time_delay": 76.2,
    },
}


def test_the_published_boards_are_the_reference_files():
    boards = realaigym.PUBLISHED_BOARDS
    assert set(boards) == set(REFERENCE_BOARDS)
    for version, (file, entries) in REFERENCE_BOARDS.items():
        board = boards[version]
        assert (board.repo, board.commit, board.file) == (
            "dfki-ric-underactuated-lab/real_ai_gym_leaderboard",
            "81ea5bc877d4371d6d938b711a27e0c3fbb923f2",
            file,
        )
        assert [(e["controller"], e["folder"], e["score"]) for e in board.entries] == entries, version
    assert [boards[v].design for v in ("v1", "v2", "robustness_v2", "robustness_v1")] == [
        "A.0 / model 2.0",
        *["C.1 / model 1.0"] * 2,
        "A.0 / model 2.0",
    ]
    for (version, controller), numbers in REFERENCE_ROWS.items():
        (entry,) = [e for e in boards[version].entries if e["controller"] == controller]
        assert {key: entry[key] for key in numbers} == numbers
    # what the leaderboard pages rank our rows among: the two performance boards, complete
    assert realaigym.PUBLISHED_SCORES == {
        v: {name: score for name, _, score in REFERENCE_BOARDS[v][1]} for v in ("v1", "v2")
    }
    assert sum(realaigym.V1_WEIGHTS.values()) == pytest.approx(1.0)
    assert len(realaigym.V2_NORMALISERS) == 5


def test_each_task_section_ranks_its_own_board_complete_with_its_source():
    from fuzzygym.leaderboard import report

    def row(task, key, score):
        return {"controller": "ours", "params": "paper", "task": task, "extra": {key: score}}

    md = report.markdown(
        [row("realaigym-pendubot", "score_v2", 0.6), row("realaigym-pendubot-a0", "score_v1", 0.85)]
    )
    v2, v1 = md.split("## realaigym-pendubot-a0")
    for section, version, other in ((v1, "v1", "v2"), (v2, "v2", "v1")):
        assert f"RealAIGym score {version}" in section and f"RealAIGym score {other}" not in section
        assert report.md_escape(REFERENCE_BOARDS[version][0]) in section  # its source file
        board = re.split(r"RealAIGym robustness_v[12] ", section)[
            0
        ]  # each section's robustness table follows
        ranked = re.findall(r"^\| (\d+) \| (.*?) \| ([0-9.]+) \| (published|ours) \|$", board, re.M)
        published = [(report.md_escape(n), f"{s:.3f}") for n, _, s in REFERENCE_BOARDS[version][1]]
        assert sorted((name, score) for _, name, score, src in ranked if src == "published") == sorted(
            published
        )
        assert [int(rank) for rank, *_ in ranked] == list(range(1, len(published) + 2))
    # ours ranked among them by score: 0.85 between iLQR MPC (0.861) and iLQR Riccati Gains (0.847)
    assert re.search(r"\| 3 \| iLQR MPC \| 0\.861 .*\n\| 4 \| ours \(paper\) \| 0\.850 \| ours \|", v1)


@pytest.fixture(scope="module")
def energy_lqr_episode() -> EpisodeTrace:
    return controllers.run_episode(controllers.make("energy-lqr", get_task("realaigym-pendubot")), seed=0)


def test_energy_lqr_episode_scores(energy_lqr_episode):
    task = get_task("realaigym-pendubot")
    trace = energy_lqr_episode
    result = realaigym.scores(trace, task.plant_params())
    assert result["success_v2"] == 1.0, result
    assert 0.0 < result["score_v2"] <= 1.0, result
    assert 0.0 < result["swingup_time_v2"] < task.horizon
    assert result["max_tau_v2"] <= 6.0 + 1e-9
    # the boards' t_final: the same episode cut at 9 s ended early and fails
    cut = _prefix(trace, 4500)
    assert realaigym.scores(cut, task.plant_params())["success_v2"] == 0.0
    assert realaigym.scores(cut, task.plant_params(), t_final=9.0)["success_v2"] == 1.0


def bits(results):
    """Each dict as its keys in order with each value's type and bits (so NaN matches NaN)."""
    return [[(key, type(value), np.float64(value).tobytes()) for key, value in r.items()] for r in results]


def _prefix(trace: EpisodeTrace, steps: int) -> EpisodeTrace:
    return _trace(trace.time[: steps + 1], trace.state[: steps + 1], trace.torque[:steps])


def test_scores_many_is_scores_to_the_bit(energy_lqr_episode):
    params = get_task("realaigym-pendubot").plant_params()
    episode = energy_lqr_episode
    worked = _worked_example()
    falls, only_last = _worked_example(), _worked_example()
    falls.state[-1, :2] = 0.0
    only_last.state[1:4, :2] = 0.0
    traces = [episode, worked, falls, only_last, _prefix(episode, 2), _prefix(episode, 1500), episode]
    assert bits(realaigym.scores_many(traces, params)) == bits([realaigym.scores(t, params) for t in traces])
    # one parameter record per episode (a mapping or a record)
    each = [PARAMS, params, {"l1": 0.4, "l2": 0.1}]
    assert bits(realaigym.scores_many([worked, episode, worked], each)) == bits(
        [realaigym.scores(t, p) for t, p in zip([worked, episode, worked], each)]
    )
    assert realaigym.scores_many([], params) == []
    with pytest.raises(ValueError, match="2 plant-parameter sets for 3 episodes"):
        realaigym.scores_many([worked] * 3, [PARAMS, PARAMS])
    with pytest.raises(ValueError, match="l1"):
        realaigym.scores_many([worked], {"l1": -1.0, "l2": 0.3})


def test_scores_many_sums_in_the_order_scores_does():
    """Torques and velocities over sixteen orders of magnitude; tips up part of the time."""
    rng = np.random.default_rng(3)
    traces = []
    for steps in (1, 2, 3, 8, 9, 17, 129, 1000):
        for _ in range(3):
            up_from = int(rng.integers(0, steps + 1))
            state = rng.standard_normal((steps + 1, 4)) * 10.0 ** rng.integers(-8, 8, (steps + 1, 4))
            state[up_from:, 0] = math.pi + rng.uniform(-0.1, 0.1, steps + 1 - up_from)
            state[up_from:, 1] = rng.uniform(-0.1, 0.1, steps + 1 - up_from)
            torque = rng.standard_normal(steps) * 10.0 ** rng.integers(-8, 8, steps)
            traces.append(_trace(np.cumsum(rng.uniform(0.001, 0.01, steps + 1)), state, torque))
    # t_final = 0: these short episodes are not failed for ending before the boards' 10 s
    many = realaigym.scores_many(traces, PARAMS, t_final=0.0)
    assert bits(many) == bits([realaigym.scores(t, PARAMS, t_final=0.0) for t in traces])
    for version in realaigym.VERSIONS:
        assert 0 < sum(result[f"success_{version}"] for result in many) < len(traces)
