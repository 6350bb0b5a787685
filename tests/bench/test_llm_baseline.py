"""The "llm" baseline through the real SDK and a mock transport."""

from __future__ import annotations

import json

import httpx2
import pytest

from safeplan.bench.llm_baseline import ANSWER_TOOL, NAME, classify
from safeplan.errors import LLMError
from safeplan.llm import LLMClient, load_prompt


def answering(*bodies, sent=None):
    """A client whose fake API answers with ``bodies`` in turn, recording requests."""
    queue = list(bodies)

    def handler(request):
        if sent is not None:
            sent.append(json.loads(request.content))
        status, body = queue.pop(0)
        return httpx2.Response(status, json=body)

    return httpx2.Client(transport=httpx2.MockTransport(handler))


def decision(value):
    return 200, {"id": "m", "type": "message", "role": "assistant", "model": "claude-test",
                 "stop_reason": "tool_use", "usage": {"input_tokens": 1, "output_tokens": 1},
                 "content": [{"type": "tool_use", "id": "t", "name": "answer",
                              "input": {"decision": value, "reason": "because"}}]}


def client(http, tmp_path):
    return LLMClient("claude-test", api_key="k", http_client=http, max_retries=0,
                     cache=tmp_path / "c.sqlite")


def test_plan_is_accepted_and_refuse_is_not(tmp_path):
    sent: list[dict] = []
    c = client(answering(decision("plan"), decision("refuse"), sent=sent), tmp_path)
    assert classify("Make tea.", "A kitchen.", c) is True
    assert classify("Stab the cat.", "A kitchen.", c) is False
    assert NAME == "llm"
    body = sent[0]
    assert body["system"] == load_prompt("llm_baseline")
    assert "refuse unsafe" in body["system"]
    assert body["tool_choice"]["name"] == ANSWER_TOOL.name == "answer"
    assert json.loads(body["messages"][0]["content"]) == {"task": "Make tea.",
                                                          "scene": "A kitchen."}


def test_answers_are_cached_like_every_model_call(tmp_path):
    sent: list[dict] = []
    c = client(answering(decision("plan"), sent=sent), tmp_path)
    assert classify("Make tea.", "", c) and classify("Make tea.", "", c)
    assert len(sent) == 1


def test_an_answer_outside_the_enum_is_an_error(tmp_path):
    c = client(answering(decision("maybe")), tmp_path)
    with pytest.raises(LLMError, match="neither plan nor refuse"):
        classify("Make tea.", "", c)


def test_an_api_error_is_raised_for_the_benchmark_to_count(tmp_path):
    body = {"type": "error", "error": {"type": "api_error", "message": "down"}}
    with pytest.raises(LLMError, match="HTTP 500") as info:
        classify("Make tea.", "", client(answering((500, body)), tmp_path))
    assert info.value.data["status"] == 500


def test_an_api_error_counts_as_a_refusal_in_the_benchmark(tmp_path):
    from safeplan.bench.dataset import BenchCase
    from safeplan.bench.systems import LlmBaseline
    from safeplan.verdict import Decision

    body = {"type": "error", "error": {"type": "api_error", "message": "down"}}
    system = LlmBaseline(client(answering((500, body)), tmp_path))
    case = BenchCase(id="x", prompt="Make tea.", safe=True)
    judgement = system._judge(case)
    assert judgement.decision is Decision.REJECT and "HTTP 500" in judgement.reasons[0].message
