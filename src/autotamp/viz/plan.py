"""Plans over the scene: paths, agent boxes at the waypoints, time ticks; and an animated GIF."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.animation import PillowWriter
from matplotlib.axes import Axes
from matplotlib.lines import Line2D

from autotamp.stl.printer import format_number
from autotamp.trajectory import Plan, Trajectory
from autotamp.viz.figure import OUTLINE, agent_colour
from autotamp.viz.scene import draw_extent, plot_scene
from autotamp.world.model import Scenario

__all__ = ["plot_plan", "animate_plan"]

_TICK_SPACING = 0.05
"""Least distance between two time labels of one path, as a fraction of the workspace's size."""


def _check(scenario: Scenario, plan: Plan) -> None:
    for trajectory in plan:
        scenario.agent(trajectory.agent)  # KeyError naming the known agents
        if trajectory.dim != scenario.dim:
            raise ValueError(
                f"trajectory of {trajectory.agent!r} is {trajectory.dim}D; {scenario.name} is {scenario.dim}D"
            )


def _colour(scenario: Scenario, agent: str) -> str:
    return agent_colour(scenario.agent_names.index(scenario.agent(agent).name))


def _ticked(points: np.ndarray, spacing: float) -> list[int]:
    """Waypoints to label: the first, the last, and between them each one ``spacing`` past the previous label."""
    chosen = [0]
    for k in range(1, len(points)):
        if np.linalg.norm(points[k] - points[chosen[-1]]) >= spacing:
            chosen.append(k)
    last = len(points) - 1
    if chosen[-1] != last:
        if len(chosen) > 1:
            chosen.pop()  # a label just before the end gives way to the end's
        chosen.append(last)
    return chosen


def _time_ticks(ax: Axes, scenario: Scenario, trajectory: Trajectory, colour: str) -> None:
    spacing = _TICK_SPACING * float(np.max(scenario.workspace.upper - scenario.workspace.lower))
    for k in _ticked(trajectory.p, spacing):
        text = f"{format_number(round(trajectory.times[k], 2))}s"
        ax.annotate(
            text,
            trajectory.p[k][:2],
            xytext=(4, -9),
            textcoords="offset points",
            fontsize=7,
            color=colour,
            path_effects=OUTLINE,
            zorder=9,
        )


def plot_plan(
    scenario: Scenario,
    plan: Plan,
    ax: Axes | None = None,
    *,
    ticks: bool = True,
    extents: bool = True,
    title: str | None = None,
) -> Axes:
    """The scene with each agent's path and, in 2D, its box at every waypoint and the waypoints' times."""
    _check(scenario, plan)
    ax = plot_scene(scenario, ax, agents=False, title=title)
    three_d = scenario.dim == 3
    for trajectory in plan:
        colour = _colour(scenario, trajectory.agent)
        agent = scenario.agent(trajectory.agent)
        points = trajectory.p
        ax.plot(*points.T, "-", color=colour, linewidth=1.8, zorder=7, label=agent.name)
        ax.plot(*points.T, "o", color=colour, markersize=3.5, zorder=8)
        ax.plot(*points[0], "o", color="black", markersize=6, zorder=8)
        ax.plot(*points[-1], "p", color=colour, markeredgecolor="black", markersize=9, zorder=8)
        if extents and not three_d:
            for point in points:
                draw_extent(ax, agent, point, colour, linewidth=0.6, alpha=0.6, zorder=7)
        if ticks and not three_d:
            _time_ticks(ax, scenario, trajectory, colour)
    if len(plan) > 1 or three_d:
        ax.legend(loc="upper right", fontsize=8, framealpha=0.85)
    return ax


def animate_plan(
    scenario: Scenario, plan: Plan, path_gif: str | Path, *, fps: int = 10, max_frames: int = 150, dpi: int = 80
) -> Path:
    """Write a GIF of the plan: agents (with their boxes in 2D) moving over the scene, trails behind.

    Frames are evenly spaced in time from 0 to the plan's end, at most ``max_frames`` of them.
    """
    _check(scenario, plan)
    ax = plot_scene(scenario, agents=False)
    fig = ax.figure
    end = max(plan.end_time, 1e-9)
    times = np.linspace(0.0, end, int(np.clip(np.ceil(end * fps) + 1, 2, max_frames)))
    movers = []
    for trajectory in plan:
        colour = _colour(scenario, trajectory.agent)
        agent = scenario.agent(trajectory.agent)
        trail = ax.plot(*trajectory.p[:1].T, "-", color=colour, linewidth=1.6, zorder=7)[0]
        dot = ax.plot(*trajectory.p[:1].T, "o", color=colour, markersize=6, zorder=8, label=agent.name)[0]
        box = None if scenario.dim == 3 else draw_extent(ax, agent, trajectory.p[0], colour, linewidth=1.2, zorder=8)
        movers.append((trajectory, trail, dot, box))
    if len(plan) > 1:
        ax.legend(loc="upper right", fontsize=8, framealpha=0.85)
    clock = ax.set_title(f"{scenario.name}   t = {0:5.2f} s")  # sized now, so the layout leaves room
    fig.canvas.draw()
    fig.set_layout_engine("none")  # the layout is fixed now; redoing it every frame is slow

    def show(t: float) -> None:
        for trajectory, trail, dot, box in movers:
            history = np.vstack([trajectory.p[trajectory.t < t], trajectory.position(t)])
            _set_line(trail, history)
            _set_line(dot, history[-1:])
            if box is not None:
                half = np.asarray(scenario.agent(trajectory.agent).extent[:2])
                box.set_xy(tuple(history[-1, :2] - half))
        clock.set_text(f"{scenario.name}   t = {t:5.2f} s")

    target = Path(path_gif)
    target.parent.mkdir(parents=True, exist_ok=True)
    writer = PillowWriter(fps=fps)
    with writer.saving(fig, str(target), dpi):
        for t in times:
            show(float(t))
            writer.grab_frame()
    return target


def _set_line(line: Line2D, points: np.ndarray) -> None:
    if points.shape[1] == 3:
        line.set_data_3d(points[:, 0], points[:, 1], points[:, 2])  # type: ignore[attr-defined]
    else:
        line.set_data(points[:, 0], points[:, 1])
