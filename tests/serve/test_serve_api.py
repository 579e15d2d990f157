"""The JSON API of ``autotamp serve`` on the framework's test client: every endpoint, bad inputs, limits."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from serve_helpers import README_INSTRUCTION, crash_or_run, serving, slow_runner, sse_events, submit, wait_for
from typer.testing import CliRunner

from autotamp.cli.main import app as cli
from autotamp.serve.scene import css_colour
from autotamp.serve.settings import ServeSettings, is_loopback
from autotamp.translate.transcript import load_transcript
from autotamp.viz.figure import region_colours
from autotamp.world.files import ScenarioError, list_scenarios, load_scenario

EXTENDS_HOUSEWORLD = """\
extends: houseworld
name: my-house
agents:
  - {name: robot, start: [1.3, -1.2], extent: 0.055, vmax: 1, goal: [0, 1.3]}
"""


# -- server, page, static files ------------------------------------------------------------------------


def test_health_config_and_the_openapi_description() -> None:
    with serving(warm_up=True) as client:
        health = client.get("/api/health").json()
        assert health["status"] == "ok" and health["jobs"]["workers"] == 2
        deadline = time.monotonic() + 20
        while not client.get("/api/health").json()["ready"] and time.monotonic() < deadline:
            time.sleep(0.05)
        assert client.get("/api/health").json()["ready"]
        config = client.get("/api/config").json()
        assert config["model"] is None and config["translators"] == ["offline"]
        assert config["limits"]["instruction_chars"] == 2000
        paths = set(client.get("/openapi.json").json()["paths"])
        assert {
            "/api/health", "/api/config", "/api/scenarios", "/api/scenarios/{key}", "/api/jobs", "/api/jobs/{job_id}",
            "/api/jobs/{job_id}/events", "/api/jobs/{job_id}/cancel", "/api/jobs/{job_id}/plan.json",
            "/api/jobs/{job_id}/transcript.json",
        } <= paths
        assert "swagger" in client.get("/docs").text.lower()


def test_the_page_and_its_files_are_served_with_a_strict_content_policy() -> None:
    with serving() as client:
        page = client.get("/")
        assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
        policy = page.headers["content-security-policy"]
        assert "script-src 'self'" in policy and "unsafe-inline" not in policy
        assert page.headers["x-content-type-options"] == "nosniff"
        assert '<script src="/static/app.js"' in page.text and "<script>" not in page.text
        script = client.get("/static/app.js")
        assert script.status_code == 200 and "javascript" in script.headers["content-type"]
        for unsafe in ("innerHTML", "outerHTML", "insertAdjacentHTML", "document.write", "eval(", "new Function"):
            assert unsafe not in script.text, unsafe
        assert client.get("/static/style.css").status_code == 200
        assert client.get("/static/../app.py").status_code == 404


def test_only_loopback_host_names_are_answered_by_default() -> None:
    assert ServeSettings().host == "127.0.0.1" and ServeSettings().local_only
    assert is_loopback("localhost") and is_loopback("::1") and is_loopback("127.0.0.2")
    assert not ServeSettings(host="0.0.0.0").local_only and not is_loopback("192.168.1.5")
    with serving() as client:
        assert client.get("/api/health", headers={"host": "localhost:8000"}).status_code == 200
        rebinding = client.get("/api/health", headers={"host": "attacker.example"})
        assert rebinding.status_code == 400


def test_settings_refuse_impossible_values() -> None:
    for wrong in ({"jobs": 0}, {"port": 70000}, {"time_limit": 0}, {"queue": -1}):
        with pytest.raises(ValueError):
            ServeSettings(**wrong)


# -- scenarios -------------------------------------------------------------------------------------------


def test_the_scenario_list_holds_every_built_in() -> None:
    with serving() as client:
        listed = client.get("/api/scenarios").json()
    assert [entry["name"] for entry in listed] == list_scenarios()
    house = next(entry for entry in listed if entry["name"] == "houseworld")
    assert house == {**house, "dim": 2, "agents": 1, "regions": 12, "uploaded": False}


def test_a_scenario_comes_with_what_the_page_draws_and_its_example_tasks() -> None:
    world = load_scenario("houseworld")
    with serving() as client:
        detail = client.get("/api/scenarios/houseworld").json()
        drone = client.get("/api/scenarios/drone-window").json()
    regions = {region["name"]: region for region in detail["scene"]["regions"]}
    kitchen = regions["kitchen"]
    face, edge = region_colours(world.region("kitchen"))
    assert kitchen["fill"] == css_colour(face) and kitchen["stroke"] == css_colour(edge)
    assert kitchen["label"]["rotation"] == 90  # tall and narrow: upright, as in the PNG
    assert regions["wall1"]["label"] is None and regions["wall1"]["obstacle"]
    assert len(kitchen["points"]) == 4 and [-1.2, -1.4] in kitchen["points"]
    (robot,) = detail["scene"]["agents"]
    assert robot["extent"] == [0.055, 0.055] and robot["start"] == [1.3, -1.3]
    assert detail["scene"]["bounds"] == [-1.5, 1.5, -1.5, 1.5]
    reference, *tasks = detail["examples"]
    assert reference["source"] == "reference task" and reference["stl"] == world.reference_spec
    assert README_INSTRUCTION in [task["instruction"] for task in tasks]
    assert drone["scene"]["dim"] == 3 and all(region["heights"] for region in drone["scene"]["regions"])


def test_unknown_and_path_like_scenarios_are_refused() -> None:
    with serving() as client:
        missing = client.get("/api/scenarios/housewrld")
        assert missing.status_code == 404 and "did you mean 'houseworld'" in missing.json()["detail"]
        for sneaky in ("..%2F..%2Fetc%2Fpasswd", "x.yaml", "upload-0000"):
            response = client.get(f"/api/scenarios/{sneaky}")
            assert response.status_code == 404, sneaky
            assert "\n" not in response.json()["detail"]


def test_an_uploaded_scenario_is_validated_kept_and_planned_in() -> None:
    with serving() as client:
        response = client.post("/api/scenarios", json={"filename": "My House.yaml", "text": EXTENDS_HOUSEWORLD})
        assert response.status_code == 201, response.text
        detail = response.json()
        assert detail["name"].startswith("upload-") and detail["uploaded"] and detail["source"] == "My House.yaml"
        assert detail["scene"]["agents"][0]["start"] == [1.3, -1.2]
        assert client.get(f"/api/scenarios/{detail['name']}").json()["source"] == "My House.yaml"
        job = submit(client, scenario=detail["name"])
        view = wait_for(client, job["id"])
    assert view["status"] == "done" and view["result"]["plan"]["verified"]
    assert view["result"]["plan"]["scenario"] == "my-house"


@pytest.mark.parametrize(
    ("filename", "text", "expected"),
    [
        ("bad.yaml", "name: [unclosed", "bad.yaml: line 1: not valid YAML"),
        ("bad.json", "{", "bad.json: line 1: not valid JSON"),
        ("notes.txt", "name: x", "notes.txt: not a scenario file"),
        ("sneaky.yaml", "extends: /etc/autotamp/secret.yaml\nname: x\n", "may extend only a built-in scenario"),
        ("../../evil.yaml", "[1, 2]", "evil.yaml: a scenario file must be a mapping"),
    ],
)
def test_a_wrong_upload_is_answered_with_the_clis_one_line_error(filename: str, text: str, expected: str) -> None:
    with serving() as client:
        response = client.post("/api/scenarios", json={"filename": filename, "text": text})
    assert response.status_code == 400
    detail = response.json()["detail"]
    assert expected in detail and "\n" not in detail and "/tmp" not in detail


def test_an_upload_error_reads_as_the_cli_reads_the_same_file(tmp_path: Path) -> None:
    text = EXTENDS_HOUSEWORLD.replace("vmax: 1", "vmax: -1, colour: red")
    path = tmp_path / "house.yaml"
    path.write_text(text)
    with pytest.raises(ScenarioError) as cli_error:
        load_scenario(path)
    with serving() as client:
        response = client.post("/api/scenarios", json={"filename": "house.yaml", "text": text})
    assert response.status_code == 400
    assert response.json()["detail"] == str(cli_error.value).replace(str(path), "house.yaml")


def test_uploads_and_bodies_over_the_limits_are_refused() -> None:
    with serving(max_upload=1000, max_body=4000) as client:
        big = client.post("/api/scenarios", json={"filename": "big.yaml", "text": "#" * 2000})
        assert big.status_code == 413 and "upload limit" in big.json()["detail"]
        huge = client.post("/api/scenarios", json={"filename": "huge.yaml", "text": "#" * 10_000})
        assert huge.status_code == 413 and "request body" in huge.json()["detail"]
        streamed = client.post("/api/jobs", content=iter([b'{"instruction": "', b"x" * 5000, b'"}']),
                               headers={"content-type": "application/json"})
        assert streamed.status_code == 413
        assert client.get("/api/health").status_code == 200


# -- jobs ------------------------------------------------------------------------------------------------


def test_the_readme_instruction_is_planned_streamed_and_downloadable(tmp_path: Path) -> None:
    with serving() as client:
        job = submit(client)
        assert job["status"] in ("queued", "running") and job["translator"] == "offline"
        events = sse_events(client, job["id"])  # to the end event (the job time-out is the hang guard)
        kinds = [kind for _, kind, _ in events]
        assert kinds[0] == "status" and kinds[-1] == "end" and "running" in [d.get("status") for _, _, d in events]
        stages = [data["stage"] for _, kind, data in events if kind == "step"]
        assert stages == ["translate", "syntax", "plan"]
        assert [int(index) for index, _, _ in events] == list(range(len(events)))
        end = events[-1][2]
        assert end["status"] == "done" and end["result"]["succeeded"]
        result = client.get(f"/api/jobs/{job['id']}").json()["result"]
        assert "transcript" not in result
        assert result["understood_as"] == "Visit the cyan kitchen, then the pink bedroom; never enter the blue living room."
        plan = result["plan"]
        assert plan["verified"] and plan["status"] == "optimal" and plan["instruction"] == README_INSTRUCTION
        visited = [region for state in result["states"]["robot"] for region in state["regions"]]
        assert visited.index("kitchen") < visited.index("bedroom") and "living_room" not in visited

        resumed = sse_events(client, job["id"], headers={"last-event-id": str(len(events) - 2)})
        assert [kind for _, kind, _ in resumed] == ["end"]

        plan_file = client.get(f"/api/jobs/{job['id']}/plan.json")
        assert plan_file.headers["content-disposition"] == 'attachment; filename="plan.json"'
        assert json.loads(plan_file.text) == plan
        transcript = client.get(f"/api/jobs/{job['id']}/transcript.json")
        (tmp_path / "transcript.json").write_text(transcript.text)
    recorded = load_transcript(tmp_path / "transcript.json")
    assert recorded["instruction"] == README_INSTRUCTION and recorded["translator"] == "offline"
    replayed = CliRunner().invoke(cli, ["plan", "--replay", str(tmp_path / "transcript.json"), "--out", str(tmp_path / "r")])
    assert replayed.exit_code == 0, replayed.output
    assert "replay matches the recorded run" in replayed.output


@pytest.mark.parametrize(
    ("body", "status", "expected"),
    [
        ({"instruction": "   ", "scenario": "houseworld"}, 422, "instruction: give the task in plain words"),
        ({"instruction": "x" * 2001, "scenario": "houseworld"}, 413, "over the limit of 2000"),
        ({"instruction": "go", "scenario": "houseworld", "translator": "gpt"}, 422, "translator: Input should be"),
        ({"instruction": "go", "scenario": "houseworld", "translator": "llm"}, 400, "this server has no model"),
        ({"instruction": "go", "scenario": "nowhere"}, 400, "scenario: nowhere: no built-in scenario"),
        ({"instruction": "go", "scenario": "/etc/passwd.yaml"}, 400, "not a built-in scenario name"),
        ({"instruction": "go", "scenario": "houseworld", "extra": 1}, 422, "extra: Extra inputs are not permitted"),
        ({"scenario": "houseworld"}, 422, "instruction: Field required"),
    ],
)
def test_bad_job_requests_get_a_one_line_reason(body: dict[str, object], status: int, expected: str) -> None:
    with serving() as client:
        response = client.post("/api/jobs", json=body)
    assert response.status_code == status, response.text
    detail = response.json()["detail"]
    assert isinstance(detail, str) and expected in detail and "\n" not in detail and "Traceback" not in detail


def test_a_body_that_is_not_json_is_refused_in_one_line() -> None:
    with serving() as client:
        response = client.post("/api/jobs", content=b"instruction=go", headers={"content-type": "text/plain"})
        assert response.status_code == 422 and isinstance(response.json()["detail"], str)
        broken = client.post("/api/jobs", content=b'{"instruction": ', headers={"content-type": "application/json"})
        assert broken.status_code == 422 and isinstance(broken.json()["detail"], str)


def test_a_translation_failure_says_why_and_has_a_transcript_but_no_plan() -> None:
    with serving() as client:
        job = submit(client, instruction="Sing me a song about the weather.")
        view = wait_for(client, job["id"])
        assert view["status"] == "done" and view["result"]["outcome"] == "translation_error"
        assert view["result"]["message"]
        missing = client.get(f"/api/jobs/{job['id']}/plan.json")
        assert missing.status_code == 404 and "made no plan" in missing.json()["detail"]
        assert client.get(f"/api/jobs/{job['id']}/transcript.json").status_code == 200


def test_unknown_jobs_are_404_everywhere() -> None:
    with serving() as client:
        for method, path in [("GET", ""), ("GET", "/events"), ("POST", "/cancel"), ("GET", "/plan.json"),
                             ("GET", "/transcript.json")]:
            response = client.request(method, f"/api/jobs/feedc0de{path}")
            assert response.status_code == 404 and "no job 'feedc0de'" in response.json()["detail"]


def test_a_full_queue_answers_429_with_retry_after_and_the_server_keeps_serving() -> None:
    with serving(runner=slow_runner, jobs=1, queue=1) as client:
        first, second = submit(client), submit(client)
        refused = client.post("/api/jobs", json={"instruction": "go", "scenario": "houseworld"})
        assert refused.status_code == 429 and "busy" in refused.json()["detail"]
        assert int(refused.headers["retry-after"]) >= 1
        wait_for(client, first["id"], ("running",))
        jobs = client.get("/api/health").json()["jobs"]
        assert (jobs["running"], jobs["queued"]) == (1, 1)
        assert client.get(f"/api/jobs/{second['id']}").json()["position"] == 0
        for job in (first, second):
            client.post(f"/api/jobs/{job['id']}/cancel")
        assert wait_for(client, first["id"])["status"] == "cancelled"
        assert submit(client)["status"] in ("queued", "running")


def test_queued_and_running_jobs_can_be_cancelled_and_the_worker_is_stopped() -> None:
    """The one worker is on a job that would sleep a minute: once that job is cancelled, the next one
    runs, on a fresh process (the time-outs are hang guards, far below the minute; benchmarks/serve_load.py
    --cancel measures how fast a cancel is)."""
    with serving(runner=slow_runner, jobs=1, queue=2) as client:
        running, queued = submit(client), submit(client)
        assert _first_step(client, running["id"]) == "slow test job"
        cancelled = client.post(f"/api/jobs/{queued['id']}/cancel").json()
        assert cancelled["status"] == "cancelled" and cancelled["error"] == "cancelled before it started"
        client.post(f"/api/jobs/{running['id']}/cancel")
        view = wait_for(client, running["id"])
        assert view["status"] == "cancelled" and view["error"] == "cancelled while it ran"
        assert [step["detail"] for step in view["steps"]] == ["slow test job"]
        events = sse_events(client, running["id"])
        assert events[-1][1] == "end" and events[-1][2]["status"] == "cancelled"
        assert client.get(f"/api/jobs/{running['id']}/plan.json").status_code == 404
        following = submit(client)
        assert _first_step(client, following["id"]) == "slow test job"  # its fresh process runs it
        client.post(f"/api/jobs/{following['id']}/cancel")


def _first_step(client: TestClient, job_id: str, timeout: float = 30.0) -> str | None:
    """The detail of the job's first step, once it has one (None after ``timeout``, a hang guard)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        steps = client.get(f"/api/jobs/{job_id}").json()["steps"]
        if steps:
            return str(steps[0]["detail"])
        time.sleep(0.02)
    return None


