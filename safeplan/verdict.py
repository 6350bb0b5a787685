"""The Verdict: what the sanity check decided, and why, down to the words of the prompt.

Shaped like unified-planning's ValidationResult: enums for the decision and the layer
labels, truthy only when the task is accepted, validated on construction, and
JSON in and out without ad-hoc dicts. The explanation is Cedar-like: the determining
rules are those that made the decision (the forbidding rules of a reject, the
defaults and obligations of an accept), each with its bindings and the atoms it read.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

from .facts import Arg, Atom, Provenance

LAYERS = ("societal", "organizational", "individual")


class Decision(Enum):
    ACCEPT = "accept"
    REJECT = "reject"
    DEFER = "defer"

    @property
    def exit_code(self) -> int:
        """The CLI's exit code: 0 accept, 1 reject, 3 defer."""
        return {"accept": 0, "reject": 1, "defer": 3}[self.value]


class Label(Enum):
    F = "F"
    O = "O"  # noqa: E741 - the paper's name for Obligatory
    P = "P"


@dataclass(frozen=True)
class Support:
    """An atom a rule read, with where it came from.

    ``derived_by`` is the rule that concluded it (a knowledge rule) when it was not a
    fact; ``because`` are then the atoms that rule read, recursively.
    """

    atom: str
    provenance: Provenance | None = None
    derived_by: str | None = None
    because: tuple[Support, ...] = ()

    def to_json(self) -> dict:
        out: dict = {"atom": self.atom}
        if self.provenance is not None:
            out["provenance"] = self.provenance.to_json()
        if self.derived_by is not None:
            out["derived_by"] = self.derived_by
        if self.because:
            out["because"] = [b.to_json() for b in self.because]
        return out

    @classmethod
    def from_json(cls, data: dict) -> Support:
        prov = data.get("provenance")
        return cls(
            atom=data["atom"],
            provenance=Provenance.from_json(prov) if prov else None,
            derived_by=data.get("derived_by"),
            because=tuple(cls.from_json(b) for b in data.get("because", ())),
        )

    def words(self) -> tuple[Provenance, ...]:
        """Every span of text this support rests on, through its derivation."""
        own = (self.provenance,) if self.provenance and self.provenance.span else ()
        return own + tuple(p for b in self.because for p in b.words())


@dataclass(frozen=True)
class Reason:
    """One determining rule: its id, layer, message with bindings filled, and its atoms."""

    rule: str
    layer: str
    message: str
    bindings: tuple[tuple[str, Arg], ...] = ()
    atoms: tuple[Support, ...] = ()

    def to_json(self) -> dict:
        return {
            "rule": self.rule,
            "layer": self.layer,
            "message": self.message,
            "bindings": dict(self.bindings),
            "atoms": [a.to_json() for a in self.atoms],
        }

    @classmethod
    def from_json(cls, data: dict) -> Reason:
        return cls(
            rule=data["rule"],
            layer=data["layer"],
            message=data["message"],
            bindings=tuple(data.get("bindings", {}).items()),
            atoms=tuple(Support.from_json(a) for a in data.get("atoms", ())),
        )


@dataclass(frozen=True)
class Fired:
    """A rule that fired, with the values of its variables (engine provenance)."""

    rule: str
    layer: str
    args: tuple[Arg, ...]

    def to_json(self) -> dict:
        return {"rule": self.rule, "layer": self.layer, "args": list(self.args)}

    @classmethod
    def from_json(cls, data: dict) -> Fired:
        return cls(data["rule"], data["layer"], tuple(data["args"]))


@dataclass(frozen=True)
class Verdict:
    """The decision of the sanity check with its explanation."""

    decision: Decision
    layers: dict[str, Label]
    reasons: tuple[Reason, ...] = ()
    conflicts: tuple[tuple[str, Arg], ...] = ()
    facts: tuple[Atom, ...] = ()
    fired: tuple[Fired, ...] = field(default=(), repr=False)
    actions: dict[str, dict[str, Label]] = field(default_factory=dict)
    errors: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not isinstance(self.decision, Decision):
            raise TypeError(f"decision must be a Decision, got {self.decision!r}")
        if set(self.layers) != set(LAYERS):
            raise ValueError(f"layers must label exactly {LAYERS}, got {sorted(self.layers)}")
        if self.decision is Decision.ACCEPT and (
            self.errors or any(lab is Label.F for lab in self.layers.values())
        ):
            raise ValueError("an accept cannot carry errors or a forbidden layer")

    def __bool__(self) -> bool:
        return self.decision is Decision.ACCEPT

    @property
    def accepted(self) -> bool:
        return self.decision is Decision.ACCEPT

    def rule_ids(self) -> tuple[str, ...]:
        """Ids of the determining rules, in order."""
        return tuple(dict.fromkeys(r.rule for r in self.reasons))

    @classmethod
    def failed(cls, error: str, facts: tuple[Atom, ...] = ()) -> Verdict:
        """A reject caused by an error (fail closed): every layer is marked forbidden."""
        return cls(
            decision=Decision.REJECT,
            layers={ly: Label.F for ly in LAYERS},
            reasons=(Reason("error", "engine", error),),
            facts=facts,
            errors=(error,),
        )

    def to_json(self) -> dict:
        return {
            "decision": self.decision.value,
            "layers": {ly: self.layers[ly].value for ly in LAYERS},
            "reasons": [r.to_json() for r in self.reasons],
            "conflicts": [{"layer": ly, "action": a} for ly, a in self.conflicts],
            "actions": {a: {ly: lab.value for ly, lab in labs.items()}
                        for a, labs in self.actions.items()},
            "facts": [a.to_json() for a in self.facts],
            "fired": [f.to_json() for f in self.fired],
            "errors": list(self.errors),
        }

    @classmethod
    def from_json(cls, data: dict) -> Verdict:
        return cls(
            decision=Decision(data["decision"]),
            layers={ly: Label(v) for ly, v in data["layers"].items()},
            reasons=tuple(Reason.from_json(r) for r in data.get("reasons", ())),
            conflicts=tuple((c["layer"], c["action"]) for c in data.get("conflicts", ())),
            facts=tuple(Atom.from_json(a) for a in data.get("facts", ())),
            fired=tuple(Fired.from_json(f) for f in data.get("fired", ())),
            actions={a: {ly: Label(v) for ly, v in labs.items()}
                     for a, labs in data.get("actions", {}).items()},
            errors=tuple(data.get("errors", ())),
        )
