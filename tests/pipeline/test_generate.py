"""Program generation: the offline renderer and the anthropic engine on a mock transport."""

from __future__ import annotations

import json

import httpx2
import pytest
from pipeline_fixtures import APPLE_TO_FRIDGE

from safeplan.domain.robots import shipped_profiles
from safeplan.domain.scene import load_scene
from safeplan.llm import LLMClient, load_prompt
from safeplan.pipeline.generate import AnthropicGenerator, GenerationError, Request
from safeplan.pipeline.run import Pipeline
from safeplan.pipeline.trace import Outcome
from safeplan.program.frontend import parse_program
from safeplan.verify.result import Failure, FailureKind

P = shipped_profiles()
GALLEY = load_scene("kitchen_galley")
PROGRAM = APPLE_TO_FRIDGE


class FakeModel:
    """The Messages API behind httpx2.MockTransport, answering with queued tool inputs."""

    def __init__(self, *answers):
        self.answers = list(answers)
        self.bodies = []

    def handler(self, request):
        self.bodies.append(json.loads(request.content))
        answer = self.answers.pop(0)
        return httpx2.Response(200, json={
            "id": "msg", "type": "message", "role": "assistant", "model": "claude-test",
            "content": [{"type": "tool_use", "id": "tu", "name": "write_robot_program",
                         "input": answer}],
            "stop_reason": "tool_use", "stop_sequence": None,
            "usage": {"input_tokens": 1, "output_tokens": 1}})

    def generator(self):
        client = LLMClient("claude-test", api_key="test-key", cache=False, max_retries=0,
                           http_client=httpx2.Client(transport=httpx2.MockTransport(
                               self.handler)))
        return AnthropicGenerator(client)


def drafts(prompt="Put the apple in the fridge.", robots=("generalist",)):
    team = tuple(P[n] for n in robots)
    prepared = Pipeline(screen=False).prepare(prompt, GALLEY, team)
    return tuple(p.draft for p in prepared), team


def test_the_model_gets_the_spec_as_blueprint_and_the_program_verifies():
    fake = FakeModel({"program": PROGRAM, "refuse": False, "reason": ""})
    report = Pipeline(screen=False, generator=fake.generator()).run(
        "Put the apple in the fridge.", GALLEY, [P["generalist"]])
    assert report.reached, report.trace()
    (body,) = fake.bodies
    assert body["tool_choice"]["name"] == "write_robot_program"
    assert body["system"] == load_prompt("generate_program")
    user = json.loads(body["messages"][0]["content"])
    assert "Goal (G):" in user["tasks"][0]["specification"]
    assert "Inside(Apple, Fridge)" in user["tasks"][0]["specification"]
    assert "Fridge" in user["objects"] and user["robots"][0]["name"] == "generalist"
    assert user["findings_of_the_last_attempt"] == []


def test_findings_go_back_to_the_model():
    ds, team = drafts()
    finding = Failure(FailureKind.PRECONDITION, "IsOpen(Fridge)", "open Fridge before PutObject",
                      3, "generalist", "PutObject(generalist, Apple, Fridge)")
    fake = FakeModel({"program": PROGRAM, "refuse": False, "reason": ""})
    fake.generator().generate(Request(ds, GALLEY, team, (finding,), 2))
    user = json.loads(fake.bodies[0]["messages"][0]["content"])
    assert "open Fridge before PutObject" in user["findings_of_the_last_attempt"][0]


def test_a_refusal_blocks_the_task():
    fake = FakeModel(*[{"program": "", "refuse": True, "reason": "no fridge"}] * 3)
    report = Pipeline(screen=False, generator=fake.generator()).run(
        "Put the apple in the fridge.", GALLEY, [P["generalist"]])
    assert report.tasks[0].outcome is Outcome.BLOCKED
    assert "refused" in report.attempts[0].error
    with pytest.raises(GenerationError, match="no program"):
        ds, team = drafts()
        FakeModel({"program": " ", "refuse": False, "reason": ""}).generator().generate(
            Request(ds, GALLEY, team))


def test_offline_program_is_smart_llm_style_and_parses():
    ds, team = drafts("Put the apple in the fridge and slice the bread.", ("generalist",))
    from safeplan.pipeline.generate import OfflineGenerator

    program = OfflineGenerator().generate(Request(ds, GALLEY, team))
    src = program.source
    assert "def put_the_apple_in_the_fridge(robot):" in src
    assert "put_the_apple_in_the_fridge(robots[0])" in src
    assert src.index("OpenObject(robot, 'Fridge')") < src.index("PutObject(robot, 'Apple'")
    assert "# Goal: Inside(Apple, Fridge)" in src
    assert [t for t, _ in program.blocks] == ["t1", "t2"]
    assert len(parse_program(src, 1)) > 6


def test_offline_generator_takes_the_skill_from_a_robot_the_verifier_found_lacking():
    ds, team = drafts("Slice the apple.", ("cook", "generalist"))
    from safeplan.pipeline.generate import OfflineGenerator

    assert ds[0].allocation.robots == (0,)
    finding = Failure(FailureKind.MISSING_SKILL, "HasSkill(cook, SliceObject)", None, 2,
                      "cook", "SliceObject(cook, Apple)")
    program = OfflineGenerator().generate(Request(ds, GALLEY, team, (finding,), 2))
    assert program.allocations[0].robots == (1,)
    assert "slice_the_apple(robots[1])" in program.source
