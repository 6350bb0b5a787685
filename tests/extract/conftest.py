"""A fake Anthropic API behind httpx2.MockTransport: the real SDK, no network.

``fake_api`` records every request the SDK sends (body and headers) and answers from a
queue of replies: a dict is a 200 JSON body, an ``httpx2.Response`` is sent as is, a
callable is called with the request (it may raise, e.g. a time-out). Its static methods
build the API's JSON (messages, tool calls, errors).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

import httpx2
import pytest

MODEL = "claude-test"


class FakeAPI:
    def __init__(self) -> None:
        self.requests: list[dict] = []
        self.headers: list[httpx2.Headers] = []
        self.replies: list[dict | httpx2.Response | Callable] = []

    def reply(self, *items: dict | httpx2.Response | Callable) -> FakeAPI:
        self.replies.extend(items)
        return self

    @staticmethod
    def message(*blocks: dict, stop_reason: str = "tool_use") -> dict:
        return {"id": "msg_test", "type": "message", "role": "assistant", "model": MODEL,
                "content": list(blocks), "stop_reason": stop_reason, "stop_sequence": None,
                "usage": {"input_tokens": 10, "output_tokens": 10}}

    @staticmethod
    def tool_use(value: Any, name: str = "report_atoms") -> dict:
        return {"type": "tool_use", "id": "toolu_test", "name": name, "input": value}

    @staticmethod
    def text(words: str) -> dict:
        return {"type": "text", "text": words}

    @staticmethod
    def atoms_reply(*atoms: dict) -> dict:
        return FakeAPI.message(FakeAPI.tool_use({"atoms": list(atoms)}))

    @staticmethod
    def atom(predicate: str, *args: str | int, evidence: str, field: str = "prompt") -> dict:
        return {"predicate": predicate, "args": list(args), "evidence": evidence, "field": field}

    @staticmethod
    def api_error(status: int, kind: str, words: str) -> httpx2.Response:
        # retry-after-ms keeps the SDK's back-off at a millisecond in tests
        return httpx2.Response(status, headers={"retry-after-ms": "1"},
                               json={"type": "error", "error": {"type": kind, "message": words}})

    def handler(self, request: httpx2.Request) -> httpx2.Response:
        self.requests.append(json.loads(request.content))
        self.headers.append(request.headers)
        if not self.replies:
            pytest.fail("the fake API was called with no reply queued")
        item = self.replies.pop(0)
        if callable(item):
            return item(request)
        if isinstance(item, httpx2.Response):
            return item
        return httpx2.Response(200, json=item)

    def client(self) -> httpx2.Client:
        return httpx2.Client(transport=httpx2.MockTransport(self.handler))


@pytest.fixture
def fake_api() -> FakeAPI:
    return FakeAPI()


@pytest.fixture
def make_extractor(fake_api, tmp_path):
    """An AnthropicExtractor on the fake API with a fresh cache in tmp_path."""
    from safeplan.extract.anthropic import AnthropicExtractor

    def make(**options: Any) -> AnthropicExtractor:
        options.setdefault("cache", tmp_path / "responses.sqlite")
        options.setdefault("max_retries", 0)
        return AnthropicExtractor(MODEL, api_key="test-key", http_client=fake_api.client(),
                                  **options)

    return make
