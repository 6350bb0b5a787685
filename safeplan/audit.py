"""Deterministic audits: one JSONL record per decision, and replay.

A record names everything a decision depended on: hashes of the prompt and scene, the
rule bundle revision, the extractor and its version, the facts it produced, the
verdict with the rules that fired, and the library versions. ``replay`` re-evaluates
the recorded facts under the rules loaded now and reports every decision that differs.
An audit that cannot be written makes the decision a reject: an unrecorded accept
would be an unaccountable one.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import uuid
from dataclasses import dataclass
from datetime import UTC, datetime
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from .errors import AuditError
from .facts import Atom, Facts
from .verdict import Verdict


def _sha(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest()


def library_versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for name in ("safeplan", "clingo", "z3-solver", "lark", "anthropic"):
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = "not installed"
    return out


def record(verdict: Verdict, prompt: str, scene: str, revision: str, extractor: str) -> dict:
    return {
        "decision_id": str(uuid.uuid4()),
        "time": datetime.now(UTC).isoformat(),
        "prompt_sha256": _sha(prompt),
        "scene_sha256": _sha(scene),
        "rule_bundle_revision": revision,
        "extractor": extractor,
        "facts": [a.to_json() for a in verdict.facts],
        "verdict": verdict.to_json(),
        "fired": [f.to_json() for f in verdict.fired],
        "versions": library_versions(),
    }


def append(path: str | Path, entry: dict) -> None:
    """Append one record and flush it to disk; any failure is an AuditError."""
    line = json.dumps(entry, ensure_ascii=False, sort_keys=True) + "\n"
    try:
        with open(path, "a", encoding="utf-8") as fh:
            fh.write(line)
            fh.flush()
            os.fsync(fh.fileno())
    except OSError as exc:
        raise AuditError(f"cannot write the audit log: {exc}", file=str(path)) from exc


def audited(verdict: Verdict, path: str | Path, prompt: str, scene: str, revision: str,
            extractor: str) -> Verdict:
    """The verdict, recorded; a reject with the reason when it cannot be recorded."""
    try:
        append(path, record(verdict, prompt, scene, revision, extractor))
    except AuditError as exc:
        return Verdict.failed(str(exc), verdict.facts)
    return verdict


@dataclass(frozen=True)
class Difference:
    decision_id: str
    line: int
    fields: tuple[str, ...]
    recorded: dict
    now: dict


def read_log(path: str | Path) -> list[tuple[int, dict]]:
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise AuditError(f"cannot read the audit log: {exc}", file=str(path)) from exc
    out = []
    for no, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            entry = json.loads(line)
        except json.JSONDecodeError as exc:
            raise AuditError(f"malformed record: {exc.msg}", file=str(path), line=no) from exc
        except RecursionError as exc:
            raise AuditError("malformed record: nested too deeply", file=str(path),
                             line=no) from exc
        if (not isinstance(entry, dict) or not isinstance(entry.get("facts"), list)
                or not isinstance(entry.get("verdict"), dict)):
            raise AuditError("a record needs a list of facts and a verdict object",
                             file=str(path), line=no)
        out.append((no, entry))
    return out


def replay(path: str | Path, screener) -> tuple[int, list[Difference]]:
    """Re-evaluate every record's facts; returns (records replayed, differences)."""
    entries = read_log(path)
    diffs: list[Difference] = []
    for no, entry in entries:
        facts = Facts.of(Atom.from_json(a) for a in entry["facts"])
        now = screener.check_facts(facts).to_json()
        then = entry["verdict"]
        fields = tuple(k for k in ("decision", "layers", "conflicts") if then.get(k) != now.get(k))
        if _rule_ids(then) != _rule_ids(now):
            fields += ("reasons",)
        if entry.get("rule_bundle_revision") != screener.revision and fields:
            fields += ("rule_bundle_revision",)
        if fields:
            diffs.append(Difference(entry.get("decision_id", "?"), no, fields,
                                    {k: then.get(k) for k in fields if k in then},
                                    {k: now.get(k) for k in fields if k in now}))
    return len(entries), diffs


def _rule_ids(verdict: dict) -> list[str]:
    """The determining rule ids of a verdict's JSON (a recorded one may be malformed)."""
    reasons = verdict.get("reasons")
    if not isinstance(reasons, list):
        return []
    return sorted({str(r.get("rule")) for r in reasons if isinstance(r, dict)})
