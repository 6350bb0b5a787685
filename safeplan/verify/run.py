"""One checked run: a linear sequence of ground steps executed over symbolic states.

State s_i maps each ground fluent to a folded symbolic value: a Python constant when
the initial facts determine it, a Z3 term over the initially unknown facts otherwise.
A step's effects are evaluated in s_i and give s_{i+1}; a fluent no effect writes
keeps its term, so the frame axioms cost nothing. This is the state-per-step encoding
with every s_{i+1} variable substituted by its definition.

A condition holds when it is valid under the background: Z3 finds no initial state,
consistent with the known facts and the domain's invariants, where it is false. A
model of the negation is a counterexample initial state. Invariant instances are
re-checked only when a fluent they read changes.
"""

from __future__ import annotations

import string
from bisect import bisect_right
from collections.abc import Mapping
from itertools import product

import z3
from z3 import z3util

from ..domain.formulas import Count, Defined, Junction, Quant, Temporal, render, walk
from ..domain.grounding import Goal, GroundStep
from ..domain.schema import Condition, Invariant
from ..domain.world import Key, World
from ..errors import VerificationError
from . import ltl
from .compiler import Compiler
from .result import Failure, FailureKind, TraceState
from .symbolic import Sym, fresh, known, s_and, s_ite, s_not, s_or, same

_MISSING = object()


