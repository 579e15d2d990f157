"""``--constrain`` on ``autotamp plan`` and ``autotamp eval``: wiring, records and one-line errors."""

from __future__ import annotations

import json

from llm.fake_openai import completion
from typer.testing import CliRunner

from autotamp.cli.main import app

GOOD = "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)"
ACCEPT = json.dumps({"matches": True, "reason": "as asked", "stl": GOOD})
TASK = "Visit the kitchen, then the bedroom, and never enter the living room."


def invoke(*args: str):
    return CliRunner().invoke(app, list(args))


def said(result) -> str:
    """The output with the console's line wrapping undone."""
    return " ".join(result.output.split())


def test_plan_sends_the_chosen_constraint_records_it_and_replays(fake_server, tmp_path):
    fake_server.plan(completion(json.dumps({"stl": GOOD})), completion(ACCEPT))
    out = tmp_path / "run"
    model = f"llamacpp:smol@{fake_server.base_url}"
    result = invoke("plan", TASK, "--scenario", "houseworld", "--model", model, "--constrain", "schema", "--out", str(out))
    assert result.exit_code == 0, result.output
    first = fake_server.received[0].body
    assert "json_schema" in first and "grammar" not in first
    transcript = json.loads((out / "transcript.json").read_text())
    assert transcript["model"] == f"{model}#constrain=schema"
    assert transcript["exchanges"]["exchanges"][0]["request"]["constraint"]["mode"] == "schema"
    replayed = invoke("plan", "--replay", str(out / "transcript.json"))
    assert replayed.exit_code == 0 and "replay matches" in replayed.output


def test_plan_without_constrain_uses_the_kind_s_default(fake_server, tmp_path):
    fake_server.plan(completion(GOOD), completion(ACCEPT))
    result = invoke("plan", TASK, "--scenario", "houseworld", "--model", f"llamacpp:smol@{fake_server.base_url}",
                    "--out", str(tmp_path / "run"))
    assert result.exit_code == 0, result.output
    assert '"kitchen"' in fake_server.received[0].body["grammar"]


def test_plan_refuses_a_constraint_the_kind_cannot_send_in_one_line(tmp_path):
    result = invoke("plan", TASK, "--scenario", "houseworld", "--model", "openai:gpt-4o@http://127.0.0.1:9/v1",
                    "--constrain", "grammar", "--out", str(tmp_path))
    assert result.exit_code == 2
    assert "the openai back end takes a schema; use --constrain none|schema" in said(result)
    bad = invoke("plan", TASK, "--scenario", "houseworld", "--constrain", "grammar", "--out", str(tmp_path))
    assert bad.exit_code == 2 and "--constrain needs a model" in said(bad)
    odd = invoke("plan", TASK, "--scenario", "houseworld", "--model", "llamacpp:m", "--constrain", "tight",
                 "--out", str(tmp_path))
    assert odd.exit_code == 2 and "constrain 'tight' is not one of grammar, schema, none" in said(odd)


def test_eval_takes_constrain_into_the_run_s_model(tmp_path):
    out = tmp_path / "eval"
    refused = invoke("eval", "--out", str(out), "--methods", "autotamp", "--scenarios", "houseworld1", "--limit", "1",
                     "--model", "ollama:m", "--constrain", "grammar")
    assert refused.exit_code == 2
    assert "the ollama back end takes a schema" in said(refused)
    missing = invoke("eval", "--out", str(out), "--methods", "autotamp", "--constrain", "none")
    assert missing.exit_code == 2 and "--constrain needs a model" in said(missing)
