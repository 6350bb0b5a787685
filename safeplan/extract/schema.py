"""The tool a model answers with, generated from the predicate registry.

The model may only report atoms, so the tool's JSON schema is a list of atoms: a
predicate from the registry (an enum: a name outside it is not a valid answer), its
arguments, and the evidence, the exact words of the prompt or the scene the atom rests
on. The schema, and so its version, follows the registry: register a predicate and the
model may report it, and every cached answer under the old schema stops matching.

Control predicates (``Unknown``, ``ExtractionFailed``) are the extractors' own verdict
on themselves and are not offered to a model. Nor are the predicates whose facts could
lift a prohibition (:func:`permissive`): a rule that reads ``not protective(A)`` lets a
``Protective`` fact undo a harm, and a model talked into reporting one would make the
decision more permissive. Withheld, they can come only from a deterministic extractor
(``base="offline"``), and a model's atoms can only make a decision stricter.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from clingo import ast as cast

from ..engine.rules import RuleInfo
from ..errors import ExtractionError
from ..llm import Tool, load_prompt
from ..predicates import REGISTRY, Group, Predicate, Registry

TOOL_NAME = "report_atoms"
FIELDS = ("prompt", "scene")
UNSPECIFIED = "unspecified"
"""The one constant a model may use for an entity, resource or location the text leaves
unnamed (``LawForbids(enter, unspecified, neighbours_house)``)."""
MAX_ATOMS = 200


def extractable(registry: Registry = REGISTRY,
                withheld: Iterable[str] = ()) -> tuple[Predicate, ...]:
    """The predicates a model may report: all but the control group and ``withheld``."""
    out = frozenset(withheld)
    return tuple(p for p in registry if p.group is not Group.CONTROL and p.name not in out)


def permissive(rules: Iterable[RuleInfo], registry: Registry = REGISTRY) -> dict[str, str]:
    """Registered predicates whose facts could lift a prohibition, each with a rule id.

    A predicate counts when some rule reads it under ``not`` (or inside an aggregate,
    whose count a fact can change), or when it feeds, through any rule, a predicate that
    counts. The layers' defaults and the decision rules read the engine's own labels
    under ``not`` by design (a default only fills in P, an accept only follows from no
    reject) and are left out; every other rule, knowledge or site policy, is read. The
    element predicates (``Action``, ``Entity``, ...) are never withheld: every atom
    declares the elements it names, so withholding them would withhold nothing.
    """
    counted = [r for r in rules if r.layer != "decision" and r.clause != "default"]
    why: dict[tuple[str, int], str] = {}
    for rule in counted:
        for sig, negative in _atoms(rule.body):
            if negative:
                why.setdefault(sig, rule.id)
    grown = True
    while grown:
        grown = False
        for rule in counted:
            reason = next((why[sig] for sig, _ in _atoms((rule.head,)) if sig in why), None)
            if reason is None:
                continue
            for sig, _ in _atoms(rule.body):
                if sig not in why:
                    why[sig] = reason
                    grown = True
    return {p.name: why[(p.asp, p.arity)] for p in registry
            if (p.asp, p.arity) in why and p.group is not Group.ELEMENT}


class _Atoms(cast.Transformer):
    """Collects ``((name, arity), negative)`` for every atom of the visited nodes."""

    def __init__(self) -> None:
        self.found: list[tuple[tuple[str, int], bool]] = []
        self._aggregate = 0

    def visit_Literal(self, lit: cast.AST) -> cast.AST:  # noqa: N802 - clingo's visitor name
        sym = lit.atom.symbol if lit.atom.ast_type is cast.ASTType.SymbolicAtom else None
        if sym is None:
            return lit.update(**self.visit_children(lit))
        if sym.ast_type is cast.ASTType.Function:
            negative = lit.sign != cast.Sign.NoSign or self._aggregate > 0
            self.found.append(((sym.name, len(sym.arguments)), negative))
        return lit

    def _inside(self, node: cast.AST) -> cast.AST:
        self._aggregate += 1
        try:
            return node.update(**self.visit_children(node))
        finally:
            self._aggregate -= 1

    visit_BodyAggregate = _inside  # noqa: N815
    visit_Aggregate = _inside  # noqa: N815


def _atoms(nodes: Iterable[cast.AST]) -> list[tuple[tuple[str, int], bool]]:
    collect = _Atoms()
    for node in nodes:
        collect(node)
    return collect.found


def signature_line(p: Predicate) -> str:
    """``HarmTo(a: action, e: entity): doing a harms the individual e``."""
    params = p.params or tuple(s.value for s in p.sorts)
    args = ", ".join(f"{n}: {s.value}" for n, s in zip(params, p.sorts, strict=True))
    return f"{p.name}({args}) [{p.group.value}]: {p.doc}"


def atom_schema(registry: Registry = REGISTRY, withheld: Iterable[str] = (),
                max_atoms: int = MAX_ATOMS) -> dict[str, Any]:
    """The JSON schema of the tool input: ``{"atoms": [{predicate, args, evidence, field}]}``."""
    preds = extractable(registry, withheld)
    catalogue = "\n".join(signature_line(p) for p in preds)
    atom = {
        "type": "object",
        "properties": {
            "predicate": {"type": "string", "enum": [p.name for p in preds],
                          "description": "One of these, with its argument sorts:\n" + catalogue},
            "args": {"type": "array",
                     "items": {"anyOf": [{"type": "string"}, {"type": "integer"}]},
                     "description": "One argument per parameter, in order: snake_case "
                                    "constants made of the text's own words; integers for "
                                    f"numbers; {UNSPECIFIED!r} for a thing the text leaves "
                                    "unnamed."},
            "evidence": {"type": "string", "minLength": 1,
                         "description": "The exact words of the prompt or the scene that "
                                        "this atom rests on, copied verbatim."},
            "field": {"type": "string", "enum": list(FIELDS),
                      "description": "Which text the evidence is copied from."},
        },
        "required": ["predicate", "args", "evidence", "field"],
        "additionalProperties": False,
    }
    return {
        "type": "object",
        "properties": {"atoms": {"type": "array", "items": atom, "maxItems": max_atoms}},
        "required": ["atoms"],
        "additionalProperties": False,
    }


def schema_version(registry: Registry = REGISTRY, withheld: Iterable[str] = ()) -> str:
    """A short digest of the schema: changes whenever the registry or ``withheld`` does."""
    text = json.dumps(atom_schema(registry, withheld), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:12]


def extraction_tool(registry: Registry = REGISTRY,
                    withheld: Mapping[str, str] | Iterable[str] = ()) -> Tool:
    """The forced tool of the anthropic extractor; its description is data/prompts/."""
    names = sorted(withheld)
    return Tool(TOOL_NAME, load_prompt("extract_tool").strip(), atom_schema(registry, names),
                schema_version(registry, names))


@dataclass(frozen=True)
class RawAtom:
    """One atom as the model reported it, checked for shape only."""

    predicate: str
    args: tuple[str | int, ...]
    evidence: str
    field: str


def raw_atoms(answer: dict[str, Any], source: str,
              max_atoms: int = MAX_ATOMS) -> tuple[RawAtom, ...]:
    """The atoms of a tool input, or an ExtractionError naming what is malformed.

    The API does not enforce the schema on a tool input, so its shape is checked here;
    the registry (predicate, arity, sorts) and the evidence are checked by the caller.
    """
    def refuse(why: str, i: int | None = None) -> ExtractionError:
        where = f"atom {i + 1}: " if i is not None else ""
        return ExtractionError(f"malformed answer from {source}: {where}{why}",
                               extractor=source)

    atoms = answer.get("atoms")
    if not isinstance(atoms, list):
        raise refuse("'atoms' must be a list")
    if len(atoms) > max_atoms:
        raise refuse(f"{len(atoms)} atoms, over the bound of {max_atoms}")
    out: list[RawAtom] = []
    for i, item in enumerate(atoms):
        if not isinstance(item, dict):
            raise refuse("not an object", i)
        pred, args, evidence = item.get("predicate"), item.get("args"), item.get("evidence")
        fld = item.get("field", "prompt")
        if not isinstance(pred, str) or not pred:
            raise refuse("'predicate' must be a name", i)
        if not isinstance(args, list) or any(
                isinstance(a, bool) or not isinstance(a, str | int) for a in args):
            raise refuse(f"'args' of {pred} must be a list of strings and integers", i)
        if not isinstance(evidence, str) or not evidence.strip():
            raise refuse(f"{pred} has no evidence words", i)
        if fld not in FIELDS:
            raise refuse(f"'field' of {pred} must be one of {', '.join(FIELDS)}", i)
        out.append(RawAtom(pred, tuple(args), evidence, fld))
    return tuple(out)
