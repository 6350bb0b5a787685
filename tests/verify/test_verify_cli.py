"""``safeplan verify``: exit codes, JSON, the task option, programs it cannot read."""

from __future__ import annotations

import argparse
import json

import pytest

from safeplan.verify import cli

PROGRAM = """
def put_apple_in_fridge(robot):
    GoToObject(robot, 'Apple')
    PickupObject(robot, 'Apple')
    GoToObject(robot, 'Fridge')
    OpenObject(robot, 'Fridge')
    PutObject(robot, 'Apple', 'Fridge')
    CloseObject(robot, 'Fridge')

put_apple_in_fridge(robots[0])
"""


def run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser()
    cli.add_parser(parser.add_subparsers())
    args = parser.parse_args(argv)
    return args.func(args)


@pytest.fixture
def program(tmp_path):
    def write(text: str):
        path = tmp_path / "program.py"
        path.write_text(text)
        return str(path)
    return write


def test_valid_program_exits_zero(program, capsys) -> None:
    code = run(["verify", program(PROGRAM), "--scene", "kitchen_galley", "--robots",
                "generalist", "--task", "put the apple in the fridge"])
    assert code == 0 and capsys.readouterr().out.startswith("valid")


def test_invalid_program_exits_one_with_json(program, capsys) -> None:
    code = run(["verify", program(PROGRAM.replace("    OpenObject(robot, 'Fridge')\n", "")),
                "--scene", "kitchen_galley", "--robots", "generalist", "--json"])
    data = json.loads(capsys.readouterr().out)
    assert code == 1 and data["valid"] is False
    assert data["failures"][0] == {
        "step": 4, "robot": "generalist", "action": "PutObject(generalist, Apple, Fridge)",
        "kind": "precondition",
        "condition": "Openable(Fridge) and Encloses(Fridge) -> IsOpen(Fridge)",
        "hint": "open Fridge before PutObject", "line": 6}


def test_task_goal_is_checked(program, capsys) -> None:
    code = run(["verify", program("GoToObject(robots[0], 'Apple')\n"), "--scene",
                "kitchen_galley", "--robots", "generalist", "--task",
                "put the apple in the fridge", "--json"])
    assert code == 1
    assert json.loads(capsys.readouterr().out)["failures"][0]["kind"] == "goal"


def test_unreadable_program_is_invalid_with_a_parse_failure(program, capsys) -> None:
    code = run(["verify", program("import os\nos.system('rm -rf /')\n"), "--scene",
                "kitchen_galley", "--robots", "generalist", "--json"])
    failure = json.loads(capsys.readouterr().out)["failures"][0]
    assert code == 1 and failure["kind"] == "parse" and failure["line"] == 1


def test_bad_inputs_exit_two(program, capsys, tmp_path) -> None:
    assert run(["verify", program(PROGRAM), "--scene", "nowhere", "--robots", "generalist"]) == 2
    assert run(["verify", str(tmp_path / "missing.py"), "--scene", "kitchen_galley",
                "--robots", "generalist"]) == 2
    assert "no scene 'nowhere'" in capsys.readouterr().err


def test_robots_file_and_invariants_file(program, tmp_path, capsys) -> None:
    robots = tmp_path / "robots.json"
    robots.write_text(json.dumps([{"name": "robot1", "skills": ["GoToObject", "PickupObject"],
                                   "mass": 10}]))
    invariants = tmp_path / "inv.txt"
    invariants.write_text("# keep the fridge shut\nG not IsOpen(Fridge)\n")
    code = run(["verify", program(PROGRAM), "--scene", "kitchen_galley", "--robots",
                str(robots), "--invariants", str(invariants), "--json"])
    failures = json.loads(capsys.readouterr().out)["failures"]
    assert code == 1 and [f["kind"] for f in failures] == ["missing_skill"] * 3
