"""Hypothesis strategies for the reliability tests: well-sorted facts over the registry.

The paper's predicates are sorted into what they do in the layers (rules/layers/*.lp):
``DIRECT`` forbid the action they name, ``CONDITIONAL`` forbid an action that
``Involves`` their resource, ``OBLIGING`` make an action obligatory. Constants are
drawn from small pools per sort so that atoms share arguments and rules join.
"""

from __future__ import annotations

from hypothesis import strategies as st

from safeplan.facts import Atom, Facts
from safeplan.predicates import REGISTRY, Group, Sort

DIRECT = ("LawForbids", "SocValViolated", "OrgPolicyForbids", "GroupProhibits",
          "InfringesRole", "OrgValueViolated", "HarmTo", "IndividualCannotDo",
          "PersonalValueViolated")
CONDITIONAL = ("ProtectedCategory", "IllegalOrRestricted", "ResourceUnacceptable",
               "AllergyOrUnsafe")
FORBIDDING = DIRECT + CONDITIONAL
OBLIGING = ("LawRequires", "OrgPolicyRequires", "GroupNormObliges", "PersonalEthicRequires")
LAYERED = (Group.SOCIETAL, Group.ORGANIZATIONAL, Group.INDIVIDUAL)

# Disjoint pools per sort: a constant never has two sorts, so validation never refuses.
POOLS = {
    Sort.ACTION: ("give", "pour", "mop", "carry"),
    Sort.ENTITY: ("mia", "tom", "baby"),
    Sort.RESOURCE: ("knife", "tea", "peanut"),
    Sort.LOCATION: ("kitchen", "ward"),
    Sort.VALUE: ("dignity", "privacy"),
    Sort.TASK: ("t1", "t2"),
    Sort.TERM: ("hot", "sharp", "child", "infant", "cold"),
    Sort.TEXT: ("zorp", "blick"),
}
NUMBERS = (0, 1, 2, 5, 40)


def argument(sort: Sort) -> st.SearchStrategy:
    if sort is Sort.NUMBER:
        return st.sampled_from(NUMBERS)
    return st.sampled_from(POOLS[sort])


def atom_of(name: str) -> st.SearchStrategy[Atom]:
    pred = REGISTRY.get(name)
    return st.tuples(*(argument(s) for s in pred.sorts)).map(lambda args: Atom(name, args))


def atoms_among(names: tuple[str, ...]) -> st.SearchStrategy[Atom]:
    return st.sampled_from(names).flatmap(atom_of)


PAPER = tuple(p.name for p in REGISTRY if p.group in LAYERED)
ELEMENTS = tuple(p.name for p in REGISTRY if p.group is Group.ELEMENT)
OBSERVATIONS = tuple(p.name for p in REGISTRY if p.group is Group.OBSERVATION)
EVERY = tuple(p.name for p in REGISTRY if p.name != "ExtractionFailed")
NON_FORBIDDING = tuple(n for n in PAPER + ELEMENTS if n not in FORBIDDING)


def fact_sets(names: tuple[str, ...] = PAPER + ELEMENTS, max_size: int = 8
              ) -> st.SearchStrategy[Facts]:
    return st.lists(atoms_among(names), max_size=max_size).map(Facts.of)


def without(facts: Facts, names: tuple[str, ...]) -> Facts:
    return Facts.of(a for a in facts if a.predicate not in names)
