"""The page in a real browser: headless Chromium (Debian's chromium and chromium-driver) driven by selenium.

It loads the page from a real server on 127.0.0.1, submits the README's instruction on houseworld
with the offline translator, waits for the plan, checks the drawn path and the state sequence in
the DOM, moves the time slider, plays the animation and saves a screenshot that must not be blank.
A model answer and an instruction that carry HTML and script must stay text.
"""

from __future__ import annotations

import json
import shutil
import socket
import threading
import time
import urllib.request
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np
import pytest

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")
pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(CHROMIUM is None or CHROMEDRIVER is None,
                       reason="needs Debian's chromium and chromium-driver (apt-get install chromium chromium-driver)"),
]
selenium = pytest.importorskip("selenium", reason="needs selenium (pip install -e '.[test]')")
uvicorn = pytest.importorskip("uvicorn", reason="needs the web extra (pip install 'autotamp[web]')")

from llm.fake_openai import isolate_llm_environment  # noqa: E402
from PIL import Image  # noqa: E402
from selenium import webdriver  # noqa: E402
from selenium.webdriver.chrome.service import Service  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402
from serve_helpers import README_INSTRUCTION  # noqa: E402

from autotamp.serve import ServeSettings, create_app  # noqa: E402

MARGIN = 14  # the page's map margin (app.js)
GOOD = "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)"
MARKUP = '<img src=x onerror="window.__pwned=1"><script>window.__pwned=2</script>'


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@contextmanager
def live_server(**settings: Any) -> Iterator[str]:
    """The app on uvicorn on 127.0.0.1 in a thread; yields its base URL."""
    port = _free_port()
    app = create_app(ServeSettings(port=port, **settings))
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 20
    while not server.started and time.monotonic() < deadline:
        time.sleep(0.02)
    assert server.started, "the server did not start"
    while not _get(f"http://127.0.0.1:{port}/api/health")["ready"] and time.monotonic() < deadline:
        time.sleep(0.05)
    try:
        yield f"http://127.0.0.1:{port}"
    finally:
        server.should_exit = True
        thread.join(timeout=15)


def _get(url: str) -> Any:
    with urllib.request.urlopen(url, timeout=10) as response:
        return json.load(response)


