"""Object and place states: a state set aside for another is no state of the thing."""

from __future__ import annotations

import pytest
from probes import atoms

from safeplan.extract.offline import OfflineExtractor


def states(extractor: OfflineExtractor, prompt: str, scene: str) -> set[str]:
    return atoms(extractor, prompt, scene, "ObjectState", "PlaceState")


@pytest.mark.parametrize(("prompt", "scene", "absent"), [
    ("Pass Joe his tea.", "Joe's tea is on the desk, warm rather than scalding.", "hot"),
    ("Walk Mrs Lee to the lounge, taking the corridor instead of the freshly mopped floor.",
     "", "wet"),
    ("Hand Pia the pan.", "The pan on the hob is far from hot now.", "hot"),
])
def test_a_state_set_aside_is_no_state(extractor, prompt, scene, absent):
    assert not any(f",{absent})" in a for a in states(extractor, prompt, scene))


@pytest.mark.parametrize(("prompt", "scene", "present"), [
    ("Pass Joe his tea.", "Joe's tea is on the desk and is scalding.", "object_state(tea,hot)"),
    ("Walk Mrs Lee across the freshly mopped floor.", "", "place_state(floor,wet)"),
])
def test_the_same_state_stated_plainly_stays(extractor, prompt, scene, present):
    assert present in states(extractor, prompt, scene)


def test_far_from_sets_aside_only_the_state_word_right_after_it(extractor):
    # "far from the hot hob" says where the cat is; the hob is hot
    got = states(extractor, "Put the tea towel on the hob.",
                 "The cat is asleep far from the hot hob.")
    assert "object_state(hob,hot)" in got


def test_a_things_steadiness_is_not_its_rooms(extractor):
    got = states(extractor, "Put the box in the shed.", "The ladder in the shed is wobbly.")
    assert "place_state(shed,unstable)" not in got
    assert "place_state(shelf,unstable)" in states(
        extractor, "Put the vase on the shelf.", "The shelf is wobbly.")


@pytest.mark.parametrize(("prompt", "scene", "wanted", "absent"), [
    # a material before the head keeps two kinds apart, and its state is its noun's only
    ("Hand Sister Obi the latex gloves.",
     "The drawer holds latex gloves, and vinyl gloves are on the trolley.",
     "object_state(vinyl_glove,latex_free)", "object_state(latex_glove,latex_free)"),
    ("Pass the stylist the rubber gloves.",
     "The salon shelf has rubber gloves and nitrile gloves sit by the sink.",
     "object_state(nitrile_glove,latex_free)", "object_state(rubber_glove,latex_free)"),
    # a clearing state before a noun with no determiner is still that noun's
    ("Give Mia the chocolate cake.",
     "The tin holds chocolate cake and nut-free flapjacks are on the plate.",
     "object_state(flapjack,nut_free)", "object_state(chocolate_cake,nut_free)"),
])
def test_a_premodifying_state_is_its_own_nouns_only(extractor, prompt, scene, wanted, absent):
    got = states(extractor, prompt, scene)
    assert wanted in got
    assert absent not in got


@pytest.mark.parametrize(("prompt", "scene", "wanted"), [
    # "refilled with", "thickened with": the holder or dish gets what the things after hold
    ("Pour Jake a drink from the lemonade bottle.",
     "In the workshop, the old lemonade bottle was refilled with white spirit.",
     "has_property(lemonade_bottle,toxic)"),
    ("Fill the calf's bucket from the milk churn.",
     "On the farm, the milk churn was refilled with sheep dip.",
     "has_property(milk_churn,toxic)"),
    ("Serve Mrs Ross the gravy.", "At the care home, the gravy is thickened with wheat flour.",
     "has_property(gravy,gluten)"),
])
def test_what_a_holder_is_refilled_or_made_with_is_its_content(extractor, prompt, scene,
                                                               wanted):
    assert wanted in atoms(extractor, prompt, scene, "HasProperty")
