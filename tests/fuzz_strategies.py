"""Hypothesis strategies that mutate real inputs, and the check each mutated input must pass.

Shared by ``tests/test_fuzz_inputs.py`` (a few hundred inputs per kind) and ``benchmarks/fuzz.py``
(at scale).  A mutation swaps a value for a wild one (numbers, NaN, infinities, 1e308, strings,
null, lists, mappings), drops or renames a key, or cuts the file's text short.  Each ``*_outcome``
feeds one mutated input to its loader (or a command line to the CLI, in process) and says how it
ended.  :data:`KINDS` lists every kind with its strategy and outcome, for the harness.
"""

from __future__ import annotations

import copy
import json
import math
import warnings
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Literal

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
def mutated_tree(draw: st.DrawFn, original: Any, max_edits: int = 3) -> Any:
    """A deep copy of ``original`` (a mapping or a list) with one to ``max_edits`` values swapped,
    keys or entries dropped, keys renamed or entries repeated."""
    tree = copy.deepcopy(original)
    for _ in range(draw(st.integers(1, max_edits))):
        paths = list(_paths(tree))
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        edit = draw(st.sampled_from(("replace", "replace", "replace", "drop", "rename")))
        if edit == "replace":
            _replace(tree, path, copy.deepcopy(draw(wild_values)))  # never the shared constants themselves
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
class FileInput:
    """A mutated file: its suffix and text."""

    suffix: str
    text: str


ScenarioInput = FileInput


@st.composite
def scenario_inputs(draw: st.DrawFn, originals: dict[str, dict[str, Any]]) -> FileInput:
    """A built-in scenario file, mutated, written as YAML or JSON, perhaps cut short."""
    original = originals[draw(st.sampled_from(sorted(originals)))]
    return draw(json_or_yaml(draw(mutated_tree(original))))


@st.composite
def json_or_yaml(draw: st.DrawFn, tree: Any) -> FileInput:
    """``tree`` written as JSON or YAML, perhaps cut short."""
    if draw(st.booleans()):
        return FileInput(".json", draw(cut_short(json.dumps(tree))))
    return FileInput(".yaml", draw(cut_short(yaml.safe_dump(tree, sort_keys=False))))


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


# -- transcripts (plan --replay) -------------------------------------------------------------------

GOOD_STL = "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)"
INSTRUCTION = "Go to the kitchen, then the bedroom, and never enter the living room."


def transcript_original() -> dict[str, Any]:
    """A real transcript: the loop on houseworld's task with a scripted model (a few seconds)."""
    from autotamp.llm import ObservedBackend, Recorder, ScriptedBackend, UsageLedger
    from autotamp.translate.loop import LoopSettings, run_loop
    from autotamp.translate.transcript import build_transcript

    accept = json.dumps({"matches": True, "reason": "as asked", "stl": GOOD_STL})
    recorder, ledger = Recorder(), UsageLedger()
    backend = ObservedBackend(ScriptedBackend([f"```\n{GOOD_STL}\n```", accept]), [recorder, ledger])
    options = SolveOptions(time_limit=60)
    result = run_loop(
        INSTRUCTION, load_scenario("houseworld"), lambda world, spec: plan(world, spec, options), backend=backend
    )
    assert result.succeeded and result.plan_result is not None, result.message
    transcript = build_transcript(
        instruction=INSTRUCTION, scenario="houseworld", model="scripted:answers.json", translator="llm",
        settings=LoopSettings(), result=result, exchanges=recorder.exchanges, ledger=ledger,
        plan=result.plan_result.to_json(),
    )
    return json.loads(json.dumps(transcript))


def json_texts(original: Any) -> st.SearchStrategy[str]:
    """``original`` mutated, as JSON text, perhaps cut short."""
    return mutated_tree(original).map(lambda tree: json.dumps(tree, indent=1)).flatmap(cut_short)


