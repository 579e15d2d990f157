"""Pictures: every built-in scene is drawn; plans and animations come out as real images."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from matplotlib.patches import Rectangle
from PIL import Image

from autotamp.trajectory import Plan, Trajectory
from autotamp.viz import animate_plan, plot_plan, plot_scene, plot_scene_3d, save_figure
from autotamp.viz.figure import DPI
from autotamp.world.files import list_scenarios, load_scenario
from autotamp.world.model import Scenario


def _assert_picture(path: Path, size: tuple[int, int] | None = None) -> np.ndarray:
    """A real image: the expected size, and far from blank (many distinct, varied pixels)."""
    with Image.open(path) as image:
        rgb = image.convert("RGB")
        if size is not None:
            assert image.size == size
    pixels = np.asarray(rgb, dtype=float)
    assert pixels.std() > 20
    assert len(rgb.getcolors(maxcolors=1 << 24)) > 50
    return pixels


def _expected_size(ax) -> tuple[int, int]:
    width, height = ax.figure.get_size_inches()
    return round(width * DPI), round(height * DPI)


@pytest.mark.parametrize("name", list_scenarios())
def test_every_built_in_scene_is_drawn(name: str, tmp_path: Path) -> None:
    ax = plot_scene(load_scenario(name))
    path = save_figure(ax.figure, tmp_path / "deep" / f"{name}.png")
    _assert_picture(path, _expected_size(ax))


def test_walls_are_dark_and_labels_name_the_rooms(tmp_path: Path) -> None:
    house = load_scenario("houseworld")
    ax = plot_scene(house)
    labels = {text.get_text() for text in ax.texts}
    assert {"kitchen", "living_room", "master_bedroom"} <= labels and "wall1" not in labels
    assert "wall1" in {text.get_text() for text in plot_scene(house, label_walls=True).texts}
    pixels = _assert_picture(save_figure(ax.figure, tmp_path / "house.png"))
    # The left wall (x = -1.5) is drawn dark: sample the picture along its middle.
    x0, x1 = ax.get_xlim()
    column = int(
        (-1.5 - x0) / (x1 - x0) * ax.get_position().width * pixels.shape[1] + ax.get_position().x0 * pixels.shape[1]
    )
    assert pixels[pixels.shape[0] // 2, column - 1 : column + 2].mean() < 90


def _straight_plan(scenario: Scenario, targets: list[str]) -> Plan:
    trajectories = []
    for agent, target in zip(scenario.agents, targets):
        centre = tuple(scenario.region(target).shape.center)
        middle = tuple((np.asarray(agent.start) + np.asarray(centre)) / 2)
        trajectories.append(Trajectory(agent.name, (0.0, 1.0, 2.5), (agent.start, middle, centre)))
    return Plan(tuple(trajectories))


def test_plans_are_drawn_with_paths_boxes_and_time_ticks(tmp_path: Path) -> None:
    wall = load_scenario("wall")
    plan = _straight_plan(wall, ["g1", "g2", "g3", "g4"])
    ax = plot_plan(wall, plan)
    ticks = [t.get_text() for t in ax.texts if t.get_text().endswith("s")]
    assert {"0s", "2.5s"} <= set(ticks)
    boxes = [p for p in ax.patches if isinstance(p, Rectangle) and p.get_width() == pytest.approx(0.3)]
    assert len(boxes) == 4 * 3  # an agent box at every waypoint
    assert [line.get_label() for line in ax.get_legend().get_lines()] == ["a1", "a2", "a3", "a4"]
    _assert_picture(save_figure(ax.figure, tmp_path / "plan.png"), _expected_size(ax))


def test_plans_must_match_the_scenario() -> None:
    house = load_scenario("houseworld")
    with pytest.raises(KeyError, match="unknown agent 'a9'"):
        plot_plan(house, Plan.single(Trajectory("a9", (0, 1), ((0, 0), (1, 1)))))
    with pytest.raises(ValueError, match="is 3D; houseworld is 2D"):
        plot_plan(house, Plan.single(Trajectory("robot", (0, 1), ((0, 0, 0), (1, 1, 1)))))


def test_a_multi_agent_plan_animates_into_a_gif(tmp_path: Path) -> None:
    wall = load_scenario("wall")
    path = animate_plan(
        wall, _straight_plan(wall, ["g1", "g2", "g3", "g4"]), tmp_path / "wall.gif", fps=2, max_frames=4
    )
    with Image.open(path) as gif:
        assert gif.format == "GIF" and gif.n_frames == 4
        frames = []
        for k in range(gif.n_frames):
            gif.seek(k)
            frames.append(np.asarray(gif.convert("RGB"), dtype=float))
    assert frames[0].std() > 20
    assert np.abs(frames[0] - frames[-1]).mean() > 0.1  # the agents moved


def test_3d_scenes_and_plans(tmp_path: Path) -> None:
    drones = load_scenario("drone-window")
    ax = plot_scene_3d(drones)
    assert ax.name == "3d"
    assert plot_scene(drones).name == "3d"
    _assert_picture(save_figure(ax.figure, tmp_path / "scene3d.png"), _expected_size(ax))
    plan = _straight_plan(drones, ["pad1", "pad2", "pad3", "pad4"])
    _assert_picture(save_figure(plot_plan(drones, plan).figure, tmp_path / "plan3d.png"))
    path = animate_plan(drones, plan, tmp_path / "drones.gif", max_frames=3)
    with Image.open(path) as gif:
        assert gif.n_frames == 3
    with pytest.raises(ValueError, match="is 2D; draw it with plot_scene"):
        plot_scene_3d(load_scenario("wall"))


def test_time_labels_thin_out_but_keep_both_ends() -> None:
    from autotamp.viz.plan import _ticked

    points = np.array([[0, 0], [1, 0], [1.01, 0], [2, 0], [2.01, 0]])
    assert _ticked(points, 0.5) == [0, 1, 4]
    assert _ticked(np.array([[0, 0], [0.1, 0]]), 0.5) == [0, 1]
    assert _ticked(np.array([[0, 0]]), 0.5) == [0]
