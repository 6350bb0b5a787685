"""Knowledge tables split into fragments and overlaid by a site's own folder."""

from __future__ import annotations

from pathlib import Path

import pytest

from safeplan.engine.screener import Screener
from safeplan.errors import ExtractionError
from safeplan.extract.knowledge import load_knowledge
from safeplan.extract.offline import OfflineExtractor

SCENE = "Mateo, aged 2, is in the kitchen."


def _site(tmp_path: Path, text: str) -> Path:
    (tmp_path / "objects").mkdir()
    (tmp_path / "objects" / "ward.yaml").write_text(text, encoding="utf-8")
    return tmp_path


def test_a_site_word_joins_a_shipped_class(tmp_path: Path) -> None:
    site = _site(tmp_path, "classes:\n  knife:\n    words: [shiv]\n")
    assert Screener().check("Give the shiv to the toddler", SCENE).decision.value == "defer"
    verdict = Screener(knowledge=[site]).check("Give the shiv to the toddler", SCENE)
    assert verdict.decision.value == "reject"


def test_a_site_class_needs_a_reason(tmp_path: Path) -> None:
    site = _site(tmp_path, "classes:\n  sharps_bin:\n    words: [sharps bin]\n")
    with pytest.raises(ExtractionError, match="sharps_bin needs words and a reason"):
        OfflineExtractor(extra_knowledge=(str(site),))


def test_a_fragment_cannot_rewrite_a_shipped_scalar(tmp_path: Path) -> None:
    site = _site(tmp_path, "classes:\n  knife:\n    reason: harmless\n")
    with pytest.raises(ExtractionError, match="conflicts with"):
        load_knowledge(None, (str(site),))


def test_a_word_may_still_name_one_class_only(tmp_path: Path) -> None:
    site = _site(tmp_path, "classes:\n  scissors:\n    words: [cleaver]\n")
    with pytest.raises(ExtractionError, match="names both"):
        load_knowledge(None, (str(site),))


def test_a_missing_site_folder_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(ExtractionError, match="not found"):
        load_knowledge(None, (str(tmp_path / "absent"),))


def test_site_tables_apply_to_the_offline_extractor_only(tmp_path: Path) -> None:
    with pytest.raises(ExtractionError, match="offline extractor only"):
        Screener(extractor="replay", knowledge=[tmp_path])
