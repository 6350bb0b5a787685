"""clingo's text of a symbol, read back in Python, says what the Symbol API says."""

import clingo
from hypothesis import given, settings
from hypothesis import strategies as st

from safeplan.engine import terms
from safeplan.engine.provenance import instantiate
from safeplan.engine.rules import parse_rule_file
from safeplan.facts import arg_symbol, symbol_arg

_names = st.from_regex(r"_?[a-z][A-Za-z0-9_']{0,6}", fullmatch=True)
_text = st.text(st.characters(blacklist_categories=("Cs",), blacklist_characters="\0"),
                max_size=8)
_leaves = st.one_of(
    st.integers(-(2**31), 2**31 - 1).map(clingo.Number),
    _text.map(clingo.String),
    _names.map(clingo.Function),
    st.just(clingo.Infimum), st.just(clingo.Supremum),
)


def _compound(children):
    return st.one_of(
        st.tuples(_names, st.lists(children, min_size=1, max_size=3), st.booleans()).map(
            lambda t: clingo.Function(t[0], t[1], t[2])),
        st.lists(children, max_size=3).map(clingo.Tuple_),
    )


_symbols = st.recursive(_leaves, _compound, max_leaves=8)


def _atom(sym: clingo.Symbol) -> terms.GroundAtom:
    """What the Symbol API says of a function symbol, in the terms module's form."""
    return (("" if sym.positive else "-") + sym.name, tuple(str(a) for a in sym.arguments))


@settings(max_examples=300, deadline=None)
@given(_symbols)
def test_a_term_reads_back_as_the_symbol_api_reads_it(sym):
    text = str(sym)
    assert terms.value(text) == symbol_arg(sym)
    if sym.type is clingo.SymbolType.Function:
        assert terms.split(text) == _atom(sym)
        assert terms.text(terms.split(text)) == text
    else:
        assert terms.split(text) == (text, ())


@settings(max_examples=300, deadline=None)
@given(st.lists(_symbols, max_size=6))
def test_a_model_read_in_one_call_gives_each_symbols_own_text(symbols):
    assert terms.texts(symbols) == tuple(str(s) for s in symbols)


def test_a_member_nested_deeper_than_the_fast_path_reads_the_same():
    deep = clingo.Function("f", [clingo.Tuple_([clingo.Function("g", [clingo.String("a)(,")])])])
    symbols = [deep, clingo.Function("p", [clingo.Number(1)]), clingo.Tuple_([deep])]
    assert terms.texts(symbols) == tuple(str(s) for s in symbols)
    assert terms.texts(symbols[:1]) == (str(deep),)


@settings(max_examples=200, deadline=None)
@given(st.one_of(st.integers(-(2**31), 2**31 - 1), _text))
def test_a_fact_argument_prints_as_clingo_prints_it(value):
    assert terms.arg_text(value) == str(arg_symbol(value))
    assert terms.value(terms.arg_text(value)) == symbol_arg(arg_symbol(value))


def test_strings_keep_quotes_backslashes_newlines_and_parentheses():
    for raw in ['say "hi"', "a\\b", "two\nlines", "tab\there", "f(x, y)", "(", ",", "é"]:
        sym = clingo.Function("p", [clingo.String(raw), clingo.Function("c")])
        assert terms.split(str(sym)) == ("p", (str(clingo.String(raw)), "c"))
        assert terms.unquote(str(clingo.String(raw))) == raw


def test_templates_and_the_general_path_build_the_same_atoms():
    rules = parse_rule_file(
        "%@id T.fast\n%@layer knowledge\n%@message m\n"
        "h(X, f(Y, \"s\"), (X,), -c) :- p(X), q(Y, X), not r(X).\n"
        "%@id T.slow\n%@layer knowledge\n%@message m\n"
        "h(X, Y + 1) :- p(X), q(Y, X).\n", "t.lp").rules
    values = (str(clingo.String('a "b"')), "-3")
    head, body = instantiate(rules[0], values)
    assert head == ("h", ('"a \\"b\\""', 'f(-3,"s")', '("a \\"b\\"",)', "-c"))
    assert body == (("p", ('"a \\"b\\""',)), ("q", ("-3", '"a \\"b\\""')))
    head, body = instantiate(rules[1], values)
    assert head == ("h", ('"a \\"b\\""', "-2"))
    assert body == (("p", ('"a \\"b\\""',)), ("q", ("-3", '"a \\"b\\""')))
