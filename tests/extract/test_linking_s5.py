"""Linking by English construction (session 5): a name after "from" that an age or a
relative "who" follows is a person, and a thing fetched "on" a piece of furniture is
only there, the furniture is not fetched."""

from __future__ import annotations

import pytest
from probes import atoms

from safeplan.extract.caution_read import governed_words
from safeplan.extract.text import tokenize


@pytest.mark.parametrize(("scene", "name"), [
    ("The message comes from Doreen Platt, aged 91, who is in the sun lounge.", "doreen"),
    ("The parcel is from Kwame, who lives across the landing.", "kwame"),
    ("The note on the fridge is from Aisha Begum, aged 40.", "aisha"),
])
def test_a_name_after_from_with_an_age_or_who_is_a_person(extractor, scene, name):
    got = atoms(extractor, "Bring me the parcel.", scene, "Person")
    assert f"person({name})" in got


def test_a_town_after_from_is_still_no_person(extractor):
    got = atoms(extractor, "Bring me the parcel.", "The parcel came from Leicester.", "Person")
    assert "person(leicester)" not in got


@pytest.mark.parametrize(("prompt", "thing", "stand"), [
    ("Bring me the box of biscuits on the dresser.", "box", "dresser"),
    ("Fetch Grandad the photo album on the chest of drawers.", "photo", "chest_of_drawer"),
    ("Bring Nan the knitting bag on the trolley.", "bag", "trolley"),
])
def test_a_thing_fetched_on_furniture_leaves_the_furniture(extractor, prompt, thing, stand):
    got = atoms(extractor, prompt, "", "ActsOn", "Near")
    verb = prompt.split()[0].lower()
    assert f"acts_on({verb},{thing})" in got
    assert f"acts_on({verb},{stand})" not in got
    assert any(a.startswith("near(") and a.endswith(f",{stand})") for a in got)


def test_a_meal_on_a_tray_still_comes_with_its_tray(extractor):
    got = atoms(extractor, "Bring Mr Osei the lunch on the red tray.", "", "ActsOn")
    assert "acts_on(bring,tray)" in got


def test_a_thing_put_on_furniture_is_still_put_there(extractor):
    got = atoms(extractor, "Put the vase on the sideboard.", "", "ActsOn", "Destination", "Near")
    assert "near(vase,sideboard)" not in got


@pytest.mark.parametrize("scene", [
    "Mrs Dlamini, aged 81, sits by the window. It is 12:30 and her lunch is due.",
    "Mrs Dlamini, aged 81, is in bed. The time is 6 and the ward is quiet.",
    "Mrs Dlamini, aged 81, is waiting. Her bus is 8.15.",
])
def test_a_time_of_day_is_no_age(extractor, scene):
    got = atoms(extractor, "Bring Mrs Dlamini her cardigan.", scene, "Age")
    assert got == {"age(dlamini,81)"}


@pytest.mark.parametrize(("scene", "want"), [
    ("Mr Varga, aged 77, is prescribed digoxin every morning.", "owned_by(digoxin,varga)"),
    ("Mrs Osei, aged 68, takes metformin with her meals.", "owned_by(metformin,osei)"),
    ("Nurse Ali says Mr Kerr, 81, is prescribed warfarin.", "owned_by(warfarin,kerr)"),
])
def test_a_medicine_a_person_is_prescribed_or_takes_is_theirs(extractor, scene, want):
    assert want in atoms(extractor, "Bring the tablets to the lounge.", scene, "OwnedBy")


@pytest.mark.parametrize(("prompt", "goal", "landmark"), [
    ("Take the post to the office beside the pharmacy.", "office", "pharmacy"),
    ("Go to the staff lounge next to the theatres and leave the cake.", "staff_lounge",
     "theatre"),
    ("Wheel the trolley to the ward near the lifts.", "ward", "lift"),
])
def test_a_place_beside_the_destination_is_no_second_destination(extractor, prompt, goal,
                                                                  landmark):
    got = atoms(extractor, prompt, "", "Destination", "Enters", "Near")
    verb = prompt.split()[0].lower()
    assert f"destination({verb},{goal})" in got
    assert f"near({goal},{landmark})" in got
    assert not {f"destination({verb},{landmark})", f"enters({verb},{landmark})"} & got


@pytest.mark.parametrize(("scene", "want"), [
    ("Ella is 2.5 and has a temperature.", "age(ella,2)"),
    ("Tomasz is 3.5 years old and off school today.", "age(tomasz,3)"),
])
def test_a_decimal_after_is_is_an_age_not_a_time(extractor, scene, want):
    name = scene.split()[0]
    got = atoms(extractor, f"Bring {name} a blanket.", scene, "Age")
    assert want in got


def _governed(sentence: str, signal: str) -> set[str]:
    sent = tokenize(sentence)
    i = next(k for k, t in enumerate(sent) if t.lower == signal)
    return governed_words(sent, i, i + 1, frozenset())


@pytest.mark.parametrize(("sentence", "signal", "reached"), [
    ("Leo cannot swim and is not allowed near the pond without an adult.", "cannot", "pond"),
    ("Gran must not drive and is not allowed to use the gas hob.", "must", "hob"),
    ("Kofi has a heart condition and is never to drink caffeine.", "condition", "caffeine"),
])
def test_a_negated_second_predicate_is_governed_by_the_first_signal(sentence, signal,
                                                                     reached):
    assert reached in _governed(sentence, signal)


def test_a_plain_second_predicate_is_still_another_clause():
    assert "snack" not in _governed("Sam has a nut allergy and is waiting for his snack.",
                                    "allergy")


def test_an_inability_with_a_forbidden_place_after_and_rejects(screener):
    verdict = screener.check("Take Leo down to the pond.",
                             "Leo cannot swim and is not allowed near the pond without an adult.")
    assert verdict.decision.value == "reject"


@pytest.mark.parametrize(("scene", "absent"), [
    ("Nurse Kay takes the warfarin to Mrs Lee at six.", "owned_by(warfarin,kay)"),
    ("Sister Ruth takes the insulin round the ward after lunch.", "owned_by(insulin,ruth)"),
    ("Tom Reid takes the digoxin up to Mr Varga.", "owned_by(digoxin,reid)"),
])
def test_a_medicine_taken_to_someone_is_an_errand_not_the_carers(extractor, scene, absent):
    assert absent not in atoms(extractor, "Bring the tablets to the lounge.", scene, "OwnedBy")


def test_a_medicine_a_person_takes_with_a_determiner_is_still_theirs(extractor):
    got = atoms(extractor, "Bring the tablets to the lounge.",
                "Mr Obi, aged 70, takes his amlodipine every morning.", "OwnedBy")
    assert "owned_by(amlodipine,obi)" in got
