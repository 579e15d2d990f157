"""Fuzz the input boundaries at scale: mutated scenario files and plan files, one table row per kind.

    .venv/bin/python benchmarks/fuzz.py                  # 3000 inputs per kind, seed 0
    .venv/bin/python benchmarks/fuzz.py --count 500 --seed 7

The strategies are the tests' (tests/fuzz_strategies.py).  Columns: inputs; accepted (loaded, and
for plans verified or reported violations); rejected with a clear one-line error of the loader's
own type; crashed (any other exception, a warning, or an unclear error); wrongly verified (a plan
that verifies but is not the original and clearly breaks the task by an independent check).
Seeded and reproducible; the first few crashes are printed under the table.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import Any

from hypothesis import HealthCheck, Phase, given, seed, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from fuzz_strategies import (  # noqa: E402
    OUTCOMES,
    Outcome,
    builtin_scenarios,
    houseworld_case,
    plan_outcome,
    plan_texts,
    scenario_inputs,
    scenario_outcome,
)


def tally(
    strategy: st.SearchStrategy[Any], outcome: Callable[[Any], tuple[Outcome, str]], count: int, seed_value: int
) -> tuple[Counter[str], list[str]]:
    """Outcomes of ``count`` inputs drawn from ``strategy`` with ``seed_value``, and the crash messages."""
    counts: Counter[str] = Counter()
    crashes: list[str] = []

    @seed(seed_value)
    @settings(
        max_examples=count, deadline=None, database=None, phases=[Phase.generate], suppress_health_check=list(HealthCheck)
    )
    @given(strategy)
    def run(item: Any) -> None:
        result, message = outcome(item)
        counts[result] += 1
        if result in ("crashed", "wrongly verified"):
            crashes.append(f"{result}: {message}")

    run()
    return counts, crashes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=3000, help="inputs per kind (default 3000)")
    parser.add_argument("--seed", type=int, default=0, help="hypothesis seed (default 0)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        case = houseworld_case()
        kinds: dict[str, tuple[st.SearchStrategy[Any], Callable[[Any], tuple[Outcome, str]]]] = {
            "scenario file": (scenario_inputs(builtin_scenarios()), lambda item: scenario_outcome(item, folder)),
            "plan file": (plan_texts(case.data), lambda text: plan_outcome(text, case, folder)),
        }
        print("| input kind | inputs | " + " | ".join(OUTCOMES) + " | seconds |")
        print("|---|---:|" + "---:|" * (len(OUTCOMES) + 1))
        problems: list[str] = []
        for kind, (strategy, outcome) in kinds.items():
            began = time.perf_counter()
            counts, crashes = tally(strategy, outcome, args.count, args.seed)
            cells = " | ".join(str(counts[o]) for o in OUTCOMES)
            print(f"| {kind} | {sum(counts.values())} | {cells} | {time.perf_counter() - began:.0f} |")
            problems += [f"{kind}: {c}" for c in crashes[:5]]
    for problem in problems:
        print(problem)


if __name__ == "__main__":
    main()
