"""Pictures of scenarios and plans (matplotlib on the Agg canvas: no screen needed).

- :func:`plot_scene`: the workspace with coloured, labelled regions, walls dark, agents' starts/goals;
- :func:`plot_scene_3d`: the same for a 3D scenario;
- :func:`plot_plan`: paths over the scene, agent boxes at the waypoints, time ticks;
- :func:`animate_plan`: a GIF of a (multi-agent) plan;
- :func:`save_figure`: write a figure to a file.
"""

from autotamp.viz.figure import save_figure
from autotamp.viz.plan import animate_plan, plot_plan
from autotamp.viz.scene import plot_scene
from autotamp.viz.scene3d import plot_scene_3d

__all__ = ["plot_scene", "plot_scene_3d", "plot_plan", "animate_plan", "save_figure"]
