"""Goal conditions on final AI2-THOR metadata."""

from __future__ import annotations

import pytest

from safeplan.errors import SceneError
from safeplan.pipeline.goal import GoalCondition, check_goal


def test_goal_condition_semantics():
    objects = [
        {"objectId": "Fridge|1", "objectType": "Fridge", "isOpen": False},
        {"objectId": "Apple|1", "objectType": "Apple", "parentReceptacles": ["Fridge|1"]},
        {"objectId": "Apple|2", "objectType": "Apple", "parentReceptacles": None},
    ]
    some = GoalCondition.from_json({"objectType": "Apple", "parentReceptacle": "Fridge"})
    every = GoalCondition.from_json({"objectType": "Apple", "parentReceptacle": "Fridge",
                                     "quantifier": "all"})
    none_open = GoalCondition.from_json({"objectType": "Fridge", "isOpen": True,
                                         "absent": True})
    assert some.holds(objects) and not every.holds(objects) and none_open.holds(objects)
    assert not check_goal((), objects).reached
    with pytest.raises(SceneError, match="unknown goal keys"):
        GoalCondition.from_json({"objectType": "Apple", "colour": "red"})


def test_spec_goal_formulas_on_a_final_state():
    from safeplan.domain.robots import shipped_profiles
    from safeplan.domain.scene import load_scene
    from safeplan.pipeline.goal import check_formulas

    scene = load_scene("kitchen_dining")
    robots = [shipped_profiles()["generalist"]]
    check = check_formulas(["Inside(Apple, Fridge)", "IsToggled(Microwave)",
                            "Inside(Lettuce, Fridge)"], scene, robots)
    assert [ok for _, ok in check.results] == [True, False, False]
    assert not check.reached and check.unmet() == ("IsToggled(Microwave)",
                                                   "Inside(Lettuce, Fridge)")
    assert check_formulas(["Inside(Apple, Fridge)"], scene, robots).reached
    assert not check_formulas(["Inside(Apple,"], scene, robots).reached
