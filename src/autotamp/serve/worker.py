"""The worker side: the AutoTAMP loop on one job's instruction, its steps sent as they happen.

The server keeps ``--jobs`` worker processes (:func:`serve_jobs`), each running one job at a
time: it receives a :class:`JobTask`, sends ``("step", dict)`` messages while the loop runs and one
``("result", dict)`` or ``("error", str)`` at the end.  A job that is cancelled, runs past its
time-out or crashes takes its process with it; the server starts another.  A worker never
outlives its server by more than about a second, however the server ends (SIGKILL included):
it watches the server's pid with :func:`autotamp.evaluate.workers.watch_parent`, as the
evaluation's workers do.  :func:`run_task` is the same work in the calling process (tests, scripts).
"""

from __future__ import annotations

import signal
import time
from collections.abc import Callable
from dataclasses import dataclass
from multiprocessing.connection import Connection
from typing import Any, Literal

from autotamp.evaluate.workers import watch_parent
from autotamp.llm import LLMError, Recorder, UsageLedger, make_backend
from autotamp.llm.errors import one_line
from autotamp.planner import SolveOptions, plan
from autotamp.planner.result import PlanResult
from autotamp.stl.ast import Formula
from autotamp.stl.states import state_sequence
from autotamp.translate.loop import LoopResult, LoopSettings, run_loop
from autotamp.translate.offline import translate
from autotamp.translate.transcript import build_transcript, plan_file
from autotamp.world.model import Scenario

__all__ = ["Translator", "JobTask", "Runner", "run_task", "serve_jobs", "states_data"]

Translator = Literal["offline", "llm"]
MIN_PLANNER_CALL = 0.5
"""Seconds a planning call gets even when the job's planner time is spent (it then times out cleanly)."""


@dataclass(frozen=True)
class JobTask:
    """What one job runs: the instruction, the world, the translator and the planner time."""

    instruction: str
    scenario: Scenario
    source: str
    """The scenario's name in the transcript (a built-in's name or the uploaded file's)."""
    translator: Translator
    model: str | None = None
    planner_time: float = 30.0
    cache: bool = True


class _BudgetedPlanner:
    """The planner on the job's planner time: each call gets what the calls before it left."""

    def __init__(self, seconds: float) -> None:
        self._left = seconds

    def __call__(self, scenario: Scenario, formula: Formula) -> PlanResult:
        started = time.perf_counter()
        seconds = max(self._left, MIN_PLANNER_CALL)
        options = SolveOptions(time_limit=seconds, diagnosis_time_limit=min(seconds, 30.0))
        try:
            return plan(scenario, formula, options)
        finally:
            self._left -= time.perf_counter() - started


def states_data(result: LoopResult, scenario: Scenario) -> dict[str, list[dict[str, Any]]]:
    """Each robot's state sequence (regions it is in, from when) of the run's plan; empty without one."""
    plan_result = result.plan_result
    if plan_result is None or plan_result.plan is None:
        return {}
    return {
        agent: [{"start": state.start, "regions": list(state.regions)} for state in states]
        for agent, states in state_sequence(plan_result.plan, scenario).items()
    }


def run_task(task: JobTask, emit: Callable[[dict[str, Any]], None] = lambda step: None) -> dict[str, Any]:
    """Run the loop; ``emit`` sees each step. Returns the summary, plan.json, transcript.json and states."""
    recorder, ledger = Recorder(), UsageLedger()
    backend = None
    if task.translator == "llm":
        if not task.model:
            raise LLMError("this server has no model; start it with --model KIND:NAME or choose the offline translator")
        backend = make_backend(task.model, cache=task.cache, observers=(recorder, ledger))
    settings = LoopSettings()
    result = run_loop(
        task.instruction,
        task.scenario,
        _BudgetedPlanner(task.planner_time),
        backend=backend,
        offline=translate if task.translator == "offline" else None,
        settings=settings,
        on_step=lambda step: emit(step.to_dict()),
    )
    plan_json = None if result.plan_result is None else result.plan_result.to_json()
    transcript = build_transcript(
        instruction=task.instruction, scenario=task.source, model=task.model if backend else None,
        translator=task.translator, settings=settings, result=result, exchanges=recorder.exchanges,
        ledger=ledger, plan=plan_json,
    )
    return {
        "outcome": result.outcome,
        "succeeded": result.succeeded,
        "message": result.message,
        "stl": result.stl,
        "understood_as": result.understood_as,
        "skipped": list(result.skipped),
        "plan": plan_file(task.instruction, result),
        "states": states_data(result, task.scenario),
        "usage": ledger.summary() if backend else None,
        "transcript": transcript,
    }


Runner = Callable[[JobTask, Callable[[dict[str, Any]], None]], dict[str, Any]]
"""What a worker does with a task: :func:`run_task`, or a stand-in (tests)."""


def serve_jobs(conn: Connection, runner: Runner = run_task, server: int | None = None) -> None:
    """A worker process: say ``("ready", None)``, then run each task that comes over ``conn`` until None.

    ``server`` is the server's pid: the worker ends soon after that process is gone (its own parent
    is the fork server, which is not the one to watch)."""
    if server is not None:
        watch_parent(server)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the server's to handle: it stops the workers
    conn.send(("ready", None))
    while True:
        try:
            task = conn.recv()
        except (EOFError, OSError):
            return
        if task is None:
            return
        try:
            conn.send(("result", runner(task, lambda step: conn.send(("step", step)))))
        except (LLMError, ValueError) as error:
            conn.send(("error", one_line(str(error))))
        except Exception as error:  # noqa: BLE001 - the job fails with a reason; the worker goes on
            conn.send(("error", f"internal error ({type(error).__name__}): {one_line(str(error))}"))
