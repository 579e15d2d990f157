"""Mutated inputs end in the loader's own one-line error, never a traceback or a false success.

One test per input kind (scenario and plan files, transcripts, recordings, scripted answers,
dataset files, the config file, result files, command-line values), a few hundred inputs each,
then the known crashes each loader was hardened against.
"""

from __future__ import annotations

import copy
import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from autotamp.trajectory import Plan, Trajectory
from fuzz_strategies import (
    CONFIG_ORIGINAL,
    CommandLine,
    FileInput,
    PlanCase,
    RunFiles,
    ScenarioInput,
    breaks_house_task,
    builtin_scenarios,
    cli_outcome,
    command_lines,
    config_outcome,
    config_texts,
    dataset_original,
    dataset_outcome,
    dataset_texts,
    houseworld_case,
    json_texts,
    plan_outcome,
    plan_texts,
    recording_original,
    replay_outcome,
    results_original,
    results_outcome,
    run_inputs,
    scenario_inputs,
    scenario_outcome,
    script_inputs,
    script_outcome,
    toml_text,
    transcript_original,
    transcript_outcome,
)

FUZZ = settings(
    max_examples=300, deadline=None, database=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
SLICE = settings(FUZZ, max_examples=200)
"""The CI slice of each kind hardened later (benchmarks/fuzz.py runs thousands)."""
ORIGINALS = builtin_scenarios()


@pytest.fixture(scope="module")
def case() -> PlanCase:
    return houseworld_case()


@pytest.fixture(scope="module")
def transcript() -> dict[str, Any]:
    return transcript_original()


@pytest.fixture(scope="module")
def dataset() -> list[dict[str, Any]]:
    return dataset_original()


@pytest.fixture(scope="module")
def run() -> dict[str, Any]:
    return results_original()


@FUZZ
@given(item=scenario_inputs(ORIGINALS))
def test_mutated_scenario_files_load_or_get_one_line(item: ScenarioInput, tmp_path: Path) -> None:
    outcome, message = scenario_outcome(item, tmp_path)
    assert outcome in ("accepted", "rejected"), message


@FUZZ
@given(data=st.data())
def test_mutated_plan_files_load_or_get_one_line_and_never_verify_wrongly(
    data: st.DataObject, case: PlanCase, tmp_path: Path
) -> None:
    outcome, message = plan_outcome(data.draw(plan_texts(case.data)), case, tmp_path)
    assert outcome in ("accepted", "rejected"), message


@SLICE
@given(data=st.data())
def test_mutated_transcripts_load_or_get_one_line(data: st.DataObject, transcript: dict[str, Any], tmp_path: Path) -> None:
    outcome, message = transcript_outcome(data.draw(json_texts(transcript)), tmp_path)
    assert outcome in ("accepted", "rejected"), message


@SLICE
@given(data=st.data())
def test_mutated_recordings_replay_or_get_one_line(data: st.DataObject, transcript: dict[str, Any],
                                                   tmp_path: Path) -> None:
    outcome, message = replay_outcome(data.draw(json_texts(recording_original(transcript))), tmp_path)
    assert outcome in ("accepted", "rejected"), message


@SLICE
@given(item=script_inputs())
def test_mutated_scripts_load_or_get_one_line(item: FileInput, tmp_path: Path) -> None:
    outcome, message = script_outcome(item, tmp_path)
    assert outcome in ("accepted", "rejected"), message


@SLICE
@given(data=st.data())
def test_mutated_dataset_files_load_or_get_one_line(data: st.DataObject, dataset: list[Any], tmp_path: Path) -> None:
    outcome, message = dataset_outcome(data.draw(dataset_texts(dataset)), tmp_path)
    assert outcome in ("accepted", "rejected"), message


@SLICE
@given(text=config_texts())
def test_mutated_config_files_load_or_get_one_line(text: str, tmp_path: Path) -> None:
    outcome, message = config_outcome(text, tmp_path)
    assert outcome in ("accepted", "rejected"), message


@SLICE
@given(data=st.data())
def test_mutated_result_files_report_or_get_one_line(data: st.DataObject, run: dict[str, Any], tmp_path: Path) -> None:
    outcome, message = results_outcome(data.draw(run_inputs(run)), tmp_path)
    assert outcome in ("accepted", "rejected"), message


@SLICE
@given(line=command_lines())
def test_wild_command_line_values_get_one_line(line: CommandLine, case: PlanCase, tmp_path: Path) -> None:
    outcome, message = cli_outcome(line, tmp_path, case.data)
    assert outcome in ("accepted", "rejected"), message


def _moved(plan: Plan, row: int, values: list[float]) -> Plan:
    waypoints: list[Any] = plan.trajectories[0].waypoints()
    waypoints[row] = values
    return replace(plan, trajectories=(Trajectory.from_waypoints(plan.agents[0], waypoints),))


def test_the_independent_check_passes_the_plan_and_catches_a_skipped_kitchen(case: PlanCase) -> None:
    assert not breaks_house_task(case.plan, case.scenario)
    assert breaks_house_task(_moved(case.plan, 1, [2.16, 1.3, -1.3]), case.scenario)


@pytest.mark.parametrize(
    "edit, problem",
    [
        (lambda d: d.update(agents=[]), "status optimal needs a plan"),
        (lambda d: d.update(agents=[[0, 1]]), "agents[0]: must be an object"),
        (lambda d: d["agents"][0].update(name=3), "agents[0].name"),
        (lambda d: d["solver"].update(segments=float("inf")), "solver.segments"),
        (lambda d: d["agents"][0]["waypoints"][1].__setitem__(1, 1e308), "agents[0].waypoints[1][1]"),
        (lambda d: d.update(robustnes=1), "did you mean 'robustness'"),
    ],
)
def test_known_plan_crashes_are_one_line_errors(case: PlanCase, tmp_path: Path, edit: Any, problem: str) -> None:
    data = copy.deepcopy(case.data)
    edit(data)
    outcome, message = plan_outcome(json.dumps(data), case, tmp_path)
    assert outcome == "rejected" and problem in message and "plan.json" in message


@pytest.mark.parametrize(
    "text, problem",
    [
        ("name: a\nextends: houseworld\nregions: 1.5\n", "regions: must be a list of entries"),
        ("name: a\nextends: houseworld\nagents: true\n", "agents: must be a list of entries"),
        ("name: a\nextends: houseworld\nworkspace: [-1e308, 1e308, -1.5, 1.5]\n", "workspace[0]"),
        ("[" * 10_000, "nested too deeply to be a scenario file"),  # found by the web API's fuzzing
        ("name: a\nhorizon: 1" + "0" * 5000 + "\n", "not valid YAML (Exceeds the limit (4300 digits)"),
    ],
)
def test_known_scenario_crashes_are_one_line_errors(tmp_path: Path, text: str, problem: str) -> None:
    outcome, message = scenario_outcome(ScenarioInput(".yaml", text), tmp_path)
    assert outcome == "rejected" and problem in message, message


# -- the loaders hardened after the first two ----------------------------------------------------


@pytest.mark.parametrize(
    "edit, problem",
    [
        (lambda t: t["settings"].update(syntax_rounds=1.5), "settings.syntax_rounds: must be a whole number"),
        (lambda t: t["settings"].update(rounds=1), "settings: unknown key 'rounds'"),
        (lambda t: t["exchanges"]["exchanges"].append([1]), "exchanges.exchanges[2]: must be an object"),
        (lambda t: t["exchanges"]["exchanges"][0]["request"].update(temperature=float("nan")), "temperature"),
        (lambda t: t["exchanges"]["exchanges"][0]["response"].update(usage=[1]), "response.usage"),
        (lambda t: t["exchanges"]["exchanges"][1]["request"]["messages"][0].update(role="robot"), "role"),
        (lambda t: t.update(translator=3), "translator"),
    ],
)
def test_known_transcript_crashes_are_one_line_errors(transcript: dict[str, Any], tmp_path: Path, edit: Any,
                                                      problem: str) -> None:
    data = copy.deepcopy(transcript)
    edit(data)
    outcome, message = transcript_outcome(json.dumps(data), tmp_path)
    assert outcome == "rejected" and problem in message and "transcript.json" in message, message


def _exchange_edit(path: tuple[str | int, ...], value: Any) -> Any:
    """An edit of the first recorded exchange: the value at ``path`` inside it replaced."""

    def edit(recording: dict[str, Any]) -> None:
        node = recording["exchanges"][0]
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value

    return edit


@pytest.mark.parametrize(
    "edit, problem",
    [
        (lambda r: r["exchanges"].append([1]), "exchanges[2]: must be an object"),
        (lambda r: r.update(exchanges={"format": "x"}), "exchanges.exchanges: required but missing"),
        (lambda r: r.update(exchanges="all of them"), "exchanges: must be a list of exchanges"),
        (_exchange_edit(("request",), [1, 2]), "exchanges[0].request: must be a mapping"),
        (_exchange_edit(("request", "messages"), [["user", "hi"]]),
         "exchanges[0].request.messages[0]: must be an object"),
        (_exchange_edit(("request", "temperature"), "warm"), "exchanges[0].request.temperature: must be a number"),
        (_exchange_edit(("request", "constraint"), {"mode": "regex", "text": "x"}), "constraint.mode: is 'regex'"),
        (_exchange_edit(("response", "usage"), {"prompt_tokens": 1.5}), "response.usage.prompt_tokens"),
        (_exchange_edit(("response", "logprobs"), [{"token": "a", "logprob": "x"}]), "logprobs[0].logprob"),
        (_exchange_edit(("error",), "boom"), "holds both a response and an error"),
    ],
)
def test_known_recording_crashes_are_one_line_errors(transcript: dict[str, Any], tmp_path: Path, edit: Any,
                                                     problem: str) -> None:
    recording = recording_original(transcript)
    edit(recording)
    outcome, message = replay_outcome(json.dumps(recording), tmp_path)
    assert outcome == "rejected" and problem in message and "recording.json" in message, message


@pytest.mark.parametrize(
    "content, problem",
    [
        (b'{"exchanges": [', "not valid JSON (Expecting value at line 1"),
        (b"\xff\xfe{}", "not UTF-8 text"),
        (b"[" * 100_000, "not valid JSON (nested too deeply)"),
        (b"[1" + b"0" * 5000 + b"]", "not valid JSON (Exceeds the limit"),
    ],
)
def test_a_broken_recording_file_is_a_one_line_error(tmp_path: Path, content: bytes, problem: str) -> None:
    from autotamp.llm import LLMConfig, LLMError, make_backend

    path = tmp_path / "recording.json"
    path.write_bytes(content)
    with pytest.raises(LLMError) as error:
        make_backend(f"replay:{path}", config=LLMConfig(tmp_path / "config.toml"))
    message = str(error.value)
    assert problem in message and str(path) in message and "Recorder.save" in message and "\n" not in message


@pytest.mark.parametrize(
    "text, problem",
    [
        ('[{"text": "x", "usage": {"prompt_tokens": Infinity}}]', "[0].usage.prompt_tokens: must be a whole number"),
        ('[{"text": "x", "usage": [1]}]', "[0].usage: must be a mapping"),
        ('[{"text": "x", "error": "y"}]', "both text and error"),
        ('[{"text": "x", "finish": "stop"}]', "unknown key 'finish'; did you mean 'finish_reason'?"),
        ("[" * 100_000, "nested too deeply"),
    ],
)
def test_known_script_crashes_are_one_line_errors(tmp_path: Path, text: str, problem: str) -> None:
    outcome, message = script_outcome(FileInput(".json", text), tmp_path)
    assert outcome == "rejected" and problem in message and "answers.json" in message, message


def _dataset_text(lines: list[Any]) -> str:
    return "".join(json.dumps(line) + "\n" for line in lines)


@pytest.mark.parametrize(
    "edit, problem",
    [
        (lambda d: d.pop(), ":1: the header says 6 cases"),
        (lambda d: d[1].update(starts=[[float("nan"), 0.0]]), ":2: starts[0][0]: nan is not a finite number"),
        (lambda d: d[1].update(starts=[[0.0, 0.0, 0.0]]), ":2: starts[0]: 3 coordinates; the scenario is 2D"),
        (lambda d: d[1].update(goals=[]), ":2: goals: 0 points for the 1 agents"),
        (lambda d: d[1].update(scenario="nowhere"), ":2: scenario: unknown scenario"),
        (lambda d: d[1].update(gold="F[0,10] enter(attic)"), ":2: gold: not valid STL for houseworld"),
        (lambda d: d[2].update(id=d[1]["id"]), ":3: id:"),
        (lambda d: d[1].update(draw="1"), ":2: draw: must be a whole number"),
        (lambda d: d.__setitem__(1, [1, 2]), ":2: must be a JSON object"),
    ],
)
def test_known_dataset_crashes_are_one_line_errors(dataset: list[Any], tmp_path: Path, edit: Any, problem: str) -> None:
    lines = copy.deepcopy(dataset)
    edit(lines)
    outcome, message = dataset_outcome(_dataset_text(lines), tmp_path)
    assert outcome == "rejected" and problem in message and "cases.jsonl" in message, message


@pytest.mark.parametrize(
    "edit, problem",
    [
        (lambda c: c["llm"].update(timeout_s=float("inf")), "[llm] timeout_s: inf is not a finite number"),
        (lambda c: c["llm"].update(timeout_s=1e9), "[llm] timeout_s: 1000000000.0 is out of range"),
        (lambda c: c["llm"].update(cache_dir="~nosuchuser/cache"), "no such home directory"),
        (lambda c: c.update(opneai={"api_key": "x"}), "unknown key 'opneai'; did you mean 'openai'?"),
    ],
)
def test_known_config_crashes_are_one_line_errors(tmp_path: Path, edit: Any, problem: str) -> None:
    config = copy.deepcopy(CONFIG_ORIGINAL)
    edit(config)
    outcome, message = config_outcome(toml_text(config), tmp_path)
    assert outcome == "rejected" and problem in message and "config.toml" in message, message


def _run_files(run: dict[str, Any]) -> RunFiles:
    return RunFiles("".join(json.dumps(r) + "\n" for r in run["results"]), json.dumps(run["run"]))


@pytest.mark.parametrize(
    "edit, problem",
    [
        (lambda r: r["results"][0].update(seconds=None), ":1: not a result record (seconds: must be a number"),
        (lambda r: r["results"][1].update(method="../../x"), ":2: not a result record (method:"),
        (lambda r: r["results"][0].update(status="done"), "status: is 'done'"),
        (lambda r: r.update(run=[]), "run.json: must be a JSON object"),
        (lambda r: r["run"].update(skipped={"saycan": 3}), "run.json: skipped.saycan: must be a string"),
    ],
)
def test_known_result_crashes_are_one_line_errors(run: dict[str, Any], tmp_path: Path, edit: Any, problem: str) -> None:
    files = copy.deepcopy(run)
    edit(files)
    outcome, message = results_outcome(_run_files(files), tmp_path)
    assert outcome == "rejected" and problem in message, message


def test_a_garbled_last_result_line_is_left_out_not_an_error(run: dict[str, Any], tmp_path: Path) -> None:
    files = _run_files(run)
    outcome, message = results_outcome(RunFiles(files.results + '{"case": 1}\n', files.run), tmp_path)
    assert outcome == "accepted", message


@pytest.mark.parametrize(
    "args, problem",
    [
        (("solve", "--scenario", "houseworld", "--start", "nan,1"), "--start 'nan,1': X: nan is not a finite number"),
        (("solve", "--scenario", "houseworld", "--goal", "1e400,0"), "--goal '1e400,0': X: inf is not a finite"),
        (("solve", "--scenario", "houseworld", "--time-limit", "1e300"), "--time-limit: 1e+300 is out of range"),
        (("solve", "--scenario", "houseworld", "--time-limit", "nan"), "--time-limit: nan is not a finite number"),
        (("solve", "--scenario", "houseworld", "--start", "robtt=1,1"), "unknown agent 'robtt'"),
        (("eval", "--out", "{folder}/r", "--plan-time-limit", "1e300"), "--plan-time-limit: 1e+300 is out of range"),
        (("eval", "--out", "{folder}/r", "--dataset", "{folder}"), "cannot be read (IsADirectoryError)"),
        (("plan", "x" * 6000, "--scenario", "houseworld"), "the instruction has 6,000 characters"),
        (("plan", "go", "--scenario", "houseworld", "--time-limit", "inf"), "--time-limit: inf is not a finite"),
    ],
)
def test_known_command_line_values_get_one_line(case: PlanCase, tmp_path: Path, args: tuple[str, ...],
                                                problem: str) -> None:
    outcome, message = cli_outcome(CommandLine(args), tmp_path, case.data)
    assert outcome == "rejected" and problem in message, message
