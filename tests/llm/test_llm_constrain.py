"""Constrained decoding through the real SDK against the loopback server: each server kind gets the
STL constraint in its own field, with the scenario's names; a refusal falls back once."""

from __future__ import annotations

import json
import logging

import pytest
from llm.fake_openai import FakeChatServer, completion, error
from llm.gbnf_reader import Gbnf

from autotamp.llm import (
    ChatRequest,
    Constraint,
    JsonSchema,
    LLMError,
    ModelSpec,
    Recorder,
    ReplayBackend,
    RetryPolicy,
    UsageLedger,
    constrain_mode,
    conversation,
    make_backend,
    with_constrain,
)
from autotamp.llm.codec import request_from_dict, request_to_dict
from autotamp.stl.check import check
from autotamp.stl.grammar import GrammarScope

SCOPE = GrammarScope(("kitchen", "bedroom", "living_room"), (), 50.0)
TEAM = GrammarScope(("kitchen", "bedroom"), ("a1", "a2"), 10.0)
QUESTION = conversation(("system", "Translate to STL."), ("user", "Go to the kitchen."))
ANSWER = "F[0,50] enter(kitchen)"
FAST = RetryPolicy(tries=2, base_delay_s=0.0)


def backend_for(server: FakeChatServer, spec: str, **options):
    options.setdefault("cache", False)
    kind, _, rest = spec.partition(":")
    name, _, option = rest.partition("#")
    url_spec = f"{kind}:{name}@{server.base_url}" + (f"#{option}" if option else "")
    return make_backend(url_spec, retry=FAST, sleep=lambda s: None, **options)


def ask(backend, scope=SCOPE, **fields):
    return backend.complete(ChatRequest(backend.model, QUESTION, stl_scope=scope, **fields))


def extras(body: dict) -> set[str]:
    return set(body) - {"model", "messages", "temperature", "seed"}


# -- specs -----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, kind, name, url, constrain",
    [
        ("llamacpp:smollm2", "llamacpp", "smollm2", None, None),
        ("vllm:Qwen/Qwen2.5-0.5B-Instruct@http://gpu:8000/v1", "vllm", "Qwen/Qwen2.5-0.5B-Instruct", "http://gpu:8000/v1", None),
        ("ollama:qwen2.5:0.5b#constrain=none", "ollama", "qwen2.5:0.5b", None, "none"),
        ("llamacpp:m@http://127.0.0.1:9/v1#constrain=schema", "llamacpp", "m", "http://127.0.0.1:9/v1", "schema"),
        ("local:smollm2", "local", "smollm2", None, None),
        ("local:~/models/a@b.gguf#constrain=grammar", "local", "~/models/a@b.gguf", None, "grammar"),
    ],
)
def test_specs_of_the_new_kinds_read_and_print_back(text, kind, name, url, constrain):
    spec = ModelSpec.parse(text)
    assert (spec.kind, spec.name, spec.base_url, spec.constrain) == (kind, name, url, constrain)
    assert ModelSpec.parse(str(spec)) == spec


@pytest.mark.parametrize(
    "text, message",
    [
        ("llamacpp:m#constrain=regex", "constrain 'regex' is not one of grammar, schema, none"),
        ("llamacpp:m#grammar", "after '#' write constrain=MODE"),
        ("local:", "name the file"),
        ("openai:gpt-4o#constrain=grammar", "the openai back end takes a schema; use --constrain none|schema"),
        ("anthropic:claude#constrain=schema", "the anthropic back end takes no constraint; use --constrain none"),
        ("scripted:a.json#constrain=grammar", "the scripted back end takes no constraint"),
        ("ollama:m#constrain=grammar", "the ollama back end takes a schema; use --constrain none|schema"),
    ],
)
def test_a_constraint_a_kind_cannot_send_is_one_clear_line(text, message):
    with pytest.raises(LLMError) as caught:
        constrain_mode(ModelSpec.parse(text))
    assert message in str(caught.value) and "\n" not in str(caught.value)


def test_each_kind_has_its_default_and_hosted_models_get_none():
    defaults = {kind: constrain_mode(ModelSpec.parse(f"{kind}:m")) for kind in
                ("llamacpp", "vllm", "ollama", "local", "openai", "anthropic", "scripted", "replay")}
    assert defaults == {"llamacpp": "grammar", "vllm": "grammar", "ollama": "schema", "local": "grammar",
                        "openai": None, "anthropic": None, "scripted": None, "replay": None}


def test_with_constrain_rewrites_a_spec_and_leaves_it_alone_without_a_choice():
    assert with_constrain("vllm:m@http://h:1/v1", "none") == "vllm:m@http://h:1/v1#constrain=none"
    assert with_constrain("vllm:m", None) == "vllm:m"
    with pytest.raises(LLMError, match="constrain 'tight'"):
        with_constrain("vllm:m", "tight")


