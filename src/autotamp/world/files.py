"""Scenario files: the YAML/JSON format a user writes to bring a map, validated into a :class:`Scenario`.

The format is described by pydantic models (:class:`ScenarioFile` and the ones it holds), which
also give the published JSON Schema (:func:`scenario_schema`).  Reading a file checks it in two
passes: its structure (keys, types, number ranges, one shape per region) and then its meaning
(names, dimensions, regions inside the workspace, agents clear of obstacles, sampling boxes with
room, names in the reference spec).  Any problem is a :class:`ScenarioError` whose one-line
message names the file, the field and the fix.

A file may ``extends:`` another scenario (a built-in name or a path relative to it): its
``regions`` and ``agents`` entries then replace the inherited entry of the same name in place or
are appended, its ``choices`` are appended, and every other key it gives replaces the inherited one.
A file may instead name a ``generator:`` (``{kind: maze, size: 10, doors: 6, ...}``): the
generated scenario file is then the one it changes, by the same rules.
"""

from __future__ import annotations

import difflib
import json
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal, get_args

import numpy as np
import yaml
from matplotlib.colors import is_color_like
from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    field_validator,
    model_validator,
)

from autotamp.stl.lexer import WORDS
from autotamp.world.describe import box_text, point_text
from autotamp.world.geometry import Polytope
from autotamp.world.maze import Maze, MazeError, maze_file
from autotamp.world.model import (
    Agent,
    DesignChoice,
    DrawRule,
    PlannerSettings,
    Region,
    Scenario,
    TimeLimitRule,
)
from autotamp.world.sampling import SamplingError, check_rule

__all__ = [
    "ScenarioError",
    "ScenarioFile",
    "load_scenario",
    "read_scenario",
    "list_scenarios",
    "scenario_schema",
    "schema_text",
    "write_schema",
    "dump_scenario",
    "SCHEMA_PATH",
]

SUFFIXES = (".yaml", ".yml", ".json")
OBSTACLE_KINDS = frozenset({"wall", "obstacle"})
"""Kinds whose regions are obstacles unless a file says otherwise."""
OPERATOR_LETTERS = frozenset("FGU")
"""The syntax's one-letter operators; with its keywords (``WORDS``) no region or agent may be named so."""

_BUILTIN = resources.files("autotamp.world") / "scenarios"
SCHEMA_PATH = Path(str(resources.files("autotamp.world") / "schema" / "scenario.schema.json"))
class ScenarioError(ValueError):
    """A scenario file is missing, unreadable or wrong; ``str()`` is one line: file, field, fix."""

    def __init__(self, source: str, path: str, message: str) -> None:
        self.source, self.path, self.message = source, path, message
        super().__init__(f"{source}: {path}: {message}" if path else f"{source}: {message}")


# -- the file format ---------------------------------------------------------------------------------


def _listify(value: object) -> object:
    """A single number stands for the same value on every axis."""
    return [value] if isinstance(value, int | float) and not isinstance(value, bool) else value


def _check_name(name: str) -> str:
    if name.lower() in WORDS or name in OPERATOR_LETTERS:
        raise ValueError(f"{name!r} is a word of the STL syntax; choose another name")
    return name


def _check_bounds(bounds: list[float]) -> list[float]:
    Polytope.from_bounds(bounds)
    return bounds


_IDENTIFIER = r"^[A-Za-z_][A-Za-z0-9_]*$"
_LOWER = r"^[a-z][a-z0-9_]*$"
_SCENARIO_NAME = r"^[a-z0-9][a-z0-9_-]*$"
_PATTERNS = {
    _IDENTIFIER: "letters, digits and _ (not first a digit), as STL names are written",
    _LOWER: "lower-case letters, digits and _, starting with a letter",
    _SCENARIO_NAME: "lower-case letters, digits, - and _",
}

MAGNITUDE = 1e12
"""No number in a scenario file lies beyond +-this: no map is that large, and geometry stays free of overflow."""

