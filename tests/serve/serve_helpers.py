"""Shared by the serve tests: app clients, job runners that are slow or crash, and an SSE reader."""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from fastapi.testclient import TestClient

from autotamp.serve import ServeSettings, create_app
from autotamp.serve.worker import JobTask, Runner, run_task

README_INSTRUCTION = "Visit the kitchen, then the bedroom, and never enter the living room."
BASE_URL = "http://127.0.0.1"


@contextmanager
def serving(runner: Runner = run_task, raise_server_exceptions: bool = True, **settings: Any) -> Iterator[TestClient]:
    """A started app (workers running) on the test client, stopped afterwards; no warm-up unless asked.

    ``raise_server_exceptions=False`` lets a request that broke the server answer 500 instead of raising."""
    app = create_app(ServeSettings(**{"warm_up": False, **settings}), runner=runner)
    with TestClient(app, base_url=BASE_URL, raise_server_exceptions=raise_server_exceptions) as client:
        yield client


def slow_runner(task: JobTask, emit: Callable[[dict[str, Any]], None]) -> dict[str, Any]:
    """A job that sends one step and then takes a minute (to be cancelled or timed out)."""
    emit({"stage": "translate", "stl": "", "ok": True, "detail": "slow test job", "seconds": 0.0, "understood_as": None})
    time.sleep(60)
    raise ValueError("the slow job was not stopped")


def crash_or_run(task: JobTask, emit: Callable[[dict[str, Any]], None]) -> dict[str, Any]:
    """The real job, except that the instruction ``crash`` kills the process without a word."""
    if task.instruction == "crash":
        os._exit(3)
    return run_task(task, emit)


def submit(client: TestClient, instruction: str = README_INSTRUCTION, scenario: str = "houseworld",
           translator: str = "offline") -> dict[str, Any]:
    response = client.post("/api/jobs", json={"instruction": instruction, "scenario": scenario, "translator": translator})
    assert response.status_code == 202, response.text
    return response.json()


def sse_events(client: TestClient, job_id: str, headers: dict[str, str] | None = None) -> list[tuple[str, str, Any]]:
    """The job's server-sent events, read to the end of the stream: (id, event, data)."""
    events: list[tuple[str, str, Any]] = []
    with client.stream("GET", f"/api/jobs/{job_id}/events", headers=headers or {}) as response:
        assert response.status_code == 200
        assert response.headers["content-type"].startswith("text/event-stream")
        fields: dict[str, str] = {}
        for line in response.iter_lines():
            if not line:
                if "event" in fields:
                    events.append((fields.get("id", ""), fields["event"], json.loads(fields["data"])))
                fields = {}
            elif not line.startswith(":"):
                key, _, value = line.partition(": ")
                fields[key] = value
    return events


def wait_for(client: TestClient, job_id: str, statuses: tuple[str, ...] = ("done", "failed", "cancelled"),
             timeout: float = 30.0) -> dict[str, Any]:
    """Poll the job until its status is one of ``statuses``."""
    deadline = time.monotonic() + timeout
    while True:
        view = client.get(f"/api/jobs/{job_id}").json()
        if view["status"] in statuses or time.monotonic() > deadline:
            return view
        time.sleep(0.02)
