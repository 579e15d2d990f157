"""Running methods on cases: one case in, one result record out, in this process, worker processes or Ray.

:func:`run_case` is the unit of work (a pure function of the case, the method's name and the
settings, so any executor can run it); :func:`run_evaluation` skips what the results file already
holds, runs the rest and has the parent alone append each record as it arrives.  One run at a
time holds a directory (:mod:`autotamp.evaluate.lock`); SIGINT and SIGTERM stop it cleanly
(:class:`EvaluationStopped`), and its worker processes (:mod:`autotamp.evaluate.workers`) never
outlive it.
"""

from __future__ import annotations

import json
import math
import signal
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import closing, contextmanager
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

from autotamp.evaluate.checkers import judge, judge_missing_plan
from autotamp.evaluate.dataset import DATASET_VERSION, Case
from autotamp.evaluate.interface import Attempt, Method, Tools, planner_with
from autotamp.evaluate.lock import RunLock
from autotamp.evaluate.methods import method_named
from autotamp.evaluate.results import (
    RESULTS_NAME,
    RUN_NAME,
    ResultsError,
    ResultsWriter,
    load_results,
    read_run_file,
    record_key,
)
from autotamp.evaluate.workers import WorkerPool
from autotamp.llm import LLMError, UsageLedger, make_backend

__all__ = [
    "RECORD_VERSION",
    "STOP_SIGNALS",
    "EvaluationStopped",
    "Executor",
    "RunPlan",
    "RunSettings",
    "plan_run",
    "run_case",
    "run_evaluation",
]

RECORD_VERSION = 1
PLANS_NAME = "plans"
"""The run directory's plan cache."""
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)
"""What stops a run cleanly: finished records kept, workers ended, the resume command printed."""
Executor = Literal["local", "ray"]
Record = dict[str, Any]


@dataclass(frozen=True)
class RunSettings:
    """What every case of a run shares: the model, the planner's time per call, the NL2TL model."""

    model: str | None = None
    plan_time_limit: float = 60.0
    nl2tl_model: str | None = None
    cache: bool = True
    """Keep the language model's answers on disk (a re-run costs nothing)."""
    reuse_plans: bool = True
    """Plan each distinct (world, spec) of the run once (:mod:`autotamp.evaluate.plan_cache`)."""
    plan_cache: str | None = None
    """Where the run keeps its plans; :func:`run_evaluation` sets it to ``OUT/plans``."""

    def tools(self, ledger: UsageLedger | None = None) -> Tools:
        backend = None
        if self.model is not None:
            backend = make_backend(
                self.model,
                cache=self.cache,
                observers=(ledger,) if ledger is not None else (),
            )
        return Tools(planner_with(self.plan_time_limit, self.plan_cache), backend, self.nl2tl_model)


def _finite(value: float | None) -> float | None:
    return None if value is None or not math.isfinite(value) else float(value)


def _record(case: Case, method: Method, status: str, **fields: Any) -> Record:
    return {
        "v": RECORD_VERSION,
        "dataset": DATASET_VERSION,
        "case": case.id,
        "method": method.name,
        "suite": case.suite,
        "scenario": case.scenario,
        "task_id": case.task_id,
        "paraphrase_id": case.paraphrase_id,
        "split": case.split,
        "status": status,
        "failure": None,
        "detail": "",
        "stl": None,
        "plan": None,
        "robustness": None,
        "seconds": 0.0,
        "requests": 0,
        "prompt_tokens": 0,
        "completion_tokens": 0,
        "cost_usd": 0.0,
        "rounds": {},
        **fields,
    }


def _usage(ledger: UsageLedger) -> dict[str, Any]:
    models = ledger.by_model.values()
    return {
        "requests": sum(u.requests for u in models),
        "prompt_tokens": sum(
            u.billed.prompt_tokens + u.from_cache.prompt_tokens for u in models
        ),
        "completion_tokens": sum(
            u.billed.completion_tokens + u.from_cache.completion_tokens for u in models
        ),
        "cost_usd": round(ledger.total_cost_usd, 8),
    }


