"""``autotamp plan``: an instruction and a scenario in, a verified plan out (the AutoTAMP loop)."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import typer
from rich.console import Console
from rich.markup import escape

from autotamp.llm import ChatBackend, LLMError, Recorder, UsageLedger, make_backend, with_constrain
from autotamp.translate.loop import ABLATIONS, LoopResult, LoopSettings, Step, StepObserver, run_loop
from autotamp.cli.solve import (
    MARGIN_HELP,
    OBJECTIVE_HELP,
    margin_option,
    objective_option,
    seconds,
    with_endpoints,
)
from autotamp.translate.offline import MAX_INSTRUCTION_CHARS, translate
from autotamp.translate.transcript import (
    TranscriptError,
    build_transcript,
    load_transcript,
    plan_file,
    replay_backend,
    save_transcript,
    settings_of,
)
from autotamp.planner.build import Objective
from autotamp.world.model import Scenario

__all__ = ["plan_command"]

MODEL_ENV = "AUTOTAMP_MODEL"
_MARK = {True: "[green]ok[/]", False: "[red]x[/]"}


def _fail(console: Console, message: str, code: int = 2) -> typer.Exit:
    console.print(f"[red]error:[/] {escape(message)}")
    return typer.Exit(code)


def _load(scenario: str) -> Scenario:
    from autotamp.world.files import load_scenario

    return load_scenario(scenario)


def _planner(time_limit: float, margin: float, objective: Objective) -> Any:
    from autotamp.planner import SolveOptions, plan

    options = SolveOptions(time_limit=time_limit, margin=margin, objective=objective)
    return lambda scenario, formula: plan(scenario, formula, options)


def _step_line(index: int, step: Step, previous_stl: str) -> str:
    """One line per step; the STL is shown only where it changed."""
    text = f" [cyan]{escape(step.stl)}[/]" if step.stl and step.stl != previous_stl else ""
    detail = escape(step.detail if len(step.detail) <= 160 else step.detail[:157] + "...")
    return f"{index:>2}. {step.stage:<10} {_MARK[step.ok]}{text}  [dim]{detail} ({step.seconds:.2f} s)[/]"


def _printer(console: Console) -> StepObserver:
    """Prints each step as it happens (the translate step names the words the translator skipped),
    and what each checked formula says in plain English, for the user to check before the plan comes."""
    shown: list[Step] = []

    def show(step: Step) -> None:
        previous = next((done.stl for done in reversed(shown) if done.stl), "")
        shown.append(step)
        console.print(_step_line(len(shown), step, previous))
        if step.understood_as is not None:
            console.print(f"    [bold]understood as:[/] {escape(step.understood_as)}")

    return show


def _summary(console: Console, result: LoopResult) -> None:
    plan_result = result.plan_result
    if plan_result is not None and plan_result.plan is not None:
        finish = ", ".join(f"{tr.agent} {tr.end_time:.2f} s" for tr in plan_result.plan)
        robustness = "n/a" if plan_result.robustness is None else f"{plan_result.robustness:.3f}"
        console.print(
            f"plan: {plan_result.status}, finish {finish}, robustness {robustness}, "
            f"verified {'yes' if plan_result.verified else 'NO'} ({plan_result.solver.segments} segments, "
            f"{plan_result.solver.time_s:.2f} s)"
        )
    colour = "green" if result.succeeded else "red"
    console.print(f"[{colour}]{result.outcome}[/]: {escape(result.message)}")


def _write_outputs(out: Path, scenario: Scenario, instruction: str, result: LoopResult, transcript: dict[str, Any],
                   console: Console) -> None:
    out.mkdir(parents=True, exist_ok=True)
    save_transcript(transcript, out / "transcript.json")
    written = [out / "transcript.json"]
    plan_result = result.plan_result
    document = plan_file(instruction, result)
    if plan_result is not None and document is not None:
        (out / "plan.json").write_text(json.dumps(document, indent=2) + "\n")
        written.append(out / "plan.json")
        if plan_result.plan is not None:
            from autotamp.viz import plot_plan, save_figure

            save_figure(plot_plan(scenario, plan_result.plan).figure, out / "plan.png")
            written.append(out / "plan.png")
    console.print("wrote " + ", ".join(str(p) for p in written))


def plan_command(
    instruction: str = typer.Argument("", help="The task in plain words (omit with --replay)."),
    scenario: str = typer.Option("", "--scenario", "-s", help="Built-in scenario name or a scenario file."),
    model: str = typer.Option("", "--model", "-m", help=f"LLM, e.g. openai:gpt-4o or openai:qwen2.5@http://127.0.0.1:8000/v1 (or ${MODEL_ENV})."),
    translator: str = typer.Option("auto", "--translator", help="llm, offline, or auto (llm when a model is configured)."),
    ablation: str = typer.Option("full", "--ablation", help=f"Correction stages: {', '.join(ABLATIONS)}."),
    out: Path = typer.Option(Path("out"), "--out", "-o", help="Folder for plan.json, transcript.json and plan.png."),
    replay: Path | None = typer.Option(None, "--replay", help="Repeat a run exactly from its transcript.json, with no LLM."),
    time_limit: float = typer.Option(60.0, "--time-limit", help="Planner seconds per planning call."),
    start: list[str] = typer.Option([], "--start", metavar="[AGENT=]X,Y", help="Start of an agent (repeat for several agents)."),  # noqa: B008
    goal: list[str] = typer.Option([], "--goal", metavar="[AGENT=]X,Y", help="Hard end point of an agent (repeat for several agents)."),  # noqa: B008
    margin: str | None = typer.Option(None, "--margin", metavar="M", help=MARGIN_HELP),
    objective: str = typer.Option("time", "--objective", metavar="time|robustness", help=OBJECTIVE_HELP),
    no_cache: bool = typer.Option(False, "--no-cache", help="Ask the model again even for cached requests."),
    constrain: str | None = typer.Option(None, "--constrain", help="Decode STL answers under the STL grammar: grammar, schema or none (default: grammar where the model's kind takes one, none for hosted models)."),
) -> None:
    """Translate INSTRUCTION to STL, check and correct it, plan, verify, and save the run."""
    console = Console(highlight=False)
    seconds(time_limit, "--time-limit")
    kept, goal_of_search = margin_option(margin), objective_option(objective)
    recorded: dict[str, Any] | None = None
    backend: ChatBackend | None
    recorder, ledger = Recorder(), UsageLedger()
    try:
        if replay is not None:
            recorded = load_transcript(replay)
            instruction, scenario = recorded["instruction"], recorded["scenario"]
            translator, model = recorded["translator"], recorded.get("model") or ""
            settings = settings_of(recorded)
        else:
            settings = LoopSettings.ablation(ablation)
        if not instruction.strip() or not scenario:
            raise _fail(console, "give an INSTRUCTION and --scenario NAME (or --replay transcript.json)")
        if len(instruction) > MAX_INSTRUCTION_CHARS:
            raise _fail(console, f"the instruction has {len(instruction):,} characters, more than "
                        f"{MAX_INSTRUCTION_CHARS:,}; shorten it to the task itself")
        model = model or ("" if replay is not None else os.environ.get(MODEL_ENV, ""))
        if translator == "auto":
            translator = "llm" if model else "offline"
        if translator not in ("llm", "offline"):
            raise _fail(console, f"--translator {translator!r}: choose llm, offline or auto")
        if translator == "llm" and not model:
            raise _fail(console, f"--translator llm needs a model: pass --model KIND:NAME or set {MODEL_ENV}")
        world = with_endpoints(_load(scenario), start, goal)
        if recorded is not None:
            backend = replay_backend(recorded) if model else None
        else:
            if constrain is not None and not model:
                raise _fail(console, "--constrain needs a model: pass --model KIND:NAME")
            model = with_constrain(model, constrain) if model else model
            backend = make_backend(model, cache=not no_cache, observers=(recorder, ledger)) if model else None
    except (ValueError, LLMError, TranscriptError) as error:
        raise _fail(console, str(error)) from None

    if backend is None and translator == "offline":
        console.print("[dim]no model configured: offline translator, no semantic check[/]")
    result = run_loop(
        instruction,
        world,
        _planner(time_limit, kept, goal_of_search),
        backend=backend,
        offline=translate if translator == "offline" else None,
        settings=settings,
        on_step=_printer(console),
    )
    _summary(console, result)

    if recorded is not None:
        same = (result.outcome, result.stl) == (recorded.get("outcome"), recorded.get("stl"))
        if not same:
            raise _fail(console, f"replay differs from the recording: {result.outcome} {result.stl!r} vs "
                        f"{recorded.get('outcome')} {recorded.get('stl')!r}", code=1)
        console.print("[green]replay matches the recorded run[/]")
        raise typer.Exit(0)

    transcript = build_transcript(
        instruction=instruction, scenario=scenario, model=model or None, translator=translator,
        settings=settings, result=result, exchanges=recorder.exchanges, ledger=ledger,
        plan=None if result.plan_result is None else result.plan_result.to_json(),
    )
    if model:
        console.print(f"[dim]LLM: {ledger.summary()}[/]")
    _write_outputs(out, world, instruction, result, transcript, console)
    raise typer.Exit(0 if result.succeeded else 1)
