"""A model on a fixed slice of dataset v1, with and without the STL grammar (issue 15).

For one ``--model`` (any spec: ``local:smollm2``, ``llamacpp:NAME@URL``, ``vllm:...``, ``ollama:...``,
``openai:...``) it runs the AutoTAMP loop on the first ``--houseworld`` HouseWorld1 and ``--chip``
Chip cases chosen by :func:`autotamp.evaluate.dataset.select_cases` (a fixed pseudo-random sample, the
same on every machine) twice: constrained (the spec's ``#constrain=`` mode, else its kind's
default, else the first constraint the kind can send) and free (``#constrain=none``).  Per arm:

- answers: every STL answer the loop checked; how many parse (the text syntax, names as written),
  and how many name only the scene's regions and agents;
- first answers that pass the syntax check; syntax re-prompts per case; semantic re-prompts (a
  semantic check that rejected the plan); runs ended because the model repeated itself;
- cases planned (a verified plan for the model's STL) and correct (that plan satisfies the case's
  gold STL, :func:`autotamp.evaluate.checkers.judge`);
- seconds per case (median and mean), and prompt tokens per case (answers from the cache included).

The cases run one at a time, each in both arms before the next (constrained, then free), the suites
spread through the run, so that a run stopped early has both arms on the same cases.  Every row keeps
the model's answers as they came back (and the formula each STL answer parsed to); with ``--rows``
each row is appended to a JSON lines file as soon as its case is done, and a run started again with
the same file skips the cases it already has.

    .venv/bin/python benchmarks/llm_local.py --model local:smollm2 [--houseworld 20] [--chip 10]
        [--plan-time 20] [--ablation full] [--no-cache] [--rows rows.jsonl] [--json results.json]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

from autotamp.evaluate.checkers import judge
from autotamp.evaluate.dataset import Case, load_cases, select_cases
from autotamp.evaluate.interface import planner_with
from autotamp.evaluate.results import JsonLinesWriter, cut_broken_tail
from autotamp.llm import (
    CONSTRAINT_SUPPORT,
    DEFAULT_CONSTRAIN,
    Exchange,
    LLMError,
    ModelSpec,
    Recorder,
    UsageLedger,
    make_backend,
)
from autotamp.stl.errors import STLSyntaxError
from autotamp.stl.parser import parse
from autotamp.stl.printer import to_text
from autotamp.translate.extract import extract_stl
from autotamp.translate.loop import REPEATED, LoopResult, LoopSettings, PlannerFn, run_loop

MIN_HOUSEWORLD, MIN_CHIP = 20, 10
"""The slice issue 15 asks for; smaller slices are for smoke tests."""


@dataclass(frozen=True)
class Answer:
    """One answer of the model in a case, as it came back, and the STL it parsed to."""

    purpose: str
    """``stl`` (a translation or a correction) or ``check`` (the semantic check's verdict)."""
    text: str
    finish_reason: str | None
    completion_tokens: int
    stl: str | None
    """The canonical printing of the formula the answer's STL parsed to (None: it did not parse,
    or the answer is a verdict)."""

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Answer:
        return cls(**data)


@dataclass(frozen=True)
class CaseRow:
    """What one case did in one arm (``mode``: the arm's constraint, ``none`` for the free arm)."""

    mode: str
    case: str
    suite: str
    outcome: str
    answers: int
    parsing: int
    scene_names_only: int
    first_passes: bool
    syntax_reprompts: int
    semantic_reprompts: int
    repeated: bool
    planned: bool
    correct: bool
    seconds: float
    prompt_tokens: int
    replies: tuple[Answer, ...] = ()
    """Every answer of the model, in order."""

    @property
    def key(self) -> tuple[str, str]:
        return self.mode, self.case

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> CaseRow:
        fields = {name: data[name] for name in cls.__dataclass_fields__ if name in data}
        return cls(**{**fields, "replies": tuple(Answer.from_dict(a) for a in data.get("replies", ()))})


def constrained_mode(spec: ModelSpec) -> str | None:
    """The constraint of the constrained arm (None: the kind takes none)."""
    if spec.constrain not in (None, "none"):
        return spec.constrain
    supported = CONSTRAINT_SUPPORT.get(spec.kind, ())
    return DEFAULT_CONSTRAIN.get(spec.kind) or (supported[0] if supported else None)


def the_slice(houseworld: int, chip: int) -> list[Case]:
    """``houseworld`` HouseWorld1 and ``chip`` Chip cases of dataset v1: a fixed sample of each suite."""
    cases = load_cases()
    return [*(select_cases(cases, ["houseworld1"], houseworld) if houseworld else []),
            *(select_cases(cases, ["chip"], chip) if chip else [])]


def spread(cases: Sequence[Case]) -> list[Case]:
    """``cases`` with the suites spread evenly through the run (20 + 10: HouseWorld, HouseWorld, Chip,
    ...), each suite in its own order, so that a run stopped early has some of each."""
    by_suite: dict[str, list[Case]] = {}
    for case in cases:
        by_suite.setdefault(case.suite, []).append(case)
    suites = list(by_suite)
    placed = [(Fraction(i + 1, len(found)), suites.index(suite), case)
              for suite, found in by_suite.items() for i, case in enumerate(found)]
    return [case for *_, case in sorted(placed, key=lambda item: item[:2])]


def _parsed(text: str) -> str | None:
    """The canonical printing of ``text``'s formula, or None when it does not parse."""
    try:
        return to_text(parse(text))
    except (STLSyntaxError, ValueError):
        return None


def _parses(text: str) -> bool:
    return _parsed(text) is not None


def _unknown_name(detail: str) -> bool:
    return "unknown region" in detail or "unknown agent" in detail


def answer_of(exchange: Exchange) -> Answer:
    """What ``exchange`` answered: its text (or error), and for an STL answer the formula it parsed to."""
    purpose = "stl" if exchange.request.response_format is None else "check"
    response = exchange.response
    if response is None:
        return Answer(purpose, exchange.error or "", "error", 0, None)
    stl = _parsed(extract_stl(response.text)) if purpose == "stl" else None
    return Answer(purpose, response.text, response.finish_reason, response.usage.completion_tokens, stl)


def row_of(case: Case, result: LoopResult, seconds: float, ledger: UsageLedger, *, mode: str = "none",
           exchanges: Sequence[Exchange] = ()) -> CaseRow:
    """The figures of one run of the loop on ``case`` in the arm ``mode``, with the model's answers."""
    checks = [step for step in result.steps if step.stage == "syntax"]
    plan = result.plan_result.plan if result.plan_result is not None else None
    planned = any(step.stage == "plan" and step.ok for step in result.steps)
    usage = ledger.by_model.values()
    return CaseRow(
        mode=mode,
        case=case.id,
        suite=case.suite,
        outcome=result.outcome,
        answers=len(checks),
        parsing=sum(_parses(step.stl) for step in checks),
        scene_names_only=sum(step.ok or (_parses(step.stl) and not _unknown_name(step.detail)) for step in checks),
        first_passes=bool(checks) and checks[0].ok,
        syntax_reprompts=sum(1 for before, step in zip(result.steps, result.steps[1:])
                             if step.stage == "syntax" and before.stage == "syntax"),
        semantic_reprompts=sum(1 for step in result.steps if step.stage == "semantic" and not step.ok),
        repeated=REPEATED in result.message,
        planned=planned,
        correct=bool(result.succeeded and plan is not None and judge(case, plan).success),
        seconds=round(seconds, 3),
        prompt_tokens=sum(u.billed.prompt_tokens + u.from_cache.prompt_tokens for u in usage),
        replies=tuple(answer_of(exchange) for exchange in exchanges),
    )


@dataclass(frozen=True)
class RunSettings:
    """What every case of a run shares: the model (without its constraint), the planner's seconds, the loop."""

    model: str
    plan_time: float
    settings: LoopSettings
    cache: bool

    def key(self) -> dict[str, Any]:
        """What a resumed run must match (the cache aside: it changes the cost, not the answers)."""
        return {"model": self.model, "plan_time": self.plan_time, "settings": asdict(self.settings)}


class RowStore:
    """The rows of a run as JSON lines, one per case and arm, appended as each case finishes.

    Reading it back gives the rows already done, so that a run stopped by a crash resumes where it
    was; rows of another run (model, plan time or loop) are an error, not mixed in.
    """

    def __init__(self, path: Path, run: RunSettings) -> None:
        self.path = path
        self.run = run

    def load(self) -> dict[tuple[str, str], CaseRow]:
        """The rows done so far (a line cut short by a crash is dropped from the file)."""
        if not self.path.exists():
            return {}
        cut_broken_tail(self.path)
        rows = {}
        for number, line in enumerate(self.path.read_text(encoding="utf-8").splitlines(), 1):
            data = json.loads(line)
            if data.get("run") != self.run.key():
                raise ValueError(f"{self.path}:{number} is a row of another run ({data.get('run')}); "
                                 "name another --rows file")
            row = CaseRow.from_dict(data)
            rows[row.key] = row
        return rows

    def append(self, row: CaseRow) -> None:
        """Add ``row`` to the file, on disk before this returns."""
        with JsonLinesWriter(self.path, ensure_ascii=False) as writer:
            writer.write({"run": self.run.key(), **asdict(row)})


def run_case(spec: ModelSpec, mode: str, case: Case, planner: PlannerFn, run: RunSettings) -> CaseRow:
    """One case through the loop with the model ``spec`` under the constraint ``mode``."""
    ledger, recorder = UsageLedger(), Recorder()
    backend = make_backend(spec.with_constrain(mode), cache=run.cache, observers=(ledger, recorder))
    started = time.perf_counter()
    result = run_loop(case.instruction, case.world(), planner, backend=backend, settings=run.settings)
    return row_of(case, result, time.perf_counter() - started, ledger, mode=mode, exchanges=recorder.exchanges)


def run_cases(spec: ModelSpec, modes: Sequence[str], cases: Sequence[Case], run: RunSettings, *,
              store: RowStore | None = None, progress: bool = True) -> list[CaseRow]:
    """Every case in every arm, case by case (each case in each arm before the next case), skipping
    the rows ``store`` already has and adding each new one to it as soon as it is done."""
    planner = planner_with(run.plan_time)
    done = store.load() if store is not None else {}
    rows = []
    for index, case in enumerate(cases, 1):
        for mode in modes:
            row = done.get((mode, case.id))
            if row is None:
                row = run_case(spec, mode, case, planner, run)
                if store is not None:
                    store.append(row)
                if progress:
                    print(f"  [{mode}] {index}/{len(cases)} {case.id}: {row.outcome} ({row.seconds:.1f} s)",
                          file=sys.stderr, flush=True)
            rows.append(row)
    return rows


def summary(rows: Sequence[CaseRow]) -> dict[str, Any]:
    """The arm's figures (counts, and means per case)."""
    n = len(rows)
    answers = sum(r.answers for r in rows)

    def mean(values: list[float]) -> float:
        return round(statistics.fmean(values), 3) if values else 0.0

    return {
        "cases": n,
        "houseworld": sum(r.suite.startswith("houseworld") for r in rows),
        "chip": sum(r.suite == "chip" for r in rows),
        "answers": answers,
        "answers_parsing": sum(r.parsing for r in rows),
        "answers_scene_names_only": sum(r.scene_names_only for r in rows),
        "first_answers_passing": sum(r.first_passes for r in rows),
        "syntax_reprompts_per_case": mean([r.syntax_reprompts for r in rows]),
        "semantic_reprompts": sum(r.semantic_reprompts for r in rows),
        "repeated": sum(r.repeated for r in rows),
        "planned": sum(r.planned for r in rows),
        "correct": sum(r.correct for r in rows),
        "seconds_per_case": mean([r.seconds for r in rows]),
        "seconds_per_case_median": round(statistics.median([r.seconds for r in rows]), 3) if rows else 0.0,
        "prompt_tokens_per_case": mean([r.prompt_tokens for r in rows]),
        "outcomes": {o: sum(r.outcome == o for r in rows) for o in sorted({r.outcome for r in rows})},
    }


def _percent(part: int, whole: int) -> str:
    return f"{part}/{whole} ({100 * part / whole:.0f} %)" if whole else "0/0"


def table(arms: dict[str, dict[str, Any]]) -> str:
    """The arms side by side, as Markdown."""
    names = list(arms)
    lines = ["| | " + " | ".join(names) + " |", "| --- |" + " --- |" * len(names)]

    def line(label: str, cell) -> None:
        lines.append(f"| {label} | " + " | ".join(cell(arms[name]) for name in names) + " |")

    line("cases (HouseWorld + Chip)", lambda s: f"{s['cases']} ({s['houseworld']} + {s['chip']})")
    line("answers that parse", lambda s: _percent(s["answers_parsing"], s["answers"]))
    line("answers naming only the scene's regions", lambda s: _percent(s["answers_scene_names_only"], s["answers"]))
    line("first answers that pass the syntax check", lambda s: _percent(s["first_answers_passing"], s["cases"]))
    line("syntax re-prompts per case", lambda s: f"{s['syntax_reprompts_per_case']:.2f}")
    line("semantic re-prompts", lambda s: str(s["semantic_reprompts"]))
    line("runs ended on a repeated answer", lambda s: str(s["repeated"]))
    line("cases planned", lambda s: _percent(s["planned"], s["cases"]))
    line("cases correct (gold checker)", lambda s: _percent(s["correct"], s["cases"]))
    line("seconds per case, median (mean)",
         lambda s: f"{s['seconds_per_case_median']:.2f} ({s['seconds_per_case']:.2f})")
    line("prompt tokens per case", lambda s: f"{s['prompt_tokens_per_case']:,.0f}")
    line("outcomes", lambda s: ", ".join(f"{k} {v}" for k, v in s["outcomes"].items()))
    return "\n".join(lines)


def benchmark(spec: ModelSpec, cases: Sequence[Case], *, plan_time: float, settings: LoopSettings,
              cache: bool, progress: bool = True, rows_path: Path | None = None) -> dict[str, Any]:
    """Both arms on ``cases``, case by case in :func:`spread` order (each case constrained, then
    free), with every row also in the JSON lines of ``rows_path`` (resumed from it when it has some):
    ``{"model", "arms": {mode: summary}, "rows": {mode: [rows]}, "skipped"}``."""
    modes = [mode for mode in (constrained_mode(spec), "none") if mode is not None]
    model = str(ModelSpec(spec.kind, spec.name, spec.base_url))
    run = RunSettings(model, plan_time, settings, cache)
    store = RowStore(rows_path, run) if rows_path is not None else None
    done = run_cases(spec, modes, spread(cases), run, store=store, progress=progress)
    rows = {mode: [row for row in done if row.mode == mode] for mode in modes}
    return {
        "model": model,
        "arms": {mode: summary(found) for mode, found in rows.items()},
        "rows": {mode: [asdict(row) for row in found] for mode, found in rows.items()},
        "skipped": [] if len(modes) == 2 else [f"{spec.kind} takes no constraint: only the free arm ran"],
    }


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True, help="a model spec, e.g. local:smollm2 or llamacpp:smol@http://127.0.0.1:8080/v1")
    parser.add_argument("--houseworld", type=int, default=MIN_HOUSEWORLD, help="HouseWorld1 cases (default 20)")
    parser.add_argument("--chip", type=int, default=MIN_CHIP, help="Chip cases (default 10)")
    parser.add_argument("--plan-time", type=float, default=20.0, help="planner seconds per call")
    parser.add_argument("--ablation", default="full", help="loop stages: none, syntax, syntax+semantics, full")
    parser.add_argument("--no-cache", action="store_true", help="ask the model even for cached requests")
    parser.add_argument("--json", type=Path, help="write the figures and the per-case rows here")
    parser.add_argument("--rows", type=Path,
                        help="append each case's row (with the model's answers) to this JSON lines file as it "
                             "finishes; a run with the file already there skips the cases it has")
    parser.add_argument("--quiet", action="store_true", help="no per-case progress on stderr")
    args = parser.parse_args(argv)
    try:
        spec = ModelSpec.parse(args.model)
        settings = LoopSettings.ablation(args.ablation)
        if args.houseworld < 0 or args.chip < 0 or args.houseworld + args.chip == 0:
            raise ValueError("--houseworld and --chip take 0 cases or more, and at least one case in all")
    except (LLMError, ValueError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    cases = the_slice(args.houseworld, args.chip)
    if args.houseworld < MIN_HOUSEWORLD or args.chip < MIN_CHIP:
        print(f"note: a smaller slice than issue 15's ({MIN_HOUSEWORLD} HouseWorld + {MIN_CHIP} Chip cases)",
              file=sys.stderr)
    try:
        result = benchmark(spec, cases, plan_time=args.plan_time, settings=settings, cache=not args.no_cache,
                           progress=not args.quiet, rows_path=args.rows)
    except (LLMError, ValueError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    result["machine"] = {"cpus": os.cpu_count(), "python": sys.version.split()[0]}
    result["date"] = time.strftime("%Y-%m-%d")
    print(f"{result['model']} on {len(cases)} cases of dataset v1, {args.ablation} loop, {args.plan_time:g} s per plan\n")
    print(table(result["arms"]))
    for note in result["skipped"]:
        print(f"\nnote: {note}")
    if args.json is not None:
        args.json.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
