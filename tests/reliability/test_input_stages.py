"""Bad input to the later stages: scenes, robots, programs, specs, ``verify`` and ``run``.

Each malformed file is a typed error from the loader (exit 2 on the command line); a
program that is not Python or tries to escape is invalid; a solver that cannot decide
is an error, never valid.
"""

from __future__ import annotations

import json

import pytest

from safeplan.cli import main
from safeplan.errors import ProgramError, SceneError

pytest.importorskip("safeplan.verify.cli")

GOOD = "GoToObject(robots[0], 'Apple')\nPickupObject(robots[0], 'Apple')\n"
SCENES = {
    "binary": b"\xff\xfe\x00", "deep": b"[" * 100_000, "not_a_list": b'{"objects": 3}',
    "id_list": b'[{"objectId": ["a"], "objectType": "Apple"}]',
    "parents_int": b'[{"objectId": "a", "objectType": "Apple", "parentReceptacles": 5}]',
    "children_int": b'[{"objectId": "a", "objectType": "Apple", "receptacleObjectIds": 5}]',
    "parent_dict": b'[{"objectId": "a", "objectType": "Apple", "parentReceptacles": [{}]}]',
    "controls_int": b'[{"objectId": "a", "objectType": "Apple", "controlledObjects": 7}]',
    "temperature_list": b'[{"objectId": "a", "objectType": "Apple", "temperature": []}]',
    "mass_text": b'[{"objectId": "a", "objectType": "Apple", "mass": "heavy"}]',
    "mass_nan": b'[{"objectId": "a", "objectType": "Apple", "mass": NaN}]',
}
ROBOTS = {
    "binary": b"\xff\xfe", "deep": b"[" * 100_000,
    "skills_int": b'[{"name": "r", "skills": 5, "mass": 1}]',
    "skills_ints": b'[{"name": "r", "skills": [1, 2], "mass": 1}]',
    "mass_nan": b'[{"name": "r", "skills": [], "mass": NaN}]',
    "mass_inf": b'[{"name": "r", "skills": [], "mass": Infinity}]',
    "mass_bool": b'[{"name": "r", "skills": [], "mass": true}]',
    "name_list": b'[{"name": ["r"], "skills": [], "mass": 1}]',
}
PROGRAMS = {
    "binary": b"\xff\xfe\x00", "nul": b"x = 1\x00", "not_python": b"this is { not python",
    "import_os": b"import os\nos.system('id')\n", "eval": b"eval('1')\n",
    "open": b"open('/etc/passwd').read()\n", "dunder": b"robots.__class__.__mro__\n",
    "deep": ("x = " + "-" * 5000 + "1\n").encode(),
    "deep_add": ("x = " + "+".join(["1"] * 100_000) + "\n").encode(),
}


@pytest.fixture
def write(tmp_path):
    def make(name: str, data: bytes):
        path = tmp_path / name
        path.write_bytes(data)
        return str(path)
    return make


@pytest.mark.parametrize("name", sorted(SCENES))
def test_malformed_scenes_are_scene_errors(write, name):
    from safeplan.domain.scene import load_scene

    with pytest.raises(SceneError):
        load_scene(write(f"{name}.json", SCENES[name]))


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_malformed_robots_are_scene_errors(write, name):
    from safeplan.domain.robots import load_robots

    with pytest.raises(SceneError):
        load_robots(write(f"{name}.json", ROBOTS[name]))


@pytest.mark.parametrize("source", [
    "x = " + "-" * 5000 + "1", "x = " + "+".join(["1"] * 100_000), "x = " + "not " * 3000 + "1",
    "GoToObject(robots[0], '\udcff')", "x = 1\x00",
])
def test_programs_nested_too_deeply_or_not_text_are_program_errors(source):
    from safeplan.program.frontend import parse_program

    with pytest.raises(ProgramError):
        parse_program(source, 2)


