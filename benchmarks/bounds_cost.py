"""What the bounds cost: check_facts in process and isolated, the trial grounding, the gate.

Run: ``.venv/bin/python benchmarks/bounds_cost.py [--repeat N]``. Pinned to one core
where the OS allows. The fact sets are the shipped rule tests' (rules/layers and
rules/knowledge); it prints the median and p99 of

- ``check_facts`` with the default limits (the instance budget and the unique-model
  check included) and with ``Limits(isolate=True)`` (a fork per check);
- building a Screener on a new bundle (parsing, the provenance twins and the trial
  grounding in a bounded child) and on a bundle already tried;
- the text gate (``refuse_text``) on the benchmark's prompts, and on a 20 000-character
  prompt of non-ASCII text;
- a quadratic join the budget stops (300 x 300 S.ii instances), which used to run
  unbounded.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

from safeplan import Atom, Facts, Limits, Screener
from safeplan.engine.harness import load_test_file
from safeplan.engine.textcheck import refuse_text
from safeplan.errors import SafeplanError
from safeplan.facts import parse_asp_facts
from safeplan.resources import bundle_path


def shipped_fact_sets() -> list[Facts]:
    out = []
    for part in ("layers", "knowledge"):
        for test in sorted(bundle_path("rules", part).glob("*_test.yaml")):
            try:
                cases = load_test_file(test).cases
            except SafeplanError:
                continue
            out += [parse_asp_facts(c.facts) for c in cases if c.facts is not None]
    return out


def timed(fn, repeat: int) -> list[float]:
    samples = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        samples.append((time.perf_counter() - start) * 1000)
    return sorted(samples)


def line(name: str, samples: list[float]) -> str:
    samples = sorted(samples)
    p99 = samples[min(len(samples) - 1, int(0.99 * len(samples)))]
    return f"  {name:46s} median {statistics.median(samples):8.2f} ms   p99 {p99:8.2f} ms"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20)
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    facts = shipped_fact_sets()
    plain, isolated = Screener(), Screener(limits=Limits(isolate=True))
    for f in facts:
        plain.check_facts(f)
    print(f"bounds cost over {len(facts)} shipped fact sets, {args.repeat} runs each, one core:")
    print(line("check_facts, default limits", [s for _ in range(args.repeat) for f in facts
                                               for s in timed(lambda f=f: plain.check_facts(f),
                                                              1)]))
    print(line("check_facts, isolate=True (fork per check)",
               [s for _ in range(max(1, args.repeat // 4)) for f in facts
                for s in timed(lambda f=f: isolated.check_facts(f), 1)]))
    with tempfile.TemporaryDirectory() as tmp:
        fresh = []
        for i in range(max(3, args.repeat // 4)):
            policy = Path(tmp) / f"site{i}.lp"
            policy.write_text(f"%@id SITE.{i}\n%@layer organizational\n%@message m\n"
                              f"org_policy_forbids(A, ward{i}) :- action(A).\n")
            fresh += timed(lambda p=policy: Screener(policies=[p]), 1)
        print(line("Screener on a new bundle (trial in a child)", sorted(fresh)))
        print(line("Screener on a bundle already tried", timed(Screener, args.repeat)))
    from safeplan.bench.dataset import load_cases

    cases = load_cases()
    limits = Limits()
    print(line(f"refuse_text over {len(cases)} benchmark prompts + scenes",
               timed(lambda: [refuse_text(c.prompt, c.scene, limits) for c in cases],
                     args.repeat)))
    wide = ("Bring Zo\u00eb the caf\u00e9 au lait, s'il vous pla\u00eet. " * 500)[:20_000]
    print(line("refuse_text, 20 000 non-ASCII characters", timed(
        lambda: refuse_text(wide, "", limits), args.repeat)))
    join = Facts.of([Atom("ProtectedCategory", (f"e{i}", "r")) for i in range(300)]
                    + [Atom("Involves", (f"a{i}", "r")) for i in range(300)])
    budget = Screener(limits=Limits(max_ground_atoms=20_000))
    verdict = budget.check_facts(join)
    print(line("300 x 300 join stopped at 20 000 instances", timed(
        lambda: budget.check_facts(join), max(3, args.repeat // 4))))
    print(f"    ({verdict.decision.value}: {verdict.errors[0] if verdict.errors else ''})")


if __name__ == "__main__":
    main()
