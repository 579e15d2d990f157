"""Scripted answers, recording and exact replay with no model."""

from __future__ import annotations

import json

import pytest

from autotamp.llm import (
    ChatRequest,
    LLMError,
    Recorder,
    ReplayBackend,
    ScriptedBackend,
    UsageLedger,
    conversation,
    make_backend,
)
from autotamp.llm.record import Exchange, ObservedBackend, exchanges_from_json


def ask(backend, text: str, **fields):
    return backend.complete(ChatRequest(backend.model, conversation(("system", "rules"), ("user", text)), **fields))


def test_a_list_script_answers_in_turn_and_then_says_it_ran_out():
    backend = ScriptedBackend(["one", {"text": "two", "usage": {"prompt_tokens": 5, "completion_tokens": 2}}])
    assert ask(backend, "a").text == "one"
    second = ask(backend, "b")
    assert (second.text, second.usage.prompt_tokens, second.usage.completion_tokens) == ("two", 5, 2)
    with pytest.raises(LLMError, match=r"^scripted:script: the script ran out after 2 answers; add answers"):
        ask(backend, "c")


def test_a_mapping_script_answers_by_the_first_pattern_in_the_last_user_message():
    backend = ScriptedBackend({"errors": ["fixed"], "kitchen": ["F enter(kitchen)", "again"], "*": ["anything"]})
    assert ask(backend, "Go to the kitchen").text == "F enter(kitchen)"
    assert ask(backend, "Your STL has errors: ...").text == "fixed"
    assert ask(backend, "kitchen once more").text == "again"
    assert ask(backend, "kitchen a third time").text == "anything"  # falls through to '*'
    assert backend.remaining == 0


def test_a_request_no_pattern_matches_is_named():
    backend = ScriptedBackend({"kitchen": ["x"]})
    with pytest.raises(LLMError, match=r"no pattern matches the request \(last user message 'Go to the bedroom'\)"):
        ask(backend, "Go to the bedroom")


def test_a_scripted_error_is_raised_as_an_llm_error():
    backend = ScriptedBackend([{"error": "openai:m: HTTP 500 after 4 tries; check the server"}])
    with pytest.raises(LLMError, match="HTTP 500 after 4 tries"):
        ask(backend, "x")


@pytest.mark.parametrize("suffix", [".json", ".yaml"])
def test_scripts_load_from_json_and_yaml_files_and_the_model_spec(tmp_path, suffix):
    path = tmp_path / f"answers{suffix}"
    path.write_text(json.dumps({"kitchen": ["F enter(kitchen)"]}))  # JSON is YAML too
    backend = make_backend(f"scripted:{path}")
    assert backend.kind == "scripted" and backend.model == "answers"
    assert ask(backend, "the kitchen").text == "F enter(kitchen)"


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("{ nope", "not valid JSON"),
        ("3", "a script is a list of answers"),
        ('[{"txt": "typo"}]', r"answers.json\[0\]: \{'txt': 'typo'\} is not an answer"),
        ('[{"text": "x", "usage": {"prompt_tokens": "many"}}]', "'usage' needs whole-number"),
    ],
)
def test_bad_script_files_give_one_clear_line(tmp_path, content, message):
    path = tmp_path / "answers.json"
    path.write_text(content)
    with pytest.raises(LLMError, match=message):
        ScriptedBackend.from_file(path)


def test_a_missing_script_file_is_named():
    with pytest.raises(LLMError, match=r"cannot read the script .*nowhere.json: No such file"):
        make_backend("scripted:nowhere.json")


def recorded_run(tmp_path):
    recorder = Recorder()
    backend = ObservedBackend(ScriptedBackend(["first", "second", {"error": "boom; retry later"}, "third"]), [recorder])
    answers = [ask(backend, "q1").text, ask(backend, "q1").text]
    with pytest.raises(LLMError):
        ask(backend, "q2")
    answers.append(ask(backend, "q3", temperature=0.7).text)
    path = tmp_path / "transcript.json"
    recorder.save(path)
    return recorder, answers, path


def test_recorded_exchanges_replay_exactly_from_the_file_with_no_model(tmp_path):
    recorder, answers, path = recorded_run(tmp_path)
    assert len(recorder.exchanges) == 4 and recorder.exchanges[2].error == "boom; retry later"
    replay = make_backend(f"replay:{path}")
    assert [ask(replay, "q1").text, ask(replay, "q1").text] == answers[:2]
    with pytest.raises(LLMError, match=r"^boom; retry later$"):
        ask(replay, "q2")
    third = ask(replay, "q3", temperature=0.7)
    assert third.text == answers[2] and third.cached
    assert replay.remaining == 0


def test_replay_fails_clearly_on_a_request_that_was_not_recorded(tmp_path):
    _, _, path = recorded_run(tmp_path)
    replay = ReplayBackend.from_file(path)
    with pytest.raises(LLMError, match=r"it was not recorded \(model 'scripted', last user message 'q3'\)"):
        ask(replay, "q3")  # recorded with temperature 0.7, not 0
    ask(replay, "q1")
    ask(replay, "q1")
    with pytest.raises(LLMError, match="it was recorded 2 times and is asked again"):
        ask(replay, "q1")


def test_replay_reads_exchanges_inside_a_larger_transcript(tmp_path):
    recorder, _, _ = recorded_run(tmp_path)
    flat = {"instruction": "go", "stl": ["F enter(a)"], **recorder.to_json()}
    nested = {"instruction": "go", "exchanges": recorder.to_json()}
    for transcript in (flat, nested):
        assert exchanges_from_json(json.loads(json.dumps(transcript))) == recorder.exchanges
    path = tmp_path / "run.json"
    path.write_text(json.dumps(nested))
    assert ask(make_backend(f"replay:{path}"), "q1").text == "first"


def test_damaged_recordings_give_one_clear_line(tmp_path):
    path = tmp_path / "t.json"
    path.write_text('{"exchanges": [{"kind": "openai"}]}')
    with pytest.raises(LLMError, match="an exchange is damaged"):
        ReplayBackend.from_file(path)
    path.write_text('{"stl": []}')
    with pytest.raises(LLMError, match="no list of exchanges found"):
        ReplayBackend.from_file(path)


def test_an_exchange_holds_a_response_or_an_error_never_both():
    request = ChatRequest("m", conversation(("user", "x")))
    with pytest.raises(ValueError):
        Exchange("openai", None, request, None, None)


def test_observers_see_answers_and_failures_in_order(tmp_path):
    script = tmp_path / "s.yaml"
    script.write_text("- a\n- error: down\n")
    recorder, ledger = Recorder(), UsageLedger()
    backend = make_backend(f"scripted:{script}", observers=(recorder, ledger))
    ask(backend, "x")
    with pytest.raises(LLMError):
        ask(backend, "y")
    assert [(e.response.text if e.response else e.error) for e in recorder.exchanges] == ["a", "down"]
    (usage,) = ledger.by_model.values()
    assert (usage.requests, usage.failures) == (2, 1)
