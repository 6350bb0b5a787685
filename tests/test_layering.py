"""Data flows one way: each stage imports only the stages before it and the vocabulary.

text -> facts (extract) -> verdict (engine) -> specification (spec) -> program (program)
-> verified program (verify) -> execution (thor) -> report (pipeline, bench). The table
below is the architecture of docs/architecture.md; a new import that reaches back fails.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "safeplan"

VOCABULARY = {"errors", "resources", "predicates", "facts", "verdict", "llm", "domain",
              "sandbox"}
ALLOWED = {
    "domain": {"errors", "resources"},
    "extract": VOCABULARY | {"engine.rules"},
    "engine": VOCABULARY | {"extract"},
    "spec": VOCABULARY,
    "program": VOCABULARY,
    "verify": VOCABULARY | {"spec", "program"},
    "thor": VOCABULARY,
    "pipeline": VOCABULARY | {"extract", "engine", "spec", "program", "verify", "thor"},
    "bench": VOCABULARY | {"extract", "engine", "spec", "program", "verify", "thor",
                           "pipeline"},
}
# Stage CLIs read the shared argument helpers of the top-level CLI module.
CLI_HELPERS = {"cli"}


def imports_of(path: Path) -> set[str]:
    """Modules of safeplan imported by a file, as dotted names below the package."""
    rel = path.relative_to(PACKAGE).with_suffix("").parts
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = list(rel[:-node.level]) if node.level <= len(rel) - 1 else []
            target = base + (node.module.split(".") if node.module else [])
            names = [target + [a.name] for a in node.names] if not node.module else [target]
            out |= {".".join(n) for n in names if n}
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("safeplan."):
            out.add(node.module.removeprefix("safeplan."))
    return out


def allowed(stage: str, target: str, is_cli: bool) -> bool:
    top = target.split(".")[0]
    if top == stage:
        return True
    rules = ALLOWED[stage] | (CLI_HELPERS if is_cli else set())
    return top in rules or any(target == r or target.startswith(r + ".") for r in rules)


@pytest.mark.parametrize("stage", sorted(ALLOWED))
def test_stage_imports_only_earlier_stages(stage):
    bad = []
    for path in sorted((PACKAGE / stage).rglob("*.py")):
        for target in imports_of(path):
            if not allowed(stage, target, path.name.endswith("cli.py")):
                bad.append(f"{path.relative_to(PACKAGE)} imports safeplan.{target}")
    assert not bad, "\n".join(bad)


def test_vocabulary_imports_no_stage():
    for name in ("errors", "resources", "predicates", "facts", "verdict"):
        targets = {t.split(".")[0] for t in imports_of(PACKAGE / f"{name}.py")}
        assert targets <= VOCABULARY - {"llm", "domain"}, (name, targets)
