"""Controllers: one interface (:class:`Controller`), the fuzzy core, the seeds' controllers
and the classical baselines, by name through :func:`make`.

    from fuzzygym import controllers
    ctrl = controllers.make("fpd", "hpend-step", Tmax=80.0)
    trace = controllers.run_episode(ctrl)

Each controller module registers its classes with :func:`register` when imported below.
"""

from fuzzygym.controllers import adaptive, fpd, lqr, natural, pendubot_fuzzy, pendubot_ts, swingup  # noqa: F401
from fuzzygym.controllers.adapter import EpisodeTrace, run_episode, torque_to_action
from fuzzygym.controllers.base import Controller, Parameter, load_parameter_file
from fuzzygym.controllers.registry import CONTROLLERS, get_controller, make, register, supported

__all__ = [
    "CONTROLLERS",
    "Controller",
    "EpisodeTrace",
    "Parameter",
    "get_controller",
    "load_parameter_file",
    "make",
    "register",
    "run_episode",
    "supported",
    "torque_to_action",
]
