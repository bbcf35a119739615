"""Published RealAIGym trajectories replayed through our plant and re-scored by our board formula.

The data (``evaluation/realaigym_reference/``, its README): two whole simulated episodes of the
published boards, each the board's ``sim_swingup.csv`` byte for byte (checked by its git blob
id): v1's DQN LQR on design A.0 and v2's evolsac on design C.1. Re-scoring needs the whole
episode (the swing-up time reads every row, the smoothness every torque), so they are whole:
160 kB each, xz-compressed.

- Replay: each recorded state is one step of the task's own simulator (RK4 on our plant,
  2 ms) from the state before, under the torque the board pairs with it: measured 1.1e-15
  (v1) and 2.2e-15 (v2) at most over the 5000 rows, the torque applied equal to the recorded
  one; the test asks 1e-12. Under the other board's pairing the rows are 0.67 (v1) and 0.27
  (v2) apart, on the other design's plant 0.12 and 0.15.
- Re-scoring: our board criteria of the rows are the entry's published ``scores.csv`` (its
  full-precision record) to 6.6e-15 relative (the test asks 1e-12), the score to 0 (v1) and
  3.3e-16 (v2; the test asks 1e-12); rounded to 3 decimals it is the board's number.
"""

import hashlib
import io
import lzma
import math
from pathlib import Path

import numpy as np
import pytest

from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.envs import TaskSimulator, get_task
from fuzzygym.evaluation import realaigym
from fuzzygym.leaderboard.protocol import extra_scores

DATA = Path(__file__).resolve().parent.parent / "evaluation" / "realaigym_reference"
CSV_HEADER = "time,pos_meas1,pos_meas2,vel_meas1,vel_meas2,tau_con1,tau_con2"

# Per excerpt: its board, the task of that board's plant, the entry, the published file's git
# blob id (real_ai_gym_leaderboard at 81ea5bc) and the entry's scores.csv beside it, as printed.
REFERENCE = {
    "v1_dqn_lqr": {
        "board": "v1",
        "task": "realaigym-pendubot-a0",
        "controller": "DQN LQR",
        "file": "data/pendubot/simulation/dqn_lqr/sim_swingup.csv",
        "blob": "d1ff1fe3fc5bcb7852a6442bfe71f238bb016464",
        "scores_csv": {  # data/pendubot/simulation/dqn_lqr/scores.csv
            "success": 1.0,
            "swingup_time": 1.9500000000000013,
            "energy": 14.443629990656925,
            "max_tau": 5.0,
            "integ_tau": 5.923781706944051,
            "tau_cost": 25.443506857558102,
            "tau_smoothness": 1.4518243205842098,
            "velocity_cost": 34.78663617714988,
            "score": 0.8151280271255034,
        },
    },
    "v2_evolsac": {
        "board": "v2",
        "task": "realaigym-pendubot",
        "controller": "evolsac",
        "file": "data/pendubot/simulation_v2/evolsac/sim_swingup.csv",
        "blob": "269950e85cd15db38a2c1f6995e9c1dc91ca15aa",
        "scores_csv": {  # data/pendubot/simulation_v2/evolsac/scores.csv
            "success": 1.0,
            "swingup_time": 0.7060000000000005,
            "energy": 9.827938629838249,
            "tau_cost": 4.373127468653795,
            "tau_smoothness": 0.013972766079172845,
            "velocity_cost": 58.15285978325633,
            "score": 0.5959660563516244,
        },
    },
}
NAMES = sorted(REFERENCE)


