"""``autotamp solve`` and ``autotamp verify`` through the CLI runner."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from autotamp.cli.main import app

runner = CliRunner()
SPEC = "F[0,50] enter(kitchen) & G[0,50] not_enter(living_room)"


def solve(*args: str):
    return runner.invoke(app, ["solve", "--scenario", "houseworld", *args])


def test_solve_prints_a_verified_plan_and_writes_plan_json(tmp_path):
    out = tmp_path / "plan.json"
    result = solve("--spec", SPEC, "--start", "1.3,-1.3", "--goal", "0,1.3", "--out", str(out))
    assert result.exit_code == 0, result.output
    assert "optimal" in result.output and "verified yes" in result.output
    data = json.loads(out.read_text())
    assert data["status"] == "optimal" and data["verified"] is True
    assert data["agents"][0]["waypoints"][0] == [0.0, 1.3, -1.3]
    assert data["agents"][0]["waypoints"][-1][1:] == [0.0, 1.3]


def test_verify_accepts_the_plan_it_was_given(tmp_path):
    out = tmp_path / "plan.json"
    assert solve("--spec", SPEC, "--start", "1.3,-1.3", "--out", str(out)).exit_code == 0
    result = runner.invoke(app, ["verify", str(out), "--start", "1.3,-1.3"])
    assert result.exit_code == 0, result.output
    assert result.output.startswith("ok")


def test_verify_reports_a_tampered_plan_and_exits_1(tmp_path):
    out = tmp_path / "plan.json"
    assert solve("--spec", SPEC, "--start", "1.3,-1.3", "--out", str(out)).exit_code == 0
    data = json.loads(out.read_text())
    for waypoint in data["agents"][0]["waypoints"][1:]:
        waypoint[0] /= 10  # ten times too fast
    out.write_text(json.dumps(data))
    result = runner.invoke(app, ["verify", str(out), "--start", "1.3,-1.3", "--json"])
    assert result.exit_code == 1
    verdict = json.loads(result.output)
    assert not verdict["ok"] and any(v["kind"] == "speed" for v in verdict["violations"])


def test_infeasible_spec_prints_the_diagnosis_and_exits_1():
    result = solve("--spec", "F[0,0.1] enter(kitchen)", "--segments", "4")
    assert result.exit_code == 1
    assert "infeasible" in result.output and "speed limit" in result.output


def test_bad_spec_is_one_line_on_stderr_with_exit_2():
    result = solve("--spec", "F enter(kitchn)")
    assert result.exit_code == 2
    assert "kitchen" in result.output and "Traceback" not in result.output


def test_bad_start_and_solver_and_scenario_are_usage_errors():
    assert solve("--start", "1,2,3").exit_code == 2
    assert solve("--start", "x,y").exit_code == 2
    assert solve("--solver", "cplex").exit_code == 2
    assert runner.invoke(app, ["solve", "--scenario", "nowhere"]).exit_code == 2


def test_missing_plan_file_is_a_usage_error(tmp_path):
    result = runner.invoke(app, ["verify", str(tmp_path / "none.json")])
    assert result.exit_code == 2 and "autotamp solve --out" in result.output


def test_plot_writes_an_image(tmp_path):
    picture = tmp_path / "plan.png"
    result = solve("--spec", SPEC, "--plot", str(picture))
    assert result.exit_code == 0, result.output
    assert picture.read_bytes()[:4] == b"\x89PNG"


def test_a_start_that_touches_a_bloated_wall_is_planned_and_one_inside_says_how_far():
    args = ["solve", "--scenario", "chip-env2", "--spec", "F[0,50] enter(goal4)", "--first-plan"]
    touching = runner.invoke(app, [*args, "--start", "3.5,4.4"])
    assert touching.exit_code == 0, touching.output
    assert "verified yes" in touching.output
    inside = runner.invoke(app, [*args, "--start", "3.5,4.3995"])
    assert inside.exit_code != 0
    assert "reaches 0.0005 into obstacle wall10" in inside.output and "whatever the spec" not in inside.output
