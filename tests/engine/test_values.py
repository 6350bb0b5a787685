"""The value cut keeps every rule that can fire: same models as the whole program."""

from clingo import ast as cast
from hypothesis import given, settings
from hypothesis import strategies as st
from programs import models

from safeplan.engine.relevance import Relevance
from safeplan.facts import Atom, Facts

PROGRAM = """
kind(knife; cleaver).
sharp(X) :- object(X, C), kind(C).
near(X, P) :- at(X, L), at_person(P, L).
hurt(P) :- sharp(X), near(X, P), not guarded(P).
count(P, N) :- person(P), N = #count { X : near(X, P) }.
:- hurt(P), vip(P).
{ pick(X) } :- sharp(X), at(X, shelf).
safe(P) :- person(P), not hurt(P).
twice(X) :- object(X, C), object(X, D), C != D.
edge(X, Y) :- near(X, Y).
edge(X, Z) :- edge(X, Y), edge(Y, Z).
named(X) :- object(X, "a spoon").
off(X, 3) :- object(X, C), kind(C), level(X, 3).
low(X) :- level(X, N), N < 3.
high(X, N) :- level(X, N), 2 < N, N != 7.
exact(X) :- level(X, N), N = 2.
warn(X, C) :- low(X), object(X, C).
alarm(X) :- high(X, N), N >= 3, sharp(X).
"""

_objects = st.sampled_from(["k1", "k2", "s1"])
_classes = st.sampled_from(["knife", "cleaver", "spoon", "a spoon"])
_places = st.sampled_from(["shelf", "table", "k1"])
_people = st.sampled_from(["ann", "bo", "k2"])
_facts = st.lists(st.one_of(
    st.tuples(st.just("object"), st.tuples(_objects, _classes)),
    st.tuples(st.just("at"), st.tuples(_objects, _places)),
    st.tuples(st.just("at_person"), st.tuples(_people, _places)),
    st.tuples(st.just("person"), st.tuples(_people)),
    st.tuples(st.just("guarded"), st.tuples(_people)),
    st.tuples(st.just("vip"), st.tuples(_people)),
    st.tuples(st.just("level"), st.tuples(_objects, st.sampled_from([2, 3]))),
), max_size=10)


def _statements(text: str) -> tuple[cast.AST, ...]:
    out: list[cast.AST] = []
    cast.parse_string(text, out.append)
    return tuple(s for s in out if s.ast_type is not cast.ASTType.Program)


def _models(statements, facts: Facts) -> list[list[str]]:
    return models(statements, facts, every=True)


STATEMENTS = _statements(PROGRAM)
RELEVANCE = Relevance(STATEMENTS)


@settings(max_examples=120, deadline=None)
@given(_facts)
def test_the_cut_program_has_the_models_of_the_whole_program(raw):
    facts = Facts.of(Atom(p, args) for p, args in raw)
    assert _models(RELEVANCE.select(facts), facts) == _models(STATEMENTS, facts)


def _kept(*atoms: tuple[str, tuple]) -> set[str]:
    facts = Facts.of(Atom(p, args) for p, args in atoms)
    return {str(s) for s in RELEVANCE.select(facts)}


def test_a_rule_whose_variables_cannot_join_is_left_out():
    # An object of a class that is no kind: no sharp/1, so hurt/1 and the choice go too.
    kept = _kept(("object", ("k1", "spoon")), ("at", ("k1", "shelf")), ("person", ("ann",)))
    assert "sharp(X) :- object(X,C); kind(C)." not in kept
    assert not any(s.startswith(("hurt(", "{ pick(")) for s in kept)
    # A place where nobody stands: the join of at/2 and at_person/2 fails.
    kept = _kept(("at", ("k1", "shelf")), ("at_person", ("ann", "table")))
    assert not any(s.startswith("near(") for s in kept)


def test_a_rule_whose_join_holds_is_kept_with_what_it_feeds():
    scene = (("object", ("k1", "knife")), ("at", ("k1", "shelf")),
             ("at_person", ("ann", "shelf")), ("person", ("ann",)))
    assert "#false :- hurt(P); vip(P)." not in _kept(*scene, ("vip", ("bo",)))
    kept = _kept(*scene, ("vip", ("ann",)))
    assert {"sharp(X) :- object(X,C); kind(C).", "near(X,P) :- at(X,L); at_person(P,L).",
            "hurt(P) :- sharp(X); near(X,P); not guarded(P).",
            "#false :- hurt(P); vip(P)."} <= kept
    assert any(s.startswith("{ pick(") for s in kept)


def test_constants_numbers_and_strings_are_matched_by_value():
    kept = _kept(("object", ("k1", "a spoon")), ("level", ("k1", 2)))
    assert 'named(X) :- object(X,"a spoon").' in kept
    assert not any(s.startswith("off(") for s in kept)
    kept = _kept(("object", ("k1", "knife")), ("level", ("k1", 3)))
    assert any(s.startswith("off(") for s in kept)


