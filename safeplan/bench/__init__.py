"""Benchmarks: the prompt benchmark (Tables I-III, Fig. 4) and the simulation one (Table IV)."""