def test_the_default_base_urls_are_the_servers_documented_ports(fake_server):
    from autotamp.llm.spec import DEFAULT_BASE_URLS

    assert DEFAULT_BASE_URLS["llamacpp"] == "http://127.0.0.1:8080/v1"
    assert DEFAULT_BASE_URLS["vllm"] == "http://127.0.0.1:8000/v1"
    assert DEFAULT_BASE_URLS["ollama"] == "http://127.0.0.1:11434/v1"
    assert make_backend("llamacpp:m", cache=False).base_url == "http://127.0.0.1:8080/v1"


# -- each kind's own field -------------------------------------------------------------------


def test_llamacpp_gets_the_gbnf_in_grammar_with_the_scenario_s_names(fake_server):
    fake_server.plan(completion(ANSWER))
    assert ask(backend_for(fake_server, "llamacpp:smol")).text == ANSWER
    (sent,) = fake_server.received
    assert extras(sent.body) == {"grammar"}
    grammar = Gbnf(sent.body["grammar"])
    for region in SCOPE.regions:
        assert f'"{region}"' in sent.body["grammar"]
    assert grammar.accepts(ANSWER) and not grammar.accepts("F[0,50] enter(attic)")


def test_llamacpp_gets_a_json_schema_with_the_pattern_when_asked(fake_server):
    fake_server.plan(completion(json.dumps({"stl": ANSWER})))
    ask(backend_for(fake_server, "llamacpp:smol#constrain=schema"))
    body = fake_server.received[0].body
    assert extras(body) == {"json_schema"}
    pattern = body["json_schema"]["properties"]["stl"]["pattern"]
    assert "living_room" in pattern and body["json_schema"]["required"] == ["stl"]


def test_vllm_gets_structured_outputs_and_the_older_guided_field(fake_server):
    fake_server.plan(completion(ANSWER), completion(ANSWER))
    ask(backend_for(fake_server, "vllm:qwen"))
    ask(backend_for(fake_server, "vllm:qwen#constrain=schema"))
    grammar_body, schema_body = (r.body for r in fake_server.received)
    assert extras(grammar_body) == {"structured_outputs", "guided_grammar"}
    assert grammar_body["structured_outputs"]["grammar"] == grammar_body["guided_grammar"]
    assert '"bedroom"' in grammar_body["guided_grammar"]
    assert extras(schema_body) == {"structured_outputs", "guided_json"}
    assert "bedroom" in schema_body["structured_outputs"]["json"]["properties"]["stl"]["pattern"]


def test_ollama_gets_the_schema_as_response_format(fake_server):
    fake_server.plan(completion(json.dumps({"stl": ANSWER})))
    ask(backend_for(fake_server, "ollama:qwen2.5:0.5b"))
    body = fake_server.received[0].body
    assert extras(body) == {"response_format"}
    assert body["response_format"]["type"] == "json_schema"
    assert "kitchen" in body["response_format"]["json_schema"]["schema"]["properties"]["stl"]["pattern"]


def test_team_scenarios_send_agents_and_quantifiers(fake_server):
    fake_server.plan(completion("all(F[0,10] enter(kitchen))"))
    ask(backend_for(fake_server, "llamacpp:smol"), scope=TEAM)
    text = fake_server.received[0].body["grammar"]
    assert '"a1"' in text and '"any"' in text
    assert Gbnf(text).accepts("all(F[0,10] enter(kitchen)) & F[0,5] enter(bedroom, a2)")


def test_hosted_models_and_plain_requests_send_no_constraint(fake_server):
    fake_server.plan(completion(ANSWER), completion(ANSWER), completion('{"matches": true}'))
    ask(backend_for(fake_server, "openai:gpt-4o"))
    ask(backend_for(fake_server, "llamacpp:smol"), scope=None)
    schema = JsonSchema("verdict", {"type": "object", "properties": {"matches": {"type": "boolean"}}})
    ask(backend_for(fake_server, "llamacpp:smol"), response_format=schema)  # a JSON answer, not STL
    hosted, unscoped, verdict = (r.body for r in fake_server.received)
    assert extras(hosted) == set() and extras(unscoped) == set()
    assert extras(verdict) == {"response_format"} and verdict["response_format"]["json_schema"]["name"] == "verdict"


def test_openai_with_schema_asked_sends_response_format(fake_server):
    fake_server.plan(completion(json.dumps({"stl": ANSWER})))
    ask(backend_for(fake_server, "openai:gpt-4o#constrain=schema"))
    assert fake_server.received[0].body["response_format"]["json_schema"]["name"] == "stl_formula"


# -- refusals --------------------------------------------------------------------------------


