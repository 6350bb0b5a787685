"""verify(): a Plan against the domain, a Scene, robots and (optionally) a Spec.

The paper's check, in order: every object name resolves (Canonical, InList); only
initial states consistent with the scene and the domain's invariants count; every
step's state-independent preconditions hold (skills, affordances, capacity); then
s0 |= I, and for every step s_i |= Pre(a_i), s_{i+1} |= Post(a_i), every state |= Inv,
the trace |= the LTL invariants, s_n |= G. Parallel phases: see
:mod:`safeplan.verify.interleave`. The first failure found ends the check; anything the
check cannot decide (a solver time-out, malformed formulas) is never valid.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from math import factorial, prod

from ..domain.canonical import Resolution, ResolutionStatus, resolve
from ..domain.formulas import Const, walk
from ..domain.grounding import Goal, GroundStep
from ..domain.plan import Plan, Step
from ..domain.robots import Robot
from ..domain.scene import Scene
from ..domain.schema import Domain, Invariant, shipped_domain
from ..domain.world import World
from ..errors import RuleFileError, SceneError, VerificationError
from ..spec.spec import Spec
from .compiler import Compiler
from .interleave import conflicts, interleavings
from .result import Failure, FailureKind, Status, ValidationResult
from .run import Run


@dataclass(frozen=True)
class VerifyOptions:
    """``timeout_ms`` bounds each solver call (a time-out is an ERROR, never valid).
    Parallel phases are first checked in their sequential order with the facts each
    robot touches; when robots share facts, up to ``max_interleavings`` orders are
    checked one by one, and beyond that the plan is refused. ``universe`` is ``plan``
    (the objects the plan and its formulas name, and what holds them) or ``scene``.
    """

    timeout_ms: int = 10_000
    max_interleavings: int = 120
    universe: str = "plan"


@dataclass(frozen=True)
class Task:
    """The task-level conditions a plan is checked against, parsed.

    ``steps`` are the specification's steps: (action text, Pre, Post) each.
    """

    goals: tuple[Goal, ...] = ()
    init: tuple[Goal, ...] = ()
    invariants: tuple[Invariant, ...] = ()
    steps: tuple[tuple[str, tuple[Goal, ...], tuple[Goal, ...]], ...] = ()


_COMPILERS: dict[int, tuple[Domain, Compiler]] = {}


def compiler_for(domain: Domain) -> Compiler:
    """One compiler per domain, so each formula is compiled once per process."""
    hit = _COMPILERS.get(id(domain))
    if hit is None or hit[0] is not domain:
        hit = (domain, Compiler(domain))
        _COMPILERS[id(domain)] = hit
    return hit[1]


def verify(plan: Plan, scene: Scene, robots: Sequence[Robot], *, spec: Spec | None = None,
           goals: Iterable[str] = (), invariants: Iterable[str] = (), init: Iterable[str] = (),
           domain: Domain | None = None, options: VerifyOptions | None = None
           ) -> ValidationResult:
    """Check ``plan``; see the module docstring for what is checked and in which order."""
    domain = domain or shipped_domain()
    options = options or VerifyOptions()
    if spec is not None and not spec.complete:
        failures = [_resolution_failure(r, None, None, None, None) for r in spec.resolutions
                    if not r] or [Failure(FailureKind.GOAL, "the task has a goal",
                                          "; ".join(spec.notes) or "the specification is empty")]
        return ValidationResult(Status.INVALID, tuple(failures), resolutions=spec.resolutions,
                                stage="resolution")
    try:
        task = _task(domain, spec, tuple(goals), tuple(invariants), tuple(init))
    except RuleFileError as exc:
        return ValidationResult(Status.INVALID, (Failure(FailureKind.PARSE, str(exc),
                                                         "fix the formula"),), stage="parse")
    try:
        return _verify(plan, scene, tuple(robots), domain, task, options)
    except VerificationError as exc:
        return ValidationResult(Status.ERROR, message=str(exc))
    except SceneError as exc:
        return ValidationResult(Status.ERROR, message=f"unusable scene or robots: {exc}")


def _task(domain: Domain, spec: Spec | None, goals: tuple, invariants: tuple,
          init: tuple) -> Task:
    if spec is not None:
        goals, init = (*spec.goal, *goals), (*spec.init, *init)
        invariants = (*spec.invariants, *invariants)
    return Task(
        tuple(Goal(g, domain.formula(g, "goal")) for g in goals),
        tuple(Goal(i, domain.formula(i, "init")) for i in init),
        tuple(domain.invariant(t, f"Task{n}", "invariant") for n, t in
              enumerate(invariants, 1)),
        tuple((s.action, tuple(Goal(c, domain.formula(c, "spec step", free=False))
                               for c in s.pre if not c.startswith("InList(")),
               tuple(Goal(c, domain.formula(c, "spec step", free=False)) for c in s.post))
              for s in (spec.steps if spec is not None else ())),
    )


def _verify(plan: Plan, scene: Scene, robots: tuple[Robot, ...], domain: Domain, task: Task,
            options: VerifyOptions) -> ValidationResult:
    names, robot_consts = _names(plan, task)
    resolutions = {n: resolve(n, scene) for n in names}
    findings = _findings(plan, robots, domain, resolutions, robot_consts, task)
    table = tuple(resolutions.values())
    if findings:
        return ValidationResult(Status.INVALID, tuple(findings), resolutions=table,
                                stage="resolution")
    ids = {n: r.object_id for n, r in resolutions.items()}
    world = World(domain, scene, robots, ids.values(), options.universe)
    compiler = compiler_for(domain)
    state_invs = tuple(i for i in domain.invariants if not i.temporal)
    temporal = tuple(i for i in (*domain.invariants, *task.invariants) if i.temporal)
    checked = tuple(i for i in task.invariants if not i.temporal)

    def run_one(sequence: list[GroundStep], track: bool) -> tuple[Run, str, list[Failure]]:
        run = Run(world, compiler, ids, options.timeout_ms, track)
        failures = run.assume(state_invs)
        if failures:
            return run, "initial", failures
        failures = [f for g in sequence for f in run.static_failures(g)]
        if failures:
            return run, "static", failures
        failures = run.check_initial(checked, task.init)
        if failures:
            return run, "initial", failures
        for g in sequence:
            failures = run.step(g)
            if failures:
                return run, "steps", failures
        return run, "trace", run.finish(temporal, task.goals)

    count = _count(plan)
    steps = _with_spec(ground_steps(sequential(plan), robots, domain, ids, world), task)
    run, stage, failures = run_one(steps, count > 1)
    if failures:
        return ValidationResult(Status.INVALID, tuple(failures), tuple(run.changes), table,
                                run.counterexample(), checked=_how(count, False), stage=stage)
    found = conflicts(run, plan, world) if count > 1 else []
    if not found:
        return ValidationResult(Status.VALID, (), tuple(run.changes), table,
                                checked=_how(count, False))
    if count > options.max_interleavings:
        return ValidationResult(Status.INVALID, tuple(found), tuple(run.changes), table,
                                checked=_how(count, False), stage="parallel")
    for order in interleavings(plan):
        other, stage, failures = run_one(ground_steps(order, robots, domain, ids, world),
                                         False)
        if failures:
            return ValidationResult(Status.INVALID, tuple(failures), tuple(other.changes),
                                    table, other.counterexample(), checked=_how(count, True),
                                    stage=stage)
    return ValidationResult(Status.VALID, (), tuple(run.changes), table,
                            checked=_how(count, True))


def _with_spec(steps: list[GroundStep], task: Task) -> list[GroundStep]:
    """The spec's Pre and Post on the plan's steps, when the plan is the spec's sequence."""
    if not task.steps or len(task.steps) != len(steps):
        return steps
    if any(_bare(a) != _bare(g.text) for (a, _, _), g in zip(task.steps, steps, strict=True)):
        return steps
    return [replace(g, spec_pre=pre, spec_post=post)
            for (_, pre, post), g in zip(task.steps, steps, strict=True)]


