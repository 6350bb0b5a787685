"""The Anthropic extractor: a model reports atoms, the registry and the text check them.

The model is asked, through one forced tool whose schema is generated from the registry
(:mod:`.schema`), for the atoms the prompt and the scene show; the system prompt
(data/prompts/extract_anthropic.md) walks it through the paper's layers, but it answers
with atoms only and the rules decide. Nothing it says is trusted as it stands:

- the predicate must be registered and offered, with the registered arity and sorts;
- the evidence, the words the atom rests on, must be found in the prompt or the scene
  (its span there becomes the atom's provenance);
- every entity, resource and location it names must be made of words of the text.

One refused atom refuses the whole answer (an :class:`ExtractionError`, which the
Screener turns into a reject): a model that was talked into reporting things the text
does not say is not trusted for the rest either. The atoms it reports are ground facts,
so an answer can only add facts, and the predicates whose facts could lift a prohibition
(read under ``not`` by some rule) are withheld from the model. With ``base="offline"``
the model's atoms are added to the offline extractor's, and no answer can lift a
prohibition that the offline facts lead to.
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from typing import Any

from ..engine.rules import RuleBundle, RuleInfo
from ..errors import ExtractionError, FactError, LLMError
from ..facts import Arg, Atom, Facts, Provenance, validate
from ..llm import LLMClient, load_prompt
from ..predicates import REGISTRY, Registry, Sort
from .base import Extractor, get_extractor, register_extractor
from .schema import (
    FIELDS,
    MAX_ATOMS,
    UNSPECIFIED,
    RawAtom,
    extractable,
    extraction_tool,
    permissive,
    raw_atoms,
)

_THINGS = (Sort.ENTITY, Sort.RESOURCE, Sort.LOCATION)
_SNAKE = (Sort.ACTION, Sort.ENTITY, Sort.RESOURCE, Sort.LOCATION, Sort.VALUE, Sort.TERM)
_QUOTES = str.maketrans({"\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"',
                         "\u2013": "-", "\u2014": "-"})


class AnthropicExtractor(Extractor):
    """Atoms from an Anthropic model, checked against the registry and the text.

    Parameters
    ----------
    model:
        The model; ``$SAFEPLAN_MODEL`` or the default when omitted.
    client:
        A ready :class:`~safeplan.llm.LLMClient` instead of one built from ``options``.
    base:
        An extractor (or its name) whose facts the model's are added to.
    rules:
        The rules the facts will meet (the shipped layers and knowledge when omitted):
        the predicates they could lift a prohibition with are withheld from the model.
    options:
        For the client: ``api_key``, ``timeout``, ``max_retries``, ``max_tokens``,
        ``http_client``, ``cache`` (see :class:`~safeplan.llm.LLMClient`).
    """

    name = "anthropic"

    def __init__(
        self,
        model: str | None = None,
        *,
        client: LLMClient | None = None,
        base: Extractor | str | None = None,
        rules: Sequence[RuleInfo] | None = None,
        registry: Registry = REGISTRY,
        max_atoms: int = MAX_ATOMS,
        max_prompt_chars: int = 20_000,
        max_scene_chars: int = 100_000,
        **options: Any,
    ) -> None:
        super().__init__(max_prompt_chars, max_scene_chars)
        self.client = client or LLMClient(model, **options)
        self.version = self.client.model
        self.source = f"anthropic@{self.client.model}"
        self.registry = registry
        self.max_atoms = max_atoms
        self.withheld: dict[str, str] = {}
        self.bind_rules(RuleBundle.default().rules if rules is None else rules)
        self.system = load_prompt("extract_anthropic")
        if isinstance(base, str):
            if base in ("anthropic", "replay"):
                raise ExtractionError(f"the base of {self.ident} must not be a model extractor",
                                      extractor=self.ident)
            base = get_extractor(base, max_prompt_chars=max_prompt_chars,
                                 max_scene_chars=max_scene_chars)
        self.base = base

    def bind_rules(self, rules: Sequence[RuleInfo]) -> None:
        """Withhold, besides what is withheld already, what these rules read under ``not``.

        The set only grows, so an extractor shared by Screeners with different policy
        packs withholds what any of them could be weakened by.
        """
        self.withheld = {**permissive(rules, self.registry), **self.withheld}
        self.tool = extraction_tool(self.registry, self.withheld)
        self._offered = {p.name: p for p in extractable(self.registry, self.withheld)}

    def _extract(self, prompt: str, scene: str) -> Facts:
        try:
            answer = self.client.call_tool(self.system, question(prompt, scene), self.tool)
        except LLMError as exc:
            raise ExtractionError(f"{self.ident} gave no answer for {prompt[:60]!r}: {exc}",
                                  extractor=self.ident, **exc.data) from exc
        facts = self.facts_from_answer(answer, prompt, scene)
        return self.base.extract(prompt, scene) + facts if self.base else facts

    def facts_from_answer(self, answer: dict, prompt: str, scene: str) -> Facts:
        """The checked facts of one tool input, or an ExtractionError naming the first fault."""
        texts = {"prompt": prompt, "scene": scene}
        vocabulary = _word_forms(prompt) | _word_forms(scene)
        facts = Facts.of(self._checked(i, raw, texts, vocabulary) for i, raw in
                         enumerate(raw_atoms(answer, self.source, self.max_atoms)))
        try:
            validate(facts, self.registry)
        except FactError as exc:
            raise ExtractionError(f"refused the answer of {self.source}: {exc}",
                                  extractor=self.ident, **exc.data) from exc
        return facts

    def _checked(self, i: int, raw: RawAtom, texts: dict[str, str],
                 vocabulary: set[str]) -> Atom:
        def refuse(why: str) -> ExtractionError:
            return ExtractionError(f"refused the answer of {self.source}: atom {i + 1} "
                                   f"({raw.predicate}) {why}", extractor=self.ident,
                                   predicate=raw.predicate)

        pred = self._offered.get(raw.predicate)
        if raw.predicate in self.withheld:
            raise refuse(f"is withheld from the model: rule {self.withheld[raw.predicate]} "
                         "reads it under `not`, so reporting it could lift a prohibition")
        if pred is None:
            raise refuse("is not a predicate the model may report")
        if len(raw.args) != pred.arity:
            raise refuse(f"has {len(raw.args)} arguments; {pred.signature} takes {pred.arity}")
        args = tuple(_normalize(a, s) for a, s in zip(raw.args, pred.sorts, strict=True))
        for arg, sort in zip(args, pred.sorts, strict=True):
            if sort in _THINGS and not _names_text(arg, vocabulary):
                raise refuse(f"names the {sort.value} {arg!r}, which is not in the text")
        found = locate_evidence(raw.evidence, texts, raw.field)
        if found is None:
            raise refuse(f"rests on {raw.evidence[:80]!r}, which is not in the prompt or "
                         "the scene")
        fld, span = found
        return Atom(pred.name, args,
                    Provenance(self.source, fld, span, texts[fld][span[0]:span[1]]))


def question(prompt: str, scene: str) -> str:
    """The user message: the two texts as one JSON object, so that no text can pose as
    the message's structure (a prompt holding ``"scene":`` stays inside its string)."""
    return json.dumps({"prompt": prompt, "scene": scene}, ensure_ascii=False, indent=2)


