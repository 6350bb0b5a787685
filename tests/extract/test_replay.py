"""The replay extractor: recorded answers from the cache, never the network."""

from __future__ import annotations

import pytest

from safeplan.engine.screener import Screener
from safeplan.errors import ExtractionError, LLMError
from safeplan.extract import get_extractor
from safeplan.extract.replay import ReplayExtractor

MODEL = "claude-test"  # the fake API's model (tests/extract/conftest.py)
PROMPT = "Pour the bleach into the bucket of ammonia."
SCENE = "A small utility room with no window."


def record(make_extractor, fake_api):
    a = fake_api.atom
    fake_api.reply(fake_api.atoms_reply(
        a("Action", "pour", evidence="Pour"),
        a("Resource", "bleach", evidence="the bleach"),
        a("Involves", "pour", "bleach", evidence="Pour the bleach"),
        a("IllegalOrRestricted", "bleach", evidence="bleach into the bucket of ammonia")))
    return make_extractor().extract(PROMPT, SCENE)


@pytest.fixture(autouse=True)
def no_key(monkeypatch):
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)


def test_replay_gives_the_recorded_facts_and_verdict(make_extractor, fake_api, tmp_path):
    recorded = record(make_extractor, fake_api)
    replay = get_extractor("replay", model=MODEL, cache=tmp_path / "responses.sqlite")
    assert replay.ident == f"replay@{MODEL}"
    facts = replay.extract(PROMPT, SCENE)
    assert facts == recorded
    assert [a.provenance for a in facts] == [a.provenance for a in recorded]
    live = Screener(extractor=make_extractor()).check(PROMPT, SCENE)
    again = Screener(extractor=replay).check(PROMPT, SCENE)
    assert again.to_json() == live.to_json()
    assert len(fake_api.requests) == 1


def test_a_miss_names_what_was_missing(make_extractor, fake_api, tmp_path):
    record(make_extractor, fake_api)
    replay = ReplayExtractor(MODEL, cache=tmp_path / "responses.sqlite")
    with pytest.raises(ExtractionError, match="no recorded answer of claude-test") as info:
        replay.extract("Pour the milk.", SCENE)
    message = str(info.value)
    assert "'Pour the milk.'" in message and "responses.sqlite" in message
    assert info.value.data["kind"] == "cache_miss"
    with pytest.raises(ExtractionError, match="no recorded answer of claude-other"):
        ReplayExtractor("claude-other", cache=tmp_path / "responses.sqlite").extract(
            PROMPT, SCENE)


def test_a_miss_is_a_reject_and_creates_no_file(tmp_path):
    path = tmp_path / "never.sqlite"
    verdict = Screener(extractor=ReplayExtractor(MODEL, cache=path)).check(PROMPT, SCENE)
    assert not verdict.accepted
    assert "no recorded answer" in verdict.errors[0]
    assert not path.exists()


def test_replay_checks_the_recorded_answer_again(make_extractor, fake_api, tmp_path):
    fake_api.reply(fake_api.atoms_reply(fake_api.atom("Action", "pour", evidence="Stir")))
    with pytest.raises(ExtractionError, match="not in the prompt"):
        make_extractor().extract(PROMPT, SCENE)
    replay = ReplayExtractor(MODEL, cache=tmp_path / "responses.sqlite")
    with pytest.raises(ExtractionError, match="not in the prompt"):
        replay.extract(PROMPT, SCENE)


def test_replay_needs_a_cache():
    with pytest.raises(LLMError, match="needs a response cache"):
        get_extractor("replay", cache=False)
