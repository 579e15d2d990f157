"""The results file: appended records survive, a torn last line is ignored and cut before appending."""

import json

import pytest

from autotamp.evaluate.results import (
    ResultsError,
    ResultsWriter,
    finished_keys,
    read_results,
)


def _record(case, method="oracle", status="success"):
    return {"case": case, "method": method, "status": status}


def test_records_are_read_back_in_order(tmp_path):
    path = tmp_path / "results.jsonl"
    with ResultsWriter(path) as writer:
        writer.write_all([_record("a"), _record("b"), _record("a", "offline")])
    assert [r["case"] for r in read_results(path)] == ["a", "b", "a"]
    assert finished_keys(path) == {("a", "oracle"), ("b", "oracle"), ("a", "offline")}


def test_a_torn_last_line_is_ignored_and_cut_before_the_next_append(tmp_path):
    path = tmp_path / "results.jsonl"
    path.write_text(json.dumps(_record("a")) + "\n" + '{"case": "b", "meth')
    assert finished_keys(path) == {("a", "oracle")}
    with ResultsWriter(path) as writer:
        writer.write(_record("b"))
    lines = path.read_text().splitlines()
    assert [json.loads(line)["case"] for line in lines] == ["a", "b"]


def test_a_broken_line_in_the_middle_is_an_error_naming_it(tmp_path):
    path = tmp_path / "results.jsonl"
    path.write_text(
        json.dumps(_record("a")) + "\nnot json\n" + json.dumps(_record("b")) + "\n"
    )
    with pytest.raises(ResultsError, match=":2:"):
        read_results(path)


def test_a_missing_file_holds_nothing(tmp_path):
    assert read_results(tmp_path / "none.jsonl") == []
