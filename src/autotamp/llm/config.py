"""Settings of the LLM layer: the environment first, then the config file, then defaults.

The config file is TOML, at ``$AUTOTAMP_CONFIG`` or ``~/.config/autotamp/config.toml``::

    [llm]
    model = "openai:gpt-4o"        # used when no --model is given ($AUTOTAMP_MODEL wins)
    cache_dir = "~/.cache/autotamp/llm"
    timeout_s = 120
    local_threads = 1              # threads of an in-process local: model ($AUTOTAMP_LOCAL_THREADS wins)

    [openai]
    api_key = "sk-..."             # $OPENAI_API_KEY wins
    base_url = "http://127.0.0.1:8000/v1"

    [anthropic]
    api_key = "sk-ant-..."         # $ANTHROPIC_API_KEY wins
"""

from __future__ import annotations

import logging
import os
import stat
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from autotamp.shape import ShapeError, known_keys, number, optional, shown

from .cache import CACHE_DIR_ENV, default_cache_dir
from .errors import LLMError, Secret, one_line
from .spec import SERVER_KINDS

logger = logging.getLogger(__name__)

CONFIG_ENV = "AUTOTAMP_CONFIG"
MODEL_ENV = "AUTOTAMP_MODEL"
LOCAL_THREADS_ENV = "AUTOTAMP_LOCAL_THREADS"
MAX_LOCAL_THREADS = 1024
"""Most threads ``local_threads`` may ask for."""
KEY_ENVS = {"openai": "OPENAI_API_KEY", "anthropic": "ANTHROPIC_API_KEY"}
BASE_URL_ENVS = {"openai": "OPENAI_BASE_URL", "anthropic": "ANTHROPIC_BASE_URL"}
_SETTINGS: Mapping[str, Mapping[str, type | tuple[type, ...]]] = {
    "llm": {"model": str, "cache_dir": str, "timeout_s": (int, float), "local_threads": int},
    **{kind: {"api_key": str, "base_url": str} for kind in SERVER_KINDS},
}


def config_path(env: Mapping[str, str] = os.environ) -> Path:
    """``$AUTOTAMP_CONFIG``, else ``$XDG_CONFIG_HOME/autotamp/config.toml``, else ``~/.config/...``."""
    if env.get(CONFIG_ENV):
        return Path(env[CONFIG_ENV]).expanduser()
    base = Path(env["XDG_CONFIG_HOME"]).expanduser() if env.get("XDG_CONFIG_HOME") else Path.home() / ".config"
    return base / "autotamp" / "config.toml"


@dataclass(frozen=True)
class ProviderSettings:
    """Where and how to reach one provider. The key is a ``Secret``: it never prints."""

    api_key: Secret | None = None
    base_url: str | None = None


@dataclass(frozen=True)
class LLMConfig:
    """Resolved settings; ``path`` is the config file (which may not exist)."""

    path: Path
    model: str | None = None
    cache_dir: Path = field(default_factory=default_cache_dir)
    timeout_s: float | None = None
    providers: Mapping[str, ProviderSettings] = field(default_factory=dict)
    local_threads: int | None = None
    """Threads of an in-process ``local:`` model; None: one per core."""

    def provider(self, kind: str) -> ProviderSettings:
        return self.providers.get(kind, ProviderSettings())


def _read_file(path: Path) -> dict[str, Any]:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return {}
    except OSError as exc:
        raise LLMError(f"cannot read the config file {path}: {exc.strerror}; fix it or set {CONFIG_ENV}") from None
    except UnicodeDecodeError:
        raise LLMError(f"{path}: not UTF-8 text; write the config file as UTF-8 TOML or set {CONFIG_ENV}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise LLMError(
            f"{path}: not valid TOML ({one_line(str(exc), 100)}); fix the file or set {CONFIG_ENV}"
        ) from None
    except RecursionError:
        raise LLMError(f"{path}: not valid TOML (nested too deeply); fix the file or set {CONFIG_ENV}") from None
    _check_settings(path, data)
    if any("api_key" in data.get(kind, {}) for kind in SERVER_KINDS) and path.stat().st_mode & (
        stat.S_IRWXG | stat.S_IRWXO
    ):
        logger.warning("%s holds an API key and others can read it; run: chmod 600 %s", path, path)
    return data


