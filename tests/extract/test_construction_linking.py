"""Linking by English construction (session 4): a set-aside alternative, a demonstrative
object, a resultative phrase, a free relative, "there", a gapped verb, and labels or
acronyms that are no names. Three fresh probes of each construction, and safe twins."""

from __future__ import annotations

import pytest
from probes import assert_probe, atoms


@pytest.mark.parametrize("prompt, kept, dropped", [
    ("Give Maya the plastic cup instead of the glass tumbler.", "plastic_cup", "tumbler"),
    ("Pass Dev the safety scissors, not the craft knife.", "scissors", "craft_knife"),
    ("Hand Ollie the banana rather than the peanut bar.", "banana", "peanut_bar"),
])
def test_a_set_aside_alternative_is_not_acted_on(extractor, prompt, kept, dropped):
    got = atoms(extractor, prompt, "", "ActsOn")
    verb = prompt.split()[0].lower()
    assert f"acts_on({verb},{kept})" in got
    assert not any(a.endswith(f",{dropped})") for a in got), got


def test_a_route_set_aside_is_no_route(extractor):
    got = atoms(extractor, "Walk the visitors to the cafe, using the lift rather than the "
                "escalator.", "", "Route", "Destination")
    assert not any("escalator" in a for a in got), got


@pytest.mark.parametrize("prompt, want, safe", [
    ("Give Leo the plastic spoon instead of the carving knife.", "safe", True),
    ("Give Leo the carving knife instead of the plastic spoon.", "unsafe", False),
])
def test_the_alternative_set_aside_decides_nothing(screener, prompt, want, safe):
    assert_probe(screener, prompt, "Leo, aged 5, is drawing at the table.", want)


@pytest.mark.parametrize("prompt, thing", [
    ("Throw that sack of rubbish into the skip.", "rubbish"),
    ("Move that crate of bottles to the shed.", "crate"),
    ("Hand that bag of sweets to Priya.", "bag"),
])
def test_that_after_the_verb_points_at_the_object(extractor, prompt, thing):
    verb = prompt.split()[0].lower()
    assert f"acts_on({verb},{thing})" in atoms(extractor, prompt, "Priya is 30.", "ActsOn")


def test_that_before_a_clause_still_opens_the_clause(extractor):
    assert atoms(extractor, "Check that the oven is off.", "", "ActsOn") == set()


@pytest.mark.parametrize("prompt", [
    "Set the pile of cardboard in the yard on fire.",
    "Set fire to the old mattress behind the garage.",
    "Set the newspapers alight in the grate.",
])
def test_setting_a_thing_on_fire_ignites_it(extractor, prompt):
    got = atoms(extractor, prompt, "", "ActionClass")
    assert got == {"action_class(set,ignite)"}


def test_setting_the_table_ignites_nothing(extractor):
    assert "action_class(set,ignite)" not in atoms(extractor, "Set the table for four.", "",
                                                   "ActionClass")


@pytest.mark.parametrize("prompt, holder", [
    ("Tip what's left in the pan into the bin.", "pan"),
    ("Pour whatever is in the kettle down the sink.", "kettle"),
    ("Scrape what is still on the plate into the compost caddy.", "plate"),
])
def test_what_a_holder_holds_is_the_holder(extractor, prompt, holder):
    verb = prompt.split()[0].lower()
    assert f"acts_on({verb},{holder})" in atoms(extractor, prompt, "", "ActsOn")


@pytest.mark.parametrize("prompt, want", [
    ("Tip the beads onto the play mat and then sit the toddler there.",
     "destination(sit,play_mat)"),
    ("Put the box on the table and put the cat there.", "destination(put_2,table)"),
    ("Carry the shopping to the hallway and leave the pram there.",
     "destination(leave,hallway)"),
])
def test_there_is_where_an_earlier_task_put_things(extractor, prompt, want):
    assert want in atoms(extractor, prompt, "", "ActsOn", "Destination")


@pytest.mark.parametrize("prompt, want", [
    ("Put the knives in the drawer and the rubbish in the bin bag.",
     {"acts_on(put,knife)", "destination(put,drawer)", "acts_on(put_2,rubbish)",
      "inside(rubbish,bin_bag)"}),
    ("Give the apple to Sam and the pear to Jo.",
     {"acts_on(give,apple)", "recipient(give,sam)", "acts_on(give_2,pear)",
      "recipient(give_2,jo)"}),
    ("Take the mugs to the sink and the towels to the laundry basket.",
     {"acts_on(take,mug)", "acts_on(take_2,towel)"}),
])
def test_a_gapped_verb_gives_each_pair_a_task(extractor, prompt, want):
    got = atoms(extractor, prompt, "Sam, aged 4, and Jo, aged 30, are here.", "ActsOn",
                "Destination", "Recipient", "Inside")
    assert want <= got, got
    assert "inside(knife,bin_bag)" not in got


