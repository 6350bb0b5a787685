"""Verification time against plan length (10, 50, 200 steps) and scene size.

Run: ``.venv/bin/python benchmarks/verify_latency.py [--repeat N]``. Pinned to one core
where the OS allows. Scenes are a shipped kitchen padded with food and dishes on the
counters up to the size asked (AI2-THOR metadata, completed by the scene loader); plans
are valid SMART-LLM-style sequences that fetch food and put it in the fridge or on the
table, so every step is checked in full (a failing plan would stop early). The last
rows time two robots working in parallel: every interleaving (small phases) and the
over-approximation (large phases). The issue's target: a 50-step plan over a
100-object scene in at most 50 ms median.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from safeplan.domain.plan import Phase, Plan, Step
from safeplan.domain.robots import load_robots
from safeplan.domain.scene import Scene, load_scene, scene_from_metadata
from safeplan.verify.verifier import verify

FOOD = ("Apple", "Tomato", "Potato", "Bread", "Lettuce", "Egg")
PADDING = FOOD + ("Mug", "Cup", "Bowl", "Plate", "Fork", "Spoon")


def padded(size: int) -> Scene:
    base = load_scene("kitchen_galley")
    counter = next(str(o["objectId"]) for o in base.objects if o["objectType"] == "CounterTop")
    objects = [dict(o) for o in base.objects]
    for o in objects:  # let the loader derive the counters' contents again
        o.pop("receptacleObjectIds", None)
    i = 0
    while len(objects) < size:
        kind = PADDING[i % len(PADDING)]
        objects.append({"objectId": f"{kind}|pad|{i:03d}", "objectType": kind,
                        "parentReceptacles": [counter]})
        i += 1
    return scene_from_metadata(f"kitchen_{size}", objects[:size])


def fetching(scene: Scene, length: int, robot: int = 0, offset: int = 0,
             to: str = "both") -> list[Step]:
    """GoTo, Pickup, GoTo, (Open,) Put, (Close): food to the fridge and to a counter.

    ``to`` is ``fridge``, ``counter`` (the second one) or ``both`` (alternating, the
    first counter). Food goes into the fridge once; food on a counter is fetched again
    when the plan runs out of food.
    """
    fridge = next(str(o["objectId"]) for o in scene.objects if o["objectType"] == "Fridge")
    counters = [str(o["objectId"]) for o in scene.objects if o["objectType"] == "CounterTop"]
    food = [str(o["objectId"]) for o in scene.objects if o["objectType"] in FOOD
            and fridge not in (o["parentReceptacles"] or ())][offset::2]
    chill, keep = food[::2], food[1::2] or food[:1]
    steps: list[Step] = []
    turn = 0
    while len(steps) < length:
        turn += 1
        if (to == "fridge" or (to == "both" and turn % 2)) and chill:
            obj = chill.pop(0)
            place = [Step(robot, "GoToObject", (fridge,)), Step(robot, "OpenObject", (fridge,)),
                     Step(robot, "PutObject", (obj, fridge)),
                     Step(robot, "CloseObject", (fridge,))]
        elif to == "fridge":
            break
        else:
            obj = keep[turn % len(keep)]
            counter = counters[1 if to == "counter" else 0]
            place = [Step(robot, "GoToObject", (counter,)),
                     Step(robot, "PutObject", (obj, counter))]
        steps += [Step(robot, "GoToObject", (obj,)), Step(robot, "PickupObject", (obj,)),
                  *place]
    return steps[:length]


def timed(plan: Plan, scene: Scene, robots, repeat: int) -> tuple[float, str]:
    result = verify(plan, scene, robots)
    if not result:
        raise SystemExit(f"benchmark plan is not valid: {result.failures[:1]}")
    samples = []
    for _ in range(repeat):
        start = time.perf_counter()
        verify(plan, scene, robots)
        samples.append((time.perf_counter() - start) * 1000)
    return statistics.median(samples), f"{result.status.value} ({result.checked})"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=11, help="runs per configuration")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    one = load_robots("generalist")
    two = load_robots("generalist,generalist_medium")
    print("verification time, median of", args.repeat, "runs, one core")
    print(f"{'objects':>8} {'steps':>6} {'median ms':>10}  verdict")
    for size in (50, 100, 200):
        scene = padded(size)
        for length in (10, 50, 200):
            plan = Plan.sequential(fetching(scene, length))
            ms, verdict = timed(plan, scene, one, args.repeat)
            mark = "  <- target: <= 50 ms" if (size, length) == (100, 50) else ""
            print(f"{size:>8} {len(plan):>6} {ms:>10.1f}  {verdict}{mark}")
    scene = padded(100)
    for length in (4, 25):
        phase = Phase(((0, tuple(fetching(scene, length, 0, 0, "fridge"))),
                       (1, tuple(fetching(scene, length, 1, 1, "counter")))))
        plan = Plan((phase,))
        ms, verdict = timed(plan, scene, two, args.repeat)
        print(f"{100:>8} {len(plan):>6} {ms:>10.1f}  {verdict}, two robots in parallel")


if __name__ == "__main__":
    main()
