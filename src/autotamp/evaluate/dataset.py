"""The evaluation dataset: cases = task x paraphrase x environment instance x start/goal draw.

The paraphrase set (``data/<family>.jsonl``, one task per line with its gold STL and paraphrases)
and the scenario files are the sources; :func:`generate_cases` expands them by the
:data:`SUITES` below (the paper's table columns) into :class:`Case` values (defined in
:mod:`autotamp.methods.case`, which the methods share) with stable ids and seeded draws.
``autotamp dataset build`` adds each case's hard time limit (which needs the planner, see
:mod:`autotamp.evaluate.limits`) and writes ``data/cases-v<N>.jsonl``, which :func:`load_cases`
reads.  See docs/dataset.md.
"""

from __future__ import annotations

import json
import zlib
from collections.abc import Collection, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, fields, replace
from importlib import resources
from itertools import zip_longest
from pathlib import Path
from typing import Any, TypeVar

from autotamp.methods.case import Case, case_scenario, scenario_instance
from autotamp.shape import ShapeError, entries, flag, known_keys, number, optional, required, shown, text, whole
from autotamp.stl.check import check
from autotamp.world.files import list_scenarios
from autotamp.world.model import Scenario
from autotamp.world.sampling import draw

__all__ = [
    "DATASET_SPLITS",
    "DATASET_VERSION",
    "SUITES",
    "Case",
    "DatasetError",
    "Paraphrase",
    "Suite",
    "Task",
    "case_scenario",
    "cases_path",
    "draw_seed",
    "generate_cases",
    "load_cases",
    "read_cases",
    "read_tasks",
    "scenario_instance",
    "select_cases",
    "suite_named",
    "with_limits",
    "write_cases",
]

_T = TypeVar("_T")

DATASET_VERSION = 1
"""Bumped whenever a case's content (instruction, gold, draw, limit) may change."""
DATASET_SPLITS: tuple[str, ...] = ("dev", "heldout2")
"""The wording splits this dataset version is built from; later splits join a later dataset version."""
DATASET_SEED = 20240513
"""Mixed into every draw's seed (the paper's conference month), so seeds are not small integers."""

_DATA = resources.files("autotamp.evaluate") / "data"


class DatasetError(ValueError):
    """A dataset file that is missing or malformed; the message names the file and the fix."""


@dataclass(frozen=True)
class Paraphrase:
    """One wording of a task; ``split`` is ``dev`` or ``heldout`` (held out from prompt tuning)."""

    id: str
    text: str
    split: str


@dataclass(frozen=True)
class Task:
    """A task of the paraphrase set: what is asked, in which scenario, its gold STL and wordings."""

    task_id: str
    scenario: str
    description: str
    gold: str
    paraphrases: tuple[Paraphrase, ...]


@dataclass(frozen=True)
class Suite:
    """One column of the paper's tables: which tasks run on which instances, how many draws.

    ``instances`` maps a task's scenario to the scenarios (environment instances) its cases use;
    ``paraphrases`` caps the wordings per instance, taken round-robin over the tasks so every
    task keeps a fair share; ``draws`` is the number of start/goal draws per wording.
    """

    name: str
    title: str
    family: str
    instances: Mapping[str, tuple[str, ...]]
    paraphrases: int
    draws: int
    multi_agent: bool

    def instances_of(self, task: Task) -> tuple[str, ...]:
        return self.instances.get(task.scenario, ())


def _variants(base: str) -> dict[str, tuple[str, ...]]:
    return {base: (base, f"{base}-v2", f"{base}-v3")}


SUITES: tuple[Suite, ...] = (
    Suite(
        "houseworld1",
        "HouseWorld1",
        "houseworld",
        {"houseworld": ("houseworld",)},
        100,
        2,
        False,
    ),
    Suite(
        "houseworld2",
        "HouseWorld2",
        "houseworld",
        {"houseworld": ("houseworld2",)},
        100,
        2,
        False,
    ),
    Suite(
        "chip",
        "Chip's Challenge",
        "chip",
        {f"chip-env{k}": (f"chip-env{k}",) for k in (1, 2, 3)},
        20,
        5,
        False,
    ),
    Suite(
        "overcooked", "Overcooked", "overcooked", _variants("overcooked"), 20, 5, True
    ),
    Suite("rover", "Rover", "rover", _variants("rover"), 20, 5, True),
    Suite("wall", "Wall", "wall", _variants("wall"), 20, 5, True),
)
"""The paper's six scenarios (Tables I and II), in its column order."""