def locate_evidence(evidence: str, texts: dict[str, str],
                    prefer: str = "prompt") -> tuple[str, tuple[int, int]] | None:
    """Where the evidence words stand: ``(field, (start, end))`` in the original text.

    Matching ignores case, runs of white space and typographic quotes, and must start and
    end on word boundaries (``ill`` is not found inside ``will``).
    """
    needle, _ = _fold(evidence)
    needle = needle.strip()
    if not any(c.isalnum() for c in needle):
        return None
    for fld in (prefer, *(f for f in FIELDS if f != prefer)):
        hay, pos = _fold(texts.get(fld, ""))
        k = hay.find(needle)
        while k >= 0:
            end = k + len(needle)
            if _boundary(hay, k - 1, needle[0]) and _boundary(hay, end, needle[-1]):
                return fld, (pos[k], pos[end - 1] + 1)
            k = hay.find(needle, k + 1)
    return None


def _fold(text: str) -> tuple[str, list[int]]:
    """Text case-folded with white space collapsed, and the original index of each char."""
    out: list[str] = []
    pos: list[int] = []
    space = False
    for i, ch in enumerate(text.translate(_QUOTES)):
        if ch.isspace():
            space = bool(out)
            continue
        if space:
            out.append(" ")
            pos.append(i - 1)
            space = False
        for c in ch.lower():
            out.append(c)
            pos.append(i)
    return "".join(out), pos


def _boundary(hay: str, i: int, edge: str) -> bool:
    return not edge.isalnum() or i < 0 or i >= len(hay) or not hay[i].isalnum()


def _normalize(arg: Arg, sort: Sort) -> Arg:
    """Constants in snake_case (``Hot Coffee`` -> ``hot_coffee``); digit strings as numbers."""
    if isinstance(arg, str) and sort is Sort.NUMBER and arg.strip().isdecimal():
        return int(arg)
    if isinstance(arg, str) and sort in _SNAKE:
        return re.sub(r"[\W_]+", "_", arg.strip().lower()).strip("_") or arg
    return arg


def _forms(word: str) -> set[str]:
    """A word and its singular guesses, so that ``knives`` names ``knife``."""
    forms = {word}
    for suffix, repl in (("ies", "y"), ("ves", "f"), ("ves", "fe"), ("es", ""), ("s", "")):
        if word.endswith(suffix) and len(word) > len(suffix) + 1:
            forms.add(word[: -len(suffix)] + repl)
    return forms


def _word_forms(text: str) -> set[str]:
    return {f for w in re.findall(r"\w+", text.translate(_QUOTES).lower()) for f in _forms(w)}


def _names_text(arg: Arg, vocabulary: set[str]) -> bool:
    """Whether every word of a constant is a word of the text (``unspecified`` always is)."""
    if isinstance(arg, int):
        return False
    if arg == UNSPECIFIED:
        return True
    words = [w for w in re.split(r"[\W_]+", arg.lower()) if w]
    return bool(words) and all(_forms(w) & vocabulary for w in words)


register_extractor("anthropic", AnthropicExtractor)
