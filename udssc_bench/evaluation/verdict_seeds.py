"""Where the verdict's held-out seeds start and how many it plays by default (a module of its own:
the CLI's help reads them without importing the worker pools)."""

VERDICT_SEED_BASE = 700_000
"""the first held-out seed (see :mod:`udssc_bench.evaluation.verdict`)"""
DEFAULT_VERDICT_SEEDS = 10
"""held-out seeds per verdict: enough for a paired interval"""