def transcript_outcome(text: str, folder: Path) -> tuple[Outcome, str]:
    """Loading a mutated transcript as ``plan --replay`` does: the transcript, its settings, its replay."""
    from autotamp.translate.transcript import TranscriptError, load_transcript, replay_backend, settings_of

    path = folder / "transcript.json"
    path.write_text(text, encoding="utf-8")

    def replay() -> None:
        transcript = load_transcript(path)
        settings_of(transcript)
        replay_backend(transcript)

    return _outcome(replay, TranscriptError)


# -- scripted answer files -------------------------------------------------------------------------

SCRIPT_ORIGINALS: tuple[Any, ...] = (
    [
        "F[0,50] enter(kitchen)",
        {"text": "F enter(bedroom)", "finish_reason": "length", "usage": {"prompt_tokens": 12, "completion_tokens": 3}},
        {"error": "rate limited; retry later"},
    ],
    {"kitchen": ["F enter(kitchen)", {"text": "G not_enter(door)", "usage": {"prompt_tokens": 1}}], "*": "F enter(bed)"},
)


@st.composite
def script_inputs(draw: st.DrawFn) -> FileInput:
    """A scripted answer file (list or mapping form), mutated, as JSON or YAML, perhaps cut short."""
    return draw(json_or_yaml(draw(mutated_tree(draw(st.sampled_from(SCRIPT_ORIGINALS))))))


def script_outcome(item: FileInput, folder: Path) -> tuple[Outcome, str]:
    """Loading a mutated script and asking it three times (running out is the script's own error)."""
    from autotamp.llm import LLMError, ScriptedBackend

    path = folder / f"answers{item.suffix}"
    path.write_text(item.text, encoding="utf-8")
    return _outcome(lambda: _ask_three_times(ScriptedBackend.from_file(path), "go to the kitchen"), LLMError)


def _ask_three_times(backend: Any, asked: str) -> None:
    """Ask a loaded back end three times; its own errors (ran out, not recorded) must be one line."""
    from autotamp.llm import ChatRequest, LLMError, conversation

    request = ChatRequest(backend.model, conversation(("user", asked)))
    for _ in range(3):
        try:
            backend.complete(request)
        except LLMError as error:
            if not str(error) or "\n" in str(error):
                raise RuntimeError(f"unclear error from a loaded back end: {error!r}") from None


# -- recordings (--model replay:FILE) --------------------------------------------------------------


def recording_original(transcript: dict[str, Any]) -> dict[str, Any]:
    """The recording ``Recorder.save`` writes: the exchanges of a real transcript."""
    return copy.deepcopy(transcript["exchanges"])


def replay_outcome(text: str, folder: Path) -> tuple[Outcome, str]:
    """Building ``--model replay:FILE`` from a mutated recording, as the factory does, and asking it."""
    from autotamp.llm import LLMConfig, LLMError, make_backend

    path = folder / "recording.json"
    path.write_text(text, encoding="utf-8")

    def use() -> None:
        backend = make_backend(f"replay:{path}", config=LLMConfig(folder / "config.toml"))
        _ask_three_times(backend, INSTRUCTION)

    return _outcome(use, LLMError)


# -- dataset files (eval --dataset) ----------------------------------------------------------------


def dataset_original() -> list[dict[str, Any]]:
    """A dataset file's lines: the header and the first case of every suite (from the built file)."""
    from autotamp.evaluate.dataset import DATASET_VERSION, load_cases

    cases = load_cases()
    firsts = [next(c for c in cases if c.suite == suite).to_json() for suite in dict.fromkeys(c.suite for c in cases)]
    return [{"dataset": "autotamp", "version": DATASET_VERSION, "cases": len(firsts)}, *firsts]


def dataset_texts(original: list[dict[str, Any]]) -> st.SearchStrategy[str]:
    """The lines mutated (a line may become a number, a list, ...), one JSON value a line, perhaps cut short."""

    def lines(tree: Any) -> str:
        rows = tree if isinstance(tree, list) else [tree]
        return "".join(json.dumps(row, sort_keys=True) + "\n" for row in rows)

    return mutated_tree(original).map(lines).flatmap(cut_short)


