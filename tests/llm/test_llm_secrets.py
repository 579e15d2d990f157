"""A planted API key never reaches caches, transcripts, ledgers, logs or error messages."""

from __future__ import annotations

import json
import logging

import pytest
from llm.fake_openai import Reply, completion, error

from autotamp.llm import (
    ChatRequest,
    JsonSchema,
    LLMError,
    Recorder,
    RetryPolicy,
    UsageLedger,
    conversation,
    load_config,
    make_backend,
    redact,
)
from autotamp.llm.errors import Secret

PLANTED = "sk-test-PLANTED-123"
UNUSUAL = "PLANTED-no-prefix-456"  # not shaped like a key: only knowing it can redact it


def echo_key(status):
    def reply(request):
        sent = request.headers.get("authorization", "")
        return error(status, f"Incorrect API key provided: {sent.removeprefix('Bearer ')} (header {sent})")

    return reply


@pytest.mark.parametrize("key_source", ["environment", "config file"])
def test_the_key_appears_nowhere_we_write(fake_server, tmp_path, monkeypatch, caplog, key_source):
    key = PLANTED if key_source == "environment" else UNUSUAL
    if key_source == "environment":
        monkeypatch.setenv("OPENAI_API_KEY", key)
        monkeypatch.setenv("OPENAI_BASE_URL", fake_server.base_url)
    else:
        path = tmp_path / "config.toml"
        path.write_text(f'[openai]\napi_key = "{key}"\nbase_url = "{fake_server.base_url}"\n')
        path.chmod(0o644)  # also draws the permissions warning, which must not show the key
        monkeypatch.setenv("AUTOTAMP_CONFIG", str(path))
    caplog.set_level(logging.DEBUG)
    recorder, ledger = Recorder(), UsageLedger()
    cache_dir = tmp_path / "cache"
    backend = make_backend(
        "openai:test-model",
        cache_dir=cache_dir,
        retry=RetryPolicy(tries=2, base_delay_s=0),
        observers=(recorder, ledger),
    )
    fake_server.plan(
        completion("F enter(kitchen)"),
        echo_key(401),
        echo_key(500),
        echo_key(503),
        Reply(body=f"<html>your key {key}</html>"),
        echo_key(400),
        echo_key(400),
    )
    messages = []
    for n in range(5):
        schema = JsonSchema("answer", {"type": "object"}) if n == 4 else None
        request = ChatRequest(backend.model, conversation(("user", f"task {n}")), response_format=schema)
        try:
            backend.complete(request)
            backend.complete(request)  # and a cache hit
        except LLMError as failure:
            messages.append(str(failure))
    assert fake_server.received[0].headers["authorization"] == f"Bearer {key}"  # it was really used
    assert len(messages) == 4
    assert [("[redacted]" in m) for m in messages] == [True, False, True, True]
    transcript = tmp_path / "transcript.json"
    recorder.save(transcript)
    written = [p.read_text() for p in cache_dir.rglob("*") if p.is_file()] + [transcript.read_text()]
    everything = [
        *messages,
        *written,
        json.dumps(ledger.to_json()),
        caplog.text,
        repr(load_config()),
        repr(backend.__dict__),
    ]
    assert len(written) > 1
    for text in everything:
        assert key not in text


def test_a_key_is_not_sent_to_a_server_it_was_not_configured_for(fake_server, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", PLANTED)  # meant for api.openai.com
    backend = make_backend(f"openai:test-model@{fake_server.base_url}", cache=False)
    backend.complete(ChatRequest(backend.model, conversation(("user", "hi"))))
    assert fake_server.received[0].headers["authorization"] == "Bearer no-key-needed"


def test_redaction_catches_known_secrets_key_shapes_and_bearer_tokens():
    assert redact("key PLANTED-no-prefix-456 here", [Secret(UNUSUAL)]) == "key [redacted] here"
    assert redact(f"got {PLANTED}") == "got [redacted]"
    assert redact("Authorization: Bearer abcdef123456") == "Authorization: [redacted]"
    assert redact("sk-ant-api03-xyzxyzxyz and sk-proj-abc_DEF-123456") == "[redacted] and [redacted]"
    assert redact("no secrets, just sk-1 and skies") == "no secrets, just sk-1 and skies"


def test_a_secret_never_prints():
    secret = Secret(PLANTED)
    assert PLANTED not in f"{secret} {secret!r} {[secret]}"
    assert secret.reveal() == PLANTED


def test_every_llm_error_is_redacted_and_on_one_line():
    assert str(LLMError(f"server said:\n  bad key {PLANTED}")) == "server said: bad key [redacted]"