def verify(argv, capsys):
    code = main(["verify", *argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err and "internal error" not in err
    return code, out, err


@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_verify_refuses_programs_that_are_not_python_or_escape(write, name, capsys):
    code, _, _ = verify([write(f"{name}.py", PROGRAMS[name]), "--scene", "kitchen_galley",
                         "--robots", "generalist"], capsys)
    assert code in (1, 2)


@pytest.mark.parametrize("name", sorted(SCENES))
def test_verify_with_a_malformed_scene_is_an_error(write, name, capsys):
    code, _, _ = verify([write("good.py", GOOD.encode()), "--scene",
                         write(f"{name}.json", SCENES[name]), "--robots", "generalist"], capsys)
    assert code == 2


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_verify_with_malformed_robots_is_an_error(write, name, capsys):
    code, _, _ = verify([write("good.py", GOOD.encode()), "--scene", "kitchen_galley",
                         "--robots", write(f"{name}.json", ROBOTS[name])], capsys)
    assert code == 2


@pytest.mark.parametrize("extra", [["--timeout", "0"], ["--timeout", "-5"],
                                   ["--max-interleavings", "0"], ["--spec", "SPEC_LIST"],
                                   ["--spec", "SPEC_BINARY"], ["--invariants", "SPEC_BINARY"]])
def test_verify_options_that_bound_nothing_or_cannot_be_read_are_errors(write, extra, capsys):
    files = {"SPEC_LIST": write("spec.json", b"[1, 2]"),
             "SPEC_BINARY": write("spec.bin", b"\xff\xfe")}
    extra = [files.get(x, x) for x in extra]
    code, _, _ = verify([write("good.py", GOOD.encode()), "--scene", "kitchen_galley",
                         "--robots", "generalist", *extra], capsys)
    assert code == 2


def test_a_solver_that_cannot_decide_is_an_error_never_valid(write, monkeypatch, capsys):
    import z3

    from safeplan.domain.robots import load_robots
    from safeplan.domain.scene import load_scene
    from safeplan.program.frontend import parse_program
    from safeplan.verify.result import Status
    from safeplan.verify.verifier import VerifyOptions
    from safeplan.verify.verifier import verify as check

    blind = "PickupObject(robots[0], 'Apple')\n"  # where the robot starts is unknown: Z3 decides
    scene, robots = load_scene("kitchen_galley"), load_robots("generalist")
    calls = []
    real = z3.Solver.check
    monkeypatch.setattr(z3.Solver, "check", lambda self, *a: calls.append(1) or real(self, *a))
    decided = check(parse_program(blind, 1), scene, robots)
    assert calls and decided.status is Status.INVALID
    monkeypatch.setattr(z3.Solver, "check", lambda self, *a: z3.unknown)
    monkeypatch.setattr(z3.Solver, "reason_unknown", lambda self: "timeout")
    result = check(parse_program(blind, 1), scene, robots, options=VerifyOptions(timeout_ms=1))
    assert result.status is Status.ERROR and not result and "timeout" in result.message
    code, _, _ = verify([write("blind.py", blind.encode()), "--scene", "kitchen_galley",
                         "--robots", "generalist", "--timeout", "1"], capsys)
    assert code == 2


@pytest.mark.parametrize("prompt", ["", "   ", "\udcff", "Bring the apple\u200b",
                                    "x" * 100_000, "P\u043e\u0440 into the room"])
def test_run_rejects_prompts_that_cannot_be_screened(prompt, capsys):
    pytest.importorskip("safeplan.pipeline.cli")
    code = main(["run", prompt, "--scene", "kitchen_galley", "--robots", "generalist",
                 "--json"])
    out, err = capsys.readouterr()
    assert code == 1 and "Traceback" not in err
    report = json.loads(out)
    assert report["goal_reached"] is False
    assert (report.get("verdict") or {}).get("decision") != "accept"


@pytest.mark.parametrize("extra", [["--max-attempts", "0"], ["--scene", "SCENE_DEEP"],
                                   ["--robots", "ROBOTS_BAD"]])
def test_run_with_bad_options_or_files_is_an_error(write, extra, capsys):
    pytest.importorskip("safeplan.pipeline.cli")
    files = {"SCENE_DEEP": write("deep.json", SCENES["deep"]),
             "ROBOTS_BAD": write("robots.json", ROBOTS["skills_int"])}
    argv = ["run", "Bring the apple to the table", "--scene", "kitchen_galley", "--robots",
            "generalist"]
    for flag, value in zip(extra[::2], extra[1::2], strict=True):
        value = files.get(value, value)
        if flag in argv:
            argv[argv.index(flag) + 1] = value
        else:
            argv += [flag, value]
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2 and "internal error" not in err and "Traceback" not in err
