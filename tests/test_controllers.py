"""The controller interface, parameter sets, the adapter, and the seed-000 FPD behaviour."""

import json
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest

from fuzzygym import baselines, controllers
from fuzzygym.controllers import make, run_episode, torque_to_action


def final_error(trace, fraction=0.1):
    n = max(1, int(len(trace.time) * fraction))
    return np.abs(trace.error[-n:]).mean(axis=0)


def test_paper_set_is_the_default_and_overrides_apply():
    ctrl = make("fpd", "hpend-step")
    assert ctrl.params["Tmax"] == 15.0 and ctrl.params["Emax"] == 60.0 and ctrl.params["CEAmax"] == 90.0
    assert make("fpd", "hpend-step", params="paper").params == ctrl.params
    assert make("fpd", "hpend-step", Tmax=80.0).params["Tmax"] == 80.0
    names = [p.name for p in ctrl.parameter_space(ctrl.task)]
    assert names == ["Emax", "CEAmax", "Tmax", "mf_width"]
    dr106 = make("fpd", "dr106-step")
    assert "Tmax_3" in dr106.params and dr106.params["Tmax_3"] == 150.0


def test_saved_parameter_sets_load_from_yaml_and_json(tmp_path):
    yaml_file = tmp_path / "tuned.yaml"
    yaml_file.write_text("task: hpend-step\ncontroller: fpd\nparams:\n  Tmax: 42.0\n  Emax: 30.0\n")
    json_file = tmp_path / "tuned.json"
    json_file.write_text(json.dumps({"Tmax": 21.0}))
    assert make("fpd", "hpend-step", params=yaml_file).params["Tmax"] == 42.0
    assert make("fpd", "hpend-step", params=str(json_file)).params["Tmax"] == 21.0


@pytest.mark.parametrize(
    "call, fragment",
    [
        (lambda: make("fdp", "hpend-step"), "unknown controller 'fdp'; choose one of"),
        (
            lambda: make("fpd", "pendubot-swingup"),
            "controller 'fpd' does not support task 'pendubot-swingup'",
        ),
        (lambda: make("fpd", "hpend-stpe"), "unknown task 'hpend-stpe'"),
        (lambda: make("fpd", "hpend-step", Kp=1.0), "unknown parameter(s) ['Kp'] for controller 'fpd'"),
        (lambda: make("fpd", "hpend-step", Tmax=1e6), "Tmax = 1000000.0 is outside its range [1.5, 150.0]"),
        (lambda: make("fpd", "hpend-step", Tmax=float("nan")), "Tmax = nan is outside its range"),
        (lambda: make("fpd", "hpend-step", Tmax="big"), "Tmax = 'big' must be a number"),
        (
            lambda: make("fpd", "hpend-step", params="missing.yaml"),
            "parameter file 'missing.yaml' does not exist",
        ),
        (lambda: make("fpd", "hpend-step", params=3), "params = 3: give 'paper', a file path or a dict"),
        (lambda: make("fpd", None), "task = None: give a task's name (e.g. 'hpend-step') or a TaskSpec"),
        (lambda: make("fpd", 3), "task = 3: give a task's name"),
        (lambda: make(None, "hpend-step"), "controller = None: give a controller's name, one of"),
        (lambda: make("fpd", "hpend-step", {1: 2.0}), "parameter name 1 of controller 'fpd' is not text"),
        (lambda: make("ppo", None), "task = None: give a task's name"),
    ],
)
def test_bad_controller_input_is_named(call, fragment):
    with pytest.raises(ValueError) as error:
        call()
    assert fragment in str(error.value)


