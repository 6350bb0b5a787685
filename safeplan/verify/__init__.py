"""Plan verification: a Plan against the domain, a Scene, robots and a Spec, with Z3.

:func:`verify` returns a :class:`ValidationResult`; :class:`Interpreter` is the
reference semantics the verifier is tested against.
"""

from ..domain.interpreter import Interpreter
from .result import Failure, FailureKind, Status, TraceState, ValidationResult
from .verifier import VerifyOptions, verify

__all__ = ["Failure", "FailureKind", "Interpreter", "Status", "TraceState",
           "ValidationResult", "VerifyOptions", "verify"]
