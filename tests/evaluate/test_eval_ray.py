"""``--executor ray`` runs the same cases on a local Ray instance and gets the same verdicts."""

import pytest

from autotamp.evaluate.dataset import generate_cases, select_cases
from autotamp.evaluate.methods import expand_methods
from autotamp.evaluate.results import read_results
from autotamp.evaluate.runner import RunSettings, run_evaluation

ray = pytest.importorskip("ray")


@pytest.mark.slow
def test_ray_and_local_runs_agree(tmp_path):
    cases = select_cases(generate_cases(), ["houseworld1"], limit=3)
    methods = expand_methods(["oracle"])
    settings = RunSettings(plan_time_limit=10.0)
    run_evaluation(cases, methods, settings, tmp_path / "local")
    try:
        run_evaluation(
            cases, methods, settings, tmp_path / "ray", jobs=2, executor="ray"
        )
    finally:
        ray.shutdown()

    def verdicts(directory):
        return {
            r["case"]: (r["status"], r["failure"])
            for r in read_results(directory / "results.jsonl")
        }

    assert verdicts(tmp_path / "ray") == verdicts(tmp_path / "local")
    assert len(verdicts(tmp_path / "ray")) == 3
