"""``autotamp dataset build --jobs N`` plans in the run's worker processes, which never outlive it.

The slow test starts a real build with two workers, waits until both are on a case, kills the main
process with SIGKILL and watches ``/proc`` (as ``test_eval_stop.py`` does for ``autotamp eval``).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from process_tree import descendants
from test_eval_stop import GONE_WITHIN_S, _gone_after

from autotamp.evaluate.dataset import generate_cases
from autotamp.evaluate.limits import LimitOptions, compute_limits, needs_limit

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")


def test_limits_found_in_worker_processes_are_those_found_in_process() -> None:
    keyed = {case.limit_key: case for case in generate_cases() if needs_limit(case) and case.scenario == "houseworld2"}
    cases = list(keyed.values())[:3]
    options = LimitOptions(time_limit=30)
    heard: list[str] = []
    in_workers = compute_limits(cases, {}, options, jobs=2, progress=lambda key, limit: heard.append(key))
    assert in_workers == compute_limits(cases, {}, options, jobs=1)
    assert sorted(heard) == sorted(case.limit_key for case in cases)
    assert not _pool_workers_below(os.getpid())  # the workers left with the build


def _pool_workers_below(pid: int) -> set[int]:
    """The worker processes (of :class:`WorkerPool`) below ``pid``."""
    found = set()
    for child in descendants(pid):
        try:
            if b"autotamp.evaluate.workers" in Path(f"/proc/{child}/cmdline").read_bytes():
                found.add(child)
        except OSError:
            continue
    return found


def _workers_on_a_case(build: subprocess.Popen[bytes], timeout: float = 120.0) -> set[int]:
    """The build's worker pids once both are up and have had a moment to start planning."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and build.poll() is None:
        below = descendants(build.pid)
        if len(below) >= 2:
            time.sleep(3.0)  # past their imports, into the planner
            return descendants(build.pid)
        time.sleep(0.05)
    raise AssertionError(f"the build did not start its workers: {build.poll()}")


@pytest.mark.slow
def test_no_build_worker_outlives_a_main_process_killed_with_sigkill(tmp_path: Path) -> None:
    command = [sys.executable, "-m", "autotamp.cli.main", "dataset", "build", "--jobs", "2",
               "--plan-time-limit", "60", "--out", str(tmp_path / "cases.jsonl")]
    build = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    below: set[int] = set()
    try:
        below = _workers_on_a_case(build)
        sent = time.monotonic()
        os.kill(build.pid, signal.SIGKILL)
        build.wait(timeout=30)
        assert _gone_after(below, sent) < GONE_WITHIN_S
    finally:
        build.kill()
        build.wait()
        for pid in below:  # a worker that outlived its parent (the failure this test is about)
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                continue
    assert not (tmp_path / "cases.jsonl").exists()
