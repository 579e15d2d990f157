"""An on-disk response cache keyed by the full request, so that a re-run costs nothing."""

from __future__ import annotations

import json
import logging
import os
import tempfile
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path

from .chat import BackendWrapper, ChatBackend, ChatRequest, ChatResponse
from .codec import canonical_json, fingerprint, request_to_dict, response_from_dict, response_to_dict

logger = logging.getLogger(__name__)

CACHE_DIR_ENV = "AUTOTAMP_CACHE_DIR"


def default_cache_dir(env: Mapping[str, str] = os.environ) -> Path:
    """``$AUTOTAMP_CACHE_DIR``, else ``$XDG_CACHE_HOME/autotamp/llm``, else ``~/.cache/autotamp/llm``."""
    if env.get(CACHE_DIR_ENV):
        return Path(env[CACHE_DIR_ENV]).expanduser()
    base = Path(env["XDG_CACHE_HOME"]).expanduser() if env.get("XDG_CACHE_HOME") else Path.home() / ".cache"
    return base / "autotamp" / "llm"


def write_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder and a rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


class ResponseCache:
    """Responses stored as one JSON file per request under ``directory/<2 hex>/<sha256>.json``.

    Each file holds the request and the response in plain JSON (never a key); unreadable files are
    treated as misses and overwritten.
    """

    def __init__(self, directory: str | Path) -> None:
        self.directory = Path(directory).expanduser()

    def key(self, kind: str, base_url: str | None, request: ChatRequest) -> str:
        return fingerprint(request, kind=kind, base_url=base_url)

    def path(self, key: str) -> Path:
        return self.directory / key[:2] / f"{key}.json"

    def get(self, key: str) -> ChatResponse | None:
        path = self.path(key)
        try:
            entry = json.loads(path.read_text(encoding="utf-8"))
            return response_from_dict(entry["response"])
        except FileNotFoundError:
            return None
        except (OSError, ValueError, KeyError, TypeError) as exc:
            logger.warning("ignoring unreadable cache entry %s (%s)", path, exc)
            return None

    def put(self, key: str, kind: str, base_url: str | None, request: ChatRequest, response: ChatResponse) -> None:
        entry = {
            "kind": kind,
            "base_url": base_url,
            "request": request_to_dict(request),
            "response": response_to_dict(replace(response, cached=False)),
        }
        try:
            write_atomically(self.path(key), canonical_json(entry) + "\n")
        except OSError as exc:
            logger.warning("cannot write the LLM cache under %s (%s); going on without it", self.directory, exc)


class CachingBackend(BackendWrapper):
    """Answers a request seen before from the cache (``cached=True``); otherwise asks and stores."""

    def __init__(self, inner: ChatBackend, cache: ResponseCache) -> None:
        super().__init__(inner)
        self.cache = cache

    def complete(self, request: ChatRequest) -> ChatResponse:
        key = self.cache.key(self.kind, self.base_url, request)
        hit = self.cache.get(key)
        if hit is not None:
            return replace(hit, cached=True)
        response = self.inner.complete(request)
        self.cache.put(key, self.kind, self.base_url, request, response)
        return response
