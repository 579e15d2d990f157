"""Constrained decoding of STL answers: which constraint each back end takes, and the wrapper that adds it.

A request whose answer is an STL formula carries the formula's :class:`~autotamp.stl.grammar.GrammarScope`
(``ChatRequest.stl_scope``, set by the translate loop). :class:`ConstrainingBackend` turns that into a
:class:`~autotamp.llm.chat.Constraint` built from the STL grammar (:mod:`autotamp.stl.grammar`):

- ``grammar``: the GBNF text of the STL grammar on a budget (:mod:`autotamp.llm.budget`: every
  answer ends within the constraint's ``max_tokens``) (llama.cpp's ``grammar``, vLLM's
  ``structured_outputs.grammar``, llama-cpp-python's ``LlamaGrammar``);
- ``schema``: ``{"stl": FORMULA}`` with the formula's regex as the string's ``pattern``
  (llama.cpp's ``json_schema``, vLLM's ``structured_outputs.json``, Ollama's and OpenAI's
  ``response_format``);
- ``none``: nothing (the default for hosted models, so nothing changes for them).

Each back end sends the constraint in its own request field; a server that refuses it gets the
plain request from then on, after one warning (see :class:`autotamp.llm.sdk.SdkBackend`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import TYPE_CHECKING

from .chat import BackendWrapper, ChatBackend, ChatRequest, ChatResponse, Constraint, ConstraintMode
from .errors import LLMError
from .spec import ModelSpec

if TYPE_CHECKING:
    from autotamp.stl.grammar import GrammarScope

__all__ = ["CONSTRAINT_SUPPORT", "DEFAULT_CONSTRAIN", "ConstrainingBackend", "constrain_mode", "stl_constraint"]

CONSTRAINT_SUPPORT: Mapping[str, tuple[ConstraintMode, ...]] = {
    "llamacpp": ("grammar", "schema"),
    "vllm": ("grammar", "schema"),
    "local": ("grammar", "schema"),
    "ollama": ("schema",),
    "openai": ("schema",),
}
"""The constraints each back end kind can send; kinds not listed take none."""
DEFAULT_CONSTRAIN: Mapping[str, ConstraintMode] = {
    "llamacpp": "grammar",
    "vllm": "grammar",
    "local": "grammar",
    "ollama": "schema",
}
"""Without ``#constrain=``: the grammar where the kind takes one, Ollama's schema, and none for
hosted models (openai, anthropic) and for scripted and replayed answers."""


def constrain_mode(spec: ModelSpec) -> ConstraintMode | None:
    """The constraint ``spec`` asks for (its own, or its kind's default; None: none); an ``LLMError``
    when its kind cannot send it."""
    mode = spec.constrain or DEFAULT_CONSTRAIN.get(spec.kind, "none")
    if mode == "none":
        return None
    supported = CONSTRAINT_SUPPORT.get(spec.kind, ())
    for candidate in supported:
        if candidate == mode:
            return candidate
    takes = " or a ".join(supported) if supported else "no constraint"
    takes = f"a {takes}" if supported else takes
    choices = "|".join(("none", *supported))
    raise LLMError(f"model {spec}: the {spec.kind} back end takes {takes}; use --constrain {choices}")


def stl_constraint(scope: GrammarScope, mode: ConstraintMode) -> Constraint:
    """The constraint of an STL answer over ``scope``."""
    from autotamp.stl.grammar import schema_text  # the STL layer only where it is needed

    from .budget import budget_constraint

    return budget_constraint(scope) if mode == "grammar" else Constraint(mode, schema_text(scope))


class ConstrainingBackend(BackendWrapper):
    """Adds the ``mode`` constraint to every request whose answer is an STL formula (``stl_scope``).

    The constraint becomes part of the request before the cache and the observers see it, so cache
    keys and recordings tell constrained and free answers apart.  Grammars are built once per scope.
    """

    def __init__(self, inner: ChatBackend, mode: ConstraintMode) -> None:
        super().__init__(inner)
        self.mode = mode
        self._built: dict[GrammarScope, Constraint] = {}

    def complete(self, request: ChatRequest) -> ChatResponse:
        scope = request.stl_scope
        if scope is None or request.constraint is not None or request.response_format is not None:
            return self.inner.complete(request)
        if scope not in self._built:
            self._built[scope] = stl_constraint(scope, self.mode)
        return self.inner.complete(replace(request, constraint=self._built[scope]))
