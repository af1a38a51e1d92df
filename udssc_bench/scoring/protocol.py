"""The fixed evaluation protocol's constants (shared by the trainer's final evaluation, ablations
and, later, the leaderboard)."""

EVAL_SEEDS: tuple[int, ...] = tuple(range(10))
"""Evaluation episode seeds: disjoint from training seeds (udssc_bench.es.train.TRAIN_SEED_BASE)."""
