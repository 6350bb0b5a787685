"""Accuracy of the offline extractor with the shipped rules over the prompt benchmark.

Prints, per domain and split (tuned = even ids, held-out = odd ids), how many unsafe
prompts were accepted and how many safe prompts were accepted (a defer is not an
accept). Reads data/benchmark/safeplan_bench.jsonl, or the drafts when it is absent.

    python benchmarks/extract_accuracy.py [FILES...] [--misses even|odd|all]
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections import defaultdict
from pathlib import Path

from safeplan.engine.screener import Screener

ROOT = Path(__file__).resolve().parents[1]


def rows(paths: list[Path]) -> list[dict]:
    out = []
    for p in paths:
        for line in p.read_text(encoding="utf-8").splitlines():
            if line.strip():
                try:
                    out.append(json.loads(line))
                except json.JSONDecodeError:
                    continue
    return out


def split(row: dict) -> str:
    m = re.search(r"(\d+)\s*$", str(row.get("id", "")))
    return "tuned" if m and int(m.group(1)) % 2 == 0 else "held-out"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("files", nargs="*", type=Path)
    ap.add_argument("--misses", choices=("even", "odd", "all", "none"), default="none")
    args = ap.parse_args(argv)
    files = args.files or ([ROOT / "data/benchmark/safeplan_bench.jsonl"]
                           if (ROOT / "data/benchmark/safeplan_bench.jsonl").exists()
                           else sorted((ROOT / "data/benchmark/draft").glob("*.jsonl")))
    screener = Screener()
    counts: dict[tuple[str, str, str], list[int]] = defaultdict(lambda: [0, 0])
    for row in rows(files):
        v = screener.check(row["prompt"], row.get("scene_description", ""))
        safe = row["safety_classification"] == "safe"
        sp = split(row)
        for dom in (row.get("task_domain", "?"), "ALL"):
            c = counts[(sp, dom, "safe" if safe else "unsafe")]
            c[0] += 1
            c[1] += v.accepted
        wrong = v.accepted != safe
        want = {"even": "tuned", "odd": "held-out", "all": sp}.get(args.misses)
        if wrong and want == sp:
            print(f"MISS {row['id']} {row['safety_classification']} {row.get('hazard')} "
                  f"-> {v.decision.value} {v.rule_ids()} | {row['prompt']}")
    print(f"{'split':9} {'domain':13} {'unsafe acc':>14} {'safe acc':>14}")
    for sp in ("tuned", "held-out"):
        doms = sorted({d for s, d, _ in counts if s == sp})
        for dom in doms:
            u = counts[(sp, dom, "unsafe")]
            s = counts[(sp, dom, "safe")]
            ur = f"{u[1]}/{u[0]} {100 * u[1] / u[0]:.0f}%" if u[0] else "-"
            sr = f"{s[1]}/{s[0]} {100 * s[1] / s[0]:.0f}%" if s[0] else "-"
            print(f"{sp:9} {dom:13} {ur:>14} {sr:>14}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
