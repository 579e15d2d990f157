"""The world model: geometry, regions, agents and scenarios; scenario files, scene text and case draws.

The values (:class:`Scenario` and what it holds) load eagerly; the file reader, the scene text and
the samplers load on first use, so importing the values stays light.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, DesignChoice, DrawRule, PlannerSettings, Region, Scenario, TimeLimitRule

_LAZY = {
    "load_scenario": "files",
    "read_scenario": "files",
    "list_scenarios": "files",
    "dump_scenario": "files",
    "scenario_schema": "files",
    "ScenarioError": "files",
    "describe_scene": "describe",
    "draw": "sampling",
    "draws": "sampling",
    "sample_case": "sampling",
    "CaseDraw": "sampling",
    "SamplingError": "sampling",
}

__all__ = [
    "Polytope", "Region", "Agent", "PlannerSettings", "Scenario", "DesignChoice", "DrawRule", "TimeLimitRule",
    *_LAZY,
]  # fmt: skip


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(import_module(f"autotamp.world.{_LAZY[name]}"), name)
    raise AttributeError(f"module 'autotamp.world' has no attribute {name!r}")
