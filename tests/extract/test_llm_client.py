"""safeplan/llm.py: the shared client, its cache and its errors (here for the fake API)."""

from __future__ import annotations

import threading

import pytest

from safeplan.errors import LLMError
from safeplan.llm import (
    DEFAULT_MODEL,
    LLMClient,
    ResponseCache,
    Tool,
    cache_key,
    default_cache_path,
    load_prompt,
)

TOOL = Tool("answer", "Answer.", {"type": "object", "properties": {"n": {"type": "integer"}}})


@pytest.fixture
def client(fake_api, tmp_path):
    def make(**options):
        options.setdefault("cache", tmp_path / "c.sqlite")
        return LLMClient("claude-test", api_key="k", http_client=fake_api.client(),
                         max_retries=0, **options)
    return make


def reply(api, n=1):
    return api.message(api.tool_use({"n": n}, name="answer"))


def test_call_tool_returns_the_tool_input_and_records_it(client, fake_api, tmp_path):
    fake_api.reply(reply(fake_api, 7))
    c = client()
    assert c.call_tool("sys", "user", TOOL) == {"n": 7}
    assert c.call_tool("sys", "user", TOOL) == {"n": 7}
    assert len(fake_api.requests) == 1
    (entry,) = ResponseCache(tmp_path / "c.sqlite").entries()
    assert entry.key == c.key("sys", "user", TOOL)
    assert (entry.model, entry.tool, entry.schema) == ("claude-test", "answer", "1")


def test_the_request_carries_the_options(client, fake_api):
    fake_api.reply(reply(fake_api))
    client(max_tokens=123, timeout=7).call_tool("the system", "the user", TOOL)
    (body,), (headers,) = fake_api.requests, fake_api.headers
    assert body["max_tokens"] == 123 and body["system"] == "the system"
    assert body["tools"] == [TOOL.to_param()]
    assert body["tool_choice"]["name"] == "answer"
    assert headers["x-stainless-read-timeout"] == "7.0"


def test_the_key_comes_from_the_environment(fake_api, tmp_path, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", "env-key")
    fake_api.reply(reply(fake_api))
    LLMClient("m", http_client=fake_api.client(), cache=False).call_tool("s", "u", TOOL)
    assert fake_api.headers[0]["authorization"] == "Bearer env-key"


@pytest.mark.parametrize("change", ["model", "system", "user", "schema", "description"])
def test_the_key_changes_with_everything_that_shapes_the_answer(change):
    base = dict(model="m", system="s", user="u", tool=TOOL)
    other = dict(base)
    if change in ("model", "system", "user"):
        other[change] = "x"
    elif change == "schema":
        other["tool"] = Tool("answer", "Answer.", {"type": "object"})
    else:
        other["tool"] = Tool("answer", "Answer differently.", TOOL.input_schema)
    assert cache_key(**base) != cache_key(**other)
    assert cache_key(**base) == cache_key(**dict(base))


def test_offline_answers_from_the_cache_only(client, fake_api, tmp_path):
    fake_api.reply(reply(fake_api, 3))
    client().call_tool("s", "u", TOOL)
    offline = LLMClient("claude-test", cache=tmp_path / "c.sqlite", offline=True)
    assert offline.call_tool("s", "u", TOOL) == {"n": 3}
    with pytest.raises(LLMError, match="no recorded answer") as info:
        offline.call_tool("s", "other", TOOL)
    assert info.value.data["kind"] == "cache_miss"
    assert len(fake_api.requests) == 1


def test_no_cache_means_every_call_asks(client, fake_api, tmp_path):
    fake_api.reply(reply(fake_api), reply(fake_api))
    c = client(cache=False)
    c.call_tool("s", "u", TOOL)
    c.call_tool("s", "u", TOOL)
    assert len(fake_api.requests) == 2 and c.cache is None


@pytest.mark.parametrize(("blocks", "kind"), [
    ([], "no_tool_call"),
    ([{"type": "text", "text": "I would rather not."}], "no_tool_call"),
    ([{"type": "tool_use", "id": "a", "name": "answer", "input": {"n": 1}},
      {"type": "tool_use", "id": "b", "name": "answer", "input": {"n": 2}}], "bad_tool_input"),
    ([{"type": "tool_use", "id": "a", "name": "answer", "input": [1]}], "bad_tool_input"),
])
def test_answers_without_one_tool_object_are_errors(client, fake_api, blocks, kind):
    fake_api.reply(fake_api.message(*blocks))
    with pytest.raises(LLMError) as info:
        client().call_tool("s", "u", TOOL)
    assert info.value.data["kind"] == kind


def test_a_body_that_is_not_a_message_is_an_error(client, fake_api):
    fake_api.reply({"unexpected": True})
    with pytest.raises(LLMError, match="not a message"):
        client().call_tool("s", "u", TOOL)


def test_concurrent_calls_share_one_cache(client, fake_api, tmp_path):
    fake_api.reply(*[reply(fake_api, i) for i in range(8)])
    c = client()
    results: dict[int, dict] = {}

    def ask(i: int) -> None:
        results[i] = c.call_tool("s", f"user {i}", TOOL)

    threads = [threading.Thread(target=ask, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert sorted(r["n"] for r in results.values()) == list(range(8))
    assert len(ResponseCache(tmp_path / "c.sqlite")) == 8


def test_default_cache_path_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("SAFEPLAN_CACHE", str(tmp_path / "x.sqlite"))
    assert default_cache_path() == tmp_path / "x.sqlite"
    monkeypatch.delenv("SAFEPLAN_CACHE")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert default_cache_path() == tmp_path / "safeplan" / "responses.sqlite"


def test_an_unreadable_cache_is_an_llm_error(tmp_path):
    bad = tmp_path / "c.sqlite"
    bad.write_bytes(b"this is not a database" * 100)
    with pytest.raises(LLMError, match="response cache"):
        ResponseCache(bad).get("k")


def test_prompts_are_read_from_the_bundle():
    assert "report_atoms" in load_prompt("extract_anthropic")
    with pytest.raises(LLMError, match="cannot read the prompt"):
        load_prompt("no_such_prompt")


def test_a_model_name_is_required():
    with pytest.raises(LLMError, match="model name"):
        LLMClient("")


def test_the_model_defaults_to_the_environment(monkeypatch):
    monkeypatch.setenv("SAFEPLAN_MODEL", "claude-from-env")
    assert LLMClient(cache=False).model == "claude-from-env"
    monkeypatch.delenv("SAFEPLAN_MODEL")
    assert LLMClient(cache=False).model == DEFAULT_MODEL
