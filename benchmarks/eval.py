"""Time the oracle + offline evaluation of every scenario (about 1,500 cases) with worker processes.

    python benchmarks/eval.py                       # the full run: every case, --jobs 2
    python benchmarks/eval.py --limit 5             # 5 cases per scenario, extrapolated to all
    python benchmarks/eval.py --scenarios houseworld1,houseworld2

Prints the wall time, the success tables and, for a subset, the full run's time extrapolated
from the mean seconds per case of each scenario (cases run in parallel on ``--jobs`` workers).
The target (issue 7) is under 30 minutes on 2 cores for the full run.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections import Counter
from pathlib import Path

from autotamp.evaluate.dataset import load_cases, select_cases
from autotamp.evaluate.methods import expand_methods
from autotamp.evaluate.report import TABLES, load_summary, markdown_table
from autotamp.evaluate.results import read_results
from autotamp.evaluate.runner import RunSettings, run_evaluation

METHODS = ["oracle", "offline"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument(
        "--limit", type=int, default=None, help="cases per scenario (default: all)"
    )
    parser.add_argument("--plan-time-limit", type=float, default=60.0)
    parser.add_argument(
        "--scenarios", default="", help="comma-separated suites (default: all six)"
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        help="run directory (default: a fresh temporary one)",
    )
    args = parser.parse_args()

    suites = [name for name in args.scenarios.split(",") if name]
    everything = select_cases(load_cases(), suites)
    cases = select_cases(everything, suites, args.limit)
    out = args.out or Path(tempfile.mkdtemp(prefix="autotamp-bench-"))
    settings = RunSettings(plan_time_limit=args.plan_time_limit)
    started = time.perf_counter()
    run_evaluation(cases, expand_methods(METHODS), settings, out, jobs=args.jobs)
    wall = time.perf_counter() - started

    records = read_results(out / "results.jsonl")
    print(
        f"{len(cases)} cases x {len(METHODS)} methods, --jobs {args.jobs}, planner {args.plan_time_limit:g} s/call: "
        f"{wall:.1f} s wall ({out})"
    )
    if len(cases) < len(everything):
        totals = Counter(c.suite for c in everything)
        seconds = {
            s: [r["seconds"] for r in records if r["suite"] == s] for s in totals
        }
        estimate = (
            sum(
                totals[s] * len(METHODS) * sum(v) / len(v)
                for s, v in seconds.items()
                if v
            )
            / args.jobs
        )
        per_suite = ", ".join(
            f"{s} {sum(v) / len(v):.2f} s" for s, v in seconds.items() if v
        )
        print(f"mean seconds per case and method: {per_suite}")
        print(
            f"extrapolated full run ({len(everything)} cases): {estimate / 60:.1f} min on {args.jobs} workers"
        )
    summary = load_summary(out)
    for caption, suites in TABLES:
        present = [s for s in suites if s in summary.suites]
        if not present:
            continue
        rows = [["Method", *present]] + [
            [
                m,
                *(
                    f"{summary.cell(m, s).text()} ({summary.cell(m, s).successes}/{summary.cell(m, s).total})"
                    for s in present
                ),
            ]
            for m in summary.methods
        ]
        print(f"\n{caption}\n{markdown_table(rows)}")


if __name__ == "__main__":
    main()
