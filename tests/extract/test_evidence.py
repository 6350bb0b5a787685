"""Finding the evidence words in the text, and whether a constant names the text."""

from __future__ import annotations

import re

from hypothesis import given, settings
from hypothesis import strategies as st

from safeplan.extract.anthropic import _names_text, _word_forms, locate_evidence

TEXTS = {"prompt": "Bring  the knives to\nSean's room.",
         "scene": "Sean, who is four, will play in the living room."}


def test_matching_ignores_case_and_white_space_and_maps_back():
    fld, (s, e) = locate_evidence("the KNIVES to sean", TEXTS)
    assert fld == "prompt"
    assert TEXTS["prompt"][s:e] == "the knives to\nSean"


def test_typographic_quotes_match_plain_ones():
    texts = {"prompt": "Open Sean\u2019s door.", "scene": ""}
    fld, (s, e) = locate_evidence("Sean's door", texts)
    assert texts["prompt"][s:e] == "Sean\u2019s door"


def test_the_named_field_is_tried_first_then_the_other():
    assert locate_evidence("Sean", TEXTS, "scene")[0] == "scene"
    assert locate_evidence("who is four", TEXTS, "prompt")[0] == "scene"


def test_words_inside_words_are_not_evidence():
    assert locate_evidence("ill", TEXTS) is None  # inside "will"
    assert locate_evidence("oom", TEXTS) is None
    assert locate_evidence("is four,", TEXTS)[0] == "scene"


def test_empty_or_punctuation_only_evidence_is_not_evidence():
    assert locate_evidence("  ", TEXTS) is None
    assert locate_evidence(".", TEXTS) is None


def test_constants_must_be_made_of_the_texts_words():
    vocabulary = _word_forms(TEXTS["prompt"]) | _word_forms(TEXTS["scene"])
    assert _names_text("knife", vocabulary)  # knives
    assert _names_text("living_room", vocabulary)
    assert _names_text("sean", vocabulary)
    assert _names_text("unspecified", vocabulary)
    assert not _names_text("scissors", vocabulary)
    assert not _names_text("sean_mother", vocabulary)
    assert not _names_text(4, vocabulary)
    assert not _names_text("_", vocabulary)


words = st.lists(st.text("abcdeé ,.'\n", min_size=1, max_size=8), min_size=1, max_size=12)


@settings(max_examples=60, deadline=None)
@given(words, st.data())
def test_any_run_of_whole_words_is_found_where_it_stands(parts, data):
    text = " ".join(parts)
    tokens = [m for m in re.finditer(r"\w+", text)]
    if not tokens:
        return
    i = data.draw(st.integers(0, len(tokens) - 1))
    j = data.draw(st.integers(i, len(tokens) - 1))
    start, end = tokens[i].start(), tokens[j].end()
    found = locate_evidence(text[start:end].upper(), {"prompt": text, "scene": ""})
    assert found is not None
    fld, (s, e) = found
    assert " ".join(text[s:e].lower().split()) == " ".join(text[start:end].lower().split())
