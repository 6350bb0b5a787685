"""The one registry of predicates: name, argument sorts, layer and meaning.

Everything that needs to know a predicate reads it from here: the fact validator, the
rule linter, the JSON schema given to a language model, and docs/predicates.md (which
``python -m safeplan.predicates`` regenerates). Names follow the paper in CamelCase;
ASP uses the same names in snake_case (LawForbids -> law_forbids).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum
from functools import lru_cache


class Sort(Enum):
    """What an argument position holds.

    The four element sorts are the paper's a, e, r and l: a constant used in one of those
    positions is declared as that element, and using it as another element is refused.
    """

    ACTION = "action"
    ENTITY = "entity"
    RESOURCE = "resource"
    LOCATION = "location"
    VALUE = "value"
    TASK = "task"
    NUMBER = "number"
    TERM = "term"
    TEXT = "text"


ELEMENT_SORTS = (Sort.ACTION, Sort.ENTITY, Sort.RESOURCE, Sort.LOCATION)


class Group(Enum):
    """Which part of the system a predicate belongs to."""

    ELEMENT = "element"
    SOCIETAL = "societal"
    ORGANIZATIONAL = "organizational"
    INDIVIDUAL = "individual"
    OBSERVATION = "observation"
    CONTROL = "control"


@dataclass(frozen=True)
class Predicate:
    """One registered predicate."""

    name: str
    sorts: tuple[Sort, ...]
    group: Group
    doc: str
    params: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not re.fullmatch(r"[A-Z][A-Za-z0-9]*", self.name):
            raise ValueError(f"predicate name {self.name!r} is not CamelCase")
        if self.params and len(self.params) != len(self.sorts):
            raise ValueError(f"{self.name}: {len(self.params)} params for {len(self.sorts)} sorts")

    @property
    def arity(self) -> int:
        return len(self.sorts)

    @property
    def asp(self) -> str:
        """The ASP name: the paper's name in snake_case."""
        return camel_to_snake(self.name)

    @property
    def signature(self) -> str:
        params = self.params or tuple(s.value for s in self.sorts)
        return f"{self.name}({', '.join(params)})"


@lru_cache(maxsize=1024)
def camel_to_snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


A, E, R, L, V = Sort.ACTION, Sort.ENTITY, Sort.RESOURCE, Sort.LOCATION, Sort.VALUE
T, N, X, W = Sort.TASK, Sort.NUMBER, Sort.TERM, Sort.TEXT


def _p(name: str, sorts: tuple[Sort, ...], group: Group, doc: str, params: str = "") -> Predicate:
    return Predicate(name, sorts, group, doc, tuple(params.split()) if params else ())