def load(name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(T, X, U)`` as the board's CSV has them: ``(5000,)`` s, ``(5000, 4)``, ``(5000, 2)`` N m."""
    rows = np.load(io.BytesIO(lzma.decompress((DATA / f"{name}.npy.xz").read_bytes())))
    return rows[:, 0], rows[:, 1:5], np.column_stack([rows[:, 5], np.zeros(len(rows))])


@pytest.mark.parametrize("name", NAMES)
def test_the_excerpt_is_the_published_file(name):
    time, state, torque = load(name)
    text = io.StringIO()
    np.savetxt(text, np.column_stack([time, state, torque]), delimiter=",", header=CSV_HEADER, comments="")
    content = text.getvalue().encode()
    assert hashlib.sha1(b"blob %d\0" % len(content) + content).hexdigest() == REFERENCE[name]["blob"]
    assert (DATA / f"{name}.npy.xz").stat().st_size < 200_000


def replay(task, starts: np.ndarray, torques: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One control period of the task's own simulator from each start under its torque (N m):
    the states reached and the torques applied."""
    sim = TaskSimulator(task, len(starts))
    sim.set_state(np.arange(len(starts)), starts)
    sim.step(torques[:, :1] / task.torque_limit[0])
    return sim.state.copy(), sim.torque.copy()


def board_pairs(board: str, task, time, state, torque):
    """``(starts, torques, ends)``: each row's state with the state and torque it is one step
    from, as the board pairs them: v1 rows ``(t_{k+1}, x_{k+1}, u_k)``, from the task's start
    ``x_0``; v2 rows ``(t_k, x_k, u_k)``."""
    if board == "v1":
        starts = np.vstack([np.asarray(task.initial_state), state[:-1]])
        return starts, torque, state
    return state[:-1], torque[:-1], state[1:]


@pytest.mark.parametrize("name", NAMES)
def test_each_recorded_state_is_one_step_of_our_plant_from_the_one_before(name):
    ref = REFERENCE[name]
    task = get_task(ref["task"])
    time, state, torque = load(name)
    starts, torques, ends = board_pairs(ref["board"], task, time, state, torque)
    reached, applied = replay(task, starts, torques)
    assert np.abs(reached - ends).max() <= 1e-12
    np.testing.assert_allclose(applied[:, 0], torques[:, 0], rtol=1e-15, atol=0)
    np.testing.assert_allclose(np.diff(time), 0.002, rtol=1e-9)
    # the test tells pairings and plants apart: the other board's pairing, the other design
    other = board_pairs("v2" if ref["board"] == "v1" else "v1", task, time, state, torque)
    assert np.abs(replay(task, other[0], other[1])[0] - other[2]).max() > 1e-4
    other_task = get_task("realaigym-pendubot" if ref["board"] == "v1" else "realaigym-pendubot-a0")
    assert np.abs(replay(other_task, starts, torques)[0] - ends).max() > 1e-4


@pytest.mark.parametrize("name", NAMES)
def test_rescored_by_our_board_formula_it_is_the_published_score(name):
    ref = REFERENCE[name]
    board, task = ref["board"], get_task(ref["task"])
    published = ref["scores_csv"]
    criteria = realaigym.criteria(*load(name), task.plant_params())
    for key, value in published.items():
        if key != "score":
            assert criteria[key] == pytest.approx(value, rel=1e-12, abs=0), key
    score = realaigym.SCORE[board](criteria, bool(criteria["success"]))
    assert abs(score - published["score"]) <= 1e-12
    (entry,) = [e for e in realaigym.PUBLISHED_BOARDS[board].entries if e["controller"] == ref["controller"]]
    assert round(score, 3) == entry["score"]


@pytest.mark.parametrize("name", NAMES)
def test_as_our_episode_it_holds_the_same_rows_and_scores_the_same(name):
    """The episode as our trace has it (the CSV's rows and the state its board leaves out:
    v1's start, v2's final state one step on): the board's rows again, to the bit, and the task's
    peer score is the published score."""
    ref = REFERENCE[name]
    board, task = ref["board"], get_task(ref["task"])
    time, state, torque = load(name)
    if board == "v1":
        full_time = np.concatenate([[0.0], time])
        full_state = np.vstack([np.asarray(task.initial_state), state])
    else:
        final, _ = replay(task, state[-1:], torque[-1:])
        full_time, full_state = (
            np.concatenate([time, [time[-1] + task.control_period]]),
            np.vstack([state, final]),
        )
    steps = len(torque)
    trace = EpisodeTrace(
        time=full_time,
        state=full_state,
        reference=np.tile([math.pi, 0.0], (steps + 1, 1)),
        torque=torque[:, :1],
        reward=np.zeros(steps),
        success=True,
        diverged=False,
        left_region=False,
    )
    for ours, theirs in zip(realaigym.board_samples(trace, board), (time, state, torque)):
        np.testing.assert_array_equal(ours, theirs)
    criteria = realaigym.criteria(time, state, torque, task.plant_params())
    expected = realaigym.SCORE[board](criteria, bool(criteria["success"]))
    assert realaigym.scores(trace, task.plant_params())[f"score_{board}"] == expected
    assert extra_scores(trace, task) == {f"score_{board}": expected}
    assert abs(expected - ref["scores_csv"]["score"]) <= 1e-12
