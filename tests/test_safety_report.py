"""baselines/safety/README.md and conflicts/README.md hold the tables their result files give
(no SUMO: the reports read the committed JSON files)."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _check(script: str) -> None:
    """``script --check`` passes: the README holds what the committed files give."""
    proc = subprocess.run(
        [sys.executable, script, "--check"], cwd=ROOT, capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_the_safety_tables_are_generated_from_the_committed_results():
    _check("baselines/safety/report.py")
    text = (ROOT / "baselines" / "safety" / "README.md").read_text()
    for heading in ("Floor it under each shield", "The learned entries with and without a shield"):
        assert heading in text
    assert "| circle-v0 | twin |" in text and "| udssc-v2 | nominal |" in text


def test_the_conflict_traces_table_is_generated_from_the_committed_traces():
    _check("baselines/safety/conflicts_report.py")
    text = (ROOT / "baselines" / "safety" / "conflicts" / "README.md").read_text()
    # every trace file is a row: two scenes × two conditions × five shield settings
    assert text.count("| cross-v0 |") == 10 and text.count("| cross-7agents-state-v0 |") == 10
