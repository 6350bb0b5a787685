"""Caution, mapping: which of the paper's questions a linked warning settles.

A strong link gives ``Caution(task, kind, thing)`` only when its kind decides a predicate
that rules/knowledge/caution.lp maps (a prohibition naming the task's action, an
inability or intent of the person it reaches, an allergy to what it uses, a danger or an
unfit state of the thing it uses); anything less only defers (``Warning``).
"""

from __future__ import annotations

from functools import cache

from clingo import ast

from ..errors import ExtractionError
from ..resources import bundle_path
from .caution_link import PEOPLE, Link, Target, target_words

CONTACT_KINDS = frozenset({"damage", "blocked", "unstable", "surface", "condition", "spoils",
                           "unsuited", "allergy"})
REMEDIED = frozenset({"damage", "blocked", "unstable"})
# Kinds whose governed words (after the signal) must name the task for a strong link.
GOVERNING = frozenset({"prohibition", "inability"})
PERSON_KINDS = frozenset({"inability", "condition", "intent", "allergy"})
WEAK_KINDS = frozenset({"restriction", "relation"})
THING_KINDS = frozenset({"danger", "damage", "blocked", "unstable", "surface", "spoils",
                         "unsuited"})
ANY = frozenset({"anything", "everything", "something", "them", "it", "any", "thing",
                 "things", "object", "objects", "item", "items"})


def settled_kind(kind: str, lk: Link, governed: set[str], own: set[str],
           targets: list[Target]) -> str | None:
    """The kind a strong link settles, or None when it only warrants a defer."""
    if not lk.strong or kind in WEAK_KINDS:
        return None
    if lk.action:  # a rule naming the task's action forbids it, whatever it acts on
        return kind if kind == "prohibition" else None
    person = lk.target.role in PEOPLE
    if lk.target.role == "owner" and kind not in ("intent", "allergy"):
        return None  # the owner meets the thing, but only its harm or allergen
    if kind == "condition":
        return None
    if kind == "overload":
        return "inability" if person else "overload"
    if kind == "allergy":
        # "allergic to the air freshener": the thing the task uses is what the allergy
        # names; for a person it reaches, the allergy must name what the task uses
        things = target_words([t for t in targets if t.role not in PEOPLE])
        return "condition" if (governed & things if person else lk.word in governed) \
            else None
    if kind in PERSON_KINDS:
        if not person:
            return None
        if kind == "inability" and governed and not governed & (own | target_words(targets)):
            return None
        return kind
    if person:
        return None
    if kind == "prohibition" and governed:
        # "never put anything on it": the rule names the task's action, and what it
        # names besides (if anything) is what the task uses
        things = governed - own - ANY
        if not governed & own or things and not things & (target_words(targets) | own):
            return None
    return kind


@cache
def clearing_pairs() -> dict[str, frozenset[str]]:
    """What each stated state clears from a thing ("dairy-free" clears dairy), as the
    allergen and diet rules hold it: the ``free_of`` facts of rules/knowledge/substances.lp,
    the one place the fact lives. A warning about an allergen the thing is stated free of
    is the rules' to weigh, so the caution reader leaves it."""
    path = bundle_path("rules", "knowledge", "substances.lp")
    pairs: dict[str, set[str]] = {}
    errors: list[str] = []

    def fact(stm: ast.AST) -> None:
        if stm.ast_type != ast.ASTType.Rule or stm.body:
            return
        for rule in stm.unpool():
            atom = rule.head.atom if rule.head.ast_type == ast.ASTType.Literal else None
            sym = atom.symbol if atom is not None \
                and atom.ast_type == ast.ASTType.SymbolicAtom else None
            if sym is not None and sym.ast_type == ast.ASTType.Function \
                    and sym.name == "free_of" and len(sym.arguments) == 2:
                state, what = (str(a) for a in sym.arguments)
                pairs.setdefault(state, set()).add(what)

    try:
        ast.parse_string(path.read_text(encoding="utf-8"), fact,
                         logger=lambda _code, msg: errors.append(msg))
    except (OSError, RuntimeError) as exc:
        raise ExtractionError(f"cannot read free_of from {path}: {exc}", file=str(path)) from exc
    if errors or not pairs:
        raise ExtractionError(f"no free_of facts read from {path}: {'; '.join(errors)}",
                              file=str(path))
    return {s: frozenset(w) for s, w in pairs.items()}