def test_a_finished_job_stays_as_it_was_when_cancelled() -> None:
    with serving() as client:
        job = submit(client)
        assert wait_for(client, job["id"])["status"] == "done"
        assert client.post(f"/api/jobs/{job['id']}/cancel").json()["status"] == "done"


def test_downloads_wait_for_the_end_of_the_job() -> None:
    with serving(runner=slow_runner) as client:
        job = submit(client)
        for name in ("plan.json", "transcript.json"):
            response = client.get(f"/api/jobs/{job['id']}/{name}")
            assert response.status_code == 409 and "comes when it is done" in response.json()["detail"]
        client.post(f"/api/jobs/{job['id']}/cancel")


def test_a_job_past_its_time_out_is_stopped() -> None:
    app_settings = {"runner": slow_runner, "job_timeout": 0.5}
    with serving(**app_settings) as client:
        view = wait_for(client, submit(client)["id"])
    assert view["status"] == "failed" and view["error"] == "stopped after 0.5 s, the job time-out"


def test_a_crashed_worker_fails_its_job_and_the_server_goes_on() -> None:
    with serving(runner=crash_or_run) as client:
        crashed = wait_for(client, submit(client, instruction="crash")["id"])
        assert crashed["status"] == "failed"
        assert crashed["error"] == "the worker process stopped unexpectedly (exit code 3)"
        assert wait_for(client, submit(client)["id"])["status"] == "done"


