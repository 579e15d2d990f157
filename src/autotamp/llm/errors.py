"""Errors of the LLM layer, and the redaction that keeps API keys out of every message."""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass, field

REDACTED = "[redacted]"
MIN_SECRET_LENGTH = 6

# Things that look like credentials even when we do not know them: OpenAI/Anthropic style keys and
# bearer tokens (servers sometimes echo the header they were sent).
_KEY_PATTERN = re.compile(r"\b(?:sk|pk|rk)-[A-Za-z0-9_\-]{6,}|\bBearer\s+[A-Za-z0-9._~+/=\-]{6,}")


@dataclass(frozen=True)
class Secret:
    """An API key. Its repr and str never show the value; call ``reveal()`` where the SDK needs it."""

    value: str = field(repr=False)

    def reveal(self) -> str:
        return self.value

    def __str__(self) -> str:
        return REDACTED


def redact(text: str, secrets: Iterable[Secret | str] = ()) -> str:
    """``text`` with the given secrets, and anything shaped like a key or bearer token, replaced."""
    for secret in secrets:
        value = secret.reveal() if isinstance(secret, Secret) else secret
        if len(value) >= MIN_SECRET_LENGTH:
            text = text.replace(value, REDACTED)
    return _KEY_PATTERN.sub(REDACTED, text)


def one_line(text: str, limit: int = 300) -> str:
    """``text`` collapsed to one line of at most ``limit`` characters."""
    flat = " ".join(text.split())
    return flat if len(flat) <= limit else flat[: limit - 1] + "…"


class LLMError(Exception):
    """A one-line, user-facing failure of the LLM layer; anything shaped like a key is redacted.

    ``status`` is the HTTP status when a server answered with an error, ``param`` the request field
    it objected to when it said so.
    """

    def __init__(self, message: str, *, status: int | None = None, param: str | None = None) -> None:
        super().__init__(redact(one_line(message, limit=600)))
        self.status = status
        self.param = param

    @property
    def message(self) -> str:
        return str(self)


class TransientLLMError(LLMError):
    """A failure worth retrying: rate limit, server error, time-out or lost connection.

    ``reason`` is what happened ("HTTP 500"), ``hint`` what to do if it persists, and ``retry_after``
    the wait the server asked for, in seconds.
    """

    def __init__(
        self,
        label: str,
        reason: str,
        hint: str,
        *,
        status: int | None = None,
        retry_after: float | None = None,
    ) -> None:
        super().__init__(f"{label}: {reason}; {hint}", status=status)
        self.label = label
        self.reason = redact(one_line(reason))
        self.hint = hint
        self.retry_after = retry_after