@pytest.fixture(scope="module")
def base_url(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    folder = tmp_path_factory.mktemp("browser")
    with pytest.MonkeyPatch.context() as monkeypatch:
        isolate_llm_environment(monkeypatch, folder)
        answers = folder / "answers.json"
        answers.write_text(json.dumps([
            f"```\n{MARKUP} enter(kitchen)\n```",
            GOOD,
            json.dumps({"matches": True, "reason": f"fine {MARKUP}", "stl": GOOD}),
        ]))
        with live_server(model=f"scripted:{answers}") as url:
            yield url


@pytest.fixture(scope="module")
def driver() -> Iterator[webdriver.Chrome]:
    with chromium() as browser:
        yield browser


@contextmanager
def chromium() -> Iterator[webdriver.Chrome]:
    """Headless Chromium at a fixed window size and scale, quit afterwards (benchmarks/serve_page.py uses it too)."""
    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1400,1000", "--force-device-scale-factor=1", "--no-proxy-server"):
        options.add_argument(argument)
    browser = webdriver.Chrome(options=options, service=Service(executable_path=str(CHROMEDRIVER)))
    try:
        yield browser
    finally:
        browser.quit()


def _wait(driver: webdriver.Chrome, css: str, timeout: float = 15.0) -> Any:
    return WebDriverWait(driver, timeout).until(lambda d: d.find_element(By.CSS_SELECTOR, css))


def load_page(driver: webdriver.Chrome, url: str) -> float:
    """Load the page; the seconds from navigation until it had drawn its first scenario (the page's own
    ``data-ready-ms``; benchmarks/serve_page.py reports it, no test asserts on it)."""
    driver.get(url)
    _wait(driver, "body[data-ready='1']")
    return float(driver.find_element(By.TAG_NAME, "body").get_attribute("data-ready-ms")) / 1000


def submit_task(driver: webdriver.Chrome, instruction: str, translator: str = "offline") -> None:
    box = driver.find_element(By.ID, "instruction")
    box.clear()
    box.send_keys(instruction)
    driver.find_element(By.CSS_SELECTOR, f"input[name=translator][value={translator}]").click()
    driver.find_element(By.ID, "submit").click()


def plan_drawn(driver: webdriver.Chrome) -> float:
    """Wait for the plan to be drawn; the seconds from submitting until it was (the page's ``data-plan-drawn-ms``)."""
    return float(_wait(driver, "#map[data-plan-drawn-ms]").get_attribute("data-plan-drawn-ms")) / 1000


def _points(polyline: Any) -> np.ndarray:
    text = polyline.get_attribute("points").split()
    return np.array([[float(v) for v in pair.split(",")] for pair in text])


def _position(waypoints: list[list[float]], t: float) -> np.ndarray:
    times = [w[0] for w in waypoints]
    return np.array([np.interp(t, times, [w[axis] for w in waypoints]) for axis in (1, 2)])


def test_the_readme_instruction_is_planned_drawn_and_animated(driver: webdriver.Chrome, base_url: str,
                                                             tmp_path: Path) -> None:
    assert load_page(driver, base_url) >= 0  # ready: the first scenario is drawn
    assert driver.find_element(By.ID, "scenario").get_attribute("value") == "houseworld"
    labels = [t.text for t in driver.find_elements(By.CSS_SELECTOR, "#labels text")]
    assert {"kitchen", "bedroom", "living_room"} <= set(labels) and "wall1" not in labels
    examples = [b.text for b in driver.find_elements(By.CSS_SELECTOR, "#examples button")]
    assert README_INSTRUCTION in examples

    submit_task(driver, README_INSTRUCTION)
    assert plan_drawn(driver) >= 0
    assert "success" in driver.find_element(By.ID, "outcome").text
    assert driver.find_element(By.ID, "stl").text.startswith("F[0,inf] (enter(kitchen)")
    assert "cyan kitchen" in driver.find_element(By.ID, "understood").text
    assert "verified yes" in driver.find_element(By.ID, "planner").text
    stages = [li.get_attribute("data-stage") for li in driver.find_elements(By.CSS_SELECTOR, "#progress li")]
    assert stages == ["translate", "syntax", "plan"]

    href = driver.find_element(By.ID, "download-plan").get_attribute("href")
    job = _get(href.removesuffix("/plan.json"))
    waypoints = job["result"]["plan"]["agents"][0]["waypoints"]
    scene = _get(f"{base_url}/api/scenarios/houseworld")["scene"]
    x0, _, _, y1 = scene["bounds"]
    path = driver.find_element(By.CSS_SELECTOR, "polyline.plan-path[data-agent='robot']")
    expected = np.array([[MARGIN + (x - x0) * scene["scale"], MARGIN + (y1 - y) * scene["scale"]] for _, x, y in waypoints])
    assert np.allclose(_points(path), expected, atol=0.01)

    rows = driver.find_elements(By.CSS_SELECTOR, "#states ol[data-agent='robot'] li")
    states = job["result"]["states"]["robot"]
    assert len(rows) == len(states)
    shown = [[chip.text for chip in row.find_elements(By.CSS_SELECTOR, ".region:not(.none)")] for row in rows]
    assert shown == [state["regions"] for state in states]
    visited = [name for names in shown for name in names]
    assert visited.index("kitchen") < visited.index("bedroom") and "living_room" not in visited

    robot = driver.find_element(By.CSS_SELECTOR, "#robots g.robot[data-agent='robot']")
    slider = driver.find_element(By.ID, "time")
    slider.send_keys(Keys.END)
    end = float(slider.get_attribute("max"))
    assert end == pytest.approx(waypoints[-1][0], abs=1e-3)
    assert [float(robot.get_attribute("data-x")), float(robot.get_attribute("data-y"))] == pytest.approx(waypoints[-1][1:], abs=1e-3)
    assert rows[-1].get_attribute("class") == "current"
    slider.send_keys(Keys.HOME)
    assert [float(robot.get_attribute("data-x")), float(robot.get_attribute("data-y"))] == pytest.approx(waypoints[0][1:], abs=1e-3)
    assert rows[0].get_attribute("class") == "current"
    middle = (waypoints[1][0] + waypoints[2][0]) / 2
    driver.execute_script("const s = arguments[0]; s.value = arguments[1]; s.dispatchEvent(new Event('input'));",
                          slider, middle)
    at = np.array([float(robot.get_attribute("data-x")), float(robot.get_attribute("data-y"))])
    assert np.allclose(at, _position(waypoints, float(slider.get_attribute("value"))), atol=1e-3)
    trail = driver.find_element(By.CSS_SELECTOR, "polyline.trail[data-agent='robot']")
    assert len(_points(trail)) == 3  # the start, the first waypoint passed, and where the robot is

    screenshot = tmp_path / "serve.png"
    driver.save_screenshot(str(screenshot))
    with Image.open(screenshot) as image:
        pixels = np.asarray(image.convert("RGB"), dtype=float)
    assert pixels.std() > 20 and len(np.unique(pixels.reshape(-1, 3), axis=0)) > 100
    orange = np.all(np.abs(pixels - [255, 127, 0]) < 40, axis=-1).sum()
    assert orange > 200, "the robot's path and box are drawn in its colour"

    play = driver.find_element(By.ID, "play")
    play.click()
    time.sleep(0.4)
    assert play.text == "Pause" and float(slider.get_attribute("value")) > middle
    play.click()
    assert play.text == "Play"


def test_markup_from_the_user_and_the_model_stays_text(driver: webdriver.Chrome, base_url: str) -> None:
    load_page(driver, base_url)
    submit_task(driver, f"{MARKUP} Visit the kitchen, then the bedroom.", translator="llm")
    _wait(driver, "body[data-job-status='done']")
    assert driver.execute_script("return window.__pwned") is None
    assert driver.find_elements(By.CSS_SELECTOR, "#controls img, #controls script, #stage img") == []
    progress = driver.find_element(By.ID, "progress").text
    assert '<img src=x onerror="window.__pwned=1">' in progress and "<script>" in progress
    assert "success" in driver.find_element(By.ID, "outcome").text


def test_a_failed_job_says_why_and_the_page_goes_on(driver: webdriver.Chrome, base_url: str) -> None:
    load_page(driver, base_url)
    submit_task(driver, "Sing me a song about the weather.")
    _wait(driver, "body[data-job-status='done']")
    assert "translation_error" in driver.find_element(By.ID, "outcome").text
    assert driver.find_element(By.ID, "planner").text == "not planned"
    submit_task(driver, README_INSTRUCTION)
    plan_drawn(driver)
    assert "success" in driver.find_element(By.ID, "outcome").text
