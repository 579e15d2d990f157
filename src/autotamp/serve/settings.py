"""What one ``autotamp serve`` instance allows: where it listens, which model, and its limits."""

from __future__ import annotations

import ipaddress
from dataclasses import dataclass

__all__ = ["ServeSettings", "is_loopback"]


def is_loopback(host: str) -> bool:
    """Whether ``host`` is only reachable from this machine (127.0.0.0/8, ::1, localhost)."""
    if host.casefold() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


@dataclass(frozen=True)
class ServeSettings:
    """The server's settings; every limit guards the machine against one page or script."""

    host: str = "127.0.0.1"
    port: int = 8000
    model: str | None = None
    """The model the page may choose besides the offline translator (``KIND:NAME[@URL]``); None: offline only."""
    jobs: int = 2
    """Jobs that run at once, each in its own process."""
    queue: int = 8
    """Jobs that may wait for a free worker; one more is refused with 429."""
    time_limit: float = 30.0
    """Planner seconds per job, all planning calls of its loop together."""
    job_timeout: float = 300.0
    """Wall-clock seconds after which a job is stopped, model calls included."""
    max_instruction: int = 2000
    """Characters in an instruction."""
    max_upload: int = 256 * 1024
    """Bytes of an uploaded scenario file."""
    max_body: int = 512 * 1024
    """Bytes of any request body."""
    keep_jobs: int = 200
    """Finished jobs kept for their downloads; the oldest are forgotten first."""
    keep_uploads: int = 50
    """Uploaded scenarios kept; the oldest are forgotten first."""
    cache: bool = True
    """Answer repeated model requests from the on-disk cache."""
    warm_up: bool = True
    """Read every built-in scenario at start, so that the first page is as quick as the next."""

    def __post_init__(self) -> None:
        if self.jobs < 1 or self.queue < 0:
            raise ValueError(f"--jobs must be at least 1 (got {self.jobs}) and the queue not negative")
        if not 0 < self.port < 65536:
            raise ValueError(f"--port {self.port}: choose a port between 1 and 65535")
        if not self.time_limit > 0 or not self.job_timeout > 0:
            raise ValueError("the planner time and the job time-out must be positive")

    @property
    def local_only(self) -> bool:
        """Whether the server listens on a loopback address only."""
        return is_loopback(self.host)
