"""fuzzygym environments: plant models, the task registry, and Gymnasium environments.

``import envs`` registers one Gymnasium id per task in the ``fuzzygym`` namespace, each with
a single-environment entry point and a natively batched ``vector_entry_point``.
"""

import gymnasium

from envs.core import TaskSimulator
from envs.env import FuzzyGymEnv
from envs.integrate import simulate
from envs.linearize import linearize
from envs.plants import PLANTS, Plant, PlantParams, get_plant
from envs.tasks import TASKS, Reference, TaskSpec, configure, get_task
from envs.vector import FuzzyGymVectorEnv

for _task in TASKS.values():
    if _task.env_id not in gymnasium.registry:
        gymnasium.register(
            id=_task.env_id,
            entry_point="envs.env:FuzzyGymEnv",
            vector_entry_point="envs.vector:FuzzyGymVectorEnv",
            kwargs={"task": _task.name},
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