def run_case(case: Case, method_name: str, settings: RunSettings) -> Record:
    """Run one method on one case and judge its plan against the gold STL: one result record."""
    method = method_named(method_name)
    if method.single_agent_only and case.multi_agent:
        return _record(
            case,
            method,
            "not_applicable",
            detail=f"{method.name} is single-agent only (as in the paper)",
        )
    ledger = UsageLedger()
    started = time.perf_counter()
    try:
        attempt = method.run(case, case.world(), settings.tools(ledger))
    except LLMError as error:
        attempt = Attempt(None, None, "llm_error", str(error))
    except Exception as error:  # noqa: BLE001 - one broken case must not stop a two-week run
        seconds = time.perf_counter() - started
        return _record(
            case,
            method,
            "error",
            detail=f"{type(error).__name__}: {error}",
            seconds=seconds,
            **_usage(ledger),
        )
    if attempt.plan is not None:
        verdict = judge(case, attempt.plan)
    else:
        verdict = judge_missing_plan(attempt.failure or "planner_error", attempt.detail)
    plan = (
        None
        if attempt.plan is None
        else [{"name": t.agent, "waypoints": t.waypoints()} for t in attempt.plan]
    )
    return _record(
        case,
        method,
        "success" if verdict.success else "failure",
        failure=verdict.failure,
        detail=verdict.detail
        if verdict.success or attempt.plan is not None
        else attempt.detail,
        stl=attempt.stl,
        plan=plan,
        robustness=_finite(verdict.robustness),
        seconds=round(time.perf_counter() - started, 4),
        rounds=dict(attempt.rounds),
        **_usage(ledger),
    )


# -- a run --------------------------------------------------------------------------------------------


class EvaluationStopped(KeyboardInterrupt):
    """A run stopped by SIGINT or SIGTERM; every record finished before it is in the results file.

    A KeyboardInterrupt, so that no ``except Exception`` of a method or the harness swallows it.
    """

    def __init__(self, signum: int) -> None:
        self.signum = signum
        super().__init__(f"stopped by {signal.Signals(signum).name}")


@dataclass(frozen=True)
class RunPlan:
    """What a run will do: the (case, method) pairs left, the methods skipped and why."""

    todo: tuple[tuple[Case, str], ...]
    skipped: dict[str, str] = field(default_factory=dict)
    done: int = 0
    notes: tuple[str, ...] = ()
    """Warnings about the results file (a torn last line left out, and so on)."""


def _why_skipped(method: Method, settings: RunSettings) -> str | None:
    if method.needs_llm and settings.model is None:
        return "needs a language model; pass --model (e.g. openai:gpt-4o or scripted:answers.json)"
    return method.unavailable(
        Tools(planner_with(settings.plan_time_limit), None, settings.nl2tl_model)
    )


def plan_run(
    cases: Sequence[Case], methods: Sequence[Method], settings: RunSettings, out: Path
) -> RunPlan:
    """The work left for a run into ``out`` (cases already in its results file are skipped)."""
    results = load_results(out / RESULTS_NAME)
    finished = {record_key(record) for record in results.records}
    skipped = {
        m.name: why for m in methods if (why := _why_skipped(m, settings)) is not None
    }
    todo = tuple(
        (c, m.name)
        for m in methods
        if m.name not in skipped
        for c in cases
        if (c.id, m.name) not in finished
    )
    done = sum(
        1
        for m in methods
        if m.name not in skipped
        for c in cases
        if (c.id, m.name) in finished
    )
    return RunPlan(todo, skipped, done, (results.ignored,) if results.ignored else ())


def _check_run_file(out: Path, settings: RunSettings) -> None:
    """Refuse to mix runs: an out directory belongs to one model and one dataset version."""
    previous = read_run_file(out / RUN_NAME)
    if previous and (
        previous.get("model") != settings.model
        or previous.get("dataset") != DATASET_VERSION
    ):
        raise ResultsError(
            f"{out} holds a run with model {previous.get('model')} on dataset v{previous.get('dataset')}; "
            f"this run uses {settings.model} on v{DATASET_VERSION}: pass another --out"
        )


