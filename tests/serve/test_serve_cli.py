"""``autotamp serve`` on the command line: its options, the missing-extra message, the host warning."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from typing import Any

import pytest
import uvicorn
from typer.testing import CliRunner

from autotamp.cli.main import app as cli
from autotamp.cli.serve import WEB_EXTRA_HINT


@pytest.fixture
def started(monkeypatch: pytest.MonkeyPatch) -> list[dict[str, Any]]:
    """uvicorn.run replaced by a recorder: the command returns instead of serving."""
    calls: list[dict[str, Any]] = []
    monkeypatch.setattr(uvicorn, "run", lambda app, **options: calls.append({"app": app, **options}))
    return calls


def test_serve_listens_on_loopback_by_default(started: list[dict[str, Any]]) -> None:
    result = CliRunner().invoke(cli, ["serve", "--port", "8123", "--jobs", "3"])
    assert result.exit_code == 0, result.output
    (call,) = started
    assert (call["host"], call["port"]) == ("127.0.0.1", 8123)
    settings = call["app"].state.settings
    assert settings.jobs == 3 and settings.model is None and settings.local_only
    assert "http://127.0.0.1:8123/" in result.output and "warning" not in result.output


def test_another_host_is_served_with_a_warning(started: list[dict[str, Any]]) -> None:
    result = CliRunner().invoke(cli, ["serve", "--host", "0.0.0.0"])
    assert result.exit_code == 0, result.output
    assert "warning: listening on 0.0.0.0, not on loopback" in result.output
    assert started[0]["host"] == "0.0.0.0"


@pytest.mark.parametrize(
    ("arguments", "expected"),
    [
        (["--model", "gpt-4o"], "model 'gpt-4o': start with a back end"),
        (["--model", "openai:gpt-4o"], "no API key; set OPENAI_API_KEY"),
        (["--jobs", "0"], "--jobs must be at least 1"),
        (["--port", "0"], "choose a port between 1 and 65535"),
    ],
)
def test_wrong_options_are_one_line_errors(started: list[dict[str, Any]], arguments: list[str], expected: str) -> None:
    result = CliRunner().invoke(cli, ["serve", *arguments])
    assert result.exit_code == 2 and not started
    assert expected in result.output and len(result.output.strip().splitlines()) == 1
    assert "Traceback" not in result.output


def test_a_missing_web_extra_names_the_install_command(monkeypatch: pytest.MonkeyPatch) -> None:
    found = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "fastapi" else found(name, *a))
    result = CliRunner().invoke(cli, ["serve"])
    assert result.exit_code == 2
    assert result.output.strip() == f"error: autotamp serve needs the web extra (fastapi not installed): {WEB_EXTRA_HINT}"


def test_the_other_commands_do_not_need_the_web_extra() -> None:
    code = "import sys, autotamp.cli.main; print(sorted(m for m in ('fastapi', 'uvicorn', 'autotamp.serve') if m in sys.modules))"
    shown = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60)
    assert shown.stdout.strip() == "[]"


def test_serve_is_in_the_command_list() -> None:
    result = CliRunner().invoke(cli, ["serve", "--help"])
    assert result.exit_code == 0 and "--jobs" in result.output and "--host" in result.output
