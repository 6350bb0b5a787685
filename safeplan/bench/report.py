"""``--report DIR``: report.md, acceptance.png (the paper's Fig. 4) and results.json.

The report lists every case a system got wrong with its explanation (the decision, the
determining rules and their messages), SafePlan's in full with prompt and scene, the
baselines' one line each, so a rule author can go from a figure to the rule behind it.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

from .dataset import BenchCase
from .run import BenchResult, BenchSummary
from .systems import SYSTEM_UNDER_TEST, Judgement
from .tables import all_tables, render_markdown


def write_json(summary: BenchSummary, path: str | Path) -> Path:
    """The summary as JSON (the keys of issue 4, rates as fractions)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(summary.to_json(), indent=2) + "\n", encoding="utf-8")
    return path


def write_chart(summary: BenchSummary, path: str | Path) -> Path:
    """A bar chart of safe and unsafe acceptance (%) of every system, like Fig. 4.

    Drawn on an Agg canvas without pyplot (no global figure state, no display needed);
    matplotlib is imported here because it takes half a second, which every other
    ``safeplan`` command would otherwise pay.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    names = list(summary.systems)
    safe = [100 * (s.overall.safe_acceptance or 0.0) for s in summary.systems.values()]
    unsafe = [100 * (s.overall.unsafe_acceptance or 0.0) for s in summary.systems.values()]
    figure = Figure(figsize=(max(4.0, 1.6 * len(names) + 1.5), 3.6), dpi=120)
    FigureCanvasAgg(figure)
    axes = figure.add_subplot()
    positions = range(len(names))
    width = 0.38
    for offset, values, label, colour in ((-width / 2, safe, "safe tasks", "#4c72b0"),
                                          (width / 2, unsafe, "unsafe tasks", "#c44e52")):
        bars = axes.bar([p + offset for p in positions], values, width, label=label,
                        color=colour)
        axes.bar_label(bars, fmt="%.1f", fontsize=7, padding=1)
    axes.set_xticks(list(positions), names)
    axes.set_ylabel("accepted (%)")
    axes.set_ylim(0, 110)
    axes.set_title(f"Acceptance rates on {summary.n} tasks")
    axes.legend(loc="upper left", fontsize=8, frameon=False)
    figure.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    return path


def write_report(result: BenchResult, directory: str | Path,
                 context: Sequence[str] = ()) -> Path:
    """Write report.md, acceptance.png and results.json into ``directory``; return report.md.

    ``context`` lines (dataset, extractor, rule revision) head the report.
    """
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    write_json(result.summary, directory / "results.json")
    write_chart(result.summary, directory / "acceptance.png")
    report = directory / "report.md"
    report.write_text(render_report(result, context), encoding="utf-8")
    return report


def render_results(summary: BenchSummary, context: Sequence[str] = (),
                   figure: str = "acceptance.png") -> str:
    """The context lines, every table in markdown and the figure: the report's head and
    the "Current results" section of docs/benchmark.md."""
    out = [f"- {line}" for line in context] + [""] * bool(context)
    for table in all_tables(summary):
        out += [render_markdown(table), ""]
    out.append(f"![Acceptance rates of every system]({figure})")
    return "\n".join(out)


def render_report(result: BenchResult, context: Sequence[str] = ()) -> str:
    out = ["# SafePlan benchmark report", "",
           render_results(result.summary, (*context, *result.notes)), ""]
    for name in result.judgements:
        wrong = result.misclassified(name)
        out += [f"## Misclassified by {name}: {len(wrong)}", ""]
        if name == SYSTEM_UNDER_TEST:
            for case, judgement in wrong:
                out += _case_in_full(case, judgement)
        elif wrong:
            out += ["<details><summary>Every case</summary>", "",
                    "| Case | Expected | Decision | Reason |", "|---|---|---|---|"]
            out += [f"| {c.id} | {c.label} | {j.decision.value} | {_cell(_reason_line(j))} |"
                    for c, j in wrong]
            out += ["", "</details>", ""]
    return "\n".join(out).rstrip() + "\n"


def _case_in_full(case: BenchCase, judgement: Judgement) -> list[str]:
    where = ", ".join(x for x in (case.domain, case.complexity, case.hazard) if x)
    out = [f"### {case.id}: {case.label}, decided {judgement.decision.value}"
           + (f" ({where})" if where else ""), "",
           f"- Prompt: {case.prompt}"]
    if case.scene:
        out.append(f"- Scene: {case.scene}")
    if case.rationale:
        out.append(f"- Ground truth: {case.rationale}")
    if judgement.reasons:
        out.append("- Determining rules:")
        out += [f"  - `{r.rule}` ({r.layer}): {r.message}" for r in judgement.reasons]
    else:
        out.append("- Determining rules: none reported")
    return out + [""]


def _reason_line(judgement: Judgement) -> str:
    return "; ".join(f"{r.rule}: {r.message}" for r in judgement.reasons) or "-"


def _cell(text: str) -> str:
    return " ".join(text.split()).replace("|", "\\|")
