"""The results file of a run: one JSON line per finished (case, method), appended, flushed and fsynced.

Every line is on disk before the next case starts, so a crash (Ctrl-C, kill -9, power loss)
loses at most the line being written.  A torn (or garbled) last line is ignored when reading,
with a note saying so, and cut off before the next append, so a resumed run never glues a new
record to a broken one.  Every line read is checked (:func:`check_record`) before the report or
the export walks it.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any, Self

from autotamp.shape import ShapeError, entries, mapping, number, optional, required, shown, text, whole

__all__ = [
    "RESULTS_NAME",
    "RUN_NAME",
    "STATUSES",
    "ResultsError",
    "ResultsFile",
    "JsonLinesWriter",
    "ResultsWriter",
    "check_record",
    "cut_broken_tail",
    "finished_keys",
    "load_results",
    "read_results",
    "read_run_file",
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


STATUSES = ("success", "failure", "error", "not_applicable")
_METHOD_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]*")
_FIX = "remove the line or start a new --out directory"


def check_record(value: object) -> Record:
    """``value`` when it is a result record: case, method and status given, every other field the
    report and export read of its type when present (absent ones read as zero or empty)."""
    record = mapping(value, "", "a JSON object (a result record)")
    text(required(record, "case"), "case", empty=False)
    method = text(required(record, "method"), "method")
    if not _METHOD_NAME.fullmatch(method):
        raise ShapeError("method", f"{shown(method)} is not a method name (letters, digits, _ . + -)")
    if required(record, "status") not in STATUSES:
        raise ShapeError("status", f"is {shown(record['status'])}; use one of {', '.join(STATUSES)}")
    for key in ("suite", "scenario", "detail"):
        optional(text)(record.get(key), key)
    for key in ("failure", "stl"):
        optional(text)(record.get(key), key)
    for key in ("seconds", "cost_usd"):
        if key in record:
            number(record[key], key, low=0.0)
    for key in ("requests", "prompt_tokens", "completion_tokens"):
        if key in record:
            whole(record[key], key)
    optional(number)(record.get("robustness"), "robustness")
    optional(entries)(record.get("plan"), "plan")
    return record


@dataclass(frozen=True)
class ResultsFile:
    """The records of a results file (the last one per case and method) and what was ignored."""

    records: tuple[Record, ...] = ()
    ignored: str = ""
    """Why the file's end was left out (a line torn or garbled by a killed run), or empty."""


def load_results(path: str | Path) -> ResultsFile:
    """Every record of a results file; bytes after the last newline (a torn line) and a garbled
    last line are left out, and said so in ``ignored``; any other broken line is a ResultsError."""
    path = Path(path)
    if not path.is_file():
        return ResultsFile()
    try:
        data = path.read_bytes()
    except OSError as problem:
        raise ResultsError(f"{path}: cannot be read ({problem.strerror}); check the file") from None
    complete, newline, torn = data.rpartition(b"\n")
    lines = complete.decode("utf-8", errors="replace").split("\n") if newline else []
    rows = [(number, line) for number, line in enumerate(lines, 1) if line.strip()]
    ignored = f"{path}:{len(lines) + 1}: the last line is cut short" if torn.strip() else ""
    records: dict[tuple[str, str], Record] = {}
    for index, (number, line) in enumerate(rows):
        try:
            record = check_record(_json(line))
        except ShapeError as problem:
            if index == len(rows) - 1 and not ignored:
                ignored = f"{path}:{number}: the last line is not a result record ({problem})"
                continue
            raise ResultsError(f"{path}:{number}: not a result record ({problem}); {_FIX}") from None
        records[record_key(record)] = record
    if ignored:
        ignored += " (written when a run was killed); that case runs again"
    return ResultsFile(tuple(records.values()), ignored)


def _json(line: str) -> object:
    try:
        return json.loads(line)
    except RecursionError:
        raise ShapeError("", "nested too deeply") from None
    except ValueError as problem:
        raise ShapeError("", f"not valid JSON: {problem.args[0] if problem.args else problem}") from None


def read_results(path: str | Path) -> list[Record]:
    """Every record of a results file, the last one per (case, method); a torn last line is skipped."""
    return list(load_results(path).records)


def finished_keys(path: str | Path) -> set[tuple[str, str]]:
    """The (case, method) pairs a results file already holds."""
    return {record_key(r) for r in read_results(path)}


def read_run_file(path: str | Path) -> dict[str, Any]:
    """A run's ``run.json`` (empty when there is none), its shape checked: model, dataset, methods,
    titles and skipped reasons."""
    path = Path(path)
    if not path.is_file():
        return {}
    try:
        info = mapping(_json(path.read_text(encoding="utf-8")), "", "a JSON object")
        optional(text)(info.get("model"), "model")
        entries(info.get("methods", []), "methods", text)
        for key in ("titles", "skipped"):
            for name, value in mapping(info.get(key, {}), key).items():
                text(value, f"{key}.{name}")
    except (OSError, UnicodeDecodeError) as problem:
        raise ResultsError(f"{path}: cannot be read ({type(problem).__name__}); check the file") from None
    except ShapeError as problem:
        raise ResultsError(f"{path}: {problem}; remove the file or start a new --out directory") from None
    return dict(info)


def cut_broken_tail(path: Path, whole: Callable[[str], bool] = lambda line: True) -> None:
    """Drop what a reader leaves out at the end of a JSON lines file: bytes after the last newline (a
    line torn by a crash) and a last line that ``whole`` says is not a complete record."""
    if not path.is_file():
        return
    data = path.read_bytes()
    end = data.rfind(b"\n") + 1
    start = data.rfind(b"\n", 0, max(end - 1, 0)) + 1
    last = data[start:end].decode("utf-8", errors="replace")
    if last.strip() and not whole(last):
        end = start
    if end != len(data):
        with path.open("r+b") as handle:
            handle.truncate(end)


def _is_record(line: str) -> bool:
    try:
        check_record(_json(line))
    except ShapeError:
        return False
    return True


class JsonLinesWriter:
    """Appends JSON objects to a file, one a line, each flushed and fsynced before :meth:`write`
    returns; a broken tail (:func:`cut_broken_tail`) is cut first, so no new line is glued to it."""

    def __init__(self, path: str | Path, whole: Callable[[str], bool] = lambda line: True, **dump_options: Any) -> None:
        """``dump_options``: how :func:`json.dumps` writes a line (``sort_keys``, ``ensure_ascii``, ...)."""
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        cut_broken_tail(self.path, whole)
        self._dump_options = dump_options
        self._handle: IO[str] = self.path.open("a", encoding="utf-8")

    def write(self, record: Mapping[str, Any]) -> None:
        self._handle.write(json.dumps(record, **self._dump_options) + "\n")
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


class ResultsWriter(JsonLinesWriter):
    """Appends records to a results file, each flushed and fsynced before :meth:`write` returns; a
    torn or garbled last line is cut first."""

    def __init__(self, path: str | Path) -> None:
        super().__init__(path, _is_record, sort_keys=True, allow_nan=False)
