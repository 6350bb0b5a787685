"""``safeplan run PROMPT --scene SCENE --robots ROBOTS [--json]``: the pipeline end to end.

Prints the step-by-step trace (or the RunReport as JSON). Exit 0 when every task's goal
is reached, 1 when a task is rejected, unallocated, blocked or fails, 2 on an error
(an unreadable scene, unknown robots).
"""

from __future__ import annotations

import argparse
import json

from ..cli import positive


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    text = ("run a prompt through the whole pipeline: sanity check, decomposition, "
            "allocation, specification, generation, verification, execution; exit 0 goal "
            "reached, 1 rejected or blocked, 2 error")
    p = subparsers.add_parser("run", help=text, description=text)
    p.add_argument("prompt", help="the task prompt")
    p.add_argument("--scene", required=True,
                   help="a shipped scene name or a JSON file of AI2-THOR metadata objects")
    p.add_argument("--robots", required=True,
                   help="shipped robot profiles joined by commas, or a JSON file of "
                        "{name, skills, mass}")
    p.add_argument("--context", default="",
                   help="the scene described in words, for the sanity check")
    p.add_argument("--generator", choices=("offline", "anthropic"), default="offline",
                   help="who writes the robot program (anthropic needs ANTHROPIC_API_KEY "
                        "or recorded answers)")
    p.add_argument("--executor", choices=("symbolic", "ai2thor"), default="symbolic",
                   help="where the verified program runs")
    p.add_argument("--max-attempts", type=positive(int), default=3,
                   help="candidate programs verified before blocking (default 3)")
    p.add_argument("--json", action="store_true", help="print the RunReport as JSON")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..domain.robots import load_robots
    from ..domain.scene import load_scene
    from ..thor.executor import executor
    from .generate import AnthropicGenerator, OfflineGenerator
    from .run import Pipeline

    scene = load_scene(args.scene)
    robots = load_robots(args.robots)
    generator = AnthropicGenerator() if args.generator == "anthropic" else OfflineGenerator()
    pipeline = Pipeline(generator=generator, executor=executor(args.executor),
                        max_attempts=args.max_attempts)
    report = pipeline.run(args.prompt, scene, robots, context=args.context)
    print(json.dumps(report.to_json(), indent=1) if args.json else report.trace())
    return report.exit_code
