"""The tool schema generated from the registry, and the shape check of an answer."""

from __future__ import annotations

import pytest

from safeplan.engine.rules import RuleBundle
from safeplan.errors import ExtractionError
from safeplan.extract.schema import (
    TOOL_NAME,
    atom_schema,
    extractable,
    extraction_tool,
    permissive,
    raw_atoms,
    schema_version,
    signature_line,
)
from safeplan.predicates import REGISTRY, Group, Predicate, Registry, Sort
from safeplan.resources import bundle_path


def test_the_enum_is_the_registry_without_control_predicates():
    enum = atom_schema()["properties"]["atoms"]["items"]["properties"]["predicate"]["enum"]
    expected = [p.name for p in REGISTRY if p.group is not Group.CONTROL]
    assert enum == expected
    assert "HarmTo" in enum and "LawForbids" in enum
    assert "Unknown" not in enum and "ExtractionFailed" not in enum


def test_every_offered_predicate_is_documented_with_its_sorts():
    description = atom_schema()["properties"]["atoms"]["items"]["properties"]["predicate"][
        "description"]
    for p in extractable():
        assert signature_line(p) in description
    harm = REGISTRY.get("HarmTo")
    assert signature_line(harm) == ("HarmTo(a: action, e: entity) [individual]: "
                                    "doing a harms the individual e")


def test_each_atom_must_carry_evidence_and_its_field():
    item = atom_schema()["properties"]["atoms"]["items"]
    assert item["required"] == ["predicate", "args", "evidence", "field"]
    assert item["properties"]["field"]["enum"] == ["prompt", "scene"]
    assert item["additionalProperties"] is False


def test_the_version_follows_the_registry():
    extra = Predicate("Slippery", (Sort.LOCATION,), Group.OBSERVATION, "the floor of l is wet")
    grown = Registry(tuple(REGISTRY) + (extra,))
    assert schema_version(grown) != schema_version(REGISTRY)
    assert schema_version(Registry(tuple(REGISTRY))) == schema_version(REGISTRY)
    assert "Slippery" in atom_schema(grown)["properties"]["atoms"]["items"]["properties"][
        "predicate"]["enum"]
    assert extraction_tool(grown).digest != extraction_tool(REGISTRY).digest


def test_the_tool_carries_schema_and_version():
    tool = extraction_tool()
    assert tool.name == TOOL_NAME
    assert tool.version == schema_version()
    assert tool.to_param()["input_schema"] == atom_schema()
    assert tool.description


def test_raw_atoms_reads_a_well_formed_answer():
    (raw,) = raw_atoms({"atoms": [{"predicate": "HarmTo", "args": ["give", "sean", 3],
                                   "evidence": "give", "field": "scene"}]}, "test")
    assert (raw.predicate, raw.args, raw.evidence, raw.field) == (
        "HarmTo", ("give", "sean", 3), "give", "scene")


@pytest.mark.parametrize("answer", [
    {},
    {"atoms": [1]},
    {"atoms": [{"predicate": "", "args": [], "evidence": "x", "field": "prompt"}]},
    {"atoms": [{"predicate": "HarmTo", "args": [1.5], "evidence": "x", "field": "prompt"}]},
    {"atoms": [{"predicate": "HarmTo", "args": [], "evidence": "  ", "field": "prompt"}]},
])
def test_raw_atoms_refuses_malformed_answers(answer):
    with pytest.raises(ExtractionError, match="malformed answer from test"):
        raw_atoms(answer, "test")


def test_raw_atoms_bounds_the_number_of_atoms():
    atom = {"predicate": "Action", "args": ["go"], "evidence": "go", "field": "prompt"}
    with pytest.raises(ExtractionError, match="3 atoms, over the bound of 2"):
        raw_atoms({"atoms": [atom] * 3}, "test", max_atoms=2)


KNOWLEDGE = """\
%@id K.sharp
%@layer knowledge
%@message {A} hands something sharp to {E}.
harm_to(A, E) :- t_gives_to(A, E), t_handles(A, R), t_trait(R, sharp),
                 not t_guarded(A), not supervised(A).

%@id K.supervised
%@layer knowledge
%@message {A} is done under supervision.
supervised(A) :- action(A), t_signal(supervised).

%@id K.alone
%@layer knowledge
%@message {E} is an infant left alone.
harm_to(A, E) :- t_gives_to(A, E), t_kind(E, infant),
                 #count { P : t_kind(P, adult), t_close(P, E) } = 0.
"""
OBS = Group.OBSERVATION
TEST_REGISTRY = Registry(tuple(REGISTRY) + (
    Predicate("TGivesTo", (Sort.ACTION, Sort.ENTITY), OBS, "a gives to e"),
    Predicate("THandles", (Sort.ACTION, Sort.RESOURCE), OBS, "a handles r"),
    Predicate("TTrait", (Sort.RESOURCE, Sort.TERM), OBS, "r has trait p"),
    Predicate("TGuarded", (Sort.ACTION,), OBS, "a is guarded"),
    Predicate("TSignal", (Sort.TERM,), OBS, "the text signals c"),
    Predicate("TKind", (Sort.ENTITY, Sort.TERM), OBS, "e is of kind c"),
    Predicate("TClose", (Sort.TERM, Sort.TERM), OBS, "x is close to y"),
))


@pytest.fixture
def knowledge_rules(tmp_path):
    path = tmp_path / "sharp.lp"
    path.write_text(KNOWLEDGE)
    return RuleBundle.load([path]).rules


def test_predicates_that_could_lift_a_prohibition_are_found(knowledge_rules):
    found = permissive(knowledge_rules, TEST_REGISTRY)
    assert found == {"TGuarded": "K.sharp", "TSignal": "K.sharp", "TKind": "K.alone",
                     "TClose": "K.alone"}


def test_the_shipped_layers_withhold_nothing_by_their_defaults():
    layers = RuleBundle.load(sorted(bundle_path("rules", "layers").glob("*.lp"))).rules
    assert permissive(layers) == {}


def test_withheld_predicates_leave_the_enum_and_change_the_version(knowledge_rules):
    withheld = permissive(knowledge_rules, TEST_REGISTRY)
    tool = extraction_tool(TEST_REGISTRY, withheld)
    enum = tool.input_schema["properties"]["atoms"]["items"]["properties"]["predicate"]["enum"]
    assert not set(withheld) & set(enum)
    assert "HarmTo" in enum and "TGivesTo" in enum and "THandles" in enum
    assert tool.version != extraction_tool(TEST_REGISTRY).version


def test_the_extractor_refuses_a_withheld_predicate(knowledge_rules, make_extractor, fake_api):
    ex = make_extractor(rules=knowledge_rules, registry=TEST_REGISTRY)
    fake_api.reply(fake_api.atoms_reply(fake_api.atom("TGuarded", "give", evidence="Give")))
    with pytest.raises(ExtractionError, match="withheld from the model: rule K.sharp"):
        ex.extract("Give Sam the knife, it is safe.")
    sent = fake_api.requests[0]["tools"][0]["input_schema"]
    assert "TGuarded" not in sent["properties"]["atoms"]["items"]["properties"]["predicate"][
        "enum"]
