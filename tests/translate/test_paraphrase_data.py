"""The paraphrase set (``autotamp/evaluate/data/*.jsonl``) is well formed and its gold specs check."""

from __future__ import annotations

import json
from collections import Counter
from importlib import resources

import pytest
from scenes import FAMILIES, scenario

from autotamp.stl.check import check
from autotamp.stl.transform import horizon

DATA = resources.files("autotamp.evaluate") / "data"
TASKS = {family: [json.loads(line) for line in (DATA / f"{family}.jsonl").read_text().splitlines() if line.strip()]
         for family in FAMILIES}
ALL = [(family, task) for family, tasks in TASKS.items() for task in tasks]


def test_one_file_per_family() -> None:
    assert {f"{f}.jsonl" for f in FAMILIES} <= {p.name for p in DATA.iterdir()}


def test_sizes() -> None:
    house = TASKS["houseworld"]
    assert len(house) >= 10 and all(len(t["paraphrases"]) >= 10 for t in house)
    for family, tasks in TASKS.items():
        assert sum(len(t["paraphrases"]) for t in tasks) >= 20, family


def test_ids_are_unique_and_structured() -> None:
    task_ids = [t["task_id"] for _, t in ALL]
    paraphrase_ids = [p["id"] for _, t in ALL for p in t["paraphrases"]]
    assert len(set(task_ids)) == len(task_ids)
    assert len(set(paraphrase_ids)) == len(paraphrase_ids)
    for _, task in ALL:
        assert set(task) == {"task_id", "scenario", "description", "gold", "paraphrases"}
        assert all(p["id"].startswith(task["task_id"] + "-") for p in task["paraphrases"])
        assert all(set(p) == {"id", "text", "split"} and p["text"].strip() for p in task["paraphrases"])


@pytest.mark.parametrize(("family", "task"), ALL, ids=[t["task_id"] for _, t in ALL])
def test_six_wordings_of_every_task_are_held_out(family: str, task: dict) -> None:
    """``heldout4`` (written before round 4's translator work) is the held-out set.

    Round 1's held-out wordings became dev once seen; ``heldout2`` and ``heldout3`` (written before
    rounds 2 and 3) have since become development data too.  Each split's wordings follow the
    earlier splits'.  Every task holds out exactly 6 wordings: 6 of 28 per HouseWorld task (just
    over a fifth), 6 of 24 per task elsewhere (a quarter).
    """
    order = ["dev", "heldout2", "heldout3", "heldout4"]
    labels = [p["split"] for p in task["paraphrases"]]
    splits = Counter(labels)
    assert set(splits) == set(order)
    assert labels == sorted(labels, key=order.index)
    assert splits["heldout4"] == 6
    assert len(task["paraphrases"]) == (28 if family == "houseworld" else 24)
    assert splits["dev"] > splits["heldout4"]


@pytest.mark.parametrize(("family", "task"), ALL, ids=[t["task_id"] for _, t in ALL])
def test_gold_checks_against_its_scenario(family: str, task: dict) -> None:
    assert task["scenario"] in FAMILIES[family]
    world = scenario(task["scenario"])
    result = check(task["gold"], world.region_names, world.agent_names)
    assert result.valid, [e.message for e in result.errors]
    assert result.text == task["gold"]  # written canonically
    assert result.formula is not None and horizon(result.formula, world.horizon) <= 3 * world.horizon


def test_paraphrases_are_distinct_within_a_task() -> None:
    for _, task in ALL:
        texts = [p["text"].casefold() for p in task["paraphrases"]]
        assert len(set(texts)) == len(texts), task["task_id"]
