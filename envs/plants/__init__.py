"""The plant models of MODELS.md, by name."""

from fuzzygym.envs.plants import dr106, horizontal_pendulum, pendubot, realaigym_pendubot, vertical_pendulum
from fuzzygym.envs.plants.base import Plant, PlantParams

PLANTS: dict[str, Plant] = {
    module.PLANT.name: module.PLANT
    for module in (horizontal_pendulum, vertical_pendulum, dr106, pendubot, realaigym_pendubot)
}


def get_plant(name: str) -> Plant:
    try:
        return PLANTS[name]
    except KeyError:
        raise ValueError(f"unknown plant {name!r}; choose one of {sorted(PLANTS)}") from None


__all__ = ["PLANTS", "Plant", "PlantParams", "get_plant"]
