"""The dataset: counts per scenario, stable ids and seeds, reproducible draws, the built file."""

from collections import Counter

import pytest

from autotamp.evaluate.build import stale_cases
from autotamp.evaluate.dataset import (
    SUITES,
    Case,
    DatasetError,
    cases_path,
    generate_cases,
    read_cases,
    read_tasks,
    select_cases,
    suite_named,
    write_cases,
)
from autotamp.world.sampling import is_clear


@pytest.fixture(scope="module")
def cases():
    return generate_cases()


def _expected(suite):
    """Cases the suite should have: min(cap, wordings available) per instance, times the draws."""
    tasks = read_tasks(suite.family)
    instances = {i for t in tasks for i in suite.instances_of(t)}
    wordings = {
        i: sum(len(t.paraphrases) for t in tasks if i in suite.instances_of(t))
        for i in instances
    }
    return sum(min(suite.paraphrases, n) for n in wordings.values()) * suite.draws


def test_every_suite_has_its_counts_from_the_paraphrase_set(cases):
    counts = Counter(c.suite for c in cases)
    for suite in SUITES:
        assert counts[suite.name] == _expected(suite)
    # the paper's design where the paraphrase set is big enough: 10 x 10 x 2 and 20 x 3 x 5
    assert counts["houseworld1"] == counts["houseworld2"] == 200
    assert counts["overcooked"] == counts["rover"] == counts["wall"] == 300


def test_ids_are_unique_and_name_suite_instance_wording_and_draw(cases):
    assert len({c.id for c in cases}) == len(cases)
    for case in cases[:50]:
        assert (
            case.id == f"{case.suite}/{case.scenario}/{case.paraphrase_id}/d{case.draw}"
        )


def test_generation_is_deterministic(cases):
    assert generate_cases(SUITES[2:3]) == [c for c in cases if c.suite == "chip"]


def test_wordings_of_a_task_share_its_draws_and_draws_differ(cases):
    by_key = {}
    for case in cases:
        by_key.setdefault((case.scenario, case.task_id, case.draw), set()).add(
            (case.seed, case.starts, case.goals)
        )
    assert all(len(v) == 1 for v in by_key.values())
    seeds = {next(iter(v))[0] for v in by_key.values()}
    assert len(seeds) == len(by_key)


def test_houseworld_draws_alternate_rules_a_and_b(cases):
    rules = Counter((c.draw, c.rule) for c in cases if c.suite == "houseworld1")
    assert set(rules) == {(0, "A"), (1, "B")}


def test_every_drawn_start_is_clear(cases):
    for case in cases[::37]:
        world = case.world()
        for agent in world.agents:
            assert is_clear(world, agent.name, agent.start)


def test_round_robin_keeps_every_task_of_an_instance(cases):
    for suite in SUITES:
        tasks = read_tasks(suite.family)
        for instance in {c.scenario for c in cases if c.suite == suite.name}:
            wanted = {t.task_id for t in tasks if instance in suite.instances_of(t)}
            got = {
                c.task_id
                for c in cases
                if c.suite == suite.name and c.scenario == instance
            }
            assert got == wanted


def test_cases_round_trip_through_the_file(cases, tmp_path):
    path = write_cases(cases[:20], tmp_path / "cases.jsonl")
    assert read_cases(path) == cases[:20]
    assert Case.from_json(cases[0].to_json()) == cases[0]


def test_a_file_of_another_version_is_refused(tmp_path):
    path = tmp_path / "old.jsonl"
    path.write_text('{"dataset": "autotamp", "version": 0, "cases": 0}\n')
    with pytest.raises(DatasetError, match="autotamp dataset build"):
        read_cases(path)


def test_the_built_file_matches_the_paraphrase_set():
    if not cases_path().is_file():
        pytest.skip("the dataset was not built (autotamp dataset build)")
    assert stale_cases(read_cases(cases_path())) == []


def test_built_limits_follow_the_rule_where_the_scenario_has_one():
    if not cases_path().is_file():
        pytest.skip("the dataset was not built (autotamp dataset build)")
    built = read_cases(cases_path())
    for case in built:
        if case.suite in ("houseworld1", "chip"):
            assert case.time_limit is None
        elif case.suite == "wall":
            assert case.time_limit == 5.0
        elif case.time_limit is not None:
            assert case.limit_source.startswith("gold@0.8vmax/")


def test_selection_takes_a_spread_of_each_suite(cases):
    chosen = select_cases(cases, ["chip", "wall"], limit=6)
    assert Counter(c.suite for c in chosen) == {"chip": 6, "wall": 6}
    assert len({c.scenario for c in chosen if c.suite == "wall"}) == 3
    with pytest.raises(DatasetError, match="houseworld1"):
        suite_named("houseworld3")
