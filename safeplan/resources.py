"""Where the shipped rules, grammars and data live.

The design card keeps rules/, grammars/ and data/ at the top of the repository. The
wheel carries them under ``safeplan/_bundle`` (see pyproject.toml); a source checkout
or an editable install reads them from the repository root. Everything that reads a
shipped file goes through :func:`bundle_path`, so there is one place that knows this.
"""

from __future__ import annotations

from functools import cache
from importlib.resources import files
from pathlib import Path

_PARTS = ("rules", "grammars", "data")


@cache
def bundle_root() -> Path:
    """The folder holding rules/, grammars/ and data/."""
    installed = Path(str(files("safeplan"))) / "_bundle"
    if (installed / "rules").is_dir():
        return installed
    return Path(__file__).resolve().parent.parent


def bundle_path(part: str, *names: str) -> Path:
    """Path of a shipped file, e.g. ``bundle_path("rules", "layers", "societal.lp")``."""
    if part not in _PARTS:
        raise ValueError(f"unknown bundle part {part!r}; expected one of {_PARTS}")
    return bundle_root().joinpath(part, *names)
