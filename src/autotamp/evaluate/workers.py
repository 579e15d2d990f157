"""Worker processes for a local run: they stop when the run stops and never outlive it.

A :class:`WorkerPool` starts ``jobs`` fresh interpreters and gives each one task at a time over
its own socket pair (pickled, as ``multiprocessing`` does).  A fresh interpreter inherits none of
the parent's threads, locks or open files (the run's lock file stays the parent's alone), and
its first lines, before anything is imported, tie it to its parent:

- on Linux the kernel sends it SIGKILL when the parent dies (``prctl(PR_SET_PDEATHSIG)``), and it
  leaves at once if the parent died before that was set;
- everywhere a watchdog thread (:func:`watch_parent`) ends it once ``os.getppid()`` changes or the
  parent is no longer alive, and an idle worker sees its socket close;
- it ignores SIGINT: Ctrl-C in a terminal reaches the whole process group, and the parent decides.

:meth:`WorkerPool.stop` sends SIGTERM to every worker, waits ``grace`` seconds, then SIGKILL.
A worker that dies on a task (out of memory, killed from outside) is replaced, and its task is
answered by ``lost(task, why)`` so a long run goes on.

:func:`watch_parent` is the same tie for any worker process (``autotamp serve``'s job workers use
it too, with the server's pid, as their direct parent is the multiprocessing fork server).
"""

from __future__ import annotations

import ctypes
import importlib
import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import Any, Generic, TypeVar

__all__ = ["ORPHANED_EXIT", "WATCH_PERIOD_S", "WorkerPool", "serve", "watch_parent"]

R = TypeVar("R")
Task = tuple[Any, ...]

WATCH_PERIOD_S = 0.5
"""How often a worker's watchdog looks for its parent."""
ORPHANED_EXIT = 75
"""Exit status of a worker that found its parent gone."""

_BOOT = f"""\
import ctypes, json, os, signal, sys
parent = int(sys.argv[1])
if sys.platform.startswith("linux"):
    try:
        ctypes.CDLL(None).prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
if os.getppid() != parent:
    os._exit({ORPHANED_EXIT})
sys.path[:] = json.loads(sys.argv[4])
from autotamp.evaluate.workers import serve
serve(int(sys.argv[2]), parent, sys.argv[3])
"""
"""A worker's first lines: tied to its parent before the (slow) imports of the work."""


@dataclass(frozen=True)
class _Failed:
    """What a worker sends back when the work itself raised."""

    why: str


class _Worker:
    """One worker process, the parent's end of its socket, and the task it is on (None: idle)."""

    def __init__(self, process: subprocess.Popen[bytes], connection: Connection) -> None:
        self.process, self.connection = process, connection
        self.task: Task | None = None


def _alive(pid: int) -> bool:
    """Whether ``pid`` is still a live process; a zombie (dead, not yet reaped) counts as gone."""
    if os.name != "posix":  # pragma: no cover - os.kill(pid, 0) would end the process on Windows
        return True  # there the spawned worker's own parent is the one watched (os.getppid())
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # alive, another user's
        return True
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii", errors="replace") as file:  # Linux
            stat = file.read()
    except OSError:
        return True  # no /proc (macOS): os.kill is the whole answer
    return stat.rsplit(")", 1)[-1].split()[:1] != ["Z"]


def _die_with_parent() -> None:
    """Linux: ask the kernel for SIGKILL when this process's parent dies (``PR_SET_PDEATHSIG``).

    :data:`_BOOT` does the same before any import; this is for processes that start otherwise."""
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL(None).prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass


def _watch(parent: int, direct: int) -> None:
    while True:
        time.sleep(WATCH_PERIOD_S)
        if os.getppid() != direct or not _alive(parent):
            os._exit(ORPHANED_EXIT)


def watch_parent(parent: int) -> threading.Thread:
    """Tie this process to ``parent``: it ends (status :data:`ORPHANED_EXIT`) soon after ``parent`` is gone.

    ``parent`` is the process this one works for; it need not be the direct parent (a process
    forked by a multiprocessing fork server has the fork server as its parent, and the fork
    server lives on until its children are gone).  On Linux the kernel sends SIGKILL when the
    direct parent dies (``PR_SET_PDEATHSIG``), even while the work holds the interpreter;
    everywhere a daemon thread looks every :data:`WATCH_PERIOD_S` seconds and ends the process
    once ``os.getppid()`` is no longer what it was here (the direct parent died) or ``parent`` is
    no longer alive (POSIX).  A process whose ``parent`` is already gone ends at once.  Returns
    the (started) watchdog thread.
    """
    direct = os.getppid()
    _die_with_parent()
    if not _alive(parent):
        os._exit(ORPHANED_EXIT)
    thread = threading.Thread(target=_watch, args=(parent, direct), name="parent-watchdog", daemon=True)
    thread.start()
    return thread


