"""The translator plug-in point: a model other than the chat LLM writes the first STL (paper, IV-B).

Any :class:`Translator` (``(instruction, scenario) -> STL text``) can take the LLM's place in the
AutoTAMP loop; the chat model (when configured) still runs the syntax and semantic checks, as in
the paper's NL2TL ablation.  :class:`Seq2SeqTranslator` runs a local sequence-to-sequence model
directory (an NL2TL-style fine-tuned T5) through ``transformers`` (optional extra ``nl2tl``,
imported only when a model is loaded) on the instruction with its region mentions *lifted* to
``prop_1``, ``prop_2``, ... and turns the props back into ``enter(region)`` atoms.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Protocol

from autotamp.methods import Attempt, Case, Tools, loop_attempt
from autotamp.translate.loop import LoopSettings, run_loop
from autotamp.world.model import Scenario

__all__ = ["NL2TL", "Seq2SeqTranslator", "Translator", "lift", "lower"]


class Translator(Protocol):
    """Writes an STL text for an instruction in a scenario; raises ValueError when it cannot."""

    def __call__(self, instruction: str, scenario: Scenario) -> str: ...


def _mentions(scenario: Scenario) -> list[tuple[str, str]]:
    """(phrase, region) pairs an instruction may use for a region, longest phrases first."""
    pairs = []
    for region in scenario.regions:
        if region.obstacle:
            continue
        for phrase in {
            region.name,
            region.name.replace("_", " "),
            f"{region.colour} {region.function}".strip(),
        }:
            pairs.append((phrase.casefold(), region.name))
    return sorted(pairs, key=lambda pair: -len(pair[0]))


def lift(instruction: str, scenario: Scenario) -> tuple[str, dict[str, str]]:
    """The instruction with region mentions replaced by ``prop_k`` (numbered as they first appear), and prop -> region."""
    spans: list[tuple[int, int, str]] = []
    for phrase, region in _mentions(scenario):
        for match in re.finditer(
            rf"\b{re.escape(phrase)}\b", instruction, re.IGNORECASE
        ):
            if all(match.end() <= lo or match.start() >= hi for lo, hi, _ in spans):
                spans.append((match.start(), match.end(), region))
    names: dict[str, str] = {}
    pieces, last = [], 0
    for lo, hi, region in sorted(spans):
        names.setdefault(region, f"prop_{len(names) + 1}")
        pieces += [instruction[last:lo], names[region]]
        last = hi
    pieces.append(instruction[last:])
    return "".join(pieces), {prop: region for region, prop in names.items()}


def lower(formula: str, props: dict[str, str]) -> str:
    """``prop_k`` in a lifted formula back to ``enter(region)``; unknown props are left for the checker."""
    return re.sub(
        r"\bprop_\d+\b",
        lambda m: f"enter({props[m.group(0)]})" if m.group(0) in props else m.group(0),
        formula,
    )


@lru_cache(maxsize=2)
def _load(model_dir: str) -> tuple[Any, Any]:
    try:
        from transformers import AutoModelForSeq2SeqLM, AutoTokenizer
    except ImportError:
        raise ValueError(
            "the NL2TL translator needs transformers; install autotamp[nl2tl]"
        ) from None
    return AutoTokenizer.from_pretrained(
        model_dir
    ), AutoModelForSeq2SeqLM.from_pretrained(model_dir)


@dataclass(frozen=True)
class Seq2SeqTranslator:
    """A local seq2seq model directory (transformers) that maps lifted English to lifted STL."""

    model_dir: str
    max_new_tokens: int = 256

    def __call__(self, instruction: str, scenario: Scenario) -> str:
        tokenizer, model = _load(self.model_dir)
        lifted, props = lift(instruction, scenario)
        inputs = tokenizer(lifted, return_tensors="pt")
        output = model.generate(
            **inputs, max_new_tokens=self.max_new_tokens, num_beams=1, do_sample=False
        )
        return lower(tokenizer.decode(output[0], skip_special_tokens=True), props)


def _transformers_missing() -> bool:
    import importlib.util

    return importlib.util.find_spec("transformers") is None


@dataclass(frozen=True)
class NL2TL:
    """AutoTAMP with a plug-in translator in the LLM's place; the LLM (if any) still checks."""

    name: str = "nl2tl"
    title: str = "NL2TL translator + AutoTAMP checks"
    needs_llm: bool = False
    single_agent_only: bool = False
    make_translator: Callable[[str], Translator] = field(
        default=Seq2SeqTranslator, compare=False
    )
    checks: str = "syntax+semantics"

    def unavailable(self, tools: Tools) -> str | None:
        if tools.nl2tl_model is None:
            return "needs a local seq2seq model directory; pass --nl2tl-model DIR"
        if self.make_translator is Seq2SeqTranslator and _transformers_missing():
            return "needs transformers; install autotamp[nl2tl]"
        return None

    def run(self, case: Case, world: Scenario, tools: Tools) -> Attempt:
        assert tools.nl2tl_model is not None
        translator = self.make_translator(tools.nl2tl_model)
        result = run_loop(
            case.instruction,
            world,
            tools.planner,
            backend=tools.backend,
            offline=translator,
            settings=LoopSettings.ablation(self.checks),
        )
        return loop_attempt(result)
