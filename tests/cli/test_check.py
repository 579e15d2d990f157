"""``autotamp check``: exit codes, the JSON shape, carets under positions, one-line usage errors."""

from __future__ import annotations

import json
import sys
import types

import pytest
from typer.testing import CliRunner

from autotamp.cli.main import app

runner = CliRunner()
ISSUE_SPEC = "F[0,10] enter(kitchen) & G !enter(living_room)"


def run(*args: str):  # noqa: ANN201 - typer's Result
    return runner.invoke(app, ["check", *args])


def test_the_issue_example_prints_valid_json_with_the_canonical_form() -> None:
    result = run(ISSUE_SPEC, "--regions", "kitchen,living_room", "--json")
    assert result.exit_code == 0
    assert json.loads(result.stdout) == {
        "valid": True, "formula": "F[0,10] enter(kitchen) & G[0,inf] !enter(living_room)", "errors": [],
    }


def test_a_valid_spec_prints_its_canonical_form() -> None:
    result = run("eventually enter(KITCHEN)", "--regions", "kitchen, living_room")
    assert result.exit_code == 0
    assert result.stdout == "F[0,inf] enter(kitchen)\n"


def test_a_malformed_spec_prints_every_error_as_json_and_exits_1() -> None:
    result = run("F[5,2] enter(bathroom) & (G enter(kitchen)", "--regions", "kitchen,restroom", "--json")
    assert result.exit_code == 1
    data = json.loads(result.stdout)
    assert set(data) == {"valid", "formula", "errors"}
    assert data["valid"] is False and data["formula"] is None
    assert [(e["position"], set(e)) for e in data["errors"]] == [
        (1, {"message", "position", "hint"}), (13, {"message", "position", "hint"}),
        (25, {"message", "position", "hint"}),
    ]
    assert data["errors"][1]["message"].startswith("unknown region 'bathroom' at 13; known: restroom, kitchen")


def test_errors_are_printed_with_a_caret_under_their_position() -> None:
    spec = "F[0,10] enter(bathroom)"
    result = run(spec, "--regions", "kitchen,restroom")
    assert result.exit_code == 1
    lines = result.stdout.splitlines()
    assert lines[0] == "error: unknown region 'bathroom' at 14; known: restroom, kitchen"
    assert lines[1] == "  " + spec
    assert lines[2] == "  " + " " * 14 + "^"
    assert lines[3].startswith("  hint: ")
    assert lines[-1] == "1 error"


def test_the_caret_finds_its_line_in_a_multi_line_spec() -> None:
    result = run("F enter(kitchen) &\n  G enter(garage)", "--regions", "kitchen")
    lines = result.stdout.splitlines()
    assert lines[1:3] == ["    G enter(garage)", "  " + " " * 10 + "^"]


def test_agents_make_a_multi_agent_scenario() -> None:
    result = run("any(F enter(kitchen)) & F enter(kitchen)", "--regions", "kitchen", "--agents", "a1,a2", "--json")
    assert result.exit_code == 1
    (error,) = json.loads(result.stdout)["errors"]
    assert "has no agent in a multi-agent scenario" in error["message"]


def test_the_prefix_form_is_checked_with_token_positions() -> None:
    result = run("['and', 'finally', 'enter(room1)', 'enter(room7)']", "--regions", "kitchen,bedroom")
    assert result.exit_code == 1
    assert result.stdout.splitlines()[0] == (
        "error: 'room7' at token 3 is not in the scene: it lists 2 regions, room1 to room2"
    )
    assert "^" not in result.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((ISSUE_SPEC,), "give either --scenario NAME or --regions a,b,c (exactly one of them)"),
        ((ISSUE_SPEC, "--scenario", "houseworld", "--regions", "kitchen"), "give either --scenario NAME"),
        ((ISSUE_SPEC, "--regions", " , "), "--regions needs at least one name"),
        ((ISSUE_SPEC, "--regions", "living room"), "--regions: 'living room' is not a name"),
        ((ISSUE_SPEC, "--regions", "kitchen", "--agents", ""), "--agents needs at least one name"),
    ],
)
def test_usage_errors_are_one_line_and_exit_2(args: tuple[str, ...], message: str) -> None:
    result = run(*args)
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr.startswith(f"error: {message}") and result.stderr.count("\n") == 1


def fake_scenario_library(monkeypatch: pytest.MonkeyPatch) -> None:
    """Stand in for ``autotamp.world.files`` with one scenario named 'house'."""

    def load_scenario(name: str) -> types.SimpleNamespace:
        if name != "house":
            raise ValueError(f"{name}: no built-in scenario of that name")
        return types.SimpleNamespace(region_names=("kitchen", "bedroom"), agent_names=("robot",))

    monkeypatch.setitem(sys.modules, "autotamp.world.files", types.SimpleNamespace(load_scenario=load_scenario))


def test_scenario_names_come_from_the_scenario_library(monkeypatch: pytest.MonkeyPatch) -> None:
    fake_scenario_library(monkeypatch)
    result = run("F enter(Bedroom, ROBOT)", "--scenario", "house")
    assert (result.exit_code, result.stdout) == (0, "F[0,inf] enter(bedroom, robot)\n")


def test_an_unknown_scenario_is_a_one_line_usage_error(monkeypatch: pytest.MonkeyPatch) -> None:
    fake_scenario_library(monkeypatch)
    result = run(ISSUE_SPEC, "--scenario", "castle")
    assert result.exit_code == 2
    assert result.stderr == "error: cannot load scenario 'castle': castle: no built-in scenario of that name\n"


def test_agents_do_not_go_with_a_scenario(monkeypatch: pytest.MonkeyPatch) -> None:
    fake_scenario_library(monkeypatch)
    result = run(ISSUE_SPEC, "--scenario", "house", "--agents", "a1")
    assert result.exit_code == 2
    assert result.stderr.startswith("error: --agents goes with --regions")


def test_a_missing_scenario_library_is_a_one_line_usage_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "autotamp.world.files", None)
    result = run(ISSUE_SPEC, "--scenario", "houseworld")
    assert result.exit_code == 2
    assert result.stderr.startswith("error: --scenario needs the scenario library")
    assert result.stderr.count("\n") == 1
