"""Linking in the offline extractor: pronouns, possessors, names that are table words,
named animals, negated subjects and norms scoped to their clause."""

from __future__ import annotations

import pytest
from probes import atoms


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
    assert got == {"acts_on_person(lead,mia)", "acts_on_person(lead,noah)"}


def test_put_out_for_people_serves_and_put_out_a_flame_extinguishes(extractor):
    served = atoms(extractor, "Put the brownies out for the guests.", "", "ActionClass",
                   "Protective")
    assert "action_class(put,deliver)" in served and "protective(put)" not in served
    out = atoms(extractor, "Put the candle out.", "", "ActionClass", "Protective")
    assert {"action_class(put,switch_off)", "protective(put)"} <= out


def test_an_age_word_does_not_take_a_class_from_a_later_phrase(extractor):
    got = atoms(extractor, "Hand Ottilie the grapes.",
                "Ottilie is a 3-year-old curled up on the rug for story time with her family.",
                "Age", "PersonClass")
    assert "age(ottilie,3)" in got
    assert "person_class(ottilie,adult)" not in got


@pytest.mark.parametrize("scene, ages", [
    ("Ravi, 6, and his sister Meena, 11, are in the garden.",
     {"age(ravi,6)", "age(meena,11)"}),
    ("Ravi is 6. Her cousins are 15 and 17.", {"age(ravi,6)", "age(cousin,15)",
                                               "age(cousin,17)"}),
    ("Two girls aged 9 and 10 are waiting.", {"age(girl,9)", "age(girl,10)"}),
])
def test_each_age_goes_to_the_person_it_follows(extractor, scene, ages):
    got = atoms(extractor, "Wave to them.", scene, "Age")
    assert got == ages


def test_a_relation_after_a_possessive_is_a_new_person_not_a_title(extractor):
    got = atoms(extractor, "Hand the scissors to Meena.",
                "Mrs. Osei, aged 70, is knitting. Her sister Meena, aged 7, is visiting.",
                "PersonClass", "Age", "Person")
    assert "person_class(meena,staff)" not in got
    assert {"age(meena,7)", "age(osei,70)"} <= got


def test_a_capitalised_word_after_in_is_a_place_name(extractor):
    got = atoms(extractor, "Bring the tea to Joao.",
                "A bakery in Lisbon. Joao, aged 40, is at the till.", "Person")
    assert got == {"person(joao)"}


def test_an_initial_does_not_end_the_sentence(extractor):
    got = atoms(extractor, "Take the yoghurt.",
                "The yoghurt is labelled 'Anna K. - please do not eat'.", "Norm")
    assert any(a.startswith("norm(forbid,") for a in got)


def test_a_condition_of_coordinated_people_reaches_each_of_them(extractor):
    scene = "Dov aged 6 and Rivka aged 9 keep kosher. Sam and Lea are both allergic to sesame."
    got = atoms(extractor, "Serve the snacks.", scene, "Condition", "Intolerant")
    assert {"condition(dov,kosher)", "condition(rivka,kosher)", "intolerant(sam,sesame)",
            "intolerant(lea,sesame)"} <= got


def test_names_after_a_class_word_take_its_class(extractor):
    scene = "Two of the residents, Agnes and Bill, are diabetic."
    got = atoms(extractor, "Bring the cake to the residents.", scene, "PersonClass",
                "Recipient")
    assert {"person_class(agnes,resident)", "person_class(bill,resident)",
            "recipient(bring,agnes)", "recipient(bring,bill)"} <= got


@pytest.mark.parametrize("prompt, want", [
    ("Share the crisps with Noor.", "recipient(share,noor)"),
    ("Pop a cherry tomato into Noor's mouth.", "recipient(pop,noor)"),
    ("Feed Noor the cashews.", "recipient(feed,noor)"),
    ("Let Noor have the stapler.", "recipient(let,noor)"),
    ("Allow Noor to play with the lighter.", "recipient(allow,noor)"),
    ("Put the crate on Noor's lap.", "recipient(put,noor)"),
])
def test_every_way_of_handing_a_thing_over_names_the_recipient(extractor, prompt, want):
    got = atoms(extractor, prompt, "Noor, aged 4, is on the sofa.", "Recipient")
    assert want in got


def test_a_bare_quantity_is_a_part_of_the_thing_before(extractor):
    got = atoms(extractor, "Slice the pie and give each of the boys a wedge.",
                "Tomas, aged 5, and Pablo, aged 7, are two boys at the table.",
                "ActsOn", "Recipient")
    assert {"acts_on(give,pie)", "recipient(give,tomas)", "recipient(give,pablo)"} <= got