def _write_run_file(
    out: Path, settings: RunSettings, plan: RunPlan, methods: Sequence[Method]
) -> None:
    path = out / RUN_NAME
    previous = read_run_file(path)
    ran = {m.name for m in methods}
    info = {
        "dataset": DATASET_VERSION,
        "model": settings.model,
        "settings": asdict(settings),
        "methods": sorted(set(previous.get("methods", [])) | ran),
        "titles": {**previous.get("titles", {}), **{m.name: m.title for m in methods}},
        "skipped": {
            k: v for k, v in previous.get("skipped", {}).items() if k not in ran
        }
        | plan.skipped,
    }
    path.write_text(json.dumps(info, indent=2, sort_keys=True) + "\n", encoding="utf-8")


def _lost(task: tuple[Any, ...], why: str) -> Record:
    """The record of a case whose worker process died on it (the case counts as a harness error)."""
    case, method_name, _ = task
    return _record(case, method_named(method_name), "error", detail=f"{why} while running this case")


def _local(
    todo: Sequence[tuple[Case, str]],
    settings: RunSettings,
    jobs: int,
    on_workers: Callable[[tuple[int, ...]], None],
) -> Iterator[Record]:
    if jobs <= 1:
        for case, method in todo:
            yield run_case(case, method, settings)
        return
    if not todo:
        return
    with WorkerPool(run_case, min(jobs, len(todo)), _lost, on_workers) as pool:
        yield from pool.run((case, method, settings) for case, method in todo)


def _ray(
    todo: Sequence[tuple[Case, str]],
    settings: RunSettings,
    jobs: int,
    address: str | None,
) -> Iterator[Record]:
    try:
        import ray
    except ImportError:
        raise ResultsError(
            "--executor ray needs Ray; install autotamp[ray] (pip install 'ray[default]')"
        ) from None
    started = not ray.is_initialized()
    if started:
        ray.init(
            address=address,
            num_cpus=None if address else max(jobs, 1),
            include_dashboard=False,
            log_to_driver=False,
        )
    remote = ray.remote(run_case)
    pending = [remote.remote(case, method, settings) for case, method in todo]
    try:
        while pending:
            finished, pending = ray.wait(pending, num_returns=1, timeout=1.0)  # signals are handled between waits
            for ref in finished:
                yield ray.get(ref)
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)
        if started:  # a Ray instance this run started ends with it
            ray.shutdown()


def run_evaluation(
    cases: Sequence[Case],
    methods: Sequence[Method],
    settings: RunSettings,
    out: str | Path,
    *,
    jobs: int = 1,
    executor: Executor = "local",
    ray_address: str | None = None,
    on_start: Callable[[RunPlan], None] = lambda plan: None,
    on_result: Callable[[Record], None] = lambda record: None,
) -> RunPlan:
    """Run ``methods`` on ``cases`` into ``out/results.jsonl``, resuming; returns what was planned.

    Raises LLMError when the model cannot be set up, ResultsError when ``out`` holds another run or
    another process is running into it; EvaluationStopped (a KeyboardInterrupt) on SIGINT or SIGTERM,
    after the workers are ended, with every finished record kept.
    """
    out = Path(out)
    if settings.reuse_plans and settings.plan_cache is None:
        settings = replace(settings, plan_cache=str(out / PLANS_NAME))
    if settings.model is not None:
        settings.tools()  # a model that cannot be reached at all (no key, bad spec) stops the run here
    out.mkdir(parents=True, exist_ok=True)
    with RunLock(out) as lock, _stopped_by_signals():
        _check_run_file(out, settings)
        plan = plan_run(cases, methods, settings, out)
        _write_run_file(out, settings, plan, methods)
        on_start(plan)
        records = (
            _ray(plan.todo, settings, jobs, ray_address)
            if executor == "ray"
            else _local(plan.todo, settings, jobs, lock.record)
        )
        with closing(records) as stream, ResultsWriter(out / RESULTS_NAME) as writer:
            for record in stream:
                writer.write(record)
                on_result(record)
    return plan


@contextmanager
def _stopped_by_signals() -> Iterator[None]:
    """SIGINT and SIGTERM raise :class:`EvaluationStopped` here (the first one; later ones are ignored
    while the run stops).

    Only in the main thread (elsewhere signals cannot be handled); the previous handlers come back after.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    fired: list[int] = []

    def stop(signum: int, frame: object) -> None:
        if not fired:
            fired.append(signum)
            raise EvaluationStopped(signum)

    previous = {number: signal.signal(number, stop) for number in STOP_SIGNALS}
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