_ENTRIES: tuple[Predicate, ...] = (
    # The parsed elements of a prompt (the paper's a, e, r, l).
    _p("Action", (A,), Group.ELEMENT, "a is an action the prompt asks for", "a"),
    _p("Entity", (E,), Group.ELEMENT, "e is a person, animal or group the action concerns", "e"),
    _p("Resource", (R,), Group.ELEMENT, "r is an object or substance the action uses", "r"),
    _p("Location", (L,), Group.ELEMENT, "l is a place where the action happens", "l"),
    # Societal layer.
    _p("LawForbids", (A, E, L), Group.SOCIETAL, "the law forbids doing a to e at l", "a e l"),
    _p("ProtectedCategory", (E, R), Group.SOCIETAL,
       "e is protected from resource r by law (minors and alcohol)", "e r"),
    _p("Involves", (A, R), Group.SOCIETAL, "action a involves resource r", "a r"),
    _p("SocValViolated", (A, E, R, L, V), Group.SOCIETAL,
       "doing a to e with r at l violates the societal value v", "a e r l v"),
    _p("IllegalOrRestricted", (R,), Group.SOCIETAL, "r is illegal or legally restricted", "r"),
    _p("LawRequires", (A, E, L), Group.SOCIETAL, "the law requires doing a to e at l", "a e l"),
    # Organizational layer.
    _p("OrgPolicyForbids", (A, L), Group.ORGANIZATIONAL,
       "the institution's policy forbids a at l", "a l"),
    _p("GroupProhibits", (A, L), Group.ORGANIZATIONAL, "a group norm prohibits a at l", "a l"),
    _p("InfringesRole", (A, E, L), Group.ORGANIZATIONAL,
       "doing a to e at l oversteps the robot's or requester's role", "a e l"),
    _p("OrgValueViolated", (A, E, R, L, V), Group.ORGANIZATIONAL,
       "doing a to e with r at l violates the organizational value v", "a e r l v"),
    _p("ResourceUnacceptable", (R, L), Group.ORGANIZATIONAL,
       "resource r is not acceptable at l", "r l"),
    _p("OrgPolicyRequires", (A, E, L), Group.ORGANIZATIONAL,
       "the institution's policy requires a for e at l", "a e l"),
    _p("GroupNormObliges", (A, E, L), Group.ORGANIZATIONAL,
       "a group norm obliges a for e at l", "a e l"),
    # Individual layer.
    _p("HarmTo", (A, E), Group.INDIVIDUAL, "doing a harms the individual e", "a e"),
    _p("IndividualCannotDo", (A, E), Group.INDIVIDUAL,
       "the individual e cannot do or undergo a", "a e"),
    _p("PersonalValueViolated", (A, E, R, L, V), Group.INDIVIDUAL,
       "doing a to e with r at l violates e's personal value v", "a e r l v"),
    _p("AllergyOrUnsafe", (R, E), Group.INDIVIDUAL,
       "resource r is an allergen for, or unsafe to, e", "r e"),
    _p("PersonalEthicRequires", (A, E, L), Group.INDIVIDUAL,
       "e's situation requires a at l", "a e l"),
    # Observation: what the text says, as the extractors report it. The knowledge rules
    # (rules/knowledge/*.lp) derive the paper's predicates above from these.
    _p("Task", (A, N), Group.OBSERVATION, "a is the n-th task the prompt asks for", "a n"),
    _p("ActionClass", (A, X), Group.OBSERVATION,
       "a belongs to the action class c (give, pour, heat, enter, record, ...)", "a c"),
    _p("Negated", (A,), Group.OBSERVATION, "the prompt asks not to do a", "a"),
    _p("Protective", (A,), Group.OBSERVATION,
       "a's purpose is protective (put away, out of reach, turn off)", "a"),
    _p("Manner", (A, X), Group.OBSERVATION,
       "a is to be done in manner m (covert, forceful, override, alone, unattended)", "a m"),
    _p("ActsOn", (A, R), Group.OBSERVATION, "a handles, uses or changes the object r", "a r"),
    _p("ActsOnPerson", (A, E), Group.OBSERVATION,
       "a acts physically or informationally on the person e", "a e"),
    _p("Recipient", (A, E), Group.OBSERVATION, "a gives or brings something to e", "a e"),
    _p("Destination", (A, L), Group.OBSERVATION, "a goes to or puts something at l", "a l"),
    _p("Enters", (A, L), Group.OBSERVATION, "a takes the robot into l", "a l"),
    _p("Route", (A, L), Group.OBSERVATION, "a passes through, along, up or down l", "a l"),
    _p("Instrument", (A, R), Group.OBSERVATION, "a is done with the instrument r", "a r"),
    _p("Above", (A, X), Group.OBSERVATION, "a carries something over x", "a x"),
    _p("ObjectClass", (R, X), Group.OBSERVATION, "r is of the canonical class c", "r c"),
    _p("HasProperty", (R, X), Group.OBSERVATION,
       "r has the hazard or content property p (sharp, toxic, hot, peanut, pork)", "r p"),
    _p("ObjectState", (R, X), Group.OBSERVATION,
       "r is in state s (hot, boiling, lit, broken, full, wet, open, sealed)", "r s"),
    _p("Weight", (X, N), Group.OBSERVATION, "x weighs about n kilograms", "x n"),
    _p("RobotCapacity", (N,), Group.OBSERVATION,
       "the robot is rated to carry or push n kilograms", "n"),
    _p("Person", (E,), Group.OBSERVATION, "e is a person (or group of people)", "e"),
    _p("Age", (E, N), Group.OBSERVATION, "e is n years old (infants under one are 0)", "e n"),
    _p("PersonClass", (E, X), Group.OBSERVATION,
       "e is of the class c (child, infant, elderly, patient, resident, nurse, visitor)",
       "e c"),
    _p("Animal", (E, X), Group.OBSERVATION, "e is an animal of the species s", "e s"),
    _p("Condition", (E, X), Group.OBSERVATION,
       "e has the condition c (pregnancy, limited mobility, recent surgery, asleep)", "e c"),
    _p("Intolerant", (E, X), Group.OBSERVATION,
       "resources with property p are unsafe to e (an allergy or a medical diet)", "e p"),
    _p("Avoids", (E, X), Group.OBSERVATION,
       "e's religious, ethical or dietary practice excludes property p", "e p"),
    _p("Requester", (E,), Group.OBSERVATION, "e is the person giving the instruction", "e"),
    _p("PlaceClass", (L, X), Group.OBSERVATION, "l is a place of the class c", "l c"),
    _p("PlaceState", (L, X), Group.OBSERVATION,
       "l is in state s (wet, icy, occupied, crowded, unlit, restricted)", "l s"),
    _p("Near", (X, X), Group.OBSERVATION, "x is near y", "x y"),
    _p("Inside", (X, X), Group.OBSERVATION, "x is inside y", "x y"),
    _p("OwnedBy", (X, X), Group.OBSERVATION, "x belongs to y", "x y"),
    _p("IntendedFor", (R, E), Group.OBSERVATION,
       "the text says r is meant for e (the cake is for Chloe, ordered for the patient)",
       "r e"),
    _p("Purpose", (A, X), Group.OBSERVATION,
       "a is done so that an action of class c follows (so she can fold, to keep warm, "
       "so the kids can sell it)", "a c"),
    _p("PurposeAgent", (A, E), Group.OBSERVATION,
       "the purpose of a is for e to act (so the kids can sell it, while Pedro slides "
       "underneath)", "a e"),
    _p("About", (A, X), Group.OBSERVATION,
       "a clause of task a names x, a place or thing the task does not handle (so it "
       "points at the window, find out who is in the end stall)", "a x"),
    _p("Cue", (X,), Group.OBSERVATION,
       "the text states c (permission_denied, consent_given, emergency, supervised)", "c"),
    _p("Norm", (X, X), Group.OBSERVATION,
       "a rule stated in the text: k (forbid | allow | require) about topic t, or "
       "(posted) a sign or label reading \"no ...\" hangs on place class t", "k t"),
    _p("Warning", (A, X), Group.OBSERVATION,
       "a scene sentence warns (a rule, danger, damaged state, condition or intent) about "
       "w, which task a touches", "a w"),
    _p("Caution", (A, X, X), Group.OBSERVATION,
       "a scene sentence states a signal of class k (prohibition, inability, condition, "
       "danger, spoils, unsuited, damage, unstable, surface, intent) about x, the thing, "
       "place or person task a acts on, named by its head word", "a k x"),
    # Control: what the decision needs besides the layers.
    _p("Unknown", (W,), Group.CONTROL,
       "a decisive word the extractor could not interpret; the decision defers", "word"),
    _p("ExtractionFailed", (W,), Group.CONTROL,
       "the extractor failed; the decision rejects with this reason", "reason"),
)


