"""The scenarios a server offers: the built-ins, and the files users uploaded (validated as the CLI does)."""

from __future__ import annotations

import re
import secrets
import tempfile
import threading
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from autotamp.evaluate.dataset import SUITES, DatasetError, read_tasks
from autotamp.serve.scene import examples, scene_data, summary
from autotamp.world.files import SUFFIXES, ScenarioError, list_scenarios, load_scenario
from autotamp.world.model import Scenario

__all__ = ["Entry", "Catalogue", "UploadError", "MAX_EXAMPLES"]

MAX_EXAMPLES = 5
"""Example tasks shown per scenario (the reference task first)."""
UPLOAD_PREFIX = "upload-"
_BUILTIN_NAME = re.compile(r"[a-z0-9][a-z0-9_-]{0,63}")
"""What a built-in's name looks like (never a path: a job must not read a file on the server)."""


class UploadError(ValueError):
    """An uploaded scenario that cannot be used; ``str()`` is one line naming the file and the fix."""


@dataclass(frozen=True)
class Entry:
    """A scenario the server can plan in: its id (a built-in name or an upload id) and where it came from."""

    id: str
    source: str
    """How transcripts name it: the built-in's name, or the uploaded file's name."""
    scenario: Scenario
    uploaded: bool = False

    def summary(self) -> dict[str, Any]:
        return {**summary(self.id, self.scenario), "source": self.source, "uploaded": self.uploaded}

    def detail(self) -> dict[str, Any]:
        """The summary with the drawing data, the reference STL and the example tasks."""
        tasks = [] if self.uploaded else _dataset_tasks(self.id, self.scenario)
        return {
            **self.summary(),
            "reference_spec": self.scenario.reference_spec or None,
            "scene": scene_data(self.scenario),
            "examples": examples(self.scenario, tasks)[:MAX_EXAMPLES],
        }


def _dataset_tasks(name: str, scenario: Scenario) -> list[dict[str, str]]:
    """The dataset's tasks planned in built-in ``name`` (as the evaluation suites map them), in order."""
    try:
        tasks = read_tasks(scenario.environment, splits=None)
    except DatasetError:
        return []
    return [
        {"instruction": task.description, "stl": task.gold, "source": task.task_id}
        for task in tasks
        if task.description and (task.scenario == name or any(name in suite.instances_of(task) for suite in SUITES))
    ]


def _safe_name(filename: str) -> str:
    """The file's own name, without folders, for messages and transcripts."""
    name = Path(filename.replace("\\", "/")).name.strip()
    return name or "scenario.yaml"


def _extends_a_path(text: str) -> bool:
    """Whether the file extends a scenario by path (a server file), rather than a built-in by name."""
    try:
        data = yaml.safe_load(text)
    except (yaml.YAMLError, RecursionError, ValueError):
        return False  # load_scenario reports the syntax error
    parent = data.get("extends") if isinstance(data, dict) else None
    return isinstance(parent, str) and (parent.lower().endswith(SUFFIXES) or "/" in parent or "\\" in parent)


class Catalogue:
    """Built-in scenarios by name and uploaded ones by id; uploads are bounded, oldest forgotten first.

    Built-ins are read once and kept with their page data (the details are what the page asks most).
    """

    def __init__(self, keep_uploads: int = 50) -> None:
        self._keep = keep_uploads
        self._uploads: OrderedDict[str, Entry] = OrderedDict()
        self._builtins: dict[str, Entry] = {}
        self._details: dict[str, dict[str, Any]] = {}
        self._lock = threading.Lock()
        self._warmed = threading.Event()

    def _builtin(self, name: str) -> Entry:
        with self._lock:
            if name not in self._builtins:
                self._builtins[name] = Entry(name, name, load_scenario(name))
            return self._builtins[name]

    def builtins(self) -> list[Entry]:
        return [self._builtin(name) for name in list_scenarios()]

    def warm(self) -> None:
        """Read every built-in and its page data now (a server does it at start, off the request path)."""
        for entry in self.builtins():
            self.detail(entry.id)
        self._warmed.set()

    @property
    def warmed(self) -> bool:
        return self._warmed.is_set()

    def detail(self, key: str) -> dict[str, Any]:
        """:meth:`Entry.detail` of ``key``, computed once per entry."""
        entry = self.get(key)
        with self._lock:
            known = self._details.get(entry.id)
        if known is None:
            known = entry.detail()
            with self._lock:
                self._details[entry.id] = known
                for stale in [k for k in self._details if k.startswith(UPLOAD_PREFIX) and k not in self._uploads]:
                    del self._details[stale]
        return known

    def get(self, key: str) -> Entry:
        """The entry called ``key``; KeyError with a one-line message otherwise."""
        if key.startswith(UPLOAD_PREFIX):
            with self._lock:
                if key in self._uploads:
                    return self._uploads[key]
            raise KeyError(f"no uploaded scenario {key!r}; it may have been forgotten, upload the file again")
        if not _BUILTIN_NAME.fullmatch(key.casefold()):
            raise KeyError(f"{key[:60]!r}: not a built-in scenario name; pick one from /api/scenarios or upload the file")
        try:
            return self._builtin(key.casefold())
        except ScenarioError as error:
            raise KeyError(str(error)) from None

    def upload(self, filename: str, text: str) -> Entry:
        """Validate an uploaded file exactly as ``autotamp plan --scenario FILE`` would, and keep it."""
        name = _safe_name(filename)
        if not name.lower().endswith(SUFFIXES):
            raise UploadError(f"{name}: not a scenario file; give a .yaml, .yml or .json file")
        if _extends_a_path(text):
            raise UploadError(f"{name}: extends: an uploaded scenario may extend only a built-in scenario by name")
        with tempfile.TemporaryDirectory(prefix="autotamp-upload-") as folder:
            path = Path(folder) / name
            path.write_text(text, encoding="utf-8")
            try:
                scenario = load_scenario(path)
            except ScenarioError as error:
                raise UploadError(str(error).replace(str(path), name)) from None
        entry = Entry(UPLOAD_PREFIX + secrets.token_hex(6), name, scenario, uploaded=True)
        with self._lock:
            self._uploads[entry.id] = entry
            while len(self._uploads) > self._keep:
                self._uploads.popitem(last=False)
        return entry
