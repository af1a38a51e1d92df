"""Result pages written from their result files stay in step with them (no SUMO: the reports
read committed JSON)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize(
    "report",
    [
        "baselines/scenes/figure-eight/report.py",
        "baselines/scenes/merge/report.py",
        "baselines/scenes/roundabout/report.py",
        "baselines/scenes/bottleneck/report.py",
        "baselines/protocol-v5/report.py",
        "baselines/reproducibility/report.py",
        "baselines/ppo/report.py",
        "baselines/robustness/report.py",
        "baselines/es/report.py",
    ],
)
def test_the_readme_holds_the_tables_its_files_give(report):
    proc = subprocess.run(
        [sys.executable, report, "--check"], cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_a_generated_block_is_rewritten_checked_and_its_markers_required(tmp_path):
    from udssc_bench.markdown_block import update_block

    page = tmp_path / "README.md"
    page.write_text("# Title\n\nprose\n<!-- a -->\nold\n<!-- b -->\nmore prose\n")
    assert not update_block(page, "<!-- a -->", "<!-- b -->", "new\n", check=True)
    assert update_block(page, "<!-- a -->", "<!-- b -->", "new\n")
    assert page.read_text() == "# Title\n\nprose\n<!-- a -->\nnew\n<!-- b -->\nmore prose\n"
    assert update_block(page, "<!-- a -->", "<!-- b -->", "new\n", check=True)
    with pytest.raises(ValueError, match="lacks the markers"):
        update_block(page, "<!-- x -->", "<!-- b -->", "new\n")
