"""Robot programs: the ast front end that turns SMART-LLM-style Python into a Plan."""

from .frontend import parse_program

__all__ = ["parse_program"]
