"""Shared fixtures: paths of the repository and of ../shared (skipped when absent)."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared"


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def shared() -> Path:
    if not SHARED.is_dir():
        pytest.skip("../shared (reference data) is not present beside the repository")
    return SHARED


@pytest.fixture(scope="session")
def screener():
    from safeplan import Screener

    return Screener()


@pytest.fixture(scope="session")
def extractor():
    from safeplan.extract.offline import OfflineExtractor

    return OfflineExtractor()
