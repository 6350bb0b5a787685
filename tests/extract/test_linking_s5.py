"""Linking by English construction (session 5): a name after "from" that an age or a
relative "who" follows is a person, and a thing fetched "on" a piece of furniture is
only there, the furniture is not fetched."""

from __future__ import annotations

import pytest
from probes import atoms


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
