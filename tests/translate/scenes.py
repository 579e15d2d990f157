"""The built-in scenarios the translator is tested on, grouped by data file (scenario family)."""

from __future__ import annotations

from functools import cache

from autotamp.world.files import load_scenario
from autotamp.world.model import Scenario

FAMILIES = {
    "houseworld": ("houseworld", "houseworld2"),
    "chip": ("chip-env1", "chip-env2", "chip-env3"),
    "overcooked": ("overcooked", "overcooked-v2", "overcooked-v3"),
    "rover": ("rover", "rover-v2", "rover-v3"),
    "wall": ("wall", "wall-v2", "wall-v3"),
}
"""Scenario family (one data file each) -> the built-in scenarios in it."""

ALL_SCENARIOS = tuple(name for names in FAMILIES.values() for name in names)


@cache
def scenario(name: str) -> Scenario:
    return load_scenario(name)
