"""``autotamp plan`` end to end: a real OpenAI-protocol server on 127.0.0.1, transcripts, replay, secrecy."""

from __future__ import annotations

import functools
import json
from pathlib import Path

import pytest
from llm.fake_openai import FakeChatServer, completion, error, isolate_llm_environment
from typer.testing import CliRunner

from autotamp.cli import plan as plan_cli
from autotamp.cli.main import app

PLANTED_KEY = "sk-test-PLANTED-123"
GOOD = "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)"
INSTRUCTION = "Go to the kitchen, then the bedroom, and never enter the living room."
ACCEPT = json.dumps({"matches": True, "reason": "as asked", "stl": GOOD})


@pytest.fixture(autouse=True)
def _isolated(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    isolate_llm_environment(monkeypatch, tmp_path)


def run(*args: str):
    return CliRunner().invoke(app, ["plan", *args])


def everything_written(*folders: Path) -> str:
    return "\n".join(p.read_text(errors="replace") for folder in folders for p in folder.rglob("*") if p.is_file())


def test_llm_run_writes_plan_transcript_and_picture_and_replays_without_the_model(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    out = tmp_path / "run"
    with FakeChatServer() as server:
        monkeypatch.setenv("OPENAI_API_KEY", PLANTED_KEY)
        monkeypatch.setenv("OPENAI_BASE_URL", server.base_url)
        wrong = GOOD.replace("bedroom", "bed_room")
        server.plan(completion(f"```\n{wrong}\n```"), completion(GOOD), completion(ACCEPT))
        result = run(INSTRUCTION, "--scenario", "houseworld", "--model", "openai:test-model", "--out", str(out))
        assert server.calls == 3
        assert server.received[0].headers["authorization"] == f"Bearer {PLANTED_KEY}"
    assert result.exit_code == 0, result.output
    assert "unknown region 'bed_room'" in result.output and "success" in result.output

    plan = json.loads((out / "plan.json").read_text())
    assert plan["instruction"] == INSTRUCTION and plan["verified"] and plan["spec"] == GOOD
    transcript = json.loads((out / "transcript.json").read_text())
    assert [s["stage"] for s in transcript["steps"]] == ["translate", "syntax", "syntax", "plan", "semantic"]
    assert len(transcript["exchanges"]["exchanges"]) == 3
    assert transcript["usage"]["prompt_tokens"] > 0 and "autotamp" in transcript["versions"]
    assert (out / "plan.png").stat().st_size > 1000
    assert PLANTED_KEY not in result.output
    assert PLANTED_KEY not in everything_written(out, tmp_path / "llm-cache")

    replayed = run("--replay", str(out / "transcript.json"))  # the server is gone: no model at all
    assert replayed.exit_code == 0, replayed.output
    assert "replay matches the recorded run" in replayed.output


def test_llm_errors_end_in_one_clear_line(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    no_waiting = functools.partial(plan_cli.make_backend, sleep=lambda seconds: None)
    monkeypatch.setattr(plan_cli, "make_backend", no_waiting)
    with FakeChatServer() as server:
        monkeypatch.setenv("OPENAI_API_KEY", PLANTED_KEY)
        monkeypatch.setenv("OPENAI_BASE_URL", server.base_url)
        server.plan(*(error(500) for _ in range(4)))
        result = run(INSTRUCTION, "--scenario", "houseworld", "--model", "openai:test-model",
                     "--out", str(tmp_path / "o"), "--no-cache")
    assert result.exit_code == 1
    assert "llm_error" in result.output and "500" in result.output
    assert "Traceback" not in result.output and PLANTED_KEY not in result.output
    assert server.calls == 4  # every try was made, then the loop stopped cleanly


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((INSTRUCTION,), "--scenario"),
        ((INSTRUCTION, "--scenario", "nowhere"), "nowhere"),
        ((INSTRUCTION, "--scenario", "houseworld", "--translator", "llm"), "needs a model"),
        ((INSTRUCTION, "--scenario", "houseworld", "--ablation", "most"), "unknown ablation"),
        (("--replay", "missing.json"), "cannot read the transcript"),
    ],
)
def test_usage_errors_are_one_line(args: tuple[str, ...], message: str) -> None:
    result = run(*args)
    assert result.exit_code == 2
    assert message in result.output and "Traceback" not in result.output


def test_offline_run_needs_no_model_and_replays(tmp_path: Path) -> None:
    out = tmp_path / "offline"
    result = run("Visit the kitchen, then the bedroom, and never enter the living room.", "--scenario", "houseworld",
                 "--out", str(out))
    assert result.exit_code == 0, result.output
    assert "offline translator" in result.output and "success" in result.output
    transcript = json.loads((out / "transcript.json").read_text())
    assert transcript["translator"] == "offline" and transcript["exchanges"]["exchanges"] == []
    assert transcript["stl"] == GOOD.replace("[0,50]", "[0,inf]")
    understood = "Visit the cyan kitchen, then the pink bedroom; never enter the blue living room."
    assert transcript["understood_as"] == understood and transcript["skipped"] == []
    assert "understood as:" in result.output and understood in " ".join(result.output.split())
    assert json.loads((out / "plan.json").read_text())["understood_as"] == understood
    replayed = run("--replay", str(out / "transcript.json"))
    assert replayed.exit_code == 0 and "replay matches" in replayed.output


def test_offline_run_reports_the_skipped_words(tmp_path: Path) -> None:
    out = tmp_path / "skipping"
    result = run("Go to the kitchen pronto, then the bedroom.", "--scenario", "houseworld", "--out", str(out))
    assert result.exit_code == 0, result.output
    assert "skipped: 'pronto'" in result.output
    assert json.loads((out / "transcript.json").read_text())["skipped"] == ["pronto"]
    assert json.loads((out / "plan.json").read_text())["skipped"] == ["pronto"]


def test_offline_refusal_names_the_words_and_exits_1(tmp_path: Path) -> None:
    result = run("Juggle three plates in the kitchen.", "--scenario", "houseworld", "--out", str(tmp_path / "x"))
    assert result.exit_code == 1
    assert "translation_error" in result.output and "juggle" in result.output.lower()
