"""Key-door mazes made to order: N x N cells, D key-door pairs, G goals, R robots, one seed.

:func:`maze_file` returns the data of an ordinary scenario file (the schema of
:mod:`autotamp.world.files`, walls as segments), :func:`maze_scenario` the scenario it loads to,
and ``autotamp maze --size 6 --doors 2 --goals 3 --robots 1 --seed 0 --out maze.yaml`` (or
``python -m autotamp.world.maze ... > maze.yaml``) writes one for every command that takes a
scenario file (``autotamp solve --scenario maze.yaml``).
The same arguments always give the same maze.

The maze is a spanning tree of the cells (a randomized depth-first search from robot 1's start
cell), so there is exactly one way between two cells.  Door ``i`` sits across a passage of the
tree and shuts the cells beyond it; key ``i`` lies where no door ``j >= i`` shuts it, so the keys
can be fetched in order and every door opened, and every goal is then reachable.  The other
robots start off robot 1's tour (keys in order, then the goals), so it never has to get past them.  The reference task (the oracle's spec) asks for every goal and keeps each door shut
until its key: ``not_enter(door_i) U enter(key_i)`` for one robot; for a team, every goal by some
robot and each robot kept out of a door until it has entered its key (or out of it throughout).
"""

from __future__ import annotations

import argparse
import json
import math
import random
import sys
from collections.abc import Iterator, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import yaml

from autotamp.world.model import Scenario

__all__ = ["Maze", "MazeError", "maze_file", "maze_scenario", "maze_text", "main"]

Cell = tuple[int, int]

CELL = 1.0
"""Side of a cell, in metres."""
WALL = 0.1
"""Half-thickness of every wall."""
EXTENT = 0.12
"""Half-size of a robot's box."""
BLOAT = 0.1
"""Clearance beyond the robots' boxes."""
VMAX = 1.0
"""Speed limit of every robot (l1 norm)."""
_TRIES = 200
"""Door placements tried before the maze is declared too small for its doors."""
_LIMITS = {"size": (2, 30), "doors": (0, 50), "goals": (1, 100), "robots": (1, 8)}


class MazeError(ValueError):
    """Arguments no maze can have; the message names the problem and the fix."""


@dataclass(frozen=True)
class Maze:
    """What to generate: ``size`` x ``size`` cells, ``doors`` key-door pairs, ``goals``, ``robots``, ``seed``."""

    size: int = 4
    doors: int = 1
    goals: int = 2
    robots: int = 1
    seed: int = 0

    def __post_init__(self) -> None:
        for name, (low, high) in _LIMITS.items():
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
                raise MazeError(f"maze {name} {value!r} is out of range; give a whole number in [{low}, {high}]")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int):
            raise MazeError(f"maze seed {self.seed!r} is not a whole number; give one, e.g. 0")
        needed = self.robots + self.doors + self.goals
        if needed > self.size * self.size:
            raise MazeError(
                f"a {self.size} x {self.size} maze has {self.size ** 2} cells, fewer than its {self.robots} robot(s), "
                f"{self.doors} key(s) and {self.goals} goal(s) need; make it larger or ask for fewer"
            )

    @property
    def name(self) -> str:
        return f"maze-{self.size}x{self.size}-d{self.doors}-g{self.goals}-r{self.robots}-s{self.seed}"


@dataclass(frozen=True)
class _Layout:
    """The maze as cells: the tree, the doors (child cells of their passages) and what lies where."""

    parent: dict[Cell, Cell | None]
    doors: tuple[Cell, ...]
    starts: tuple[Cell, ...]
    keys: tuple[Cell, ...]
    goals: tuple[Cell, ...]


def maze_scenario(maze: Maze) -> Scenario:
    """The scenario of :func:`maze_file`, loaded and checked by the scenario reader."""
    from autotamp.world.files import read_scenario

    return read_scenario(maze_file(maze), source=f"<{maze.name}>")


