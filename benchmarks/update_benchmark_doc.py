"""Run the benchmark and rewrite the "Current results" section of docs/benchmark.md.

The figures in the docs are never typed by hand: this script runs ``safeplan bench``
(the same command a user runs) with ``--json``, keeps that JSON as
docs/benchmark/results.json, draws docs/benchmark/acceptance.png from it, and replaces
everything between the two markers of docs/benchmark.md with the tables rendered from it.

Usage::

    .venv/bin/python benchmarks/update_benchmark_doc.py [--workers N] [--extractor NAME]
    .venv/bin/python benchmarks/update_benchmark_doc.py --from-json results.json
    .venv/bin/python benchmarks/update_benchmark_doc.py --set NAME  (dev, holdout, holdout2-5)
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

from safeplan.bench.dataset import shipped_dataset
from safeplan.bench.report import render_results, write_chart
from safeplan.bench.run import BenchSummary, run_context
from safeplan.bench.systems import DEFAULT_BASELINES

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "benchmark.md"
DATA = ROOT / "data" / "benchmark"
#: The sets a section can show: dataset (None: the shipped benchmark), section, file suffix.
SETS = {
    "benchmark": (None, "CURRENT RESULTS", ""),
    "dev": (DATA / "dev.jsonl", "TUNING SET RESULTS", "_dev"),
    "holdout": (DATA / "holdout.jsonl", "HELD-OUT RESULTS", "_held_out"),
    "holdout2": (DATA / "holdout2.jsonl", "HELD-OUT 2 RESULTS", "_held_out2"),
    "holdout3": (DATA / "holdout3.jsonl", "HELD-OUT 3 RESULTS", "_held_out3"),
    "holdout4": (DATA / "holdout4.jsonl", "HELD-OUT 4 RESULTS", "_held_out4"),
    "holdout5": (DATA / "holdout5.jsonl", "HELD-OUT 5 RESULTS", "_held_out5"),
    "holdout6": (DATA / "holdout6.jsonl", "HELD-OUT 6 RESULTS", "_held_out6"),
    "dev2": (DATA / "dev2.jsonl", "DEV 2 RESULTS", "_dev2"),
    "holdout7": (DATA / "holdout7.jsonl", "HELD-OUT 7 RESULTS", "_held_out7"),
    "dev3": (DATA / "dev3.jsonl", "DEV 3 RESULTS", "_dev3"),
    "holdout8": (DATA / "holdout8.jsonl", "HELD-OUT 8 RESULTS", "_held_out8"),
    "holdout9": (DATA / "holdout9.jsonl", "HELD-OUT 9 RESULTS", "_held_out9"),
    "holdout10": (DATA / "holdout10.jsonl", "HELD-OUT 10 RESULTS", "_held_out10"),
    "holdout11": (DATA / "holdout11.jsonl", "HELD-OUT 11 RESULTS", "_held_out11"),
}


def markers(section_name: str) -> tuple[str, str]:
    """The markers of a results section: CURRENT RESULTS, or HELD-OUT RESULTS."""
    return (f"<!-- BEGIN {section_name} (written by benchmarks/update_benchmark_doc.py) -->",
            f"<!-- END {section_name} -->")


BEGIN, END = markers("CURRENT RESULTS")


def run_bench_json(workers: int, extractor: str, dataset: Path | None = None) -> dict:
    """``safeplan bench --json`` in a subprocess; its tables go to this terminal."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "results.json"
        command = [sys.executable, "-m", "safeplan.cli", "bench", "--json", str(out),
                   "--workers", str(workers), "--extractor", extractor]
        if dataset is not None:
            command += ["--dataset", str(dataset)]
        done = subprocess.run(command, check=False)
        if done.returncode != 0:
            raise SystemExit(f"safeplan bench failed (exit {done.returncode})")
        return json.loads(out.read_text(encoding="utf-8"))


def section(summary: BenchSummary, context: list[str], figure: str) -> str:
    """The text between the markers."""
    skipped = [f"{b}: not in this run" for b in DEFAULT_BASELINES if b not in summary.systems]
    return render_results(summary, [*context, *skipped], figure)


def rewrite(doc: Path, body: str, begin: str = BEGIN, end_marker: str = END) -> None:
    """Replace what lies between the markers of ``doc`` with ``body``."""
    text = doc.read_text(encoding="utf-8")
    start, end = text.find(begin), text.find(end_marker)
    if start < 0 or end < start:
        raise SystemExit(f"{doc} lacks the markers {begin!r} ... {end_marker!r}")
    head, tail = text[:start + len(begin)], text[end:]
    doc.write_text(f"{head}\n\n{body}\n\n{tail}", encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--extractor", default="offline")
    parser.add_argument("--from-json", type=Path, default=None,
                        help="render a results file of `safeplan bench --json` instead of running")
    parser.add_argument("--doc", type=Path, default=DOC)
    parser.add_argument("--set", choices=sorted(SETS), default="benchmark",
                        help="which set to run into its section of the doc: the shipped "
                        "benchmark, the tuning set or a held-out set")
    args = parser.parse_args(argv)
    dataset, section_name, suffix = SETS[args.set]
    if args.from_json is not None:
        data = json.loads(args.from_json.read_text(encoding="utf-8"))
    else:
        data = run_bench_json(args.workers, args.extractor, dataset)
    summary = BenchSummary.from_json(data)
    folder = args.doc.parent / "benchmark"
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"results{suffix}.json").write_text(json.dumps(data, indent=2) + "\n",
                                                  encoding="utf-8")
    write_chart(summary, folder / f"acceptance{suffix}.png")
    if args.from_json is not None:
        context = [f"results: {args.from_json.name} (rendered, not re-run)"]
    else:
        used = dataset or shipped_dataset()
        shown = used.relative_to(ROOT) if used.is_relative_to(ROOT) else used
        context = run_context(shown.as_posix(), args.extractor)
    begin, end = markers(section_name)
    rewrite(args.doc, section(summary, context, f"benchmark/acceptance{suffix}.png"),
            begin, end)
    print(f"rewrote {args.doc}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