def suite_named(name: str) -> Suite:
    """The suite called ``name`` (case-insensitive); DatasetError naming the known ones otherwise."""
    for suite in SUITES:
        if suite.name == name.casefold():
            return suite
    raise DatasetError(
        f"unknown scenario suite {name!r}; choose from {', '.join(s.name for s in SUITES)}"
    )


# -- the paraphrase set ------------------------------------------------------------------------------


def read_tasks(
    family: str, splits: Collection[str] | None = DATASET_SPLITS
) -> tuple[Task, ...]:
    """The tasks of ``data/<family>.jsonl`` with their wordings of ``splits`` (None: every wording)."""
    source = _DATA / f"{family}.jsonl"
    try:
        lines = source.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise DatasetError(
            f"no paraphrase file for {family!r} (looked for {source})"
        ) from None
    tasks = []
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            entry = json.loads(line)
            tasks.append(
                Task(
                    entry["task_id"],
                    entry["scenario"],
                    entry.get("description", ""),
                    entry["gold"],
                    tuple(
                        Paraphrase(p["id"], p["text"], p.get("split", "dev"))
                        for p in entry["paraphrases"]
                        if splits is None or p.get("split", "dev") in splits
                    ),
                )
            )
        except (json.JSONDecodeError, KeyError, TypeError) as problem:
            raise DatasetError(
                f"{source}:{number}: malformed task ({problem}); see docs/dataset.md"
            ) from None
    return tuple(tasks)


def _interleaved(items: Sequence[Sequence[_T]]) -> list[_T]:
    """The first item of every sequence, then the second ones, and so on."""
    return [item for row in zip_longest(*items) for item in row if item is not None]


def _by_split(task: Task) -> list[Paraphrase]:
    """A task's wordings alternating between its splits, so a cap keeps held-out wordings too."""
    splits = sorted(
        {p.split for p in task.paraphrases},
        key=lambda s: [p.split for p in task.paraphrases].index(s),
    )
    return _interleaved(
        [[p for p in task.paraphrases if p.split == split] for split in splits]
    )


def _round_robin(tasks: Sequence[Task], cap: int) -> list[tuple[Task, Paraphrase]]:
    """Up to ``cap`` (task, wording) pairs: a first wording of every task, then a second one, ...

    Within a task the wordings alternate between splits (``dev``, ``heldout2``, ``dev``, ...).
    """
    picked = _interleaved([[(task, p) for p in _by_split(task)] for task in tasks])
    return sorted(
        picked[:cap],
        key=lambda pair: (tasks.index(pair[0]), pair[0].paraphrases.index(pair[1])),
    )


def draw_seed(instance: str, task_id: str, index: int) -> int:
    """The seed of draw ``index`` of ``task_id`` in ``instance`` (shared by the task's wordings)."""
    return zlib.crc32(f"{DATASET_SEED}:{instance}:{task_id}:{index}".encode())


def generate_cases(suites: Iterable[Suite] = SUITES) -> list[Case]:
    """Every case of ``suites``, in a fixed order, without time limits (see :mod:`limits`).

    A task's wordings share its draws, so the wordings of one task are compared on equal terms
    and a time limit is computed once per task, instance and draw.
    """
    cases = []
    for suite in suites:
        tasks = read_tasks(suite.family)
        instances = sorted({i for task in tasks for i in suite.instances_of(task)})
        for instance in instances:
            scenario = scenario_instance(instance)
            chosen = _round_robin(
                [t for t in tasks if instance in suite.instances_of(t)],
                suite.paraphrases,
            )
            for task, wording in chosen:
                for index in range(suite.draws):
                    cases.append(_case(suite, scenario, task, wording, index))
    return cases


