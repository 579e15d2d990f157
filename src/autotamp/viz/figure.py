"""Figures without a screen: Agg canvases, sizes that follow the workspace, colours, and saving."""

from __future__ import annotations

from pathlib import Path

from matplotlib import patheffects
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure

from autotamp.world.model import Region, Scenario

__all__ = ["new_figure", "save_figure", "region_colours", "agent_colour", "DPI", "OUTLINE"]

DPI = 120
"""Resolution of saved pictures, in dots per inch."""
OUTLINE = [patheffects.withStroke(linewidth=2.2, foreground="white")]
"""A white halo that keeps dark text readable over coloured regions."""
_WALL = "#2f2f2f"
_PALETTE = ("#ff7f00", "#984ea3", "#e7298a", "#1b9e77", "#a65628", "#e41a1c", "#377eb8", "#666666")


def new_figure(scenario: Scenario, size: float = 6.0, projection: str | None = None) -> tuple[Figure, Axes]:
    """A figure on an Agg canvas whose shape follows the workspace's x/y proportions."""
    width, height = (scenario.workspace.upper - scenario.workspace.lower)[:2]
    aspect = float(height / width)
    if projection == "3d":
        figsize = (size * 1.25, size * 0.8)
    elif aspect <= 1:  # room for tick labels (left) and the title and x label (height)
        figsize = (size + 0.5, size * aspect + 0.7)
    else:
        figsize = (size / aspect + 0.5, size + 0.7)
    fig = Figure(figsize=figsize, dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig, fig.add_subplot(projection=projection)


def save_figure(fig: Figure, path: str | Path, dpi: int = DPI) -> Path:
    """Write ``fig`` to ``path`` (format from the suffix, e.g. .png or .svg); parent folders are made."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(target, dpi=dpi)
    return target


def region_colours(region: Region) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Face and edge colour: obstacles solid (walls dark), other regions translucent."""
    if region.obstacle:
        base = _WALL if region.colour in ("black", "k") else region.colour
        return to_rgba(base, 0.9), to_rgba(_WALL, 1.0)
    return to_rgba(region.colour, 0.35), to_rgba(_darker(region.colour), 0.9)


def _darker(colour: str) -> tuple[float, float, float]:
    r, g, b, _ = to_rgba(colour)
    if r + g + b > 2.7:  # white or nearly: outline it in grey
        return (0.45, 0.45, 0.45)
    return (0.7 * r, 0.7 * g, 0.7 * b)


def agent_colour(index: int) -> str:
    """A path colour per agent, distinct from one another."""
    return _PALETTE[index % len(_PALETTE)]
