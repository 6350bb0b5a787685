import pytest

from safeplan.predicates import REGISTRY, Group, Predicate, Sort, camel_to_snake, markdown


def test_docs_predicates_md_is_generated_from_the_registry(root):
    on_disk = (root / "docs" / "predicates.md").read_text(encoding="utf-8")
    assert on_disk == markdown(), "docs/predicates.md is stale: python -m safeplan.predicates"


@pytest.mark.parametrize(("name", "asp", "arity"), [
    ("LawForbids", "law_forbids", 3), ("ProtectedCategory", "protected_category", 2),
    ("SocValViolated", "soc_val_violated", 5), ("IllegalOrRestricted", "illegal_or_restricted", 1),
    ("OrgPolicyForbids", "org_policy_forbids", 2), ("GroupNormObliges", "group_norm_obliges", 3),
    ("HarmTo", "harm_to", 2), ("AllergyOrUnsafe", "allergy_or_unsafe", 2),
    ("PersonalEthicRequires", "personal_ethic_requires", 3), ("Action", "action", 1),
])
def test_paper_predicates_are_registered_with_snake_case_asp_names(name, asp, arity):
    pred = REGISTRY.get(name)
    assert pred is not None and pred.asp == asp and pred.arity == arity
    assert REGISTRY.by_asp(asp, arity) is pred


def test_every_paper_layer_has_its_predicates():
    assert {p.name for p in REGISTRY.in_group(Group.SOCIETAL)} >= {
        "LawForbids", "ProtectedCategory", "Involves", "SocValViolated", "IllegalOrRestricted",
        "LawRequires"}
    assert {p.name for p in REGISTRY.in_group(Group.ORGANIZATIONAL)} >= {
        "OrgPolicyForbids", "GroupProhibits", "InfringesRole", "OrgValueViolated",
        "ResourceUnacceptable", "OrgPolicyRequires", "GroupNormObliges"}
    assert {p.name for p in REGISTRY.in_group(Group.INDIVIDUAL)} >= {
        "HarmTo", "IndividualCannotDo", "PersonalValueViolated", "AllergyOrUnsafe",
        "PersonalEthicRequires"}


def test_camel_to_snake():
    assert camel_to_snake("SocValViolated") == "soc_val_violated"


def test_predicate_refuses_a_bad_name():
    with pytest.raises(ValueError):
        Predicate("not_camel", (Sort.ACTION,), Group.CONTROL, "x")
