"""Hypothesis strategies that mutate real input files, and the check each mutated file must pass.

Shared by ``tests/test_fuzz_inputs.py`` (a few hundred inputs) and ``benchmarks/fuzz.py`` (at
scale).  A mutation swaps a value for a wild one (numbers, NaN, infinities, 1e308, strings, null,
lists, mappings), drops or renames a key, or cuts the file's text short.  :func:`scenario_outcome`
and :func:`plan_outcome` feed one mutated file to its loader and say how it ended.
"""

from __future__ import annotations

import copy
import json
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import warnings

import numpy as np
import yaml
from hypothesis import strategies as st

from autotamp.planner import PlanFileError, SolveOptions, load_plan_json, plan
from autotamp.stl.check import check
from autotamp.stl.ast import Formula
from autotamp.trajectory import Plan
from autotamp.verify import TIME_TOL, verify_plan
from autotamp.world.files import ScenarioError, load_scenario
from autotamp.world.model import Scenario

Outcome = Literal["accepted", "rejected", "crashed", "wrongly verified"]
OUTCOMES: tuple[Outcome, ...] = ("accepted", "rejected", "crashed", "wrongly verified")
Path_ = tuple[str | int, ...]

WILD_NUMBERS = (0, -1, 1, 2**63, -(2**63), 1e308, -1e308, 1e-320, math.nan, math.inf, -math.inf, 0.5, -0.0)
WILD_VALUES: tuple[Any, ...] = (*WILD_NUMBERS, None, True, False, "", "x", "inf", "nan", "houseworld", [], [1, 2], {}, {"a": 1})


def builtin_scenarios() -> dict[str, dict[str, Any]]:
    """The built-in scenario files, parsed, by file name."""
    folder = resources.files("autotamp.world") / "scenarios"
    files = sorted(entry for entry in folder.iterdir() if entry.name.endswith(".yaml"))
    return {entry.name: yaml.safe_load(entry.read_text(encoding="utf-8")) for entry in files}


# -- mutating a tree -------------------------------------------------------------------------------


def _paths(node: Any, prefix: Path_ = ()) -> Iterator[Path_]:
    """Every path to a value inside ``node`` (mapping keys and list indices), root excluded."""
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for key, child in items:
        yield (*prefix, key)
        yield from _paths(child, (*prefix, key))


def _parent(tree: Any, path: Path_) -> Any:
    for key in path[:-1]:
        tree = tree[key]
    return tree


def _replace(tree: Any, path: Path_, value: Any) -> None:
    _parent(tree, path)[path[-1]] = value


def _drop(tree: Any, path: Path_) -> None:
    del _parent(tree, path)[path[-1]]


def _rename(tree: Any, path: Path_, name: str) -> None:
    parent = _parent(tree, path)
    if isinstance(parent, dict):
        parent[name] = parent.pop(path[-1])
    else:
        parent.insert(int(path[-1]), parent[path[-1]])  # a list entry: duplicate it


wild_values: st.SearchStrategy[Any] = st.one_of(
    st.sampled_from(WILD_VALUES),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(),
    st.text(max_size=8),
    st.lists(st.sampled_from(WILD_NUMBERS), max_size=7),
)


@st.composite
def mutated_tree(draw: st.DrawFn, original: dict[str, Any], max_edits: int = 3) -> dict[str, Any]:
    """A deep copy of ``original`` with one to ``max_edits`` values swapped, keys dropped or renamed."""
    tree = copy.deepcopy(original)
    for _ in range(draw(st.integers(1, max_edits))):
        paths = list(_paths(tree))
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        edit = draw(st.sampled_from(("replace", "replace", "replace", "drop", "rename")))
        if edit == "replace":
            _replace(tree, path, draw(wild_values))
        elif edit == "drop":
            _drop(tree, path)
        else:
            _rename(tree, path, draw(st.sampled_from(("name", "nmae", "box", "extends", "waypoints", "Agents"))))
    return tree


@st.composite
def cut_short(draw: st.DrawFn, text: str) -> str:
    """``text``, sometimes cut at a random point."""
    if draw(st.integers(0, 4)) == 0:
        return text[: draw(st.integers(0, max(len(text) - 1, 0)))]
    return text


# -- the inputs ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ScenarioInput:
    """A mutated scenario file: its suffix and text."""

    suffix: str
    text: str


@st.composite
def scenario_inputs(draw: st.DrawFn, originals: dict[str, dict[str, Any]]) -> ScenarioInput:
    """A built-in scenario file, mutated, written as YAML or JSON, perhaps cut short."""
    original = originals[draw(st.sampled_from(sorted(originals)))]
    tree = draw(mutated_tree(original))
    if draw(st.booleans()):
        return ScenarioInput(".json", draw(cut_short(json.dumps(tree))))
    return ScenarioInput(".yaml", draw(cut_short(yaml.safe_dump(tree, sort_keys=False))))


