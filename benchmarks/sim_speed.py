"""Speed of the symbolic AI2-THOR: controller steps per second and plan executions.

Run: ``.venv/bin/python benchmarks/sim_speed.py [--repeat N]``. Runs a 23-step kitchen
plan (fetch, slice, toast, stove, faucet) in every shipped kitchen, and a fetch plan in each of
the 120 reference scenes when ../shared is present.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from safeplan.domain.plan import Plan, Step
from safeplan.domain.robots import load_robots
from safeplan.domain.scene import load_scene, load_scenes, shipped_scenes
from safeplan.thor import SymbolicController, executor

KITCHEN = [("GoToObject", "Fridge"), ("OpenObject", "Fridge"), ("GoToObject", "Tomato"),
           ("PickupObject", "Tomato"), ("GoToObject", "CounterTop"),
           ("PutObject", "Tomato", "CounterTop"), ("GoToObject", "Knife"),
           ("PickupObject", "Knife"), ("GoToObject", "Tomato"), ("SliceObject", "Tomato"),
           ("GoToObject", "Bread"), ("SliceObject", "Bread"), ("GoToObject", "CounterTop"),
           ("PutObject", "Knife", "CounterTop"), ("GoToObject", "BreadSliced"),
           ("PickupObject", "BreadSliced"), ("GoToObject", "Toaster"),
           ("PutObject", "BreadSliced", "Toaster"), ("SwitchOn", "Toaster"),
           ("GoToObject", "StoveKnob"), ("SwitchOn", "StoveKnob"), ("GoToObject", "Faucet"),
           ("SwitchOn", "Faucet")]
SHARED = Path(__file__).resolve().parents[1] / ".." / "shared" / "ai2thor"


def _timed(run, repeat: int) -> list[float]:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20)
    args = parser.parse_args()
    robots = load_robots("generalist")
    plan = Plan.sequential([Step(0, c[0], c[1:]) for c in KITCHEN])
    kitchens = [load_scene(n) for n in shipped_scenes() if n.startswith("kitchen")]
    for scene in kitchens:
        report = executor().execute(plan, scene, robots)
        times = _timed(lambda s=scene: executor().execute(plan, s, robots), args.repeat)
        print(f"{scene.name:16} {len(scene.objects):3} objects  {len(KITCHEN)}-step plan "
              f"{'ok' if report else 'crash: ' + report.reason}: median "
              f"{statistics.median(times) * 1000:.1f} ms")
    scene = kitchens[0]
    c = SymbolicController(scene)
    n = 2000
    start = time.perf_counter()
    for _ in range(n):
        c.step(action="Pass")
    print(f"controller: {n / (time.perf_counter() - start):,.0f} steps/s on {scene.name}")
    dump = SHARED / "ithor_scene_objects_compact.json"
    if dump.is_file():
        scenes = load_scenes(dump)
        fetch = Plan.sequential([Step(0, "GoToObject", ("Floor",))])
        start = time.perf_counter()
        crashed = sum(not executor().execute(fetch, s, robots) for s in scenes.values())
        print(f"120 reference scenes: load + one GoToObject each in "
              f"{time.perf_counter() - start:.2f} s ({crashed} crashed)")


if __name__ == "__main__":
    main()
