"""The pinned scoring environment (``constraints.txt`` beside this module): which installed
versions differ from it, and what a results file records of it. A score reproduces bit for bit
in the same environment on the same CPU feature level (``provenance.numpy_simd``); the protocol
page says what moves it otherwise."""

from __future__ import annotations

import hashlib
from importlib import metadata
from pathlib import Path

CONSTRAINTS = Path(__file__).with_name("constraints.txt")


def pins(path: Path = CONSTRAINTS) -> dict[str, str]:
    """Package name → pinned version, from ``name==version`` lines (comments skipped)."""
    out = {}
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, _, version = line.partition("==")
            out[name.strip().lower()] = version.strip()
    return out


def digest(path: Path = CONSTRAINTS) -> str:
    """The constraints file's SHA-256, first 12 hex digits."""
    return hashlib.sha256(path.read_bytes()).hexdigest()[:12]


def mismatches(path: Path = CONSTRAINTS) -> list[str]:
    """``"name installed X, pinned Y"`` for each pinned package installed at another version
    or missing (a local label such as torch's ``+cpu`` is not a difference)."""
    out = []
    for name, pinned in pins(path).items():
        try:
            have = metadata.version(name)
        except metadata.PackageNotFoundError:
            out.append(f"{name} not installed, pinned {pinned}")
            continue
        if have.split("+", 1)[0] != pinned:
            out.append(f"{name} installed {have}, pinned {pinned}")
    return out


def scoring_environment(path: Path = CONSTRAINTS) -> dict:
    """What a results file records: the constraints' digest, whether every pin held, and the
    differences."""
    diff = mismatches(path)
    return {"constraints_sha256": digest(path), "pinned": not diff, "differences": diff}
