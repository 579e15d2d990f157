"""The paper's evaluation: the dataset of cases, the gold-STL checker, the methods, runs and reports.

    from autotamp.evaluate import load_cases, select_cases, expand_methods, RunSettings, run_evaluation
    run_evaluation(select_cases(load_cases(), ["houseworld1"], 10), expand_methods(["oracle"]), RunSettings(), "runs/a")

See docs/dataset.md (the cases) and docs/results.md (the tables).
"""

from autotamp.evaluate.checkers import FAILURE_CLASSES, FailureClass, Judgement, judge
from autotamp.evaluate.dataset import (
    DATASET_VERSION,
    SUITES,
    Case,
    DatasetError,
    Suite,
    generate_cases,
    load_cases,
    select_cases,
)
from autotamp.evaluate.interface import Attempt, Method, Tools
from autotamp.evaluate.methods import GROUPS, all_methods, expand_methods, method_named
from autotamp.evaluate.report import load_summary, write_report
from autotamp.evaluate.runner import RunSettings, run_case, run_evaluation

__all__ = [
    "DATASET_VERSION",
    "FAILURE_CLASSES",
    "GROUPS",
    "SUITES",
    "Attempt",
    "Case",
    "DatasetError",
    "FailureClass",
    "Judgement",
    "Method",
    "RunSettings",
    "Suite",
    "Tools",
    "all_methods",
    "expand_methods",
    "generate_cases",
    "judge",
    "load_cases",
    "load_summary",
    "method_named",
    "run_case",
    "run_evaluation",
    "select_cases",
    "write_report",
]
