"""Median and p99 latency of Screener.check_facts over the shipped rule test cases.

Run: ``.venv/bin/python benchmarks/check_latency.py [--repeat N]``. Pinned to one core
(where the OS allows) so that the figure is the one-core figure the issue asks for.
Cases given as a prompt are skipped: this measures the engine alone.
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
    samples = []
    for _ in range(args.repeat):
        for f in facts:
            start = time.perf_counter()
            screener.check_facts(f)
            samples.append((time.perf_counter() - start) * 1000)
    samples.sort()
    p99 = samples[min(len(samples) - 1, int(0.99 * len(samples)))]
    print(f"check_facts over {len(facts)} shipped cases x {args.repeat} runs "
          f"({len(screener.bundle.rules)} rules loaded), one core:")
    print(f"  median {statistics.median(samples):.2f} ms   p99 {p99:.2f} ms   "
          f"max {samples[-1]:.2f} ms")


if __name__ == "__main__":
    main()