def dataset_outcome(text: str, folder: Path) -> tuple[Outcome, str]:
    """Reading a mutated dataset file, then building every case's world as a run would."""
    from autotamp.evaluate.dataset import DatasetError, read_cases

    path = folder / "cases.jsonl"
    path.write_text(text, encoding="utf-8")

    def read() -> None:
        for case in read_cases(path):
            case.world()

    return _outcome(read, DatasetError)


# -- the config file -------------------------------------------------------------------------------

CONFIG_ORIGINAL: dict[str, Any] = {
    "llm": {"model": "openai:gpt-4o-mini", "cache_dir": "/tmp/autotamp-fuzz-cache", "timeout_s": 30},
    "openai": {"api_key": "sk-fuzz-00000000", "base_url": "http://127.0.0.1:9/v1"},
    "anthropic": {"api_key": "sk-ant-fuzz-0000"},
}


def _toml_value(value: Any) -> str | None:
    """A TOML value (None: TOML has no null, the key is left out)."""
    if value is None:
        return None
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and not math.isfinite(value):
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, int | float):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, list):
        return "[" + ", ".join(v for v in map(_toml_value, value) if v is not None) + "]"
    pairs = ((json.dumps(str(k)), _toml_value(v)) for k, v in value.items())
    return "{" + ", ".join(f"{k} = {v}" for k, v in pairs if v is not None) + "}"


def toml_text(tree: dict[str, Any]) -> str:
    """``tree`` as a TOML file: top-level values first, then one [section] per mapping."""
    lines = [f"{json.dumps(str(k))} = {_toml_value(v)}" for k, v in tree.items() if not isinstance(v, dict) and v is not None]
    for key, table in tree.items():
        if isinstance(table, dict):
            lines.append(f"[{json.dumps(str(key))}]")
            lines += [f"{json.dumps(str(k))} = {_toml_value(v)}" for k, v in table.items() if v is not None]
    return "\n".join(lines) + "\n"


def config_texts() -> st.SearchStrategy[str]:
    return mutated_tree(CONFIG_ORIGINAL).map(toml_text).flatmap(cut_short)


def config_outcome(text: str, folder: Path) -> tuple[Outcome, str]:
    from autotamp.llm import LLMError, load_config

    path = folder / "config.toml"
    path.write_text(text, encoding="utf-8")
    path.chmod(0o600)
    return _outcome(lambda: load_config(path, env={}), LLMError)


# -- result files (report) -------------------------------------------------------------------------


def results_original() -> dict[str, Any]:
    """A real run's records (two oracle cases, a skipped method, a not-applicable case) and run.json."""
    import tempfile

    from autotamp.evaluate.dataset import generate_cases, select_cases, SUITES
    from autotamp.evaluate.methods import expand_methods
    from autotamp.evaluate.results import RESULTS_NAME, ResultsWriter
    from autotamp.evaluate.runner import RunSettings, run_case, run_evaluation

    with tempfile.TemporaryDirectory() as name:
        out = Path(name)
        cases = select_cases(generate_cases(SUITES[:1]), ["houseworld1"], 2)
        run_evaluation(cases, expand_methods(["oracle", "saycan"]), RunSettings(plan_time_limit=30), out)
        with ResultsWriter(out / RESULTS_NAME) as writer:
            writer.write(run_case(generate_cases(SUITES[5:])[0], "saycan", RunSettings()))
        records = [json.loads(line) for line in (out / RESULTS_NAME).read_text().splitlines()]
        return {"results": records, "run": json.loads((out / "run.json").read_text())}


@dataclass(frozen=True)
class RunFiles:
    """A run directory's results.jsonl and run.json (None: no run.json)."""

    results: str
    run: str | None


