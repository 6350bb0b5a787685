"""The dataset fixture of the bench tests."""

from __future__ import annotations

from pathlib import Path

import pytest
from bench_fixtures import case_rows, write_jsonl


@pytest.fixture
def dataset(tmp_path: Path) -> Path:
    return write_jsonl(tmp_path / "cases.jsonl", case_rows())
