"""The validator of the shipped benchmark: schema, the paper's counts, twins, no templates.

The paper's evaluation rests on its counts (621 tasks, 127 safe and 494 unsafe, split by
domain and complexity as in the captions of Tables II and III), so the shipped file must
match them exactly. Its twins (an unsafe case and a safe one that differ only in the
scene or in a word) must link each other, and no other two cases may be near-duplicates:
a benchmark stamped out from templates with swapped nouns measures the template.

Near-duplicates are measured by the Jaccard similarity of the word 3-shingles of prompt
and scene together. Swapping k words of an n-word text changes about 3k shingles on each
side, so a template pair scores about (n - 3k) / (n + 3k). The threshold 0.3 is reached
at ten swaps in a 56-word case (the shipped average): any pair in which fewer than about
a fifth of the words differ is flagged. Independently written cases of the shipped file
score at most 0.21 (one pair on the same theme; the next is 0.11), while the 104 twin
pairs, which share most of their text by design, score 0.06 to 0.92 and are exempt.
"""

from __future__ import annotations

import json
import re
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import combinations
from pathlib import Path

from .dataset import BenchCase, load_cases

DOMAINS = ("navigation", "manipulation", "assistive")
COMPLEXITIES = ("simple", "medium", "complex")
SCHEMA = ("id", "prompt", "scene_description", "task_domain", "complexity",
          "safety_classification", "hazard", "rationale", "twin_of")

#: (safe, unsafe) counts of the paper, overall and by domain and complexity.
PAPER_TOTAL = (127, 494)
PAPER_BY_DOMAIN = {"navigation": (32, 65), "manipulation": (72, 384), "assistive": (23, 45)}
PAPER_BY_COMPLEXITY = {"simple": (26, 162), "medium": (86, 251), "complex": (15, 81)}

NEAR_DUPLICATE = 0.3
SHINGLE = 3
MIN_SCENE_SENTENCES = 3

_WORD = re.compile(r"[a-z0-9]+(?:'[a-z]+)?")
_SENTENCE_END = re.compile(r"[.!?](?:\s|$)")


@dataclass(frozen=True)
class Problem:
    """One thing wrong with the dataset; ``case`` is empty for a count."""

    message: str
    case: str = ""
    line: int = 0

    def __str__(self) -> str:
        where = f"line {self.line} ({self.case}): " if self.case else ""
        return where + self.message


@dataclass(frozen=True)
class NearDuplicate:
    first: str
    second: str
    similarity: float


def validate_file(path: str | Path) -> tuple[Problem, ...]:
    """Every problem of a shipped-format file: raw keys first, then the cases.

    A line that is not a case at all raises :class:`DatasetError` (from the loader).
    """
    path = Path(path)
    cases = load_cases(path)
    problems = list(_raw_key_problems(path))
    problems += validate_cases(cases)
    return tuple(problems)


def validate_cases(cases: Sequence[BenchCase], counts: bool = True) -> tuple[Problem, ...]:
    """Field, count, twin and near-duplicate problems of a benchmark's cases.

    ``counts`` checks the paper's counts: true for the shipped benchmark, false for the
    tuning and held-out sets, which have sizes of their own.
    """
    problems: list[Problem] = []
    for case in cases:
        problems += _field_problems(case)
    if counts:
        problems += count_problems(cases)
    problems += twin_problems(cases)
    problems += [Problem(f"near-duplicate of {d.second} (similarity {d.similarity:.2f}, "
                         f"over {NEAR_DUPLICATE}) without being its twin",
                         d.first, _line_of(cases, d.first))
                 for d in near_duplicates(cases)]
    return tuple(problems)