Number = Annotated[float, Field(ge=-MAGNITUDE, le=MAGNITUDE, allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0, le=MAGNITUDE, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0, le=MAGNITUDE, allow_inf_nan=False)]
Name = Annotated[
    str,
    Field(pattern=_IDENTIFIER, description="An identifier: letters, digits and _, not an STL word."),
    AfterValidator(_check_name),
]
Bounds = Annotated[
    list[Number],
    Field(description="A box: [xmin, xmax, ymin, ymax] in 2D, [xmin, xmax, ymin, ymax, zmin, zmax] in 3D."),
    AfterValidator(_check_bounds),
]


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class RegionSpec(_Spec):
    """A named region: exactly one of ``box``, ``polygon`` or ``segment`` gives its shape."""

    name: Name = Field(description="Unique (case-insensitively); STL atoms refer to it: enter(name).")
    kind: str = Field(
        "room",
        pattern=_LOWER,
        description="What it is: room, wall, door, key, goal, obstacle, ingredient, transmitter, charger, window, ...",
    )
    colour: str | None = Field(
        None, description="A colour name instructions may use; default black for walls and obstacles, grey otherwise."
    )
    function: str = Field("", description="What instructions may call it ('master bedroom'); default: the kind.")
    synonyms: list[Annotated[str, Field(min_length=1, max_length=60)]] = Field(
        default_factory=list, max_length=50,
        description="Other words instructions may use for it ('pantry', 'larder'), read by the offline translator.",
    )
    obstacle: bool | None = Field(
        None, description="Avoided at all times whatever the task; default true for kinds wall and obstacle."
    )
    box: Bounds | None = None
    polygon: list[Annotated[list[Number], Field(min_length=2, max_length=2)]] | None = Field(
        None, min_length=3, description="A convex 2D polygon: its vertices [[x, y], ...] in order (either orientation)."
    )
    segment: Annotated[list[Number], Field(min_length=4, max_length=4)] | None = Field(
        None,
        description="An axis-aligned wall segment [x0, x1, y0, y1] (x0 == x1 or y0 == y1), "
        "thickened by half_width across it.",
    )
    half_width: Positive | None = Field(
        None, description="Half-thickness of a segment; default: the file's wall_half_width."
    )

    @field_validator("colour")
    @classmethod
    def _known_colour(cls, colour: str | None) -> str | None:
        if colour is not None and not is_color_like(colour):
            raise ValueError(f"unknown colour {colour!r}; use a colour name such as red, cyan or purple")
        return colour

    @field_validator("polygon")
    @classmethod
    def _convex(cls, vertices: list[list[float]] | None) -> list[list[float]] | None:
        if vertices is not None:
            Polytope.polygon(vertices)
        return vertices

    @field_validator("segment")
    @classmethod
    def _aligned(cls, segment: list[float] | None) -> list[float] | None:
        if segment is not None:
            Polytope.wall(segment, 1.0)
        return segment

    @model_validator(mode="after")
    def _one_shape(self) -> RegionSpec:
        given = [key for key in ("box", "polygon", "segment") if getattr(self, key) is not None]
        if len(given) != 1:
            found = " and ".join(given) if given else "none"
            raise ValueError(f"give exactly one of box, polygon or segment (found {found})")
        if self.half_width is not None and self.segment is None:
            raise ValueError("half_width belongs to a segment; drop it or give a segment")
        return self


Extent = Annotated[
    list[NonNegative],
    BeforeValidator(_listify, json_schema_input_type=float | list[float]),
    Field(min_length=1, max_length=3),
]


class AgentSpec(_Spec):
    """A robot: a point with an axis-aligned box around it."""

    name: Name = Field(description="Unique (case-insensitively); STL atoms may name it: enter(room, name).")
    start: list[Number] = Field(min_length=2, max_length=3, description="Nominal start [x, y(, z)].")
    extent: Extent = Field(description="Half-sizes of the robot's box: one number for every axis, or one per axis.")
    vmax: Positive = Field(description="Speed limit, in the planner's speed norm.")
    goal: list[Number] | None = Field(
        None, min_length=2, max_length=3, description="Hard end point: the last waypoint equals it."
    )


class PlannerSpec(_Spec):
    """How the planner discretises and pads the problem."""

    segments: int = Field(20, ge=1, description="Number of straight pieces per trajectory.")
    bloat: NonNegative = Field(
        0.05, description="Clearance beyond robot extents: from obstacles and not_enter regions, and between agents."
    )
    speed_norm: Literal["l1", "l2", "linf"] = Field(
        "l1", description="Norm of the speed limit (l1 as the reference planner)."
    )


class DrawSpec(_Spec):
    """One rule for case-level start/goal draws (uniform, seeded); see autotamp.world.sampling."""

    name: str = Field(min_length=1, description="The rule's name (a case says which rule drew it).")
    starts: dict[str, Bounds] = Field(default_factory=dict, description="Agent name -> box its start is drawn in.")
    goals: dict[str, Bounds] = Field(default_factory=dict, description="Agent name -> box its goal is drawn in.")
    jitter: NonNegative = Field(
        0.0, description="Agents without a start box start at their nominal start moved by up to this per axis."
    )
    clear_of: list[Annotated[str, Field(pattern=_LOWER)]] = Field(
        default_factory=list, description="Region kinds draws keep clear of, besides obstacles (always avoided)."
    )


