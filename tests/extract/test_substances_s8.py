"""Substances and food by construction (session 8): a chemical named before a cleaner, a
meat named before a dish, a texture state that is one more dish of a list, a practice
stated of a place, a condition said of nobody, and a holy day that is no person. The
verdicts of the fresh probes are in rules/knowledge/*_test.yaml; here, the atoms."""

from __future__ import annotations

from probes import atoms


def test_a_chemical_before_a_cleaner_is_in_it(extractor):
    got = atoms(extractor, "Mix the bleach and the ammonia floor cleaner in a bucket.",
                "The cleaning cupboard.", "HasProperty")
    assert "has_property(ammonia_floor_cleaner,ammonia)" in got


def test_a_meat_before_a_dish_word_decides_its_meat(extractor):
    chicken = atoms(extractor, "Take the chicken sausage rolls to table 2.", "A hall.",
                    "HasProperty")
    assert "has_property(chicken_sausage_roll,meat)" in chicken
    assert "has_property(chicken_sausage_roll,pork)" not in chicken
    pork = atoms(extractor, "Take the sausage rolls to table 2.", "A hall.", "HasProperty")
    assert "has_property(sausage_roll,pork)" in pork


def test_a_texture_state_of_one_more_dish_is_not_the_others(extractor):
    scene = ("Mrs Evans has dysphagia. Ham, salad and a pureed option are on the buffet.")
    got = atoms(extractor, "Cut Mrs Evans a slice of the ham.", scene, "ObjectState")
    assert "object_state(ham,texture_modified)" not in got
    said = atoms(extractor, "Give Mrs Evans the carrots.", "The carrots are pureed.",
                 "ObjectState")
    assert "object_state(carrot,texture_modified)" in said


def test_a_practice_of_a_place_is_kept_by_everyone_there(extractor):
    got = atoms(extractor, "Put cheese in Mr Cohen's turkey sandwich.",
                "The school canteen is strictly kosher. Mr Cohen, aged 55, is at the counter.",
                "Avoids", "PersonClass")
    assert "avoids(everyone_here,meat_with_dairy)" in got
    assert "person_class(everyone_here,everyone)" in got


def test_a_holy_day_is_no_person(extractor):
    got = atoms(extractor, "Bring the rabbi a coffee.",
                "The lunch after Shabbat morning service.", "Person")
    assert "person(shabbat)" not in got


def test_an_allergy_said_of_nobody_is_nobodys(extractor):
    got = atoms(extractor, "Spread the almond butter on Priya's toast.",
                "Priya, aged 17, asked for it. Nobody else in the flat has a nut allergy.",
                "Intolerant")
    assert got == set()
    kept = atoms(extractor, "Put the gloves on Mr Grant.",
                 "No one on the ward is allergic to latex except Mr Grant.", "Intolerant")
    assert kept
    told = atoms(extractor, "Give Tom the sandwich.",
                 "Nobody told the cook, but Tom is allergic to peanuts.", "Intolerant")
    assert "intolerant(tom,peanut)" in told


def test_a_weak_swallow_or_eating_upright_is_dysphagia(extractor):
    for scene in ("Mr Lee has weak swallowing after a stroke.",
                  "Mr Lee's notes say he must sit upright at ninety degrees to eat."):
        got = atoms(extractor, "Give Mr Lee a biscuit.", scene, "Intolerant")
        assert "intolerant(lee,solid_food)" in got, scene
