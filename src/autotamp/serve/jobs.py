"""Jobs: a bounded queue, a fixed number of worker processes, live steps, cancellation, time-outs.

Each of the ``workers`` slots has a thread and a worker process (:func:`autotamp.serve.worker.serve_jobs`),
forked from a forkserver that has the library loaded and warmed up (:mod:`autotamp.serve.preload`).
The thread takes the next queued job, hands it to its process, collects the steps it sends, and
stops the process when the job is cancelled, runs past its time-out or the process dies; the
slot then starts a fresh process.  Each worker process watches the server's pid and ends soon
after the server does, however it ends (SIGKILL included).  Finished jobs are kept (bounded) for
their downloads.
Everything a job sends is passed through the API-key redaction before anyone can read it.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import secrets
import threading
import time
from collections import OrderedDict, deque
from collections.abc import Iterable
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from multiprocessing.process import BaseProcess
from typing import Any, Literal

from autotamp.llm.errors import Secret, redact
from autotamp.serve.worker import JobTask, Runner, run_task, serve_jobs

__all__ = ["JobStatus", "Event", "JobView", "QueueFull", "UnknownJob", "JobManager", "scrub", "PRELOAD"]

JobStatus = Literal["queued", "running", "done", "failed", "cancelled"]
FINISHED: frozenset[str] = frozenset({"done", "failed", "cancelled"})
PRELOAD = ["autotamp.serve.preload"]
"""Imported once by the forkserver: every worker process starts with the library loaded and warm."""
JOBS_PER_PROCESS = 200
"""A worker process is replaced after this many jobs (whatever a long run accumulates goes with it)."""
_POLL_S = 0.05
_STOP_GRACE_S = 2.0
_START_TIMEOUT_S = 120.0


def scrub(value: Any, secrets_: Iterable[Secret]) -> Any:
    """``value`` (JSON data) with every string passed through :func:`autotamp.llm.errors.redact`."""
    known = tuple(secrets_)
    if isinstance(value, str):
        return redact(value, known)
    if isinstance(value, dict):
        return {key: scrub(item, known) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [scrub(item, known) for item in value]
    return value


class QueueFull(Exception):
    """Every worker is busy and the queue is full; ``retry_after`` is a guess in whole seconds."""

    def __init__(self, message: str, retry_after: int) -> None:
        super().__init__(message)
        self.retry_after = retry_after


class UnknownJob(KeyError):
    """No job of that id (never made, or forgotten)."""


@dataclass(frozen=True)
class Event:
    """One thing that happened to a job, numbered from 0: ``status``, ``step`` or ``end``."""

    index: int
    kind: Literal["status", "step", "end"]
    data: dict[str, Any]


@dataclass(frozen=True)
class JobView:
    """A job as the API shows it at one moment."""

    id: str
    status: JobStatus
    instruction: str
    scenario: str
    translator: str
    created: float
    started: float | None
    finished: float | None
    steps: tuple[dict[str, Any], ...]
    result: dict[str, Any] | None
    error: str | None
    position: int | None
    """Place in the queue (0: next), while queued."""

    def to_dict(self) -> dict[str, Any]:
        """The API's JSON (the transcript is left out: it is a download of its own)."""
        result = None if self.result is None else {k: v for k, v in self.result.items() if k != "transcript"}
        seconds = None if self.started is None or self.finished is None else round(self.finished - self.started, 6)
        return {
            "id": self.id, "status": self.status, "instruction": self.instruction, "scenario": self.scenario,
            "translator": self.translator, "created": self.created, "started": self.started,
            "finished": self.finished, "seconds": seconds, "steps": list(self.steps), "result": result,
            "error": self.error, "position": self.position,
        }


@dataclass
class _Job:
    """A job's changing state; only :class:`JobManager` touches it, under its lock."""

    id: str
    task: JobTask
    scenario_id: str
    created: float = field(default_factory=time.time)
    status: JobStatus = "queued"
    started: float | None = None
    finished: float | None = None
    events: list[Event] = field(default_factory=list)
    steps: list[dict[str, Any]] = field(default_factory=list)
    result: dict[str, Any] | None = None
    error: str | None = None
    cancel: bool = False


