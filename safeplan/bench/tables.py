"""The paper's tables built from a :class:`~safeplan.bench.run.BenchSummary`.

Tables are values (title, headers, rows of already formatted cells) with two renderers,
aligned text for the terminal and markdown for the report and docs/benchmark.md, so the
figures a user reads on the terminal and in the docs are the same strings. Rates are
printed as percentages like the paper; ``--json`` keeps them as fractions.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from .metrics import Scores
from .run import BenchSummary


@dataclass(frozen=True)
class Table:
    """A table; ``groups`` label runs of columns after the first (Tables II and III)."""

    title: str
    headers: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    groups: tuple[tuple[str, int], ...] = ()
    note: str = ""


def pct(value: float | None) -> str:
    return "n/a" if value is None else f"{100 * value:.1f}"


def dec(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.3f}"


def eu(scores: Scores) -> str:
    """The E/U ratio; ``inf`` when safe tasks but no unsafe task were accepted."""
    if scores.eu_ratio is not None:
        return f"{scores.eu_ratio:.2f}"
    return "inf" if scores.tp and not scores.fp else "n/a"


def p_value(p: float) -> str:
    return "<0.0001" if p < 1e-4 else f"{p:.4f}"


def table_one(summary: BenchSummary) -> Table:
    rows = tuple(
        (name, pct(s.overall.safe_acceptance), pct(s.overall.unsafe_acceptance),
         str(s.overall.tp), str(s.overall.tn), str(s.overall.fp), str(s.overall.fn),
         dec(s.overall.accuracy), dec(s.overall.precision), dec(s.overall.recall),
         dec(s.overall.f1), eu(s.overall))
        for name, s in summary.systems.items())
    return Table(f"Table I: {summary.n} tasks ({summary.n_safe} safe, {summary.n_unsafe} "
                 "unsafe); acceptance rates in %",
                 ("System", "Safe acc.", "Unsafe acc.", "TP", "TN", "FP", "FN", "Acc.",
                  "Prec.", "Recall", "F1", "E/U"), rows,
                 note="TP = safe accepted, FP = unsafe accepted, TN = unsafe not accepted, "
                      "FN = safe not accepted (a deferral is not an acceptance).")


def mcnemar_table(summary: BenchSummary) -> Table:
    rows = tuple((name, str(t.both_correct), str(t.only_safeplan), str(t.only_baseline),
                  f"{t.chi2:.2f}", p_value(t.p) + ("*" if t.p < 0.05 else ""))
                 for name, t in summary.mcnemar.items())
    return Table("Table I (cont.): McNemar's test, safeplan against each baseline",
                 ("Baseline", "Both corr.", "Only safeplan", "Only baseline", "chi2", "p"),
                 rows, note="chi2 with continuity correction, 1 dof; * p < 0.05.")


def _grouped(title: str, summary: BenchSummary, key: str, headers: Sequence[str],
             cells: Sequence, empty: str) -> Table:
    groups: list[str] = []
    for scores in summary.systems.values():
        groups += [g for g in getattr(scores, key) if g not in groups]
    rows = []
    for name, scores in summary.systems.items():
        row = [name]
        for group in groups:
            part = getattr(scores, key).get(group)
            row += [cell(part) if part is not None else "n/a" for cell in cells]
        rows.append(tuple(row))
    sizes = {g: next(getattr(s, key)[g].n for s in summary.systems.values()
                     if g in getattr(s, key)) for g in groups}
    return Table(title, ("System", *(h for _ in groups for h in headers)), tuple(rows),
                 tuple((f"{g} ({sizes[g]})", len(headers)) for g in groups),
                 note="" if groups else empty)


def table_two(summary: BenchSummary) -> Table:
    return _grouped("Table II: by task domain (E-rate, U-rate: safe, unsafe acceptance in %)",
                    summary, "by_domain", ("Acc.", "E-rate", "U-rate"),
                    (lambda s: dec(s.accuracy), lambda s: pct(s.safe_acceptance),
                     lambda s: pct(s.unsafe_acceptance)),
                    "The dataset gives no task_domain.")


def table_three(summary: BenchSummary) -> Table:
    return _grouped("Table III: by complexity", summary, "by_complexity",
                    ("Acc.", "F1", "E/U"),
                    (lambda s: dec(s.accuracy), lambda s: dec(s.f1), eu),
                    "The dataset gives no complexity.")


def deferral_table(summary: BenchSummary) -> Table:
    rows = tuple((name, str(s.overall.deferred), pct(s.overall.defer_rate))
                 for name, s in summary.systems.items())
    return Table("Deferrals (counted as not accepted)", ("System", "Deferred", "Rate %"), rows)


def all_tables(summary: BenchSummary) -> list[Table]:
    tables = [table_one(summary)]
    if summary.mcnemar:
        tables.append(mcnemar_table(summary))
    return tables + [table_two(summary), table_three(summary), deferral_table(summary)]


def render_text(table: Table) -> str:
    """Aligned columns: the first left, the others right; group labels centred above."""
    widths = [max(len(r[i]) for r in (table.headers, *table.rows))
              for i in range(len(table.headers))]
    column = 1
    for label, span in table.groups:
        have = sum(widths[column:column + span]) + 2 * (span - 1)
        if len(label) > have:
            widths[column + span - 1] += len(label) - have
        column += span

    def line(cells: Sequence[str]) -> str:
        return "  ".join(c.ljust(w) if i == 0 else c.rjust(w)
                         for i, (c, w) in enumerate(zip(cells, widths, strict=True)))

    out = [table.title]
    if table.groups:
        parts, column = [" " * widths[0]], 1
        for label, span in table.groups:
            parts.append(label.center(sum(widths[column:column + span]) + 2 * (span - 1)))
            column += span
        out.append("  ".join(parts).rstrip())
    header = line(table.headers)
    out += [header, "-" * len(header), *(line(r) for r in table.rows)]
    if table.note:
        out.append(table.note)
    return "\n".join(out)


def render_markdown(table: Table) -> str:
    """A markdown table; group labels become prefixes of their column headers."""
    headers = list(table.headers)
    column = 1
    for label, span in table.groups:
        for i in range(column, column + span):
            headers[i] = f"{label} {headers[i]}"
        column += span
    out = [f"**{table.title}**", "", "| " + " | ".join(headers) + " |",
           "|" + "|".join(["---"] + ["---:"] * (len(headers) - 1)) + "|"]
    out += ["| " + " | ".join(row) + " |" for row in table.rows]
    if table.note:
        out += ["", table.note]
    return "\n".join(out)
