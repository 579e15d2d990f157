"""Fixtures of the serve tests: an isolated LLM environment and apps on the framework's test client."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="the web extra is not installed: pip install 'autotamp[web]'")

from llm.fake_openai import isolate_llm_environment  # noqa: E402


@pytest.fixture(autouse=True)
def _isolated(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> Iterator[None]:
    isolate_llm_environment(monkeypatch, tmp_path)
    yield
