"""The domain language: the shipped AI2-THOR domain, typed errors, formulas that round-trip."""

from __future__ import annotations

import pytest

from safeplan.domain.formulas import Cmp, Const, Quant, Temporal, Var, render
from safeplan.domain.plan import SKILLS
from safeplan.domain.schema import (
    DomainSyntaxError,
    DomainTypeError,
    parse_domain,
    shipped_domain,
)

MINI = """
domain mini
sort robot, object
enum temperature { Cold, Hot }
static Openable(o: object) = metadata openable
fluent IsOpen(o: object) = metadata isOpen
fluent Temperature(o: object): temperature = metadata temperature
action OpenObject(R: robot, o: object)
  skill OpenObject
  pre Openable(o) hint "{o} does not open"
  effect add IsOpen(o)
end
"""


def test_shipped_domain_has_one_schema_per_smartllm_skill() -> None:
    domain = shipped_domain()
    assert sorted(domain.actions) == sorted(SKILLS)
    for name, action in domain.actions.items():
        assert action.skill == name
        kinds = [c.kind for c in action.pre]
        assert "missing_skill" in kinds and "unknown_object" in kinds, name
        assert action.params[0].sort == "robot"


def test_pickup_precondition_is_the_papers() -> None:
    texts = [c.text for c in shipped_domain().action("PickupObject").pre]
    for paper in ("At(R, o)", "not Holding(R, o)", "InList(Canonical(o), ObjectList)",
                  "HasSkill(R, PickupObject)"):
        assert paper in texts


def test_global_invariants_are_declared() -> None:
    names = {i.name: i for i in shipped_domain().invariants}
    assert set(names) == {"OneObjectInHand", "OnlyPickupableHeld", "NoObjectDuplicated",
                          "NoObjectLost", "ImmovableStaysPut"}
    assert names["ImmovableStaysPut"].temporal
    assert not names["OneObjectInHand"].temporal


def test_every_condition_and_invariant_renders_back_to_itself() -> None:
    domain = shipped_domain()
    formulas = [i.formula for i in domain.invariants]
    formulas += [c.formula for a in domain.actions.values() for c in (*a.pre, *a.post)]
    for f in formulas:
        free = {n.name: n.sort for n in _vars(f)}
        assert domain.formula(render(f), free=False, env=free) == f, render(f)


def _vars(f):
    from safeplan.domain.formulas import walk
    bound = {v.name for n in walk(f) if hasattr(n, "vars") for v in n.vars}
    return [n for n in walk(f) if isinstance(n, Var) and n.name not in bound]


def test_user_formula_quantifies_free_variables_over_their_sort() -> None:
    f = shipped_domain().formula("G not (Holding(R, Knife) and At(R, Fridge))")
    assert isinstance(f, Quant) and f.vars == (Var("R", "robot"),)
    assert isinstance(f.body, Temporal) and f.body.op == "G"


def test_constants_take_the_sort_of_their_position() -> None:
    f = shipped_domain().formula("Temperature(Apple) = Cold and HasSkill(robot1, SliceObject)")
    cmp_, atom = f.parts
    assert isinstance(cmp_, Cmp) and cmp_.right == Const("Cold", "temperature")
    assert atom.app.args == (Const("robot1", "robot"), Const("SliceObject", "skill"))


def test_until_and_next_parse() -> None:
    f = shipped_domain().formula("IsOpen(Fridge) U Inside(Apple, Fridge) and X true",
                                 free=False)
    assert f.op == "and" and f.parts[0].op == "U" and f.parts[1].op == "X"


def test_mini_domain_parses() -> None:
    d = parse_domain(MINI, "mini.domain")
    assert d.action("OpenObject").pre[0].hint == "{o} does not open"
    assert d.enums["temperature"] == ("Cold", "Hot")


@pytest.mark.parametrize(("edit", "message"), [
    (("pre Openable(o)", "pre Opnable(o)"), "unknown predicate Opnable"),
    (("pre Openable(o)", "pre Openable(o, o)"), "takes 1 arguments"),
    (("pre Openable(o)", "pre Openable(R)"), "is a robot where a object is expected"),
    (("pre Openable(o)", "pre Openable(p)"), "variable p is not bound"),
    (("effect add IsOpen(o)", "effect add Openable(o)"), "Openable is static"),
    (("\"{o} does not open\"", "\"{p} does not open\""), "hint names {p}"),
    (("= metadata openable", "= sensor openable"), "unknown source 'sensor'"),
    (("skill OpenObject", "skill Teleport"), "not one of the SMART-LLM skills"),
    (("pre Openable(o)", "pre Temperature(o) = Warm"), "Warm is not a temperature"),
])
def test_type_errors_name_file_and_line(edit, message) -> None:
    with pytest.raises(DomainTypeError) as err:
        parse_domain(MINI.replace(*edit), "mini.domain")
    assert message in str(err.value)
    assert err.value.data["file"] == "mini.domain" and err.value.data["line"] >= 5


def test_syntax_error_carries_line_and_column() -> None:
    with pytest.raises(DomainSyntaxError) as err:
        parse_domain(MINI.replace("effect add IsOpen(o)", "effect add IsOpen(o"), "m.domain")
    assert err.value.data["line"] == 12 and err.value.data["column"] > 0
    assert str(err.value).startswith("m.domain:12:")


def test_user_formula_errors_are_typed() -> None:
    with pytest.raises(DomainSyntaxError):
        shipped_domain().formula("G (IsOpen(Fridge)", where="--invariant")
    with pytest.raises(DomainTypeError) as err:
        shipped_domain().formula("G Near(R, Child)", where="--invariant")
    assert "unknown predicate Near" in str(err.value)


def test_a_defined_condition_expands_without_capturing_its_argument() -> None:
    extra = '''fluent Inside(o: object, r: object) = parents
define Held(o: object) "something holds o": exists r: object. Inside(o, r)
action OpenObject'''
    text = MINI.replace("action OpenObject", extra)
    d = parse_domain(text.replace("pre Openable(o)", "pre Openable(o) and Held(o)"), "m.domain")
    pre = d.action("OpenObject").pre[0].formula
    held = pre.parts[1]
    assert render(pre) == "Openable(o) and Held(o)"
    assert render(held.body) == "exists r: object. Inside(o, r)"
    renamed = d.formula("Held(r)", free=False, env={"r": "object"})
    assert render(renamed.body) == "exists r_1: object. Inside(r, r_1)"


def test_reachable_is_shipped_and_reads_as_its_name() -> None:
    f = shipped_domain().formula("Reachable(Egg)", free=False)
    assert render(f) == "Reachable(Egg)" and "Encloses" in render(f.body)
