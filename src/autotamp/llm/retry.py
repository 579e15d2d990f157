"""Retries with exponential backoff and seeded jitter, honouring the server's Retry-After."""

from __future__ import annotations

import logging
import random
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from datetime import UTC, datetime
from email.utils import parsedate_to_datetime

from .chat import BackendWrapper, ChatBackend, ChatRequest, ChatResponse, describe
from .errors import LLMError, TransientLLMError

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class RetryPolicy:
    """How often and how patiently to retry transient failures.

    The wait before retry ``k`` (1-based) is ``min(max_delay_s, base_delay_s * 2**(k-1))`` scaled by a
    factor drawn uniformly from ``[1 - jitter, 1 + jitter]`` (seeded), and never shorter than the
    server's Retry-After. A server asking for more than ``max_retry_after_s`` ends the retries.
    """

    tries: int = 4
    base_delay_s: float = 1.0
    max_delay_s: float = 30.0
    jitter: float = 0.25
    max_retry_after_s: float = 120.0
    seed: int = 0

    def __post_init__(self) -> None:
        if self.tries < 1:
            raise ValueError(f"tries must be at least 1, not {self.tries}")
        if self.base_delay_s < 0 or self.max_delay_s < 0:
            raise ValueError("retry delays must be >= 0")
        if not 0 <= self.jitter < 1:
            raise ValueError(f"jitter must be in [0, 1), not {self.jitter}")

    def backoff(self, retry: int, rng: random.Random) -> float:
        """The jittered wait before retry number ``retry`` (1-based)."""
        nominal = min(self.max_delay_s, self.base_delay_s * 2.0 ** (retry - 1))
        return nominal * rng.uniform(1.0 - self.jitter, 1.0 + self.jitter)


NO_RETRY = RetryPolicy(tries=1)


def retry_after_seconds(headers: Mapping[str, str], now: datetime | None = None) -> float | None:
    """The wait a server asks for in ``retry-after-ms`` or ``Retry-After`` (seconds or an HTTP date)."""
    lowered = {k.lower(): v for k, v in headers.items()}
    try:
        if "retry-after-ms" in lowered:
            return max(0.0, float(lowered["retry-after-ms"]) / 1000.0)
        value = lowered.get("retry-after")
        if value is None:
            return None
        try:
            return max(0.0, float(value))
        except ValueError:
            when = parsedate_to_datetime(value)
            return max(0.0, (when - (now or datetime.now(UTC))).total_seconds())
    except (TypeError, ValueError):
        return None


def _tries(n: int) -> str:
    return f"{n} {'try' if n == 1 else 'tries'}"


class RetryingBackend(BackendWrapper):
    """Retries the inner back end's transient failures; the last one becomes a clear ``LLMError``."""

    def __init__(
        self,
        inner: ChatBackend,
        policy: RetryPolicy = RetryPolicy(),
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        super().__init__(inner)
        self.policy = policy
        self._sleep = sleep
        self._rng = random.Random(policy.seed)

    def complete(self, request: ChatRequest) -> ChatResponse:
        attempt = 0
        while True:
            attempt += 1
            try:
                return self.inner.complete(request)
            except TransientLLMError as error:
                self._sleep(self._wait_or_give_up(error, attempt, describe(self.kind, request.model, self.base_url)))

    def _wait_or_give_up(self, error: TransientLLMError, attempt: int, label: str) -> float:
        """The wait before the next try, or the final ``LLMError`` when there is none."""
        asked = error.retry_after
        if asked is not None and asked > self.policy.max_retry_after_s:
            raise LLMError(
                f"{label}: {error.reason}; the server asks to wait {asked:.0f} s "
                f"(more than {self.policy.max_retry_after_s:.0f} s); retry later",
                status=error.status,
            ) from None
        if attempt >= self.policy.tries:
            raise LLMError(
                f"{label}: {error.reason} after {_tries(attempt)}; {error.hint}", status=error.status
            ) from None
        delay = max(self.policy.backoff(attempt, self._rng), asked or 0.0)
        logger.info("%s: %s; retry %d of %d in %.2f s", label, error.reason, attempt, self.policy.tries - 1, delay)
        return delay
