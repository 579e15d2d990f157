"""``autotamp dataset export``: each case of a run with its generated STL and trajectory, one file each.

The layout follows the paper's published cases: ``DIR/<method>/<suite>/<case>.json`` holding the
case (instruction, gold STL, scenario, starts, goals, time limit, seed), what the method wrote
(STL), its trajectory (timed waypoints per agent) and the verdict; ``DIR/index.jsonl`` lists
them all.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable
from pathlib import Path

from autotamp.evaluate.dataset import Case
from autotamp.evaluate.results import RESULTS_NAME, read_results

__all__ = ["case_file_name", "export_run"]

_VERDICT_KEYS = (
    "status",
    "failure",
    "detail",
    "stl",
    "plan",
    "robustness",
    "seconds",
    "prompt_tokens",
    "completion_tokens",
    "cost_usd",
)


def case_file_name(case_id: str) -> str:
    """A file name for a case id (its ``/`` become ``__``)."""
    return re.sub(r"[^A-Za-z0-9_.+-]", "_", case_id.replace("/", "__")) + ".json"


def export_run(run: str | Path, out: str | Path, cases: Iterable[Case]) -> int:
    """Write every finished case of the run in ``run`` under ``out``; returns how many were written."""
    run, out = Path(run), Path(out)
    if not (run / RESULTS_NAME).is_file():
        raise FileNotFoundError(
            f"no {RESULTS_NAME} in {run}; give the --out directory of an 'autotamp eval' run"
        )
    by_id = {case.id: case for case in cases}
    written = 0
    out.mkdir(parents=True, exist_ok=True)
    with (out / "index.jsonl").open("w", encoding="utf-8") as index:
        for record in read_results(run / RESULTS_NAME):
            case = by_id.get(record["case"])
            if case is None or record["status"] == "not_applicable":
                continue
            path = out / record["method"] / case.suite / case_file_name(case.id)
            path.parent.mkdir(parents=True, exist_ok=True)
            entry = {
                "case": case.to_json(),
                "method": record["method"],
                **{k: record.get(k) for k in _VERDICT_KEYS},
            }
            path.write_text(json.dumps(entry, indent=1) + "\n", encoding="utf-8")
            index.write(
                json.dumps(
                    {
                        "case": case.id,
                        "method": record["method"],
                        "status": record["status"],
                        "failure": record["failure"],
                        "file": str(path.relative_to(out)),
                    }
                )
                + "\n"
            )
            written += 1
    return written
