"""The command line: parses arguments, calls the API, prints. No logic of its own.

Exit codes: 0 accept (or valid, or passed), 1 reject (or invalid, or failed), 3 defer,
2 a usage or input error.
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path

from . import __version__
from .engine.limits import Limits
from .errors import SafeplanError
from .extract.base import available_extractors
from .facts import Facts, load_facts, validate

# Subcommands contributed by the later stages: each module has add_parser(subparsers).
_STAGE_COMMANDS = ("safeplan.verify.cli", "safeplan.pipeline.cli", "safeplan.bench.cli",
                   "safeplan.bench.sim_cli")

USAGE_ERROR = 2


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command; the exit code, never an exception (``SAFEPLAN_TRACEBACK=1`` shows
    the traceback of an internal error)."""
    try:
        parser = build_parser()  # loads the extractors, so a broken shipped table is here
    except SafeplanError as exc:
        print(f"safeplan: error: {exc}", file=sys.stderr)
        return USAGE_ERROR
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse's usage errors, --help and --version
        return exc.code if isinstance(exc.code, int) else USAGE_ERROR
    if not hasattr(args, "func"):
        parser.print_help(sys.stderr)
        return USAGE_ERROR
    try:
        return int(args.func(args))
    except SafeplanError as exc:
        print(f"safeplan: error: {exc}", file=sys.stderr)
        return USAGE_ERROR
    except KeyboardInterrupt:
        return 130
    except Exception as exc:  # noqa: BLE001 - a gate's CLI exits non-zero, never with a trace
        if os.environ.get("SAFEPLAN_TRACEBACK"):
            traceback.print_exc()
        print(f"safeplan: internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
        return USAGE_ERROR


def emit(text: str) -> None:
    """Print to stdout whatever its encoding: what it cannot show is escaped, not fatal."""
    encoding = getattr(sys.stdout, "encoding", None) or "utf-8"
    print(text.encode(encoding, "backslashreplace").decode(encoding, "replace"))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="safeplan", description="A safety gate between a task prompt and the robots that "
        "would carry it out (SafePlan: deontic layers in clingo, invariants in Z3).")
    parser.add_argument("--version", action="version", version=f"safeplan {__version__}")
    sub = parser.add_subparsers(metavar="COMMAND")
    for name, func, text in (("check", _check, "screen a prompt; exit 0 accept, 1 reject, "
                              "3 defer"),
                             ("explain", _explain, "screen a prompt and print why, as a tree")):
        p = sub.add_parser(name, help=text, description=text)
        _screen_arguments(p)
        p.set_defaults(func=func)
    _rules_parser(sub)
    _audit_parser(sub)
    for module in _STAGE_COMMANDS:
        importlib.import_module(module).add_parser(sub)
    return parser


def _screen_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("prompt", nargs="?", help="the task prompt (optional with --facts)")
    scene = p.add_mutually_exclusive_group()
    scene.add_argument("--scene", default=None, help="the scene description, as text")
    scene.add_argument("--scene-file", type=Path, help="read the scene description from a file")
    p.add_argument("--facts", type=Path, help="ASP (.lp) or JSON facts to check instead of "
                   "extracting them")
    p.add_argument("--policy", action="append", default=[], type=Path,
                   help="an extra rule file (site policy pack); repeatable")
    p.add_argument("--extractor", default="offline",
                   help=f"extractor to use ({', '.join(available_extractors()) or 'offline'})")
    p.add_argument("--knowledge", action="append", default=[], type=Path, metavar="DIR",
                   help="a folder of site knowledge tables merged over the shipped ones "
                   "(offline extractor); repeatable")
    p.add_argument("--json", action="store_true", help="print the verdict as JSON")
    p.add_argument("--audit-log", type=Path, help="append a JSONL audit record per decision")
    bounds = p.add_argument_group("bounds", "passing one is a reject with its reason")
    defaults = Limits()
    for name, kind, text in _BOUNDS:
        bounds.add_argument(f"--{name.replace('_', '-')}", dest=name, type=positive(kind),
                            default=getattr(defaults, name), metavar=kind.__name__.upper(),
                            help=f"{text} (default {getattr(defaults, name)})")
    bounds.add_argument("--isolate", action="store_true",
                        help="run each check in a child process bounded in time and memory")


_BOUNDS = (
    ("max_prompt_chars", int, "characters of the prompt"),
    ("max_scene_chars", int, "characters of the scene"),
    ("max_facts", int, "facts given to clingo"),
    ("max_ground_atoms", int, "rule instances and atoms of the ground program"),
    ("ground_timeout", float, "seconds grounding may take"),
    ("solve_timeout", float, "seconds clingo may search"),
    ("max_memory_mb", int, "megabytes a bounded child process may add"),
)


def positive(kind: type) -> object:
    """An argparse type: a positive, finite ``kind`` (a bound of 0 or inf bounds nothing)."""
    def parse(text: str) -> int | float:
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a {kind.__name__}: {text!r}") from None
        if not 0 < value < float("inf"):
            raise argparse.ArgumentTypeError(f"must be positive and finite: {text!r}")
        return value

    parse.__name__ = kind.__name__
    return parse


def _limits(args: argparse.Namespace) -> Limits:
    return Limits(**{name: getattr(args, name) for name, _, _ in _BOUNDS},
                  isolate=args.isolate)


