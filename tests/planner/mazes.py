"""Small random key-door mazes (:mod:`autotamp.world.maze`) for the cell and discrete-plan tests."""

from __future__ import annotations

from hypothesis import assume
from hypothesis import strategies as st

from autotamp.world.maze import Maze, MazeError, maze_scenario
from autotamp.world.model import Scenario

mazes = st.builds(Maze, size=st.integers(3, 4), doors=st.integers(0, 2), goals=st.integers(1, 2), robots=st.just(1), seed=st.integers(0, 50))
"""Mazes of 3 x 3 or 4 x 4 cells, up to two key-door pairs and two goals, one robot."""


def maze_world(maze: Maze) -> Scenario:
    """The maze's scenario; hypothesis skips a maze whose doors do not fit."""
    try:
        return maze_scenario(maze)
    except MazeError:
        assume(False)
        raise

team_mazes = st.builds(Maze, size=st.integers(4, 5), doors=st.integers(0, 2), goals=st.integers(1, 2), robots=st.integers(2, 3), seed=st.integers(0, 50))
"""Mazes of 4 x 4 or 5 x 5 cells with two or three robots."""


@st.composite
def maze_tasks(draw, sizes: st.SearchStrategy[Maze] = mazes) -> tuple[Scenario, str]:
    """A maze and a spec in the fragment: goals and keys visited (some in order, some stayed in,
    some by a deadline), each door shut until its key or throughout."""
    world = maze_world(draw(sizes))
    horizon = world.horizon
    goals = [r.name for r in world.regions if r.kind == "goal"]
    keys = [r.name for r in world.regions if r.kind == "key"]
    parts = []
    for name in goals:
        stay = draw(st.sampled_from(["", "G[0,0.5] ", "G[0,1.5] "]))
        deadline = draw(st.sampled_from([horizon, horizon / 4]))
        parts.append(f"F[0,{deadline:g}] {stay}enter({name})")
    for k, key in enumerate(keys):
        door = f"door{k + 1}"
        if draw(st.booleans()):
            parts.append(f"not_enter({door}) U[0,{horizon:g}] enter({key})")  # used once its key is held
        else:
            parts.append(f"G[0,{horizon:g}] not_enter({door})")  # never used
    if len(goals) > 1 and draw(st.booleans()):
        parts.append(f"F[0,{horizon:g}] (enter({goals[1]}) & F[0,{horizon:g}] enter({goals[0]}))")
    return world, " & ".join(parts)
