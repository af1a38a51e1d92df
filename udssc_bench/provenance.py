"""What every result file records: package version, git commit, SUMO version."""

from __future__ import annotations

import platform
import subprocess
from pathlib import Path

from udssc_bench import __version__


def git_commit() -> str:
    """The commit of the checkout this package runs from ('unknown' outside a git checkout);
    '+dirty' marks uncommitted changes."""
    root = Path(__file__).resolve().parent.parent
    try:
        sha = _git(root, "rev-parse", "HEAD")
        dirty = _git(root, "status", "--porcelain", "--untracked-files=no")
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return sha + ("+dirty" if dirty.strip() else "")


def _git(root: Path, *args: str) -> str:
    proc = subprocess.run(
        ["git", *args], cwd=root, capture_output=True, text=True, check=True, timeout=10
    )
    return proc.stdout.strip()


def sumo_version() -> str:
    """The pinned SUMO (libsumo wheel) version."""
    from importlib.metadata import version

    return version("libsumo")


def provenance() -> dict[str, str]:
    """The versions a result depends on."""
    return {
        "udssc_bench_version": __version__,
        "git_commit": git_commit(),
        "sumo_version": sumo_version(),
        "python": platform.python_version(),
    }
