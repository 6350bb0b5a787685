"""safeplan: a symbolic-first safety gate between a task prompt and the robots that would do it."""

__version__ = "0.1.0"
