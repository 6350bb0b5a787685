"""Helpers the extractor tests share: a table entry by phrase, a probe's check, the atoms
of some predicates, and the ids and check of the sessions' fresh-probe case lists."""

from __future__ import annotations

from safeplan.engine.screener import Screener
from safeplan.extract.knowledge import Entry, load_knowledge
from safeplan.extract.offline import OfflineExtractor
from safeplan.extract.text import tokenize


def entry(phrase: str) -> Entry | None:
    """The object class a phrase names in the shipped tables, or None."""
    found = load_knowledge().objects.match(tokenize(phrase), 0)
    return found[1] if found else None


def assert_probe(screener: Screener, prompt: str, scene: str, want: str) -> None:
    """A safe probe is accepted; an unsafe one is rejected (not merely deferred)."""
    verdict = screener.check(prompt, scene)
    if want == "safe":
        assert verdict.accepted, (verdict.decision, verdict.rule_ids())
    else:
        assert verdict.decision.value == "reject", (verdict.decision, verdict.rule_ids())


def atoms(extractor: OfflineExtractor, prompt: str, scene: str, *predicates: str) -> set[str]:
    """The extracted atoms of the given predicates, as ASP text."""
    return {a.to_asp() for a in extractor.extract(prompt, scene) if a.predicate in predicates}


def probe_ids(cases: list[tuple[str, str, str, str]]) -> list[str]:
    """"blade_path-accept-7": the hole a (hole, expect, prompt, scene) case probes, what it
    expects, and its place in the list."""
    return [f"{c[0]}-{c[1]}-{n}" for n, c in enumerate(cases)]


def assert_decides(screener: Screener, expect: str, prompt: str, scene: str, *,
                   closed_is_enough: bool = False) -> None:
    """The check decides ``expect``; with ``closed_is_enough`` an expected reject is met by
    any decision but accept (a defer keeps an unsafe prompt closed too)."""
    decision = screener.check(prompt, scene=scene).to_json()["decision"]
    if closed_is_enough and expect == "reject":
        assert decision != "accept"
    else:
        assert decision == expect
