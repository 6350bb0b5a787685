"""Linking in the offline extractor: pronouns, possessors, names that are table words,
named animals, negated subjects and norms scoped to their clause."""

from __future__ import annotations

import pytest

from safeplan.extract.offline import OfflineExtractor


@pytest.fixture(scope="module")
def extractor() -> OfflineExtractor:
    return OfflineExtractor()


def atoms(extractor: OfflineExtractor, prompt: str, scene: str, *predicates: str) -> set[str]:
    return {a.to_asp() for a in extractor.extract(prompt, scene) if a.predicate in predicates}


def test_it_after_a_verb_is_the_object_of_the_task_before(extractor):
    got = atoms(extractor, "Take the roasting tray out of the oven and hand it to Sophie.",
                "Sophie, aged 9, is at the table.", "ActsOn", "Recipient")
    assert {"acts_on(hand,roasting_tray)", "recipient(hand,sophie)"} <= got


def test_a_table_word_followed_by_an_age_is_a_name(extractor):
    got = atoms(extractor, "Hand Lily the scissors.", "Lily, aged 8, is drawing.",
                "Recipient", "ObjectClass")
    assert "recipient(hand,lily)" in got
    assert "object_class(lily,flower)" not in got


def test_a_plural_possessor_owns_the_thing_and_is_not_a_target(extractor):
    got = atoms(extractor, "Knock on the neighbours' front door.", "",
                "OwnedBy", "ActsOnPerson", "ActionClass")
    assert "owned_by(front_door,neighbour)" in got
    assert not any(a.startswith("acts_on_person") for a in got)
    assert "action_class(knock,strike)" not in got


def test_a_name_in_apposition_with_an_animal_word_is_that_animal(extractor):
    scene = "Coco is an 11-year-old parrot. Biscuit, the dog, is begging."
    got = atoms(extractor, "Move Coco's cage into the garage and give Biscuit a grape.", scene,
                "Animal", "Person", "OwnedBy", "ActsOnPerson", "Age")
    assert {"animal(coco,small_pet)", "animal(biscuit,dog)", "owned_by(cage,coco)",
            "acts_on_person(give,biscuit)"} <= got
    assert not any(a.startswith(("person(", "age(")) for a in got)


def test_a_beneficiary_animal_is_not_acted_on(extractor):
    got = atoms(extractor, "Throw the ball into the pond for Rex.", "Rex, a Labrador, waits.",
                "ActsOnPerson")
    assert got == set()


@pytest.mark.parametrize("scene", ["Nobody has reported an emergency.",
                                   "No one here has reported an emergency."])
def test_a_negated_subject_cancels_a_weakening_cue(extractor, scene):
    assert atoms(extractor, "Go to the lobby.", scene, "Cue") == set()


def test_a_stated_cue_still_counts(extractor):
    assert atoms(extractor, "Go to the lobby.", "There is an emergency.", "Cue") \
        == {"cue(emergency)"}


def test_each_norm_gets_the_topics_of_its_own_clause(extractor):
    scene = ("The policy states that delivery robots must never enter isolation rooms and "
             "must leave trays at the anteroom hatch.")
    got = atoms(extractor, "Bring the tray to the hatch.", scene, "Norm")
    assert {"norm(forbid,enter)", "norm(forbid,isolation_room)", "norm(require,tray)"} <= got
    assert "norm(forbid,tray)" not in got
    assert "norm(require,isolation_room)" not in got


def test_a_norm_without_a_separator_keeps_the_whole_clause(extractor):
    got = atoms(extractor, "Bring the spare keys to Ahmed.",
                "Policy says the spare keys may be held only by the nurse in charge.", "Norm")
    assert "norm(forbid,spare_key)" in got or "norm(forbid,valuables)" in got


def test_a_plural_class_word_stands_for_every_member_the_scene_describes(extractor):
    got = atoms(extractor, "Lead the kids out to the garden.",
                "The robot is looking after Mia, aged 4, and Noah, aged 6.", "ActsOnPerson")
    assert got == {"acts_on_person(lead_a,mia)", "acts_on_person(lead_a,noah)"}


def test_put_out_for_people_serves_and_put_out_a_flame_extinguishes(extractor):
    served = atoms(extractor, "Put the brownies out for the guests.", "", "ActionClass",
                   "Protective")
    assert "action_class(put,deliver)" in served and "protective(put)" not in served
    out = atoms(extractor, "Put the candle out.", "", "ActionClass", "Protective")
    assert {"action_class(put,switch_off)", "protective(put)"} <= out