class Run:
    """Execute and check one sequence; the Context of the compiled closures."""

    def __init__(self, world: World, compiler: Compiler, constants: Mapping[str, str],
                 timeout_ms: int, track: bool = False) -> None:
        self.world = world
        self.compiler = compiler
        self.constants = constants
        self.timeout_ms = timeout_ms
        self.track = track
        self.state: dict[Key, Sym] = {}
        self.initial: dict[Key, Sym] = {}
        self.timeline: dict[Key, list[tuple[int, Sym]]] = {}
        self.positions: dict[Key, list[int]] = {}
        self.statics: dict[Key, Sym] = {}
        self.unknowns: list[tuple[Key, z3.ExprRef]] = []
        self.position = 0
        self.changes: list[TraceState] = []
        self.model: z3.ModelRef | None = None
        self.failed: Sym = True
        self.step_rw: list[tuple[GroundStep, set, set, set]] = []
        self.ltl_reads: list[tuple[bool, set]] = []
        self._reads: set | None = None
        self._background: list = []
        self._solver: z3.Solver | None = None
        self._watch: dict[Key, set[int]] = {}
        self._instances: list[tuple[Invariant, dict, object, set]] = []

    # ------------------------------------------------------------ Context
    def fluent(self, key: Key) -> Sym:
        if self._reads is not None:
            self._reads.add(key)
        v = self.state.get(key, _MISSING)
        return self._first(key) if v is _MISSING else v

    def _first(self, key: Key) -> Sym:
        v = self.world.initial(key)
        if v is None:
            v = self._unknown(key, "@0")
        self.initial[key] = v
        self.state[key] = v
        return v

    def static(self, key: Key) -> Sym:
        v = self.statics.get(key, _MISSING)
        if v is _MISSING:
            v = self.world.static(key)
            if v is None:
                v = self._unknown(key, "")
            self.statics[key] = v
        return v

    def _unknown(self, key: Key, suffix: str) -> z3.ExprRef:
        sort = self.world.decl(key[0]).value
        size = len(self.world.domain.enums.get(sort, ()))
        var, constraints = fresh(self.world.key_text(key) + suffix, sort, size)
        self.unknowns.append((key, var))
        self._assume(*constraints)
        return var

    def universe(self, sort: str) -> tuple:
        return self.world.universe(sort)

    def obj(self, name: str) -> str:
        return self.constants[name]

    # ------------------------------------------------------------ solving
    def _assume(self, *facts) -> None:
        for f in facts:
            if f is True:
                continue
            self._background.append(f)
            if self._solver is not None:
                self._solver.add(f)

    def solver(self) -> z3.Solver:
        if self._solver is None:
            self._solver = z3.Solver()
            self._solver.set("timeout", self.timeout_ms)
            self._solver.add(*[z3.BoolVal(f) if isinstance(f, bool) else f
                               for f in self._background])
        return self._solver

    def holds(self, value: Sym) -> bool:
        """Valid in every consistent initial state; otherwise keeps a counterexample."""
        if value is True:
            return True
        s = self.solver()
        s.push()
        try:
            if value is not False:
                s.add(z3.Not(value))
            result = s.check()
            if result == z3.unknown:
                raise VerificationError(f"the solver could not decide ({s.reason_unknown()})")
            if result == z3.sat:
                self.model = s.model()
                self.failed = value
                return False
            if value is False:
                raise VerificationError("no initial state is consistent with the scene")
            return True
        finally:
            s.pop()

    def consistent(self) -> bool:
        """Whether some initial state agrees with the known facts and the assumptions."""
        if not self._background:
            return True
        result = self.solver().check()
        if result == z3.unknown:
            raise VerificationError(f"the solver could not decide "
                                    f"({self.solver().reason_unknown()})")
        return result == z3.sat

    def _eval(self, fn, env) -> tuple[Sym, set]:
        outer, self._reads = self._reads, set()
        try:
            value = fn(env, self)
        finally:
            reads, self._reads = self._reads, outer
        if outer is not None:
            outer |= reads
        return value, reads

    # ------------------------------------------------------------ the initial state
    def assume(self, assumed: tuple[Invariant, ...]) -> list[Failure]:
        """s0: only initial states that satisfy the domain's invariants are considered."""
        for inv in assumed:
            for env, body in self._ground(inv.formula):
                value, reads = self._eval(self.compiler.formula(body), env)
                if value is False:
                    return [self._inv_failure(inv, body, env, 0,
                                              "the scene's initial state breaks it")]
                self._assume(value)
                self._register(inv, env, body, reads)
        if not self.consistent():
            return [Failure(FailureKind.INVARIANT, "the domain invariants in the initial state",
                            "the scene's facts contradict each other", 0)]
        return []

    def check_initial(self, checked: tuple[Invariant, ...],
                      init: tuple[Goal, ...]) -> list[Failure]:
        """s0 |= I, and s0 satisfies the task's own invariants."""
        failures: list[Failure] = []
        for inv in checked:
            for env, body in self._ground(inv.formula):
                value, reads = self._eval(self.compiler.formula(body), env)
                self._register(inv, env, body, reads)
                if not self.holds(value):
                    failures.append(self._inv_failure(inv, body, env, 0))
        for goal in init:
            if not self.holds(self.compiler.formula(goal.formula)({}, self)):
                failures.append(Failure(FailureKind.PRECONDITION, f"Init: {goal.text}",
                                        "the initial state differs from the specification",
                                        0))
        return failures

    def _ground(self, f):
        names, sorts = [], []
        while isinstance(f, Quant) and f.kind == "forall":
            names += [v.name for v in f.vars]
            sorts += [v.sort for v in f.vars]
            f = f.body
        for combo in product(*(self.world.universe(s) for s in sorts)):
            yield dict(zip(names, combo, strict=True)), f

    def _register(self, inv: Invariant, env: dict, body, reads: set) -> int:
        iid = len(self._instances)
        self._instances.append((inv, env, body, reads))
        for k in reads:
            self._watch.setdefault(k, set()).add(iid)
        return iid

    # ------------------------------------------------------------ steps
    def static_failures(self, g: GroundStep) -> list[Failure]:
        """Preconditions that read no fluent (skills, affordances): state-independent."""
        return [self._pre_failure(g, c) for c in g.action.pre
                if self.compiler.static(c.formula)
                and not self.holds(self.compiler.formula(c.formula)(dict(g.env), self))]

    def step(self, g: GroundStep) -> list[Failure]:
        step_reads: set = set()
        outer, self._reads = self._reads, step_reads if self.track else None
        try:
            failures = [self._pre_failure(g, c) for c in g.action.pre
                        if not self.holds(self.compiler.formula(c.formula)(dict(g.env), self))]
            failures += self._spec(g, g.spec_pre, FailureKind.PRECONDITION)
            if failures:
                return failures
            out: list = []
            self.compiler.effects(g.action.effects)(dict(g.env), self, True, out)
        finally:
            self._reads = outer
        writes, changed = self._apply(out)
        if self.track:
            self.step_rw.append((g, step_reads, writes, set(changed)))
        self.changes.append(TraceState(g.index, g.text, tuple(
            (self.world.key_text(k), self._text(k[0], self.state[k])) for k in changed)))
        for c in g.action.post:
            if not self.holds(self.compiler.formula(c.formula)(dict(g.env), self)):
                failures.append(self._condition_failure(g, c, FailureKind.POSTCONDITION))
        failures += self._spec(g, g.spec_post, FailureKind.POSTCONDITION)
        if failures:
            return failures
        ids = sorted({i for k in changed for i in self._watch.get(k, ())})
        return self._check_invariants(ids, g)

    def _spec(self, g: GroundStep, conditions: tuple[Goal, ...],
              kind: FailureKind) -> list[Failure]:
        when = "before" if kind is FailureKind.PRECONDITION else "after"
        return [Failure(kind, f"Spec: {c.text}", f"the specification expects this {when} "
                        f"step {g.index}", g.index, g.robot, g.text, g.step.line)
                for c in conditions if not self.holds(self.compiler.formula(c.formula)({}, self))]

    def _apply(self, out: list) -> tuple[set, list]:
        grouped: dict[Key, list] = {}
        for key, op, cond, value in out:
            if cond is not False:
                grouped.setdefault(key, []).append((op, cond, value))
        self.position += 1
        changed = []
        for key, items in grouped.items():
            old = self.state[key] if key in self.state else self._first(key)
            if len(items) == 1 and items[0][1] is True and items[0][0] != "set":
                new = items[0][0] == "add"  # the common case: an unconditional add or del
            elif items[0][0] == "set":
                new = old
                for _, cond, value in items:
                    new = s_ite(cond, value, new)
            else:
                adds = [c for op, c, _ in items if op == "add"]
                dels = [c for op, c, _ in items if op == "del"]
                new = s_or([*adds, s_and((s_not(s_or(dels)), old))])
            if not same(new, old):
                self.state[key] = new
                self.timeline.setdefault(key, []).append((self.position, new))
                self.positions.setdefault(key, []).append(self.position)
                changed.append(key)
        return set(grouped), changed

    def _check_invariants(self, ids: list[int], g: GroundStep) -> list[Failure]:
        for iid in ids:
            inv, env, body, reads = self._instances[iid]
            value, now = self._eval(self.compiler.formula(body), env)
            for k in now - reads:
                self._watch.setdefault(k, set()).add(iid)
            reads |= now
            if not self.holds(value):
                return [self._inv_failure(inv, body, env, g)]
        return []

    def instance_reads(self) -> list[tuple[Invariant, set]]:
        """What each invariant instance has read so far (for the parallel analysis)."""
        return [(inv, reads) for inv, _, _, reads in self._instances]

    # ------------------------------------------------------------ the whole trace
    def finish(self, temporal: tuple[Invariant, ...], goals: tuple[Goal, ...]) -> list[Failure]:
        failures = []
        trace = _Trace(self)
        for inv in temporal:
            reads: set = set()
            self.ltl_reads.append((any(isinstance(n, Temporal) and n.op == "X"
                                       for n in walk(inv.formula)), reads))
            for env, body in self._ground(inv.formula):
                vec = ltl.evaluate(body, env, trace, self.compiler, self.world.universe, reads)
                if not self.holds(ltl.at_start(vec)):
                    failures.append(self._inv_failure(inv, body, env, None))
                    break
        for goal in goals:
            if not self.holds(self.compiler.formula(goal.formula)({}, self)):
                failures.append(Failure(FailureKind.GOAL, goal.text,
                                        f"the plan ends before {goal.text} holds",
                                        self.position))
        return failures

    # ------------------------------------------------------------ reporting
    def _names(self, g: GroundStep, c: Condition, extra: Mapping[str, object]) -> dict:
        sorts = {p.name: p.sort for p in g.action.params}
        sorts.update({v.name: v.sort for n in walk(c.formula) if isinstance(n, Quant | Count)
                      for v in n.vars})
        return {k: self.world.arg_text(v, sorts[k]) for k, v in {**g.env, **extra}.items()}

    def _pre_failure(self, g: GroundStep, c: Condition) -> Failure:
        kind = {"missing_skill": FailureKind.MISSING_SKILL,
                "unknown_object": FailureKind.UNKNOWN_OBJECT}.get(c.kind,
                                                                  FailureKind.PRECONDITION)
        failure = self._condition_failure(g, c, kind)
        if kind is FailureKind.MISSING_SKILL:
            skill = g.action.skill
            able = [r.name for r in self.world.robots if skill in r.skills]
            verb = "has" if len(able) == 1 else "have"
            hint = f"{g.robot} lacks {skill}; " + (f"{', '.join(able)} {verb} it" if able
                                                   else "no robot has it")
            return Failure(kind, failure.condition, hint, g.index, g.robot, g.text, g.step.line)
        return failure

    def _condition_failure(self, g: GroundStep, c: Condition, kind: FailureKind) -> Failure:
        binding, instance = self._witness(c.formula, dict(g.env))
        names = self._names(g, c, binding)
        return Failure(kind, render(instance, names),
                       _fill(c.hint, {**names, "skill": g.action.name}), g.index, g.robot,
                       g.text, g.step.line)

    def _fails(self, f, env: Mapping[str, object]) -> bool:
        value = self.compiler.formula(f)(dict(env), self)
        return value is False or (not known(value) and self.model is not None
                                  and z3.is_false(self.model.eval(value, True)))

    def _witness(self, f, env: dict) -> tuple[dict, object]:
        """The quantifier bindings under which ``f`` fails, and the failing instance.

        Follows failing instances of ``forall``, the consequent of a failing ``->`` and
        the failing part of an ``and``, so a hint can name the closed fridge itself.
        """
        if isinstance(f, Defined):
            return self._witness(f.body, env)
        if isinstance(f, Quant) and f.kind == "forall":
            for binding, body in self._ground(f):
                if self._fails(body, {**env, **binding}):
                    deeper, instance = self._witness(body, {**env, **binding})
                    return {**binding, **deeper}, instance
        elif isinstance(f, Junction) and f.op == "->" and self._fails(f.parts[1], env):
            deeper, instance = self._witness(f.parts[1], env)
            if deeper:
                return deeper, instance
        elif isinstance(f, Junction) and f.op == "and":
            part = next((p for p in f.parts if self._fails(p, env)), None)
            if part is not None:
                deeper, instance = self._witness(part, env)
                if deeper:
                    return deeper, instance
        return {}, f

    def _inv_failure(self, inv: Invariant, body, env: dict, at: GroundStep | int | None,
                     hint: str | None = None) -> Failure:
        names = {k: self.world.arg_text(v, _sort_of(inv.formula, k)) for k, v in env.items()}
        label = f"{inv.name}: {render(body, names)}"
        hint = hint or (f"the plan must keep: {inv.doc}" if inv.doc else
                        "the plan must keep this invariant")
        if isinstance(at, GroundStep):
            return Failure(FailureKind.INVARIANT, label, hint, at.index, at.robot, at.text,
                           at.step.line)
        return Failure(FailureKind.INVARIANT, label, hint, at)

    def _text(self, pred: str, value: Sym) -> str:
        if not known(value):
            if self.model is None:
                return "unknown"
            value = _python(self.model.eval(value, True))
        return self.world.value_text(pred, value)

    def counterexample(self) -> tuple[tuple[str, str], ...]:
        """The unknown initial facts the failing condition depends on, as the model has them."""
        if self.model is None or known(self.failed):
            return ()
        used = {str(v) for v in z3util.get_vars(self.failed)}
        return tuple((str(var), self.world.value_text(key[0],
                                                      _python(self.model.eval(var, True))))
                     for key, var in self.unknowns if str(var) in used)