class _Process:
    """One slot's worker process, started on demand and replaced when stopped."""

    def __init__(self, context: Any, runner: Runner, name: str) -> None:
        self._context, self._runner, self._name = context, runner, name
        self._process: BaseProcess | None = None
        self.conn: Connection | None = None
        self.jobs = 0

    def ready(self) -> Connection:
        """The connection to a live worker process (started now if need be)."""
        if self._process is not None and self._process.is_alive() and self.jobs < JOBS_PER_PROCESS:
            assert self.conn is not None
            return self.conn
        self.stop(_STOP_GRACE_S)
        ours, theirs = self._context.Pipe(duplex=True)
        process = self._context.Process(target=serve_jobs, args=(theirs, self._runner, os.getpid()), name=self._name,
                                        daemon=True)
        process.start()
        theirs.close()
        self._process, self.conn, self.jobs = process, ours, 0
        if not ours.poll(_START_TIMEOUT_S) or ours.recv() != ("ready", None):
            self.stop(0.0)
            raise OSError(f"the worker process did not start within {_START_TIMEOUT_S:g} s")
        return ours

    def stop(self, grace: float) -> None:
        """End the process: ask it to leave and give it ``grace`` seconds, then terminate, then kill."""
        conn, process, self.conn, self._process = self.conn, self._process, None, None
        if conn is not None:
            try:
                if grace > 0:
                    conn.send(None)
            except OSError:
                pass
            conn.close()
        if process is None:
            return
        process.join(timeout=grace)
        if process.exitcode is None:
            process.terminate()
            process.join(timeout=_STOP_GRACE_S)
        if process.exitcode is None:
            process.kill()
            process.join()

    def join(self, timeout: float) -> int | None:
        """Wait up to ``timeout`` seconds for the process to end by itself; its exit code, or None."""
        if self._process is None:
            return None
        self._process.join(timeout=timeout)
        return self._process.exitcode