def maze_file(maze: Maze) -> dict[str, Any]:
    """The scenario file's data for ``maze`` (the same data for the same arguments)."""
    layout = _layout(maze)
    tour = _tour_edges(layout)
    horizon = float(math.ceil(1.5 * (tour + 2) * CELL / VMAX))
    segments = tour + maze.doors + maze.goals + 2
    regions = (
        [_box(f"goal{k + 1}", "goal", "blue", cell, 0.3) for k, cell in enumerate(layout.goals)]
        + [_box(f"key{k + 1}", "key", "yellow", cell, 0.2) for k, cell in enumerate(layout.keys)]
        + [_door(f"door{k + 1}", child, layout.parent[child]) for k, child in enumerate(layout.doors)]
        + [{"name": f"wall{k + 1}", "kind": "wall", "segment": list(segment)} for k, segment in enumerate(_walls(maze.size, layout.parent))]
    )
    robots = [
        {"name": f"r{k + 1}", "start": list(_centre(cell)), "extent": EXTENT, "vmax": VMAX} for k, cell in enumerate(layout.starts)
    ]
    return {
        "name": maze.name,
        "family": "maze",
        "description": (
            f"A generated {maze.size} x {maze.size} maze (seed {maze.seed}): {maze.doors} door(s), each shut until its "
            f"key is entered, {maze.goals} goal(s), {maze.robots} robot(s)."
        ),
        "workspace": [0.0, maze.size * CELL, 0.0, maze.size * CELL],
        "wall_half_width": WALL,
        "horizon": horizon,
        "planner": {"segments": segments, "bloat": BLOAT, "speed_norm": "l1"},
        "agents": robots,
        "regions": regions,
        "reference_spec": _spec(maze, horizon),
        "choices": [
            {"choice": "a spanning tree of the cells (randomized depth-first search)", "reason": "one way between any two cells: every door shuts off what lies beyond it"},
            {"choice": "key i where no door j >= i shuts it", "reason": "the keys can be fetched in order, so every door opens and every goal is reachable"},
            {"choice": f"horizon {horizon:g} s, {segments} segments", "reason": "1.5 times robot 1's tour (keys in order, then the goals) at vmax, and a waypoint per cell of it"},
        ],
    }


# -- the cells ------------------------------------------------------------------------------------
def _layout(maze: Maze) -> _Layout:
    """The tree, the doors and what lies where; a MazeError when no try fits the doors in."""
    rng = random.Random(maze.seed)
    cells = [(x, y) for x in range(maze.size) for y in range(maze.size)]
    root = rng.choice(cells)
    parent = _tree(maze.size, root, rng)
    children: dict[Cell, list[Cell]] = {cell: [] for cell in cells}
    for cell, up in parent.items():
        if up is not None:
            children[up].append(cell)
    edges = [cell for cell in cells if parent[cell] is not None]
    for _ in range(_TRIES):
        doors = tuple(rng.sample(edges, maze.doors))
        placed = _place(maze, cells, root, parent, children, doors, rng)
        if placed is not None:
            return _Layout(parent, doors, *placed)
    raise MazeError(
        f"no placement of {maze.doors} door(s) in a {maze.size} x {maze.size} maze leaves room for the keys and "
        f"robots in {_TRIES} tries; make it larger or ask for fewer doors or robots"
    )


