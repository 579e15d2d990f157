"""No job worker outlives its server: real signals (SIGKILL, SIGTERM) to a real server process.

A child interpreter (the "server") builds a :class:`~autotamp.serve.jobs.JobManager` with two
workers and a stand-in runner that writes its process id to the file named by the job's
instruction and then sleeps; once both workers are on a job, the test signals the child and
watches ``/proc`` until every worker and every other process below the child (the fork server)
is gone.  The bound is a hang guard; the times are printed (``-s``) for docs/reliability.md.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from process_tree import alive, descendants

from autotamp.serve.worker import JobTask

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")

GIVE_UP_S = 15.0
"""A hang guard, not a timing target: the workers are expected gone within about a second."""
SERVER = """\
import json, sys, time
sys.path[:] = json.loads(sys.argv[1])
from autotamp.serve.jobs import JobManager
from autotamp.serve.worker import JobTask
from autotamp.world.files import load_scenario
from test_serve_orphans import report_pid_and_sleep
manager = JobManager(workers=2, queue=2, runner=report_pid_and_sleep)
manager.start()
scenario = load_scenario("houseworld")
for path in sys.argv[2:]:
    manager.submit(JobTask(path, scenario, "houseworld", "offline"), "houseworld")
print("submitted", flush=True)
time.sleep(600)
"""


def report_pid_and_sleep(task: JobTask, emit: Callable[[dict[str, Any]], None]) -> dict[str, Any]:
    """A job that writes its worker's pid to the file named by its instruction, then takes ten minutes."""
    path = Path(task.instruction)
    path.with_suffix(".tmp").write_text(str(os.getpid()))
    path.with_suffix(".tmp").replace(path)
    time.sleep(600)
    raise ValueError("the job outlived the test")


def _gone_after(pids: set[int], since: float) -> float:
    """Seconds from ``since`` until none of ``pids`` is alive (fails after :data:`GIVE_UP_S`)."""
    while living := [pid for pid in pids if alive(pid)]:
        assert time.monotonic() - since < GIVE_UP_S, f"still alive {GIVE_UP_S:g} s after the signal: {living}"
        time.sleep(0.02)
    return time.monotonic() - since


def _busy_server(folder: Path) -> tuple[subprocess.Popen[str], set[int]]:
    """A server process with both workers on a job, and the workers' pids."""
    files = [folder / f"worker-{n}.pid" for n in range(2)]
    server = subprocess.Popen([sys.executable, "-c", SERVER, json.dumps(sys.path), *map(str, files)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120.0  # the fork server warms up with a real job first
    while not all(path.exists() for path in files):
        if server.poll() is not None or time.monotonic() > deadline:
            server.kill()
            _, stderr = server.communicate()
            raise AssertionError(f"the server did not start both jobs (exit {server.returncode}): {stderr}")
        time.sleep(0.05)
    return server, {int(path.read_text()) for path in files}


def _kill_survivors(server: subprocess.Popen[str], below: set[int]) -> None:
    """A failed test leaves nothing behind: SIGKILL to the server and whatever below it still lives."""
    if server.poll() is None:
        server.kill()
    for pid in below:
        if alive(pid):
            os.kill(pid, signal.SIGKILL)
    server.communicate(timeout=30)


@pytest.mark.slow
@pytest.mark.parametrize("signum", [signal.SIGKILL, signal.SIGTERM], ids=["SIGKILL", "SIGTERM"])
def test_no_job_worker_outlives_its_server(tmp_path: Path, signum: signal.Signals) -> None:
    server, workers = _busy_server(tmp_path)
    below = descendants(server.pid)
    try:
        assert len(workers) == 2 and workers <= below, (workers, below)
        sent = time.monotonic()
        os.kill(server.pid, signum)
        server.wait(timeout=30)  # reaped: the server is gone, not a zombie
        workers_s = _gone_after(workers, sent)
        all_s = _gone_after(below, sent)
        server.communicate(timeout=30)
    except BaseException:
        _kill_survivors(server, below)
        raise
    print(f"\n{signum.name}: both job workers gone {workers_s:.2f} s after the signal, "
          f"every process below the server ({len(below)}) {all_s:.2f} s")
    assert server.returncode == -signum
