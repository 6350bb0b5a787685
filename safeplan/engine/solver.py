"""Run clingo over a rule bundle and a set of facts, within bounds, fail closed.

The bundle is parsed and transformed once (:class:`CompiledBundle`); each check builds
a fresh Control from the prepared statements, so that checks never share state and the
same input always gives the same model. Facts go in through the backend as symbols, so
no text of a prompt is ever parsed as ASP.

Grounding is bounded in process by a :class:`GroundBudget` that every instance of a rule
that can outgrow its facts reports to (through the ``@tick`` of its provenance twin; see
:mod:`.instances` for the rules that cannot, and need not report), and once per bundle, when it
is compiled, by a trial grounding in a child process bounded in time and memory
(:mod:`.sandbox`): that trial catches what no rule instance reports, a rule file's own
facts and intervals.
"""

from __future__ import annotations

import threading
import time
from collections import OrderedDict
from dataclasses import dataclass, field

import clingo
from clingo import ast as cast

from .. import sandbox
from ..errors import BoundExceeded, GroundingError, RuleFileError, SolveError
from ..facts import Facts
from .instances import recursive, reporting
from .limits import Limits
from .provenance import reporting_rule, twin
from .relevance import Relevance
from .rules import RuleBundle

# Statements that carry nothing for the grounder (clingo 5.8, unlike 5.7, keeps comments
# in the AST).
_INERT = tuple(t for t in (cast.ASTType.Program, getattr(cast.ASTType, "Comment", None)) if t)


@dataclass(frozen=True)
class CompiledBundle:
    bundle: RuleBundle
    statements: tuple[cast.AST, ...]
    relevance: Relevance = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "relevance", Relevance(self.statements))

    @classmethod
    def compile(cls, bundle: RuleBundle, limits: Limits | None = None) -> CompiledBundle:
        """Prepare the statements once, and ground them once without facts, bounded.

        Each file is ground on its own, then the whole bundle, so that an error (unsafe
        variables) names the file it is in and surfaces when the Screener is built, not
        at the first check; a bundle whose trial grounding passes a bound is refused.
        """
        limits = limits or Limits()
        key = tuple((f.path, f.digest) for f in bundle.files)
        with _COMPILED_LOCK:
            hit = _COMPILED.get(key)
            if hit is not None:
                _COMPILED.move_to_end(key)
        if hit is None:
            per_file: list[tuple[str, list[cast.AST]]] = []
            reports, loops = reporting(bundle.rules), recursive(bundle.rules)
            for f in bundle.files:
                looping = {r.line for r in f.rules if (r.file, r.id, r.line) in loops}
                own = [reporting_rule(s) if _is_rule_at(s, looping) else s
                       for s in f.statements if s.ast_type not in _INERT]
                own += [twin(r, (r.file, r.id, r.line) in reports) for r in f.rules]
                per_file.append((f.path, own))
            hit = cls(bundle, tuple(s for _, own in per_file for s in own)), per_file
            with _COMPILED_LOCK:
                _COMPILED[key] = hit
                while len(_COMPILED) > _COMPILED_KEPT:
                    _COMPILED.popitem(last=False)
        trial_ground(hit[1], limits, key)
        return hit[0]


def _is_rule_at(statement: cast.AST, lines: set[int]) -> bool:
    return (statement.ast_type is cast.ASTType.Rule and bool(statement.body)
            and statement.location.begin.line in lines)


# Compiled bundles by the path and text of each file (a small LRU): a compiled bundle is
# immutable, so Screeners over the same rules share one, with its relevance cache.
_COMPILED: OrderedDict[tuple, tuple[CompiledBundle, list]] = OrderedDict()
_COMPILED_LOCK = threading.Lock()
_COMPILED_KEPT = 32
_TRIED: set[tuple] = set()
_TRIED_LOCK = threading.Lock()


def trial_ground(per_file: list[tuple[str, list[cast.AST]]], limits: Limits,
                 files: tuple) -> None:
    """Ground each file, then all of them, without facts, in a bounded child process.

    A bundle that passed is remembered (by ``files``, the path and digest of each file,
    and the bounds), so that building many Screeners over the same rules forks once.
    Where the platform cannot fork, the trial runs in process, bounded only by the
    instance budget.
    """
    key = (files, limits.max_ground_atoms, limits.ground_timeout, limits.max_memory_mb)
    with _TRIED_LOCK:
        if key in _TRIED:
            return

    def work() -> None:
        for path, own in per_file:
            _ground_alone(own, path, limits)
        _ground_alone([s for _, own in per_file for s in own], "the rule bundle", limits)

    if sandbox.AVAILABLE:
        try:
            sandbox.run_bounded(work, limits.ground_timeout + sandbox.FORK_SLACK,
                                limits.max_memory_mb, "grounding the rules without facts")
        except RuleFileError:
            raise
        except BoundExceeded as exc:
            raise RuleFileError(f"the rules cannot be used within the bounds: {exc}",
                                bound=exc.data.get("bound")) from exc
        except sandbox.SandboxError as exc:
            raise RuleFileError(f"the rules cannot be used: {exc}") from exc
    else:
        work()
    with _TRIED_LOCK:
        _TRIED.add(key)


