"""Concurrency: two runs on one ``--out``, plan-cache writers racing, a run killed during a write."""

from __future__ import annotations

import json
import multiprocessing
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from autotamp.cli.main import app
from autotamp.evaluate.lock import RunLock, read_holder
from autotamp.evaluate.plan_cache import read_entry, write_entry
from autotamp.evaluate.results import ResultsError
from autotamp.planner import PlanResult

ARGS = ["--scenarios", "houseworld1,chip", "--methods", "oracle,offline", "--plan-time-limit", "20"]


def _eval(out: Path, limit: int = 20) -> subprocess.Popen[str]:
    command = [sys.executable, "-m", "autotamp.cli.main", "eval", *ARGS, "--limit", str(limit), "--out", str(out)]
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


@pytest.mark.slow
def test_a_second_run_on_a_busy_out_is_refused_naming_the_first_and_nothing_is_written_twice(tmp_path):
    first = _eval(tmp_path, limit=300)  # far more work than the second run takes to start and be refused
    deadline = time.monotonic() + 60
    while (holder := read_holder(tmp_path / "run.lock")) is None or holder.pid != first.pid:
        assert time.monotonic() < deadline and first.poll() is None, "the first run did not take the lock"
        time.sleep(0.05)
    second = _eval(tmp_path)
    _, refusal = second.communicate(timeout=60)
    assert first.poll() is None, "the first run must still be running"
    assert second.returncode == 2, refusal
    assert f"is in use by another 'autotamp eval' (pid {first.pid}" in refusal and "pass another --out" in refusal
    assert len(refusal.strip().splitlines()) == 1 and "Traceback" not in refusal
    os.kill(first.pid, signal.SIGTERM)
    first.communicate(timeout=30)
    lines = (tmp_path / "results.jsonl").read_text().splitlines()
    records = [(json.loads(line)["case"], json.loads(line)["method"]) for line in lines]
    assert records and len(set(records)) == len(records)  # nothing written twice (each case once per method)


def test_the_lock_is_refused_while_held_and_free_after(tmp_path):
    with RunLock(tmp_path) as lock:
        lock.record((11, 12))
        holder = read_holder(tmp_path / "run.lock")
        assert holder is not None and holder.workers == (11, 12)
        with pytest.raises(ResultsError, match=r"in use by another 'autotamp eval' \(pid \d+"):
            RunLock(tmp_path).acquire()
    assert read_holder(tmp_path / "run.lock") is None
    with RunLock(tmp_path):
        pass


# -- the plan cache ------------------------------------------------------------------------------

SHARED, OWN = 25, 25


def _result(writer: int, key: int) -> PlanResult:
    return PlanResult("infeasible", f"writer {writer} key {key} " + "x" * 2000, "houseworld", "F[0,10] enter(kitchen)")


def _write_many(folder: str, writer: int) -> None:
    for key in range(SHARED):
        write_entry(Path(folder) / "ab" / f"shared{key}.json", _result(writer, key))
        write_entry(Path(folder) / "ab" / f"own{writer}-{key}.json", _result(writer, key))


def test_plan_cache_writers_racing_leave_every_entry_whole(tmp_path):
    context = multiprocessing.get_context("spawn")
    writers = [context.Process(target=_write_many, args=(str(tmp_path), w)) for w in range(4)]
    for process in writers:
        process.start()
    for process in writers:
        process.join(60)
        assert process.exitcode == 0
    files = sorted((tmp_path / "ab").iterdir())
    assert len(files) == SHARED + 4 * OWN  # no temporary file left, none lost
    for path in files:
        entry = read_entry(path)
        assert entry is not None, path.name
        writer, key = (int(word) for word in entry.message.split()[1:4:2])
        assert entry.message == _result(writer, key).message
        if path.name.startswith("own"):
            assert path.name == f"own{writer}-{key}.json"


def test_a_half_written_entry_reads_as_none_and_is_replaced(tmp_path):
    path = tmp_path / "ab" / "entry.json"
    path.parent.mkdir()
    path.write_text('{"result": {"scenario": "houseworld", "sta')
    assert read_entry(path) is None
    write_entry(path, _result(0, 0))
    assert read_entry(path) is not None


# -- a run killed while writing --------------------------------------------------------------------


def test_a_run_killed_during_a_write_resumes_with_a_warning(tmp_path):
    quick = ["eval", "--scenarios", "houseworld1", "--methods", "oracle", "--limit", "2", "--out", str(tmp_path)]
    first = CliRunner().invoke(app, quick)
    assert first.exit_code == 0, first.output
    path = tmp_path / "results.jsonl"
    lines = path.read_text().splitlines()
    path.write_text(lines[0] + "\n" + lines[1][: len(lines[1]) // 2])  # killed halfway through the second line
    again = CliRunner().invoke(app, quick)
    assert again.exit_code == 0, again.output
    output = " ".join(again.output.split())
    assert "warning:" in output and "results.jsonl:2: the last line is cut short" in output
    assert "resuming: 1 results already" in output
    records = [json.loads(line) for line in path.read_text().splitlines()]
    assert len(records) == 2 and len({r["case"] for r in records}) == 2
