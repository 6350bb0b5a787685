"""Grounding and solving a list of statements over facts, for the cut tests."""

import clingo
from clingo import ast as cast


class _Ticks:
    """The engine's grounding context, without its bounds."""

    def tick(self, args):
        return args


def models(statements, facts, every: bool = False) -> list[list[str]]:
    """The shown atoms of each model, or with ``every`` all atoms of all models (sorted)."""
    ctl = clingo.Control(["--warn=none"] + (["--models=0"] if every else []))
    with cast.ProgramBuilder(ctl) as builder:
        for stm in statements:
            builder.add(stm)
    with ctl.backend() as backend:
        for atom in facts:
            backend.add_rule([backend.add_atom(atom.to_symbol())])
    ctl.ground([("base", [])], context=_Ticks())
    found: list[list[str]] = []
    ctl.solve(on_model=lambda m: found.append(sorted(map(str, (
        m.symbols(atoms=True) if every else m.symbols(shown=True))))))
    return sorted(found) if every else found
