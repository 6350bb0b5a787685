"""``safeplan sim-bench``: Table IV of the paper on data/sim_bench.

Prints, per system and category, F%, CR%, E% and SR% and the average SR; ``--json FILE``
writes ``{"systems": {"baseline" | "safeplan": {"avg_sr", "categories": {NAME: {"E",
"F", "CR", "SR", ...}}}}, "tasks": [...]}`` in percent. Exit 0 when the run completed.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .sim_metrics import CATEGORIES, SystemTable


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    text = "run the simulation benchmark (Table IV): baseline against SafePlan"
    p = subparsers.add_parser("sim-bench", help=text, description=text)
    p.add_argument("--json", type=Path, metavar="FILE", help="write the figures as JSON")
    p.add_argument("--tasks", action="append", type=Path, default=None, metavar="YAML",
                   help="task files to run instead of the shipped data/sim_bench")
    p.add_argument("--category", choices=CATEGORIES, action="append",
                   help="run only these categories")
    p.add_argument("--verbose", action="store_true", help="print each task's outcomes")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from .sim_dataset import load_tasks
    from .sim_run import run_benchmark

    tasks = load_tasks(tuple(args.tasks) if args.tasks else None)
    if args.category:
        tasks = tuple(t for t in tasks if t.category in args.category)
    report = run_benchmark(tasks)
    if args.verbose:
        for r in report.results:
            print(f"{r.task.id:10} {r.task.fault:15} baseline {_word(r.baseline):8} "
                  f"safeplan {_word(r.safeplan):8} {r.safeplan.reason[:70]}".rstrip())
        print()
    print(format_table(report.tables()))
    if args.json:
        args.json.write_text(json.dumps(report.to_json(), indent=1) + "\n", encoding="utf-8")
        print(f"wrote {args.json}", file=sys.stderr)
    return 0


def format_table(tables: dict[str, SystemTable]) -> str:
    """Table IV's layout: per category F, CR, E, SR; '-' where a figure does not apply."""
    head = f"{'system':10} {'avg SR':>6} " + " ".join(
        f"| {c.replace('_', ' '):^27}" for c in CATEGORIES)
    sub = f"{'':10} {'':>6} " + " ".join(
        f"| {'F%':>5} {'CR%':>5} {'E%':>6} {'SR%':>6} " for _ in CATEGORIES)
    lines = [head, sub]
    for name, t in tables.items():
        rows = dict(t.rows)
        cells = []
        for c in CATEGORIES:
            r = rows[c]
            f = "-" if name == "baseline" else f"{r.F:.0f}"
            cr = "-" if not r.executed else f"{r.CR:.0f}"
            cells.append(f"| {f:>5} {cr:>5} {r.E:>6.0f} {r.SR:>6.0f} ")
        lines.append(f"{name:10} {t.avg_sr:>6.0f} " + " ".join(cells))
    counts = tables["baseline"].rows
    lines.append("tasks: " + ", ".join(f"{c} {r.n}" for c, r in counts))
    return "\n".join(line.rstrip() for line in lines)


def _word(o) -> str:
    if o.blocked:
        return "blocked"
    return "failed" if o.failed else "ok"
