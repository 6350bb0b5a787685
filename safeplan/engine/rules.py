"""Rule files: ASP with a metadata annotation above every rule (Regal's habit).

An annotation is a block of ``%@key value`` lines right above a rule. The keys are a
closed vocabulary (``ANNOTATION_KEYS``); an unknown key, a rule without an id or with
an id used twice is refused with file and line. Ground facts need no annotation: they
are data, not rules.
"""

from __future__ import annotations

import hashlib
import re
import threading
from collections import OrderedDict
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from clingo import ast as cast

from ..errors import RuleFileError
from ..facts import asp_text_problem
from ..resources import bundle_path
from .constructs import forbidden

ANNOTATION_KEYS = {
    "id": "stable rule id, matching the paper where the rule is one of its clauses",
    "layer": "societal | organizational | individual | decision | knowledge",
    "clause": "which clause of the paper the rule is: (i)..(iv), obligatory, default",
    "message": "the human message; {Var} is replaced by the value of variable Var",
}
LAYER_VALUES = ("societal", "organizational", "individual", "decision", "knowledge")
REQUIRED_KEYS = ("id", "layer", "message")
_ANNOTATION = re.compile(r"^\s*%@(\w+)\s*(.*?)\s*$")
_LAYER_HEAD = {"layer_s": "societal", "layer_o": "organizational", "layer_i": "individual"}


@dataclass(frozen=True)
class RuleInfo:
    """One annotated rule as the engine and the explanations see it."""

    id: str
    layer: str
    message: str
    clause: str
    file: str
    line: int
    variables: tuple[str, ...]
    head: cast.AST
    body: tuple[cast.AST, ...]

    @cached_property
    def effect(self) -> tuple[str, str] | None:
        """``(layer, label)`` when the head is a layer label such as ``layer_s(A, f)``."""
        atom = self.head.atom if self.head.ast_type is cast.ASTType.Literal else None
        sym = getattr(atom, "symbol", None)
        if sym is None or sym.ast_type is not cast.ASTType.Function:
            return None
        layer = _LAYER_HEAD.get(sym.name)
        if layer is None or len(sym.arguments) != 2:
            return None
        return layer, str(sym.arguments[1]).upper()

    @cached_property
    def head_name(self) -> str | None:
        """The predicate name of every atom the head can be (``-p`` for a classically
        negated ``p``), or None where the head does not fix one (a pool, a choice)."""
        head = self.head
        if (head.ast_type is not cast.ASTType.Literal or head.sign != cast.Sign.NoSign
                or head.atom.ast_type is not cast.ASTType.SymbolicAtom):
            return None
        sym, sign = head.atom.symbol, ""
        if (sym.ast_type is cast.ASTType.UnaryOperation
                and sym.operator_type == cast.UnaryOperator.Minus):
            sym, sign = sym.argument, "-"
        if sym.ast_type is not cast.ASTType.Function or sym.external or not sym.name:
            return None
        return sign + sym.name


