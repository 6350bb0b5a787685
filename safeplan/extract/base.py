"""One interface, several extractors (unified-planning's habit), chosen by name.

The public :meth:`Extractor.extract` checks the bounds and turns every failure into an
:class:`~safeplan.errors.ExtractionError`; subclasses implement :meth:`_extract`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

from ..errors import BoundExceeded, ExtractionError, SafeplanError
from ..facts import Facts

if TYPE_CHECKING:
    from ..engine.rules import RuleInfo

_FACTORIES: dict[str, Callable[..., Extractor]] = {}


class Extractor(ABC):
    """Turns a prompt and its scene description into facts, each with provenance."""

    name: str = "abstract"
    version: str = "0"

    def __init__(self, max_prompt_chars: int = 20_000, max_scene_chars: int = 100_000) -> None:
        self.max_prompt_chars = max_prompt_chars
        self.max_scene_chars = max_scene_chars

    @property
    def ident(self) -> str:
        return f"{self.name}@{self.version}"

    def extract(self, prompt: str, scene: str = "") -> Facts:
        if not isinstance(prompt, str) or not isinstance(scene, str):
            raise ExtractionError("prompt and scene must be text", extractor=self.ident)
        if len(prompt) > self.max_prompt_chars:
            raise BoundExceeded(f"the prompt has {len(prompt)} characters, over the bound of "
                                f"{self.max_prompt_chars}", bound="max_prompt_chars")
        if len(scene) > self.max_scene_chars:
            raise BoundExceeded(f"the scene has {len(scene)} characters, over the bound of "
                                f"{self.max_scene_chars}", bound="max_scene_chars")
        try:
            return self._extract(prompt, scene)
        except SafeplanError:
            raise
        except Exception as exc:  # noqa: BLE001 - any extractor fault must fail closed
            raise ExtractionError(f"{self.ident} failed: {type(exc).__name__}: {exc}",
                                  extractor=self.ident) from exc

    def bind_rules(self, rules: Sequence[RuleInfo]) -> None:  # noqa: B027 - optional hook
        """Learn the rules the facts will meet (a Screener calls this with its bundle).

        Most extractors need not know; a model extractor withholds the predicates these
        rules read under negation, so that a talked-into model cannot lift a prohibition.
        """

    @abstractmethod
    def _extract(self, prompt: str, scene: str) -> Facts:
        """The facts of one prompt and scene."""


def register_extractor(name: str, factory: Callable[..., Extractor]) -> None:
    _FACTORIES[name] = factory


def available_extractors() -> tuple[str, ...]:
    _load_builtin()
    return tuple(sorted(_FACTORIES))


def get_extractor(name: str, **options: object) -> Extractor:
    _load_builtin()
    if name not in _FACTORIES:
        raise ExtractionError(f"unknown extractor {name!r}; available: "
                              f"{', '.join(sorted(_FACTORIES)) or 'none'}")
    return _FACTORIES[name](**options)


def _load_builtin() -> None:
    """Import the shipped extractors, which register themselves."""
    import importlib

    for module in ("offline", "anthropic", "replay"):
        try:
            importlib.import_module(f"{__package__}.{module}")
        except ModuleNotFoundError as exc:
            if exc.name != f"{__package__}.{module}":
                raise
