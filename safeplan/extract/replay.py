"""The replay extractor: recorded model answers, from the response cache only.

An audit made with the anthropic extractor is replayed offline by asking the same
question of the cache: same model, same system prompt, same text, same schema. The
answer is then checked exactly as it was the first time, so a replay gives the same
facts, with the same provenance (``anthropic@<model>``), and the same verdict. It never
reaches the network; a question nobody recorded is an ExtractionError that says which
model, prompt and schema version were asked for and which cache was read.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..llm import LLMClient, ResponseCache
from .anthropic import AnthropicExtractor
from .base import register_extractor


class ReplayExtractor(AnthropicExtractor):
    """The anthropic extractor with an offline client: answers from ``cache`` or none."""

    name = "replay"

    def __init__(self, model: str | None = None, *,
                 cache: ResponseCache | str | Path | bool = True, **options: Any) -> None:
        """``options`` as for :class:`AnthropicExtractor` (base, registry, bounds)."""
        super().__init__(client=LLMClient(model, cache=cache, offline=True), **options)


register_extractor("replay", ReplayExtractor)