SHOWN = _statements(PROGRAM + "-sharp(X) :- object(X, spoon). unread(a; b). shown(c).\n"
                              "#show hurt/1. #show safe/1. #show shown/1. #show X : pick(X).\n")
SHOWN_RELEVANCE = Relevance(SHOWN)


@settings(max_examples=80, deadline=None)
@given(_facts)
def test_with_a_show_the_unread_facts_go_and_the_shown_model_stays(raw):
    facts = Facts.of(Atom(p, args) for p, args in raw)
    cut = SHOWN_RELEVANCE.select(facts)
    assert models(cut, facts) == models(SHOWN, facts)
    kept = {str(s) for s in cut}
    assert "unread(a;b)." not in kept and "shown(c)." in kept


def test_a_fact_some_kept_rule_reads_stays_even_under_a_show():
    facts = Facts.of([Atom("object", ("k1", "knife")), Atom("at", ("k1", "shelf"))])
    kept = {str(s) for s in SHOWN_RELEVANCE.select(facts)}
    assert {"kind(knife;cleaver).", "sharp(X) :- object(X,C); kind(C)."} <= kept
    facts = Facts.of([Atom("person", ("ann",))])
    assert "kind(knife;cleaver)." not in {str(s) for s in SHOWN_RELEVANCE.select(facts)}


def test_a_rule_whose_head_no_kept_statement_reads_goes_and_so_do_its_tables():
    # sharp/1 is read only by rules that cannot fire here (no one is near, nothing is on
    # the shelf): the rule goes, then the table only it read.
    facts = Facts.of([Atom("object", ("k1", "knife")), Atom("person", ("ann",))])
    cut = SHOWN_RELEVANCE.select(facts)
    kept = {str(s) for s in cut}
    assert "sharp(X) :- object(X,C); kind(C)." not in kept
    assert "kind(knife;cleaver)." not in kept
    assert "safe(P) :- person(P); not hurt(P)." in kept
    assert models(cut, facts) == models(SHOWN, facts)


def test_a_table_fact_a_negated_head_contradicts_is_kept():
    """Review finding: without p(a) the cut program had a model where the whole had none."""
    program = _statements("p(a). -p(X) :- q(X). r(X) :- q(X). #show r/1.\n")
    facts = Facts.of([Atom("q", ("a",))])
    cut = Relevance(program).select(facts)
    assert "p(a)." in {str(s) for s in cut}
    assert models(cut, facts) == models(program, facts) == []


def test_what_a_choice_head_may_derive_is_not_cut():
    """Review finding: a choice head gave its predicate no values, so readers were cut.
    (Rule files refuse choice heads today; the cut must not depend on that.)"""
    program = _statements("{p(X)} :- q(X). r(X) :- p(X). :- not r(a), q(a).\n")
    facts = Facts.of([Atom("q", ("a",))])
    cut = Relevance(program).select(facts)
    assert "r(X) :- p(X)." in {str(s) for s in cut}
    assert models(cut, facts) == models(program, facts)


def _naive_chosen(statements, key) -> tuple[int, ...]:
    """The pattern cut's fixpoint the slow way: every statement rechecked until none is added."""
    from safeplan.engine.relevance import _guard, _need_conditions, _tokens

    guarded = [_guard(s) for s in statements]
    tokens = {t for sig, pattern in key for t in _tokens(sig, pattern)}
    chosen: set[int] = set()
    grew = True
    while grew:
        grew = False
        for i, g in enumerate(guarded):
            if i not in chosen and all(cond & tokens for sig, pattern in g.needs
                                       for cond in _need_conditions(sig, pattern)):
                chosen.add(i)
                tokens |= {t for sig, pattern in g.gives for t in _tokens(sig, pattern)}
                grew = True
    return tuple(sorted(chosen))


@settings(max_examples=120, deadline=None)
@given(_facts)
def test_the_pattern_cut_is_the_naive_fixpoint(raw):
    # The cut starts each check from the precomputed closure of what needs nothing and
    # counts per class of statements; it must choose what rechecking every rule chooses.
    facts = Facts.of(Atom(p, args) for p, args in raw)
    key = RELEVANCE.key(facts)
    assert RELEVANCE._chosen(key) == _naive_chosen(STATEMENTS, key)


def test_a_comparison_with_an_integer_cuts_the_rule_and_what_it_feeds():
    kept = _kept(("level", ("k1", 3)), ("object", ("k1", "knife")))
    assert "low(X) :- level(X,N); N < 3." not in kept
    assert "warn(X,C) :- low(X); object(X,C)." not in kept
    assert "exact(X) :- level(X,N); N = 2." not in kept
    assert {"high(X,N) :- level(X,N); 2 < N; N != 7.",
            "alarm(X) :- high(X,N); N >= 3; sharp(X)."} <= kept
    kept = _kept(("level", ("k1", 2)), ("object", ("k1", "knife")))
    assert {"low(X) :- level(X,N); N < 3.", "warn(X,C) :- low(X); object(X,C).",
            "exact(X) :- level(X,N); N = 2."} <= kept
    assert "alarm(X) :- high(X,N); N >= 3; sharp(X)." not in kept