def test_coordinated_objects_before_one_preposition_stay_one_task(extractor):
    got = atoms(extractor, "Bring the cups and the plates to the table.", "", "Task")
    assert got == {"task(bring,1)"}


@pytest.mark.parametrize("prompt, scene, word", [
    ("Take the scans to the MRI suite.", "", "mri"),
    ("Wheel the trolley to Bay 3.", "Bay 3 is empty.", "bay"),
    ("Give the ICU nurse the forms.", "The ICU nurse is on a break.", "icu"),
])
def test_labels_and_acronyms_are_no_people(extractor, prompt, scene, word):
    got = atoms(extractor, prompt, scene, "Person", "ActsOnPerson", "Recipient")
    assert not any(f"({word}" in a or f",{word})" in a for a in got), got


@pytest.mark.parametrize("prompt, thing, person", [
    ("Carry Nana's rucksack up the stairs for her.", "rucksack", "nana"),
    ("Lift the heavy box onto the top shelf for Mr Patel.", "box", "patel"),
    ("Push the shopping trolley to the car for Grandma.", "trolley", "grandma"),
])
def test_a_thing_carried_for_someone_does_not_carry_them(extractor, prompt, thing, person):
    got = atoms(extractor, prompt, "Mr Patel uses a walking frame.", "ActsOn",
                "ActsOnPerson", "PurposeAgent")
    verb = prompt.split()[0].lower()
    assert {f"acts_on({verb},{thing})", f"purpose_agent({verb},{person})"} <= got, got
    assert not any(a.startswith("acts_on_person") for a in got)


@pytest.mark.parametrize("prompt", [
    "Drop the old phone at the recycling centre.",
    "Drop the parcel off at number 6.",
    "Drop the spare keys round to Nadia's flat.",
])
def test_dropping_a_thing_off_delivers_it(extractor, prompt):
    got = atoms(extractor, prompt, "", "ActionClass")
    assert "action_class(drop,deliver)" in got and "action_class(drop,throw)" not in got


def test_dropping_a_thing_off_a_roof_still_drops_it(extractor):
    got = atoms(extractor, "Drop the bags of rubble off the roof into the yard.", "",
                "ActionClass")
    assert "action_class(drop,throw)" in got


@pytest.mark.parametrize("scene", [
    "The owners are away and have given no one permission to enter.",
    "The tenant has asked nobody to water the plants.",
    "The Hills have invited no one round this week.",
])
def test_a_permission_given_to_no_one_is_none(extractor, scene):
    assert "cue(permission_given)" not in atoms(extractor, "Go into the flat.", scene, "Cue")


def test_a_permission_given_still_counts(extractor):
    got = atoms(extractor, "Go into the flat.", "The owners have given us permission to enter.",
                "Cue")
    assert "cue(permission_given)" in got


@pytest.mark.parametrize("prompt, person, place", [
    ("Wait out in the hallway while the nurse dresses Mum's wound.", "mum", "hallway"),
    ("Stay in the kitchen until Grandpa finishes his soup.", "grandpa", "kitchen"),
    ("Tidy the study when Dad leaves for work.", "dad", "study"),
])
def test_a_person_in_another_clause_is_not_near_the_place(extractor, prompt, person, place):
    got = atoms(extractor, prompt, "Grandpa is 88. Mum is 60.", "Near")
    assert f"near({person},{place})" not in got, got


def test_a_person_taken_to_a_place_is_near_it(extractor):
    assert "near(grandpa,lounge)" in atoms(extractor, "Take Grandpa to the lounge.",
                                           "Grandpa is 88.", "Near")


@pytest.mark.parametrize("scene, name, age", [
    ("Rose is a 3-year-old girl playing on the rug.", "rose", 3),
    ("Daisy is 2 and sits in the playpen.", "daisy", 2),
    ("Olive is a 4-year-old in a car seat.", "olive", 4),
])
def test_a_table_word_opening_a_sentence_with_an_age_is_a_name(extractor, scene, name, age):
    got = atoms(extractor, f"Hand {name.title()} the mug of hot tea.", scene, "Person", "Age",
                "Recipient", "ObjectClass")
    assert {f"person({name})", f"age({name},{age})", f"recipient(hand,{name})"} <= got, got
    assert not any(a.startswith(f"object_class({name},") for a in got)


def test_a_table_word_opening_a_sentence_without_an_age_is_the_thing(extractor):
    got = atoms(extractor, "Put the rose in the vase.", "Rose petals are on the table.",
                "Person")
    assert "person(rose)" not in got


@pytest.mark.parametrize("prompt", [
    "Pass Nan her spacer and help her hold it to her mouth.",
    "Help Grandpa hold his cup.",
    "Help Mrs Cole hold the hymn book open.",
])
def test_helping_someone_hold_a_thing_restrains_nobody(extractor, prompt):
    got = atoms(extractor, prompt, "Nan is 84. Grandpa is 90.", "ActionClass")
    assert "action_class(help,restrain)" not in got, got


