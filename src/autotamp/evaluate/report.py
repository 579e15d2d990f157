"""``autotamp report DIR``: the paper's tables from a results file, as Markdown, CSV, LaTeX and a chart.

Table I holds the single-agent scenarios (HouseWorld1, HouseWorld2, Chip's Challenge), Table II
the multi-agent ones (Overcooked, Rover, Wall); rows are methods, cells success rates in percent
over the cases a method applies to (``n/a``: single-agent methods on team scenarios; ``skipped``:
the method could not run, with the reason below the table).  Harness errors count as failures.
"""

from __future__ import annotations

import csv
import io
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from autotamp.evaluate.checkers import FAILURE_CLASSES
from autotamp.evaluate.dataset import SUITES
from autotamp.evaluate.methods import all_methods
from autotamp.evaluate.results import RESULTS_NAME, RUN_NAME, read_results, read_run_file

__all__ = [
    "TABLES",
    "Cell",
    "Summary",
    "chart",
    "latex",
    "load_summary",
    "markdown",
    "markdown_table",
    "summarize",
    "table_csv",
    "write_report",
]

TABLES: tuple[tuple[str, tuple[str, ...]], ...] = (
    (
        "Table I: single-agent scenarios",
        tuple(s.name for s in SUITES if not s.multi_agent),
    ),
    ("Table II: multi-agent scenarios", tuple(s.name for s in SUITES if s.multi_agent)),
)
_TITLES = {s.name: s.title for s in SUITES}


@dataclass(frozen=True)
class Cell:
    """One method on one scenario: successes out of the applicable cases (and how many were n/a)."""

    successes: int = 0
    total: int = 0
    not_applicable: int = 0

    @property
    def rate(self) -> float | None:
        return None if self.total == 0 else 100.0 * self.successes / self.total

    def text(self, skipped: bool = False) -> str:
        if self.total:
            return f"{self.rate:.1f}"
        if self.not_applicable:
            return "n/a"
        return "skipped" if skipped else "-"


@dataclass(frozen=True)
class Summary:
    """Everything the report shows, computed from the records alone."""

    methods: tuple[str, ...]
    suites: tuple[str, ...]
    cells: Mapping[tuple[str, str], Cell]
    failures: Mapping[str, Mapping[str, int]]
    costs: Mapping[str, Mapping[str, float]]
    skipped: Mapping[str, str] = field(default_factory=dict)
    titles: Mapping[str, str] = field(default_factory=dict)

    def cell(self, method: str, suite: str) -> Cell:
        return self.cells.get((method, suite), Cell())

    def title(self, method: str) -> str:
        return self.titles.get(method) or (
            all_methods()[method].title if method in all_methods() else method
        )


def _ordered(names: Iterable[str], order: Sequence[str]) -> tuple[str, ...]:
    present = set(names)
    return tuple(n for n in order if n in present) + tuple(sorted(present - set(order)))


def summarize(
    records: Sequence[Mapping[str, Any]],
    skipped: Mapping[str, str] = {},
    titles: Mapping[str, str] = {},
) -> Summary:
    """Success cells, failure counts and per-case time, tokens and cost, per method (and scenario)."""
    methods = _ordered(
        [str(r["method"]) for r in records] + list(skipped), list(all_methods())
    )
    suites = _ordered([str(r.get("suite", "")) for r in records], [s.name for s in SUITES])
    counts: Counter[tuple[str, str, str]] = Counter(
        (r["method"], r.get("suite", ""), r["status"]) for r in records
    )
    cells = {
        (m, s): Cell(
            counts[m, s, "success"],
            counts[m, s, "success"] + counts[m, s, "failure"] + counts[m, s, "error"],
            counts[m, s, "not_applicable"],
        )
        for m in methods
        for s in suites
    }
    failures: dict[str, dict[str, int]] = {}
    costs: dict[str, dict[str, float]] = {}
    for method in methods:
        mine = [
            r
            for r in records
            if r["method"] == method and r["status"] != "not_applicable"
        ]
        tally = Counter(
            r.get("failure") if r["status"] == "failure" else r["status"]
            for r in mine
            if r["status"] != "success"
        )
        failures[method] = {
            name: tally.get(name, 0) for name in (*FAILURE_CLASSES, "error")
        }
        n = len(mine)
        costs[method] = {
            "cases": n,
            "seconds": _mean(r.get("seconds", 0.0) for r in mine),
            "requests": _mean(r.get("requests", 0) for r in mine),
            "tokens": _mean(r.get("prompt_tokens", 0) + r.get("completion_tokens", 0) for r in mine),
            "cost_usd": _mean(r.get("cost_usd", 0.0) for r in mine),
            "total_cost_usd": sum(float(r.get("cost_usd", 0.0)) for r in mine),
        }
    return Summary(methods, suites, cells, failures, costs, dict(skipped), dict(titles))