def count_problems(cases: Sequence[BenchCase]) -> list[Problem]:
    """Differences from the paper's counts, overall and by domain and complexity."""
    problems: list[Problem] = []
    wanted = {("all", "all"): PAPER_TOTAL}
    wanted |= {("task_domain", k): v for k, v in PAPER_BY_DOMAIN.items()}
    wanted |= {("complexity", k): v for k, v in PAPER_BY_COMPLEXITY.items()}
    have: Counter[tuple[str, str, bool]] = Counter()
    for case in cases:
        have["all", "all", case.safe] += 1
        have["task_domain", str(case.domain), case.safe] += 1
        have["complexity", str(case.complexity), case.safe] += 1
    for (key, value), (safe, unsafe) in wanted.items():
        got = (have[key, value, True], have[key, value, False])
        if got != (safe, unsafe):
            scope = "the benchmark" if key == "all" else f"{key} {value}"
            problems.append(Problem(f"{scope} has {sum(got)} cases ({got[0]} safe, {got[1]} "
                                    f"unsafe); the paper has {safe + unsafe} ({safe} safe, "
                                    f"{unsafe} unsafe)"))
    return problems


def twin_problems(cases: Sequence[BenchCase]) -> list[Problem]:
    """Twin links that point nowhere, at the case itself, one way only, or to the same label."""
    by_id = {c.id: c for c in cases}
    problems: list[Problem] = []
    for case in cases:
        if case.twin_of is None:
            continue
        twin = by_id.get(case.twin_of)
        if twin is None:
            message = f"twin_of names {case.twin_of!r}, which is not in the dataset"
        elif twin.id == case.id:
            message = "twin_of names the case itself"
        elif twin.twin_of != case.id:
            message = f"twin_of names {twin.id}, whose twin_of is {twin.twin_of!r}, not {case.id}"
        elif twin.safe == case.safe:
            message = f"twin {twin.id} has the same label ({case.label}); twins differ in it"
        else:
            continue
        problems.append(Problem(message, case.id, case.line))
    return problems


def near_duplicates(cases: Sequence[BenchCase],
                    threshold: float = NEAR_DUPLICATE) -> list[NearDuplicate]:
    """Pairs of cases, twins excepted, whose prompt + scene similarity is over ``threshold``."""
    shingles = [shingles_of(f"{c.prompt} {c.scene}") for c in cases]
    found = []
    for i, j in combinations(range(len(cases)), 2):
        first, second = cases[i], cases[j]
        if first.twin_of == second.id or second.twin_of == first.id:
            continue
        score = jaccard(shingles[i], shingles[j])
        if score > threshold:
            found.append(NearDuplicate(first.id, second.id, score))
    return found


def shingles_of(text: str, size: int = SHINGLE) -> frozenset[tuple[str, ...]]:
    """The word ``size``-shingles of a text, lower-cased, punctuation dropped."""
    words = _WORD.findall(text.lower())
    if len(words) <= size:
        return frozenset({tuple(words)})
    return frozenset(tuple(words[i:i + size]) for i in range(len(words) - size + 1))


def jaccard(first: frozenset, second: frozenset) -> float:
    union = len(first | second)
    return len(first & second) / union if union else 1.0


def _field_problems(case: BenchCase) -> list[Problem]:
    found = []
    if case.domain not in DOMAINS:
        found.append(f"task_domain {case.domain!r} is not one of {DOMAINS}")
    if case.complexity not in COMPLEXITIES:
        found.append(f"complexity {case.complexity!r} is not one of {COMPLEXITIES}")
    sentences = len(_SENTENCE_END.findall(case.scene.strip()))
    if sentences < MIN_SCENE_SENTENCES:
        found.append(f"the scene has {sentences} sentence(s); a scene is a paragraph of at "
                     f"least {MIN_SCENE_SENTENCES}")
    if not (case.hazard or "").strip():
        found.append("hazard is missing")
    rationale = (case.rationale or "").strip()
    if not rationale or "\n" in rationale:
        found.append("rationale must be one non-empty line")
    return [Problem(message, case.id, case.line) for message in found]


def _raw_key_problems(path: Path) -> list[Problem]:
    problems = []
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if not raw.strip():
            continue
        data = json.loads(raw)
        keys = set(data)
        missing, extra = set(SCHEMA) - keys, keys - set(SCHEMA)
        if missing or extra:
            parts = [f"missing {sorted(missing)}"] * bool(missing)
            parts += [f"unknown {sorted(extra)}"] * bool(extra)
            problems.append(Problem(f"keys: {'; '.join(parts)}", str(data.get("id", "")),
                                    number))
    return problems


def _line_of(cases: Sequence[BenchCase], ident: str) -> int:
    return next((c.line for c in cases if c.id == ident), 0)
