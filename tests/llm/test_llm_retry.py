"""Backoff arithmetic, Retry-After parsing and the retrying wrapper, with no server."""

from __future__ import annotations

import random
from datetime import UTC, datetime

import pytest
from hypothesis import given
from hypothesis import strategies as st

from autotamp.llm import (
    ChatRequest,
    ChatResponse,
    LLMError,
    RetryingBackend,
    RetryPolicy,
    TransientLLMError,
    conversation,
    retry_after_seconds,
)

REQUEST = ChatRequest("m", conversation(("user", "x")))


@given(retry=st.integers(1, 12), seed=st.integers(0, 2**32), jitter=st.floats(0, 0.9))
def test_backoff_stays_within_the_jitter_band_around_the_capped_exponential(retry, seed, jitter):
    policy = RetryPolicy(base_delay_s=0.5, max_delay_s=8.0, jitter=jitter, seed=seed)
    nominal = min(8.0, 0.5 * 2 ** (retry - 1))
    delay = policy.backoff(retry, random.Random(seed))
    assert nominal * (1 - jitter) - 1e-12 <= delay <= nominal * (1 + jitter) + 1e-12


@pytest.mark.parametrize(
    ("headers", "seconds"),
    [
        ({"Retry-After": "3"}, 3.0),
        ({"retry-after": "1.5"}, 1.5),
        ({"retry-after-ms": "250", "retry-after": "9"}, 0.25),
        ({"Retry-After": "Wed, 21 Oct 2015 07:28:10 GMT"}, 10.0),
        ({"Retry-After": "soon"}, None),
        ({}, None),
    ],
)
def test_retry_after_is_read_as_seconds_milliseconds_or_a_date(headers, seconds):
    now = datetime(2015, 10, 21, 7, 28, 0, tzinfo=UTC)
    assert retry_after_seconds(headers, now=now) == seconds


class Flaky:
    """Fails with the given errors, then answers."""

    kind, base_url, model = "openai", "http://h/v1", "m"

    def __init__(self, *errors: Exception) -> None:
        self.errors = list(errors)
        self.calls = 0

    def complete(self, request):
        self.calls += 1
        if self.errors:
            raise self.errors.pop(0)
        return ChatResponse("ok")


def transient(retry_after=None):
    return TransientLLMError(
        "openai:m at http://h/v1", "HTTP 429 (rate limited)", "wait", status=429, retry_after=retry_after
    )


def test_transient_failures_are_retried_until_an_answer():
    waits: list[float] = []
    inner = Flaky(transient(), transient(retry_after=5.0))
    answer = RetryingBackend(inner, RetryPolicy(base_delay_s=0.1, jitter=0), waits.append).complete(REQUEST)
    assert answer.text == "ok" and inner.calls == 3
    assert waits == [pytest.approx(0.1), pytest.approx(5.0)]


def test_a_permanent_failure_is_not_retried():
    inner = Flaky(LLMError("HTTP 404"))
    with pytest.raises(LLMError, match="HTTP 404"):
        RetryingBackend(inner, sleep=lambda s: None).complete(REQUEST)
    assert inner.calls == 1


def test_a_server_asking_for_a_very_long_wait_ends_the_retries_at_once():
    inner = Flaky(transient(retry_after=3600))
    with pytest.raises(LLMError, match=r"the server asks to wait 3600 s \(more than 120 s\); retry later"):
        RetryingBackend(inner, sleep=lambda s: pytest.fail("must not wait")).complete(REQUEST)
    assert inner.calls == 1


def test_one_try_means_no_retry_and_says_so():
    inner = Flaky(transient())
    with pytest.raises(LLMError, match=r"^openai:m at http://h/v1: HTTP 429 \(rate limited\) after 1 try; wait$"):
        RetryingBackend(inner, RetryPolicy(tries=1)).complete(REQUEST)


@pytest.mark.parametrize("fields", [{"tries": 0}, {"jitter": 1.0}, {"base_delay_s": -1}])
def test_nonsense_policies_are_refused(fields):
    with pytest.raises(ValueError):
        RetryPolicy(**fields)
