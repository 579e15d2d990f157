"""The baselines' prompts: instructions to the model and five worked examples each, in a scene of our own.

The examples use a workshop that appears in no evaluation scenario (so no answer leaks), described
by the same :func:`autotamp.world.describe.describe_scene` text the model sees for a real case.
The examples are data: tests check that every example answer is right in its scene.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from functools import cache

from autotamp.llm import Message
from autotamp.world.describe import describe_scene
from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, PlannerSettings, Region, Scenario

__all__ = [
    "CHOICE_EXAMPLES",
    "SEQUENCE_EXAMPLES",
    "WAYPOINT_EXAMPLES",
    "Example",
    "choice_messages",
    "choice_options",
    "choice_question",
    "example_scene",
    "listed_options",
    "option_label",
    "sequence_feedback",
    "sequence_messages",
    "team_scene",
    "waypoint_feedback",
    "waypoint_messages",
]


def _room(
    name: str,
    colour: str,
    function: str,
    bounds: tuple[float, float, float, float],
    obstacle: bool = False,
) -> Region:
    kind = "obstacle" if obstacle else "room"
    return Region(name, Polytope.from_bounds(bounds), colour, kind, obstacle, function)


@cache
def example_scene() -> Scenario:
    """The workshop of the examples: one robot on a 10 m square floor."""
    return Scenario(
        name="workshop",
        workspace=Polytope.from_bounds((0, 10, 0, 10)),
        regions=(
            _room("charger", "yellow", "charging dock", (0.5, 2, 0.5, 2)),
            _room("paint_shop", "red", "paint shop", (7, 9.5, 0.5, 3)),
            _room("storage", "blue", "storage room", (0.5, 3, 7, 9.5)),
            _room("office", "green", "office", (7, 9.5, 7, 9.5)),
            _room("lab", "purple", "lab", (4, 6, 4, 6)),
            _room("pillar", "black", "pillar", (4, 6, 1, 2.5), obstacle=True),
        ),
        agents=(Agent("robot", (1.25, 1.25), (0.2, 0.2), 2.0),),
        horizon=20.0,
        settings=PlannerSettings(segments=8, bloat=0.1, speed_norm="l1"),
        description="A workshop floor with a charging dock, four rooms and a pillar.",
    )


@cache
def team_scene() -> Scenario:
    """The workshop with two robots, for the team example."""
    scene = example_scene()
    robots = (
        Agent("r1", (1.25, 1.25), (0.2, 0.2), 2.0),
        Agent("r2", (8.25, 8.25), (0.2, 0.2), 2.0),
    )
    return replace(scene, name="workshop-team", agents=robots)


@dataclass(frozen=True)
class Example:
    """One worked example: the instruction, the scene it is set in, the answer and its gold STL."""

    instruction: str
    answer: dict[str, object]
    gold: str
    team: bool = False

    @property
    def scene(self) -> Scenario:
        return team_scene() if self.team else example_scene()


def _path(name: str, *rows: tuple[float, float, float]) -> dict[str, object]:
    return {"name": name, "waypoints": [list(row) for row in rows]}


WAYPOINT_EXAMPLES: tuple[Example, ...] = (
    Example(
        "Go to the office, then the storage room.",
        {"agents": [_path("robot", (0, 1.25, 1.25), (7, 8, 8), (10.5, 2, 8))]},
        "F[0,inf] (enter(office) & F[0,inf] enter(storage))",
    ),
    Example(
        "Visit the lab but stay away from the paint shop.",
        {"agents": [_path("robot", (0, 1.25, 1.25), (4, 5, 5))]},
        "F[0,inf] enter(lab) & G[0,inf] not_enter(paint_shop)",
    ),
    Example(
        "Wait in the green office for 3 seconds, then go back to recharge.",
        {
            "agents": [
                _path("robot", (0, 1.25, 1.25), (7, 8, 8), (10, 8, 8), (17, 1.25, 1.25))
            ]
        },
        "F[0,inf] (G[0,3] enter(office) & F[0,inf] enter(charger))",
    ),
    Example(
        "Drop by the storage and the paint shop in either order, never crossing the purple room.",
        {
            "agents": [
                _path("robot", (0, 1.25, 1.25), (4, 2, 8), (7, 7, 8), (11, 8.25, 1.75))
            ]
        },
        "F[0,inf] enter(storage) & F[0,inf] enter(paint_shop) & G[0,inf] not_enter(lab)",
    ),
    Example(
        "One robot checks the lab while another one visits the paint shop.",
        {
            "agents": [
                _path("r1", (0, 1.25, 1.25), (4, 5, 5)),
                _path("r2", (0, 8.25, 8.25), (4, 8.25, 1.75)),
            ]
        },
        "any(F[0,inf] enter(lab)) & any(F[0,inf] enter(paint_shop))",
        team=True,
    ),
)

SEQUENCE_EXAMPLES: tuple[Example, ...] = (
    Example(
        "Go to the office, then the storage room.",
        {"steps": [{"go_to": "office"}, {"go_to": "storage"}]},
        WAYPOINT_EXAMPLES[0].gold,
    ),
    Example(
        "Visit the lab but stay away from the paint shop.",
        {"steps": [{"go_to": "lab", "avoid": ["paint_shop"]}]},
        WAYPOINT_EXAMPLES[1].gold,
    ),
    Example(
        "Wait in the green office for 3 seconds, then go back to recharge.",
        {"steps": [{"go_to": "office", "stay": 3}, {"go_to": "charger"}]},
        WAYPOINT_EXAMPLES[2].gold,
    ),
    Example(
        "Drop by the storage and the paint shop in either order, never crossing the purple room.",
        {
            "steps": [
                {"go_to": "storage", "avoid": ["lab"]},
                {"go_to": "paint_shop", "avoid": ["lab"]},
            ]
        },
        WAYPOINT_EXAMPLES[3].gold,
    ),
    Example(
        "One robot checks the lab while another one visits the paint shop.",
        {
            "steps": [
                {"agent": "r1", "go_to": "lab"},
                {"agent": "r2", "go_to": "paint_shop"},
            ]
        },
        WAYPOINT_EXAMPLES[4].gold,
        team=True,
    ),
)


@dataclass(frozen=True)
class ChoiceExample:
    """A worked example of choosing the next step: the instruction, the steps done, and the right choice."""

    instruction: str
    done: tuple[str, ...]
    choice: str


CHOICE_EXAMPLES: tuple[ChoiceExample, ...] = (
    ChoiceExample("Go to the office, then the storage room.", (), "office"),
    ChoiceExample("Go to the office, then the storage room.", ("office",), "storage"),
    ChoiceExample(
        "Go to the office, then the storage room.", ("office", "storage"), "done"
    ),
    ChoiceExample("Visit the lab, then recharge.", ("lab",), "charger"),
    ChoiceExample(
        "Drop by the storage and the paint shop in either order.",
        ("paint_shop",),
        "storage",
    ),
)

_SYSTEM_WAYPOINTS = (
    "You plan robot motion directly. A scene lists named regions (axis-aligned boxes x: [min, max], y: [min, max]), "
    "obstacles that must never be touched, and the robots with their start, speed limit and size. A robot moves "
    "in straight lines between timed waypoints [t, x, y], starting at its start at t = 0; between two waypoints "
    "the distance |dx| + |dy| (or the norm the scene names) may not exceed vmax times the elapsed time. To be "
    "in a region, the robot's whole box must be inside it; to avoid one, keep the box clear of it. Reply with "
    'one JSON object {"agents": [{"name": robot, "waypoints": [[t, x, y], ...]}]} and nothing else.'
)
_SYSTEM_SEQUENCE = (
    "You break a robot task into navigation steps that a motion planner carries out one after another. A step "
    'is {"go_to": region} with optional "avoid": [regions never to touch during that step] and "stay": seconds '
    'to remain inside; in a scene with several robots give every step an "agent". Use only region and agent '
    'names from the scene. Reply with one JSON object {"steps": [...]} and nothing else.'
)
_SYSTEM_CHOICE = (
    "You choose the next navigation step of a robot. Given the task and the steps already done, answer with the "
    "letter of the best next option, and nothing else; choose 'done' when the task is complete."
)


def _scene_block(scene: Scenario) -> str:
    return f"Scene:\n{describe_scene(scene)}"


def _question(scene: Scenario, instruction: str) -> str:
    return f"{_scene_block(scene)}\n\nTask: {instruction}"


def _worked(
    system: str, examples: tuple[Example, ...], scene: Scenario, instruction: str
) -> tuple[Message, ...]:
    messages = [Message("system", system)]
    for example in examples:
        messages.append(Message("user", _question(example.scene, example.instruction)))
        messages.append(Message("assistant", json.dumps(example.answer)))
    messages.append(Message("user", _question(scene, instruction)))
    return tuple(messages)


def waypoint_messages(scene: Scenario, instruction: str) -> tuple[Message, ...]:
    """The end-to-end motion-planning prompt: write waypoints for the task."""
    return _worked(_SYSTEM_WAYPOINTS, WAYPOINT_EXAMPLES, scene, instruction)


def waypoint_feedback(violations: list[str]) -> str:
    """The re-prompt after the verifier found problems with the waypoints."""
    listed = "\n".join(f"- {v}" for v in violations)
    return f"These waypoints break the rules:\n{listed}\nWrite corrected waypoints for the whole task, in the same JSON form."


def sequence_messages(scene: Scenario, instruction: str) -> tuple[Message, ...]:
    """The task-planning prompt: the whole sequence of navigation steps."""
    return _worked(_SYSTEM_SEQUENCE, SEQUENCE_EXAMPLES, scene, instruction)


def sequence_feedback(step: int, described: str, why: str) -> str:
    """The re-prompt after a step turned out infeasible."""
    return (
        f"Step {step} ({described}) cannot be carried out from where the previous steps end: {why}. "
        'Write the whole corrected sequence, in the same JSON form {"steps": [...]}.'
    )


def option_label(index: int) -> str:
    """The letter of option ``index`` (A, B, ...)."""
    if not 0 <= index < 26:
        raise ValueError(
            f"option {index} has no letter; at most 26 options fit a multiple-choice prompt"
        )
    return chr(ord("A") + index)


def choice_question(
    scene: Scenario, instruction: str, done: tuple[str, ...], options: tuple[str, ...]
) -> str:
    """One multiple-choice question: the scene, the task, the steps done and the lettered options."""
    listed = listed_options(options)
    history = ", ".join(f"go to {d}" for d in done) if done else "nothing yet"
    return f"{_question(scene, instruction)}\nDone so far: {history}\nOptions:\n{listed}\nNext step:"


def listed_options(options: tuple[str, ...] | list[str]) -> str:
    """The lettered options, one a line: ``A) go to kitchen`` ... ``F) done``."""
    return "\n".join(
        f"{option_label(i)}) {'done' if o == 'done' else f'go to {o}'}"
        for i, o in enumerate(options)
    )


def choice_options(scene: Scenario) -> tuple[str, ...]:
    """The skills SayCan chooses among: go to each region that is not an obstacle, or stop."""
    return (*(r.name for r in scene.regions if not r.obstacle), "done")


def choice_messages(
    scene: Scenario, instruction: str, done: tuple[str, ...]
) -> tuple[Message, ...]:
    """The SayCan prompt for the next step, with the five worked choices first."""
    example_options = choice_options(example_scene())
    messages = [Message("system", _SYSTEM_CHOICE)]
    for example in CHOICE_EXAMPLES:
        messages.append(
            Message(
                "user",
                choice_question(
                    example_scene(), example.instruction, example.done, example_options
                ),
            )
        )
        messages.append(
            Message("assistant", option_label(example_options.index(example.choice)))
        )
    messages.append(
        Message(
            "user", choice_question(scene, instruction, done, choice_options(scene))
        )
    )
    return tuple(messages)
