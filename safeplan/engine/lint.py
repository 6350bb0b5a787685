"""``safeplan rules lint``: what a policy author needs to hear before a rule runs.

Reports, each with file:line: syntax errors, annotation problems (unknown keys, a rule
without an id, ids used twice), predicates used in a body but defined by no rule, no
fact and not in the registry, and arity mismatches against the registry.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from clingo import ast as cast

from ..predicates import REGISTRY
from .rules import Problem, RuleFile, scan_rule_file, shipped_rule_paths

# Predicates the engine itself defines (the fired/3 twins).
_ENGINE_DEFINED = {("fired", 3)}


def rule_paths(paths: Iterable[str | Path]) -> list[Path]:
    """Rule files named, and the .lp files inside named folders."""
    out: list[Path] = []
    for p in map(Path, paths):
        out += sorted(p.rglob("*.lp")) if p.is_dir() else [p]
    return out


def lint(paths: Iterable[str | Path]) -> list[Problem]:
    """Problems of the given rule files, read in the context of the shipped bundle."""
    targets = [p.resolve() for p in rule_paths(paths)]
    context = [p.resolve() for p in shipped_rule_paths() if p.resolve() not in targets]
    problems: list[Problem] = []
    scanned: dict[Path, RuleFile] = {}
    for path in targets + context:
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            problems.append(Problem("read", f"cannot read: {exc}", str(path)))
            continue
        rule_file, found = scan_rule_file(text, str(path))
        scanned[path] = rule_file
        if path in targets:
            problems += found
    defined = set(_ENGINE_DEFINED) | REGISTRY.asp_signatures()
    for rule_file in scanned.values():
        defined |= {sig for sig, _ in _signatures(rule_file, heads=True)}
    seen_ids: dict[str, Problem] = {}
    for path in targets:
        rule_file = scanned.get(path)
        if rule_file is None:
            continue
        for rule in rule_file.rules:
            if rule.id in seen_ids:
                problems.append(Problem("duplicate-id", f"rule id {rule.id} is used twice",
                                        rule.file, rule.line, rule.id))
            seen_ids[rule.id] = Problem("", "", rule.file, rule.line)
        problems += _arity_problems(rule_file)
        for (name, arity), line in _signatures(rule_file, heads=False):
            if (name, arity) not in defined:
                known = sorted(a for n, a in defined if n == name)
                hint = (f"; defined with arity {', '.join(map(str, known))}" if known
                        else "; no rule, fact or registry entry defines it")
                problems.append(Problem("undefined", f"{name}/{arity} is used but never "
                                        f"defined{hint}", rule_file.path, line))
    return sorted(problems, key=lambda p: (p.file, p.line or 0, p.code))


def _arity_problems(rule_file: RuleFile) -> list[Problem]:
    out: list[Problem] = []
    registered = {}
    for p in REGISTRY:
        registered.setdefault(p.asp, set()).add(p.arity)
    for heads in (True, False):
        for (name, arity), line in _signatures(rule_file, heads=heads):
            if name in registered and arity not in registered[name]:
                pred = REGISTRY.get(name)
                out.append(Problem("arity", f"{name}/{arity} does not match the registry's "
                                   f"{pred.signature if pred else name}", rule_file.path, line))
    return out


def _signatures(rule_file: RuleFile, heads: bool) -> list[tuple[tuple[str, int], int]]:
    """(name, arity) of the atoms in the heads (or bodies) of a file's statements."""
    found: list[tuple[tuple[str, int], int]] = []

    class Collect(cast.Transformer):
        def visit_SymbolicAtom(self, node: cast.AST) -> cast.AST:  # noqa: N802 - clingo's API
            sym = node.symbol
            terms = sym.arguments if sym.ast_type is cast.ASTType.Pool else [sym]
            for term in terms:
                if term.ast_type is cast.ASTType.Function and term.name:
                    found.append(((term.name, len(term.arguments)), term.location.begin.line))
            return node

    collect = Collect()
    for stm in rule_file.statements:
        if stm.ast_type is not cast.ASTType.Rule:
            continue
        if heads:
            collect(stm.head)
        else:
            for lit in stm.body:
                collect(lit)
    return found