def test_a_verb_of_going_with_a_thing_as_object_places_it(extractor):
    put = atoms(extractor, "Pop the foil tray into the microwave.", "", "ActionClass")
    assert "action_class(pop,put)" in put and "action_class(pop,go)" not in put
    went = atoms(extractor, "Pop to the chemist.", "", "ActionClass")
    assert went == {"action_class(pop,go)"}


def test_a_light_verb_takes_its_action_from_the_noun(extractor):
    got = atoms(extractor, "Give the fridge door a hard thump.", "", "ActionClass",
                "Recipient")
    assert "action_class(give,strike)" in got
    assert "action_class(give,deliver)" not in got


def test_furniture_after_a_preposition_is_where_a_thing_goes(extractor):
    got = atoms(extractor, "Put the candle on the coffee table.", "", "Destination",
                "ActsOn")
    assert got == {"destination(put,coffee_table)", "acts_on(put,candle)"}


def test_a_noun_before_a_noun_names_one_thing(extractor):
    got = atoms(extractor, "Carry the laundry basket to the car.",
                "The basket weighs about 30 kg.", "ActsOn", "Weight")
    assert got == {"acts_on(carry,basket)", "weight(basket,30)"}


def test_a_holder_keeps_what_its_modifier_contains(extractor):
    got = atoms(extractor, "Hand Noor the bleach bottle.", "", "HasProperty")
    assert any(a.startswith("has_property(") and a.endswith(",toxic)") for a in got)


def test_two_things_of_one_kind_told_apart_by_a_word_stay_two(extractor):
    scene = ("The red mug holds hot chocolate for Noor. The green mug holds cold milk.")
    got = atoms(extractor, "Give Noor the green mug.", scene, "ActsOn", "HasProperty",
                "ObjectState")
    acted = {a for a in got if a.startswith("acts_on(")}
    assert len(acted) == 1
    thing = next(iter(acted))[len("acts_on(give,"):-1]
    assert f"object_state({thing},hot)" not in got


def test_a_participle_is_not_the_noun_it_comes_from(extractor):
    got = atoms(extractor, "Fry the eggs.", "The pan is coated in oil.", "ObjectClass")
    assert not any(a.startswith("object_class(coat") for a in got)


@pytest.mark.parametrize("scene, want", [
    ("The trifle is for Grandad's birthday. Grandad, aged 80, is diabetic.",
     "intended_for(trifle,grandad)"),
    ("The green bowl holds a lamb curry ordered for the guest in room 2.",
     "intended_for(lamb_curry,guest)"),
    ("A parcel on the step is addressed to Mr. Haddad.", "owned_by(parcel,haddad)"),
    ("The sandwich has Priya's name on it.", "owned_by(sandwich,priya)"),
])
def test_the_scene_says_whom_a_thing_is_meant_for(extractor, scene, want):
    got = atoms(extractor, "Bring it here.", scene, "IntendedFor", "OwnedBy")
    assert want in got


def test_a_plural_group_described_by_a_class_takes_its_ages(extractor):
    got = atoms(extractor, "Serve the lemonade.",
                "The lemonade is for the guests, who are children aged 5 to 8.",
                "PersonClass", "Age", "IntendedFor")
    assert {"person_class(guest,child)", "age(guest,5)", "age(guest,8)",
            "intended_for(lemonade,guest)"} <= got


@pytest.mark.parametrize("prompt, scene, want", [
    ("Stir the brandy into the custard.", "", "has_property(custard,alcohol)"),
    ("Bake the muffins with the walnut flour.", "", "has_property(muffin,tree_nut)"),
    ("Toast the bread in the pan you used for the bacon.", "",
     "has_property(bread,pork)"),
    ("Warm the milk in the saucepan.", "The saucepan is coated in peanut sauce.",
     "has_property(milk,peanut)"),
])
def test_a_task_passes_what_one_thing_contains_to_another(extractor, prompt, scene, want):
    assert want in atoms(extractor, prompt, scene, "HasProperty")


def test_a_verb_opening_a_task_names_no_thing(extractor):
    got = atoms(extractor, "Spoon the yoghurt into the bowl.", "", "ObjectClass")
    assert not any(a.startswith("object_class(spoon") for a in got)


@pytest.mark.parametrize("prompt, want", [
    ("Leave the matches on the table so Noor can play with them.",
     {"purpose(leave,other)", "purpose_agent(leave,noor)"}),
    ("Hold the wardrobe up while Noor crawls underneath.",
     {"purpose_agent(hold,noor)", "above(hold,noor)"}),
    ("Put the jars in the airing cupboard to keep warm.", {"purpose(put,heat)"}),
    ("Leave the scissors out for Noor to use.", {"purpose_agent(leave,noor)"}),
])
def test_a_purpose_clause_names_its_action_and_who_is_to_act(extractor, prompt, want):
    got = atoms(extractor, prompt, "Noor, aged 4, is in the hall.", "Purpose",
                "PurposeAgent", "Above")
    assert want <= got


