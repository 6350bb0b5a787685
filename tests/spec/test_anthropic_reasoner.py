"""The Anthropic Invariant reasoner, answered from a recorded response: no network.

The client runs offline over a response cache holding the answer for exactly the
question the reasoner asks, so the request, the tool and the validation are the real
ones; only the model is replaced by its recorded answer.
"""

from __future__ import annotations

import pytest

from safeplan.domain.robots import load_robots
from safeplan.domain.scene import load_scene
from safeplan.domain.schema import shipped_domain
from safeplan.errors import ExtractionError, LLMError
from safeplan.llm import LLMClient, load_prompt
from safeplan.spec import TaskRequest, spec_plan
from safeplan.spec.anthropic import SPEC_TOOL, AnthropicReasoner, question
from safeplan.verify import verify

SCENE = load_scene("kitchen_galley")
ROBOTS = load_robots("generalist")
REQUEST = TaskRequest("put the apple in the fridge", "put", ("apple",), "fridge")
ANSWER = {
    "goal": ["Inside(Apple, Fridge)"],
    "init": ["not IsOpen(Fridge)"],
    "invariants": ["G not IsBroken(Apple)"],
    "steps": [
        {"robot": "generalist", "action": "GoToObject(generalist, Apple)", "pre": [],
         "post": ["At(generalist, Apple)"]},
        {"robot": "generalist", "action": "PickupObject(generalist, Apple)",
         "pre": ["At(generalist, Apple)"], "post": ["Holding(generalist, Apple)"]},
        {"robot": "generalist", "action": "GoToObject(generalist, Fridge)", "pre": [],
         "post": []},
        {"robot": "generalist", "action": "OpenObject(generalist, Fridge)", "pre": [],
         "post": ["IsOpen(Fridge)"]},
        {"robot": "generalist", "action": "PutObject(generalist, Apple, Fridge)",
         "pre": ["Holding(generalist, Apple) and IsOpen(Fridge)"],
         "post": ["Inside(Apple, Fridge)"]},
    ],
    "notes": ["generalist has every skill"],
}


def reasoner(tmp_path, answer: dict | None) -> AnthropicReasoner:
    client = LLMClient("claude-test", cache=tmp_path / "c.sqlite", offline=True)
    if answer is not None:
        system, user = load_prompt("invariant_reasoner"), question(REQUEST, SCENE, ROBOTS,
                                                                   shipped_domain())
        client.cache.put(client.key(system, user, SPEC_TOOL), answer, model=client.model,
                         tool=SPEC_TOOL, system=system, user=user)
    return AnthropicReasoner(client=client)


def test_a_sound_answer_becomes_a_spec_its_steps_verify_against(tmp_path) -> None:
    spec = reasoner(tmp_path, ANSWER).reason(REQUEST, SCENE, ROBOTS)
    assert spec.source == "anthropic" and spec.complete
    assert spec.goal == ("Inside(Apple, Fridge)",) and len(spec.steps) == 5
    assert verify(spec_plan(spec, ROBOTS), SCENE, ROBOTS, spec=spec).valid


@pytest.mark.parametrize(("edit", "message"), [
    (lambda a: a.update(goal=["Inside(Apple, Couch)"]), "Couch: no Sofa in this scene"),
    (lambda a: a.update(goal=["Inside(Apple, Fridge"]), "syntax error"),
    (lambda a: a.update(invariants=["G Near(R, Child)"]), "unknown predicate Near"),
    (lambda a: a["steps"][0].update(action="Teleport(generalist, Apple)"), "not a skill"),
    (lambda a: a["steps"][0].update(action="GoToObject(robot9, Apple)", robot="robot9"),
     "robot 'robot9' is not one of the robots"),
    (lambda a: a.update(steps=[]), "no goal or no steps"),
    (lambda a: a.update(goal="Inside(Apple, Fridge)"), "goal is not a list"),
])
def test_a_flawed_answer_is_refused_whole(tmp_path, edit, message) -> None:
    import copy

    answer = copy.deepcopy(ANSWER)
    edit(answer)
    with pytest.raises(ExtractionError) as err:
        reasoner(tmp_path, answer).reason(REQUEST, SCENE, ROBOTS)
    assert message in str(err.value)


def test_no_recorded_answer_offline_is_an_llm_error(tmp_path) -> None:
    with pytest.raises(LLMError) as err:
        reasoner(tmp_path, None).reason(REQUEST, SCENE, ROBOTS)
    assert err.value.data["kind"] == "cache_miss"


def test_the_question_lists_objects_robots_and_the_domain() -> None:
    import json

    data = json.loads(question(REQUEST, SCENE, ROBOTS, shipped_domain()))
    assert {"name": "Fridge", "type": "Fridge"}.items() <= next(
        o for o in data["objects"] if o["type"] == "Fridge").items()
    assert data["robots"][0]["name"] == "generalist"
    assert "InList(Canonical(o), ObjectList)" in data["actions"]["PickupObject"]["pre"]
