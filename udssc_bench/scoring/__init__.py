"""Evaluation statistics (and, later, the leaderboard protocol)."""
