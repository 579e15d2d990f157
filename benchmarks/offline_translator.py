"""The offline translator over the paraphrase set: how much it translates, and how well.

For every paraphrase of every task in ``autotamp/evaluate/data/*.jsonl`` it records

- translated: the translator returned a formula (rather than refusing); refused and wrong
  (translated but not equivalent) are counts;
- equivalent: the translation means the gold spec.  Semantically where the planner finds plans
  for both: the plan of each spec satisfies the other spec (:func:`autotamp.verify.verify_plan`).
  Where a plan is missing (the planner timed out on the gold), the structural normal form below
  decides, and the row says so;
- passes gold: the translation's plan satisfies the gold spec (the gold checker);
- the translation time.

and prints one row per scenario family and split, and for issue 12's held-out splits (heldout6 to
heldout31, each a file of its own) one row per register (ornate, casual, terse, nonnative, typos), with
the words the translations skipped.  heldout5 to heldout18 were each measured once and then read, so they
are development data now (heldout19 too: measured once at the end of round 13, read at the start of
round 14; heldout20 too: measured once at the end of round 14, read at the start of round 15;
heldout21 too: measured once at the end of round 15, read at the start of round 16; heldout22 too:
measured once at the end of round 16, read at the start of round 17; heldout23 too: measured
once at the end of round 17, read at the start of round 18; heldout24 too: measured once at the end of
round 18, read at the start of round 19; heldout25 too: measured once at the end of round 19, read at
the start of round 20; heldout26 too: measured once at the end of round 20, read at the start of round
21; heldout27 too: measured once at the end of round 21, read at the start of round 22; heldout28 too: measured
once at the end of round 22, read at the start of round 23; heldout29 and heldout30 too: measured once
in round 23, read at the start of round 24); ``--show-failures`` lists the
failing wordings of every split in :data:`SHOWN`.  A new held-out
split goes into a file of its own (:data:`HELDOUT_FILE`), is counted only when asked for, and is
kept out of :data:`SHOWN` until it has been measured and read.

    .venv/bin/python benchmarks/offline_translator.py [--family houseworld] [--split dev,heldout3]
        [--plan-time 20] [--no-plan] [--show-failures]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from collections import Counter
import time
from collections.abc import Iterator
from dataclasses import dataclass
from importlib import resources

from autotamp.planner import PlanResult, SolveOptions, plan
from autotamp.stl.ast import (
    All,
    Always,
    And,
    Any,
    Eventually,
    Formula,
    Or,
    conjunction,
    disjunction,
)
from autotamp.stl.parser import parse
from autotamp.stl.printer import to_text
from autotamp.stl.transform import map_bottom_up, nnf, resolve_horizon, simplify
from autotamp.translate.offline import TranslationError, translate
from autotamp.verify import verify_plan
from autotamp.world.files import load_scenario
from autotamp.world.model import Scenario

FAMILIES = ("houseworld", "chip", "overcooked", "rover", "wall")
SPLITS = ("dev", "heldout2", "heldout3", "heldout4", "heldout5", "heldout6", "heldout7", "heldout8", "heldout9",
          "heldout10", "heldout11", "heldout12", "heldout13", "heldout14",
          "heldout15", "heldout16", "heldout17", "heldout18", "heldout19", "heldout20", "heldout21",
          "heldout22", "heldout23", "heldout24", "heldout25", "heldout26", "heldout27", "heldout28",
          "heldout29", "heldout30", "heldout31")
UNMEASURED: tuple[str, ...] = ()
"""Held-out splits not measured yet: counted only when named with ``--split``.  None now: the next
round writes its split before its first translator commit."""
SHOWN = SPLITS[:-1]
"""The splits whose failures ``--show-failures`` may list: every split but the unread ones.  heldout6
(issue 12's round-6 held-out split, in ``heldout6.jsonl`` with a register per wording) was measured once
at the end of round 6 and read; heldout7 and heldout8 (round 7's) were each measured once in round 7 and
read at the start of round 8.  heldout9 and heldout10 (round 8's held-out splits, measured once at its
end) and heldout11 (written after round 8's last translator commit, measured once at the start of round
9 on round 8's code) were read at the start of round 9, so they are development data too.  heldout12,
written at the start of round 9 before its first translator commit, was measured once at its end;
heldout13, written after round 9's last translator commit, was measured once at the start of round 10
on round 9's code; both were read at the start of round 10.  heldout14, written at the start of round
10 before its first translator commit, was measured once at its end (``1de5d15``); heldout15, written
after round 10's last translator commit, was measured once at the start of round 11 on round 10's code
(``d78e467``); both were read at the start of round 11.  heldout16, written at the start of round 11
before its first translator commit, was measured once at its end (``46c16e3``); heldout17, written
after round 11's last translator commit, was measured once on the same code (``f80681c``); both were
read at the start of round 12 and are development data.  heldout18, written at the start of round 12
before its first translator commit, was measured once at its end (``0b86386``) and read at the start
of round 13 (ten of its wordings had been seen during round 12: a development snapshot listed them).
heldout19, written at the start of round 13 before its first translator commit, was measured once at
its end (``6fba6d2``) and read at the start of round 14.  heldout20, written at the start of round 14
before its first translator commit, was measured once at its end (``71f1126``) and read at the start
of round 15.  heldout21, written at the start of round 15 before its first translator commit, was
measured once at its end (``fb9a516``) and read at the start of round 16.  heldout22, written at the
start of round 16 before its first translator commit, was measured at its end (``c30e864``; a first
run had stopped on a crash, fixed there) and read at the start of round 17.  heldout23, written at the
start of round 17 before its first translator commit, was measured once at its end (``d31dbd4``) and
read at the start of round 18.  heldout24, written at the start of round 18 before its first translator
commit, was measured once at its end (``c73d203``) and read at the start of round 19.  heldout25, written
at the start of round 19 before its first translator commit, was measured once at its end (``0fe4ef6``)
and read at the start of round 20.  heldout26, written at the start of round 20 before its first
translator commit, was measured once at its end (``c1e652d``) and read at the start of round 21.
heldout27, written at the start of round 21 before its first translator commit, was measured once at its
end (``4a25b55``) and read at the start of round 22.  heldout28, written at the start of round 22 before
its first translator commit, was measured once at its end (``f2304e8``) and read at the start of round 23.
heldout29, written at the start of round 23 before its first translator commit, was measured once at its
end (``df373ad``); heldout30, written after round 23's last translator commit to the same brief, was
measured once on the same code (``4a84c97``); both were read at the start of round 24.  heldout31, written
at the start of round 24 (same brief, docs/heldout-brief.md) before its first translator commit, was
measured once at its end (``7ba94ba``) and is unread."""
HELDOUT_FILE = {split: f"{split}.jsonl" for split in ("heldout6", "heldout7", "heldout8", "heldout9", "heldout10", "heldout11",
                                                       "heldout12", "heldout13", "heldout14", "heldout15",
                                                       "heldout16", "heldout17", "heldout18", "heldout19",
                                                       "heldout20", "heldout21", "heldout22", "heldout23",
                                                       "heldout24", "heldout25", "heldout26", "heldout27",
                                                       "heldout28", "heldout29", "heldout30", "heldout31")}
"""Held-out splits kept in a file of their own: rows ``{id, task_id, register, text}``."""


# -- structural equivalence ----------------------------------------------------------------------


def _normal_step(node: Formula) -> Formula:
    """One exact rewrite: G over &, F over |, all over &, any over |, and/or sorted without repeats."""
    match node:
        case Always(interval=interval, child=And(args=args)):
            return conjunction(*(Always(interval, a) for a in args))
        case Eventually(interval=interval, child=Or(args=args)):
            return disjunction(*(Eventually(interval, a) for a in args))
        case All(child=And(args=args)):
            return conjunction(*(All(a) for a in args))
        case Any(child=Or(args=args)):
            return disjunction(*(Any(a) for a in args))
        case And(args=args) | Or(args=args):
            flat: list[Formula] = []
            for arg in args:
                flat.extend(arg.args if type(arg) is type(node) else (arg,))  # type: ignore[attr-defined]
            unique = sorted(dict.fromkeys(flat), key=to_text)
            return unique[0] if len(unique) == 1 else type(node)(tuple(unique))
    return node


def structural_key(formula: Formula, horizon: float) -> str:
    """A normal form that equal formulas share: horizon resolved, NNF, simplified, and the exact
    rewrites of :func:`_normal_step` to a fixed point.  Equal keys imply equivalence; different
    keys do not imply the contrary (that is what the semantic check is for)."""
    current = simplify(nnf(resolve_horizon(formula, horizon)))
    while True:
        rewritten = map_bottom_up(current, _normal_step)
        if rewritten == current:
            return to_text(current)
        current = rewritten


# -- the run -------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Outcome:
    family: str
    split: str
    register: str
    paraphrase: str
    text: str
    translated: bool
    equivalent: bool
    semantic: bool
    """Whether ``equivalent`` was decided by planning both specs (else by the structural key)."""
    passes_gold: bool | None
    """None when the translation has no plan (planner time-out or planning switched off)."""
    seconds: float
    detail: str
    gold: str
    skipped: tuple[str, ...] = ()


class Plans:
    """Plans by (scenario, structural key), computed once each."""

    def __init__(self, options: SolveOptions | None) -> None:
        self.options = options
        self.cache: dict[tuple[str, str], PlanResult | None] = {}

    def get(self, scenario: Scenario, formula: Formula) -> PlanResult | None:
        if self.options is None:
            return None
        key = (scenario.name, structural_key(formula, scenario.horizon))
        if key not in self.cache:
            self.cache[key] = plan(scenario, formula, self.options)
        result = self.cache[key]
        return result if result is not None and result.ok else None


def _satisfies(result: PlanResult | None, scenario: Scenario, spec: Formula) -> bool | None:
    if result is None or result.plan is None:
        return None
    return verify_plan(result.plan, scenario, spec).ok


def _rows(name: str) -> list[dict]:
    text = (resources.files("autotamp.evaluate") / "data" / name).read_text()
    return [json.loads(line) for line in text.splitlines() if line.strip()]


def tasks(families: tuple[str, ...]) -> Iterator[tuple[str, dict]]:
    """Every task of ``families`` with its paraphrases, those of the held-out files included."""
    extra: dict[str, list[dict]] = {}
    for split, name in HELDOUT_FILE.items():
        for row in _rows(name):
            extra.setdefault(row["task_id"], []).append({**row, "split": split})
    for family in families:
        for task in _rows(f"{family}.jsonl"):
            yield family, {**task, "paraphrases": [*task["paraphrases"], *extra.get(task["task_id"], [])]}


def evaluate(families: tuple[str, ...], splits: tuple[str, ...], plans: Plans) -> list[Outcome]:
    outcomes = []
    for family, task in tasks(families):
        scenario = load_scenario(task["scenario"])
        gold = parse(task["gold"])
        gold_key = structural_key(gold, scenario.horizon)
        for paraphrase in task["paraphrases"]:
            if paraphrase["split"] not in splits:
                continue
            start = time.perf_counter()
            try:
                translation = translate(paraphrase["text"], scenario)
            except TranslationError as error:
                outcomes.append(Outcome(family, paraphrase["split"], paraphrase.get("register", "-"), paraphrase["id"],
                                        paraphrase["text"], False, False, False, None, time.perf_counter() - start,
                                        str(error), task["gold"]))
                continue
            seconds = time.perf_counter() - start
            formula = translation.formula
            same = structural_key(formula, scenario.horizon) == gold_key
            gold_plan = plans.get(scenario, gold)
            own_plan = gold_plan if same else plans.get(scenario, formula)
            forward, backward = _satisfies(own_plan, scenario, gold), _satisfies(gold_plan, scenario, formula)
            semantic = forward is not None and backward is not None
            equivalent = same or (semantic and bool(forward and backward))
            outcomes.append(Outcome(family, paraphrase["split"], paraphrase.get("register", "-"), paraphrase["id"],
                                    paraphrase["text"], True, equivalent, semantic, forward, seconds, translation.text,
                                    task["gold"], translation.skipped))
    return outcomes


# -- reporting -----------------------------------------------------------------------------------


def _share(values: list[bool]) -> str:
    return f"{100 * sum(values) / len(values):.0f}%" if values else "-"


def _row(label: str, rows: list[Outcome]) -> str:
    translated = [o for o in rows if o.translated]
    return (f"| {label} | {len(rows)} | {_share([o.translated for o in rows])} "
            f"| {len(rows) - len(translated)} | {sum(not o.equivalent for o in translated)} "
            f"| {_share([o.translated and not o.equivalent for o in rows])} "
            f"| {_share([o.equivalent for o in rows])} | {sum(o.semantic for o in translated)}/{len(translated)} "
            f"| {_share([o.passes_gold is True for o in rows])} "
            f"| {sum(o.passes_gold is None for o in translated)} "
            f"| {1000 * statistics.median(o.seconds for o in rows):.1f} |")


def table(outcomes: list[Outcome], groups: dict[str, list[Outcome]], first: str) -> str:
    """One row per group: translated, refused, wrong (count and share of all), equivalent, planning."""
    header = (f"| {first} | n | translated | refused | wrong | wrong share | equivalent to gold | checked by planning |"
              " plan passes gold | no plan | median ms |")
    lines = [header, "|" + "---|" * 11]
    lines += [_row(label, rows) for label, rows in groups.items() if rows]
    return "\n".join(lines)


def by_family_and_split(outcomes: list[Outcome], families: tuple[str, ...], splits: tuple[str, ...]) -> dict[str, list[Outcome]]:
    return {f"{family} | {split}": [o for o in outcomes if o.family == family and o.split == split]
            for family in families for split in splits}


def by_register(outcomes: list[Outcome], split: str) -> dict[str, list[Outcome]]:
    rows = [o for o in outcomes if o.split == split]
    registers = sorted({o.register for o in rows})
    return {**{register: [o for o in rows if o.register == register] for register in registers}, "all": rows}


def skipped_words(outcomes: list[Outcome], top: int = 30) -> str:
    """The words skipped most often in translations, with their counts."""
    counts = Counter(words for o in outcomes for words in o.skipped)
    return ", ".join(f"'{words}' {n}" for words, n in counts.most_common(top)) or "none"


def _splits(value: str) -> tuple[str, ...]:
    names = tuple(name.strip() for name in value.split(",") if name.strip())
    unknown = [name for name in names if name not in SPLITS]
    if unknown or not names:
        raise argparse.ArgumentTypeError(f"unknown split {', '.join(unknown) or value!r}; choose from {', '.join(SPLITS)}")
    return names


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--family", action="append", choices=FAMILIES, help="only these families (repeatable)")
    parser.add_argument("--split", action="append", type=_splits,
                        help="only these splits (repeatable, or comma-separated)")
    parser.add_argument("--plan-time", type=float, default=20.0, help="planner time limit per spec, seconds")
    parser.add_argument("--no-plan", action="store_true", help="structural equivalence only, no planning")
    parser.add_argument("--show-failures", action="store_true", help="list the failing wordings of the splits in SHOWN")
    args = parser.parse_args(argv)
    families = tuple(args.family or FAMILIES)
    chosen = tuple(s for s in SPLITS if any(s in named for named in args.split)) if args.split else None
    splits = chosen or tuple(s for s in SPLITS if s not in UNMEASURED)
    options = None if args.no_plan else SolveOptions(time_limit=args.plan_time, diagnose=False)
    outcomes = evaluate(families, splits, Plans(options))
    print(table(outcomes, by_family_and_split(outcomes, families, splits), "family | split"))
    for split in HELDOUT_FILE:
        if split in splits:
            print(f"\n{split} by register:\n")
            print(table(outcomes, by_register(outcomes, split), "register"))
    print(f"\nskipped words (translations of the splits above): {skipped_words(outcomes)}")
    if args.show_failures:
        for o in outcomes:
            if o.split in SHOWN and not o.equivalent:
                print(f"\n{o.paraphrase} [{o.split}]: {o.text}\n  -> {o.detail}\n  gold {o.gold}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
