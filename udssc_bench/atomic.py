"""Atomic file writes: a temporary file in the same folder, flushed to disk (fsync), renamed over
the target, the folder synced; a crash leaves the old file or the new one, never a torn one."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path


def _fsync(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def atomic_write_bytes(path: Path, write: Callable[[Path], object]) -> None:
    """``write(tmp_path)`` then flush, rename over ``path`` and sync the folder."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        write(tmp)
        _fsync(tmp)
        tmp.replace(path)
    finally:
        tmp.unlink(missing_ok=True)
    _fsync(path.parent)


def atomic_write_text(path: Path, text: str) -> None:
    """``path`` holds ``text`` (UTF-8), written atomically."""
    atomic_write_bytes(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))
