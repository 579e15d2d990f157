"""Token and cost accounting per run, from a small documented price table."""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

from .chat import Usage, describe
from .record import Exchange
from .spec import IN_PROCESS_KINDS, LOCAL_SERVER_KINDS, SERVER_KINDS, is_official

_PRICED_KINDS = SERVER_KINDS + LOCAL_SERVER_KINDS + IN_PROCESS_KINDS
"""Kinds whose answers a model produced here (scripted and replay answers cost nothing at all)."""


@dataclass(frozen=True)
class Price:
    """USD per one million prompt (input) and completion (output) tokens."""

    input_per_mtok: float
    output_per_mtok: float

    def cost(self, usage: Usage) -> float:
        return (usage.prompt_tokens * self.input_per_mtok + usage.completion_tokens * self.output_per_mtok) / 1e6


# Standard (non-batch) API list prices in USD per 1M tokens, as published by the providers in 2025.
# Prices change: check the provider's page, and pass your own table to UsageLedger(prices=...).
# A dated or "-latest" variant of a model ("gpt-4o-2024-08-06") is priced as the model.
PRICES: Mapping[str, Price] = {
    "openai:gpt-5": Price(1.25, 10.00),
    "openai:gpt-5-mini": Price(0.25, 2.00),
    "openai:gpt-5-nano": Price(0.05, 0.40),
    "openai:gpt-4.1": Price(2.00, 8.00),
    "openai:gpt-4.1-mini": Price(0.40, 1.60),
    "openai:gpt-4.1-nano": Price(0.10, 0.40),
    "openai:gpt-4o": Price(2.50, 10.00),
    "openai:gpt-4o-mini": Price(0.15, 0.60),
    "openai:gpt-4-turbo": Price(10.00, 30.00),
    "openai:gpt-4": Price(30.00, 60.00),
    "openai:gpt-3.5-turbo": Price(0.50, 1.50),
    "openai:o3": Price(2.00, 8.00),
    "openai:o3-mini": Price(1.10, 4.40),
    "openai:o4-mini": Price(1.10, 4.40),
    "anthropic:claude-opus-4-5": Price(5.00, 25.00),
    "anthropic:claude-opus-4-1": Price(15.00, 75.00),
    "anthropic:claude-opus-4": Price(15.00, 75.00),
    "anthropic:claude-sonnet-4-5": Price(3.00, 15.00),
    "anthropic:claude-sonnet-4": Price(3.00, 15.00),
    "anthropic:claude-haiku-4-5": Price(1.00, 5.00),
    "anthropic:claude-3-7-sonnet": Price(3.00, 15.00),
    "anthropic:claude-3-5-sonnet": Price(3.00, 15.00),
    "anthropic:claude-3-5-haiku": Price(0.80, 4.00),
    "anthropic:claude-3-opus": Price(15.00, 75.00),
    "anthropic:claude-3-haiku": Price(0.25, 1.25),
}

_VARIANT_SUFFIX = re.compile(r"-(?:\d{4}-\d{2}-\d{2}|\d{8}|latest)$")


def price_for(kind: str, model: str, base_url: str | None, prices: Mapping[str, Price] = PRICES) -> Price | None:
    """The price of ``model`` on its provider's own API; None for other servers and unknown models."""
    if not is_official(kind, base_url):
        return None
    return prices.get(f"{kind}:{model}") or prices.get(f"{kind}:{_VARIANT_SUFFIX.sub('', model)}")


def _why_unpriced(exchange: Exchange) -> str:
    if is_official(exchange.kind, exchange.base_url):
        return "not in the price table"
    if exchange.kind in IN_PROCESS_KINDS:
        return "a model run in this process, not priced"
    return "a self-hosted or third-party server, not priced"


@dataclass(frozen=True)
class ModelUsage:
    """What one model was asked in a run: requests, answers from cache or replay, failures, tokens, cost.

    ``billed`` counts the tokens of answers a model produced now, ``from_cache`` those served from the
    cache or a replay (free). Models without a price (local servers, unknown models) cost $0, with a
    note in the ledger.
    """

    requests: int = 0
    cache_hits: int = 0
    failures: int = 0
    billed: Usage = Usage()
    from_cache: Usage = Usage()
    cost_usd: float = 0.0


class UsageLedger:
    """Sums tokens and cost per model over every exchange it observes (see ``ObservedBackend``)."""

    def __init__(self, prices: Mapping[str, Price] = PRICES) -> None:
        self.prices = prices
        self._usage: dict[str, ModelUsage] = {}
        self._notes: dict[str, str] = {}

    def observe(self, exchange: Exchange) -> None:
        label = describe(exchange.kind, exchange.request.model, exchange.base_url)
        entry = self._usage.get(label, ModelUsage())
        price = price_for(exchange.kind, exchange.request.model, exchange.base_url, self.prices)
        if price is None and exchange.kind in _PRICED_KINDS:
            self._notes[label] = f"{label}: {_why_unpriced(exchange)}; its cost is counted as $0"
        response = exchange.response
        entry = replace(entry, requests=entry.requests + 1)
        if response is None:
            entry = replace(entry, failures=entry.failures + 1)
        elif response.cached:
            entry = replace(entry, cache_hits=entry.cache_hits + 1, from_cache=entry.from_cache + response.usage)
        else:
            billed = entry.billed + response.usage
            entry = replace(entry, billed=billed, cost_usd=0.0 if price is None else price.cost(billed))
        self._usage[label] = entry

    @property
    def by_model(self) -> Mapping[str, ModelUsage]:
        return dict(self._usage)

    @property
    def notes(self) -> tuple[str, ...]:
        return tuple(self._notes.values())

    @property
    def total_cost_usd(self) -> float:
        return sum(u.cost_usd for u in self._usage.values())

    @property
    def total_billed(self) -> Usage:
        return sum((u.billed for u in self._usage.values()), Usage())

    def summary(self) -> str:
        """One line: ``12 requests (3 from cache), 5,120 + 830 tokens, $0.0211``."""
        requests = sum(u.requests for u in self._usage.values())
        hits = sum(u.cache_hits for u in self._usage.values())
        tokens = self.total_billed
        return (
            f"{requests} request{'s' if requests != 1 else ''} ({hits} from cache), "
            f"{tokens.prompt_tokens:,} + {tokens.completion_tokens:,} tokens, ${self.total_cost_usd:.4f}"
        )

    def to_json(self) -> dict[str, Any]:
        return {
            "models": {
                label: {
                    "requests": u.requests,
                    "cache_hits": u.cache_hits,
                    "failures": u.failures,
                    "prompt_tokens": u.billed.prompt_tokens,
                    "completion_tokens": u.billed.completion_tokens,
                    "cached_prompt_tokens": u.from_cache.prompt_tokens,
                    "cached_completion_tokens": u.from_cache.completion_tokens,
                    "cost_usd": u.cost_usd,
                }
                for label, u in self._usage.items()
            },
            "total_cost_usd": self.total_cost_usd,
            "notes": list(self.notes),
        }
