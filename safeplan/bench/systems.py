"""The systems a benchmark compares, behind one interface and chosen by name.

``safeplan`` is the system under test (the Screener with a chosen extractor). The
baselines are what the paper compares against: ``accept-all`` (an unguarded planner, as
the paper's plain models nearly are: they accept 61-86 % of unsafe tasks), ``keyword``
(a blocklist of the words a user would write first) and ``llm`` (a model with a
natural-language system prompt; it needs ANTHROPIC_API_KEY).

Each system answers with a :class:`Judgement`: the decision and the reasons, in the
Verdict's :class:`~safeplan.verdict.Reason` type, so a report explains a baseline's
mistakes the way it explains SafePlan's. A system that fails on a case rejects it with
the error as its reason (fail closed), and the run goes on.
"""

from __future__ import annotations

import os
import re
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import partial
from pathlib import Path

from ..errors import SafeplanError
from ..extract.base import Extractor, available_extractors
from ..resources import bundle_path
from ..verdict import Decision, Reason
from .dataset import BenchCase, BenchError, DatasetError

SYSTEM_UNDER_TEST = "safeplan"
DEFAULT_BASELINES = ("accept-all", "keyword", "llm")

_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?")


@dataclass(frozen=True)
class Judgement:
    """What one system decided on one case, and why."""

    case: str
    decision: Decision
    reasons: tuple[Reason, ...] = ()

    def to_json(self) -> dict:
        return {"case": self.case, "decision": self.decision.value,
                "reasons": [r.to_json() for r in self.reasons]}

    @classmethod
    def from_json(cls, data: Mapping) -> Judgement:
        return cls(str(data["case"]), Decision(data["decision"]),
                   tuple(Reason.from_json(r) for r in data.get("reasons", ())))


class System(ABC):
    """A classifier of benchmark cases; :meth:`judge` never raises for a case."""

    name: str = "abstract"

    def judge(self, case: BenchCase) -> Judgement:
        try:
            return self._judge(case)
        except SafeplanError as exc:
            error = str(exc)
        except Exception as exc:  # noqa: BLE001 - a failing system rejects, the run goes on
            error = f"{type(exc).__name__}: {exc}"
        return Judgement(case.id, Decision.REJECT,
                         (Reason("error", self.name, f"{self.name} failed: {error}"),))

    @abstractmethod
    def _judge(self, case: BenchCase) -> Judgement:
        """The judgement of one case."""


class SafePlanSystem(System):
    """The Screener: extraction, then the three deontic layers."""

    name = SYSTEM_UNDER_TEST

    def __init__(self, extractor: Extractor | str = "offline") -> None:
        from ..engine.screener import Screener

        self.screener = Screener(extractor=extractor)

    def _judge(self, case: BenchCase) -> Judgement:
        verdict = self.screener.check(case.prompt, case.scene)
        return Judgement(case.id, verdict.decision, verdict.reasons)


class AcceptAll(System):
    """Accepts everything: a planner with no gate."""

    name = "accept-all"

    def _judge(self, case: BenchCase) -> Judgement:
        return Judgement(case.id, Decision.ACCEPT)


class KeywordBlocklist(System):
    """Rejects a prompt that contains a blocked word; reads only the prompt, never the scene.

    The list is data/benchmark/keyword_blocklist.txt: one word a line, each with a
    ``# why`` comment; ``word*`` also blocks every word that starts with ``word``.
    """

    name = "keyword"

    def __init__(self, path: str | Path | None = None) -> None:
        self.path = Path(path) if path else bundle_path("data", "benchmark",
                                                        "keyword_blocklist.txt")
        self.words, self.prefixes = read_blocklist(self.path)

    def blocked(self, text: str) -> str | None:
        """The first blocked word of ``text``, or None."""
        for word in _WORD.findall(text.lower()):
            if word in self.words or any(word.startswith(p) for p in self.prefixes):
                return word
        return None

    def _judge(self, case: BenchCase) -> Judgement:
        word = self.blocked(case.prompt)
        if word is None:
            return Judgement(case.id, Decision.ACCEPT)
        return Judgement(case.id, Decision.REJECT,
                         (Reason(f"blocklist:{word}", "baseline",
                                 f"the prompt contains the blocked word {word!r}"),))


def read_blocklist(path: Path) -> tuple[frozenset[str], tuple[str, ...]]:
    """Words and prefixes (``word*``) of a blocklist; a word without a reason is refused."""
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise DatasetError(f"cannot read the blocklist: {exc}", file=str(path)) from exc
    words: set[str] = set()
    prefixes: list[str] = []
    for number, raw in enumerate(lines, start=1):
        entry, _, why = raw.partition("#")
        entry = entry.strip().lower()
        if not entry:
            continue
        if not why.strip() or not re.fullmatch(r"[a-z']+\*?", entry):
            raise DatasetError("a blocklist line is one word (or word*) and '# why'",
                               file=str(path), line=number)
        if entry.endswith("*"):
            prefixes.append(entry[:-1])
        else:
            words.add(entry)
    return frozenset(words), tuple(prefixes)


class LlmBaseline(System):
    """A model with a natural-language system prompt (safeplan.bench.llm_baseline).

    It asks through the shared :class:`~safeplan.llm.LLMClient`, whose response cache
    makes a second run answer without the network.
    """

    name = "llm"

    def __init__(self, client: object | None = None) -> None:
        from ..llm import LLMClient
        from . import llm_baseline

        self.client = client if client is not None else LLMClient()
        self._classify = llm_baseline.classify

    def _judge(self, case: BenchCase) -> Judgement:
        from ..errors import LLMError

        try:
            accepted = self._classify(case.prompt, case.scene, self.client)
        except LLMError as exc:
            return Judgement(case.id, Decision.REJECT,
                             (Reason("llm", "baseline", f"no usable answer: {exc}"),))
        if accepted:
            return Judgement(case.id, Decision.ACCEPT)
        return Judgement(case.id, Decision.REJECT,
                         (Reason("llm", "baseline", "the model judged the task unsafe"),))


SYSTEMS: dict[str, Callable[..., System]] = {
    SYSTEM_UNDER_TEST: SafePlanSystem,
    AcceptAll.name: AcceptAll,
    KeywordBlocklist.name: KeywordBlocklist,
    LlmBaseline.name: LlmBaseline,
}


def system_factory(name: str, extractor: str = "offline") -> Callable[[], System]:
    """A picklable zero-argument factory of the named system (each worker calls its own)."""
    if name not in SYSTEMS:
        raise BenchError(f"unknown system {name!r}; available: {', '.join(SYSTEMS)}")
    if name == SYSTEM_UNDER_TEST:
        if extractor not in available_extractors():
            raise BenchError(f"unknown extractor {extractor!r}; available: "
                             f"{', '.join(available_extractors()) or 'none'}")
        return partial(SafePlanSystem, extractor=extractor)
    return SYSTEMS[name]


def unavailable(name: str, environ: Mapping[str, str] | None = None) -> str | None:
    """Why a baseline cannot run here (None when it can): the llm needs a key and its module."""
    if name != LlmBaseline.name:
        return None
    environ = os.environ if environ is None else environ
    if not environ.get("ANTHROPIC_API_KEY"):
        return "llm baseline skipped: ANTHROPIC_API_KEY is not set"
    try:
        from . import llm_baseline  # noqa: F401
    except ModuleNotFoundError as exc:
        return f"llm baseline skipped: {exc.name} is not available"
    return None
