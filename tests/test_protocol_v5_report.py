"""baselines/protocol-v5/README.md holds the tables the committed results give (no SUMO: the
report reads leaderboard/results/ and the degenerate rows)."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_the_protocol_v5_tables_are_generated_from_the_committed_results():
    proc = subprocess.run(
        [sys.executable, "baselines/protocol-v5/report.py", "--check"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    text = (ROOT / "baselines" / "protocol-v5" / "README.md").read_text()
    assert "### Every entry under the safety rule" in text
    assert "| udssc-v2 | cap4 |" in text and "| udssc-v2 | dagger-es-ttc | ttc |" in text
