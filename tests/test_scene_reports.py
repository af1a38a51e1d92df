"""Result pages written from their result files stay in step with them (no SUMO: the reports
read committed JSON)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize(
    "report", ["baselines/scenes/figure-eight/report.py", "baselines/reproducibility/report.py"]
)
def test_the_readme_holds_the_tables_its_files_give(report):
    proc = subprocess.run(
        [sys.executable, report, "--check"], cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