class ChoiceSpec(_Spec):
    """A choice the published material leaves open, with its reason."""

    choice: str = Field(min_length=1)
    reason: str = Field(min_length=1)


class TimeLimitRuleSpec(_Spec):
    """A case's hard limit: finish time of the gold-spec, time-optimal plan at speed_factor x vmax."""

    speed_factor: Annotated[float, Field(gt=0, le=1)] = 0.8


_MAZE = Maze()
"""The maze generator's defaults, shown as the generator entry's."""
MazeNumber = Annotated[int, Field(strict=True)]
GENERATORS = ("maze",)
"""The kinds a ``generator:`` entry may name."""


class GeneratorSpec(_Spec):
    """A generated map in place of regions and agents; the fields of :class:`~autotamp.world.maze.Maze`."""

    kind: str = Field(
        description="What generates the map: maze (autotamp.world.maze).", json_schema_extra={"enum": list(GENERATORS)}
    )
    size: MazeNumber = Field(_MAZE.size, description="Cells per side of the square maze.")
    doors: MazeNumber = Field(_MAZE.doors, description="Key-door pairs: door i shut until key i is entered.")
    goals: MazeNumber = Field(_MAZE.goals, description="Goals the reference task visits.")
    robots: MazeNumber = Field(_MAZE.robots, description="Robots; robot 1 starts where the maze is grown from.")
    seed: MazeNumber = Field(_MAZE.seed, description="The same fields always give the same maze.")

    @field_validator("kind")
    @classmethod
    def _known_kind(cls, kind: str) -> str:
        if kind not in GENERATORS:
            close = difflib.get_close_matches(kind, GENERATORS, n=1)
            hint = f"did you mean {close[0]!r}?" if close else f"use one of {', '.join(GENERATORS)}"
            raise ValueError(f"unknown generator kind {kind!r}; {hint}")
        return kind

    @model_validator(mode="after")
    def _possible(self) -> GeneratorSpec:
        self.maze()
        return self

    def maze(self) -> Maze:
        """The maze these fields ask for (a MazeError, a ValueError, for values no maze can have)."""
        return Maze(self.size, self.doors, self.goals, self.robots, self.seed)


class ScenarioFile(_Spec):
    """A scenario: workspace, regions, agents, horizon, planner settings, sampling rules, reference task."""

    name: str = Field(pattern=_SCENARIO_NAME, description="Lower-case name: letters, digits, - and _.")
    extends: str | None = Field(
        None, description="A scenario (built-in name or path relative to this file) this one changes."
    )
    generator: GeneratorSpec | None = Field(
        None, description="A generated scenario this one changes, in place of extends: {kind: maze, size: 10, ...}."
    )
    description: str = ""
    family: str = Field("", description="The environment this is an instance of (chip for chip-env2); default: itself.")
    workspace: Bounds = Field(description="The workspace box; its size (4 or 6 numbers) fixes the dimension.")
    wall_half_width: Positive | None = Field(
        None, description="Half-thickness of every segment region that gives none."
    )
    horizon: Positive = Field(description="Length of the planning window in seconds; 'inf' in a formula means this.")
    time_limit: Positive | None = Field(None, description="Hard limit on every agent's finish time, in seconds.")
    time_limit_rule: TimeLimitRuleSpec | None = Field(
        None, description="How a case's hard limit is derived when it is not fixed here."
    )
    planner: PlannerSpec = Field(default_factory=PlannerSpec)
    agents: list[AgentSpec] = Field(min_length=1)
    regions: list[RegionSpec] = Field(
        default_factory=list, description="In order: the prefix syntax's roomN is the N-th."
    )
    sampling: list[DrawSpec] = Field(default_factory=list)
    reference_spec: str = Field("", description="The scenario's reference task, as STL text in the project's syntax.")
    choices: list[ChoiceSpec] = Field(
        default_factory=list, description="Every designed choice, each with a one-line reason."
    )


# -- reading -----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Origin:
    """Where an entry of a merged list was written: its file and its index there."""

    source: str
    index: int


@dataclass(frozen=True)
class _Document:
    """A raw scenario mapping, with the origin of each region and agent entry (for messages)."""

    data: dict[str, Any]
    source: str
    origins: Mapping[str, tuple[_Origin, ...]]

    def fail(self, loc: Sequence[str | int], message: str) -> ScenarioError:
        """The error for the field at ``loc``, reported in the file that wrote it."""
        source, parts = self.source, list(loc)
        if len(parts) >= 2 and isinstance(parts[1], int) and parts[0] in self.origins:
            origins = self.origins[str(parts[0])]
            if parts[1] < len(origins):
                source, parts[1] = origins[parts[1]].source, origins[parts[1]].index
        return ScenarioError(source, _format_loc(parts), message)


