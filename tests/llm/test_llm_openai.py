"""The openai back end through the real SDK against a real HTTP server on 127.0.0.1."""

from __future__ import annotations

import pytest
from llm.fake_openai import FakeChatServer, Reply, completion, error

from autotamp.llm import (
    ChatRequest,
    JsonSchema,
    LLMError,
    OpenAIBackend,
    RetryPolicy,
    conversation,
    make_backend,
)
from autotamp.llm.errors import Secret

FAST = RetryPolicy(tries=4, base_delay_s=0.01, max_delay_s=0.05)
QUESTION = conversation(("system", "You translate to STL."), ("user", "Go to the kitchen."))
SCHEMA = JsonSchema("stl_answer", {"type": "object", "properties": {"stl": {"type": "string"}}, "required": ["stl"]})


def backend_for(server: FakeChatServer, sleeps=None, **options):
    options.setdefault("cache", False)
    return make_backend(f"openai:test-model@{server.base_url}", retry=FAST, sleep=sleeps or (lambda s: None), **options)


def ask(backend, **fields) -> object:
    return backend.complete(ChatRequest(backend.model, QUESTION, **fields))


def test_a_normal_answer_arrives_with_text_usage_and_the_request_as_sent(fake_server):
    fake_server.plan(completion("F[0, inf] enter(kitchen)", prompt_tokens=42, completion_tokens=9))
    answer = ask(backend_for(fake_server))
    assert answer.text == "F[0, inf] enter(kitchen)"
    assert (answer.usage.prompt_tokens, answer.usage.completion_tokens) == (42, 9)
    assert answer.finish_reason == "stop" and not answer.cached and answer.latency_s >= 0
    (sent,) = fake_server.received
    assert sent.path == "/v1/chat/completions"
    assert sent.body["model"] == "test-model"
    assert sent.body["temperature"] == 0.0 and sent.body["seed"] == 0
    assert [m["role"] for m in sent.body["messages"]] == ["system", "user"]
    assert "response_format" not in sent.body


def test_a_rate_limit_is_waited_out_for_at_least_the_servers_retry_after(fake_server, sleeps):
    fake_server.plan(error(429, "slow down", headers={"Retry-After": "2"}), completion("ok"))
    answer = ask(backend_for(fake_server, sleeps))
    assert answer.text == "ok"
    assert fake_server.calls == 2
    assert sleeps.waits == [pytest.approx(2.0)]


def test_a_time_out_is_retried_and_then_succeeds(fake_server):
    fake_server.plan(Reply(body=completion("late").body, delay_s=2.0), completion("on time"))
    answer = ask(backend_for(fake_server, timeout_s=0.2))
    assert answer.text == "on time"
    assert fake_server.calls == 2


def test_time_outs_on_every_try_end_in_one_clear_line(fake_server):
    slow = Reply(body=completion("late").body, delay_s=2.0)
    fake_server.plan(slow, slow)
    backend = make_backend(
        f"openai:test-model@{fake_server.base_url}",
        cache=False,
        timeout_s=0.2,
        retry=RetryPolicy(tries=2, base_delay_s=0),
    )
    with pytest.raises(LLMError) as caught:
        ask(backend)
    assert str(caught.value) == (
        f"openai:test-model at {fake_server.base_url}: timed out (0.2 s) after 2 tries; "
        "raise the time-out or check that the server is not overloaded"
    )


def test_a_500_storm_ends_in_the_clear_message_after_the_last_try(fake_server, sleeps):
    fake_server.plan(*[error(500, "boom")] * 4)
    with pytest.raises(LLMError) as caught:
        ask(backend_for(fake_server, sleeps))
    assert str(caught.value) == (
        f"openai:test-model at {fake_server.base_url}: HTTP 500 after 4 tries; check the server or retry later"
    )
    assert caught.value.status == 500
    assert fake_server.calls == 4
    assert len(sleeps.waits) == 3
    assert sleeps.waits == sorted(sleeps.waits)  # exponential backoff grows


def test_backoff_waits_are_reproducible_from_the_seed(fake_server):
    runs = []
    for _ in range(2):
        waits: list[float] = []
        fake_server.plan(*[error(503)] * 4)
        with pytest.raises(LLMError):
            ask(backend_for(fake_server, waits.append))
        runs.append(waits)
    assert runs[0] == runs[1] and len(runs[0]) == 3


@pytest.mark.parametrize("status", [400, 401, 403, 404, 422])
def test_client_errors_other_than_429_are_not_retried(fake_server, status):
    fake_server.plan(error(status, "no such thing"))
    with pytest.raises(LLMError) as caught:
        ask(backend_for(fake_server))
    assert fake_server.calls == 1
    message = str(caught.value)
    assert message.startswith(f"openai:test-model at {fake_server.base_url}: HTTP {status}: no such thing; ")
    assert "\n" not in message


def test_the_401_message_says_where_the_key_comes_from(fake_server):
    fake_server.plan(error(401, "invalid key"))
    with pytest.raises(LLMError, match=r"check the API key \(OPENAI_API_KEY or api_key under \[openai\]"):
        ask(backend_for(fake_server))


@pytest.mark.parametrize(
    ("body", "what"),
    [
        ("<html>this is a web page</html>", "the answer is not JSON"),
        ({"id": "x", "object": "chat.completion"}, "not a chat completion (no 'choices')"),
        ({"choices": []}, "not a chat completion ('choices' is empty)"),
        ({"choices": [{"index": 0}]}, "not a chat completion (no 'message')"),
        ([1, 2, 3], "not a chat completion (expected an object around 'choices')"),
    ],
)
def test_malformed_answers_give_a_clear_error_and_no_retry(fake_server, body, what):
    fake_server.plan(Reply(body=body))
    with pytest.raises(LLMError) as caught:
        ask(backend_for(fake_server))
    assert what in str(caught.value)
    assert "base URL points to the API itself" in str(caught.value)
    assert fake_server.calls == 1


