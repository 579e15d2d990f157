"""The page's timings in a real browser: page ready, and submitting the README task until its plan is drawn.

    python benchmarks/serve_page.py                 # 5 trials
    python benchmarks/serve_page.py --trials 20

Starts the app on uvicorn on 127.0.0.1 and drives headless Chromium (Debian's chromium and
chromium-driver, selenium) with the browser test's helpers (tests/serve/test_serve_browser.py).
Each trial loads the page afresh (``data-ready-ms``: navigation until the first scenario is drawn)
and submits the README's instruction on houseworld with the offline translator
(``data-plan-drawn-ms``: the click until the plan is drawn).  The target is 1 s each on a quiet
machine; the browser test checks only that the page gets there.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parents[1] / "tests"
sys.path[:0] = [str(TESTS), str(TESTS / "serve")]

from llm.fake_openai import isolate_llm_environment  # noqa: E402
from serve_helpers import README_INSTRUCTION  # noqa: E402
from test_serve_browser import chromium, live_server, load_page, plan_drawn, submit_task  # noqa: E402

TARGET_S = 1.0


def _row(name: str, seconds: list[float]) -> str:
    met = sum(1 for s in seconds if s <= TARGET_S)
    return (f"| {name} | {len(seconds)} | {statistics.median(seconds):.3f} | {max(seconds):.3f} | "
            f"{met}/{len(seconds)} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=5, help="page loads and submissions (default 5)")
    args = parser.parse_args()
    ready: list[float] = []
    drawn: list[float] = []
    with tempfile.TemporaryDirectory() as folder, pytest.MonkeyPatch.context() as monkeypatch:
        isolate_llm_environment(monkeypatch, Path(folder))
        with live_server() as url, chromium() as driver:
            for _ in range(args.trials):
                ready.append(load_page(driver, url))
                submit_task(driver, README_INSTRUCTION)
                drawn.append(plan_drawn(driver))
    print(f"| timing | trials | median (s) | max (s) | within {TARGET_S:g} s |")
    print("|---|---:|---:|---:|---:|")
    print(_row("page ready (navigation to first scenario drawn)", ready))
    print(_row("submit to plan drawn (README task, offline)", drawn))


if __name__ == "__main__":
    main()