class JobManager:
    """Runs jobs on ``workers`` processes with at most ``queue`` waiting; see the module docstring."""

    def __init__(
        self,
        *,
        workers: int = 2,
        queue: int = 8,
        job_timeout: float = 300.0,
        keep: int = 200,
        secrets_: Iterable[Secret] = (),
        runner: Runner = run_task,
    ) -> None:
        self._workers, self._queue_size, self._timeout, self._keep = workers, queue, job_timeout, keep
        self._secrets = tuple(secrets_)
        if "forkserver" in multiprocessing.get_all_start_methods():
            context: Any = multiprocessing.get_context("forkserver")
            context.set_forkserver_preload(PRELOAD)
        else:  # pragma: no cover - Windows: each worker process imports the library itself
            context = multiprocessing.get_context("spawn")
        self._processes = [_Process(context, runner, f"autotamp-worker-{n}") for n in range(workers)]
        self._lock = threading.Condition()
        self._jobs: OrderedDict[str, _Job] = OrderedDict()
        self._pending: deque[str] = deque()
        self._durations: deque[float] = deque(maxlen=20)
        self._threads: list[threading.Thread] = []
        self._started = 0
        self._closing = False

    # -- life cycle --------------------------------------------------------------------------------
    def start(self) -> None:
        """Start the slots; each starts its worker process at once, so the first job need not wait."""
        for number, process in enumerate(self._processes):
            thread = threading.Thread(target=self._work, args=(process,), name=f"autotamp-slot-{number}", daemon=True)
            thread.start()
            self._threads.append(thread)

    @property
    def warm(self) -> bool:
        """Whether every worker process has started once (jobs start at once from now on)."""
        with self._lock:
            return self._started >= self._workers

    def close(self) -> None:
        """Cancel every job, stop the slots and their processes."""
        with self._lock:
            self._closing = True
            for job in self._jobs.values():
                job.cancel = True
            self._lock.notify_all()
        for thread in self._threads:
            thread.join(timeout=10)

    # -- the API's side ----------------------------------------------------------------------------
    def submit(self, task: JobTask, scenario_id: str) -> JobView:
        """Queue a job; :class:`QueueFull` when every worker is busy and the queue is full."""
        with self._lock:
            running = sum(1 for job in self._jobs.values() if job.status == "running")
            if running + len(self._pending) >= self._workers + self._queue_size:
                raise QueueFull(
                    f"the server is busy ({running} jobs running, {len(self._pending)} waiting); try again shortly",
                    self._retry_after(),
                )
            job = _Job(secrets.token_hex(8), task, scenario_id)
            self._jobs[job.id] = job
            self._pending.append(job.id)
            self._add(job, "status", {"status": "queued"})
            self._forget_old()
            self._lock.notify_all()
            return self._view(job)

    def get(self, job_id: str) -> JobView:
        with self._lock:
            return self._view(self._job(job_id))

    def events(self, job_id: str, after: int = -1) -> tuple[list[Event], bool]:
        """The job's events numbered above ``after``, and whether the job has ended."""
        with self._lock:
            job = self._job(job_id)
            return job.events[after + 1:], job.status in FINISHED

    def transcript(self, job_id: str) -> dict[str, Any] | None:
        with self._lock:
            job = self._job(job_id)
            return None if job.result is None else job.result["transcript"]

    def cancel(self, job_id: str) -> JobView:
        """Cancel a queued job at once, a running one as soon as its process is stopped."""
        with self._lock:
            job = self._job(job_id)
            if job.status == "queued":
                self._pending.remove(job.id)
                self._end(job, "cancelled", error="cancelled before it started")
            elif job.status == "running":
                job.cancel = True
            return self._view(job)

    def counts(self) -> dict[str, int]:
        with self._lock:
            running = sum(1 for job in self._jobs.values() if job.status == "running")
            return {"running": running, "queued": len(self._pending), "workers": self._workers,
                    "queue": self._queue_size, "kept": len(self._jobs)}

    # -- inside ------------------------------------------------------------------------------------
    def _job(self, job_id: str) -> _Job:
        try:
            return self._jobs[job_id]
        except KeyError:
            raise UnknownJob(
                f"no job {job_id[:40]!r}; it may have been forgotten (the server keeps the latest {self._keep})"
            ) from None

    def _view(self, job: _Job) -> JobView:
        position = self._pending.index(job.id) if job.status == "queued" else None
        return JobView(job.id, job.status, job.task.instruction, job.scenario_id, job.task.translator, job.created,
                       job.started, job.finished, tuple(job.steps), job.result, job.error, position)

    def _add(self, job: _Job, kind: Literal["status", "step", "end"], data: dict[str, Any]) -> None:
        job.events.append(Event(len(job.events), kind, data))

    def _end(self, job: _Job, status: JobStatus, *, result: dict[str, Any] | None = None,
             error: str | None = None) -> None:
        job.status, job.finished = status, time.time()
        job.result = None if result is None else scrub(result, self._secrets)
        job.error = None if error is None else redact(error, self._secrets)
        if job.started is not None and status == "done":
            self._durations.append(job.finished - job.started)
        self._add(job, "end", self._view(job).to_dict())

    def _forget_old(self) -> None:
        finished = [key for key, job in self._jobs.items() if job.status in FINISHED]
        for key in finished[: max(0, len(self._jobs) - self._keep)]:
            del self._jobs[key]

    def _retry_after(self) -> int:
        typical = sum(self._durations) / len(self._durations) if self._durations else 1.0
        return int(min(60, max(1, math.ceil(typical * (len(self._pending) + 1) / self._workers))))

    def _work(self, process: _Process) -> None:
        """One slot: keep a worker process ready, run the queued jobs on it one by one."""
        try:
            process.ready()
        except OSError:
            pass  # tried again with the first job, which then fails with the reason
        with self._lock:
            self._started += 1
        try:
            while True:
                with self._lock:
                    while not self._pending and not self._closing:
                        self._lock.wait()
                    if self._closing:
                        return
                    job = self._jobs[self._pending.popleft()]
                    job.status, job.started = "running", time.time()
                    self._add(job, "status", {"status": "running"})
                status, result, error = self._run(job, process)
                with self._lock:
                    self._end(job, status, result=result, error=error)
        finally:
            process.stop(_STOP_GRACE_S)

    def _run(self, job: _Job, process: _Process) -> tuple[JobStatus, dict[str, Any] | None, str | None]:
        """Run ``job`` on the slot's process; the job's end: status, result, error."""
        try:
            conn = process.ready()
            conn.send(job.task)
        except OSError as error:
            process.stop(0.0)
            return "failed", None, f"could not start a worker process ({error}); try again"
        process.jobs += 1
        deadline = time.monotonic() + self._timeout
        while True:
            with self._lock:
                cancelled = job.cancel
            if cancelled:
                process.stop(0.0)
                return "cancelled", None, "cancelled while it ran"
            if time.monotonic() > deadline:
                process.stop(0.0)
                return "failed", None, f"stopped after {self._timeout:g} s, the job time-out"
            if not wait([conn], timeout=_POLL_S):
                continue
            try:
                kind, data = conn.recv()
            except (EOFError, OSError):
                code = process.join(_STOP_GRACE_S)
                process.stop(0.0)
                return "failed", None, f"the worker process stopped unexpectedly (exit code {code})"
            if kind == "result":
                return "done", data, None
            if kind == "error":
                return "failed", None, str(data)
            with self._lock:
                step = scrub(data, self._secrets)
                job.steps.append(step)
                self._add(job, "step", step)
