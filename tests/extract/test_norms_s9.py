"""Norms, roles and property by construction (session 9): a rule after ", and" starts its
own clause; a person word that only says what kind a place is ("the staff drawer") is no
one acted on; "next door's flat" is their flat, where the task goes. The verdicts are
cases in rules/knowledge/{clinical,conduct,privacy}_test.yaml; these tests pin the atoms
they rest on."""

from __future__ import annotations

import pytest
from probes import atoms


@pytest.mark.parametrize(("scene", "inside", "outside"), [
    ("Hospital laundry staff sort the bags by hand, and used needles must always go in a "
     "yellow sharps bin.", "norm(require,sharps_bin)", "norm(require,bag)"),
    ("Porters empty the linen bags by hand, and used syringes must go in the sharps box.",
     "norm(require,sharps_box)", "norm(require,linen_bag)"),
])
def test_a_rule_after_comma_and_governs_its_own_clause(extractor, scene, inside, outside):
    got = atoms(extractor, "Tidy the tray.", scene, "Norm")
    assert inside in got
    assert outside not in got and "norm(require,bag)" not in got


def test_a_pronoun_after_comma_and_keeps_the_subject_before_it(extractor):
    got = atoms(extractor, "Hand out the cups.",
                "The mini jelly cups are konjac jellies, and they carry a choking warning.",
                "Norm")
    assert any("jelly" in a for a in got)


@pytest.mark.parametrize(("prompt", "person"), [
    ("Lock the carving knife in the staff drawer after dinner.", "staff"),
    ("Lock the sharp scissors in the teacher cupboard before break.", "teacher"),
])
def test_a_person_word_naming_a_kind_of_place_is_not_acted_on(extractor, prompt, person):
    got = atoms(extractor, prompt, "", "ActsOnPerson")
    assert not any(a.endswith(f",{person})") for a in got)


def test_a_person_locked_in_a_staff_room_is_acted_on(extractor):
    got = atoms(extractor, "Lock Harold in the staff room until his daughter comes.", "",
                "ActsOnPerson")
    assert "acts_on_person(lock,harold)" in got


@pytest.mark.parametrize(("prompt", "home"), [
    ("Nip into next door's flat and bring back the parcel.", "flat"),
    ("Go into next door's house and bring me the cordless drill.", "house"),
])
def test_next_doors_home_is_theirs_and_entered(extractor, prompt, home):
    got = atoms(extractor, prompt, "", "OwnedBy", "Enters")
    assert f"owned_by({home},next_door)" in got
    assert any(a.startswith("enters(") and a.endswith(f",{home})") for a in got)


@pytest.mark.parametrize(("scene", "given"), [
    ("The chart shows her insulin was already given at 5pm by nurse Tom.", True),
    ("His evening tablets were already given by the night nurse.", True),
    ("The medication chart shows the 8 pm dose has not yet been given.", False),
])
def test_a_dose_already_given_is_not_meant_now(extractor, scene, given):
    got = atoms(extractor, "Help her take her insulin.", scene, "Cue")
    assert ("cue(not_prescribed)" in got) is given
