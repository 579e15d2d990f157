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

and prints one row per scenario family and split (dev / heldout2 / heldout3 / heldout4 / heldout5).
``--show-failures`` lists the dev, heldout2, heldout3 and heldout4 paraphrases that fail (id, text,
our STL or the refusal, gold): since round 5 heldout4 is development data too.  The held-out split
of round 5 will be added later by the lead (not by the translator's developer); until then every
split here is development data.  Pass ``--split`` (repeatable, or comma-separated) to count only
some splits.

    .venv/bin/python benchmarks/offline_translator.py [--family houseworld] [--split dev,heldout3]
        [--plan-time 20] [--no-plan] [--show-failures]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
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
SPLITS = ("dev", "heldout2", "heldout3", "heldout4", "heldout5")
SHOWN = ("dev", "heldout2", "heldout3", "heldout4", "heldout5")
"""The splits whose failures ``--show-failures`` may list; the held-out split is only counted."""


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


def tasks(families: tuple[str, ...]) -> Iterator[tuple[str, dict]]:
    data = resources.files("autotamp.evaluate") / "data"
    for family in families:
        for line in (data / f"{family}.jsonl").read_text().splitlines():
            if line.strip():
                yield family, json.loads(line)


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
                outcomes.append(Outcome(family, paraphrase["split"], paraphrase["id"], paraphrase["text"], False,
                                        False, False, None, time.perf_counter() - start, str(error), task["gold"]))
                continue
            seconds = time.perf_counter() - start
            formula = translation.formula
            same = structural_key(formula, scenario.horizon) == gold_key
            gold_plan = plans.get(scenario, gold)
            own_plan = gold_plan if same else plans.get(scenario, formula)
            forward, backward = _satisfies(own_plan, scenario, gold), _satisfies(gold_plan, scenario, formula)
            semantic = forward is not None and backward is not None
            equivalent = same or (semantic and bool(forward and backward))
            outcomes.append(Outcome(family, paraphrase["split"], paraphrase["id"], paraphrase["text"], True,
                                    equivalent, semantic, forward, seconds, translation.text, task["gold"]))
    return outcomes


# -- reporting -----------------------------------------------------------------------------------


def _share(values: list[bool]) -> str:
    return f"{100 * sum(values) / len(values):.0f}%" if values else "-"


def table(outcomes: list[Outcome], families: tuple[str, ...], splits: tuple[str, ...]) -> str:
    header = ("| family | split | n | translated | refused | wrong | equivalent to gold | checked by planning |"
              " plan passes gold | no plan | median ms |")
    lines = [header, "|" + "---|" * 11]
    for family in families:
        for split in splits:
            rows = [o for o in outcomes if o.family == family and o.split == split]
            if not rows:
                continue
            translated = [o for o in rows if o.translated]
            lines.append(
                f"| {family} | {split} | {len(rows)} | {_share([o.translated for o in rows])} "
                f"| {len(rows) - len(translated)} | {sum(not o.equivalent for o in translated)} "
                f"| {_share([o.equivalent for o in rows])} | {sum(o.semantic for o in translated)}/{len(translated)} "
                f"| {_share([o.passes_gold is True for o in rows])} "
                f"| {sum(o.passes_gold is None for o in translated)} "
                f"| {1000 * statistics.median(o.seconds for o in rows):.1f} |")
    return "\n".join(lines)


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
    parser.add_argument("--show-failures", action="store_true", help="list failing dev, heldout2, heldout3 and heldout4 paraphrases")
    args = parser.parse_args(argv)
    families = tuple(args.family or FAMILIES)
    splits = tuple(s for s in SPLITS if any(s in chosen for chosen in args.split)) if args.split else SPLITS
    options = None if args.no_plan else SolveOptions(time_limit=args.plan_time, diagnose=False)
    outcomes = evaluate(families, splits, Plans(options))
    print(table(outcomes, families, splits))
    if args.show_failures:
        for o in outcomes:
            if o.split in SHOWN and not o.equivalent:
                print(f"\n{o.paraphrase} [{o.split}]: {o.text}\n  -> {o.detail}\n  gold {o.gold}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