def _case(
    suite: Suite, scenario: Scenario, task: Task, wording: Paraphrase, index: int
) -> Case:
    seed = draw_seed(scenario.name, task.task_id, index)
    rule = index % len(scenario.sampling) if scenario.sampling else None
    drawn = draw(scenario, seed, rule) if scenario.sampling else None
    starts = drawn.starts if drawn else tuple(a.start for a in scenario.agents)
    goals = drawn.goals if drawn else tuple(a.goal for a in scenario.agents)
    return Case(
        id=f"{suite.name}/{scenario.name}/{wording.id}/d{index}",
        suite=suite.name,
        scenario=scenario.name,
        task_id=task.task_id,
        paraphrase_id=wording.id,
        split=wording.split,
        instruction=wording.text,
        gold=task.gold,
        draw=index,
        rule=drawn.rule if drawn else "nominal",
        seed=seed,
        starts=tuple(tuple(round(x, 12) for x in p) for p in starts),
        goals=tuple(
            None if g is None else tuple(round(x, 12) for x in g) for g in goals
        ),
        multi_agent=scenario.is_multi_agent,
        time_limit=scenario.time_limit,
        limit_source="scenario" if scenario.time_limit is not None else "none",
    )


# -- the built file ----------------------------------------------------------------------------------


def cases_path(version: int = DATASET_VERSION) -> Path:
    """Where the built dataset of ``version`` lives (package data)."""
    return Path(str(_DATA / f"cases-v{version}.jsonl"))


def write_cases(cases: Iterable[Case], path: str | Path) -> Path:
    """Write ``cases`` as JSON Lines, a header line first (version and count)."""
    rows = list(cases)
    path = Path(path)
    header = {"dataset": "autotamp", "version": DATASET_VERSION, "cases": len(rows)}
    with path.open("w", encoding="utf-8") as out:
        out.write(json.dumps(header) + "\n")
        for case in rows:
            out.write(json.dumps(case.to_json(), sort_keys=True) + "\n")
    return path


def read_cases(path: str | Path) -> list[Case]:
    """The cases of a file written by :func:`write_cases`, every line's shape checked first.

    A DatasetError names the file, the line and the field, and says how to fix it.
    """
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise DatasetError(
            f"no dataset file at {path}; build it with 'autotamp dataset build'"
        ) from None
    except (OSError, UnicodeDecodeError) as problem:
        raise DatasetError(f"{path}: cannot be read ({type(problem).__name__}); {_REBUILD}") from None
    if not lines:
        raise DatasetError(f"{path} is empty; {_REBUILD}")
    header = _line(path, 1, lines[0])
    if header.get("version") != DATASET_VERSION:
        raise DatasetError(
            f"{path} is dataset version {shown(header.get('version'))}, this autotamp reads version "
            f"{DATASET_VERSION}; {_REBUILD}"
        )
    rows = [(number, line) for number, line in enumerate(lines[1:], 2) if line.strip()]
    if header.get("dataset") != "autotamp" or header.get("cases") != len(rows):
        raise DatasetError(
            f"{path}:1: the header says {shown(header.get('cases'))} cases of dataset "
            f"{shown(header.get('dataset'))}, the file holds {len(rows)} case lines (cut short?); {_REBUILD}"
        )
    checker = _CaseChecker()
    cases = []
    for number, line in rows:
        entry = _line(path, number, line)
        try:
            cases.append(checker.check(entry))
        except ShapeError as problem:
            raise DatasetError(f"{path}:{number}: {problem}; {_REBUILD}") from None
    return cases


_REBUILD = "rebuild it with 'autotamp dataset build' (see docs/dataset.md)"
MAX_TEXT = 100_000
"""Longest instruction or gold STL a case may hold (characters)."""


def _line(path: Path, number: int, line: str) -> dict[str, Any]:
    """One line of a dataset file: a JSON object."""
    try:
        value = json.loads(line)
    except RecursionError:
        raise DatasetError(f"{path}:{number}: not valid JSON (nested too deeply); {_REBUILD}") from None
    except ValueError as problem:
        raise DatasetError(f"{path}:{number}: not valid JSON ({problem}); {_REBUILD}") from None
    if not isinstance(value, dict):
        raise DatasetError(f"{path}:{number}: must be a JSON object, got {shown(value)}; {_REBUILD}")
    return value


_CASE_FIELDS = tuple(f.name for f in fields(Case))
_OPTIONAL_FIELDS = ("time_limit", "limit_source")


