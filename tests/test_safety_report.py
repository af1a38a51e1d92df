"""baselines/safety/README.md holds the tables its result files give (no SUMO: the report
reads the committed JSON files)."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_the_safety_tables_are_generated_from_the_committed_results():
    proc = subprocess.run(
        [sys.executable, "baselines/safety/report.py", "--check"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    text = (ROOT / "baselines" / "safety" / "README.md").read_text()
    for heading in ("Floor it under each shield", "The learned entries with and without a shield"):
        assert heading in text
    assert "| circle-v0 | twin |" in text and "| udssc-v2 | nominal |" in text


def test_the_conflict_traces_table_is_generated_from_the_committed_traces():
    proc = subprocess.run(
        [sys.executable, "baselines/safety/conflicts_report.py", "--check"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    text = (ROOT / "baselines" / "safety" / "conflicts" / "README.md").read_text()
    # every trace file is a row: two scenes × two conditions × five shield settings
    assert text.count("| cross-v0 |") == 10 and text.count("| cross-7agents-state-v0 |") == 10
