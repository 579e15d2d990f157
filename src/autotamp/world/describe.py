"""The scene text an LLM reads: every region with its colour, function and box, the agents, the limits.

The text is deterministic (same scenario, same bytes), so prompts built from it cache.  Regions
come one per line in the scenario's order, numbered ``room1``, ``room2``, ... as the paper's
prefix syntax counts them, and each box is written with its axes named,
``x: [xmin, xmax], y: [ymin, ymax]`` (the published code labelled its boxes one way and printed
them another).
"""

from __future__ import annotations

from collections.abc import Sequence

from autotamp.stl.printer import format_number
from autotamp.world.geometry import AXES, Polytope
from autotamp.world.model import Agent, Region, Scenario

__all__ = ["describe_scene", "describe_region", "describe_agent", "box_text", "point_text"]


def point_text(values: Sequence[float]) -> str:
    """``(x, y(, z))`` with numbers in their shortest exact form."""
    return "(" + ", ".join(format_number(float(v)) for v in values) + ")"


def box_text(shape: Polytope) -> str:
    """``x: [xmin, xmax], y: [ymin, ymax](, z: [zmin, zmax])`` of the region's bounding box."""
    return ", ".join(
        f"{axis}: [{format_number(float(lo))}, {format_number(float(hi))}]"
        for axis, lo, hi in zip(AXES, shape.lower, shape.upper)
    )


def _shape_text(shape: Polytope) -> str:
    if shape.is_box:
        return box_text(shape)
    corners = ", ".join(point_text(v) for v in shape.vertices)
    return f"polygon with corners {corners} (within {box_text(shape)})"


def describe_region(region: Region, number: int) -> str:
    """One line: ``kitchen (room1): cyan, kitchen, x: [-1.2, -0.8], y: [-1.4, -0.7]``."""
    avoid = ", an obstacle (always avoided)" if region.obstacle else ""
    return f"- {region.name} (room{number}): {region.colour}, {region.function}{avoid}, {_shape_text(region.shape)}"


def describe_agent(agent: Agent, speed_norm: str) -> str:
    """One line with the agent's start, goal (if any), speed limit and size."""
    parts = [f"start {point_text(agent.start)}"]
    if agent.goal is not None:
        parts.append(f"must end at {point_text(agent.goal)}")
    parts.append(f"vmax {format_number(agent.vmax)} ({speed_norm} norm)")
    sizes = set(agent.extent)
    size = format_number(agent.extent[0]) if len(sizes) == 1 else point_text(agent.extent)
    parts.append(f"half-size {size}")
    return f"- {agent.name}: " + ", ".join(parts)


def describe_scene(scenario: Scenario) -> str:
    """The scene text for an LLM prompt (no trailing newline)."""
    lines = [f"Scenario: {scenario.name} ({scenario.dim}D)."]
    if scenario.description:
        lines.append(scenario.description)
    lines.append(f"Workspace: {box_text(scenario.workspace)}.")
    lines.append("Regions (roomN is the N-th; robots must not touch obstacles at any time):")
    lines.extend(describe_region(region, i) for i, region in enumerate(scenario.regions, start=1))
    noun = "Agent" if len(scenario.agents) == 1 else "Agents (they always keep clear of each other)"
    lines.append(f"{noun}:")
    lines.extend(describe_agent(agent, scenario.settings.speed_norm) for agent in scenario.agents)
    lines.append(f"Horizon: {format_number(scenario.horizon)} s.")
    limit = "none" if scenario.time_limit is None else f"{format_number(scenario.time_limit)} s"
    lines.append(f"Time limit: {limit}.")
    return "\n".join(lines)
