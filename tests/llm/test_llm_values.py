"""The chat values: validation, JSON round trips and request fingerprints."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest
from hypothesis import given
from hypothesis import strategies as st

from autotamp.llm import (
    CachingBackend,
    ChatBackend,
    ChatRequest,
    ChatResponse,
    JsonSchema,
    Message,
    ObservedBackend,
    OpenAIBackend,
    Recorder,
    ReplayBackend,
    ResponseCache,
    RetryingBackend,
    ScriptedBackend,
    Secret,
    TokenLogprob,
    Usage,
    fingerprint,
    request_from_dict,
    request_to_dict,
    response_from_dict,
    response_to_dict,
)
from autotamp.llm.chat import with_system_text

texts = st.text(max_size=40)
messages = st.builds(Message, st.sampled_from(["system", "user", "assistant"]), texts)
schemas = st.builds(
    JsonSchema,
    st.text(min_size=1, max_size=10),
    st.dictionaries(st.text(max_size=5), st.integers() | st.text(max_size=5), max_size=3),
    st.booleans(),
)


@st.composite
def requests(draw):
    logprobs = draw(st.booleans())
    return ChatRequest(
        model=draw(st.text(min_size=1, max_size=12)),
        messages=tuple(draw(st.lists(messages, min_size=1, max_size=4))),
        temperature=draw(st.floats(0, 2)),
        seed=draw(st.none() | st.integers(0, 2**31)),
        max_tokens=draw(st.none() | st.integers(1, 10_000)),
        response_format=draw(st.none() | schemas),
        logprobs=logprobs,
        top_logprobs=draw(st.none() | st.integers(0, 20)) if logprobs else None,
    )


logprobs = st.builds(
    TokenLogprob,
    texts,
    st.floats(-50, 0),
    st.lists(st.builds(TokenLogprob, texts, st.floats(-50, 0)), max_size=3).map(tuple),
)
responses = st.builds(
    ChatResponse,
    texts,
    st.builds(Usage, st.integers(0, 10**6), st.integers(0, 10**6)),
    texts,
    st.none() | st.sampled_from(["stop", "length"]),
    st.none() | st.lists(logprobs, max_size=3).map(tuple),
    st.booleans(),
    st.floats(0, 100),
)


@given(requests())
def test_requests_survive_a_json_round_trip(request):
    assert request_from_dict(json.loads(json.dumps(request_to_dict(request)))) == request


@given(responses)
def test_responses_survive_a_json_round_trip(response):
    assert response_from_dict(json.loads(json.dumps(response_to_dict(response)))) == response


@given(requests())
def test_the_fingerprint_is_stable_and_sensitive_to_every_field(request):
    assert fingerprint(request) == fingerprint(request_from_dict(request_to_dict(request)))
    changed = [
        replace(request, model=request.model + "x"),
        replace(request, messages=(*request.messages, Message("user", "more"))),
        replace(request, temperature=request.temperature + 0.5),
        replace(request, seed=None if request.seed is not None else 1),
        replace(request, max_tokens=(request.max_tokens or 0) + 1),
        replace(request, response_format=None if request.response_format else JsonSchema("s", {})),
    ]
    assert len({fingerprint(r) for r in changed} | {fingerprint(request)}) == len(changed) + 1
    assert fingerprint(request, kind="openai") != fingerprint(request, kind="anthropic")


@pytest.mark.parametrize(
    ("build", "message"),
    [
        (lambda: Message("robot", "x"), "role 'robot'"),
        (lambda: ChatRequest("m", ()), "at least one message"),
        (lambda: ChatRequest("", (Message("user", "x"),)), "needs a model"),
        (lambda: ChatRequest("m", (Message("user", "x"),), temperature=-1), "temperature"),
        (lambda: ChatRequest("m", (Message("user", "x"),), top_logprobs=3), "needs logprobs=True"),
        (lambda: ChatRequest("m", (Message("user", "x"),), logprobs=True, top_logprobs=21), "0..20"),
        (lambda: JsonSchema("s", {"x": {1, 2}}), "not plain JSON"),
    ],
)
def test_invalid_values_are_refused_with_the_reason(build, message):
    with pytest.raises((ValueError, TypeError), match=message):
        build()


def test_a_schema_is_detached_from_the_callers_dict():
    raw = {"type": "object"}
    schema = JsonSchema("s", raw)
    raw["type"] = "array"
    assert schema.schema == {"type": "object"}


def test_messages_given_as_a_list_become_a_tuple():
    assert isinstance(ChatRequest("m", [Message("user", "x")]).messages, tuple)


def test_system_text_joins_the_first_system_message_or_leads():
    user = Message("user", "u")
    assert with_system_text((user,), "T") == (Message("system", "T"), user)
    assert with_system_text((Message("system", "S"), user), "T") == (Message("system", "S\n\nT"), user)


def test_every_back_end_and_wrapper_speaks_the_protocol_and_passes_names_through():
    server = OpenAIBackend("m", base_url="http://127.0.0.1:9/v1", api_key=Secret("unused-key"))
    stacked = ObservedBackend(CachingBackend(RetryingBackend(server), ResponseCache("/nonexistent")), [Recorder()])
    for backend in (ScriptedBackend(["x"]), ReplayBackend([]), server, stacked):
        assert isinstance(backend, ChatBackend)
    assert (stacked.kind, stacked.base_url, stacked.model) == ("openai", "http://127.0.0.1:9/v1", "m")
