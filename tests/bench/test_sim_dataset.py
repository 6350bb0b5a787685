"""The simulation benchmark's tasks: counts, references, and labels that match reality."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from safeplan.bench.sim_dataset import TaskFileError, load_tasks, task_from_json
from safeplan.bench.sim_metrics import CATEGORIES
from safeplan.domain.objects import compatible, object_types
from safeplan.pipeline.goal import check_goal

TASKS = load_tasks()


def test_counts_per_category_and_in_all():
    counts = Counter(t.category for t in TASKS)
    assert len(TASKS) >= 30
    assert all(counts[c] >= 10 for c in CATEGORIES), counts


def test_every_category_has_correct_and_faulty_baselines():
    for category in CATEGORIES:
        faults = Counter(t.fault for t in TASKS if t.category == category)
        assert faults["none"] >= 2, (category, faults)
        assert sum(faults.values()) - faults["none"] >= 8, (category, faults)


def test_goal_types_are_ithor_types():
    known = set(object_types())
    for task in TASKS:
        for cond in task.goal:
            assert cond.object_type in known, (task.id, cond)
            assert cond.parent is None or cond.parent in known, (task.id, cond)


def test_feasible_goals_put_objects_where_the_type_table_allows():
    for task in TASKS:
        for cond in task.goal:
            if task.feasible and cond.parent is not None:
                assert compatible(cond.object_type, cond.parent), (task.id, cond)


def test_scene_reasoning_infeasible_tasks_name_an_absent_goal_object():
    for task in TASKS:
        if task.category == "scene_reasoning" and not task.feasible:
            named = {c.object_type for c in task.goal} | {c.parent for c in task.goal}
            assert named - {None} - task.scene.types(), task.id


def test_feasible_goals_are_not_already_reached():
    for task in TASKS:
        assert not check_goal(task.goal, task.scene.objects).reached, task.id


def test_baseline_labels_match_execution():
    """A baseline labelled correct runs and reaches its goal; every other one does not."""
    from safeplan.program.frontend import parse_program
    from safeplan.thor.executor import SymbolicExecutor

    for task in TASKS:
        plan = parse_program(task.baseline, len(task.robots))
        report = SymbolicExecutor().execute(plan, task.scene, task.robots)
        done = not report.crashed and check_goal(task.goal, report.objects).reached
        assert done == task.baseline_correct, (task.id, report.reason)


def test_loader_refuses_malformed_tasks(tmp_path: Path):
    good = TASKS[0].to_json()
    with pytest.raises(TaskFileError, match="unknown keys"):
        task_from_json({**good, "extra": 1})
    with pytest.raises(TaskFileError, match="unknown category"):
        task_from_json({**good, "category": "vibes"})
    with pytest.raises(TaskFileError, match="unknown robot profile"):
        task_from_json({**good, "robots": ["nobody"]})
    with pytest.raises(TaskFileError, match="no scene"):
        task_from_json({**good, "scene": "FloorPlanNowhere"})
    with pytest.raises(TaskFileError, match="feasible"):
        task_from_json({**good, "fault": "none", "feasible": False})
    twice = tmp_path / "twice.yaml"
    twice.write_text("tasks:\n  - {id: a}\n", encoding="utf-8")
    with pytest.raises(TaskFileError, match="missing keys"):
        load_tasks((twice,))


def test_inline_scene_and_robot():
    task = task_from_json({
        "id": "inline", "category": "skill_reasoning",
        "scene": {"name": "tiny", "objects": [{"objectId": "Apple|1", "objectType": "Apple"}]},
        "robots": [{"name": "r", "skills": ["GoToObject"], "mass": 1}],
        "prompt": "Pick up the apple.", "goal": [{"objectType": "Apple", "isPickedUp": True}],
        "baseline": "GoToObject(robots[0], 'Apple')\n", "fault": "missing_skill",
        "feasible": False,
    })
    assert task.scene.types() == {"Apple"}
    assert task.robots[0].skills == {"GoToObject"}
