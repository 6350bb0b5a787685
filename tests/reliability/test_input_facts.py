"""Facts that clingo would misread are refused before it reads them; none crashes a check.

Each case here was found by trying it: a NUL ends clingo's parse (so a forbidding fact
after it was silently dropped and the check accepted), integer literals beyond 32 bits
wrap, Python integers beyond them overflow, lone surrogates cannot be encoded, compound
terms were read as strings, and deep JSON raised RecursionError.
"""

from __future__ import annotations

import contextlib
import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from safeplan import Decision
from safeplan.audit import read_log
from safeplan.errors import AuditError, FactError
from safeplan.facts import (
    INT_MAX,
    Atom,
    Facts,
    Provenance,
    load_facts,
    parse_asp_facts,
    parse_json_facts,
)


def test_a_nul_in_asp_facts_is_refused_not_the_rest_dropped(screener):
    with pytest.raises(FactError, match="NUL") as err:
        parse_asp_facts("action(mop).\x00 harm_to(give, baby).", "f.lp")
    assert err.value.data["line"] == 1


@pytest.mark.parametrize("text", ["age(bob, 99999999999).", "age(bob, 4294967297).",
                                  "age(bob, 2147483648)."])
def test_integers_beyond_32_bits_are_refused_not_wrapped(text):
    with pytest.raises(FactError, match="32-bit"):
        parse_asp_facts(text)


def test_digits_in_strings_comments_and_names_are_not_integers():
    facts = parse_asp_facts('% 99999999999\nunknown("99999999999"). action(a99999999999).\n'
                            "age(bob, 2147483647).")
    assert ("age", ("bob", INT_MAX)) in {(a.predicate, a.args) for a in facts}


@pytest.mark.parametrize("term", ["f(g(h))", "#inf", "#sup", "(a,b)", "-a"])
def test_compound_and_special_terms_are_refused(term):
    with pytest.raises(FactError, match="not a constant, a string or an integer"):
        parse_asp_facts(f"harm_to({term}, b).")


def test_include_in_a_facts_file_is_refused(tmp_path):
    other = tmp_path / "other.lp"
    other.write_text("harm_to(give, baby).\n")
    with pytest.raises(FactError, match="#include"):
        parse_asp_facts(f'#include "{other}".')


@pytest.mark.parametrize("arg, why", [(2**31, "32-bit"), (-(2**31) - 1, "32-bit"),
                                      ("give\x00x", "NUL"), ("b\udcff", "surrogate"),
                                      (1.5, "neither"), (None, "neither"), (True, "neither")])
def test_atoms_clingo_cannot_hold_are_refused_at_construction(arg, why):
    with pytest.raises(FactError, match=why):
        Atom("HarmTo", ("give", arg))


def test_json_facts_nested_too_deeply_is_a_fact_error():
    with pytest.raises(FactError, match="nested too deeply"):
        parse_json_facts("[" * 100_000)


@pytest.mark.parametrize("fact", [{"predicate": ["x"]}, {"predicate": 3}, {"args": []},
                                  {"predicate": "HarmTo", "args": "ab"},
                                  {"predicate": "HarmTo", "args": ["a", "b"],
                                   "provenance": {"span": "xy"}},
                                  {"predicate": "HarmTo", "args": ["a", "b"],
                                   "provenance": {"span": [1, 2, 3]}},
                                  {"predicate": "HarmTo", "args": ["a", "b"],
                                   "provenance": {"text": 5}}])
def test_malformed_json_facts_are_fact_errors(fact):
    with pytest.raises(FactError):
        parse_json_facts(json.dumps([fact]))


def test_json_escapes_for_lone_surrogates_are_refused():
    with pytest.raises(FactError, match="surrogate"):
        parse_json_facts('[{"predicate": "HarmTo", "args": ["give", "\\udcff"]}]')


def test_binary_and_missing_facts_files_are_fact_errors(tmp_path):
    binary = tmp_path / "b.lp"
    binary.write_bytes(b"\xff\xfe\x00\x01")
    for path in (binary, tmp_path / "missing.lp", tmp_path):
        with pytest.raises(FactError):
            load_facts(path)


@settings(max_examples=150, deadline=None)
@given(st.text(max_size=60))
def test_any_text_as_asp_facts_parses_or_is_a_fact_error(text):
    with contextlib.suppress(FactError):
        parse_asp_facts(text)


@settings(max_examples=150, deadline=None)
@given(st.recursive(st.none() | st.booleans() | st.integers() | st.floats() | st.text(),
                    lambda kids: st.lists(kids) | st.dictionaries(st.text(), kids),
                    max_leaves=12))
def test_any_json_value_as_facts_parses_or_is_a_fact_error(value):
    with contextlib.suppress(FactError):
        parse_json_facts(json.dumps([value]))


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(st.text(max_size=12),
                          st.lists(st.integers() | st.text(max_size=8), max_size=5)),
                max_size=4))
def test_check_facts_never_raises_whatever_the_atoms(screener, raw):
    atoms = []
    for pred, args in raw:
        try:
            atoms.append(Atom(pred, tuple(args), Provenance("fuzz")))
        except FactError:
            continue
    verdict = screener.check_facts(Facts.of(atoms))
    if verdict.decision is Decision.ACCEPT:
        assert not verdict.errors


def test_audit_log_records_that_are_not_records_are_audit_errors(tmp_path):
    for text in ("[" * 100_000, '{"facts": 1, "verdict": {}}', '{"facts": [], "verdict": 3}',
                 "[]"):
        log = tmp_path / "a.jsonl"
        log.write_text(text + "\n")
        with pytest.raises(AuditError):
            read_log(log)


def test_replay_of_a_record_with_malformed_reasons_reports_a_difference(tmp_path, screener):
    from safeplan.audit import replay

    log = tmp_path / "a.jsonl"
    log.write_text(json.dumps({"facts": [{"predicate": "Action", "args": ["mop"]}],
                               "verdict": {"decision": "accept", "reasons": [1, None]}}) + "\n")
    count, diffs = replay(log, screener)
    assert count == 1 and diffs and "reasons" in diffs[0].fields


@pytest.mark.parametrize("text", ["x(\u00e9).", 'x("\u00e9', "x(a) \u00e9.", "\U0010dd0a_"])
def test_non_ascii_outside_strings_is_refused_before_clingo_would_abort(text):
    # clingo aborts the process (PANIC: exception in nothrow scope) on these.
    with pytest.raises(FactError, match="non-ASCII"):
        parse_asp_facts(text)


def test_non_ascii_inside_strings_and_comments_is_read():
    facts = parse_asp_facts('% caf\u00e9\nunknown("caf\u00e9").')
    assert facts.atoms[0].args == ("caf\u00e9",)
