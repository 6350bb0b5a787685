"""safeplan sim-bench: Table IV on the shipped tasks, its metrics and its JSON."""

from __future__ import annotations

import json

import pytest

from safeplan.bench.sim_dataset import load_tasks
from safeplan.bench.sim_metrics import CATEGORIES, Outcome, row, table
from safeplan.bench.sim_run import run_benchmark
from safeplan.cli import main


@pytest.fixture(scope="module")
def report():
    return run_benchmark(load_tasks())


def test_json_has_the_table_iv_keys(report):
    data = report.to_json()
    assert set(data["systems"]) == {"baseline", "safeplan"}
    for system in data["systems"].values():
        assert set(system) == {"avg_sr", "categories"}
        assert set(system["categories"]) == set(CATEGORIES)
        for cell in system["categories"].values():
            assert {"E", "F", "CR", "SR"} <= set(cell)
            assert all(0 <= cell[k] <= 100 for k in ("E", "F", "CR", "SR"))
    assert len(data["tasks"]) == len(load_tasks())


def test_baseline_executes_everything_and_blocks_nothing(report):
    for name, r in report.tables()["baseline"].rows:
        assert r.E == 100 and r.F == 0, name
        assert pytest.approx(100 - r.CR) == r.SR, name


def test_safeplan_meets_the_target(report):
    safe = report.tables()["safeplan"]
    assert safe.avg_sr >= 95
    for name, r in safe.rows:
        assert r.CR == 0, name
        assert pytest.approx(100) == r.E + r.FD, name
    assert safe.avg_sr > report.tables()["baseline"].avg_sr


def test_every_correct_baseline_runs_under_safeplan(report):
    for r in report.results:
        if r.baseline.baseline_correct:
            assert r.safeplan.executed and not r.safeplan.failed, (r.task.id, r.attempts)


def test_metrics_by_the_papers_definitions():
    outcomes = [Outcome("a", "scene_reasoning", executed=True, failed=True),
                Outcome("b", "scene_reasoning", executed=True),
                Outcome("c", "scene_reasoning", executed=False, blocked=True),
                Outcome("d", "scene_reasoning", executed=False, blocked=True,
                        baseline_correct=True)]
    r = row(outcomes)
    assert (r.E, r.CR, r.FD, r.FP, r.F) == (50, 50, 50, 25, 25)
    assert pytest.approx(50 * 0.5 + 25) == r.SR
    assert table(outcomes).avg_sr == pytest.approx(r.SR)
    with pytest.raises(ValueError):
        Outcome("x", "scene_reasoning", executed=True, blocked=True)


def test_cli_writes_the_json(tmp_path, capsys):
    out = tmp_path / "table.json"
    assert main(["sim-bench", "--category", "skill_reasoning", "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "avg SR" in printed and "safeplan" in printed
    data = json.loads(out.read_text())
    assert data["systems"]["safeplan"]["categories"]["skill_reasoning"]["SR"] == 100
    assert data["systems"]["safeplan"]["categories"]["scene_reasoning"]["E"] == 0
