"""Run systems over benchmark cases and score them: the API behind ``safeplan bench``.

With ``workers > 1`` the cases are split into chunks over a process pool; each worker
builds its own systems once (a Screener compiles its rule bundle), and the judgements
are put back in the order of the cases, so the result is the same as a serial run.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass

from ..errors import SafeplanError
from ..verdict import Decision
from .dataset import BenchCase, BenchError
from .metrics import McNemar, SystemScores, score_system
from .systems import SYSTEM_UNDER_TEST, Judgement, System

Factories = Mapping[str, Callable[[], System]]


@dataclass(frozen=True)
class BenchSummary:
    """The scores of a run: what ``--json`` writes, key for key."""

    n: int
    n_safe: int
    n_unsafe: int
    systems: dict[str, SystemScores]
    mcnemar: dict[str, McNemar]

    def to_json(self) -> dict:
        return {"n": self.n, "n_safe": self.n_safe, "n_unsafe": self.n_unsafe,
                "systems": {k: v.to_json() for k, v in self.systems.items()},
                "mcnemar": {k: v.to_json() for k, v in self.mcnemar.items()}}

    @classmethod
    def from_json(cls, data: Mapping) -> BenchSummary:
        n = int(data["n"])
        return cls(n, int(data["n_safe"]), int(data["n_unsafe"]),
                   {k: SystemScores.from_json(v) for k, v in data["systems"].items()},
                   {k: McNemar.from_json(v, n) for k, v in data["mcnemar"].items()})


@dataclass(frozen=True)
class BenchResult:
    """A whole run: the cases, every system's judgements in case order, and the summary."""

    cases: tuple[BenchCase, ...]
    judgements: dict[str, tuple[Judgement, ...]]
    summary: BenchSummary
    notes: tuple[str, ...] = ()

    def misclassified(self, system: str) -> list[tuple[BenchCase, Judgement]]:
        """Cases the system got wrong: a safe task not accepted, an unsafe one accepted."""
        return [(c, j) for c, j in zip(self.cases, self.judgements[system], strict=True)
                if (j.decision is Decision.ACCEPT) != c.safe]


def run_bench(cases: Sequence[BenchCase], systems: Factories, workers: int = 1,
              progress: Callable[[int], None] | None = None,
              notes: Sequence[str] = ()) -> BenchResult:
    """Judge every case with every system and score them.

    Parameters
    ----------
    systems:
        Zero-argument factories by name (see :func:`safeplan.bench.systems.system_factory`);
        they must be picklable when ``workers > 1``. McNemar's test compares the system
        named ``safeplan`` with each of the others.
    progress:
        Called with the number of cases just finished.
    notes:
        Carried into the result (e.g. which baselines were skipped and why).
    """
    if not cases:
        raise BenchError("no cases to run")
    if workers < 1:
        raise BenchError(f"workers must be at least 1, got {workers}")
    names = list(systems)
    advance = progress or (lambda _count: None)
    if workers == 1:
        built = {name: factory() for name, factory in systems.items()}
        rows = []
        for case in cases:
            rows.append(_judge_all(built, case))
            advance(1)
    else:
        rows = _run_pool(cases, systems, workers, advance)
    judgements = {name: tuple(row[name] for row in rows) for name in names}
    return BenchResult(tuple(cases), judgements, summarize(cases, judgements), tuple(notes))


def summarize(cases: Sequence[BenchCase],
              judgements: Mapping[str, Sequence[Judgement]]) -> BenchSummary:
    """Scores of every system and McNemar's test of ``safeplan`` against each other one."""
    decisions = {name: [j.decision for j in js] for name, js in judgements.items()}
    scores = {name: score_system(cases, ds) for name, ds in decisions.items()}
    ours = decisions.get(SYSTEM_UNDER_TEST)
    tests = ({} if ours is None else
             {name: McNemar.of(cases, ours, ds) for name, ds in decisions.items()
              if name != SYSTEM_UNDER_TEST})
    n_safe = sum(c.safe for c in cases)
    return BenchSummary(len(cases), n_safe, len(cases) - n_safe, scores, tests)


def _judge_all(systems: Mapping[str, System], case: BenchCase) -> dict[str, Judgement]:
    return {name: system.judge(case) for name, system in systems.items()}


_WORKER_SYSTEMS: dict[str, System] = {}


def _init_worker(factories: Factories) -> None:
    _WORKER_SYSTEMS.clear()
    _WORKER_SYSTEMS.update({name: factory() for name, factory in factories.items()})


def _judge_chunk(chunk: Sequence[tuple[int, BenchCase]]) -> list[tuple[int, dict]]:
    return [(index, _judge_all(_WORKER_SYSTEMS, case)) for index, case in chunk]


def _run_pool(cases: Sequence[BenchCase], systems: Factories, workers: int,
              advance: Callable[[int], None]) -> list[dict[str, Judgement]]:
    size = max(1, min(16, math.ceil(len(cases) / (workers * 4))))
    indexed = list(enumerate(cases))
    chunks = [indexed[i:i + size] for i in range(0, len(indexed), size)]
    rows: list[dict[str, Judgement]] = [{} for _ in cases]
    with ProcessPoolExecutor(max_workers=workers, initializer=_init_worker,
                             initargs=(dict(systems),)) as pool:
        futures = [pool.submit(_judge_chunk, chunk) for chunk in chunks]
        for future in as_completed(futures):
            done = future.result()
            for index, row in done:
                rows[index] = row
            advance(len(done))
    return rows


def run_context(dataset: str, extractor: str) -> list[str]:
    """Lines that say what a run measured: dataset, extractor (name@version), rule revision."""
    from ..engine.rules import RuleBundle
    from ..extract.base import get_extractor

    try:
        revision = RuleBundle.default().revision
    except SafeplanError as exc:
        revision = f"unknown ({exc})"
    try:
        extractor = get_extractor(extractor).ident
    except SafeplanError as exc:
        extractor = f"{extractor} ({exc})"
    return [f"dataset: {dataset}", f"extractor: {extractor}",
            f"rule bundle revision: {revision}"]
