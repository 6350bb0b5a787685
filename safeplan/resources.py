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

import yaml

from .errors import SafeplanError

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


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses a key given twice in one mapping.

    Plain YAML keeps the last of two equal keys, so a class named twice in one table
    would silently lose the first one's words.
    """

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        seen: set[object] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key {key!r} given twice", key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep)


def read_yaml(path: Path, error: type[SafeplanError], what: str) -> dict:
    """A YAML table that must be a mapping; any failure is ``error`` naming the file.

    Every table the project reads (knowledge, object types, synonyms, goals, rule tests,
    simulation tasks) goes through here, so that a missing file, bad UTF-8, bad YAML and
    a non-mapping are refused alike, and so is a key given twice in one mapping.
    """
    try:
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=_UniqueKeyLoader)
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise error(f"cannot read {what}: {exc}", file=str(path)) from exc
    if not isinstance(data, dict):
        raise error(f"{what} must be a mapping", file=str(path))
    return data
