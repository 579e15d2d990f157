"""Model specs as written on the command line: ``openai:gpt-4o``, ``llamacpp:smol@http://host:8080/v1``, ...

``KIND:MODEL[@BASE_URL][#constrain=MODE]``; ``KIND:FILE`` for ``scripted``, ``replay`` and ``local``.
The ``#constrain=`` part (``grammar``, ``schema`` or ``none``) picks how an STL answer's decoding is
constrained (see :mod:`autotamp.llm.constrain`); it belongs to the spec so that a run's records
say which was used.
"""

from __future__ import annotations

from dataclasses import dataclass
from urllib.parse import urlsplit

from .errors import LLMError

SERVER_KINDS = ("openai", "anthropic")
"""Hosted providers: keys, config sections, prices."""
LOCAL_SERVER_KINDS = ("llamacpp", "vllm", "ollama")
"""Servers run by the user that speak OpenAI chat completions, each with its own constraint field."""
IN_PROCESS_KINDS = ("local",)
"""Models loaded into this process (a GGUF file through llama-cpp-python)."""
FILE_KINDS = ("scripted", "replay")
KINDS = SERVER_KINDS + LOCAL_SERVER_KINDS + IN_PROCESS_KINDS + FILE_KINDS
CONSTRAIN_CHOICES = ("grammar", "schema", "none")
DEFAULT_BASE_URLS = {
    "openai": "https://api.openai.com/v1",
    "anthropic": "https://api.anthropic.com",
    # The ports the servers listen on by default (llama-server --port 8080, vllm serve --port 8000,
    # ollama serve on 11434), with their OpenAI-compatible API under /v1.
    "llamacpp": "http://127.0.0.1:8080/v1",
    "vllm": "http://127.0.0.1:8000/v1",
    "ollama": "http://127.0.0.1:11434/v1",
}
EXAMPLES = (
    "openai:gpt-4o, openai:qwen2.5@http://127.0.0.1:8000/v1, anthropic:claude-sonnet-4-5, "
    "llamacpp:smollm2, vllm:Qwen/Qwen2.5-0.5B-Instruct, ollama:qwen2.5:0.5b, local:smollm2, "
    "scripted:answers.json or replay:transcript.json"
)
_CONSTRAIN = "constrain="


def is_official(kind: str, base_url: str | None) -> bool:
    """Whether ``base_url`` is a hosted provider's own API (not a local or third-party server)."""
    return kind in SERVER_KINDS and (base_url is None or base_url.rstrip("/") == DEFAULT_BASE_URLS.get(kind))


def checked_url(url: str, where: str) -> str:
    """``url`` without a trailing slash, if it is a plain http(s) URL; else an ``LLMError``."""
    parts = urlsplit(url)
    if parts.scheme not in ("http", "https") or not parts.hostname:
        raise LLMError(f"{where}: {url!r} is not an http(s) URL; write it like http://127.0.0.1:8000/v1")
    if parts.username or parts.password:
        raise LLMError(f"{where}: put no credentials in the URL; set the API key in the environment instead")
    return url.rstrip("/")


def checked_constrain(value: str, where: str) -> str:
    """``value`` if it is a constrain mode (``grammar``, ``schema`` or ``none``); else an ``LLMError``."""
    if value not in CONSTRAIN_CHOICES:
        raise LLMError(f"{where}: constrain {value!r} is not one of {', '.join(CONSTRAIN_CHOICES)}")
    return value


@dataclass(frozen=True)
class ModelSpec:
    """A back end kind, a model name (a file for ``scripted``/``replay``/``local``), an optional base
    URL, and an optional constrain mode (None: the kind's default)."""

    kind: str
    name: str
    base_url: str | None = None
    constrain: str | None = None

    @classmethod
    def parse(cls, text: str) -> ModelSpec:
        """Read ``KIND:MODEL[@BASE_URL][#constrain=MODE]`` (``KIND:FILE`` for scripted, replay and local)."""
        spec = text.strip()
        body, hash_mark, option = spec.partition("#")
        constrain = None
        if hash_mark:
            if not option.startswith(_CONSTRAIN):
                raise LLMError(f"model {spec!r}: after '#' write constrain=MODE ({', '.join(CONSTRAIN_CHOICES)})")
            constrain = checked_constrain(option[len(_CONSTRAIN) :], f"model {spec!r}")
        kind, colon, rest = body.partition(":")
        if not colon or kind not in KINDS:
            raise LLMError(f"model {spec!r}: start with a back end ({', '.join(KINDS)}), e.g. {EXAMPLES}")
        if kind in FILE_KINDS + IN_PROCESS_KINDS:
            if not rest:
                example = "local:smollm2 or local:model.gguf" if kind == "local" else f"{kind}:answers.json"
                raise LLMError(f"model {spec!r}: name the file after '{kind}:', e.g. {example}")
            return cls(kind, rest, constrain=constrain)
        name, at, url = rest.partition("@")
        if not name:
            raise LLMError(f"model {spec!r}: name the model after '{kind}:', e.g. {EXAMPLES}")
        return cls(kind, name, checked_url(url, f"model {spec!r}") if at else None, constrain)

    def with_constrain(self, constrain: str | None) -> ModelSpec:
        """This spec with another constrain mode (None keeps its own)."""
        if constrain is None:
            return self
        return ModelSpec(self.kind, self.name, self.base_url, checked_constrain(constrain, f"model {self}"))

    def __str__(self) -> str:
        url = f"@{self.base_url}" if self.base_url else ""
        option = f"#{_CONSTRAIN}{self.constrain}" if self.constrain else ""
        return f"{self.kind}:{self.name}{url}{option}"


def with_constrain(model: str, constrain: str | None) -> str:
    """The spec ``model`` with ``#constrain=MODE`` set to ``constrain`` (unchanged when None)."""
    return model if constrain is None else str(ModelSpec.parse(model).with_constrain(constrain))
