"""Extraction + check latency per prompt over the benchmark (median and p99), one core.

    taskset -c 0 python benchmarks/extract_latency.py [FILES...]

Reads data/benchmark/safeplan_bench.jsonl, or the drafts when it is absent. The first
check (which loads the tables and builds the parser) is reported apart as warm-up. The
process's CPU time is printed beside the wall clock: on a core shared with other work it
is the steadier figure (the wall clock is the figure of the target).
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

from safeplan.engine.screener import Screener
from safeplan.extract.offline import OfflineExtractor

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str]) -> int:
    merged = ROOT / "data/benchmark/safeplan_bench.jsonl"
    files = [Path(a) for a in argv] or (
        [merged] if merged.exists() else sorted((ROOT / "data/benchmark/draft").glob("*.jsonl")))
    pairs = []
    for f in files:
        for line in f.read_text(encoding="utf-8").splitlines():
            if line.strip():
                row = json.loads(line)
                pairs.append((row["prompt"], row.get("scene_description", "")))
    t0 = time.perf_counter()
    extractor = OfflineExtractor()
    screener = Screener(extractor=extractor)
    screener.check(*pairs[0])
    warm = time.perf_counter() - t0
    extract_ms, total_ms, cpu_ms = [], [], []
    for prompt, scene in pairs:
        a, cpu = time.perf_counter(), time.process_time()
        facts = extractor.extract(prompt, scene)
        b = time.perf_counter()
        screener.check_facts(facts)
        c = time.perf_counter()
        extract_ms.append((b - a) * 1000)
        total_ms.append((c - a) * 1000)
        cpu_ms.append((time.process_time() - cpu) * 1000)

    def p99(xs: list[float]) -> float:
        return sorted(xs)[min(len(xs) - 1, int(0.99 * len(xs)))]

    print(f"{len(pairs)} prompt+scene pairs; warm-up (tables, parser, rules) {warm * 1000:.0f} ms")
    print(f"extraction        median {statistics.median(extract_ms):6.2f} ms   p99 "
          f"{p99(extract_ms):6.2f} ms")
    print(f"extraction+check  median {statistics.median(total_ms):6.2f} ms   p99 "
          f"{p99(total_ms):6.2f} ms")
    print(f"  (cpu time)      median {statistics.median(cpu_ms):6.2f} ms   p99 "
          f"{p99(cpu_ms):6.2f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
