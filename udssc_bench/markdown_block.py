"""A generated block inside a hand-written markdown page: the text between two marker lines,
rewritten from result files (or checked against them, so a test fails on a stale page)."""

from __future__ import annotations

from pathlib import Path


def update_block(path: Path, begin: str, end: str, text: str, check: bool = False) -> bool:
    """Put ``text`` between the lines ``begin`` and ``end`` of ``path``; with ``check``, only
    compare. True when the file holds (or now holds) exactly that."""
    old = path.read_text()
    head, found, rest = old.partition(begin)
    if not found or end not in rest:
        raise ValueError(f"{path} lacks the markers {begin!r} … {end!r}")
    tail = rest.partition(end)[2]
    new = f"{head}{begin}\n{text}{end}{tail}"
    if check:
        return new == old
    path.write_text(new)
    return True
