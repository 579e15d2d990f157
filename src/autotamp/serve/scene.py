"""Scenarios as drawing data for the page: regions with colours and labels, robots with their extent.

Colours and label sizes come from :mod:`autotamp.viz`, so the page's SVG map looks like the PNGs.
A 3D scenario is drawn from above: each region's footprint, its height range in its label.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from autotamp.stl.check import check
from autotamp.stl.explain import explain
from autotamp.viz.figure import agent_colour, region_colours
from autotamp.viz.scene import is_labelled, label_style
from autotamp.world.model import Region, Scenario

__all__ = ["MAP_PIXELS", "css_colour", "scene_data", "summary", "examples", "reference_example"]

MAP_PIXELS = 432.0
"""Size of the map's longer side in SVG units: the PNG's 6 inches at 72 points, so labels fit as they do there."""


def css_colour(rgba: tuple[float, ...]) -> str:
    """An RGBA tuple (0..1) as CSS ``rgba(r, g, b, a)``."""
    r, g, b, a = (list(rgba) + [1.0])[:4]
    return f"rgba({round(r * 255)}, {round(g * 255)}, {round(b * 255)}, {round(a, 3)})"


def _points(region: Region, three_d: bool) -> list[list[float]]:
    if three_d:
        (x0, y0), (x1, y1) = region.shape.lower[:2], region.shape.upper[:2]
        return [[float(x0), float(y0)], [float(x1), float(y0)], [float(x1), float(y1)], [float(x0), float(y1)]]
    return [[float(x), float(y)] for x, y in region.shape.vertices[:, :2]]


def _region(region: Region, scale: float, three_d: bool) -> dict[str, Any]:
    face, edge = region_colours(region)
    style = label_style(region, scale)
    centre = region.shape.center
    return {
        "name": region.name,
        "kind": region.kind,
        "colour": region.colour,
        "function": region.function or region.kind,
        "obstacle": region.obstacle,
        "points": _points(region, three_d),
        "fill": css_colour(face),
        "stroke": css_colour(edge),
        "label": None if not is_labelled(region) else {
            "x": float(centre[0]), "y": float(centre[1]), "size": round(style.size, 2),
            "rotation": style.rotation, "colour": style.colour, "halo": style.halo,
        },
        "heights": [float(region.shape.lower[2]), float(region.shape.upper[2])] if three_d else None,
    }


def scene_data(scenario: Scenario) -> dict[str, Any]:
    """Everything the page draws: the workspace, the regions, the robots (start, goal, extent, colour)."""
    lower, upper = scenario.workspace.lower, scenario.workspace.upper
    span = float(max(upper[:2] - lower[:2]))
    scale = MAP_PIXELS / span
    three_d = scenario.dim == 3
    return {
        "dim": scenario.dim,
        "bounds": [float(lower[0]), float(upper[0]), float(lower[1]), float(upper[1])],
        "heights": [float(lower[2]), float(upper[2])] if three_d else None,
        "scale": scale,
        "regions": [_region(region, scale, three_d) for region in scenario.regions],
        "agents": [
            {
                "name": agent.name,
                "colour": agent_colour(index),
                "start": [float(x) for x in agent.start],
                "goal": None if agent.goal is None else [float(x) for x in agent.goal],
                "extent": [float(x) for x in agent.extent],
                "vmax": agent.vmax,
            }
            for index, agent in enumerate(scenario.agents)
        ],
    }


def summary(name: str, scenario: Scenario) -> dict[str, Any]:
    """One line of the scenario list."""
    return {
        "name": name,
        "dim": scenario.dim,
        "agents": len(scenario.agents),
        "regions": len(scenario.regions),
        "horizon": scenario.horizon,
        "description": scenario.description,
    }


def reference_example(scenario: Scenario) -> dict[str, str] | None:
    """The scenario's reference task (``reference_spec``, as ``autotamp solve`` plans it) in plain English."""
    if not scenario.reference_spec:
        return None
    checked = check(scenario.reference_spec, scenario.region_names, scenario.agent_names)
    if checked.formula is None:
        return None
    return {"instruction": explain(checked.formula, scenario), "stl": scenario.reference_spec, "source": "reference task"}


def examples(scenario: Scenario, tasks: Sequence[dict[str, str]]) -> list[dict[str, str]]:
    """The reference task first, then ``tasks`` (the dataset's tasks of this scenario), without repeats."""
    found: list[dict[str, str]] = []
    reference = reference_example(scenario)
    for example in [*([reference] if reference else []), *tasks]:
        if all(example["instruction"] != seen["instruction"] for seen in found):
            found.append(example)
    return found
