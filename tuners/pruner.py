"""The pruner of every single-objective study: stop a trial whose latest intermediate cost is
worse than the median of the completed trials' at the same step.

A trial reports the partial cost of its episode at checkpoints (ITAE, ISE, IAE and effort only
grow, so each report is a lower bound of the final cost), or, scored on several scenarios one
by one, the running aggregate after each. Optuna's ``MedianPruner`` compares a trial's *best*
intermediate value — its smallest, when minimising — which suits learning curves that improve
and not costs that grow: the best of a partial ITAE is always its first report, before the
warm-up, so a nominal study never pruned a trial (found, and tested, when studies were
batched). This pruner compares the latest report instead.
"""

from __future__ import annotations

import math

import numpy as np
import optuna
from optuna.trial import FrozenTrial, TrialState


class LatestMedianPruner(optuna.pruners.BasePruner):
    """Prune when the trial's latest intermediate value is above the median of the completed
    trials' values at that step (studies minimise), once ``n_startup_trials`` trials completed
    and from step ``n_warmup_steps`` on. A NaN report prunes."""

    def __init__(self, n_startup_trials: int = 5, n_warmup_steps: int = 2):
        self.n_startup_trials, self.n_warmup_steps = n_startup_trials, n_warmup_steps

    def prune(self, study: optuna.Study, trial: FrozenTrial) -> bool:
        step = trial.last_step
        if step is None or step < self.n_warmup_steps:
            return False
        completed = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
        if len(completed) < self.n_startup_trials:
            return False
        others = [t.intermediate_values[step] for t in completed if step in t.intermediate_values]
        value = trial.intermediate_values[step]
        if math.isnan(value):
            return True
        finite = [v for v in others if math.isfinite(v)]
        return bool(finite) and value > float(np.median(finite))