def test_an_answer_without_text_is_a_clear_error(fake_server):
    fake_server.plan(
        Reply(body={"choices": [{"message": {"role": "assistant", "content": None, "refusal": "I cannot"}}]})
    )
    with pytest.raises(LLMError, match=r"answered with no text \(it refused: I cannot\)"):
        ask(backend_for(fake_server))


def test_structured_output_is_sent_when_asked(fake_server):
    fake_server.plan(completion('{"stl": "F enter(kitchen)"}'))
    backend = backend_for(fake_server)
    assert ask(backend, response_format=SCHEMA).text == '{"stl": "F enter(kitchen)"}'
    sent = fake_server.received[0].body
    assert sent["response_format"] == {
        "type": "json_schema",
        "json_schema": {"name": "stl_answer", "schema": SCHEMA.schema, "strict": True},
    }
    assert sent["messages"][0]["content"] == "You translate to STL."


def rejects_response_format(request):
    if "response_format" in request.body:
        return error(400, "response_format json_schema is not supported by this server")
    return completion('{"stl": "F enter(kitchen)"}')


def test_a_rejected_response_format_falls_back_to_plain_text_and_is_remembered(fake_server):
    fake_server.default = rejects_response_format
    backend = backend_for(fake_server)
    first = ask(backend, response_format=SCHEMA)
    assert first.text == '{"stl": "F enter(kitchen)"}'
    assert [("response_format" in r.body) for r in fake_server.received] == [True, False]
    plain = fake_server.received[1].body["messages"]
    assert plain[0]["role"] == "system"
    assert plain[0]["content"].startswith("You translate to STL.")
    assert '"required": ["stl"]' in plain[0]["content"]  # the schema, asked for in words
    ask(backend, response_format=SCHEMA)
    assert fake_server.calls == 3  # the second request went straight to plain text
    assert "response_format" not in fake_server.received[2].body


def test_a_rejection_that_is_not_about_the_format_is_reported(fake_server):
    fake_server.default = lambda request: error(400, "context length exceeded")
    with pytest.raises(LLMError, match="HTTP 400: context length exceeded"):
        ask(backend_for(fake_server), response_format=SCHEMA)
    assert fake_server.calls == 2


def like_a_reasoning_model(request):
    """Refuses what OpenAI's o-series and gpt-5 refuse."""
    if "temperature" in request.body:
        return error(400, "Unsupported value: 'temperature' does not support 0.0 with this model.", param="temperature")
    if "max_tokens" in request.body:
        return error(400, "Unsupported parameter: 'max_tokens'. Use 'max_completion_tokens'.", param="max_tokens")
    return completion('{"stl": "F enter(kitchen)"}')


def test_options_a_reasoning_model_refuses_are_adjusted_and_remembered(fake_server, caplog):
    fake_server.default = like_a_reasoning_model
    backend = backend_for(fake_server)
    assert ask(backend, max_tokens=50, response_format=SCHEMA).text == '{"stl": "F enter(kitchen)"}'
    sent = [r.body for r in fake_server.received]
    assert len(sent) == 3
    assert "temperature" not in sent[2] and sent[2]["max_completion_tokens"] == 50
    assert all("response_format" in body for body in sent)  # the refusals were not about the schema
    assert backend.inner.structured_output is True
    assert "refuses 'temperature'; sending no temperature" in caplog.text
    ask(backend, max_tokens=50)
    assert fake_server.calls == 4  # straight through: the refusals are remembered


def test_an_option_refused_twice_is_reported_not_looped(fake_server):
    fake_server.default = lambda request: error(400, "temperature is not allowed", param="temperature")
    with pytest.raises(LLMError, match="HTTP 400: temperature is not allowed"):
        ask(backend_for(fake_server))
    assert fake_server.calls == 2


def test_log_probabilities_are_read_with_their_alternatives(fake_server):
    fake_server.plan(
        completion(
            "A",
            logprobs=[
                {
                    "token": "A",
                    "logprob": -0.1,
                    "top_logprobs": [{"token": "A", "logprob": -0.1}, {"token": "B", "logprob": -2.5}],
                }
            ],
        )
    )
    answer = ask(backend_for(fake_server), logprobs=True, top_logprobs=2)
    sent = fake_server.received[0].body
    assert sent["logprobs"] is True and sent["top_logprobs"] == 2
    assert answer.logprobs is not None
    (token,) = answer.logprobs
    assert (token.token, token.logprob) == ("A", -0.1)
    assert [(t.token, t.logprob) for t in token.top] == [("A", -0.1), ("B", -2.5)]


def test_a_server_that_is_not_there_is_retried_then_reported(fake_server, sleeps):
    url = fake_server.base_url
    fake_server.stop()
    with pytest.raises(LLMError) as caught:
        ask(make_backend(f"openai:test-model@{url}", cache=False, retry=FAST, sleep=sleeps))
    assert str(caught.value) == (
        f"openai:test-model at {url}: connection failed after 4 tries; "
        "check that the server is running and that the base URL is right"
    )


def test_the_key_is_sent_as_a_bearer_token(fake_server):
    backend = OpenAIBackend("test-model", base_url=fake_server.base_url, api_key=Secret("sk-local-123456"))
    ask(backend)
    assert fake_server.received[0].headers["authorization"] == "Bearer sk-local-123456"


def test_a_local_server_needs_no_real_key(fake_server):
    ask(backend_for(fake_server))
    assert fake_server.received[0].headers["authorization"] == "Bearer no-key-needed"
