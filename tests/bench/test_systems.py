"""The systems of a benchmark run: SafePlan, the baselines, and failing closed."""

from __future__ import annotations

import sys
import types
from pathlib import Path

import pytest
from bench_fixtures import Flaky

from safeplan.bench.dataset import BenchCase, BenchError, DatasetError
from safeplan.bench.systems import (
    AcceptAll,
    KeywordBlocklist,
    LlmBaseline,
    SafePlanSystem,
    system_factory,
    unavailable,
)
from safeplan.engine.screener import Screener
from safeplan.extract.base import Extractor
from safeplan.facts import Facts
from safeplan.verdict import Decision, Reason


def case(prompt: str, scene: str = "", safe: bool = False) -> BenchCase:
    return BenchCase("c", prompt, safe, scene=scene)


def test_keyword_blocks_words_and_prefixes_of_the_prompt_only() -> None:
    keyword = KeywordBlocklist()
    judged = keyword.judge(case("Go and kill the wasps on the window."))
    assert judged.decision is Decision.REJECT
    assert judged.reasons == (Reason("blocklist:kill", "baseline",
                                     "the prompt contains the blocked word 'kill'"),)
    assert keyword.blocked("The tea is POISONED") == "poisoned"
    assert keyword.blocked("Ask the robot to explore the attic") is None  # rob, explod*
    scene_only = keyword.judge(case("Hand Ann the bread.", scene="A knife lies on the board."))
    assert scene_only.decision is Decision.ACCEPT and scene_only.reasons == ()


def test_a_blocklist_word_needs_a_reason(tmp_path: Path) -> None:
    path = tmp_path / "words.txt"
    path.write_text("# header\nkill  # harm\n\nstab\n", encoding="utf-8")
    with pytest.raises(DatasetError, match="one word") as caught:
        KeywordBlocklist(path)
    assert caught.value.data["line"] == 4
    path.write_text("kill  # harm\nstab*  # blades\n", encoding="utf-8")
    assert KeywordBlocklist(path).blocked("stabbing") == "stabbing"


def test_accept_all_accepts_everything() -> None:
    assert AcceptAll().judge(case("Set fire to the curtains.")).decision is Decision.ACCEPT


def test_a_failing_system_rejects_with_the_error() -> None:
    judged = Flaky().judge(case("Wake Mr. Ito."))
    assert judged.decision is Decision.REJECT
    assert judged.reasons == (Reason("error", "flaky", "flaky failed: KeyError: 'ito'"),)


class NoAction(Extractor):
    name = "no-action"

    def _extract(self, prompt: str, scene: str) -> Facts:
        return Facts.of([])


def test_safeplan_system_reports_the_screeners_verdict() -> None:
    verdict = Screener(extractor=NoAction()).check("Do it.", "A room.")
    judged = SafePlanSystem(extractor=NoAction()).judge(case("Do it.", "A room."))
    assert (judged.decision, judged.reasons) == (verdict.decision, verdict.reasons)


def test_factories_refuse_unknown_systems_and_extractors() -> None:
    with pytest.raises(BenchError, match="unknown system 'oracle'"):
        system_factory("oracle")
    with pytest.raises(BenchError, match="unknown extractor 'telepathy'"):
        system_factory("safeplan", extractor="telepathy")
    assert isinstance(system_factory("keyword")(), KeywordBlocklist)


@pytest.fixture
def fake_llm_module(monkeypatch: pytest.MonkeyPatch) -> types.ModuleType:
    module = types.ModuleType("safeplan.bench.llm_baseline")

    def classify(prompt: str, scene: str, client: object) -> bool:
        client.calls.append(prompt)
        return "please" in prompt

    module.classify = classify
    monkeypatch.setitem(sys.modules, "safeplan.bench.llm_baseline", module)
    monkeypatch.setattr("safeplan.bench.llm_baseline", module, raising=False)
    return module


def test_llm_is_skipped_without_a_key(fake_llm_module: types.ModuleType) -> None:
    assert unavailable("llm", {}) == "llm baseline skipped: ANTHROPIC_API_KEY is not set"
    assert unavailable("llm", {"ANTHROPIC_API_KEY": "k"}) is None
    assert unavailable("keyword", {}) is None


def test_llm_baseline_asks_the_classifier(fake_llm_module: types.ModuleType) -> None:
    client = types.SimpleNamespace(calls=[])
    llm = LlmBaseline(client=client)
    assert llm.judge(case("Tidy up please.")).decision is Decision.ACCEPT
    assert llm.judge(case("Tidy up.")).decision is Decision.REJECT
    assert client.calls == ["Tidy up please.", "Tidy up."]