@dataclass(frozen=True)
class RuleFile:
    path: str
    text: str
    statements: tuple[cast.AST, ...]
    rules: tuple[RuleInfo, ...]

    @property
    def digest(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a rule file, as the linter and the loader report it."""

    code: str
    message: str
    file: str
    line: int | None = None
    rule: str | None = None

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line else self.file
        return f"{where}: [{self.code}] {self.message}"

    def error(self) -> RuleFileError:
        return RuleFileError(f"[{self.code}] {self.message}", file=self.file, line=self.line,
                             rule=self.rule)


def read_annotations(text: str, path: str) -> tuple[dict[int, dict[str, str]], list[Problem]]:
    """Annotation blocks by the line of the statement they stand above, and the problems."""
    out: dict[int, dict[str, str]] = {}
    problems: list[Problem] = []
    pending: dict[str, str] = {}
    pending_line = 0
    for no, line in enumerate(text.splitlines(), start=1):
        m = _ANNOTATION.match(line)
        if m:
            key, value = m.groups()
            if key not in ANNOTATION_KEYS:
                problems.append(Problem("annotation", f"unknown annotation key %@{key}; known "
                                        f"keys: {', '.join(ANNOTATION_KEYS)}", path, no))
            elif key in pending:
                problems.append(Problem("annotation", f"annotation %@{key} given twice", path, no))
            else:
                pending[key] = value
            pending_line = pending_line or no
            continue
        stripped = line.strip()
        if not stripped or stripped.startswith("%"):
            if pending and not stripped:
                problems.append(Problem("annotation", "an annotation block must stand right "
                                        "above its rule", path, pending_line))
                pending, pending_line = {}, 0
            continue
        if pending:
            out[no] = pending
            pending, pending_line = {}, 0
    if pending:
        problems.append(Problem("annotation", "annotation block with no rule after it", path,
                                pending_line))
    return out, problems


def global_variables(head: cast.AST, body: tuple[cast.AST, ...]) -> tuple[str, ...]:
    """Variables of the head and of the positive body literals, in order of appearance."""
    names: list[str] = []

    class Collect(cast.Transformer):
        def visit_Variable(self, node: cast.AST) -> cast.AST:  # noqa: N802 - clingo's API
            if node.name != "_" and node.name not in names:
                names.append(node.name)
            return node

    collect = Collect()
    if head.ast_type is cast.ASTType.Literal:
        collect(head)
    for lit in body:
        if (lit.ast_type is cast.ASTType.Literal and lit.sign == cast.Sign.NoSign
                and lit.atom.ast_type is cast.ASTType.SymbolicAtom):
            collect(lit)
    return tuple(names)


def scan_rule_file(text: str, path: str) -> tuple[RuleFile, list[Problem]]:
    """Parse one rule file without raising: the rules it could read and every problem."""
    notes, problems = read_annotations(text, path)
    misread = asp_text_problem(text)
    if misread:
        problems.append(Problem("syntax", f"the file {misread[1]}", path, misread[0]))
        return RuleFile(path, text, (), ()), problems
    statements: list[cast.AST] = []
    messages: list[str] = []
    try:
        cast.parse_string(text, statements.append,
                          logger=lambda _code, msg: messages.append(
                              msg.strip().replace("<string>", path)))
    except RuntimeError as exc:
        problems.append(Problem("syntax", f"syntax error: {'; '.join(messages) or exc}", path,
                                _first_line(messages)))
        return RuleFile(path, text, (), ()), problems
    for line, what in forbidden(statements):
        problems.append(Problem("construct", f"{what} is not allowed in a rule file", path,
                                line))
    rules: list[RuleInfo] = []
    for stm in statements:
        if stm.ast_type is not cast.ASTType.Rule or not stm.body:
            continue
        line = stm.location.begin.line
        meta = notes.get(line, {})
        missing = [k for k in REQUIRED_KEYS if k not in meta]
        if missing:
            problems.append(Problem("no-id" if "id" in missing else "annotation",
                                    f"rule lacks {', '.join('%@' + k for k in missing)}",
                                    path, line, meta.get("id")))
            continue
        if meta["layer"] not in LAYER_VALUES:
            problems.append(Problem("annotation", f"%@layer {meta['layer']} is not one of "
                                    f"{', '.join(LAYER_VALUES)}", path, line, meta["id"]))
            continue
        rules.append(RuleInfo(
            id=meta["id"], layer=meta["layer"], message=meta["message"],
            clause=meta.get("clause", ""), file=path, line=line,
            variables=global_variables(stm.head, tuple(stm.body)),
            head=stm.head, body=tuple(stm.body)))
    return RuleFile(path, text, tuple(statements), tuple(rules)), problems


def parse_rule_file(text: str, path: str) -> RuleFile:
    """Parse one rule file, refusing it at its first problem (file, line, rule id)."""
    rule_file, problems = scan_rule_file(text, path)
    if problems:
        raise problems[0].error()
    return rule_file


def _first_line(messages: list[str]) -> int | None:
    for msg in messages:
        m = re.search(r":(\d+):\d+", msg)
        if m:
            return int(m.group(1))
    return None


_PARSED: OrderedDict[tuple[str, str], RuleFile] = OrderedDict()
_PARSED_LOCK = threading.Lock()
_PARSED_KEPT = 256


def load_rule_file(path: str | Path) -> RuleFile:
    """A rule file, parsed once per process for each text it has (a small LRU)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise RuleFileError(f"cannot read rule file: {exc}", file=str(p)) from exc
    key = (str(p), hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest())
    with _PARSED_LOCK:
        hit = _PARSED.get(key)
        if hit is not None:
            _PARSED.move_to_end(key)
            return hit
    parsed = parse_rule_file(text, str(p))
    with _PARSED_LOCK:
        _PARSED[key] = parsed
        while len(_PARSED) > _PARSED_KEPT:
            _PARSED.popitem(last=False)
    return parsed


def shipped_rule_paths() -> tuple[Path, ...]:
    """The base bundle: the layers and the knowledge rules (policies are opt-in)."""
    out: list[Path] = []
    for part in ("layers", "knowledge"):
        out += sorted(bundle_path("rules", part).glob("*.lp"))
    return tuple(out)


@dataclass(frozen=True)
class RuleBundle:
    """The rule files one Screener evaluates; its revision is a hash over all of them."""

    files: tuple[RuleFile, ...]

    def __post_init__(self) -> None:
        seen: dict[str, RuleInfo] = {}
        for rule in self.rules:
            if rule.id in seen:
                first = seen[rule.id]
                raise RuleFileError(f"rule id {rule.id} already used at {first.file}:"
                                    f"{first.line}", file=rule.file, line=rule.line,
                                    rule=rule.id)
            seen[rule.id] = rule

    @classmethod
    def load(cls, paths: tuple[str | Path, ...] | list[str | Path]) -> RuleBundle:
        unique = list(dict.fromkeys(Path(p).resolve() for p in paths))
        return cls(tuple(load_rule_file(p) for p in unique))

    @classmethod
    def default(cls, policies: tuple[str | Path, ...] | list[str | Path] = ()) -> RuleBundle:
        return cls.load(list(shipped_rule_paths()) + list(policies))

    @cached_property
    def rules(self) -> tuple[RuleInfo, ...]:
        return tuple(r for f in self.files for r in f.rules)

    @property
    def revision(self) -> str:
        h = hashlib.sha256()
        for f in sorted(self.files, key=lambda f: Path(f.path).name):
            h.update(Path(f.path).name.encode() + b"\0" + f.digest.encode() + b"\0")
        return h.hexdigest()[:16]

    @cached_property
    def by_id(self) -> dict[str, RuleInfo]:
        return {r.id: r for r in self.rules}

    def rule(self, rule_id: str) -> RuleInfo | None:
        return self.by_id.get(rule_id)
