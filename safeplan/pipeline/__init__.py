"""The multi-robot pipeline end to end: sanity check, decomposition, allocation,
invariant reasoning, program generation, verification with regeneration, execution and
the goal check (see docs/simulation.md, "Pipeline")."""
