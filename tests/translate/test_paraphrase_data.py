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
def test_a_quarter_of_every_task_is_held_out(family: str, task: dict) -> None:
    """``heldout5`` (written before round 5's translator work, from descriptions and gold only) is
    the held-out set.

    The held-out wordings of earlier rounds became development data once seen (round 1's as
    ``dev``; ``heldout2``, ``heldout3`` and ``heldout4`` kept their labels).  Each split's wordings
    follow the earlier splits'.  Every task holds out at least a quarter of its wordings: 10 of 38
    per HouseWorld task, 8 of 32 per task elsewhere.
    """
    order = ["dev", "heldout2", "heldout3", "heldout4", "heldout5"]
    labels = [p["split"] for p in task["paraphrases"]]
    splits = Counter(labels)
    assert set(splits) == set(order)
    assert labels == sorted(labels, key=order.index)
    assert splits["heldout5"] == (10 if family == "houseworld" else 8)
    assert len(task["paraphrases"]) == (38 if family == "houseworld" else 32)
    assert 4 * splits["heldout5"] >= len(task["paraphrases"])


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


HELDOUT_FILES = {"heldout6": "h6", "heldout7": "h7", "heldout8": "h8", "heldout9": "h9", "heldout10": "h10",
                 "heldout11": "h11", "heldout12": "h12",
                 "heldout13": "h13", "heldout14": "h14", "heldout15": "h15", "heldout16": "h16",
                 "heldout17": "h17", "heldout18": "h18", "heldout19": "h19",
                 "heldout20": "h20", "heldout21": "h21", "heldout22": "h22",
                 "heldout23": "h23", "heldout24": "h24",
                 "heldout25": "h25", "heldout26": "h26",
                 "heldout27": "h27", "heldout28": "h28",
                 "heldout29": "h29", "heldout30": "h30",
                 "heldout31": "h31"}
"""Issue 12's held-out splits (one per round), each written before that round's work by a writer who
saw only task descriptions, golds and scene text: 12 wordings per HouseWorld task and 10 elsewhere, in
five registers."""
HELDOUT = {
    split: [json.loads(line) for line in (DATA / f"{split}.jsonl").read_text().splitlines() if line.strip()]
    for split in HELDOUT_FILES
}
REGISTERS = ("ornate", "casual", "terse", "nonnative", "typos")


@pytest.mark.parametrize("split", HELDOUT_FILES)
def test_heldout_split_is_well_formed(split: str) -> None:
    rows, tag = HELDOUT[split], HELDOUT_FILES[split]
    tasks = {task["task_id"]: family for family, task in ALL}
    assert len({row["id"] for row in rows}) == len(rows)
    assert all(set(row) == {"id", "task_id", "register", "text"} and row["text"].strip() for row in rows)
    assert all(row["id"].startswith(f"{row['task_id']}-{tag}-") and row["register"] in REGISTERS for row in rows)
    per_task = Counter(row["task_id"] for row in rows)
    assert per_task == {task_id: 12 if family == "houseworld" else 10 for task_id, family in tasks.items()}


@pytest.mark.parametrize("split", HELDOUT_FILES)
def test_heldout_split_repeats_no_other_wording(split: str) -> None:
    seen = {p["text"].casefold() for _, task in ALL for p in task["paraphrases"]}
    seen |= {task["description"].casefold() for _, task in ALL}
    seen |= {row["text"].casefold() for other, rows in HELDOUT.items() if other != split for row in rows}
    texts = [row["text"].casefold() for row in HELDOUT[split]]
    assert len(set(texts)) == len(texts)
    assert not seen & set(texts)