def test_malformed_parameter_file_is_named(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("Tmax: [unclosed\n")
    with pytest.raises(ValueError, match="is not valid YAML/JSON"):
        make("fpd", "hpend-step", params=bad)
    indented = tmp_path / "indented.yaml"
    indented.write_text("Tmax: 15.0\n  Emax: 60.0\n")
    with pytest.raises(ValueError) as error:
        make("fpd", "hpend-step", params=indented)
    assert str(error.value) == (
        f"parameter file {str(indented)!r} is not valid YAML/JSON: line 2, column 7: "
        "mapping values are not allowed here"
    )  # one line, where and what, not the parser's excerpt of the file
    trailing = tmp_path / "trailing.json"
    trailing.write_text('{"Tmax": 15.0,\n}')
    with pytest.raises(ValueError) as error:
        make("fpd", "hpend-step", params=trailing)
    assert "is not valid YAML/JSON: line 2, column 1: Expecting property name" in str(error.value)
    assert "\n" not in str(error.value)
    numbered = tmp_path / "numbered.yaml"
    numbered.write_text("params:\n  1: 15.0\n")
    with pytest.raises(ValueError, match=r"numbered.yaml': key 1 is not a parameter name"):
        make("fpd", "hpend-step", params=numbered)
    listed = tmp_path / "list.json"
    listed.write_text("[1, 2]")
    with pytest.raises(ValueError, match="must hold a mapping"):
        make("fpd", "hpend-step", params=listed)


def test_adapter_scales_and_saturates_torque():
    np.testing.assert_allclose(
        torque_to_action(np.array([75.0, -900.0]), np.array([150.0, 500.0])), [0.5, -1.0]
    )


@pytest.mark.slow
def test_every_registered_controller_runs_on_every_task_it_supports():
    for name, cls in controllers.CONTROLLERS.items():
        tasks = cls.supported_tasks
        if getattr(cls, "learned", False):  # a learned policy acts where a trained model exists
            tasks = [task for task in tasks if baselines.find_model(task, name) is not None]
        for task in tasks:
            ctrl = make(name, task)
            env = gym.make(ctrl.task.env_id, horizon=0.2)
            trace = run_episode(ctrl, env)
            assert np.all(np.isfinite(trace.torque)), (name, task)
            assert trace.torque.shape[1] == ctrl.task.plant_model.n_actuated


def test_fpd_horizontal_pendulum_step_as_in_seed_000():
    fast = run_episode(make("fpd", "hpend-step"))
    assert fast.success and fast.state[:, 0].max() < 1.01  # J = 1, Tmax = 15: no overshoot
    heavy = run_episode(
        make("fpd", "hpend-step"), gym.make("fuzzygym/HorizontalPendulumStep-v1", params={"J": 6.58})
    )
    overshoot = heavy.state[:, 0].max() - 1.0
    assert 0.2 < overshoot < 0.4  # MODELS.md: about 29 % with J = 6.58


def test_vertical_pendulum_fpd_sags_capture_reduces_and_fpid_removes_the_error():
    fpd = final_error(run_episode(make("fpd", "vpend-step")))[0]
    capture = final_error(run_episode(make("fpd-capture", "vpend-step")))[0]
    fpid = final_error(run_episode(make("fpid", "vpend-step")))[0]
    assert 0.5 < fpd < 0.65  # settles near 0.425 rad for a 1 rad step (Fig. 4.13)
    assert 0.02 < capture < fpd  # reduces but never removes it
    assert fpid < 0.02


def test_controllers_are_deterministic_and_reset_their_memory():
    ctrl = make("fpid", "vpend-step")
    a = run_episode(ctrl, seed=3)
    b = run_episode(ctrl, seed=3)
    np.testing.assert_array_equal(a.torque, b.torque)


@pytest.mark.slow
def test_learned_controllers_are_found_by_name_without_importing_the_baselines(tmp_path):
    """``controllers.make("ppo", ...)`` after only ``from fuzzygym import controllers``, in a fresh
    interpreter (run in an empty folder, so that it takes the shipped model, not a run of yours)."""
    code = (
        "import sys\n"
        "from fuzzygym import controllers\n"
        "assert 'fuzzygym.baselines' not in sys.modules and 'torch' not in sys.modules\n"
        "assert 'ppo' in controllers.registry.names()\n"
        "ctrl = controllers.make('ppo', 'pendubot-balance')\n"
        "print(type(ctrl).__name__, ctrl.model_path.parent.name, controllers.supported('sac')[:1])\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert result.returncode == 0, result.stderr[-2000:]
    assert result.stdout.split()[:2] == ["PPOPolicy", "ppo"]


def test_the_lazy_learned_names_are_the_algorithms_the_baselines_register():
    from fuzzygym.baselines import ALGORITHM_CONTROLLERS
    from fuzzygym.baselines.hyperparams import ALGORITHMS

    lazy = controllers.registry.LAZY_CONTROLLERS
    policies = {name for name, module in lazy.items() if module == "fuzzygym.baselines.policy"}
    assert policies == set(ALGORITHMS) == set(ALGORITHM_CONTROLLERS)
    assert all(controllers.get_controller(name) is ALGORITHM_CONTROLLERS[name] for name in ALGORITHMS)
    from fuzzygym.baselines.catch import CAUGHT_CONTROLLERS  # the caught swing-ups, one per name

    assert {name for name in lazy if name not in policies} == set(CAUGHT_CONTROLLERS)
    assert all(controllers.get_controller(name) is CAUGHT_CONTROLLERS[name] for name in CAUGHT_CONTROLLERS)
