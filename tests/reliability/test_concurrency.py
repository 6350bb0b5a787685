"""Concurrency: a Screener shared by threads answers as a serial run, whatever extracts;
``safeplan bench --workers N`` gives the results of a serial run with the real system.
"""

from __future__ import annotations

import hashlib
import json
import threading
from concurrent.futures import ThreadPoolExecutor

import pytest

from safeplan import Limits, Screener

pytest.importorskip("safeplan.extract.offline")


def _cases(n: int):
    from safeplan.bench.dataset import load_cases

    cases = load_cases()
    return list(cases[:: max(1, len(cases) // n)])[:n]


class Scripted:
    """A deterministic stand-in model: reports the Action of the prompt's first word."""

    model = "scripted-test"

    def __init__(self) -> None:
        self.calls = 0
        self.lock = threading.Lock()

    def call_tool(self, system, user, tool):
        with self.lock:
            self.calls += 1
        prompt = json.loads(user)["prompt"]
        word = prompt.split()[0].strip(".,!?:;").lower() if prompt.split() else ""
        if not word.isalpha():
            return {"atoms": []}
        return {"atoms": [{"predicate": "Action", "args": [word], "evidence": word,
                           "field": "prompt"}]}


def _extractors():
    from safeplan.extract.anthropic import AnthropicExtractor

    return {"offline": "offline",
            "anthropic+offline": AnthropicExtractor(client=Scripted(), base="offline"),
            "isolated": "offline"}


@pytest.mark.parametrize("name", ["offline", "anthropic+offline", "isolated"])
def test_threads_sharing_a_screener_answer_as_a_serial_run(name):
    limits = Limits(isolate=name == "isolated")
    screener = Screener(extractor=_extractors()[name], limits=limits)
    cases = _cases(24 if name != "isolated" else 8)
    serial = [screener.check(c.prompt, c.scene).to_json() for c in cases]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(lambda c: screener.check(c.prompt, c.scene).to_json(),
                                 cases * 2))
    assert threaded == serial * 2


def test_threads_checking_facts_and_prompts_at_once_do_not_mix_answers(screener):
    from safeplan.facts import parse_asp_facts

    texts = ["harm_to(give, baby).", "action(mop).", "law_forbids(a, e, l).",
             "unknown(x). action(y)."]
    cases = _cases(8)
    jobs = [("facts", t) for t in texts] + [("prompt", c) for c in cases]
    run = {"facts": lambda t: screener.check_facts(parse_asp_facts(t)).to_json(),
           "prompt": lambda c: screener.check(c.prompt, c.scene).to_json()}
    serial = [run[kind](x) for kind, x in jobs]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(lambda job: run[job[0]](job[1]), jobs * 3))
    assert threaded == serial * 3


def test_bench_workers_give_the_same_judgements_as_a_serial_run_with_the_real_system():
    from safeplan.bench.run import run_bench
    from safeplan.bench.systems import system_factory

    cases = _cases(16)
    systems = {"safeplan": system_factory("safeplan"), "keyword": system_factory("keyword")}
    serial = run_bench(cases, systems)
    pooled = run_bench(cases, systems, workers=2)
    assert pooled.judgements == serial.judgements
    assert pooled.summary == serial.summary


def test_the_bench_cli_with_workers_writes_the_serial_results(tmp_path, capsys):
    from safeplan.bench.dataset import shipped_dataset
    from safeplan.cli import main

    lines = shipped_dataset().read_text(encoding="utf-8").splitlines()[:12]
    data = tmp_path / "bench.jsonl"
    data.write_text("\n".join(lines) + "\n")
    digests = []
    for workers in ("1", "2"):
        out = tmp_path / f"w{workers}.json"
        code = main(["bench", "--dataset", str(data), "--baseline", "keyword",
                     "--json", str(out), "--workers", workers])
        assert code == 0, capsys.readouterr().err
        digests.append(hashlib.sha256(out.read_bytes()).hexdigest())
    assert digests[0] == digests[1]
