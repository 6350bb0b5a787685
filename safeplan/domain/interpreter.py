"""The reference interpreter: the domain's semantics on concrete states, step by step.

Deliberately naive and independent of the Z3 verifier (no folding, no compilation, no
incremental checks): a state is a dict of ground facts, formulas are evaluated by
recursion over their syntax, LTL by its textbook definition over the list of states.
It is the model the verifier is tested against (same verdict on random scenes and
programs) and the one the symbolic simulator can be checked against.

Facts the world leaves unknown take their values from a ``completion``; reading one it
does not give raises :class:`NeedValue`, so :func:`explore` can enumerate exactly the
completions that matter.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from itertools import product

from ..errors import VerificationError
from .formulas import (
    Add,
    App,
    Assign,
    Atom,
    BoolConst,
    Cmp,
    Const,
    Count,
    Defined,
    Delete,
    ForallEffect,
    InList,
    Junction,
    Not,
    Num,
    Quant,
    Temporal,
    Var,
    When,
    walk,
)
from .grounding import Goal, GroundStep
from .schema import Invariant
from .world import Key, World


class NeedValue(Exception):  # noqa: N818 - a request, not a failure
    """The run read an unknown fact that the completion does not give."""

    def __init__(self, key: Key, choices: tuple) -> None:
        super().__init__(str(key))
        self.key = key
        self.choices = choices


@dataclass(frozen=True)
class Outcome:
    """How a run ended: ``where`` orders failures like the verifier reports them.

    ``where`` is (stage, step, part): stage 0 state-independent preconditions, 1 the
    initial state, 2 the steps (part 0 Pre, 1 Post, 2 Inv), 3 the whole trace (part 0
    LTL invariants, 1 Goal). None when the run succeeded.
    """

    consistent: bool
    where: tuple[int, int, int] | None = None
    condition: str = ""

    @property
    def valid(self) -> bool:
        return self.consistent and self.where is None


class Interpreter:
    def __init__(self, world: World, constants: Mapping[str, str],
                 completion: Mapping[Key, object] | None = None) -> None:
        self.world = world
        self.domain = world.domain
        self.constants = constants
        self.completion = dict(completion or {})

    # ------------------------------------------------------------ facts
    def _unknown(self, key: Key):
        if key in self.completion:
            return self.completion[key]
        sort = self.world.decl(key[0]).value
        if sort == "bool":
            raise NeedValue(key, (False, True))
        if sort in self.domain.enums:
            raise NeedValue(key, tuple(range(len(self.domain.enums[sort]))))
        raise VerificationError(f"the interpreter cannot enumerate {sort} fact {key}")

    def value(self, key: Key, state: Mapping[Key, object]):
        decl = self.world.decl(key[0])
        if decl.kind == "static":
            v = self.world.static(key)
        elif key in state:
            return state[key]
        else:
            v = self.world.initial(key)
        return self._unknown(key) if v is None else v

    # ------------------------------------------------------------ formulas
    def holds(self, f, env: Mapping, state: Mapping[Key, object]):
        if isinstance(f, BoolConst):
            return f.value
        if isinstance(f, Defined):
            return self.holds(f.body, env, state)
        if isinstance(f, Atom):
            return self.value(self._key(f.app, env), state)
        if isinstance(f, InList):
            return self.world.has_object(self.term(f.term, env, state))
        if isinstance(f, Cmp):
            a, b = self.term(f.left, env, state), self.term(f.right, env, state)
            return {"=": a == b, "!=": a != b, "<": a < b, "<=": a <= b, ">": a > b,
                    ">=": a >= b}[f.op]
        if isinstance(f, Not):
            return not self.holds(f.body, env, state)
        if isinstance(f, Junction):
            vals = [self.holds(p, env, state) for p in f.parts]
            if f.op == "and":
                return all(vals)
            if f.op == "or":
                return any(vals)
            a, b = vals
            return {"->": (not a) or b, "<->": a == b, "xor": a != b}[f.op]
        if isinstance(f, Quant):
            vals = [self.holds(f.body, {**env, **b}, state) for b in self._bindings(f.vars)]
            return all(vals) if f.kind == "forall" else any(vals)
        raise VerificationError(f"not a state formula: {f!r}")

    def term(self, t, env: Mapping, state: Mapping[Key, object]):
        if isinstance(t, Var):
            return env[t.name]
        if isinstance(t, Const):
            if t.sort in self.domain.enums:
                return self.domain.enums[t.sort].index(t.name)
            return self.constants[t.name] if t.sort == "object" else t.name
        if isinstance(t, Num):
            return t.value
        if isinstance(t, App):
            return self.value(self._key(t, env), state)
        if isinstance(t, Count):
            return sum(1 for b in self._bindings(t.vars)
                       if self.holds(t.body, {**env, **b}, state))
        raise VerificationError(f"not a term: {t!r}")

    def _key(self, app: App, env: Mapping) -> Key:
        return (app.pred, *(self.term(a, env, {}) for a in app.args))

    def _bindings(self, vs) -> list[dict]:
        universes = [self.world.universe(v.sort) for v in vs]
        return [dict(zip([v.name for v in vs], c, strict=True)) for c in product(*universes)]

    def ltl(self, f, env: Mapping, states: Sequence[Mapping], i: int) -> bool:
        """The textbook finite-trace semantics, position ``i`` of ``states``."""
        n = len(states)
        if isinstance(f, Defined):
            return self.ltl(f.body, env, states, i)
        if isinstance(f, Temporal):
            if f.op == "X":
                return i + 1 < n and self.ltl(f.parts[0], env, states, i + 1)
            if f.op == "G":
                return all(self.ltl(f.parts[0], env, states, j) for j in range(i, n))
            if f.op == "F":
                return any(self.ltl(f.parts[0], env, states, j) for j in range(i, n))
            a, b = f.parts
            return any(self.ltl(b, env, states, j)
                       and all(self.ltl(a, env, states, k) for k in range(i, j))
                       for j in range(i, n))
        if isinstance(f, Not):
            return not self.ltl(f.body, env, states, i)
        if isinstance(f, Junction):
            vals = [self.ltl(p, env, states, i) for p in f.parts]
            if f.op in ("and", "or"):
                return all(vals) if f.op == "and" else any(vals)
            a, b = vals
            return {"->": (not a) or b, "<->": a == b, "xor": a != b}[f.op]
        if isinstance(f, Quant):
            vals = [self.ltl(f.body, {**env, **b}, states, i) for b in self._bindings(f.vars)]
            return all(vals) if f.kind == "forall" else any(vals)
        return self.holds(f, env, states[i])

    # ------------------------------------------------------------ steps
    def apply(self, g: GroundStep, state: Mapping[Key, object]) -> dict[Key, object]:
        """The state after ``g``'s effects, all evaluated before any is applied."""
        adds, dels, sets = [], [], []
        self._collect(g.action.effects, dict(g.env), state, adds, dels, sets)
        new = dict(state)
        for key in dels:
            new[key] = False
        for key in adds:
            new[key] = True
        for key, value in sets:
            new[key] = value
        return new

    def _collect(self, effects, env, state, adds, dels, sets) -> None:
        for e in effects:
            if isinstance(e, Add):
                adds.append(self._key(e.atom, env))
            elif isinstance(e, Delete):
                dels.append(self._key(e.atom, env))
            elif isinstance(e, Assign):
                sets.append((self._key(e.target, env), self.term(e.value, env, state)))
            elif isinstance(e, When):
                if self.holds(e.condition, env, state):
                    self._collect(e.effects, env, state, adds, dels, sets)
            elif isinstance(e, ForallEffect):
                for b in self._bindings(e.vars):
                    self._collect(e.effects, {**env, **b}, state, adds, dels, sets)

    def run(self, steps: Sequence[GroundStep], assumed: Sequence[Invariant],
            checked: Sequence[Invariant], temporal: Sequence[Invariant],
            init: Sequence[Goal] = (), goals: Sequence[Goal] = ()) -> Outcome:
        """Check one sequence in the verifier's order of stages."""
        state: dict[Key, object] = {}
        if not all(self.holds(i.formula, {}, state) for i in assumed):
            return Outcome(False)
        for g in steps:
            for c in g.action.pre:
                if not self._reads_fluents(c.formula) and not self.holds(c.formula, g.env, {}):
                    return Outcome(True, (0, g.index, 0), c.text)
        for inv in checked:
            if not self.holds(inv.formula, {}, state):
                return Outcome(True, (1, 0, 0), inv.name)
        for goal in init:
            if not self.holds(goal.formula, {}, state):
                return Outcome(True, (1, 0, 1), goal.text)
        states = [state]
        for g in steps:
            bad = next((c for c in g.action.pre if not self.holds(c.formula, g.env, state)),
                       None)
            if bad is not None:
                return Outcome(True, (2, g.index, 0), bad.text)
            state = self.apply(g, state)
            states.append(state)
            bad = next((c for c in g.action.post if not self.holds(c.formula, g.env, state)),
                       None)
            if bad is not None:
                return Outcome(True, (2, g.index, 1), bad.text)
            broken = next((i for i in (*assumed, *checked)
                           if not self.holds(i.formula, {}, state)), None)
            if broken is not None:
                return Outcome(True, (2, g.index, 2), broken.name)
        for inv in temporal:
            if not self.ltl(inv.formula, {}, states, 0):
                return Outcome(True, (3, len(steps), 0), inv.name)
        for goal in goals:
            if not self.holds(goal.formula, {}, state):
                return Outcome(True, (3, len(steps), 1), goal.text)
        return Outcome(True)

    def _reads_fluents(self, f) -> bool:
        return any(isinstance(n, App) and self.domain.predicates[n.pred].kind == "fluent"
                   for n in walk(f))


def explore(world: World, constants: Mapping[str, str],
            body: Callable[[Interpreter], Outcome], limit: int = 4096) -> list[Outcome]:
    """``body`` under every completion of the unknown facts it reads (depth first)."""
    outcomes: list[Outcome] = []
    pending: list[dict] = [{}]
    while pending:
        if len(outcomes) + len(pending) > limit:
            raise VerificationError(f"more than {limit} completions to explore")
        completion = pending.pop()
        try:
            outcomes.append(body(Interpreter(world, constants, completion)))
        except NeedValue as need:
            pending.extend({**completion, need.key: c} for c in need.choices)
    return outcomes
