"""The deontic engine: rule files, the clingo runner, provenance and the Screener."""
