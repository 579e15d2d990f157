"""Model specs as written on the command line: ``openai:gpt-4o``, ``openai:qwen2.5@http://host/v1``, ..."""

from __future__ import annotations

from dataclasses import dataclass
from urllib.parse import urlsplit

from .errors import LLMError

SERVER_KINDS = ("openai", "anthropic")
FILE_KINDS = ("scripted", "replay")
KINDS = SERVER_KINDS + FILE_KINDS
DEFAULT_BASE_URLS = {"openai": "https://api.openai.com/v1", "anthropic": "https://api.anthropic.com"}
EXAMPLES = (
    "openai:gpt-4o, openai:qwen2.5@http://127.0.0.1:8000/v1, anthropic:claude-sonnet-4-5, "
    "scripted:answers.json or replay:transcript.json"
)


def is_official(kind: str, base_url: str | None) -> bool:
    """Whether ``base_url`` is the provider's own API (not a local or third-party server)."""
    return base_url is None or base_url.rstrip("/") == DEFAULT_BASE_URLS.get(kind)


def checked_url(url: str, where: str) -> str:
    """``url`` without a trailing slash, if it is a plain http(s) URL; else an ``LLMError``."""
    parts = urlsplit(url)
    if parts.scheme not in ("http", "https") or not parts.hostname:
        raise LLMError(f"{where}: {url!r} is not an http(s) URL; write it like http://127.0.0.1:8000/v1")
    if parts.username or parts.password:
        raise LLMError(f"{where}: put no credentials in the URL; set the API key in the environment instead")
    return url.rstrip("/")


@dataclass(frozen=True)
class ModelSpec:
    """A back end kind, a model name (a file for ``scripted``/``replay``) and an optional base URL."""

    kind: str
    name: str
    base_url: str | None = None

    @classmethod
    def parse(cls, text: str) -> ModelSpec:
        """Read ``KIND:MODEL[@BASE_URL]`` (``KIND:FILE`` for scripted and replay)."""
        spec = text.strip()
        kind, colon, rest = spec.partition(":")
        if not colon or kind not in KINDS:
            raise LLMError(f"model {spec!r}: start with a back end ({', '.join(KINDS)}), e.g. {EXAMPLES}")
        if kind in FILE_KINDS:
            if not rest:
                raise LLMError(f"model {spec!r}: name the file after '{kind}:', e.g. {kind}:answers.json")
            return cls(kind, rest)
        name, at, url = rest.partition("@")
        if not name:
            raise LLMError(f"model {spec!r}: name the model after '{kind}:', e.g. {EXAMPLES}")
        return cls(kind, name, checked_url(url, f"model {spec!r}") if at else None)

    def __str__(self) -> str:
        return f"{self.kind}:{self.name}" + (f"@{self.base_url}" if self.base_url else "")