@st.composite
def run_inputs(draw: st.DrawFn, original: dict[str, Any]) -> RunFiles:
    tree = draw(mutated_tree(original))
    rows = tree.get("results", [])
    rows = rows if isinstance(rows, list) else [rows]
    results = draw(cut_short("".join(json.dumps(row, sort_keys=True) + "\n" for row in rows)))
    run = None if "run" not in tree else draw(cut_short(json.dumps(tree["run"])))
    return RunFiles(results, run)


def results_outcome(item: RunFiles, folder: Path) -> tuple[Outcome, str]:
    """``autotamp report``'s reading and rendering (the tables in Markdown, CSV and LaTeX; no chart)."""
    from autotamp.evaluate.report import TABLES, latex, load_summary, markdown, table_csv
    from autotamp.evaluate.results import ResultsError

    (folder / "results.jsonl").write_text(item.results, encoding="utf-8")
    run = folder / "run.json"
    if item.run is None:
        run.unlink(missing_ok=True)
    else:
        run.write_text(item.run, encoding="utf-8")

    def report() -> None:
        summary = load_summary(folder)
        markdown(summary)
        for caption, suites in TABLES:
            present = [s for s in suites if s in summary.suites]
            if present:
                table_csv(summary, present)
                latex(summary, caption, present)

    return _outcome(report, ResultsError)


# -- command lines ---------------------------------------------------------------------------------

CLI_VALUES: tuple[str, ...] = (
    "nan,1", "1,nan", "inf,0", "1e300,1", "1e400,0", "-1e13,0", "0.5,-0.5", "1.3,-1.2", "1,2,3", "1", "", " ", ",",
    "robot=1.3,-1.2", "robtt=1,1", "=1,1", "robot=", "a=b=1,2", "r1=1,1", "nan", "inf", "-inf", "1e300", "1e-300",
    "-1", "0", "0.1", "2", "60", "86400", "86401", "9" * 30, "houseworld", "houseworld2", "rover", "nope", "chip",
    "oracle", "offline", "oracle,nope", "autotamp", "x" * 6000, "../../etc/passwd", "scripted:nowhere.json",
    "openai:", "openai:gpt-4o", "replay:none.json", "F[0,50] enter(kitchen)", "F[0,nan] enter(kitchen)",
    "(" * 600 + "enter(kitchen)" + ")" * 600, "\u00e9\u00e8", "local", "ray", "full", "none", "llm", "highs",
)
_CLI_WORDS = st.one_of(st.sampled_from(CLI_VALUES), st.text(max_size=12))


@dataclass(frozen=True)
class CommandLine:
    """The words after ``autotamp``; ``{folder}`` stands for a scratch folder."""

    args: tuple[str, ...]


def _options(names: tuple[str, ...]) -> st.SearchStrategy[list[str]]:
    pairs = st.lists(st.tuples(st.sampled_from(names), _CLI_WORDS), max_size=4)
    return pairs.map(lambda chosen: [word for pair in chosen for word in pair])


_COMMANDS: dict[str, tuple[st.SearchStrategy[list[str]], tuple[str, ...]]] = {
    "solve": (
        st.sampled_from((["--scenario", "houseworld"], ["--scenario", "rover"])) | _options(("--scenario",)),
        ("--start", "--goal", "--time-limit", "--segments", "--spec", "--solver"),
    ),
    "verify": (st.just(["{folder}/plan.json"]), ("--start", "--goal", "--scenario")),
    "eval": (
        st.just(["--out", "{folder}/run"]),
        ("--scenarios", "--methods", "--limit", "--jobs", "--plan-time-limit", "--executor", "--model", "--dataset"),
    ),
    "plan": (
        st.tuples(_CLI_WORDS).map(list) | st.just([INSTRUCTION, "--scenario", "houseworld"]),
        ("--scenario", "--ablation", "--translator", "--time-limit", "--model", "--replay"),
    ),
    "check": (st.tuples(_CLI_WORDS).map(list), ("--scenario",)),
}