@pytest.mark.parametrize("status, param", [(400, None), (422, "grammar")])
def test_a_server_that_refuses_the_field_gets_the_plain_request_and_one_warning(fake_server, caplog, status, param):
    fake_server.plan(error(status, "unknown field", param=param), completion(ANSWER), completion(ANSWER))
    backend = backend_for(fake_server, "llamacpp:smol")
    with caplog.at_level(logging.WARNING, logger="autotamp.llm"):
        assert ask(backend).text == ANSWER
        assert ask(backend).text == ANSWER
    first, plain, later = (r.body for r in fake_server.received)
    assert "grammar" in first and "grammar" not in plain and "grammar" not in later
    warnings = [r for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warnings) == 1
    message = warnings[0].getMessage()
    assert "refuses the grammar constraint" in message and "plain requests from now on" in message
    assert "\n" not in message


def test_a_refusal_of_something_else_is_not_taken_for_the_constraint(fake_server):
    fake_server.plan(error(400, "the request exceeds the available context size"),
                     error(400, "the request exceeds the available context size"))
    backend = backend_for(fake_server, "llamacpp:smol")
    with pytest.raises(LLMError, match="context size"):
        ask(backend)
    assert fake_server.calls == 2
    fake_server.plan(completion(ANSWER))
    ask(backend)
    assert "grammar" in fake_server.received[-1].body  # still sent: the server never refused it


def test_an_error_naming_another_field_is_not_a_refusal_of_the_constraint(fake_server):
    fake_server.plan(error(400, "bad stop", param="stop"))
    with pytest.raises(LLMError, match="HTTP 400"):
        ask(backend_for(fake_server, "llamacpp:smol"))
    assert fake_server.calls == 1


# -- cache, recording, replay, ledger --------------------------------------------------------


def test_the_constraint_keys_the_cache_and_a_repeat_costs_nothing(fake_server, tmp_path):
    fake_server.plan(completion(ANSWER), completion("free answer"))
    constrained = backend_for(fake_server, "llamacpp:smol", cache=True, cache_dir=tmp_path)
    free = backend_for(fake_server, "llamacpp:smol#constrain=none", cache=True, cache_dir=tmp_path)
    assert not ask(constrained).cached
    assert ask(constrained).cached
    assert ask(free).text == "free answer"  # another request: not the constrained one's answer
    assert fake_server.calls == 2
    entries = [json.loads(p.read_text()) for p in tmp_path.rglob("*.json")]
    assert sorted("constraint" in e["request"] for e in entries) == [False, True]


def test_recordings_hold_the_constraint_and_replay_without_it(fake_server):
    recorder, ledger = Recorder(), UsageLedger()
    fake_server.plan(completion(ANSWER, prompt_tokens=120, completion_tokens=9))
    backend = backend_for(fake_server, "llamacpp:smol", observers=(recorder, ledger))
    ask(backend)
    (exchange,) = recorder.exchanges
    assert exchange.request.constraint is not None and exchange.request.constraint.mode == "grammar"
    assert exchange.kind == "llamacpp"
    replay = ReplayBackend(recorder.exchanges)
    again = replay.complete(ChatRequest(replay.model, QUESTION, stl_scope=SCOPE))  # the loop's request in a replay
    assert again.text == ANSWER and again.cached
    assert ledger.total_billed.prompt_tokens == 120
    assert any("self-hosted" in note for note in ledger.notes)


def test_a_constraint_round_trips_through_the_codec():
    constraint = Constraint("grammar", 'root ::= "x"\n')
    request = ChatRequest("m", QUESTION, constraint=constraint, stl_scope=SCOPE)
    data = request_to_dict(request)
    assert data["constraint"] == {"mode": "grammar", "text": 'root ::= "x"\n'}
    assert "stl_scope" not in json.dumps(data)
    assert request_from_dict(data) == request
    assert "constraint" not in request_to_dict(ChatRequest("m", QUESTION))


def test_constraint_values_are_checked():
    with pytest.raises(ValueError, match="mode"):
        Constraint("regex", "x")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="JSON"):
        Constraint("schema", "not json")
    with pytest.raises(ValueError, match="not both"):
        ChatRequest("m", QUESTION, constraint=Constraint("grammar", "x"), response_format=JsonSchema("j", {}))


def test_what_the_grammar_lets_through_passes_the_checker(fake_server):
    """The answer the loopback server gives is one the grammar it received accepts."""

    def obey(request):
        grammar = Gbnf(request.body["grammar"])
        candidates = ["enter kitchen then bedroom", "F[0,50] enter(kitchen) & F[0,50] enter(bedroom)"]
        return completion(next(c for c in candidates if grammar.accepts(c)))

    fake_server.plan(obey)
    answer = ask(backend_for(fake_server, "llamacpp:smol")).text
    assert check(answer, SCOPE.regions).valid
