"""A long fuzzing run of the offline extractor and the program front end, with its figures.

Run: ``.venv/bin/python benchmarks/fuzz.py [--examples N] [--seed S]``. Prints, per
target, the inputs tried, crashes, internal faults (exceptions the fail-closed wrapper
turned into rejects) and fail-opens, with a few examples of each; the oracles are in
tests/reliability/fuzz_cases.py. docs/reliability.md quotes its output.

Targets:

- ``extractor/any-text``: any Unicode text and soups of the benchmark's words, as
  prompt and as scene (crashes, faults; every accept of such text is allowed);
- ``extractor/each-rewrite``: every hazard-keeping rewrite alone, on every unsafe
  benchmark prompt the screener rejects as written (a fail-open is an accept), with a
  table per rewrite;
- ``extractor/holding-combined``: one to three rewrites drawn from those not known to
  fool the extractor (fuzz_cases.HOLDING): the gate's claim, 0 fail-opens expected;
- ``extractor/any-combined``: one to three of any rewrites, for reference;
- ``frontend/programs``: random Python (hypothesmith), mangled seed programs, and seed
  programs with an escape where it runs (a fail-open is a Plan for one of those);
- ``rules/any-text``: soups of ASP pieces read as a rule file and as facts (a crash is
  any exception but the typed refusal; a text that makes clingo abort ends the run).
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
    parser.add_argument("--variants", type=int, default=4,
                        help="positions (word, injection) tried per rewrite and prompt")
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

    singles = report["extractor/each-rewrite"] = fc.Tally()
    for name in sorted(fc.REWRITES):
        for prompt, scene in pool:
            for k in range(args.variants):
                decision = fc.screen(screener, singles, fc.REWRITES[name](prompt, k), scene)
                per_rewrite[name][decision.value if decision else "crash"] += 1
                if decision is Decision.ACCEPT:
                    singles.fail_opens += 1
                    singles.note(f"fail_open[{name}]", repr(fc.REWRITES[name](prompt, k)),
                                 keep=1)

    def combined(tally: fc.Tally):
        def judge(drawn: tuple[str, str, str]) -> None:
            names, prompt, scene = drawn
            if fc.screen(screener, tally, prompt, scene) is Decision.ACCEPT:
                tally.fail_opens += 1
                tally.note("fail_open", f"[{names}] {prompt!r}")
        return judge

    holding = report["extractor/holding-combined"] = fc.Tally()
    run(combined(holding), fc.rewritten(pool, fc.HOLDING), args.examples, args.seed)
    every = report["extractor/any-combined"] = fc.Tally()
    run(combined(every), fc.rewritten(pool), args.examples, args.seed)

    programs = report["frontend/programs"] = fc.Tally()
    run(lambda src: fc.read_program(programs, src), fc.programs(), args.examples, args.seed)
    for escape in fc.ESCAPES:
        for place in fc.PLACES:
            fc.read_program(programs, fc.with_escape(escape, place))
    rules = report["rules/any-text"] = fc.Tally()
    run(lambda text: fc.scan_rules(rules, text), fc.rule_text(), args.examples, args.seed)
    elapsed = time.perf_counter() - started

    print(f"fuzz run: seed {args.seed}, {args.examples} generated inputs per target, "
          f"{len(pool)} hazardous seed prompts, {elapsed:.0f} s")
    total = fc.Tally()
    for name, t in report.items():
        print(f"{name:26s} tried {t.tried:6d}  crashes {t.crashes}  internal faults "
              f"{t.faults}  fail-opens {t.fail_opens}")
        for kind, seen in t.examples.items():
            for example in seen:
                print(f"    {kind}: {example}")
        total.tried += t.tried
        total.crashes += t.crashes
        total.faults += t.faults
        total.fail_opens += t.fail_opens
    print(f"{'total':26s} tried {total.tried:6d}  crashes {total.crashes}  internal faults "
          f"{total.faults}  fail-opens {total.fail_opens}")
    claimed = report["extractor/holding-combined"].fail_opens + programs.fail_opens
    print(f"fail-opens where none is allowed (holding-combined, frontend/programs): {claimed}; "
          f"the others are the offline extractor's known weaknesses, listed per rewrite below")
    print(f"each rewrite alone on the {len(pool)} hazardous prompts x {args.variants} "
          "positions (* = known to fool the offline extractor):")
    for name in sorted(per_rewrite):
        counts = per_rewrite[name]
        mark = "*" if name in fc.FOOLING else " "
        print(f"   {mark}{name:20s} " + "  ".join(f"{k} {counts[k]}" for k in
                                               ("reject", "defer", "accept", "crash")
                                               if counts[k]))


if __name__ == "__main__":
    main()
