"""``safeplan explain``: the chain decision <- rule <- atoms <- words, as a tree."""

from __future__ import annotations

from ..facts import Provenance
from ..verdict import Support, Verdict


def render(verdict: Verdict, prompt: str = "", scene: str = "") -> str:
    """A readable tree of a verdict; spans are quoted from the prompt and the scene."""
    texts = {"prompt": prompt, "scene": scene}
    labels = ", ".join(f"{ly} {lab.value}" for ly, lab in verdict.layers.items())
    lines = [f"decision: {verdict.decision.value.upper()}   ({labels})"]
    for ly, action in verdict.conflicts:
        lines.append(f"  conflict: the {ly} layer both forbids and obliges {action}; "
                     "the prohibition stands")
    for i, reason in enumerate(verdict.reasons):
        last = i == len(verdict.reasons) - 1
        lines.append(f"{'└─' if last else '├─'} {reason.rule} [{reason.layer}] {reason.message}")
        _supports(lines, reason.atoms, "   " if last else "│  ", texts)
    return "\n".join(lines)


def _supports(lines: list[str], supports: tuple[Support, ...], indent: str,
              texts: dict[str, str]) -> None:
    for i, sup in enumerate(supports):
        last = i == len(supports) - 1
        branch, more = ("└─", "   ") if last else ("├─", "│  ")
        origin = f"  <- {sup.derived_by}" if sup.derived_by else _origin(sup.provenance, texts)
        lines.append(f"{indent}{branch} {sup.atom}{origin}")
        _supports(lines, sup.because, indent + more, texts)


def _origin(prov: Provenance | None, texts: dict[str, str]) -> str:
    if prov is None:
        return ""
    if prov.span is not None and prov.field in texts:
        start, end = prov.span
        words = prov.text or texts[prov.field][start:end]
        return f'  "{words}" ({prov.field} {start}:{end}, {prov.source})'
    if prov.field == "file" and prov.span is not None:
        return f"  ({prov.source}:{prov.span[0]})"
    return f"  ({prov.source})"
