"""The horizontal pendulum (:mod:`fuzzygym.envs.plants.horizontal_pendulum`) as one pymunk rigid body.

The analytic model is ``J th'' = tau`` in the horizontal plane, so the space has no gravity.
The seed identifies only ``J``, the
inertia about the pin, so the build is a balanced uniform bar of mass ``m`` and length 2
pinned at its centre: its moment ``m 2^2 / 12 = m / 3`` about the centre of mass is the moment
about the pin, so ``m = 3 J`` reproduces ``J`` exactly (the length unit is schematic; the bar is
drawn as its half from the pin to ``(1, 0)``, the analytic drawing's rod).

Why balanced and not the thesis's point mass at the end of the rod: in the horizontal plane
the centre of mass position does not enter ``J th'' = tau``, but in pymunk an off-pin centre of
mass makes the pin carry the centripetal force, and the engine's velocity-level joint solver
then dissipates energy at a rate growing with ``omega^2 h`` (measured: a free rod at 30 rad/s
lost 30 % of its energy in 10 s with 10 substeps of 5 ms). With the centre of mass on the pin
the pin does no work and a free rotation keeps its energy to rounding.

State mapping: ``theta`` (rad, unwrapped) is the body's angle, the rod pointing along +x at 0
as in the analytic ``link_points``; ``dtheta`` (rad/s) its angular velocity. Torque in in-oz.
"""

from __future__ import annotations

import numpy as np

from fuzzygym.envs.pymunk_plants.simulator import Link, PymunkBuild

HALF_LENGTH = 1.0  # schematic length unit


def links(p: np.ndarray) -> tuple[Link, ...]:
    """The balanced bar for the packed ``HorizontalPendulumParams`` ``p = (J,)``."""
    inertia_about_pin = float(p[0])
    mass = 3.0 * inertia_about_pin / HALF_LENGTH**2
    return (
        Link(
            mass=mass,
            moment=mass * (2.0 * HALF_LENGTH) ** 2 / 12.0,  # = J: the centre of mass is the pin
            centre_of_mass=(0.0, 0.0),
            distal_joint=(HALF_LENGTH, 0.0),
        ),
    )


def gravity(p: np.ndarray) -> tuple[float, float]:
    """None: the pendulum turns in the horizontal plane."""
    return (0.0, 0.0)


BUILD = PymunkBuild(
    plant="horizontal-pendulum",
    links=links,
    gravity=gravity,
    # The pin does no work, so substeps only refine pymunk's semi-implicit Euler position update
    # (it lags the analytic motion by about half a substep); 10 substeps of 5 ms.
    default_substeps=10,
)
