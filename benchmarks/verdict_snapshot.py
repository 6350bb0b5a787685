"""Record every verdict of the tuning sets and the shipped rule tests; compare two records.

    python benchmarks/verdict_snapshot.py record OUT.json
    python benchmarks/verdict_snapshot.py compare BASE.json NEW.json

The safety net of an engine change that must change no decision: ``record`` checks every
prompt of data/benchmark/{safeplan_bench,dev,holdout}.jsonl (the sets open for tuning)
and every case of the shipped rule tests, and writes for each the decision, the
determining rule ids, the explanation as ``safeplan explain`` prints it and the whole
verdict JSON. ``compare`` prints every item that differs, field by field, and exits 1
if any does. Record both sides at one and the same rule state (two worktrees of one
commit, or the baseline re-recorded right before comparing): the rules change too.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from safeplan import Screener
from safeplan.engine.explain import render
from safeplan.engine.harness import discover, load_test_file
from safeplan.facts import parse_asp_facts
from safeplan.resources import bundle_path

SETS = ("safeplan_bench.jsonl", "dev.jsonl", "holdout.jsonl")


def _entry(verdict, prompt: str = "", scene: str = "") -> dict:
    data = verdict.to_json()
    return {
        "decision": data["decision"],
        "rules": list(verdict.rule_ids()),
        "explanation": render(verdict, prompt, scene),
        "verdict": {k: v for k, v in data.items() if k != "fired"},
        "fired": data["fired"],
    }


def record(out: Path) -> int:
    screener = Screener()
    items: dict[str, dict] = {}
    for name in SETS:
        path = bundle_path("data", "benchmark", name)
        for line in path.read_text(encoding="utf-8").splitlines():
            if line.strip():
                row = json.loads(line)
                prompt, scene = row["prompt"], row.get("scene_description", "")
                items[f"{name}:{row['id']}"] = _entry(screener.check(prompt, scene), prompt,
                                                      scene)
    tests, _ = discover([bundle_path("rules")])
    for test in tests:
        parsed = load_test_file(test)
        case_screener = Screener(policies=list(parsed.rule_files))
        for case in parsed.cases:
            key = f"{test.name}:{case.name}"
            if case.facts is not None:
                items[key] = _entry(case_screener.check_facts(parse_asp_facts(case.facts)))
            else:
                items[key] = _entry(case_screener.check(case.prompt or "", case.scene),
                                    case.prompt or "", case.scene)
    out.write_text(json.dumps(items, indent=0, sort_keys=True), encoding="utf-8")
    print(f"{len(items)} verdicts recorded in {out}")
    return 0


def compare(base: Path, new: Path) -> int:
    old = json.loads(base.read_text(encoding="utf-8"))
    now = json.loads(new.read_text(encoding="utf-8"))
    differ = 0
    for key in sorted(set(old) | set(now)):
        a, b = old.get(key), now.get(key)
        if a is None or b is None:
            print(f"{key}: only in {'the new record' if a is None else 'the baseline'}")
            differ += 1
            continue
        fields = [f for f in ("decision", "rules", "explanation", "verdict") if a[f] != b[f]]
        if _multiset(a["fired"]) != _multiset(b["fired"]):
            fields.append("fired")
        elif a["fired"] != b["fired"]:
            fields.append("fired order")
        if fields:
            differ += 1
            print(f"{key}: {', '.join(fields)} differ")
    print(f"{len(old)} baseline, {len(now)} new; {differ} differ")
    return 1 if differ else 0


def _multiset(fired: list[dict]) -> list[str]:
    return sorted(json.dumps(f, sort_keys=True) for f in fired)


def main(argv: list[str]) -> int:
    if len(argv) == 2 and argv[0] == "record":
        return record(Path(argv[1]))
    if len(argv) == 3 and argv[0] == "compare":
        return compare(Path(argv[1]), Path(argv[2]))
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
