"""A run killed with SIGKILL midway resumes: every case ends up in the results exactly once."""

import json
import os
import signal
import subprocess
import sys
import time
from collections import Counter

import pytest

from autotamp.evaluate.dataset import generate_cases, select_cases

ARGS = [
    "--scenarios",
    "houseworld1,houseworld2",
    "--methods",
    "oracle",
    "--limit",
    "30",
    "--plan-time-limit",
    "20",
]


def _eval(out, **kwargs):
    command = [
        sys.executable,
        "-m",
        "autotamp.cli.main",
        "eval",
        *ARGS,
        "--out",
        str(out),
    ]
    return subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kwargs
    )


def _lines(path):
    return path.read_text().splitlines() if path.is_file() else []


@pytest.mark.slow
def test_a_killed_run_resumes_with_every_case_once(tmp_path):
    results = tmp_path / "results.jsonl"
    run = _eval(tmp_path)
    deadline = time.monotonic() + 120
    while (
        len(_lines(results)) < 5 and run.poll() is None and time.monotonic() < deadline
    ):
        time.sleep(0.02)
    os.kill(run.pid, signal.SIGKILL)
    run.wait()
    killed_at = len(_lines(results))
    assert 5 <= killed_at < 60, "the run must be killed midway"

    rerun = _eval(tmp_path)
    _, stderr = rerun.communicate(timeout=300)
    assert rerun.returncode == 0, stderr
    assert "resuming" in stderr

    records = [json.loads(line) for line in _lines(results)]
    expected = {
        c.id for c in select_cases(generate_cases(), ["houseworld1", "houseworld2"], 30)
    }
    counts = Counter(r["case"] for r in records)
    assert set(counts) == expected
    assert set(counts.values()) == {1}