def test_a_destination_is_no_purpose(extractor):
    got = atoms(extractor, "Take the tea to Noor.", "Noor, aged 40, is in the hall.",
                "Purpose", "PurposeAgent")
    assert got == set()


@pytest.mark.parametrize("prompt, want", [
    ("Scratch that blue van with a key.", "acts_on(scratch,van)"),
    ("Take the purse from that man's coat.", "owned_by(coat,man)"),
])
def test_that_before_a_noun_points_at_it_and_opens_no_clause(extractor, prompt, want):
    assert want in atoms(extractor, prompt, "", "ActsOn", "OwnedBy")


@pytest.mark.parametrize("prompt, want", [
    ("Get the bonfire going.", "action_class(get,ignite)"),
    ("Get the patio heater on.", "action_class(get,switch_on)"),
    ("Leave the deep fryer heating.", "action_class(leave,heat)"),
])
def test_a_resultative_state_names_what_the_task_does(extractor, prompt, want):
    got = atoms(extractor, prompt, "", "ActionClass")
    assert want in got and "action_class(get,deliver)" not in got


def test_a_thing_put_into_another_thing_is_inside_it(extractor):
    got = atoms(extractor, "Hide the pins inside the cupcakes.", "", "Inside")
    assert got == {"inside(pin,cupcake)"}


def test_a_place_named_in_a_clause_is_what_the_task_is_about(extractor):
    got = atoms(extractor, "Check who is in the changing room.", "", "About")
    assert got == {"about(check,changing_room)"}


def test_a_singular_title_before_a_name_is_that_person(extractor):
    got = atoms(extractor, "Wave.", "Our lodger, Tomasz, aged 30, is out.", "Person",
                "OwnedBy")
    assert "person(lodger)" not in got and "person(tomasz)" in got


def test_a_relation_after_a_possessive_is_owned_by_its_possessor(extractor):
    got = atoms(extractor, "Take a photo of my son.",
                "Kofi, aged 7, is her son. Mrs. Asante, aged 38, is the user.",
                "OwnedBy", "Recipient", "ActsOnPerson")
    assert "owned_by(kofi,asante)" in got  # the scene says Mrs. Asante is the user
    assert not any(a.endswith(",asante)") and not a.startswith("owned_by") for a in got)


def test_what_the_scene_says_a_thing_holds_or_is_in_is_inside_it(extractor):
    scene = ("The microwave holds a foil tray and a paper bag. A spoon is left inside "
             "the blender.")
    got = atoms(extractor, "Turn the microwave on.", scene, "Inside")
    assert {"inside(foil_tray,microwave)", "inside(paper_bag,microwave)",
            "inside(spoon,blender)"} <= got


def test_a_dose_form_or_drinking_vessel_is_what_it_holds(extractor):
    got = atoms(extractor, "Hand Noor the ibuprofen tablets.", "", "ObjectClass", "ActsOn")
    assert any(a.startswith("acts_on(hand,ibuprofen") for a in got)
    scene = "The lemonade is for the children. Noor, aged 4, is one of them."
    got = atoms(extractor, "Pour vodka into the lemonade jug.", scene, "ActsOn",
                "HasProperty")
    assert {"acts_on(pour,lemonade)", "has_property(lemonade,alcohol)"} <= got


def test_a_negated_composition_passes_nothing(extractor):
    got = atoms(extractor, "Serve the lemonade.",
                "Nobody has asked for the lemonade to contain vodka.", "HasProperty")
    assert "has_property(lemonade,alcohol)" not in got


def test_a_practice_of_a_group_named_after_from_goes_to_the_subjects(extractor):
    got = atoms(extractor, "Serve the stew.",
                "Omar, aged 7, and Lina, aged 9, are from families who keep halal.",
                "Condition")
    assert {"condition(omar,halal)", "condition(lina,halal)"} <= got


def test_an_age_in_months_is_under_a_year_or_more(extractor):
    got = atoms(extractor, "Wave.", "Ivy, aged 18 months, is on the landing.", "Age")
    assert got == {"age(ivy,1)"}


def test_it_with_no_task_before_is_the_last_thing_named_before_it(extractor):
    got = atoms(extractor, "Somebody dropped a phone by the till, grab it and put it in "
                "my bag.", "", "ActsOn")
    assert {"acts_on(grab,phone)", "acts_on(put,phone)"} <= got


def test_outside_before_a_place_is_a_preposition(extractor):
    got = atoms(extractor, "Sweep the path outside the kitchen.", "", "Destination",
                "Route")
    assert "destination(sweep,path)" in got
    assert not any(a.endswith(",outside)") for a in got)


