"""The fuzzy inference core: membership families, grid rule bases, seed 002's reasoning."""

from fuzzygym.controllers.fuzzy.membership import half_sine, tanh_pair, triangular
from fuzzygym.controllers.fuzzy.reasoning import quasi_linear_mean, tsukamoto_pair
from fuzzygym.controllers.fuzzy.rulebase import GridRuleBase

__all__ = ["GridRuleBase", "half_sine", "quasi_linear_mean", "tanh_pair", "triangular", "tsukamoto_pair"]