def _named(name: str) -> Callable[..., Any]:
    module, _, qualified = name.partition(":")
    found: Any = importlib.import_module(module)
    for part in qualified.split("."):
        found = getattr(found, part)
    return found  # type: ignore[no-any-return]


def serve(fd: int, parent: int, work: str) -> None:
    """A worker's life (started by :data:`_BOOT`): tasks in, results out, until the socket closes or a None comes."""
    watch_parent(parent)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    connection = Connection(fd)
    function = _named(work)
    while True:
        try:
            task = connection.recv()
        except (EOFError, OSError):
            return
        if task is None:
            return
        try:
            result = function(*task)
        except Exception as error:  # noqa: BLE001 - reported to the parent as the task's outcome
            result = _Failed(f"{type(error).__name__}: {error}")
        connection.send(result)


def _death(process: subprocess.Popen[bytes]) -> str:
    """Why a worker process ended, in words."""
    try:
        code = process.wait(1.0)
    except subprocess.TimeoutExpired:
        return "the worker process stopped answering"
    if code < 0:
        return f"the worker process was killed by {signal.Signals(-code).name}"
    return f"the worker process died (exit status {code})"


class WorkerPool(Generic[R]):
    """``work(*task)`` for many tasks in ``jobs`` worker processes; use as a context manager.

    ``work`` is a module-level function (the workers import it by name); ``on_workers`` hears
    the worker pids whenever they change (the run records them); ``lost(task, why)`` answers a
    task whose worker died on it or whose work raised.
    """

    def __init__(
        self,
        work: Callable[..., R],
        jobs: int,
        lost: Callable[[Task, str], R],
        on_workers: Callable[[tuple[int, ...]], None] = lambda pids: None,
        grace: float = 2.0,
    ) -> None:
        if work.__module__ == "__main__" or "<" in work.__qualname__:
            raise ValueError(f"{work.__qualname__}: worker processes need a function they can import by name")
        self.work = f"{work.__module__}:{work.__qualname__}"
        self.jobs, self.lost, self.on_workers, self.grace = max(jobs, 1), lost, on_workers, grace
        self._workers: list[_Worker] = []

    def __enter__(self) -> WorkerPool[R]:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    @property
    def pids(self) -> tuple[int, ...]:
        return tuple(w.process.pid for w in self._workers)

    def run(self, tasks: Iterable[Task]) -> Iterator[R]:
        """The results of every task, each as soon as it is finished (not in task order)."""
        queue = iter(tasks)
        while len(self._workers) < self.jobs:
            self._workers.append(self._start())
        self.on_workers(self.pids)
        for worker in self._workers:
            self._give(worker, queue)
        while busy := [w for w in self._workers if w.task is not None]:
            ready = wait([w.connection for w in busy])
            for worker in busy:
                if worker.connection not in ready:
                    continue
                task = worker.task
                assert task is not None
                try:
                    answer = worker.connection.recv()
                except (EOFError, OSError):  # the worker died on it
                    why = _death(worker.process)
                    worker = self._replace(worker)
                    result = self.lost(task, why)
                else:
                    worker.task = None
                    result = self.lost(task, answer.why) if isinstance(answer, _Failed) else answer
                yield result
                self._give(worker, queue)
        self._finish()

    def _give(self, worker: _Worker, queue: Iterator[Task]) -> None:
        task = next(queue, None)
        if task is not None:
            worker.task = task
            worker.connection.send(task)

    def _start(self) -> _Worker:
        mine, theirs = socket.socketpair()
        try:
            process = subprocess.Popen(
                [sys.executable, "-c", _BOOT, str(os.getpid()), str(theirs.fileno()), self.work, json.dumps(sys.path)],
                pass_fds=(theirs.fileno(),),
                stdin=subprocess.DEVNULL,
            )
        finally:
            theirs.close()
        return _Worker(process, Connection(mine.detach()))

    def _replace(self, dead: _Worker) -> _Worker:
        """A fresh worker in the place of ``dead``."""
        fresh = self._start()
        dead.connection.close()
        self._workers[self._workers.index(dead)] = fresh
        self.on_workers(self.pids)
        return fresh

    def _finish(self) -> None:
        """Every task done: ask the workers to leave, then make sure they did."""
        for worker in self._workers:
            try:
                worker.connection.send(None)
            except OSError:
                pass
        deadline = time.monotonic() + self.grace
        for worker in self._workers:
            try:
                worker.process.wait(max(deadline - time.monotonic(), 0.0))
            except subprocess.TimeoutExpired:
                pass
        self.stop()

    def stop(self) -> None:
        """End every worker now: SIGTERM, ``grace`` seconds, then SIGKILL."""
        workers, self._workers = self._workers, []
        for worker in workers:
            if worker.process.poll() is None:
                worker.process.terminate()
        deadline = time.monotonic() + self.grace
        for worker in workers:
            try:
                worker.process.wait(max(deadline - time.monotonic(), 0.0))
            except subprocess.TimeoutExpired:
                worker.process.kill()
                worker.process.wait()
            worker.connection.close()
