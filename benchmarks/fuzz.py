"""Fuzz the input boundaries at scale: every loader and the CLI's values, one table row per kind.

    .venv/bin/python benchmarks/fuzz.py                        # 3000 inputs per kind, seed 0
    .venv/bin/python benchmarks/fuzz.py --total 100000         # 100,000 inputs over all kinds
    .venv/bin/python benchmarks/fuzz.py --count 500 --seed 7 --kinds plan,CLI
    .venv/bin/python benchmarks/fuzz.py --resources            # the resource cases: time, peak memory

The strategies are the tests' (tests/fuzz_strategies.py, ``all_kinds``): scenario files, plan
files, transcripts (``plan --replay``), recordings (``--model replay:FILE``), scripted answer
files, dataset files (``eval --dataset``), the config TOML, result files (``report``) and
command-line values (solve, verify, eval, plan, check, run in process).  Columns: inputs; accepted (loaded, and for plans verified or reported
violations; for the CLI: got to the work); rejected with a clear one-line error of the loader's
own type; crashed (any other exception, a warning, a traceback or an unclear error); wrongly
verified (a plan that verifies but is not the original and clearly breaks the task by an
independent check).  Seeded and reproducible; the first few crashes are printed under the table.

``--resources`` runs the resource cases instead (tests/resource_cases.py: 10,000 regions, 200
agents, 10,000 atoms, nesting 500 deep, a 1e9 s horizon, a 1 MB instruction), each in a fresh
process, and prints how each ended with its wall time and peak memory.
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

from fuzz_strategies import OUTCOMES, Outcome, all_kinds  # noqa: E402
from resource_cases import CASES, measure  # noqa: E402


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
    parser.add_argument("--total", type=int, default=None, help="inputs over all kinds, split evenly (overrides --count)")
    parser.add_argument("--seed", type=int, default=0, help="hypothesis seed (default 0)")
    parser.add_argument("--kinds", default="", help="comma-separated parts of kind names to run (default: all)")
    parser.add_argument("--resources", action="store_true", help="run the resource cases instead")
    args = parser.parse_args()
    if args.resources:
        resources()
        return
    with tempfile.TemporaryDirectory() as name:
        kinds = all_kinds(Path(name))
        wanted = [part.strip() for part in args.kinds.split(",") if part.strip()]
        chosen = {kind: pair for kind, pair in kinds.items() if not wanted or any(w in kind for w in wanted)}
        count = args.count if args.total is None else -(-args.total // len(chosen))
        print(f"seed {args.seed}, {count} inputs per kind, {len(chosen)} kinds", flush=True)
        print("| input kind | inputs | " + " | ".join(OUTCOMES) + " | seconds |")
        print("|---|---:|" + "---:|" * (len(OUTCOMES) + 1), flush=True)
        problems: list[str] = []
        totals: Counter[str] = Counter()
        began_all = time.perf_counter()
        for kind, (strategy, outcome) in chosen.items():
            began = time.perf_counter()
            counts, crashes = tally(strategy, outcome, count, args.seed)
            totals += counts
            cells = " | ".join(str(counts[o]) for o in OUTCOMES)
            print(f"| {kind} | {sum(counts.values())} | {cells} | {time.perf_counter() - began:.0f} |", flush=True)
            problems += [f"{kind}: {c}" for c in crashes[:5]]
        cells = " | ".join(str(totals[o]) for o in OUTCOMES)
        print(f"| **all** | {sum(totals.values())} | {cells} | {time.perf_counter() - began_all:.0f} |")
    for problem in problems:
        print(problem)


def resources() -> None:
    """The resource cases, one row each."""
    print("| case | limit (s) | outcome | seconds | peak memory (MB) | what it said |")
    print("|---|---:|---|---:|---:|---|", flush=True)
    for name in CASES:
        case = measure(name)
        said = case.detail if len(case.detail) <= 160 else case.detail[:157] + "..."
        print(f"| {name} | {case.limit_s:.0f} | {case.kind} | {case.seconds:.1f} | {case.peak_mb:.0f} | {said} |", flush=True)


if __name__ == "__main__":
    main()