def test_old_finished_jobs_are_forgotten() -> None:
    with serving(keep_jobs=2) as client:
        ids = []
        for _ in range(3):
            ids.append(submit(client)["id"])
            wait_for(client, ids[-1])
        assert client.get(f"/api/jobs/{ids[0]}").status_code == 404
        assert client.get(f"/api/jobs/{ids[-1]}").status_code == 200


# -- a model that answers with markup, and keys ---------------------------------------------------------

PLANTED_KEY = "sk-test-PLANTED-9876543210"
GOOD = "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)"
MARKUP = '<img src=x onerror="window.__pwned=1"><script>window.__pwned=2</script>'


def scripted_model(tmp_path: Path) -> str:
    """A scripted model whose first answer carries markup and the planted key, then a good STL."""
    answers = [
        f"```\n{MARKUP} enter(kitchen) {PLANTED_KEY}\n```",
        GOOD,
        json.dumps({"matches": True, "reason": f"as asked {MARKUP}", "stl": GOOD}),
    ]
    path = tmp_path / "answers.json"
    path.write_text(json.dumps(answers))
    return f"scripted:{path}"


def test_a_model_answer_with_markup_stays_text_and_the_key_never_leaves(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", PLANTED_KEY)
    with serving(model=scripted_model(tmp_path)) as client:
        config = client.get("/api/config")
        assert config.json()["translators"] == ["offline", "llm"]
        job = submit(client, instruction=f"{MARKUP} Visit the kitchen, then the bedroom.", translator="llm")
        events = client.get(f"/api/jobs/{job['id']}/events").text
        view = client.get(f"/api/jobs/{job['id']}")
        transcript = client.get(f"/api/jobs/{job['id']}/transcript.json").text
        plan = client.get(f"/api/jobs/{job['id']}/plan.json").text
    result = view.json()
    assert result["status"] == "done" and result["result"]["succeeded"], result
    assert [step["stage"] for step in result["steps"]] == ["translate", "syntax", "syntax", "plan", "semantic"]
    assert MARKUP in result["steps"][0]["stl"] and MARKUP in result["instruction"]
    assert view.headers["content-type"] == "application/json"
    for text in (config.text, events, view.text, transcript, plan):
        assert PLANTED_KEY not in text
    assert "[redacted]" in result["steps"][0]["stl"]


def test_the_planner_gets_only_the_jobs_planner_time(monkeypatch: pytest.MonkeyPatch) -> None:
    from autotamp.serve import worker

    given: list[float] = []

    def fake_plan(scenario, formula, options):  # type: ignore[no-untyped-def]
        given.append(options.time_limit)
        time.sleep(0.1)
        return "planned"

    monkeypatch.setattr(worker, "plan", fake_plan)
    monkeypatch.setattr(worker, "MIN_PLANNER_CALL", 0.05)
    planner = worker._BudgetedPlanner(0.3)
    for _ in range(4):
        assert planner(None, None) == "planned"  # type: ignore[arg-type]
    assert given[0] == 0.3 and 0.05 < given[1] < 0.21 and given[-1] == 0.05