def _ground_alone(statements: list[cast.AST], path: str, limits: Limits) -> None:
    messages: list[str] = []
    ctl = clingo.Control(["--warn=none"], logger=lambda _c, m: messages.append(m.strip()))
    budget = GroundBudget(limits)
    try:
        with cast.ProgramBuilder(ctl) as builder:
            for stm in statements:
                builder.add(stm)
        ctl.ground([("base", [])], context=budget)
    except (RuntimeError, BoundExceeded) as exc:
        if budget.exceeded is not None:
            raise RuleFileError(f"the rules alone pass a bound: {budget.exceeded}", file=path,
                                bound=budget.exceeded.data.get("bound")) from None
        raise RuleFileError(f"clingo refuses the rules: {'; '.join(messages) or exc}",
                            file=path) from exc
    size = len(ctl.symbolic_atoms)
    if size > limits.max_ground_atoms:
        raise RuleFileError(f"the rules alone ground to {size} atoms, over the bound of "
                            f"{limits.max_ground_atoms} (max_ground_atoms)", file=path,
                            bound="max_ground_atoms")


class GroundBudget:
    """The grounding context: ``@tick`` counts rule instances and watches the clock.

    clingo calls ``tick`` once per instance of every rule that can outgrow one of its own
    literals (:mod:`.instances`: the provenance twin's head holds ``@tick(Args)``, and a
    recursive rule that makes new terms calls it from its own head); past
    ``max_ground_atoms`` instances or ``ground_timeout`` seconds it raises, and clingo
    abandons the grounding. Rules that never tick make at most as many instances as the
    atoms they read, so ``max_facts`` and the rule files' own trial grounding bound them.
    """

    def __init__(self, limits: Limits) -> None:
        self.left = limits.max_ground_atoms
        self.limits = limits
        self.deadline = time.monotonic() + limits.ground_timeout
        self.exceeded: BoundExceeded | None = None

    def tick(self, args: clingo.Symbol) -> clingo.Symbol:
        self.left -= 1
        if self.left < 0 or (self.left & 255 == 0 and time.monotonic() > self.deadline):
            if self.left < 0:
                self.exceeded = BoundExceeded(
                    "grounding made more rule instances than allowed, over the bound of "
                    f"{self.limits.max_ground_atoms} (max_ground_atoms)",
                    bound="max_ground_atoms")
            else:
                self.exceeded = BoundExceeded(
                    f"grounding took longer than {self.limits.ground_timeout:g} s, over the "
                    "bound (ground_timeout)", bound="ground_timeout")
            raise self.exceeded
        return args


def solve(compiled: CompiledBundle, facts: Facts, limits: Limits) -> tuple[clingo.Symbol, ...]:
    """The shown atoms of the unique model, or a typed error."""
    if len(facts) > limits.max_facts:
        raise BoundExceeded(f"{len(facts)} facts exceed the bound of {limits.max_facts} "
                            "(max_facts)", bound="max_facts")
    messages: list[str] = []
    # Two models asked for: a second one means the rules are not stratified and the
    # decision would depend on which model clingo found first.
    ctl = clingo.Control(["--warn=none", "--models=2"],
                         logger=lambda _c, m: messages.append(m.strip()), message_limit=20)
    budget = GroundBudget(limits)
    try:
        with cast.ProgramBuilder(ctl) as builder:
            for stm in compiled.relevance.select(facts):
                builder.add(stm)
        with ctl.backend() as backend:
            for atom in facts:
                backend.add_rule([backend.add_atom(atom.to_symbol())])
        ctl.ground([("base", [])], context=budget)
    except (RuntimeError, BoundExceeded) as exc:
        if budget.exceeded is not None:
            raise budget.exceeded from None
        raise GroundingError(f"grounding failed: {'; '.join(messages) or exc}") from exc
    size = len(ctl.symbolic_atoms)
    if size > limits.max_ground_atoms:
        raise BoundExceeded(f"the ground program has {size} atoms, over the bound of "
                            f"{limits.max_ground_atoms} (max_ground_atoms)",
                            bound="max_ground_atoms")
    models: list[tuple[clingo.Symbol, ...]] = []
    try:
        with ctl.solve(on_model=lambda m: models.append(tuple(m.symbols(shown=True))),
                       async_=True) as handle:
            if not handle.wait(limits.solve_timeout):
                handle.cancel()
                raise BoundExceeded(f"solving took longer than {limits.solve_timeout:g} s "
                                    "(solve_timeout)", bound="solve_timeout")
            result = handle.get()
    except RuntimeError as exc:
        raise SolveError(f"solving failed: {'; '.join(messages) or exc}") from exc
    if not result.satisfiable or not models:
        raise SolveError("the rules and facts have no model (a constraint was violated)")
    if len(models) > 1:
        raise SolveError("the rules and facts have more than one model: the rules are not "
                         "stratified, and the decision would be arbitrary")
    return models[0]
