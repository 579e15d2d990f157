"""A bounded load test of ``autotamp serve`` on the loopback address: many jobs at once, few workers.

    python benchmarks/serve_load.py                  # 50 clients at once against --jobs 2
    python benchmarks/serve_load.py --retries 20     # refused clients wait Retry-After and try again
    python benchmarks/serve_load.py --clients 1 --cancels 5   # one job alone; five cancels mid-plan

Starts ``autotamp serve`` on 127.0.0.1 (a free port; no other address is ever used), waits until it
is warm, then releases ``--clients`` threads at once; each submits the README's instruction on
houseworld with the offline translator and follows its server-sent events to the end.  A refused
submission (429) counts as refused, or, with ``--retries``, waits the Retry-After and tries again.
A monitor asks /api/health every 0.1 s throughout.  Everything has a time-out and the whole run a
deadline, after which the server is stopped: the script always ends by itself.

Prints: throughput (planned jobs per second of the run), p50/p95 latency from submitting to the
end event (of the accepted submission), how many jobs were planned, refused with 429, failed or
lost (accepted but never ended), and whether /api/health answered throughout.  With ``--clients
1`` the latency is the README job's alone (target: done within 5 s).

Then ``--cancels`` long jobs (a Chip's Challenge task, which plans for many seconds) are each
cancelled once their planner is running: the seconds from the cancel request until the job reads
``cancelled`` and its worker is stopped (target: within 3 s).  The tests check only that a
cancel gets there (tests/serve/test_serve_api.py).
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from dataclasses import dataclass
from typing import Any

HOST = "127.0.0.1"
INSTRUCTION = "Visit the kitchen, then the bedroom, and never enter the living room."
LONG_JOB = {"instruction": "Reach every goal, enter each key before its door, and never touch a wall.",
            "scenario": "chip-env1"}
"""A job whose planner runs for many seconds (to be cancelled while it plans)."""
OPENER = urllib.request.build_opener(urllib.request.ProxyHandler({}))  # loopback: never through a proxy


@dataclass(frozen=True)
class Outcome:
    """What one client saw: planned, refused (429), failed or lost; the latency of its accepted try."""

    kind: str
    latency_s: float | None = None
    tries: int = 1
    detail: str = ""


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind((HOST, 0))
        return int(probe.getsockname()[1])


def _request(url: str, body: dict[str, Any] | None = None, timeout: float = 10.0) -> tuple[int, dict[str, str], Any]:
    data = None if body is None else json.dumps(body).encode()
    request = urllib.request.Request(url, data=data, headers={"Content-Type": "application/json"})
    try:
        with OPENER.open(request, timeout=timeout) as response:
            return response.status, dict(response.headers), json.load(response)
    except urllib.error.HTTPError as error:
        return error.code, dict(error.headers), json.loads(error.read() or b"{}")


def _follow(base: str, job_id: str, timeout: float) -> str | None:
    """Read the job's event stream to its end event; the job's final status, or None if it never came."""
    request = urllib.request.Request(f"{base}/api/jobs/{job_id}/events")
    with OPENER.open(request, timeout=timeout) as stream:
        event = ""
        for raw in stream:
            line = raw.decode().rstrip("\n")
            if line.startswith("event: "):
                event = line[7:]
            elif line.startswith("data: ") and event == "end":
                return str(json.loads(line[6:])["status"])
    return None


def _client(base: str, start: threading.Barrier, retries: int, deadline: float) -> Outcome:
    start.wait()
    tries = 0
    while True:
        tries += 1
        submitted = time.perf_counter()
        try:
            status, headers, body = _request(f"{base}/api/jobs", {"instruction": INSTRUCTION, "scenario": "houseworld"})
        except OSError as error:
            return Outcome("lost", tries=tries, detail=f"submit: {error}")
        if status == 429:
            wait = float(headers.get("Retry-After", "1"))
            if tries > retries or time.monotonic() + wait > deadline:
                return Outcome("refused", tries=tries)
            time.sleep(wait)
            continue
        if status != 202:
            return Outcome("failed", tries=tries, detail=f"HTTP {status}: {body.get('detail')}")
        try:
            final = _follow(base, body["id"], timeout=max(1.0, deadline - time.monotonic()))
        except OSError as error:
            return Outcome("lost", tries=tries, detail=f"events: {error}")
        latency = time.perf_counter() - submitted
        if final is None:
            return Outcome("lost", latency, tries, "the stream ended without an end event")
        if final != "done":
            return Outcome("failed", latency, tries, final)
        _, _, view = _request(f"{base}/api/jobs/{body['id']}")
        planned = (view.get("result") or {}).get("plan") or {}
        return Outcome("planned" if planned.get("verified") else "failed", latency, tries, view.get("status", ""))


def _cancel_once(base: str, timeout: float = 60.0) -> float | None:
    """Seconds from cancelling a long job mid-plan until it reads cancelled (None: it ended first)."""
    _, _, job = _request(f"{base}/api/jobs", LONG_JOB)
    url, deadline = f"{base}/api/jobs/{job['id']}", time.monotonic() + timeout
    while time.monotonic() < deadline:
        _, _, view = _request(url)
        if view["status"] in ("done", "failed", "cancelled"):
            return None
        if any(step["stage"] == "syntax" for step in view["steps"]):  # translated and checked: now planning
            break
        time.sleep(0.01)
    asked = time.perf_counter()
    _request(f"{url}/cancel", {})
    while time.monotonic() < deadline:
        if _request(url)[2]["status"] == "cancelled":
            return time.perf_counter() - asked
        time.sleep(0.01)
    return None


def _report_cancels(base: str, count: int) -> None:
    seconds = [s for s in (_cancel_once(base) for _ in range(count)) if s is not None]
    if not seconds:
        print(f"cancel mid-plan: none of {count} jobs was still planning when cancelled")
        return
    print(f"cancel mid-plan -> cancelled: {len(seconds)} of {count} jobs; p50 {_percentile(seconds, 0.5):.3f} s, "
          f"max {max(seconds):.3f} s")


def _monitor(base: str, stop: threading.Event, seen: list[tuple[bool, float]]) -> None:
    while not stop.is_set():
        started = time.perf_counter()
        try:
            status, _, body = _request(f"{base}/api/health", timeout=5.0)
            ok = status == 200 and body.get("status") == "ok"
        except OSError:
            ok = False
        seen.append((ok, time.perf_counter() - started))
        stop.wait(0.1)


def _percentile(values: list[float], fraction: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, round(fraction * (len(ordered) - 1))))]


def _start_server(port: int, jobs: int, queue: int) -> subprocess.Popen[bytes]:
    command = [sys.executable, "-m", "autotamp.cli.main", "serve", "--host", HOST, "--port", str(port),
               "--jobs", str(jobs), "--queue", str(queue)]
    return subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            env={**os.environ, "NO_PROXY": HOST})


def _wait_ready(base: str, server: subprocess.Popen[bytes], seconds: float) -> None:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if server.poll() is not None:
            raise SystemExit(f"the server stopped: {server.stderr.read().decode() if server.stderr else ''}")
        try:
            if _request(f"{base}/api/health", timeout=1.0)[2].get("ready"):
                return
        except OSError:
            pass
        time.sleep(0.1)
    raise SystemExit(f"the server was not ready after {seconds:g} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, default=50, help="jobs submitted at once (default 50)")
    parser.add_argument("--jobs", type=int, default=2, help="the server's --jobs (default 2)")
    parser.add_argument("--queue", type=int, default=8, help="the server's --queue (default 8)")
    parser.add_argument("--retries", type=int, default=0, help="tries after a 429, honouring Retry-After (default 0)")
    parser.add_argument("--deadline", type=float, default=180.0, help="seconds for the whole run (default 180)")
    parser.add_argument("--cancels", type=int, default=0,
                        help="long jobs cancelled mid-plan after the load (default 0)")
    args = parser.parse_args()
    if not 1 <= args.clients <= 500:
        raise SystemExit("--clients: between 1 and 500")

    port = _free_port()
    base = f"http://{HOST}:{port}"
    server = _start_server(port, args.jobs, args.queue)
    try:
        _wait_ready(base, server, 60.0)
        deadline = time.monotonic() + args.deadline
        barrier = threading.Barrier(args.clients + 1)
        outcomes: list[Outcome] = []
        lock = threading.Lock()

        def run() -> None:
            outcome = _client(base, barrier, args.retries, deadline)
            with lock:
                outcomes.append(outcome)

        threads = [threading.Thread(target=run, daemon=True) for _ in range(args.clients)]
        for thread in threads:
            thread.start()
        stop, health = threading.Event(), []
        monitor = threading.Thread(target=_monitor, args=(base, stop, health), daemon=True)
        monitor.start()
        barrier.wait()
        started = time.perf_counter()
        for thread in threads:
            thread.join(timeout=max(0.0, deadline - time.monotonic()))
        wall = time.perf_counter() - started
        stop.set()
        monitor.join(timeout=10)
        if args.cancels:
            _report_cancels(base, args.cancels)
    finally:
        server.terminate()
        try:
            server.wait(timeout=15)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()

    missing = args.clients - len(outcomes)
    counts = {kind: sum(1 for o in outcomes if o.kind == kind) for kind in ("planned", "refused", "failed", "lost")}
    counts["lost"] += missing
    latencies = [o.latency_s for o in outcomes if o.kind == "planned" and o.latency_s is not None]
    answered = sum(1 for ok, _ in health if ok)
    print(f"clients {args.clients} at once; server --jobs {args.jobs} --queue {args.queue}; retries {args.retries}")
    print(f"wall {wall:.2f} s; throughput {counts['planned'] / wall:.2f} planned jobs/s")
    if latencies:
        print(f"latency submit->end (planned): p50 {_percentile(latencies, 0.5):.3f} s, "
              f"p95 {_percentile(latencies, 0.95):.3f} s, max {max(latencies):.3f} s, "
              f"mean {statistics.fmean(latencies):.3f} s")
    print(f"planned {counts['planned']}, refused 429 {counts['refused']}, failed {counts['failed']}, lost {counts['lost']}; "
          f"submissions {sum(o.tries for o in outcomes)}")
    for outcome in outcomes:
        if outcome.kind in ("failed", "lost"):
            print(f"  {outcome.kind}: {outcome.detail}")
    slowest = max((seconds for _, seconds in health), default=0.0)
    print(f"/api/health: {answered}/{len(health)} answered ok, slowest {slowest * 1000:.0f} ms; "
          f"{'answered throughout' if health and answered == len(health) else 'DID NOT answer throughout'}")
    if counts["failed"] or counts["lost"] or not health or answered != len(health):
        raise SystemExit(1)


if __name__ == "__main__":
    main()
