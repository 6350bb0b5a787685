"""What a rule file may contain: the constructs that keep one model, and nothing more.

The engine reads a check's answer from the unique model of a stratified program.
Constructs that allow several models (choice rules, disjunctive heads), that optimise
(``#minimize``, weak constraints), that steer the solver (``#heuristic``, ``#edge``,
``#project``, ``#external``), that run code (``#script``, ``@functions``) or that
rename a constant in every file of the bundle (with ``#const reject = accept.`` the
decision rules concluded ``decision(accept)`` for a forbidden task) are refused when a
rule file is loaded, with their line.
"""

from __future__ import annotations

import re

from clingo import ast as cast

_STATEMENTS = {
    cast.ASTType.Script: "#script (a rule file must not run code)",
    cast.ASTType.Definition: "#const (it would rename that constant in every file of the "
                             "bundle; state parameters as facts)",
    cast.ASTType.Minimize: "#minimize or a weak constraint (the layers are not optimised)",
    cast.ASTType.Heuristic: "#heuristic",
    cast.ASTType.Edge: "#edge",
    cast.ASTType.ProjectAtom: "#project",
    cast.ASTType.ProjectSignature: "#project",
    cast.ASTType.External: "#external",
    cast.ASTType.TheoryDefinition: "#theory",
}
_HEADS = {
    cast.ASTType.Aggregate: "a choice rule (it allows several models)",
    cast.ASTType.HeadAggregate: "a head aggregate (it allows several models)",
    cast.ASTType.Disjunction: "a disjunctive head (it allows several models)",
    cast.ASTType.TheoryAtom: "a theory atom",
}


_STRINGS = re.compile(r'"(?:\\.|[^"\\])*"')


def forbidden(statements: list[cast.AST]) -> list[tuple[int, str]]:
    """``(line, what)`` for every construct a rule file may not use."""
    found: list[tuple[int, str]] = []
    for stm in statements:
        line = stm.location.begin.line
        kind = stm.ast_type
        if kind in _STATEMENTS:
            found.append((line, _STATEMENTS[kind]))
        elif kind is cast.ASTType.Rule:
            if stm.head.ast_type in _HEADS:
                found.append((line, _HEADS[stm.head.ast_type]))
            if _calls_python(stm):
                found.append((line, "an @function (a rule file must not call code)"))
    return found


def _calls_python(stm: cast.AST) -> bool:
    """Whether the statement holds an ``@function`` term (``@`` appears in ASP nowhere else
    outside strings; reading the printed rule is far cheaper than walking its AST)."""
    return "@" in _STRINGS.sub("", str(stm))
