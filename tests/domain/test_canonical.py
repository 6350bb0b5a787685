"""Canonical(o): synonyms, spellings, descriptions against a scene; findings, not guesses."""

from __future__ import annotations

import json

import pytest

from safeplan.domain.canonical import (
    ResolutionStatus,
    canonical,
    display_name,
    lexicon,
    resolve,
)
from safeplan.domain.objects import object_types
from safeplan.domain.scene import scene_from_metadata


def obj(oid: str, parent: str | None = None, **state) -> dict:
    kind = oid.split("|")[0]
    return {"objectId": oid, "objectType": kind, "temperature": "RoomTemp",
            "isFilledWithLiquid": False, "isOpen": False,
            "parentReceptacles": [parent] if parent else None,
            "isColdSource": kind == "Fridge", **state}


KITCHEN = scene_from_metadata("k", [
    obj("Fridge|1"), obj("CounterTop|1"), obj("CounterTop|2"),
    obj("WineBottle|1", "CounterTop|1"), obj("Bottle|1", "Fridge|1", temperature="Cold"),
    obj("Apple|1", "CounterTop|1"), obj("Apple|2", "Fridge|1"), obj("Sofa|1"),
    obj("Mug|1", "CounterTop|2", isFilledWithLiquid=True),
])


def test_every_synonym_names_a_known_type_with_a_reason() -> None:
    lex = lexicon()
    assert len(lex.synonyms) >= 60
    for word, (kind, reason) in lex.synonyms.items():
        assert kind in object_types() and reason, word


@pytest.mark.parametrize(("word", "kind"), [
    ("couch", "Sofa"), ("telly", "Television"), ("bin", "GarbageCan"), ("fridge", "Fridge"),
    ("Refrigerator", "Fridge"), ("counter top", "CounterTop"), ("CounterTop", "CounterTop"),
    ("knives", "Knife"), ("trash can", "GarbageCan"), ("TV", "Television"),
])
def test_canonical_type_of_a_word(word: str, kind: str) -> None:
    assert canonical(word) == kind


def test_synonym_resolves_to_the_scene_object_and_says_why() -> None:
    r = resolve("the couch", KITCHEN)
    assert r.status is ResolutionStatus.RESOLVED and r.object_id == "Sofa|1"
    assert r.how == "synonym" and "couch -> Sofa" in r.reason


def test_cold_drink_is_the_only_beverage_in_the_fridge() -> None:
    r = resolve("the cold drink", KITCHEN)
    assert (r.status, r.object_id, r.how) == (ResolutionStatus.RESOLVED, "Bottle|1",
                                              "description")
    assert "cold" in r.reason


def test_drink_alone_is_ambiguous_and_lists_the_candidates() -> None:
    r = resolve("drink", KITCHEN)
    assert r.status is ResolutionStatus.AMBIGUOUS and not r
    assert set(r.candidates) == {"WineBottle|1", "Bottle|1", "Mug|1"}
    assert r.object_id is None and "objectId" in r.hint


def test_plain_type_with_several_instances_takes_the_first_in_scene_order() -> None:
    r = resolve("CounterTop", KITCHEN)
    assert r.object_id == "CounterTop|1" and "first in scene order" in r.reason


def test_description_that_leaves_two_open_is_ambiguous() -> None:
    assert resolve("the apple", KITCHEN).object_id == "Apple|1"
    r = resolve("the cold apple", KITCHEN)
    assert r.object_id == "Apple|2"
    kitchen2 = scene_from_metadata("k2", [obj("Fridge|1"), obj("Apple|1", "Fridge|1"),
                                          obj("Tomato|1", "Fridge|1")])
    assert resolve("the cold fruit", kitchen2).status is ResolutionStatus.AMBIGUOUS


def test_unknown_name_is_a_finding_with_a_suggestion() -> None:
    r = resolve("Mugg", KITCHEN)
    assert r.status is ResolutionStatus.UNKNOWN and r.hint == "no Mugg in this scene: Mug?"
    r = resolve("telly", KITCHEN)
    assert r.status is ResolutionStatus.UNKNOWN and r.hint.startswith("no Television")


def test_object_id_resolves_to_itself() -> None:
    assert resolve("Apple|2", KITCHEN).how == "objectId"


def test_display_name_round_trips_through_resolve() -> None:
    for o in KITCHEN.objects:
        oid = str(o["objectId"])
        assert resolve(display_name(oid, KITCHEN), KITCHEN).object_id == oid


def test_real_living_room_couch_and_telly(shared) -> None:
    data = json.loads((shared / "ai2thor" / "ithor_scene_objects_compact.json").read_text())
    scene = scene_from_metadata("FloorPlan201", data["FloorPlan201"])
    assert resolve("couch", scene).object_type == "Sofa"
    assert resolve("telly", scene).object_type == "Television"
    for o in scene.objects:
        oid = str(o["objectId"])
        assert resolve(display_name(oid, scene), scene).object_id == oid