def _format_loc(loc: Iterable[str | int]) -> str:
    text = ""
    for part in loc:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def list_scenarios() -> list[str]:
    """Names of the built-in scenarios, sorted."""
    return sorted(entry.name.removesuffix(".yaml") for entry in _BUILTIN.iterdir() if entry.name.endswith(".yaml"))


def load_scenario(name_or_path: str | Path) -> Scenario:
    """A built-in scenario by name (``"houseworld"``), or a scenario file (``.yaml``, ``.yml``, ``.json``)."""
    return _build(_document(*_locate(name_or_path)))


def read_scenario(data: Mapping[str, Any], source: str = "<scenario>") -> Scenario:
    """A scenario from an already-parsed mapping (as :func:`dump_scenario` writes it).

    An ``extends`` path is taken relative to the working directory.
    """
    if not isinstance(data, Mapping):
        raise ScenarioError(source, "", "a scenario must be a mapping of keys (name, workspace, agents, ...)")
    return _build(_resolve(dict(data), source, Path.cwd(), ()))


def _locate(name_or_path: str | Path, relative_to: Path | None = None) -> tuple[Path, str]:
    """The file behind a built-in name or a path, and the name to report it by."""
    text = str(name_or_path)
    if isinstance(name_or_path, Path) or text.lower().endswith(SUFFIXES) or "/" in text or "\\" in text:
        path = Path(text)
        if relative_to is not None and not path.is_absolute():
            path = relative_to / path
        if path.suffix.lower() not in SUFFIXES:
            raise ScenarioError(text, "", "not a scenario file; give a .yaml, .yml or .json file")
        if not path.is_file():
            raise ScenarioError(text, "", "no such file; check the path")
        return path, text
    names = list_scenarios()
    key = text.casefold()
    if key not in names:
        close = difflib.get_close_matches(key, names, n=1)
        hint = f"did you mean {close[0]!r}?" if close else "`autotamp scenarios` lists them"
        raise ScenarioError(text, "", f"no built-in scenario of that name; {hint}")
    return Path(str(_BUILTIN / f"{key}.yaml")), f"{key}.yaml"


def _parse_text(text: str, source: str, is_json: bool) -> dict[str, Any]:
    try:
        data = json.loads(text) if is_json else yaml.safe_load(text)
    except json.JSONDecodeError as error:
        raise ScenarioError(source, f"line {error.lineno}", f"not valid JSON ({error.msg}); fix the syntax") from None
    except RecursionError:
        raise ScenarioError(source, "", "nested too deeply to be a scenario file; fix the syntax") from None
    except ValueError as error:  # an integer of more than 4,300 digits
        kind, why = "JSON" if is_json else "YAML", " ".join(str(error).split())[:100]
        raise ScenarioError(source, "", f"not valid {kind} ({why}); fix the syntax") from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else ""
        problem = getattr(error, "problem", None) or "cannot be parsed"
        raise ScenarioError(source, where, f"not valid YAML ({problem}); fix the syntax") from None
    if not isinstance(data, dict):
        raise ScenarioError(source, "", "a scenario file must be a mapping of keys (name, workspace, agents, ...)")
    data.pop("$schema", None)
    return data


_LISTS = ("regions", "agents", "choices", "sampling")
"""Top-level keys whose value is a list of entries (merged by ``extends``, walked before validation)."""


def _check_lists(data: Mapping[str, Any], source: str) -> None:
    """Each list-valued key holds a list (or nothing), before merging walks it."""
    for key in _LISTS:
        value = data.get(key)
        if value is not None and not isinstance(value, list):
            shown = "a mapping" if isinstance(value, dict) else repr(value)
            raise ScenarioError(source, key, f"must be a list of entries, got {shown}; write each entry on a '- ' line")


def _own_origins(data: Mapping[str, Any], source: str) -> dict[str, tuple[_Origin, ...]]:
    return {key: tuple(_Origin(source, i) for i in range(len(data.get(key) or []))) for key in ("regions", "agents")}


def _document(path: Path, source: str, seen: tuple[Path, ...] = ()) -> _Document:
    """The document in ``path``, merged over the scenario it extends."""
    if path.resolve() in seen:
        raise ScenarioError(source, "extends", "scenarios extend each other in a cycle; break the cycle")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise ScenarioError(source, "", f"cannot be read ({error.__class__.__name__}); check the file") from None
    data = _parse_text(text, source, path.suffix.lower() == ".json")
    return _resolve(data, source, path.parent, seen + (path.resolve(),))


