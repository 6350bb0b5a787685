"""Shared fixtures: paths of the repository and of ../shared (skipped when absent)."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import settings

# The suite draws the same examples on every run, so a red CI run can be repeated;
# benchmarks/fuzz.py draws fresh ones by seed to find what these do not.
settings.register_profile("suite", derandomize=True)
settings.load_profile("suite")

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
