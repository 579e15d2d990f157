"""Baselines of the paper's evaluation: LLM motion planning, LLM task planning, SayCan, and NL2TL.

Each speaks the method interface of :mod:`autotamp.methods` (``method.run(case, world, tools) ->
Attempt``) and :mod:`autotamp.evaluate` runs them; their prompts, with five worked examples each in
a scene of our own, are in :mod:`autotamp.baselines.prompts`.
"""

from autotamp.baselines.e2e_motion import E2EMotion
from autotamp.baselines.nl2tl import NL2TL, Seq2SeqTranslator, Translator
from autotamp.baselines.saycan import SayCan
from autotamp.baselines.task_planning import TaskFeedback, TaskNaive

__all__ = [
    "BASELINES",
    "NL2TL",
    "E2EMotion",
    "SayCan",
    "Seq2SeqTranslator",
    "TaskFeedback",
    "TaskNaive",
    "Translator",
]

BASELINES = (E2EMotion(), TaskNaive(), SayCan(), TaskFeedback(), NL2TL())
"""The baselines in the order of the paper's tables (NL2TL last)."""
