"""Evaluation: episodes, built-in policies and the checks every scored track must pass."""