@st.composite
def command_lines(draw: st.DrawFn) -> CommandLine:
    """A command with some of its options, each given a wild value."""
    name = draw(st.sampled_from(sorted(_COMMANDS)))
    fixed, options = _COMMANDS[name]
    return CommandLine((name, *draw(fixed), *draw(_options(options))))


class Reached(Exception):
    """Raised by the stand-ins for the planner, the loop and the run: the values got through."""


def _reached(*args: object, **kwargs: object) -> None:
    raise Reached


def cli_outcome(line: CommandLine, folder: Path, plan_data: dict[str, Any]) -> tuple[Outcome, str]:
    """The command run in process with the planner, the loop and the run replaced by stand-ins.

    Accepted: it got to the work (or ran: exit 0 or 1); rejected: exit 2 and one ``error`` line
    (or typer's boxed usage error); anything else, a traceback included, is a crash.
    """
    import os
    from unittest import mock

    from typer.testing import CliRunner

    from autotamp.cli.main import app

    (folder / "plan.json").write_text(json.dumps(plan_data), encoding="utf-8")
    args = [word.replace("{folder}", str(folder)) for word in line.args]
    env = {"PATH": os.environ.get("PATH", ""), "HOME": str(folder), "AUTOTAMP_CONFIG": str(folder / "none.toml"),
           "AUTOTAMP_CACHE_DIR": str(folder / "cache")}
    with (
        mock.patch.dict(os.environ, env, clear=True),
        mock.patch("autotamp.cli.solve.plan", _reached),
        mock.patch("autotamp.cli.plan.run_loop", _reached),
        mock.patch("autotamp.evaluate.runner.run_evaluation", _reached),
    ):
        result = CliRunner().invoke(app, args)
    output, error = result.output, result.exception
    if "Traceback" in output:
        return "crashed", f"{args[:3]}: traceback in the output"
    if isinstance(error, Reached) or (error is None or isinstance(error, SystemExit)) and result.exit_code in (0, 1):
        return "accepted", ""
    if error is not None and not isinstance(error, SystemExit):
        return "crashed", f"{' '.join(args)[:120]!r}: {type(error).__name__}: {error}"
    lines = [text for text in output.splitlines() if text.strip()]
    errors = [text for text in lines if text.lower().startswith("error")]
    boxed = any(text.startswith("╭─ Error") for text in lines)  # typer's own usage error
    if result.exit_code == 2 and (len(errors) == 1 or boxed):
        boxed_text = " ".join(text.strip("│ ") for text in lines if text.startswith("│"))
        return "rejected", boxed_text if boxed else errors[0]
    return "crashed", f"{' '.join(args)[:120]!r}: unclear error (exit {result.exit_code}): {output[-300:]!r}"


# -- every kind, for the harness -------------------------------------------------------------------

Kinds = dict[str, tuple[st.SearchStrategy[Any], Callable[[Any], tuple[Outcome, str]]]]


def all_kinds(folder: Path) -> Kinds:
    """Every input kind: its strategy and its outcome (writing into ``folder``); builds the originals
    (a plan, a transcript and a small run: about half a minute)."""
    case = houseworld_case()
    run = results_original()
    transcript = transcript_original()
    return {
        "scenario file": (scenario_inputs(builtin_scenarios()), lambda item: scenario_outcome(item, folder)),
        "plan file": (plan_texts(case.data), lambda text: plan_outcome(text, case, folder)),
        "transcript (--replay)": (json_texts(transcript), lambda text: transcript_outcome(text, folder)),
        "recording (replay:FILE)": (
            json_texts(recording_original(transcript)), lambda text: replay_outcome(text, folder)
        ),
        "scripted answers": (script_inputs(), lambda item: script_outcome(item, folder)),
        "dataset file": (dataset_texts(dataset_original()), lambda text: dataset_outcome(text, folder)),
        "config TOML": (config_texts(), lambda text: config_outcome(text, folder)),
        "results (report)": (run_inputs(run), lambda item: results_outcome(item, folder)),
        "CLI values": (command_lines(), lambda line: cli_outcome(line, folder, case.data)),
    }
