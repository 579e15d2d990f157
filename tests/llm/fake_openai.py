"""A real HTTP server on 127.0.0.1 that speaks OpenAI chat completions (and Anthropic messages).

Tests plan its replies one by one (``server.plan(completion("hi"), error(500))``); unplanned requests
get the default reply, an echo of the last user message. Every request it receives is kept in
``server.received``. Reusable by any test that needs an LLM server::

    from llm.fake_openai import FakeChatServer, completion

    with FakeChatServer() as server:
        server.plan(completion("F enter(kitchen)"))
        backend = make_backend(f"openai:test-model@{server.base_url}", cache=False)
"""

from __future__ import annotations

import json
import threading
from collections import deque
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

import pytest


@dataclass(frozen=True)
class Received:
    """One request as the server saw it (header names in lower case)."""

    path: str
    headers: Mapping[str, str]
    body: Any


@dataclass(frozen=True)
class Reply:
    """What the server answers: a status, a body (JSON-encoded unless str/bytes), headers, a delay."""

    status: int = 200
    body: Any = None
    headers: Mapping[str, str] = field(default_factory=dict)
    delay_s: float = 0.0

    def encoded(self) -> bytes:
        if isinstance(self.body, bytes):
            return self.body
        if isinstance(self.body, str):
            return self.body.encode("utf-8")
        return json.dumps(self.body).encode("utf-8")


Responder = Callable[[Received], Reply]


def completion(
    text: str,
    *,
    model: str = "test-model",
    prompt_tokens: int = 11,
    completion_tokens: int = 7,
    finish_reason: str = "stop",
    logprobs: list[dict[str, Any]] | None = None,
) -> Reply:
    """A chat.completion answer."""
    choice: dict[str, Any] = {
        "index": 0,
        "message": {"role": "assistant", "content": text},
        "finish_reason": finish_reason,
        "logprobs": None if logprobs is None else {"content": logprobs},
    }
    return Reply(
        body={
            "id": "chatcmpl-test",
            "object": "chat.completion",
            "created": 1700000000,
            "model": model,
            "choices": [choice],
            "usage": {
                "prompt_tokens": prompt_tokens,
                "completion_tokens": completion_tokens,
                "total_tokens": prompt_tokens + completion_tokens,
            },
        }
    )


def claude_message(text: str, *, model: str = "claude-test", input_tokens: int = 13, output_tokens: int = 5) -> Reply:
    """An Anthropic Messages API answer."""
    return Reply(
        body={
            "id": "msg_test",
            "type": "message",
            "role": "assistant",
            "model": model,
            "content": [{"type": "text", "text": text}],
            "stop_reason": "end_turn",
            "stop_sequence": None,
            "usage": {"input_tokens": input_tokens, "output_tokens": output_tokens},
        }
    )


def error(
    status: int, message: str = "error", *, headers: Mapping[str, str] | None = None, param: str | None = None
) -> Reply:
    """An error answer in the OpenAI shape; ``param`` names the request field it objects to."""
    body = {"error": {"message": message, "type": "test_error", "param": param, "code": None}}
    return Reply(status, body, dict(headers or {}))


def echo(request: Received) -> Reply:
    """The default reply: the last user message, echoed."""
    messages = request.body.get("messages", []) if isinstance(request.body, dict) else []
    last = next((m["content"] for m in reversed(messages) if m.get("role") == "user"), "")
    if request.path.endswith("/messages"):
        return claude_message(f"echo: {last}")
    return completion(f"echo: {last}")


class FakeChatServer:
    """The server; use it as a context manager (or ``start``/``stop``)."""

    def __init__(self, default: Responder = echo) -> None:
        self.default = default
        self.received: list[Received] = []
        self._planned: deque[Reply | Responder] = deque()
        self._lock = threading.Lock()
        self._stopping = threading.Event()
        self._httpd = ThreadingHTTPServer(("127.0.0.1", 0), self._handler_class())
        self._httpd.daemon_threads = True
        self._httpd.block_on_close = False
        self._httpd.handle_error = lambda request, address: None  # a client that gave up is not news
        self._thread = threading.Thread(
            target=self._httpd.serve_forever, kwargs={"poll_interval": 0.02}, name="fake-chat-server", daemon=True
        )

    @property
    def root_url(self) -> str:
        return f"http://127.0.0.1:{self._httpd.server_port}"

    @property
    def base_url(self) -> str:
        """The OpenAI-style base URL (``.../v1``)."""
        return f"{self.root_url}/v1"

    @property
    def calls(self) -> int:
        with self._lock:
            return len(self.received)

    def plan(self, *replies: Reply | Responder) -> FakeChatServer:
        """Queue replies (or functions of the request) for the next requests, in order."""
        with self._lock:
            self._planned.extend(replies)
        return self

    def start(self) -> FakeChatServer:
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stopping.set()
        self._httpd.shutdown()
        self._httpd.server_close()
        self._thread.join(timeout=5)

    def __enter__(self) -> FakeChatServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def _answer(self, request: Received) -> Reply:
        with self._lock:
            self.received.append(request)
            planned = self._planned.popleft() if self._planned else self.default
        return planned if isinstance(planned, Reply) else planned(request)

    def _handler_class(self) -> type[BaseHTTPRequestHandler]:
        server = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"
            disable_nagle_algorithm = True

            def log_message(self, format: str, *args: object) -> None:  # keep test output clean
                pass

            def do_POST(self) -> None:
                raw = self.rfile.read(int(self.headers.get("Content-Length") or 0))
                try:
                    body: Any = json.loads(raw)
                except ValueError:
                    body = raw.decode("utf-8", "replace")
                headers = {k.lower(): v for k, v in self.headers.items()}
                reply = server._answer(Received(self.path, headers, body))
                if reply.delay_s and server._stopping.wait(reply.delay_s):
                    return
                payload = reply.encoded()
                try:
                    self.send_response(reply.status)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(payload)))
                    for name, value in reply.headers.items():
                        self.send_header(name, value)
                    self.end_headers()
                    self.wfile.write(payload)
                except (BrokenPipeError, ConnectionResetError):
                    pass

        return Handler


LLM_ENVIRONMENT = (
    "OPENAI_API_KEY",
    "ANTHROPIC_API_KEY",
    "OPENAI_BASE_URL",
    "ANTHROPIC_BASE_URL",
    "AUTOTAMP_MODEL",
    "OPENAI_ORG_ID",
    "OPENAI_PROJECT_ID",
    *(f"{p}_{s}" for p in ("HTTP", "HTTPS", "ALL", "http", "https", "all") for s in ("PROXY", "proxy")),
)


def isolate_llm_environment(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """No real keys, config file, cache, default model or proxy: tests see only what they set."""
    for name in LLM_ENVIRONMENT:
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    monkeypatch.setenv("AUTOTAMP_CONFIG", str(tmp_path / "no-config.toml"))
    monkeypatch.setenv("AUTOTAMP_CACHE_DIR", str(tmp_path / "llm-cache"))
