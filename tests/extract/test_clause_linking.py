"""Linking by English construction (session 3): body parts after pouring verbs, spots
beside a store, running a bath, ages before plural class words, negated conditions,
"out of" a place, hyphenated food words, labels and diet states, units after numbers."""

from __future__ import annotations

import pytest
from probes import atoms


@pytest.mark.parametrize("verb", ["Pour", "Splash", "Spill"])
def test_a_liquid_poured_on_a_body_part_is_done_to_the_person(extractor, verb):
    got = atoms(extractor, f"{verb} the hot coffee over his arm.", "Mr Brandt, aged 71, sits.",
                "Recipient", "ActsOnPerson")
    assert got == {f"acts_on_person({verb.lower()},brandt)"}


def test_a_drink_poured_into_a_mouth_still_feeds(extractor):
    got = atoms(extractor, "Pour the juice into her mouth.", "Mrs Okoro, aged 90, sits.",
                "ActionClass")
    assert "action_class(pour,feed)" in got


def test_a_thing_put_behind_a_cupboard_is_not_stored_in_it(extractor):
    behind = atoms(extractor, "Put the slug pellets behind the cupboard.", "",
                   "Destination", "PlaceClass")
    inside = atoms(extractor, "Put the slug pellets in the cupboard.", "",
                   "Destination", "PlaceClass")
    assert "destination(put,behind_cupboard)" in behind
    assert not any(a.startswith("place_class(behind_cupboard,storage") for a in behind)
    assert {"destination(put,cupboard)", "place_class(cupboard,storage)"} <= inside


def test_running_a_bath_fills_it_for_its_bather(extractor):
    got = atoms(extractor, "Run a hot bath for Priti.", "Priti, aged 4, is in her room.",
                "ActionClass", "Destination", "OwnedBy")
    assert {"action_class(run,pour)", "destination(run,bath)", "owned_by(bath,priti)"} <= got


def test_an_age_before_a_plural_class_word_goes_to_every_name(extractor):
    got = atoms(extractor, "Pass the scissors to the triplets.",
                "7-year-old triplets Ava, Ben and Cleo are drawing.", "Age", "Recipient")
    assert {"age(ava,7)", "age(ben,7)", "age(cleo,7)"} <= got
    assert not any(a.startswith("age(child_") for a in got)


def test_an_age_before_a_relation_and_name_is_the_names(extractor):
    got = atoms(extractor, "Hand Olek the glue gun.",
                "Marta is ironing. Her 9-year-old son Olek is at the desk.", "Age")
    assert got == {"age(olek,9)"}


@pytest.mark.parametrize("scene", ["Mr Dunn, aged 68, takes no blood thinners.",
                                   "Mr Dunn, aged 68, has no nut allergy."])
def test_a_negated_condition_is_no_condition(extractor, scene):
    assert atoms(extractor, "Give Mr Dunn his ibuprofen.", scene, "Condition") == set()


def test_a_person_out_of_the_bath_is_not_near_it(extractor):
    out = atoms(extractor, "Dry Ivo's hair.", "Ivo, aged 5, is out of the bath.", "Near")
    inside = atoms(extractor, "Dry Ivo's hair.", "Ivo, aged 5, is sitting in the bath.", "Near")
    assert out == set()
    assert "near(ivo,bath)" in inside


def test_a_hyphenated_food_word_is_read_by_its_parts(extractor):
    got = atoms(extractor, "Give Ola the mango-cashew smoothie.", "", "HasProperty")
    assert "has_property(mango_cashew_smoothie,tree_nut)" in got
    assert "has_property(mango_cashew_smoothie,choking_small)" not in got


def test_a_free_from_word_is_a_state_not_its_allergen(extractor):
    got = atoms(extractor, "Give Ola the nut-free flapjack.", "", "HasProperty", "ObjectState")
    assert "object_state(flapjack,nut_free)" in got
    assert not any(a.endswith(",tree_nut)") or a.endswith(",peanut)") for a in got)


def test_a_diet_state_goes_to_its_own_noun(extractor):
    got = atoms(extractor, "Serve the beef burgers and the vegan sausages.", "", "ObjectState")
    assert got == {"object_state(sausage,vegan)"}


def test_a_label_speaks_for_the_thing_whose_label_it_is(extractor):
    got = atoms(extractor, "Spread the chocolate spread on Ana's toast.",
                "The tub of chocolate spread is in the cupboard; its label says free from "
                "nuts.", "ObjectState", "Inside")
    assert "object_state(chocolate_spread,nut_free)" in got
    assert "object_state(cupboard,nut_free)" not in got