def _mean(values: Iterable[float]) -> float:
    items = [float(v) for v in values]
    return sum(items) / len(items) if items else 0.0


def load_summary(directory: str | Path) -> Summary:
    """The summary of the run in ``directory`` (its results file and run.json)."""
    directory = Path(directory)
    if not (directory / RESULTS_NAME).is_file():
        raise FileNotFoundError(
            f"no {RESULTS_NAME} in {directory}; give the --out directory of an 'autotamp eval' run"
        )
    run = read_run_file(directory / RUN_NAME)
    return summarize(
        read_results(directory / RESULTS_NAME),
        run.get("skipped", {}),
        run.get("titles", {}),
    )


# -- rendering --------------------------------------------------------------------------------------


def _table_rows(summary: Summary, suites: Sequence[str]) -> list[list[str]]:
    rows = [["Method", *(_TITLES.get(s, s) for s in suites)]]
    for method in summary.methods:
        rows.append(
            [
                summary.title(method),
                *(
                    summary.cell(method, s).text(method in summary.skipped)
                    for s in suites
                ),
            ]
        )
    return rows


def markdown_table(rows: list[list[str]]) -> str:
    lines = [
        "| " + " | ".join(rows[0]) + " |",
        "|" + "|".join("---" if i == 0 else "---:" for i in range(len(rows[0]))) + "|",
    ]
    lines += ["| " + " | ".join(row) + " |" for row in rows[1:]]
    return "\n".join(lines)