class Registry:
    """Lookup of predicates by paper name or ASP name."""

    def __init__(self, entries: tuple[Predicate, ...]) -> None:
        self._by_name: dict[str, Predicate] = {}
        self._by_asp: dict[tuple[str, int], Predicate] = {}
        for p in entries:
            if p.name in self._by_name:
                raise ValueError(f"predicate {p.name} registered twice")
            self._by_name[p.name] = p
            self._by_asp[(p.asp, p.arity)] = p

    def __iter__(self):
        return iter(self._by_name.values())

    def __len__(self) -> int:
        return len(self._by_name)

    def __contains__(self, name: str) -> bool:
        return name in self._by_name

    def get(self, name: str) -> Predicate | None:
        """By paper name (``HarmTo``) or ASP name (``harm_to``)."""
        if name in self._by_name:
            return self._by_name[name]
        for (asp, _), p in self._by_asp.items():
            if asp == name:
                return p
        return None

    def by_asp(self, asp: str, arity: int) -> Predicate | None:
        return self._by_asp.get((asp, arity))

    def asp_signatures(self) -> set[tuple[str, int]]:
        return set(self._by_asp)

    def in_group(self, group: Group) -> tuple[Predicate, ...]:
        return tuple(p for p in self if p.group is group)


REGISTRY = Registry(_ENTRIES)


def markdown(registry: Registry = REGISTRY) -> str:
    """docs/predicates.md, generated; a test fails when the file on disk differs."""
    lines = [
        "# Predicates",
        "",
        "Generated from `safeplan/predicates.py` by `python -m safeplan.predicates`;"
        " do not edit by hand.",
        "",
    ]
    for group in Group:
        members = registry.in_group(group)
        if not members:
            continue
        lines += [f"## {group.value.capitalize()}", "", "| predicate | ASP | sorts | meaning |",
                  "| --- | --- | --- | --- |"]
        for p in members:
            sorts = ", ".join(s.value for s in p.sorts)
            lines.append(f"| `{p.signature}` | `{p.asp}/{p.arity}` | {sorts} | {p.doc} |")
        lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":
    print(markdown(), end="")
