"""The on-disk response cache: a repeated request costs nothing and never reaches the server."""

from __future__ import annotations

import json
from dataclasses import replace

from llm.fake_openai import FakeChatServer, completion

from autotamp.llm import CachingBackend, ChatRequest, ResponseCache, RetryPolicy, conversation, make_backend
from autotamp.llm.chat import ChatResponse, Usage

QUESTION = conversation(("user", "Visit the red room."))


def cached_backend(server: FakeChatServer, cache_dir):
    return make_backend(f"openai:test-model@{server.base_url}", cache_dir=cache_dir, retry=RetryPolicy(base_delay_s=0))


def test_the_second_identical_request_is_answered_from_disk_without_the_server(fake_server, tmp_path):
    fake_server.plan(completion("F enter(red)", prompt_tokens=20, completion_tokens=3))
    backend = cached_backend(fake_server, tmp_path / "cache")
    request = ChatRequest(backend.model, QUESTION)
    first = backend.complete(request)
    second = cached_backend(fake_server, tmp_path / "cache").complete(request)  # a new run, same cache
    assert fake_server.calls == 1
    assert not first.cached and second.cached
    assert replace(second, cached=False) == first


def test_any_change_to_the_request_misses_the_cache(fake_server, tmp_path):
    backend = cached_backend(fake_server, tmp_path)
    base = ChatRequest(backend.model, QUESTION)
    for request in (base, replace(base, temperature=0.5), replace(base, seed=1), replace(base, max_tokens=9)):
        backend.complete(request)
    assert fake_server.calls == 4


def test_the_same_request_to_another_server_is_not_a_hit(tmp_path):
    with FakeChatServer() as one, FakeChatServer() as two:
        request = ChatRequest("test-model", QUESTION)
        cached_backend(one, tmp_path).complete(request)
        cached_backend(two, tmp_path).complete(request)
        assert (one.calls, two.calls) == (1, 1)


def test_entries_are_plain_json_written_without_leftover_temporary_files(fake_server, tmp_path):
    backend = cached_backend(fake_server, tmp_path)
    backend.complete(ChatRequest(backend.model, QUESTION))
    files = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert len(files) == 1 and files[0].suffix == ".json" and not files[0].name.startswith(".")
    entry = json.loads(files[0].read_text())
    assert entry["request"]["messages"] == [{"role": "user", "content": "Visit the red room."}]
    assert entry["response"]["text"] == "echo: Visit the red room."
    assert entry["kind"] == "openai" and entry["base_url"] == fake_server.base_url


def test_a_damaged_entry_is_a_miss_and_is_rewritten(fake_server, tmp_path, caplog):
    backend = cached_backend(fake_server, tmp_path)
    request = ChatRequest(backend.model, QUESTION)
    backend.complete(request)
    (entry,) = tmp_path.rglob("*.json")
    entry.write_text("{ truncated")
    assert not backend.complete(request).cached
    assert fake_server.calls == 2
    assert "ignoring unreadable cache entry" in caplog.text
    assert backend.complete(request).cached


def test_the_cache_is_on_by_default_under_the_configured_directory(fake_server, tmp_path, monkeypatch):
    monkeypatch.setenv("AUTOTAMP_CACHE_DIR", str(tmp_path / "from-env"))
    backend = make_backend(f"openai:test-model@{fake_server.base_url}")
    backend.complete(ChatRequest(backend.model, QUESTION))
    assert len(list((tmp_path / "from-env").rglob("*.json"))) == 1


def test_the_cache_can_be_switched_off(fake_server, tmp_path):
    backend = make_backend(f"openai:test-model@{fake_server.base_url}", cache=False)
    request = ChatRequest(backend.model, QUESTION)
    backend.complete(request)
    backend.complete(request)
    assert fake_server.calls == 2
    assert not (tmp_path / "llm-cache").exists()


class Counting:
    kind, base_url, model = "openai", None, "m"

    def __init__(self) -> None:
        self.calls = 0

    def complete(self, request):
        self.calls += 1
        return ChatResponse(f"answer {self.calls}", Usage(1, 1), request.model)


def test_an_unwritable_cache_does_not_stop_the_run(tmp_path, caplog):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    inner = Counting()
    backend = CachingBackend(inner, ResponseCache(blocker))
    assert backend.complete(ChatRequest("m", QUESTION)).text == "answer 1"
    assert "cannot write the LLM cache" in caplog.text