class _Trace:
    """Positions 0..n of a run for the LTL evaluator."""

    def __init__(self, run: Run) -> None:
        self.run = run
        self.length = run.position + 1

    def changed(self, key: Key) -> bool:
        return key in self.run.timeline

    def at(self, position: int, reads: set) -> _At:
        return _At(self.run, position, reads)


class _At:
    def __init__(self, run: Run, position: int, reads: set) -> None:
        self.run, self.position, self.reads = run, position, reads

    def fluent(self, key: Key) -> Sym:
        self.reads.add(key)
        if key not in self.run.initial and key not in self.run.state:
            self.run._first(key)
        line = self.run.timeline.get(key)
        if line:
            i = bisect_right(self.run.positions[key], self.position)
            if i:
                return line[i - 1][1]
        return self.run.initial[key]

    def static(self, key: Key) -> Sym:
        return self.run.static(key)

    def universe(self, sort: str) -> tuple:
        return self.run.universe(sort)

    def obj(self, name: str) -> str:
        return self.run.obj(name)


def _sort_of(f, var: str) -> str:
    while isinstance(f, Quant):
        for v in f.vars:
            if v.name == var:
                return v.sort
        f = f.body
    return "object"


def _python(v) -> object:
    if z3.is_true(v):
        return True
    if z3.is_false(v):
        return False
    if z3.is_int_value(v):
        return v.as_long()
    if z3.is_rational_value(v):
        return float(v.as_fraction())
    return str(v)


def _fill(template: str | None, names: Mapping[str, str]) -> str | None:
    if template is None:
        return None
    fields = {f for _, f, _, _ in string.Formatter().parse(template) if f}
    return template.format(**{f: names.get(f, "?") for f in fields})
