"""What every plant model provides, and the checked parameter records they share.

A plant is a pure function ``derivative(t, x, tau, p, out)`` compiled with numba: ``x`` is one
state (positions then velocities), ``tau`` the torques on the actuated joints, ``p`` the
parameters packed as a float64 vector in the field order of the plant's parameter dataclass,
and ``out`` receives ``dx/dt``. The integrator (:mod:`fuzzygym.envs.integrate`) runs it over a whole
batch of states at once, so one compiled core serves a single environment and a batch of
thousands alike.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from fuzzygym.envs import checks

# Checks a parameter may declare in its field metadata.
POSITIVE = "positive"
NONNEGATIVE = "nonnegative"
FINITE = "finite"


def param(default: float, unit: str, meaning: str, check: str = POSITIVE) -> Any:
    """A numeric plant parameter with its unit, meaning and validity check."""
    return field(default=default, metadata={"unit": unit, "meaning": meaning, "check": check})


def choice(default: str, choices: tuple[str, ...], meaning: str) -> Any:
    """A parameter that takes one of a fixed set of names (packed as its index)."""
    return field(default=default, metadata={"choices": choices, "meaning": meaning})


@dataclass(frozen=True)
class PlantParams:
    """Base of every plant's parameter record: validated on construction, packed for numba.

    Subclasses are frozen dataclasses whose fields are declared with :func:`param` or
    :func:`choice`. ``presets`` names whole parameter sets (e.g. hardware designs) that
    ``with_overrides({"preset": name, ...})`` applies before the other overrides.
    """

    presets: ClassVar[Mapping[str, Mapping[str, float]]] = {}

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            choices = f.metadata.get("choices")
            if choices is not None:
                if value not in choices:
                    raise ValueError(f"{type(self).__name__}.{f.name} = {value!r} is not one of {choices}")
                continue
            if not checks.is_real(value):
                raise ValueError(
                    f"{type(self).__name__}.{f.name} = {value!r} must be a real number "
                    f"({f.metadata.get('unit', '')})"
                )
            if not isinstance(value, (int, float)):  # a numpy scalar: keep the Python number
                value = float(value)
                object.__setattr__(self, f.name, value)
            check = f.metadata.get("check", POSITIVE)
            if not math.isfinite(value):
                raise ValueError(f"{type(self).__name__}.{f.name} = {value!r} must be finite")
            if check == POSITIVE and value <= 0:
                raise ValueError(
                    f"{type(self).__name__}.{f.name} = {value!r} must be > 0 "
                    f"({f.metadata['meaning']}, {f.metadata['unit']})"
                )
            if check == NONNEGATIVE and value < 0:
                raise ValueError(
                    f"{type(self).__name__}.{f.name} = {value!r} must be >= 0 "
                    f"({f.metadata['meaning']}, {f.metadata['unit']})"
                )

    @classmethod
    def names(cls) -> tuple[str, ...]:
        return tuple(f.name for f in dataclasses.fields(cls))

    def with_overrides(self, overrides: Mapping[str, Any] | None) -> PlantParams:
        """A copy with ``overrides`` applied; unknown names raise ``ValueError``."""
        if not overrides:
            return self
        if not isinstance(overrides, Mapping):
            raise ValueError(f"params must be a mapping of parameter names, got {overrides!r}")
        overrides = dict(overrides)
        base = self
        if "preset" in overrides:
            preset = overrides.pop("preset")
            if preset not in self.presets:
                raise ValueError(
                    f"unknown preset {preset!r} for {type(self).__name__}; "
                    f"choose one of {sorted(self.presets)}"
                )
            base = dataclasses.replace(self, **self.presets[preset])
        unknown = sorted(set(overrides) - set(self.names()))
        if unknown:
            raise ValueError(
                f"unknown parameter(s) {unknown} for {type(self).__name__}; "
                f"allowed: {list(self.names())}" + (" and 'preset'" if self.presets else "")
            )
        return dataclasses.replace(base, **overrides)

    def to_array(self) -> np.ndarray:
        """The parameters as the float64 vector ``derivative`` reads (choices as indices)."""
        values = []
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            choices = f.metadata.get("choices")
            values.append(choices.index(value) if choices is not None else value)
        return np.asarray(values, dtype=np.float64)

    def as_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class Plant:
    """A plant model: its state layout, parameters, dynamics, energy and drawing geometry.

    Attributes:
        name: registry key.
        joint_names: one name per degree of freedom; the state is
            ``(positions..., velocities...)`` in this order, angles in radians.
        actuated: indices of the joints that receive a torque, in the order of ``tau``.
        params_type: the parameter dataclass (its defaults are the nominal plant).
        derivative: numba-compiled ``(t, x, tau, p, out) -> None`` writing ``dx/dt`` into ``out``.
        energy: ``(x, params) -> E`` for states of shape ``(..., 2 * n_dof)``; numpy.
        link_points: ``(x, params) -> [(x, y), ...]`` joint positions from the base, for drawing
            (metres, or schematic lengths where the seed gives none).
        torque_unit: unit of ``tau`` (the seeds use in-oz and amplifier volts besides N m).
        mass_matrix: optional ``(x, params) -> M`` the inertia matrix ``(n_dof, n_dof)`` at one
            state ``(2 n_dof,)`` (or ``(..., n_dof, n_dof)`` for a batch of states), in the plant's
            units (torque per rad/s^2), such that ``M(x) th'' = forces + tau`` on fully actuated
            plants. Model-based controllers (natural control) read it; ``None`` where a plant
            does not provide one.
    """

    name: str
    joint_names: tuple[str, ...]
    actuated: tuple[int, ...]
    params_type: type[PlantParams]
    derivative: Callable[..., None]
    energy: Callable[[np.ndarray, Any], np.ndarray]
    link_points: Callable[[np.ndarray, Any], list[tuple[float, float]]]
    torque_unit: str = "N m"
    mass_matrix: Callable[[np.ndarray, Any], np.ndarray] | None = None

    @property
    def n_dof(self) -> int:
        return len(self.joint_names)

    @property
    def n_state(self) -> int:
        return 2 * self.n_dof

    @property
    def n_actuated(self) -> int:
        return len(self.actuated)

    @property
    def state_names(self) -> tuple[str, ...]:
        return self.joint_names + tuple(f"d{name}" for name in self.joint_names)

    def params(self, overrides: Mapping[str, Any] | None = None) -> PlantParams:
        """The nominal parameters with ``overrides`` applied and checked."""
        return self.params_type().with_overrides(overrides)

    def dxdt(self, x: np.ndarray, tau: np.ndarray, params: PlantParams, t: float = 0.0):
        """``dx/dt`` at one state (a convenience for analysis; the simulator uses the kernel)."""
        out = np.empty(self.n_state)
        self.derivative(
            float(t),
            np.asarray(x, dtype=np.float64),
            np.atleast_1d(np.asarray(tau, dtype=np.float64)),
            params.to_array(),
            out,
        )
        return out
