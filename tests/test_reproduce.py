"""scripts/reproduce.py and fuzzygym.leaderboard.reproduction: a cheap figure end to end, the
registry, the step numbers against leaderboard.metrics, and the input delay."""

from __future__ import annotations

from collections import deque

import gymnasium as gym
import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.controllers import EpisodeTrace
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import metrics
from fuzzygym.leaderboard import reproduction
from fuzzygym.leaderboard.reproduction import common, seed001


def test_one_cheap_figure_writes_a_png(tmp_path, command_module):
    reproduce = command_module("reproduce")
    assert "000-fig4.8" in reproduce.FIGURES
    results = reproduce.run_figures(["000-fig4.8"], tmp_path, progress=False)
    png = tmp_path / "000-fig4.8.png"
    assert png.is_file() and png.stat().st_size > 1000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    metrics_of_figure = results["000-fig4.8"]
    assert "skipped" not in metrics_of_figure
    # The FPD's QCEA peaks near Table 4.1's 4.1 on the unit step.
    assert 3.0 < metrics_of_figure["peak_qcea"] < 5.0


def test_every_figure_lives_in_the_module_of_its_seed():
    assert len(reproduction.FIGURES) == 19
    seed_modules = {module.__name__ for module in reproduction.SEED_MODULES}
    for name, spec in reproduction.FIGURES.items():
        assert spec.name == name
        assert spec.function.__module__ in seed_modules
        seed = name.split("-")[0]
        assert spec.function.__module__ == f"fuzzygym.leaderboard.reproduction.seed{seed}"
        assert spec.title.startswith(f"Seed {seed} ")


def test_a_figure_name_cannot_be_registered_twice():
    with pytest.raises(ValueError, match="registered twice"):
        common.figure("000-fig4.8", "again")(lambda out: {})


def test_the_cli_lists_the_figures_and_refuses_unknown_ones(capsys, command_module):
    reproduce = command_module("reproduce")
    assert reproduce.main(["--list"]) == 0
    listed = [line.split()[0] for line in capsys.readouterr().out.splitlines()]
    assert listed == list(reproduction.FIGURES)
    with pytest.raises(SystemExit):
        reproduce.main(["--only", "000-fig9.99", "--no-progress"])
    assert "unknown figure" in capsys.readouterr().err


def _episode(trace: EpisodeTrace, task: str) -> common.Episode:
    return common.Episode(**vars(trace), task=get_task(task), controller_state={})


def test_step_numbers_are_the_leaderboard_metrics():
    """On a three-joint trace with an overshoot, a negative step and a joint that never settles,
    every step number of a joint is leaderboard.metrics' value for that joint."""
    time = np.linspace(0.0, 10.0, 201)
    decay = np.exp(-time)
    position = np.column_stack(
        [
            1.0 - decay * np.cos(3.0 * time),  # overshoots 1 and settles
            -(1.0 - decay),  # a negative step without overshoot
            1.0 - decay + 0.1 * np.sin(7.0 * time),  # never inside 2 %
        ]
    )
    trace = EpisodeTrace(
        time=time,
        state=np.column_stack([position, np.gradient(position, time, axis=0)]),
        reference=np.tile([1.0, -1.0, 1.0], (len(time), 1)),
        torque=np.column_stack([np.sin(time[:-1]), 2 * np.cos(time[:-1]), -3 * decay[:-1]]),
        reward=np.zeros(len(time) - 1),
        success=True,
        diverged=False,
        left_region=False,
    )
    episode = _episode(trace, "dr106-step")
    task = episode.task
    for joint in range(3):
        numbers = common.step_metrics(episode, joint)
        assert numbers["overshoot_pct"] == metrics.overshoot(trace)[joint]
        assert numbers["sse"] == metrics.steady_state_error(trace, task)[joint]
        assert numbers["peak_torque"] == metrics.peak_torque(trace)[joint]
        np.testing.assert_equal(numbers["rise_s"], metrics.rise_time(trace)[joint])
        np.testing.assert_equal(numbers["settling_s"], metrics.settling_time(trace, task)[joint])
        # final is the mean position over the window sse averages |e| over.
        window = common.steady_state_window(trace)
        assert numbers["final"] == pytest.approx(np.mean(position[window, joint]))
        assert len(position[window]) == 20
    assert common.step_metrics(episode, 0)["overshoot_pct"] > 1.0
    assert np.isnan(common.step_metrics(episode, 2)["settling_s"])


class Echo:
    """A controller whose torque at its ``k``-th call is ``k`` (in the task's unit)."""

    def __init__(self, task):
        self.task = task
        self.calls = 0

    def reset(self, seed=None):
        self.calls = 0

    def act(self, observation):
        self.calls += 1
        return np.array([float(self.calls)])


def test_the_input_delay_applies_torques_late():
    environment = common.make_environment("hpend-step", env={"horizon": 0.25}, delay=2)
    trace = controllers.run_episode(Echo(get_task("hpend-step")), environment, seed=0)
    np.testing.assert_allclose(trace.torque[:, 0], [0.0, 0.0, 1.0, 2.0, 3.0], rtol=1e-6)


class TorqueFifo:
    """The torque FIFO the script kept before the delay went through envs.perturbations'
    InputDelay: the controller's torque reaches the plant ``delay`` periods late, zero before."""

    def __init__(self, controller, delay):
        self.inner, self.task, self.delay = controller, controller.task, delay

    def reset(self, seed=None):
        self.inner.reset(seed)
        self.queue = deque(np.zeros(self.task.plant_model.n_actuated) for _ in range(self.delay))

    def act(self, observation):
        self.queue.append(np.asarray(self.inner.act(observation), dtype=np.float64))
        return self.queue.popleft()


@pytest.mark.parametrize("delay", [1, 3])
def test_delaying_actions_equals_delaying_torques(delay):
    """Delaying the normalised actions (InputDelay) gives the very trace of delaying torques:
    the torque-to-action scaling is memoryless. A saturating PD makes the clip matter too."""
    env = {"horizon": 5.0}
    through_wrapper = common.simulate("pd", "hpend-step", env=env, delay=delay)
    fifo = TorqueFifo(controllers.make("pd", "hpend-step"), delay)
    through_fifo = controllers.run_episode(
        fifo, gym.make(get_task("hpend-step").env_id, horizon=5.0), seed=common.SEED
    )
    assert np.abs(through_fifo.torque).max() == pytest.approx(15.0)  # it does saturate
    np.testing.assert_array_equal(through_wrapper.state, through_fifo.state)
    np.testing.assert_array_equal(through_wrapper.torque, through_fifo.torque)


def test_the_varied_adaptive_parameters_exist():
    names = {
        parameter.name
        for parameter in controllers.get_controller("adaptive").parameter_space(get_task(seed001.GERBER))
    }
    assert {seed001.LAMBDA, seed001.GAMMA} <= names
