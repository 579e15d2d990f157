"""The anthropic back end: a clear message without the SDK, and the Messages API against a real server."""

from __future__ import annotations

import importlib.util
import sys

import pytest
from llm.fake_openai import FakeChatServer, Reply, claude_message, error

from autotamp.llm import ChatRequest, JsonSchema, LLMError, RetryPolicy, conversation, make_backend

QUESTION = conversation(("system", "You translate to STL."), ("user", "Go to the kitchen."))
has_sdk = importlib.util.find_spec("anthropic") is not None
needs_sdk = pytest.mark.skipif(not has_sdk, reason="the optional anthropic SDK is not installed")


def claude(server: FakeChatServer, **options):
    return make_backend(
        f"anthropic:claude-test@{server.root_url}", cache=False, retry=RetryPolicy(base_delay_s=0), **options
    )


def test_without_the_sdk_the_message_says_how_to_install_it(fake_server, monkeypatch):
    monkeypatch.setitem(sys.modules, "anthropic", None)  # what an absent package looks like to import
    with pytest.raises(LLMError) as caught:
        claude(fake_server)
    assert str(caught.value) == (
        "the anthropic back end needs the anthropic package; install it with: pip install 'autotamp[anthropic]'"
    )


def test_the_official_api_needs_a_key():
    with pytest.raises(
        LLMError, match=r"anthropic:claude-x at https://api.anthropic.com: no API key; set ANTHROPIC_API_KEY"
    ):
        make_backend("anthropic:claude-x")


@needs_sdk
def test_a_claude_answer_arrives_with_the_system_prompt_apart(fake_server):
    fake_server.plan(claude_message("G !enter(door)", input_tokens=30, output_tokens=4))
    backend = claude(fake_server)
    answer = backend.complete(ChatRequest(backend.model, QUESTION))
    assert answer.text == "G !enter(door)"
    assert (answer.usage.prompt_tokens, answer.usage.completion_tokens) == (30, 4)
    assert answer.finish_reason == "stop"
    (sent,) = fake_server.received
    assert sent.path == "/v1/messages"
    assert sent.body["system"] == "You translate to STL."
    assert sent.body["messages"] == [{"role": "user", "content": "Go to the kitchen."}]
    assert sent.body["max_tokens"] == 4096


@needs_sdk
def test_claude_rate_limits_and_overload_are_retried(fake_server):
    fake_server.plan(error(429, headers={"retry-after": "0"}), error(529, "overloaded"), claude_message("ok"))
    backend = claude(fake_server)
    assert backend.complete(ChatRequest(backend.model, QUESTION)).text == "ok"
    assert fake_server.calls == 3


@needs_sdk
def test_claude_structured_output_falls_back_when_refused(fake_server):
    def refuses_format(request):
        if "output_config" in request.body:
            return error(400, "output_config: unsupported")
        return claude_message('{"stl": "F enter(kitchen)"}')

    fake_server.default = refuses_format
    backend = claude(fake_server)
    schema = JsonSchema("stl", {"type": "object"})
    assert backend.complete(ChatRequest(backend.model, QUESTION, response_format=schema)).text.startswith("{")
    assert ["output_config" in r.body for r in fake_server.received] == [True, False]
    assert "JSON schema" in fake_server.received[1].body["system"]


@needs_sdk
def test_claude_malformed_answers_are_clear(fake_server):
    fake_server.plan(Reply(body={"type": "message"}))
    backend = claude(fake_server)
    with pytest.raises(LLMError, match=r"not a Messages API answer \(no 'content'\)"):
        backend.complete(ChatRequest(backend.model, QUESTION))


@needs_sdk
def test_claude_refuses_log_probabilities_before_asking(fake_server):
    backend = claude(fake_server)
    with pytest.raises(LLMError, match="Claude does not expose log-probabilities"):
        backend.complete(ChatRequest(backend.model, QUESTION, logprobs=True))
    assert fake_server.calls == 0
