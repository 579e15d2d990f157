"""One run at a time per ``--out`` directory: an exclusive lock on ``OUT/run.lock`` that names its holder.

The lock is ``fcntl.flock`` on the open file, so the kernel lets go of it however the holder
ends (``kill -9`` included) and a file left behind never blocks a later run.  The file's text
says who holds it (pid, host, start) and the pids of the holder's worker processes: a second
run names the holder in its one-line refusal, and anyone may check that no worker outlives a run.
The file is emptied, not removed, on release (removing it would let two runs lock two files).
"""

from __future__ import annotations

import json
import os
import socket
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Self

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX: runs are not locked
    fcntl = None  # type: ignore[assignment]

from autotamp.evaluate.results import ResultsError

__all__ = ["LOCK_NAME", "Holder", "RunLock", "read_holder"]

LOCK_NAME = "run.lock"


@dataclass(frozen=True)
class Holder:
    """Who holds a run's lock, and its worker processes."""

    pid: int
    host: str = ""
    started: str = ""
    workers: tuple[int, ...] = ()


def read_holder(path: str | Path) -> Holder | None:
    """The holder a lock file names; None when it names nobody or cannot be read."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
        workers = tuple(int(pid) for pid in data.get("workers", ()))
        return Holder(int(data["pid"]), str(data.get("host", "")), str(data.get("started", "")), workers)
    except (OSError, ValueError, TypeError, KeyError, AttributeError):
        return None


class RunLock:
    """Holds ``directory/run.lock`` while the ``with`` block runs; ResultsError if another run has it."""

    def __init__(self, directory: str | Path) -> None:
        self.directory = Path(directory)
        self.path = self.directory / LOCK_NAME
        self._fd: int | None = None
        self._started = time.strftime("%Y-%m-%d %H:%M:%S")

    def __enter__(self) -> Self:
        self.acquire()
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()

    def acquire(self) -> None:
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        if fcntl is not None:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                os.close(fd)
                raise ResultsError(self._refusal()) from None
        self._fd = fd
        self.record(())

    def _refusal(self) -> str:
        holder = read_holder(self.path)
        who = "another process" if holder is None else f"pid {holder.pid}"
        if holder is not None and holder.host and holder.host != socket.gethostname():
            who += f" on {holder.host}"
        since = f" since {holder.started}" if holder is not None and holder.started else ""
        return (
            f"{self.directory} is in use by another 'autotamp eval' ({who}{since}); "
            "wait for it to finish or stop it, or pass another --out"
        )

    def record(self, workers: Sequence[int]) -> None:
        """Write the holder (this process) and its current worker pids into the lock file."""
        if self._fd is None:
            return
        info = {"pid": os.getpid(), "host": socket.gethostname(), "started": self._started, "workers": list(workers)}
        data = (json.dumps(info) + "\n").encode()
        os.ftruncate(self._fd, 0)
        os.pwrite(self._fd, data, 0)

    def release(self) -> None:
        if self._fd is None:
            return
        fd, self._fd = self._fd, None
        try:
            os.ftruncate(fd, 0)
        finally:
            os.close(fd)  # closing the file lets go of the lock
