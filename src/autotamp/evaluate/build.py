"""``autotamp dataset build``: generate the cases, add their time limits, write the versioned file."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

from autotamp.evaluate.dataset import (
    Case,
    cases_path,
    generate_cases,
    read_cases,
    with_limits,
    write_cases,
)
from autotamp.evaluate.limits import DEFAULT_LIMITS, Limit, LimitOptions, compute_limits

__all__ = ["build_dataset", "stale_cases"]


def _known_limits(path: Path) -> dict[str, Limit]:
    """The limits already in the file at ``path`` (none when it is missing or of another version)."""
    try:
        return {
            c.limit_key: (c.time_limit, c.limit_source)
            for c in read_cases(path)
            if c.limit_source.startswith(("gold", "unavailable"))
        }
    except ValueError:
        return {}


def build_dataset(
    path: str | Path | None = None,
    options: LimitOptions = DEFAULT_LIMITS,
    jobs: int = 1,
    progress: Callable[[str, Limit], None] = lambda key, limit: None,
) -> tuple[Path, list[Case]]:
    """Write the dataset with time limits to ``path`` (default: the package's file); reuse known limits."""
    target = Path(path) if path is not None else cases_path()
    cases = generate_cases()
    limits = compute_limits(cases, _known_limits(target), options, jobs, progress)
    built = list(with_limits(cases, limits))
    return write_cases(built, target), built


def stale_cases(built: list[Case]) -> list[str]:
    """Ids of cases that differ from a fresh generation, time limits aside (empty: up to date)."""
    fresh = {c.id: c for c in generate_cases()}
    ids = {c.id for c in built}
    changed = [
        c.id
        for c in built
        if c.id not in fresh or _without_limit(fresh[c.id]) != _without_limit(c)
    ]
    return sorted(changed + [i for i in fresh if i not in ids])


def _without_limit(case: Case) -> Case:
    return replace(case, time_limit=None, limit_source="")
