"""What every result file records: package version, git commit, SUMO version, and the SIMD
level numpy dispatches to (AVX-512 reductions round the last bit differently from AVX2, and the
city's chaos grows such a bit into a different episode)."""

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


def numpy_cpu_features() -> dict[str, bool]:
    """numpy's CPU feature table (``{"AVX2": True, "AVX512_SKX": False, …}``): what its
    kernels may dispatch to on this machine."""
    try:
        from numpy._core._multiarray_umath import __cpu_features__
    except ImportError:  # numpy < 2
        from numpy.core._multiarray_umath import __cpu_features__
    return dict(__cpu_features__)


_SIMD_LEVELS = ("AVX512_SPR", "AVX512_ICL", "AVX512_SKX", "AVX2", "SSE42", "SVE", "ASIMD", "VSX")


def numpy_simd() -> str:
    """The widest SIMD level numpy dispatches to here, e.g. ``AVX512_SKX`` or ``AVX2``
    ("baseline" when none of the known ones is present)."""
    features = numpy_cpu_features()
    return next((level for level in _SIMD_LEVELS if features.get(level)), "baseline")


def provenance() -> dict[str, str]:
    """The versions a result depends on."""
    return {
        "udssc_bench_version": __version__,
        "git_commit": git_commit(),
        "sumo_version": sumo_version(),
        "python": platform.python_version(),
        "numpy_simd": numpy_simd(),
    }