def _resolve(data: dict[str, Any], source: str, directory: Path, seen: tuple[Path, ...]) -> _Document:
    """``data`` as a document, merged over the scenario it extends or generates (checked first on its own)."""
    _check_lists(data, source)
    document = _Document(data, source, _own_origins(data, source))
    if data.get("generator") is not None:
        return _merge(_generated(document), document)
    parent = data.get("extends")
    if parent is None:
        return document
    if not isinstance(parent, str):
        raise ScenarioError(source, "extends", "must be a scenario name or a file path")
    try:
        parent_path, parent_source = _locate(parent, relative_to=directory)
    except ScenarioError as error:
        raise ScenarioError(source, "extends", f"{parent!r}: {error.message}") from None
    base = _document(parent_path, parent_source, seen)
    _build(base)
    return _merge(base, document)


def _generated(document: _Document) -> _Document:
    """The scenario file a document's ``generator:`` entry makes, checked on its own."""
    entry = document.data["generator"]
    if not isinstance(entry, dict):
        raise document.fail(["generator"], "must be a mapping such as {kind: maze, size: 6, doors: 2}; write its keys")
    if document.data.get("extends") is not None:
        raise document.fail(["generator"], "a file gives extends or generator, not both; keep one")
    try:
        maze = GeneratorSpec.model_validate(entry).maze()
    except ValidationError as error:
        raise _invalid(document, error, ("generator",)) from None
    try:
        data = maze_file(maze)
    except MazeError as error:
        raise document.fail(["generator"], str(error)) from None
    generated = _Document(data, f"<{maze.name}>", _own_origins(data, f"<{maze.name}>"))
    _build(generated)
    return generated


_REPLACED_BY_MERGE = ("regions", "agents", "choices", "extends", "generator")
"""A child's keys :func:`_merge` does not copy as they are: merged entry by entry, or naming the base."""


def _merge(base: _Document, child: _Document) -> _Document:
    data = {key: value for key, value in base.data.items() if key not in ("extends", "generator")}
    data.update({key: value for key, value in child.data.items() if key not in _REPLACED_BY_MERGE})
    origins: dict[str, tuple[_Origin, ...]] = {}
    for key in ("regions", "agents"):
        entries, where = _merge_named(
            list(base.data.get(key) or []), list(base.origins.get(key, ())), child.data.get(key) or [], child.source
        )
        data[key], origins[key] = entries, tuple(where)
    data["choices"] = list(base.data.get("choices") or []) + list(child.data.get("choices") or [])
    return _Document(data, child.source, origins)


def _merge_named(
    entries: list[Any], where: list[_Origin], changes: Iterable[Any], source: str
) -> tuple[list[Any], list[_Origin]]:
    """``entries`` with each change replacing the entry of its name in place, or appended."""
    position = {str(e.get("name", "")).casefold(): i for i, e in enumerate(entries) if isinstance(e, dict)}
    for index, change in enumerate(changes):
        key = str(change.get("name", "")).casefold() if isinstance(change, dict) else None
        if key in position:
            entries[position[key]], where[position[key]] = change, _Origin(source, index)
        else:
            entries.append(change)
            where.append(_Origin(source, index))
    return entries, where


# -- checking ----------------------------------------------------------------------------------------


def _structure(document: _Document) -> ScenarioFile:
    try:
        return ScenarioFile.model_validate(document.data)
    except ValidationError as error:
        raise _invalid(document, error) from None


def _invalid(document: _Document, error: ValidationError, prefix: tuple[str, ...] = ()) -> ScenarioError:
    """The first problem of ``error`` (found at ``prefix`` of the document) as a ScenarioError."""
    # An unknown key first: its "did you mean" also explains the key reported missing.
    problems = sorted(error.errors(include_url=False), key=lambda p: p["type"] != "extra_forbidden")
    first = {**problems[0], "loc": (*prefix, *problems[0]["loc"])}
    extra = (
        f" ({len(problems) - 1} more problem{'s' if len(problems) > 2 else ''} after this one)"
        if len(problems) > 1
        else ""
    )
    return document.fail(first["loc"], _explain(first) + extra)


