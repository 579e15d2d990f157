"""Stopping a run: real signals to a real ``autotamp eval --jobs 2``; no worker outlives the run.

Each test starts the command on a small slice, waits until its two workers are on a case (their
pids are in ``OUT/run.lock``), signals the main process and then watches ``/proc``.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from process_tree import alive, descendants

from autotamp.evaluate.lock import read_holder
from autotamp.evaluate.results import read_results
from autotamp.evaluate.workers import WorkerPool

GONE_WITHIN_S = 5.0
ARGS = ["--scenarios", "houseworld1,chip", "--methods", "oracle,offline", "--limit", "6", "--jobs", "2"]

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")


def _start(out: Path) -> subprocess.Popen[str]:
    command = [sys.executable, "-m", "autotamp.cli.main", "eval", *ARGS, "--out", str(out)]
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _workers(out: Path, run: subprocess.Popen[str], results: int = 0, timeout: float = 60.0) -> tuple[int, ...]:
    """The worker pids once both are up (and ``results`` records are in)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and run.poll() is None:
        holder = read_holder(out / "run.lock")
        if holder is not None and len(holder.workers) == 2 and len(read_results(out / "results.jsonl")) >= results:
            return holder.workers
        time.sleep(0.05)
    raise AssertionError(f"the run did not start its workers: {run.poll()}")


def _gone_after(pids: set[int], since: float) -> float:
    while any(alive(pid) for pid in pids):
        assert time.monotonic() - since < 30, f"still alive: {[p for p in pids if alive(p)]}"
        time.sleep(0.05)
    return time.monotonic() - since


@pytest.mark.slow
@pytest.mark.parametrize("signum, status", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_sigterm_and_sigint_stop_the_run_keep_its_results_and_say_how_to_resume(tmp_path, signum, status):
    run = _start(tmp_path)
    workers = _workers(tmp_path, run, results=1)
    below = descendants(run.pid)
    assert set(workers) <= below
    sent = time.monotonic()
    os.kill(run.pid, signum)
    _, stderr = run.communicate(timeout=30)
    main_s = time.monotonic() - sent
    workers_s = _gone_after(below, sent)
    assert run.returncode == status, stderr
    assert main_s < GONE_WITHIN_S and workers_s < GONE_WITHIN_S, (main_s, workers_s)
    assert "Traceback" not in stderr
    kept = [json.loads(line) for line in (tmp_path / "results.jsonl").read_text().splitlines()]
    assert kept and f"{len(kept)} new results kept" in stderr
    assert f"resume with:\nautotamp eval --out {tmp_path} --scenarios houseworld1,chip --jobs 2 --limit 6" in stderr
    assert read_holder(tmp_path / "run.lock") is None  # released


@pytest.mark.slow
def test_no_worker_outlives_a_main_process_killed_with_sigkill(tmp_path):
    run = _start(tmp_path)
    _workers(tmp_path, run)
    below = descendants(run.pid)
    sent = time.monotonic()
    os.kill(run.pid, signal.SIGKILL)
    run.communicate(timeout=30)
    assert _gone_after(below, sent) < GONE_WITHIN_S


# -- the pool on its own ---------------------------------------------------------------------------


def _work(value: int) -> int:
    if value == 3:
        os._exit(9)  # a worker dying on a task (as when the kernel's OOM killer picks it)
    if value == 4:
        raise ValueError("four")
    return value * 10


def _lost(task: tuple[int], why: str) -> str:
    return f"lost {task[0]}: {why}"


def test_the_pool_answers_every_task_and_replaces_a_worker_that_died() -> None:
    seen: list[tuple[int, ...]] = []
    with WorkerPool(_work, 2, _lost, seen.append) as pool:
        results = sorted(map(str, pool.run([(n,) for n in range(6)])))
    assert results[:4] == ["0", "10", "20", "50"]
    assert results[4] == "lost 3: the worker process died (exit status 9)"
    assert results[5] == "lost 4: ValueError: four"
    assert len(seen) == 2 and len(seen[1]) == 2 and seen[0] != seen[1]
    assert not any(alive(pid) for pids in seen for pid in pids)
