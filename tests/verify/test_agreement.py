"""Property: on random small scenes and programs, the Z3 verdict is the interpreter's.

The interpreter runs every interleaving under every completion of the unknown facts,
over the whole scene; the verifier must say valid exactly when all of those runs pass,
and report the same first failure (stage, step, part). Scenes leave some facts out, so
the solver, not only constant folding, decides.
"""

from __future__ import annotations

from hypothesis import HealthCheck, given, reject, settings
from hypothesis import strategies as st
from verify_fixtures import completed, oracle, raw_scene, robot, where

from safeplan.domain.plan import SKILLS, Phase, Plan, Step
from safeplan.errors import VerificationError
from safeplan.verify.verifier import VerifyOptions, verify

KINDS = ["Fridge", "CounterTop", "Apple", "Mug", "Microwave", "LightSwitch", "Knife",
         "Bowl", "Egg", "Cabinet"]
DROPPABLE = ["isOpen", "isToggled", "temperature", "isDirty", "isSliced", "isPickedUp",
             "parentReceptacles"]
ONE_ARG = [s for s in SKILLS if s != "PutObject"]


@st.composite
def scenes(draw):
    kinds = draw(st.lists(st.sampled_from(KINDS), min_size=2, max_size=5))
    objects = [completed(k, i) for i, k in enumerate(kinds)]
    receptacles = [o["objectId"] for o in objects if o["receptacle"]]
    for o in objects:
        if o["pickupable"] and receptacles:
            parent = draw(st.sampled_from([None, *receptacles]))
            if parent != o["objectId"]:
                o["parentReceptacles"] = [parent] if parent else None
        for state, flag in (("isOpen", "openable"), ("isToggled", "toggleable"),
                            ("isDirty", "dirtyable"), ("isSliced", "sliceable")):
            if o[flag]:
                o[state] = draw(st.booleans())
        o["temperature"] = draw(st.sampled_from(["RoomTemp", "Cold", "Hot"]))
        if draw(st.integers(0, 9)) == 0:
            del o[draw(st.sampled_from(DROPPABLE))]
    return raw_scene(objects), [o["objectType"] for o in objects]


NEEDS = {"OpenObject": "openable", "CloseObject": "openable", "SliceObject": "sliceable",
         "BreakObject": "breakable", "SwitchOn": "toggleable", "SwitchOff": "toggleable",
         "CleanObject": "dirtyable", "PickupObject": "pickupable", "PutObject": "pickupable",
         "DropHandObject": "pickupable", "ThrowObject": "pickupable",
         "PushObject": "pickupable", "PullObject": "pickupable"}


@st.composite
def steps(draw, scene, n_robots):
    """Mostly sensible steps: an object that affords the skill, often after going to it."""
    kinds = [str(o["objectType"]) for o in scene.objects]
    out = []
    for _ in range(draw(st.integers(1, 6))):
        r = draw(st.integers(0, n_robots - 1))
        skill = draw(st.sampled_from(SKILLS))
        fit = [str(o["objectType"]) for o in scene.objects if o.get(NEEDS.get(skill, ""))]
        obj = draw(st.sampled_from(fit if fit and draw(st.integers(0, 4)) else kinds))
        if draw(st.booleans()):
            out.append(Step(r, "GoToObject", (obj,)))
        if skill == "PutObject":
            holders = [str(o["objectType"]) for o in scene.objects if o.get("receptacle")]
            dest = draw(st.sampled_from(holders or kinds))
            if draw(st.booleans()):
                out += [Step(r, "PickupObject", (obj,)), Step(r, "GoToObject", (dest,))]
            out.append(Step(r, skill, (obj, dest)))
        else:
            out.append(Step(r, skill, (obj,)))
    return out


@st.composite
def problems(draw):
    scene, kinds = draw(scenes())
    n = draw(st.integers(1, 2))
    robots = tuple(robot(f"r{i}", draw(st.sets(st.sampled_from(SKILLS), min_size=10)) |
                         {"GoToObject"}, draw(st.sampled_from([0.1, 100.0])))
                   for i in range(n))
    seq = draw(steps(scene, n))
    if n == 2 and draw(st.booleans()):
        a = [Step(0, s.skill, s.args) for s in seq[:3]]
        b = [Step(1, s.skill, s.args) for s in seq[3:6]] or [Step(1, "GoToObject", (kinds[0],))]
        plan = Plan((Phase(((0, tuple(a)), (1, tuple(b)))),))
    else:
        plan = Plan.sequential(seq)
    obj = draw(st.sampled_from(kinds))
    goals = draw(st.sampled_from([(), (f"IsOpen({obj})",), (f"not IsToggled({obj})",),
                                  (f"Inside({obj}, {kinds[0]})",)]))
    invariants = draw(st.sampled_from([(), (f"G not IsBroken({obj})",),
                                       (f"F IsOpen({obj})",), ("X true",),
                                       (f"not IsSliced({obj}) U IsToggled({obj})",),
                                       (f"not IsDirty({obj})",)]))
    return plan, scene, robots, goals, invariants


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(problems())
def test_z3_verdict_agrees_with_the_interpreter(problem) -> None:
    plan, scene, robots, goals, invariants = problem
    try:
        expected = oracle(plan, scene, robots, goals, invariants)
    except VerificationError:
        reject()  # more completions than the reference interpreter enumerates: no oracle
    result = verify(plan, scene, robots, goals=goals, invariants=invariants)
    assert result.status.value != "error", result.message
    if expected == ("unresolved",):
        assert result.stage == "resolution"
    elif expected == ("inconsistent",):
        assert not result.valid and result.stage == "initial"
    else:
        assert where(result, len(plan)) == expected, (result.failures, result.stage)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(problems())
def test_plan_universe_gives_the_verdict_of_the_whole_scene(problem) -> None:
    plan, scene, robots, goals, invariants = problem
    narrow = verify(plan, scene, robots, goals=goals, invariants=invariants)
    wide = verify(plan, scene, robots, goals=goals, invariants=invariants,
                  options=VerifyOptions(universe="scene"))
    assert (narrow.status, narrow.stage, where(narrow, len(plan))) == \
           (wide.status, wide.stage, where(wide, len(plan)))
