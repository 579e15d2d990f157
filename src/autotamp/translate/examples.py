"""The five in-context examples of the translation prompt, written for this project.

They live in a small office world of their own, so that no example gives away the answer to a task
of a benchmark scenario, and together they show every construct of the syntax an instruction
usually needs: sequencing, avoidance, dwelling, deadlines, until, either/or and team tasks.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Example", "EXAMPLE_SCENE", "EXAMPLE_TEAM_SCENE", "EXAMPLES"]


@dataclass(frozen=True)
class Example:
    """One instruction and the STL it means, in the scene it is written for."""

    scene: str
    instruction: str
    stl: str


EXAMPLE_SCENE = """\
Workspace: x: [0, 10], y: [0, 6]. Horizon: 40 s.
Regions:
1. office (yellow, office): x: [0.5, 3], y: [0.5, 2.5]
2. lab (green, laboratory): x: [4, 6.5], y: [0.5, 2.5]
3. storage (red, storage room): x: [7.5, 9.5], y: [0.5, 2.5]
4. lounge (blue, lounge): x: [0.5, 4], y: [3.5, 5.5]
5. server_room (purple, server room): x: [5, 7], y: [3.5, 5.5]
6. wall1 (black, wall, obstacle): x: [3.4, 3.6], y: [0, 2.8]
Agents: robot (start (1, 4.5), vmax 1 m/s)."""

EXAMPLE_TEAM_SCENE = """\
Workspace: x: [0, 10], y: [0, 6]. Horizon: 30 s.
Regions:
1. dock (red, charging dock): x: [4, 6], y: [0, 1]
2. shelf1 (blue, shelf): x: [0.5, 1.5], y: [4.5, 5.5]
3. shelf2 (blue, shelf): x: [8.5, 9.5], y: [4.5, 5.5]
4. pillar (black, obstacle): x: [4.5, 5.5], y: [2.5, 3.5]
Agents: r1 (start (1, 1), vmax 1 m/s), r2 (start (9, 1), vmax 1 m/s)."""

EXAMPLES: tuple[Example, ...] = (
    Example(
        EXAMPLE_SCENE,
        "Go to the lab and then to the storage room, and never enter the server room.",
        "F[0,40] (enter(lab) & F[0,40] enter(storage)) & G[0,40] not_enter(server_room)",
    ),
    Example(
        EXAMPLE_SCENE,
        "Within 15 seconds reach the yellow room and wait there for 3 seconds; afterwards end in the lounge.",
        "F[0,15] G[0,3] enter(office) & F[0,40] G[0,40] enter(lounge)",
    ),
    Example(
        EXAMPLE_SCENE,
        "Do not go into the storage room until you have visited the laboratory, then visit the storage room.",
        "not_enter(storage) U[0,40] enter(lab) & F[0,40] enter(storage)",
    ),
    Example(
        EXAMPLE_SCENE,
        "Visit either the office or the lounge, and stay out of the purple room for the first 20 seconds.",
        "F[0,40] (enter(office) | enter(lounge)) & G[0,20] not_enter(server_room)",
    ),
    Example(
        EXAMPLE_TEAM_SCENE,
        "Some robot must check each shelf, and every robot has to be back at the dock by 25 seconds.",
        "any(F[0,30] enter(shelf1)) & any(F[0,30] enter(shelf2)) & all(F[0,25] enter(dock))",
    ),
)
