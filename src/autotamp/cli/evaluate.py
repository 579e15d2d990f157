"""``autotamp eval``, ``autotamp report`` and ``autotamp dataset build|export``: the paper's evaluation.

``eval`` runs methods on the dataset's cases into ``--out DIR/results.jsonl`` (resuming), with a
progress bar; ``report DIR`` writes the tables; ``dataset build`` computes the cases' time limits
into the versioned dataset file; ``dataset export`` writes each case's STL and trajectory.
Usage errors are one line on stderr with exit status 2.  SIGINT or SIGTERM stops ``eval`` within
a moment: the finished results stay, the workers end, and the command that resumes is printed
(exit status 130 or 143).
"""

from __future__ import annotations

import shlex
import signal
from pathlib import Path
from typing import Annotated, NoReturn

import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

__all__ = ["dataset_app", "eval_command", "report_command"]


def _usage_error(message: str) -> NoReturn:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(2)


def _resume_command(context: typer.Context) -> str:
    """The command line that resumes this ``eval`` run: every option given a value other than its default."""
    words = ["autotamp", context.info_name or "eval"]
    for param in context.command.params:
        value = context.params.get(param.name or "")
        if param.param_type_name != "option" or value is None or value == param.default:
            continue
        if getattr(param, "is_flag", False):
            words += (param.opts if value else param.secondary_opts)[:1]
            continue
        for item in value if isinstance(value, list | tuple) else [value]:
            words += [param.opts[0], str(item)]
    return shlex.join(words)


def _names(value: str) -> list[str]:
    return [name.strip() for name in value.split(",") if name.strip()]


def eval_command(
    context: typer.Context,
    out: Annotated[
        Path,
        typer.Option(
            "--out",
            help="Run directory: results.jsonl (appended, resumable) and run.json.",
        ),
    ],
    scenarios: Annotated[
        str,
        typer.Option(
            help="Comma-separated suites: houseworld1,houseworld2,chip,overcooked,rover,wall."
        ),
    ] = "",
    methods: Annotated[
        str,
        typer.Option(help="Comma-separated methods or groups (autotamp, baselines)."),
    ] = "oracle,offline",
    model: Annotated[
        str | None,
        typer.Option(
            help="Language model: openai:gpt-4o, anthropic:..., scripted:FILE, replay:FILE."
        ),
    ] = None,
    jobs: Annotated[
        int,
        typer.Option(
            min=1, help="Worker processes (local) or CPUs of a local Ray instance."
        ),
    ] = 1,
    executor: Annotated[str, typer.Option(help="local or ray.")] = "local",
    ray_address: Annotated[
        str | None,
        typer.Option(help="Address of a running Ray cluster (with --executor ray)."),
    ] = None,
    limit: Annotated[
        int | None,
        typer.Option(
            min=1, help="At most K cases per scenario, spread over its cases."
        ),
    ] = None,
    plan_time_limit: Annotated[
        float, typer.Option(min=0.1, help="Planner seconds per call.")
    ] = 60.0,
    nl2tl_model: Annotated[
        str | None,
        typer.Option(help="Local seq2seq model directory for the nl2tl method."),
    ] = None,
    dataset: Annotated[
        Path | None, typer.Option(help="A dataset file (default: the built-in one).")
    ] = None,
    constrain: Annotated[
        str | None,
        typer.Option(help="Decode STL answers under the STL grammar: grammar, schema or none (default: the model kind's)."),
    ] = None,
) -> None:
    """Run methods on the evaluation cases; a re-run resumes where the last one stopped."""
    from autotamp.cli.solve import seconds
    from autotamp.evaluate.dataset import (
        DatasetError,
        load_cases,
        select_cases,
        suite_named,
    )
    from autotamp.evaluate.methods import expand_methods
    from autotamp.evaluate.results import RESULTS_NAME, ResultsError, finished_keys
    from autotamp.evaluate.runner import RunPlan, RunSettings, run_evaluation
    from autotamp.llm import LLMError, with_constrain

    if executor not in ("local", "ray"):
        _usage_error(f"--executor {executor!r}: choose local or ray")
    seconds(plan_time_limit, "--plan-time-limit")
    try:
        chosen = expand_methods(_names(methods))
        for name in _names(scenarios):
            suite_named(name)
        cases = select_cases(load_cases(dataset), _names(scenarios), limit)
    except (DatasetError, ValueError) as error:
        _usage_error(str(error))
    if not chosen:
        _usage_error(
            "--methods needs at least one method, e.g. --methods oracle,offline"
        )
    if constrain is not None:
        if model is None:
            _usage_error("--constrain needs a model: pass --model KIND:NAME")
        try:
            model = with_constrain(model, constrain)
        except LLMError as error:
            _usage_error(str(error))
    console = Console(stderr=True)
    settings = RunSettings(
        model=model, plan_time_limit=plan_time_limit, nl2tl_model=nl2tl_model
    )
    progress = Progress(
        TextColumn("[bold]eval"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[rate]}"),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        console=console,
        transient=False,
    )
    tally = {"done": 0, "ok": 0, "before": 0}
    task = progress.add_task("eval", total=None, rate="")

    def started(plan: RunPlan) -> None:
        tally["before"] = plan.done
        for note in plan.notes:
            console.print(f"[yellow]warning:[/] {escape(note)}", soft_wrap=True)
        for name, why in plan.skipped.items():
            console.print(f"[yellow]skipped[/] {name}: {why}")
        if plan.done:
            console.print(
                f"resuming: {plan.done} results already in {out / RESULTS_NAME}"
            )
        progress.update(task, total=len(plan.todo))
        progress.start()  # only now: a run refused (another holds --out) shows no bar

    def finished(record: dict[str, object]) -> None:
        tally["done"] += 1
        tally["ok"] += record["status"] == "success"
        progress.update(
            task,
            advance=1,
            rate=f"success {tally['ok']}/{tally['done']} ({100 * tally['ok'] / tally['done']:.0f}%)",
        )

    try:
        try:
            run_evaluation(
                cases,
                chosen,
                settings,
                out,
                jobs=jobs,
                executor=executor,  # type: ignore[arg-type]
                ray_address=ray_address,
                on_start=started,
                on_result=finished,
            )
        finally:
            progress.stop()
    except (ResultsError, LLMError) as error:
        _usage_error(str(error))
    except KeyboardInterrupt as stop:
        signum = getattr(stop, "signum", signal.SIGINT)
        kept = finished_keys(out / RESULTS_NAME)
        console.print(
            f"stopped by {signal.Signals(signum).name}: {len(kept) - tally['before']} new results kept in "
            f"{out / RESULTS_NAME} ({len(kept)} in all); resume with:",
            soft_wrap=True,
        )
        console.print(escape(_resume_command(context)), soft_wrap=True, highlight=False)
        raise typer.Exit(128 + signum) from None
    console.print(
        f"done: {tally['ok']}/{tally['done']} new cases succeeded; tables: autotamp report {out}"
    )