def plan_texts(original: dict[str, Any]) -> st.SearchStrategy[str]:
    """A plan file's object, mutated, as JSON text (NaN and Infinity as Python writes them), perhaps cut short."""
    return mutated_tree(original).map(lambda tree: json.dumps(tree, indent=2)).flatmap(cut_short)


# -- outcomes --------------------------------------------------------------------------------------


def scenario_outcome(item: ScenarioInput, folder: Path) -> tuple[Outcome, str]:
    """How loading the mutated file ended, and the error's text (empty when accepted)."""
    path = folder / f"fuzzed{item.suffix}"
    path.write_text(item.text, encoding="utf-8")
    return _outcome(lambda: load_scenario(path), ScenarioError)


@dataclass(frozen=True)
class PlanCase:
    """The original plan, the scenario and spec it was made for: what a mutated plan is checked against."""

    plan: Plan
    scenario: Scenario
    spec: Formula
    data: dict[str, Any]
    """The plan file's object, as ``autotamp solve --out`` writes it."""


def houseworld_case() -> PlanCase:
    """A plan the planner makes for houseworld's reference task (about a second)."""
    scenario = load_scenario("houseworld")
    spec = check(scenario.reference_spec, scenario.region_names, scenario.agent_names).formula
    assert spec is not None
    result = plan(scenario, spec, SolveOptions(time_limit=60))
    assert result.ok and result.plan is not None, result.message
    return PlanCase(result.plan, scenario, spec, json.loads(result.dumps()))


def plan_outcome(text: str, case: PlanCase, folder: Path) -> tuple[Outcome, str]:
    """How loading and verifying a mutated plan file ended; verified OK is wrong unless it is the original plan."""
    path = folder / "plan.json"
    path.write_text(text, encoding="utf-8")

    def check() -> Outcome:
        saved = load_plan_json(path)
        if saved.plan is None:
            raise PlanFileError(f"the plan file holds no plan (status {saved.status}): nothing to verify")
        verdict = verify_plan(saved.plan, case.scenario, case.spec)
        wrong = verdict.ok and not same_plan(saved.plan, case.plan) and breaks_house_task(saved.plan, case.scenario)
        return "wrongly verified" if wrong else "accepted"

    return _outcome(check, PlanFileError)


def same_plan(plan: Plan, original: Plan, tolerance: float = TIME_TOL) -> bool:
    """The same agents and waypoints, every number within ``tolerance`` (the verifier's own slack)."""
    if plan.agents != original.agents:
        return False
    pairs = [(a.waypoints(), b.waypoints()) for a, b in zip(plan, original)]
    return all(
        len(rows) == len(rows0) and np.allclose(rows, rows0, rtol=0, atol=tolerance) for rows, rows0 in pairs
    )


SLACK = 1e-3
"""How clearly the independent check must see a break before it calls a verified plan wrong."""


def breaks_house_task(plan: Plan, scenario: Scenario, step: float = 0.01) -> bool:
    """An independent, sampled check of houseworld's reference task; true when a break is clear.

    Speed, start and goal from the waypoints; walls, the living room (never), the kitchen and
    then the bedroom (each within 50 s) from the robot's centre every ``step`` seconds.
    """
    agent, trajectory = scenario.agents[0], plan.trajectories[0]
    rows = np.array(trajectory.waypoints())
    moved = np.abs(np.diff(rows[:, 1:], axis=0)).sum(axis=1)
    if np.any(moved > agent.vmax * (1 + SLACK) * np.diff(rows[:, 0])):
        return True
    if np.max(np.abs(rows[0, 1:] - agent.start)) > SLACK or abs(rows[0, 0]) > SLACK:
        return True
    if agent.goal is not None and np.max(np.abs(rows[-1, 1:] - agent.goal)) > SLACK:
        return True
    times = np.union1d(np.arange(0.0, 100.0 + step, step), rows[:, 0])
    centres = trajectory.position(times)

    def inside(name: str, margin: float) -> np.ndarray:
        shape = scenario.region(name).shape
        return np.all((centres >= shape.lower - margin) & (centres <= shape.upper + margin), axis=1)

    walls = [r.name for r in scenario.regions if r.kind == "wall"]
    if any(inside(name, -SLACK).any() for name in [*walls, "living_room"]):
        return True
    kitchen, bedroom = inside("kitchen", SLACK), inside("bedroom", SLACK)
    return not any(
        bedroom[(times >= t1) & (times <= t1 + 50 + step)].any() for t1 in times[kitchen & (times <= 50 + step)]
    )


def _outcome(run: Callable[[], object], error_type: type[Exception]) -> tuple[Outcome, str]:
    """Run a loader with warnings as errors: an overflow warning is a crash too."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            result = run()
    except error_type as error:
        text = str(error)
        return ("rejected", text) if text and "\n" not in text else ("crashed", f"unclear error: {text!r}")
    except Exception as error:  # noqa: BLE001 - a crash is what is being counted
        return "crashed", f"{type(error).__name__}: {error}"
    return (result if isinstance(result, str) else "accepted"), ""  # type: ignore[return-value]
