"""A second physics engine: the analytic plants rebuilt as pymunk rigid bodies.

Select it on any task whose plant has a build here with ``plant="pymunk"``::

    gymnasium.make("fuzzygym/PendubotBalance-v1", plant="pymunk", viscous_friction=0.01)

The environment is otherwise the same: observation, action, reward, goal, divergence, info and
truncation are computed by the same compiled code as on the analytic engine
(:mod:`fuzzygym.envs.core`); only the integration over a control period is pymunk's. Layout:

- :mod:`fuzzygym.envs.pymunk_plants.simulator`: the shared chain of rigid links on pivot joints (state
  mapping, torques, friction, substeps, drawing) and the batch of copies.
- one module per plant (``horizontal_pendulum``, ``vertical_pendulum``, ``pendubot``): the link
  masses, centres of mass and moments that reproduce the analytic parameters.

The DR-106 arm (a 3-D arm) and the RealAIGym Pendubot have no build.
"""

from fuzzygym.envs.pymunk_plants import horizontal_pendulum, pendubot, vertical_pendulum
from fuzzygym.envs.pymunk_plants.simulator import Link, PymunkBatch, PymunkBuild, PymunkChain

PYMUNK_BUILDS: dict[str, PymunkBuild] = {
    module.BUILD.plant: module.BUILD for module in (horizontal_pendulum, vertical_pendulum, pendubot)
}


def get_build(plant: str) -> PymunkBuild:
    """The pymunk build of the analytic plant ``plant``, or ``ValueError`` naming it."""
    try:
        return PYMUNK_BUILDS[plant]
    except KeyError:
        raise ValueError(
            f"plant {plant!r} has no pymunk build; plant='pymunk' works for {sorted(PYMUNK_BUILDS)}"
        ) from None


__all__ = ["PYMUNK_BUILDS", "Link", "PymunkBatch", "PymunkBuild", "PymunkChain", "get_build"]
