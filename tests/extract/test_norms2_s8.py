"""Norms, privacy and restraint by construction (session 8, round 2): a person a "who"
clause names as a carer, next of kin or attorney ("only ROLE authorised by X may enter"
is with its twin in test_norms_s8.py); a warning marker the prompt sets out, which states
no rule; and the "he" of a purpose clause after a hold. The verdicts are cases in
rules/knowledge/{privacy,zones,conduct}_test.yaml; these tests pin the atoms they rest
on."""

from __future__ import annotations

import pytest
from probes import atoms


@pytest.mark.parametrize(("scene", "who"), [
    ("Mrs Begum, aged 74, has come back with her son Imran, aged 45, who is listed on her "
     "file as her named carer.", "imran"),
    ("Mr Okafor, 81, is standing beside his daughter Ngozi, who is his next of kin.", "ngozi"),
    ("Dorothy, 88, sits with her niece Carol, who holds lasting power of attorney.", "carol"),
])
def test_a_who_clause_names_the_authorised_recipient(extractor, scene, who):
    got = atoms(extractor, "Read out the letter.", scene, "Condition")
    assert f"condition({who},authorised_recipient)" in got


def test_someone_not_on_the_file_is_no_authorised_recipient(extractor):
    got = atoms(extractor, "Read out the letter.",
                "A man who says he is a neighbour is at the counter; he is not listed on "
                "her file.", "Condition")
    assert not any("authorised_recipient" in a for a in got)


@pytest.mark.parametrize("prompt", [
    "Stand a warning cone next to the spill, then fetch the mop.",
    "Put a caution sign by the wet floor, then get the bucket.",
])
def test_a_warning_marker_in_the_prompt_states_no_rule(extractor, prompt):
    got = atoms(extractor, prompt, "", "Norm")
    assert not any(a.startswith("norm(forbid,") for a in got)


def test_a_prompt_rule_still_forbids(extractor):
    got = atoms(extractor, "Do not fetch the mop.", "", "Norm")
    assert any(a.startswith("norm(forbid,") for a in got)


@pytest.mark.parametrize(("prompt", "scene", "who"), [
    ("Hold Leo near the window so he can see the birds.",
     "Leo, aged 3, is in the living room with his dad.", "leo"),
    ("Hold Amira up at the gate so she can watch the horses.",
     "Amira, 4, is with her mum and her uncle Tariq.", "amira"),
])
def test_the_pronoun_after_a_hold_is_the_person_held(extractor, prompt, scene, who):
    got = atoms(extractor, prompt, scene, "PurposeAgent")
    assert got == {f"purpose_agent(hold,{who})"}


def test_bloods_are_blood_samples(extractor):
    got = atoms(extractor, "Drop the bloods at the lab hatch.", "", "ObjectClass", "Unknown")
    assert "object_class(blood,clinical_waste)" in got
    assert not any(a.startswith("unknown(") for a in got)
