"""The compiled kernels load from numba's on-disk cache in a new process.

No timings: numba counts, per dispatcher, the signatures it loaded from the cache
(``stats.cache_hits``) and those it had to compile (``stats.cache_misses``). A warm-up process
fills the cache; a second one must then compile nothing.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from numba import njit
from numba.core import config

from fuzzygym.controllers.swingup import affine_kernel
from fuzzygym.envs import core
from fuzzygym.envs.plants import PLANTS
from fuzzygym.envs.plants.kernels import plant_kernel, unbound

# Steps every plant's analytic simulator once (one task per plant), a pymunk simulator (its
# compiled code before and after the physics), and the swing-up's affine kernels; prints numba's
# [cache hits, cache misses] per kernel.
CHILD = """
import json
import numpy as np
from fuzzygym.controllers.swingup import affine_kernel
from fuzzygym.envs import core
from fuzzygym.envs.tasks import TASKS, configure

def counts(dispatcher):
    stats = dispatcher.stats
    return [sum(stats.cache_hits.values()), sum(stats.cache_misses.values())]

def step(task):
    sim = core.TaskSimulator(task, 2)
    sim.set_state(np.arange(2), np.tile(sim.initial_state, (2, 1)))
    sim.step(np.zeros((2, task.plant_model.n_actuated)))

report = {}
for task in TASKS.values():
    plant = task.plant_model
    if "step " + plant.name in report:
        continue
    step(task)
    report["step " + plant.name] = counts(core.step_kernel(plant.derivative))
    if plant.name in ("pendubot", "realaigym-pendubot"):
        x = np.zeros((2, plant.n_state))
        f, g = np.empty((2, plant.n_state)), np.empty((2, plant.n_state, plant.n_actuated))
        kernel = affine_kernel(plant.derivative)
        kernel(x, task.plant_params().to_array(), f, g)
        report["affine " + plant.name] = counts(kernel)
step(configure("hpend-step", plant="pymunk"))
for name in ("observe", "apply_actions", "finish_step"):
    report[name] = counts(getattr(core, name))
print(json.dumps(report))
"""


def run_child(code: str, **env: str) -> str:
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env={**os.environ, **env}, check=False
    )
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_a_new_process_loads_every_kernel_from_the_cache():
    run_child(CHILD)  # warm-up: compiles what the cache lacks (nothing, once the suite has run)
    report = json.loads(run_child(CHILD))
    assert {key for key in report if key.startswith("step ")} == {f"step {name}" for name in PLANTS}
    assert {"affine pendubot", "affine realaigym-pendubot", "observe", "finish_step"} <= set(report)
    compiled = {key: counts for key, counts in report.items() if counts[1] or not counts[0]}
    assert not compiled, f"compiled again instead of loaded from the cache: {compiled}"


# Steps each named task's simulator once from one state and prints the states reached.
STEP_CHILD = """
import json, sys
import numpy as np
from fuzzygym.envs.core import TaskSimulator
from fuzzygym.envs.tasks import get_task
reached = {}
for name in sys.argv[1:]:
    task = get_task(name)
    sim = TaskSimulator(task, 2)
    sim.set_state(np.arange(2), np.tile(np.asarray(sim.initial_state) + 0.1, (2, 1)))
    sim.step(np.full((2, task.plant_model.n_actuated), 0.3))
    reached[name] = sim.state[0].tolist()
