"""Resource cases: inputs far beyond any task, each run in a fresh process, timed and its peak memory read.

Shared by ``tests/test_resource_bounds.py`` and ``benchmarks/fuzz.py --resources``.  Every case
must end within its limit with a plan, a time-out or a refusal (a one-line error), under 2 GB::

    .venv/bin/python tests/resource_cases.py "200 agents, one task"     # one case, JSON on stdout
"""

from __future__ import annotations

import json
import resource
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

PLAN_TIME_S = 30.0
"""The planner's time limit in the planning cases (search)."""
DIAGNOSIS_TIME_S = 15.0
"""The planner's time limit for explaining an infeasible spec."""
SLACK_S = 15.0
"""Room to write, load and check a huge input around the planner's limits."""
MEMORY_MB = 2048
"""Peak memory every case stays under."""


@dataclass(frozen=True)
class Outcome:
    """How a case ended: ``plan``, ``infeasible`` (proved, and explained), ``timeout`` or ``refused``
    (a one-line error), and what it said."""

    kind: str
    detail: str


@dataclass(frozen=True)
class Measured:
    """A case's outcome with its wall time and peak memory (of its own process)."""

    name: str
    limit_s: float
    kind: str
    detail: str
    seconds: float
    peak_mb: float


def _grid_scenario(count: int, obstacles: bool, folder: Path) -> Path:
    """A 2D scenario file with ``count`` small box regions on a grid: rooms, or obstacles but the first."""
    side = int(count**0.5 + 0.999)
    regions = [
        {"name": f"r{i}", "kind": "obstacle" if obstacles and i else "room",
         "box": [10 * (i % side) + 2, 10 * (i % side) + 8, 10 * (i // side) + 2, 10 * (i // side) + 8]}
        for i in range(count)
    ]
    data = {
        "name": "huge", "workspace": [0, 10 * side, 0, 10 * side], "horizon": 100,
        "agents": [{"name": "robot", "start": [1, 1], "extent": 0.2, "vmax": 2}], "regions": regions,
    }
    path = folder / "huge.json"
    path.write_text(json.dumps(data))
    return path


def _agents_scenario(count: int, folder: Path) -> Path:
    """A 2D scenario file with ``count`` agents in a row and one goal room."""
    data = {
        "name": "crowd", "workspace": [0, 2 * count + 2, 0, 40], "horizon": 100,
        "agents": [{"name": f"a{i}", "start": [2 * i + 1, 1], "extent": 0.2, "vmax": 1} for i in range(count)],
        "regions": [{"name": "goal", "box": [count - 4, count + 4, 30, 38]}],
    }
    path = folder / "crowd.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _plan(scenario: Any, spec: str) -> Outcome:
    from autotamp.planner import SolveOptions, plan

    result = plan(scenario, spec, SolveOptions(time_limit=PLAN_TIME_S, diagnosis_time_limit=DIAGNOSIS_TIME_S))
    if result.ok:
        return Outcome("plan", result.message)
    kind = {"timeout": "timeout", "infeasible": "infeasible"}.get(result.status, "refused")
    return Outcome(kind, f"{result.status}: {result.message}")


def _regions(obstacles: bool) -> Callable[[Path], Outcome]:
    def run(folder: Path) -> Outcome:
        from autotamp.world.files import load_scenario

        scenario = load_scenario(_grid_scenario(10_000, obstacles, folder))
        return _plan(scenario, "F[0,100] enter(r101)" if not obstacles else "F[0,100] enter(r0)")

    return run


def _agents(every: bool) -> Callable[[Path], Outcome]:
    def run(folder: Path) -> Outcome:
        from autotamp.world.files import load_scenario

        scenario = load_scenario(_agents_scenario(200, folder))
        return _plan(scenario, "all(F[0,100] enter(goal))" if every else "F[0,100] enter(goal, a100)")

    return run


def _atoms(folder: Path) -> Outcome:
    from autotamp.world.files import load_scenario

    rooms = ("kitchen", "bedroom", "bathroom", "living_room")
    spec = " & ".join(f"F[0,{10 + i % 90}] enter({rooms[i % 4]})" for i in range(10_000))
    return _plan(load_scenario("houseworld"), spec)


def _depth(folder: Path) -> Outcome:
    from autotamp.world.files import load_scenario

    return _plan(load_scenario("houseworld"), "F[0,1] (" * 500 + "enter(kitchen)" + ")" * 500)


def _horizon(folder: Path) -> Outcome:
    from autotamp.world.files import dump_scenario, load_scenario, read_scenario

    data = dump_scenario(load_scenario("houseworld"))
    data.update(name="houseworld-long", horizon=1e9)
    return _plan(read_scenario(data), "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] !enter(living_room)")


def _instruction(folder: Path) -> Outcome:
    from typer.testing import CliRunner

    from autotamp.cli.main import app
    from autotamp.translate.offline import TranslationError, translate
    from autotamp.world.files import load_scenario

    text = "Go to the kitchen, then the bedroom, and never enter the living room. " * 14_500  # just over 1 MB
    try:
        translate(text, load_scenario("houseworld"))
    except TranslationError as error:
        said = str(error)
    else:
        raise AssertionError("a 1 MB instruction was translated")
    result = CliRunner().invoke(app, ["plan", text, "--scenario", "houseworld", "--out", str(folder / "out")])
    assert result.exit_code == 2 and "characters" in result.output, result.output[-300:]
    return Outcome("refused", f"{len(text):,} characters: {said}")


PLANNING_S = PLAN_TIME_S + DIAGNOSIS_TIME_S + SLACK_S
CASES: dict[str, tuple[float, Callable[[Path], Outcome]]] = {
    "10,000 rooms": (PLANNING_S, _regions(False)),
    "10,000 obstacles": (PLANNING_S, _regions(True)),
    "200 agents, one task": (PLANNING_S, _agents(False)),
    "200 agents, a task each": (PLANNING_S, _agents(True)),
    "spec of 10,000 atoms": (SLACK_S, _atoms),
    "spec nested 500 deep": (SLACK_S, _depth),
    "horizon of 1e9 s": (PLANNING_S, _horizon),
    "instruction of 1 MB": (SLACK_S, _instruction),
}
"""Each case's time limit (the planner's limit plus room to load and check a huge input) and its run."""


def _run_here(name: str) -> dict[str, Any]:
    """Run case ``name`` in this process: its outcome, wall time and this process's peak memory."""
    with tempfile.TemporaryDirectory() as folder:
        began = time.perf_counter()
        outcome = CASES[name][1](Path(folder))
        seconds = time.perf_counter() - began
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # kilobytes on Linux
    return {"kind": outcome.kind, "detail": outcome.detail, "seconds": seconds, "peak_mb": peak_mb}


def measure(name: str) -> Measured:
    """Run case ``name`` in a fresh process (so its peak memory is its own), killed at twice its limit."""
    limit = CASES[name][0]
    command = [sys.executable, __file__, name]
    done = subprocess.run(command, capture_output=True, text=True, timeout=2 * limit + 30, check=False)
    if done.returncode != 0:
        raise AssertionError(f"{name}: the case failed: {done.stderr[-2000:]}")
    data = json.loads(done.stdout.strip().splitlines()[-1])
    return Measured(name, limit, data["kind"], data["detail"], data["seconds"], data["peak_mb"])


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    print(json.dumps(_run_here(sys.argv[1])))