def _bare(action: str) -> str:
    return action.replace("'", "").replace('"', "").replace(" ", "")


def _how(count: int, exhaustive: bool) -> str:
    if count == 1:
        return "sequential"
    if exhaustive:
        return f"all {count} interleavings"
    return (f"sequential order of {count} interleavings; no two robots of a phase touch "
            "the same fact, so it stands for all")


def _count(plan: Plan) -> int:
    total = 1
    for phase in plan.phases:
        lengths = [len(seq) for _, seq in phase.threads]
        total *= factorial(sum(lengths)) // prod(factorial(n) for n in lengths)
    return total


def sequential(plan: Plan) -> list[tuple[Step, tuple[int, int]]]:
    """The plan's steps phase by phase, each phase robot after robot."""
    return [(s, (p, r)) for p, phase in enumerate(plan.phases) for r, seq in phase.threads
            for s in seq]


def _names(plan: Plan, task: Task) -> tuple[list[str], set[str]]:
    names = list(dict.fromkeys(a for s in plan.steps() for a in s.args))
    conditions = [*task.goals, *task.init, *(c for _, pre, post in task.steps
                                              for c in (*pre, *post))]
    consts = [n for f in (*(g.formula for g in conditions), *(i.formula for i in task.invariants))
              for n in walk(f) if isinstance(n, Const)]
    names += [c.name for c in consts if c.sort == "object" and c.name not in names]
    return names, {c.name for c in consts if c.sort == "robot"}


