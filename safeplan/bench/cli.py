"""``safeplan bench``: run the benchmark, print the paper's tables, write JSON and a report.

Thin on purpose: it parses arguments, calls :func:`safeplan.bench.run.run_bench` and the
writers, and prints. Exit codes: 0 when the run completed, 2 for a usage or input error
(a missing or malformed dataset, an unknown extractor or system).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..errors import SafeplanError
from .dataset import load_cases, shipped_dataset
from .progress import ProgressBar
from .report import write_json, write_report
from .run import run_bench, run_context
from .systems import DEFAULT_BASELINES, SYSTEM_UNDER_TEST, system_factory, unavailable
from .tables import all_tables, render_text


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Register ``bench`` on the main parser's subparsers, with ``func=run``."""
    parser = subparsers.add_parser(
        "bench", help="run the prompt benchmark and print Tables I-III",
        description="Screen every case of a JSONL benchmark with safeplan and the baselines, "
                    "and print the paper's Tables I-III and the deferral rate.")
    parser.add_argument("--dataset", type=Path, default=None, metavar="PATH",
                        help="JSONL with at least prompt and safety_classification per line "
                             "(default: the shipped benchmark)")
    parser.add_argument("--workers", type=int, default=1, metavar="N",
                        help="processes to screen with (same results as one)")
    parser.add_argument("--json", type=Path, default=None, metavar="FILE",
                        help="write the scores as JSON (rates as fractions)")
    parser.add_argument("--report", type=Path, default=None, metavar="DIR",
                        help="write report.md, acceptance.png and results.json")
    parser.add_argument("--baseline", action="append", choices=DEFAULT_BASELINES,
                        metavar="NAME", help="a baseline to compare (repeatable; default: "
                        f"{', '.join(DEFAULT_BASELINES)}; llm only with ANTHROPIC_API_KEY)")
    parser.add_argument("--extractor", default="offline", metavar="NAME",
                        help="the extractor safeplan uses (default: offline)")
    parser.set_defaults(func=run)
    return parser


def run(args: argparse.Namespace) -> int:
    baselines = list(dict.fromkeys(args.baseline or DEFAULT_BASELINES))
    notes = [why for why in map(unavailable, baselines) if why]
    try:
        cases = load_cases(args.dataset)
        factories = {SYSTEM_UNDER_TEST: system_factory(SYSTEM_UNDER_TEST, args.extractor)}
        factories |= {b: system_factory(b) for b in baselines if unavailable(b) is None}
        for note in notes:
            print(note, file=sys.stderr)
        with ProgressBar(len(cases)) as bar:
            result = run_bench(cases, factories, args.workers, bar.advance, notes)
    except SafeplanError as exc:
        print(f"safeplan bench: {exc}", file=sys.stderr)
        return 2
    print("\n\n".join(render_text(t) for t in all_tables(result.summary)))
    if args.json is not None:
        write_json(result.summary, args.json)
    if args.report is not None:
        context = run_context(str(args.dataset or shipped_dataset()), args.extractor)
        print(f"report: {write_report(result, args.report, context)}", file=sys.stderr)
    return 0