def table_csv(summary: Summary, suites: Sequence[str]) -> str:
    """A table as CSV: method, then per scenario the rate, successes and cases."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(
        [
            "method",
            *(f"{s}_{k}" for s in suites for k in ("rate", "successes", "cases")),
        ]
    )
    for method in summary.methods:
        row: list[object] = [method]
        for suite in suites:
            cell = summary.cell(method, suite)
            row += [
                "" if cell.rate is None else f"{cell.rate:.1f}",
                cell.successes,
                cell.total,
            ]
        writer.writerow(row)
    return out.getvalue()


def _tex(text: str) -> str:
    return (
        text.replace("\\", r"\textbackslash{}")
        .replace("&", r"\&")
        .replace("%", r"\%")
        .replace("_", r"\_")
    )


def latex(summary: Summary, caption: str, suites: Sequence[str]) -> str:
    """A table as a LaTeX ``table`` (booktabs), success rates in percent."""
    rows = _table_rows(summary, suites)
    lines = [
        r"\begin{table}[t]",
        r"\centering",
        rf"\caption{{{_tex(caption)} (success rate, \%)}}",
        r"\begin{tabular}{l" + "r" * len(suites) + "}",
        r"\toprule",
        " & ".join(_tex(c) for c in rows[0]) + r" \\",
        r"\midrule",
        *(" & ".join(_tex(c) for c in row) + r" \\" for row in rows[1:]),
        r"\bottomrule",
        r"\end{tabular}",
        r"\end{table}",
    ]
    return "\n".join(lines) + "\n"


def markdown(summary: Summary) -> str:
    """The whole report as Markdown: both tables, failure classes, time, tokens and cost, skips."""
    parts = ["# Evaluation report", ""]
    for caption, suites in TABLES:
        present = [s for s in suites if s in summary.suites]
        if present:
            parts += [
                f"## {caption} (success rate, %)",
                "",
                markdown_table(_table_rows(summary, present)),
                "",
            ]
    ran = [m for m in summary.methods if summary.costs[m]["cases"] > 0]
    classes = [*FAILURE_CLASSES, "error"]
    parts += [
        "## Failure classes (cases)",
        "",
        markdown_table(
            [
                ["Method", *classes],
                *(
                    [summary.title(m), *(str(summary.failures[m][c]) for c in classes)]
                    for m in ran
                ),
            ]
        ),
        "",
    ]
    parts += [
        "## Time, tokens and cost per case",
        "",
        markdown_table(
            [
                [
                    "Method",
                    "cases",
                    "seconds",
                    "LLM requests",
                    "tokens",
                    "cost (USD)",
                    "total cost (USD)",
                ],
                *(
                    [
                        summary.title(m),
                        f"{c['cases']:.0f}",
                        f"{c['seconds']:.2f}",
                        f"{c['requests']:.1f}",
                        f"{c['tokens']:.0f}",
                        f"{c['cost_usd']:.4f}",
                        f"{c['total_cost_usd']:.2f}",
                    ]
                    for m in ran
                    for c in [summary.costs[m]]
                ),
            ]
        ),
        "",
    ]
    if summary.skipped:
        parts += [
            "## Skipped methods",
            "",
            *(
                f"- {summary.title(m)}: {summary.skipped[m]}"
                for m in summary.methods
                if m in summary.skipped
            ),
            "",
        ]
    return "\n".join(parts)


def chart(summary: Summary, path: Path) -> Path:
    """A grouped bar chart of success rates (methods by scenarios) as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    methods = [
        m
        for m in summary.methods
        if any(summary.cell(m, s).total for s in summary.suites)
    ]
    width = 0.8 / max(len(methods), 1)
    figure, axes = plt.subplots(figsize=(max(6.0, 1.6 * len(summary.suites) + 2), 4.2))
    colours = plt.get_cmap("tab20").colors
    for i, method in enumerate(methods):
        cells = [summary.cell(method, s) for s in summary.suites]
        xs = [
            k + (i - (len(methods) - 1) / 2) * width for k in range(len(summary.suites))
        ]
        bars = axes.bar(
            xs,
            [c.rate or 0.0 for c in cells],
            width,
            label=summary.title(method),
            color=colours[i % len(colours)],
        )
        # label every measured bar (a 0 % bar is otherwise invisible); unmeasured cells stay blank
        axes.bar_label(
            bars,
            labels=["" if c.rate is None else f"{c.rate:.0f}" for c in cells],
            fontsize=6,
            padding=1,
        )
    axes.set_xticks(
        range(len(summary.suites)), [_TITLES.get(s, s) for s in summary.suites]
    )
    axes.set_ylabel("success rate (%)")
    axes.set_ylim(0, 105)
    axes.grid(axis="y", alpha=0.3)
    axes.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def _failures_csv(summary: Summary) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    classes = [*FAILURE_CLASSES, "error"]
    writer.writerow(["method", *classes])
    for method in summary.methods:
        writer.writerow([method, *(summary.failures[method][c] for c in classes)])
    return out.getvalue()


def _costs_csv(summary: Summary) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    keys = ["cases", "seconds", "requests", "tokens", "cost_usd", "total_cost_usd"]
    writer.writerow(["method", *keys])
    for method in summary.methods:
        writer.writerow([method, *(f"{summary.costs[method][k]:.6g}" for k in keys)])
    return out.getvalue()


def write_report(
    directory: str | Path, out: str | Path | None = None
) -> dict[str, Path]:
    """Write every report file for the run in ``directory`` into ``out`` (default: ``directory/report``)."""
    summary = load_summary(directory)
    target = Path(out) if out is not None else Path(directory) / "report"
    target.mkdir(parents=True, exist_ok=True)
    files: dict[str, Path] = {}

    def put(name: str, text: str) -> None:
        files[name] = target / name
        files[name].write_text(text, encoding="utf-8")

    put("report.md", markdown(summary))
    for number, (caption, suites) in enumerate(TABLES, 1):
        present = [s for s in suites if s in summary.suites]
        if present:
            put(f"table{number}.csv", table_csv(summary, present))
            put(f"table{number}.tex", latex(summary, caption, present))
    put("failures.csv", _failures_csv(summary))
    put("costs.csv", _costs_csv(summary))
    files["success.png"] = chart(summary, target / "success.png")
    return files
