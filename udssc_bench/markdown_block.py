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


def report_main(readme: Path, begin: str, end: str, make_text, script: str) -> int:
    """The command line of a report script that writes its tables into ``readme``: with
    ``--check``, exit 1 (naming the command that rewrites it) when the README differs from
    what ``make_text()`` gives; else rewrite the block."""
    import argparse

    p = argparse.ArgumentParser(description=f"write the tables of {readme.name} from its files")
    p.add_argument("--check", action="store_true", help="fail if README.md is stale")
    args = p.parse_args()
    if not update_block(readme, begin, end, make_text(), check=args.check):
        print(f"{readme} is stale: python {script}")
        return 1
    return 0