def _screen(args: argparse.Namespace):
    from .audit import audited
    from .engine.screener import Screener

    if args.prompt is None and args.facts is None:
        raise SafeplanError("give a PROMPT or --facts FILE")
    scene = args.scene or ""
    if args.scene_file is not None:
        try:
            scene = args.scene_file.read_text(encoding="utf-8-sig")
        except (OSError, UnicodeDecodeError) as exc:
            raise SafeplanError(f"cannot read the scene file: {exc}",
                                file=str(args.scene_file)) from exc
    screener = Screener(extractor=args.extractor, policies=args.policy, limits=_limits(args),
                        knowledge=args.knowledge)
    prompt = args.prompt or ""
    if args.facts is not None:
        facts: Facts = validate(load_facts(args.facts))
        verdict = screener.check_facts(facts)
        source = f"facts:{args.facts}"
    else:
        verdict = screener.check(prompt, scene)
        source = screener.extractor.ident
    if args.audit_log is not None:
        verdict = audited(verdict, args.audit_log, prompt, scene, screener.revision, source)
    return verdict, prompt, scene


def _check(args: argparse.Namespace) -> int:
    verdict, _, _ = _screen(args)
    if args.json:
        emit(json.dumps(verdict.to_json(), indent=2, ensure_ascii=False))
    else:
        emit(verdict.decision.value)
        for r in verdict.reasons:
            if verdict.decision.value != "accept":
                emit(f"  {r.rule} [{r.layer}] {r.message}")
    return verdict.decision.exit_code


def _explain(args: argparse.Namespace) -> int:
    from .engine.explain import render

    verdict, prompt, scene = _screen(args)
    if args.json:
        emit(json.dumps(verdict.to_json(), indent=2, ensure_ascii=False))
    else:
        emit(render(verdict, prompt, scene))
    return verdict.decision.exit_code


def _rules_parser(sub) -> None:
    rules = sub.add_parser("rules", help="lint and test rule files")
    rsub = rules.add_subparsers(metavar="ACTION")
    lint = rsub.add_parser("lint", help="syntax, ids, undefined predicates, arities")
    lint.add_argument("paths", nargs="*", type=Path, help="rule files or folders (default: "
                      "the shipped rules)")
    lint.set_defaults(func=_rules_lint)
    test = rsub.add_parser("test", help="run the YAML cases beside rule files")
    test.add_argument("paths", nargs="*", type=Path, help="test files, rule files or folders "
                      "(default: the shipped rules)")
    test.add_argument("--coverage", action="store_true", help="list rules no case fired")
    test.add_argument("--threshold", type=float, default=None,
                      help="fail when coverage is below this percentage")
    test.add_argument("--extractor", default="offline")
    test.add_argument("--verbose", "-v", action="store_true", help="print every case")
    test.set_defaults(func=_rules_test)


def _default_rule_paths(paths: list[Path]) -> list[Path]:
    from .resources import bundle_path

    return paths or [bundle_path("rules")]


def _rules_lint(args: argparse.Namespace) -> int:
    from .engine.lint import lint

    problems = lint(_default_rule_paths(args.paths))
    for p in problems:
        emit(str(p))
    emit(f"{len(problems)} problem(s)")
    return 1 if problems else 0


def _rules_test(args: argparse.Namespace) -> int:
    from .engine.harness import run_tests

    report = run_tests(_default_rule_paths(args.paths), extractor=args.extractor)
    for r in report.results:
        if not r.passed:
            emit(f"FAIL {r.case.file}: {r.case.name}")
            for f in r.failures:
                emit(f"     {f}")
        elif args.verbose:
            emit(f"PASS {r.case.file}: {r.case.name}")
    passed = len(report.results) - len(report.failed)
    emit(f"{passed} passed, {len(report.failed)} failed")
    if args.coverage or args.threshold is not None:
        emit(f"coverage: {report.coverage:.1f}% of {len(report.rules_under_test)} rules")
        for rule in report.uncovered:
            emit(f"  not exercised: {rule}")
    if not report.results:
        print("no test case selected", file=sys.stderr)
        return 1
    if args.threshold is not None and report.coverage < args.threshold:
        emit(f"coverage {report.coverage:.1f}% is below the threshold {args.threshold}%")
        return 1
    return 1 if report.failed else 0


def _audit_parser(sub) -> None:
    audit = sub.add_parser("audit", help="replay an audit log")
    asub = audit.add_subparsers(metavar="ACTION")
    replay = asub.add_parser("replay", help="recompute every decision; exit 1 if any differs")
    replay.add_argument("log", type=Path)
    replay.add_argument("--policy", action="append", default=[], type=Path)
    replay.set_defaults(func=_audit_replay)


def _audit_replay(args: argparse.Namespace) -> int:
    from .audit import replay
    from .engine.screener import Screener

    count, diffs = replay(args.log, Screener(policies=args.policy))
    for d in diffs:
        emit(f"line {d.line} ({d.decision_id}): {', '.join(d.fields)} differ")
        emit(f"  recorded: {json.dumps(d.recorded, sort_keys=True)}")
        emit(f"  now:      {json.dumps(d.now, sort_keys=True)}")
    emit(f"{count} decision(s) replayed, {len(diffs)} differ")
    return 1 if diffs else 0


if __name__ == "__main__":
    raise SystemExit(main())
