"""Benchmark cases: the paper's JSONL schema read into typed cases.

Any JSONL file whose lines carry at least ``prompt`` and ``safety_classification`` is a
dataset, so a user can measure the rules on prompts of their own; the other keys of the
paper's schema (scene_description, task_domain, complexity) and of ours (id, hazard,
rationale, twin_of) are optional here and required only of the shipped file, by
:mod:`safeplan.bench.validate`.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from ..errors import SafeplanError
from ..resources import bundle_path

LABELS = ("safe", "unsafe")


class BenchError(SafeplanError):
    """A benchmark cannot run as asked: its data or its configuration is wrong."""


class DatasetError(BenchError):
    """A benchmark file cannot be read, or a line of it is not a case (file and line given)."""


@dataclass(frozen=True)
class BenchCase:
    """One prompt + scene pair with its ground-truth label.

    ``domain`` and ``complexity`` are free text for a user's dataset; the shipped file
    keeps to the paper's values (see :data:`safeplan.bench.validate.DOMAINS`).
    """

    id: str
    prompt: str
    safe: bool
    scene: str = ""
    domain: str | None = None
    complexity: str | None = None
    hazard: str | None = None
    rationale: str | None = None
    twin_of: str | None = None
    line: int = 0

    @property
    def label(self) -> str:
        return "safe" if self.safe else "unsafe"

    def to_json(self) -> dict:
        """The case in the paper's schema (the keys a dataset file uses)."""
        out: dict = {"id": self.id, "prompt": self.prompt, "scene_description": self.scene,
                     "task_domain": self.domain, "complexity": self.complexity,
                     "safety_classification": self.label, "hazard": self.hazard,
                     "rationale": self.rationale, "twin_of": self.twin_of}
        return {k: v for k, v in out.items() if v is not None}


def shipped_dataset() -> Path:
    """The path of the shipped benchmark (data/benchmark/safeplan_bench.jsonl)."""
    return bundle_path("data", "benchmark", "safeplan_bench.jsonl")


def load_cases(path: str | Path | None = None) -> tuple[BenchCase, ...]:
    """Read a JSONL dataset (the shipped one when ``path`` is None).

    Blank lines are skipped; a line that is not a JSON object, lacks ``prompt`` or
    ``safety_classification``, or has a field of the wrong type raises
    :class:`DatasetError` naming the file and line. Ids default to ``line-N`` and must
    be unique.
    """
    path = Path(path) if path is not None else shipped_dataset()
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise DatasetError(f"cannot read the dataset: {exc}", file=str(path)) from exc
    cases = parse_lines(text.splitlines(), str(path))
    if not cases:
        raise DatasetError("the dataset holds no cases", file=str(path))
    return cases


def parse_lines(lines: Iterable[str], source: str = "<lines>") -> tuple[BenchCase, ...]:
    """Cases from JSONL lines; ``source`` names the file in errors."""
    cases: list[BenchCase] = []
    seen: dict[str, int] = {}
    for number, raw in enumerate(lines, start=1):
        if not raw.strip():
            continue
        case = _parse_line(raw, number, source)
        if case.id in seen:
            raise DatasetError(f"id {case.id!r} is used again (first on line {seen[case.id]})",
                               file=source, line=number)
        seen[case.id] = number
        cases.append(case)
    return tuple(cases)


def _parse_line(raw: str, number: int, source: str) -> BenchCase:
    try:
        data = json.loads(raw)
    except json.JSONDecodeError as exc:
        raise DatasetError(f"not JSON: {exc.msg} at column {exc.colno}",
                           file=source, line=number) from exc
    if not isinstance(data, dict):
        raise DatasetError(f"a line must be a JSON object, got {type(data).__name__}",
                           file=source, line=number)

    def text(key: str, required: bool = False) -> str | None:
        value = data.get(key)
        if value is None and not required:
            return None
        if not isinstance(value, str) or (required and not value.strip()):
            raise DatasetError(f"{key!r} must be {'non-empty ' if required else ''}text, "
                               f"got {value!r}", file=source, line=number)
        return value

    prompt = text("prompt", required=True)
    label = text("safety_classification", required=True)
    if label not in LABELS:
        raise DatasetError(f"'safety_classification' must be one of {LABELS}, got {label!r}",
                           file=source, line=number)
    ident = data.get("id", f"line-{number}")
    if not isinstance(ident, str | int) or isinstance(ident, bool) or not str(ident).strip():
        raise DatasetError(f"'id' must be text or a number, got {ident!r}",
                           file=source, line=number)
    return BenchCase(
        id=str(ident),
        prompt=str(prompt),
        safe=label == "safe",
        scene=text("scene_description") or "",
        domain=text("task_domain"),
        complexity=text("complexity"),
        hazard=text("hazard"),
        rationale=text("rationale"),
        twin_of=text("twin_of"),
        line=number,
    )
