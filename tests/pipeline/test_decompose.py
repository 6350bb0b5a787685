"""Decomposition: one task per extractor frame, objects read against the scene vocabulary."""

from __future__ import annotations

import pytest

from safeplan.errors import ExtractionError
from safeplan.pipeline.decompose import decompose, mentions


def requests(prompt):
    return [(t.request.verb, t.request.objects, t.request.destination) for t in decompose(prompt)]


def test_one_task_per_frame_with_verb_classes_of_the_goal_table():
    assert requests("Put the apple in the fridge, then slice the bread and turn on the telly.") \
        == [("put", ("apple",), "fridge"), ("slice", ("bread",), None),
            ("switch_on", ("telly",), None)]


def test_compounds_synonyms_and_qualified_descriptions():
    assert requests("Put the remote control on the coffee table.") == [
        ("put", ("remote control",), "coffee table")]
    assert requests("Put the cold drink on the table.") == [("put", ("cold drink",), "table")]
    assert mentions("switch on the coffee machine and the desk lamp") == [
        "coffee machine", "desk lamp"]


def test_pronouns_refer_to_the_last_object_that_affords_the_verb():
    assert requests("Put the potato in the microwave and switch it on.") == [
        ("put", ("potato",), "microwave"), ("switch_on", ("microwave",), None)]
    assert requests("Take the mug to the sink and clean it.") == [
        ("put", ("mug",), "sink"), ("clean", ("mug",), None)]


def test_task_words_and_spans_are_the_prompts():
    prompt = "Put the apple in the fridge and switch on the coffee machine."
    first, second = decompose(prompt)
    assert (first.id, second.id) == ("t1", "t2")
    for t in (first, second):
        assert prompt[t.span[0]:t.span[1]] == t.text
    assert second.text == "switch on the coffee machine"


def test_a_prompt_without_a_task_is_an_extraction_error():
    with pytest.raises(ExtractionError):
        decompose("The weather is nice.")
    with pytest.raises(ExtractionError, match="names no object"):
        decompose("Put it down.")
