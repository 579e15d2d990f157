"""The 2D scene: workspace frame, coloured and labelled regions (walls dark), agents' starts and goals."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import Polygon, Rectangle

from autotamp.viz.figure import OUTLINE, agent_colour, new_figure, region_colours
from autotamp.world.model import Agent, Region, Scenario

__all__ = ["plot_scene", "draw_extent", "points_per_unit", "LabelStyle", "label_style", "is_labelled"]

_LABEL_MAX, _LABEL_MIN = 10.0, 6.5


def points_per_unit(ax: Axes, scenario: Scenario) -> float:
    """Typographic points per workspace unit along x, for sizing labels to their regions."""
    width_in = ax.figure.get_size_inches()[0] * ax.get_position().width
    span = float(scenario.workspace.upper[0] - scenario.workspace.lower[0])
    return 72.0 * width_in / span


@dataclass(frozen=True)
class LabelStyle:
    """How a region's name is written: font size (points), rotation (degrees), colour, white halo."""

    size: float
    rotation: int
    colour: str
    halo: bool


def label_style(region: Region, scale: float) -> LabelStyle:
    """The region's label as large as fits (upright in tall, narrow regions); ``scale``: points per unit."""
    width, height = (region.shape.upper - region.shape.lower)[:2] * scale
    chars = max(len(region.name), 3)
    flat = 0.85 * width / (0.62 * chars)
    upright = 0.85 * height / (0.62 * chars)
    rotation = 90 if upright > flat and height > 1.5 * width else 0
    size = float(np.clip(max(flat, upright) if rotation else flat, _LABEL_MIN, _LABEL_MAX))
    return LabelStyle(size, rotation, "white" if region.obstacle else "black", not region.obstacle)


def is_labelled(region: Region, label_walls: bool = False) -> bool:
    """Whether a scene shows the region's name: walls only when ``label_walls``."""
    return label_walls or region.kind != "wall"


def _label(ax: Axes, region: Region, scale: float) -> None:
    """The region's name at its centre (see :func:`label_style`)."""
    style = label_style(region, scale)
    x, y = region.shape.center[:2]
    ax.text(
        x,
        y,
        region.name,
        ha="center",
        va="center",
        fontsize=style.size,
        rotation=style.rotation,
        color=style.colour,
        path_effects=OUTLINE if style.halo else [],
        zorder=5,
        clip_on=True,
    )


def draw_extent(ax: Axes, agent: Agent, point: np.ndarray, colour: str, **style: object) -> Rectangle:
    """The agent's box drawn around ``point``."""
    half = np.asarray(agent.extent[:2])
    box = Rectangle(tuple(np.asarray(point[:2]) - half), *(2 * half), facecolor="none", edgecolor=colour, **style)
    ax.add_patch(box)
    return box


def _draw_agents(ax: Axes, scenario: Scenario) -> None:
    for index, agent in enumerate(scenario.agents):
        colour = agent_colour(index) if scenario.is_multi_agent else "black"
        start = np.asarray(agent.start)
        draw_extent(ax, agent, start, colour, linewidth=1.0, linestyle="--", zorder=6)
        ax.plot(*start[:2], "o", color=colour, markersize=6, zorder=7)
        if agent.goal is not None:
            ax.plot(*agent.goal[:2], "p", color=colour, markersize=9, markeredgecolor="white", zorder=7)
        if scenario.is_multi_agent:
            ax.annotate(
                agent.name,
                start[:2],
                xytext=(5, 5),
                textcoords="offset points",
                fontsize=8,
                color=colour,
                fontweight="bold",
                path_effects=OUTLINE,
                zorder=8,
            )


def plot_scene(
    scenario: Scenario,
    ax: Axes | None = None,
    *,
    label_walls: bool = False,
    agents: bool = True,
    title: str | None = None,
) -> Axes:
    """Draw the scene (a 3D scenario is drawn by :func:`plot_scene_3d`); returns the axes.

    Walls are not labelled unless ``label_walls``; ``agents`` draws starts (dot and box) and
    goals (pentagon).
    """
    if scenario.dim == 3:
        from autotamp.viz.scene3d import plot_scene_3d

        return plot_scene_3d(scenario, ax, agents=agents, title=title)
    if ax is None:
        _, ax = new_figure(scenario)
    lo, hi = scenario.workspace.lower, scenario.workspace.upper
    ax.add_patch(Rectangle(tuple(lo), *(hi - lo), facecolor="white", edgecolor="black", linewidth=1.5, zorder=0))
    scale = points_per_unit(ax, scenario)
    for region in scenario.regions:
        face, edge = region_colours(region)
        ax.add_patch(
            Polygon(
                region.shape.vertices,
                closed=True,
                facecolor=face,
                edgecolor=edge,
                linewidth=0.8,
                zorder=3 if region.obstacle else 2,
            )
        )
        if is_labelled(region, label_walls):
            _label(ax, region, scale)
    if agents:
        _draw_agents(ax, scenario)
    margin = 0.03 * float(np.max(hi - lo))
    ax.set_xlim(lo[0] - margin, hi[0] + margin)
    ax.set_ylim(lo[1] - margin, hi[1] + margin)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=8)
    ax.set_xlabel("x", fontsize=9)
    ax.set_ylabel("y", fontsize=9)
    ax.set_title(scenario.name if title is None else title, fontsize=11)
    return ax
