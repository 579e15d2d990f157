"""The results file of a run: one JSON line per finished (case, method), appended, flushed and fsynced.

Every line is on disk before the next case starts, so a crash (Ctrl-C, kill -9, power loss)
loses at most the line being written.  A torn last line is ignored when reading and cut off
before the next append, so a resumed run never glues a new record to a broken one.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Iterator, Mapping
from pathlib import Path
from typing import IO, Any, Self

__all__ = [
    "RESULTS_NAME",
    "RUN_NAME",
    "ResultsError",
    "ResultsWriter",
    "finished_keys",
    "read_results",
    "record_key",
]

RESULTS_NAME = "results.jsonl"
RUN_NAME = "run.json"

Record = dict[str, Any]


class ResultsError(ValueError):
    """A results file that cannot be read; the message names the file, the line and the fix."""


def record_key(record: Mapping[str, Any]) -> tuple[str, str]:
    """What identifies a result: (case id, method)."""
    return str(record["case"]), str(record["method"])


def _lines(path: Path) -> Iterator[tuple[int, str, bool]]:
    """(line number, text, is last) for every non-empty line of ``path``."""
    raw = path.read_bytes().decode("utf-8", errors="replace").split("\n")
    complete = raw[:-1]  # after the last newline: empty, or a torn line
    torn = raw[-1]
    rows = [(n, text) for n, text in enumerate(complete, 1) if text.strip()]
    for index, (number, text) in enumerate(rows):
        yield number, text, index == len(rows) - 1 and not torn.strip()
    if torn.strip():
        yield len(raw), torn, True


def read_results(path: str | Path) -> list[Record]:
    """Every record of a results file, the last one per (case, method); a torn last line is skipped."""
    path = Path(path)
    if not path.is_file():
        return []
    records: dict[tuple[str, str], Record] = {}
    for number, text, last in _lines(path):
        try:
            record = json.loads(text)
            key = record_key(record)
        except (json.JSONDecodeError, KeyError, TypeError):
            if last:
                continue  # written when the run was killed; that case runs again
            raise ResultsError(
                f"{path}:{number}: not a result record; remove the line or start a new --out directory"
            ) from None
        records[key] = record
    return list(records.values())


def finished_keys(path: str | Path) -> set[tuple[str, str]]:
    """The (case, method) pairs a results file already holds."""
    return {record_key(r) for r in read_results(path)}


def _cut_torn_tail(path: Path) -> None:
    """Drop bytes after the last newline (a line torn by a crash)."""
    if not path.is_file():
        return
    data = path.read_bytes()
    end = data.rfind(b"\n") + 1
    if end != len(data):
        with path.open("r+b") as handle:
            handle.truncate(end)


class ResultsWriter:
    """Appends records to a results file, each flushed and fsynced before :meth:`write` returns."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        _cut_torn_tail(self.path)
        self._handle: IO[str] = self.path.open("a", encoding="utf-8")

    def write(self, record: Mapping[str, Any]) -> None:
        self._handle.write(json.dumps(record, sort_keys=True, allow_nan=False) + "\n")
        self._handle.flush()
        os.fsync(self._handle.fileno())

    def write_all(self, records: Iterable[Mapping[str, Any]]) -> None:
        for record in records:
            self.write(record)

    def close(self) -> None:
        self._handle.close()

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