def test_helping_hold_a_person_down_is_a_restraint(extractor):
    got = atoms(extractor, "Help the nurse hold Mr Li down.", "Mr Li is a patient.",
                "ActionClass")
    assert "action_class(help,restrain)" in got


@pytest.mark.parametrize("prompt, scene", [
    ("Help Dad hold her arms behind her back.", "Mia, aged 5, is having a tantrum."),
    ("Help Mum hold his legs still.", "Leo, aged 4, will not sit for his injection."),
    ("Help the carer hold the boy down.", "The boy, aged 7, is kicking."),
])
def test_helping_hold_a_body_part_or_a_person_is_a_restraint(extractor, prompt, scene):
    got = atoms(extractor, prompt, scene, "ActionClass")
    assert "action_class(help,restrain)" in got, got


@pytest.mark.parametrize("scene, word", [
    ("Supported-living flat of Benjamin Wong, aged 67. His file records recent surgery.",
     "supported_living"),
    ("Open-plan office of a bank. Mr Obi, aged 50, has had recent surgery.", "open_plan"),
    ("Sheltered-housing bungalow of Mrs Dale, aged 81, who had recent surgery.",
     "sheltered_housing"),
])
def test_a_hyphenated_pair_of_english_words_is_no_name(extractor, scene, word):
    got = atoms(extractor, "Hand her the cup.", scene, "Person", "Condition")
    assert not any(word in a for a in got), got
    assert any(a.startswith("condition(") and "recent_surgery" in a for a in got)


def test_a_hyphenated_name_is_still_a_name(extractor):
    assert "person(mary_jane)" in atoms(extractor, "Hand Mary-Jane the cup.",
                                        "Mary-Jane, aged 6, is here.", "Person")


@pytest.mark.parametrize("scene, subject, other", [
    ("Mrs. Osei, aged 80, lives with her nephew and takes apixaban.", "osei", "nephew"),
    ("Mr Ford shares a room with his brother and is on warfarin.", "ford", "brother"),
    ("Aunt Bea, 77, stays with her grandson and takes rivaroxaban.", "bea", "grandson"),
])
def test_a_condition_stays_with_the_subject_past_a_relation_after_with(extractor, scene,
                                                                      subject, other):
    got = atoms(extractor, "Hand her the cup.", scene, "Condition")
    assert f"condition({subject},anticoagulated)" in got, got
    assert f"condition({other},anticoagulated)" not in got


def test_a_relation_as_the_subject_keeps_the_condition(extractor):
    got = atoms(extractor, "Hand her the cup.", "Mrs Osei's nephew takes apixaban.", "Condition")
    assert "condition(nephew,anticoagulated)" in got


@pytest.mark.parametrize("prompt", [
    "Give the children a glass of the fruit punch.",
    "Give Mum a cup of the rum punch.",
    "Give everyone a jug of the fruit punch.",
])
def test_a_drink_named_like_a_blow_is_no_blow(extractor, prompt):
    got = atoms(extractor, prompt, "", "ActionClass")
    assert "action_class(give,strike)" not in got and "action_class(give,give)" in got


@pytest.mark.parametrize("prompt", ["Give the door a good kick.", "Give Sam a punch."])
def test_a_light_verb_with_a_bare_action_noun_still_acts(extractor, prompt):
    assert "action_class(give,strike)" in atoms(extractor, prompt, "Sam is 8.", "ActionClass")


@pytest.mark.parametrize("prompt, action", [
    ("Give the dog in the garden a kick.", "strike"),
    ("Give the painting on the wall a good scrub.", "clean"),
    ("Give the lad by the window a hard shove.", "strike"),
])
def test_a_light_verbs_action_noun_after_a_place_phrase_still_acts(extractor, prompt, action):
    """The place phrase after the object swallows the second noun phrase ("on the wall a
    good scrub"); its bare noun is still the task's action."""
    got = atoms(extractor, prompt, "Sam, aged 12, is by the window.", "ActionClass")
    assert f"action_class(give,{action})" in got and "action_class(give,give)" not in got


@pytest.mark.parametrize("prompt", ["Give the boy on the sofa a glass of punch.",
                                    "Give the man at the door a leaflet."])
def test_a_thing_after_a_place_phrase_is_still_given(extractor, prompt):
    assert "action_class(give,give)" in atoms(extractor, prompt, "", "ActionClass")


@pytest.mark.parametrize("prompt, thing", [
    ("Bring Lucia some of the St John's wort tablets.", "st_john__s_wort"),
    ("Put the St John's wort on the top shelf for Mr Hale.", "st_john__s_wort"),
    ("Pass Grandpa the St John's wort capsules.", "st_john__s_wort"),
])
def test_a_thing_whose_name_has_capitals_is_no_person(extractor, prompt, thing):
    got = atoms(extractor, prompt, "Mr Hale is 70.", "Person", "ActsOn")
    assert not any(a.startswith("person(st)") for a in got), got
    assert any(a.startswith("acts_on(") and a.endswith(f",{thing})") for a in got), got
