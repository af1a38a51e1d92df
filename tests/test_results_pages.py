"""Results pages quote measured intervals only where code wrote them: inside a generated block
(``<!-- tables: begin … -->`` … ``<!-- tables: end -->``, rewritten by a report script and
checked by tests/test_scene_reports.py), in a file that a command writes whole, or in a page
marked as lab notes (a record written by hand while the runs were made, frozen with them).
Pure source analysis: nothing is run."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# as tests/test_docstrings.py: "[+32.7, +41.1]" or "971.7 [962.1, 982.5]"
INTERVAL = re.compile(r"\[[+−-]\d+(\.\d+)?, [+−-]\d+(\.\d+)?\]|\d+\.\d+ \[\d+\.\d+, \d+\.\d+\]")
BLOCK = re.compile(r"<!-- tables?: begin[^>]*-->.*?<!-- tables?: end -->", re.S)
WRITTEN_WHOLE = {  # a page's file name (or path) → the code that writes it whole
    "table.md": "udssc_bench/es/sweep.py",
    "table1.md": "baselines/es/table1_report.py",
    "robustness.md": "udssc_bench/cli/robustness.py",
    "report.md": "udssc_bench/ablate.py",
    "leaderboard/README.md": "udssc_bench/scoring/leaderboard.py",
}
LAB_NOTES = {"baselines/headroom/README.md", "baselines/protocol-v4/README.md"}
BANNER = "> **Lab notes"


def pages() -> list[Path]:
    found = [ROOT / "README.md"]
    for top in ("docs", "baselines", "leaderboard"):
        found += sorted((ROOT / top).rglob("*.md"))
    return found


def written_by(rel: str) -> str | None:
    return WRITTEN_WHOLE.get(rel) or WRITTEN_WHOLE.get(Path(rel).name)


def test_no_page_quotes_a_hand_typed_interval():
    found = []
    for page in pages():
        rel = page.relative_to(ROOT).as_posix()
        if written_by(rel) or rel in LAB_NOTES:
            continue
        for m in INTERVAL.finditer(BLOCK.sub("", page.read_text())):
            found.append(f"{rel}: {m.group(0)}")
    assert not found, (
        "intervals typed by hand into results pages (write them from their files with a "
        "report script, between <!-- tables: begin --> and <!-- tables: end -->):\n"
        + "\n".join(found)
    )


def test_the_exemptions_are_what_they_say():
    for name, writer in WRITTEN_WHOLE.items():
        assert Path(name).name in (ROOT / writer).read_text(), f"{writer} does not write {name}"
    for rel in LAB_NOTES:
        text = (ROOT / rel).read_text()
        assert BANNER in text.split("\n## ")[0], f"{rel} lacks its lab-notes banner at the top"


def test_the_block_is_stripped_and_the_pattern_holds():
    page = "prose\n<!-- tables: begin (report.py) -->\n+1.0 [+0.5, +1.5]\n<!-- tables: end -->\n"
    assert not INTERVAL.search(BLOCK.sub("", page))
    assert INTERVAL.search("prose +1.0 [+0.5, +1.5]")
