"""Fuzzed requests to ``autotamp serve``'s API: every answer is below 500, an error is one JSON line.

Mutated copies of good request bodies (a value swapped for a wild one, keys dropped or renamed),
odd strings (lone surrogates, NUL, long names, non-ASCII digits), raw bytes as JSON bodies, and
odd path segments and ``Last-Event-ID`` headers: 200 requests per test, 1,000 in all.  Jobs
run :func:`slow_runner` with one worker and one queue place, so accepted jobs soon fill the
server and the rest are refused with 429: the planner never runs here.
"""

from __future__ import annotations

import json
import urllib.parse
from collections.abc import Iterator
from typing import Any

import httpx
import pytest
from fastapi.testclient import TestClient
from fuzz_strategies import mutated_tree, wild_values
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from serve_helpers import README_INSTRUCTION, serving, slow_runner
from test_serve_api import EXTENDS_HOUSEWORLD

from autotamp.serve.app import _event_index

REQUESTS = settings(max_examples=200, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])

ODD_TEXTS = ("\x00", "a\x00.yaml", "\ud800", "²", "１２", "٣", "9" * 5000, "..", "/", "\\", "upload-",
             "é" * 200 + ".yaml", "x" * 300 + ".json", "%2e%2e", "houseworld\n", " houseworld")
odd_text: st.SearchStrategy[str] = st.one_of(
    st.sampled_from(ODD_TEXTS),
    st.sampled_from(ODD_TEXTS),
    st.text(st.characters(codec=None, exclude_categories=()), max_size=12),  # lone surrogates and all
)

JOB = {"instruction": README_INSTRUCTION, "scenario": "houseworld", "translator": "offline"}
UPLOAD = {"filename": "house.yaml", "text": EXTENDS_HOUSEWORLD}


@pytest.fixture(scope="module")
def served() -> Iterator[tuple[TestClient, str]]:
    """The app, and a job on it that was cancelled at once: its routes answer for real (its event
    stream ends at once), so odd headers reach the code that reads them."""
    with serving(runner=slow_runner, jobs=1, queue=1, raise_server_exceptions=False) as started:
        job = started.post("/api/jobs", json=JOB).json()
        started.post(f"/api/jobs/{job['id']}/cancel")
        yield started, str(job["id"])


@pytest.fixture(scope="module")
def client(served: tuple[TestClient, str]) -> TestClient:
    return served[0]


@pytest.fixture(scope="module")
def ended_job(served: tuple[TestClient, str]) -> str:
    return served[1]


def _answered_well(response: httpx.Response) -> None:
    """Below 500; an error is JSON whose ``detail`` is one line with no traceback."""
    assert response.status_code < 500, (response.status_code, response.text[:300])
    if response.status_code >= 400:
        detail = response.json()["detail"]
        assert isinstance(detail, str) and detail and "\n" not in detail and "Traceback" not in detail, detail


@st.composite
def bodies(draw: st.DrawFn, original: dict[str, Any]) -> dict[str, Any]:
    """``original`` mutated, sometimes with one field set to an odd string or value."""
    body = draw(mutated_tree(original)) if draw(st.booleans()) else dict(original)
    if draw(st.integers(0, 2)):
        body[draw(st.sampled_from(sorted(original)))] = draw(st.one_of(odd_text, odd_text, wild_values))
    return body


def _json(body: Any) -> bytes:
    return json.dumps(body).encode()  # ASCII escapes: lone surrogates travel as "\ud800"


@REQUESTS
@given(body=bodies(JOB))
def test_fuzzed_job_requests_get_an_answer_or_a_one_line_error(client: TestClient, body: dict[str, Any]) -> None:
    _answered_well(client.post("/api/jobs", content=_json(body), headers={"content-type": "application/json"}))


@REQUESTS
@given(body=bodies(UPLOAD))
def test_fuzzed_uploads_get_an_answer_or_a_one_line_error(client: TestClient, body: dict[str, Any]) -> None:
    _answered_well(client.post("/api/scenarios", content=_json(body), headers={"content-type": "application/json"}))


