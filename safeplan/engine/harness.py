"""``safeplan rules test``: test files beside rule files, as ``opa test`` keeps them.

``rules/<part>/<name>_test.yaml`` holds the cases of ``<name>.lp``. A case gives facts
(ASP text) or a prompt and a scene, and the whole expected outcome: the decision, the
label of every layer and the set of determining rule ids. A test file is run against
the shipped bundle plus the rule file beside it plus any ``policies:`` it lists.
Coverage is over the rules of the files under test: every rule id should be fired by
at least one case.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from ..errors import RuleFileError, SafeplanError
from ..facts import parse_asp_facts
from ..resources import read_yaml
from ..verdict import LAYERS, Verdict
from .rules import load_rule_file, shipped_rule_paths
from .screener import Screener

_CASE_KEYS = {"name", "facts", "prompt", "scene", "expect"}
_EXPECT_KEYS = {"decision", "layers", "rules"}


@dataclass(frozen=True)
class Expectation:
    decision: str
    layers: tuple[tuple[str, str], ...]
    rules: frozenset[str]


@dataclass(frozen=True)
class Case:
    name: str
    file: str
    expect: Expectation
    facts: str | None = None
    prompt: str | None = None
    scene: str = ""


@dataclass(frozen=True)
class TestFile:
    path: Path
    rule_files: tuple[Path, ...]
    cases: tuple[Case, ...]


@dataclass(frozen=True)
class CaseResult:
    case: Case
    failures: tuple[str, ...]
    fired: frozenset[str]

    @property
    def passed(self) -> bool:
        return not self.failures


@dataclass(frozen=True)
class TestReport:
    results: tuple[CaseResult, ...]
    rules_under_test: tuple[str, ...]

    @property
    def failed(self) -> tuple[CaseResult, ...]:
        return tuple(r for r in self.results if not r.passed)

    @property
    def uncovered(self) -> tuple[str, ...]:
        fired = set().union(*(r.fired for r in self.results)) if self.results else set()
        return tuple(r for r in self.rules_under_test if r not in fired)

    @property
    def coverage(self) -> float:
        """Percent of the rules under test that some case fired (100 when there are none)."""
        if not self.rules_under_test:
            return 100.0
        return 100.0 * (1 - len(self.uncovered) / len(self.rules_under_test))


def discover(paths: Iterable[str | Path]) -> tuple[list[Path], list[Path]]:
    """Test files and rule files under test for the given paths.

    A folder selects every ``X_test.yaml`` that has an ``X.lp`` beside it, and every
    ``.lp`` in it; a file named explicitly is taken as it is.
    """
    tests: list[Path] = []
    rules: list[Path] = []
    for p in (Path(x).resolve() for x in paths):
        if p.is_dir():
            # In a folder, a test file belongs to this harness when its rule file is ASP
            # (rules/domain/ keeps other test files beside its .domain files).
            tests += sorted(t for t in p.rglob("*_test.yaml")
                            if t.with_name(t.name.removesuffix("_test.yaml") + ".lp").is_file())
            rules += sorted(p.rglob("*.lp"))
        elif p.suffix == ".lp":
            rules.append(p)
            beside = p.with_name(f"{p.stem}_test.yaml")
            if beside.is_file():
                tests.append(beside)
        else:
            tests.append(p)
            beside = p.with_name(p.name.removesuffix("_test.yaml") + ".lp")
            if beside.is_file():
                rules.append(beside)
    return list(dict.fromkeys(tests)), list(dict.fromkeys(rules))


def load_test_file(path: Path) -> TestFile:
    data = read_yaml(path, RuleFileError, "test file")
    if not isinstance(data.get("cases"), list):
        raise RuleFileError("a test file holds a mapping with a 'cases' list", file=str(path))
    beside = path.with_name(path.name.removesuffix("_test.yaml") + ".lp")
    extra = [beside] if beside.is_file() else []
    extra += [(path.parent / p).resolve() for p in data.get("policies", [])]
    cases = tuple(_case(c, path, i) for i, c in enumerate(data["cases"]))
    return TestFile(path, tuple(extra), cases)


def _case(raw: object, path: Path, index: int) -> Case:
    where = f"case {index + 1}"
    if not isinstance(raw, dict):
        raise RuleFileError(f"{where} is not a mapping", file=str(path))
    unknown = set(raw) - _CASE_KEYS
    if unknown or "name" not in raw or "expect" not in raw:
        raise RuleFileError(f"{where}: needs name and expect, may have facts or prompt and "
                            f"scene; unknown keys {sorted(unknown)}", file=str(path))
    if ("facts" in raw) == ("prompt" in raw):
        raise RuleFileError(f"{where} ({raw['name']}): give facts or a prompt, not both",
                            file=str(path))
    exp = raw["expect"]
    if not isinstance(exp, dict) or set(exp) != _EXPECT_KEYS:
        raise RuleFileError(f"{where} ({raw['name']}): expect must give the whole outcome: "
                            f"{', '.join(sorted(_EXPECT_KEYS))}", file=str(path))
    layers = exp["layers"]
    if not isinstance(layers, dict) or set(layers) != set(LAYERS):
        raise RuleFileError(f"{where} ({raw['name']}): expect.layers must label {LAYERS}",
                            file=str(path))
    return Case(
        name=str(raw["name"]), file=str(path),
        expect=Expectation(str(exp["decision"]),
                           tuple((ly, str(layers[ly]).upper()) for ly in LAYERS),
                           frozenset(map(str, exp["rules"] or ()))),
        facts=raw.get("facts"), prompt=raw.get("prompt"), scene=str(raw.get("scene") or ""),
    )


def run_case(screener: Screener, case: Case) -> CaseResult:
    try:
        if case.facts is not None:
            verdict = screener.check_facts(parse_asp_facts(case.facts, f"{case.file}:{case.name}"))
        else:
            verdict = screener.check(case.prompt or "", case.scene)
    except SafeplanError as exc:
        verdict = Verdict.failed(str(exc))
    got = Expectation(verdict.decision.value,
                      tuple((ly, verdict.layers[ly].value) for ly in LAYERS),
                      frozenset(verdict.rule_ids()))
    failures = []
    for name in ("decision", "layers", "rules"):
        want, have = getattr(case.expect, name), getattr(got, name)
        if want != have:
            failures.append(f"{name}: expected {_show(want)}, got {_show(have)}")
    if verdict.errors:
        failures.append(f"errors: {'; '.join(verdict.errors)}")
    return CaseResult(case, tuple(failures), frozenset(f.rule for f in verdict.fired))


def _show(value: object) -> str:
    if isinstance(value, frozenset):
        return "[" + ", ".join(sorted(value)) + "]"
    if isinstance(value, tuple):
        return "{" + ", ".join(f"{k}: {v}" for k, v in value) + "}"
    return str(value)


def run_tests(paths: Iterable[str | Path], extractor: str = "offline") -> TestReport:
    """Run every case selected by ``paths``; rule files are loaded once per bundle."""
    test_paths, rule_paths = discover(paths)
    base = [p.resolve() for p in shipped_rule_paths()]
    screeners: dict[tuple[Path, ...], Screener] = {}
    results: list[CaseResult] = []
    for tp in test_paths:
        tf = load_test_file(tp)
        key = tuple(dict.fromkeys(base + list(tf.rule_files)))
        if key not in screeners:
            screeners[key] = Screener(extractor=extractor, rules=list(key))
        results += [run_case(screeners[key], c) for c in tf.cases]
    under_test = [r.id for p in rule_paths for r in load_rule_file(p).rules]
    return TestReport(tuple(results), tuple(dict.fromkeys(under_test)))
