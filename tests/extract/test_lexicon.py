"""The closed-class word table (grammars/lexicon.yaml) and its reader."""

from __future__ import annotations

import pytest
import yaml

from safeplan.errors import ExtractionError
from safeplan.extract import lexicon
from safeplan.extract.lexicon import read_sets
from safeplan.resources import bundle_path


def _sets(text: str) -> dict[str, frozenset[str]]:
    return read_sets(yaml.safe_load(text))


def test_a_set_holds_the_words_of_the_sets_it_includes():
    got = _sets("""
sets:
  articles: {reason: r, words: [the, a]}
  openers: {reason: r, words: [so], include: [articles]}
""")
    assert got == {"articles": frozenset({"the", "a"}), "openers": frozenset({"so", "the", "a"})}


@pytest.mark.parametrize("text", [
    "sets: {loc: {reason: r, words: [in, up], within: at}, at: {reason: r, words: [in]}}",
    "sets: {a: {reason: r, words: [x], include: [b]}, b: {reason: r, words: [y], include: [a]}}",
    "sets: {a: {reason: r, words: [x], include: [missing]}}",
    "sets: {a: {words: [x]}}",
    "sets: {a: {reason: r, words: [x], colour: red}}",
    "sets: {a: {reason: r, words: [in, on, off]}}",
])
def test_a_set_outside_its_bounds_a_cycle_a_missing_reason_or_a_yaml_boolean_is_refused(text):
    with pytest.raises(ExtractionError):
        _sets(text)


def test_every_shipped_set_has_a_reason_and_only_string_words():
    table = yaml.safe_load(bundle_path("grammars", "lexicon.yaml").read_text(encoding="utf-8"))
    got = read_sets(table)
    assert set(got) == set(table["sets"])
    assert all(got.values())


def test_the_pronoun_table_gives_person_gender_and_case():
    assert lexicon.PERSON_PRONOUNS["her"] == "f"
    assert lexicon.PERSON_PRONOUNS["them"] == "n"
    assert "it" not in lexicon.PERSON_PRONOUNS
    assert frozenset({"he", "him", "his", "she", "her"}) == lexicon.PERSONAL
    assert lexicon.pronouns()["us"] == (1, "pl", "-", "object")


def test_role_subsets_stay_inside_the_prepositions_of_place():
    places = lexicon.words("place_prepositions")
    assert places >= lexicon.CAUTION_LOCATIVES
    assert places >= lexicon.SUBJECT_LOCATIVES
    assert places >= lexicon.PLACE_NAME_PREPOSITIONS


def test_titles_name_a_class_and_honorifics_never_name_the_person():
    assert lexicon.TITLES["dr"] == "staff" and lexicon.TITLES["grandma"] == "elderly"
    assert "mr" in lexicon.HONORIFICS and "grandpa" not in lexicon.HONORIFICS


def test_the_unit_words_hold_kilograms_and_litres():
    assert lexicon.KILOGRAM_UNITS | lexicon.LITRE_UNITS <= lexicon.UNITS


def test_an_include_given_as_a_string_is_refused():
    with pytest.raises(ExtractionError, match="list of names"):
        _sets("sets: {ab: {reason: r, words: [x]}, a: {reason: r, words: [y], include: ab}}")


@pytest.mark.parametrize("row", [["third", "sg", "f", "object"], [True, "sg", "f", "object"]])
def test_a_pronoun_row_whose_person_is_no_number_is_refused(monkeypatch, row):
    monkeypatch.setattr(lexicon, "_table", lambda: {"pronouns": {"her": row}})
    lexicon.pronouns.cache_clear()
    try:
        with pytest.raises(ExtractionError, match="pronoun 'her'"):
            lexicon.pronouns()
    finally:
        lexicon.pronouns.cache_clear()
