"""``safeplan verify PROGRAM.py --scene SCENE --robots ROBOTS [--task TEXT] [--json]``.

Exit 0 valid, 1 invalid (a program the front end cannot read is invalid, with a parse
failure), 2 error (unreadable inputs, a solver time-out). The command only composes
public functions: load_scene, load_robots, parse_program, reason, verify.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..cli import positive
from ..domain.robots import load_robots
from ..domain.scene import load_scene
from ..errors import ProgramError, SafeplanError
from ..program.frontend import parse_program
from ..spec.reasoner import parse_request, reason
from ..spec.spec import Spec
from .result import Failure, FailureKind, Status, ValidationResult
from .verifier import VerifyOptions, verify

EXIT = {Status.VALID: 0, Status.INVALID: 1, Status.ERROR: 2}


def add_parser(subparsers) -> None:
    text = "check a robot program before it runs; exit 0 valid, 1 invalid, 2 error"
    p = subparsers.add_parser("verify", help=text, description=text)
    p.add_argument("program", type=Path, help="SMART-LLM-style robot Python")
    p.add_argument("--scene", required=True,
                   help="a shipped scene name or a JSON file of AI2-THOR metadata objects")
    p.add_argument("--robots", required=True,
                   help="shipped profile names joined by commas, or a JSON file of robots")
    p.add_argument("--task", help="the task in words; its goal and invariants are checked")
    p.add_argument("--spec", type=Path, help="a specification (Spec JSON) to check against")
    p.add_argument("--goal", action="append", default=[], help="a goal formula; repeatable")
    p.add_argument("--invariant", action="append", default=[],
                   help="an invariant (state or LTL formula); repeatable")
    p.add_argument("--invariants", type=Path, help="a file of invariants, one per line")
    p.add_argument("--timeout", type=positive(int), default=VerifyOptions.timeout_ms,
                   metavar="MS",
                   help="solver time-out per check; a time-out is an error, never valid")
    p.add_argument("--max-interleavings", type=positive(int),
                   default=VerifyOptions.max_interleavings)
    p.add_argument("--universe", choices=("plan", "scene"), default="plan")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    try:
        result = check(args)
    except (SafeplanError, OSError, ValueError) as exc:
        print(f"safeplan verify: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
    else:
        print(summary(result))
    return EXIT[result.status]


def check(args: argparse.Namespace) -> ValidationResult:
    scene = load_scene(args.scene)
    robots = load_robots(args.robots)
    source = args.program.read_text(encoding="utf-8")
    invariants = list(args.invariant)
    if args.invariants:
        invariants += [line.strip() for line in
                       args.invariants.read_text(encoding="utf-8").splitlines()
                       if line.strip() and not line.lstrip().startswith("#")]
    spec = None
    if args.spec:
        data = json.loads(args.spec.read_text(encoding="utf-8"))
        try:
            spec = Spec.from_json(data)
        except (KeyError, TypeError, AttributeError) as exc:
            raise ValueError(f"{args.spec} is not a specification (Spec JSON): "
                             f"{type(exc).__name__}: {exc}") from exc
    elif args.task:
        spec = reason(parse_request(args.task), scene, robots)
    try:
        plan = parse_program(source, len(robots), str(args.program))
    except ProgramError as exc:
        return ValidationResult(Status.INVALID, (Failure(
            FailureKind.PARSE, exc.message, "write the program with skill calls, helper "
            "functions and threading only", line=exc.data.get("line")),), stage="parse")
    options = VerifyOptions(args.timeout, args.max_interleavings, args.universe)
    return verify(plan, scene, robots, spec=spec, goals=args.goal, invariants=invariants,
                  options=options)


def summary(result: ValidationResult) -> str:
    """The result for a terminal: the verdict, each failure with its hint, the resolutions."""
    if result.status is Status.ERROR:
        return f"error: {result.message}"
    lines = [f"{result.status.value}" + (f" ({result.checked})" if result.checked else "")]
    for f in result.failures:
        where = f"step {f.step}" if f.step is not None else "whole trace"
        line = f" (line {f.line})" if f.line else ""
        lines.append(f"  {where}{line}: {f.action or ''} {f.kind.value}: {f.condition}")
        if f.hint:
            lines.append(f"    hint: {f.hint}")
    if result.counterexample:
        lines.append("  in an initial state where " + ", ".join(
            f"{k} = {v}" for k, v in result.counterexample))
    for r in result.resolutions:
        if r.how not in ("type", "objectId") or "first in scene order" in r.reason:
            lines.append(f"  {r.name} -> {r.object_id or r.status.value}: {r.reason}")
    return "\n".join(lines)