class _CaseChecker:
    """Checks case entries one by one: shape, names and sizes, ids unique, gold STL valid (once per text)."""

    def __init__(self) -> None:
        self._ids: set[str] = set()
        self._golds: dict[tuple[str, str], str] = {}

    def check(self, entry: dict[str, Any]) -> Case:
        known_keys(entry, _CASE_FIELDS)
        for name in _CASE_FIELDS:
            if name not in _OPTIONAL_FIELDS:
                required(entry, name)
        case_id = text(entry["id"], "id", empty=False, limit=1000)
        if case_id in self._ids:
            raise ShapeError("id", f"{case_id!r} repeats an earlier case; ids are unique")
        self._ids.add(case_id)
        suite = text(entry["suite"], "suite")
        if suite not in {s.name for s in SUITES}:
            raise ShapeError("suite", f"unknown suite {shown(suite)}; use one of {', '.join(s.name for s in SUITES)}")
        for name in ("task_id", "paraphrase_id", "split", "rule", "limit_source"):
            text(entry.get(name, ""), name, limit=1000)
        scenario = self._scenario(text(entry["scenario"], "scenario"))
        text(entry["instruction"], "instruction", empty=False, limit=MAX_TEXT)
        self._gold(text(entry["gold"], "gold", empty=False, limit=MAX_TEXT), scenario)
        whole(entry["draw"], "draw", high=10**6)
        whole(entry["seed"], "seed", high=2**63)
        flag(entry["multi_agent"], "multi_agent")
        optional(number)(entry.get("time_limit"), "time_limit", above=0.0, high=scenario.horizon)
        count, dim = len(scenario.agents), scenario.dim
        starts = entries(entry["starts"], "starts", lambda p, where: _point(p, where, dim))
        goals = entries(entry["goals"], "goals", lambda p, where: None if p is None else _point(p, where, dim))
        for key, points in (("starts", starts), ("goals", goals)):
            if len(points) != count:
                raise ShapeError(key, f"{len(points)} points for the {count} agents of {scenario.name}")
        return Case.from_json(entry)

    def _scenario(self, name: str) -> Scenario:
        if name not in list_scenarios():
            raise ShapeError("scenario", f"unknown scenario {shown(name)}; `autotamp scenarios` lists them")
        return scenario_instance(name)

    def _gold(self, gold: str, scenario: Scenario) -> None:
        key = (gold, scenario.name)
        if key not in self._golds:
            result = check(gold, scenario.region_names, scenario.agent_names)
            self._golds[key] = "" if result.valid else result.errors[0].message
        if self._golds[key]:
            raise ShapeError("gold", f"not valid STL for {scenario.name}: {self._golds[key]}")


def _point(value: object, where: str, dim: int) -> list[float]:
    point = entries(value, where, number)
    if len(point) != dim:
        raise ShapeError(where, f"{len(point)} coordinates; the scenario is {dim}D")
    return point


def load_cases(path: str | Path | None = None) -> list[Case]:
    """The built dataset (with time limits), or, when it was never built, the generated cases."""
    target = Path(path) if path is not None else cases_path()
    if path is None and not target.is_file():
        return generate_cases()
    return read_cases(target)


def select_cases(
    cases: Iterable[Case], suites: Sequence[str] = (), limit: int | None = None
) -> list[Case]:
    """The cases of ``suites`` (all when empty), at most ``limit`` per suite, in dataset order.

    A limit takes a fixed pseudo-random sample of each suite (the cases whose ids hash lowest),
    the same in every run and on every machine, spread over instances, tasks, wordings and draws.
    """
    wanted = [suite_named(name).name for name in suites] or [s.name for s in SUITES]
    chosen: list[Case] = []
    for name in wanted:
        of_suite = [c for c in cases if c.suite == name]
        if limit is not None and 0 < limit < len(of_suite):
            sample = set(
                sorted(of_suite, key=lambda c: zlib.crc32(c.id.encode()))[:limit]
            )
            of_suite = [c for c in of_suite if c in sample]
        chosen.extend(of_suite)
    return chosen


def with_limits(
    cases: Iterable[Case], limits: Mapping[str, tuple[float | None, str]]
) -> Iterator[Case]:
    """``cases`` with the time limits in ``limits`` (by :attr:`Case.limit_key`) filled in."""
    for case in cases:
        if case.limit_key in limits:
            value, source = limits[case.limit_key]
            yield replace(case, time_limit=value, limit_source=source)
        else:
            yield case