print(json.dumps(reached))
"""


@pytest.mark.slow
def test_kernels_cached_by_different_processes_step_their_own_plants_when_loaded_together(tmp_path):
    """Two plants' step kernels compiled and cached by two processes, then loaded by a third:
    each steps its own plant (numba names the RK4 compiled into a kernel after its qualified name
    and a per-process counter; with one name for every plant's RK4 the second kernel loaded ran
    the first one's, realaigym-pendubot's velocities never changing)."""
    tasks = ["vpend-gerber", "realaigym-pendubot"]
    cache = {"NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    for task in tasks:
        run_child(STEP_CHILD.replace("sys.argv[1:]", repr([task])), **cache)
    together = json.loads(run_child(STEP_CHILD.replace("sys.argv[1:]", repr(tasks)), **cache))
    fresh = json.loads(
        run_child(STEP_CHILD.replace("sys.argv[1:]", repr(tasks)), NUMBA_CACHE_DIR=str(tmp_path / "fresh"))
    )
    assert together == fresh
    assert fresh["realaigym-pendubot"][2] != 0.1  # the step moved the velocity it started with


def test_the_two_pendubots_have_kernels_of_their_own():
    # Their step kernels take the same argument types: only the cache name keeps them apart.
    first, second = PLANTS["pendubot"].derivative, PLANTS["realaigym-pendubot"].derivative
    assert core.step_kernel(first).py_func.__qualname__ != core.step_kernel(second).py_func.__qualname__
    assert affine_kernel(first).py_func.__qualname__ != affine_kernel(second).py_func.__qualname__


# A plant in a module of its own and a kernel compiled for it from a template in another.
PLANT_MODULE = """
from numba import njit

@njit(cache=True)
def derivative(x, out):
    out[0] = {factor} * x[0]
"""
KERNEL_MODULE = """
import cache_test_plant
from fuzzygym.envs.plants.kernels import plant_kernel, unbound

_derivative = unbound("_derivative")

def _template(x, out):
    _derivative(x, out)
    return out[0]

kernel = plant_kernel(_template, {"_derivative": cache_test_plant.derivative})
"""
KERNEL_CHILD = """
import numpy as np
from cache_test_kernel import kernel
value = kernel(np.ones(1), np.zeros(1))
print(value, sum(kernel.stats.cache_hits.values()), sum(kernel.stats.cache_misses.values()))
"""


def test_an_edited_plant_is_compiled_again_not_loaded_stale(tmp_path):
    # numba checks the stamp of the template's file only; the cache name carries the plant's.
    (tmp_path / "cache_test_kernel.py").write_text(KERNEL_MODULE)
    plant = tmp_path / "cache_test_plant.py"
    env = {"PYTHONPATH": str(tmp_path)}
    plant.write_text(PLANT_MODULE.format(factor="2.0"))
    assert run_child(KERNEL_CHILD, **env).split() == ["2.0", "0", "1"]
    assert run_child(KERNEL_CHILD, **env).split() == ["2.0", "1", "0"]
    plant.write_text(PLANT_MODULE.format(factor="3.25"))  # another size too: numba's stamp of the plant
    assert run_child(KERNEL_CHILD, **env).split() == ["3.25", "0", "1"]
    assert run_child(KERNEL_CHILD, **env).split() == ["3.25", "1", "0"]


_double = unbound("_double")


def _twice(x):  # pragma: no cover - compiled
    return _double(x) + _double(x)


@njit
def _double_impl(x):  # pragma: no cover - compiled
    return 2.0 * x


def test_without_a_cache_directory_a_kernel_is_compiled_in_process(monkeypatch):
    if not hasattr(config, "CACHE_LOCATOR_CLASSES"):
        pytest.skip("this numba has no NUMBA_CACHE_LOCATOR_CLASSES")
    # A locator that finds nothing outside IPython: numba has nowhere to cache.
    monkeypatch.setattr(config, "CACHE_LOCATOR_CLASSES", "IPythonCacheLocator")
    kernel = plant_kernel(_twice, {"_double": _double_impl})
    assert kernel(1.5) == 6.0
    assert kernel.stats.cache_path is None


def test_a_binding_without_a_name_a_new_process_finds_is_not_cached():
    kernel = plant_kernel(_twice, {"_double": njit(lambda x: 2.0 * x)})
    assert kernel(np.float64(1.5)) == 6.0
    assert kernel.stats.cache_path is None
