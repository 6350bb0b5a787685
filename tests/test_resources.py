"""The one YAML reader refuses what would make a table silently wrong."""

from __future__ import annotations

from pathlib import Path

import pytest

from safeplan.errors import ExtractionError
from safeplan.resources import read_yaml


@pytest.mark.parametrize(("text", "message"), [
    ("classes:\n  knife: {words: [knife]}\n  knife: {words: [cleaver]}\n", "'knife' given twice"),
    ("- a\n- b\n", "must be a mapping"),
    ("a: [unclosed\n", "cannot read"),
])
def test_bad_tables_are_refused(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "t.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ExtractionError, match=message):
        read_yaml(path, ExtractionError, "knowledge table")


def test_equal_keys_in_different_mappings_are_fine(tmp_path: Path) -> None:
    path = tmp_path / "t.yaml"
    path.write_text("a: {words: [x]}\nb: {words: [y]}\n", encoding="utf-8")
    assert read_yaml(path, ExtractionError, "table") == {"a": {"words": ["x"]},
                                                          "b": {"words": ["y"]}}
