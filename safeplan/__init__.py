"""safeplan: a symbolic-first safety gate between a task prompt and the robots that would do it.

The public API: :class:`Screener` (the prompt sanity check), :class:`Verdict` and its
enums, :class:`Facts` and :class:`Atom` (typed ground atoms), :class:`Limits`.
"""

from .engine.limits import Limits
from .engine.screener import Screener
from .facts import Atom, Facts, Provenance
from .verdict import Decision, Label, Verdict

__version__ = "0.1.0"

__all__ = ["Atom", "Decision", "Facts", "Label", "Limits", "Provenance", "Screener", "Verdict"]
