"""Extractors: prompt and scene text in, typed facts with provenance out."""

from .base import Extractor, available_extractors, get_extractor, register_extractor

__all__ = ["Extractor", "available_extractors", "get_extractor", "register_extractor"]
