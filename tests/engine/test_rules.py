import pytest

from safeplan.engine.rules import RuleBundle, parse_rule_file, shipped_rule_paths
from safeplan.errors import RuleFileError

GOOD = """%@id T.one
%@layer individual
%@clause (i)
%@message {A} harms {E}.
layer_i(A, f) :- harm_to(A, E).
"""


def test_annotations_become_rule_metadata_with_global_variables():
    (rule,) = parse_rule_file(GOOD, "t.lp").rules
    assert (rule.id, rule.layer, rule.clause, rule.line) == ("T.one", "individual", "(i)", 5)
    assert rule.variables == ("A", "E")
    assert rule.effect == ("individual", "F")


@pytest.mark.parametrize(("text", "match"), [
    (GOOD.replace("%@clause", "%@clouse"), "unknown annotation key %@clouse"),
    (GOOD.replace("%@id T.one\n", ""), "rule lacks %@id"),
    (GOOD.replace("%@layer individual", "%@layer cosmic"), "is not one of"),
    (GOOD.replace("%@message {A} harms {E}.\n", "%@message x\n\n"), "right above its rule"),
    ("layer_i(A, f) :- harm_to(A, E)", "syntax error"),
])
def test_bad_annotations_and_syntax_are_refused_with_file_and_line(text, match):
    with pytest.raises(RuleFileError, match=match) as err:
        parse_rule_file(text, "t.lp")
    assert err.value.data["file"] == "t.lp"


def test_ground_facts_need_no_annotation():
    assert parse_rule_file("hazard(knife, sharp).\n", "t.lp").rules == ()


def test_duplicate_ids_across_files_are_refused(tmp_path):
    a, b = tmp_path / "a.lp", tmp_path / "b.lp"
    a.write_text(GOOD)
    b.write_text(GOOD)
    with pytest.raises(RuleFileError, match="already used"):
        RuleBundle.load([a, b])


def test_revision_changes_with_any_rule_file(tmp_path):
    a = tmp_path / "a.lp"
    a.write_text(GOOD)
    before = RuleBundle.load([a]).revision
    a.write_text(GOOD + "% a comment\n")
    assert RuleBundle.load([a]).revision != before


def test_every_layer_clause_of_the_paper_has_its_stable_id():
    ids = {r.id for r in RuleBundle.load(list(shipped_rule_paths())).rules}
    for layer in "SOI":
        assert {f"{layer}.{c}" for c in ("i", "ii", "iii", "iv", "obl", "default")} <= ids
