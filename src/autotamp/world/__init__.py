"""The world model: geometry, regions, agents and scenarios."""

from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, PlannerSettings, Region, Scenario

__all__ = ["Polytope", "Region", "Agent", "PlannerSettings", "Scenario"]
