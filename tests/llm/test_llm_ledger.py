"""Token and cost accounting."""

from __future__ import annotations

import pytest

from autotamp.llm import PRICES, ChatRequest, ChatResponse, Exchange, Price, Usage, UsageLedger, conversation, price_for

REQUEST = ChatRequest("gpt-4o", conversation(("user", "x")))


def exchange(
    model="gpt-4o",
    kind="openai",
    base_url="https://api.openai.com/v1",
    *,
    usage=Usage(1000, 100),
    cached=False,
    error=None,
):
    request = ChatRequest(model, REQUEST.messages)
    response = None if error else ChatResponse("ok", usage, model, cached=cached)
    return Exchange(kind, base_url, request, response, error)


def test_tokens_and_cost_are_summed_per_model_from_the_price_table():
    ledger = UsageLedger()
    ledger.observe(exchange(usage=Usage(1_000_000, 0)))
    ledger.observe(exchange(usage=Usage(0, 500_000)))
    ledger.observe(exchange("gpt-4o-mini", usage=Usage(2_000_000, 1_000_000)))
    usage = ledger.by_model["openai:gpt-4o at https://api.openai.com/v1"]
    assert (usage.requests, usage.billed) == (2, Usage(1_000_000, 500_000))
    assert usage.cost_usd == pytest.approx(2.50 + 5.00)
    assert ledger.total_cost_usd == pytest.approx(7.50 + 2 * 0.15 + 0.60)
    assert ledger.notes == ()


def test_answers_from_the_cache_cost_nothing_and_are_counted_apart():
    ledger = UsageLedger()
    ledger.observe(exchange(usage=Usage(1000, 10), cached=True))
    ledger.observe(exchange(error="HTTP 500 after 4 tries"))
    (usage,) = ledger.by_model.values()
    assert (usage.requests, usage.cache_hits, usage.failures) == (2, 1, 1)
    assert usage.billed == Usage() and usage.from_cache == Usage(1000, 10)
    assert ledger.total_cost_usd == 0
    assert ledger.summary() == "2 requests (1 from cache), 0 + 0 tokens, $0.0000"


def test_local_servers_and_unknown_models_cost_zero_with_a_note():
    ledger = UsageLedger()
    ledger.observe(exchange("gpt-4o", base_url="http://127.0.0.1:8000/v1"))
    ledger.observe(exchange("my-finetune"))
    ledger.observe(exchange("scripted", kind="scripted", base_url=None))
    assert ledger.total_cost_usd == 0
    assert ledger.notes == (
        "openai:gpt-4o at http://127.0.0.1:8000/v1: a self-hosted or third-party server, not priced; "
        "its cost is counted as $0",
        "openai:my-finetune at https://api.openai.com/v1: not in the price table; its cost is counted as $0",
    )


@pytest.mark.parametrize(
    ("model", "expected"),
    [
        ("gpt-4o-2024-08-06", "openai:gpt-4o"),
        ("gpt-4o-mini", "openai:gpt-4o-mini"),
        ("gpt-4.1-mini-2025-04-14", "openai:gpt-4.1-mini"),
        ("gpt-4o-audio-preview", None),  # a different product, not a dated gpt-4o
        ("gpt-4.5-preview", None),
    ],
)
def test_dated_variants_take_their_models_price_and_nothing_else_does(model, expected):
    assert price_for("openai", model, None) == (None if expected is None else PRICES[expected])


def test_claude_model_ids_are_priced():
    assert price_for("anthropic", "claude-sonnet-4-5-20250929", "https://api.anthropic.com") == Price(3.0, 15.0)
    assert price_for("anthropic", "claude-3-5-haiku-latest", None) == Price(0.80, 4.00)


def test_a_custom_price_table_can_be_passed():
    ledger = UsageLedger(prices={"openai:house-model": Price(1.0, 2.0)})
    ledger.observe(exchange("house-model", usage=Usage(500_000, 500_000)))
    assert ledger.total_cost_usd == pytest.approx(1.5)
    assert ledger.to_json()["models"]["openai:house-model at https://api.openai.com/v1"]["cost_usd"] == pytest.approx(
        1.5
    )
