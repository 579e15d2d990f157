"""One evaluation case, the value a method is run on and the evaluation builds, judges and records.

How cases are generated from the paraphrase set, built and loaded is :mod:`autotamp.evaluate.dataset`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from functools import lru_cache
from typing import Any

from autotamp.world.files import load_scenario
from autotamp.world.model import Scenario

__all__ = ["Case", "case_scenario", "scenario_instance"]


@dataclass(frozen=True)
class Case:
    """One evaluation case: an instruction in one scenario instance with one start/goal draw.

    ``starts``/``goals`` are in the scenario's agent order (a goal None: the agent has none);
    ``time_limit`` is the hard limit (None: none); ``limit_source`` says where it came from.
    """

    id: str
    suite: str
    scenario: str
    task_id: str
    paraphrase_id: str
    split: str
    instruction: str
    gold: str
    draw: int
    rule: str
    seed: int
    starts: tuple[tuple[float, ...], ...]
    goals: tuple[tuple[float, ...] | None, ...]
    multi_agent: bool
    time_limit: float | None = None
    limit_source: str = "none"

    def world(self) -> Scenario:
        """The case's scenario: the instance with this case's starts, goals and time limit."""
        return case_scenario(self.scenario, self.starts, self.goals, self.time_limit)

    @property
    def limit_key(self) -> str:
        """What the time limit depends on: the instance, the gold spec and the drawn starts and goals."""
        return f"{self.scenario}|{self.task_id}|d{self.draw}|{self.seed}|{self.starts!r}|{self.goals!r}"

    def to_json(self) -> dict[str, Any]:
        data = asdict(self)
        data["starts"] = [list(p) for p in self.starts]
        data["goals"] = [None if g is None else list(g) for g in self.goals]
        return data

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Case:
        fields = dict(data)
        fields["starts"] = tuple(tuple(float(x) for x in p) for p in fields["starts"])
        fields["goals"] = tuple(
            None if g is None else tuple(float(x) for x in g) for g in fields["goals"]
        )
        return cls(**fields)


@lru_cache(maxsize=64)
def scenario_instance(name: str) -> Scenario:
    """The built-in scenario ``name``, loaded once per process."""
    return load_scenario(name)


def case_scenario(
    name: str,
    starts: Sequence[Sequence[float]],
    goals: Sequence[Sequence[float] | None],
    time_limit: float | None,
) -> Scenario:
    """Scenario ``name`` with the given starts, goals (None keeps none) and hard time limit."""
    base = scenario_instance(name)
    named_goals = {a.name: g for a, g in zip(base.agents, goals) if g is not None}
    world = base.with_starts(list(starts)).with_goals(named_goals)
    return world.with_time_limit(
        time_limit if time_limit is not None else base.time_limit
    )
