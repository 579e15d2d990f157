"""Hard time limits of cases: the finish time of the gold-spec, time-optimal plan at reduced speed.

The rule (design note, scenarios): plan the gold STL with every agent's vmax scaled by the
scenario's ``time_limit_rule.speed_factor`` (0.8) and take the latest finish time.  Planning is
expensive, so ``autotamp dataset build`` computes each limit once per task, instance and draw and
stores it in the built dataset; a rebuild reuses every limit whose key is unchanged.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, replace

from autotamp.evaluate.dataset import Case, case_scenario, scenario_instance
from autotamp.evaluate.workers import WorkerPool
from autotamp.planner import SolveOptions, plan
from autotamp.verify import finish_time
from autotamp.world.model import Scenario

__all__ = [
    "DEFAULT_LIMITS",
    "LimitOptions",
    "compute_limit",
    "compute_limits",
    "needs_limit",
    "slowed",
]

Limit = tuple[float | None, str]
"""A limit and where it came from: ``gold@0.8vmax/optimal``, ``.../feasible``, or ``unavailable: why``."""


@dataclass(frozen=True)
class LimitOptions:
    """How hard the build tries for each gold plan."""

    time_limit: float = 120.0
    """Planner seconds per limit; a plan found but not proven optimal gives a looser limit."""
    retry_unavailable: bool = False
    """Plan again the limits an earlier build found no gold plan for (else they are kept as they are)."""


DEFAULT_LIMITS = LimitOptions()


def needs_limit(case: Case) -> bool:
    """Whether the case's scenario sets its limit by the gold-plan rule."""
    return scenario_instance(case.scenario).time_limit_rule is not None


def slowed(scenario: Scenario, factor: float) -> Scenario:
    """``scenario`` with every agent's vmax scaled by ``factor``."""
    return replace(
        scenario,
        agents=tuple(replace(a, vmax=a.vmax * factor) for a in scenario.agents),
    )


def compute_limit(case: Case, options: LimitOptions = DEFAULT_LIMITS) -> Limit:
    """The case's hard time limit by the gold-plan rule (None with the reason when no plan was found)."""
    rule = scenario_instance(case.scenario).time_limit_rule
    if rule is None:
        return case.time_limit, case.limit_source
    world = slowed(
        case_scenario(case.scenario, case.starts, case.goals, None), rule.speed_factor
    )
    result = plan(
        world, case.gold, SolveOptions(time_limit=options.time_limit, diagnose=False)
    )
    if not result.ok or result.plan is None:
        return (
            None,
            f"unavailable: gold plan at {rule.speed_factor:g} x vmax {result.status}",
        )
    finish = max(finish_time(trajectory) for trajectory in result.plan)
    return round(finish, 6), f"gold@{rule.speed_factor:g}vmax/{result.status}"


def _compute(case: Case, options: LimitOptions) -> tuple[str, Limit]:
    return case.limit_key, compute_limit(case, options)


def _lost(task: tuple[Case, LimitOptions], why: str) -> tuple[str, Limit]:
    """The limit of a case whose worker died on it (or whose planning raised)."""
    return task[0].limit_key, (None, f"unavailable: {why}")


def compute_limits(
    cases: Iterable[Case],
    known: Mapping[str, Limit] = {},
    options: LimitOptions = DEFAULT_LIMITS,
    jobs: int = 1,
    progress: Callable[[str, Limit], None] = lambda key, limit: None,
) -> dict[str, Limit]:
    """Limits for every case that needs one, by :attr:`Case.limit_key`, reusing ``known`` ones.

    With ``jobs > 1`` the cases are planned in the worker processes of a run
    (:class:`~autotamp.evaluate.workers.WorkerPool`), which never outlive the build.
    """
    todo: dict[str, Case] = {}
    limits: dict[str, Limit] = {}
    for case in cases:
        if not needs_limit(case):
            continue
        if case.limit_key in known and (
            known[case.limit_key][0] is not None or not options.retry_unavailable
        ):
            limits[case.limit_key] = known[case.limit_key]
        else:
            todo.setdefault(case.limit_key, case)
    for key, limit in _planned([(case, options) for case in todo.values()], jobs):
        limits[key] = limit
        progress(key, limit)
    return limits


def _planned(work: list[tuple[Case, LimitOptions]], jobs: int) -> Iterator[tuple[str, Limit]]:
    """Each case's limit as it is found; in ``jobs`` worker processes when there is more than one."""
    if jobs > 1 and len(work) > 1:
        with WorkerPool(_compute, jobs, _lost) as pool:
            yield from pool.run(work)
    else:
        yield from (_compute(*task) for task in work)
