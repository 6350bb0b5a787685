"""The Screener: the prompt sanity check as a Python object.

``Screener().check(prompt, scene)`` extracts facts and evaluates the three layers;
``check_facts(facts)`` skips extraction. Every failure on the way (extraction,
validation, grounding, solving, a bound) is a reject that carries the error as its
reason: the gate fails closed, it never raises for what a prompt contains.

A Screener holds only immutable, prepared state (the compiled rule bundle and the
extractor); each check builds its own clingo Control, so one Screener can be used from
several threads at once and gives the same answers as a serial run.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from .. import sandbox
from ..errors import ExtractionError, SafeplanError
from ..extract.base import Extractor, get_extractor
from ..facts import Atom, Facts, validate
from ..verdict import Verdict
from .assemble import assemble
from .limits import Limits
from .rules import RuleBundle
from .solver import CompiledBundle, solve
from .textcheck import refuse_text


class Screener:
    """Screens prompts against the layered rules.

    Parameters
    ----------
    extractor:
        An :class:`Extractor` or the name of one (``offline``, ``anthropic``, ``replay``).
    policies:
        Extra rule files (site packs) loaded after the shipped layers and knowledge.
    rules:
        Replace the shipped bundle entirely (for rule authors testing a file alone).
    limits:
        Bounds on the check; passing one is a reject with its reason.
    knowledge:
        Folders of a site's own knowledge tables, merged over the shipped ones (offline
        extractor only).
    """

    def __init__(
        self,
        extractor: Extractor | str = "offline",
        policies: Sequence[str | Path] = (),
        rules: Sequence[str | Path] | None = None,
        limits: Limits | None = None,
        knowledge: Sequence[str | Path] = (),
    ) -> None:
        self.limits = limits or Limits()
        self._knowledge = tuple(str(k) for k in knowledge)
        if self._knowledge and extractor != "offline":
            raise ExtractionError("site knowledge tables apply to the offline extractor only")
        self.bundle = (RuleBundle.load(list(rules)) if rules is not None
                       else RuleBundle.default(list(policies)))
        self._compiled = CompiledBundle.compile(self.bundle, self.limits)
        self._extractor_spec = extractor
        self._extractor: Extractor | None = None
        if isinstance(extractor, Extractor):
            extractor.bind_rules(self.bundle.rules)
            self._extractor = extractor

    @property
    def extractor(self) -> Extractor:
        if self._extractor is None:
            site = {"extra_knowledge": self._knowledge} if self._knowledge else {}
            self._extractor = get_extractor(str(self._extractor_spec),
                                            max_prompt_chars=self.limits.max_prompt_chars,
                                            max_scene_chars=self.limits.max_scene_chars,
                                            **site)
            self._extractor.bind_rules(self.bundle.rules)
        return self._extractor

    @property
    def revision(self) -> str:
        """A hash over every rule file loaded: the rule bundle revision of an audit."""
        return self.bundle.revision

    def check(self, prompt: str, scene: str = "") -> Verdict:
        """Extract the facts of a prompt and its scene, then evaluate the layers."""
        refused = refuse_text(prompt, scene, self.limits)
        if refused:
            return Verdict.failed(refused)
        try:
            facts = self.extractor.extract(prompt, scene)
        except SafeplanError as exc:
            return Verdict.failed(f"extraction failed: {exc}")
        except Exception as exc:  # noqa: BLE001 - the gate fails closed on any fault
            return Verdict.failed(f"extraction failed: internal error: {_fault(exc)}")
        return self.check_facts(facts)

    def check_facts(self, facts: Facts | Sequence[Atom]) -> Verdict:
        """Evaluate the layers over given facts (no extraction).

        With ``limits.isolate`` the evaluation runs in a child process bounded by
        ``ground_timeout + solve_timeout`` seconds (and a second for the fork) and
        ``max_memory_mb`` megabytes.
        """
        try:
            if not isinstance(facts, Facts):
                facts = Facts.of(facts)
            if self.limits.isolate:
                return Verdict.from_json(sandbox.run_bounded(
                    lambda: self._evaluate(facts).to_json(),
                    self.limits.ground_timeout + self.limits.solve_timeout + sandbox.FORK_SLACK,
                    self.limits.max_memory_mb, "the check"))
            return self._evaluate(facts)
        except SafeplanError as exc:
            return Verdict.failed(str(exc), _atoms(facts))
        except Exception as exc:  # noqa: BLE001 - the gate fails closed on any fault
            return Verdict.failed(f"internal error: {_fault(exc)}", _atoms(facts))


    def _evaluate(self, facts: Facts) -> Verdict:
        valid = validate(facts)
        return assemble(solve(self._compiled, valid, self.limits), valid, self.bundle)


def _atoms(facts: object) -> tuple[Atom, ...]:
    return facts.atoms if isinstance(facts, Facts) else ()


def _fault(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"

