"""One error hierarchy, each error carrying the data a user needs to act on it.

An unsafe task is never an exception: it is a Verdict. Exceptions are for inputs the
library cannot interpret (a malformed fact, a rule file with a syntax error, a scene
that is not JSON); callers that gate robots turn them into a reject with the reason.
"""

from __future__ import annotations


class SafeplanError(Exception):
    """Base of every error raised by safeplan on purpose."""

    def __init__(self, message: str, **data: object) -> None:
        super().__init__(message)
        self.message = message
        self.data = {k: v for k, v in data.items() if v is not None}

    def __str__(self) -> str:
        where = self.location()
        return f"{where}: {self.message}" if where else self.message

    def location(self) -> str:
        """``file:line:column`` where known, else an empty string."""
        parts = [str(self.data[k]) for k in ("file", "line", "column") if k in self.data]
        return ":".join(parts)


class FactError(SafeplanError):
    """A fact names an unknown predicate, has the wrong arity or an argument of the wrong sort."""


class RuleFileError(SafeplanError):
    """A rule file cannot be read, parsed or annotated as the loader requires."""


class GroundingError(SafeplanError):
    """clingo refused the program while grounding (unsafe variables, bad terms, bounds)."""


class SolveError(SafeplanError):
    """clingo failed or exceeded a bound while solving."""


class BoundExceeded(SafeplanError):
    """An input or an evaluation passed one of the configured limits."""


class ExtractionError(SafeplanError):
    """An extractor could not turn text into facts (parse failure, API error, bad answer)."""


class SceneError(SafeplanError):
    """A scene or robot description is malformed or names nothing usable."""


class ProgramError(SafeplanError):
    """A robot program cannot be interpreted by the front end."""


class VerificationError(SafeplanError):
    """The verifier could not decide (solver error or time-out)."""


class ExecutionError(SafeplanError):
    """The executor could not run a plan step (controller failure)."""


class AuditError(SafeplanError):
    """The audit log cannot be written or read."""


class LLMError(SafeplanError):
    """A model call gave no usable answer: API error, time-out, refusal, no tool call.

    ``kind`` says which (``status``, ``auth``, ``overloaded``, ``timeout``,
    ``connection``, ``refusal``, ``truncated``, ``no_tool_call``, ``bad_tool_input``,
    ``no_key``, ``cache_miss``); ``status`` is the HTTP status where there was one.
    """
