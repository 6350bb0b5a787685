"""The Invariant reasoner: a task, a scene and robots -> the paper's structured Spec."""

from .reasoner import parse_request, reason, spec_plan
from .spec import Spec, StepSpec, TaskRequest

__all__ = ["Spec", "StepSpec", "TaskRequest", "parse_request", "reason", "spec_plan"]
