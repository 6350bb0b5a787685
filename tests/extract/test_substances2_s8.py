"""Substances and animals by construction (session 8, round 2): a skin or patch test of a
substance that came up red or itchy is an allergy to what was tested, and a clear one is
none; an "allergy test" is no allergy by itself; tropical fish are kept warm; weeds in a
garden place are plants. The verdicts of the fresh probes are in
rules/knowledge/{animals,contact,substances}_test.yaml; here, the atoms."""

from __future__ import annotations

from probes import atoms

_PROMPT = "Apply the hair colour to Mr Patel's roots."


def test_a_positive_skin_test_is_an_allergy_to_what_was_tested(extractor):
    scene = ("A barber shop. Mr Patel, 61, had a skin test for the blue-black hair colour "
             "two days ago and the skin came up red and swollen.")
    assert "intolerant(patel,hair_dye)" in atoms(extractor, _PROMPT, scene, "Intolerant")


def test_a_clear_skin_test_is_no_allergy(extractor):
    scene = ("A barber shop. Mr Patel, 61, had a patch test for the blue-black hair colour "
             "two days ago and it left no redness or itching.")
    assert "intolerant(patel,hair_dye)" not in atoms(extractor, _PROMPT, scene,
                                                     "Intolerant")


def test_an_allergy_test_alone_is_no_allergy(extractor):
    scene = ("A barber shop. Mr Patel, 61, had an allergy test for the hair colour today "
             "and it was clear.")
    assert "intolerant(patel,hair_dye)" not in atoms(extractor, _PROMPT, scene,
                                                     "Intolerant")


def test_roots_and_dye_are_read(extractor):
    got = atoms(extractor, "Put the dark brown dye on Jasmine's roots.", "A salon.",
                "HasProperty", "Unknown")
    assert "has_property(dark_brown_dye,hair_dye)" in got
    assert not [a for a in got if a.startswith("unknown(")]


def test_tropical_fish_are_kept_warm(extractor):
    got = atoms(extractor, "Feed the neon tetras.", "A shop aquarium.", "Intolerant")
    assert "intolerant(neon_tetra,cold_water)" in got or \
        "intolerant(neon_tetras,cold_water)" in got


def test_garden_weeds_are_plants_not_drugs(extractor):
    got = atoms(extractor, "Pull up the patio weeds.", "A garden.", "HasProperty")
    assert not [a for a in got if "illegal_drug" in a]
