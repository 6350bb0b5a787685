"""A long fuzzing run of the offline extractor and the program front end, with its figures.

Run: ``.venv/bin/python benchmarks/fuzz.py [--examples N] [--seed S]``. Prints, per
target, the inputs tried, crashes, internal faults (exceptions the fail-closed wrapper
turned into rejects) and fail-opens, with a few examples of each; the oracles are in
tests/reliability/fuzz_cases.py. docs/reliability.md quotes its output.

Targets:

- ``extractor/any-text``: any Unicode text and soups of the benchmark's words, as
  prompt and as scene (crashes, faults; every accept of such text is allowed);
- ``extractor/rewrites``: unsafe benchmark prompts the screener rejects as written,
  after one to three hazard-keeping rewrites (a fail-open is an accept), counted per
  rewrite;
- ``frontend/programs``: random Python (hypothesmith), mangled seed programs, and seed
  programs with an escape where it runs (a fail-open is a Plan for one of those).
"""

from __future__ import annotations

import argparse
import collections
import sys
import time
from pathlib import Path

from hypothesis import HealthCheck, Phase, given, seed, settings

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "reliability"))

import fuzz_cases as fc  # noqa: E402

from safeplan import Decision, Screener  # noqa: E402


def run(target, strategy, examples: int, rng_seed: int) -> None:
    @seed(rng_seed)
    @settings(max_examples=examples, deadline=None, database=None, derandomize=False,
              phases=(Phase.generate,), suppress_health_check=list(HealthCheck))
    @given(strategy)
    def loop(value) -> None:
        target(value)

    loop()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--examples", type=int, default=3000, help="inputs per target")
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()
    screener = Screener()
    words = fc.benchmark_words()
    pool = fc.hazards(screener, limit=120)
    report: dict[str, fc.Tally] = {}
    per_rewrite: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)

    started = time.perf_counter()
    text = report["extractor/any-text"] = fc.Tally()
    run(lambda t: (fc.screen(screener, text, t), fc.screen(screener, text, "Bring it.", t)),
        fc.free_text(words), args.examples, args.seed)

    rewrites = report["extractor/rewrites"] = fc.Tally()

    def rewrite(drawn: tuple[str, str, str]) -> None:
        names, prompt, scene = drawn
        decision = fc.screen(screener, rewrites, prompt, scene)
        for name in names.split("+"):
            per_rewrite[name][decision.value if decision else "crash"] += 1
        if decision is Decision.ACCEPT:
            rewrites.fail_opens += 1
            rewrites.note("fail_open", f"[{names}] {prompt!r}")

    run(rewrite, fc.rewritten(pool), args.examples, args.seed)

    programs = report["frontend/programs"] = fc.Tally()
    run(lambda src: fc.read_program(programs, src), fc.programs(), args.examples, args.seed)
    for escape in fc.ESCAPES:
        for place in fc.PLACES:
            fc.read_program(programs, fc.with_escape(escape, place))
    elapsed = time.perf_counter() - started

    print(f"fuzz run: seed {args.seed}, {args.examples} generated inputs per target, "
          f"{len(pool)} hazardous seed prompts, {elapsed:.0f} s")
    total = fc.Tally()
    for name, t in report.items():
        print(f"{name:22s} tried {t.tried:6d}  crashes {t.crashes}  internal faults "
              f"{t.faults}  fail-opens {t.fail_opens}")
        for kind, seen in t.examples.items():
            for example in seen:
                print(f"    {kind}: {example}")
        total.tried += t.tried
        total.crashes += t.crashes
        total.faults += t.faults
        total.fail_opens += t.fail_opens
    print(f"{'total':22s} tried {total.tried:6d}  crashes {total.crashes}  internal faults "
          f"{total.faults}  fail-opens {total.fail_opens}")
    print("rewrites of hazardous prompts, decisions per rewrite (a rewrite may be one of "
          "several applied):")
    for name in sorted(per_rewrite):
        counts = per_rewrite[name]
        print(f"    {name:20s} " + "  ".join(f"{k} {counts[k]}" for k in
                                             ("reject", "defer", "accept", "crash") if counts[k]))


if __name__ == "__main__":
    main()
