"""The JSON shapes of the API (pydantic), as the OpenAPI page at ``/docs`` describes them."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

__all__ = [
    "JobIn", "UploadIn", "Health", "ServerConfig", "ScenarioSummary", "ScenarioDetail", "Example", "JobOut",
    "HARD_TEXT_LIMIT",
]

HARD_TEXT_LIMIT = 4 * 1024 * 1024
"""No text field is read past this many characters, whatever the server's own limits say."""
MAX_FILENAME_BYTES = 255
"""Longest file name a file system takes (in UTF-8 bytes): an uploaded file's name is kept to it."""


class _In(BaseModel):
    model_config = ConfigDict(extra="forbid")


class JobIn(_In):
    """A task to plan: the instruction in plain words, the scenario, and who writes the STL."""

    instruction: str = Field(max_length=HARD_TEXT_LIMIT, description="The task in plain words.")
    scenario: str = Field(max_length=200, description="A built-in scenario's name, or the id of an uploaded one.")
    translator: Literal["offline", "llm"] = Field(
        "offline", description="offline: the embedded translator (no model); llm: the model this server was started with."
    )


class UploadIn(_In):
    """A scenario file's name and its text (YAML or JSON), as the CLI would read it."""

    filename: str = Field(max_length=255, description="The file's name; its suffix (.yaml, .yml, .json) says the format.")
    text: str = Field(max_length=HARD_TEXT_LIMIT, description="The file's content.")

    @field_validator("filename")
    @classmethod
    def _a_file_name(cls, filename: str) -> str:
        """A name the server can give a file: no control characters, at most MAX_FILENAME_BYTES bytes."""
        if any(ord(character) < 32 or ord(character) == 127 for character in filename):
            raise ValueError("holds a control character; give the file's plain name")
        size = len(filename.encode("utf-8"))
        if size > MAX_FILENAME_BYTES:
            raise ValueError(f"is too long ({size} bytes in UTF-8, more than {MAX_FILENAME_BYTES}); give a shorter name")
        return filename


class Health(BaseModel):
    status: Literal["ok"]
    ready: bool = Field(description="Scenarios read and job processes ready: pages and jobs are fast from now on.")
    jobs: dict[str, int]


class ServerConfig(BaseModel):
    """What the page may offer: the translators, the model's name (never a key) and the limits."""

    model: str | None
    translators: list[str]
    limits: dict[str, float]
    version: str


class ScenarioSummary(BaseModel):
    name: str
    dim: int
    agents: int
    regions: int
    horizon: float
    description: str
    source: str
    uploaded: bool


class Example(BaseModel):
    instruction: str
    stl: str
    source: str


class ScenarioDetail(ScenarioSummary):
    reference_spec: str | None
    scene: dict[str, Any] = Field(description="Workspace bounds, regions (points, colours, labels) and robots.")
    examples: list[Example]


class JobOut(BaseModel):
    """A job: its status, the loop's steps so far and, once done, the result (STL, plan, state sequences)."""

    id: str
    status: Literal["queued", "running", "done", "failed", "cancelled"]
    instruction: str
    scenario: str
    translator: str
    created: float
    started: float | None
    finished: float | None
    seconds: float | None
    steps: list[dict[str, Any]]
    result: dict[str, Any] | None
    error: str | None
    position: int | None