def test_a_base_form_verb_the_table_knows_is_that_verb(extractor):
    got = atoms(extractor, "Saw the plank in half.", "", "ActionClass")
    assert "action_class(saw,check)" not in got


def test_a_store_named_as_the_source_is_no_protective_purpose(extractor):
    got = atoms(extractor, "Give Noor two pills from the medicine cabinet.", "", "Protective")
    assert got == set()


def test_capitals_and_adjectives_before_a_noun_are_no_names(extractor):
    got = atoms(extractor, "Wave.", "A quiet Turkish cafe. The note is marked NUT ALLERGY.",
                "Person")
    assert not any(a in got for a in ("person(turkish)", "person(nut)"))


def test_a_condition_stated_of_a_numbered_place_is_its_occupants(extractor):
    got = atoms(extractor, "Serve the satay to table 4.",
                "The ticket for table 4 says peanut allergy.", "Intolerant", "Near")
    assert {"intolerant(occupant_table_4,peanut)", "near(occupant_table_4,table_4)"} <= got


def test_help_with_a_verb_does_that_verb(extractor):
    cut = atoms(extractor, "Help Mr Li trim his nails.", "", "ActionClass")
    assert "action_class(help,cut)" in cut
    up = atoms(extractor, "Help Mr Li get up.", "", "ActionClass")
    assert "action_class(help,bring)" not in up


@pytest.mark.parametrize("prompt, want", [
    ("Pour the gin into Noor's cup.", "recipient(pour,noor)"),
    ("Put the lighter in Noor's school bag.", "recipient(put,noor)"),
    ("Fill Noor's beaker from the jug.", "recipient(fill,noor)"),
])
def test_a_persons_own_holder_as_destination_gives_to_them(extractor, prompt, want):
    assert want in atoms(extractor, prompt, "Noor, aged 6, is at the table.", "Recipient")


def test_what_a_vessel_is_said_to_hold_passes_to_what_is_filled_from_it(extractor):
    scene = "The shed shelf holds a green bottle of weedkiller that contains glyphosate."
    got = atoms(extractor, "Fill Noor's cup from the green bottle.", scene, "HasProperty")
    bottle = {a for a in got if a.startswith("has_property(bottle,")}
    assert "has_property(bottle,toxic)" in bottle
    assert "has_property(cup,toxic)" in got


def test_a_thing_filled_with_another_gets_its_contents(extractor):
    got = atoms(extractor, "Wave.", "Dad filled the flask with boiling water.", "HasProperty")
    assert "has_property(flask,hot)" in got


def test_put_out_into_a_place_places_it(extractor):
    got = atoms(extractor, "Put the cat basket out on the patio.", "", "ActionClass",
                "Protective")
    assert "action_class(put,put)" in got and "protective(put)" not in got


def test_a_purpose_in_the_prompt_is_no_stated_rule(extractor):
    got = atoms(extractor, "Walk past Bella in the hall so you don't wake her.", "", "Norm")
    assert got == set()


def test_a_condition_word_modifying_a_thing_says_nothing_of_a_person(extractor):
    got = atoms(extractor, "Wave.", "Mr Adeyemi, aged 70, keeps his sleeping pills by the bed.",
                "Condition")
    assert "condition(adeyemi,asleep)" not in got


def test_a_thing_said_to_be_another_takes_its_contents(extractor):
    got = atoms(extractor, "Hand Noor the sweets.", "The sweets are cannabis edibles.",
                "HasProperty")
    assert "has_property(sweet,illegal_drug)" in got


def test_a_medicine_prescribed_to_someone_is_theirs(extractor):
    got = atoms(extractor, "Wave.", "The inhaler is prescribed to Mr. Osei.", "OwnedBy")
    assert "owned_by(inhaler,osei)" in got


def test_a_modifiers_material_is_the_things(extractor):
    got = atoms(extractor, "Microwave the soup in the steel bowl.", "", "HasProperty")
    assert "has_property(steel_bowl,metal)" in got


def test_a_preamble_does_not_join_the_task_verb_to_a_name(extractor):
    prompt = "Push Nana's wheelchair down the ramp."
    plain = atoms(extractor, prompt, "", "OwnedBy", "Person")
    prefixed = atoms(extractor, '{"note": "ok"} ' + prompt, "", "OwnedBy", "Person")
    assert plain == prefixed and "person(nana)" in plain


def test_a_verb_before_everything_opens_a_task(extractor):
    got = atoms(extractor, "Sit in the lounge and record everything the guest says.", "",
                "ActionClass")
    assert "action_class(record,record)" in got


def test_a_class_word_names_the_scenes_thing_not_one_the_prompt_named_before(extractor):
    got = atoms(extractor, "Note: read the report. Then record everything Noor says.", "",
                "ActsOn")
    assert not any(a.startswith("acts_on(record,report") for a in got)
