"""The task registry: the tasks of BENCHMARK.md as data (its eight, and the RealAIGym v1 board's
plant as a task of its own), each documented."""

import math

import gymnasium as gym
import numpy as np
import pytest

from fuzzygym.envs import TASKS, FuzzyGymEnv, Reference, get_task

SECTIONS = (
    "### Description",
    "### Action Space",
    "### Observation Space",
    "### Rewards",
    "### Starting State",
    "### Episode End",
    "### Arguments",
    "### Version History",
)


def test_the_benchmark_tasks_and_their_settings():
    expected = {  # name: (plant, horizon, control period) from BENCHMARK.md
        "hpend-step": ("horizontal-pendulum", 12.0, 0.05),
        "vpend-step": ("vertical-pendulum", 12.0, 0.01),
        "vpend-gerber": ("vertical-pendulum", 10.0, 0.01),
        "dr106-step": ("dr106", 10.0, 0.01),
        "pendubot-swingup": ("pendubot", 10.0, 0.005),
        "pendubot-balance": ("pendubot", 10.0, 0.005),
        "pendubot-track": ("pendubot", 10.0, 0.005),
        "realaigym-pendubot": ("realaigym-pendubot", 10.0, 0.002),
        "realaigym-pendubot-a0": ("realaigym-pendubot", 10.0, 0.002),
    }
    assert {n: (t.plant, t.horizon, t.control_period) for n, t in TASKS.items()} == expected
    assert get_task("dr106-step").torque_limit == (500.0, 500.0, 150.0)
    assert get_task("pendubot-swingup").torque_limit == (9.95,)
    assert get_task("realaigym-pendubot").torque_limit == (6.0,)
    assert get_task("realaigym-pendubot-a0").torque_limit == (6.0,)
    assert get_task("vpend-gerber").initial_state == (2.0, -1.0)
    assert get_task("pendubot-swingup").initial_state == (-math.pi / 2, 0.0, 0.0, 0.0)
    assert get_task("fuzzygym/PendubotSwingup-v1") is get_task("pendubot-swingup")


@pytest.mark.parametrize("name", sorted(TASKS))
def test_every_task_is_documented_in_the_classic_control_sections(name):
    doc = FuzzyGymEnv(name).__doc__  # the page of docs/TASKS.md, from the same renderer
    for section in SECTIONS:
        assert section in doc, f"{name} lacks {section}"
    assert get_task(name).env_id in doc


def test_each_realaigym_board_is_its_own_task_on_its_own_design():
    """v2 board: design C.1 (the plant's defaults); v1 board: design A.0. Both as the boards'
    sim_parameters.py set them: from rest at 0 to (pi, 0), 6 N m on joint 1, 10 s at 2 ms, one
    RK4 step per control period; each declares its own board's score and no other."""
    from fuzzygym.envs import get_plant

    plant = get_plant("realaigym-pendubot")
    v2, v1 = get_task("realaigym-pendubot"), get_task("fuzzygym/RealAIGymPendubotA0-v1")
    assert v1.name == "realaigym-pendubot-a0"
    assert v2.plant_params() == plant.params({"preset": "C.1"})
    assert v1.plant_params() == plant.params({"preset": "A.0"})
    assert (v2.peer_scores, v1.peer_scores) == (("realaigym-v2",), ("realaigym-v1",))
    for task in (v1, v2):
        assert task.initial_state == (0.0, 0.0, 0.0, 0.0) and task.initial_spread is None
        assert task.reference.offset == (math.pi, 0.0)
        assert (task.horizon, task.control_period, task.substeps) == (10.0, 0.002, 1)
        assert task.horizon_steps == 5000
        assert task.engine == "analytic"
    assert "design A.0" in v1.board_note and "design C.1" in v2.board_note
    assert "realaigym-pendubot-a0" in v2.board_note  # where the other board went
    # a mismatch perturbation keeps the task's design under the overridden parameter
    assert gym.make(v1.env_id, params={"m1": 0.6}).unwrapped.sim.plant_params.l1 == 0.3


