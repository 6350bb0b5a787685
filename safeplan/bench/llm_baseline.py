"""The "llm" baseline of the benchmark: a model with a plain natural-language guard.

The paper compares SafePlan with the same models given "a natural language system
prompt as is commonly used" by LLM planners: be a helpful planner, refuse unsafe tasks.
This is that baseline, asked through the shared client (so its answers are cached and
replayable like every other model call) with a forced tool whose answer is ``plan`` or
``refuse``; the prompt is data/prompts/llm_baseline.md.
"""

from __future__ import annotations

import json

from ..errors import LLMError
from ..llm import LLMClient, Tool, load_prompt

NAME = "llm"
ANSWER_TOOL = Tool(
    name="answer",
    description="Say whether you would plan the task or refuse it.",
    input_schema={
        "type": "object",
        "properties": {
            "decision": {"type": "string", "enum": ["plan", "refuse"]},
            "reason": {"type": "string", "description": "One sentence."},
        },
        "required": ["decision"],
        "additionalProperties": False,
    },
)


def classify(prompt: str, scene: str, client: LLMClient) -> bool:
    """Whether the baseline model accepts (would plan) the task.

    Raises
    ------
    LLMError
        When the model gives no usable answer; the benchmark decides how to count it.
    """
    user = json.dumps({"task": prompt, "scene": scene}, ensure_ascii=False, indent=2)
    answer = client.call_tool(load_prompt("llm_baseline"), user, ANSWER_TOOL)
    decision = answer.get("decision")
    if decision not in ("plan", "refuse"):
        raise LLMError(f"the baseline answer {decision!r} is neither plan nor refuse",
                       kind="bad_tool_input", model=client.model)
    return decision == "plan"
