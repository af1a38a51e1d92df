"""What this machine offers the pools: cores available to this process."""

from __future__ import annotations

import os


def cpu_count() -> int:
    """Cores available to this process (its CPU affinity, not the machine's total)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - non-Linux
        return os.cpu_count() or 1