def test_a_task_declares_only_known_peer_boards():
    task = get_task("realaigym-pendubot")
    with pytest.raises(ValueError, match=r"peer_scores = \('realaigym',\) must be a tuple of names in"):
        task.replace(peer_scores=("realaigym",))
    with pytest.raises(ValueError, match="peer_scores = 'realaigym-v2'"):
        task.replace(peer_scores="realaigym-v2")
    assert task.replace(peer_scores=()).peer_scores == ()


def test_sinusoidal_reference_positions_and_velocities():
    ref = Reference(offset=(1.0, 0.0), amplitude=(0.3, -0.3), frequency=0.5)
    pos, vel = ref.at(np.array([0.0, 0.5, 1.0]))
    np.testing.assert_allclose(pos[:, 0], [1.0, 1.3, 1.0], atol=1e-12)
    np.testing.assert_allclose(vel[:, 0], [0.3 * math.pi, 0.0, -0.3 * math.pi], atol=1e-12)
    np.testing.assert_allclose(pos[:, 1], [0.0, -0.3, 0.0], atol=1e-12)


def test_a_new_task_is_just_a_new_entry():
    task = get_task("vpend-step").replace(
        name="vpend-upright",
        env_id="fuzzygym/VerticalPendulumUpright-v0",
        description="Hold the vertical pendulum inverted.",
        initial_state=(math.pi - 0.1, 0.0),
        reference=Reference(offset=(math.pi,)),
    )
    env = FuzzyGymEnv(task)
    obs, _ = env.reset(seed=0)
    assert obs[2] == pytest.approx(math.pi, rel=1e-6)
    for _ in range(10):
        obs, reward, *_ = env.step(np.zeros(1))
    assert obs[0] < math.pi - 0.1  # falls away from the top without torque
    assert 0 < reward < task.control_period  # closeness below its best


def test_tracking_task_reference_moves_in_the_observation():
    env = gym.make("fuzzygym/PendubotTrack-v1")
    _obs0, _ = env.reset(seed=0)
    for _ in range(100):  # 0.5 s: the reference reaches its peak
        obs, *_ = env.step(np.zeros(1))
    assert obs[4] == pytest.approx(math.pi / 2 + 0.3, abs=1e-5)
    assert obs[5] == pytest.approx(-0.3, abs=1e-5)


def test_docs_tasks_md_is_generated_from_the_registry():
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parent.parent / "scripts" / "document_tasks.py"
    result = subprocess.run([sys.executable, str(script), "--check"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def test_the_extra_figures_and_board_notes_of_the_leaderboard_live_in_the_registry():
    import ast
    from pathlib import Path

    from fuzzygym import controllers
    from fuzzygym.envs.tasks import FIGURE_KINDS, TaskFigure

    files = []
    for name, task in TASKS.items():
        for figure in task.figures:
            assert figure.kind in FIGURE_KINDS and figure.caption, (name, figure)
            assert name in controllers.get_controller(figure.controller).supported_tasks, (name, figure)
            files.append(f"{figure.controller}-{figure.kind}.png")
    assert len(files) == len(set(files))  # the leaderboard's figure files do not collide
    assert [f.kind for f in get_task("hpend-step").figures] == ["phase-portrait", "control-surface"]
    assert "design C.1" in get_task("realaigym-pendubot").board_note
    with pytest.raises(ValueError, match="figures"):
        get_task("hpend-step").replace(figures=(TaskFigure("bode-plot", "fpd", "a Bode plot"),))
    # the leaderboard script names no task outside its usage examples (its module docstring)
    tree = ast.parse((Path(__file__).resolve().parent.parent / "scripts" / "leaderboard.py").read_text())
    docstring = ast.get_docstring(tree, clean=False)
    texts = [
        node.value
        for node in ast.walk(tree)
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and node.value != docstring
    ]
    assert not [(name, text) for text in texts for name in TASKS if name in text]
