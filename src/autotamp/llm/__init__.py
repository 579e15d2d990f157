"""The LLM layer: one small chat interface, back ends, retries, a response cache, recording and cost.

Typical use::

    recorder, ledger = Recorder(), UsageLedger()
    backend = make_backend("openai:gpt-4o", observers=(recorder, ledger))
    answer = backend.complete(ChatRequest(backend.model, conversation(("user", "Hello"))))
    print(answer.text, ledger.summary())

See docs/llm.md.
"""

from .anthropic_backend import AnthropicBackend
from .cache import CachingBackend, ResponseCache, default_cache_dir
from .chat import (
    BackendWrapper,
    ChatBackend,
    ChatRequest,
    ChatResponse,
    Constraint,
    JsonSchema,
    Message,
    TokenLogprob,
    Usage,
    conversation,
    describe,
)
from .codec import fingerprint, request_from_dict, request_to_dict, response_from_dict, response_to_dict
from .constrain import CONSTRAINT_SUPPORT, DEFAULT_CONSTRAIN, ConstrainingBackend, constrain_mode, stl_constraint
from .config import LLMConfig, ProviderSettings, config_path, load_config
from .errors import LLMError, Secret, TransientLLMError, redact
from .factory import make_backend
from .ledger import PRICES, ModelUsage, Price, UsageLedger, price_for
from .openai_backend import LlamaCppBackend, OllamaBackend, OpenAIBackend, VllmBackend
from .record import (
    Exchange,
    ExchangeObserver,
    ObservedBackend,
    Recorder,
    ReplayBackend,
    exchanges_from_json,
    exchanges_to_json,
)
from .retry import NO_RETRY, RetryingBackend, RetryPolicy, retry_after_seconds
from .scripted import ScriptedBackend
from .spec import CONSTRAIN_CHOICES, KINDS, ModelSpec, with_constrain

__all__ = [
    "CONSTRAIN_CHOICES",
    "CONSTRAINT_SUPPORT",
    "DEFAULT_CONSTRAIN",
    "ConstrainingBackend",
    "Constraint",
    "LlamaCppBackend",
    "OllamaBackend",
    "VllmBackend",
    "constrain_mode",
    "stl_constraint",
    "with_constrain",
    "KINDS",
    "NO_RETRY",
    "PRICES",
    "AnthropicBackend",
    "BackendWrapper",
    "CachingBackend",
    "ChatBackend",
    "ChatRequest",
    "ChatResponse",
    "Exchange",
    "ExchangeObserver",
    "JsonSchema",
    "LLMConfig",
    "LLMError",
    "Message",
    "ModelSpec",
    "ModelUsage",
    "ObservedBackend",
    "OpenAIBackend",
    "Price",
    "ProviderSettings",
    "Recorder",
    "ReplayBackend",
    "ResponseCache",
    "RetryPolicy",
    "RetryingBackend",
    "ScriptedBackend",
    "Secret",
    "TokenLogprob",
    "TransientLLMError",
    "Usage",
    "UsageLedger",
    "config_path",
    "conversation",
    "default_cache_dir",
    "describe",
    "exchanges_from_json",
    "exchanges_to_json",
    "fingerprint",
    "load_config",
    "make_backend",
    "price_for",
    "redact",
    "request_from_dict",
    "request_to_dict",
    "response_from_dict",
    "response_to_dict",
    "retry_after_seconds",
]