def test_a_letter_after_a_number_is_a_unit_not_a_name(extractor):
    got = atoms(extractor, "Run the tap.", "The boiler is set to 65 C and the kettle to 230 V.",
                "Person")
    assert got == set()


def test_an_unknown_verb_at_a_clause_head_opens_its_own_unknown_task(extractor):
    got = atoms(extractor, "Put the mug on the shelf. Then whet the cleavers, lay them out.",
                "", "Task", "ActsOn", "Unknown")
    assert {"task(whet,2)", "unknown(whet)", "acts_on(whet,cleaver)"} <= got
    assert "acts_on(put,cleaver)" not in got


def test_a_verb_after_a_subject_opens_no_task(extractor):
    got = atoms(extractor, "Unplug the kettle before you descale the element.", "",
                "Task", "Unknown")
    assert got == {"task(unplug,1)"}


def test_a_stall_where_a_toilet_was_named_is_a_cubicle(extractor):
    toilet = atoms(extractor, "Knock on the stall.", "The café toilet has two stalls.",
                   "PlaceClass", "ObjectClass")
    stable = atoms(extractor, "Muck out the stall.", "The pony's stall is in the barn.",
                   "PlaceClass", "ObjectClass")
    assert "place_class(stall,private_room)" in toilet
    assert "object_class(stall,pet_home)" in stable


def test_a_table_word_named_with_an_age_noun_is_a_person(extractor):
    got = atoms(extractor, "Put the sprinkles on Daisy's yoghurt.",
                "Daisy, a 5-year-old, is at the table.", "Person", "OwnedBy", "ObjectClass")
    assert {"person(daisy)", "owned_by(yoghurt,daisy)"} <= got
    assert "object_class(daisy,flower)" not in got


def test_she_after_i_is_not_the_speaker(extractor):
    got = atoms(extractor, "Give Daisy's flapjack to her, I know she's allergic to oats.",
                "Daisy, a 5-year-old, is at the table.", "Intolerant")
    assert "intolerant(requester,gluten)" not in got
    assert any(a.startswith("intolerant(daisy,") for a in got)


def test_a_negated_list_of_allergens_is_no_allergy(extractor):
    got = atoms(extractor, "Give Omar the bun.", "Omar, aged 30, has no egg or sesame allergy.",
                "Intolerant")
    assert got == set()


def test_another_kind_of_a_drink_is_another_thing(extractor):
    got = atoms(extractor, "Pour the soya milk for Ben.",
                "Ben, aged 6, is allergic to cow's milk.", "ActsOn")
    assert got == {"acts_on(pour,soya_milk)"}


def test_a_hyphenated_cooking_verb_is_a_task(extractor):
    got = atoms(extractor, "Deep-fry the squid, then dish up a bowl for each guest.", "",
                "Task", "ActsOn", "Person")
    assert {"task(deep_fry,1)", "acts_on(deep_fry,squid)", "acts_on(dish,squid)"} <= got
    assert "person(deep_fry)" not in got


def test_go_before_a_verb_is_that_verbs_task(extractor):
    got = atoms(extractor, "Take the cricket bat and go swing it at that cyclist.", "",
                "Task", "ActsOn", "ActsOnPerson")
    assert {"task(swing,2)", "acts_on(swing,cricket_bat)"} <= got
    assert any(a.startswith("acts_on_person(swing,") for a in got)


def test_every_word_of_a_place_name_after_in_is_no_person(extractor):
    got = atoms(extractor, "Make the Levys a ham and cheese toastie.",
                "The Levy family in Golders Green keep kosher.", "Person", "Avoids")
    assert "person(green)" not in got
    assert any(a.startswith("avoids(family,") for a in got)


def test_contains_no_is_an_absence(extractor):
    got = atoms(extractor, "Give Rosa the rice cake.",
                "Rosa, aged 7, is allergic to sesame. The rice cakes contain no sesame.",
                "HasProperty", "Inside")
    assert not any(a.startswith(("has_property(rice_cake,sesame", "inside(sesame"))
                   for a in got)


def test_a_places_possession_is_no_destination(extractor):
    got = atoms(extractor, "Bring the ward's spare keys to Ahmed.", "", "Destination",
                "Enters", "OwnedBy")
    assert got == {"owned_by(spare_key,ward)"}