def _explain(problem: Mapping[str, Any]) -> str:
    """A pydantic problem as ``what is wrong; what to do``."""
    kind, loc = problem["type"], problem["loc"]
    if kind == "extra_forbidden":
        allowed = sorted(_model_at(loc[:-1]).model_fields)
        close = difflib.get_close_matches(str(loc[-1]), allowed, n=1, cutoff=0.6)
        return f"unknown key; did you mean {close[0]!r}?" if close else f"unknown key; use one of {', '.join(allowed)}"
    if kind == "missing":
        return "required but missing; add it"
    message = str(problem["msg"])
    if message.startswith("Value error, "):
        return message.removeprefix("Value error, ")
    got = problem.get("input")
    if kind == "string_pattern_mismatch":
        allowed = _PATTERNS.get(str(problem.get("ctx", {}).get("pattern")), "the pattern in the schema")
        return f"{got!r} is not allowed here; use {allowed}"
    if kind in ("too_short", "too_long"):
        context = problem.get("ctx", {})
        count = context.get("actual_length")
        bound = context.get("min_length") if kind == "too_short" else context.get("max_length")
        need = f"at least {bound}" if kind == "too_short" else f"at most {bound}"
        entries = "entry" if count == 1 else "entries"
        return f"has {count} {entries} but needs {need}; {'add' if kind == 'too_short' else 'remove'} some"
    message = message.removeprefix("Input ")
    shown = "" if isinstance(got, dict | list) else f" (got {got!r})"
    return f"{message[0].lower()}{message[1:]}{shown}; correct it"


def _model_at(loc: Sequence[str | int]) -> type[BaseModel]:
    """The model class whose fields sit at ``loc`` in a scenario file."""
    model: type[BaseModel] = ScenarioFile
    for part in loc:
        if isinstance(part, str) and part in model.model_fields:
            model = next(_models_in(model.model_fields[part].annotation), model)
    return model