MAX_TIMEOUT_S = 86_400.0
"""Longest request timeout the config file may set (a day)."""


def _check_settings(path: Path, data: Mapping[str, Any]) -> None:
    """Every section a table of known settings of the right type; a one-line LLMError otherwise."""
    fix = f"fix {path} or set {CONFIG_ENV}"
    try:
        known_keys(data, list(_SETTINGS), "top level")
    except ShapeError as problem:
        raise LLMError(f"{path}: {problem}; {fix}") from None
    for section, settings in _SETTINGS.items():
        table = data.get(section, {})
        if not isinstance(table, dict):
            raise LLMError(f"{path}: [{section}] must be a table of settings; {fix}")
        for name, value in table.items():
            if name not in settings:
                raise LLMError(f"{path}: unknown setting {name!r} in [{section}]; known: {', '.join(settings)}")
            if not isinstance(value, settings[name]) or isinstance(value, bool):
                kind = {"timeout_s": "a number", "local_threads": "a whole number"}.get(name, "a string")
                raise LLMError(f"{path}: [{section}] {name} must be {kind}, not {shown(value)}; {fix}")
            if isinstance(value, str) and "\x00" in value:
                raise LLMError(f"{path}: [{section}] {name} holds a NUL character; {fix}")
    cache_dir = data.get("llm", {}).get("cache_dir")
    if cache_dir is not None:
        try:
            Path(cache_dir).expanduser()
        except RuntimeError:
            raise LLMError(f"{path}: [llm] cache_dir {shown(cache_dir)}: no such home directory; {fix}") from None
    timeout = data.get("llm", {}).get("timeout_s")
    if timeout is not None and timeout <= 0:
        raise LLMError(f"{path}: [llm] timeout_s must be positive, not {timeout}; {fix}")
    try:
        optional(number)(timeout, "[llm] timeout_s", above=0.0, high=MAX_TIMEOUT_S)
    except ShapeError as problem:
        raise LLMError(f"{path}: {problem} (seconds); {fix}") from None
    threads = data.get("llm", {}).get("local_threads")
    if threads is not None and not 1 <= threads <= MAX_LOCAL_THREADS:
        raise LLMError(f"{path}: [llm] local_threads must be 1 to {MAX_LOCAL_THREADS}, not {threads}; {fix}")


def _local_threads(env: Mapping[str, str], from_file: int | None) -> int | None:
    """``$AUTOTAMP_LOCAL_THREADS`` (a whole number from 1), else the file's ``local_threads``."""
    text = env.get(LOCAL_THREADS_ENV)
    if not text:
        return from_file
    if not text.strip().isdigit() or not 1 <= int(text) <= MAX_LOCAL_THREADS:
        raise LLMError(f"${LOCAL_THREADS_ENV} must be a whole number from 1 to {MAX_LOCAL_THREADS}, "
                       f"not {shown(text)}; fix it or unset it")
    return int(text)


def load_config(path: str | Path | None = None, env: Mapping[str, str] | None = None) -> LLMConfig:
    """Settings from the environment and the config file (a missing file is fine)."""
    env = os.environ if env is None else env
    path = Path(path).expanduser() if path is not None else config_path(env)
    data = _read_file(path)
    llm = data.get("llm", {})
    providers = {}
    for kind in SERVER_KINDS:
        table = data.get(kind, {})
        key = env.get(KEY_ENVS[kind]) or table.get("api_key")
        providers[kind] = ProviderSettings(
            api_key=Secret(key) if key else None,
            base_url=env.get(BASE_URL_ENVS[kind]) or table.get("base_url"),
        )
    from_file = llm.get("cache_dir") and not env.get(CACHE_DIR_ENV)
    cache_dir = Path(llm["cache_dir"]).expanduser() if from_file else default_cache_dir(env)
    timeout = llm.get("timeout_s")
    return LLMConfig(
        path=path,
        model=env.get(MODEL_ENV) or llm.get("model"),
        cache_dir=cache_dir,
        timeout_s=None if timeout is None else float(timeout),
        providers=providers,
        local_threads=_local_threads(env, llm.get("local_threads")),
    )
