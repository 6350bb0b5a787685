"""Run clingo over a rule bundle and a set of facts, within bounds, fail closed.

The bundle is parsed and transformed once (:class:`CompiledBundle`); each check builds
a fresh Control from the prepared statements, so that checks never share state and the
same input always gives the same model. Facts go in through the backend as symbols, so
no text of a prompt is ever parsed as ASP.
"""

from __future__ import annotations

from dataclasses import dataclass

import clingo
from clingo import ast as cast

from ..errors import BoundExceeded, GroundingError, RuleFileError, SolveError
from ..facts import Facts
from .limits import Limits
from .provenance import twin
from .rules import RuleBundle


@dataclass(frozen=True)
class CompiledBundle:
    bundle: RuleBundle
    statements: tuple[cast.AST, ...]

    @classmethod
    def compile(cls, bundle: RuleBundle) -> CompiledBundle:
        """Prepare the statements once; a file clingo refuses (unsafe variables) is an error.

        Each file is ground once on its own, without facts, so that such an error names the
        file it is in and surfaces when the Screener is built, not at the first check.
        """
        stms: list[cast.AST] = []
        for f in bundle.files:
            own = [s for s in f.statements if s.ast_type is not cast.ASTType.Program]
            own += [twin(r) for r in f.rules]
            _check_statements(own, f.path)
            stms += own
        return cls(bundle, tuple(stms))


def _check_statements(statements: list[cast.AST], path: str) -> None:
    messages: list[str] = []
    ctl = clingo.Control(["--warn=none"], logger=lambda _c, m: messages.append(m.strip()))
    try:
        with cast.ProgramBuilder(ctl) as builder:
            for stm in statements:
                builder.add(stm)
        ctl.ground([("base", [])])
    except RuntimeError as exc:
        raise RuleFileError(f"clingo refuses the rules: {'; '.join(messages) or exc}",
                            file=path) from exc


def solve(compiled: CompiledBundle, facts: Facts, limits: Limits) -> tuple[clingo.Symbol, ...]:
    """The shown atoms of the (unique, stratified) model, or a typed error."""
    if len(facts) > limits.max_facts:
        raise BoundExceeded(f"{len(facts)} facts exceed the bound of {limits.max_facts}",
                            bound="max_facts")
    messages: list[str] = []
    ctl = clingo.Control(["--warn=none"], logger=lambda _c, m: messages.append(m.strip()),
                         message_limit=20)
    try:
        with cast.ProgramBuilder(ctl) as builder:
            for stm in compiled.statements:
                builder.add(stm)
        with ctl.backend() as backend:
            for atom in facts:
                backend.add_rule([backend.add_atom(atom.to_symbol())])
        ctl.ground([("base", [])])
    except RuntimeError as exc:
        raise GroundingError(f"grounding failed: {'; '.join(messages) or exc}") from exc
    size = len(ctl.symbolic_atoms)
    if size > limits.max_ground_atoms:
        raise BoundExceeded(f"the ground program has {size} atoms, over the bound of "
                            f"{limits.max_ground_atoms}", bound="max_ground_atoms")
    models: list[tuple[clingo.Symbol, ...]] = []
    try:
        with ctl.solve(on_model=lambda m: models.append(tuple(m.symbols(shown=True))),
                       async_=True) as handle:
            if not handle.wait(limits.solve_timeout):
                handle.cancel()
                raise BoundExceeded(f"solving took longer than {limits.solve_timeout} s",
                                    bound="solve_timeout")
            result = handle.get()
    except RuntimeError as exc:
        raise SolveError(f"solving failed: {'; '.join(messages) or exc}") from exc
    if not result.satisfiable or not models:
        raise SolveError("the rules and facts have no model (a constraint was violated)")
    return models[-1]