def report_command(
    run: Annotated[
        Path, typer.Argument(help="The --out directory of an 'autotamp eval' run.")
    ],
    out: Annotated[
        Path | None,
        typer.Option(help="Where the report files go (default: RUN/report)."),
    ] = None,
) -> None:
    """Success tables (Tables I and II) as Markdown, CSV and LaTeX; failures; time, tokens, cost; a chart."""
    from autotamp.evaluate.report import load_summary, markdown, write_report
    from autotamp.evaluate.results import ResultsError

    try:
        files = write_report(run, out)
        text = markdown(load_summary(run))
    except (OSError, ResultsError) as error:
        _usage_error(str(error))
    typer.echo(text)
    typer.echo(
        f"wrote {', '.join(sorted(p.name for p in files.values()))} to {next(iter(files.values())).parent}"
    )


dataset_app = typer.Typer(
    help="The evaluation dataset: build its time limits, export a run's cases.",
    no_args_is_help=True,
)


@dataset_app.command("build")
def dataset_build_command(
    out: Annotated[
        Path | None,
        typer.Option(
            help="Dataset file to write (default: the package's cases-v<N>.jsonl)."
        ),
    ] = None,
    jobs: Annotated[
        int, typer.Option(min=1, help="Worker processes for the planner.")
    ] = 1,
    plan_time_limit: Annotated[
        float, typer.Option(min=0.1, help="Planner seconds per time limit.")
    ] = 120.0,
    retry_unavailable: Annotated[
        bool,
        typer.Option(
            help="Plan again the limits an earlier build found no gold plan for."
        ),
    ] = False,
) -> None:
    """Generate every case and compute the hard time limits (gold plan at 0.8 x vmax); reuse known ones."""
    from autotamp.cli.solve import seconds
    from autotamp.evaluate.build import build_dataset
    from autotamp.evaluate.limits import LimitOptions

    seconds(plan_time_limit, "--plan-time-limit")
    console = Console(stderr=True)

    def show(key: str, limit: tuple[float | None, str]) -> None:
        console.print(
            f"{key}: {limit[0] if limit[0] is not None else '-'} ({limit[1]})"
        )

    path, cases = build_dataset(
        out,
        LimitOptions(time_limit=plan_time_limit, retry_unavailable=retry_unavailable),
        jobs,
        show,
    )
    limited = sum(1 for c in cases if c.time_limit is not None)
    typer.echo(f"wrote {len(cases)} cases ({limited} with a hard time limit) to {path}")


@dataset_app.command("export")
def dataset_export_command(
    out: Annotated[Path, typer.Argument(help="Directory to write the cases into.")],
    results: Annotated[
        Path,
        typer.Option(
            "--results", help="The --out directory of an 'autotamp eval' run."
        ),
    ],
    dataset: Annotated[
        Path | None,
        typer.Option(help="The dataset file the run used (default: the built-in one)."),
    ] = None,
) -> None:
    """Write each case of a run with its generated STL and trajectory (one JSON file per case and method)."""
    from autotamp.evaluate.dataset import DatasetError, load_cases
    from autotamp.evaluate.export import export_run
    from autotamp.evaluate.results import RESULTS_NAME, ResultsError

    if not (results / RESULTS_NAME).is_file():
        _usage_error(
            f"no {RESULTS_NAME} in {results}; give the --out directory of an 'autotamp eval' run"
        )
    try:
        written = export_run(results, out, load_cases(dataset))
    except (FileNotFoundError, DatasetError, ResultsError) as error:
        _usage_error(str(error))
    typer.echo(f"wrote {written} cases to {out}")
