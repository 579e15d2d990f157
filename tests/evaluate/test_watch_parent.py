"""``watch_parent``: a process ends soon after the process it works for is gone, parent or not.

Real processes: a stand-in "server" (a sleeping interpreter) and a watcher started beside it, so
the watched pid is not the watcher's parent (as for a job worker forked by the fork server) and
the kernel's parent-death signal plays no part; only the watchdog can end the watcher.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from autotamp.evaluate.workers import ORPHANED_EXIT

GIVE_UP_S = 15.0
"""A hang guard, not a timing target (the watchdog looks twice a second)."""

WATCHER = """\
import sys, time
from autotamp.evaluate.workers import watch_parent
watch_parent(int(sys.argv[1]))
print("watching", flush=True)
time.sleep(60)
"""


def _watcher(server: int) -> subprocess.Popen[str]:
    watcher = subprocess.Popen([sys.executable, "-c", WATCHER, str(server)], stdout=subprocess.PIPE, text=True)
    assert watcher.stdout is not None and watcher.stdout.readline() == "watching\n"
    return watcher


@pytest.mark.skipif(os.name != "posix", reason="watches other processes with os.kill(pid, 0)")
@pytest.mark.parametrize("reap", [True, False], ids=["reaped", "zombie"])
def test_a_watcher_ends_soon_after_the_process_it_watches_dies(reap: bool) -> None:
    if not reap and not Path("/proc/self/stat").exists():
        pytest.skip("a zombie is told from a live process through /proc")
    server = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        watcher = _watcher(server.pid)
        time.sleep(1.0)
        assert watcher.poll() is None  # a live server is left alone
        sent = time.monotonic()
        server.kill()
        if reap:
            server.wait()
        status = watcher.wait(GIVE_UP_S)  # a zombie server (killed, not yet reaped) counts as gone
        state = "reaped" if reap else "zombie"
        print(f"watcher gone {time.monotonic() - sent:.2f} s after its server's SIGKILL ({state})")
        assert status == ORPHANED_EXIT
    finally:
        server.kill()
        server.wait()


def test_a_process_whose_server_is_already_gone_ends_at_once() -> None:
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()
    watcher = subprocess.Popen([sys.executable, "-c", WATCHER, str(gone.pid)], stdout=subprocess.PIPE, text=True)
    stdout, _ = watcher.communicate(timeout=60)
    assert watcher.returncode == ORPHANED_EXIT and stdout == ""

