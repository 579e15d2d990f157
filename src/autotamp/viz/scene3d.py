"""The 3D scene: translucent boxes for regions (obstacles more solid), labels, agents' starts and goals."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from autotamp.viz.figure import OUTLINE, agent_colour, new_figure, region_colours
from autotamp.world.geometry import Polytope
from autotamp.world.model import Scenario

__all__ = ["plot_scene_3d", "box_faces"]


def box_faces(shape: Polytope) -> list[np.ndarray]:
    """The six faces (4 corners each) of a 3D box's bounding box."""
    (x0, y0, z0), (x1, y1, z1) = shape.lower, shape.upper
    corners = np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)])
    # Corner index bits: x is 4, y is 2, z is 1.
    faces = ((0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5))
    return [corners[list(face)] for face in faces]


def plot_scene_3d(scenario: Scenario, ax: Axes | None = None, *, agents: bool = True, title: str | None = None) -> Axes:
    """Draw a 3D scenario in a 3D axes; returns the axes."""
    if scenario.dim != 3:
        raise ValueError(f"{scenario.name} is {scenario.dim}D; draw it with plot_scene")
    if ax is None:
        _, ax = new_figure(scenario, projection="3d")
    ax.computed_zorder = False  # draw in the order given: boxes, then labels and agents on top
    for region in scenario.regions:
        face, edge = region_colours(region)
        alpha = 0.35 if region.obstacle else 0.25
        ax.add_collection3d(
            Poly3DCollection(
                box_faces(region.shape),
                facecolor=(*face[:3], alpha),
                edgecolor=(*edge[:3], 0.7),
                linewidth=0.6,
                zorder=1,
            )
        )
    for region in scenario.regions:
        ax.text(*region.shape.center, region.name, fontsize=7, ha="center", va="center", zorder=5, path_effects=OUTLINE)
    if agents:
        for index, agent in enumerate(scenario.agents):
            colour = agent_colour(index)
            ax.scatter(*agent.start, color=colour, s=25, depthshade=False, zorder=6)
            ax.text(*agent.start, f"  {agent.name}", fontsize=7, color=colour, zorder=6, path_effects=OUTLINE)
            if agent.goal is not None:
                ax.scatter(*agent.goal, color=colour, marker="p", s=45, depthshade=False, zorder=6)
    lo, hi = scenario.workspace.lower, scenario.workspace.upper
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(hi - lo), zoom=1.2)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.tick_params(labelsize=7)
    ax.view_init(elev=24, azim=-128)
    ax.set_title(scenario.name if title is None else title, fontsize=11)
    return ax
