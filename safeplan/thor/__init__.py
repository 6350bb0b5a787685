"""Execution in AI2-THOR: a symbolic controller with AI2-THOR's step interface, and the
executors (symbolic, real) that run Plans through it. See docs/simulation.md."""

from .controller import Event, MultiAgentEvent, SymbolicController
from .executor import ExecutionReport, Executor, StepReport, SymbolicExecutor, executor
from .skills import exact_type

__all__ = ["Event", "ExecutionReport", "Executor", "MultiAgentEvent", "StepReport",
           "SymbolicController", "SymbolicExecutor", "exact_type", "executor"]
