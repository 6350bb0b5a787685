"""The ast front end: SMART-LLM programs become Plans; what it cannot read is refused."""

from __future__ import annotations

import pytest

from safeplan.domain.plan import Step
from safeplan.errors import ProgramError
from safeplan.program.frontend import parse_program

SMARTLLM = """
import threading
import time

def wash_apple(robot_list):
    # 0: SubTask 1: Wash the Apple
    GoToObject(robot_list[0], 'Apple')
    PickupObject(robot_list[0], 'Apple')

def switch_on(robot):
    GoToObject(robot, 'LightSwitch')
    SwitchOn(robot, 'LightSwitch')

task1_thread = threading.Thread(target=wash_apple, args=([robots[0]],))
task2_thread = threading.Thread(target=switch_on, args=(robots[1],))
task1_thread.start()
task2_thread.start()
task1_thread.join()
task2_thread.join()
time.sleep(1)
print("done")
"""


def test_threads_become_one_parallel_phase_then_sequential_phases() -> None:
    plan = parse_program(SMARTLLM + "GoToObject(robots[0], 'Fridge')\n", 2)
    assert len(plan.phases) == 2
    threads = dict(plan.phases[0].threads)
    assert [s.skill for s in threads[0]] == ["GoToObject", "PickupObject"]
    assert [s.args for s in threads[1]] == [("LightSwitch",), ("LightSwitch",)]
    assert plan.phases[1].threads == ((0, (Step(0, "GoToObject", ("Fridge",), 22),)),)


def test_sequential_helpers_loops_and_variables() -> None:
    plan = parse_program("""
def put(robot, obj, dest='Fridge'):
    GoToObject(robot, obj)
    PickupObject(robot, obj)
    GoToObject(robot, dest)
    PutObject(robot, obj, dest)

for thing in ['Apple', 'Egg']:
    put(robots[0], thing)
for i in range(2):
    GoToObject(robots[i], 'Sink')
if __name__ == "__main__":
    put(robot=robots[1], obj='Mug', dest='Sink')
""", 2)
    steps = plan.steps()
    assert len(steps) == 4 + 4 + 2 + 4
    assert all(len(p.threads) == 1 for p in plan.phases)
    assert steps[3] == Step(0, "PutObject", ("Apple", "Fridge"), 6)
    assert steps[8].robot == 0 and steps[9].robot == 1
    assert steps[-1].args == ("Mug", "Sink") and steps[-1].robot == 1


def test_a_list_of_robots_gives_each_robot_the_step() -> None:
    plan = parse_program("GoToObject([robots[0], robots[1]], 'Sofa')\n", 2)
    assert [s.robot for s in plan.steps()] == [0, 1]


def test_thread_lists_started_and_joined_in_loops() -> None:
    plan = parse_program("""
import threading
def go(r):
    GoToObject(r, 'Apple')
ts = [threading.Thread(target=go, args=(robots[0],)),
      threading.Thread(target=go, args=(robots[1],))]
for t in ts:
    t.start()
for t in ts:
    t.join()
""", 2)
    assert len(plan.phases) == 1 and len(plan.phases[0].threads) == 2


@pytest.mark.parametrize(("source", "message", "line"), [
    ("import os\n", "only threading and time", 1),
    ("from subprocess import run\n", "only threading.Thread and time.sleep", 1),
    ("eval('GoToObject(robots[0], \"Apple\")')\n", "eval is refused", 1),
    ("exec('x')\n", "exec is refused", 1),
    ("f = open('x')\n", "open is refused", 1),
    ("os.system('ls')\n", "os is not available", 1),
    ("import threading\nthreading.Timer(1, None)\n", "attribute Timer", 2),
    ("while True:\n    GoToObject(robots[0], 'Apple')\n", "While statements", 1),
    ("for i in range(n):\n    pass\n", "unknown name n", 1),
    ("for o in objects():\n    pass\n", "unknown name objects", 1),
    ("if robots:\n    GoToObject(robots[0], 'Apple')\n", "a condition is known only", 1),
    ("Teleport(robots[0], 'Apple')\n", "unknown name Teleport", 1),
    ("PutObject(robots[0], 'Apple')\n", "PutObject takes a robot and 2 object names", 1),
    ("GoToObject('Apple', 'Fridge')\n", "the first argument must be a robot", 1),
    ("GoToObject(robots[5], 'Apple')\n", "robot index 5 out of range", 1),
    ("GoToObject(robots[0], f'{1}')\n", "JoinedStr expressions", 1),
    ("def f(r):\n    f(r)\nf(robots[0])\n", "nest deeper", 2),
    ("for i in range(3):\n    break\n", "break and continue", 2),
    ("x = [o for o in 'ab']\n", "ListComp expressions", 1),
    ("def f(\n", "not Python", 1),
])
def test_refused_with_line(source: str, message: str, line: int) -> None:
    with pytest.raises(ProgramError) as err:
        parse_program(source, 2)
    assert message in str(err.value)
    assert err.value.data["line"] == line and err.value.data.get("column")


def test_skill_in_main_while_threads_run_is_refused() -> None:
    source = """
import threading
def go(r):
    GoToObject(r, 'Apple')
t = threading.Thread(target=go, args=(robots[0],))
t.start()
GoToObject(robots[1], 'Fridge')
"""
    with pytest.raises(ProgramError, match="join the threads first"):
        parse_program(source, 2)


def test_one_robot_in_two_running_threads_is_refused() -> None:
    source = """
import threading
def go(r):
    GoToObject(r, 'Apple')
a = threading.Thread(target=go, args=(robots[0],))
b = threading.Thread(target=go, args=(robots[0],))
a.start()
b.start()
a.join()
b.join()
"""
    with pytest.raises(ProgramError, match="runs in two threads at once"):
        parse_program(source, 2)


def test_robot_count_unknown_allows_any_index() -> None:
    assert parse_program("GoToObject(robots[7], 'Apple')\n").steps()[0].robot == 7
