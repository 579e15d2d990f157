"""``make_backend``: a model spec in, a ready back end out (retries, cache and observers included)."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from .anthropic_backend import AnthropicBackend
from .cache import CachingBackend, ResponseCache
from .chat import ChatBackend, describe
from .config import BASE_URL_ENVS, KEY_ENVS, LLMConfig, load_config
from .constrain import ConstrainingBackend, constrain_mode
from .errors import LLMError, Secret
from .openai_backend import LlamaCppBackend, OllamaBackend, OpenAIBackend, VllmBackend
from .record import ExchangeObserver, ObservedBackend, ReplayBackend
from .retry import RetryingBackend, RetryPolicy
from .scripted import ScriptedBackend
from .sdk import DEFAULT_TIMEOUT_S, SdkBackend
from .spec import DEFAULT_BASE_URLS, LOCAL_SERVER_KINDS, ModelSpec, checked_url, is_official

logger = logging.getLogger(__name__)

# Local servers (vLLM, Ollama, llama.cpp, LM Studio) ignore the key but the SDK insists on one.
LOCAL_SERVER_KEY = Secret("no-key-needed")
_SDK_BACKENDS: dict[str, type[SdkBackend]] = {
    "openai": OpenAIBackend,
    "anthropic": AnthropicBackend,
    "llamacpp": LlamaCppBackend,
    "vllm": VllmBackend,
    "ollama": OllamaBackend,
}


def make_backend(
    spec: str | ModelSpec,
    *,
    config: LLMConfig | None = None,
    cache: bool = True,
    cache_dir: str | Path | None = None,
    retry: RetryPolicy = RetryPolicy(),
    sleep: Callable[[float], None] = time.sleep,
    timeout_s: float | None = None,
    observers: Sequence[ExchangeObserver] = (),
) -> ChatBackend:
    """The back end named by ``spec``, e.g. ``openai:gpt-4o`` or ``scripted:answers.json``.

    Server back ends retry transient failures (``retry``, waiting with ``sleep``) and, unless
    ``cache`` is off, answer repeated requests from the on-disk cache (``cache_dir``, else the
    config's); so does an in-process ``local:`` model (without retries). Every exchange, cache hits
    included, is shown to ``observers``.  STL answers are constrained as the spec's constrain mode
    (or its kind's default) says (:mod:`autotamp.llm.constrain`).
    """
    spec = spec if isinstance(spec, ModelSpec) else ModelSpec.parse(spec)
    mode = constrain_mode(spec)
    config = config if config is not None else load_config()
    backend: ChatBackend
    if spec.kind == "scripted":
        backend = ScriptedBackend.from_file(spec.name)
    elif spec.kind == "replay":
        backend = ReplayBackend.from_file(spec.name)
    else:
        if spec.kind == "local":
            from .local_backend import LocalBackend  # llama-cpp-python: an optional extra

            backend = LocalBackend(spec.name, config.local_threads)
        else:
            backend = RetryingBackend(_server_backend(spec, config, timeout_s), retry, sleep)
        if cache:
            backend = CachingBackend(backend, ResponseCache(cache_dir if cache_dir is not None else config.cache_dir))
    if observers:
        backend = ObservedBackend(backend, observers)
    return backend if mode is None else ConstrainingBackend(backend, mode)


def _server_backend(spec: ModelSpec, config: LLMConfig, timeout_s: float | None) -> SdkBackend:
    """The SDK back end; a configured key goes only to the server configured with it."""
    timeout = timeout_s or config.timeout_s or DEFAULT_TIMEOUT_S
    if spec.kind in LOCAL_SERVER_KINDS:
        base_url = spec.base_url or DEFAULT_BASE_URLS[spec.kind]
        return _SDK_BACKENDS[spec.kind](spec.name, base_url=base_url, api_key=LOCAL_SERVER_KEY, timeout_s=timeout)
    settings = config.provider(spec.kind)
    where = f"the base URL of {spec.kind} ({BASE_URL_ENVS[spec.kind]} or [{spec.kind}] base_url in {config.path})"
    configured_url = checked_url(settings.base_url, where) if settings.base_url else DEFAULT_BASE_URLS[spec.kind]
    base_url = spec.base_url or configured_url
    key = settings.api_key if base_url == configured_url else None
    if key is None and settings.api_key is not None:
        logger.info("%s: not sending the %s key, which belongs to %s", spec, spec.kind, configured_url)
    if key is None:
        if is_official(spec.kind, base_url):
            raise LLMError(
                f"{describe(spec.kind, spec.name, base_url)}: no API key; set {KEY_ENVS[spec.kind]} "
                f"or put api_key under [{spec.kind}] in {config.path}"
            )
        key = LOCAL_SERVER_KEY
    return _SDK_BACKENDS[spec.kind](spec.name, base_url=base_url, api_key=key, timeout_s=timeout)