def _tree(size: int, root: Cell, rng: random.Random) -> dict[Cell, Cell | None]:
    """A spanning tree of the grid from ``root`` by randomized depth-first search: each cell's parent."""
    parent: dict[Cell, Cell | None] = {root: None}
    stack = [root]
    while stack:
        x, y = stack[-1]
        fresh = [(x + dx, y + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
                 if 0 <= x + dx < size and 0 <= y + dy < size and (x + dx, y + dy) not in parent]
        if not fresh:
            stack.pop()
            continue
        nxt = rng.choice(fresh)
        parent[nxt] = (x, y)
        stack.append(nxt)
    return parent


def _place(
    maze: Maze,
    cells: Sequence[Cell],
    root: Cell,
    parent: dict[Cell, Cell | None],
    children: dict[Cell, list[Cell]],
    doors: tuple[Cell, ...],
    rng: random.Random,
) -> tuple[tuple[Cell, ...], tuple[Cell, ...], tuple[Cell, ...]] | None:
    """Starts, keys and goals for these doors, or None when they do not fit."""
    behind: dict[Cell, set[int]] = {cell: set() for cell in cells}
    for index, door in enumerate(doors):
        for cell in _subtree(door, children):
            behind[cell].add(index)
    if behind[root]:
        return None
    used = {root}
    keys = []
    for index in range(maze.doors):
        free = [c for c in cells if c not in used and all(j < index for j in behind[c])]
        if not free:
            return None
        keys.append(rng.choice(free))
        used.add(keys[-1])
    free = [c for c in cells if c not in used]
    if len(free) < maze.goals:
        return None
    goals = rng.sample(free, maze.goals)
    used.update(goals)
    # The other robots wait off robot 1's tour, where it never has to get past them.
    stops = [root, *keys, *goals]
    tour = {cell for a, b in zip(stops, stops[1:]) for cell in _path(parent, a, b)}
    aside = [c for c in cells if c not in used and c not in tour and not behind[c]]
    if len(aside) < maze.robots - 1:
        return None
    return (root, *rng.sample(aside, maze.robots - 1)), tuple(keys), tuple(goals)


def _path(parent: dict[Cell, Cell | None], a: Cell, b: Cell) -> list[Cell]:
    """The cells from ``a`` to ``b`` along the tree, both included."""
    up_a, up_b = list(_ancestors(parent, a)), list(_ancestors(parent, b))
    common = set(up_a) & set(up_b)
    meet = next(cell for cell in up_a if cell in common)
    return up_a[: up_a.index(meet) + 1] + up_b[: up_b.index(meet)][::-1]


def _ancestors(parent: dict[Cell, Cell | None], cell: Cell) -> Iterator[Cell]:
    current: Cell | None = cell
    while current is not None:
        yield current
        current = parent[current]


def _subtree(cell: Cell, children: dict[Cell, list[Cell]]) -> Iterator[Cell]:
    stack = [cell]
    while stack:
        current = stack.pop()
        yield current
        stack.extend(children[current])


def _tour_edges(layout: _Layout) -> int:
    """Passages robot 1 crosses fetching the keys in order, then visiting the goals in order."""
    stops = [layout.starts[0], *layout.keys, *layout.goals]
    return sum(len(_path(layout.parent, a, b)) - 1 for a, b in zip(stops, stops[1:]))


# -- the geometry ---------------------------------------------------------------------------------
def _centre(cell: Cell) -> tuple[float, float]:
    return ((cell[0] + 0.5) * CELL, (cell[1] + 0.5) * CELL)


def _box(name: str, kind: str, colour: str, cell: Cell, half: float) -> dict[str, Any]:
    x, y = _centre(cell)
    return {"name": name, "kind": kind, "colour": colour, "box": [x - half, x + half, y - half, y + half]}


def _door(name: str, child: Cell, up: Cell | None) -> dict[str, Any]:
    """A door across the passage between ``child`` and its parent, as thick as a wall, between the wall ends."""
    assert up is not None, "a door sits on a passage of the tree"
    if child[0] != up[0]:
        x = max(child[0], up[0]) * CELL
        y = child[1] * CELL
        box = [x - WALL, x + WALL, y + WALL, y + CELL - WALL]
    else:
        y = max(child[1], up[1]) * CELL
        x = child[0] * CELL
        box = [x + WALL, x + CELL - WALL, y - WALL, y + WALL]
    return {"name": name, "kind": "door", "colour": "red", "box": box}


def _walls(size: int, parent: dict[Cell, Cell | None]) -> list[tuple[float, float, float, float]]:
    """Wall segments ``[x0, x1, y0, y1]``: the border, and every grid edge the tree does not pass, in runs."""
    passages = {frozenset((cell, up)) for cell, up in parent.items() if up is not None}
    side = size * CELL
    walls: list[tuple[float, float, float, float]] = [(0, 0, 0, side), (side, side, 0, side), (0, side, 0, 0), (0, side, side, side)]
    for line in range(1, size):
        # Vertical line x = line: the edge between (line - 1, j) and (line, j); horizontal y = line likewise.
        vertical = [frozenset(((line - 1, j), (line, j))) not in passages for j in range(size)]
        horizontal = [frozenset(((i, line - 1), (i, line))) not in passages for i in range(size)]
        walls += [(line * CELL, line * CELL, a * CELL, b * CELL) for a, b in _runs(vertical)]
        walls += [(a * CELL, b * CELL, line * CELL, line * CELL) for a, b in _runs(horizontal)]
    return [tuple(float(v) for v in wall) for wall in walls]  # type: ignore[misc]


def _runs(closed: Sequence[bool]) -> Iterator[tuple[int, int]]:
    """``[start, end)`` of each run of consecutive True entries."""
    start: int | None = None
    for index, shut in enumerate([*closed, False]):
        if shut and start is None:
            start = index
        elif not shut and start is not None:
            yield start, index
            start = None


# -- the task -------------------------------------------------------------------------------------
def _spec(maze: Maze, horizon: float) -> str:
    """Every goal reached, every door shut until its key (per robot, for a team)."""
    h = f"{horizon:g}"
    if maze.robots == 1:
        parts = [f"F[0,{h}] enter(goal{k + 1})" for k in range(maze.goals)]
        parts += [f"not_enter(door{k + 1}) U[0,{h}] enter(key{k + 1})" for k in range(maze.doors)]
    else:
        parts = [f"any(F[0,{h}] enter(goal{k + 1}))" for k in range(maze.goals)]
        parts += [
            f"all((G[0,{h}] not_enter(door{k + 1})) | (not_enter(door{k + 1}) U[0,{h}] enter(key{k + 1})))"
            for k in range(maze.doors)
        ]
    return " & ".join(parts)


# -- command line ---------------------------------------------------------------------------------
def maze_text(maze: Maze, as_json: bool = False) -> str:
    """The maze's scenario file as YAML (or JSON) text, for ``autotamp maze`` and ``python -m autotamp.world.maze``."""
    data = maze_file(maze)
    return json.dumps(data, indent=2) + "\n" if as_json else yaml.safe_dump(data, sort_keys=False, width=120)


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m autotamp.world.maze``: the scenario file as YAML on stdout; bad arguments in one line."""
    parser = argparse.ArgumentParser(prog="python -m autotamp.world.maze", description=__doc__.splitlines()[0])
    for name, default in asdict(Maze()).items():
        parser.add_argument(f"--{name}", type=int, default=default)
    args = parser.parse_args(argv)
    try:
        text = maze_text(Maze(args.size, args.doors, args.goals, args.robots, args.seed))
    except MazeError as problem:
        print(f"error: {problem}", file=sys.stderr)
        return 2
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
