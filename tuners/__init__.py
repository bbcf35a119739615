"""Tuners: Optuna searches a controller's declared parameters against a task's cost.

from fuzzygym.tuners import TuneConfig, tune, summarize
study = tune(TuneConfig(task="dr106-step", controller="fpid", trials=50))
"""

from fuzzygym.tuners.config import TuneConfig
from fuzzygym.tuners.objective import Cost, Scenario, draw_scenarios, evaluate
from fuzzygym.tuners.report import summarize, tuned_path
from fuzzygym.tuners.run import tune
from fuzzygym.tuners.storage import DEFAULT_STORAGE, open_storage

__all__ = [
    "DEFAULT_STORAGE",
    "Cost",
    "Scenario",
    "TuneConfig",
    "draw_scenarios",
    "evaluate",
    "open_storage",
    "summarize",
    "tune",
    "tuned_path",
]