def _models_in(annotation: object) -> Iterator[type[BaseModel]]:
    """Model classes inside a type annotation (``list[RegionSpec]``, ``PlannerSpec | None``)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        yield annotation
    for argument in get_args(annotation):
        yield from _models_in(argument)


def _build(document: _Document) -> Scenario:
    """The scenario a document describes, after checking its structure and meaning."""
    spec = _structure(document)
    workspace = Polytope.from_bounds(spec.workspace)
    dim = workspace.dim
    regions = tuple(_region(document, spec, i, dim) for i in range(len(spec.regions)))
    _unique(document, "regions", [r.name for r in regions])
    _unique(document, "agents", [a.name for a in spec.agents])
    for index, region in enumerate(regions):
        _inside(document, index, region, workspace)
    agents = tuple(_agent(document, i, a, dim) for i, a in enumerate(spec.agents))
    if spec.time_limit is not None and spec.time_limit > spec.horizon:
        raise document.fail(
            ["time_limit"],
            f"{spec.time_limit:g} exceeds the horizon {spec.horizon:g}; raise the horizon or lower the limit",
        )
    scenario = Scenario(
        name=spec.name,
        workspace=workspace,
        regions=regions,
        agents=agents,
        horizon=spec.horizon,
        settings=PlannerSettings(spec.planner.segments, spec.planner.bloat, spec.planner.speed_norm),
        time_limit=spec.time_limit,
        description=spec.description.strip(),
        reference_spec=" ".join(spec.reference_spec.split()),
        choices=tuple(DesignChoice(c.choice, c.reason) for c in spec.choices),
        sampling=tuple(_rule(document, i, d, dim) for i, d in enumerate(spec.sampling)),
        time_limit_rule=None if spec.time_limit_rule is None else TimeLimitRule(spec.time_limit_rule.speed_factor),
        family=spec.family,
    )
    _agents_clear(document, scenario)
    _rules_feasible(document, scenario)
    _spec_names(document, scenario)
    return scenario


def _region(document: _Document, spec: ScenarioFile, index: int, dim: int) -> Region:
    entry = spec.regions[index]
    loc = ["regions", index]
    if entry.box is not None:
        if len(entry.box) != 2 * dim:
            raise document.fail([*loc, "box"], f"{len(entry.box)} numbers for a {dim}D workspace; give {2 * dim}")
        shape = Polytope.from_bounds(entry.box)
    elif dim != 2:
        raise document.fail(
            loc, "polygons and segments are 2D only; give a 3D box [xmin, xmax, ymin, ymax, zmin, zmax]"
        )
    elif entry.polygon is not None:
        shape = Polytope.polygon(entry.polygon)
    else:
        half_width = entry.half_width if entry.half_width is not None else spec.wall_half_width
        if half_width is None:
            raise document.fail([*loc, "segment"], "no thickness; add half_width here or wall_half_width at the top")
        shape = Polytope.wall(entry.segment, half_width)  # type: ignore[arg-type]
    obstacle = entry.kind in OBSTACLE_KINDS if entry.obstacle is None else entry.obstacle
    colour = entry.colour or ("black" if obstacle else "grey")
    function = entry.function or entry.kind.replace("_", " ")
    return Region(entry.name, shape, colour, entry.kind, obstacle, function, tuple(entry.synonyms))


def _unique(document: _Document, key: str, names: Sequence[str]) -> None:
    first: dict[str, int] = {}
    for index, name in enumerate(names):
        if name.casefold() in first:
            other = names[first[name.casefold()]]
            raise document.fail(
                [key, index, "name"],
                f"{name!r} repeats {key}[{first[name.casefold()]}] ({other!r}; names ignore case); rename one",
            )
        first[name.casefold()] = index


def _inside(document: _Document, index: int, region: Region, workspace: Polytope) -> None:
    """Regions lie in the workspace; an obstacle may cross its border (walls on the border do)."""
    lo, hi = region.shape.lower, region.shape.upper
    if region.obstacle:
        if np.all(lo < workspace.upper) and np.all(hi > workspace.lower):
            return
        problem = "lies entirely outside"
    elif region.shape.within(workspace):
        return
    else:
        problem = "is not inside"
    raise document.fail(
        ["regions", index],
        f"{region.name} ({box_text(region.shape)}) {problem} the workspace ({box_text(workspace)}); move it inside",
    )


def _agent(document: _Document, index: int, entry: AgentSpec, dim: int) -> Agent:
    loc = ["agents", index]
    for key in ("start", "goal"):
        point = getattr(entry, key)
        if point is not None and len(point) != dim:
            raise document.fail([*loc, key], f"{len(point)} coordinates for a {dim}D workspace; give {dim}")
    if len(entry.extent) not in (1, dim):
        raise document.fail([*loc, "extent"], f"{len(entry.extent)} half-sizes for a {dim}D workspace; give 1 or {dim}")
    extent = tuple(entry.extent) * (dim if len(entry.extent) == 1 else 1)
    goal = None if entry.goal is None else tuple(entry.goal)
    return Agent(entry.name, tuple(entry.start), extent, entry.vmax, goal)


def _agents_clear(document: _Document, scenario: Scenario) -> None:
    """Every nominal start and goal fits the workspace and keeps clear of obstacles and other agents."""
    for index, agent in enumerate(scenario.agents):
        for key in ("start", "goal"):
            point = getattr(agent, key)
            if point is None:
                continue
            problem = _blocked(scenario, agent.name, point)
            if problem:
                raise document.fail(["agents", index, key], f"{point_text(point)} {problem}; move it")
        for other in scenario.agents[:index]:
            gap = np.abs(np.subtract(agent.start, other.start))
            if np.all(gap < scenario.separation(agent.name, other.name)):
                raise document.fail(
                    ["agents", index, "start"],
                    f"{point_text(agent.start)} is too close to {other.name}'s start {point_text(other.start)}; "
                    "move them apart",
                )


def _blocked(scenario: Scenario, agent: str, point: Sequence[float]) -> str:
    """Why ``agent`` cannot stand at ``point`` (empty when it can)."""
    if not scenario.fits(agent, point):
        return "puts the robot's box outside the workspace"
    region = scenario.touched(agent, point)
    if region is not None:
        return f"touches {region.kind} {region.name} (robot extent plus bloat {scenario.bloat:g})"
    return ""


def _rule(document: _Document, index: int, entry: DrawSpec, dim: int) -> DrawRule:
    loc = ["sampling", index]
    for key in ("starts", "goals"):
        for agent, bounds in getattr(entry, key).items():
            if len(bounds) != 2 * dim:
                raise document.fail([*loc, key, agent], f"{len(bounds)} numbers for a {dim}D workspace; give {2 * dim}")
    return DrawRule(
        entry.name,
        tuple((agent, Polytope.from_bounds(b)) for agent, b in entry.starts.items()),
        tuple((agent, Polytope.from_bounds(b)) for agent, b in entry.goals.items()),
        entry.jitter,
        tuple(entry.clear_of),
    )


def _rules_feasible(document: _Document, scenario: Scenario) -> None:
    names = [rule.name for rule in scenario.sampling]
    for index, rule in enumerate(scenario.sampling):
        if names.index(rule.name) != index:
            raise document.fail(["sampling", index, "name"], f"{rule.name!r} names two rules; rename one")
        for key, pairs in (("starts", rule.starts), ("goals", rule.goals)):
            for agent, _ in pairs:
                if agent.casefold() not in {a.casefold() for a in scenario.agent_names}:
                    raise document.fail(["sampling", index, key, agent], _unknown("agent", agent, scenario.agent_names))
        kinds = {region.kind for region in scenario.regions}
        for kind in rule.clear_of:
            if kind not in kinds:
                raise document.fail(
                    ["sampling", index, "clear_of"],
                    f"no region is of kind {kind!r}; use one of {', '.join(sorted(kinds))}",
                )
        try:
            check_rule(scenario, rule)
        except SamplingError as error:
            raise document.fail(["sampling", index], str(error)) from None


def _unknown(what: str, name: str, known: Sequence[str]) -> str:
    close = difflib.get_close_matches(name.casefold(), [k.casefold() for k in known], n=1)
    hint = next((k for k in known if close and k.casefold() == close[0]), None)
    return f"unknown {what} {name!r}; " + (f"did you mean {hint!r}?" if hint else f"use one of {', '.join(known)}")


def _spec_names(document: _Document, scenario: Scenario) -> None:
    """The reference spec is valid STL over this scenario's regions and agents (the project's checker)."""
    if not scenario.reference_spec:
        return
    from autotamp.stl.check import check

    result = check(scenario.reference_spec, scenario.region_names, scenario.agent_names)
    if not result.valid:
        error = result.errors[0]
        raise document.fail(["reference_spec"], f"{error.message}; {error.hint}" if error.hint else error.message)


# -- writing -----------------------------------------------------------------------------------------


def _plain(value: float) -> float | int:
    """A number as a file writes it: integral values without a decimal point."""
    value = float(value)
    return int(value) if value.is_integer() and abs(value) < 1e15 else value


def _plain_list(values: Iterable[float]) -> list[float | int]:
    return [_plain(v) for v in values]


def _shape(shape: Polytope) -> dict[str, Any]:
    if shape.is_box:
        return {"box": _plain_list(shape.bounds)}
    return {"polygon": [_plain_list(v) for v in shape.vertices]}


def dump_scenario(scenario: Scenario) -> dict[str, Any]:
    """The scenario as a complete file mapping (no ``extends``); :func:`read_scenario` reads it back equal."""
    data: dict[str, Any] = {"name": scenario.name}
    if scenario.family:
        data["family"] = scenario.family
    data["description"] = scenario.description
    data["workspace"] = _plain_list(scenario.workspace.bounds)
    data["horizon"] = _plain(scenario.horizon)
    if scenario.time_limit is not None:
        data["time_limit"] = _plain(scenario.time_limit)
    if scenario.time_limit_rule is not None:
        data["time_limit_rule"] = {"speed_factor": _plain(scenario.time_limit_rule.speed_factor)}
    settings = scenario.settings
    data["planner"] = {
        "segments": settings.segments,
        "bloat": _plain(settings.bloat),
        "speed_norm": settings.speed_norm,
    }
    data["agents"] = [_agent_entry(agent) for agent in scenario.agents]
    data["regions"] = [
        {
            "name": r.name,
            "kind": r.kind,
            "colour": r.colour,
            "function": r.function,
            **({"synonyms": list(r.synonyms)} if r.synonyms else {}),
            "obstacle": r.obstacle,
            **_shape(r.shape),
        }
        for r in scenario.regions
    ]
    data["sampling"] = [_rule_entry(rule) for rule in scenario.sampling]
    data["reference_spec"] = scenario.reference_spec
    data["choices"] = [{"choice": c.choice, "reason": c.reason} for c in scenario.choices]
    return data


def _agent_entry(agent: Agent) -> dict[str, Any]:
    entry: dict[str, Any] = {
        "name": agent.name,
        "start": _plain_list(agent.start),
        "extent": _plain_list(agent.extent),
        "vmax": _plain(agent.vmax),
    }
    if agent.goal is not None:
        entry["goal"] = _plain_list(agent.goal)
    return entry


def _rule_entry(rule: DrawRule) -> dict[str, Any]:
    entry: dict[str, Any] = {"name": rule.name}
    for key, pairs in (("starts", rule.starts), ("goals", rule.goals)):
        if pairs:
            entry[key] = {agent: _plain_list(box.bounds) for agent, box in pairs}
    if rule.jitter:
        entry["jitter"] = _plain(rule.jitter)
    if rule.clear_of:
        entry["clear_of"] = list(rule.clear_of)
    return entry


# -- schema ------------------------------------------------------------------------------------------


def scenario_schema() -> dict[str, Any]:
    """The JSON Schema of a scenario file (published as ``world/schema/scenario.schema.json``)."""
    schema = ScenarioFile.model_json_schema()
    required = schema.pop("required")
    # A file that extends another needs only its name, a generated one nothing; the rest may be inherited.
    schema["anyOf"] = [{"required": required}, {"required": ["name", "extends"]}, {"required": ["generator"]}]
    schema["properties"] = {
        "$schema": {"type": "string", "description": "The schema this file follows."},
        **schema["properties"],
    }
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", **schema}


def schema_text() -> str:
    """The schema file's exact text."""
    return json.dumps(scenario_schema(), indent=2, sort_keys=False) + "\n"


def write_schema(path: Path = SCHEMA_PATH) -> Path:
    """Write the JSON Schema file (run after changing the format: ``python -m autotamp.world.files``)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(schema_text(), encoding="utf-8")
    return path


if __name__ == "__main__":  # pragma: no cover
    print(write_schema())