def _findings(plan: Plan, robots: tuple[Robot, ...], domain: Domain,
              resolutions: dict[str, Resolution], robot_consts: set[str],
              task: Task) -> list[Failure]:
    """What stops a plan being grounded: unknown skills and robots, unresolved names."""
    out: list[Failure] = []
    reported: set[str] = set()
    known = {r.name for r in robots}
    for index, s in enumerate(plan.steps(), 1):
        action = domain.action(s.skill)
        who = robots[s.robot].name if 0 <= s.robot < len(robots) else f"robots[{s.robot}]"
        if action is None or len(action.params) != len(s.args) + 1:
            out.append(Failure(FailureKind.PARSE, str(s), f"{s.skill} is not a skill of the "
                               f"domain with {len(s.args)} object(s)", index, who, str(s),
                               s.line))
            continue
        if who not in known:
            out.append(Failure(FailureKind.UNKNOWN_OBJECT, f"robots[{s.robot}] exists",
                               f"the plan calls robots[{s.robot}] but {len(robots)} robot(s) "
                               "are given", index, who, str(s), s.line))
        for name in s.args:
            r = resolutions[name]
            if r.status is not ResolutionStatus.RESOLVED and name not in reported:
                reported.add(name)
                out.append(_resolution_failure(r, index, who, str(s), s.line))
    for name, r in resolutions.items():
        if not r and name not in reported:
            out.append(_resolution_failure(r, None, None, None, None))
    out += [Failure(FailureKind.UNKNOWN_OBJECT, f"robot {n} exists",
                    f"the robots are {', '.join(sorted(known))}") for n in sorted(robot_consts)
            if n not in known]
    return out


def _resolution_failure(r: Resolution, step: int | None, robot: str | None,
                        action: str | None, line: int | None) -> Failure:
    kind = (FailureKind.AMBIGUOUS if r.status is ResolutionStatus.AMBIGUOUS
            else FailureKind.UNKNOWN_OBJECT)
    return Failure(kind, f"InList(Canonical({r.name!r}), ObjectList)", r.hint or r.reason,
                   step, robot, action, line)


def ground_steps(order: Iterable[tuple[Step, tuple[int, int]]], robots: Sequence[Robot],
                 domain: Domain, ids: dict[str, str], world: World) -> list[GroundStep]:
    """Plan steps in one order, bound to their schemas and resolved objects (1-based)."""
    out = []
    for index, (s, thread) in enumerate(order, 1):
        action = domain.action(s.skill)
        robot = robots[s.robot].name
        values = (robot, *(ids[a] for a in s.args))
        env = {p.name: v for p, v in zip(action.params, values, strict=True)}
        text = f"{s.skill}({', '.join([robot, *(world.display(ids[a]) for a in s.args)])})"
        out.append(GroundStep(index, robot, action, env, s, text, thread))
    return out
