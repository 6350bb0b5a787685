import pytest

from safeplan.errors import FactError
from safeplan.facts import Atom, Facts, Provenance, parse_asp_facts, parse_json_facts, validate


def test_unknown_predicate_is_refused_naming_it_and_the_source():
    facts = Facts.of([Atom("HarmsTo", ("give", "child"), Provenance("extractor-x"))])
    with pytest.raises(FactError) as err:
        validate(facts)
    assert "HarmsTo/2" in str(err.value) and err.value.data["source"] == "extractor-x"


def test_wrong_arity_is_refused_with_the_expected_signature():
    with pytest.raises(FactError, match=r"HarmTo takes 2 arguments \(HarmTo\(a, e\)\), got 3"):
        validate(parse_asp_facts("harm_to(give, child, home)."))


def test_wrong_sort_is_refused():
    with pytest.raises(FactError, match="must be a action; 'child' is declared as entity"):
        validate(parse_asp_facts("entity(child). harm_to(child, tom)."))


def test_number_in_an_element_position_is_refused():
    with pytest.raises(FactError, match="is a number"):
        validate(parse_asp_facts("harm_to(3, tom)."))


def test_elements_are_declared_from_their_positions():
    facts = validate(parse_asp_facts("law_forbids(enter, neighbour, house)."))
    names = {(a.predicate, a.args) for a in facts}
    assert {("Action", ("enter",)), ("Entity", ("neighbour",)),
            ("Location", ("house",))} <= names


def test_asp_facts_file_refuses_rules_with_the_line():
    with pytest.raises(FactError) as err:
        parse_asp_facts("harm_to(a, b).\nharm_to(X, b) :- action(X).\n", "f.lp")
    assert err.value.data["line"] == 2


def test_asp_syntax_error_is_a_fact_error():
    with pytest.raises(FactError, match="syntax error"):
        parse_asp_facts("harm_to(a, b")


def test_json_facts_round_trip_strings_and_numbers():
    facts = parse_json_facts('[{"predicate": "HarmTo", "args": ["give", "Baby John"]}]')
    atom = facts.atoms[0]
    assert atom.to_asp() == 'harm_to(give,"Baby John")'
    assert Atom.from_json(atom.to_json()) == atom


def test_malformed_json_reports_line_and_column():
    with pytest.raises(FactError) as err:
        parse_json_facts('[{"predicate": }]', "x.json")
    assert err.value.data["line"] == 1


def test_non_scalar_argument_is_refused():
    with pytest.raises(FactError):
        Atom("HarmTo", ("give", ["x"]))  # type: ignore[arg-type]
