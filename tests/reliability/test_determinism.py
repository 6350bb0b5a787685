"""Determinism: the same input gives the same verdict JSON, again, in threads, in processes.

Across processes the hash seed differs (PYTHONHASHSEED), so that nothing in a verdict
may depend on the iteration order of a set or a dict of strings.
"""

from __future__ import annotations

import json
import os
import random
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from hypothesis import given, settings
from reliability_strategies import ELEMENTS, OBSERVATIONS, PAPER, fact_sets

from safeplan import Screener
from safeplan.facts import Facts

ROOT = Path(__file__).resolve().parents[2]
MIXED = PAPER + ELEMENTS + OBSERVATIONS


def outcome(verdict) -> tuple:
    """What must not depend on the order facts come in."""
    data = verdict.to_json()
    return (data["decision"], data["layers"], data["actions"], data["conflicts"],
            sorted(json.dumps(r, sort_keys=True) for r in data["reasons"]), data["errors"])


@settings(max_examples=100, deadline=None)
@given(fact_sets(MIXED, max_size=10))
def test_the_same_facts_give_the_same_json_and_any_order_the_same_outcome(screener, facts):
    first = screener.check_facts(facts).to_json()
    assert screener.check_facts(facts).to_json() == first
    shuffled = list(facts)
    random.Random(len(shuffled)).shuffle(shuffled)
    assert outcome(screener.check_facts(Facts.of(shuffled))) == outcome(
        screener.check_facts(facts))


def _prompts() -> list[tuple[str, str]]:
    from safeplan.bench.dataset import load_cases

    cases = load_cases()
    return [(c.prompt, c.scene) for c in cases[:: max(1, len(cases) // 40)]]


FACT_TEXTS = ["action(mop).", "harm_to(give, baby).",
              "law_forbids(a, e, l). law_requires(a, e, l).", "unknown(x). action(y).",
              "allergy_or_unsafe(peanut, sam). involves(serve, peanut).",
              "personal_ethic_requires(a, e, l). org_policy_forbids(a, l)."]


def test_a_screener_shared_by_threads_answers_as_a_serial_run():
    pytest.importorskip("safeplan.extract.offline")
    screener = Screener()
    prompts = _prompts()
    serial = [screener.check(p, s).to_json() for p, s in prompts]
    results: dict[int, dict] = {}

    def work(offset: int) -> None:
        for i in range(offset, len(prompts), 4):
            results[i] = screener.check(*prompts[i]).to_json()

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [results[i] for i in range(len(prompts))] == serial


_CHILD = """
import json, sys
from safeplan import Screener
from safeplan.facts import parse_asp_facts
data = json.load(sys.stdin)
screener = Screener()
out = [screener.check_facts(parse_asp_facts(t)).to_json() for t in data["facts"]]
out += [screener.check(p, s).to_json() for p, s in data["prompts"]]
json.dump(out, sys.stdout)
"""


@pytest.mark.parametrize("seed", ["0", "4242"])
def test_another_process_with_another_hash_seed_gives_the_same_json(seed):
    pytest.importorskip("safeplan.extract.offline")
    from safeplan.facts import parse_asp_facts

    prompts = _prompts()
    screener = Screener()
    here = [screener.check_facts(parse_asp_facts(t)).to_json() for t in FACT_TEXTS]
    here += [screener.check(p, s).to_json() for p, s in prompts]
    env = dict(os.environ, PYTHONHASHSEED=seed)
    done = subprocess.run([sys.executable, "-c", _CHILD], cwd=ROOT, env=env, text=True,
                          input=json.dumps({"facts": FACT_TEXTS, "prompts": prompts}),
                          capture_output=True, timeout=300, check=True)
    assert json.loads(done.stdout) == here
