"""Imported once by the job forkserver: runs one small job so that every job process starts warm.

Each job's process is forked from the forkserver; what the forkserver has loaded and cached (the
offline translator's word lists, the planner's solver library, first-call set-ups) every job then
has for free.  Importing this module does that work; nothing else imports it.
"""

from __future__ import annotations

import gc

from autotamp.serve.worker import JobTask, run_task
from autotamp.world.files import load_scenario

__all__ = ["WARM_UP_INSTRUCTION", "warm_up"]

WARM_UP_INSTRUCTION = "Visit the kitchen, then the bedroom, and never enter the living room."


def warm_up() -> bool:
    """Run the README's task once, offline; False (and no error) if anything went wrong."""
    try:
        task = JobTask(WARM_UP_INSTRUCTION, load_scenario("houseworld"), "houseworld", "offline", planner_time=10.0)
        return bool(run_task(task)["succeeded"])
    except Exception:  # noqa: BLE001 - a failed warm-up only makes the first jobs slower
        return False


warm_up()
gc.freeze()  # what is loaded now stays out of the collector's way: a job's process does not copy it