@REQUESTS
@given(name=odd_text)
def test_uploads_under_odd_names_get_an_answer_or_a_one_line_error(client: TestClient, name: str) -> None:
    body = {**UPLOAD, "filename": name if name.endswith((".yaml", ".json")) else f"{name}.yaml"}
    _answered_well(client.post("/api/scenarios", content=_json(body), headers={"content-type": "application/json"}))


@REQUESTS
@given(content=st.one_of(st.binary(max_size=64), st.sampled_from([b"[" * 50_000, b"1" + b"0" * 5000, b"\xff",
                                                                   b'{"instruction": "\\ud800"}', b"null", b"[]"])),
       path=st.sampled_from(["/api/jobs", "/api/scenarios"]))
def test_raw_bodies_get_a_one_line_error(client: TestClient, content: bytes, path: str) -> None:
    _answered_well(client.post(path, content=content, headers={"content-type": "application/json"}))


ROUTES = ("/api/scenarios/{}", "/api/jobs/{}", "/api/jobs/{}/events", "/api/jobs/{}/cancel", "/api/jobs/{}/plan.json",
          "/api/jobs/{}/transcript.json")
last_event_ids = st.one_of(st.none(), st.sampled_from(["²", "³", "9" * 5000, "-1", "1e3", " 1"]),
                           st.text(st.characters(min_codepoint=32, max_codepoint=255), max_size=8))


@REQUESTS
@given(segment=st.one_of(odd_text, st.none()), last_event=last_event_ids, route=st.sampled_from(ROUTES))
def test_odd_paths_and_headers_get_a_one_line_error(client: TestClient, ended_job: str, segment: str | None,
                                                    last_event: str | None, route: str) -> None:
    """``segment`` None: the real job (or houseworld), so odd headers reach the code that reads them."""
    if segment is None:
        segment = "houseworld" if route.startswith("/api/scenarios") else ended_job
    path = route.format(urllib.parse.quote(segment.encode("utf-8", "surrogatepass"), safe=""))
    headers = {} if last_event is None else {"last-event-id": last_event.encode("latin-1")}
    method = "POST" if route.endswith("cancel") else "GET"
    _answered_well(client.request(method, path, headers=headers))


def test_an_odd_last_event_id_streams_from_the_start(client: TestClient, ended_job: str) -> None:
    """A ``Last-Event-ID`` of 5,000 digits failed ``int()`` (a 500, before)."""
    with client.stream("GET", f"/api/jobs/{ended_job}/events", headers={"last-event-id": "9" * 5000}) as events:
        assert events.status_code == 200
        assert "event: status" in "".join(events.iter_text())


@pytest.mark.parametrize(("header", "index"),
                         [("7", 7), (None, -1), ("²", -1), ("١", -1), ("9" * 19, -1), ("-1", -1)])
def test_only_a_plain_last_event_id_is_read(header: str | None, index: int) -> None:
    """``"²".isdigit()`` holds but ``int("²")`` fails; a server decodes header bytes as latin-1, so 0xB2 is "²"."""
    assert _event_index(header) == index


@pytest.mark.parametrize(
    "body, status, expected",
    [
        ({**JOB, "instruction": "Visit the kitchen \ud800"}, 422, "instruction: Input should be a valid string"),
        ({**UPLOAD, "filename": "a\x00.yaml"}, 422, "filename: Value error, holds a control character"),
        ({**UPLOAD, "filename": "é" * 200 + ".yaml"}, 422, "filename: Value error, is too long (405 bytes"),
        ({**UPLOAD, "text": "[" * 10_000}, 400, "house.yaml: nested too deeply to be a scenario file"),
        ({**UPLOAD, "text": "name: x\nhorizon: 1" + "0" * 5000}, 400, "house.yaml: not valid YAML (Exceeds the limit"),
    ],
)
def test_known_web_input_crashes_are_one_line_errors(client: TestClient, body: dict[str, Any], status: int,
                                                     expected: str) -> None:
    path = "/api/jobs" if "instruction" in body else "/api/scenarios"
    response = client.post(path, content=_json(body), headers={"content-type": "application/json"})
    assert response.status_code == status, response.text[:300]
    assert expected in response.json()["detail"]
    _answered_well(response)
