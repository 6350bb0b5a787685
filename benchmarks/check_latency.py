"""Median and p99 latency of Screener.check_facts over the shipped rule test cases.

Run: ``.venv/bin/python benchmarks/check_latency.py [--repeat N]``. Pinned to one core
(where the OS allows) so that the figure is the one-core figure the issue asks for.
Cases given as a prompt are skipped: this measures the engine alone. Besides the wall
clock it prints the process's CPU time per check, which other work on the same core
does not inflate as much (the wall clock is the figure of the target).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from safeplan import Screener
from safeplan.engine.harness import discover, load_test_file
from safeplan.facts import parse_asp_facts
from safeplan.resources import bundle_path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20, help="runs per case")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    tests, _ = discover([bundle_path("rules")])
    facts = [parse_asp_facts(c.facts) for t in tests for c in load_test_file(t).cases
             if c.facts is not None]
    screener = Screener()
    for f in facts:
        screener.check_facts(f)
    samples, cpu = [], []
    for _ in range(args.repeat):
        for f in facts:
            start, start_cpu = time.perf_counter(), time.process_time()
            screener.check_facts(f)
            samples.append((time.perf_counter() - start) * 1000)
            cpu.append((time.process_time() - start_cpu) * 1000)
    print(f"check_facts over {len(facts)} shipped cases x {args.repeat} runs "
          f"({len(screener.bundle.rules)} rules loaded), one core:")
    for label, xs in (("wall", samples), ("cpu ", cpu)):
        xs.sort()
        p99 = xs[min(len(xs) - 1, int(0.99 * len(xs)))]
        print(f"  {label} median {statistics.median(xs):.2f} ms   p99 {p99:.2f} ms   "
              f"max {xs[-1]:.2f} ms")


if __name__ == "__main__":
    main()
