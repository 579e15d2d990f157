"""Model specs, the config file and where keys come from."""

from __future__ import annotations

import logging

import pytest

from autotamp.llm import ChatRequest, LLMError, ModelSpec, conversation, load_config, make_backend
from autotamp.llm.spec import is_official


@pytest.mark.parametrize(
    ("text", "spec"),
    [
        ("openai:gpt-4o", ModelSpec("openai", "gpt-4o")),
        ("openai:qwen2.5@http://127.0.0.1:8000/v1", ModelSpec("openai", "qwen2.5", "http://127.0.0.1:8000/v1")),
        (
            "openai:qwen2.5:7b@http://localhost:11434/v1/",
            ModelSpec("openai", "qwen2.5:7b", "http://localhost:11434/v1"),
        ),
        ("anthropic:claude-sonnet-4-5", ModelSpec("anthropic", "claude-sonnet-4-5")),
        ("scripted:tests/answers@v2.json", ModelSpec("scripted", "tests/answers@v2.json")),
        (" replay:run/transcript.json ", ModelSpec("replay", "run/transcript.json")),
    ],
)
def test_model_specs_parse_and_print_back(text, spec):
    assert ModelSpec.parse(text) == spec
    assert ModelSpec.parse(str(spec)) == spec


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("gpt-4o", "start with a back end"),
        ("http://127.0.0.1:8000/v1", "start with a back end"),
        ("gemini:pro", "start with a back end"),
        ("openai:", "name the model"),
        ("openai:m@127.0.0.1:8000", "is not an http(s) URL"),
        ("openai:m@http://user:pw@host/v1", "put no credentials in the URL"),
        ("scripted:", "name the file"),
    ],
)
def test_bad_model_specs_say_what_to_write(text, message):
    with pytest.raises(LLMError, match=message.replace("(", r"\(").replace(")", r"\)")):
        ModelSpec.parse(text)


def test_official_urls_are_told_apart_from_local_servers():
    assert is_official("openai", None) and is_official("openai", "https://api.openai.com/v1/")
    assert not is_official("openai", "http://127.0.0.1:8000/v1")


def test_without_a_config_file_the_defaults_apply(tmp_path):
    config = load_config(tmp_path / "absent.toml", env={})
    assert config.model is None and config.timeout_s is None
    assert config.provider("openai").api_key is None
    assert config.cache_dir.parts[-3:] == (".cache", "autotamp", "llm")


def write_config(tmp_path, text, mode=0o600):
    path = tmp_path / "config.toml"
    path.write_text(text)
    path.chmod(mode)
    return path


CONFIG = """
[llm]
model = "openai:gpt-4o-mini"
cache_dir = "/tmp/somewhere"
timeout_s = 30

[openai]
api_key = "sk-from-file-0000"
base_url = "http://127.0.0.1:9999/v1"
"""


def test_the_config_file_supplies_model_key_base_url_cache_and_timeout(tmp_path):
    config = load_config(write_config(tmp_path, CONFIG), env={})
    assert config.model == "openai:gpt-4o-mini" and config.timeout_s == 30.0
    assert str(config.cache_dir) == "/tmp/somewhere"
    openai = config.provider("openai")
    assert openai.api_key is not None and openai.api_key.reveal() == "sk-from-file-0000"
    assert openai.base_url == "http://127.0.0.1:9999/v1"
    assert "sk-from-file" not in repr(config)


def test_the_environment_wins_over_the_file(tmp_path):
    env = {
        "OPENAI_API_KEY": "sk-from-env-1111",
        "OPENAI_BASE_URL": "http://10.0.0.1/v1",
        "AUTOTAMP_MODEL": "anthropic:claude-x",
        "AUTOTAMP_CACHE_DIR": "/tmp/env-cache",
    }
    config = load_config(write_config(tmp_path, CONFIG), env=env)
    assert config.provider("openai").api_key.reveal() == "sk-from-env-1111"
    assert config.provider("openai").base_url == "http://10.0.0.1/v1"
    assert config.model == "anthropic:claude-x" and str(config.cache_dir) == "/tmp/env-cache"


def test_local_threads_come_from_the_environment_then_the_file(tmp_path):
    path = write_config(tmp_path, "[llm]\nlocal_threads = 1\n")
    assert load_config(tmp_path / "absent.toml", env={}).local_threads is None
    assert load_config(path, env={}).local_threads == 1
    assert load_config(path, env={"AUTOTAMP_LOCAL_THREADS": "3"}).local_threads == 3
    with pytest.raises(LLMError, match="AUTOTAMP_LOCAL_THREADS must be a whole number from 1 to 1024, not 'two'"):
        load_config(path, env={"AUTOTAMP_LOCAL_THREADS": "two"})


def test_autotamp_config_points_at_the_file(tmp_path, monkeypatch):
    monkeypatch.setenv("AUTOTAMP_CONFIG", str(write_config(tmp_path, '[llm]\nmodel = "openai:gpt-4o"\n')))
    assert load_config().model == "openai:gpt-4o"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[llm\n", "not valid TOML"),
        ("[openai]\napikey = 'x'\n", "unknown setting 'apikey' in \\[openai\\]; known: api_key, base_url"),
        ("[llm]\ntimeout_s = 'soon'\n", "\\[llm\\] timeout_s must be a number"),
        ("[llm]\ntimeout_s = -1\n", "timeout_s must be positive"),
        ("[llm]\nlocal_threads = 1.5\n", "\\[llm\\] local_threads must be a whole number"),
        ("[llm]\nlocal_threads = 0\n", "local_threads must be 1 to 1024, not 0"),
        ("llm = 3\n", "\\[llm\\] must be a table"),
    ],
)
def test_a_bad_config_file_gives_one_clear_line(tmp_path, text, message):
    with pytest.raises(LLMError, match=message):
        load_config(write_config(tmp_path, text), env={})


def test_a_key_file_others_can_read_draws_a_warning(tmp_path, caplog):
    with caplog.at_level(logging.WARNING):
        load_config(write_config(tmp_path, CONFIG, mode=0o644), env={})
    assert "others can read it; run: chmod 600" in caplog.text
    assert "sk-from-file" not in caplog.text


def test_the_official_api_without_a_key_fails_before_any_request():
    with pytest.raises(LLMError) as caught:
        make_backend("openai:gpt-4o")
    assert str(caught.value).startswith(
        "openai:gpt-4o at https://api.openai.com/v1: no API key; set OPENAI_API_KEY or put api_key under [openai] in "
    )


def test_the_config_base_url_is_used_when_the_spec_has_none(tmp_path, fake_server, monkeypatch):
    config_file = write_config(tmp_path, f'[openai]\nbase_url = "{fake_server.base_url}"\n')
    monkeypatch.setenv("AUTOTAMP_CONFIG", str(config_file))
    backend = make_backend("openai:local-model", cache=False)
    assert backend.base_url == fake_server.base_url
    assert backend.complete(ChatRequest(backend.model, conversation(("user", "hi")))).text == "echo: hi"


def test_a_bad_base_url_in_the_environment_is_named(monkeypatch):
    monkeypatch.setenv("OPENAI_BASE_URL", "localhost:8000")
    with pytest.raises(LLMError, match="OPENAI_BASE_URL or \\[openai\\] base_url"):
        make_backend("openai:m")
