"""fuzzygym environments: plant models, the task registry, and Gymnasium environments.

``import fuzzygym.envs`` registers one Gymnasium id per task in the ``fuzzygym`` namespace, each with
a single-environment entry point, a natively batched ``vector_entry_point`` and the task's
``max_episode_steps`` (its horizon over its control period: the step the environment truncates on
itself, so that Gymnasium's ``TimeLimit`` ends an episode where it always ended and time-aware
wrappers read the true length).
"""

import gymnasium

from fuzzygym.envs.core import TaskSimulator
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.integrate import simulate
from fuzzygym.envs.linearize import linearize
from fuzzygym.envs.plants import PLANTS, Plant, PlantParams, get_plant
from fuzzygym.envs.tasks import TASKS, Reference, TaskSpec, configure, get_task
from fuzzygym.envs.vector import FuzzyGymVectorEnv

for _task in TASKS.values():
    if _task.env_id not in gymnasium.registry:
        gymnasium.register(
            id=_task.env_id,
            entry_point="fuzzygym.envs.env:FuzzyGymEnv",
            vector_entry_point="fuzzygym.envs.vector:FuzzyGymVectorEnv",
            kwargs={"task": _task.name},
            max_episode_steps=_task.horizon_steps,
        )

__all__ = [
    "PLANTS",
    "TASKS",
    "FuzzyGymEnv",
    "FuzzyGymVectorEnv",
    "Plant",
    "PlantParams",
    "Reference",
    "TaskSimulator",
    "TaskSpec",
    "configure",
    "get_plant",
    "get_task",
    "linearize",
    "simulate",
]
